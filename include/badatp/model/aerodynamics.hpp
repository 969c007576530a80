/// @file
/// @brief Aerodynamic lift and drag: BADA 3.7 section 3.6.1, the expedited-descent factor of 5.4 and the
/// rate of turn of 5.3.
///
/// The functions of namespace badatp::generic in this header are templates over the number type T
/// (`double`, or an Eigen column array: a block of conditions or aircraft) and, where they call
/// sqrt/pow/exp/log, over the numeric policy `Num` (num::Exact, num::Fast); their documentation
/// gives the units, element by element.
#pragma once

#include <cmath>

#include "badatp/model/aircraft.hpp"
#include "badatp/model/numeric.hpp"
#include "badatp/model/units.hpp"

namespace badatp {

/// The drag polar of one configuration: C_D = C_D0 + C_D2 C_L² (C_D0 includes the gear's
/// C_D0,ΔLDG in landing).
struct DragPolar {
  /// @var cd0
  /// Parasitic drag coefficient C_D0 [-].
  /// @var cd2
  /// Induced drag coefficient C_D2 [-].
  double cd0 = 0, cd2 = 0;
};

/// True when the OPF has "non-clean" drag data (C_D0,AP, C_D2,AP, C_D0,LD, C_D2,LD, C_D0,ΔLDG not all 0).
/// @param opf the model
/// @return whether approach and landing have their own polars (3.6.1)
inline bool has_non_clean_data(const Opf& opf) noexcept {
  const auto& ap = opf.aero(AeroConfigIndex::AP);
  const auto& ld = opf.aero(AeroConfigIndex::LD);
  return ap.cd0 != 0.0 || ap.cd2 != 0.0 || ld.cd0 != 0.0 || ld.cd2 != 0.0 || opf.cd0_gear != 0.0;  // 3.6.1
}

/// The polar flown in configuration c (3.6.1): TO, IC and CR use the clean polar ("valid for all
/// situations except approach and landing"); AP and LD their own, the landing one with the gear's
/// increment; without non-clean data the clean polar everywhere.
/// @param opf the model
/// @param c the configuration
/// @param non_clean has_non_clean_data() of the model
/// @return C_D0 and C_D2 [-] of the configuration
inline DragPolar drag_polar(const Opf& opf, Configuration c, bool non_clean) noexcept {
  const auto& cr = opf.aero(AeroConfigIndex::CR);
  if (non_clean) {
    if (c == Configuration::AP) return {opf.aero(AeroConfigIndex::AP).cd0, opf.aero(AeroConfigIndex::AP).cd2};
    if (c == Configuration::LD) {
      const auto& ld = opf.aero(AeroConfigIndex::LD);
      return {ld.cd0 + opf.cd0_gear, ld.cd2};  // C_D0,LD + C_D0,ΔLDG of the landing polar
    }
  }
  return {cr.cd0, cr.cd2};
}
/// The polar flown in configuration c (3.6.1), has_non_clean_data() taken from the model.
/// @param opf the model
/// @param c the configuration
/// @return C_D0 and C_D2 [-] of the configuration
inline DragPolar drag_polar(const Opf& opf, Configuration c) noexcept { return drag_polar(opf, c, has_non_clean_data(opf)); }

namespace generic {

/// The denominator ρ V² S cos φ of the lift coefficient (eq. 3.6-1), as lift_coefficient() forms it:
/// the part that the mass does not change (a level flight keeps it: flight/detail LevelCache).
/// @param rho air density [kg/m^3]
/// @param vtas true airspeed [m/s]
/// @param s_m2 wing area [m^2]
/// @param cos_phi cos φ [-] of the bank angle
/// @return ρ V² S cos φ [kg·m/s²]
template <class T, class C, class B>
T lift_denominator(const T& rho, const T& vtas, const C& s_m2, const B& cos_phi) {
  return rho * vtas * vtas * s_m2 * cos_phi;
}

/// Lift coefficient [-] at mass m [kg] from the denominator lift_denominator() gives. Implements eq. 3.6-1.
/// @param m_kg mass [kg]
/// @param den ρ V² S cos φ (lift_denominator())
/// @return C_L [-]
template <class T, class D>
T lift_coefficient_of(const T& m_kg, const D& den) {
  return 2.0 * m_kg * constants::g0 / den;  // eq. 3.6-1
}

/// Lift coefficient [-] for mass m [kg], density rho [kg/m^3], TAS v [m/s], wing area S [m^2] and
/// cos φ of the bank angle φ, flight-path angle taken as zero. Implements eq. 3.6-1.
/// @param m_kg mass [kg]
/// @param rho air density [kg/m^3]
/// @param vtas true airspeed [m/s]
/// @param s_m2 wing area [m^2]
/// @param cos_phi cos φ [-] of the bank angle
/// @return C_L [-]
template <class T, class C, class B>
T lift_coefficient(const T& m_kg, const T& rho, const T& vtas, const C& s_m2, const B& cos_phi) {
  return lift_coefficient_of(m_kg, lift_denominator(rho, vtas, s_m2, cos_phi));
}

/// Drag coefficient [-] of the polar (C_D0, C_D2) at lift coefficient C_L. Implements eq. 3.6-2 … 3.6-4.
/// @param cd0 C_D0 [-]
/// @param cd2 C_D2 [-]
/// @param cl C_L [-]
/// @return C_D = C_D0 + C_D2 C_L² [-]
template <class T, class C0, class C2>
T drag_coefficient(const C0& cd0, const C2& cd2, const T& cl) {
  return cd0 + cd2 * cl * cl;  // eq. 3.6-2 … 3.6-4
}

/// Drag force [N] from C_D, density [kg/m^3], TAS [m/s] and wing area [m^2]. Implements eq. 3.6-5.
/// @param cd C_D [-]
/// @param rho air density [kg/m^3]
/// @param vtas true airspeed [m/s]
/// @param s_m2 wing area [m^2]
/// @return D = C_D ρ V² S / 2 [N]
template <class T, class C>
T drag_force(const T& cd, const T& rho, const T& vtas, const C& s_m2) {
  return cd * rho * vtas * vtas * s_m2 / 2.0;  // eq. 3.6-5
}

/// Drag [N] multiplied by C_des,exp in an expedited descent (1 otherwise). Implements eq. 5.4-1.
/// @param drag_N drag [N]
/// @param c_des_exp C_des,exp [-] in an expedited descent, 1 otherwise
/// @return the drag flown [N]
template <class T, class C>
T expedited_drag(const T& drag_N, const C& c_des_exp) {
  return c_des_exp * drag_N;  // eq. 5.4-1
}

/// Rate of turn [rad/s] at TAS v [m/s] and bank angle φ [rad]. Implements eq. 5.3-1.
/// @param vtas true airspeed [m/s]
/// @param tan_phi tan φ [-] of the bank angle
/// @return g0 tan φ / V [rad/s]
template <class T>
T rate_of_turn(const T& vtas, const T& tan_phi) {
  return constants::g0 / vtas * tan_phi;  // eq. 5.3-1
}

/// The bank angle [rad] of a coordinated turn of radius R [m] flown at speed V [m/s] over the ground:
/// eq. 5.3-1 with the rate of turn V/R, tan φ = V²/(g R) (signed by `turn`: +1 right, −1 left).
/// @param v_mps speed along the turn [m/s]
/// @param radius_m turn radius [m], > 0
/// @param turn +1 for a right turn, −1 for a left turn
/// @return φ [rad]
inline double bank_for_turn_radius(double v_mps, double radius_m, double turn) noexcept {
  return turn * std::atan(v_mps * v_mps / (constants::g0 * radius_m));
}

}  // namespace generic

/// Lift coefficient [-] for mass m [kg], density rho [kg/m^3], TAS v [m/s] (> 0), wing area S [m^2]
/// and bank angle phi [rad] (|φ| < 90°), flight-path angle taken as zero (3.6.1).
/// @param m_kg mass [kg], > 0
/// @param rho air density [kg/m^3], > 0
/// @param vtas true airspeed [m/s], > 0 (0 gives +inf)
/// @param s_m2 wing area [m^2], > 0
/// @param phi_rad bank angle [rad], |φ| < π/2
/// @return C_L [-]
inline double lift_coefficient(double m_kg, double rho, double vtas, double s_m2, double phi_rad = 0.0) noexcept {
  return generic::lift_coefficient(m_kg, rho, vtas, s_m2, std::cos(phi_rad));
}

/// Drag coefficient [-] in configuration c at lift coefficient CL (3.6.1; see drag_polar()).
/// @param opf the model
/// @param c the configuration
/// @param cl lift coefficient C_L [-]
/// @return C_D [-]
inline double drag_coefficient(const Opf& opf, Configuration c, double cl) noexcept {
  const DragPolar p = drag_polar(opf, c);
  return generic::drag_coefficient(p.cd0, p.cd2, cl);
}

/// Drag force [N] from C_D, density [kg/m^3], TAS [m/s] and wing area [m^2] (3.6.1).
/// @param cd drag coefficient C_D [-]
/// @param rho air density [kg/m^3], ≥ 0
/// @param vtas true airspeed [m/s]
/// @param s_m2 wing area [m^2], ≥ 0
/// @return the drag [N]
inline double drag_force(double cd, double rho, double vtas, double s_m2) noexcept {
  return generic::drag_force(cd, rho, vtas, s_m2);
}

/// Drag [N] of the aircraft at mass m [kg] in configuration c, density rho [kg/m^3], TAS v [m/s],
/// bank angle phi [rad]; with `expedited` the drag is multiplied by C_des,exp (5.4).
/// @param opf the model
/// @param gl the global parameters (C_des,exp)
/// @param c the configuration
/// @param m_kg mass [kg], > 0
/// @param rho air density [kg/m^3], > 0
/// @param vtas true airspeed [m/s], > 0
/// @param phi_rad bank angle [rad], |φ| < π/2
/// @param expedited whether the descent is expedited
/// @return the drag [N]
inline double drag(const Opf& opf, const Globals& gl, Configuration c, double m_kg, double rho, double vtas,
                   double phi_rad = 0.0, bool expedited = false) noexcept {
  const double cl = lift_coefficient(m_kg, rho, vtas, opf.s_m2, phi_rad);
  const double d = drag_force(drag_coefficient(opf, c, cl), rho, vtas, opf.s_m2);
  return expedited ? generic::expedited_drag(d, gl.c_des_exp) : d;
}

/// Rate of turn [rad/s] at TAS v [m/s] (> 0) and bank angle phi [rad] (|φ| < 90°) (5.3).
/// @param vtas true airspeed [m/s], > 0
/// @param phi_rad bank angle [rad], |φ| < π/2
/// @return the rate of turn [rad/s], with the sign of phi_rad
inline double rate_of_turn(double vtas, double phi_rad) noexcept {
  return generic::rate_of_turn(vtas, std::tan(phi_rad));
}

}  // namespace badatp
