// Aerodynamic lift and drag: BADA 3.7 section 3.6.1 and the expedited-descent factor of 5.4.
#pragma once

#include <cmath>

#include "badatp/model.hpp"
#include "badatp/units.hpp"

namespace badatp {

/// Lift coefficient [-] for mass m [kg], density rho [kg/m^3], TAS v [m/s], wing area S [m^2] and
/// bank angle phi [rad], flight-path angle taken as zero (eq. 3.6-1).
inline double lift_coefficient(double m_kg, double rho, double vtas, double s_m2, double phi_rad = 0.0) noexcept {
  return 2.0 * m_kg * constants::g0 / (rho * vtas * vtas * s_m2 * std::cos(phi_rad));  // eq. 3.6-1
}

/// True when the OPF has "non-clean" drag data (C_D0,AP, C_D2,AP, C_D0,LD, C_D2,LD, C_D0,ΔLDG not all 0).
inline bool has_non_clean_data(const Opf& opf) noexcept {
  const auto& ap = opf.aero(AeroConfigIndex::AP);
  const auto& ld = opf.aero(AeroConfigIndex::LD);
  return ap.cd0 != 0.0 || ap.cd2 != 0.0 || ld.cd0 != 0.0 || ld.cd2 != 0.0 || opf.cd0_gear != 0.0;  // 3.6.1
}

/// Drag coefficient [-] in configuration c at lift coefficient CL (eq. 3.6-2 to 3.6-4). TO, IC and CR
/// use the clean polar (3.6-2 "valid for all situations except approach and landing"); without
/// non-clean data the clean polar is used everywhere.
inline double drag_coefficient(const Opf& opf, Configuration c, double cl) noexcept {
  const auto& cr = opf.aero(AeroConfigIndex::CR);
  if (has_non_clean_data(opf)) {
    if (c == Configuration::AP) {
      const auto& ap = opf.aero(AeroConfigIndex::AP);
      return ap.cd0 + ap.cd2 * cl * cl;  // eq. 3.6-3
    }
    if (c == Configuration::LD) {
      const auto& ld = opf.aero(AeroConfigIndex::LD);
      return ld.cd0 + opf.cd0_gear + ld.cd2 * cl * cl;  // eq. 3.6-4
    }
  }
  return cr.cd0 + cr.cd2 * cl * cl;  // eq. 3.6-2
}

/// Drag force [N] from C_D, density [kg/m^3], TAS [m/s] and wing area [m^2] (eq. 3.6-5).
inline double drag_force(double cd, double rho, double vtas, double s_m2) noexcept {
  return cd * rho * vtas * vtas * s_m2 / 2.0;  // eq. 3.6-5
}

/// Drag [N] of the aircraft at mass m [kg] in configuration c (eq. 3.6-1 to 3.6-5); with
/// `expedited` the drag is multiplied by C_des,exp (eq. 5.4-1).
inline double drag(const Opf& opf, const Globals& gl, Configuration c, double m_kg, double rho, double vtas,
                   double phi_rad = 0.0, bool expedited = false) noexcept {
  const double cl = lift_coefficient(m_kg, rho, vtas, opf.s_m2, phi_rad);
  const double d = drag_force(drag_coefficient(opf, c, cl), rho, vtas, opf.s_m2);
  return expedited ? gl.c_des_exp * d : d;  // eq. 5.4-1
}

/// Rate of turn [rad/s] at TAS v [m/s] and bank angle phi [rad] (eq. 5.3-1).
inline double rate_of_turn(double vtas, double phi_rad) noexcept {
  return constants::g0 / vtas * std::tan(phi_rad);  // eq. 5.3-1
}

}  // namespace badatp
