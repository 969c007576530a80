/// @file
/// @brief The control cases of the total-energy model (BADA 3.7 section 3.1) at one flight condition
/// or a block of conditions: the forces, fuel flow and rates of climb, cruise, descent, level flight
/// and speed changes, and what they need (drag by configuration, max climb thrust at the condition,
/// the laws of the condition).
///
/// The functions of namespace badatp::generic in this header are templates over the number type T
/// (`double`, or an Eigen column array: a block of conditions or aircraft) and, where they call
/// sqrt/pow/exp/log, over the numeric policy `Num` (num::Exact, num::Fast); their documentation
/// gives the units, element by element. point.hpp composes them into a point.
#pragma once

#include <cmath>

#include "badatp/model/coefficients.hpp"
#include "badatp/model/configuration.hpp"
#include "badatp/model/energy_share.hpp"
#include "badatp/model/fuel.hpp"
#include "badatp/model/speed_schedule.hpp"
#include "badatp/model/thrust.hpp"

namespace badatp {

namespace generic {

/// TAS, CAS [m/s] and Mach [-] of one condition or a block.
/// @tparam T the number type
template <class T>
struct Speeds {
  /// @var vtas
  /// True airspeed [m/s].
  /// @var vcas
  /// Calibrated airspeed [m/s].
  /// @var mach
  /// Mach number [-].
  T vtas, vcas, mach;
};

/// The speeds flown at a CAS [m/s].
/// @param vcas calibrated airspeed [m/s], subsonic
/// @param air the air at the condition
/// @return TAS, CAS [m/s] and Mach [-]
template <class Num = num::Exact, class T>
Speeds<T> speeds_at_cas(const T& vcas, const BasicAir<T>& air) {
  const T vtas = cas_to_tas<Num>(vcas, air);
  return Speeds<T>{vtas, vcas, tas_to_mach(vtas, air)};
}

/// The speeds of a TAS [m/s] whose CAS [m/s] is known (a speed change: the TAS is the state's, its
/// CAS tas_to_cas() of it; no conversion back, which would give the TAS again but for rounding).
/// @param vtas true airspeed [m/s]
/// @param vcas its calibrated airspeed [m/s] in `air`
/// @param air the air at the condition
/// @return TAS, CAS [m/s] and Mach [-]
template <class T>
Speeds<T> speeds_at_tas(const T& vtas, const T& vcas, const BasicAir<T>& air) {
  return Speeds<T>{vtas, vcas, tas_to_mach(vtas, air)};
}

/// The speeds flown at a Mach number [-] (a number or one per element).
/// @param mach Mach number [-]
/// @param air the air at the condition
/// @return TAS, CAS [m/s] and Mach [-]
template <class Num = num::Exact, class T, class M>
Speeds<T> speeds_at_mach(const M& mach, const BasicAir<T>& air) {
  const T vtas = mach_to_tas(mach, air);
  return Speeds<T>{vtas, tas_to_cas<Num>(vtas, air), num::constant_like(air.a, mach)};
}

/// What a control case gives at one condition or a block (SI).
/// @tparam T the number type
template <class T>
struct Forces {
  /// @var thrust_N
  /// Thrust [N].
  /// @var drag_N
  /// Drag [N].
  /// @var fuel_kgps
  /// Fuel flow [kg/s].
  T thrust_N, drag_N, fuel_kgps;
  T esf;              ///< energy share factor [-]
  T cpow_red;         ///< reduced climb power coefficient [-] (1 outside climb)
  T rocd_mps;         ///< rate of climb (> 0) or descent (< 0) [m/s]
  T dv_dt;            ///< TAS rate [m/s^2] (0 at constant speed)
  T max_cruise_thrust_N;  ///< cruise: (T_cruise)_MAX [N]; 0 outside cruise
  num::mask_t<T> thrust_limited;  ///< cruise: the drag exceeds the max cruise thrust (capped in flight)
  num::mask_t<T> accel_limited;   ///< the longitudinal acceleration limit of 5.2 bound
  num::mask_t<T> glide_path;      ///< approach/landing flown on the 3° path (control case (c) of 3.1)
};

/// Rate of climb/descent [m/s] from the total-energy model with the reduced climb power C_pow,red
/// (1 outside climb) and the temperature ratio of the PressureAltitude atmosphere (1 in Bada37).
/// Implements eq. 3.1-4, 3.8-2.
/// @param thrust_N thrust [N]
/// @param drag_N drag [N]
/// @param vtas true airspeed [m/s]
/// @param m_kg mass [kg]
/// @param esf energy share factor [-]
/// @param cpow_red C_pow,red [-]
/// @param temp_ratio (T − ΔT)/T [-]
/// @return ROCD [m/s], > 0 climbing
template <class T, class P>
T rocd_total_energy(const T& thrust_N, const T& drag_N, const T& vtas, const T& m_kg, const T& esf, const P& cpow_red,
                    const T& temp_ratio) {
  return temp_ratio * (thrust_N - drag_N) * vtas * cpow_red / (m_kg * constants::g0) * esf;  // eq. 3.1-4, 3.8-2
}

/// Thrust [N] needed to fly ROCD [m/s] at TAS v [m/s] with ESF f: control case (c) of 3.1, the
/// inverse of rocd_total_energy() (C_pow,red = 1).
/// @param rocd_mps rate of climb [m/s] (< 0 descending)
/// @param drag_N drag [N]
/// @param vtas true airspeed [m/s]
/// @param m_kg mass [kg]
/// @param esf energy share factor [-]
/// @param temp_ratio (T − ΔT)/T [-]
/// @return the thrust [N]
template <class T>
T thrust_for_rocd(const T& rocd_mps, const T& drag_N, const T& vtas, const T& m_kg, const T& esf,
                  const T& temp_ratio) {
  return drag_N + rocd_mps * m_kg * constants::g0 / (vtas * esf * temp_ratio);
}

/// The thrust [N] that flies a rate of climb and a TAS rate at TAS v with drag D: the energy
/// equation of rocd_for_tas_rate() solved for T (C_pow,red = 1), T = D + m (g ḣ / τ + V V̇) / V.
/// @param drag_N drag [N]
/// @param vtas true airspeed [m/s], > 0
/// @param m_kg mass [kg]
/// @param rocd_mps rate of climb [m/s]
/// @param dv_dt TAS rate [m/s^2]
/// @param temp_ratio (T − ΔT)/T [-]
/// @return the thrust [N] (negative: the rates need more drag)
template <class T>
T thrust_for_rates(const T& drag_N, const T& vtas, const T& m_kg, const T& rocd_mps, const T& dv_dt, const T& temp_ratio) {
  return drag_N + m_kg * (constants::g0 * rocd_mps / temp_ratio + vtas * dv_dt) / vtas;
}

/// Rate of climb [m/s] that the power P = (T − D)·V [W] leaves when the TAS changes at dV/dt [m/s^2].
/// Implements eq. 3.1-1.
/// @param power_W (T − D)·V·C_pow,red [W]
/// @param vtas true airspeed [m/s]
/// @param m_kg mass [kg]
/// @param dv_dt TAS rate [m/s^2]
/// @param temp_ratio (T − ΔT)/T [-]
/// @return ROCD [m/s]
template <class T>
T rocd_for_tas_rate(const T& power_W, const T& vtas, const T& m_kg, const T& dv_dt, const T& temp_ratio) {
  return temp_ratio * (power_W - m_kg * vtas * dv_dt) / (m_kg * constants::g0);  // eq. 3.1-1
}

/// Clean drag [N] at mass m, air and TAS v with the bank angle's cos φ (3.6.1).
/// @param k the flight's coefficients
/// @param m_kg mass [kg]
/// @param air the air at the condition
/// @param vtas true airspeed [m/s]
/// @param cos_phi cos φ [-] of the bank angle
/// @return the drag of the clean polar [N]
template <class T, class C, class B>
BADATP_ALWAYS_INLINE T clean_drag(const Coefficients<C>& k, const T& m_kg, const BasicAir<T>& air, const T& vtas,
                                  const B& cos_phi) {
  return drag_force(drag_coefficient(k.cd0_cr, k.cd2_cr, lift_coefficient(m_kg, air.rho, vtas, k.s_m2, cos_phi)),
                    air.rho, vtas, k.s_m2);
}

/// Drag [N] in configuration (code) `config`: the polar of 3.6.1 that the configuration flies (clean
/// in TO, IC and CR; drag_polar()).
/// @param k the flight's coefficients
/// @param config configuration code (code())
/// @param m_kg mass [kg]
/// @param air the air at the condition
/// @param vtas true airspeed [m/s]
/// @param cos_phi cos φ [-] of the bank angle
/// @return the drag [N]
template <class T, class C, class B>
BADATP_ALWAYS_INLINE T configuration_drag(const Coefficients<C>& k, const T& config, const T& m_kg, const BasicAir<T>& air,
                                          const T& vtas, const B& cos_phi) {
  // All clean (cruise, and descents above the approach): the clean polar without the selects.
  if (num::all(config == code(Configuration::CR))) return clean_drag(k, m_kg, air, vtas, cos_phi);
  const T cd0 = num::select(config == code(Configuration::LD), k.cd0_ld,
                            num::select(config == code(Configuration::AP), k.cd0_ap, k.cd0_cr));
  const T cd2 = num::select(config == code(Configuration::LD), k.cd2_ld,
                            num::select(config == code(Configuration::AP), k.cd2_ap, k.cd2_cr));
  return drag_force(drag_coefficient(cd0, cd2, lift_coefficient(m_kg, air.rho, vtas, k.s_m2, cos_phi)), air.rho, vtas,
                    k.s_m2);
}

/// Drag [N] in configuration (code) `config`, C_des,exp applied (descent).
/// @param k the flight's coefficients
/// @param config configuration code (code())
/// @param m_kg mass [kg]
/// @param air the air at the condition
/// @param vtas true airspeed [m/s]
/// @param cos_phi cos φ [-] of the bank angle
/// @return the drag [N]
template <class T, class C, class B>
T descent_drag(const Coefficients<C>& k, const T& config, const T& m_kg, const BasicAir<T>& air, const T& vtas,
               const B& cos_phi) {
  return expedited_drag(configuration_drag(k, config, m_kg, air, vtas, cos_phi), k.des_drag_factor);
}

/// sin γ of the flight-path angle, ROCD/TAS, within [−1, 1] (5.2).
/// @param rocd_mps rate of climb [m/s]
/// @param vtas true airspeed [m/s], > 0
/// @return sin γ [-]
template <class T>
T sin_path_angle(const T& rocd_mps, const T& vtas) {
  return num::clamp(rocd_mps / vtas, -1.0, 1.0);  // eq. 5.2-3
}

/// Max climb thrust [N] of engine type E at altitude h [m] and TAS v [m/s] in the flight's ΔT_ISA.
/// @tparam E the engine type
/// @param k the flight's coefficients
/// @param h_m altitude [m]
/// @param vtas true airspeed [m/s]
/// @return T_max climb [N]
template <EngineType E, class T, class C>
T max_climb_thrust_at(const Coefficients<C>& k, const T& h_m, const T& vtas) {
  return max_climb_thrust(max_climb_thrust_isa<E>(T(h_m / units::ft), T(vtas / units::kt), k.ctc1, k.ctc2, k.ctc3),
                          k.thrust_factor);
}

/// Maximum altitude h_max/act [m] at mass m [kg] (3.5 (a)) with the flight's coefficients.
/// @param k the flight's coefficients
/// @param m_kg mass [kg]
/// @return h_max/act [m]
template <class T, class C>
T max_altitude_of(const Coefficients<C>& k, const T& m_kg) {
  return max_altitude_m(k.hmax_base_ft, k.g_w_ft_per_kg, k.m_max_kg, m_kg, k.h_mo_ft);
}

/// Whether C_red applies at altitude h [m] and mass m [kg]: strictly below 0.8 h_max/act (3.8;
/// h_max/act at the actual mass).
/// @param k the flight's coefficients
/// @param h_m altitude [m]
/// @param m_kg mass [kg]
/// @return true where h_m < 0.8 h_max/act
template <class T, class C>
num::mask_t<T> below_reduced_power_cutoff(const Coefficients<C>& k, const T& h_m, const T& m_kg) {
  return h_m < 0.8 * max_altitude_of(k, m_kg);
}

/// Configuration code in climb (3.5 (b)) at height above the departure field h_agl [m], with the
/// thresholds H_max,TO and H_max,IC of the flight's coefficients.
/// @param k the flight's coefficients
/// @param h_agl_m height above the departure field [m]
/// @return the configuration code (TO, IC or CR)
template <class T, class C>
T climb_configuration_of(const Coefficients<C>& k, const T& h_agl_m) {
  return climb_configuration(h_agl_m, k.h_max_to_m, k.h_max_ic_m);
}

/// Configuration code in descent (3.5 (b)) at height above the destination field h_agl [m], CAS v
/// [m/s] and mass m [kg], with the minimum speeds V_min,CR and V_min,AP at that mass and the
/// thresholds H_max,AP and H_max,LD of the flight's coefficients.
/// @param k the flight's coefficients
/// @param h_agl_m height above the destination field [m]
/// @param vcas calibrated airspeed [m/s]
/// @param m_kg mass [kg] (> 0)
/// @return the configuration code (CR, AP or LD)
template <class Num = num::Exact, class T, class C>
T descent_configuration_of(const Coefficients<C>& k, const T& h_agl_m, const T& vcas, const T& m_kg) {
  return descent_configuration(h_agl_m, vcas, min_speed_stall<Num>(k.c_vmin, k.vs_cr_mps, m_kg, k.m_ref_kg),
                               min_speed_stall<Num>(k.c_vmin, k.vs_ap_mps, m_kg, k.m_ref_kg), k.h_max_ap_m,
                               k.h_max_ld_m);
}

/// The discrete choices of the laws at a condition: whether it is above the tropopause (3.2), below
/// the reduced-power cut-off (3.8) and above h_des (3.7.3). A point calculation takes them from its
/// altitude and mass (laws_at()); the trajectory integrator from the mode of its step, so that the
/// right-hand side of a step is one smooth law and every switch is located inside the step instead
/// of being crossed by a stage.
/// @tparam M a bool or a mask array
template <class M>
struct Laws {
  /// @var above_trop
  /// At or above the tropopause (3.2).
  /// @var reduced
  /// Below the reduced-power cut-off 0.8 h_max/act (3.8).
  /// @var high_thrust
  /// Above h_des: C_Tdes,high in the clean descent (3.7.3).
  M above_trop, reduced, high_thrust;
};

/// The laws at altitude h [m] and mass m [kg] (the point calculation's choice).
/// @param k the flight's coefficients
/// @param h_m altitude [m]
/// @param m_kg mass [kg]
/// @return above the tropopause, below the reduced-power cut-off, above h_des
template <class T, class C>
BADATP_ALWAYS_INLINE Laws<num::mask_t<T>> laws_at(const Coefficients<C>& k, const T& h_m, const T& m_kg) {
  return {above_tropopause(k.atm, h_m), below_reduced_power_cutoff(k, h_m, m_kg), above_h_des(k.des, h_m)};
}

/// Reduced climb power coefficient [-] at mass m [kg]: C_red where `reduced` holds (below the
/// cut-off), 1 elsewhere.
/// @param k the flight's coefficients
/// @param reduced a bool or a mask: below the reduced-power cut-off
/// @param m_kg mass [kg]
/// @return C_pow,red [-]
template <class T, class C, class M>
T reduced_power_at(const Coefficients<C>& k, const M& reduced, const T& m_kg) {
  const T c_red = num::select(reduced, k.c_red, num::constant_like(m_kg, 0.0));
  return num::select(c_red == 0.0, 1.0, reduced_climb_power(c_red, m_kg, k.m_max_kg, k.m_min_kg));
}

/// Control case (a) of 3.1 in climb: max climb thrust, clean drag (also in TO and IC: the
/// configuration only sets V_min), reduced power, the given energy share factor.
/// @tparam E the engine type
/// @param k the flight's coefficients
/// @param laws the laws of the condition (laws_at() or the step's mode)
/// @param h_m altitude [m]
/// @param m_kg mass [kg]
/// @param air the air at the condition
/// @param vtas true airspeed [m/s], > 0
/// @param esf energy share factor [-]
/// @param cos_phi cos φ [-] of the bank angle
/// @return thrust, drag [N], fuel flow [kg/s], C_pow,red, ROCD [m/s]
template <EngineType E, class T, class C, class M, class B>
Forces<T> climb_at_speed(const Coefficients<C>& k, const Laws<M>& laws, const T& h_m, const T& m_kg,
                         const BasicAir<T>& air, const T& vtas, const T& esf, const B& cos_phi) {
  Forces<T> f{};
  f.thrust_N = max_climb_thrust_at<E>(k, h_m, vtas);
  f.drag_N = clean_drag(k, m_kg, air, vtas, cos_phi);
  f.fuel_kgps = nominal_fuel_flow<E>(k.fuel, f.thrust_N, T(vtas / units::kt));
  f.cpow_red = reduced_power_at(k, laws.reduced, m_kg);
  f.esf = esf;
  f.rocd_mps = rocd_total_energy(f.thrust_N, f.drag_N, vtas, m_kg, esf, f.cpow_red, temperature_ratio(air, k.atm));
  f.dv_dt = num::constant_like(h_m, 0.0);
  f.max_cruise_thrust_N = num::constant_like(h_m, 0.0);
  f.thrust_limited = f.accel_limited = f.glide_path = num::mask_like(h_m, false);
  return f;
}

/// The cruise of the tables (3.7.2): thrust = drag, cruise fuel flow on it (not capped by the max
/// cruise thrust: test "ptf_cruise_fuel_is_not_capped_by_max_cruise_thrust").
/// @tparam E the engine type
/// @param k the flight's coefficients
/// @param h_m altitude [m]
/// @param m_kg mass [kg]
/// @param air the air at the condition
/// @param vtas true airspeed [m/s], > 0
/// @param config configuration code (code()) whose polar gives the drag: CR in cruise
/// @param cos_phi cos φ [-] of the bank angle
/// @return thrust = drag [N], fuel flow [kg/s], (T_cruise)_MAX [N] and whether the drag exceeds it
template <EngineType E, class T, class C, class B>
Forces<T> cruise_at_speed(const Coefficients<C>& k, const T& h_m, const T& m_kg, const BasicAir<T>& air,
                          const T& vtas, const T& config, const B& cos_phi) {
  Forces<T> f{};
  f.drag_N = configuration_drag(k, config, m_kg, air, vtas, cos_phi);
  f.max_cruise_thrust_N = max_cruise_thrust(max_climb_thrust_at<E>(k, h_m, vtas), k.c_tcr);
  f.thrust_limited = f.drag_N > f.max_cruise_thrust_N;
  f.thrust_N = f.drag_N;
  f.fuel_kgps = cruise_fuel_flow<E>(k.fuel, f.thrust_N, T(vtas / units::kt));
  f.esf = f.cpow_red = num::constant_like(h_m, 1.0);
  f.rocd_mps = f.dv_dt = num::constant_like(h_m, 0.0);
  f.accel_limited = f.glide_path = num::mask_like(h_m, false);
  return f;
}

/// Control case (a) of 3.1 in descent: descent thrust of the configuration (code) and altitude,
/// its drag (C_des,exp applied), descent fuel flow, the given energy share factor.
/// @tparam E the engine type
/// @param k the flight's coefficients
/// @param laws the laws of the condition (laws_at() or the step's mode)
/// @param h_m altitude [m]
/// @param m_kg mass [kg]
/// @param air the air at the condition
/// @param vtas true airspeed [m/s], > 0
/// @param esf energy share factor [-]
/// @param config configuration code (code())
/// @param cos_phi cos φ [-] of the bank angle
/// @return thrust, drag [N], fuel flow [kg/s], ROCD [m/s] (< 0 descending)
template <EngineType E, class T, class C, class M, class B>
Forces<T> descent_at_speed(const Coefficients<C>& k, const Laws<M>& laws, const T& h_m, const T& m_kg,
                           const BasicAir<T>& air, const T& vtas, const T& esf, const T& config, const B& cos_phi) {
  Forces<T> f{};
  const T t_max = max_climb_thrust_at<E>(k, h_m, vtas);
  f.drag_N = descent_drag(k, config, m_kg, air, vtas, cos_phi);
  f.thrust_N = descent_thrust(k.des, laws.high_thrust, config, t_max);
  f.fuel_kgps = descent_fuel_flow<E>(k.fuel, config, T(h_m / units::ft), f.thrust_N, T(vtas / units::kt));
  f.esf = esf;
  f.cpow_red = num::constant_like(h_m, 1.0);
  f.rocd_mps = rocd_total_energy(f.thrust_N, f.drag_N, vtas, m_kg, esf, 1.0, temperature_ratio(air, k.atm));
  f.dv_dt = f.max_cruise_thrust_N = num::constant_like(h_m, 0.0);
  f.thrust_limited = f.accel_limited = f.glide_path = num::mask_like(h_m, false);
  return f;
}

/// Approach and landing on at least a 3° path, control case (c) of 3.1. C_Tdes,app and C_Tdes,ld are
/// set to give a 3° descent gradient (3.7.3 note); away from the reference mass that fixed thrust
/// fraction can give a shallower path or even a climb, and the descent would never end. Where the
/// configuration is AP or LD and the path is shallower than 3°, the thrust is the one that flies
/// the 3° path at the speed (never below zero or above max climb thrust); `f` is the result of
/// descent_at_speed() for the same condition.
/// @tparam E the engine type
/// @param k the flight's coefficients
/// @param h_m altitude [m]
/// @param m_kg mass [kg]
/// @param air the air at the condition
/// @param vtas true airspeed [m/s], > 0
/// @param config configuration code (code())
/// @param f in: descent_at_speed() of the condition; out: thrust, ROCD and fuel flow of the 3° path
///          where glide_path is set
template <EngineType E, class T, class C>
void glide_path(const Coefficients<C>& k, const T& h_m, const T& m_kg, const BasicAir<T>& air, const T& vtas,
                const T& config, Forces<T>& f) {
  const T rocd_3deg = -vtas * std::sin(3.0 * units::deg);
  f.glide_path = (config >= code(Configuration::AP)) && (f.rocd_mps > rocd_3deg);
  if (!num::any(f.glide_path)) return;
  const T tr = temperature_ratio(air, k.atm);
  const T t = num::clamp(thrust_for_rocd(rocd_3deg, f.drag_N, vtas, m_kg, f.esf, tr), 0.0,
                         max_climb_thrust_at<E>(k, h_m, vtas));
  f.thrust_N = num::select(f.glide_path, t, f.thrust_N);
  f.rocd_mps = num::select(f.glide_path, rocd_total_energy(t, f.drag_N, vtas, m_kg, f.esf, 1.0, tr), f.rocd_mps);
  f.fuel_kgps = num::select(
      f.glide_path, descent_fuel_flow<E>(k.fuel, config, T(h_m / units::ft), t, T(vtas / units::kt)), f.fuel_kgps);
}

/// Level flight in cruise (3.7.2, 5.2). At a constant speed (`law` 0): thrust = drag capped at the
/// max cruise thrust (the speed is held; thrust_limited says so). Accelerating (`law` +1) at the
/// smaller of the longitudinal limit of 5.2 and what the max cruise thrust leaves; decelerating
/// (`law` −1) at the limit, throttled back but never below zero thrust or idle fuel flow.
/// @tparam E the engine type
/// @param k the flight's coefficients
/// @param law 0 constant speed, > 0 accelerating, < 0 decelerating
/// @param h_m altitude [m]
/// @param m_kg mass [kg]
/// @param air the air at the condition
/// @param vtas true airspeed [m/s], > 0
/// @param config configuration code (code()) whose polar gives the drag: CR in cruise
/// @param cos_phi cos φ [-] of the bank angle
/// @return thrust, drag [N], fuel flow [kg/s], TAS rate [m/s^2]; ROCD 0
template <EngineType E, class T, class C, class B>
Forces<T> level_flight(const Coefficients<C>& k, int law, const T& h_m, const T& m_kg, const BasicAir<T>& air,
                       const T& vtas, const T& config, const B& cos_phi) {
  Forces<T> f = cruise_at_speed<E>(k, h_m, m_kg, air, vtas, config, cos_phi);
  const T t_max = f.max_cruise_thrust_N;
  if (law == 0) {
    f.thrust_N = num::min(f.drag_N, t_max);
  } else {
    const T a = law > 0 ? num::min(k.a_l_max_mps2, (t_max - f.drag_N) / m_kg) : T(num::constant_like(h_m, -k.a_l_max_mps2));
    // accelerating: the limit bound, or the max cruise thrust barely above the drag (the schedule's
    // speed is then almost out of reach: thrust_limited)
    f.accel_limited = num::mask_like(h_m, false);
    f.thrust_limited = num::mask_like(h_m, false);
    if (law > 0) {
      f.accel_limited = a == k.a_l_max_mps2;
      f.thrust_limited = t_max - f.drag_N < 1e-3 * m_kg * k.a_l_max_mps2;
    }
    f.thrust_N = num::max(0.0, f.drag_N + m_kg * a);
    f.dv_dt = (f.thrust_N - f.drag_N) / m_kg;
  }
  f.fuel_kgps = cruise_fuel_flow<E>(k.fuel, f.thrust_N, T(vtas / units::kt));
  if (law < 0) f.fuel_kgps = num::max(f.fuel_kgps, idle_fuel_flow<E>(k.fuel, T(h_m / units::ft)));
  return f;
}

/// A speed change in climb or descent (3.1): the constant energy share factor of the law splits the
/// power between speed and altitude, within the longitudinal limit of 5.2. In climb max climb thrust
/// with reduced power; in descent the descent thrust of the configuration (code), a deceleration at
/// idle (C_Tdes,low: the approach and landing fractions can equal the drag at low mass and would never
/// slow down).
/// @tparam P Phase::Climb or Phase::Descent
/// @tparam E the engine type
/// @param k the flight's coefficients
/// @param laws the laws of the condition (laws_at() or the step's mode)
/// @param accelerate true to accelerate, false to decelerate
/// @param h_m altitude [m]
/// @param m_kg mass [kg]
/// @param air the air at the condition
/// @param vtas true airspeed [m/s], > 0
/// @param config configuration code (code())
/// @param cos_phi cos φ [-] of the bank angle
/// @return thrust, drag [N], fuel flow [kg/s], ESF 0.3 or 1.7, TAS rate [m/s^2], ROCD [m/s]
template <Phase P, EngineType E, class T, class C, class M, class B>
Forces<T> speed_change(const Coefficients<C>& k, const Laws<M>& laws, bool accelerate, const T& h_m, const T& m_kg,
                       const BasicAir<T>& air, const T& vtas, const T& config, const B& cos_phi) {
  static_assert(P == Phase::Climb || P == Phase::Descent, "speed changes in cruise are level_flight()");
  const T one = num::constant_like(h_m, 1.0);
  Forces<T> f = P == Phase::Climb ? climb_at_speed<E>(k, laws, h_m, m_kg, air, vtas, one, cos_phi)
                                  : descent_at_speed<E>(k, laws, h_m, m_kg, air, vtas, one, config, cos_phi);
  if (P == Phase::Descent && !accelerate) {
    const T t_idle = k.des.low * max_climb_thrust_at<E>(k, h_m, vtas);
    const num::mask_t<T> lower = t_idle < f.thrust_N;
    f.thrust_N = num::select(lower, t_idle, f.thrust_N);
    f.fuel_kgps = num::select(
        lower, descent_fuel_flow<E>(k.fuel, config, T(h_m / units::ft), t_idle, T(vtas / units::kt)), f.fuel_kgps);
  }
  const double share = energy_share_speed_change(accelerate, P);
  const T power = (f.thrust_N - f.drag_N) * vtas * f.cpow_red;
  const T dv = (1.0 - share) * power / (m_kg * vtas);  // the share 1 − f{M} of the power goes to the speed (3.1)
  f.accel_limited = num::max(dv, -dv) > k.a_l_max_mps2;
  f.dv_dt = num::clamp(dv, -k.a_l_max_mps2, k.a_l_max_mps2);  // eq. 5.2-1
  f.esf = num::constant_like(h_m, share);
  f.rocd_mps = rocd_for_tas_rate(power, vtas, m_kg, f.dv_dt, temperature_ratio(air, k.atm));
  return f;
}

}  // namespace generic

/// Rate of climb/descent [m/s] from the total-energy model (3.1, with C_pow,red of 3.8) including
/// the temperature ratio of the PressureAltitude atmosphere (1 in Bada37).
/// @param thrust_N thrust [N]
/// @param drag_N drag [N]
/// @param vtas true airspeed [m/s], ≥ 0
/// @param m_kg mass [kg], > 0
/// @param esf energy share factor [-] (energy_share_factor())
/// @param cpow_red C_pow,red [-] (reduced_climb_power() in climb, else 1)
/// @param temp_ratio (T − ΔT)/T [-] (temperature_ratio(); 1 in Bada37)
/// @return ROCD [m/s]: > 0 climbing, < 0 descending
inline double rocd_total_energy(double thrust_N, double drag_N, double vtas, double m_kg, double esf,
                                double cpow_red = 1.0, double temp_ratio = 1.0) noexcept {
  return generic::rocd_total_energy(thrust_N, drag_N, vtas, m_kg, esf, cpow_red, temp_ratio);
}

/// Thrust [N] needed to fly ROCD [m/s] at TAS v [m/s] with ESF f (control case (c) of 3.1).
/// @param rocd_mps rate of climb [m/s] (< 0 descending)
/// @param drag_N drag [N]
/// @param vtas true airspeed [m/s], > 0
/// @param m_kg mass [kg], > 0
/// @param esf energy share factor [-], > 0
/// @param temp_ratio (T − ΔT)/T [-], > 0 (1 in Bada37)
/// @return the thrust [N] (may be negative: then the path needs more drag)
inline double thrust_for_rocd(double rocd_mps, double drag_N, double vtas, double m_kg, double esf,
                              double temp_ratio = 1.0) noexcept {
  return generic::thrust_for_rocd(rocd_mps, drag_N, vtas, m_kg, esf, temp_ratio);
}

/// TAS rate of change [m/s^2] for given thrust, drag and ROCD (control case (b) of 3.1).
/// @param thrust_N thrust [N]
/// @param drag_N drag [N]
/// @param vtas true airspeed [m/s], > 0
/// @param m_kg mass [kg], > 0
/// @param rocd_mps rate of climb [m/s] (< 0 descending)
/// @return dV_TAS/dt [m/s^2]
inline double tas_rate(double thrust_N, double drag_N, double vtas, double m_kg, double rocd_mps) noexcept {
  // (T − D)V = m g dh/dt + m V dV/dt, solved for dV/dt: the inverse of rocd_for_tas_rate()
  return ((thrust_N - drag_N) * vtas - m_kg * constants::g0 * rocd_mps) / (m_kg * vtas);
}

}  // namespace badatp
