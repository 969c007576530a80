/// @file
/// @brief Aerodynamic configuration selection: BADA 3.7 section 3.5 (b) and the thresholds of 5.6.
///
/// The functions of namespace badatp::generic in this header are templates over the number type T
/// (`double`, or an Eigen column array: a block of conditions or aircraft) and, where they call
/// sqrt/pow/exp/log, over the numeric policy `Num` (num::Exact, num::Fast); their documentation
/// gives the units, element by element.
#pragma once

#include "badatp/model/envelope.hpp"

namespace badatp {
namespace generic {

/// Relative difference within which a speed is on a configuration's speed threshold (3.5 (b)) rather
/// than below it: far above the rounding of two ways of computing the same speed (a few 1e-16), far
/// below anything physical (1e-7 m/s at 100 m/s).
inline constexpr double kSpeedTieTol = 1e-9;

/// The code of a configuration in a number type (TO 0, IC 1, CR 2, AP 3, LD 4): configurations of
/// a block are arrays of these codes.
/// @param c the configuration
/// @return its code as a double
constexpr double code(Configuration c) noexcept { return static_cast<double>(static_cast<int>(c)); }

/// Configuration code in climb at height above the departure field h_agl [m] (3.5 (b)): TO below
/// H_max,TO [m], IC below H_max,IC [m], CR above.
/// @param h_agl_m height above the departure field [m]
/// @param h_max_to_m H_max,TO [m]
/// @param h_max_ic_m H_max,IC [m]
/// @return the configuration code (code()): TO, IC or CR
template <class T, class C>
T climb_configuration(const T& h_agl_m, const C& h_max_to_m, const C& h_max_ic_m) {
  return num::select(h_agl_m < h_max_to_m, code(Configuration::TO),
                     num::select(h_agl_m < h_max_ic_m, code(Configuration::IC), code(Configuration::CR)));
}

/// Configuration code in descent (3.5 (b)) at height above the destination field h_agl [m] and CAS
/// v [m/s], given the minimum speeds V_min,CR and V_min,AP [m/s CAS] at the mass and the
/// thresholds H_max,AP and H_max,LD [m]: AP below H_max,AP when V < V_min,CR + 10 kt; LD below
/// H_max,LD when V < V_min,AP + 10 kt; otherwise CR (or AP, below H_max,LD, while
/// V ≥ V_min,AP + 10 kt).
/// @param h_agl_m height above the destination field [m]
/// @param vcas calibrated airspeed [m/s]
/// @param vmin_cr V_min,CR at the mass [m/s CAS]
/// @param vmin_ap V_min,AP at the mass [m/s CAS]
/// @param h_max_ap_m H_max,AP [m]
/// @param h_max_ld_m H_max,LD [m]
/// @return the configuration code (code()): CR, AP or LD
template <class T, class C>
T descent_configuration(const T& h_agl_m, const T& vcas, const T& vmin_cr, const T& vmin_ap, const C& h_max_ap_m,
                        const C& h_max_ld_m) {
  const double dv = units::kt_to_mps(10.0);
  // "Below" a threshold by more than rounding: a schedule whose CAS is the threshold itself (GA's
  // descent below 1,000 ft: 1.3 (V_stall)_LD + 10 kt with (V_stall)_AP = (V_stall)_LD) is on it
  // whichever way its last bits fall (test "descent_configuration_on_the_ap_ld_speed_tie_is_ap").
  constexpr double below = 1.0 - kSpeedTieTol;
  const T below_cr = num::select(vcas < (vmin_cr + dv) * below, code(Configuration::AP), code(Configuration::CR));
  const T below_ld = num::select(vcas < (vmin_ap + dv) * below, code(Configuration::LD), below_cr);
  return num::select(h_agl_m < h_max_ld_m, below_ld,
                     num::select(h_agl_m < h_max_ap_m, below_cr, code(Configuration::CR)));
}

}  // namespace generic

/// Configuration in climb (and take-off) at height above the departure field h_agl [m]
/// (3.5 (b)): TO below H_max,TO, IC below H_max,IC, CR above.
/// @param h_agl_m height above the departure field [m] (not NaN)
/// @param gl the global parameters (H_max,TO, H_max,IC)
/// @return TO, IC or CR
inline Configuration climb_configuration(double h_agl_m, const Globals& gl) noexcept {
  return static_cast<Configuration>(static_cast<int>(
      generic::climb_configuration(h_agl_m, units::ft_to_m(gl.h_max_to_ft), units::ft_to_m(gl.h_max_ic_ft))));
}

/// Configuration in descent at height above the destination field h_agl [m], CAS v [m/s], mass m [kg]
/// (3.5 (b)): AP below H_max,AP when V < V_min,CR + 10 kt; LD below H_max,LD when
/// V < V_min,AP + 10 kt; otherwise CR (or AP, below H_max,LD, while V ≥ V_min,AP + 10 kt).
/// @param h_agl_m height above the destination field [m]
/// @param vcas calibrated airspeed [m/s]
/// @param m_kg mass [kg], > 0
/// @param opf the model (stall speeds)
/// @param gl the global parameters (C_Vmin, H_max,AP, H_max,LD)
/// @return CR, AP or LD
inline Configuration descent_configuration(double h_agl_m, double vcas, double m_kg, const Opf& opf,
                                           const Globals& gl) noexcept {
  return static_cast<Configuration>(static_cast<int>(generic::descent_configuration(
      h_agl_m, vcas, min_speed_stall(opf, gl, Configuration::CR, m_kg), min_speed_stall(opf, gl, Configuration::AP, m_kg),
      units::ft_to_m(gl.h_max_ap_ft), units::ft_to_m(gl.h_max_ld_ft))));
}

}  // namespace badatp
