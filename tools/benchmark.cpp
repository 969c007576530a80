// badatp-bench: measures badatp against pyBADA 0.1.14 in the same run and prints the ratios.
//
//   badatp-bench --bada-dir DEMO_DIR [--pybada PYTHON] [--budget SECONDS]
//
// Every figure is the median per call of repeated samples (each sample >= 5 ms of calls) within the
// budget; pyBADA is run through tools/bench_pybada.py with the given Python (a venv made by
// tools/setup-pybada-venv.sh), which times its side the same way with the same budget; without it
// only badatp's figures are printed. A row of the table: a name, badatp's time, the key of pyBADA's
// measurement of the same work (or none); the speed-up is computed from the two.
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>
#include <thread>
#include <tuple>
#include <utility>

#include <sys/wait.h>

#include "badatp/arrays.hpp"
#include "badatp/loader.hpp"
#include "badatp/loader/flight_plan_reader.hpp"
#include "badatp/loader/table_writer.hpp"
#include "badatp/lateral/route_prediction.hpp"
#include "badatp/air/weather.hpp"
#include "cli.hpp"
#include "bench_support.hpp"
#include "tool_support.hpp"

using namespace badatp;
using tools::measure;
using tools::Timing;
using tools::measure_paired;
using tools::Paired;
using tools::WeatherGrid;
using tools::jet_field;
using tools::uniform_field;
using tools::g_sink;
using tools::kMinSamples;
using tools::kMinSamplesMission;
using tools::kSampleTarget_s;
namespace fs = std::filesystem;

namespace {

std::string human(double s) {
  if (s < 1e-6) return fmt::format("{:.1f} ns", s * 1e9);
  if (s < 1e-3) return fmt::format("{:.2f} µs", s * 1e6);
  if (s < 1) return fmt::format("{:.3f} ms", s * 1e3);
  return fmt::format("{:.3f} s", s);
}

/// pyBADA's report: the JSON object that tools/bench_pybada.py prints; std::runtime_error if the run
/// fails or prints no JSON.
nlohmann::json run_pybada(const std::string& python, const std::string& script, double budget) {
  const std::string cmd =
      fmt::format("'{}' '{}' --budget {} --min-samples {} --mission-min-samples {} --sample-target {} 2>/dev/null",
                  python, script, budget, kMinSamples, kMinSamplesMission, kSampleTarget_s);
  std::FILE* p = popen(cmd.c_str(), "r");
  if (!p) throw std::runtime_error("cannot run " + cmd);
  std::string out;
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) out.append(buf, n);
  if (const int status = pclose(p); status != 0)
    throw std::runtime_error(fmt::format("pyBADA run failed (exit status {}); run it by hand to see why: {}",
                                         WIFEXITED(status) ? WEXITSTATUS(status) : status, cmd));
  try {
    return nlohmann::json::parse(out);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(std::string("pyBADA report (tools/bench_pybada.py) is not JSON: ") + e.what());
  }
}

/// The figures of badatp-bench-native (the same measurements compiled with -march=native): its JSON.
nlohmann::json run_native(const std::string& exe, const std::string& dir, double budget, int fleet_n) {
  const std::string cmd = fmt::format("'{}' --bada-dir '{}' --budget {} --fleet {}", exe, dir, budget, fleet_n);
  std::FILE* p = popen(cmd.c_str(), "r");
  if (!p) throw std::runtime_error("cannot run " + cmd);
  std::string out;
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) out.append(buf, n);
  if (pclose(p) != 0) throw std::runtime_error("badatp-bench-native failed: " + cmd);
  return nlohmann::json::parse(out);
}

/// pyBADA's median per call of the measurement `key` ("benchmarks": {key: {"median_s": ...}}).
double pybada_median(const nlohmann::json& report, const std::string& key) {
  const nlohmann::json::json_pointer field("/benchmarks/" + key + "/median_s");
  if (!report.contains(field) || !report[field].is_number())
    throw std::runtime_error("pyBADA report (tools/bench_pybada.py): no number at '" + field.to_string() + "'");
  return report[field].get<double>();
}

/// A line of the table: its group and name, the key of pyBADA's measurement of the same work in the
/// report (empty: none) and badatp's time; the table prints both times and their ratio.
struct Row {
  std::string group, name, pybada_key;
  Timing ours;
};

/// Every model of the demo dataset, in the directory's order.
std::vector<AircraftModel> demo_models(const Database& db) {
  std::vector<AircraftModel> models;
  for (const auto& m : db.models()) models.push_back(db.load(m.stem));
  return models;
}

/// data/flight_plans/a306-route.json (10 waypoints), flown by J2M at its reference mass.
FlightPlan j2m_route_plan() { return tools::j2m_route_plan(BADATP_SOURCE_DIR); }

/// (1) scalar point: atmosphere + CAS->TAS, and the full climb point (thrust, drag, ESF, ROCD, fuel).
std::vector<Row> scalar_point_rows(const AircraftModel& j2m, const Globals& gl, double budget) {
  constexpr int kCalls = 20000;
  std::vector<double> hs(kCalls);
  for (int i = 0; i < kCalls; ++i) hs[static_cast<std::size_t>(i)] = units::ft_to_m(20000.0 + 0.01 * i);
  const double vcas = units::kt_to_mps(290);
  const auto air = [&] {
    double acc = 0;
    for (double h : hs) {
      const Air a = atmosphere(h, {});
      acc += cas_to_tas(vcas, a) + a.T;
    }
    g_sink = g_sink + acc;
  };
  const auto point = [&] {
    double acc = 0;
    for (double h : hs) acc += point_performance(j2m, gl, Phase::Climb, h, 58000.0).rocd_mps;
    g_sink = g_sink + acc;
  };
  const PreparedPoint prepared(j2m, gl);
  const auto prepared_point = [&] {
    double acc = 0;
    for (double h : hs) acc += prepared.at(Phase::Climb, h, 58000.0).rocd_mps;
    g_sink = g_sink + acc;
  };
  // (A braced list is evaluated in order: the rows are measured one after the other, as listed.)
  return {{"1", "atmosphere + CAS→TAS, scalar", "atmosphere_cas2tas", measure(air, kCalls, budget)},
          {"1", "full climb point (atm, CAS→TAS, thrust, drag, ESF, ROCD, fuel), scalar", "full_point",
           measure(point, kCalls, budget)},
          {"1", "the same point prepared (PreparedPoint: coefficients and schedules once per aircraft)", "full_point",
           measure(prepared_point, kCalls, budget)}};
}

/// (2) the same point over 10,000 conditions in one batch (Eigen arrays), per condition, with each
/// numeric policy.
std::vector<Row> batch_rows(const AircraftModel& j2m, const Globals& gl, double budget) {
  return {{"2", "full climb point, batch of 10,000 (per condition), exact policy", "",
           tools::batch_points<num::Exact>(j2m, gl, budget)},
          {"2", "full climb point, batch of 10,000 (per condition), fast policy", "",
           tools::batch_points<num::Fast>(j2m, gl, budget)}};
}

/// (3) one PTF and one PTD for J2M, and --all over the demo dataset (6 models, PTF + PTD, files written).
std::vector<Row> table_rows(const Database& db, const AircraftModel& j2m, const Globals& gl, double budget) {
  const auto ptf = [&] {
    const auto tab = performance_table(j2m, gl);
    g_sink = g_sink + static_cast<double>(format_ptf(j2m, tab, TableHeader{"Nov 17 2020"}).size());
  };
  const auto ptd = [&] {
    const auto tab = performance_table(j2m, gl);
    g_sink = g_sink + static_cast<double>(format_ptd(j2m, tab).size());
  };
  const fs::path out = fs::temp_directory_path() / "badatp-bench-all";
  fs::create_directories(out);
  const std::vector<AircraftModel> all = demo_models(db);
  std::vector<std::string> stems;
  for (const auto& m : db.models()) stems.push_back(m.stem);
  const auto all_demo = [&] {
    std::vector<std::thread> th;
    const unsigned nt = std::max(1u, std::thread::hardware_concurrency());
    for (unsigned w = 0; w < nt; ++w)
      th.emplace_back([&, w] {
        for (std::size_t k = w; k < all.size(); k += nt) {
          const auto tab = performance_table(all[k], gl);
          tools::write_file_atomic(out / (stems[k] + ".PTF"), format_ptf(all[k], tab, TableHeader{"Nov 17 2020"}));
          tools::write_file_atomic(out / (stems[k] + ".PTD"), format_ptd(all[k], tab));
        }
      });
    for (auto& x : th) x.join();
  };
  std::vector<Row> rows{{"3", "J2M PTF (table + text)", "ptf_create", measure(ptf, 1, budget)},
                        {"3", "J2M PTD (table + text)", "ptd_create", measure(ptd, 1, budget)},
                        {"3", "--all over the demo dataset (6 × PTF + PTD, files written)", "",
                         measure(all_demo, 1, budget)}};
  fs::remove_all(out);
  return rows;
}

/// (4) a complete J2M flight: climb to FL350, 300 NM cruise, descent, dt = 1 s (no reduced power, as
/// pyBADA's TCL mission), and the same flight in one pass with its top of descent given (the TCL
/// composes its segments the same way: no search for the top of descent), and the flight keeping only
/// its phase ends' samples (what an ensemble member without samples flies). `mission`: the flight.
std::vector<Row> mission_rows(const AircraftModel& j2m, const Globals& gl, double budget, Prediction& mission) {
  const Intent in = tools::mission_intent(j2m, gl);  // (the cruise is 300 NM)
  const auto flight = [&] {
    mission = predict(j2m, gl, in);
    g_sink = g_sink + mission.samples.back().fuel_kg;
  };
  std::vector<Row> rows{{"4", "J2M flight FL350, 300 NM cruise, dt = 1 s, TOD solved (pyBADA: TCL, 1,000 ft steps)",
                         "mission", measure(flight, 1, budget, kMinSamplesMission)}};
  Intent one = in;
  one.tod_distance_m = mission.tod_dist_m;
  const auto one_pass = [&] {
    const Prediction q = predict(j2m, gl, one);
    g_sink = g_sink + q.samples.back().fuel_kg;
  };
  rows.push_back({"4", "the same flight in one pass, TOD given (as the TCL composes it)", "mission",
                  measure(one_pass, 1, budget, kMinSamplesMission)});
  Intent ends = in;
  ends.samples = SampleOutput::PhaseEnds;
  const auto phase_ends = [&] {
    const Prediction q = predict(j2m, gl, ends);
    g_sink = g_sink + q.samples.back().fuel_kg;
  };
  rows.push_back({"4", "the flight with its TOD solved, only the phase ends' samples kept (SampleOutput::PhaseEnds)",
                  "mission", measure(phase_ends, 1, budget, kMinSamplesMission)});
  return rows;
}

/// (4) a flight on a 10-waypoint route (j2m_route_plan()), dt = 1 s: with the route built (its turn
/// radii from two predictions at RouteOptions::speeds_dt_s = 10 s), on the built route, and the same
/// flight without a route over the path's length.
std::vector<Row> route_rows(const AircraftModel& j2m, const Globals& gl, double budget) {
  const FlightPlan plan = j2m_route_plan();
  Intent in;
  FlightEnvironment env;
  apply_flight_plan(plan, Intent{}, FlightEnvironment{}, in, env);
  const Route route = build_route(j2m, gl, plan, in, env);
  const auto built = [&] { g_sink = g_sink + predict(j2m, gl, plan).samples.back().fuel_kg; };
  const auto flown = [&] { g_sink = g_sink + predict(j2m, gl, route, in, env).samples.back().fuel_kg; };
  Intent straight = in;
  straight.distance_m = route.length();
  const auto plain = [&] { g_sink = g_sink + predict(j2m, gl, straight, env).samples.back().fuel_kg; };
  // Each route flight is timed in samples alternating with the flight without a route, and its
  // ratio to it is the median of the pairs' (measure_paired(); a sequential run's load moved these
  // ratios by 0.3 between runs of the same binary).
  const Paired b = measure_paired(built, plain, 2 * budget, kMinSamplesMission);
  const Paired f = measure_paired(flown, plain, 2 * budget, kMinSamplesMission);
  return {{"4", fmt::format("J2M on a {}-waypoint route ({:.0f} NM), dt = 1 s: route built and flown, {:.2f}× "
                            "the flight without a route (pairs; target ≤ 1.5×)",
                            plan.route.size(), route.length() / units::nm, b.ratio),
           "", b.a},
          {"4", fmt::format("the same, on the route already built, {:.2f}× the flight without a route (pairs)", f.ratio),
           "", f.a},
          {"4", "the same flight without a route (the path's length as the distance)", "", b.b}};
}

/// (8) A look-ahead from an observed airborne state: pyBADA's key for the same flight, the row's
/// label, its name under the table, the observation, what remains of the intent and the step;
/// `end`: the prediction's last sample (set by lookahead_rows()).
struct LookAhead {
  std::string key, name, what;
  ObservedState x;
  FlightRequest rq;
  double dt = 1.0;
  Sample end{};
};

inline constexpr double kLookAhead_s = 600.0;  // tools/bench_pybada.py's --lookahead-s default

/// J2M observed at flight level `fl` at the speed of its `phase` schedule there (CAS or Mach, the
/// reference mass, ISA) with the vertical rate `vs_fpm` (which only decides the phase: the
/// prediction flies its own).
ObservedState on_schedule(const AircraftModel& ac, const Globals& gl, Phase phase, double fl, double vs_fpm) {
  ObservedState x;
  x.h_m = units::fl_to_m(fl);
  x.mass_kg = reference_mass_kg(ac);
  x.rocd_mps = units::fpm_to_mps(vs_fpm);
  const ScheduledSpeed v = scheduled_speed(ac, gl, phase, x.h_m, x.mass_kg, Environment{});
  if (v.is_mach) x.mach = v.mach;
  else x.vcas = v.vcas;
  return x;
}

/// The look-aheads of group 8 (no reduced power, as pyBADA's segments): climbing through FL150
/// cleared to FL350, level at FL350 (in 1 s and 100 s steps), both without a destination (the level
/// is held: the prediction ends at the horizon without a search for the top of descent), and
/// descending from FL350 with 120 NM to go.
std::vector<LookAhead> lookaheads(const AircraftModel& j2m, const Globals& gl) {
  FlightRequest level;
  level.cruise_fl = 350;
  level.reduced_power = false;
  FlightRequest descent = level;
  descent.distance_nm = 120;
  const ObservedState cruise = on_schedule(j2m, gl, Phase::Cruise, 350, 0);
  return {{"lookahead_climb",
           "look-ahead from an airborne state: J2M climbing through FL150 at its schedule (cleared FL350), 10 min ahead, "
           "dt = 1 s (pyBADA: constantSpeedRating at CAS to the crossover, 1,000 ft steps, then constantSpeedRating_time "
           "at Mach, 1 s steps)",
           "climb from FL150", on_schedule(j2m, gl, Phase::Climb, 150, 2900), level},
          {"lookahead_cruise", "the same from a cruise state at FL350 (M0.74), 10 min ahead, dt = 1 s (pyBADA: "
           "constantSpeedLevel over 600 s, 1 s steps)", "cruise at FL350", cruise, level},
          {"lookahead_cruise_100s", "the same cruise in 100 s steps on both sides (dt = 100 s; pyBADA's default step)",
           "cruise at FL350, dt = 100 s", cruise, level, 100.0},
          {"lookahead_descent",
           "the same from a descent state at FL350 (M0.74, 120 NM to go), 10 min ahead, dt = 1 s (pyBADA: "
           "constantSpeedRating at Mach to the crossover, 1,000 ft steps, then constantSpeedRating_time at CAS, 1 s steps)",
           "descent from FL350", on_schedule(j2m, gl, Phase::Descent, 350, -3000), descent}};
}

/// (8) predict_from_state() 10 min ahead of each look-ahead (lookaheads()); `cases`: the
/// look-aheads with their last samples.
std::vector<Row> lookahead_rows(const AircraftModel& j2m, const Globals& gl, double budget, std::vector<LookAhead>& cases) {
  cases = lookaheads(j2m, gl);
  FromStateOptions r;
  r.horizon_s = kLookAhead_s;
  std::vector<Row> rows;
  for (LookAhead& c : cases) {
    const auto ahead = [&] {
      c.end = predict_from_state(j2m, gl, c.x, c.rq, c.dt, r).samples.back();
      g_sink = g_sink + c.end.fuel_kg;
    };
    rows.push_back({"8", c.name, c.key, measure(ahead, 1, budget, kMinSamplesMission)});
  }
  return rows;
}

/// (7) one lookup of `field` per point: at points as a flight reads them (consecutive points 60 m
/// apart along a track, climbing, in time order: the field's cells stay in cache), and at points
/// scattered over the whole field (a cache miss per corner: the memory's latency).
std::vector<Row> lookup_rows(const GriddedWeather& field, double t0, double budget) {
  constexpr int kPoints = 100000;
  std::vector<std::array<double, 4>> along(kPoints), scattered(kPoints);
  for (int i = 0; i < kPoints; ++i) {
    along[static_cast<std::size_t>(i)] = {48.0 - 4e-4 * i / 1.0, 11.0 - 6e-4 * i, 100.0 + 0.12 * i, t0 + 0.25 * i};
    const double f = (i * 0.6180339887498949) - std::floor(i * 0.6180339887498949);
    const double g = (i * 0.7548776662466927) - std::floor(i * 0.7548776662466927);
    scattered[static_cast<std::size_t>(i)] = {36.0 + 28.0 * f, -14.0 + 38.0 * g, 12000.0 * std::fmod(i * 0.5698402909980532, 1.0),
                                              t0 + 21600.0 * std::fmod(i * 0.3819660112501051, 1.0)};
  }
  const auto lookups = [&](const std::vector<std::array<double, 4>>& pts) {
    return [&field, &pts] {
      double acc = 0;
      for (const auto& q : pts) {
        const Weather w = field.at(q[0], q[1], q[2], q[3]);
        acc += w.wind.east_mps + w.dT_isa_K;
      }
      g_sink = g_sink + acc;
    };
  };
  return {{"7", fmt::format("weather field lookup, per point along a flight ({:.0f} MB field: 0.25°, 31 levels, 2 times; target ≤ 50 ns)",
                            static_cast<double>(field.bytes()) / 1e6),
           "", measure(lookups(along), kPoints, budget)},
          {"7", "the same lookup at points scattered over the field (cache misses)", "",
           measure(lookups(scattered), kPoints, budget)}};
}

/// (7) the cost of reading a field, in the atmosphere `model`: the route flight of group 4 in uniform
/// wind and ΔT (270/30 m/s, ISA+5) given uniformly, and the same conditions as the field `flat` (the
/// same flight, as test_weather checks); then in the field `jet` (a jet, ΔT varying).
std::vector<Row> weather_flight_rows(const AircraftModel& j2m, const Globals& gl, const GriddedWeather& flat,
                                     const GriddedWeather& jet, double t0, AtmosphereModel model, double budget) {
  const char* mname = model == AtmosphereModel::Bada37 ? "Bada37" : "PressureAltitude";
  const tools::WeatherFlights wf(j2m, gl, j2m_route_plan(), flat, jet, t0, model);
  std::size_t n_field = 0, n_uniform = 0, n_flat = 0;
  const auto fly = [&](const Route& r, const FlightEnvironment& e, std::size_t& count) {
    return [&] {
      const Prediction q = predict(j2m, gl, r, wf.in, e);
      count = q.samples.size();
      g_sink = g_sink + q.samples.back().fuel_kg;
    };
  };
  // The fields' flights in samples alternating with the uniform one (measure_paired()): their ratios
  // are the median of the pairs'.
  const auto uniform = fly(wf.route_uniform, wf.env_uniform, n_uniform);
  const Paired pl = measure_paired(fly(wf.route_flat, wf.env_flat, n_flat), uniform, 2 * budget, kMinSamplesMission);
  const Paired pf = measure_paired(fly(wf.route_field, wf.env_field, n_field), uniform, 2 * budget, kMinSamplesMission);
  const double per_sample = pf.ratio * static_cast<double>(n_uniform) / static_cast<double>(n_field);
  return {{"7", fmt::format("J2M on the route of group 4 in uniform wind and ΔT (270/30 m/s, ISA+5), {}", mname), "", pl.b},
          {"7", fmt::format("the same conditions as a 0.25° field: the same flight, {:+.0f} % (pairs; target < +30 %)",
                            100.0 * (pl.ratio - 1.0)), "", pl.a},
          {"7", fmt::format("in the jet and ΔT field above ({} samples against {}: {:+.0f} % per sample, pairs)", n_field,
                            n_uniform, 100.0 * (per_sample - 1.0)), "", pf.a}};
}

/// (7) weather: a GFS-like field over Europe (WeatherGrid, jet_field()), built in memory (the GRIB
/// reader is not timed here): lookup_rows(), then weather_flight_rows() in each atmosphere model.
std::vector<Row> weather_rows(const AircraftModel& j2m, const Globals& gl, double budget) {
  const WeatherGrid wg;
  const GriddedWeather jet = jet_field(wg);
  std::vector<Row> rows = lookup_rows(jet, wg.t0, budget);
  const GriddedWeather flat = uniform_field(wg);
  for (const AtmosphereModel model : {AtmosphereModel::Bada37, AtmosphereModel::PressureAltitude})
    for (Row& r : weather_flight_rows(j2m, gl, flat, jet, wg.t0, model, budget)) rows.push_back(std::move(r));
  return rows;
}

/// (5) one fleet step of N mixed aircraft (all demo models), per aircraft-step, with each numeric
/// policy (tools::fleet_traffic); `exact` and `fast`: their figures.
std::vector<Row> fleet_rows(const Database& db, const Globals& gl, int fleet_n, double budget,
                            tools::FleetFigures& exact, tools::FleetFigures& fast) {
  const std::vector<AircraftModel> models = demo_models(db);
  exact = tools::fleet_traffic<num::Exact>(models, gl, fleet_n, budget);
  fast = tools::fleet_traffic<num::Fast>(models, gl, fleet_n, budget);
  return {{"5", "fleet step, per aircraft-step (N mixed aircraft), exact policy", "", exact.step},
          {"5", "fleet step, per aircraft-step (N mixed aircraft), fast policy", "", fast.step}};
}

/// (6) rows 2 and 5 compiled with -march=native: the figures of `native` (badatp-bench-native), none
/// (and a note on standard error) when it is not built.
std::vector<Row> native_rows(const fs::path& native, const std::string& dir, double budget, int fleet_n) {
  if (!fs::exists(native)) {
    std::fprintf(stderr, "badatp-bench: %s not built (no -march=native rows)\n", native.string().c_str());
    return {};
  }
  const nlohmann::json nat = run_native(native.string(), dir, budget, fleet_n);
  std::vector<Row> rows;
  for (const auto& [key, name] : {std::pair{"batch_exact", "full climb point, batch (per condition), exact, -march=native"},
                                  std::pair{"batch_fast", "full climb point, batch (per condition), fast, -march=native"},
                                  std::pair{"fleet_exact", "fleet step, per aircraft-step, exact, -march=native"},
                                  std::pair{"fleet_fast", "fleet step, per aircraft-step, fast, -march=native"}}) {
    Timing t;
    t.median_s = nat.at(key).get<double>();
    rows.push_back({"6", name, "", t});
  }
  return rows;
}

/// The table: badatp's and pyBADA's time per row (pyBADA's from `py`, its report, when it ran) and the
/// speed-up.
void print_table(const std::vector<Row>& rows, const nlohmann::json& py, double budget) {
  std::printf("badatp %s benchmark (median per call over %.3g s per measurement; %u hardware threads)\n\n",
              version_string, budget, std::thread::hardware_concurrency());
  std::printf("| # | measurement | badatp | pyBADA 0.1.14 | speed-up |\n|---|---|---|---|---|\n");
  std::vector<double> peer;  // pyBADA's time per row, 0 for none (looked up before the table is printed)
  for (const auto& r : rows)
    peer.push_back(py.is_null() || r.pybada_key.empty() ? 0.0 : pybada_median(py, r.pybada_key));
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const Row& r = rows[i];
    const double ours = r.ours.median_s, theirs = peer[i];
    std::printf("| %s | %s | %s | %s | %s |\n", r.group.c_str(), r.name.c_str(), human(ours).c_str(),
                theirs > 0 ? human(theirs).c_str() : "—", theirs > 0 ? fmt::format("{:.0f}×", theirs / ours).c_str() : "—");
  }
}

/// The lines under the table: the fleet's figures, the J2M mission's phases, and whether pyBADA ran.
void print_notes(int fleet_n, const tools::FleetFigures& fleet, const tools::FleetFigures& fast,
                 const Prediction& mission, bool pybada_ran) {
  std::printf("\nfleet: N = %d, %.0f bytes per aircraft (+ shared model data); %.1f %% (exact) and %.1f %% (fast) of the "
              "aircraft-steps by the vectorised kernel, %.1f %% and %.1f %% by the level step; 10,000 aircraft at 1 Hz: "
              "%.1f µs = %.4f %% of a core (exact)\n",
              fleet_n, fleet.bytes, 100 * fleet.vectorised, 100 * fast.vectorised, 100 * fleet.level, 100 * fast.level,
              fleet.step.median_s * 10000 * 1e6, fleet.step.median_s * 10000 * 100);
  std::printf("J2M mission (badatp): climb %.1f s %.2f NM %.1f kg | cruise %.1f s %.2f NM %.1f kg | descent %.1f s %.2f NM %.1f kg | %zu samples\n",
              mission.climb.time_s, mission.climb.distance_m / units::nm, mission.climb.fuel_kg, mission.cruise.time_s,
              mission.cruise.distance_m / units::nm, mission.cruise.fuel_kg, mission.descent.time_s,
              mission.descent.distance_m / units::nm, mission.descent.fuel_kg, mission.samples.size());
  if (!pybada_ran) std::printf("pyBADA: not run (make a venv with tools/setup-pybada-venv.sh and pass --pybada)\n");
}

/// The lines under the table on the look-aheads: where each ends after 10 min on both sides (its
/// time, altitude, distance and fuel; pyBADA's from `py`, its report, when it ran).
void print_lookaheads(const std::vector<LookAhead>& cases, const nlohmann::json& py) {
  for (const LookAhead& c : cases) {
    const Sample& e = c.end;
    std::printf("look-ahead, %s: badatp ends after %.1f s at %.0f ft, %.2f NM, %.2f kg", c.what.c_str(), e.t_s - c.x.t_s,
                units::m_to_ft(e.h_m), e.dist_m / units::nm, e.fuel_kg);
    const nlohmann::json::json_pointer at("/lookahead/" + c.key);
    if (!py.is_null() && py.contains(at)) {
      const nlohmann::json& q = py[at];
      std::printf(" | pyBADA after %.1f s at %.0f ft, %.2f NM, %.2f kg", q.at("time_s").get<double>(),
                  q.at("Hp_end_ft").get<double>(), q.at("dist_nm").get<double>(), q.at("fuel_kg").get<double>());
    }
    std::printf("\n");
  }
}

void append(std::vector<Row>& rows, std::vector<Row> more) {
  for (Row& r : more) rows.push_back(std::move(r));
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"badatp-bench: badatp's speed, and pyBADA 0.1.14's for the same work in the same run", "badatp-bench"};
  std::string dir, python = "build/pybada-venv/bin/python", script;
  double budget = 1.0;
  int fleet_n = 10000;
  app.add_option("--bada-dir", dir, "EUROCONTROL's BADA 3 demo dataset (from the pybada wheel)")->required();
  app.add_option("--pybada", python, "Python with pybada 0.1.14 (tools/setup-pybada-venv.sh); 'none' to skip")
      ->capture_default_str();
  app.add_option("--pybada-script", script, "tools/bench_pybada.py (default: next to the source tree)");
  app.add_option("--budget", budget, "seconds per measurement, on both sides")
      ->check(tools::positive_number())->capture_default_str();
  app.add_option("--fleet", fleet_n, "aircraft in the fleet step")
      ->check(tools::positive_number())
      ->capture_default_str();
  return tools::run_tool(app, argc, argv, [&] {
    if (script.empty()) script = std::string(BADATP_SOURCE_DIR) + "/tools/bench_pybada.py";
    const Database db = tools::open_bada_dir(dir);
    const Globals gl = db.globals();
    const AircraftModel j2m = db.load("J2M___");
    Prediction mission;
    tools::FleetFigures fleet, fast;
    std::vector<Row> rows = scalar_point_rows(j2m, gl, budget);
    append(rows, batch_rows(j2m, gl, budget));
    append(rows, table_rows(db, j2m, gl, budget));
    append(rows, mission_rows(j2m, gl, budget, mission));
    append(rows, route_rows(j2m, gl, budget));
    append(rows, weather_rows(j2m, gl, budget));
    append(rows, fleet_rows(db, gl, fleet_n, budget, fleet, fast));
    append(rows, native_rows(fs::path(argv[0]).parent_path() / "badatp-bench-native", dir, budget, fleet_n));
    std::vector<LookAhead> ahead;
    append(rows, lookahead_rows(j2m, gl, budget, ahead));
    nlohmann::json py;  // pyBADA, same run
    if (python != "none" && fs::exists(python)) {
      std::fprintf(stderr, "badatp-bench: running pyBADA 0.1.14 (%s)...\n", python.c_str());
      py = run_pybada(python, script, budget);
    }
    print_table(rows, py, budget);
    print_notes(fleet_n, fleet, fast, mission, !py.is_null());
    print_lookaheads(ahead, py);
    return 0;
  });
}
