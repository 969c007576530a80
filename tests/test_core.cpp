// Core unit tests, part 1: constants (3.1, 3.2), energy share factor (3.1), both atmosphere models
// (3.2 a-d), CAS/TAS/Mach and the crossover altitude (3.2 e-g), Globals (5).
//
// Expected values are the manual's printed numbers or are recomputed here from the manual's
// formulas (test_core_oracle.hpp, literal constants) — never with badatp's own functions.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <string>
#include <tuple>
#include <vector>

#include "badatp/badatp.hpp"
#include "test_core_oracle.hpp"

using namespace badatp;

namespace {
// Tolerances.
// kRound: the same closed-form expression evaluated twice in double in a different operation order.
// Inputs differ by a few ulp (~1e-16); pow/exp with exponents up to 5.26 and the CAS formula's
// (x^(1/mu) − 1) cancellation (x − 1 ≥ 1e-3 for speeds ≥ 50 kt) amplify that by < 1e4, so 1e-12
// is safe, yet 4 orders of magnitude below the smallest convention difference tested here
// (1.225 vs 1.2250000181: 1.5e-8; 5.25583 vs computed exponent: 1e-6 in p).
constexpr double kRound = 1e-12;
// kRoundTrip: a conversion followed by its inverse (brief: 1e-12 relative).
constexpr double kRoundTrip = 1e-12;

double ft(double x) { return x * oracle::FT; }
}  // namespace

// ------------------------------------------------------------------------------------------------
// The constants of 3.1/3.2 (g0, R, γ, κ_T, T0, T_trop, P0, h_trop) are not compared with their own
// literals here: they are exercised through what they produce, the manual's printed 340.29 m/s,
// 295.07 m/s, 1.225 kg/m^3 and the published 22632 Pa at 11 km (tests below), the oracle agreement
// over altitude and ΔT, and EUROCONTROL's demo tables (test_tables.cpp).
TEST_CASE("unit conversions give the international foot, knot and nautical mile", "[core][units]") {
  // Independent values: 1 ft = 0.3048 m and 1 kt = 1 NM/h = 1852/3600 m/s exactly, so FL350 is
  // 10,668 m, 250 kt is 128.611111 m/s and 1 m/s is 196.850394 ft/min (60/0.3048).
  CHECK_REL(units::ft_to_m(1000.0), 304.8, 1e-15);
  CHECK_REL(units::fl_to_m(350.0), 10668.0, 1e-15);
  CHECK_REL(units::m_to_ft(10668.0), 35000.0, 1e-15);
  CHECK(oracle::printed(units::kt_to_mps(250.0), 6) == "128.611111");
  CHECK(oracle::printed(units::mps_to_kt(128.611111), 4) == "250.0000");
  CHECK(oracle::printed(units::mps_to_fpm(1.0), 6) == "196.850394");
  CHECK(oracle::printed(units::fpm_to_mps(1000.0), 6) == "5.080000");
  CHECK(oracle::printed(100.0 * units::nm / units::kt / 3600.0, 9) == "100.000000000");  // 100 NM at 1 kt: 100 h
  CHECK_REL(units::mps_to_kt(units::kt_to_mps(287.3)), 287.3, 1e-15);
  CHECK_REL(std::sin(30.0 * units::deg), 0.5, 1e-15);
}

namespace {
/// The 44 parameter values of a BADA.GPF, read here by column (6.8.3: 'CD', 1X, A15, 1X, A7, 1X,
/// A16, 1X, A29, 1X, E10.5): name, phase text and value. Independent of badatp's GPF reader.
struct GpfLine {
  std::string name, phases;
  double value;
};
std::vector<GpfLine> gpf_columns(const std::string& path) {
  std::ifstream in(path);
  REQUIRE(in.good());
  std::vector<GpfLine> out;
  auto trim = [](std::string x) {
    x.erase(0, x.find_first_not_of(' '));
    x.erase(x.find_last_not_of(' ') + 1);
    return x;
  };
  for (std::string l; std::getline(in, l);)
    if (l.rfind("CD", 0) == 0 && l.size() >= 84)  // 1-based columns 4-18, 45-73, 75-84
      out.push_back({trim(l.substr(3, 15)), trim(l.substr(44, 29)), std::strtod(l.substr(74, 10).c_str(), nullptr)});
  return out;
}
}  // namespace

TEST_CASE("Globals defaults are the manual's GPF listing (6.8) and section 5", "[core][globals]") {
  // data/BADA.GPF is the manual's 6.8 listing (its values also agree with section 5; data/README.md).
  const auto lines = gpf_columns(std::string(BADATP_DATA_DIR) + "/BADA.GPF");
  REQUIRE(lines.size() == 44);
  const Globals gl;
  // (GPF name, phase text) -> the Globals field it defines.
  const std::vector<std::tuple<std::string, std::string, double>> expected = {
      {"acc_long_max", "to,ic,cl,cr,des,hold,app,lnd", gl.a_l_max_civ_fps2},
      {"acc_norm_max", "to,ic,cl,cr,des,hold,app,lnd", gl.a_n_max_civ_fps2},
      {"ang_bank_nom", "to,lnd", gl.phi_nom_civ_to_ld_deg},
      {"ang_bank_nom", "ic,cl,cr,des,hold,app", gl.phi_nom_civ_others_deg},
      {"ang_bank_nom", "to,ic,cl,cr,des,hold,app,lnd", gl.phi_nom_mil_deg},
      {"ang_bank_max", "to,lnd", gl.phi_max_civ_to_ld_deg},
      {"ang_bank_max", "hold", gl.phi_max_civ_hold_deg},
      {"ang_bank_max", "ic,cl,cr,des,app", gl.phi_max_civ_others_deg},
      {"ang_bank_max", "to,ic,cl,cr,des,hold,app,lnd", gl.phi_max_mil_deg},
      {"C_des_exp", "des", gl.c_des_exp},
      {"C_th_to", "to", gl.c_th_to},
      {"C_th_cr", "cr", gl.c_tcr},
      {"H_max_to", "to", gl.h_max_to_ft},
      {"H_max_ic", "ic", gl.h_max_ic_ft},
      {"H_max_app", "app", gl.h_max_ap_ft},
      {"H_max_ld", "lnd", gl.h_max_ld_ft},
      {"C_v_min", "cr,ic,cl,des,hold,app,lnd", gl.c_vmin},
      {"C_v_min_to", "to", gl.c_vmin_to},
      {"V_cl_1", "cl", gl.v_dcl_kt[0]},
      {"V_cl_2", "cl", gl.v_dcl_kt[1]},
      {"V_cl_3", "cl", gl.v_dcl_kt[2]},
      {"V_cl_4", "cl", gl.v_dcl_kt[3]},
      {"V_cl_5", "cl", gl.v_dcl_kt[4]},
      {"V_cl_6", "cl", gl.v_dcl_kt[5]},
      {"V_cl_7", "cl", gl.v_dcl_kt[6]},
      {"V_cl_8", "cl", gl.v_dcl_kt[7]},
      {"V_des_1", "des", gl.v_ddes_kt[0]},
      {"V_des_2", "des", gl.v_ddes_kt[1]},
      {"V_des_3", "des", gl.v_ddes_kt[2]},
      {"V_des_4", "des", gl.v_ddes_kt[3]},
      {"V_des_5", "des", gl.v_ddes_kt[4]},
      {"V_des_6", "des", gl.v_ddes_kt[5]},
      {"V_des_7", "des", gl.v_ddes_kt[6]},
      {"V_hold_1", "hold", gl.v_hold1_kt},
      {"V_hold_2", "hold", gl.v_hold2_kt},
      {"V_hold_3", "hold", gl.v_hold3_kt},
      {"V_hold_4", "hold", gl.m_hold4},
      {"V_backtrack", "gnd", gl.v_backtrack_kt},
      {"V_taxi", "gnd", gl.v_taxi_kt},
      {"V_apron", "gnd", gl.v_apron_kt},
      {"V_gate", "gnd", gl.v_gate_kt},
      {"C_red_piston", "ic,cl", gl.c_red_piston},
      {"C_red_turbo", "ic,cl", gl.c_red_turbo},
      {"C_red_jet", "ic,cl", gl.c_red_jet}};
  REQUIRE(expected.size() == lines.size());
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const auto& [name, phases, value] = expected[i];
    INFO("GPF line " << i + 1 << ": " << lines[i].name << " " << lines[i].phases << " = " << lines[i].value
                     << "; Globals: " << value);
    CHECK(lines[i].name == name);
    CHECK(lines[i].phases == phases);
    CHECK(value == lines[i].value);
  }
}

// ------------------------------------------------------------------------------------------------
// 3.1 energy share factor

namespace {
// 3.1-6 / 3.1-7 / 3.1-8 typed in from the manual; `tr` multiplies the κ_T term (pressure altitude).
double esf_mach_below(double M, double tr = 1.0) {
  using namespace oracle;
  return 1.0 / (1.0 + gam * R * kT / (2.0 * g) * M * M * tr);
}
double esf_cas(double M, bool below, double tr = 1.0) {
  using namespace oracle;
  const double b = 1.0 + (gam - 1.0) / 2.0 * M * M;
  const double kterm = below ? gam * R * kT / (2.0 * g) * M * M * tr : 0.0;
  return 1.0 / (1.0 + kterm + std::pow(b, -1.0 / (gam - 1.0)) * (std::pow(b, gam / (gam - 1.0)) - 1.0));
}
}  // namespace

TEST_CASE("ESF: the manual's examples, 1.09 at M0.8 constant Mach and 0.85 at M0.6 constant CAS", "[core][esf]") {
  const double f_mach = energy_share_factor(SpeedLaw::ConstantMach, 0.8, false);
  const double f_cas = energy_share_factor(SpeedLaw::ConstantCas, 0.6, false);
  // 3.1 (b): "for a typical Mach number of 0.8 the energy share factor allocated to climb is 1.09".
  CHECK(oracle::printed(f_mach, 2) == "1.09");
  // 3.1 (c): "A Mach number of 0.6 for example yields an energy share factor of 0.85." 3.1-7 gives
  // 0.844879 (checked below against the formula and, in another test, against the definition 3.1-3;
  // the manual's PTD listing prints ESF values consistent with 3.1-7). 0.85 is 0.8449 rounded twice
  // (→ 0.845 → 0.85): it is 0.0051 away, more than half a unit of its last digit. So: the value
  // printed to 3 decimals is 0.845, and it is within 0.006 of the manual's 0.85.
  CHECK(oracle::printed(f_cas, 3) == "0.845");
  CHECK(std::abs(f_cas - 0.85) < 0.006);
  CHECK_REL(f_mach, esf_mach_below(0.8), kRound);
  CHECK_REL(f_cas, esf_cas(0.6, true), kRound);
}

TEST_CASE("ESF: all cases of 3.1", "[core][esf]") {
  for (double M : {0.1, 0.3, 0.5, 0.7, 0.79, 0.85}) {
    INFO("M = " << M);
    // (a) constant Mach above the tropopause: exactly 1 (3.1-5).
    CHECK(energy_share_factor(SpeedLaw::ConstantMach, M, true) == 1.0);
    CHECK_REL(energy_share_factor(SpeedLaw::ConstantMach, M, false), esf_mach_below(M), kRound);  // 3.1-6
    CHECK(energy_share_factor(SpeedLaw::ConstantMach, M, false) > 1.0);
    CHECK_REL(energy_share_factor(SpeedLaw::ConstantCas, M, false), esf_cas(M, true), kRound);  // 3.1-7
    CHECK(energy_share_factor(SpeedLaw::ConstantCas, M, false) < 1.0);
    CHECK_REL(energy_share_factor(SpeedLaw::ConstantCas, M, true), esf_cas(M, false), kRound);  // 3.1-8
    // "apply equally well to descent as to climb"
    CHECK(energy_share_factor(SpeedLaw::ConstantCas, M, false, Phase::Descent) ==
          energy_share_factor(SpeedLaw::ConstantCas, M, false, Phase::Climb));
    // pressure-altitude temperature ratio multiplies the κ_T term only
    CHECK_REL(energy_share_factor(SpeedLaw::ConstantCas, M, false, Phase::Climb, 0.95), esf_cas(M, true, 0.95),
              kRound);
    CHECK_REL(energy_share_factor(SpeedLaw::ConstantMach, M, false, Phase::Climb, 0.95),
              esf_mach_below(M, 0.95), kRound);
  }
  // Accelerating/decelerating: the four constants of 3.1.
  CHECK(energy_share_factor(SpeedLaw::Accelerate, 0.5, false, Phase::Climb) == 0.3);
  CHECK(energy_share_factor(SpeedLaw::Decelerate, 0.5, false, Phase::Descent) == 0.3);
  CHECK(energy_share_factor(SpeedLaw::Decelerate, 0.5, false, Phase::Climb) == 1.7);
  CHECK(energy_share_factor(SpeedLaw::Accelerate, 0.5, false, Phase::Descent) == 1.7);
}

TEST_CASE("ESF formulas equal the definition f = [1 + (V/g) dV/dh]^-1 of 3.1-3", "[core][esf]") {
  // dV/dh is differentiated numerically (central difference, step 0.5 m) on the oracle atmosphere
  // and CAS/TAS formulas. Truncation error ~ (step^2/6)·V'''/V' ~ 1e-9, plus rounding
  // ~ 1e-16·V/step ~ 1e-13 m/s per m: a relative tolerance of 1e-6 on f is ample, and would
  // still catch a wrong exponent or sign in any term (they change f by >= 1e-3).
  constexpr double kDerivative = 1e-6;
  constexpr double dh = 0.5;
  using namespace oracle;
  for (double dT : {0.0, 15.0, -20.0}) {
    for (double h : {500.0, 3000.0, 7000.0, 10000.0, 12500.0, 15000.0}) {
      INFO("dT = " << dT << ", h = " << h);
      const Atm a = bada37(h, dT), lo = bada37(h - dh, dT), hi = bada37(h + dh, dT);
      const bool below = h < 11000.0 + 1000.0 * dT / 6.5;
      // constant CAS 280 kt
      const double vc = 280.0 * KT;
      const double V = cas2tas(vc, a.p, a.rho);
      const double dVdh = (cas2tas(vc, hi.p, hi.rho) - cas2tas(vc, lo.p, lo.rho)) / (2.0 * dh);
      CHECK_REL(energy_share_factor(SpeedLaw::ConstantCas, V / a.a, !below), 1.0 / (1.0 + V / g * dVdh),
                kDerivative);
      // constant Mach 0.78
      const double Vm = 0.78 * a.a;
      const double dVmdh = (0.78 * hi.a - 0.78 * lo.a) / (2.0 * dh);
      CHECK_REL(energy_share_factor(SpeedLaw::ConstantMach, 0.78, !below), 1.0 / (1.0 + Vm / g * dVmdh),
                kDerivative);
      // Pressure altitude h_p: the geometric rate is (T/T_ISA)·dh_p/dt, so 3.1-1 gives
      // dh_p/dt = τ (T−D)V/(mg) · [1 + τ (V/g) dV/dh_p]^-1 with τ = T_ISA/T = (T − ΔT)/T.
      const Atm pa = pressure_altitude(h, dT), plo = pressure_altitude(h - dh, dT),
                phi = pressure_altitude(h + dh, dT);
      const bool below_pa = h < 11000.0;
      const double tau = (pa.T - dT) / pa.T;
      const double Vp = cas2tas(vc, pa.p, pa.rho);
      const double dVpdh = (cas2tas(vc, phi.p, phi.rho) - cas2tas(vc, plo.p, plo.rho)) / (2.0 * dh);
      CHECK_REL(energy_share_factor(SpeedLaw::ConstantCas, Vp / pa.a, !below_pa, Phase::Climb, tau),
                1.0 / (1.0 + tau * Vp / g * dVpdh), kDerivative);
      const Air air_pa = atmosphere(h, Environment{dT, AtmosphereModel::PressureAltitude});
      CHECK_REL(temperature_ratio(air_pa, Environment{dT, AtmosphereModel::PressureAltitude}), tau, kRound);
    }
  }
}

// ------------------------------------------------------------------------------------------------
// 3.2 atmosphere

TEST_CASE("atmosphere: printed constants a_trop 295.07, a0 340.29, exponents 4.25583 and 5.25583", "[core][atmosphere]") {
  // 3.2-10: a_trop = sqrt(γ R T_trop) "leads to" 295.07 m/s.
  const Air trop = atmosphere(12000.0, Environment{});
  CHECK(oracle::printed(trop.a, 2) == "295.07");
  CHECK(oracle::printed(speed_of_sound(216.65), 2) == "295.07");
  // 3.2-11 and 3.2-20: (a0)ISA = 340.29 m/s.
  const Air msl = atmosphere(0.0, Environment{});
  CHECK(oracle::printed(msl.a, 2) == "340.29");
  // 3.2-6 and 3.2-15: −g/(κ_T R) − 1 ≈ 4.25583, −g/(κ_T R) ≈ 5.25583. The exponents the library
  // uses, read off its atmosphere below the tropopause (p/P0 = (T/T0)^n, ρ/ρ0 = (T/T0)^(n−1)): with
  // the manual's own g = 9.80665 and R = 287.05287 they are 5.2558798 and 4.2558798, so the printed
  // approximations hold to 5e-5 (3 decimals), not to their last printed digit (see
  // "pressure_exponent_is_computed_not_5_25583").
  for (double h : {1000.0, 5000.0, 10000.0}) {
    const Air a = atmosphere(h, Environment{}), s = atmosphere(0.0, Environment{});
    const double n_p = std::log(a.p / s.p) / std::log(a.T / s.T), n_rho = std::log(a.rho / s.rho) / std::log(a.T / s.T);
    INFO("h = " << h << ": p exponent " << n_p << ", rho exponent " << n_rho);
    REQUIRE(std::isfinite(n_p));
    CHECK(std::abs(n_p - 5.25583) < 1e-4);
    CHECK(std::abs(n_rho - 4.25583) < 1e-4);
    CHECK(oracle::printed(n_p, 3) == "5.256");
    CHECK(oracle::printed(n_p, 5) == "5.25588");
    CHECK(oracle::printed(n_rho, 5) == "4.25588");
  }
}

TEST_CASE("atmosphere: ISA sea level", "[core][atmosphere]") {
  const Air a = atmosphere(0.0, Environment{});
  CHECK(a.T == 288.15);
  CHECK(a.p == 101325.0);
  CHECK(oracle::printed(a.rho, 3) == "1.225");  // 3.2-8
  CHECK_REL(a.rho, 101325.0 / (287.05287 * 288.15), kRound);
  CHECK_REL(a.a, std::sqrt(1.4 * 287.05287 * 288.15), kRound);
}

TEST_CASE("atmosphere: tropopause just below, at and above 11000 m (ISA), hand-derived", "[core][atmosphere][edge]") {
  const Environment isa{};
  CHECK(tropopause_m(isa) == 11000.0);  // 3.2-1 with ΔT = 0
  // By hand: T(11000) = 288.15 − 6.5·11000/1000 = 216.65 K; p = 101325·(216.65/288.15)^(g/(0.0065 R)).
  const double n = 9.80665 / (0.0065 * 287.05287);
  const double p11 = 101325.0 * std::pow(216.65 / 288.15, n);
  // The published ISA pressure at 11 km geopotential is 22632 Pa (to 1 Pa).
  CHECK(oracle::printed(p11, 0) == "22632");

  const Air at = atmosphere(11000.0, isa);
  CHECK_REL(at.T, 216.65, kRound);
  CHECK_REL(at.p, p11, kRound);
  CHECK_REL(at.rho, p11 / (287.05287 * 216.65), kRound);

  const double below = 11000.0 - 1e-3;
  const Air b = atmosphere(below, isa);
  const double Tb = 288.15 - 6.5 * below / 1000.0;  // 3.2-5
  CHECK_REL(b.T, Tb, kRound);
  CHECK(b.T > 216.65);
  CHECK_REL(b.p, 101325.0 * std::pow(Tb / 288.15, n), kRound);  // 3.2-15
  CHECK_REL(b.rho, 1.225000018124288 * std::pow(Tb / 288.15, n - 1.0), kRound);  // 3.2-6 with ρ0 = P0/(R T0)

  const double above = 11000.0 + 1e-3;
  const Air c = atmosphere(above, isa);
  CHECK(c.T == 216.65);  // 3.2-4: a constant above the tropopause
  CHECK_REL(c.p, p11 * std::exp(-9.80665 / (287.05287 * 216.65) * 1e-3), kRound);  // 3.2-16
  // continuity across the tropopause (a jump would show as > 1e-7 over 2 mm)
  CHECK(std::abs(c.p - b.p) / p11 < 1e-6);
  CHECK(std::abs(c.rho - b.rho) / at.rho < 1e-6);

  // Well above: h = 15000 m, by hand 3.2-16 and 3.2-9.
  const Air d = atmosphere(15000.0, isa);
  const double e = std::exp(-9.80665 / (287.05287 * 216.65) * 4000.0);
  CHECK(d.T == 216.65);
  CHECK_REL(d.p, p11 * e, kRound);
  CHECK_REL(d.rho, p11 / (287.05287 * 216.65) * e, kRound);
  CHECK(oracle::printed(d.a, 2) == "295.07");
}

TEST_CASE("atmosphere: oracle agreement over altitude and ΔT (Bada37 as printed, pressure altitude)", "[core][atmosphere]") {
  for (double dT : {-30.0, -12.5, 0.0, 7.0, 15.0, 30.0}) {
    for (double h = 0.0; h <= 20000.0; h += 250.0) {
      INFO("dT = " << dT << ", h = " << h);
      const Air a = atmosphere(h, Environment{dT, AtmosphereModel::Bada37});
      const oracle::Atm o = oracle::bada37(h, dT);
      CHECK_REL(a.T, o.T, kRound);
      CHECK_REL(a.p, o.p, kRound);
      CHECK_REL(a.rho, o.rho, kRound);  // library p/(RT) vs manual power law 3.2-6/3.2-7/3.2-9
      CHECK_REL(a.a, o.a, kRound);
      const Air b = atmosphere(h, Environment{dT, AtmosphereModel::PressureAltitude});
      const oracle::Atm q = oracle::pressure_altitude(h, dT);
      CHECK_REL(b.T, q.T, kRound);
      CHECK_REL(b.p, q.p, kRound);
      CHECK_REL(b.rho, q.rho, kRound);
      CHECK_REL(b.a, q.a, kRound);
    }
  }
}

TEST_CASE("atmosphere: ISA tropopause shifts with ΔT in Bada37 (3.2-1), not in PressureAltitude", "[core][atmosphere][edge]") {
  for (double dT : {-20.0, -6.5, 15.0, 25.0}) {
    INFO("dT = " << dT);
    const Environment e37{dT, AtmosphereModel::Bada37};
    const double ht = 11000.0 + 1000.0 * dT / 6.5;  // 3.2-1
    CHECK_REL(tropopause_m(e37), ht, 1e-15);
    CHECK(tropopause_m(Environment{dT, AtmosphereModel::PressureAltitude}) == 11000.0);
    // T reaches 216.65 K at the shifted tropopause: (288.15 + ΔT) − 6.5·ht/1000 = 216.65.
    CHECK_REL(atmosphere(ht - 1e-6, e37).T, 216.65, 1e-10);
    CHECK(atmosphere(ht + 1e-6, e37).T == 216.65);
    CHECK(atmosphere(ht - 1.0, e37).T > 216.65);
  }
  // ΔT = +15 K: tropopause at 11000 + 1000·15/6.5 = 13307.692… m
  CHECK(oracle::printed(tropopause_m(Environment{15.0, AtmosphereModel::Bada37}), 3) == "13307.692");
}

TEST_CASE("atmosphere: Bada37 and PressureAltitude agree bit for bit at ΔT = 0", "[core][atmosphere]") {
  const Environment e37{0.0, AtmosphereModel::Bada37}, epa{0.0, AtmosphereModel::PressureAltitude};
  std::vector<double> hs;
  for (double h = -500.0; h <= 20000.0; h += 37.5) hs.push_back(h);
  for (double h : {10999.999999, 11000.0, 11000.000001, 0.3048 * 36089.0, 0.3048 * 41000.0}) hs.push_back(h);
  for (double h : hs) {
    INFO("h = " << h);
    const Air a = atmosphere(h, e37), b = atmosphere(h, epa);
    CHECK(a.T == b.T);
    CHECK(a.p == b.p);
    CHECK(a.rho == b.rho);
    CHECK(a.a == b.a);
    CHECK(temperature_ratio(b, epa) == 1.0);
    CHECK(altitude_at_pressure(a.p, e37) == altitude_at_pressure(a.p, epa));
  }
  CHECK(tropopause_m(e37) == tropopause_m(epa));
}

TEST_CASE("atmosphere: ΔT = +15 K, PressureAltitude pressure is ISA pressure, Bada37's is not", "[core][atmosphere]") {
  const Environment e37{15.0, AtmosphereModel::Bada37}, epa{15.0, AtmosphereModel::PressureAltitude},
      isa{0.0, AtmosphereModel::Bada37};
  CHECK_REL(tropopause_m(e37), 11000.0 + 1000.0 * 15.0 / 6.5, 1e-15);
  for (double h : {1000.0, 5000.0, 9000.0, 12000.0, 14000.0}) {
    INFO("h = " << h);
    const Air pa = atmosphere(h, epa), b37 = atmosphere(h, e37), i = atmosphere(h, isa);
    CHECK(pa.p == i.p);                                                      // independent of ΔT
    CHECK_REL(pa.p, oracle::bada37(h, 0.0).p, kRound);
    CHECK_REL(pa.T, oracle::bada37(h, 0.0).T + 15.0, kRound);
    CHECK(std::abs(b37.p - i.p) / i.p > 1e-3);                              // Bada37 pressure moves
    // 3.2-15 with T0 = 288.15 + 15 (3.2-2), or 3.2-16 above the shifted tropopause:
    const double n = 9.80665 / (0.0065 * 287.05287);
    const double T0a = 303.15, ht = 11000.0 + 1000.0 * 15.0 / 6.5;
    const double p_hand = h < ht ? 101325.0 * std::pow((T0a - 0.0065 * h) / T0a, n)
                                 : 101325.0 * std::pow(216.65 / T0a, n) *
                                       std::exp(-9.80665 / (287.05287 * 216.65) * (h - ht));
    CHECK_REL(b37.p, p_hand, kRound);
  }
  // At sea level Bada37's pressure is still P0 (3.2-15 at T = T0).
  CHECK(atmosphere(0.0, e37).p == 101325.0);
  CHECK(atmosphere(0.0, e37).T == 303.15);
}

TEST_CASE("atmosphere: altitude_at_pressure inverts atmosphere", "[core][atmosphere]") {
  for (auto model : {AtmosphereModel::Bada37, AtmosphereModel::PressureAltitude})
    for (double dT : {-30.0, 0.0, 30.0})
      for (double h = 0.0; h <= 16000.0; h += 400.0) {
        const Environment env{dT, model};
        INFO("dT = " << dT << ", h = " << h);
        const double h2 = altitude_at_pressure(atmosphere(h, env).p, env);
        CHECK(std::isfinite(h2));
        CHECK(std::abs(h2 - h) < 1e-6);  // 1 µm: ~1e-10 relative, far above rounding
      }
}

// ------------------------------------------------------------------------------------------------
// 3.2 (e)-(g) airspeeds and crossover

TEST_CASE("airspeed: CAS = TAS at sea level ISA", "[core][airspeed]") {
  const Air msl = atmosphere(0.0, Environment{});
  for (double v_kt = 30.0; v_kt <= 450.0; v_kt += 10.0) {
    const double v = v_kt * oracle::KT;
    CHECK_REL(cas_to_tas(v, msl), v, kRound);
    CHECK_REL(tas_to_cas(v, msl), v, kRound);
  }
}

TEST_CASE("airspeed: CAS→TAS and TAS→CAS match 3.2-12/3.2-13 and round-trip", "[core][airspeed]") {
  for (auto model : {AtmosphereModel::Bada37, AtmosphereModel::PressureAltitude})
    for (double dT : {-30.0, 0.0, 20.0})
      for (double h = 0.0; h <= 15000.0; h += 500.0)
        for (double v_kt : {60.0, 140.0, 250.0, 300.0, 350.0}) {
          INFO("model " << int(model) << " dT " << dT << " h " << h << " v " << v_kt);
          const Environment env{dT, model};
          const Air a = atmosphere(h, env);
          const oracle::Atm o = model == AtmosphereModel::Bada37 ? oracle::bada37(h, dT)
                                                                  : oracle::pressure_altitude(h, dT);
          const double v = v_kt * oracle::KT;
          const double tas = cas_to_tas(v, a);
          CHECK_REL(tas, oracle::cas2tas(v, o.p, o.rho), kRound);
          CHECK_REL(tas_to_cas(v, a), oracle::tas2cas(v, o.p, o.rho), kRound);
          CHECK_REL(tas_to_cas(tas, a), v, kRoundTrip);
          // Mach → TAS → Mach
          const double M = v_kt / 500.0;
          CHECK_REL(tas_to_mach(mach_to_tas(M, a), a), M, kRoundTrip);
          CHECK_REL(mach_to_tas(M, a), M * std::sqrt(1.4 * 287.05287 * o.T), kRound);  // 3.2-17
        }
}

TEST_CASE("crossover altitude of 300 kt / M0.79 by hand (3.2-18 to 3.2-20)", "[core][airspeed][edge]") {
  const double h_ft = oracle::crossover_ft(300.0, 0.79);
  const double h = crossover_altitude_m(300.0 * oracle::KT, 0.79, Environment{});
  CHECK_REL(h / 0.3048, h_ft, kRound);
  CHECK(oracle::printed(h_ft, 1) == "29959.2");  // evaluated independently in Python from the same formulas
  // The manual's A306 PTD (6.7) switches from CAS 300 to M0.79 between FL290 and FL310.
  CHECK(h_ft > 29000.0);
  CHECK(h_ft < 31000.0);
  // Defining property: 300 kt CAS and M0.79 have the same TAS there.
  const Air a = atmosphere(h, Environment{});
  CHECK_REL(cas_to_tas(300.0 * oracle::KT, a), 0.79 * a.a, 1e-10);
}

TEST_CASE("crossover: CAS and Mach give the same TAS at the crossover, also above the tropopause and with ΔT", "[core][airspeed][edge]") {
  struct Pair {
    double v_kt, M;
  };
  // 250 kt / M0.85 crosses above the ISA tropopause (3.2-16 branch).
  for (Pair pr : {Pair{300, 0.79}, Pair{280, 0.76}, Pair{250, 0.85}, Pair{220, 0.55}, Pair{310, 0.84}})
    for (auto model : {AtmosphereModel::Bada37, AtmosphereModel::PressureAltitude})
      for (double dT : {-20.0, 0.0, 20.0}) {
        INFO("V " << pr.v_kt << " M " << pr.M << " model " << int(model) << " dT " << dT);
        const Environment env{dT, model};
        const double h = crossover_altitude_m(pr.v_kt * oracle::KT, pr.M, env);
        const Air a = atmosphere(h, env);
        CHECK_REL(cas_to_tas(pr.v_kt * oracle::KT, a), pr.M * a.a, 1e-10);
        if (model == AtmosphereModel::Bada37 && h < tropopause_m(env))
          CHECK_REL(h / 0.3048, oracle::crossover_ft(pr.v_kt, pr.M, dT), kRound);  // 3.2-18 with T0 = T0,ISA + ΔT
      }
  CHECK(crossover_altitude_m(250.0 * oracle::KT, 0.85, Environment{}) > 11000.0);
}

TEST_CASE("crossover: the A306 climb schedule switches from CAS 300 kt to M0.79 there", "[core][schedule][edge]") {
  const auto ac = oracle::a306();
  const Globals gl;
  const Environment isa{};
  const double h_trans = ft(oracle::crossover_ft(300.0, 0.79));
  const auto below = climb_speed(ac, gl, h_trans - 0.01, 104400.0, isa);
  const auto above = climb_speed(ac, gl, h_trans + 0.01, 104400.0, isa);
  CHECK_FALSE(below.is_mach);
  CHECK(below.vcas == 300.0 * oracle::KT);
  CHECK(above.is_mach);
  CHECK(above.mach == 0.79);
  // same for cruise (310 kt / M0.79) and descent (280 kt / M0.79)
  const double hc = ft(oracle::crossover_ft(310.0, 0.79)), hd = ft(oracle::crossover_ft(280.0, 0.79));
  CHECK_FALSE(cruise_speed(ac, hc - 0.01, isa).is_mach);
  CHECK(cruise_speed(ac, hc + 0.01, isa).is_mach);
  CHECK_FALSE(descent_speed(ac, gl, hd - 0.01, 140000.0, isa).is_mach);
  CHECK(descent_speed(ac, gl, hd + 0.01, 140000.0, isa).is_mach);
  CHECK(descent_speed(ac, gl, hd - 0.01, 140000.0, isa).vcas == 280.0 * oracle::KT);
}

// A speed change flies the TAS of its state: point_speeds() of an acceleration gives that TAS bit for
// bit, with its CAS and Mach, not the TAS converted to CAS and back (which rounds differently for
// some TAS: the test counts them, so it can fail). The integrator's memo (EvalMemo::speeds) and the
// fleet kernel take the same speeds (test_fleet: the fleet equals step() bit for bit).
TEST_CASE("speed_change_flies_its_states_tas_bit_for_bit") {
  using namespace badatp;
  const Air air = generic::atmosphere(3000.0, generic::atmosphere_params(Environment{10.0, AtmosphereModel::Bada37}));
  generic::PointQuery<double, bool> q{};
  int round_trip_differs = 0;
  for (int i = 0; i < 1000; ++i) {
    q.vtas = 120.0 + 0.1234567 * i;
    const generic::Speeds<double> s = generic::point_speeds<SpeedLaw::Accelerate>(q, air);
    const double cas = generic::tas_to_cas(q.vtas, air);
    INFO("vtas " << q.vtas);
    CHECK(s.vtas == q.vtas);
    CHECK(s.vcas == cas);
    CHECK(s.mach == q.vtas / air.a);
    if (generic::cas_to_tas(cas, air) != q.vtas) ++round_trip_differs;
  }
  CHECK(round_trip_differs > 0);
}

// The mode's decisions read a state's CAS (detail::mode_of()). In a CAS band it is the band's CAS
// where the state's TAS is cas_to_tas() of it (a constant-CAS law's state), else tas_to_cas() of
// the TAS: a function of the state and the air, whatever the memo holds (EvalMemo::state_cas()
// saves the conversion back where its speeds() hold the band's CAS). The fleet kernel takes its
// end speeds' CAS, the rule's on every lane it takes (test_fleet: bit for bit with step()); the
// CAS include four below 1 m/s, where the conversion back is too coarse to rule the band's CAS out.
// Fails when: the band's CAS is returned for a TAS it does not give (the next TAS up, or 1 m/s
// off), the conversion back is returned where the band's CAS gives the TAS (counted: they differ
// for some CAS), or the answer depends on what the memo computed before (the band's speeds, or a
// Mach's, computed in another air: the memo's air generation not checked).
TEST_CASE("state_cas_is_the_band_cas_where_it_gives_the_state_tas") {
  using namespace badatp;
  int back_differs = 0, up_differs = 0, mach_other_air_differs = 0, cases = 0;
  for (const double h : {0.0, 3000.0, 9000.0, 12000.0})
    for (const double dT : {-15.0, 0.0, 20.0}) {
      const AtmosphereParams<double> a = generic::atmosphere_params(Environment{dT, AtmosphereModel::Bada37});
      const Air air = generic::atmosphere(h, a);
      for (int i = 0; i < 204; ++i) {
        // the band's CAS [m/s]: airborne speeds, and four below 1 m/s (where the check decides)
        const double c = i < 200 ? 60.0 + 0.987654321 * i : 0.9 * std::pow(0.1, i - 200);
        const double v = generic::cas_to_tas(c, air);
        const double back = generic::tas_to_cas(v, air);
        if (back != c) ++back_differs;
        ++cases;
        generic::PointQuery<double, bool> cas_q{}, other_q{}, mach_q{};
        cas_q.vcas = c;
        other_q.vcas = c + 5.0;
        mach_q.is_mach = true;
        mach_q.mach = v / air.a;
        const double up = std::nextafter(v, HUGE_VAL);
        const double up_back = generic::tas_to_cas(up, air);
        if (up_back != c) ++up_differs;  // (where it is c, the next check cannot tell)
        for (int memo_state = 0; memo_state < 4; ++memo_state) {
          detail::EvalMemo m;
          if (memo_state == 3) {  // the band's own speeds, but in another air (500 m higher)
            m.air_at(h + 500.0, a);
            m.speeds<SpeedLaw::ConstantCas>(cas_q);
          }
          m.air_at(h, a);
          if (memo_state == 1) m.speeds<SpeedLaw::ConstantCas>(cas_q);   // the band's own speeds
          if (memo_state == 2) m.speeds<SpeedLaw::ConstantCas>(other_q);  // another CAS's
          INFO("h " << h << " m, dT " << dT << " K, CAS " << c << " m/s, memo " << memo_state);
          CHECK(m.state_cas(v, c) == c);
          if (generic::cas_to_tas(c, air) != up) CHECK(m.state_cas(up, c) == up_back);
          CHECK(m.state_cas(v + 1.0, c) == generic::tas_to_cas(v + 1.0, air));
        }
        // A Mach's speeds give the CAS of their TAS: cas_of() takes it (the same conversion) in the
        // air they were computed in, not in another (their TAS's CAS 500 m higher is not this one's).
        detail::EvalMemo m;
        m.air_at(h, a);
        const generic::Speeds<double> s = m.speeds<SpeedLaw::ConstantMach>(mach_q);
        CHECK(m.cas_of(s.vtas) == generic::tas_to_cas(s.vtas, air));
        detail::EvalMemo o;
        o.air_at(h + 500.0, a);
        const generic::Speeds<double> so = o.speeds<SpeedLaw::ConstantMach>(mach_q);
        o.air_at(h, a);
        CHECK(o.cas_of(so.vtas) == generic::tas_to_cas(so.vtas, air));
        if (so.vcas != generic::tas_to_cas(so.vtas, air)) ++mach_other_air_differs;
      }
    }
  INFO(back_differs << " of " << cases << " CAS not given back by the conversion of their TAS, " << up_differs
                     << " by that of the next TAS up; " << mach_other_air_differs
                     << " Mach speeds' CAS differ 500 m higher");
  CHECK(back_differs > 0);
  CHECK(up_differs > 0);
  CHECK(mach_other_air_differs > 0);
}
