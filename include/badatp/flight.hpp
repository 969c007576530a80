/// @file
/// @brief The data of a flight for the trajectory predictor (trajectory.hpp) and the fleet (fleet.hpp).
///
/// What it is asked to do (Intent), its surroundings (FlightEnvironment), the state an integrator
/// advances (State), the recorded samples of a profile and a whole prediction.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "badatp/model.hpp"
#include "badatp/phase.hpp"
#include "badatp/point.hpp"

namespace badatp {

/// Bit flags of a sample: a limit bound or was violated.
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
};

/// A wind vector: the velocity of the air over the ground (it blows towards east and north).
struct WindVector {
  double east_mps = 0.0;   ///< eastward component [m/s]
  double north_mps = 0.0;  ///< northward component [m/s]
  /// The wind that blows from a true direction at a speed.
  /// @param from_deg direction the wind comes from, true [deg]
  /// @param speed_mps speed [m/s]
  /// @return its east and north components [m/s]
  static WindVector from(double from_deg, double speed_mps) noexcept {
    const double a = from_deg * units::deg;
    return WindVector{-speed_mps * std::sin(a), -speed_mps * std::cos(a)};
  }
};

/// Wind vectors as a function of altitude: piecewise linear in a table, constant beyond it (the
/// route's counterpart of WindProfile).
struct WindVectorProfile {
  std::vector<double> h_m;        ///< increasing altitudes [m]
  std::vector<WindVector> wind;   ///< the wind at each altitude
  /// The wind at altitude h [m]; zero for an empty table.
  /// @param h altitude [m]
  /// @return the wind, linear between the table's altitudes, constant beyond them
  WindVector at(double h) const noexcept {
    if (h_m.empty()) return {};
    if (h <= h_m.front()) return wind.front();
    if (h >= h_m.back()) return wind.back();
    const std::size_t i = static_cast<std::size_t>(std::upper_bound(h_m.begin(), h_m.end(), h) - h_m.begin());
    const double f = (h - h_m[i - 1]) / (h_m[i] - h_m[i - 1]);
    return WindVector{wind[i - 1].east_mps + f * (wind[i].east_mps - wind[i - 1].east_mps),
                      wind[i - 1].north_mps + f * (wind[i].north_mps - wind[i - 1].north_mps)};
  }
  /// A wind that is the same at every altitude.
  /// @param w the wind
  /// @return a one-point profile
  static WindVectorProfile constant(WindVector w) { return WindVectorProfile{{0.0}, {w}}; }
  /// @return whether the table is empty (no wind)
  bool empty() const noexcept { return h_m.empty(); }
};

/// A wind that depends on the position, the altitude and the time (a gridded forecast): the
/// interface a weather field implements to be flown through on a route. at() is called inside the
/// integrator's right-hand side and must not throw (check the field's coverage before the flight).
class WindField {
 public:
  virtual ~WindField() = default;
  /// The wind at a point.
  /// @param lat_deg geodetic latitude [deg]
  /// @param lon_deg longitude [deg]
  /// @param h_m altitude [m]
  /// @param t_s time since take-off [s]
  /// @return the wind there
  virtual WindVector at(double lat_deg, double lon_deg, double h_m, double t_s) const noexcept = 0;
};

/// Along-track wind as a function of altitude: piecewise linear in a table, constant beyond it.
struct WindProfile {
  std::vector<double> h_m;          ///< increasing altitudes [m]
  std::vector<double> tailwind_mps; ///< tailwind (>0) or headwind (<0) [m/s]
  /// Tailwind [m/s] at altitude h [m]; 0 for an empty table. The table must have equal sizes and
  /// increasing altitudes (check_flight() checks it for a flight).
  /// @param h altitude [m]
  /// @return the tailwind [m/s], linear between the table's altitudes, constant beyond them
  double at(double h) const noexcept {
    if (h_m.empty()) return 0.0;
    if (h <= h_m.front()) return tailwind_mps.front();
    if (h >= h_m.back()) return tailwind_mps.back();
    const auto it = std::upper_bound(h_m.begin(), h_m.end(), h);
    const std::size_t i = static_cast<std::size_t>(it - h_m.begin());
    const double f = (h - h_m[i - 1]) / (h_m[i] - h_m[i - 1]);
    return tailwind_mps[i - 1] + f * (tailwind_mps[i] - tailwind_mps[i - 1]);
  }
  /// A wind that is the same at every altitude.
  /// @param tailwind_mps tailwind (> 0) or headwind (< 0) [m/s]
  /// @return a one-point profile
  static WindProfile constant(double tailwind_mps) { return WindProfile{{0.0}, {tailwind_mps}}; }
};

class WeatherField;

/// Everything about the flight that is not the aircraft or the intent.
struct FlightEnvironment {
  Environment atmosphere{};      ///< ΔT_ISA and atmosphere model
  WindProfile wind{};            ///< along-track wind (a tailwind added to the ground speed, on a route too)
  WindVectorProfile wind_vectors{};  ///< wind vectors by altitude (on a route: the wind triangle)
  const WindField* wind_field = nullptr;  ///< a wind by position and time (on a route), added to wind_vectors; not owned
  /// Weather by position, altitude and time (on a route; weather.hpp): its wind is added to
  /// wind_vectors, its ΔT_ISA to atmosphere.dT_isa_K, at every evaluation. Not owned.
  const WeatherField* weather = nullptr;
  double departure_time_s = 0.0;  ///< take-off time on the weather field's clock [s since 1970-01-01T00:00Z]
  double h_departure_m = 0.0;    ///< departure field elevation [m]
  double h_destination_m = 0.0;  ///< destination field elevation [m]
};

/// What the flight is asked to do.
struct Intent {
  double cruise_h_m = -1.0;       ///< cruise altitude [m]; < 0: the highest reachable (h_max/act, 3.5 (a))
  double distance_m = 0.0;        ///< ground distance from departure to destination [m]
  double tod_distance_m = -1.0;   ///< explicit top-of-descent distance [m]; < 0: solved so the flight lands at distance_m
  double takeoff_mass_kg = -1.0;  ///< take-off mass [kg]; < 0: m_ref
  /// @var climb_speeds
  /// APF speed overrides of the climb (section 4).
  /// @var cruise_speeds
  /// APF speed overrides of the cruise.
  /// @var descent_speeds
  /// APF speed overrides of the descent.
  SpeedOverride climb_speeds{}, cruise_speeds{}, descent_speeds{};  // APF overrides (section 4)
  bool reduced_power = true;      ///< reduced climb power (3.8)
  bool expedited_descent = false; ///< drag × C_des,exp in descent (5.4)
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
  std::string note;               ///< human-readable remarks (ceiling, capped thrust)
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
