/// @file
/// @brief Prediction from an observed airborne state: where radar or ADS-B says the aircraft is (its
/// pressure altitude, one airspeed, its vertical rate, its mass), what remains of its intent (a
/// FlightRequest: the cleared level, the remaining distance or the remaining flight plan), and the
/// predictor's flight from there (ahead to a horizon, or to the landing).
///
/// The phase comes from the state and the intent (FromStateOptions): at the cleared level within a
/// tolerance, cruise; below it, climb; above it, a descent to it; descending towards the destination,
/// the descent (or, cleared to a level above the field, a descent to that level, held until the top
/// of descent). The aircraft then joins its schedule from the observed speed with the accelerations and
/// energy shares of 3.1 and 5.2 (no jump in speed), and the rest is the predictor's flight: the top of
/// descent solved for the destination, the weather, the flags. Over a distance here; on a flight
/// plan's route in lateral/route_prediction.hpp.
#pragma once

#include <cmath>
#include <string>
#include <utility>

#include "badatp/flight/setup.hpp"
#include "badatp/flight/trajectory.hpp"

namespace badatp {

/// An observed airborne state (SI). Give one airspeed: TAS, else CAS, else Mach, else the ground
/// speed with its track and the wind (observed_tas()).
struct ObservedState {
  double t_s = 0.0;            ///< the observation's time [s]; the prediction's samples continue this clock
  double h_m = NAN;            ///< pressure altitude [m]
  double vtas = NAN;           ///< TAS [m/s] (NaN: not observed)
  double vcas = NAN;           ///< CAS [m/s] (NaN: not observed)
  double mach = NAN;           ///< Mach [-] (NaN: not observed)
  double ground_speed = NAN;   ///< ground speed [m/s], with track_deg and wind where no airspeed is observed
  double track_deg = NAN;      ///< true track [deg]
  WindVector wind{};           ///< the wind at the aircraft [m/s] (for the ground speed)
  double rocd_mps = 0.0;       ///< vertical rate [m/s], > 0 climbing (NaN: level)
  double mass_kg = NAN;        ///< mass [kg] (NaN: the request's mass, else m_ref)
  double lat_deg = NAN;        ///< latitude [deg] (to join a flight plan)
  double lon_deg = NAN;        ///< longitude [deg]
};

/// How the phase of an observed state is decided and where the prediction stops.
struct FromStateOptions {
  double level_tol_m = 300.0 * units::ft;  ///< within this of the cleared level: at the level (cruise)
  double level_vs_mps = 300.0 * units::fpm;  ///< vertical rates within ±this: level (the residual ROC of 3.5)
  double horizon_s = HUGE_VAL;  ///< predict this far ahead of the observation [s] (+inf: to the landing)
  double speed_tol = 0.10;      ///< a speed beyond [V_stall, V_MO/M_MO] by more than this fraction is an error
  double ceiling_tol_m = 500.0 * units::ft;  ///< an altitude above h_MO by more than this is an error
  double field_tol_m = 100.0 * units::ft;    ///< an altitude below the destination field by more than this is an error
  ShortDistance short_distance = ShortDistance::Adapt;  ///< a remaining distance too short for the profile
};

/// The TAS [m/s] of an observation and which quantity gave it.
struct ObservedAirspeed {
  double vtas = NAN;          ///< TAS [m/s]
  const char* source = "";    ///< "TAS", "CAS", "Mach", "groundspeed+wind" ("" when nothing gives one)
};

/// The TAS of an observation: TAS, else CAS (3.2-12), else Mach (3.2-17) in the atmosphere `env`,
/// else the ground speed along the track corrected for the wind (the air vector is the ground vector
/// less the wind).
/// @param x the observation
/// @param env temperature deviation ΔT_ISA [K] and atmosphere model
/// @return the TAS and its source (NaN and "" when the observation gives none)
inline ObservedAirspeed observed_tas(const ObservedState& x, const Environment& env) noexcept {
  const Air air = atmosphere(x.h_m, env);
  if (std::isfinite(x.vtas)) return {x.vtas, "TAS"};
  if (std::isfinite(x.vcas)) return {cas_to_tas(x.vcas, air), "CAS"};
  if (std::isfinite(x.mach)) return {mach_to_tas(x.mach, air), "Mach"};
  if (std::isfinite(x.ground_speed) && std::isfinite(x.track_deg)) {
    const double a = x.track_deg * units::deg;
    return {std::hypot(x.ground_speed * std::sin(a) - x.wind.east_mps, x.ground_speed * std::cos(a) - x.wind.north_mps),
            "groundspeed+wind"};
  }
  return {};
}

namespace detail {

/// The field of an observation and why it cannot be flown ("" when it can).
struct StateProblem {
  const char* field = "";
  std::string why;
};

/// The checks of an observed state against a model (see check_observed_state()).
inline StateProblem observed_state_problem(const AircraftModel& ac, const Globals& gl, const ObservedState& x,
                                           const FlightSetup& s, const FromStateOptions& r) {
  const auto ft = [](double m) { return number_text(std::round(units::m_to_ft(m))) + " ft"; };
  const auto kt = [](double v) { return number_text(std::round(units::mps_to_kt(v) * 10) / 10) + " kt"; };
  if (!std::isfinite(x.t_s)) return {"t_s", "must be finite"};
  if (!std::isfinite(x.h_m)) return {"h_m", "the pressure altitude must be finite"};
  const double h_mo = units::ft_to_m(ac.opf.h_mo_ft);
  if (x.h_m > h_mo + r.ceiling_tol_m)
    return {"h_m", ft(x.h_m) + " is above the ceiling h_MO = " + ft(h_mo) + " of " + ac.opf.actype + " (by more than " +
                       ft(r.ceiling_tol_m) + ")"};
  if (x.h_m < s.env.h_destination_m - r.field_tol_m)
    return {"h_m", ft(x.h_m) + " is below the destination field " + ft(s.env.h_destination_m) + " (by more than " +
                       ft(r.field_tol_m) + ")"};
  if (std::isinf(x.rocd_mps)) return {"rocd_mps", "the vertical rate must be finite"};
  if (const std::string e = mass_range_error(ac, s.intent.takeoff_mass_kg); !e.empty()) return {"mass_kg", e};
  const ObservedAirspeed v = observed_tas(x, s.env.atmosphere);
  if (!(v.vtas > 0))
    return {"vtas", "no airspeed: give a TAS, CAS or Mach, or a ground speed with its track (and the wind)"};
  const Air air = atmosphere(x.h_m, s.env.atmosphere);
  const double cas = tas_to_cas(v.vtas, air), mach = tas_to_mach(v.vtas, air);
  const double lo = mass_corrected_speed(units::kt_to_mps(ac.opf.aero(AeroConfigIndex::LD).vstall_kt),
                                         s.intent.takeoff_mass_kg, reference_mass_kg(ac));
  const double vmo = units::kt_to_mps(ac.opf.vmo_kt);
  if (cas < lo * (1 - r.speed_tol) || cas > vmo * (1 + r.speed_tol) || mach > ac.opf.mmo * (1 + r.speed_tol))
    return {v.source == std::string("TAS") ? "vtas" : v.source == std::string("CAS") ? "vcas" : v.source == std::string("Mach") ? "mach" : "ground_speed",
            "CAS " + kt(cas) + " (M" + number_text(std::round(mach * 1000) / 1000) + ", from the " + v.source +
                ") is outside [V_stall,LD, V_MO] = [" + kt(lo) + ", " + kt(vmo) + "] and M_MO " +
                number_text(ac.opf.mmo) + " of " + ac.opf.actype + " by more than " +
                number_text(r.speed_tol * 100) + " %"};
  (void)gl;
  return {};
}

/// The phase of an observed state and where a descent of it ends (the rules of FromStateOptions;
/// `cleared_m` < 0: no cleared level; `destination`: the remaining distance is known).
struct ObservedPhase {
  Phase phase = Phase::Cruise;
  bool to_level = false;  ///< a descent to the cleared level (held until the top of descent)
};

inline ObservedPhase observed_phase(double h, double rocd, double cleared_m, bool destination, double h_dest,
                                    const FromStateOptions& r) noexcept {
  const bool climbing = rocd > r.level_vs_mps, descending = rocd < -r.level_vs_mps;
  const bool has_level = cleared_m >= 0;
  const bool level_above_field = has_level && cleared_m > h_dest + r.level_tol_m;
  if (descending && destination) {  // towards the destination, or to a cleared level on the way
    return {Phase::Descent, level_above_field && cleared_m < h - r.level_tol_m};
  }
  if (has_level) {
    if (std::fabs(h - cleared_m) <= r.level_tol_m) return {Phase::Cruise, false};
    if (h < cleared_m) return {Phase::Climb, false};
    return {Phase::Descent, level_above_field || !destination};
  }
  if (climbing) return {Phase::Climb, false};
  if (descending) return {Phase::Descent, false};
  return {Phase::Cruise, false};
}

}  // namespace detail

/// Check an observed state against a model and its set-up flight: a finite time, altitude and vertical
/// rate, an altitude at most h_MO and not below the destination field (by more than the rules'
/// tolerances), a mass in [m_min, m_max], an airspeed (observed_tas()) whose CAS lies within
/// [V_stall,LD, V_MO] and whose Mach is below M_MO (within the rules' speed tolerance).
/// @param ac the aircraft model
/// @param gl the global parameters
/// @param x the observation
/// @param s the flight set up (setup_flight(); its mass is the state's)
/// @param r the tolerances
/// @throws FlightSetupError naming the ObservedState field, the value and the allowed range
inline void check_observed_state(const AircraftModel& ac, const Globals& gl, const ObservedState& x, const FlightSetup& s,
                                 const FromStateOptions& r = {}) {
  const detail::StateProblem p = detail::observed_state_problem(ac, gl, x, s, r);
  if (!p.why.empty()) throw FlightSetupError(p.field, std::string(p.field) + ": " + p.why);
}

/// The integrator's state of an observation (check_observed_state() first): time, altitude, the
/// observed TAS, the mass, the phase of the rules with its configuration (3.5 (b)) and its top of
/// descent (solved later: +inf; descending to the destination: here, 0), at distance 0 of what remains.
/// @param ac the aircraft model
/// @param gl the global parameters
/// @param x the observation
/// @param s the flight set up (its intent's cruise level is the cleared level; its distance the remaining one)
/// @param destination whether the remaining distance is known (else the flight holds its level)
/// @param r the phase rules
/// @return the state
inline State airborne_state(const AircraftModel& ac, const Globals& gl, const ObservedState& x, const FlightSetup& s,
                            bool destination, const FromStateOptions& r = {}) {
  State st;
  st.t_s = x.t_s;
  st.h_m = x.h_m;
  st.vtas = observed_tas(x, s.env.atmosphere).vtas;
  st.mass_kg = s.intent.takeoff_mass_kg;
  st.lat_deg = x.lat_deg, st.lon_deg = x.lon_deg, st.track_deg = x.track_deg;
  const double rocd = std::isnan(x.rocd_mps) ? 0.0 : x.rocd_mps;
  const detail::ObservedPhase p =
      detail::observed_phase(x.h_m, rocd, s.intent.cruise_h_m, destination, s.env.h_destination_m, r);
  st.phase = p.phase;
  st.cruise_h_m = x.h_m;
  st.tod_m = p.phase == Phase::Descent && !p.to_level ? 0.0 : HUGE_VAL;
  const Air air = atmosphere(x.h_m, s.env.atmosphere);
  if (p.phase == Phase::Climb) st.config = climb_configuration(x.h_m - s.env.h_departure_m, gl);
  else if (p.phase == Phase::Descent)
    st.config = descent_configuration(x.h_m - s.env.h_destination_m, tas_to_cas(st.vtas, air), st.mass_kg, ac.opf, gl);
  else st.config = Configuration::CR;
  return st;
}

namespace detail {

/// The flight set up for a prediction from an observation: the request's (the observation's mass
/// over the request's), a cruise at the observed altitude where no level is cleared, and without a
/// destination (no distance, no plan) a distance the horizon cannot reach with the top of descent at
/// infinity (the flight holds its level).
inline FlightSetup observed_setup(const AircraftModel& ac, const ObservedState& x, FlightRequest rq,
                                  const FromStateOptions& r, bool& destination) {
  destination = rq.plan || !std::isnan(rq.distance_nm);
  if (!std::isnan(x.mass_kg)) rq.mass_kg = x.mass_kg;
  if (!destination) {
    if (!std::isfinite(r.horizon_s))
      throw FlightSetupError("distance_nm", "distance_nm: without a destination (no distance, no flight plan) a "
                                            "prediction from a state needs a finite horizon");
    rq.distance_nm = (r.horizon_s + 3600.0) * 600.0 / units::nm;  // farther than the horizon reaches
  }
  if (std::isfinite(rq.departure_time_s)) rq.departure_time_s -= x.t_s;  // the field's clock at the state's t_s = 0
  FlightSetup s = setup_flight(ac, rq);
  if (!destination) s.intent.tod_distance_m = HUGE_VAL;
  return s;
}

/// How a prediction from a state is flown: as observed, levelled off at the observed altitude (the
/// cleared level replaced by it), or descending to the destination from the state.
enum class FromStateAttempt { AsObserved, LevelOff, DescendNow };

/// The request of an attempt: levelling off, the cleared level is the observed altitude.
inline FlightRequest attempt_request(FlightRequest rq, const ObservedState& x, FromStateAttempt a) {
  if (a == FromStateAttempt::LevelOff) rq.cruise_fl = units::m_to_ft(x.h_m) / 100.0;
  return rq;
}

/// The state of an attempt: descending from the state, it is the descent to the destination (its top
/// of descent here, no level held on the way) in its configuration of 3.5 (b).
inline void apply_attempt(const AircraftModel& ac, const Globals& gl, const FlightSetup& s, FromStateAttempt a, State& st) {
  if (a != FromStateAttempt::DescendNow || (st.phase == Phase::Descent && st.tod_m == 0.0)) return;
  st.phase = Phase::Descent;
  st.tod_m = 0.0;
  const double cas = tas_to_cas(st.vtas, atmosphere(st.h_m, s.env.atmosphere));
  st.config = descent_configuration(st.h_m - s.env.h_destination_m, cas, st.mass_kg, ac.opf, gl);
}

/// Add a clause to a prediction's note.
inline void add_note(Prediction& p, const std::string& what) { p.note += (p.note.empty() ? "" : "; ") + what; }

/// A prediction from a state with the fallbacks of FromStateOptions::short_distance. `fly(rq, attempt,
/// phase)` flies the request's attempt from the state, `phase` receiving the observed phase;
/// `prediction_of` gives the Prediction of its result. A landing beyond or before the destination
/// (by more than kLandingTol) is noted.
template <class Fly, class Of>
auto with_short_distance(const ObservedState& x, const FlightRequest& rq, const FromStateOptions& r, Fly&& fly,
                         Of&& prediction_of) {
  Phase phase = Phase::Cruise;
  const bool destination = rq.plan || !std::isnan(rq.distance_nm);  // (else the distance is a made-up one)
  auto note_landing = [&](auto&& result) {  // (or before it: a descent observed far out)
    Prediction& p = prediction_of(result);
    const double miss = p.landing_error_m;
    if (destination && !p.samples.empty() && p.samples.back().phase == Phase::Landed && std::fabs(miss) > kLandingTol)
      add_note(p, "lands " + number_text(std::round(std::fabs(miss) / units::nm * 10) / 10) +
                      (miss > 0 ? " NM beyond the destination (the remaining distance is shorter than the descent needs)"
                                : " NM before the destination (the descent from the state reaches the field first)"));
    return std::forward<decltype(result)>(result);
  };
  try {
    return note_landing(fly(rq, FromStateAttempt::AsObserved, phase));
  } catch (const DistanceTooShortError& e) {
    if (r.short_distance == ShortDistance::Throw) throw;
    const std::string why = "from the observed state, " + std::string(e.what());
    if (phase == Phase::Climb && x.h_m > 0.0) {  // (a level needs a positive flight level)
      try {
        auto level = fly(rq, FromStateAttempt::LevelOff, phase);
        add_note(prediction_of(level), why + ": levelled off at " + fl_text(x.h_m) + ", the observed altitude");
        return note_landing(std::move(level));
      } catch (const DistanceTooShortError&) {  // the descent from here alone is longer: descend now
      } catch (const std::invalid_argument&) {  // (FlightSetupError too) no level there, e.g. below a field
      }
    }
    auto now = fly(rq, FromStateAttempt::DescendNow, phase);
    add_note(prediction_of(now), why + ": descending from the observed state at " + fl_text(x.h_m));
    return note_landing(std::move(now));
  }
}

}  // namespace detail

/// Predict a flight over a distance from an observed airborne state: the flight set up from the
/// request (setup_flight(): the remaining distance, the cleared level as the cruise level, ΔT, winds,
/// speed overrides; the observation's mass), the state checked (check_observed_state()) and placed
/// in its phase (airborne_state()), then flown ahead to the rules' horizon or to the landing, the top
/// of descent solved so that it lands at the remaining distance. Without a distance the flight holds
/// its level after the climb (a finite horizon is needed). A remaining distance too short for that
/// profile is flown as the rules' short_distance says (a level-off at the observed altitude, else the
/// descent from the state, with a note). Samples continue the observation's clock.
/// @param ac the aircraft model
/// @param gl the global parameters
/// @param x the observation
/// @param rq what remains of the intent (distance_nm: the remaining distance, or NaN; cruise_fl: the
///        cleared level, or NaN; not a flight plan: see lateral/route_prediction.hpp)
/// @param dt the time step [s], > 0 and finite
/// @param r the phase rules and the horizon
/// @return the prediction from the state (climb, cruise and descent totals from it)
/// @throws FlightSetupError for a request or a state that cannot be flown (names the field)
/// @throws PredictionError when no profile exists; DistanceTooShortError for a remaining distance too
///         short for the profile only with ShortDistance::Throw (the default adapts: see ShortDistance)
inline Prediction predict_from_state(const AircraftModel& ac, const Globals& gl, const ObservedState& x,
                                     const FlightRequest& rq, double dt = 1.0, const FromStateOptions& r = {}) {
  if (rq.plan)
    throw FlightSetupError("plan", "plan: a flight plan is flown from a state by predict_from_state_on_route() of "
                                   "badatp/lateral/route_prediction.hpp");
  auto fly = [&](const FlightRequest& q, detail::FromStateAttempt a, Phase& phase) {
    bool destination = false;
    const FlightSetup s = detail::observed_setup(ac, x, detail::attempt_request(q, x, a), r, destination);
    check_observed_state(ac, gl, x, s, r);
    check_flight(ac, s.intent, s.env, dt);
    detail::Flight f(ac, gl, s.intent, s.env);
    State st = airborne_state(ac, gl, x, s, destination, r);
    if (a == detail::FromStateAttempt::AsObserved) phase = st.phase;
    detail::apply_attempt(ac, gl, s, a, st);
    if (destination && std::isfinite(r.horizon_s)) detail::check_level_fits(f, st, dt);  // (as without a horizon)
    return detail::continue_flight(f, st, dt, x.t_s + r.horizon_s);
  };
  return detail::with_short_distance(x, rq, r, fly, [](Prediction& p) -> Prediction& { return p; });
}

}  // namespace badatp
