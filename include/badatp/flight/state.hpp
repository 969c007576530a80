/// @file
/// @brief The state a trajectory integrator advances (plain data the caller owns) and the flags that
/// states and samples carry.
#pragma once

#include <cmath>
#include <cstdint>

#include "badatp/model/aircraft.hpp"
#include "badatp/model/phase.hpp"

namespace badatp {

/// Bit flags of a sample: a limit bound or was violated, or the profile departs from its intent.
enum SampleFlag : std::uint32_t {
  kFlagBelowMinSpeed = 1u << 0,     ///< CAS below V_min (stall, buffet above 15,000 ft for jets) (3.5, 3.6.2)
  kFlagAboveMaxSpeed = 1u << 1,     ///< CAS above VMO or Mach above MMO (3.5)
  kFlagMaxCruiseThrust = 1u << 2,   ///< cruise drag above (T_cruise)_MAX (3.7-8): thrust capped
  kFlagCeiling = 1u << 3,           ///< the climb levelled off below the intended cruise level
  kFlagAccelLimited = 1u << 4,      ///< the longitudinal acceleration limit (5.2-1) bound
  kFlagGlidePath = 1u << 5,         ///< approach/landing flown on the 3° path (thrust from case (c) of 3.1)
  kFlagTurn = 1u << 6,              ///< in a turn of the route (the lift carries 1/cos φ)
  kFlagHolding = 1u << 7,           ///< in a holding of the route
  kFlagConstraint = 1u << 8,        ///< levelled off by an altitude constraint of the route
  kFlagSpeedLimit = 1u << 9,        ///< at a speed limit of the route (a waypoint's, or the holding speed)
  kFlagOutsideWeather = 1u << 10,   ///< the flight left its weather field's area or time span (sticky; predict() throws)
  /// The whole flight cruises below its requested level: the distance is too short for the climb to it and
  /// the descent, so predict() flew the highest flight level that fits (ShortDistance::Adapt,
  /// Prediction::level_lowered). On every sample of such a prediction; never set by step().
  kFlagLevelLoweredForDistance = 1u << 11,
};

/// State of one aircraft: plain data the caller owns, copies and rolls back.
struct State {
  double t_s = 0.0;        ///< time since take-off [s]
  double dist_m = 0.0;     ///< along-track ground distance [m]
  double h_m = 0.0;        ///< altitude [m]
  double vtas = 0.0;       ///< true airspeed [m/s]
  double mass_kg = 0.0;    ///< mass [kg]
  double fuel_kg = 0.0;    ///< fuel used [kg]
  Phase phase = Phase::Climb;  ///< the phase flown (Landed at the end)
  Configuration config = Configuration::TO;  ///< configuration flown (3.5); in descent it never goes back
  double cruise_h_m = 0.0; ///< altitude held in cruise [m] (set at top of climb)
  double tod_m = 0.0;      ///< top-of-descent distance [m] used by step()
  std::uint32_t flags = 0; ///< sticky flags (kFlagCeiling once the climb levelled off early)
  // On a route (else NaN): the position at dist_m along the route's path, set by every step.
  /// @var lat_deg
  /// Geodetic latitude [deg] (NaN without a route).
  /// @var lon_deg
  /// Longitude [deg] (NaN without a route).
  /// @var track_deg
  /// True track over the ground [deg] (NaN without a route).
  /// @var heading_deg
  /// True heading [deg]: the track corrected by the drift angle (NaN without a route).
  double lat_deg = NAN, lon_deg = NAN, track_deg = NAN, heading_deg = NAN;
};

}  // namespace badatp
