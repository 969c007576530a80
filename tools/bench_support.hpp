// Timing, the fleet traffic and the flights of badatp-bench (benchmark.cpp), badatp-bench-native
// (bench_native.cpp, the same measurements compiled with -march=native) and badatp-instructions
// (instruction_counts.cpp, the same work counted in instructions).
#pragma once

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <random>
#include <tuple>
#include <vector>

#include "badatp/arrays.hpp"
#include "badatp/air/weather.hpp"
#include "badatp/lateral/route_prediction.hpp"
#include "badatp/loader/flight_plan_reader.hpp"

namespace badatp::tools {

// The timing method of both sides (tools/bench_pybada.py's measure() is the same, and gets the same
// budget and sample counts on its command line): one warm-up call; the calls per sample calibrated on
// >= 20 ms of calls so that a sample lasts >= kSampleTarget_s; samples until the budget has passed and
// at least `min_samples` were taken; the median per call (mean of the middle two for an even count).
inline volatile double g_sink = 0;  // keeps results alive
inline constexpr double kSampleTarget_s = 0.005;
inline constexpr long kMinSamples = 5, kMinSamplesMission = 3;
inline constexpr std::size_t kMaxSamples = 100000;

struct Timing {
  double median_s = 0, min_s = 0;
  long samples = 0, calls = 0;
};

/// The calls of f() per sample of measure(): one warm-up call, then calibrated on >= 20 ms of calls
/// so that a sample lasts >= kSampleTarget_s.
template <class F>
long calibrated_reps(F&& f) {
  using clk = std::chrono::steady_clock;
  const auto since = [](clk::time_point t0) { return std::chrono::duration<double>(clk::now() - t0).count(); };
  auto t0 = clk::now();
  f();  // warm-up
  if (since(t0) >= kSampleTarget_s) return 1;
  long k = 1;
  double dt = 0;
  for (;; k *= 2) {
    t0 = clk::now();
    for (long i = 0; i < k; ++i) f();
    if ((dt = since(t0)) >= 0.02) break;
  }
  return std::max(1L, static_cast<long>(std::ceil(kSampleTarget_s / (dt / static_cast<double>(k)))));
}

/// The median of `v` (mean of the middle two for an even count); sorts it.
inline double median_of(std::vector<double>& v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n == 0 ? 0.0 : n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/// Timing of `reps` calls of f(), per call of the measured work (`calls` per call of f()).
template <class F>
double sample_per_call(F&& f, long reps, long calls) {
  using clk = std::chrono::steady_clock;
  const auto t0 = clk::now();
  for (long i = 0; i < reps; ++i) f();
  return std::chrono::duration<double>(clk::now() - t0).count() / static_cast<double>(reps * calls);
}

/// Per-call timing of f(), which performs `calls` calls of the measured work, within `budget_s`.
template <class F>
Timing measure(F&& f, long calls, double budget_s, long min_samples = kMinSamples) {
  using clk = std::chrono::steady_clock;
  const long reps = calibrated_reps(f);
  std::vector<double> per_call;
  const auto start = clk::now();
  do {
    per_call.push_back(sample_per_call(f, reps, calls));
  } while (per_call.size() < kMaxSamples && (static_cast<long>(per_call.size()) < min_samples ||
                                             std::chrono::duration<double>(clk::now() - start).count() < budget_s));
  Timing t;
  t.samples = static_cast<long>(per_call.size());
  t.calls = t.samples * reps * calls;
  t.min_s = *std::min_element(per_call.begin(), per_call.end());
  t.median_s = median_of(per_call);
  return t;
}

/// Two works timed in alternating samples (a, b, a, b, ...; each sample calibrated as measure()'s,
/// one call of fa() or fb() per call of the work) within `budget_s` for the two: a shared machine's
/// load, which moves between the rows of a sequential run, enters both alike. `ratio` is the median
/// of the ratios of each pair's per-call times (a/b), `a` and `b` the two timings.
struct Paired {
  Timing a, b;
  double ratio = 0;
};
template <class FA, class FB>
Paired measure_paired(FA&& fa, FB&& fb, double budget_s, long min_samples = kMinSamples) {
  using clk = std::chrono::steady_clock;
  const long ra = calibrated_reps(fa), rb = calibrated_reps(fb);
  std::vector<double> ta, tb, ratio;
  const auto start = clk::now();
  do {
    ta.push_back(sample_per_call(fa, ra, 1));
    tb.push_back(sample_per_call(fb, rb, 1));
    ratio.push_back(ta.back() / tb.back());
  } while (ta.size() < kMaxSamples && (static_cast<long>(ta.size()) < min_samples ||
                                       std::chrono::duration<double>(clk::now() - start).count() < budget_s));
  Paired p;
  p.a.samples = p.b.samples = static_cast<long>(ta.size());
  p.a.calls = p.a.samples * ra;
  p.b.calls = p.b.samples * rb;
  p.a.min_s = *std::min_element(ta.begin(), ta.end());
  p.b.min_s = *std::min_element(tb.begin(), tb.end());
  p.a.median_s = median_of(ta);
  p.b.median_s = median_of(tb);
  p.ratio = median_of(ratio);
  return p;
}

/// Figures of a fleet step: its per-aircraft-step timing, the shares of the aircraft-steps the
/// vectorised kernel and the level step took, and the memory per aircraft.
struct FleetFigures {
  Timing step;
  double vectorised = 0, level = 0, bytes = 0;
};

/// The benchmark's traffic for a fleet of policy Num: N/60 departures a minute for an hour (all the
/// given models, FL200–FL340 or FL90 for a piston, 400 NM flights), each minute stepped at 1 s, so
/// that the fleet then mixes climbs, cruises, descents and approaches as a sector's traffic does.
/// The fleet references the intents and the environment: a Traffic stays where it was built.
template <class Num>
struct Traffic {
  FlightEnvironment env;
  std::vector<Intent> intents;
  BasicFleet<Num> fleet;
  Traffic(const std::vector<AircraftModel>& models, const Globals& gl, int n)
      : intents(static_cast<std::size_t>(n)), fleet(static_cast<std::size_t>(n)) {
    std::mt19937 rng(7);
    for (int minute = 0, added = 0; minute < 60; ++minute) {
      for (const int until = n * (minute + 1) / 60; added < until; ++added) {
        const auto& ac = models[rng() % models.size()];
        Intent& in = intents[static_cast<std::size_t>(added)];
        in.cruise_h_m = units::fl_to_m(ac.opf.engine == EngineType::Piston ? 90 : 200 + 20.0 * static_cast<double>(rng() % 8));
        in.distance_m = 400 * units::nm;
        fleet.add(ac, gl, in, env, initial_state(ac, gl, in, env, 300 * units::nm));
      }
      for (int k = 0; k < 60; ++k) fleet.step(1.0);
    }
  }
  Traffic(const Traffic&) = delete;
  Traffic& operator=(const Traffic&) = delete;
};

/// One fleet step of N mixed aircraft (the given models, Traffic), per aircraft-step, with the fleet
/// of policy Num.
template <class Num>
FleetFigures fleet_traffic(const std::vector<AircraftModel>& models, const Globals& gl, int n, double budget) {
  Traffic<Num> traffic(models, gl, n);
  BasicFleet<Num>& fleet = traffic.fleet;
  FleetFigures r;
  const auto before = fleet.stats();
  r.step = measure([&] { fleet.step(1.0); }, n, budget, kMinSamplesMission);
  const auto after = fleet.stats();
  const double all = static_cast<double>(after.vectorised - before.vectorised + after.scalar - before.scalar +
                                         after.level - before.level);
  r.vectorised = static_cast<double>(after.vectorised - before.vectorised) / all;
  r.level = static_cast<double>(after.level - before.level) / all;
  // Per aircraft: the state arrays (8 doubles, 2 ints, 1 flag word) and what the fleet keeps beside them.
  r.bytes = static_cast<double>(8 * sizeof(double) + 2 * sizeof(int) + sizeof(std::uint32_t) +
                                BasicFleet<Num>::bytes_per_aircraft());
  return r;
}

/// The intent of row 4's J2M flight: FL350, no reduced power (as pyBADA's TCL mission), the total
/// distance set (three corrections) so that the cruise is 300 NM.
inline Intent mission_intent(const AircraftModel& j2m, const Globals& gl) {
  Intent in;
  in.cruise_h_m = units::fl_to_m(350);
  in.reduced_power = false;
  in.distance_m = 600 * units::nm;
  Prediction p0 = predict(j2m, gl, in);
  in.distance_m = p0.climb.distance_m + 300 * units::nm + p0.descent.distance_m;
  for (int it = 0; it < 3; ++it) {
    p0 = predict(j2m, gl, in);
    in.distance_m += 300 * units::nm - p0.cruise.distance_m;
  }
  return in;
}

/// The flight plan of row 4's route flights: data/flight_plans/a306-route.json (10 waypoints) under
/// `source_dir`, flown by J2M at its reference mass.
inline FlightPlan j2m_route_plan(const std::filesystem::path& source_dir) {
  FlightPlan plan = read_flight_plan(source_dir / "data/flight_plans/a306-route.json").plan;
  plan.aircraft = "J2M";
  plan.mass_kg = -1;
  return plan;
}

/// The weather of row group 7: a GFS-like grid over Europe (0.25°, 35 … 65°N, 15°W … 25°E), its 31
/// isobaric levels 1000 … 50 hPa [Pa] and its two times 6 h apart.
struct WeatherGrid {
  double t0 = utc_seconds(2026, 12, 16);
  GriddedWeather::Grid grid{65.0, -0.25, 121, -15.0, 0.25, 161};
  std::vector<double> levels;

  WeatherGrid() {
    for (double l : {1000, 975, 950, 925, 900, 850, 800, 750, 700, 650, 600, 550, 500, 450, 400, 350, 300, 250, 200,
                     150, 100, 70, 50, 40, 30, 20, 15, 10, 7, 5, 3})
      levels.push_back(l * 100.0);
  }

  /// A field on this grid whose (u, v, T) at every point of every level and time are
  /// uvt(t, pa, lat, lon, h, T_isa), h the level's ISA pressure altitude and T_isa its ISA temperature.
  template <class UVT>
  GriddedWeather field(UVT&& uvt) const {
    GriddedWeather f(grid, levels, {t0, t0 + 6 * 3600.0});
    const std::size_t n = static_cast<std::size_t>(grid.n_lat * grid.n_lon);
    std::vector<double> u(n), v(n), T(n);
    for (double t : f.times_s())
      for (double pa : levels) {
        const double h = isa_pressure_altitude_m(pa);
        const double T_isa = atmosphere(h, {}).T;
        for (int j = 0; j < grid.n_lat; ++j)
          for (int i = 0; i < grid.n_lon; ++i) {
            const double lat = grid.lat_first_deg + j * grid.lat_step_deg, lon = grid.lon_first_deg + i * grid.lon_step_deg;
            const std::size_t k = static_cast<std::size_t>(j * grid.n_lon + i);
            std::tie(u[k], v[k], T[k]) = uvt(t, pa, lat, lon, h, T_isa);
          }
        f.set(t, pa, u.data(), v.data(), T.data());
      }
    return f;
  }
};

/// A jet at 250 hPa and ΔT varying with latitude and altitude.
inline GriddedWeather jet_field(const WeatherGrid& wg) {
  return wg.field([t0 = wg.t0](double t, double pa, double lat, double lon, double h, double T_isa) {
    return std::tuple{
        60.0 * std::exp(-std::pow((lat - 47.0) / 5.0, 2) - std::pow(std::log(pa / 25000.0) / 0.6, 2)) * (1 + (t - t0) / 86400.0),
        10.0 * std::sin(lon * units::deg * 6.0), T_isa + 8.0 - 0.3 * (lat - 35.0) + 0.0002 * h};
  });
}

/// Uniform wind and ΔT (270/30 m/s, ISA+5) as a field.
inline GriddedWeather uniform_field(const WeatherGrid& wg) {
  const WindVector w0 = WindVector::from(270.0, 30.0);
  return wg.field([w0](double, double, double, double, double, double T_isa) {
    return std::tuple{w0.east_mps, w0.north_mps, T_isa + 5.0};
  });
}

/// The route flights of row group 7 (j2m's on `plan`) in the atmosphere `model`: in uniform wind
/// and ΔT (270/30 m/s, ISA+5) given uniformly, in the same conditions as the field `flat`, and in
/// the field `jet`; each on its built route (the fields' flights take off at t0 + 1 h).
struct WeatherFlights {
  Intent in;
  FlightEnvironment env_uniform, env_flat, env_field;
  Route route_uniform, route_flat, route_field;

  WeatherFlights(const AircraftModel& ac, const Globals& gl, const FlightPlan& plan, const GriddedWeather& flat,
                 const GriddedWeather& jet, double t0, AtmosphereModel model)
      : route_uniform(set_up(plan, flat, jet, t0, model, ac, gl, env_uniform)),
        route_flat(build_route(ac, gl, plan, in, env_flat)),
        route_field(build_route(ac, gl, plan, in, env_field)) {}

 private:
  /// Sets in and the three environments; returns the uniform flight's route.
  Route set_up(const FlightPlan& plan, const GriddedWeather& flat, const GriddedWeather& jet, double t0,
               AtmosphereModel model, const AircraftModel& ac, const Globals& gl, FlightEnvironment& uniform_env) {
    FlightPlan uniform = plan;
    uniform.isa_dev_K = 5.0;
    uniform.wind = UniformWind{270.0, 30.0};
    FlightEnvironment base;
    base.atmosphere.model = model;
    apply_flight_plan(uniform, Intent{}, base, in, uniform_env);
    base.departure_time_s = t0 + 3600.0;
    base.weather = &flat;
    apply_flight_plan(plan, Intent{}, base, in, env_flat);
    base.weather = &jet;
    apply_flight_plan(plan, Intent{}, base, in, env_field);
    return build_route(ac, gl, uniform, in, uniform_env);
  }
};

/// The full climb point over 10,000 conditions in one batch of policy Num, per condition.
template <class Num>
Timing batch_points(const AircraftModel& ac, const Globals& gl, double budget) {
  PointBatch b;
  constexpr int kN = 10000;
  b.h_m.resize(kN);
  b.mass_kg.resize(kN);
  for (int i = 0; i < kN; ++i) {
    b.h_m[i] = units::ft_to_m(37000.0 * i / kN);
    b.mass_kg[i] = 40000.0 + 2.8 * i;
  }
  return measure([&] {
    point_performance_batch<Num>(ac, gl, Phase::Climb, b, {});
    g_sink = g_sink + b.rocd_mps[kN / 2];
  }, kN, budget);
}

}  // namespace badatp::tools
