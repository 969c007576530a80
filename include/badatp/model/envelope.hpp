/// @file
/// @brief Flight envelope: mass correction of speeds (3.4), maximum altitude and minimum speed (3.5),
/// low-speed buffet onset for jets (3.6.2, Appendix B), VMO/MMO.
///
/// The functions of namespace badatp::generic in this header are templates over the number type T
/// (`double`, or an Eigen column array: a block of conditions or aircraft) and, where they call
/// sqrt/pow/exp/log, over the numeric policy `Num` (num::Exact, num::Fast); their documentation
/// gives the units, element by element.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "badatp/model/airspeed.hpp"
#include "badatp/model/aircraft.hpp"

namespace badatp {
namespace generic {

/// Speed at mass m [kg] from the speed v_ref at the reference mass m_ref [kg]; any speed unit.
/// Implements eq. 3.4-1.
/// @param v_ref speed at the reference mass (any unit)
/// @param m_kg mass [kg], ≥ 0
/// @param m_ref_kg reference mass [kg], > 0
/// @return v_ref·sqrt(m/m_ref), in v_ref's unit
template <class Num = num::Exact, class T, class V, class C>
num::common_t<T, V, C> mass_corrected_speed(const V& v_ref, const T& m_kg, const C& m_ref_kg) {
  return v_ref * Num::sqrt(m_kg / m_ref_kg);  // eq. 3.4-1
}

/// The part of h_max/act [ft] that does not depend on the mass: h_max + G_t (ΔT − C_Tc,4) with the
/// difference clipped at 0, or +inf when the OPF's h_max is 0 (then h_max/act is h_MO: 3.5 (a)).
/// @param opf the model (h_max [ft], G_t [ft/K], C_Tc,4 [K])
/// @param dT_isa_K temperature deviation ΔT_ISA [K]
/// @return the mass-independent part of h_max/act [ft], or +inf
inline double max_altitude_base_ft(const Opf& opf, double dT_isa_K) noexcept {
  return opf.h_max_ft == 0.0 ? HUGE_VAL : opf.h_max_ft + opf.g_t_ft_per_K * std::max(0.0, dT_isa_K - opf.ctc[3]);
}

/// Maximum altitude h_max/act [m] at mass m [kg], from max_altitude_base_ft(), G_w [ft/kg], m_max
/// [kg] and h_MO [ft]. Implements eq. 3.5-1.
/// @param base_ft max_altitude_base_ft() [ft]
/// @param g_w_ft_per_kg G_w [ft/kg]
/// @param m_max_kg maximum mass [kg]
/// @param m_kg actual mass [kg]
/// @param h_mo_ft maximum operating altitude h_MO [ft]
/// @return min(h_MO, base + G_w (m_max − m)) [m]
template <class T, class C>
T max_altitude_m(const C& base_ft, const C& g_w_ft_per_kg, const C& m_max_kg, const T& m_kg, const C& h_mo_ft) {
  return num::min(h_mo_ft, base_ft + g_w_ft_per_kg * (m_max_kg - m_kg)) * units::ft;  // eq. 3.5-1
}

/// Minimum speed from stall [m/s CAS]: C_Vmin (or C_Vmin,TO) times the stall speed at mass m.
/// Implements eq. 3.5-2, 3.5-3.
/// @param c_vmin C_Vmin or C_Vmin,TO [-]
/// @param v_stall_ref_mps stall speed at the reference mass [m/s CAS]
/// @param m_kg mass [kg], ≥ 0
/// @param m_ref_kg reference mass [kg], > 0
/// @return the minimum speed [m/s CAS]
template <class Num = num::Exact, class T, class C>
T min_speed_stall(const C& c_vmin, const C& v_stall_ref_mps, const T& m_kg, const C& m_ref_kg) {
  return c_vmin * mass_corrected_speed<Num>(v_stall_ref_mps, m_kg, m_ref_kg);  // eq. 3.5-2, 3.5-3
}

}  // namespace generic

/// Speed at mass m [kg] from the speed v_ref at the reference mass m_ref [kg] (section 3.4); any unit.
/// @param v_ref speed at the reference mass (any unit)
/// @param m_kg mass [kg], ≥ 0 (NaN below)
/// @param m_ref_kg reference mass [kg], > 0
/// @return v_ref·sqrt(m/m_ref), in v_ref's unit
inline double mass_corrected_speed(double v_ref, double m_kg, double m_ref_kg) noexcept {
  return generic::mass_corrected_speed(v_ref, m_kg, m_ref_kg);
}

/// Maximum altitude h_max/act [m] at mass m [kg] and ΔT_ISA [K] (section 3.5 (a)). With h_max = 0
/// in the OPF it is h_MO. (ΔT − C_Tc,4) is clipped at 0; G_w is applied as stored (ft/kg), G_t (ft/K).
/// @param opf the model
/// @param m_kg mass [kg], normally within [m_min, m_max] (below m_min the result is still capped at h_MO)
/// @param dT_isa_K temperature deviation ΔT_ISA [K]
/// @return h_max/act [m], at most h_MO
inline double max_altitude_m(const Opf& opf, double m_kg, double dT_isa_K) noexcept {
  return generic::max_altitude_m(generic::max_altitude_base_ft(opf, dT_isa_K), opf.g_w_ft_per_kg,
                                 opf.m_max_t * units::tonne, m_kg, opf.h_mo_ft);
}

/// Stall speed [m/s CAS] of a configuration at mass m [kg] (the OPF's stall speed at m_ref, mass-corrected).
/// @param opf the model
/// @param c which aerodynamics line
/// @param m_kg mass [kg], ≥ 0
/// @return (V_stall)_c·sqrt(m/m_ref) [m/s CAS]
inline double stall_speed(const Opf& opf, AeroConfigIndex c, double m_kg) noexcept {
  return mass_corrected_speed(units::kt_to_mps(opf.aero(c).vstall_kt), m_kg, opf.m_ref_t * units::tonne);
}

/// Aerodynamic data line used for a configuration (TO/IC/CR/AP/LD map one to one to the OPF lines).
/// @param c the configuration
/// @return its OPF line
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

/// Minimum speed from stall [m/s CAS] in configuration c at mass m [kg] (section 3.5 (b):
/// C_Vmin,TO in take-off, C_Vmin otherwise).
/// @param opf the model
/// @param gl the global parameters (C_Vmin, C_Vmin,TO)
/// @param c the configuration
/// @param m_kg mass [kg], ≥ 0
/// @return the minimum speed [m/s CAS]
inline double min_speed_stall(const Opf& opf, const Globals& gl, Configuration c, double m_kg) noexcept {
  return generic::min_speed_stall(c == Configuration::TO ? gl.c_vmin_to : gl.c_vmin,
                                  units::kt_to_mps(opf.aero(aero_index(c)).vstall_kt), m_kg, opf.m_ref_t * units::tonne);
}

namespace detail {
/// The monic buffet onset cubic M³ + a1 M² + a3 = 0 (a2 = 0): 3.6-6 divided by k.
struct BuffetCubic {
  double a1, a3;
};
inline BuffetCubic buffet_cubic(const Opf& opf, double m_kg, double p_Pa) noexcept {
  const double W = m_kg * constants::g0;
  return {-opf.c_lbo / opf.k_buffet,                                 // App. B (sign corrected)
          W / opf.s_m2 / (0.583 * p_Pa * opf.k_buffet)};             // eq. 3.6-6 over k (App. B)
}
}  // namespace detail

/// Lowest positive root of the buffet onset cubic k M^3 − C_Lbo M^2 + W/(S p 0.583) = 0 (3.6.2).
/// Appendix B as printed sets a1 = +C_Lbo/k; in the monic form M^3 + a1 M^2 + a2 M + a3 = 0 it is
/// a1 = −C_Lbo/k (with +C_Lbo/k the discriminant is positive and there are no real roots).
/// Returns NaN when the cubic has no positive real root below the local maximum (i.e. the weight
/// is above the buffet ceiling at this pressure) or when C_Lbo or k is zero.
/// @param opf the model (C_Lbo, k, S [m^2])
/// @param m_kg mass [kg], > 0
/// @param p_Pa static pressure [Pa], > 0
/// @return the buffet onset Mach number [-], or NaN
inline double buffet_onset_mach(const Opf& opf, double m_kg, double p_Pa) noexcept {
  if (opf.c_lbo == 0.0 || opf.k_buffet == 0.0) return std::nan("");
  const detail::BuffetCubic cubic = detail::buffet_cubic(opf, m_kg, p_Pa);
  const double a1 = cubic.a1, a2 = 0.0, a3 = cubic.a3;                  // App. B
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

/// Whether Mach `mach` lies below the buffet onset Mach, or there is none (above the buffet ceiling,
/// or no buffet data): std::isnan(M_b) || mach < M_b (1 − 1e-12), M_b = buffet_onset_mach(). Where
/// the monic cubic g(M) = M³ − (C_Lbo/k) M² + W/(S p 0.583 k) of 3.6-6 is negative at `mach`, mach
/// lies between its two positive roots, at least |g| / max|g'| above the lower one, and where that
/// is more than 1e-6·mach (far beyond the trigonometric roots' error) the answer is false without
/// the roots (their acos and three cos were most of a sample's cost in a long cruise).
/// @param opf the model (C_Lbo, k, S [m^2])
/// @param m_kg mass [kg], > 0
/// @param p_Pa static pressure [Pa], > 0
/// @param mach Mach number [-]
/// @return true below the buffet onset Mach or where there is none
inline bool below_buffet_onset(const Opf& opf, double m_kg, double p_Pa, double mach) noexcept {
  if (opf.c_lbo != 0.0 && opf.k_buffet != 0.0 && mach > 0.0) {
    const detail::BuffetCubic cubic = detail::buffet_cubic(opf, m_kg, p_Pa);
    const double a1 = cubic.a1, a3 = cubic.a3;
    const double m2 = mach * mach;
    const double g = m2 * mach + a1 * m2 + a3;                   // the cubic at mach (a2 = 0)
    const double slope = 3.0 * m2 + 2.0 * std::fabs(a1) * mach;  // ≥ |g'| on [0, mach]
    const double rounding = 1e-12 * (m2 * mach + std::fabs(a1) * m2 + std::fabs(a3));
    // (only for a1 < 0 < a3, C_Lbo and k positive: then g(0) > 0 and g < 0 lies between the roots)
    if (a1 < 0.0 && a3 > 0.0 && g < -(1e-6 * mach * slope + rounding)) return false;
  }
  const double mb = buffet_onset_mach(opf, m_kg, p_Pa);
  return std::isnan(mb) || mach < mb * (1.0 - 1e-12);
}

/// Minimum speed [m/s CAS] at altitude h [m] in configuration c (3.5 (b), 3.6.2): the stall minimum,
/// and for jets with buffet data above 15,000 ft the larger of that and the buffet onset Mach
/// converted to CAS. If the buffet cubic has no root (above the buffet ceiling) the result is +inf.
/// @param opf the model
/// @param gl the global parameters
/// @param c the configuration
/// @param m_kg mass [kg], > 0
/// @param h_m altitude [m] (a NaN altitude gives the stall minimum)
/// @param env temperature deviation ΔT_ISA [K] and atmosphere model
/// @return V_min [m/s CAS], or +inf above the buffet ceiling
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
/// @param opf the model (V_MO [kt CAS], M_MO)
/// @param h_m altitude [m], below about 20 km
/// @param env temperature deviation ΔT_ISA [K] and atmosphere model
/// @return min(V_MO, CAS of M_MO) [m/s CAS]
inline double max_speed(const Opf& opf, double h_m, const Environment& env) noexcept {
  const Air air = atmosphere(h_m, env);
  return std::min(units::kt_to_mps(opf.vmo_kt), tas_to_cas(mach_to_tas(opf.mmo, air), air));
}

/// The reference mass m_ref [kg] of the OPF: the take-off mass of a flight that gives none.
/// @param ac the aircraft model
/// @return m_ref [kg]
inline double reference_mass_kg(const AircraftModel& ac) noexcept { return ac.opf.m_ref_t * units::tonne; }

/// A number as text for a message: up to 15 significant digits, no trailing zeros ("-40", "0.79").
/// @param x the number
/// @return its text ("nan", "inf" for those)
inline std::string number_text(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.15g", x);
  return buf;
}

/// Why a mass is not one the model flies: "" when it lies in [m_min, m_max] of the OPF, else the
/// value and the range.
/// @param ac the aircraft model
/// @param m_kg the mass [kg]
/// @return "" or e.g. "250000 kg is outside [87000, 171700] kg (m_min, m_max of A306__'s OPF)"
inline std::string mass_range_error(const AircraftModel& ac, double m_kg) {
  const double lo = ac.opf.m_min_t * units::tonne, hi = ac.opf.m_max_t * units::tonne;
  if (m_kg >= lo && m_kg <= hi * (1 + 1e-12)) return {};
  const std::string code = ac.opf.actype.empty() ? std::string("the OPF") : ac.opf.actype + "'s OPF";
  return number_text(m_kg) + " kg is outside [" + number_text(lo) + ", " + number_text(hi) + "] kg (m_min, m_max of " +
         code + ")";
}

}  // namespace badatp
