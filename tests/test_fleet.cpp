// Fleet: 1,000 mixed aircraft (jets, turboprop, piston) stepped as a fleet and one by one
// with step(); every state variable must agree exactly after every step of the whole flights (to
// 1e-11 where the compiler may fuse multiply-adds).
#include <catch2/catch.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "badatp/arrays/fleet.hpp"
#include "badatp/loader.hpp"
#include "support/demo.hpp"

using namespace badatp;

namespace {
// Both paths make the same operations in the same order, so they agree bit for bit — unless the
// compiler contracts a*b+c into fused multiply-adds (e.g. -march=native on an FMA machine without
// -ffp-contract=off), which it does differently in the array and the scalar code. Then the last bits
// differ and the tests demand agreement to 1e-11 (relative; measured 2.4e-12 in altitude, 7e-14 in
// TAS over the 1,000 flights below with GCC 12 -march=native; 0 with -march=native -ffp-contract=off).
#if defined(__FMA__)
constexpr double kTol = 1e-11;
#else
constexpr double kTol = 0.0;
#endif
double relative_difference(double x, double y) {
  return x == y ? 0.0 : std::fabs(x - y) / std::max({std::fabs(x), std::fabs(y), 1.0});
}
}  // namespace

/// The mixed fleet of the comparisons: 1,000 aircraft of the six demo models (jets, turboprop,
/// piston) in four environments, with random cruise levels, distances and take-off masses (fixed
/// seed). Four environments: ISA; ΔT +15 K in the PressureAltitude model with a tailwind rising
/// with altitude; ΔT −10 K (Bada37) with high fields and a headwind; ISA with expedited descents and
/// full climb power (set per intent). The sanitizer build flies the first 250 (each of the 24 pairs
/// of model and environment at least 6 times): its Debug code took 111 s and 73 s for the two
/// whole-flight comparisons at 1,000, the CI run's longest entries, and it looks for memory errors
/// and undefined behaviour, which more of the same flights would not find; the main run flies 1,000.
struct MixedFleet {
  static constexpr int kN = badatp::test::kSanitized ? 250 : 1000;
  std::vector<AircraftModel> models;
  Globals gl;
  std::vector<FlightEnvironment> envs = std::vector<FlightEnvironment>(4);
  std::vector<Intent> intents = std::vector<Intent>(kN);
  std::vector<State> initial = std::vector<State>(kN);
  std::vector<int> model_of = std::vector<int>(kN), env_of = std::vector<int>(kN);

  MixedFleet() {
    const auto demo = badatp::test::demo_dir();
    for (const auto& stem : badatp::test::demo_models())
      models.push_back(AircraftModel{load_opf(demo / (stem + ".OPF")), load_apf(demo / (stem + ".APF"))});
    envs[1].atmosphere = Environment{15.0, AtmosphereModel::PressureAltitude};
    envs[1].wind = WindProfile{{0.0, 3000.0, 10000.0}, {5.0, 20.0, 45.0}};
    envs[2].atmosphere = Environment{-10.0, AtmosphereModel::Bada37};
    envs[2].h_departure_m = units::ft_to_m(1500.0);
    envs[2].h_destination_m = units::ft_to_m(800.0);
    envs[2].wind = WindProfile::constant(-15.0);
    std::mt19937 rng(20261213);
    for (int i = 0; i < kN; ++i) {
      const int k = static_cast<int>(rng() % models.size());
      const int e = static_cast<int>(rng() % envs.size());
      model_of[i] = k;
      env_of[i] = e;
      const auto& ac = models[static_cast<std::size_t>(k)];
      const double r = static_cast<double>(rng() % 8);
      const double fl = ac.opf.engine == EngineType::Piston      ? 60.0 + 5.0 * r
                        : ac.opf.engine == EngineType::Turboprop ? 150.0 + 15.0 * r
                                                                 : 200.0 + 20.0 * r;
      intents[i].cruise_h_m = units::fl_to_m(fl);
      intents[i].distance_m = (ac.opf.engine == EngineType::Piston ? 80.0 : 180.0) * units::nm +
                              static_cast<double>(rng() % 120) * units::nm;
      const double mmin = ac.opf.m_min_t * 1000, mmax = ac.opf.m_max_t * 1000;
      intents[i].takeoff_mass_kg = mmin + (mmax - mmin) * (0.2 + 0.8 * static_cast<double>(rng() % 1000) / 1000.0);
      if (e == 3) {
        intents[i].expedited_descent = true;
        intents[i].reduced_power = false;
      }
      const double descent_nm = ac.opf.engine == EngineType::Piston ? 25.0 : 0.33 * fl;
      initial[i] = initial_state(ac, gl, intents[i], env(i), intents[i].distance_m - descent_nm * units::nm);
    }
  }
  const AircraftModel& model(int i) const { return models[static_cast<std::size_t>(model_of[i])]; }
  const FlightEnvironment& env(int i) const { return envs[static_cast<std::size_t>(env_of[i])]; }
  /// Add every aircraft to `fleet` in its initial state; the ids in order.
  template <class F>
  std::vector<FleetId> add_to(F& fleet) const {
    std::vector<FleetId> ids;
    for (int i = 0; i < kN; ++i) ids.push_back(fleet.add(model(i), gl, intents[i], env(i), initial[i]));
    return ids;
  }
};

TEST_CASE("fleet and scalar steps agree value for value over whole flights", "[fleet]") {
  const MixedFleet mix;
  constexpr int kN = MixedFleet::kN;
  constexpr double kDt = 2.0;
  const std::vector<int>& model_of = mix.model_of;
  const std::vector<int>& env_of = mix.env_of;
  std::vector<State> scalar = mix.initial;
  Fleet fleet(kN);
  const std::vector<FleetId> ids = mix.add_to(fleet);
  int steps = 0, landed = 0;
  long compared = 0;
  double worst = 0.0;
  auto close = [&](double x, double y) {
    const double d = relative_difference(x, y);
    worst = std::max(worst, d);
    return d <= kTol;
  };
  auto compare_all = [&] {
    for (int i = 0; i < kN; ++i) {
      const State f = fleet.state(ids[i]);
      const State& s = scalar[i];
      const bool same = close(f.t_s, s.t_s) && close(f.dist_m, s.dist_m) && close(f.h_m, s.h_m) &&
                        close(f.vtas, s.vtas) && close(f.mass_kg, s.mass_kg) && close(f.fuel_kg, s.fuel_kg) &&
                        f.phase == s.phase && f.config == s.config && close(f.cruise_h_m, s.cruise_h_m) &&
                        f.tod_m == s.tod_m && f.flags == s.flags;
      if (!same)
        FAIL(fmt::format("aircraft {} (model {}, environment {}) differs after {} steps: h {} vs {}, dist {} vs {}, "
                         "vtas {} vs {}, mass {} vs {}, fuel {} vs {}, phase {} vs {}, config {} vs {}, flags {} vs {}",
                         i, model_of[i], env_of[i], steps, f.h_m, s.h_m, f.dist_m, s.dist_m, f.vtas, s.vtas, f.mass_kg,
                         s.mass_kg, f.fuel_kg, s.fuel_kg, to_string(f.phase), to_string(s.phase), to_string(f.config),
                         to_string(s.config), f.flags, s.flags));
      ++compared;
    }
  };
  while (landed < kN && steps < 40000) {
    fleet.step(kDt);
    landed = 0;
    for (int i = 0; i < kN; ++i) {
      step(mix.model(i), mix.gl, scalar[i], mix.intents[i], mix.env(i), kDt);
      landed += scalar[i].phase == Phase::Landed;
    }
    ++steps;
    compare_all();
  }
  const auto& st = fleet.stats();
  const double all = static_cast<double>(st.vectorised + st.scalar + st.level);
  const double share = static_cast<double>(st.vectorised + st.level) / all;
  fmt::print("fleet vs scalar: {} aircraft, {} steps, {} states compared ({}; largest relative difference {:.3g}), "
             "{} landed; aircraft-steps {} vectorised, {} level, {} scalar ({:.1f} % vectorised or level)\n",
             kN, steps, compared, kTol == 0.0 ? "bit for bit" : "to 1e-11", worst, landed, st.vectorised, st.level,
             st.scalar, 100 * share);
  // The comparison must exercise the vectorised kernel and the level step, not only the scalar fallback.
  CHECK(share > 0.9);
  CHECK(static_cast<double>(st.vectorised) > 0.2 * all);
  CHECK(static_cast<double>(st.level) > 0.2 * all);
  for (int i = 0; i < kN; ++i)
    if (scalar[i].phase != Phase::Landed)
      UNSCOPED_INFO(fmt::format("not landed: aircraft {} model {} phase {} h {} m dist {} NM vtas {} mass {}", i,
                                model_of[i], static_cast<int>(scalar[i].phase), scalar[i].h_m,
                                scalar[i].dist_m / units::nm, scalar[i].vtas, scalar[i].mass_kg));
  CHECK(landed == kN);
}

TEST_CASE("fleet adds and removes aircraft without reallocating", "[fleet]") {
  const std::string data = BADATP_DATA_DIR;
  const AircraftModel ac{load_opf(data + "/A306__.OPF"), load_apf(data + "/A306__.APF")};
  const Globals gl;
  const FlightEnvironment env;
  Intent in;
  in.cruise_h_m = units::fl_to_m(200);
  in.distance_m = 200 * units::nm;
  Fleet fleet(8);
  const double* storage = fleet.h_m.data();
  std::vector<FleetId> ids;
  for (int i = 0; i < 8; ++i) ids.push_back(fleet.add(ac, gl, in, env, initial_state(ac, gl, in, env, 150 * units::nm)));
  fleet.step(1.0);
  const State third = fleet.state(ids[3]);
  const State last = fleet.state(ids[7]);
  fleet.remove(ids[3]);
  CHECK(fleet.size() == 7);
  CHECK_FALSE(fleet.contains(ids[3]));
  CHECK_THROWS_AS(fleet.state(ids[3]), std::out_of_range);
  // The last aircraft moved into the freed slot, its state unchanged; ids of the others still valid.
  CHECK(fleet.state(ids[7]).h_m == last.h_m);
  const FleetId again = fleet.add(ac, gl, in, env, third);
  CHECK(again == ids[3]);  // the freed id is reused
  CHECK(fleet.size() == 8);
  CHECK(fleet.h_m.data() == storage);  // no reallocation while within capacity
  CHECK_THROWS_AS(fleet.step(0.0), std::invalid_argument);
}

TEST_CASE("fleet follows a changed intent after set_state and direct writes to its arrays", "[fleet]") {
  const std::string data = BADATP_DATA_DIR;
  const AircraftModel ac{load_opf(data + "/A306__.OPF"), load_apf(data + "/A306__.APF")};
  const Globals gl;
  const FlightEnvironment env;
  constexpr int kN = 40;
  std::vector<Intent> intents(kN);
  std::vector<State> scalar(kN);
  std::vector<FleetId> ids(kN);
  Fleet fleet(kN);
  for (int i = 0; i < kN; ++i) {
    intents[i].cruise_h_m = units::fl_to_m(330);
    intents[i].distance_m = (250.0 + i) * units::nm;
    intents[i].takeoff_mass_kg = 110000.0 + 1000.0 * i;
    scalar[i] = initial_state(ac, gl, intents[i], env, intents[i].distance_m - 110 * units::nm);
    ids[i] = fleet.add(ac, gl, intents[i], env, scalar[i]);
  }
  auto step_both = [&](int steps) {
    for (int k = 0; k < steps; ++k) {
      fleet.step(1.0);
      for (int i = 0; i < kN; ++i) step(ac, gl, scalar[i], intents[i], env, 1.0);
    }
  };
  auto expect_same = [&](const char* when) {
    for (int i = 0; i < kN; ++i) {
      const State f = fleet.state(ids[i]);
      INFO(when << ": aircraft " << i);
      REQUIRE(relative_difference(f.h_m, scalar[i].h_m) <= kTol);
      REQUIRE(relative_difference(f.dist_m, scalar[i].dist_m) <= kTol);
      REQUIRE(relative_difference(f.vtas, scalar[i].vtas) <= kTol);
      REQUIRE(relative_difference(f.mass_kg, scalar[i].mass_kg) <= kTol);
      REQUIRE(f.phase == scalar[i].phase);
    }
  };
  step_both(400);
  expect_same("before the new clearance");
  // A new clearance for the even aircraft, mid-climb: FL370 instead of FL330, climb at 320 kt / M0.80
  // instead of the APF's 300 kt / M0.79, cruise at M0.76.
  for (int i = 0; i < kN; i += 2) {
    intents[i].cruise_h_m = units::fl_to_m(370);
    intents[i].climb_speeds.v2_kt = 320.0;
    intents[i].climb_speeds.mach = 0.80;
    intents[i].cruise_speeds.mach = 0.76;
    fleet.set_state(ids[i], fleet.state(ids[i]));
  }
  step_both(1500);
  expect_same("after the new clearance");
  CHECK(fleet.state(ids[0]).cruise_h_m > units::fl_to_m(369));
  CHECK(fleet.state(ids[1]).cruise_h_m < units::fl_to_m(331));
  // Writing a state element directly (500 kg less mass; no aircraft removed, so element i is
  // aircraft i) is noticed by the next step.
  for (int i = 0; i < kN; ++i) {
    fleet.mass_kg[static_cast<Eigen::Index>(i)] -= 500.0;
    scalar[i].mass_kg -= 500.0;
  }
  step_both(300);
  expect_same("after the mass change");
}

TEST_CASE("fleet writes the configuration back as step() does", "[fleet]") {
  // Found in review: the kernel left State::config as it was, step() sets it to the mode's.
  const std::string data = BADATP_DATA_DIR;
  const AircraftModel ac{load_opf(data + "/A306__.OPF"), load_apf(data + "/A306__.APF")};
  const Globals gl;
  const FlightEnvironment env;
  Intent in;
  in.cruise_h_m = units::fl_to_m(330);
  in.distance_m = 600 * units::nm;
  // A hand-built cruise state with the State default configuration (TO): on the schedule (a level
  // flight: the level step takes its first step), and 10 m/s below it in 5 s steps (an acceleration:
  // the kernel takes its first step).
  for (const bool level : {true, false}) {
    INFO((level ? "level flight" : "acceleration"));
    State s;
    s.phase = Phase::Cruise;
    s.h_m = units::fl_to_m(330);
    s.cruise_h_m = s.h_m;
    s.mass_kg = 140000;
    s.tod_m = 500 * units::nm;
    const ScheduledSpeed v = cruise_speed(ac, s.h_m, env.atmosphere);
    const Air air = atmosphere(s.h_m, env.atmosphere);
    s.vtas = (v.is_mach ? mach_to_tas(v.mach, air) : cas_to_tas(v.vcas, air)) - (level ? 0.0 : 10.0);
    REQUIRE(s.config == Configuration::TO);
    const double dt = level ? 36.0256 : 5.0;
    Fleet fleet(1);
    const FleetId a = fleet.add(ac, gl, in, env, s);
    State sa = s;
    for (int k = 0; k < 5; ++k) {
      fleet.step(dt);
      step(ac, gl, sa, in, env, dt);
      if (k == 0) REQUIRE((level ? fleet.stats().level : fleet.stats().vectorised) == 1);  // the premise: that path took it
      INFO("step " << k);
      CHECK(fleet.state(a).config == sa.config);
      CHECK(relative_difference(fleet.state(a).dist_m, sa.dist_m) <= kTol);
    }
    CHECK(sa.config == Configuration::CR);
  }
}

// The fast numeric policy (num::Fast: Eigen's vectorised exp, log and pow in the kernel) against the
// exact one over the same whole flights: the relative difference of every state variable after
// every step is bounded and printed. Measured (2026-12-16, GCC 12, x86-64 baseline): 3.5e-12 relative
// at most (in altitude); required: at most 1e-10 relative, and the same phase, configuration and flags.
TEST_CASE("fast numeric policy stays within 1e-10 of the exact one over whole flights", "[fleet][fast]") {
  const MixedFleet mix;
  constexpr int kN = MixedFleet::kN;
  constexpr double kDt = 2.0;
  Fleet exact(kN);
  FastFleet fast(kN);
  const std::vector<FleetId> ids_e = mix.add_to(exact), ids_f = mix.add_to(fast);
  double worst = 0.0;
  const char* worst_var = "";
  int steps = 0, landed = 0;
  while (landed < kN && steps < 40000) {
    exact.step(kDt);
    fast.step(kDt);
    ++steps;
    landed = 0;
    for (int i = 0; i < kN; ++i) {
      const State e = exact.state(ids_e[static_cast<std::size_t>(i)]), f = fast.state(ids_f[static_cast<std::size_t>(i)]);
      const std::pair<const char*, std::pair<double, double>> vars[] = {
          {"t", {e.t_s, f.t_s}},     {"dist", {e.dist_m, f.dist_m}},     {"h", {e.h_m, f.h_m}},
          {"vtas", {e.vtas, f.vtas}}, {"mass", {e.mass_kg, f.mass_kg}}, {"fuel", {e.fuel_kg, f.fuel_kg}}};
      for (const auto& [name, v] : vars) {
        if (!std::isfinite(v.second)) FAIL(fmt::format("aircraft {} after {} steps: {} = {}", i, steps, name, v.second));
        const double d = relative_difference(v.first, v.second);
        if (d > worst) worst = d, worst_var = name;
      }
      if (e.phase != f.phase || e.config != f.config || e.flags != f.flags)
        FAIL(fmt::format("aircraft {} after {} steps: phase {} vs {}, configuration {} vs {}", i, steps,
                         to_string(e.phase), to_string(f.phase), to_string(e.config), to_string(f.config)));
      landed += e.phase == Phase::Landed;
    }
  }
  const auto& st = fast.stats();
  fmt::print("fast vs exact policy: {} aircraft, {} steps, largest relative difference {:.3g} (in {}), "
             "{:.1f} % of the fast fleet's aircraft-steps vectorised, {:.1f} % level\n",
             kN, steps, worst, worst_var,
             100.0 * static_cast<double>(st.vectorised) / static_cast<double>(st.vectorised + st.scalar + st.level),
             100.0 * static_cast<double>(st.level) / static_cast<double>(st.vectorised + st.scalar + st.level));
  CHECK(landed == kN);
  CHECK(worst <= 1e-10);
  CHECK(st.vectorised > 10 * st.scalar);  // the kernel, not the scalar path, took the steps
}
