/// @file
/// @brief CAS/TAS/Mach conversions and the crossover altitude: BADA 3.7 section 3.2 (e)-(g).
///
/// The functions of namespace badatp::generic in this header are templates over the number type T
/// (`double`, or an Eigen column array: a block of conditions or aircraft) and, where they call
/// sqrt/pow/exp/log, over the numeric policy `Num` (num::Exact, num::Fast); their documentation
/// gives the units, element by element.
#pragma once

#include <cmath>

#include "badatp/model/atmosphere.hpp"

namespace badatp {
namespace generic {

/// x^(1/μ) = x^3.5 for γ = 1.4, as x³·√x (one square root instead of a pow).
/// @param x operand [-], ≥ 0
/// @return x^3.5 [-]
template <class Num = num::Exact, class X>
num::value_t<X> pow_inv_mu(const X& x) {
  static_assert(constants::gamma == 1.4, "pow_inv_mu assumes gamma = 1.4");
  const num::value_t<X> y = x;
  return y * y * y * Num::sqrt(y);
}

/// TAS [m/s] from CAS [m/s] at the air `air`. Implements eq. 3.2-12; valid for subsonic CAS
/// (0 ≤ CAS < a0).
/// @param vcas calibrated airspeed [m/s] (a number or one per element)
/// @param air the air at the condition (pressure [Pa], density [kg/m^3])
/// @return true airspeed [m/s]
template <class Num = num::Exact, class T, class V>
num::common_t<T, V> cas_to_tas(const V& vcas, const BasicAir<T>& air) {
  using namespace constants;
  using R = num::common_t<T, V>;
  const R inner = pow_inv_mu<Num>(1.0 + mu / 2.0 * rho0 / p0 * vcas * vcas) - 1.0;
  return Num::sqrt(2.0 * air.p / (mu * air.rho) * (Num::pow(1.0 + p0 / air.p * inner, mu) - 1.0));  // eq. 3.2-12
}

/// CAS [m/s] from TAS [m/s] at the air `air`. Implements eq. 3.2-13.
/// @param vtas true airspeed [m/s], ≥ 0
/// @param air the air at the condition
/// @return calibrated airspeed [m/s]
template <class Num = num::Exact, class T>
T tas_to_cas(const T& vtas, const BasicAir<T>& air) {
  using namespace constants;
  const T inner = pow_inv_mu<Num>(1.0 + mu / 2.0 * air.rho / air.p * vtas * vtas) - 1.0;
  return Num::sqrt(2.0 * p0 / (mu * rho0) * (Num::pow(1.0 + air.p / p0 * inner, mu) - 1.0));  // eq. 3.2-13
}

/// TAS [m/s] from Mach [-]. Implements eq. 3.2-17.
/// @param mach Mach number [-] (a number or one per element)
/// @param air the air at the condition (speed of sound [m/s])
/// @return true airspeed [m/s]
template <class T, class M>
num::common_t<T, M> mach_to_tas(const M& mach, const BasicAir<T>& air) {
  return mach * air.a;  // eq. 3.2-17
}

/// Mach [-] from TAS [m/s]: the inverse of mach_to_tas.
/// @param vtas true airspeed [m/s]
/// @param air the air at the condition
/// @return Mach number [-]
template <class T>
T tas_to_mach(const T& vtas, const BasicAir<T>& air) {
  return vtas / air.a;
}

/// The ISA sea-level speed of sound a0 = √(γ R T0) [m/s] (340.294 m/s; 3.2-10 at T0).
/// @return a0 [m/s]
template <class Num = num::Exact>
double sea_level_speed_of_sound() {
  return speed_of_sound<Num>(constants::T0);
}

/// Pressure ratio δ_trans [-] at which CAS [m/s] and Mach give the same TAS. Implements eq. 3.2-20.
/// (a0)ISA is sqrt(γ R T0) = 340.294 m/s (the manual prints 340.29).
/// @param vcas calibrated airspeed [m/s], > 0
/// @param mach Mach number [-], > 0
/// @return δ_trans = p_trans/p0 [-]
template <class Num = num::Exact, class T>
T crossover_pressure_ratio(const T& vcas, const T& mach) {
  using namespace constants;
  const double a0 = sea_level_speed_of_sound<Num>();
  const double e = gamma / (gamma - 1.0);
  const T num = Num::pow(1.0 + (gamma - 1.0) / 2.0 * (vcas / a0) * (vcas / a0), e) - 1.0;
  const T den = Num::pow(1.0 + (gamma - 1.0) / 2.0 * mach * mach, e) - 1.0;
  return num / den;  // eq. 3.2-20
}

/// The crossover altitude [m] of a crossover pressure ratio δ_trans (crossover_pressure_ratio()):
/// the altitude whose pressure is δ_trans·p0 in the atmosphere `a` (3.2 (g)).
/// @param delta_trans crossover pressure ratio [-]
/// @param a the atmosphere's constants
/// @return the crossover altitude [m]
template <class Num = num::Exact, class T, class C>
T crossover_altitude_of_ratio(const T& delta_trans, const AtmosphereParams<C>& a) {
  return altitude_at_pressure<Num>(T(delta_trans * constants::p0), a);
}

/// θ of a crossover pressure ratio δ_trans, as altitude_at_pressure() takes it for δ_trans·p0
/// (independent of ΔT_ISA: the crossover below the tropopause is altitude_below_tropopause() of it).
/// @param delta_trans crossover pressure ratio [-]
/// @return θ [-]
template <class Num = num::Exact>
double crossover_theta(double delta_trans) {
  return pressure_theta<Num>(delta_trans * constants::p0 / constants::p0);
}

}  // namespace generic

/// TAS [m/s] from CAS [m/s] at the given air (3.2 (e)). Valid for subsonic CAS (0 ≤ CAS < a0).
/// @param vcas calibrated airspeed [m/s], 0 ≤ vcas < a0 = 340.294 m/s
/// @param air the air at the condition (atmosphere())
/// @return true airspeed [m/s]; NaN in, NaN out
inline double cas_to_tas(double vcas, const Air& air) noexcept { return generic::cas_to_tas(vcas, air); }

/// CAS [m/s] from TAS [m/s] at the given air (subsonic; 3.2 (e)).
/// @param vtas true airspeed [m/s], ≥ 0 and below the speed of sound
/// @param air the air at the condition (atmosphere())
/// @return calibrated airspeed [m/s]; NaN in, NaN out
inline double tas_to_cas(double vtas, const Air& air) noexcept { return generic::tas_to_cas(vtas, air); }

/// TAS [m/s] from Mach [-] at the given air (3.2 (f)).
/// @param mach Mach number [-], ≥ 0
/// @param air the air at the condition (atmosphere())
/// @return true airspeed [m/s]
inline double mach_to_tas(double mach, const Air& air) noexcept { return generic::mach_to_tas(mach, air); }

/// Mach [-] from TAS [m/s] at the given air (3.2 (f)).
/// @param vtas true airspeed [m/s], ≥ 0
/// @param air the air at the condition (atmosphere())
/// @return Mach number [-]
inline double tas_to_mach(double vtas, const Air& air) noexcept { return generic::tas_to_mach(vtas, air); }

/// Pressure ratio δ_trans at which CAS [m/s] and Mach give the same TAS (vcas > 0, mach > 0; 3.2 (g)).
/// @param vcas calibrated airspeed [m/s], > 0
/// @param mach Mach number [-], > 0
/// @return δ_trans = p_trans/p0 [-] (< 1 for the CAS/Mach pairs of the APF files)
inline double crossover_pressure_ratio(double vcas, double mach) noexcept {
  return generic::crossover_pressure_ratio(vcas, mach);
}

/// Crossover (Mach/CAS transition) altitude [m] between CAS [m/s] and Mach (section 3.2 (g)):
/// the altitude of the pressure ratio δ_trans, extended above the tropopause with the exponential
/// pressure law. Requires vcas > 0 and mach > 0.
/// @param vcas calibrated airspeed [m/s], > 0 (the schedule's V2)
/// @param mach Mach number [-], > 0 (the schedule's M)
/// @param env temperature deviation ΔT_ISA [K] and atmosphere model
/// @return the crossover altitude [m] (negative when the pair crosses over below sea level)
inline double crossover_altitude_m(double vcas, double mach, const Environment& env) noexcept {
  return generic::crossover_altitude_of_ratio(crossover_pressure_ratio(vcas, mach), generic::atmosphere_params(env));
}

}  // namespace badatp
