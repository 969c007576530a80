/// @file
/// @brief A flight plan: departure and destination fields, an ordered list of waypoints on the WGS84
/// ellipsoid with their constraints, step climbs and holdings, and the requested cruise level.
///
/// Plain data in SI units (angles in degrees, as latitudes and longitudes are written). The JSON
/// layout of `trajectory-generator --flight-plan` is read into it by badatp::read_flight_plan()
/// (badatp/loader/flight_plan_reader.hpp); the route predictor (route.hpp) flies it.
#pragma once

#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace badatp {

/// A racetrack holding at a waypoint (its fix).
struct HoldingPattern {
  double inbound_course_deg = 0.0;  ///< true course of the inbound leg, towards the fix [deg]
  bool right_turns = true;          ///< turn direction: right (standard) or left
  int laps = 1;                     ///< number of complete laps, ≥ 1
  /// Time of the outbound and of the inbound leg [s]; < 0: ICAO, 60 s at or below FL140 and 90 s above.
  double leg_time_s = -1.0;
};

/// A waypoint of the route with what the flight must respect there (NaN: no constraint).
struct Waypoint {
  std::string name;               ///< its name (for messages and the passage list)
  double lat_deg = NAN;           ///< geodetic latitude [deg], −90 … 90
  double lon_deg = NAN;           ///< longitude [deg], −180 … 360
  bool fly_over = false;          ///< overflown (else fly-by: the turn is anticipated)
  double alt_m = NAN;             ///< altitude constraint "at" [m]
  double alt_min_m = NAN;         ///< altitude constraint "at or above" [m]
  double alt_max_m = NAN;         ///< altitude constraint "at or below" [m]
  double cas_max_mps = NAN;       ///< CAS limit from this waypoint to the next one [m/s]
  double mach_max = NAN;          ///< Mach limit from this waypoint to the next one [-]
  double cruise_h_m = NAN;        ///< a new cruise altitude from this waypoint (step climb or descent) [m]
  std::optional<HoldingPattern> hold;  ///< a holding at this waypoint
};

/// An aerodrome of the plan.
struct Airfield {
  std::string name;         ///< its name (ICAO code)
  double lat_deg = NAN;     ///< geodetic latitude [deg]
  double lon_deg = NAN;     ///< longitude [deg]
  double elevation_m = 0.0; ///< field elevation [m]
};

/// A wind that is the same everywhere.
struct UniformWind {
  double from_deg = 0.0;   ///< direction the wind blows from, true [deg]
  double speed_mps = 0.0;  ///< speed [m/s], ≥ 0
};

/// A whole flight plan.
struct FlightPlan {
  std::string aircraft;        ///< aircraft type code (as the BADA directory knows it)
  double mass_kg = -1.0;       ///< take-off mass [kg]; < 0: the OPF's reference mass
  double cruise_h_m = -1.0;    ///< requested cruise altitude [m]; < 0: the highest reachable
  double isa_dev_K = 0.0;      ///< temperature deviation from ISA [K]
  std::optional<UniformWind> wind;  ///< uniform wind (none: still air)
  Airfield departure;          ///< departure field
  Airfield destination;        ///< destination field
  std::vector<Waypoint> route; ///< waypoints in the order flown (may be empty)
};

/// An error in a flight plan that names the field: `field` is its JSON pointer (e.g.
/// "/route/2/alt_ft_max"), so that a reader that kept the positions of the file can name the line.
struct FlightPlanError : std::invalid_argument {
  /// @param field JSON pointer of the field concerned ("" for the whole plan)
  /// @param message what is wrong
  FlightPlanError(std::string field, const std::string& message)
      : std::invalid_argument(message), field_(std::move(field)) {}
  /// @return the JSON pointer of the field concerned ("" for the whole plan)
  const std::string& field() const noexcept { return field_; }

 private:
  std::string field_;
};

}  // namespace badatp
