// Aerodynamic configuration selection: BADA 3.7 section 3.5 (b) and the thresholds of 5.6.
#pragma once

#include "badatp/envelope.hpp"

namespace badatp {

/// Configuration in climb (and take-off) at height above the departure field h_agl [m]
/// (3.5 (b)): TO below H_max,TO, IC below H_max,IC, CR above.
inline Configuration climb_configuration(double h_agl_m, const Globals& gl) noexcept {
  if (h_agl_m < units::ft_to_m(gl.h_max_to_ft)) return Configuration::TO;
  if (h_agl_m < units::ft_to_m(gl.h_max_ic_ft)) return Configuration::IC;
  return Configuration::CR;
}

/// Configuration in descent at height above the destination field h_agl [m], CAS v [m/s], mass m [kg]
/// (3.5 (b)): AP below H_max,AP when V < V_min,CR + 10 kt; LD below H_max,LD when
/// V < V_min,AP + 10 kt; otherwise CR (or AP, below H_max,LD, while V ≥ V_min,AP + 10 kt).
inline Configuration descent_configuration(double h_agl_m, double vcas, double m_kg, const Opf& opf,
                                           const Globals& gl) noexcept {
  const double dv = units::kt_to_mps(10.0);
  const double vmin_cr = min_speed_stall(opf, gl, Configuration::CR, m_kg);
  const double vmin_ap = min_speed_stall(opf, gl, Configuration::AP, m_kg);
  if (h_agl_m < units::ft_to_m(gl.h_max_ld_ft)) {
    if (vcas < vmin_ap + dv) return Configuration::LD;
    if (vcas < vmin_cr + dv) return Configuration::AP;
    return Configuration::CR;
  }
  if (h_agl_m < units::ft_to_m(gl.h_max_ap_ft) && vcas < vmin_cr + dv) return Configuration::AP;
  return Configuration::CR;
}

}  // namespace badatp
