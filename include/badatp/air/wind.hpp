/// @file
/// @brief Wind: a vector, profiles by altitude (along-track, and vectors on a route), and the wind
/// triangle. A wind that varies with position and time is a weather field (weather.hpp).
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "badatp/model/units.hpp"

namespace badatp {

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

/// Heading, drift and ground speed from the wind triangle.
struct WindTriangle {
  double ground_speed = 0.0;  ///< ground speed along the track [m/s]
  double drift_rad = 0.0;     ///< track − heading [rad] (positive: the wind pushes to the right)
  bool solvable = true;       ///< false when the crosswind is not below the airspeed
};

namespace detail {

/// The wind's components along (tailwind) and across (to the right of) a track, the crosswind over
/// the air speed, and the sine of the drift angle (that ratio within [−1, 1]).
struct WindSides {
  double along, r, sin_drift;
};

inline WindSides wind_sides(double v_air, double track_rad, double east_mps, double north_mps) noexcept {
  const double st = std::sin(track_rad), ct = std::cos(track_rad);
  const double along = east_mps * st + north_mps * ct;  // tailwind component
  const double cross = east_mps * ct - north_mps * st;  // component to the right of the track
  const double r = cross / v_air;
  return {along, r, std::clamp(r, -1.0, 1.0)};
}

/// The ground speed [m/s] of air speed v_air [m/s] on the heading that holds the track.
inline double ground_speed_of(double v_air, const WindSides& c) noexcept {
  return v_air * std::sqrt(1.0 - c.sin_drift * c.sin_drift) + c.along;
}

}  // namespace detail

/// The wind triangle: air speed `v_air` [m/s] (horizontal) on a heading chosen so that the ground
/// track is `track_rad`, in a wind (east, north) [m/s].
/// @param v_air horizontal speed through the air [m/s], > 0
/// @param track_rad true track [rad]
/// @param east_mps eastward wind [m/s]
/// @param north_mps northward wind [m/s]
/// @return ground speed [m/s] and drift angle [rad]
inline WindTriangle wind_triangle(double v_air, double track_rad, double east_mps, double north_mps) noexcept {
  const detail::WindSides c = detail::wind_sides(v_air, track_rad, east_mps, north_mps);
  WindTriangle w;
  w.solvable = std::fabs(c.r) < 1.0;
  w.drift_rad = std::asin(c.sin_drift);
  w.ground_speed = detail::ground_speed_of(v_air, c);
  return w;
}

/// The ground speed [m/s] of wind_triangle() without its drift angle (no asin): what the trajectory's
/// right-hand side and the bank in a turn need.
/// @param v_air horizontal speed through the air [m/s], > 0
/// @param track_rad true track [rad]
/// @param east_mps eastward wind [m/s]
/// @param north_mps northward wind [m/s]
/// @return the ground speed along the track [m/s]
inline double wind_ground_speed(double v_air, double track_rad, double east_mps, double north_mps) noexcept {
  return detail::ground_speed_of(v_air, detail::wind_sides(v_air, track_rad, east_mps, north_mps));
}

}  // namespace badatp
