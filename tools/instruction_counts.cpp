// badatp-instructions: a fixed amount of one row's work of badatp-bench, for counting its machine
// instructions under valgrind's callgrind (tools/count-instructions.sh). Shared machines time the
// same code 1.3× apart within an hour; instruction counts do not move, so they decide between two
// versions of a change. The work runs inside badatp_counted(), the only function callgrind collects
// in (--collect-atstart=no --toggle-collect=badatp_counted): the set-up (loading the models, building
// the fleet's traffic or the route) is not counted. Prints the row, the units of work done (flights
// or aircraft-steps) and a hash of every number the work produced, so that two versions are also
// seen to give the same bits, or not.
#include <fmt/format.h>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <functional>
#include <memory>
#include <string>

#include "badatp/arrays.hpp"
#include "badatp/lateral/route_prediction.hpp"
#include "badatp/loader.hpp"
#include "bench_support.hpp"
#include "cli.hpp"
#include "tool_support.hpp"

using namespace badatp;

namespace {

/// FNV-1a over the bytes of doubles.
struct Hash {
  std::uint64_t h = 1469598103934665603ULL;
  void add(double v) {
    std::uint64_t b;
    std::memcpy(&b, &v, sizeof b);
    h = (h ^ b) * 1099511628211ULL;
  }
  void add(const Prediction& p) {
    for (const Sample& s : p.samples)
      for (double v : {s.t_s, s.dist_m, s.h_m, s.vtas, s.vcas, s.mass_kg, s.fuel_kg, s.thrust_N, s.drag_N, s.esf,
                       s.rocd_mps, s.lat_deg, s.lon_deg, static_cast<double>(s.flags), static_cast<double>(s.phase)})
        add(v);
    add(p.tod_dist_m);
  }
};

}  // namespace

/// The counted work: `repeat` calls of `work`. Not inlined (BADATP_NOINLINE, badatp/model/numeric.hpp),
/// with C linkage: callgrind's --toggle-collect names it.
extern "C" BADATP_NOINLINE void badatp_counted(const std::function<void()>* work, int repeat) {
  for (int i = 0; i < repeat; ++i) (*work)();
}

/// The set-up of every row (not counted) and the work of one: `work` does it once, adding to `units`
/// the flights or aircraft-steps done; the hash covers the last prediction or the fleet's state.
struct Rows {
  Rows(const Database& db, const std::string& row, int fleet_n, double step_s)
      : dt(step_s), gl(db.globals()), j2m(db.load("J2M___")), mission(tools::mission_intent(j2m, gl)), one(mission), ends(mission),
        plan(tools::j2m_route_plan(BADATP_SOURCE_DIR)) {
    one.tod_distance_m = predict(j2m, gl, mission, {}, dt).tod_dist_m;
    ends.samples = SampleOutput::PhaseEnds;
    apply_flight_plan(plan, Intent{}, FlightEnvironment{}, in, env);
    route = std::make_unique<Route>(build_route(j2m, gl, plan, in, env));
    straight = in;
    straight.distance_m = route->length();
    if (row == "fleet" || row == "fleet-fast") {
      for (const auto& m : db.models()) models.push_back(db.load(m.stem));
      if (row == "fleet") traffic = std::make_unique<tools::Traffic<num::Exact>>(models, gl, fleet_n);
      else fast_traffic = std::make_unique<tools::Traffic<num::Fast>>(models, gl, fleet_n);
    }
    const auto flight = [this](std::function<Prediction()> f) {
      return std::function<void()>([this, f] {
        last = f();
        units += 1;
      });
    };
    if (row == "mission") work = flight([this] { return predict(j2m, gl, mission, {}, dt); });
    if (row == "one-pass") work = flight([this] { return predict(j2m, gl, one, {}, dt); });
    if (row == "mission-ends") work = flight([this] { return predict(j2m, gl, ends, {}, dt); });
    if (row == "route-built") work = flight([this] { return predict(j2m, gl, plan); });
    if (row == "route-flown") work = flight([this] { return predict(j2m, gl, *route, in, env); });
    if (row == "no-route") work = flight([this] { return predict(j2m, gl, straight, env); });
    if (row == "fleet") work = [this] { step_fleet(traffic->fleet); };
    if (row == "fleet-fast") work = [this] { step_fleet(fast_traffic->fleet); };
    if (row.rfind("weather-", 0) == 0) set_weather(row);
  }
  /// Row group 7's route flights (Bada37): in uniform wind and ΔT, in the same conditions as a field,
  /// and in the jet field.
  void set_weather(const std::string& row) {
    grid = std::make_unique<tools::WeatherGrid>();
    flat = std::make_unique<GriddedWeather>(tools::uniform_field(*grid));
    jet = std::make_unique<GriddedWeather>(tools::jet_field(*grid));
    weather = std::make_unique<tools::WeatherFlights>(j2m, gl, plan, *flat, *jet, grid->t0, AtmosphereModel::Bada37);
    const tools::WeatherFlights& w = *weather;
    const Route& r = row == "weather-uniform" ? w.route_uniform : row == "weather-flat" ? w.route_flat : w.route_field;
    const FlightEnvironment& e = row == "weather-uniform" ? w.env_uniform : row == "weather-flat" ? w.env_flat : w.env_field;
    work = [this, &r, &e] {
      last = predict(j2m, gl, r, weather->in, e);
      units += 1;
    };
  }
  template <class F>
  void step_fleet(F& fl) {
    const auto before = fl.stats();
    fl.step(1.0);
    const auto after = fl.stats();
    units += static_cast<double>(after.vectorised + after.scalar + after.level - before.vectorised - before.scalar - before.level);
  }
  std::uint64_t hash() const {
    Hash h;
    if (traffic) return hash_of(traffic->fleet);
    if (fast_traffic) return hash_of(fast_traffic->fleet);
    h.add(last);
    return h.h;
  }
  template <class F>
  static std::uint64_t hash_of(const F& fl) {
    Hash h;
    for (Eigen::Index i = 0; i < static_cast<Eigen::Index>(fl.size()); ++i)
      for (double v : {fl.t_s[i], fl.dist_m[i], fl.h_m[i], fl.vtas[i], fl.mass_kg[i], fl.fuel_kg[i]}) h.add(v);
    return h.h;
  }

  double dt;  ///< the time step of the rows mission, one-pass, mission-ends [s]
  Globals gl;
  AircraftModel j2m;
  Intent mission, one, ends, in, straight;
  FlightPlan plan;
  FlightEnvironment env;
  std::unique_ptr<Route> route;
  std::vector<AircraftModel> models;
  std::unique_ptr<tools::Traffic<num::Exact>> traffic;
  std::unique_ptr<tools::Traffic<num::Fast>> fast_traffic;
  std::unique_ptr<tools::WeatherGrid> grid;
  std::unique_ptr<GriddedWeather> flat, jet;
  std::unique_ptr<tools::WeatherFlights> weather;
  std::function<void()> work;
  Prediction last;
  double units = 0;
};

int main(int argc, char** argv) {
  CLI::App app{"badatp-instructions: one row of badatp-bench's work, a fixed number of times, for callgrind "
               "(tools/count-instructions.sh)", "badatp-instructions"};
  std::string dir, row;
  int repeat = 2, fleet_n = 10000;
  double dt = 1.0;
  app.add_option("--bada-dir", dir, "EUROCONTROL's BADA 3 demo dataset (from the pybada wheel)")->required();
  app.add_option("--row", row, "the work: mission (J2M FL350, 300 NM cruise, TOD solved), one-pass (the same, "
                 "TOD given), mission-ends (the mission keeping only its phase ends' samples, SampleOutput::PhaseEnds), route-built (a306-route.json built and flown), route-flown (on the built route), "
                 "no-route (the path's length without a route), fleet (one step of the benchmark's traffic), "
                 "fleet-fast (the same with the fast numeric policy), "
                 "weather-uniform, weather-flat, weather-field (row group 7's route flight, Bada37: uniform wind "
                 "and ΔT, the same as a 0.25° field, the jet field)")
      ->required()
      ->check(CLI::IsMember({"mission", "one-pass", "mission-ends", "route-built", "route-flown", "no-route", "fleet", "fleet-fast", "weather-uniform",
                                   "weather-flat", "weather-field"}));
  app.add_option("--repeat", repeat, "how many times the work is done")->check(tools::positive_number());
  app.add_option("--dt", dt, "the time step of the rows mission, one-pass and mission-ends [s] (the others fly 1 s)")
      ->check(tools::positive_number());
  app.add_option("--fleet", fleet_n, "aircraft in the fleet's traffic")->check(tools::positive_number());
  return tools::run_tool(app, argc, argv, [&] {
    const Database db = tools::open_bada_dir(dir);
    Rows rows(db, row, fleet_n, dt);
    badatp_counted(&rows.work, repeat);
    std::printf("%s\n", fmt::format("row={} repeat={} units={:.0f} hash={:016x}", row, repeat, rows.units, rows.hash()).c_str());
    return 0;
  });
}
