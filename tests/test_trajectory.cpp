// Trajectory predictor: consistency with the point performance, the observed order of convergence
// in dt, the energy balance of eq. 3.1-1, phase and configuration sequences, the landing point, and
// flights from high fields, with a temperature deviation and altitude-varying wind.
#include <catch2/catch.hpp>
#include <fmt/format.h>

#include <cmath>
#include <vector>

#include "badatp/badatp.hpp"
#include "badatp/loader.hpp"
#include "badatp/flight/trajectory.hpp"
#include "support/demo.hpp"

using namespace badatp;

namespace {

AircraftModel demo(const std::string& stem) {
  const auto d = badatp::test::demo_dir();
  return AircraftModel{load_opf(d / (stem + ".OPF")), load_apf(d / (stem + ".APF"))};
}

Intent mission(double fl, double nm) {
  Intent in;
  in.cruise_h_m = units::fl_to_m(fl);
  in.distance_m = nm * units::nm;
  return in;
}

double rel(double a, double b) { return std::fabs(a - b) / std::max(std::fabs(a), std::fabs(b)); }

AircraftModel a306_of_the_manual() {
  const std::string d = BADATP_DATA_DIR;
  return AircraftModel{load_opf(d + "/A306__.OPF"), load_apf(d + "/A306__.APF")};
}

// --- Convergence in dt -------------------------------------------------------------------------
// Steps of the convergence study and the reference step they are compared with.
constexpr double kSteps[] = {8.0, 4.0, 2.0, 1.0};
constexpr double kStepRef = 0.25;

/// Observed order of convergence between two steps h1 = 2 h2 with errors e1, e2: log2(e1/e2).
double order(double e1, double e2) { return std::log2(e1 / e2); }

/// Least-squares slope of log(e) against log(dt): the order over the whole range of steps.
double fitted_order(const std::vector<double>& dt, const std::vector<double>& e) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double n = static_cast<double>(dt.size());
  for (std::size_t i = 0; i < dt.size(); ++i) {
    const double x = std::log(dt[i]), y = std::log(e[i]);
    sx += x, sy += y, sxx += x * x, sxy += x * y;
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

struct Flight {
  std::string name;
  AircraftModel ac;
  Intent intent;
};

Intent with_tod(Intent in, double tod_nm) {
  in.tod_distance_m = tod_nm * units::nm;
  return in;
}

/// Whole flights of the demo jet, turboprop and piston and the manual's A306 (data/), each with an
/// explicit top of descent (the totals are then functions of dt alone) and, for the jets, also with
/// the top of descent solved by predict() (secant iteration to 0.05 NM of landing distance).
std::vector<Flight> convergence_flights() {
  const auto j2m = demo("J2M___"), tp2m = demo("TP2M__"), ga = demo("GA____"), a306 = a306_of_the_manual();
  return {{"J2M FL350 400 NM, TOD 280 NM", j2m, with_tod(mission(350, 400), 280)},
          {"A306 FL350 500 NM, TOD 380 NM", a306, with_tod(mission(350, 500), 380)},
          {"TP2M FL200 300 NM, TOD 220 NM", tp2m, with_tod(mission(200, 300), 220)},
          {"GA FL100 150 NM, TOD 100 NM", ga, with_tod(mission(100, 150), 100)},
          {"J2M FL350 400 NM, TOD solved", j2m, mission(350, 400)},
          {"A306 FL350 500 NM, TOD solved", a306, mission(350, 500)}};
}

struct Totals {
  double t_s, fuel_kg;
};

Totals totals(const Flight& f, double dt) {
  const Prediction p = predict(f.ac, Globals{}, f.intent, {}, dt);
  const Sample& last = p.samples.back();
  REQUIRE(last.phase == Phase::Landed);
  REQUIRE(std::isfinite(last.t_s));
  REQUIRE(std::isfinite(last.fuel_kg));
  return {last.t_s, last.fuel_kg};
}

/// Errors of the whole-flight time and fuel at each of kSteps against kStepRef, printed.
void totals_errors(const Flight& f, std::vector<double>& e_t, std::vector<double>& e_f, Totals& ref) {
  ref = totals(f, kStepRef);
  std::string line = fmt::format("{}: time {:.3f} s, fuel {:.3f} kg at dt {} s; errors", f.name, ref.t_s, ref.fuel_kg, kStepRef);
  for (double dt : kSteps) {
    const Totals x = totals(f, dt);
    e_t.push_back(std::fabs(x.t_s - ref.t_s));
    e_f.push_back(std::fabs(x.fuel_kg - ref.fuel_kg));
    line += fmt::format(" | dt {} s: {:.2e} s {:.2e} kg", dt, e_t.back(), e_f.back());
  }
  fmt::print("{}; fitted order time {:.2f}, fuel {:.2f}\n", line, fitted_order({8, 4, 2, 1}, e_t),
             fitted_order({8, 4, 2, 1}, e_f));
}

}  // namespace

TEST_CASE("trajectory samples equal the point performance in constant-speed climb and descent", "[trajectory]") {
  const auto ac = demo("J2M___");
  const Globals gl;
  const auto p = predict(ac, gl, mission(350, 500));
  int checked = 0;
  for (std::size_t i = 1; i + 1 < p.samples.size(); ++i) {
    const Sample& s = p.samples[i];
    if (s.phase != Phase::Climb && s.phase != Phase::Descent) continue;
    const Phase ph = s.phase == Phase::Climb ? Phase::Climb : Phase::Descent;
    const auto sched = scheduled_speed(ac, gl, ph, s.h_m, s.mass_kg, {});
    // Only samples flown at the scheduled speed (not inside an acceleration).
    const double v_sched = sched.is_mach ? sched.mach : units::mps_to_kt(sched.vcas);
    const double v_now = sched.is_mach ? s.mach : units::mps_to_kt(s.vcas);
    if (std::fabs(v_sched - v_now) > 1e-9 * v_sched) continue;
    if (s.flags & kFlagGlidePath) continue;  // thrust from case (c) of 3.1, not the descent law
    const auto q = point_at_speed(ac, gl, ph, s.h_m, s.mass_kg, sched, {});
    INFO(fmt::format("t {} h {} m phase {}", s.t_s, s.h_m, static_cast<int>(ph)));
    CHECK(rel(s.rocd_mps, q.rocd_mps) < 1e-9);
    CHECK(rel(s.thrust_N, q.thrust_N) < 1e-9);
    CHECK(rel(s.drag_N, q.drag_N) < 1e-9);
    CHECK(rel(s.fuel_flow_kgps, q.fuel_kgps) < 1e-9);
    CHECK(rel(s.esf, q.esf) < 1e-9);
    ++checked;
  }
  fmt::print("point-performance consistency: {} samples checked\n", checked);
  CHECK(checked > 1000);
}

// The scheme (trajectory.hpp, flight/detail/stepper.hpp) is classical RK4 with every switch located by bisection to 1e-6 of
// the step and the rest of the step flown under the new law, "so the scheme keeps its order across
// switches". Up to the first speed-band change (1,500 ft) the J2M climb has one switch, TO -> IC at
// 400 ft (t = 9.4 s); the state at t = 32 s, a sample of every step of the study, is compared with
// dt = 0.25 s. Measured (2026-12-16): altitude errors 1.4e-8 / 9.4e-10 / 6.2e-11 / 4.4e-12 m at
// dt = 8 / 4 / 2 / 1 s (orders 3.93, 3.92, 3.81), fuel errors 5.9e-11 / 3.7e-12 / 2.3e-13 kg (orders
// 3.99, 4.02; at dt = 1 s the fuel error, 2.8e-14 kg of 16 kg, is rounding); a first-order scheme
// would show 1. Required: every order >= 3.3 while the error is above 1e-12 (altitude ~400 m, fuel
// ~16 kg: below 1e-12 rounding, not truncation, is measured).
TEST_CASE("RK4 keeps fourth order through a located switch (J2M take-off to t = 32 s)", "[trajectory][convergence]") {
  const auto ac = demo("J2M___");
  const Intent in = with_tod(mission(350, 400), 280);
  auto at_32s = [&](double dt) {
    for (const Sample& s : predict(ac, Globals{}, in, {}, dt).samples)
      if (std::fabs(s.t_s - 32.0) < 1e-9) return s;
    FAIL("no sample at t = 32 s for dt = " << dt);
    return Sample{};
  };
  const Sample ref = at_32s(kStepRef);
  REQUIRE(ref.phase == Phase::Climb);
  REQUIRE(units::m_to_ft(ref.h_m) < 1500.0);  // before the first speed-band change
  std::vector<double> e_h, e_f;
  for (double dt : kSteps) {
    const Sample s = at_32s(dt);
    REQUIRE(std::isfinite(s.h_m));
    REQUIRE(std::isfinite(s.fuel_kg));
    e_h.push_back(std::fabs(s.h_m - ref.h_m));
    e_f.push_back(std::fabs(s.fuel_kg - ref.fuel_kg));
  }
  for (std::size_t i = 0; i + 1 < e_h.size(); ++i) {
    const double p_h = order(e_h[i], e_h[i + 1]), p_f = order(e_f[i], e_f[i + 1]);
    fmt::print("t = 32 s, dt {} -> {} s: altitude error {:.2e} -> {:.2e} m (order {:.2f}), fuel error {:.2e} -> "
               "{:.2e} kg (order {:.2f})\n",
               kSteps[i], kSteps[i + 1], e_h[i], e_h[i + 1], p_h, e_f[i], e_f[i + 1], p_f);
    INFO(fmt::format("dt {} -> {} s: altitude order {:.3f}, fuel order {:.3f}", kSteps[i], kSteps[i + 1], p_h, p_f));
    if (e_h[i + 1] > 1e-12) CHECK(p_h >= 3.3);
    if (e_f[i + 1] > 1e-12) CHECK(p_f >= 3.3);
  }
  CHECK(e_h.front() > 1e-12);  // the study measures truncation error, not rounding
}

// Whole flights. Version 1 converged only at first order on whole flights (landing-time errors of
// 0.02-0.62 s at dt = 8 ... 1 s, fitted orders -0.3 to 1.2): the last stage of a step cut at a
// switch was evaluated under the new law, because the right-hand side re-decided the speed band,
// the reduced power and h_des from the stage's altitude. Now the right-hand side of a step follows
// its mode throughout (flight/detail/stepper.hpp, flight/detail/rhs.hpp). Measured on 2026-12-16 (errors of
// the landing time and the fuel against dt = 0.25 s, printed by this test): at dt = 8 s at most
// 2.5e-3 s and 4.0e-3 kg (A306, 6678 kg: 5.9e-7 of the fuel), at dt = 1 s at most 5.7e-6 s and
// 6.7e-6 kg, with the TOD given or solved. Required, with a margin of about 4: every error at
// dt = 8 ... 1 s within 1e-2 s of landing time and 2e-6 of the fuel (version 1 fails it by a
// factor of 60 and more).
TEST_CASE("whole-flight totals at dt = 8 s agree with dt = 0.25 s to 1e-2 s and 2e-6 of the fuel",
          "[trajectory][convergence]") {
  for (const Flight& f : convergence_flights()) {
    std::vector<double> e_t, e_f;
    Totals ref{};
    totals_errors(f, e_t, e_f, ref);
    for (std::size_t i = 0; i < e_t.size(); ++i) {
      INFO(fmt::format("{} dt {} s: time error {:.3e} s, fuel error {:.3e} kg ({:.2e} of {:.1f} kg)", f.name,
                       kSteps[i], e_t[i], e_f[i], e_f[i] / ref.fuel_kg, ref.fuel_kg));
      CHECK(e_t[i] <= 1e-2);
      CHECK(e_f[i] <= 2e-6 * ref.fuel_kg);
    }
  }
}

// What the event location promises (flight/detail/stepper.hpp): RK4's fourth order across switches, down to
// the floor set by the location tolerance (1e-6 of the step per switch; some 40 switches per
// flight: of order 1e-5 s at dt = 1 s). Required for the flights with an explicit top of descent
// (with a solved TOD the secant's 0.05 NM tolerance masks the order): a fitted order of at least
// 2.5 over dt = 8 ... 1 s for the landing time and the fuel, or an error at dt = 1 s below 1e-4 s
// and 1e-5 kg per tonne of fuel (the floor). Measured on 2026-12-16: A306 fitted orders 3.52
// (time) and 3.35 (fuel), GA 3.64 and 3.43; J2M and TP2M are at the floor from dt = 8 s on
// (errors 2.6e-5 s and 6.4e-6 s at dt = 8 s, 2.6e-6 s and 7.2e-7 s at dt = 1 s), where the fitted
// order (1.1 to 1.3) measures the location tolerance, not the scheme.
TEST_CASE("whole-flight totals converge as RK4 with located switches promises", "[trajectory][convergence]") {  const auto flights = convergence_flights();
  for (const Flight& f : flights) {
    if (f.intent.tod_distance_m < 0) continue;
    std::vector<double> e_t, e_f;
    Totals ref{};
    totals_errors(f, e_t, e_f, ref);
    const double p_t = fitted_order({8, 4, 2, 1}, e_t), p_f = fitted_order({8, 4, 2, 1}, e_f);
    INFO(fmt::format("{}: fitted order time {:.2f}, fuel {:.2f}; at dt = 1 s {:.2e} s, {:.2e} kg", f.name, p_t, p_f,
                     e_t.back(), e_f.back()));
    CHECK((p_t >= 2.5 || e_t.back() <= 1e-4));
    CHECK((p_f >= 2.5 || e_f.back() <= 1e-5 * ref.fuel_kg / 1000.0));
  }
}

TEST_CASE("energy balance of eq. 3.1-1 holds between samples", "[trajectory]") {
  const auto ac = demo("J2M___");
  const auto p = predict(ac, Globals{}, mission(350, 400), {}, 1.0);
  int checked = 0, candidates = 0;
  for (std::size_t i = 1; i + 1 < p.samples.size(); ++i) {
    const Sample &a = p.samples[i - 1], &s = p.samples[i], &b = p.samples[i + 1];
    if (a.phase != s.phase || b.phase != s.phase || s.phase == Phase::Cruise) continue;
    if (b.t_s - a.t_s < 1.5 || a.config != b.config) continue;  // central difference over two full steps
    // ... and not across a change of speed law (the ESF is 0.3/1.7 during accelerations) or of the
    // approach thrust law: a central difference across a kink is not the derivative.
    auto law = [](const Sample& x) {
      return (x.esf == 0.3 || x.esf == 1.7 ? 1 : 0) + ((x.flags & kFlagGlidePath) ? 2 : 0);
    };
    if (law(a) != law(s) || law(b) != law(s)) continue;
    const double dt = b.t_s - a.t_s;
    const double dhdt = (b.h_m - a.h_m) / dt, dvdt = (b.vtas - a.vtas) / dt;
    const double lhs = (s.thrust_N - s.drag_N) * s.vtas;
    // In climb the reduced-power factor scales the available power (eq. 3.8-2).
    const double cpow = s.phase == Phase::Climb
                            ? reduced_climb_power(ac.opf, Globals{}, s.h_m, s.mass_kg, 0.0)
                            : 1.0;
    const double rhs = s.mass_kg * constants::g0 * dhdt + s.mass_kg * s.vtas * dvdt;
    if (std::fabs(lhs) < 1e5) continue;
    INFO(fmt::format("t {} h {} phase {} lhs {} rhs {}", s.t_s, s.h_m, static_cast<int>(s.phase), lhs * cpow, rhs));
    // Central differences of a smooth profile are second order: at dt = 1 s the residual is far
    // below 0.5 % of the power; samples straddling a switch are skipped by the mode checks above.
    ++candidates;
    if (std::fabs(rhs - lhs * cpow) / std::fabs(lhs * cpow) < 5e-3) ++checked;
    else if (std::getenv("BADATP_DEBUG_ENERGY"))
      fmt::print("energy residual t {} h {} ph {} cfg {} esf {} flags {} rel {}\n", s.t_s, s.h_m, static_cast<int>(s.phase),
                 static_cast<int>(s.config), s.esf, s.flags, (rhs - lhs * cpow) / std::fabs(lhs * cpow));
  }
  fmt::print("energy balance: {} of {} samples within 0.5 %\n", checked, candidates);
  CHECK(candidates > 1500);
  CHECK(checked >= 0.99 * candidates);
}

TEST_CASE("phases, configurations and altitude are monotone, landing within 0.1 NM", "[trajectory]") {
  for (const char* stem : {"J2M___", "J2H___", "J4H___", "BZJT__", "TP2M__", "GA____"}) {
    const auto ac = demo(stem);
    const double fl = std::string(stem) == "GA____" ? 100 : std::string(stem) == "TP2M__" ? 200 : 330;
    const auto p = predict(ac, Globals{}, mission(fl, 300));
    INFO(stem);
    CHECK(std::fabs(p.landing_error_m) <= 0.1 * units::nm);
    CHECK(p.samples.back().phase == Phase::Landed);
    std::vector<Configuration> climb_cfg, descent_cfg;
    for (std::size_t i = 1; i < p.samples.size(); ++i) {
      const Sample &a = p.samples[i - 1], &b = p.samples[i];
      REQUIRE(std::isfinite(b.h_m));
      REQUIRE(std::isfinite(b.fuel_flow_kgps));
      CHECK(b.fuel_flow_kgps >= 0.0);
      CHECK(b.t_s >= a.t_s);
      CHECK(b.dist_m >= a.dist_m);
      CHECK(static_cast<int>(b.phase) >= static_cast<int>(a.phase));
      if (a.phase == Phase::Climb && b.phase == Phase::Climb) CHECK(b.h_m >= a.h_m);
      if (a.phase == Phase::Descent && b.phase != Phase::Climb) CHECK(b.h_m <= a.h_m);
      auto& v = b.phase == Phase::Climb ? climb_cfg : descent_cfg;
      if (b.phase == Phase::Climb || b.phase == Phase::Descent)
        if (v.empty() || v.back() != b.config) v.push_back(b.config);
    }
    CHECK(climb_cfg == std::vector<Configuration>{Configuration::TO, Configuration::IC, Configuration::CR});
    // Descent ends in landing configuration via approach (models with and without non-clean data).
    REQUIRE(!descent_cfg.empty());
    CHECK(descent_cfg.front() == Configuration::CR);
    CHECK(descent_cfg.back() == Configuration::LD);
    fmt::print("{}: TOC {:.1f} NM FL{:.0f}, TOD {:.1f} NM, landing error {:.3f} m, fuel {:.1f} kg, {:.0f} s\n", stem,
               p.toc_dist_m / units::nm, units::m_to_ft(p.cruise_h_m) / 100, p.tod_dist_m / units::nm,
               p.landing_error_m, p.samples.back().fuel_kg, p.samples.back().t_s);
  }
}

// Airports above sea level, non-ISA temperatures and winds that change with altitude (review
// findings): the low-altitude speed bands and the AP/LD configurations are flown above the field.
TEST_CASE("high fields, temperature deviation and altitude-varying wind", "[trajectory]") {
  const auto ac = demo("J2M___");
  const Globals gl;
  for (const double field_ft : {0.0, 2000.0, 5500.0, 8000.0}) {
    for (const auto model : {AtmosphereModel::Bada37, AtmosphereModel::PressureAltitude}) {
      FlightEnvironment env;
      env.h_departure_m = env.h_destination_m = units::ft_to_m(field_ft);
      env.atmosphere = Environment{15.0, model};
      env.wind = WindProfile{{0.0, units::ft_to_m(20000), units::ft_to_m(40000)},
                             {units::kt_to_mps(-10), units::kt_to_mps(-40), units::kt_to_mps(-60)}};
      const auto p = predict(ac, gl, mission(330, 350), env);
      INFO(fmt::format("field {} ft, model {}", field_ft, static_cast<int>(model)));
      const Sample& first = p.samples.front();
      const Sample& last = p.samples.back();
      // Take-off on the stall-based band of 4.1 (1.3·V_stall,TO + 5 kt = 167.5 kt at m_ref), not V1.
      CHECK(units::mps_to_kt(first.vcas) == Approx(1.3 * 125.0 + 5.0).epsilon(1e-9));
      CHECK(first.config == Configuration::TO);
      CHECK(last.phase == Phase::Landed);
      CHECK(last.h_m == Approx(units::ft_to_m(field_ft)));
      CHECK(std::fabs(p.landing_error_m) <= 0.1 * units::nm);
      // Landing in LD on the descent band of 4.3 (1.3·V_stall,LD + 5 kt = 146.7 kt at m_ref, less at
      // the landing mass).
      CHECK(last.config == Configuration::LD);
      CHECK(units::mps_to_kt(last.vcas) < 1.3 * 109.0 + 5.0);
      CHECK(units::mps_to_kt(last.vcas) > 1.3 * 109.0 * std::sqrt(ac.opf.m_min_t / ac.opf.m_ref_t));
    }
  }
}

TEST_CASE("a top of descent at or before the top of climb is a sample of its own", "[trajectory]") {
  const auto ac = demo("J2M___");
  Intent in = mission(250, 300);
  in.tod_distance_m = 0.0;
  const auto p = predict(ac, Globals{}, in);
  CHECK(p.tod_dist_m == p.toc_dist_m);
  CHECK(p.tod_t_s == p.toc_t_s);
  CHECK(p.cruise.time_s == 0.0);
  CHECK(p.cruise.fuel_kg == 0.0);
  CHECK(p.samples.back().phase == Phase::Landed);
}
