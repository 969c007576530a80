/// @file
/// @brief Trajectory predictor: fixed-step integration of the total-energy model (BADA 3.7 section 3.1)
/// along the airline procedures of section 4, from take-off to landing.
///
/// The scheme (RK4 with every switch of the piecewise right-hand side located inside its step) is
/// described in flight/detail/stepper.hpp; the right-hand side is the generic model (detail/rhs.hpp), the
/// same code that the fleet (fleet.hpp) evaluates for many aircraft at once.
#pragma once

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "badatp/flight/detail/level_fit.hpp"
#include "badatp/flight/detail/prediction.hpp"
#include "badatp/flight/inputs.hpp"
#include "badatp/flight/outputs.hpp"
#include "badatp/flight/state.hpp"

namespace badatp {

/// The take-off mass [kg] of a flight: the intent's, or m_ref of the OPF when it gives none (≤ 0).
/// @param ac the aircraft model
/// @param intent the flight's intent (takeoff_mass_kg [kg])
/// @return the take-off mass [kg]
inline double takeoff_mass_kg(const AircraftModel& ac, const Intent& intent) noexcept {
  return intent.takeoff_mass_kg > 0 ? intent.takeoff_mass_kg : reference_mass_kg(ac);
}

/// Check a flight's inputs: dt > 0 and finite; distance > 0 and finite; a take-off mass (when given)
/// within [m_min, m_max] of the OPF and not NaN; no NaN altitude; a finite ΔT_ISA; a cruise level
/// (when given) not below a field; a wind table with equal sizes, finite values and increasing
/// altitudes; a finite departure time with a weather field. Throws std::invalid_argument naming the input.
/// @param ac the aircraft model
/// @param intent the flight's intent
/// @param env the flight's environment
/// @param dt the time step [s]
/// @throws std::invalid_argument when an input is out of its domain (the message names it)
inline void check_flight(const AircraftModel& ac, const Intent& intent, const FlightEnvironment& env, double dt = 1.0) {
  auto fail = [](const std::string& what) { throw std::invalid_argument("badatp::predict: " + what); };
  if (!(dt > 0.0) || !std::isfinite(dt)) fail("dt must be positive and finite");
  if (!(intent.distance_m > 0.0) || !std::isfinite(intent.distance_m)) fail("distance must be positive and finite");
  if (std::isnan(intent.takeoff_mass_kg)) fail("NaN take-off mass");  // NaN fails "> 0": it would fly m_ref
  if (intent.takeoff_mass_kg > 0)
    if (const std::string e = mass_range_error(ac, intent.takeoff_mass_kg); !e.empty()) fail("take-off mass " + e);
  if (std::isnan(intent.cruise_h_m) || std::isnan(env.h_departure_m) || std::isnan(env.h_destination_m))
    fail("NaN altitude");
  if (!std::isfinite(env.atmosphere.dT_isa_K)) fail("temperature deviation must be finite");
  if (env.weather && !std::isfinite(env.departure_time_s)) fail("a weather field needs a finite departure time");
  if (intent.cruise_h_m >= 0 && intent.cruise_h_m < std::max(env.h_departure_m, env.h_destination_m))
    fail("cruise altitude below a field elevation");
  const auto& w = env.wind;
  bool ok = w.h_m.size() == w.tailwind_mps.size();
  for (std::size_t i = 0; ok && i < w.h_m.size(); ++i)
    ok = std::isfinite(w.h_m[i]) && std::isfinite(w.tailwind_mps[i]) && (i == 0 || w.h_m[i] > w.h_m[i - 1]);
  if (!ok) fail("wind table needs equal sizes, finite values and increasing altitudes");
}

/// Throws std::invalid_argument when an environment has a weather field that the flight cannot read:
/// without a path (a distance flight has no position) or without a finite departure time.
/// @param env the flight's environment
/// @param path the path flown (nullptr: none)
/// @param who the function named in the message
/// @throws std::invalid_argument as described
inline void check_weather_inputs(const FlightEnvironment& env, const Path* path, const char* who) {
  if (!env.weather) return;
  if (!path || path->segments().empty())
    throw std::invalid_argument(std::string(who) + ": a weather field needs a route (it is read at the flight's position)");
  if (!std::isfinite(env.departure_time_s))
    throw std::invalid_argument(std::string(who) + ": a weather field needs a finite departure time");
}

/// The initial state of a flight on a path (a Route): as initial_state() above, at the path's start
/// (distance 0) with its position, track and heading.
/// @param ac the aircraft model
/// @param gl the global parameters
/// @param intent the flight's intent (take-off mass, speed overrides)
/// @param env the flight's environment (departure field elevation [m], atmosphere, wind)
/// @param path the path flown (nullptr: none, a distance is flown)
/// @param tod_m top-of-descent distance along the path [m]; +inf: never descend
/// @return the state at the departure field
inline State initial_state(const AircraftModel& ac, const Globals& gl, const Intent& intent,
                           const FlightEnvironment& env, const Path* path, double tod_m = HUGE_VAL) {
  check_weather_inputs(env, path, "badatp::initial_state");
  detail::Flight f(ac, gl, intent, env, path);
  State s = detail::initial_state_of(f);
  s.tod_m = tod_m;
  return s;
}

/// The initial state of a flight: at the departure field on the climb schedule, with the take-off
/// mass of takeoff_mass_kg() and its top of descent at `tod_m` [m] (for stepping with step() or a
/// Fleet; predict() solves it).
/// @param ac the aircraft model
/// @param gl the global parameters
/// @param intent the flight's intent (take-off mass, speed overrides)
/// @param env the flight's environment (departure field elevation [m], atmosphere)
/// @param tod_m top-of-descent distance [m]; +inf: never descend
/// @return the state at the departure field: time and distance 0, TAS of the climb schedule [m/s]
inline State initial_state(const AircraftModel& ac, const Globals& gl, const Intent& intent,
                           const FlightEnvironment& env, double tod_m = HUGE_VAL) {
  return initial_state(ac, gl, intent, env, nullptr, tod_m);
}

/// Advance `s` by one fixed step dt [s] (> 0, finite; std::invalid_argument otherwise). Switches
/// inside the step (speed bands, end of an acceleration, configuration, tropopause, h_des,
/// reduced-power cut-off, top of climb, top of descent at s.tod_m, landing) are located by bisection
/// and the rest of the step is flown under the new law. A landed state does not move. No allocation.
/// @param ac the aircraft model
/// @param gl the global parameters
/// @param s the state, advanced in place (from initial_state() or a previous step)
/// @param intent the flight's intent
/// @param env the flight's environment
/// @param dt the time step [s], > 0 and finite
/// @throws std::invalid_argument when dt is not positive and finite
inline void step(const AircraftModel& ac, const Globals& gl, State& s, const Intent& intent,
                 const FlightEnvironment& env, double dt) {
  if (!(dt > 0.0) || !std::isfinite(dt)) throw std::invalid_argument("badatp::step: dt must be a positive finite time");
  check_weather_inputs(env, nullptr, "badatp::step");
  detail::Flight f(ac, gl, intent, env);
  detail::advance(f, s, dt, false);
}

/// Advance `s` by one fixed step dt [s] along a path (a Route): as step() above; the turns, the
/// path's levels and speed limits are switches of the step too, and the position, track and heading
/// of the state are set at its end. No allocation.
/// @param ac the aircraft model
/// @param gl the global parameters
/// @param s the state, advanced in place
/// @param intent the flight's intent
/// @param env the flight's environment (the wind vectors and the wind field act on a path)
/// @param path the path flown (nullptr: as step() without one)
/// @param dt the time step [s], > 0 and finite
/// @throws std::invalid_argument when dt is not positive and finite
inline void step(const AircraftModel& ac, const Globals& gl, State& s, const Intent& intent,
                 const FlightEnvironment& env, const Path* path, double dt) {
  if (!(dt > 0.0) || !std::isfinite(dt)) throw std::invalid_argument("badatp::step: dt must be a positive finite time");
  check_weather_inputs(env, path, "badatp::step");
  detail::Flight f(ac, gl, intent, env, path);
  detail::advance(f, s, dt, false);
}

/// The sample of a state (the quantities the integrator uses at that state).
/// @param ac the aircraft model
/// @param gl the global parameters
/// @param s the state
/// @param intent the flight's intent
/// @param env the flight's environment
/// @return speeds [m/s], ROCD [m/s], thrust, drag [N], fuel flow [kg/s], flags of the state
inline Sample sample_of(const AircraftModel& ac, const Globals& gl, const State& s, const Intent& intent,
                        const FlightEnvironment& env) noexcept {
  detail::Flight f(ac, gl, intent, env);
  return detail::sample(f, s);
}

/// The sample of a state on a path (bank, next waypoint and the route's flags included).
/// @param ac the aircraft model
/// @param gl the global parameters
/// @param s the state
/// @param intent the flight's intent
/// @param env the flight's environment
/// @param path the path flown (nullptr: none)
/// @return the sample of the state
inline Sample sample_of(const AircraftModel& ac, const Globals& gl, const State& s, const Intent& intent,
                        const FlightEnvironment& env, const Path* path) noexcept {
  detail::Flight f(ac, gl, intent, env, path);
  return detail::sample(f, s);
}

/// Predict a whole flight: climb from the departure field, cruise, descent to the destination field,
/// on a fixed step dt [s]. The top of descent is solved (unless the intent gives it) so that the
/// landing point is within 0.1 NM of intent.distance_m. A distance too short for the climb to the
/// cruise level and the descent is flown at the highest flight level that fits (Intent::short_distance
/// = ShortDistance::Adapt: Prediction::level_lowered, kFlagLevelLoweredForDistance, the note; with
/// ShortDistance::Throw a DistanceTooShortError). Throws PredictionError with the reason if no
/// complete profile exists (e.g. the distance is too short even for the lowest level, the fuel
/// runs out, a headwind stops the aircraft) and std::invalid_argument for bad input (check_flight()).
/// @param ac the aircraft model
/// @param gl the global parameters
/// @param intent the flight's intent: distance [m] > 0, cruise level, take-off mass, speed overrides
/// @param env the flight's environment: atmosphere, wind, field elevations [m]
/// @param dt the time step [s], > 0 and finite (e.g. 1 s)
/// @return the profile's samples, top of climb and descent, totals per phase
/// @throws std::invalid_argument for inputs outside their domain (check_flight()), and for a
///         weather field (it needs a route: predict() of route_prediction.hpp)
/// @throws PredictionError when no complete profile exists
inline Prediction predict(const AircraftModel& ac, const Globals& gl, const Intent& intent,
                          const FlightEnvironment& env = {}, double dt = 1.0) {
  check_flight(ac, intent, env, dt);
  if (env.weather)
    throw std::invalid_argument("badatp::predict: a weather field needs a route (it is read at the flight's position): "
                                "predict on a flight plan or a Route");
  detail::Flight f(ac, gl, intent, env);
  return detail::predict_flight_fitting(f, dt);
}

}  // namespace badatp
