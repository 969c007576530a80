// Atmosphere with a temperature deviation from ISA: BADA 3.7 User Manual section 3.2 (a)-(d).
#pragma once

#include <cmath>

#include "badatp/units.hpp"

namespace badatp {

/// Which reading of "altitude" and "temperature deviation" the atmosphere uses.
///
/// - `Bada37`: the model exactly as printed in BADA 3.7 section 3.2: ΔT_ISA raises the sea-level
///   temperature (eq. 3.2-2), the tropopause moves with it (eq. 3.2-1), pressure follows the shifted
///   temperature profile (eq. 3.2-15, 3.2-16), so p(h) depends on ΔT_ISA.
/// - `PressureAltitude`: the convention of later BADA 3 revisions: altitude is geopotential pressure
///   altitude, p(h) is the ISA pressure whatever ΔT_ISA is, the tropopause is fixed at 11,000 m,
///   T = T_ISA(h) + ΔT_ISA, and the total-energy ROCD carries the factor (T − ΔT)/T
///   (see `temperature_ratio`).
///
/// At ΔT_ISA = 0 both models give identical numbers (bit for bit).
enum class AtmosphereModel { Bada37, PressureAltitude };

/// Flight conditions that do not belong to the aircraft: temperature deviation and model.
struct Environment {
  double dT_isa_K = 0.0;                               ///< ΔT_ISA [K] (a temperature difference)
  AtmosphereModel model = AtmosphereModel::Bada37;
};

/// State of the air at one altitude (SI).
struct Air {
  double T;    ///< temperature [K]
  double p;    ///< pressure [Pa]
  double rho;  ///< density [kg/m^3]
  double a;    ///< speed of sound [m/s]
};

namespace detail {
/// −g/(κ_T R) ≈ 5.25583, computed rather than the printed rounded value (eq. 3.2-15).
inline constexpr double p_exponent = -constants::g0 / (constants::kappa_T * constants::R);
}  // namespace detail

/// Tropopause altitude [m] for ΔT_ISA [K]. Bada37: eq. 3.2-1; PressureAltitude: 11,000 m.
inline double tropopause_m(const Environment& env) noexcept {
  if (env.model == AtmosphereModel::PressureAltitude) return constants::h_trop_isa;
  return constants::h_trop_isa + 1000.0 * env.dT_isa_K / 6.5;  // eq. 3.2-1
}

/// Speed of sound [m/s] at temperature T [K]: sqrt(γ R T) (eq. 3.2-17; 3.2-10 and 3.2-11 print rounded forms).
inline double speed_of_sound(double T_K) noexcept {
  return std::sqrt(constants::gamma * constants::R * T_K);  // eq. 3.2-17
}

/// Air at altitude h [m] (geometric in Bada37, pressure altitude in PressureAltitude), any h below
/// about 20 km (the two-layer model of 3.2 has no stratospheric gradient). NaN in, NaN out.
inline Air atmosphere(double h_m, const Environment& env) noexcept {
  using namespace constants;
  const double h_trop = tropopause_m(env);
  const bool pa = env.model == AtmosphereModel::PressureAltitude;
  // Sea-level temperature of the temperature profile that defines pressure.
  const double T0_p = pa ? T0 : T0 + env.dT_isa_K;           // eq. 3.2-2
  const double T_trop_p = T0_p + kappa_T * h_trop;           // = 216.65 K (to rounding) in both models
  const double p_trop = p0 * std::pow(T_trop_p / T0_p, detail::p_exponent);  // eq. 3.2-15 at h_trop
  double T_p, p;
  if (!(h_m >= h_trop)) {  // (a NaN altitude takes this branch: NaN in, NaN out for T too)
    T_p = T0_p + kappa_T * h_m;                              // eq. 3.2-5
    p = p0 * std::pow(T_p / T0_p, detail::p_exponent);       // eq. 3.2-15
  } else {
    // eq. 3.2-4: T_trop = 216.65 K in both models. (T0 + κ_T·11000 is 216.64999999999998 in double;
    // using it in one model only broke the bit-for-bit agreement of the models at ΔT = 0.)
    T_p = T_trop;
    p = p_trop * std::exp(-g0 / (R * T_trop) * (h_m - h_trop));  // eq. 3.2-16
  }
  const double T = pa ? T_p + env.dT_isa_K : T_p;
  // ρ = p/(R T): identical to eq. 3.2-6/3.2-7/3.2-9 with (ρ0)ISA = p0/(R T0).
  const double rho = p / (R * T);
  return Air{T, p, rho, speed_of_sound(T)};
}

/// Temperature ratio (T − ΔT)/T that the PressureAltitude model applies to the ROCD of the
/// total-energy model and to the energy share factor; 1 in Bada37.
inline double temperature_ratio(const Air& air, const Environment& env) noexcept {
  if (env.model == AtmosphereModel::Bada37) return 1.0;
  return (air.T - env.dT_isa_K) / air.T;
}

/// Altitude [m] at which the pressure is p [Pa] (inverse of `atmosphere`), for p > 0.
inline double altitude_at_pressure(double p_Pa, const Environment& env) noexcept {
  using namespace constants;
  const double h_trop = tropopause_m(env);
  const bool pa = env.model == AtmosphereModel::PressureAltitude;
  const double T0_p = pa ? T0 : T0 + env.dT_isa_K;
  const double T_trop_p = T0_p + kappa_T * h_trop;
  const double p_trop = p0 * std::pow(T_trop_p / T0_p, detail::p_exponent);
  if (p_Pa > p_trop) {
    const double theta = std::pow(p_Pa / p0, 1.0 / detail::p_exponent);  // eq. 3.2-19
    return T0_p * (1.0 - theta) / -kappa_T;                              // eq. 3.2-18 (in metres)
  }
  return h_trop - std::log(p_Pa / p_trop) * R * T_trop / g0;             // eq. 3.2-16 inverted
}

}  // namespace badatp
