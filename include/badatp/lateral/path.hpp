/// @file
/// @brief The lateral path a flight follows, as the trajectory predictor sees it: segments along the
/// distance flown (straight legs and turn arcs), each with what it imposes on the vertical profile
/// (the level to climb or hold, speed limits, the nominal bank of a turn).
///
/// The geometry itself (positions and tracks on the WGS84 ellipsoid) is the implementation's: the
/// route of route.hpp implements it with GeographicLib. The core (integrator, fleet) only calls the
/// two virtual functions below, so it needs no geodesy library.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

namespace badatp {

/// One piece of a path: a straight leg (a geodesic) or a turn arc, over [s0_m, s1_m) of the distance
/// flown along the path.
struct PathSegment {
  double s0_m = 0.0;          ///< distance along the path where it starts [m]
  double s1_m = 0.0;          ///< distance along the path where it ends [m]
  double radius_m = 0.0;      ///< turn radius [m]; 0 on a straight leg
  double turn = 0.0;          ///< +1 in a right turn, −1 in a left turn, 0 on a straight leg
  double level_h_m = -1.0;    ///< the altitude to climb to and hold here [m]; < 0: the highest reachable
  bool level_constrained = false;  ///< level_h_m is an at-or-below constraint ahead, below the cruise level
  double cap_cas_mps = HUGE_VAL;   ///< CAS limit here [m/s] (+inf: none)
  double cap_mach = HUGE_VAL;      ///< Mach limit here [-] (+inf: none)
  double assigned_cas_mps = NAN;   ///< CAS assigned by a clearance [m/s] (NaN: none): flown instead of the schedule
  double assigned_mach = NAN;      ///< Mach assigned by a clearance [-] (NaN: none): flown instead of the schedule
  int next_wpt = -1;          ///< index of the waypoint this segment leads to (the route's size: the destination)
  int hold = -1;              ///< index of the waypoint whose holding this segment belongs to (−1: none)
};

namespace detail {
/// fmod(x + 360, 360) [deg] without the division where x + 360 lies in [0, 720): the same number
/// (fmod is exact, and so is y − 360 for y in [360, 720)).
inline double plus_360_mod_360(double x) noexcept {
  const double y = x + 360.0;
  if (!(y >= 0.0 && y < 720.0)) return std::fmod(y, 360.0);
  return y < 360.0 ? y : y - 360.0;
}
}  // namespace detail

/// A position on a path.
struct PathPoint {
  double lat_deg = NAN;    ///< geodetic latitude [deg]
  double lon_deg = NAN;    ///< longitude [deg]
  double track_deg = NAN;  ///< true track [deg], 0 … 360
};

/// A lateral path: contiguous segments from distance 0 to length(). Not copyable through the base
/// (the implementation owns its geometry).
class Path {
 public:
  virtual ~Path() = default;
  /// @return the segments, in order (contiguous, the first from 0)
  const std::vector<PathSegment>& segments() const noexcept { return segments_; }
  /// @return the path's length [m]
  double length() const noexcept { return segments_.empty() ? 0.0 : segments_.back().s1_m; }
  /// The segment that holds distance s [m] (the first below 0, the last beyond the end).
  /// @param s_m distance along the path [m]
  /// @return its index
  int segment_of(double s_m) const noexcept {
    const auto it = std::upper_bound(segments_.begin(), segments_.end(), s_m,
                                     [](double s, const PathSegment& g) { return s < g.s0_m; });
    const long i = static_cast<long>(it - segments_.begin()) - 1;
    return static_cast<int>(std::clamp<long>(i, 0, static_cast<long>(segments_.size()) - 1));
  }
  /// segment_of(s_m), looked up first at `hint` and the segment after it (a flight's next distance
  /// is mostly on the segment of its last), then by bisection; `hint` becomes the answer. The same
  /// answer as segment_of(s_m) for every s_m (NaN too): the hint is taken only where the bisection's
  /// comparisons would stop at it.
  /// @param s_m distance along the path [m]
  /// @param hint the segment of the last lookup (any value: out of range falls back to bisection)
  /// @return its index
  int segment_of(double s_m, int& hint) const noexcept {
    const long n = static_cast<long>(segments_.size());
    for (long i = hint; i >= 0 && i < n && i <= hint + 1; ++i)
      if (!(s_m < segments_[static_cast<std::size_t>(i)].s0_m) &&
          (i + 1 == n || s_m < segments_[static_cast<std::size_t>(i + 1)].s0_m))
        return hint = static_cast<int>(i);
    return hint = segment_of(s_m);
  }
  /// The true track [rad] at distance s [m] of segment `seg` (cheaper than position()).
  /// @param seg segment index
  /// @param s_m distance along the path [m]
  /// @return the track [rad], clockwise from true north
  virtual double track_rad(int seg, double s_m) const noexcept = 0;
  /// The position and track at distance s [m] of segment `seg`.
  /// @param seg segment index
  /// @param s_m distance along the path [m]
  /// @return latitude, longitude [deg] and track [deg]
  virtual PathPoint position(int seg, double s_m) const noexcept = 0;

 protected:
  /// An empty path (the implementation fills the segments).
  Path() = default;
  /// A copy of the segments (for the implementation's copy).
  Path(const Path&) = default;
  /// Copy the segments (for the implementation's assignment).
  /// @return this path
  Path& operator=(const Path&) = default;
  std::vector<PathSegment> segments_;  ///< the segments (the implementation fills them)
};

}  // namespace badatp
