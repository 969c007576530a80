// Fuel consumption: BADA 3.7 section 3.9. Results in kg/s (SI); the manual's formulas give kg/min.
#pragma once

#include <algorithm>

#include "badatp/model.hpp"
#include "badatp/units.hpp"

namespace badatp {

/// Thrust specific fuel consumption η [kg/(min·kN)] at TAS v [m/s] for jets and turboprops
/// (eq. 3.9-1, 3.9-2; the formulas take TAS in kt). Not defined for pistons (returns 0).
inline double tsfc_kg_per_min_kN(const Opf& opf, double vtas) noexcept {
  const double v = units::mps_to_kt(vtas);
  switch (opf.engine) {
    case EngineType::Jet: return opf.cf1 * (1.0 + v / opf.cf2);                     // eq. 3.9-1
    case EngineType::Turboprop: return opf.cf1 * (1.0 - v / opf.cf2) * (v / 1000.0);  // eq. 3.9-2
    case EngineType::Piston: return 0.0;
  }
  return 0.0;
}

/// Nominal fuel flow [kg/s] at thrust T [N] and TAS v [m/s] (eq. 3.9-3; pistons: eq. 3.9-6).
inline double nominal_fuel_flow(const Opf& opf, double thrust_N, double vtas) noexcept {
  if (opf.engine == EngineType::Piston) return opf.cf1 / units::minute;              // eq. 3.9-6
  return tsfc_kg_per_min_kN(opf, vtas) * (thrust_N / 1000.0) / units::minute;        // eq. 3.9-3
}

/// Minimum (idle descent) fuel flow [kg/s] at altitude h [m] (eq. 3.9-4; pistons: eq. 3.9-7).
inline double idle_fuel_flow(const Opf& opf, double h_m) noexcept {
  if (opf.engine == EngineType::Piston) return opf.cf3 / units::minute;              // eq. 3.9-7
  return opf.cf3 * (1.0 - units::m_to_ft(h_m) / opf.cf4) / units::minute;            // eq. 3.9-4
}

/// Cruise fuel flow [kg/s] at thrust T [N] and TAS v [m/s] (eq. 3.9-5; pistons: eq. 3.9-8).
inline double cruise_fuel_flow(const Opf& opf, double thrust_N, double vtas) noexcept {
  if (opf.engine == EngineType::Piston) return opf.cf1 * opf.cfcr / units::minute;   // eq. 3.9-8
  return tsfc_kg_per_min_kN(opf, vtas) * (thrust_N / 1000.0) * opf.cfcr / units::minute;  // eq. 3.9-5
}

/// Descent fuel flow [kg/s] (3.9.1 note): idle (eq. 3.9-4) in clean configuration; in approach and
/// landing the nominal flow on the descent thrust (eq. 3.9-3), never below idle, as EUROCONTROL's
/// tables do (test "approach_landing_fuel_is_max_of_idle_and_nominal"). Pistons: eq. 3.9-7 throughout.
inline double descent_fuel_flow(const Opf& opf, Configuration c, double h_m, double thrust_N, double vtas) noexcept {
  const double f_min = idle_fuel_flow(opf, h_m);
  if (opf.engine == EngineType::Piston) return f_min;                                    // eq. 3.9-7
  if (c == Configuration::AP || c == Configuration::LD)
    return std::max(f_min, nominal_fuel_flow(opf, thrust_N, vtas));                     // eq. 3.9-3
  return f_min;                                                                          // eq. 3.9-4
}

}  // namespace badatp
