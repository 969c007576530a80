// Independent reference arithmetic for the core tests, written from the BADA 3.7 User Manual
// (EEC report 2009-003, sections 3.1-3.9; equations cited by number) with the manual's literal
// numbers. Nothing here includes or calls badatp's atmosphere/airspeed code: these functions are
// the "second opinion" the core is compared with. Also: small hand-built aircraft models (a turboprop, a piston and the
// few fields of a J2M-like jet) used by several test files.
#pragma once

#include <algorithm>
#include <cmath>
#include <string>

#include <fmt/format.h>

#include "badatp/loader.hpp"
#include "badatp/model/aircraft.hpp"
#include "badatp/model/phase.hpp"

namespace oracle {

// Section 3.1 / 3.2 constants, typed in from the manual (not taken from badatp::constants).
inline constexpr double g = 9.80665;      // 3.1-1
inline constexpr double R = 287.05287;    // 3.1-6
inline constexpr double gam = 1.4;        // 3.1-6
inline constexpr double kT = -0.0065;     // 3.1-6 [K/m]
inline constexpr double T0 = 288.15;      // 3.2-3
inline constexpr double Ttrop = 216.65;   // 3.2-4
inline constexpr double P0 = 101325.0;    // 3.2-12
inline constexpr double KT = 1852.0 / 3600.0;  // knot [m/s] (1 NM = 1852 m, exact)
inline constexpr double FT = 0.3048;           // foot [m] (exact)
inline constexpr double mu = (gam - 1.0) / gam;  // 3.2-14

/// (ρ0)ISA used in the CAS/TAS formulas: P0/(R T0), as EUROCONTROL's demo tables need (test
/// "cas_tas_uses_rho0_from_p0_over_R_T0"; the manual prints 1.225 in 3.2-8).
inline double rho0_isa() { return P0 / (R * T0); }
/// Exponent −g/(κ_T R) of 3.2-15 (the manual prints ≈ 5.25583).
inline double n_p() { return -g / (kT * R); }

struct Atm {
  double T, p, rho, a;
};

/// BADA 3.7 section 3.2 exactly as printed: tropopause 3.2-1, T 3.2-2/3.2-5 (h in metres),
/// density 3.2-6/3.2-7/3.2-9 (the power law, not p/(RT)), pressure 3.2-15/3.2-16,
/// a = sqrt(γ R T) (3.2-17). (ρ0)ISA is `rho0_isa_value`.
inline Atm bada37(double h_m, double dT, double rho0_isa_value = rho0_isa()) {
  const double h_trop = 11000.0 + 1000.0 * dT / 6.5;            // 3.2-1
  const double T0a = T0 + dT;                                    // 3.2-2
  const double rho0 = rho0_isa_value * T0 / T0a;                 // 3.2-7
  const double n = n_p();
  Atm r{};
  if (h_m < h_trop) {
    r.T = T0a - 6.5 * h_m / 1000.0;                              // 3.2-5
    r.p = P0 * std::pow(r.T / T0a, n);                           // 3.2-15
    r.rho = rho0 * std::pow(r.T / T0a, n - 1.0);                 // 3.2-6
  } else {
    r.T = Ttrop;                                                 // 3.2-4
    const double p_trop = P0 * std::pow(Ttrop / T0a, n);
    const double rho_trop = rho0 * std::pow(Ttrop / T0a, n - 1.0);
    const double e = std::exp(-(g / (R * Ttrop)) * (h_m - h_trop));
    r.p = p_trop * e;                                            // 3.2-16
    r.rho = rho_trop * e;                                        // 3.2-9
  }
  r.a = std::sqrt(gam * R * r.T);                                // 3.2-17
  return r;
}

/// Pressure-altitude reading: ISA pressure whatever ΔT is, T = T_ISA + ΔT, ρ = p/(R T).
inline Atm pressure_altitude(double h_m, double dT) {
  Atm r = bada37(h_m, 0.0);
  r.T += dT;
  r.rho = r.p / (R * r.T);
  r.a = std::sqrt(gam * R * r.T);
  return r;
}

/// 3.2-12: TAS [m/s] from CAS [m/s].
inline double cas2tas(double vcas, double p, double rho, double rho0 = rho0_isa()) {
  const double inner = std::pow(1.0 + mu / 2.0 * rho0 / P0 * vcas * vcas, 1.0 / mu) - 1.0;
  return std::sqrt(2.0 * p / (mu * rho) * (std::pow(1.0 + P0 / p * inner, mu) - 1.0));
}
/// 3.2-13: CAS [m/s] from TAS [m/s].
inline double tas2cas(double vtas, double p, double rho, double rho0 = rho0_isa()) {
  const double inner = std::pow(1.0 + mu / 2.0 * rho / p * vtas * vtas, 1.0 / mu) - 1.0;
  return std::sqrt(2.0 * P0 / (mu * rho0) * (std::pow(1.0 + p / P0 * inner, mu) - 1.0));
}

/// Crossover altitude [ft] below the tropopause, 3.2-18 to 3.2-20, (a0)ISA = sqrt(γ R T0).
inline double crossover_ft(double vcas_kt, double mach, double dT = 0.0) {
  const double a0 = std::sqrt(gam * R * T0);
  const double v = vcas_kt * KT;
  const double e = gam / (gam - 1.0);
  const double delta = (std::pow(1.0 + (gam - 1.0) / 2.0 * (v / a0) * (v / a0), e) - 1.0) /
                       (std::pow(1.0 + (gam - 1.0) / 2.0 * mach * mach, e) - 1.0);  // 3.2-20
  const double theta = std::pow(delta, -kT * R / g);                                // 3.2-19
  return 1000.0 / (0.3048 * 6.5) * ((T0 + dT) * (1.0 - theta));                     // 3.2-18
}

// ---------------------------------------------------------------------------------------------
// The forces of one flight condition, sections 3.4-3.9 and 5 (OPF values in the file's units,
// converted here next to the equation). Where the demo tables settle a point the manual leaves
// open, the comment says so ("demo tables"); the choice is the tables', not badatp's.

// Section 5 values as printed (the defaults of BADA.GPF).
inline constexpr double C_Tcr = 0.95;                                   // 5.5
inline constexpr double C_des_exp = 1.6;                                // 5.4
inline constexpr double H_max_TO_ft = 400, H_max_IC_ft = 2000;          // 5.6
inline constexpr double H_max_AP_ft = 8000, H_max_LD_ft = 3000;         // 5.6
inline constexpr double C_vmin = 1.3, C_vmin_TO = 1.2;                  // 5.7
/// 5.11: C_red by engine type.
inline double C_red(badatp::EngineType e) {
  return e == badatp::EngineType::Jet ? 0.15 : e == badatp::EngineType::Turboprop ? 0.25 : 0.0;
}

/// (T_max climb)_ISA [N], 3.7-1 (jet), 3.7-2 (turboprop), 3.7-3 (piston): h in ft, V_TAS in kt.
inline double t_max_climb_isa(const badatp::Opf& o, double h_m, double vtas_mps) {
  const double h = h_m / FT, v = vtas_mps / KT;
  const auto& c = o.ctc;
  switch (o.engine) {
    case badatp::EngineType::Jet: return c[0] * (1.0 - h / c[1] + c[2] * h * h);
    case badatp::EngineType::Turboprop: return c[0] * (1.0 - h / c[1]) / v + c[2];
    case badatp::EngineType::Piston: return c[0] * (1.0 - h / c[1]) + c[2] / v;
  }
  return NAN;
}
/// T_max climb [N] at ΔT_ISA dT [K], 3.7-4 with 3.7-5 … 3.7-7.
inline double t_max_climb(const badatp::Opf& o, double h_m, double vtas_mps, double dT) {
  const double c5 = std::max(0.0, o.ctc[4]);                        // 3.7-7
  const double x = std::min(0.4, std::max(0.0, (dT - o.ctc[3]) * c5));  // 3.7-5, 3.7-6
  return t_max_climb_isa(o, h_m, vtas_mps) * (1.0 - x);             // 3.7-4
}
/// h_max/act [m] at mass m [kg], 3.5-1 (h_MO when the OPF's h_max is 0).
inline double h_max_act_m(const badatp::Opf& o, double m_kg, double dT) {
  if (o.h_max_ft == 0.0) return o.h_mo_ft * FT;
  const double dT_eff = std::max(0.0, dT - o.ctc[3]);
  return std::min(o.h_mo_ft, o.h_max_ft + o.g_t_ft_per_K * dT_eff + o.g_w_ft_per_kg * (o.m_max_t * 1000.0 - m_kg)) * FT;
}
/// C_pow,red [-], 3.8-1: C_red (5.11) strictly below 0.8 h_max/act (3.5-1 at the actual mass), else 0.
inline double c_pow_red(const badatp::Opf& o, double h_m, double m_kg, double dT) {
  const double c_red = h_m < 0.8 * h_max_act_m(o, m_kg, dT) ? C_red(o.engine) : 0.0;
  return 1.0 - c_red * (o.m_max_t - m_kg / 1000.0) / (o.m_max_t - o.m_min_t);
}
/// Whether the OPF has "non-clean" drag data (3.6.1, last paragraph).
inline bool non_clean(const badatp::Opf& o) {
  return o.config[3].cd0 != 0 || o.config[3].cd2 != 0 || o.config[4].cd0 != 0 || o.config[4].cd2 != 0 ||
         o.cd0_gear != 0;
}
/// Drag [N] in configuration c (wings level): C_L 3.6-1, C_D 3.6-2 (clean: also TO/IC, and every
/// configuration without non-clean data), 3.6-3 (AP), 3.6-4 (LD, with the gear), D 3.6-5.
inline double drag(const badatp::Opf& o, badatp::Configuration c, double m_kg, double rho, double vtas) {
  const double cl = 2.0 * m_kg * g / (rho * vtas * vtas * o.s_m2);   // 3.6-1, cos φ = 1
  const auto& cr = o.config[0];
  double cd = cr.cd0 + cr.cd2 * cl * cl;                             // 3.6-2
  if (non_clean(o) && c == badatp::Configuration::AP) cd = o.config[3].cd0 + o.config[3].cd2 * cl * cl;  // 3.6-3
  if (non_clean(o) && c == badatp::Configuration::LD)
    cd = o.config[4].cd0 + o.cd0_gear + o.config[4].cd2 * cl * cl;   // 3.6-4
  return cd * rho * vtas * vtas * o.s_m2 / 2.0;                      // 3.6-5
}
/// Thrust specific fuel consumption η [kg/(min kN)], 3.9-1 (jet), 3.9-2 (turboprop); V_TAS in kt.
inline double eta(const badatp::Opf& o, double vtas_mps) {
  const double v = vtas_mps / KT;
  return o.engine == badatp::EngineType::Jet ? o.cf1 * (1.0 + v / o.cf2) : o.cf1 * (1.0 - v / o.cf2) * (v / 1000.0);
}
/// Nominal fuel flow [kg/s] on thrust T [N], 3.9-3 (jet/turboprop), 3.9-6 (piston).
inline double f_nom(const badatp::Opf& o, double thrust_N, double vtas_mps) {
  if (o.engine == badatp::EngineType::Piston) return o.cf1 / 60.0;
  return eta(o, vtas_mps) * thrust_N / 1000.0 / 60.0;
}
/// Minimum (idle) fuel flow [kg/s], 3.9-4 (h in ft), 3.9-7 (piston).
inline double f_min(const badatp::Opf& o, double h_m) {
  if (o.engine == badatp::EngineType::Piston) return o.cf3 / 60.0;
  return o.cf3 * (1.0 - h_m / FT / o.cf4) / 60.0;
}
/// Cruise fuel flow [kg/s], 3.9-5, 3.9-8.
inline double f_cr(const badatp::Opf& o, double thrust_N, double vtas_mps) {
  if (o.engine == badatp::EngineType::Piston) return o.cf1 * o.cfcr / 60.0;
  return eta(o, vtas_mps) * thrust_N / 1000.0 * o.cfcr / 60.0;
}
/// Descent fuel flow [kg/s]: idle (3.9-4) in CR; in AP/LD the nominal flow on the descent thrust
/// (3.9 note), not below idle (demo tables: max(f_min, f_nom)); pistons f_min throughout (3.9-7).
inline double f_descent(const badatp::Opf& o, badatp::Configuration c, double h_m, double thrust_N, double vtas_mps) {
  if (o.engine == badatp::EngineType::Piston || c == badatp::Configuration::CR) return f_min(o, h_m);
  return std::max(f_min(o, h_m), f_nom(o, thrust_N, vtas_mps));
}
/// Energy share factor at constant speed, 3.1-5 … 3.1-8. `temp_ratio` (T − ΔT)/T multiplies the
/// k_T term in the pressure-altitude reading of later BADA 3 revisions (1 for the 3.7 atmosphere).
inline double esf(double M, bool constant_mach, bool above_trop, double temp_ratio = 1.0) {
  const double kt_term = above_trop ? 0.0 : gam * R * kT / (2.0 * g) * M * M * temp_ratio;
  if (constant_mach) return 1.0 / (1.0 + kt_term);                           // 3.1-5, 3.1-6
  const double b = 1.0 + (gam - 1.0) / 2.0 * M * M;
  const double cas_term = std::pow(b, -1.0 / (gam - 1.0)) * (std::pow(b, gam / (gam - 1.0)) - 1.0);
  return 1.0 / (1.0 + kt_term + cas_term);                                   // 3.1-7, 3.1-8
}
/// V_min,stall [m/s CAS] of configuration c at mass m: 3.5-2/3.5-3 on (V_stall)_c corrected by 3.4-1.
inline double v_min_stall(const badatp::Opf& o, badatp::Configuration c, double m_kg) {
  const int i[] = {2, 1, 0, 3, 4};  // OPF line of TO, IC, CR, AP, LD
  const double cv = c == badatp::Configuration::TO ? C_vmin_TO : C_vmin;
  return cv * o.config[i[static_cast<int>(c)]].vstall_kt * KT * std::sqrt(m_kg / (o.m_ref_t * 1000.0));
}
/// Climb configuration (3.5 (b), 5.6) at height h_agl [m] above the departure field.
inline badatp::Configuration climb_config(double h_agl_m) {
  const double h = h_agl_m / FT;
  return h < H_max_TO_ft ? badatp::Configuration::TO : h < H_max_IC_ft ? badatp::Configuration::IC
                                                                        : badatp::Configuration::CR;
}
/// Descent configuration (3.5 (b), 5.6) at height h_agl [m], CAS [m/s] and mass [kg].
inline badatp::Configuration descent_config(const badatp::Opf& o, double h_agl_m, double vcas, double m_kg) {
  using badatp::Configuration;
  const double h = h_agl_m / FT;
  const bool slow_cr = vcas < v_min_stall(o, Configuration::CR, m_kg) + 10.0 * KT;
  const bool slow_ap = vcas < v_min_stall(o, Configuration::AP, m_kg) + 10.0 * KT;
  if (h < H_max_LD_ft) return slow_ap ? Configuration::LD : slow_cr ? Configuration::AP : Configuration::CR;
  if (h < H_max_AP_ft) return slow_cr ? Configuration::AP : Configuration::CR;
  return Configuration::CR;
}
/// Whether the CAS sits on a speed threshold of descent_config() (within 1e-9 m/s: the rounding of
/// an exact tie, such as the piston schedule's 1.3 (V_stall)_LD + 10 kt against V_min,AP + 10 kt when
/// (V_stall)_AP = (V_stall)_LD) at a height where that threshold decides. The manual's rule then
/// gives the higher configuration (V is not below the threshold); a computed CAS one ulp either side
/// can give either.
inline bool descent_speed_tie(const badatp::Opf& o, double h_agl_m, double vcas, double m_kg) {
  using badatp::Configuration;
  const double h = h_agl_m / FT;
  const auto near = [&](Configuration c) {
    return std::fabs(vcas - (v_min_stall(o, c, m_kg) + 10.0 * KT)) <= 1e-9;
  };
  return (h < H_max_AP_ft && near(Configuration::CR)) || (h < H_max_LD_ft && near(Configuration::AP));
}
/// h_des [m] of 3.7.3: the OPF's, not below H_max,AP where non-clean data exist (3.7.3 note).
inline double h_des_m(const badatp::Opf& o) {
  return (non_clean(o) ? std::max(o.h_des_ft, H_max_AP_ft) : o.h_des_ft) * FT;
}
/// Descent thrust [N] from the max climb thrust [N], as 3.7.3 is printed: C_Tdes,high above h_des
/// (3.7-9), at or below it the coefficient of the configuration (3.7-10 … 3.7-12).
inline double descent_thrust(const badatp::Opf& o, double h_m, badatp::Configuration c, double t_max_climb_N) {
  if (h_m > h_des_m(o)) return o.ctdes_high * t_max_climb_N;                               // 3.7-9
  if (c == badatp::Configuration::LD) return o.ctdes_ld * t_max_climb_N;                  // 3.7-12
  if (c == badatp::Configuration::AP) return o.ctdes_app * t_max_climb_N;                 // 3.7-11
  return o.ctdes_low * t_max_climb_N;                                                     // 3.7-10
}

/// A flight condition as the point calculation sees it: phase, altitude, mass, the air (bada37() or
/// pressure_altitude()), the speed flown and its law, the configuration and ΔT.
struct Condition {
  badatp::Phase phase;
  double h_m, m_kg;
  Atm air;
  double vtas, mach;
  bool constant_mach;
  badatp::Configuration config;
  double dT = 0.0;
  bool pressure_altitude = false;  ///< air is pressure_altitude(): (T − ΔT)/T in the ESF and ROCD
  bool expedited = false;          ///< descent drag × C_des,exp (5.4-1)
  bool reduced_power = true;       ///< C_pow,red in climb (3.8)
};

/// What the manual gives at a condition (control case (a) of 3.1, cruise T = D).
struct Forces {
  double thrust_N, drag_N, fuel_kgps, esf, cpow_red, rocd_mps, t_cruise_max_N;
};

inline Forces forces(const badatp::Opf& o, const Condition& c) {
  using badatp::Phase;
  Forces f{};
  const double t_max = t_max_climb(o, c.h_m, c.vtas, c.dT);
  const double h_trop = c.pressure_altitude ? 11000.0 : 11000.0 + 1000.0 * c.dT / 6.5;  // 3.2-1
  const double temp_ratio = c.pressure_altitude ? (c.air.T - c.dT) / c.air.T : 1.0;
  f.cpow_red = 1.0;
  f.t_cruise_max_N = 0.0;
  if (c.phase == Phase::Climb) {
    f.thrust_N = t_max;
    f.drag_N = drag(o, badatp::Configuration::CR, c.m_kg, c.air.rho, c.vtas);  // demo tables: climb drag clean
    f.fuel_kgps = f_nom(o, f.thrust_N, c.vtas);
    if (c.reduced_power) f.cpow_red = c_pow_red(o, c.h_m, c.m_kg, c.dT);
  } else if (c.phase == Phase::Cruise) {
    f.drag_N = drag(o, badatp::Configuration::CR, c.m_kg, c.air.rho, c.vtas);
    f.thrust_N = f.drag_N;                                                      // 3.7.2
    f.t_cruise_max_N = C_Tcr * t_max;                                            // 3.7-8
    f.fuel_kgps = f_cr(o, f.thrust_N, c.vtas);
  } else {
    f.drag_N = drag(o, c.config, c.m_kg, c.air.rho, c.vtas) * (c.expedited ? C_des_exp : 1.0);  // 5.4-1
    f.thrust_N = descent_thrust(o, c.h_m, c.config, t_max);
    f.fuel_kgps = f_descent(o, c.config, c.h_m, f.thrust_N, c.vtas);
  }
  f.esf = c.phase == Phase::Cruise ? 1.0 : esf(c.mach, c.constant_mach, c.h_m >= h_trop, temp_ratio);
  f.rocd_mps = c.phase == Phase::Cruise
                   ? 0.0
                   : temp_ratio * (f.thrust_N - f.drag_N) * c.vtas * f.cpow_red / (c.m_kg * g) * f.esf;  // 3.1-4, 3.8-2
  return f;
}

/// x rounded to `decimals` and written as a Fortran F (or, with 0 decimals, I) field prints it, without
/// padding. fmt rounds the exact binary value correctly; no manual value is within 1e-3 of a tie.
inline std::string printed(double x, int decimals) {
  if (decimals == 0) return fmt::format("{:.0f}", x);
  return fmt::format("{:.{}f}", x, decimals);
}

/// Checks |a − b| ≤ tol·|b| and that both are finite (a NaN would pass a bare "err > tol" test).
#define CHECK_REL(a, b, tol)                                                                      \
  do {                                                                                            \
    const double a_ = (a), b_ = (b);                                                              \
    INFO(#a << " = " << fmt::format("{:.17g}", a_) << "; " << #b << " = " << fmt::format("{:.17g}", b_) \
            << "; rel. tol " << (tol));                                                           \
    CHECK(std::isfinite(a_));                                                                     \
    CHECK(std::isfinite(b_));                                                                     \
    CHECK(std::abs(a_ - b_) <= (tol) * std::abs(b_));                                             \
  } while (0)

/// The manual's A306 example (data/A306__.OPF/.APF, transcribed from the manual, read by the loader).
inline badatp::AircraftModel a306() {
  badatp::AircraftModel ac;
  ac.opf = badatp::load_opf(std::string(BADATP_DATA_DIR) + "/A306__.OPF");
  ac.apf = badatp::load_apf(std::string(BADATP_DATA_DIR) + "/A306__.APF");
  return ac;
}

// ---------------------------------------------------------------------------------------------
// Hand-built models. Numbers chosen for these tests (plausible magnitudes, not a real aircraft).

/// A twin turboprop with non-clean drag data.
inline badatp::AircraftModel turboprop() {
  badatp::AircraftModel ac;
  auto& o = ac.opf;
  o.actype = "TPX___";
  o.n_engines = 2;
  o.engine = badatp::EngineType::Turboprop;
  o.m_ref_t = 20.0, o.m_min_t = 13.0, o.m_max_t = 23.0, o.m_pyld_t = 7.0, o.g_w_ft_per_kg = 0.8;
  o.vmo_kt = 250, o.mmo = 0.55, o.h_mo_ft = 25000, o.h_max_ft = 22000, o.g_t_ft_per_K = -200;
  o.n_drag_data_sets = 5, o.s_m2 = 61.0;
  o.config[0] = {"CR", "Clean", 105, 0.022, 0.031};
  o.config[1] = {"IC", "Clean", 105, 0.022, 0.031};
  o.config[2] = {"TO", "15", 88, 0.040, 0.030};
  o.config[3] = {"AP", "15", 88, 0.040, 0.030};
  o.config[4] = {"LD", "30", 80, 0.080, 0.030};
  o.cd0_gear = 0.021;
  o.ctc = {5.0e6, 45000.0, 2600.0, 4.0, 0.0085};
  o.ctdes_low = 0.02, o.ctdes_high = 0.005, o.h_des_ft = 10000, o.ctdes_app = 0.02, o.ctdes_ld = 0.24;
  o.v_des_ref_kt = 220, o.m_des_ref = 0.5;
  o.cf1 = 3.5, o.cf2 = 1900, o.cf3 = 7.2, o.cf4 = 72000, o.cfcr = 1.2;
  badatp::ApfSpeeds s;
  s.mass_class = "AV";
  s.v_cl1_kt = 180, s.v_cl2_kt = 200, s.m_cl = 0.50;
  s.v_cr1_kt = 230, s.v_cr2_kt = 220, s.m_cr = 0.50;
  s.m_des = 0.50, s.v_des2_kt = 220, s.v_des1_kt = 200;
  ac.apf.speeds = {s, s, s};
  return ac;
}

/// A single-engine piston without non-clean drag data and with h_max = 0 (max altitude = h_MO).
inline badatp::AircraftModel piston() {
  badatp::AircraftModel ac;
  auto& o = ac.opf;
  o.actype = "PX____";
  o.n_engines = 1;
  o.engine = badatp::EngineType::Piston;
  o.m_ref_t = 1.05, o.m_min_t = 0.613, o.m_max_t = 1.10, o.m_pyld_t = 0.33, o.g_w_ft_per_kg = 0;
  o.vmo_kt = 130, o.mmo = 0.25, o.h_mo_ft = 12000, o.h_max_ft = 0, o.g_t_ft_per_K = 0;
  o.n_drag_data_sets = 5, o.s_m2 = 16.0;
  o.config[0] = {"CR", "Clean", 50, 0.016, 0.042};
  o.config[1] = {"IC", "Clean", 50, 0, 0};
  o.config[2] = {"TO", "Flap25", 48, 0, 0};
  o.config[3] = {"AP", "Flap40", 44, 0, 0};
  o.config[4] = {"LD", "Flap40", 44, 0, 0};
  o.ctc = {1100.0, 28000.0, 9000.0, 0.0, 0.0035};
  o.ctdes_low = 0.16, o.ctdes_high = 0.0, o.h_des_ft = 4400, o.ctdes_app = 0.16, o.ctdes_ld = 0.04;
  o.v_des_ref_kt = 125, o.m_des_ref = 0.24;
  o.cf1 = 0.45, o.cf2 = 0, o.cf3 = 0.31, o.cf4 = 0, o.cfcr = 0.87;
  badatp::ApfSpeeds s;
  s.mass_class = "AV";
  s.v_cl1_kt = 80, s.v_cl2_kt = 80, s.m_cl = 0.24;
  s.v_cr1_kt = 110, s.v_cr2_kt = 110, s.m_cr = 0.24;
  s.m_des = 0.24, s.v_des2_kt = 125, s.v_des1_kt = 125;
  ac.apf.speeds = {s, s, s};
  return ac;
}

/// The fields of EUROCONTROL's demo J2M___ model (pybada demo dataset) that decide its descent
/// configuration near the ground: jet, m_ref 58 t, stall speeds CR/IC/TO/AP/LD 152/131/125/115/109 kt,
/// non-clean data present, descent speeds 290/290/M0.74. Everything else is left at 0 or set to
/// a plausible value only so that the point calculation is finite.
inline badatp::AircraftModel j2m_like() {
  badatp::AircraftModel ac;
  auto& o = ac.opf;
  o.actype = "J2M___";
  o.n_engines = 2;
  o.engine = badatp::EngineType::Jet;
  o.m_ref_t = 58.0, o.m_min_t = 34.82, o.m_max_t = 68.0;
  o.vmo_kt = 340, o.mmo = 0.82, o.h_mo_ft = 37000, o.h_max_ft = 0;
  o.s_m2 = 91.09;
  o.config[0] = {"CR", "Clean", 152, 0.026, 0.045};
  o.config[1] = {"IC", "Flap01", 131, 0.026, 0.048};
  o.config[2] = {"TO", "Flap05", 125, 0.031, 0.045};
  o.config[3] = {"AP", "Flap15", 115, 0.048, 0.043};
  o.config[4] = {"LD", "Flap30", 109, 0.083, 0.037};
  o.cd0_gear = 0.023;
  o.ctc = {1.4e5, 45000.0, 1.1e-10, 9.5, 0.0073};
  o.ctdes_low = 0.05, o.ctdes_high = 0.0035, o.h_des_ft = 31000, o.ctdes_app = 0.16, o.ctdes_ld = 0.30;
  o.cf1 = 0.76, o.cf2 = 990, o.cf3 = 14.8, o.cf4 = 52000, o.cfcr = 0.98;
  badatp::ApfSpeeds s;
  s.mass_class = "AV";
  s.v_cl1_kt = 290, s.v_cl2_kt = 290, s.m_cl = 0.74;
  s.v_cr1_kt = 250, s.v_cr2_kt = 280, s.m_cr = 0.74;
  s.m_des = 0.74, s.v_des2_kt = 290, s.v_des1_kt = 290;
  ac.apf.speeds = {s, s, s};
  return ac;
}

}  // namespace oracle
