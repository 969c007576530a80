/// @file
/// @brief Fuel consumption: BADA 3.7 section 3.9.
///
/// Results in kg/s (SI); the manual's formulas give kg/min.
///
/// The functions of namespace badatp::generic in this header are templates over the number type T
/// (`double`, or an Eigen column array: a block of conditions or aircraft) and, where they call
/// sqrt/pow/exp/log, over the numeric policy `Num` (num::Exact, num::Fast); their documentation
/// gives the units, element by element.
#pragma once

#include <algorithm>

#include "badatp/model/configuration.hpp"
#include "badatp/model/aircraft.hpp"
#include "badatp/model/numeric.hpp"
#include "badatp/model/units.hpp"

namespace badatp {

/// The fuel coefficients of a model (3.9): C_f1 … C_f4, C_fcr as in the OPF.
/// @tparam C a number, or an array of one per aircraft
template <class C>
struct FuelCoefficients {
  /// @var cf1
  /// C_f1: [kg/(min·kN)] (jet), [kg/(min·kN·kt)] (turboprop), [kg/min] (piston).
  /// @var cf2
  /// C_f2 [kt].
  /// @var cf3
  /// C_f3 [kg/min].
  /// @var cf4
  /// C_f4 [ft].
  /// @var cfcr
  /// C_fcr [-].
  C cf1, cf2, cf3, cf4, cfcr;
};

/// The fuel coefficients of a model, in the OPF's units.
/// @param opf the model
/// @return C_f1 … C_f4, C_fcr
inline FuelCoefficients<double> fuel_coefficients(const Opf& opf) noexcept {
  return {opf.cf1, opf.cf2, opf.cf3, opf.cf4, opf.cfcr};
}

namespace generic {

/// Thrust specific fuel consumption η [kg/(min·kN)] of a jet or turboprop at TAS v [kt] (pistons do
/// not compile). Implements eq. 3.9-1 (jet), 3.9-2 (turboprop).
/// @tparam E the engine type: Jet or Turboprop
/// @param f the fuel coefficients
/// @param v_kt true airspeed [kt]
/// @return η [kg/(min·kN)]
template <EngineType E, class T, class C>
T tsfc_kg_per_min_kN(const FuelCoefficients<C>& f, const T& v_kt) {
  static_assert(E != EngineType::Piston, "pistons have no thrust specific fuel consumption (3.9.2)");
  if constexpr (E == EngineType::Jet) return f.cf1 * (1.0 + v_kt / f.cf2);  // eq. 3.9-1
  else return f.cf1 * (1.0 - v_kt / f.cf2) * (v_kt / 1000.0);              // eq. 3.9-2
}

/// Nominal fuel flow [kg/s] at thrust T [N] and TAS v [kt]. Implements eq. 3.9-3 (pistons: eq. 3.9-6).
/// @tparam E the engine type
/// @param f the fuel coefficients
/// @param thrust_N thrust [N]
/// @param v_kt true airspeed [kt]
/// @return the fuel flow [kg/s]
template <EngineType E, class T, class C>
T nominal_fuel_flow(const FuelCoefficients<C>& f, const T& thrust_N, const T& v_kt) {
  if constexpr (E == EngineType::Piston) {
    return num::constant_like(thrust_N, f.cf1) / units::minute;  // eq. 3.9-6
  } else {
    return tsfc_kg_per_min_kN<E>(f, v_kt) * (thrust_N / 1000.0) / units::minute;  // eq. 3.9-3
  }
}

/// Minimum (idle descent) fuel flow [kg/s] at altitude h [ft]. Implements eq. 3.9-4 (pistons: eq. 3.9-7).
/// @tparam E the engine type
/// @param f the fuel coefficients
/// @param h_ft altitude [ft]
/// @return the fuel flow [kg/s]
template <EngineType E, class T, class C>
T idle_fuel_flow(const FuelCoefficients<C>& f, const T& h_ft) {
  if constexpr (E == EngineType::Piston) {
    return num::constant_like(h_ft, f.cf3) / units::minute;  // eq. 3.9-7
  } else {
    return f.cf3 * (1.0 - h_ft / f.cf4) / units::minute;  // eq. 3.9-4
  }
}

/// Cruise fuel flow [kg/s] of a jet or turboprop from its TSFC η [kg/(min·kN)] (tsfc_kg_per_min_kN())
/// at thrust T [N]. Implements eq. 3.9-5 (a level flight keeps η: flight/detail LevelCache).
/// @param tsfc η [kg/(min·kN)]
/// @param thrust_N thrust [N]
/// @param cfcr C_fcr [-]
/// @return the fuel flow [kg/s]
template <class E, class T, class C>
T cruise_fuel_flow_of_tsfc(const E& tsfc, const T& thrust_N, const C& cfcr) {
  return tsfc * (thrust_N / 1000.0) * cfcr / units::minute;  // eq. 3.9-5
}

/// Cruise fuel flow [kg/s] at thrust T [N] and TAS v [kt]. Implements eq. 3.9-5 (pistons: eq. 3.9-8).
/// @tparam E the engine type
/// @param f the fuel coefficients
/// @param thrust_N thrust [N]
/// @param v_kt true airspeed [kt]
/// @return the fuel flow [kg/s]
template <EngineType E, class T, class C>
T cruise_fuel_flow(const FuelCoefficients<C>& f, const T& thrust_N, const T& v_kt) {
  if constexpr (E == EngineType::Piston) {
    return num::constant_like(thrust_N, f.cf1 * f.cfcr) / units::minute;  // eq. 3.9-8
  } else {
    return cruise_fuel_flow_of_tsfc(tsfc_kg_per_min_kN<E>(f, v_kt), thrust_N, f.cfcr);
  }
}

/// Descent fuel flow [kg/s] in configuration (code) c at altitude h [ft], thrust T [N], TAS v [kt]
/// (3.9.1 note): idle in clean configuration; in approach and landing the nominal flow on the descent
/// thrust, never below idle, as EUROCONTROL's tables do (test
/// "approach_landing_fuel_is_max_of_idle_and_nominal"). Pistons: idle throughout (3.9.2).
/// @tparam E the engine type
/// @param f the fuel coefficients
/// @param config configuration code (code())
/// @param h_ft altitude [ft]
/// @param thrust_N descent thrust [N]
/// @param v_kt true airspeed [kt]
/// @return the fuel flow [kg/s]
template <EngineType E, class T, class C>
T descent_fuel_flow(const FuelCoefficients<C>& f, const T& config, const T& h_ft, const T& thrust_N,
                    const T& v_kt) {
  const T f_min = idle_fuel_flow<E>(f, h_ft);
  if constexpr (E == EngineType::Piston) {
    (void)config, (void)thrust_N, (void)v_kt;
    return f_min;
  } else {
    return num::select(config >= code(Configuration::AP), num::max(f_min, nominal_fuel_flow<E>(f, thrust_N, v_kt)),
                       f_min);
  }
}

}  // namespace generic

/// Thrust specific fuel consumption η [kg/(min·kN)] at TAS v [m/s] for jets and turboprops
/// (3.9.1; the formulas take TAS in kt). Not defined for pistons (returns 0).
/// @param opf the model
/// @param vtas true airspeed [m/s]
/// @return η [kg/(min·kN)], 0 for pistons
inline double tsfc_kg_per_min_kN(const Opf& opf, double vtas) noexcept {
  const double v = units::mps_to_kt(vtas);
  switch (opf.engine) {
    case EngineType::Jet: return generic::tsfc_kg_per_min_kN<EngineType::Jet>(fuel_coefficients(opf), v);
    case EngineType::Turboprop: return generic::tsfc_kg_per_min_kN<EngineType::Turboprop>(fuel_coefficients(opf), v);
    case EngineType::Piston: return 0.0;
  }
  return 0.0;
}

/// Nominal fuel flow [kg/s] at thrust T [N] and TAS v [m/s] (3.9.1, 3.9.2).
/// @param opf the model
/// @param thrust_N thrust [N] (unused for pistons)
/// @param vtas true airspeed [m/s] (unused for pistons)
/// @return the fuel flow [kg/s]
inline double nominal_fuel_flow(const Opf& opf, double thrust_N, double vtas) noexcept {
  return detail::with_engine(opf.engine, [&](auto e) {
    return generic::nominal_fuel_flow<decltype(e)::value>(fuel_coefficients(opf), thrust_N, units::mps_to_kt(vtas));
  });
}

/// Minimum (idle descent) fuel flow [kg/s] at altitude h [m] (3.9.1, 3.9.2).
/// @param opf the model
/// @param h_m altitude [m] (unused for pistons)
/// @return the fuel flow [kg/s]
inline double idle_fuel_flow(const Opf& opf, double h_m) noexcept {
  return detail::with_engine(opf.engine, [&](auto e) {
    return generic::idle_fuel_flow<decltype(e)::value>(fuel_coefficients(opf), units::m_to_ft(h_m));
  });
}

/// Cruise fuel flow [kg/s] at thrust T [N] and TAS v [m/s] (3.9.1, 3.9.2).
/// @param opf the model
/// @param thrust_N thrust [N] (unused for pistons)
/// @param vtas true airspeed [m/s] (unused for pistons)
/// @return the fuel flow [kg/s]
inline double cruise_fuel_flow(const Opf& opf, double thrust_N, double vtas) noexcept {
  return detail::with_engine(opf.engine, [&](auto e) {
    return generic::cruise_fuel_flow<decltype(e)::value>(fuel_coefficients(opf), thrust_N, units::mps_to_kt(vtas));
  });
}

/// Descent fuel flow [kg/s] in configuration c at altitude h [m], thrust T [N], TAS v [m/s] (3.9.1
/// note; see generic::descent_fuel_flow()).
/// @param opf the model
/// @param c the configuration
/// @param h_m altitude [m]
/// @param thrust_N descent thrust [N]
/// @param vtas true airspeed [m/s]
/// @return the fuel flow [kg/s]
inline double descent_fuel_flow(const Opf& opf, Configuration c, double h_m, double thrust_N, double vtas) noexcept {
  return detail::with_engine(opf.engine, [&](auto e) {
    return generic::descent_fuel_flow<decltype(e)::value>(fuel_coefficients(opf), generic::code(c), units::m_to_ft(h_m),
                                                          thrust_N, units::mps_to_kt(vtas));
  });
}

}  // namespace badatp
