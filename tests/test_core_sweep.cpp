// Core unit tests, part 5: the point performance and the envelope, thrust and fuel functions over
// FL0..FL450, masses m_min..m_max and ΔT −30..+30 K, in both atmosphere readings, for the A306 (jet
// with buffet data), a hand-built turboprop and a hand-built piston, against the manual's equations
// (test_core_oracle.hpp, no badatp model code): every point's atmosphere, CAS→TAS, configuration,
// thrust, drag, fuel flow, ESF, C_pow,red and ROCD, clean and expedited; and physical relations that
// hold whatever the coefficients: climb ROCD strictly decreasing in mass at a fixed altitude and
// speed. Finiteness is still asserted on its own (a NaN slips through "error > tol" checks).
#include <catch2/catch.hpp>
#include <fmt/format.h>

#include <cmath>
#include <string>

#include "badatp/badatp.hpp"
#include "test_core_oracle.hpp"

using namespace badatp;

namespace {

// Oracle and core evaluate the same equations in a different order (pow against closed forms, the
// density's power law, unit conversions): measured at most 5.1e-14 (ROCD relative to its terms
// T·V/(m g)); required 1e-12.
constexpr double kOracleTol = 1e-12;

bool finite_point(const PointPerformance& p, std::string& what) {
  const std::pair<const char*, double> v[] = {
      {"T", p.air.T},         {"p", p.air.p},         {"rho", p.air.rho},     {"a", p.air.a},
      {"vtas", p.vtas},       {"vcas", p.vcas},       {"mach", p.mach},       {"thrust", p.thrust_N},
      {"drag", p.drag_N},     {"fuel", p.fuel_kgps},  {"esf", p.esf},         {"cpow_red", p.cpow_red},
      {"rocd", p.rocd_mps},   {"tdc", p.tdc_N()},     {"gamma", p.gamma_rad()}, {"tmax_cr", p.max_cruise_thrust_N}};
  for (const auto& [name, x] : v)
    if (!std::isfinite(x)) {
      what = fmt::format("{} = {}", name, x);
      return false;
    }
  return true;
}

/// Tally of the comparisons with the oracle: the largest relative difference, and each one beyond
/// kOracleTol reported with its condition (the first 20 as failures).
struct Tally {
  long compared = 0, bad = 0;
  double worst = 0;
  void operator()(const std::string& where, const char* name, double x, double ref, double scale) {
    ++compared;
    const double err = scale == 0.0 ? std::fabs(x - ref) : std::fabs(x - ref) / std::fabs(scale);
    worst = std::max(worst, std::isfinite(err) ? err : HUGE_VAL);
    if (!(err <= kOracleTol) && ++bad <= 20)
      FAIL_CHECK(fmt::format("{}: {} = {:.17g}, the manual's (oracle) {:.17g}, relative difference {:.3g}", where,
                             name, x, ref, err));
  }
};

/// One point against the oracle: air, speeds, configuration and forces.
void check_point(const AircraftModel& ac, const PointPerformance& p, const Environment& env, bool expedited,
                 const std::string& where, Tally& t, long& ties) {
  const auto& o = ac.opf;
  const bool pa = env.model == AtmosphereModel::PressureAltitude;
  const double h = p.h_m, m = p.mass_kg, dT = env.dT_isa_K;
  const oracle::Atm air = pa ? oracle::pressure_altitude(h, dT) : oracle::bada37(h, dT);
  t(where, "T", p.air.T, air.T, air.T);
  t(where, "p", p.air.p, air.p, air.p);
  t(where, "rho", p.air.rho, air.rho, air.rho);
  t(where, "a", p.air.a, air.a, air.a);
  t(where, "TAS of the CAS (3.2-12)", p.vtas, oracle::cas2tas(p.vcas, air.p, air.rho), p.vtas);
  t(where, "Mach", p.mach, p.vtas / air.a, p.mach);
  Configuration config = p.phase == Phase::Climb    ? oracle::climb_config(h)
                         : p.phase == Phase::Cruise ? Configuration::CR
                                                    : oracle::descent_config(o, h, p.vcas, m);
  if (p.phase == Phase::Descent && oracle::descent_speed_tie(o, h, p.vcas, m)) {
    ++ties;  // the configuration on an exact tie: test descent_configuration_on_the_ap_ld_speed_tie_is_ap
    config = p.config;
  }
  if (p.config != config)
    FAIL_CHECK(
        fmt::format("{}: configuration {}, the manual's (3.5) {}", where, to_string(p.config), to_string(config)));
  oracle::Condition c{p.phase, h, m, air, p.vtas, p.mach, p.constant_mach, config, dT, pa};
  c.expedited = expedited;
  const oracle::Forces f = oracle::forces(o, c);
  t(where, "thrust", p.thrust_N, f.thrust_N, f.thrust_N);
  t(where, "drag", p.drag_N, f.drag_N, f.drag_N);
  t(where, "fuel flow", p.fuel_kgps, f.fuel_kgps, f.fuel_kgps);
  t(where, "ESF", p.esf, f.esf, f.esf);
  t(where, "C_pow,red", p.cpow_red, f.cpow_red, f.cpow_red);
  t(where, "(T_cruise)_MAX", p.max_cruise_thrust_N, f.t_cruise_max_N, f.t_cruise_max_N);
  const double terms = f.thrust_N * p.vtas / (m * oracle::g);  // ROCD = difference of terms this size
  t(where, "ROCD", p.rocd_mps, f.rocd_mps, std::max(std::fabs(f.rocd_mps), std::fabs(terms)));
}

/// The envelope, thrust and fuel functions at one altitude, mass and ΔT against the oracle.
void check_functions(const AircraftModel& ac, double h, double m, const Environment& env, const std::string& where,
                     Tally& t) {
  const auto& o = ac.opf;
  const Globals gl;
  const bool pa = env.model == AtmosphereModel::PressureAltitude;
  const double dT = env.dT_isa_K;
  const oracle::Atm air = pa ? oracle::pressure_altitude(h, dT) : oracle::bada37(h, dT);
  const double v = oracle::cas2tas(200.0 * oracle::KT, air.p, air.rho);
  const double t_max = oracle::t_max_climb(o, h, v, dT);
  const double h_max = oracle::h_max_act_m(o, m, dT);
  const double mmo_cas = oracle::tas2cas(o.mmo * air.a, air.p, air.rho);
  t(where, "max_altitude_m (3.5-1)", max_altitude_m(o, m, dT), h_max, h_max);
  t(where, "max_speed (3.5 (a))", max_speed(o, h, env), std::min(o.vmo_kt * oracle::KT, mmo_cas), mmo_cas);
  t(where, "min_speed_stall CR (3.5-3)", min_speed_stall(o, gl, Configuration::CR, m),
    oracle::v_min_stall(o, Configuration::CR, m), 1.0);
  t(where, "min_speed_stall TO (3.5-2)", min_speed_stall(o, gl, Configuration::TO, m),
    oracle::v_min_stall(o, Configuration::TO, m), 1.0);
  t(where, "max_climb_thrust (3.7-1..7)", max_climb_thrust(o, h, v, dT), t_max, t_max);
  t(where, "max_cruise_thrust (3.7-8)", max_cruise_thrust(o, gl, h, v, dT), oracle::C_Tcr * t_max, t_max);
  t(where, "reduced_climb_power (3.8-1)", reduced_climb_power(o, gl, h, m, dT), oracle::c_pow_red(o, h, m, dT), 1.0);
  t(where, "nominal_fuel_flow (3.9-3/6)", nominal_fuel_flow(o, 10000.0, v), oracle::f_nom(o, 10000.0, v),
    oracle::f_nom(o, 10000.0, v));
  t(where, "idle_fuel_flow (3.9-4/7)", idle_fuel_flow(o, h), oracle::f_min(o, h), oracle::f_min(o, h));
  t(where, "cruise_fuel_flow (3.9-5/8)", cruise_fuel_flow(o, 10000.0, v), oracle::f_cr(o, 10000.0, v),
    oracle::f_cr(o, 10000.0, v));
  t(where, "tas_to_cas (3.2-13)", tas_to_cas(v, atmosphere(h, env)), 200.0 * oracle::KT, 200.0 * oracle::KT);
  t(where, "rate_of_turn (5.3-1)", rate_of_turn(v, 0.3), oracle::g / v * std::tan(0.3), 1.0);
  t(where, "altitude_at_pressure (3.2-15/16 inverted)", altitude_at_pressure(air.p, env), h, std::max(h, 1.0));
  // The crossover of 200 kt / M0.5 is where the pressure is δ·P0 of 3.2-20.
  const double vc = 200.0 * oracle::KT, a0 = std::sqrt(oracle::gam * oracle::R * oracle::T0);
  const double e = oracle::gam / (oracle::gam - 1.0);
  const double delta = (std::pow(1.0 + (oracle::gam - 1.0) / 2.0 * (vc / a0) * (vc / a0), e) - 1.0) /
                       (std::pow(1.0 + (oracle::gam - 1.0) / 2.0 * 0.25, e) - 1.0);  // 3.2-20
  const double h_x = crossover_altitude_m(vc, 0.5, env);
  const double p_x = (pa ? oracle::pressure_altitude(h_x, dT) : oracle::bada37(h_x, dT)).p;
  t(where, "crossover_altitude_m (3.2-18..20)", p_x, delta * oracle::P0, delta * oracle::P0);
}

void sweep(const AircraftModel& ac) {
  const Globals gl;
  const double m_min = ac.opf.m_min_t * 1000.0, m_max = ac.opf.m_max_t * 1000.0;
  long n_points = 0, n_bad = 0, ties = 0;
  Tally tally;
  for (auto model : {AtmosphereModel::Bada37, AtmosphereModel::PressureAltitude})
    for (double dT = -30.0; dT <= 30.0; dT += 10.0)
      for (int i = 0; i <= 4; ++i) {
        const double m = m_min + (m_max - m_min) * i / 4.0;
        for (int fl = 0; fl <= 450; fl += 10) {
          const Environment env{dT, model};
          const double h = units::fl_to_m(fl);
          const std::string at = fmt::format("{} FL{} m {} kg dT {} {}", ac.opf.actype, fl, m, dT,
                                             model == AtmosphereModel::Bada37 ? "bada37" : "pressure-altitude");
          for (auto ph : {Phase::Climb, Phase::Cruise, Phase::Descent}) {
            for (bool exp : {false, true}) {
              PointOptions opt;
              opt.expedited = exp;
              const auto p = point_performance(ac, gl, ph, h, m, env, opt);
              std::string what;
              ++n_points;
              const std::string where = fmt::format("{} {}{}", at, to_string(ph), exp ? " expedited" : "");
              if (!finite_point(p, what)) {
                ++n_bad;
                FAIL_CHECK(fmt::format("{}: {}", where, what));
                continue;
              }
              check_point(ac, p, env, exp && ph == Phase::Descent, where, tally, ties);
            }
          }
          check_functions(ac, h, m, env, at, tally);
          // min_speed may be +inf above the buffet ceiling (jets), never NaN, never below the stall
          // minimum, and the stall minimum itself up to 15,000 ft (3.6.2)
          for (auto c : {Configuration::TO, Configuration::CR, Configuration::LD}) {
            const double vm = min_speed(ac.opf, gl, c, m, h, env);
            const double vs = oracle::v_min_stall(ac.opf, c, m);
            if (std::isnan(vm) || !(vm >= vs * (1 - 1e-14)) || (fl <= 150 && std::fabs(vm - vs) > 1e-12 * vs)) {
              ++n_bad;
              FAIL_CHECK(fmt::format("{}: min_speed {} {}, V_min,stall {}", at, to_string(c), vm, vs));
            }
          }
        }
      }
  fmt::print("{}: {} points, {} comparisons with the manual's equations, largest relative difference {:.3g}, "
             "{} descent points on a speed tie\n",
             ac.opf.actype, n_points, tally.compared, tally.worst, ties);
  CHECK(n_points == 2L * 7 * 5 * 46 * 3 * 2);
  CHECK(n_bad == 0);
  CHECK(tally.bad == 0);
  CHECK(tally.worst <= kOracleTol);
}

/// Climb ROCD at a fixed altitude and speed (the schedule's at m_ref), without reduced power, is
/// strictly decreasing in mass wherever the thrust exceeds the zero-lift drag: (T − D0)/m falls and
/// so does the induced drag term (3.1-4, 3.6-1/2, 3.6-5). Also its sign is that of T − D.
void rocd_falls_with_mass(const AircraftModel& ac) {
  const Globals gl;
  const auto& o = ac.opf;
  const double m_min = o.m_min_t * 1000.0, m_max = o.m_max_t * 1000.0, m_ref = o.m_ref_t * 1000.0;
  PointOptions full;
  full.reduced_power = false;
  long rows = 0, monotone = 0;
  std::string broken;
  for (auto model : {AtmosphereModel::Bada37, AtmosphereModel::PressureAltitude})
    for (double dT = -30.0; dT <= 30.0; dT += 10.0)
      for (int fl = 0; fl <= 450; fl += 10) {
        const Environment env{dT, model};
        const double h = units::fl_to_m(fl);
        const ScheduledSpeed s = scheduled_speed(ac, gl, Phase::Climb, h, m_ref, env);
        double prev = HUGE_VAL;
        bool ok = true, counted = true;
        for (int i = 0; i <= 8; ++i) {
          const double m = m_min + (m_max - m_min) * i / 8.0;
          const auto p = point_at_speed(ac, gl, Phase::Climb, h, m, s, env, full);
          const oracle::Atm air =
              model == AtmosphereModel::Bada37 ? oracle::bada37(h, dT) : oracle::pressure_altitude(h, dT);
          const double d0 = o.config[0].cd0 * air.rho * p.vtas * p.vtas * o.s_m2 / 2.0;  // 3.6-5 at C_L = 0
          if (!(p.thrust_N > d0)) counted = false;
          if ((p.rocd_mps > 0) != (p.thrust_N > p.drag_N) || !(p.rocd_mps < prev)) ok = false;
          prev = p.rocd_mps;
        }
        if (!counted) continue;
        ++rows;
        if (ok) ++monotone;
        else broken += fmt::format(" FL{} dT {} model {};", fl, dT, static_cast<int>(model));
      }
  INFO(o.actype << ": climb ROCD not strictly decreasing in mass (or its sign not that of T − D) at:" << broken);
  CHECK(rows > 100);
  CHECK(monotone == rows);
}

}  // namespace

// Fails when: C_pow,red takes 1.2·m_min (the tables' low mass) for the OPF's m_min (3.8-1).
// Fails when: descent flies the clean polar in AP/LD (3.6-3/3.6-4).
// Fails when: the expedited-descent factor C_des,exp is not applied (5.4-1).
// Fails when: the thrust's ΔT correction loses its lower clip at 0 (3.7-6; ΔT −30 raises the thrust).
TEST_CASE("equals the manual's equations over FL0..FL450, m_min..m_max, ΔT −30..+30: A306", "[core][sweep]") {
  sweep(oracle::a306());
}
// Fails when: each mutation of the A306 sweep above.
TEST_CASE("equals the manual's equations over FL0..FL450, m_min..m_max, ΔT −30..+30: turboprop", "[core][sweep]") {
  sweep(oracle::turboprop());
}
// Fails when: the expedited factor is not applied; the ΔT clip is lost (C_red = 0, no non-clean data here).
TEST_CASE("equals the manual's equations over FL0..FL450, m_min..m_max, ΔT −30..+30: piston", "[core][sweep]") {
  sweep(oracle::piston());
}

// Fails when: the clean drag's C_L takes m_ref for the mass (A306 near its ceiling at ΔT −30, T < D).
TEST_CASE("climb ROCD falls strictly with mass at fixed altitude and speed", "[core][sweep]") {
  rocd_falls_with_mass(oracle::a306());
  rocd_falls_with_mass(oracle::turboprop());
  rocd_falls_with_mass(oracle::piston());
}

namespace {

/// The fields of two points that differ (exact comparison; empty when they are the same bits).
std::string point_differences(const PointPerformance& a, const PointPerformance& b) {
  const std::pair<const char*, std::pair<double, double>> v[] = {
      {"T", {a.air.T, b.air.T}},           {"p", {a.air.p, b.air.p}},          {"rho", {a.air.rho, b.air.rho}},
      {"a", {a.air.a, b.air.a}},           {"vtas", {a.vtas, b.vtas}},         {"vcas", {a.vcas, b.vcas}},
      {"mach", {a.mach, b.mach}},          {"thrust", {a.thrust_N, b.thrust_N}}, {"drag", {a.drag_N, b.drag_N}},
      {"fuel", {a.fuel_kgps, b.fuel_kgps}}, {"esf", {a.esf, b.esf}},           {"cpow_red", {a.cpow_red, b.cpow_red}},
      {"rocd", {a.rocd_mps, b.rocd_mps}},  {"max_cruise_thrust", {a.max_cruise_thrust_N, b.max_cruise_thrust_N}}};
  std::string out;
  for (const auto& [name, x] : v)
    if (!(x.first == x.second)) out += fmt::format(" {} {:.17g} vs {:.17g}", name, x.first, x.second);
  if (a.config != b.config) out += " config";
  if (a.constant_mach != b.constant_mach || a.thrust_limited != b.thrust_limited) out += " flags";
  return out;
}

}  // namespace

// PreparedPoint keeps the coefficients, crossovers and schedules that point_performance() builds at
// every call: the same functions of the same values, so the same bits, over every phase, FL0..FL450,
// three masses, ΔT −20/0/+15 K in both atmosphere readings and two option sets (defaults; a 500 m
// field, APF overrides, no reduced power, expedited descent, 25° of bank). Fails when: PreparedPoint
// builds a schedule without the options' field elevation or overrides, its coefficients without
// the options' reduced power or expedited descent, or the cruise schedule with the field elevation.
TEST_CASE("prepared_point_equals_point_performance_bit_for_bit", "[core][sweep]") {
  PointOptions other;
  other.h_field_m = 500.0;
  other.reduced_power = false;
  other.expedited = true;
  other.bank_rad = 25.0 * units::deg;
  other.speeds = SpeedOverride{250.0, 280.0, 0.76};
  const Globals gl;
  long n = 0, bad = 0;
  for (const AircraftModel& ac : {oracle::a306(), oracle::turboprop(), oracle::piston()})
    for (auto model : {AtmosphereModel::Bada37, AtmosphereModel::PressureAltitude})
      for (double dT : {-20.0, 0.0, 15.0})
        for (const PointOptions& opt : {PointOptions{}, other}) {
          const Environment env{dT, model};
          const PreparedPoint pt(ac, gl, env, opt);
          for (Phase ph : {Phase::Climb, Phase::Cruise, Phase::Descent, Phase::Landed})
            for (int i = 0; i <= 2; ++i)
              for (int fl = 0; fl <= 450; fl += 10) {
                const double m = (ac.opf.m_min_t + (ac.opf.m_max_t - ac.opf.m_min_t) * i / 2.0) * 1000.0;
                const double h = units::fl_to_m(fl);
                const std::string d = point_differences(pt.at(ph, h, m), point_performance(ac, gl, ph, h, m, env, opt));
                ++n;
                if (!d.empty() && ++bad <= 20)
                  std::printf("  %s %s FL%d m %.0f dT %g%s:%s\n", ac.opf.actype.c_str(), to_string(ph), fl, m, dT,
                              opt.expedited ? " (options)" : "", d.c_str());
              }
        }
  std::printf("prepared point: %ld points, %ld differ from point_performance()\n", n, bad);
  CHECK(bad == 0);
  CHECK(n == 3 * 2 * 3 * 2 * 4 * 3 * 46);
}
