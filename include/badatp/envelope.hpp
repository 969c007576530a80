// Flight envelope: mass correction of speeds (3.4), maximum altitude and minimum speed (3.5),
// low-speed buffet onset for jets (3.6.2, Appendix B), VMO/MMO.
#pragma once

#include <algorithm>
#include <cmath>

#include "badatp/airspeed.hpp"
#include "badatp/model.hpp"

namespace badatp {

/// Speed at mass m [kg] from the speed v_ref at the reference mass m_ref [kg] (eq. 3.4-1); any unit.
inline double mass_corrected_speed(double v_ref, double m_kg, double m_ref_kg) noexcept {
  return v_ref * std::sqrt(m_kg / m_ref_kg);  // eq. 3.4-1
}

/// Maximum altitude h_max/act [m] at mass m [kg] and ΔT_ISA (eq. 3.5-1). With h_max = 0 in the
/// OPF it is h_MO. (ΔT − C_Tc,4) is clipped at 0; G_w is applied as stored (ft/kg), G_t (ft/K).
inline double max_altitude_m(const Opf& opf, double m_kg, double dT_isa_K) noexcept {
  if (opf.h_max_ft == 0.0) return units::ft_to_m(opf.h_mo_ft);  // 3.5 (a): "h_max = 0" rule
  const double dT_eff = std::max(0.0, dT_isa_K - opf.ctc[3]);
  const double h_ft = opf.h_max_ft + opf.g_t_ft_per_K * dT_eff +
                      opf.g_w_ft_per_kg * (opf.m_max_t * units::tonne - m_kg);  // eq. 3.5-1
  return units::ft_to_m(std::min(opf.h_mo_ft, h_ft));
}

/// Stall speed [m/s CAS] of a configuration at mass m [kg] (table 3.5 stall speeds, eq. 3.4-1).
inline double stall_speed(const Opf& opf, AeroConfigIndex c, double m_kg) noexcept {
  return mass_corrected_speed(units::kt_to_mps(opf.aero(c).vstall_kt), m_kg,
                              opf.m_ref_t * units::tonne);  // eq. 3.4-1
}

/// Aerodynamic data line used for a configuration (TO/IC/CR/AP/LD map one to one to the OPF lines).
constexpr AeroConfigIndex aero_index(Configuration c) noexcept {
  switch (c) {
    case Configuration::TO: return AeroConfigIndex::TO;
    case Configuration::IC: return AeroConfigIndex::IC;
    case Configuration::CR: return AeroConfigIndex::CR;
    case Configuration::AP: return AeroConfigIndex::AP;
    case Configuration::LD: return AeroConfigIndex::LD;
  }
  return AeroConfigIndex::CR;
}

/// Minimum speed from stall [m/s CAS] in configuration c at mass m [kg] (eq. 3.5-2, 3.5-3).
inline double min_speed_stall(const Opf& opf, const Globals& gl, Configuration c, double m_kg) noexcept {
  const double coeff = c == Configuration::TO ? gl.c_vmin_to : gl.c_vmin;  // eq. 3.5-2 / 3.5-3
  return coeff * stall_speed(opf, aero_index(c), m_kg);
}

/// Lowest positive root of the buffet onset cubic k M^3 − C_Lbo M^2 + W/(S p 0.583) = 0 (eq. 3.6-6).
/// Appendix B as printed sets a1 = +C_Lbo/k; in the monic form M^3 + a1 M^2 + a2 M + a3 = 0 it is
/// a1 = −C_Lbo/k (with +C_Lbo/k the discriminant is positive and there are no real roots).
/// Returns NaN when the cubic has no positive real root below the local maximum (i.e. the weight
/// is above the buffet ceiling at this pressure) or when C_Lbo or k is zero.
inline double buffet_onset_mach(const Opf& opf, double m_kg, double p_Pa) noexcept {
  if (opf.c_lbo == 0.0 || opf.k_buffet == 0.0) return std::nan("");
  const double W = m_kg * constants::g0;
  const double a1 = -opf.c_lbo / opf.k_buffet;                          // App. B (sign corrected)
  const double a2 = 0.0;                                                // App. B
  const double a3 = W / opf.s_m2 / (0.583 * p_Pa * opf.k_buffet);       // App. B
  const double Q = (3.0 * a2 - a1 * a1) / 9.0;                          // App. B
  const double R = (9.0 * a1 * a2 - 27.0 * a3 - 2.0 * a1 * a1 * a1) / 54.0;  // App. B
  const double D = Q * Q * Q + R * R;                                   // App. B discriminant
  if (!(D < 0.0)) return std::nan("");
  const double theta = std::acos(R / std::sqrt(-Q * Q * Q));            // App. B
  const double pi = 3.14159265358979323846;
  double best = std::nan("");
  for (int i = 0; i < 3; ++i) {
    const double x = 2.0 * std::sqrt(-Q) * std::cos(theta / 3.0 + i * 2.0 * pi / 3.0) - a1 / 3.0;  // App. B X1..X3
    if (x > 0.0 && !(x >= best)) best = x;
  }
  return best;
}

/// Minimum speed [m/s CAS] at altitude h [m] in configuration c (3.5 (b), 3.6.2): the stall minimum,
/// and for jets with buffet data above 15,000 ft the larger of that and the buffet onset Mach
/// converted to CAS. If the buffet cubic has no root (above the buffet ceiling) the result is +inf.
inline double min_speed(const Opf& opf, const Globals& gl, Configuration c, double m_kg, double h_m,
                        const Environment& env) noexcept {
  const double v_stall = min_speed_stall(opf, gl, c, m_kg);
  if (opf.engine != EngineType::Jet || opf.c_lbo == 0.0 || opf.k_buffet == 0.0 ||
      !(h_m > units::ft_to_m(15000.0)))
    return v_stall;  // 3.6.2: below 15,000 ft, V_min = V_min,stall
  const Air air = atmosphere(h_m, env);
  const double mb = buffet_onset_mach(opf, m_kg, air.p);
  if (std::isnan(mb)) return HUGE_VAL;
  return std::max(v_stall, tas_to_cas(mach_to_tas(mb, air), air));  // 3.6.2: MAX(V_min,stall, M_b)
}

/// Maximum operating speed [m/s CAS] at altitude h [m]: the lower of VMO and MMO expressed as CAS (3.5 (a)).
inline double max_speed(const Opf& opf, double h_m, const Environment& env) noexcept {
  const Air air = atmosphere(h_m, env);
  return std::min(units::kt_to_mps(opf.vmo_kt), tas_to_cas(mach_to_tas(opf.mmo, air), air));
}

}  // namespace badatp
