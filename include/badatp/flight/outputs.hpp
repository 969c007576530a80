/// @file
/// @brief What a prediction gives: the samples of a profile, the totals of its phases, the route's
/// passages, holdings and missed constraints, and the error when no profile exists.
#pragma once

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "badatp/model/aircraft.hpp"
#include "badatp/model/phase.hpp"

namespace badatp {

/// One recorded point of a profile (SI).
struct Sample {
  /// @var t_s
  /// Time since take-off [s].
  /// @var dist_m
  /// Along-track ground distance [m].
  /// @var h_m
  /// Altitude [m].
  /// @var vcas
  /// Calibrated airspeed [m/s].
  /// @var vtas
  /// True airspeed [m/s].
  /// @var mach
  /// Mach number [-].
  /// @var ground_speed
  /// Ground speed [m/s]: V_TAS cos γ plus the tailwind.
  /// @var rocd_mps
  /// Rate of climb (> 0) or descent (< 0) [m/s].
  /// @var gamma_rad
  /// Flight-path angle [rad].
  /// @var mass_kg
  /// Mass [kg].
  /// @var fuel_flow_kgps
  /// Fuel flow [kg/s].
  /// @var fuel_kg
  /// Fuel used since take-off [kg].
  /// @var thrust_N
  /// Thrust [N].
  /// @var drag_N
  /// Drag [N].
  /// @var esf
  /// Energy share factor [-].
  double t_s, dist_m, h_m, vcas, vtas, mach, ground_speed, rocd_mps, gamma_rad, mass_kg;
  double fuel_flow_kgps, fuel_kg, thrust_N, drag_N, esf;
  /// @var lat_deg
  /// Geodetic latitude [deg] (NaN without a route).
  /// @var lon_deg
  /// Longitude [deg] (NaN without a route).
  /// @var track_deg
  /// True track [deg] (NaN without a route).
  /// @var heading_deg
  /// True heading [deg] (NaN without a route).
  /// @var bank_deg
  /// Bank angle [deg], positive in a right turn (0 on a straight leg).
  double lat_deg, lon_deg, track_deg, heading_deg, bank_deg;
  /// @var isa_dev_K
  /// ΔT_ISA [K] at the sample: the environment's, plus the weather field's there.
  /// @var wind_east_mps
  /// Eastward wind [m/s] of the wind triangle (on a route; 0 without one).
  /// @var wind_north_mps
  /// Northward wind [m/s] of the wind triangle (on a route; 0 without one).
  double isa_dev_K, wind_east_mps, wind_north_mps;
  int next_wpt;           ///< index of the next waypoint of the route (its size: the destination; −1 without a route)
  Configuration config;   ///< configuration (3.5)
  Phase phase;            ///< phase
  std::uint32_t flags;    ///< SampleFlag bits
};

/// Why a prediction could not produce a complete profile: thrown by predict() with the reason in
/// what() (distance too short, cannot take off, fuel exhausted, no progress against the headwind,
/// top of descent not found).
struct PredictionError : std::runtime_error {
  /// The constructors of std::runtime_error (the message is the reason).
  using std::runtime_error::runtime_error;
};

/// The PredictionError of a (remaining) distance too short for the profile of the intent (the climb to
/// the cruise level and the descent need more): predict() from the departure field catches it and flies
/// a lower level under Intent::short_distance (ShortDistance::Adapt), the predictions from a state
/// (predict_from_state(), predict_from_state_on_route(), airborne_flight()) fly the fallback of
/// FromStateOptions::short_distance; with ShortDistance::Throw it reaches the caller.
struct DistanceTooShortError : PredictionError {
  /// The constructors of PredictionError (the message is the reason).
  using PredictionError::PredictionError;
  /// The error with its numbers.
  /// @param what the message
  /// @param level the level climbed (or descended) to [m]
  /// @param need the distance the profile needs [m]
  /// @param given the distance given [m]
  DistanceTooShortError(const std::string& what, double level, double need, double given)
      : PredictionError(what), level_h_m(level), need_m(need), given_m(given) {}
  double level_h_m = NAN;  ///< the level of the profile that does not fit [m] (NaN: not known)
  double need_m = NAN;     ///< the distance that profile needs [m] (NaN: not known)
  double given_m = NAN;    ///< the distance given [m] (NaN: not known)
};

/// Totals of one phase.
struct PhaseTotals {
  /// @var time_s
  /// Duration of the phase [s].
  /// @var distance_m
  /// Ground distance flown in the phase [m].
  /// @var fuel_kg
  /// Fuel burnt in the phase [kg].
  double time_s = 0, distance_m = 0, fuel_kg = 0;
};

/// A whole predicted profile.
struct Prediction {
  std::vector<Sample> samples;    ///< the profile, from take-off to landing, in time order
  /// @var toc_t_s
  /// Time of the top of climb [s].
  /// @var toc_dist_m
  /// Distance of the top of climb [m].
  /// @var tod_t_s
  /// Time of the top of descent [s].
  /// @var tod_dist_m
  /// Distance of the top of descent [m].
  double toc_t_s = 0, toc_dist_m = 0, tod_t_s = 0, tod_dist_m = 0;
  double cruise_h_m = 0;          ///< altitude of the cruise (may be below the intent: see ceiling_limited)
  bool ceiling_limited = false;   ///< the climb levelled off below the intended cruise level
  /// The distance is too short for the climb to the requested cruise level and the descent: the flight
  /// cruises at cruise_h_m, the highest flight level that fits (ShortDistance::Adapt; every sample
  /// carries kFlagLevelLoweredForDistance, the note says why).
  bool level_lowered = false;
  /// With level_lowered: the cruise altitude asked for [m] (the intent's, or the highest reachable the
  /// climb levelled off at when it asked for none); NaN otherwise.
  double requested_cruise_h_m = NAN;
  std::string note;               ///< human-readable remarks (ceiling, capped thrust, level lowered)
  /// @var climb
  /// Totals of the climb (take-off to top of climb).
  /// @var cruise
  /// Totals of the cruise (top of climb to top of descent).
  /// @var descent
  /// Totals of the descent (top of descent to landing).
  PhaseTotals climb, cruise, descent;
  double landing_error_m = 0;     ///< landing distance − intended distance
  // On a route (empty without one).
  double route_distance_m = 0;    ///< length of the flown path (turns and holdings included) [m]
  /// Routes built for the turn radii' speeds (Route::settling(): build_route() rebuilds the route from
  /// the flight on it until no radius moves by more than RouteOptions::radius_tolerance); 0 without a route.
  int route_builds = 0;
  /// How far the last rebuilding moved a turn radius (relative; NaN: one route built, or none).
  double route_radius_change = NAN;
  /// The radii still moved by more than the tolerance after RouteOptions::max_iterations routes: the
  /// turns are flown at radii from speeds that are not the ones on them (the note says by how much).
  bool route_unsettled = false;
  /// A waypoint passed: at the turn's closest point for a fly-by, over it for a fly-over.
  struct Passage {
    std::string name;  ///< the waypoint's name
    int index;         ///< its index in the route
    /// @var t_s
    /// Time [s].
    /// @var dist_m
    /// Distance flown along the path [m].
    /// @var h_m
    /// Altitude [m].
    /// @var vcas
    /// CAS [m/s].
    /// @var vtas
    /// TAS [m/s].
    /// @var fuel_kg
    /// Fuel used [kg].
    /// @var lat_deg
    /// Latitude [deg].
    /// @var lon_deg
    /// Longitude [deg].
    double t_s, dist_m, h_m, vcas, vtas, fuel_kg, lat_deg, lon_deg;
  };
  std::vector<Passage> waypoints;  ///< the waypoints passed, in order
  /// A holding flown.
  struct Holding {
    std::string name;  ///< the fix's name
    int laps;          ///< laps flown
    /// @var time_s
    /// Time in the holding [s].
    /// @var fuel_kg
    /// Fuel burnt in the holding [kg].
    /// @var distance_m
    /// Distance flown in the holding [m].
    double time_s, fuel_kg, distance_m;
  };
  std::vector<Holding> holdings;   ///< the holdings flown
  /// A constraint that the profile does not meet.
  struct ConstraintMiss {
    std::string name;  ///< the waypoint's name
    int index;         ///< its index in the route
    std::string what;  ///< which constraint ("alt_ft_min", "alt_ft_max", "alt_ft", "cas_kt_max", "mach_max")
    double by;         ///< by how much it is missed [m, m/s or -]
    std::string why;   ///< the reason
  };
  std::vector<ConstraintMiss> misses;  ///< constraints not met (none: all met)
};

}  // namespace badatp
