/// @file
/// @brief The data of a flight for the trajectory predictor (trajectory.hpp) and the fleet (fleet.hpp).
///
/// What it is asked to do (Intent), its surroundings (FlightEnvironment), the state an integrator
/// advances (State), the recorded samples of a profile and a whole prediction.
#pragma once

#include <algorithm>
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

/// Everything about the flight that is not the aircraft or the intent.
struct FlightEnvironment {
  Environment atmosphere{};      ///< ΔT_ISA and atmosphere model
  WindProfile wind{};            ///< along-track wind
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
};

}  // namespace badatp
