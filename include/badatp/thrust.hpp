// Engine thrust: BADA 3.7 section 3.7 (max climb, max cruise, descent) and reduced climb power (3.8).
#pragma once

#include <algorithm>

#include "badatp/aerodynamics.hpp"
#include "badatp/envelope.hpp"

namespace badatp {

/// Maximum climb thrust at ISA [N], altitude h [m], TAS v [m/s] (eq. 3.7-1 to 3.7-3; the formulas
/// take h in ft and TAS in kt). The turboprop and piston laws need v > 0.
inline double max_climb_thrust_isa(const Opf& opf, double h_m, double vtas) noexcept {
  const double h = units::m_to_ft(h_m);
  const double v = units::mps_to_kt(vtas);
  const auto& c = opf.ctc;
  switch (opf.engine) {
    case EngineType::Jet: return c[0] * (1.0 - h / c[1] + c[2] * h * h);   // eq. 3.7-1
    case EngineType::Turboprop: return c[0] * (1.0 - h / c[1]) / v + c[2];  // eq. 3.7-2
    case EngineType::Piston: return c[0] * (1.0 - h / c[1]) + c[2] / v;     // eq. 3.7-3
  }
  return 0.0;
}

/// Factor (1 − C_Tc,5 (ΔT_ISA)_eff) of the temperature correction (eq. 3.7-4 to 3.7-7).
inline double thrust_temperature_factor(const Opf& opf, double dT_isa_K) noexcept {
  const double ctc5 = std::max(0.0, opf.ctc[4]);                  // eq. 3.7-7
  const double dT_eff = dT_isa_K - opf.ctc[3];                    // eq. 3.7-5
  const double x = std::clamp(dT_eff * ctc5, 0.0, 0.4);           // eq. 3.7-6
  return 1.0 - x;                                                 // eq. 3.7-4
}

/// Maximum climb (and take-off) thrust [N] (eq. 3.7-4).
inline double max_climb_thrust(const Opf& opf, double h_m, double vtas, double dT_isa_K) noexcept {
  return max_climb_thrust_isa(opf, h_m, vtas) * thrust_temperature_factor(opf, dT_isa_K);  // eq. 3.7-4
}

/// Maximum cruise thrust [N] (eq. 3.7-8).
inline double max_cruise_thrust(const Opf& opf, const Globals& gl, double h_m, double vtas, double dT_isa_K) noexcept {
  return gl.c_tcr * max_climb_thrust(opf, h_m, vtas, dT_isa_K);  // eq. 3.7-8
}

/// Altitude [m] below which the low/approach/landing descent thrust applies: h_des, raised to
/// H_max,AP for models with non-clean data (3.7.3 note).
inline double descent_thrust_altitude_m(const Opf& opf, const Globals& gl) noexcept {
  double h_ft = opf.h_des_ft;
  if (has_non_clean_data(opf)) h_ft = std::max(h_ft, gl.h_max_ap_ft);  // 3.7.3: h_des ≥ H_max,AP
  return units::ft_to_m(h_ft);
}

/// Descent thrust [N] at altitude h [m] in configuration c, given the max climb thrust [N] at the
/// same condition (eq. 3.7-9 to 3.7-12). Approach and landing always use their own coefficients:
/// they are low-altitude configurations (3.7.3: h_des is not below H_max,AP where non-clean data
/// exist), and h_des is an altitude while AP/LD are chosen by height above the field, so at a high
/// field the AP/LD configuration can be above h_des.
inline double descent_thrust(const Opf& opf, const Globals& gl, double h_m, Configuration c,
                             double t_max_climb) noexcept {
  if (c == Configuration::AP) return opf.ctdes_app * t_max_climb;                      // eq. 3.7-11
  if (c == Configuration::LD) return opf.ctdes_ld * t_max_climb;                       // eq. 3.7-12
  if (h_m > descent_thrust_altitude_m(opf, gl)) return opf.ctdes_high * t_max_climb;  // eq. 3.7-9
  return opf.ctdes_low * t_max_climb;                                                  // eq. 3.7-10
}

/// C_red of the engine type (5.11).
inline double reduced_power_coefficient(const Opf& opf, const Globals& gl) noexcept {
  switch (opf.engine) {
    case EngineType::Jet: return gl.c_red_jet;
    case EngineType::Turboprop: return gl.c_red_turbo;
    case EngineType::Piston: return gl.c_red_piston;
  }
  return 0.0;
}

/// Reduced climb power coefficient C_pow,red [-] at altitude h [m] for mass m [kg] (eq. 3.8-1):
/// C_red applies only strictly below 0.8 h_max/act (h_max/act from eq. 3.5-1 at the actual mass);
/// the mass range is the OPF's m_min … m_max.
inline double reduced_climb_power(const Opf& opf, const Globals& gl, double h_m, double m_kg,
                                  double dT_isa_K) noexcept {
  const double h_cut = 0.8 * max_altitude_m(opf, m_kg, dT_isa_K);
  const double c_red = h_m < h_cut ? reduced_power_coefficient(opf, gl) : 0.0;  // 3.8
  const double m_max = opf.m_max_t * units::tonne, m_min = opf.m_min_t * units::tonne;
  return 1.0 - c_red * (m_max - m_kg) / (m_max - m_min);  // eq. 3.8-1
}

}  // namespace badatp
