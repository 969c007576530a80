/// @file
/// @brief What a flight is given: its intent (what it is asked to do) and its environment (the
/// atmosphere, winds, weather field and fields it flies in).
#pragma once

#include "badatp/air/wind.hpp"
#include "badatp/model/atmosphere.hpp"
#include "badatp/model/speed_schedule.hpp"

namespace badatp {

class WeatherField;

/// Everything about the flight that is not the aircraft or the intent.
struct FlightEnvironment {
  Environment atmosphere{};      ///< ΔT_ISA and atmosphere model
  WindProfile wind{};            ///< along-track wind (a tailwind added to the ground speed, on a route too)
  WindVectorProfile wind_vectors{};  ///< wind vectors by altitude (on a route: the wind triangle)
  /// Weather by position, altitude and time (on a route; weather.hpp): its wind is added to
  /// wind_vectors, its ΔT_ISA to atmosphere.dT_isa_K, at every evaluation. Not owned.
  const WeatherField* weather = nullptr;
  double departure_time_s = 0.0;  ///< take-off time on the weather field's clock [s since 1970-01-01T00:00Z]
  double h_departure_m = 0.0;    ///< departure field elevation [m]
  double h_destination_m = 0.0;  ///< destination field elevation [m]
};

/// What a prediction does when its distance is too short for the profile of its intent (the climb to
/// the cruise level, or the level held, and the descent from it: the descent from the top of climb
/// lands beyond the destination).
///
/// From the departure field (Intent::short_distance: predict() over a distance or on a flight plan):
/// Adapt flies the highest whole flight level, not above the requested one, whose climb and immediate
/// descent land at the destination (Prediction::level_lowered; detail/level_fit.hpp). From an
/// observed state (FromStateOptions::short_distance, from_state.hpp): Adapt levels a climbing state off
/// at its altitude, and where that is still too long, or the state is not climbing, descends from the
/// state (landing beyond the destination). Prediction::note says which.
enum class ShortDistance {
  Adapt,  ///< fly a lower profile that fits (see above), flagged and noted
  Throw,  ///< DistanceTooShortError
};

/// The samples a prediction keeps (Intent::samples, Prediction::samples).
///
/// PhaseEnds keeps of EveryStep's samples the first, each one whose phase differs from the one before
/// it (the top of climb, the top of descent, the landing; a level-off or a step on a route) and the
/// last (a horizon's): the same samples, bit for bit, and every other number of the prediction (the
/// totals, the tops, the landing, the notes and flags) the same. Over a distance the flight then does
/// not build the samples it would drop (the J2M flight of `badatp-bench` row 4: 9.6 % fewer
/// instructions); on a route it is flown with every sample (its waypoints, turns, holdings and
/// constraints are read from them) and thinned at the end. For callers that use only the totals: an
/// ensemble, a capacity count.
enum class SampleOutput {
  EveryStep,  ///< a sample per step (and on a route at each turn's ends and waypoint)
  PhaseEnds,  ///< the first sample, the first of each phase and the last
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
  /// From the departure field, a distance too short for the climb to the cruise level and the descent:
  /// Adapt flies the highest flight level that fits (Prediction::level_lowered), Throw throws
  /// DistanceTooShortError (ShortDistance).
  ShortDistance short_distance = ShortDistance::Adapt;
  SampleOutput samples = SampleOutput::EveryStep;  ///< the samples the prediction keeps (SampleOutput)
};

}  // namespace badatp
