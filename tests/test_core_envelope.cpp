// Core unit tests, part 2: mass correction (3.4), flight envelope and buffet (3.5, 3.6.2, App. B),
// configuration (3.5 b, 5.6), aerodynamics (3.6.1, 5.3, 5.4), thrust (3.7, 3.8), fuel (3.9),
// speed schedules (4), total-energy model and the control cases of 3.1.
//
// Expected values are derived here by hand from the manual's formulas with the manual's numbers;
// badatp functions appear only as the thing under test.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "badatp/badatp.hpp"
#include "test_core_oracle.hpp"

using namespace badatp;

namespace {
// Same closed-form expression evaluated in a different order in double (see test_core.cpp).
constexpr double kRound = 1e-12;
// A value that is a product/quotient of the same few doubles in either order: a few ulp.
constexpr double kUlps = 1e-15;

constexpr double KT = oracle::KT;
constexpr double FT = oracle::FT;
const Globals gl{};
const Environment isa{};

}  // namespace

// ------------------------------------------------------------------------------------------------
// 3.4 mass correction, 3.5 envelope

TEST_CASE("mass correction V = V_ref sqrt(m/m_ref) (3.4-1)", "[core][envelope]") {
  CHECK(mass_corrected_speed(151.0, 140000.0, 140000.0) == 151.0);
  // The A306 stall speeds of the manual's OPF, at the PTD low mass: 117·sqrt(104400/140000) = 101.035… kt
  const auto ac = oracle::a306();
  const double vs_to = units::mps_to_kt(stall_speed(ac.opf, AeroConfigIndex::TO, 104400.0));
  CHECK(oracle::printed(vs_to, 3) == "101.035");
  // ... which the manual's A306 PTD (6.7, low mass) prints at FL0 as the climb CAS 1.3·V_stall,TO + 5:
  CHECK(oracle::printed(1.3 * vs_to + 5.0, 2) == "136.35");
  // at m_max: 97·sqrt(171700/140000) = 107.42 kt (LD), 167.22 kt (CR)
  CHECK(oracle::printed(units::mps_to_kt(stall_speed(ac.opf, AeroConfigIndex::LD, 171700.0)), 2) == "107.42");
  CHECK(oracle::printed(units::mps_to_kt(stall_speed(ac.opf, AeroConfigIndex::CR, 171700.0)), 2) == "167.22");
}

TEST_CASE("minimum speed coefficients 1.2 in take-off, 1.3 otherwise (3.5-2, 3.5-3, 5.7)", "[core][envelope]") {
  const auto ac = oracle::a306();
  const double m = 140000.0;  // m_ref: no mass correction
  CHECK_REL(min_speed_stall(ac.opf, gl, Configuration::TO, m), 1.2 * 117.0 * KT, kUlps);
  CHECK_REL(min_speed_stall(ac.opf, gl, Configuration::IC, m), 1.3 * 117.0 * KT, kUlps);
  CHECK_REL(min_speed_stall(ac.opf, gl, Configuration::CR, m), 1.3 * 151.0 * KT, kUlps);
  CHECK_REL(min_speed_stall(ac.opf, gl, Configuration::AP, m), 1.3 * 109.0 * KT, kUlps);
  CHECK_REL(min_speed_stall(ac.opf, gl, Configuration::LD, m), 1.3 * 97.0 * KT, kUlps);
  // below 15,000 ft the minimum speed is the stall minimum (3.6.2), whatever the buffet limit
  CHECK_REL(min_speed(ac.opf, gl, Configuration::CR, m, 14999.0 * FT, isa), 1.3 * 151.0 * KT, kUlps);
}

TEST_CASE("maximum altitude h_max/act (3.5-1) for the A306", "[core][envelope][edge]") {
  const auto ac = oracle::a306();
  // h_MO 41000, h_max 31600, G_w 0.141 ft/kg, G_t −67 ft/K, C_Tc,4 6.75 K, m_max 171700 kg.
  CHECK_REL(max_altitude_m(ac.opf, 171700.0, 0.0), 31600.0 * FT, kRound);
  // nominal mass: 31600 + 0.141·(171700 − 140000) = 36069.7 ft
  CHECK_REL(max_altitude_m(ac.opf, 140000.0, 0.0), 36069.7 * FT, kRound);
  // low mass: 31600 + 0.141·67300 = 41089.3 > h_MO → 41000 ft
  CHECK_REL(max_altitude_m(ac.opf, 104400.0, 0.0), 41000.0 * FT, kRound);
  // ΔT = +20: (20 − 6.75)·(−67) = −887.75 ft
  CHECK_REL(max_altitude_m(ac.opf, 171700.0, 20.0), (31600.0 - 887.75) * FT, kRound);
  // (ΔT − C_Tc,4) < 0 is clipped at 0: ΔT = 0, +5 and −30 all give 31600 ft (without the clip,
  // ΔT = 0 would give 31600 + 67·6.75 = 32052.25 ft).
  CHECK_REL(max_altitude_m(ac.opf, 171700.0, 5.0), 31600.0 * FT, kRound);
  CHECK_REL(max_altitude_m(ac.opf, 171700.0, -30.0), 31600.0 * FT, kRound);
}

TEST_CASE("h_max = 0 in the OPF: maximum altitude is always h_MO (3.5 a)", "[core][envelope][edge]") {
  const auto px = oracle::piston();  // h_max = 0, h_MO = 12000 ft
  for (double m : {613.0, 900.0, 1100.0})
    for (double dT : {-30.0, 0.0, 30.0}) CHECK(max_altitude_m(px.opf, m, dT) == 12000.0 * FT);
  auto a = oracle::a306();
  a.opf.h_max_ft = 0.0;
  CHECK(max_altitude_m(a.opf, 171700.0, 25.0) == 41000.0 * FT);
}

namespace {
// Lowest positive root of k M^3 − C_Lbo M^2 + W/(S p 0.583) (3.6-6) by bisection. f(0) > 0 and f
// decreases on (0, 2 C_Lbo/(3k)), so a sign change on that interval brackets the lowest root.
double buffet_bisection(double k, double clbo, double W, double S, double p) {
  auto f = [&](double M) { return k * M * M * M - clbo * M * M + W / (S * p * 0.583); };
  double lo = 0.0, hi = 2.0 * clbo / (3.0 * k);
  if (!(f(hi) < 0.0)) return std::nan("");
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (f(mid) > 0.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}
}  // namespace

TEST_CASE("buffet onset: Appendix B as printed has no real roots, the corrected sign matches a bisection root", "[core][envelope][buffet]") {
  const auto ac = oracle::a306();
  const double k = 1.029, clbo = 1.53, S = 260.0, m = 171700.0, W = m * 9.80665;
  const double p = oracle::bada37(35000.0 * FT, 0.0).p;  // FL350 (PTD prints 23842 Pa)
  CHECK(oracle::printed(p, 0) == "23842");

  // Appendix B as printed: a1 = +C_Lbo/k, a2 = 0, a3 = (W/S)/(0.583 P k).
  const double a1 = clbo / k, a3 = W / S / (0.583 * p * k);
  const double Q = -a1 * a1 / 9.0, R = (-27.0 * a3 - 2.0 * a1 * a1 * a1) / 54.0;
  CHECK(Q * Q * Q + R * R > 0.0);  // D > 0: one real root only — contradicts "D is always < 0"
  // With the sign that follows from dividing 3.6-6 by k (a1 = −C_Lbo/k) the discriminant is negative.
  const double Rc = (-27.0 * a3 + 2.0 * a1 * a1 * a1) / 54.0;
  CHECK(Q * Q * Q + Rc * Rc < 0.0);

  const double M_ref = buffet_bisection(k, clbo, W, S, p);
  const double M_b = buffet_onset_mach(ac.opf, m, p);
  REQUIRE(std::isfinite(M_ref));
  CHECK_REL(M_b, M_ref, 1e-10);  // bisection to 2^-200; the trigonometric formula to ~1e-14
  CHECK(M_b > 0.0);
  CHECK(M_b < 2.0 * clbo / (3.0 * k));  // the lower positive root (below the cubic's local minimum)
  // minimum speed at FL350/m_max: MAX(V_min,stall, M_b as CAS) (3.6.2)
  const oracle::Atm o = oracle::bada37(35000.0 * FT, 0.0);
  const double v_buffet = oracle::tas2cas(M_ref * o.a, o.p, o.rho);
  const double v_stall = 1.3 * 151.0 * KT * std::sqrt(m / 140000.0);
  CHECK_REL(min_speed(ac.opf, gl, Configuration::CR, m, 35000.0 * FT, isa), std::max(v_stall, v_buffet), 1e-9);
  CHECK(v_buffet > v_stall);  // at FL350/m_max the buffet limit governs
}

TEST_CASE("buffet onset above the buffet ceiling: NaN, and min_speed +inf", "[core][envelope][buffet][edge]") {
  const auto ac = oracle::a306();
  // The cubic has three real roots only while 27 a3 < 4 a1^3, i.e. p > 27 (W/S) / (4·0.583 k (C_Lbo/k)^3).
  const double m = 171700.0, W = m * 9.80665;
  const double p_ceiling = 27.0 * (W / 260.0) / (4.0 * 0.583 * 1.029 * std::pow(1.53 / 1.029, 3));
  for (double fl : {370.0, 390.0, 410.0}) {
    const double p = oracle::bada37(fl * 100.0 * FT, 0.0).p;
    INFO("FL" << fl << " p = " << p << " ceiling p = " << p_ceiling);
    REQUIRE(p < p_ceiling);
    CHECK(std::isnan(buffet_bisection(1.029, 1.53, W, 260.0, p)));
    CHECK(std::isnan(buffet_onset_mach(ac.opf, m, p)));
    const double v = min_speed(ac.opf, gl, Configuration::CR, m, fl * 100.0 * FT, isa);
    CHECK(std::isinf(v));
    CHECK(v > 0.0);
  }
  // and no buffet data (C_Lbo = k = 0): NaN onset, stall minimum at any altitude
  auto nb = ac;
  nb.opf.c_lbo = 0.0, nb.opf.k_buffet = 0.0;
  CHECK(std::isnan(buffet_onset_mach(nb.opf, m, 20000.0)));
  CHECK_REL(min_speed(nb.opf, gl, Configuration::CR, m, 41000.0 * FT, isa),
            1.3 * 151.0 * KT * std::sqrt(171700.0 / 140000.0), kRound);
}

TEST_CASE("VMO/MMO: maximum speed is the lower of VMO and MMO as CAS", "[core][envelope]") {
  const auto ac = oracle::a306();  // VMO 335 kt, MMO 0.82
  CHECK(max_speed(ac.opf, 10000.0 * FT, isa) == 335.0 * KT);
  const oracle::Atm o = oracle::bada37(39000.0 * FT, 0.0);
  CHECK_REL(max_speed(ac.opf, 39000.0 * FT, isa), oracle::tas2cas(0.82 * o.a, o.p, o.rho), kRound);
}

// ------------------------------------------------------------------------------------------------
// 3.5 (b) configurations

TEST_CASE("climb configuration: TO below 400 ft AGL, IC below 2000 ft, CR above (3.5 b, 5.6)", "[core][configuration][edge]") {
  CHECK(climb_configuration(0.0, gl) == Configuration::TO);
  CHECK(climb_configuration(399.99 * FT, gl) == Configuration::TO);
  CHECK(climb_configuration(400.01 * FT, gl) == Configuration::IC);
  CHECK(climb_configuration(1999.99 * FT, gl) == Configuration::IC);
  CHECK(climb_configuration(2000.01 * FT, gl) == Configuration::CR);
  // heights are above the departure field: field at 1000 m, 300 ft above it is still TO
  const auto ac = oracle::a306();
  PointOptions opt;
  opt.h_field_m = 1000.0;
  CHECK(point_performance(ac, gl, Phase::Climb, 1000.0 + 300.0 * FT, 140000.0, isa, opt).config == Configuration::TO);
  CHECK(point_performance(ac, gl, Phase::Climb, 1000.0 + 1500.0 * FT, 140000.0, isa, opt).config == Configuration::IC);
  CHECK(point_performance(ac, gl, Phase::Climb, 1000.0 + 2500.0 * FT, 140000.0, isa, opt).config == Configuration::CR);
}

TEST_CASE("descent configuration rules of 3.5 (b) with the A306 stall speeds", "[core][configuration][edge]") {
  const auto ac = oracle::a306();
  const double m = 140000.0;
  // V_min,CR + 10 kt = 1.3·151 + 10 = 206.3 kt; V_min,AP + 10 kt = 1.3·109 + 10 = 151.7 kt.
  const double cr10 = 206.3 * KT, ap10 = 151.7 * KT;
  auto cfg = [&](double h_ft, double v) { return descent_configuration(h_ft * FT, v, m, ac.opf, gl); };
  // above H_max,AP (8000 ft): CR whatever the speed
  CHECK(cfg(8000.01, 100.0 * KT) == Configuration::CR);
  // between H_max,LD and H_max,AP: AP when V < V_min,CR + 10, else CR
  CHECK(cfg(7999.99, cr10 - 0.01) == Configuration::AP);
  CHECK(cfg(7999.99, cr10 + 0.01) == Configuration::CR);
  CHECK(cfg(3000.01, 120.0 * KT) == Configuration::AP);  // LD only below H_max,LD
  // below H_max,LD (3000 ft): LD when V < V_min,AP + 10; AP while V ≥ V_min,AP + 10 (and < V_min,CR + 10)
  CHECK(cfg(2999.99, ap10 - 0.01) == Configuration::LD);
  CHECK(cfg(2999.99, ap10 + 0.01) == Configuration::AP);
  CHECK(cfg(2999.99, cr10 + 0.01) == Configuration::CR);
}

TEST_CASE("descent configuration of the demo J2M (LD at FL0, AP at FL15 and FL20, CR at FL30), by hand", "[core][configuration][edge]") {
  // J2M: m_ref 58 t, (V_stall) CR 152, AP 115, LD 109 kt. Nominal mass = m_ref: no mass correction.
  // Thresholds: V_min,AP + 10 = 1.3·115 + 10 = 159.5 kt; V_min,CR + 10 = 1.3·152 + 10 = 207.6 kt.
  // Descent schedule (4.3): FL0 1.3·109 + 5 = 146.7 kt < 159.5 and h < 3000 ft → LD;
  // FL15 1.3·109 + 20 = 161.7 kt ≥ 159.5, < 207.6 → AP; FL20 1.3·109 + 50 = 191.7 kt → AP;
  // FL30 min(290, 220) = 220 kt ≥ 207.6 → CR.
  const auto ac = oracle::j2m_like();
  const double m = 58000.0;
  struct Case {
    double fl, v_kt;
    Configuration c;
  };
  for (Case cs : {Case{0, 146.7, Configuration::LD}, Case{15, 161.7, Configuration::AP},
                  Case{20, 191.7, Configuration::AP}, Case{30, 220.0, Configuration::CR}}) {
    INFO("FL" << cs.fl);
    const auto p = point_performance(ac, gl, Phase::Descent, cs.fl * 100.0 * FT, m, isa);
    CHECK_REL(units::mps_to_kt(p.vcas), cs.v_kt, kRound);
    CHECK(p.config == cs.c);
  }
}

// ------------------------------------------------------------------------------------------------
// 3.6 aerodynamics, 5.3, 5.4

TEST_CASE("lift coefficient with bank (3.6-1) and drag by configuration (3.6-2 to 3.6-5)", "[core][aerodynamics]") {
  // (3.6-1 and 3.6-5 by themselves are one-line definitions; they are checked below through the
  // drag of a banked aircraft, which combines them with the polar.)
  const auto ac = oracle::a306();
  const double m = 140000.0, rho = 0.5, v = 200.0, S = 260.0;
  const double cl0 = 2.0 * m * 9.80665 / (rho * v * v * S);
  const double phi = 35.0 * 3.14159265358979323846 / 180.0;
  // drag coefficients of the A306 polars
  const double cl = 0.6;
  CHECK_REL(drag_coefficient(ac.opf, Configuration::CR, cl), 0.019 + 0.053 * cl * cl, kRound);
  CHECK_REL(drag_coefficient(ac.opf, Configuration::TO, cl), 0.019 + 0.053 * cl * cl, kRound);  // 3.6-2 "all situations except AP/LD"
  CHECK_REL(drag_coefficient(ac.opf, Configuration::IC, cl), 0.019 + 0.053 * cl * cl, kRound);
  CHECK_REL(drag_coefficient(ac.opf, Configuration::AP, cl), 0.038031 + 0.044932 * cl * cl, kRound);  // 3.6-3
  CHECK_REL(drag_coefficient(ac.opf, Configuration::LD, cl), 0.078935 + 0.0225 + 0.044822 * cl * cl, kRound);  // 3.6-4
  // 3.6-5 and the combination, with bank
  const double cd = 0.019 + 0.053 * std::pow(cl0 / std::cos(phi), 2);
  CHECK_REL(drag(ac.opf, gl, Configuration::CR, m, rho, v, phi), cd * rho * v * v * S / 2.0, kRound);
}

TEST_CASE("non-clean data all zero: the clean polar is used in AP and LD (3.6.1)", "[core][aerodynamics][edge]") {
  const auto px = oracle::piston();  // AP/LD CD0/CD2 = 0, gear CD0 = 0
  CHECK_FALSE(has_non_clean_data(px.opf));
  for (auto c : {Configuration::AP, Configuration::LD})
    CHECK_REL(drag_coefficient(px.opf, c, 0.5), 0.016 + 0.042 * 0.25, kRound);
  // any one non-zero coefficient makes the data non-clean
  auto g = px;
  g.opf.cd0_gear = 0.02;
  CHECK(has_non_clean_data(g.opf));
  CHECK_REL(drag_coefficient(g.opf, Configuration::LD, 0.5), 0.0 + 0.02 + 0.0, kRound);
  CHECK(has_non_clean_data(oracle::a306().opf));
}

TEST_CASE("expedited descent drag is 1.6 times the nominal drag (5.4-1)", "[core][aerodynamics]") {
  const auto ac = oracle::a306();
  // by hand: C_L = 2 m g / (ρ V² S), the polars of the A306 OPF (LD with the gear), times 1.6
  const double cl = 2.0 * 140000.0 * 9.80665 / (0.6 * 150.0 * 150.0 * 260.0), q = 0.6 * 150.0 * 150.0 * 260.0 / 2.0;
  const double cd[] = {0.019 + 0.053 * cl * cl, 0.038031 + 0.044932 * cl * cl, 0.078935 + 0.0225 + 0.044822 * cl * cl};
  int i = 0;
  for (auto c : {Configuration::CR, Configuration::AP, Configuration::LD})
    CHECK_REL(drag(ac.opf, gl, c, 140000.0, 0.6, 150.0, 0.0, true), 1.6 * cd[i++] * q, kRound);
  // through the point calculation (descent at FL200)
  PointOptions opt;
  opt.expedited = true;
  const auto n = point_performance(ac, gl, Phase::Descent, 20000.0 * FT, 140000.0, isa);
  const auto e = point_performance(ac, gl, Phase::Descent, 20000.0 * FT, 140000.0, isa, opt);
  CHECK_REL(e.drag_N, 1.6 * n.drag_N, kUlps);
  CHECK(e.rocd_mps < n.rocd_mps);
}

TEST_CASE("rate of turn g/V tan(phi) (5.3-1)", "[core][aerodynamics]") {
  // 250 kt TAS at 25° bank: 9.80665/128.61 · 0.46631 = 0.035556 rad/s = 2.0372 °/s
  CHECK(oracle::printed(rate_of_turn(250.0 * KT, 25.0 * 3.14159265358979323846 / 180.0) * 180.0 /
                            3.14159265358979323846, 4) == "2.0372");
}

// ------------------------------------------------------------------------------------------------
// 3.7 thrust, 3.8 reduced power

TEST_CASE("max climb thrust laws (3.7-1 to 3.7-3), h in ft and TAS in kt", "[core][thrust]") {
  const auto jet = oracle::a306(), tp = oracle::turboprop(), px = oracle::piston();
  // Jet: 304000·(1 − 10000/44800 + 1.16e-10·10000²)
  CHECK_REL(max_climb_thrust_isa(jet.opf, 10000.0 * FT, 150.0),
            304000.0 * (1.0 - 10000.0 / 44800.0 + 1.16e-10 * 1e8), kRound);
  // Turboprop: 5e6·(1 − 15000/45000)/250 + 2600
  CHECK_REL(max_climb_thrust_isa(tp.opf, 15000.0 * FT, 250.0 * KT), 5.0e6 * (1.0 - 15000.0 / 45000.0) / 250.0 + 2600.0,
            kRound);
  // Piston: 1100·(1 − 5000/28000) + 9000/100
  CHECK_REL(max_climb_thrust_isa(px.opf, 5000.0 * FT, 100.0 * KT), 1100.0 * (1.0 - 5000.0 / 28000.0) + 9000.0 / 100.0,
            kRound);
  // max cruise = 0.95 · max climb (3.7-8)
  CHECK_REL(max_cruise_thrust(jet.opf, gl, 10000.0 * FT, 150.0, 0.0), 0.95 * 304000.0 * (1.0 - 10000.0 / 44800.0 + 1.16e-10 * 1e8),
            kRound);
}

TEST_CASE("thrust temperature correction: 0 <= (ΔT − C_Tc,4)·C_Tc,5 <= 0.4, C_Tc,5 >= 0 (3.7-4 to 3.7-7)", "[core][thrust][edge]") {
  const auto ac = oracle::a306();  // C_Tc,4 = 6.75 K, C_Tc,5 = 0.00426 1/K
  CHECK(thrust_temperature_factor(ac.opf, 0.0) == 1.0);     // (0 − 6.75)·C_Tc,5 < 0 → 0
  CHECK(thrust_temperature_factor(ac.opf, -30.0) == 1.0);   // never a thrust increase
  CHECK(thrust_temperature_factor(ac.opf, 6.75) == 1.0);
  CHECK_REL(thrust_temperature_factor(ac.opf, 20.0), 1.0 - 13.25 * 0.00426, kRound);
  // the 0.4 cap: (ΔT − 6.75)·0.00426 = 0.4 at ΔT = 100.65 K
  CHECK_REL(thrust_temperature_factor(ac.opf, 150.0), 0.6, kRound);
  CHECK_REL(thrust_temperature_factor(ac.opf, 100.0), 1.0 - 93.25 * 0.00426, kRound);
  auto neg = ac;
  neg.opf.ctc[4] = -0.01;  // C_Tc,5 < 0 is treated as 0 (3.7-7)
  CHECK(thrust_temperature_factor(neg.opf, 30.0) == 1.0);
  // ... also when ΔT_eff < 0, where a negative C_Tc,5 would otherwise give 36.75·0.01 = 0.3675 reduction
  CHECK(thrust_temperature_factor(neg.opf, -30.0) == 1.0);
  const double h = 20000.0 * FT, v = 200.0;
  CHECK_REL(max_climb_thrust(ac.opf, h, v, 20.0),
            304000.0 * (1.0 - 20000.0 / 44800.0 + 1.16e-10 * 20000.0 * 20000.0) * (1.0 - 13.25 * 0.00426), kRound);
}

TEST_CASE("descent thrust: high above h_des, low/app/ld at and below (3.7-9 to 3.7-12)", "[core][thrust][edge]") {
  const auto ac = oracle::a306();  // h_des 8000 ft, C_Tdes low .0073 high .0206 app .12 ld .36
  const double tmax = 100000.0;
  const double hdes = 8000.0 * FT;
  CHECK_REL(descent_thrust(ac.opf, gl, std::nextafter(hdes, 1e9), Configuration::CR, tmax), 0.0206 * tmax, kUlps);
  CHECK_REL(descent_thrust(ac.opf, gl, hdes, Configuration::CR, tmax), 0.0073 * tmax, kUlps);  // h ≤ h_des
  CHECK_REL(descent_thrust(ac.opf, gl, hdes - 1.0, Configuration::AP, tmax), 0.12 * tmax, kUlps);
  CHECK_REL(descent_thrust(ac.opf, gl, hdes - 1.0, Configuration::LD, tmax), 0.36 * tmax, kUlps);
  // Decision (thrust.hpp): AP and LD use their coefficients at any altitude. 3.7-9 read literally
  // would give the high-altitude thrust to an approach above h_des, which happens at a high field
  // (configurations are chosen by height above the field, h_des is an altitude); with non-clean data
  // 3.7.3 keeps h_des ≥ H_max,AP, so at field elevation 0 both readings agree (all demo cells).
  CHECK_REL(descent_thrust(ac.opf, gl, 30000.0 * FT, Configuration::LD, tmax), 0.36 * tmax, kUlps);
  CHECK_REL(descent_thrust(ac.opf, gl, 30000.0 * FT, Configuration::AP, tmax), 0.12 * tmax, kUlps);
}

TEST_CASE("h_des is raised to H_max,AP when non-clean data exist (3.7.3 note)", "[core][thrust][edge]") {
  auto ac = oracle::turboprop();  // non-clean data; set h_des below H_max,AP = 8000 ft
  ac.opf.h_des_ft = 5000.0;
  ac.opf.ctdes_low = 0.02, ac.opf.ctdes_high = 0.005;
  CHECK(descent_thrust_altitude_m(ac.opf, gl) == 8000.0 * FT);
  CHECK_REL(descent_thrust(ac.opf, gl, 6000.0 * FT, Configuration::CR, 1000.0), 20.0, kUlps);  // low, not high
  CHECK_REL(descent_thrust(ac.opf, gl, 8001.0 * FT, Configuration::CR, 1000.0), 5.0, kUlps);
  // without non-clean data h_des stays as given
  auto clean = oracle::piston();
  clean.opf.h_des_ft = 2000.0;
  CHECK(descent_thrust_altitude_m(clean.opf, gl) == 2000.0 * FT);
  CHECK(descent_thrust(clean.opf, gl, 6000.0 * FT, Configuration::CR, 1000.0) == clean.opf.ctdes_high * 1000.0);
}

TEST_CASE("reduced climb power (3.8-1): coefficient by engine type and the 0.8 h_max/act cut-off", "[core][thrust][edge]") {
  const auto a = oracle::a306();
  // C_red jet 0.15: 1 − 0.15·(171700 − 104400)/(171700 − 87000) = 0.88081… (PTD prints 0.88)
  const double c_lo = 1.0 - 0.15 * (171700.0 - 104400.0) / (171700.0 - 87000.0);
  CHECK_REL(reduced_climb_power(a.opf, gl, 0.0, 104400.0, 0.0), c_lo, kRound);
  CHECK(oracle::printed(c_lo, 2) == "0.88");
  CHECK(reduced_climb_power(a.opf, gl, 0.0, 171700.0, 0.0) == 1.0);  // m = m_max: no reduction
  // cut-off: h_max/act(104400) = 41000 ft; 0.8·41000 = 32800 ft. Strictly below → reduced.
  const double h_cut = 0.8 * (41000.0 * FT);
  CHECK_REL(reduced_climb_power(a.opf, gl, std::nextafter(h_cut, 0.0), 104400.0, 0.0), c_lo, kRound);
  CHECK(reduced_climb_power(a.opf, gl, h_cut, 104400.0, 0.0) == 1.0);
  // turboprop 0.25, piston 0
  const auto tp = oracle::turboprop();
  CHECK_REL(reduced_climb_power(tp.opf, gl, 0.0, 15000.0, 0.0), 1.0 - 0.25 * (23000.0 - 15000.0) / (23000.0 - 13000.0),
            kRound);
  const auto px = oracle::piston();
  CHECK(reduced_climb_power(px.opf, gl, 0.0, 736.0, 0.0) == 1.0);
}

// ------------------------------------------------------------------------------------------------
// 3.9 fuel

TEST_CASE("fuel flows (3.9-1 to 3.9-8), TAS in kt, thrust in kN, results kg/min → kg/s", "[core][fuel]") {
  const auto jet = oracle::a306(), tp = oracle::turboprop(), px = oracle::piston();
  const double v = 400.0 * KT, T = 100000.0, h = 20000.0 * FT;
  // jet: η = 0.881·(1 + 400/16900) kg/(min kN); f_nom = η·100 kN
  const double eta_j = 0.881 * (1.0 + 400.0 / 16900.0);
  CHECK_REL(tsfc_kg_per_min_kN(jet.opf, v), eta_j, kRound);
  CHECK_REL(nominal_fuel_flow(jet.opf, T, v) * 60.0, eta_j * 100.0, kRound);
  CHECK_REL(cruise_fuel_flow(jet.opf, T, v) * 60.0, eta_j * 100.0 * 1.038, kRound);
  CHECK_REL(idle_fuel_flow(jet.opf, h) * 60.0, 26.805 * (1.0 - 20000.0 / 45700.0), kRound);
  // turboprop: η = 3.5·(1 − 250/1900)·(250/1000)
  const double vt = 250.0 * KT;
  const double eta_t = 3.5 * (1.0 - 250.0 / 1900.0) * (250.0 / 1000.0);
  CHECK_REL(tsfc_kg_per_min_kN(tp.opf, vt), eta_t, kRound);
  CHECK_REL(nominal_fuel_flow(tp.opf, 20000.0, vt) * 60.0, eta_t * 20.0, kRound);
  CHECK_REL(cruise_fuel_flow(tp.opf, 20000.0, vt) * 60.0, eta_t * 20.0 * 1.2, kRound);
  CHECK_REL(idle_fuel_flow(tp.opf, h) * 60.0, 7.2 * (1.0 - 20000.0 / 72000.0), kRound);
  // piston: constants C_f1, C_f3, C_f1·C_fcr, independent of thrust, speed and altitude
  CHECK_REL(nominal_fuel_flow(px.opf, 1234.0, 50.0) * 60.0, 0.45, kRound);
  CHECK_REL(idle_fuel_flow(px.opf, 3000.0) * 60.0, 0.31, kRound);
  CHECK_REL(cruise_fuel_flow(px.opf, 1234.0, 50.0) * 60.0, 0.45 * 0.87, kRound);
  CHECK_REL(descent_fuel_flow(px.opf, Configuration::LD, 0.0, 500.0, 40.0) * 60.0, 0.31, kRound);
  // jet descent in clean configuration: idle (3.9-4), whatever the thrust
  CHECK_REL(descent_fuel_flow(jet.opf, Configuration::CR, h, T, v) * 60.0, 26.805 * (1.0 - 20000.0 / 45700.0), kRound);
}

// ------------------------------------------------------------------------------------------------
// 4 speed schedules

TEST_CASE("jet climb schedule bands (4.1) for the A306 at the low mass, by hand", "[core][schedule][edge]") {
  const auto ac = oracle::a306();
  const double m = 104400.0;
  const double base = 1.3 * 117.0 * std::sqrt(m / 140000.0);  // C_Vmin·(V_stall)_TO mass-corrected
  struct Case {
    double h_ft, v_kt;
  };
  for (Case c : {Case{0, base + 5}, Case{1499.9, base + 5}, Case{1500, base + 10}, Case{2999.9, base + 10},
                 Case{3000, base + 30}, Case{4000, base + 60}, Case{5000, base + 80}, Case{5999.9, base + 80},
                 Case{6000, 250}, Case{9999.9, 250}, Case{10000, 300}, Case{29000, 300}}) {
    INFO("h = " << c.h_ft << " ft");
    const auto s = climb_speed(ac, gl, c.h_ft * FT, m, isa);
    CHECK_FALSE(s.is_mach);
    CHECK_REL(s.vcas, c.v_kt * KT, kRound);
  }
  CHECK(climb_speed(ac, gl, 31000.0 * FT, m, isa).is_mach);
  // the manual's PTD (6.7) prints 136.35, 141.35, 161.35, 191.35 kt at FL0, FL15, FL30, FL40
  CHECK(oracle::printed(base + 5, 2) == "136.35");
  CHECK(oracle::printed(base + 60, 2) == "191.35");
}

TEST_CASE("turboprop/piston climb, cruise and descent schedules (4.1-4.3), by hand", "[core][schedule][edge]") {
  const auto tp = oracle::turboprop(), px = oracle::piston();
  const double mt = 20000.0;  // m_ref: no mass correction
  const double bt = 1.3 * 88.0;
  struct Case {
    double h_ft, v_kt;
  };
  // turboprop climb: +20 / +30 / +35, then min(V_cl1 = 180, 250), V_cl2 = 200 from 10000 ft
  for (Case c : {Case{0, bt + 20}, Case{499.9, bt + 20}, Case{500, bt + 30}, Case{1000, bt + 35}, Case{1500, 180},
                 Case{9999.9, 180}, Case{10000, 200}}) {
    INFO("turboprop climb h = " << c.h_ft);
    CHECK_REL(climb_speed(tp, gl, c.h_ft * FT, mt, isa).vcas, c.v_kt * KT, kRound);
  }
  // turboprop cruise: 150, min(230, 180), min(230, 250), V_cr2 = 220 from 10000 ft
  for (Case c : {Case{2999.9, 150}, Case{3000, 180}, Case{6000, 230}, Case{9999.9, 230}, Case{10000, 220}}) {
    INFO("turboprop cruise h = " << c.h_ft);
    CHECK_REL(cruise_speed(tp, c.h_ft * FT, isa).vcas, c.v_kt * KT, kRound);
  }
  // turboprop descent (jet/turboprop table): 1.3·80 + 5/10/20/50, min(200,220), min(200,250), 220
  const double bd = 1.3 * 80.0;
  for (Case c : {Case{0, bd + 5}, Case{1000, bd + 10}, Case{1500, bd + 20}, Case{2000, bd + 50}, Case{3000, 200},
                 Case{6000, 200}, Case{9999.9, 200}, Case{10000, 220}}) {
    INFO("turboprop descent h = " << c.h_ft);
    CHECK_REL(descent_speed(tp, gl, c.h_ft * FT, mt, isa).vcas, c.v_kt * KT, kRound);
  }
  // piston at m = 900 kg: (V_stall)_TO 48 kt and (V_stall)_LD 44 kt corrected by sqrt(900/1050)
  const double mp = 900.0, f = std::sqrt(900.0 / 1050.0);
  for (Case c : {Case{0, 1.3 * 48 * f + 20}, Case{500, 1.3 * 48 * f + 30}, Case{1000, 1.3 * 48 * f + 35}}) {
    INFO("piston climb h = " << c.h_ft);
    CHECK_REL(climb_speed(px, gl, c.h_ft * FT, mp, isa).vcas, std::min(c.v_kt, 80.0) * KT, kRound);
  }
  CHECK_REL(climb_speed(px, gl, 1500.0 * FT, mp, isa).vcas, 80.0 * KT, kRound);
  for (Case c : {Case{0, 1.3 * 44 * f + 5}, Case{500, 1.3 * 44 * f + 10}, Case{1000, 1.3 * 44 * f + 20},
                 Case{1500, 125}, Case{10000, 125}}) {
    INFO("piston descent h = " << c.h_ft);
    CHECK_REL(descent_speed(px, gl, c.h_ft * FT, mp, isa).vcas, c.v_kt * KT, kRound);
  }
  // pistons cruise on the turboprop schedule: 150 → min(110, 180) = 110
  CHECK_REL(cruise_speed(px, 2000.0 * FT, isa).vcas, 150.0 * KT, kRound);
  CHECK_REL(cruise_speed(px, 3000.0 * FT, isa).vcas, 110.0 * KT, kRound);
}

TEST_CASE("speed schedules: jet cruise bands and the 250 kt cap below FL100", "[core][schedule][edge]") {
  auto ac = oracle::a306();
  ac.apf.speeds[1].v_cr1_kt = 280;  // above both caps
  ac.apf.speeds[1].v_cl1_kt = 280;
  for (auto [h_ft, v_kt] : {std::pair{2999.9, 170.0}, {3000.0, 220.0}, {6000.0, 250.0}, {13999.9, 250.0}, {14000.0, 310.0}})
    CHECK_REL(cruise_speed(ac, h_ft * FT, isa).vcas, v_kt * KT, kRound);
  CHECK_REL(climb_speed(ac, gl, 8000.0 * FT, 140000.0, isa).vcas, 250.0 * KT, kRound);
  // user overrides of V1/V2/M (section 4)
  SpeedOverride ov;
  ov.v2_kt = 320, ov.mach = 0.80;
  CHECK_REL(climb_speed(ac, gl, 12000.0 * FT, 140000.0, isa, 0.0, ov).vcas, 320.0 * KT, kRound);
  CHECK(climb_speed(ac, gl, 39000.0 * FT, 140000.0, isa, 0.0, ov).mach == 0.80);
}

TEST_CASE("speed schedules: the top-down ceiling rule of 4.1 and 4.3", "[core][schedule][edge]") {
  // If V_cl1 is below a stall-based band speed, the lower band is capped by the band above it
  // (4.1 note). A306 at m_ref: base = 1.3·117 = 152.1 kt; with V_cl1 = 200 kt the 4000-4999 ft band
  // (base + 60 = 212.1) and the 5000-5999 ft band (232.1) are capped to 200 kt.
  auto ac = oracle::a306();
  ac.apf.speeds[1].v_cl1_kt = 200;
  CHECK_REL(climb_speed(ac, gl, 4500.0 * FT, 140000.0, isa).vcas, 200.0 * KT, kRound);
  CHECK_REL(climb_speed(ac, gl, 5500.0 * FT, 140000.0, isa).vcas, 200.0 * KT, kRound);
  CHECK_REL(climb_speed(ac, gl, 3500.0 * FT, 140000.0, isa).vcas, (152.1 + 30.0) * KT, kRound);
  // descent: V_des1 = 140 kt < 1.3·97 + 50 = 176.1 kt (2000-2999 ft band) → 140 kt there and at 1500 ft
  // (1.3·97 + 20 = 146.1 → 140), while 1000 ft keeps 1.3·97 + 10 = 136.1 kt.
  ac.apf.speeds[1].v_des1_kt = 140;
  CHECK_REL(descent_speed(ac, gl, 2500.0 * FT, 140000.0, isa).vcas, 140.0 * KT, kRound);
  CHECK_REL(descent_speed(ac, gl, 1700.0 * FT, 140000.0, isa).vcas, 140.0 * KT, kRound);
  CHECK_REL(descent_speed(ac, gl, 1200.0 * FT, 140000.0, isa).vcas, 136.1 * KT, kRound);
}

// ------------------------------------------------------------------------------------------------
// 3.1 total-energy model and its three control cases

TEST_CASE("total-energy ROCD (3.1-4, 3.8-2) by hand and its inverse thrust_for_rocd (case c)", "[core][energy]") {
  const double T = 150000.0, D = 80000.0, v = 230.0, m = 140000.0, f = 0.87, cp = 0.93;
  const double rocd = (T - D) * v / (m * 9.80665) * f;  // 3.1-4
  CHECK_REL(rocd_total_energy(T, D, v, m, f), rocd, kRound);
  CHECK_REL(rocd_total_energy(T, D, v, m, f, cp), rocd * cp, kRound);  // 3.8-2
  CHECK_REL(thrust_for_rocd(rocd, D, v, m, f), T, kRound);
  // round trip over a range, including descent (negative ROCD) and the temperature ratio
  for (double rr : {-20.0, -5.0, 0.0, 3.0, 15.0})
    for (double tr : {1.0, 0.94}) {
      const double Treq = thrust_for_rocd(rr, D, v, m, f, tr);
      CHECK(std::isfinite(Treq));
      CHECK(std::abs(rocd_total_energy(Treq, D, v, m, f, 1.0, tr) - rr) <= 1e-12 * std::max(1.0, std::abs(rr)));
    }
}

TEST_CASE("tas_rate (case b) satisfies 3.1-1 and agrees with the ESF split of the power", "[core][energy]") {
  const double T = 150000.0, D = 80000.0, v = 230.0, m = 140000.0, g = 9.80665;
  for (double rocd : {-10.0, 0.0, 5.0, 12.0}) {
    const double a = tas_rate(T, D, v, m, rocd);
    // 3.1-1: (T − D) V = m g dh/dt + m V dV/dt  (residual relative to the power (T − D) V)
    CHECK(std::isfinite(a));
    CHECK(std::abs((T - D) * v - (m * g * rocd + m * v * a)) <= 1e-12 * (T - D) * v);
  }
  // With ROCD from 3.1-4 and ESF f, the acceleration is dV/dt = (g/V)·ROCD·(1/f − 1):
  for (double f : {0.3, 0.85, 1.0, 1.09, 1.7}) {
    const double rocd = rocd_total_energy(T, D, v, m, f);
    CHECK(std::abs(tas_rate(T, D, v, m, rocd) - g / v * rocd * (1.0 / f - 1.0)) <= 1e-12);
  }
  CHECK(tas_rate(T, D, v, m, rocd_total_energy(T, D, v, m, 1.0)) == Approx(0.0).margin(1e-12));
}

namespace {
// 3.1-7 (constant CAS below the tropopause), typed in from the manual.
double esf_constant_cas(double M) {
  using namespace oracle;
  const double b = 1.0 + (gam - 1.0) / 2.0 * M * M;
  return 1.0 / (1.0 + gam * R * kT / (2.0 * g) * M * M + std::pow(b, -1.0 / (gam - 1.0)) * (std::pow(b, gam / (gam - 1.0)) - 1.0));
}
}  // namespace

TEST_CASE("point performance of the A306 at FL200 by hand: climb, cruise T = D, idle descent", "[core][point]") {
  // Every expected value from the manual's formulas and the A306 OPF/APF numbers (section 4 speeds,
  // 3.7-1 thrust, 3.6 drag, 3.1-7 ESF, 3.8-1 reduced power, 3.1-4 ROCD, 3.9 fuel), none from badatp.
  const auto ac = oracle::a306();
  const double h_ft = 20000.0, h = h_ft * FT, m = 140000.0, g = 9.80665, S = 260.0;
  const oracle::Atm o = oracle::bada37(h, 0.0);
  auto t_maxclimb = [&](double) { return 304000.0 * (1.0 - h_ft / 44800.0 + 1.16e-10 * h_ft * h_ft); };  // ΔT = 0
  auto drag_clean = [&](double v) {
    const double cl = 2.0 * m * g / (o.rho * v * v * S);
    return (0.019 + 0.053 * cl * cl) * o.rho * v * v * S / 2.0;
  };
  auto eta = [](double v) { return 0.881 * (1.0 + v / KT / 16900.0); };  // kg/(min kN)

  // climb at V_cl2 = 300 kt (above 10,000 ft, below the 300 kt/M0.79 crossover at 29,959 ft)
  const auto cl = point_performance(ac, gl, Phase::Climb, h, m, isa);
  const double v_cl = oracle::cas2tas(300.0 * KT, o.p, o.rho);
  const double t_cl = t_maxclimb(v_cl), d_cl = drag_clean(v_cl);
  const double cpow = 1.0 - 0.15 * (171700.0 - 140000.0) / (171700.0 - 87000.0);  // 20,000 ft < 0.8·36,069.7 ft
  const double esf_cl = esf_constant_cas(v_cl / o.a);
  CHECK_REL(cl.vtas, v_cl, kRound);
  CHECK_REL(cl.thrust_N, t_cl, kRound);
  CHECK_REL(cl.drag_N, d_cl, kRound);
  CHECK_REL(cl.cpow_red, cpow, kRound);
  CHECK_REL(cl.esf, esf_cl, kRound);
  CHECK_REL(cl.rocd_mps, (t_cl - d_cl) * v_cl * cpow / (m * g) * esf_cl, kRound);
  CHECK_REL(cl.fuel_kgps * 60.0, eta(v_cl) * t_cl / 1000.0, kRound);

  // cruise at V_cr2 = 310 kt: thrust = drag, fuel 3.9-5 with C_fcr = 1.038, no climb
  const auto cr = point_performance(ac, gl, Phase::Cruise, h, m, isa);
  const double v_cr = oracle::cas2tas(310.0 * KT, o.p, o.rho), d_cr = drag_clean(v_cr);
  CHECK_REL(cr.thrust_N, d_cr, kRound);
  CHECK_REL(cr.fuel_kgps * 60.0, eta(v_cr) * d_cr / 1000.0 * 1.038, kRound);
  CHECK(cr.rocd_mps == 0.0);
  CHECK_REL(cr.max_cruise_thrust_N, 0.95 * t_maxclimb(v_cr), kRound);
  CHECK_FALSE(cr.thrust_limited);

  // descent at V_des2 = 280 kt: C_Tdes,high above h_des = 8,000 ft, idle fuel, ROCD from 3.1-4
  const auto de = point_performance(ac, gl, Phase::Descent, h, m, isa);
  const double v_de = oracle::cas2tas(280.0 * KT, o.p, o.rho);
  const double t_de = 0.0206 * t_maxclimb(v_de), d_de = drag_clean(v_de);
  const double rocd_de = (t_de - d_de) * v_de / (m * g) * esf_constant_cas(v_de / o.a);
  CHECK_REL(de.thrust_N, t_de, kRound);
  CHECK_REL(de.rocd_mps, rocd_de, kRound);
  CHECK(de.rocd_mps < 0.0);
  CHECK_REL(de.fuel_kgps * 60.0, 26.805 * (1.0 - h_ft / 45700.0), kRound);  // idle (3.9-4)
  // flight-path angle: sin γ = ROCD/TAS (5.2-3), from the hand-computed ROCD
  CHECK_REL(de.gamma_rad(), std::asin(rocd_de / v_de), 1e-11);
}
