// CAS/TAS/Mach conversions and the crossover altitude: BADA 3.7 section 3.2 (e)-(g).
#pragma once

#include <cmath>

#include "badatp/atmosphere.hpp"

namespace badatp {

namespace detail {
/// x^(1/μ) = x^3.5 for γ = 1.4, as x³·√x (one square root instead of a pow).
inline double pow_inv_mu(double x) noexcept {
  static_assert(constants::gamma == 1.4, "pow_inv_mu assumes gamma = 1.4");
  return x * x * x * std::sqrt(x);
}
}  // namespace detail

/// TAS [m/s] from CAS [m/s] at the given air (eq. 3.2-12). Valid for subsonic CAS (0 ≤ CAS < a0).
inline double cas_to_tas(double vcas, const Air& air) noexcept {
  using namespace constants;
  const double inner = detail::pow_inv_mu(1.0 + mu / 2.0 * rho0 / p0 * vcas * vcas) - 1.0;
  return std::sqrt(2.0 * air.p / (mu * air.rho) *
                   (std::pow(1.0 + p0 / air.p * inner, mu) - 1.0));  // eq. 3.2-12
}

/// CAS [m/s] from TAS [m/s] at the given air (eq. 3.2-13).
inline double tas_to_cas(double vtas, const Air& air) noexcept {
  using namespace constants;
  const double inner = detail::pow_inv_mu(1.0 + mu / 2.0 * air.rho / air.p * vtas * vtas) - 1.0;
  return std::sqrt(2.0 * p0 / (mu * rho0) *
                   (std::pow(1.0 + air.p / p0 * inner, mu) - 1.0));  // eq. 3.2-13
}

/// TAS [m/s] from Mach [-] (eq. 3.2-17).
inline double mach_to_tas(double mach, const Air& air) noexcept { return mach * air.a; }  // eq. 3.2-17

/// Mach [-] from TAS [m/s] (eq. 3.2-17).
inline double tas_to_mach(double vtas, const Air& air) noexcept { return vtas / air.a; }  // eq. 3.2-17

/// Pressure ratio δ_trans at which CAS [m/s] and Mach give the same TAS (eq. 3.2-20).
/// (a0)ISA is sqrt(γ R T0) = 340.294 m/s (the manual prints 340.29).
inline double crossover_pressure_ratio(double vcas, double mach) noexcept {
  using namespace constants;
  const double a0 = speed_of_sound(T0);
  const double e = gamma / (gamma - 1.0);
  const double num = std::pow(1.0 + (gamma - 1.0) / 2.0 * (vcas / a0) * (vcas / a0), e) - 1.0;
  const double den = std::pow(1.0 + (gamma - 1.0) / 2.0 * mach * mach, e) - 1.0;
  return num / den;  // eq. 3.2-20
}

/// Crossover (Mach/CAS transition) altitude [m] between CAS [m/s] and Mach (eq. 3.2-18 to 3.2-20),
/// extended above the tropopause with eq. 3.2-16. Requires vcas > 0 and mach > 0.
inline double crossover_altitude_m(double vcas, double mach, const Environment& env) noexcept {
  const double delta = crossover_pressure_ratio(vcas, mach);      // eq. 3.2-20
  return altitude_at_pressure(delta * constants::p0, env);        // eq. 3.2-18, 3.2-19
}

}  // namespace badatp
