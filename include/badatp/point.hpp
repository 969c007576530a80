// Point performance: one flight condition, no integration over time (BADA 3.7 6.6 note j).
// Total-energy model rate of climb/descent (eq. 3.1-4, 3.8-2) and the two other control cases of 3.1.
#pragma once

#include <cmath>

#include "badatp/configuration.hpp"
#include "badatp/energy_share.hpp"
#include "badatp/fuel.hpp"
#include "badatp/speed_schedule.hpp"
#include "badatp/thrust.hpp"

namespace badatp {

/// Options of a point calculation.
struct PointOptions {
  double h_field_m = 0.0;       ///< field elevation [m] (departure in climb, destination in descent)
  bool reduced_power = true;    ///< apply C_pow,red in climb (3.8)
  bool expedited = false;       ///< expedited descent drag factor (5.4)
  double bank_rad = 0.0;        ///< bank angle in eq. 3.6-1
  SpeedOverride speeds{};       ///< APF speed overrides
  /// Use `config` instead of the configuration rule of 3.5 (the trajectory predictor keeps the
  /// descent configuration from going back, e.g. LD → AP, when the speed sits on a threshold).
  bool force_config = false;
  Configuration config = Configuration::CR;
};

/// Result of a point calculation (SI, except where the name says otherwise).
struct PointPerformance {
  Phase phase = Phase::Climb;
  double h_m = 0, mass_kg = 0;
  Air air{};
  double vtas = 0, vcas = 0, mach = 0;
  bool constant_mach = false;         ///< speed law: constant Mach (else constant CAS)
  Configuration config = Configuration::CR;
  double thrust_N = 0, drag_N = 0;
  double fuel_kgps = 0;               ///< fuel flow [kg/s]
  double esf = 1;                     ///< energy share factor [-]
  double cpow_red = 1;                ///< reduced climb power coefficient [-] (1 outside climb)
  double rocd_mps = 0;                ///< rate of climb (>0) or descent (<0) [m/s]
  bool thrust_limited = false;        ///< cruise: drag exceeds max cruise thrust (3.7-8)
  double max_cruise_thrust_N = 0;     ///< cruise: (T_cruise)_MAX
  /// (T − D)·C_pow,red [N], the PTD's "TDC" column.
  double tdc_N() const noexcept { return (thrust_N - drag_N) * cpow_red; }
  /// Flight-path angle [rad] = asin(ROCD/TAS) (eq. 5.2-3).
  double gamma_rad() const noexcept { return std::asin(rocd_mps / vtas); }
};

/// Rate of climb/descent [m/s] from the total-energy model (eq. 3.1-4, with C_pow,red eq. 3.8-2)
/// including the temperature ratio of the PressureAltitude atmosphere (1 in Bada37).
inline double rocd_total_energy(double thrust_N, double drag_N, double vtas, double m_kg, double esf,
                                double cpow_red = 1.0, double temp_ratio = 1.0) noexcept {
  return temp_ratio * (thrust_N - drag_N) * vtas * cpow_red / (m_kg * constants::g0) * esf;  // eq. 3.1-4, 3.8-2
}

/// Thrust [N] needed to fly ROCD [m/s] at TAS v [m/s] with ESF f (control case (c) of 3.1, eq. 3.1-4 solved for T).
inline double thrust_for_rocd(double rocd_mps, double drag_N, double vtas, double m_kg, double esf,
                              double temp_ratio = 1.0) noexcept {
  return drag_N + rocd_mps * m_kg * constants::g0 / (vtas * esf * temp_ratio);  // eq. 3.1-4
}

/// TAS rate of change [m/s^2] for given thrust, drag and ROCD (control case (b) of 3.1, eq. 3.1-1 solved for dV/dt).
inline double tas_rate(double thrust_N, double drag_N, double vtas, double m_kg, double rocd_mps) noexcept {
  return ((thrust_N - drag_N) * vtas - m_kg * constants::g0 * rocd_mps) / (m_kg * vtas);  // eq. 3.1-1
}

/// Point performance at altitude h [m] and mass m [kg] in `phase`, flying the given speed, with
/// max climb thrust (climb), thrust = drag (cruise) or descent thrust (descent), as in the PTF/PTD.
inline PointPerformance point_at_speed(const AircraftModel& ac, const Globals& gl, Phase phase, double h_m,
                                       double m_kg, const ScheduledSpeed& speed, const Environment& env,
                                       const PointOptions& opt = {}) noexcept {
  const Opf& opf = ac.opf;
  PointPerformance r;
  r.phase = phase;
  r.h_m = h_m;
  r.mass_kg = m_kg;
  r.air = atmosphere(h_m, env);
  r.constant_mach = speed.is_mach;
  if (speed.is_mach) {
    r.mach = speed.mach;
    r.vtas = mach_to_tas(speed.mach, r.air);   // eq. 3.2-17
    r.vcas = tas_to_cas(r.vtas, r.air);        // eq. 3.2-13
  } else {
    r.vcas = speed.vcas;
    r.vtas = cas_to_tas(speed.vcas, r.air);    // eq. 3.2-12
    r.mach = tas_to_mach(r.vtas, r.air);       // eq. 3.2-17
  }
  const bool above_trop = h_m >= tropopause_m(env);
  const double tr = temperature_ratio(r.air, env);
  const double t_max = max_climb_thrust(opf, h_m, r.vtas, env.dT_isa_K);
  switch (phase) {
    case Phase::Climb: {
      r.config = climb_configuration(h_m - opt.h_field_m, gl);
      // Climb drag uses the clean polar in TO and IC too (eq. 3.6-2); the configuration only sets V_min.
      r.drag_N = drag(opf, gl, Configuration::CR, m_kg, r.air.rho, r.vtas, opt.bank_rad);
      r.thrust_N = t_max;
      r.fuel_kgps = nominal_fuel_flow(opf, r.thrust_N, r.vtas);  // eq. 3.9-3 / 3.9-6
      r.cpow_red = opt.reduced_power ? reduced_climb_power(opf, gl, h_m, m_kg, env.dT_isa_K) : 1.0;  // eq. 3.8-1
      r.esf = energy_share_factor(speed.is_mach ? SpeedLaw::ConstantMach : SpeedLaw::ConstantCas, r.mach,
                                  above_trop, Phase::Climb, tr);
      r.rocd_mps = rocd_total_energy(r.thrust_N, r.drag_N, r.vtas, m_kg, r.esf, r.cpow_red, tr);  // eq. 3.8-2
      break;
    }
    case Phase::Cruise: {
      r.config = Configuration::CR;
      r.drag_N = drag(opf, gl, Configuration::CR, m_kg, r.air.rho, r.vtas, opt.bank_rad);
      r.max_cruise_thrust_N = gl.c_tcr * t_max;          // eq. 3.7-8
      r.thrust_limited = r.drag_N > r.max_cruise_thrust_N;
      r.thrust_N = r.drag_N;                             // 3.7.2: T = D
      r.fuel_kgps = cruise_fuel_flow(opf, r.thrust_N, r.vtas);  // eq. 3.9-5 / 3.9-8
      r.esf = 1.0;
      r.rocd_mps = 0.0;
      break;
    }
    case Phase::Descent:
    case Phase::Landed: {
      r.config = opt.force_config ? opt.config : descent_configuration(h_m - opt.h_field_m, r.vcas, m_kg, opf, gl);
      r.drag_N = drag(opf, gl, r.config, m_kg, r.air.rho, r.vtas, opt.bank_rad, opt.expedited);
      r.thrust_N = descent_thrust(opf, gl, h_m, r.config, t_max);             // eq. 3.7-9 … 3.7-12
      r.fuel_kgps = descent_fuel_flow(opf, r.config, h_m, r.thrust_N, r.vtas);  // 3.9
      r.esf = energy_share_factor(speed.is_mach ? SpeedLaw::ConstantMach : SpeedLaw::ConstantCas, r.mach,
                                  above_trop, Phase::Descent, tr);
      r.rocd_mps = rocd_total_energy(r.thrust_N, r.drag_N, r.vtas, m_kg, r.esf, 1.0, tr);  // eq. 3.1-4
      break;
    }
  }
  return r;
}

/// Point performance on the airline procedure speed schedule of `phase` (section 4).
inline PointPerformance point_performance(const AircraftModel& ac, const Globals& gl, Phase phase, double h_m,
                                          double m_kg, const Environment& env = {},
                                          const PointOptions& opt = {}) noexcept {
  const ScheduledSpeed s = scheduled_speed(ac, gl, phase, h_m, m_kg, env, opt.h_field_m, opt.speeds);
  return point_at_speed(ac, gl, phase, h_m, m_kg, s, env, opt);
}

}  // namespace badatp
