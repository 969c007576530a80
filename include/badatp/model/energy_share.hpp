/// @file
/// @brief Energy share factor f{M}: BADA 3.7 section 3.1, the constant-speed laws and the constant
/// factors of a speed change.
///
/// The constant-speed laws are eq. 3.1-5 to 3.1-8.
///
/// The functions of namespace badatp::generic in this header are templates over the number type T
/// (`double`, or an Eigen column array: a block of conditions or aircraft) and, where they call
/// sqrt/pow/exp/log, over the numeric policy `Num` (num::Exact, num::Fast); their documentation
/// gives the units, element by element.
#pragma once

#include <cmath>

#include "badatp/model/numeric.hpp"
#include "badatp/model/phase.hpp"
#include "badatp/model/units.hpp"

namespace badatp {

/// What the speed does while the aircraft climbs or descends.
enum class SpeedLaw {
  ConstantMach,  ///< constant Mach number
  ConstantCas,   ///< constant calibrated airspeed
  Accelerate,  ///< speed increases (acceleration)
  Decelerate,  ///< speed decreases (deceleration)
};

/// Whether a speed law holds a speed (constant Mach or CAS) rather than changing it.
/// @param l the law
/// @return true for ConstantMach and ConstantCas
constexpr bool constant_speed(SpeedLaw l) noexcept { return l == SpeedLaw::ConstantCas || l == SpeedLaw::ConstantMach; }

namespace generic {

/// Energy share factor [-] of a constant-speed law: constant CAS where `cas` holds, constant Mach
/// elsewhere; the κ_T term applies where `below_trop` holds. Implements eq. 3.1-5 … 3.1-8.
/// `temp_ratio` is (T − ΔT)/T of the PressureAltitude atmosphere, 1 in Bada37 (it multiplies the κ_T
/// term: the temperature lapse is felt through the ISA temperature).
/// @param mach Mach number [-], ≥ 0
/// @param cas a bool or a mask: true for constant CAS, false for constant Mach
/// @param below_trop a bool or a mask: true below the tropopause
/// @param temp_ratio (T − ΔT)/T [-] (temperature_ratio())
/// @return the energy share factor f{M} [-] (> 0; 1 at constant Mach above the tropopause)
template <class Num = num::Exact, class T, class MaskCas, class MaskBelow>
BADATP_ALWAYS_INLINE T energy_share_constant_speed(const T& mach, const MaskCas& cas, const MaskBelow& below_trop,
                                                   const T& temp_ratio) {
  using namespace constants;
  const T kt_term = num::select(below_trop, gamma * R * kappa_T / (2.0 * g0) * mach * mach * temp_ratio, 0.0);
  // b^(−1/(γ−1)) · (b^(γ/(γ−1)) − 1) with γ = 1.4: b^−2.5 (b^3.5 − 1) = b − b^−2.5 (no pow needed)
  static_assert(gamma == 1.4, "the closed form below assumes gamma = 1.4");
  const T b = 1.0 + (gamma - 1.0) / 2.0 * mach * mach;
  const T cas_term = num::select(cas, b - 1.0 / (b * b * Num::sqrt(b)), 0.0);
  return 1.0 / (1.0 + kt_term + cas_term);  // eq. 3.1-5 … 3.1-8
}

/// Energy share factor [-] of a speed change in `direction` (section 3.1): 0.3 for an acceleration
/// in climb or a deceleration in descent (most of the power goes to the speed), 1.7 for a
/// deceleration in climb or an acceleration in descent.
/// @param accelerate true for an acceleration, false for a deceleration
/// @param direction Phase::Descent for a descent; any other phase counts as climb
/// @return 0.3 or 1.7 [-]
constexpr double energy_share_speed_change(bool accelerate, Phase direction) noexcept {
  return (direction == Phase::Descent) != accelerate ? 0.3 : 1.7;
}

}  // namespace generic

/// Energy share factor [-] (section 3.1).
/// @param law               the speed law followed
/// @param mach              Mach number [-], ≥ 0 (used by the constant-speed laws)
/// @param above_tropopause  true at or above the tropopause
/// @param direction         climb or descent (only matters for Accelerate/Decelerate; Cruise counts
///                          as climb)
/// @param temp_ratio        (T − ΔT)/T of the PressureAltitude atmosphere, 1 for Bada37
/// @return f{M} [-]: eq. 3.1-5 … 3.1-8 for the constant-speed laws, 0.3 or 1.7 for a speed change
inline double energy_share_factor(SpeedLaw law, double mach, bool above_tropopause, Phase direction = Phase::Climb,
                                  double temp_ratio = 1.0) noexcept {
  switch (law) {
    case SpeedLaw::ConstantMach:
    case SpeedLaw::ConstantCas:
      return generic::energy_share_constant_speed(mach, law == SpeedLaw::ConstantCas, !above_tropopause, temp_ratio);
    case SpeedLaw::Accelerate:
    case SpeedLaw::Decelerate:
      return generic::energy_share_speed_change(law == SpeedLaw::Accelerate, direction);
  }
  return 1.0;
}

}  // namespace badatp
