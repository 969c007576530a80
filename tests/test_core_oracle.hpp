// Independent reference arithmetic for the core tests, written from the BADA 3.7 User Manual
// (EEC report 2009-003, sections 3.1-3.9; equations cited by number) with the manual's literal
// numbers. Nothing here includes or calls badatp's atmosphere/airspeed code: these functions are
// the "second opinion" the core is compared with. Also: small hand-built aircraft models (a turboprop, a piston and the
// few fields of a J2M-like jet) used by several test files.
#pragma once

#include <cmath>
#include <string>

#include <fmt/format.h>

#include "badatp/loader.hpp"
#include "badatp/model/aircraft.hpp"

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
