// Energy share factor f{M}: BADA 3.7 section 3.1, eq. 3.1-5 to 3.1-8 and the constant factors.
#pragma once

#include <cmath>

#include "badatp/phase.hpp"
#include "badatp/units.hpp"

namespace badatp {

/// What the speed does while the aircraft climbs or descends.
enum class SpeedLaw {
  ConstantMach,
  ConstantCas,
  Accelerate,  ///< speed increases (acceleration)
  Decelerate,  ///< speed decreases (deceleration)
};

/// Phase direction of flight.
enum class Vertical { Climb, Level, Descent };

/// Energy share factor [-] (section 3.1).
/// @param law           the speed law followed
/// @param mach          Mach number [-] (used by the constant-speed laws)
/// @param above_tropopause  true at or above the tropopause
/// @param direction     climb or descent (only matters for Accelerate/Decelerate)
/// @param temp_ratio    (T − ΔT)/T of the PressureAltitude atmosphere, 1 for Bada37
///                      (it multiplies the κ_T term: the temperature lapse is felt through ISA T).
inline double energy_share_factor(SpeedLaw law, double mach, bool above_tropopause,
                                  Phase direction = Phase::Climb,
                                  double temp_ratio = 1.0) noexcept {
  using namespace constants;
  const double kt_term =
      above_tropopause ? 0.0 : gamma * R * kappa_T / (2.0 * g0) * mach * mach * temp_ratio;
  switch (law) {
    case SpeedLaw::ConstantMach:
      return 1.0 / (1.0 + kt_term);  // eq. 3.1-5 (above tropopause), eq. 3.1-6 (below)
    case SpeedLaw::ConstantCas: {
      // b^(−1/(γ−1)) · (b^(γ/(γ−1)) − 1) with γ = 1.4: b^−2.5 (b^3.5 − 1) = b − b^−2.5 (no pow needed)
      static_assert(gamma == 1.4, "the closed form below assumes gamma = 1.4");
      const double b = 1.0 + (gamma - 1.0) / 2.0 * mach * mach;
      const double cas_term = b - 1.0 / (b * b * std::sqrt(b));
      return 1.0 / (1.0 + kt_term + cas_term);  // eq. 3.1-7 (below tropopause), eq. 3.1-8 (above)
    }
    case SpeedLaw::Accelerate:
      return direction == Phase::Descent ? 1.7 : 0.3;  // 3.1: acceleration in climb 0.3 / descent 1.7
    case SpeedLaw::Decelerate:
      return direction == Phase::Descent ? 0.3 : 1.7;  // 3.1: deceleration in descent 0.3 / climb 1.7
  }
  return 1.0;
}

}  // namespace badatp
