// Aerodynamic configuration selection: BADA 3.7 section 3.5 (b) and the thresholds of 5.6.
#pragma once

#include "badatp/envelope.hpp"

namespace badatp {
namespace generic {

/// The code of a configuration in a number type (TO 0, IC 1, CR 2, AP 3, LD 4): configurations of
/// a block are arrays of these codes.
constexpr double code(Configuration c) noexcept { return static_cast<double>(static_cast<int>(c)); }

/// Configuration code in climb at height above the departure field h_agl [m] (3.5 (b)): TO below
/// H_max,TO [m], IC below H_max,IC [m], CR above.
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
template <class T, class C>
T descent_configuration(const T& h_agl_m, const T& vcas, const T& vmin_cr, const T& vmin_ap, const C& h_max_ap_m,
                        const C& h_max_ld_m) {
  const double dv = units::kt_to_mps(10.0);
  const T below_cr = num::select(vcas < vmin_cr + dv, code(Configuration::AP), code(Configuration::CR));
  const T below_ld = num::select(vcas < vmin_ap + dv, code(Configuration::LD), below_cr);
  return num::select(h_agl_m < h_max_ld_m, below_ld,
                     num::select(h_agl_m < h_max_ap_m, below_cr, code(Configuration::CR)));
}

}  // namespace generic

/// Configuration in climb (and take-off) at height above the departure field h_agl [m]
/// (3.5 (b)): TO below H_max,TO, IC below H_max,IC, CR above.
inline Configuration climb_configuration(double h_agl_m, const Globals& gl) noexcept {
  return static_cast<Configuration>(static_cast<int>(
      generic::climb_configuration(h_agl_m, units::ft_to_m(gl.h_max_to_ft), units::ft_to_m(gl.h_max_ic_ft))));
}

/// Configuration in descent at height above the destination field h_agl [m], CAS v [m/s], mass m [kg]
/// (3.5 (b)): AP below H_max,AP when V < V_min,CR + 10 kt; LD below H_max,LD when
/// V < V_min,AP + 10 kt; otherwise CR (or AP, below H_max,LD, while V ≥ V_min,AP + 10 kt).
inline Configuration descent_configuration(double h_agl_m, double vcas, double m_kg, const Opf& opf,
                                           const Globals& gl) noexcept {
  return static_cast<Configuration>(static_cast<int>(generic::descent_configuration(
      h_agl_m, vcas, min_speed_stall(opf, gl, Configuration::CR, m_kg), min_speed_stall(opf, gl, Configuration::AP, m_kg),
      units::ft_to_m(gl.h_max_ap_ft), units::ft_to_m(gl.h_max_ld_ft))));
}

}  // namespace badatp
