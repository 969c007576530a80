/// @file
/// @brief A flight set up once: what a caller asks for (a distance or a flight plan, and what it
/// overrides, in the units callers give them) turned into what the predictor flies (Intent,
/// FlightEnvironment and the plan with the overrides applied), with the one default of the take-off
/// mass and the one set of range checks. The tools, the Python package, the ensemble batch and the
/// prediction from an observed state all set their flights up here.
#pragma once

#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include "badatp/flight/inputs.hpp"
#include "badatp/lateral/flight_plan.hpp"
#include "badatp/model/aircraft.hpp"
#include "badatp/model/envelope.hpp"

namespace badatp {

/// A request that cannot be flown: names the field of the FlightRequest at fault (`distance_nm`,
/// `cruise_fl`, `mass_kg`, `isa_dev_K`, `tailwind`, `wind`, `weather`, `departure_time_s`); what()
/// is a sentence that starts with the field's name and gives the value and the allowed range.
class FlightSetupError : public std::invalid_argument {
 public:
  /// The error of `field`, described by `message` (which starts with the field's name).
  /// @param field the FlightRequest member at fault
  /// @param message what is wrong with it
  FlightSetupError(std::string field, const std::string& message)
      : std::invalid_argument(message), field_(std::move(field)) {}
  /// @return the FlightRequest member at fault
  const std::string& field() const noexcept { return field_; }

 private:
  std::string field_;
};

/// A flight as a caller asks for it, in the units callers give (the names say them). NaN (or an
/// empty optional) means "not given".
struct FlightRequest {
  const FlightPlan* plan = nullptr;  ///< on a route: its plan (its level, mass, ΔT and wind unless given here); referenced
  double distance_nm = NAN;  ///< without a plan: the ground distance [NM], > 0
  double cruise_fl = NAN;    ///< cruise flight level; NaN: the plan's, else the highest reachable; ≤ 0: the highest reachable (not with a plan)
  double mass_kg = NAN;      ///< take-off mass [kg] in [m_min, m_max]; NaN: the plan's, else m_ref
  double isa_dev_K = NAN;    ///< ΔT_ISA [K], finite; NaN: the plan's, else 0
  WindProfile tailwind{};    ///< without a plan: the along-track wind (empty: none)
  std::optional<UniformWind> wind;  ///< on a plan: a wind from a direction (none: the plan's)
  std::optional<AtmosphereModel> model;  ///< none: PressureAltitude with a weather field, else Bada37
  const WeatherField* weather = nullptr;  ///< on a plan: a weather field (referenced)
  double departure_time_s = NAN;  ///< with a weather field: the take-off time on its clock [s since 1970]
  bool reduced_power = true;      ///< reduced climb power (3.8)
  bool expedited_descent = false; ///< drag × C_des,exp in descent (5.4)
  ShortDistance short_distance = ShortDistance::Adapt;  ///< a distance too short for the level (Intent::short_distance)
  SampleOutput samples = SampleOutput::EveryStep;  ///< the samples the prediction keeps (Intent::samples)
  /// @var climb_speeds
  /// APF speed overrides of the climb (section 4).
  /// @var cruise_speeds
  /// APF speed overrides of the cruise.
  /// @var descent_speeds
  /// APF speed overrides of the descent.
  SpeedOverride climb_speeds{}, cruise_speeds{}, descent_speeds{};
};

/// What the predictor flies: the intent and environment, and on a route the plan with the request's
/// overrides applied (its mass, level, ΔT and wind are those of the intent and environment).
struct FlightSetup {
  Intent intent;                   ///< distance (without a plan), cruise level, take-off mass, power, speeds
  FlightEnvironment env;           ///< atmosphere, winds, weather, field elevations
  std::optional<FlightPlan> plan;  ///< the plan flown (none: a distance)
};

namespace detail {

/// The request's value where given, else the fallback.
inline double given_or(double v, double fallback) noexcept { return std::isnan(v) ? fallback : v; }

/// The checks of a request that do not depend on the model.
inline void check_request(const FlightRequest& r) {
  auto fail = [](const char* field, const std::string& why) { throw FlightSetupError(field, field + why); };
  const auto num = number_text;
  if (r.plan && !std::isnan(r.distance_nm)) fail("distance_nm", ": not with a flight plan (its route gives the distance)");
  if (!r.plan && std::isnan(r.distance_nm)) fail("distance_nm", ": the ground distance [NM] is needed without a flight plan");
  if (!r.plan && !(r.distance_nm > 0 && std::isfinite(r.distance_nm)))
    fail("distance_nm", " must be positive and finite, got " + num(r.distance_nm));
  if (std::isinf(r.cruise_fl)) fail("cruise_fl", " must be finite");
  if (r.plan && !std::isnan(r.cruise_fl) && !(r.cruise_fl > 0))
    fail("cruise_fl", ": a flight plan needs a positive cruise flight level, got " + num(r.cruise_fl));
  if (std::isinf(r.isa_dev_K)) fail("isa_dev_K", " must be finite");
  if (r.plan && !r.tailwind.h_m.empty())
    fail("tailwind", ": not with a flight plan: give a wind from a direction (the route has a track)");
  if (!r.plan && r.wind) fail("wind", ": a wind from a direction needs a flight plan (a flight over a distance has no track)");
  if (r.wind && !(r.wind->from_deg >= 0 && r.wind->from_deg <= 360))
    fail("wind", ": the direction must be within 0 ... 360 deg, got " + num(r.wind->from_deg));
  if (r.wind && !(r.wind->speed_mps >= 0 && std::isfinite(r.wind->speed_mps)))
    fail("wind", ": the speed must be finite and >= 0 [m/s], got " + num(r.wind->speed_mps));
  if (r.weather && !r.plan) fail("weather", ": a weather field needs a flight plan (it is read at the flight's position)");
  if (r.weather && !std::isfinite(r.departure_time_s)) fail("departure_time_s", ": a weather field needs a finite take-off time");
}

}  // namespace detail

/// Set a flight up: the request checked (FlightSetupError naming the field, the value and the
/// allowed range), the plan's values where the request gives none, the take-off mass defaulted to
/// m_ref once, the atmosphere model defaulted (PressureAltitude in a weather field, else Bada37).
/// @param ac the aircraft model
/// @param r the request
/// @return the intent, environment and plan the predictor flies
/// @throws FlightSetupError for a request that cannot be flown
inline FlightSetup setup_flight(const AircraftModel& ac, const FlightRequest& r) {
  detail::check_request(r);
  FlightSetup s;
  Intent& in = s.intent;
  FlightEnvironment& env = s.env;
  in.reduced_power = r.reduced_power;
  in.expedited_descent = r.expedited_descent;
  in.short_distance = r.short_distance;
  in.samples = r.samples;
  in.climb_speeds = r.climb_speeds, in.cruise_speeds = r.cruise_speeds, in.descent_speeds = r.descent_speeds;
  env.atmosphere.model = r.model ? *r.model : r.weather ? AtmosphereModel::PressureAltitude : AtmosphereModel::Bada37;
  const double plan_mass = r.plan && r.plan->mass_kg > 0 ? r.plan->mass_kg : reference_mass_kg(ac);
  in.takeoff_mass_kg = detail::given_or(r.mass_kg, plan_mass);
  if (const std::string e = mass_range_error(ac, in.takeoff_mass_kg); !e.empty()) throw FlightSetupError("mass_kg", "mass_kg: " + e);
  if (r.plan) {
    FlightPlan& p = s.plan.emplace(*r.plan);
    if (!std::isnan(r.cruise_fl)) p.cruise_h_m = units::fl_to_m(r.cruise_fl);
    p.mass_kg = in.takeoff_mass_kg;
    p.isa_dev_K = detail::given_or(r.isa_dev_K, p.isa_dev_K);
    if (r.wind) p.wind = r.wind;
    in.cruise_h_m = p.cruise_h_m;
    env.h_departure_m = p.departure.elevation_m;
    env.h_destination_m = p.destination.elevation_m;
    env.atmosphere.dT_isa_K = p.isa_dev_K;
    if (p.wind) env.wind_vectors = WindVectorProfile::constant(WindVector::from(p.wind->from_deg, p.wind->speed_mps));
    env.weather = r.weather;
    if (r.weather) env.departure_time_s = r.departure_time_s;
  } else {
    in.distance_m = r.distance_nm * units::nm;
    in.cruise_h_m = r.cruise_fl > 0 ? units::fl_to_m(r.cruise_fl) : -1.0;
    env.atmosphere.dT_isa_K = detail::given_or(r.isa_dev_K, 0.0);
    env.wind = r.tailwind;
  }
  return s;
}

}  // namespace badatp
