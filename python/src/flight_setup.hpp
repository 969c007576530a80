// badatp._badatp: the arguments of a flight (Aircraft.predict, Fleet.add) turned into the core's
// Intent, FlightEnvironment, flight plan and weather field.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "badatp/flight/from_state.hpp"
#include "badatp/flight/inputs.hpp"
#include "badatp/flight/setup.hpp"
#include "badatp/flight/outputs.hpp"
#include "badatp/loader/flight_plan_reader.hpp"
#include "common.hpp"

namespace badatp::py {

/// The Python arguments of a flight, as given (None where not given).
struct FlightArgs {
  nb::handle cruise_fl, distance_nm, mass_kg, isa_dev_K, wind, flight_plan, weather, weather_time;
  nb::handle model;  ///< 'bada37', 'pressure-altitude', or None: pressure-altitude with weather, else bada37
  bool reduced_power = true, expedited_descent = false;
  nb::handle speeds = nb::handle();  ///< {'climb'|'cruise'|'descent': {'v1_kt', 'v2_kt', 'mach'}} or None
  ShortDistance short_distance = ShortDistance::Adapt;  ///< a distance too short for the level ('adapt' or 'raise')
};

/// A flight ready for the core: the core's set-up (setup_flight()) and what it refers to. The
/// set-up's env.weather points into `weather` (keep them together; the field does not move).
struct PyFlight {
  FlightSetup core;                      ///< the intent, environment and plan the core flies
  std::optional<LoadedFlightPlan> plan;  ///< the plan as read (its positions name the fields' places)
  bool plan_from_file = false;           ///< (the positions name lines of a file, not of a dict)
  std::shared_ptr<const LoadedWeather> weather;
  FlightRequest request;                 ///< the request (its plan and weather: request_of())
  /// The request with its plan and weather pointing into this object.
  /// @return the request
  FlightRequest request_of() const {
    FlightRequest r = request;
    r.plan = plan ? &plan->plan : nullptr;
    r.weather = weather ? &weather->field : nullptr;
    return r;
  }
};

/// The arguments converted into a FlightRequest (kept in the result, with the plan and the weather
/// it refers to), not yet set up. Needs the GIL.
PyFlight flight_request(const FlightArgs& a);

/// Convert the arguments into a FlightRequest and set the flight up with the core's setup_flight()
/// (ValueError with its message, TypeError for arguments of the wrong type, LoadError for a bad
/// flight plan or GRIB file). Needs the GIL.
PyFlight flight_setup(const AircraftModel& ac, const FlightArgs& a);

/// The samples of one or more predictions as NumPy columns, concatenated in order (the route's columns
/// too when `route`). Needs the GIL.
nb::dict sample_columns(const std::vector<const std::vector<Sample>*>& parts, bool route);

/// An observed airborne state from a dict with the keys of Aircraft.predict_from_state (h_m, t_s,
/// vtas_mps, vcas_mps, mach, ground_speed_mps, track_deg, wind_east_mps, wind_north_mps, rocd_mps,
/// lat_deg, lon_deg; TypeError/ValueError for others). Needs the GIL.
ObservedState observed_state_of(nb::handle state);

/// ShortDistance (Intent::short_distance, FromStateOptions::short_distance) of its Python name ('adapt' or
/// 'raise'; ValueError otherwise).
ShortDistance short_distance_of(const std::string& name);
/// Intent::samples from its Python name: 'every' or 'phase-ends' (ValueError otherwise).
SampleOutput sample_output_of(const std::string& name);

/// The samples and totals of a prediction as plain Python data (badatp._results.Prediction wraps it).
nb::dict prediction_dict(const Prediction& p, bool route);

/// f(), with a badatp::FlightPlanError turned into a PlanError that names where the field is written.
template <class F>
decltype(auto) with_plan_errors(const PyFlight& s, F&& f) {
  try {
    return f();
  } catch (const FlightPlanError& e) {
    PlanError p{e.what(), e.field(), "", 0, 0};
    if (s.plan) {
      p.file = s.plan->file;
      if (s.plan_from_file) {
        const TextPosition at = s.plan->position_of(e.field());
        p.line = at.line;
        p.column = at.column;
      }
    }
    throw p;
  }
}

}  // namespace badatp::py
