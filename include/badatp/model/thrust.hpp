/// @file
/// @brief Engine thrust: BADA 3.7 section 3.7 (max climb, max cruise, descent) and reduced climb power (3.8).
///
/// The functions of namespace badatp::generic in this header are templates over the number type T
/// (`double`, or an Eigen column array: a block of conditions or aircraft) and, where they call
/// sqrt/pow/exp/log, over the numeric policy `Num` (num::Exact, num::Fast); their documentation
/// gives the units, element by element.
#pragma once

#include <algorithm>

#include "badatp/model/aerodynamics.hpp"
#include "badatp/model/configuration.hpp"
#include "badatp/model/envelope.hpp"

namespace badatp {
namespace generic {

/// Maximum climb thrust at ISA [N] of engine type E at altitude h [ft] and TAS v [kt] from
/// C_Tc,1..3 (the turboprop and piston laws need v > 0). Implements eq. 3.7-1 (jet), 3.7-2
/// (turboprop), 3.7-3 (piston).
/// @tparam E the engine type
/// @param h_ft altitude [ft]
/// @param v_kt true airspeed [kt] (unused for jets)
/// @param ctc1 C_Tc,1 [N] (jet, piston) or [kt·N] (turboprop)
/// @param ctc2 C_Tc,2 [ft]
/// @param ctc3 C_Tc,3 [1/ft^2] (jet), [N] (turboprop) or [kt·N] (piston)
/// @return (T_max climb)_ISA [N]
template <EngineType E, class T, class C>
T max_climb_thrust_isa(const T& h_ft, const T& v_kt, const C& ctc1, const C& ctc2, const C& ctc3) {
  if constexpr (E == EngineType::Jet) {
    (void)v_kt;
    return ctc1 * (1.0 - h_ft / ctc2 + ctc3 * h_ft * h_ft);  // eq. 3.7-1
  } else if constexpr (E == EngineType::Turboprop) {
    return ctc1 * (1.0 - h_ft / ctc2) / v_kt + ctc3;  // eq. 3.7-2
  } else {
    return ctc1 * (1.0 - h_ft / ctc2) + ctc3 / v_kt;  // eq. 3.7-3
  }
}

/// Factor (1 − C_Tc,5 (ΔT_ISA)_eff) of the temperature correction at ΔT_ISA [K] (one per flight).
/// Implements eq. 3.7-5 … 3.7-7: C_Tc,5 ≥ 0, the product clipped to [0, 0.4].
/// @param ctc4 C_Tc,4 [K]
/// @param ctc5 C_Tc,5 [1/K]
/// @param dT_isa_K temperature deviation ΔT_ISA [K]
/// @return the factor [-], in [0.6, 1]
inline double thrust_temperature_factor(double ctc4, double ctc5, double dT_isa_K) noexcept {
  const double c5 = std::max(0.0, ctc5);                  // eq. 3.7-7
  const double dT_eff = dT_isa_K - ctc4;                  // eq. 3.7-5
  const double x = std::clamp(dT_eff * c5, 0.0, 0.4);     // eq. 3.7-6
  return 1.0 - x;
}

/// Maximum climb (and take-off) thrust [N] from the ISA thrust and the temperature factor.
/// Implements eq. 3.7-4.
/// @param t_isa_N (T_max climb)_ISA [N]
/// @param temperature_factor thrust_temperature_factor() [-]
/// @return T_max climb [N]
template <class T, class C>
T max_climb_thrust(const T& t_isa_N, const C& temperature_factor) {
  return t_isa_N * temperature_factor;  // eq. 3.7-4
}

/// Maximum cruise thrust [N] from the max climb thrust and C_Tcr. Implements eq. 3.7-8.
/// @param t_max_climb_N max climb thrust [N]
/// @param c_tcr C_Tcr [-]
/// @return (T_cruise)_MAX [N]
template <class T, class C>
T max_cruise_thrust(const T& t_max_climb_N, const C& c_tcr) {
  return c_tcr * t_max_climb_N;  // eq. 3.7-8
}

/// The coefficients of the descent thrust (3.7.3), one per flight.
/// @tparam C a number, or an array of one per aircraft
template <class C>
struct DescentThrust {
  /// @var low
  /// C_Tdes,low [-]: clean descent at or below h_des.
  /// @var high
  /// C_Tdes,high [-]: clean descent above h_des.
  /// @var app
  /// C_Tdes,app [-]: approach configuration.
  /// @var ld
  /// C_Tdes,ld [-]: landing configuration.
  C low, high, app, ld;  // C_Tdes,low, C_Tdes,high, C_Tdes,app, C_Tdes,ld
  C h_des_m;             ///< altitude of the high/low change [m] (descent_thrust_altitude_m())
};

/// Whether altitude h [m] is above h_des, where the clean descent flies C_Tdes,high (3.7.3).
/// @param k the descent thrust coefficients
/// @param h_m altitude [m]
/// @return true where h_m > h_des
template <class T, class C>
num::mask_t<T> above_h_des(const DescentThrust<C>& k, const T& h_m) {
  return h_m > k.h_des_m;
}

/// Descent thrust [N] in configuration (code) c, given the max climb thrust [N] at the condition.
/// Implements eq. 3.7-9 … 3.7-12.
/// Approach and landing always use their own coefficients: they are low-altitude configurations
/// (3.7.3: h_des is not below H_max,AP where non-clean data exist), and h_des is an altitude while
/// AP/LD are chosen by height above the field, so at a high field AP/LD can be above h_des.
/// `high` says where the clean descent is above h_des (above_h_des(); the integrator takes it from
/// the mode of its step).
/// @param k the descent thrust coefficients
/// @param high a bool or a mask: true where the clean descent is above h_des
/// @param config configuration code (code())
/// @param t_max_climb_N max climb thrust at the condition [N]
/// @return the descent thrust [N]
template <class T, class C, class M>
T descent_thrust(const DescentThrust<C>& k, const M& high, const T& config, const T& t_max_climb_N) {
  const T coeff = num::select(config == code(Configuration::LD), k.ld,
                              num::select(config == code(Configuration::AP), k.app, num::select(high, k.high, k.low)));
  return coeff * t_max_climb_N;  // eq. 3.7-9 … 3.7-12
}

/// Reduced climb power coefficient C_pow,red [-] at mass m [kg] from C_red [-] (already 0 where it
/// does not apply: at or above 0.8 h_max/act, or without reduced power) and the OPF's m_min, m_max
/// [kg]. Implements eq. 3.8-1.
/// @param c_red C_red [-], 0 where reduced power does not apply
/// @param m_kg mass [kg]
/// @param m_max_kg maximum mass [kg]
/// @param m_min_kg minimum mass [kg], < m_max_kg
/// @return C_pow,red [-] (1 at m_max or with c_red = 0)
template <class T, class CR, class C>
T reduced_climb_power(const CR& c_red, const T& m_kg, const C& m_max_kg, const C& m_min_kg) {
  return 1.0 - c_red * (m_max_kg - m_kg) / (m_max_kg - m_min_kg);  // eq. 3.8-1
}

}  // namespace generic

/// Maximum climb thrust at ISA [N], altitude h [m], TAS v [m/s] (3.7.1; the formulas take h in ft
/// and TAS in kt). The turboprop and piston laws need v > 0.
/// @param opf the model (engine type, C_Tc,1..3)
/// @param h_m altitude [m]
/// @param vtas true airspeed [m/s], > 0 for turboprops and pistons (0 gives ±inf)
/// @return (T_max climb)_ISA [N]
inline double max_climb_thrust_isa(const Opf& opf, double h_m, double vtas) noexcept {
  const double h = units::m_to_ft(h_m), v = units::mps_to_kt(vtas);
  const auto& c = opf.ctc;
  switch (opf.engine) {
    case EngineType::Jet: return generic::max_climb_thrust_isa<EngineType::Jet>(h, v, c[0], c[1], c[2]);
    case EngineType::Turboprop: return generic::max_climb_thrust_isa<EngineType::Turboprop>(h, v, c[0], c[1], c[2]);
    case EngineType::Piston: return generic::max_climb_thrust_isa<EngineType::Piston>(h, v, c[0], c[1], c[2]);
  }
  return 0.0;
}

/// Factor (1 − C_Tc,5 (ΔT_ISA)_eff) of the temperature correction (3.7.1) at ΔT_ISA [K].
/// @param opf the model (C_Tc,4 [K], C_Tc,5 [1/K])
/// @param dT_isa_K temperature deviation ΔT_ISA [K]
/// @return the factor [-], in [0.6, 1]
inline double thrust_temperature_factor(const Opf& opf, double dT_isa_K) noexcept {
  return generic::thrust_temperature_factor(opf.ctc[3], opf.ctc[4], dT_isa_K);
}

/// Maximum climb (and take-off) thrust [N] at altitude h [m], TAS v [m/s], ΔT_ISA [K] (3.7.1).
/// @param opf the model
/// @param h_m altitude [m]
/// @param vtas true airspeed [m/s], > 0 for turboprops and pistons
/// @param dT_isa_K temperature deviation ΔT_ISA [K]
/// @return T_max climb [N]
inline double max_climb_thrust(const Opf& opf, double h_m, double vtas, double dT_isa_K) noexcept {
  return generic::max_climb_thrust(max_climb_thrust_isa(opf, h_m, vtas), thrust_temperature_factor(opf, dT_isa_K));
}

/// Maximum cruise thrust [N] at altitude h [m], TAS v [m/s], ΔT_ISA [K] (3.7.2).
/// @param opf the model
/// @param gl the global parameters (C_Tcr)
/// @param h_m altitude [m]
/// @param vtas true airspeed [m/s], > 0 for turboprops and pistons
/// @param dT_isa_K temperature deviation ΔT_ISA [K]
/// @return (T_cruise)_MAX [N]
inline double max_cruise_thrust(const Opf& opf, const Globals& gl, double h_m, double vtas, double dT_isa_K) noexcept {
  return generic::max_cruise_thrust(max_climb_thrust(opf, h_m, vtas, dT_isa_K), gl.c_tcr);
}

/// Altitude [m] below which the low/approach/landing descent thrust applies: h_des, raised to
/// H_max,AP for models with non-clean data (3.7.3 note).
/// @param opf the model (h_des [ft])
/// @param gl the global parameters (H_max,AP [ft])
/// @param non_clean has_non_clean_data() of the model
/// @return h_des [m]
inline double descent_thrust_altitude_m(const Opf& opf, const Globals& gl, bool non_clean) noexcept {
  return units::ft_to_m(non_clean ? std::max(opf.h_des_ft, gl.h_max_ap_ft) : opf.h_des_ft);  // 3.7.3: h_des ≥ H_max,AP
}
/// Altitude [m] below which the low/approach/landing descent thrust applies (3.7.3), with
/// has_non_clean_data() taken from the model.
/// @param opf the model
/// @param gl the global parameters
/// @return h_des [m]
inline double descent_thrust_altitude_m(const Opf& opf, const Globals& gl) noexcept {
  return descent_thrust_altitude_m(opf, gl, has_non_clean_data(opf));
}

/// The descent thrust coefficients of a model (3.7.3).
/// @param opf the model
/// @param gl the global parameters
/// @return C_Tdes,low/high/app/ld [-] and h_des [m]
inline generic::DescentThrust<double> descent_thrust_coefficients(const Opf& opf, const Globals& gl) noexcept {
  return {opf.ctdes_low, opf.ctdes_high, opf.ctdes_app, opf.ctdes_ld, descent_thrust_altitude_m(opf, gl)};
}

/// Descent thrust [N] at altitude h [m] in configuration c, given the max climb thrust [N] at the
/// same condition (3.7.3; see generic::descent_thrust()).
/// @param opf the model
/// @param gl the global parameters
/// @param h_m altitude [m]
/// @param c the configuration
/// @param t_max_climb max climb thrust at the condition [N] (max_climb_thrust())
/// @return the descent thrust [N]
inline double descent_thrust(const Opf& opf, const Globals& gl, double h_m, Configuration c,
                             double t_max_climb) noexcept {
  const generic::DescentThrust<double> k = descent_thrust_coefficients(opf, gl);
  return generic::descent_thrust(k, generic::above_h_des(k, h_m), generic::code(c), t_max_climb);
}

/// C_red of the engine type (5.11).
/// @param opf the model (engine type)
/// @param gl the global parameters
/// @return C_red [-]
inline double reduced_power_coefficient(const Opf& opf, const Globals& gl) noexcept {
  switch (opf.engine) {
    case EngineType::Jet: return gl.c_red_jet;
    case EngineType::Turboprop: return gl.c_red_turbo;
    case EngineType::Piston: return gl.c_red_piston;
  }
  return 0.0;
}

/// Reduced climb power coefficient C_pow,red [-] at altitude h [m] for mass m [kg] and ΔT_ISA [K]
/// (3.8): C_red applies only strictly below 0.8 h_max/act (h_max/act at the actual mass); the mass
/// range is the OPF's m_min … m_max.
/// @param opf the model
/// @param gl the global parameters (C_red)
/// @param h_m altitude [m]
/// @param m_kg mass [kg], normally within [m_min, m_max]
/// @param dT_isa_K temperature deviation ΔT_ISA [K]
/// @return C_pow,red [-] (1 at or above 0.8 h_max/act)
inline double reduced_climb_power(const Opf& opf, const Globals& gl, double h_m, double m_kg,
                                  double dT_isa_K) noexcept {
  const double h_cut = 0.8 * max_altitude_m(opf, m_kg, dT_isa_K);
  const double c_red = h_m < h_cut ? reduced_power_coefficient(opf, gl) : 0.0;  // 3.8
  return generic::reduced_climb_power(c_red, m_kg, opf.m_max_t * units::tonne, opf.m_min_t * units::tonne);
}

}  // namespace badatp
