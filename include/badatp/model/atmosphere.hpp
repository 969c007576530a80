/// @file
/// @brief Atmosphere with a temperature deviation from ISA: BADA 3.7 User Manual section 3.2 (a)-(d).
///
/// The functions of namespace badatp::generic here (and in every header of the generic model) are
/// templates over the number type T — `double` for one condition, or an Eigen column array
/// (numeric_eigen.hpp) for a block — and, where they call sqrt/pow/exp/log, over the numeric policy
/// `Num` (num::Exact, the default, or num::Fast). Coefficient arguments of type C are a number or an
/// array of one per element. Their documentation gives units only; the domain is that of the scalar
/// function of the same name in namespace badatp.
#pragma once

#include <cmath>

#include "badatp/model/numeric.hpp"
#include "badatp/model/units.hpp"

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
/// @var AtmosphereModel::Bada37
/// BADA 3.7 section 3.2 as printed: p(h) and the tropopause depend on ΔT_ISA.
/// @var AtmosphereModel::PressureAltitude
/// Altitude is pressure altitude: ISA pressure and tropopause, T = T_ISA(h) + ΔT_ISA.

/// Flight conditions that do not belong to the aircraft: temperature deviation and model.
struct Environment {
  double dT_isa_K = 0.0;                               ///< ΔT_ISA [K] (a temperature difference)
  /// the reading of altitude and ΔT_ISA (default: BADA 3.7 as printed)
  AtmosphereModel model = AtmosphereModel::Bada37;
};

/// State of the air (SI) at one altitude (V = double) or at a block of altitudes (V = an array).
/// @tparam V the number type
template <class V>
struct BasicAir {
  V T;    ///< temperature [K]
  V p;    ///< pressure [Pa]
  V rho;  ///< density [kg/m^3]
  V a;    ///< speed of sound [m/s]
};

/// State of the air at one altitude (SI).
using Air = BasicAir<double>;

/// The constants of an atmosphere (one Environment): C = double, or an array of one per aircraft.
/// @tparam C the number type
template <class C>
struct AtmosphereParams {
  C T0_p;    ///< sea-level temperature of the profile that defines pressure [K]
  C h_trop;  ///< tropopause altitude [m]
  C dT_T;    ///< ΔT_ISA added to the ISA temperature [K]: PressureAltitude; 0 in Bada37
};

/// The generic model: each formula of the manual once, over its number type (numeric.hpp).
///
/// Every function is a template over the number type T (`double`, or an Eigen column array of
/// double: a block of conditions or aircraft) and, where it calls sqrt/pow/exp/log, over the numeric
/// policy `Num` (num::Exact by default, or num::Fast). Coefficients of type C are a number or an array
/// of one per element. Arguments are element by element; the units are documented per function.
namespace generic {

/// −g/(κ_T R) ≈ 5.25588 [-], computed rather than the printed rounded 5.25583. The exponent of
/// eq. 3.2-15.
inline constexpr double p_exponent = -constants::g0 / (constants::kappa_T * constants::R);

/// Tropopause altitude [m] for ΔT_ISA [K] in the Bada37 model: 11,000 m + 1000/6.5 m per K.
/// Implements eq. 3.2-1.
/// @param dT_isa_K temperature deviation ΔT_ISA [K]
/// @return the tropopause altitude [m]
template <class T>
T tropopause_m(const T& dT_isa_K) {
  return constants::h_trop_isa + 1000.0 * dT_isa_K / 6.5;  // eq. 3.2-1
}

/// The constants of the atmosphere of `env` (3.2): T0 + ΔT_ISA and the shifted tropopause in Bada37;
/// T0, 11,000 m and ΔT_ISA as a temperature offset in PressureAltitude.
/// @param env temperature deviation [K] (finite) and atmosphere model
/// @return the constants for generic::atmosphere() and the rest of the generic model
inline AtmosphereParams<double> atmosphere_params(const Environment& env) noexcept {
  const bool pa = env.model == AtmosphereModel::PressureAltitude;
  return AtmosphereParams<double>{pa ? constants::T0 : constants::T0 + env.dT_isa_K,  // eq. 3.2-2
                                  pa ? constants::h_trop_isa : tropopause_m(env.dT_isa_K),
                                  pa ? env.dT_isa_K : 0.0};
}

/// Speed of sound [m/s] at temperature T [K]: sqrt(γ R T) (3.2-10 and 3.2-11 print rounded forms).
/// @param T_K temperature [K], > 0
/// @return the speed of sound [m/s]
template <class Num = num::Exact, class T>
num::value_t<T> speed_of_sound(const T& T_K) {
  return Num::sqrt(constants::gamma * constants::R * T_K);  // eq. 3.2-10, 3.2-11
}

/// Whether altitude h [m] is at or above the tropopause (a NaN altitude is below).
/// @param a the atmosphere's constants
/// @param h_m altitude [m]
/// @return true (element by element) where h_m ≥ a.h_trop
template <class T, class C>
num::mask_t<T> above_tropopause(const AtmosphereParams<C>& a, const T& h_m) {
  return h_m >= a.h_trop;
}

/// Air at altitude h [m] in the layer `above` says (true: the tropopause layer, false: the layer
/// below it), each layer's law extended beyond its bounds: the trajectory integrator evaluates a
/// step under one law and locates the tropopause as a switch. The power law of the lower layer is
/// taken at h (or h_trop in the upper layer) and the exponential decay of the upper layer from
/// h_trop to h (or not at all in the lower layer), so the layer of the altitude itself
/// (atmosphere(h, a)) gives the two branches of 3.2 (and NaN in gives NaN out).
/// @param h_m altitude [m] (geometric in Bada37, pressure altitude in PressureAltitude)
/// @param a the atmosphere's constants (atmosphere_params())
/// @param above the layer: a bool or a mask, true for the layer at and above the tropopause
/// @return temperature [K], pressure [Pa], density [kg/m^3] and speed of sound [m/s]
template <class Num = num::Exact, class T, class C, class M>
BasicAir<T> atmosphere(const T& h_m, const AtmosphereParams<C>& a, const M& above) {
  using namespace constants;
  const T T_lin = a.T0_p + kappa_T * num::select(above, a.h_trop, h_m);                // eq. 3.2-5
  T p = p0 * Num::pow(T_lin / a.T0_p, p_exponent);
  // (in the lower layer the exponential factor is exactly 1: skipped when no element is above)
  if (num::any(above)) p = p * Num::exp(-g0 / (R * T_trop) * (num::select(above, h_m, a.h_trop) - a.h_trop));  // eq. 3.2-15, 3.2-16
  // eq. 3.2-4: T_trop = 216.65 K in both models. (T0 + κ_T·11000 is 216.64999999999998 in double;
  // using it in one model only broke the bit-for-bit agreement of the models at ΔT = 0.)
  const T T_K = num::select(above, T_trop, T_lin) + a.dT_T;                             // eq. 3.2-4
  // ρ = p/(R T): eq. 3.2-6/3.2-7/3.2-9 with (ρ0)ISA = p0/(R T0) (test "cas_tas_uses_rho0_from_p0_over_R_T0").
  const T rho = p / (R * T_K);                                                          // eq. 3.2-6, 3.2-7, 3.2-9
  return BasicAir<T>{T_K, p, rho, speed_of_sound<Num>(T_K)};
}

/// Air at altitude h [m] (the layer of h).
/// @param h_m altitude [m]
/// @param a the atmosphere's constants (atmosphere_params())
/// @return temperature [K], pressure [Pa], density [kg/m^3] and speed of sound [m/s]
template <class Num = num::Exact, class T, class C>
BasicAir<T> atmosphere(const T& h_m, const AtmosphereParams<C>& a) {
  return atmosphere<Num>(h_m, a, above_tropopause(a, h_m));
}

/// Temperature ratio (T − ΔT)/T [-] that the PressureAltitude model applies to the ROCD of the
/// total-energy model and to the energy share factor; exactly 1 in Bada37 (ΔT_T = 0).
/// @param air the air (its temperature [K], > 0)
/// @param a the atmosphere's constants
/// @return (T − ΔT)/T [-]
template <class T, class C>
T temperature_ratio(const BasicAir<T>& air, const AtmosphereParams<C>& a) {
  return (air.T - a.dT_T) / air.T;
}

/// θ of a pressure ratio δ = p/p0: the ratio T/T0 of the ISA's lower layer at that pressure,
/// δ^(1/5.25588…) (the exponent computed, as p_exponent).
/// @param delta pressure ratio p/p0 [-], > 0
/// @return θ [-]
template <class Num = num::Exact, class T>
num::value_t<T> pressure_theta(const T& delta) {
  return Num::pow(delta, 1.0 / p_exponent);  // eq. 3.2-19
}

/// Altitude [m] below the tropopause at which the lower layer's temperature ratio is θ (the
/// inverse of the power law of 3.2 for a θ from pressure_theta()).
/// @param theta θ [-]
/// @param a the atmosphere's constants
/// @return the altitude [m] (meaningful below a.h_trop)
template <class T, class C>
num::common_t<T, C> altitude_below_tropopause(const T& theta, const AtmosphereParams<C>& a) {
  return a.T0_p * (1.0 - theta) / -constants::kappa_T;  // eq. 3.2-18 (in metres)
}

/// Altitude [m] at which the pressure is p [Pa] (the inverse of `atmosphere`), for p > 0.
/// @param p_Pa pressure [Pa], > 0 (NaN below 0, +inf at 0)
/// @param a the atmosphere's constants
/// @return the altitude [m], above the tropopause with the exponential law of the upper layer
template <class Num = num::Exact, class T, class C>
T altitude_at_pressure(const T& p_Pa, const AtmosphereParams<C>& a) {
  using namespace constants;
  const C T_trop_p = a.T0_p + kappa_T * a.h_trop;
  const C p_trop = p0 * Num::pow(T_trop_p / a.T0_p, p_exponent);
  const T h_below = altitude_below_tropopause(pressure_theta<Num>(T(p_Pa / p0)), a);
  const T h_above = a.h_trop - Num::log(p_Pa / p_trop) * R * T_trop / g0;               // the p(h) law above h_trop, for h
  return num::select(p_Pa > p_trop, h_below, h_above);
}

}  // namespace generic

/// Tropopause altitude [m] for ΔT_ISA [K]: shifted by 1000/6.5 m per K in Bada37, 11,000 m in
/// PressureAltitude. Bada37 follows eq. 3.2-1.
/// @param env temperature deviation ΔT_ISA [K] and atmosphere model
/// @return the tropopause altitude [m]
inline double tropopause_m(const Environment& env) noexcept { return generic::atmosphere_params(env).h_trop; }

/// Speed of sound [m/s] at temperature T [K] (T > 0).
/// @param T_K temperature [K], > 0 (NaN below 0)
/// @return sqrt(γ R T) [m/s]
inline double speed_of_sound(double T_K) noexcept { return generic::speed_of_sound(T_K); }

/// Air at altitude h [m] (geometric in Bada37, pressure altitude in PressureAltitude), any h below
/// about 20 km (the two-layer model of 3.2 has no stratospheric gradient). NaN in, NaN out.
/// @param h_m altitude [m], below about 20 km (negative altitudes extend the lower layer)
/// @param env temperature deviation ΔT_ISA [K] (finite) and atmosphere model
/// @return temperature [K], pressure [Pa], density [kg/m^3] and speed of sound [m/s]
inline Air atmosphere(double h_m, const Environment& env) noexcept {
  return generic::atmosphere(h_m, generic::atmosphere_params(env));
}

/// Temperature ratio (T − ΔT)/T of the PressureAltitude atmosphere (1 in Bada37) at the air `air`.
/// @param air the air at the condition (atmosphere())
/// @param env the environment the air was computed in
/// @return (T − ΔT_ISA)/T [-], exactly 1 in Bada37
inline double temperature_ratio(const Air& air, const Environment& env) noexcept {
  return generic::temperature_ratio(air, generic::atmosphere_params(env));
}

/// Altitude [m] at which the pressure is p [Pa] (inverse of `atmosphere`), for p > 0.
/// @param p_Pa pressure [Pa], > 0
/// @param env temperature deviation ΔT_ISA [K] and atmosphere model
/// @return the altitude [m]
inline double altitude_at_pressure(double p_Pa, const Environment& env) noexcept {
  return generic::altitude_at_pressure(p_Pa, generic::atmosphere_params(env));
}

/// Pressure altitude [m] of altitude h [m] in an atmosphere: the ISA altitude (ΔT_ISA = 0) whose
/// pressure is that of h (h itself in PressureAltitude, and in Bada37 at ΔT_ISA = 0). A weather
/// field on pressure levels is read at it.
/// @param h_m altitude [m]
/// @param env temperature deviation ΔT_ISA [K] (finite) and atmosphere model
/// @return the pressure altitude [m]
inline double pressure_altitude_m(double h_m, const Environment& env) noexcept {
  if (env.model == AtmosphereModel::PressureAltitude || env.dT_isa_K == 0.0) return h_m;
  // Below both tropopauses the power laws of 3.2 give the same pressure where
  // (T0 + κ h_p)/T0 = (T0 + ΔT + κ h)/(T0 + ΔT), i.e. h_p = h T0/(T0 + ΔT).
  if (h_m < generic::tropopause_m(env.dT_isa_K)) {
    const double hp = h_m * constants::T0 / (constants::T0 + env.dT_isa_K);
    if (hp < constants::h_trop_isa) return hp;
  }
  return altitude_at_pressure(atmosphere(h_m, env).p, Environment{});
}

/// ln of the ISA pressure [Pa] at pressure altitude h [m] (ΔT_ISA = 0): the logarithms of the
/// power law below the tropopause and of the exponential law above it (those of atmosphere()), for
/// interpolating in ln p between pressure levels.
/// @param h_m pressure altitude [m]
/// @return ln(p / 1 Pa)
inline double isa_log_pressure(double h_m) noexcept {
  using namespace constants;
  static const double ln_p0 = std::log(p0);
  static const double ln_p_trop = ln_p0 + generic::p_exponent * std::log(T_trop / T0);
  if (h_m < h_trop_isa) return ln_p0 + generic::p_exponent * std::log((T0 + kappa_T * h_m) / T0);  // below the tropopause
  return ln_p_trop - g0 / (R * T_trop) * (h_m - h_trop_isa);  // above it
}

}  // namespace badatp
