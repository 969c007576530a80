// Internal: the flight's context, what a flight fixes before it is flown (the model's coefficients
// in the flight's atmosphere, the schedules of its three phases, its facts, its path), computed
// once and never changed while it is flown.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>

#include "badatp/flight/detail/rhs.hpp"
#include "badatp/flight/inputs.hpp"
#include "badatp/flight/state.hpp"
#include "badatp/lateral/path.hpp"

namespace badatp::detail {

/// What a flight fixes, computed once: the model's coefficients in the flight's atmosphere, the
/// schedules of its three phases, its facts, and its path when it flies a route. Refers to the
/// model, globals, intent, environment and path. In a weather field (on a route) the coefficients
/// that depend on ΔT_ISA and the crossovers are those of the local ΔT_ISA at each evaluation
/// (air_along_path.hpp); this context keeps the flight's own.
struct Context {
  Context(const AircraftModel& a, const Globals& g, const Intent& i, const FlightEnvironment& e,
          const Path* p = nullptr) noexcept
      : ac(&a), gl(&g), intent(&i), env(&e), path(p && !p->segments().empty() ? p : nullptr), engine(a.opf.engine),
        k(generic::coefficients(a, g, e.atmosphere, i.reduced_power, i.expedited_descent)),
        flight{e.h_departure_m, e.h_destination_m, i.cruise_h_m, i.reduced_power ? 1.0 : 0.0, e.h_destination_m},
        x(schedule_crossovers(a, e.atmosphere, i.climb_speeds, i.cruise_speeds, i.descent_speeds)),
        schedule{speed_schedule(a, g, Phase::Climb, x.climb_m, e.h_departure_m, i.climb_speeds),
                 speed_schedule(a, g, Phase::Cruise, x.cruise_m, 0.0, i.cruise_speeds),
                 speed_schedule(a, g, Phase::Descent, x.descent_m, e.h_destination_m, i.descent_speeds)},
        delta_trans{schedule_crossover_ratio(a, Phase::Climb, i.climb_speeds),
                    schedule_crossover_ratio(a, Phase::Cruise, i.cruise_speeds),
                    schedule_crossover_ratio(a, Phase::Descent, i.descent_speeds)},
        weather(path ? e.weather : nullptr) {
    for (std::size_t ph = 0; ph < 3; ++ph) theta_trans[ph] = generic::crossover_theta(delta_trans[ph]);
  }
  const AircraftModel* ac;
  const Globals* gl;
  const Intent* intent;
  const FlightEnvironment* env;
  const Path* path;                 ///< the route's path (nullptr: a distance is flown)
  EngineType engine;
  generic::Coefficients<double> k;  ///< the coefficients of the flight (constant over it)
  FlightFacts<double> flight;
  Crossovers x;                     ///< crossover altitudes of the three schedules
  std::array<SpeedSchedule, 3> schedule;  ///< climb, cruise, descent
  std::array<double, 3> delta_trans;      ///< crossover pressure ratios of the three schedules (ΔT-independent)
  const WeatherField* weather;            ///< the weather field (on a route only), or nullptr
  std::array<double, 3> theta_trans{};    ///< θ of the crossovers (pressure_theta(); ΔT-independent)
  static std::size_t index_of(Phase p) noexcept { return p == Phase::Climb ? 0 : p == Phase::Cruise ? 1 : 2; }
  const SpeedSchedule& schedule_of(Phase p) const noexcept { return schedule[index_of(p)]; }
};

/// The path segment of a state (−1 without a route).
inline int segment_of(const Context& c, const State& s) noexcept { return c.path ? c.path->segment_of(s.dist_m) : -1; }

}  // namespace badatp::detail
