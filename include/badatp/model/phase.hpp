/// @file
/// @brief The phase of flight: one enum for the speed schedules (section 4), the point calculations
/// of the tables (6.6), the energy share factor (3.1) and the trajectory predictor.
#pragma once

namespace badatp {

/// Phase of flight. `Climb`, `Cruise` and `Descent` select the airline procedure (section 4) and
/// the thrust law (3.7); `Landed` is the end state of a predicted flight (a trajectory state only:
/// a point calculation treats it as `Descent`).
enum class Phase { Climb, Cruise, Descent, Landed };
/// @var Phase::Climb
/// Climb: take-off, initial climb and climb on the climb schedule (4.1) at max climb thrust.
/// @var Phase::Cruise
/// Cruise: level flight on the cruise schedule (4.2).
/// @var Phase::Descent
/// Descent, approach and landing on the descent schedule (4.3).
/// @var Phase::Landed
/// On the destination field: the end state of a predicted flight.

/// The lower-case name of a phase.
/// @param p any Phase
/// @return "climb", "cruise", "descent" or "landed" ("?" for a value outside the enum)
constexpr const char* to_string(Phase p) noexcept {
  switch (p) {
    case Phase::Climb: return "climb";
    case Phase::Cruise: return "cruise";
    case Phase::Descent: return "descent";
    case Phase::Landed: return "landed";
  }
  return "?";
}

}  // namespace badatp
