// Core unit tests, part 5: every core function is finite over FL0..FL450, masses m_min..m_max and
// ΔT −30..+30 K, in both atmosphere models, for the A306 (jet with buffet data), a hand-built
// turboprop and a hand-built piston. (A NaN would slip through "error > tol" style checks
// elsewhere, so finiteness is asserted on its own.)
#include <catch2/catch.hpp>
#include <fmt/format.h>

#include <cmath>
#include <string>

#include "badatp/badatp.hpp"
#include "test_core_oracle.hpp"

using namespace badatp;

namespace {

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

void sweep(const AircraftModel& ac) {
  const Globals gl;
  const double m_min = ac.opf.m_min_t * 1000.0, m_max = ac.opf.m_max_t * 1000.0;
  long n_points = 0, n_bad = 0;
  for (auto model : {AtmosphereModel::Bada37, AtmosphereModel::PressureAltitude})
    for (double dT = -30.0; dT <= 30.0; dT += 10.0)
      for (int i = 0; i <= 4; ++i) {
        const double m = m_min + (m_max - m_min) * i / 4.0;
        for (int fl = 0; fl <= 450; fl += 10) {
          const Environment env{dT, model};
          const double h = units::fl_to_m(fl);
          for (auto ph : {Phase::Climb, Phase::Cruise, Phase::Descent}) {
            for (bool exp : {false, true}) {
              PointOptions opt;
              opt.expedited = exp;
              const auto p = point_performance(ac, gl, ph, h, m, env, opt);
              std::string what;
              ++n_points;
              if (!finite_point(p, what)) {
                ++n_bad;
                FAIL_CHECK(fmt::format("{} {} FL{} m {} dT {} model {} phase {}: {}", ac.opf.actype,
                                       exp ? "expedited" : "", fl, m, dT, int(model), int(ph), what));
              }
            }
          }
          // envelope and thrust/fuel functions on their own
          const Air air = atmosphere(h, env);
          const double v = cas_to_tas(200.0 * oracle::KT, air);
          const double checks[] = {max_altitude_m(ac.opf, m, dT),
                                   max_speed(ac.opf, h, env),
                                   min_speed_stall(ac.opf, gl, Configuration::CR, m),
                                   max_climb_thrust(ac.opf, h, v, dT),
                                   max_cruise_thrust(ac.opf, gl, h, v, dT),
                                   reduced_climb_power(ac.opf, gl, h, m, dT),
                                   nominal_fuel_flow(ac.opf, 10000.0, v),
                                   idle_fuel_flow(ac.opf, h),
                                   cruise_fuel_flow(ac.opf, 10000.0, v),
                                   crossover_altitude_m(200.0 * oracle::KT, 0.5, env),
                                   altitude_at_pressure(air.p, env),
                                   tas_to_cas(v, air),
                                   rate_of_turn(v, 0.3)};
          for (double x : checks) {
            if (!std::isfinite(x)) {
              ++n_bad;
              FAIL_CHECK(fmt::format("{} FL{} m {} dT {}: non-finite envelope/thrust/fuel value {}", ac.opf.actype,
                                     fl, m, dT, x));
            }
          }
          // min_speed may be +inf above the buffet ceiling (jets), never NaN, never below the stall minimum
          for (auto c : {Configuration::TO, Configuration::CR, Configuration::LD}) {
            const double vm = min_speed(ac.opf, gl, c, m, h, env);
            if (std::isnan(vm) || !(vm >= min_speed_stall(ac.opf, gl, c, m))) {
              ++n_bad;
              FAIL_CHECK(fmt::format("{} FL{} m {}: min_speed {}", ac.opf.actype, fl, m, vm));
            }
          }
        }
      }
  CHECK(n_points == 2L * 7 * 5 * 46 * 3 * 2);
  CHECK(n_bad == 0);
}

}  // namespace

TEST_CASE("finite over FL0..FL450, m_min..m_max, ΔT −30..+30: A306", "[core][sweep]") { sweep(oracle::a306()); }
TEST_CASE("finite over FL0..FL450, m_min..m_max, ΔT −30..+30: turboprop", "[core][sweep]") { sweep(oracle::turboprop()); }
TEST_CASE("finite over FL0..FL450, m_min..m_max, ΔT −30..+30: piston", "[core][sweep]") { sweep(oracle::piston()); }
