// CAS/TAS/Mach conversions and the crossover altitude: BADA 3.7 section 3.2 (e)-(g).
#pragma once

#include <cmath>

#include "badatp/atmosphere.hpp"

namespace badatp {
namespace generic {

/// x^(1/μ) = x^3.5 for γ = 1.4, as x³·√x (one square root instead of a pow).
template <class Num = num::Exact, class X>
num::value_t<X> pow_inv_mu(const X& x) {
  static_assert(constants::gamma == 1.4, "pow_inv_mu assumes gamma = 1.4");
  const num::value_t<X> y = x;
  return y * y * y * Num::sqrt(y);
}

/// TAS [m/s] from CAS [m/s] at the air `air`. Valid for subsonic CAS (0 ≤ CAS < a0).
template <class Num = num::Exact, class T, class V>
num::common_t<T, V> cas_to_tas(const V& vcas, const BasicAir<T>& air) {
  using namespace constants;
  using R = num::common_t<T, V>;
  const R inner = pow_inv_mu<Num>(1.0 + mu / 2.0 * rho0 / p0 * vcas * vcas) - 1.0;
  return Num::sqrt(2.0 * air.p / (mu * air.rho) * (Num::pow(1.0 + p0 / air.p * inner, mu) - 1.0));  // eq. 3.2-12
}

/// CAS [m/s] from TAS [m/s] at the air `air`.
template <class Num = num::Exact, class T>
T tas_to_cas(const T& vtas, const BasicAir<T>& air) {
  using namespace constants;
  const T inner = pow_inv_mu<Num>(1.0 + mu / 2.0 * air.rho / air.p * vtas * vtas) - 1.0;
  return Num::sqrt(2.0 * p0 / (mu * rho0) * (Num::pow(1.0 + air.p / p0 * inner, mu) - 1.0));  // eq. 3.2-13
}

/// TAS [m/s] from Mach [-].
template <class T, class M>
num::common_t<T, M> mach_to_tas(const M& mach, const BasicAir<T>& air) {
  return mach * air.a;  // eq. 3.2-17
}

/// Mach [-] from TAS [m/s]: the inverse of mach_to_tas.
template <class T>
T tas_to_mach(const T& vtas, const BasicAir<T>& air) {
  return vtas / air.a;
}

/// Pressure ratio δ_trans at which CAS [m/s] and Mach give the same TAS.
/// (a0)ISA is sqrt(γ R T0) = 340.294 m/s (the manual prints 340.29).
template <class Num = num::Exact, class T>
T crossover_pressure_ratio(const T& vcas, const T& mach) {
  using namespace constants;
  const double a0 = speed_of_sound<Num>(T0);
  const double e = gamma / (gamma - 1.0);
  const T num = Num::pow(1.0 + (gamma - 1.0) / 2.0 * (vcas / a0) * (vcas / a0), e) - 1.0;
  const T den = Num::pow(1.0 + (gamma - 1.0) / 2.0 * mach * mach, e) - 1.0;
  return num / den;  // eq. 3.2-20
}

}  // namespace generic

/// TAS [m/s] from CAS [m/s] at the given air. Valid for subsonic CAS (0 ≤ CAS < a0).
inline double cas_to_tas(double vcas, const Air& air) noexcept { return generic::cas_to_tas(vcas, air); }

/// CAS [m/s] from TAS [m/s] at the given air (subsonic).
inline double tas_to_cas(double vtas, const Air& air) noexcept { return generic::tas_to_cas(vtas, air); }

/// TAS [m/s] from Mach [-] at the given air.
inline double mach_to_tas(double mach, const Air& air) noexcept { return generic::mach_to_tas(mach, air); }

/// Mach [-] from TAS [m/s] at the given air.
inline double tas_to_mach(double vtas, const Air& air) noexcept { return generic::tas_to_mach(vtas, air); }

/// Pressure ratio δ_trans at which CAS [m/s] and Mach give the same TAS (vcas > 0, mach > 0).
inline double crossover_pressure_ratio(double vcas, double mach) noexcept {
  return generic::crossover_pressure_ratio(vcas, mach);
}

/// Crossover (Mach/CAS transition) altitude [m] between CAS [m/s] and Mach (section 3.2 (g)):
/// the altitude of the pressure ratio δ_trans, extended above the tropopause with the exponential
/// pressure law. Requires vcas > 0 and mach > 0.
inline double crossover_altitude_m(double vcas, double mach, const Environment& env) noexcept {
  return altitude_at_pressure(crossover_pressure_ratio(vcas, mach) * constants::p0, env);
}

}  // namespace badatp
