/// @file
/// @brief A route on the WGS84 ellipsoid: the path of a flight plan (geodesic legs, fly-by and fly-over
/// turns, racetrack holdings) with its vertical constraints, step climbs and speed limits, and the
/// clearances an ATC simulator gives (direct to, heading, altitude, speed, resume).
///
/// Geodesy by GeographicLib (target badatp::route): the legs are geodesics (GeographicLib::Geodesic,
/// GeodesicLine), and a turn is a circle of the turn radius in the local tangent plane of its start
/// point (GeographicLib::LocalCartesian). In the tangent plane of a turn of radius R the track is
/// that of the plane's north, which differs from true north by at most R·tan(lat)/6,371 km (0.05° for
/// R = 5 km at 50° N), and the turn's end lies within millimetres of the next leg.
///
/// Turns (5.3). The radius of a turn is R = (V + W)² / (g tan φ) with the TAS V predicted at the
/// waypoint, the wind speed W (the largest ground speed, so that the bank stays within φ in any
/// direction of the wind; W = 0 in still air) and the nominal bank φ of the GPF: 15° where the
/// predicted configuration is take-off or landing, 35° otherwise. A fly-by turn starts R tan(Δψ/2)
/// before the waypoint and ends as far after it (shortened, with a smaller radius, when a leg is too
/// short for it, down to the radius of the GPF's maximum bank; beyond that the waypoint is flown
/// over); the waypoint is passed at the turn's middle, R (1/cos(Δψ/2) − 1) from it. A fly-over
/// waypoint is overflown; the turn then starts there and ends on the direct course to the next
/// point (the next leg is rejoined at that point, not before it).
///
/// Holdings (5.9). Direct entry: over the fix, a turn in the holding's direction onto the outbound
/// course, the outbound leg, a 180° turn, then the leg back to the fix; each lap repeats it, so laps
/// after the first are the racetrack. Legs of 60 s at or below FL140 and 90 s above (ICAO) at the
/// holding TAS, the holding speed of 5.9 as a limit of the schedule, bank the smaller of the nominal
/// and the GPF's maximum in holding.
///
/// Vertical plan. Each segment carries the level to climb to and hold: the plan's cruise level, the
/// level of the last step (`cruise_h_m` of a waypoint passed) and, for the waypoints in the first half
/// of the path (climb constraints), their at-or-below and at constraints ahead. Speed limits of a
/// waypoint apply from it to the next waypoint. Constraints of the second half (descent) are checked
/// after the prediction (route_prediction.hpp).
#pragma once

#include <GeographicLib/Geodesic.hpp>
#include <GeographicLib/GeodesicLine.hpp>
#include <GeographicLib/LocalCartesian.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "badatp/model/aerodynamics.hpp"
#include "badatp/flight/inputs.hpp"
#include "badatp/flight/state.hpp"
#include "badatp/lateral/flight_plan.hpp"
#include "badatp/lateral/geodesy.hpp"
#include "badatp/lateral/path.hpp"

namespace badatp {

inline constexpr double kPi = 3.14159265358979323846;  ///< π

/// What the route's geometry needs to know about the flight at a waypoint (from a prediction).
struct TurnPlan {
  double vtas_mps = 0.0;          ///< TAS at the waypoint [m/s]
  double h_m = 0.0;               ///< altitude at the waypoint [m]
  bool low_configuration = false; ///< take-off or landing configuration there (the 15° bank of 5.3)
  double hold_vtas_mps = 0.0;     ///< TAS in the waypoint's holding [m/s] (with a holding)
};

/// The holding speed of 5.9 at altitude h [m]: a CAS [m/s] up to FL340, a Mach number above.
struct HoldingSpeed {
  bool is_mach = false;  ///< above FL340: a Mach number
  double value = 0.0;    ///< CAS [m/s] or Mach [-]
};

/// The holding speed of 5.9 (ICAO) at altitude h [m].
/// @param gl the global parameters (V_hold,1 … V_hold,3 [kt], M_hold,4)
/// @param h_m altitude [m]
/// @return the CAS [m/s] at or below FL340, the Mach number above
inline HoldingSpeed holding_speed(const Globals& gl, double h_m) noexcept {
  const double fl = units::m_to_ft(h_m) / 100.0;
  if (fl <= 140.0) return {false, units::kt_to_mps(gl.v_hold1_kt)};
  if (fl <= 200.0) return {false, units::kt_to_mps(gl.v_hold2_kt)};
  if (fl <= 340.0) return {false, units::kt_to_mps(gl.v_hold3_kt)};
  return {true, gl.m_hold4};
}

/// The ICAO leg time [s] of a holding at altitude h [m]: 60 s at or below FL140, 90 s above.
/// @param h_m altitude [m]
/// @return the leg time [s]
inline double icao_leg_time_s(double h_m) noexcept { return units::m_to_ft(h_m) <= 14000.0 ? 60.0 : 90.0; }

/// The turn radius [m] at ground speed V [m/s] and bank φ [rad]: V/ψ̇ with the rate of turn of 5.3.
/// @param v_mps speed [m/s]
/// @param bank_rad bank angle [rad], > 0
/// @return the radius [m]
inline double turn_radius_m(double v_mps, double bank_rad) noexcept {
  return v_mps / generic::rate_of_turn(v_mps, std::tan(bank_rad));
}

/// A route: the path of a flight plan on WGS84 and its vertical plan (see the file's description).
class Route : public Path {
 public:
  /// An empty route (no segments: a flight with it flies a distance).
  Route() = default;

  /// The route of a flight plan.
  /// @param plan the flight plan (departure, waypoints, destination; levels in SI)
  /// @param gl the global parameters (bank angles of 5.3, holding speeds of 5.9)
  /// @param turns what the flight does at each waypoint (one per waypoint; TAS for the radii)
  /// @param wind_speed_mps the largest wind speed on the route [m/s] (for the turn radii)
  /// @throws FlightPlanError when the geometry cannot be built (names the waypoint)
  Route(const FlightPlan& plan, const Globals& gl, const std::vector<TurnPlan>& turns, double wind_speed_mps = 0.0)
      : plan_(plan), gl_(gl), turns_(turns), wind_mps_(wind_speed_mps) {
    if (turns_.size() != plan_.route.size()) throw FlightPlanError("/route", "one TurnPlan per waypoint is needed");
    passage_m_.assign(plan_.route.size(), NAN);
    holds_.clear();
    Cursor c{plan_.departure.lat_deg, plan_.departure.lon_deg, NAN, 0.0};
    build_from(c, 0, plan_.cruise_h_m);
  }

  /// The true track [rad] at distance s [m] of segment `seg`.
  /// @param seg segment index
  /// @param s_m distance along the path [m]
  /// @return the track [rad]
  double track_rad(int seg, double s_m) const noexcept override {
    const Geo& g = geo_[static_cast<std::size_t>(seg)];
    const PathSegment& p = segments_[static_cast<std::size_t>(seg)];
    if (p.radius_m > 0) return arc_track(g, p, s_m);
    Hermite h;
    if (g.leg.at(s_m - g.origin, h)) return h.azi_deg() * units::deg;
    double lat, lon, azi, s12, m12, M12, M21, S12;
    g.line.GenPosition(false, s_m - g.origin, GeographicLib::GeodesicLine::AZIMUTH, lat, lon, azi, s12, m12, M12, M21, S12);
    return azi * units::deg;
  }

  /// The position and track at distance s [m] of segment `seg`.
  /// @param seg segment index
  /// @param s_m distance along the path [m]
  /// @return latitude, longitude [deg] and track [deg]
  PathPoint position(int seg, double s_m) const noexcept override {
    const Geo& g = geo_[static_cast<std::size_t>(seg)];
    const PathSegment& p = segments_[static_cast<std::size_t>(seg)];
    PathPoint r;
    if (p.radius_m > 0) {
      const double th = g.theta0 - p.turn * (s_m - g.origin) / p.radius_m;
      double h;
      g.frame.Reverse(g.cx + p.radius_m * std::cos(th), g.cy + p.radius_m * std::sin(th), 0.0, r.lat_deg, r.lon_deg, h);
      r.track_deg = arc_track(g, p, s_m) / units::deg;
    } else if (Hermite h; g.leg.at(s_m - g.origin, h)) {
      r.lat_deg = h.lat_deg();
      r.lon_deg = h.lon_deg();
      r.track_deg = h.azi_deg();
      if (r.lon_deg > 180.0) r.lon_deg -= 360.0;  // (unrolled along the leg: less than a turn from its start)
      else if (r.lon_deg < -180.0) r.lon_deg += 360.0;
    } else {
      g.line.Position(s_m - g.origin, r.lat_deg, r.lon_deg, r.track_deg);
    }
    r.track_deg = detail::plus_360_mod_360(r.track_deg);
    return r;
  }

  /// @return the flight plan the route was built from
  const FlightPlan& plan() const noexcept { return plan_; }
  /// How build_route() settled the turn radii: the routes it built, how far the last rebuilding moved
  /// a turn radius (the largest relative change; NaN when one route was built, +inf when the turns'
  /// number or directions changed) and whether that was within RouteOptions::radius_tolerance.
  struct Settling {
    int routes = 1;                ///< routes built (1: the route of the plan as constructed)
    double radius_change = NAN;    ///< the last rebuilding's largest relative change of a turn radius
    bool settled = true;           ///< radius_change ≤ the tolerance (or one route asked for)
    /// The top of descent [m] that would have landed build_route()'s last speed flight, moved by the
    /// change of the path's length: the first guess of a flight's solve on this route (NaN: none;
    /// every clearance resets it). Two routes of the same path built from different flights give
    /// flights that differ within the landing aim (the solves start from different guesses).
    double speeds_tod_m = NAN;
  };
  /// @return how the turn radii settled (a route constructed directly: one route, settled)
  const Settling& settling() const noexcept { return settling_; }
  /// Records how the turn radii settled (build_route() does).
  /// @param s the routes built, the last change and whether it was within the tolerance
  void set_settling(const Settling& s) noexcept { settling_ = s; }
  /// Distance along the path where waypoint i is passed [m] (NaN when not on the path, e.g. after a
  /// direct-to that skipped it).
  /// @param i waypoint index
  /// @return the distance [m]
  double passage_m(int i) const { return passage_m_.at(static_cast<std::size_t>(i)); }
  /// A holding on the path: the waypoint, where it starts (over the fix) and ends [m], its laps.
  struct HoldSpan {
    int waypoint;  ///< index of the fix
    /// @var s0_m
    /// Distance where the holding starts (first passage over the fix) [m].
    /// @var s1_m
    /// Distance where it ends (last passage over the fix) [m].
    double s0_m, s1_m;
    int laps;      ///< laps
  };
  /// @return the holdings of the path
  const std::vector<HoldSpan>& holds() const noexcept { return holds_; }

  // Clearances (ATC): each rebuilds the path (or its levels or speeds) ahead of the state's distance,
  // keeps the path behind it, and must be followed by Fleet::set_state() for an aircraft of a
  // fleet. An altitude or an assigned speed holds until the next clearance of its kind.

  /// Direct to waypoint `i`: a turn from the state's track onto the direct course, then the plan
  /// from that waypoint on.
  /// @param s the state (its position, track and TAS)
  /// @param i the waypoint index
  void direct_to(const State& s, int i) {
    if (i < 0 || i >= static_cast<int>(plan_.route.size())) throw std::out_of_range("badatp::Route::direct_to: waypoint index");
    Cursor c = cut_at(s);
    const Waypoint& w = plan_.route[static_cast<std::size_t>(i)];
    turn_to_point(c, s, w.lat_deg, w.lon_deg, i);
    build_from(c, i, level_);
    resume_to_ = -1;
    forget_tod_guess();
  }
  /// Fly a heading [deg, true]: a turn onto the track that the heading makes in the wind `w`, then
  /// an open leg (10,000 km) on it until the next clearance.
  /// @param s the state
  /// @param heading_deg the heading [deg, true]
  /// @param w the wind at the state (WindVector{} in still air)
  void fly_heading(const State& s, double heading_deg, const WindVector& w = {}) {
    const int ahead = segments_.empty() ? 0 : segments_[static_cast<std::size_t>(segment_of(s.dist_m))].next_wpt;
    Cursor c = cut_at(s);
    // The track of the heading: the ground velocity of the air vector plus the wind.
    const double hr = heading_deg * units::deg;
    const double ve = s.vtas * std::sin(hr) + w.east_mps, vn = s.vtas * std::cos(hr) + w.north_mps;
    const double track = std::atan2(ve, vn) / units::deg;
    const double r = turn_radius_m(s.vtas + wind_mps_, gl_.phi_nom_civ_others_deg * units::deg);
    turn_to_course(c, track, r, ahead, -1);
    straight(c, track, 1.0e7, ahead, -1);
    resume_to_ = ahead;
    finish_levels();
    forget_tod_guess();
  }
  /// Resume the route after a heading: direct to the waypoint that was next before it (nothing
  /// without a heading clearance).
  /// @param s the state
  void resume(const State& s) {
    if (resume_to_ < 0) return;
    if (resume_to_ < static_cast<int>(plan_.route.size())) {
      direct_to(s, resume_to_);
      return;
    }
    Cursor c = cut_at(s);  // the destination was next: direct to it
    turn_to_point(c, s, plan_.destination.lat_deg, plan_.destination.lon_deg, static_cast<int>(plan_.route.size()));
    build_from(c, static_cast<int>(plan_.route.size()), level_);
    resume_to_ = -1;
    forget_tod_guess();
  }
  /// Climb or descend to altitude h [m] and hold it (it replaces the plan's levels ahead).
  /// @param s the state
  /// @param h_m the cleared altitude [m]
  void clear_altitude(const State& s, double h_m) {
    for (PathSegment& g : segments_)
      if (g.s1_m > s.dist_m) {
        g.level_h_m = h_m;
        g.level_constrained = false;
      }
    level_ = h_m;
    cleared_level_ = true;
    forget_tod_guess();
  }
  /// Descend to altitude h [m] from distance d [m] on (a level for the segments from there, the
  /// path split at d): how the predictor meets an at-or-below constraint in the descent.
  /// @param d_m distance along the path [m]
  /// @param h_m the level [m]
  void descend_from(double d_m, double h_m) {
    descents_.push_back({d_m, h_m});
    finish_levels();
    forget_tod_guess();
  }
  /// Remove the levels of descend_from().
  void clear_descents() {
    descents_.clear();
    finish_levels();
    forget_tod_guess();
  }

  /// Limit the speed from the state on: a CAS [m/s] (is_mach false) or a Mach number, as the
  /// schedule's limit (the schedule's speed where it is slower).
  /// @param s the state
  /// @param is_mach whether `value` is a Mach number
  /// @param value CAS [m/s] or Mach [-]; +inf lifts the limit
  void limit_speed(const State& s, bool is_mach, double value) {
    (is_mach ? limit_mach_ : limit_cas_) = value;
    limit_from_m_ = s.dist_m;
    finish_levels();
    forget_tod_guess();
  }
  /// Fly a speed from the state on, instead of the schedule, at every altitude: a CAS [m/s]
  /// (is_mach false) or a Mach number (a speed change to it first, with the model's acceleration).
  /// @param s the state
  /// @param is_mach whether `value` is a Mach number
  /// @param value CAS [m/s] or Mach [-]; NaN: back to the schedule
  void assign_speed(const State& s, bool is_mach, double value) {
    for (PathSegment& g : segments_)
      if (g.s1_m > s.dist_m) {
        g.assigned_cas_mps = is_mach ? NAN : value;
        g.assigned_mach = is_mach ? value : NAN;
      }
    assigned_cas_ = is_mach ? NAN : value;
    assigned_mach_ = is_mach ? value : NAN;
    assigned_from_m_ = s.dist_m;
    forget_tod_guess();
  }

 private:
  /// A clearance changes the path or the speeds: the last speed flight's top of descent is no
  /// longer a guess for a flight on the route.
  void forget_tod_guess() noexcept { settling_.speeds_tod_m = NAN; }
  /// A point of a straight leg, exact (GeographicLib), with the rates along the geodesic [deg/m] of
  /// its latitude, longitude and azimuth (on the ellipsoid: cos α/M, sin α/(N cos φ), sin α tan φ/N).
  struct Knot {
    double lat, lon, azi;     // [deg]; the longitude and azimuth unrolled along the leg
    double dlat, dlon, dazi;  // [deg/m]
  };
  /// The cubic Hermite interpolant between two knots at a fraction u of their interval.
  struct Hermite {
    const Knot* a = nullptr;
    double h00 = 0, h10 = 0, h01 = 0, h11 = 0;  // the basis, h10 and h11 times the spacing
    double of(double Knot::*v, double Knot::*dv) const noexcept {
      return h00 * a->*v + h01 * (a + 1)->*v + (h10 * (a->*dv) + h11 * ((a + 1)->*dv));
    }
    double lat_deg() const noexcept { return of(&Knot::lat, &Knot::dlat); }
    double lon_deg() const noexcept { return of(&Knot::lon, &Knot::dlon); }
    double azi_deg() const noexcept { return of(&Knot::azi, &Knot::dazi); }
  };
  /// A straight leg's knots at a uniform spacing of at most kKnotSpacing_m, shorter at high
  /// latitudes (kKnotSpacingCos_m cos φ): the interpolant is within 5 µm of the geodesic and 1e-9°
  /// of its azimuth (test "interpolated positions on a leg are within 5 µm of GeographicLib's").
  /// Poleward of kKnotLatitude the leg has none: GeographicLib at every point.
  struct Knots {
    std::vector<Knot> k;
    double spacing = 0.0, inv_spacing = 0.0;
    /// The interpolant at distance d [m] from the leg's start; false outside the knots (or none).
    bool at(double d, Hermite& h) const noexcept {
      const double x = d * inv_spacing;
      if (k.empty() || !(x >= 0.0 && x <= static_cast<double>(k.size() - 1))) return false;
      const std::size_t i = std::min(static_cast<std::size_t>(x), k.size() - 2);
      const double u = x - static_cast<double>(i), v = 1.0 - u;
      h.a = &k[i];
      h.h00 = (1.0 + 2.0 * u) * v * v;
      h.h10 = u * v * v * spacing;
      h.h01 = u * u * (3.0 - 2.0 * u);
      h.h11 = -u * u * v * spacing;
      return true;
    }
  };
  static constexpr double kKnotSpacing_m = 10000.0;
  static constexpr double kKnotSpacingCos_m = 20000.0;
  static constexpr double kKnotLatitude = 85.0;
  /// The knots of a geodesic leg of length `len` [m].
  static Knots knots_of(const GeographicLib::GeodesicLine& line, double len) {
    Knots r;
    const auto fill = [&](double spacing) {
      const std::size_t n = static_cast<std::size_t>(std::max(1.0, std::ceil(len / spacing)));
      r.spacing = len / static_cast<double>(n);
      r.inv_spacing = 1.0 / r.spacing;
      r.k.resize(n + 1);
      double lat_max = 0.0;
      for (std::size_t i = 0; i <= n; ++i) {
        Knot& q = r.k[i];
        double s12, m12, M12, M21, S12;
        line.GenPosition(false, static_cast<double>(i) * r.spacing,
                         GeographicLib::GeodesicLine::LATITUDE | GeographicLib::GeodesicLine::LONGITUDE |
                             GeographicLib::GeodesicLine::AZIMUTH | GeographicLib::GeodesicLine::LONG_UNROLL,
                         q.lat, q.lon, q.azi, s12, m12, M12, M21, S12);
        if (i > 0) q.azi += 360.0 * std::round((r.k[i - 1].azi - q.azi) / 360.0);  // continuous across ±180°
        const double sp = std::sin(q.lat * units::deg), cp = std::cos(q.lat * units::deg);
        const double sa = std::sin(q.azi * units::deg), ca = std::cos(q.azi * units::deg);
        const geodesy::Radii rc = geodesy::wgs84_radii(q.lat);
        q.dlat = ca / rc.meridian_m / units::deg;
        q.dlon = sa / (rc.prime_vertical_m * cp) / units::deg;
        q.dazi = sa * sp / cp / rc.prime_vertical_m / units::deg;
        lat_max = std::max(lat_max, std::fabs(q.lat));
      }
      return lat_max;
    };
    // (between knots kKnotSpacing_m apart the latitude is at most 0.09° above theirs)
    const double lat_max = fill(kKnotSpacing_m) + 0.1;
    if (!(len > 0.0) || lat_max > kKnotLatitude) return Knots{};
    const double spacing = std::min(kKnotSpacing_m, kKnotSpacingCos_m * std::cos(lat_max * units::deg));
    if (spacing < r.spacing) fill(spacing);
    return r;
  }

  struct Geo {
    GeographicLib::GeodesicLine line;   // a straight leg
    Knots leg;                          // its knots (position() and track_rad() interpolate)
    GeographicLib::LocalCartesian frame;  // the tangent plane of a turn's start
    double cx = 0, cy = 0, theta0 = 0;  // the turn's centre [m] and the start angle of its radius [rad]
    double origin = 0;                  // the distance [m] where the leg or the turn begins
  };
  struct Cursor {  // where the path built so far ends
    double lat, lon, course_deg;  // course NaN: none yet (the departure)
    double s;
  };
  static const GeographicLib::Geodesic& wgs84() { return GeographicLib::Geodesic::WGS84(); }
  static double wrap180(double a) {
    a = std::fmod(a, 360.0);
    if (a > 180.0) a -= 360.0;
    if (a <= -180.0) a += 360.0;
    return a;
  }
  static double arc_track(const Geo& g, const PathSegment& p, double s_m) noexcept {
    const double th = g.theta0 - p.turn * (s_m - g.origin) / p.radius_m;
    return std::atan2(p.turn * std::sin(th), -p.turn * std::cos(th));
  }

  void push(const PathSegment& p, const Geo& g) {
    segments_.push_back(p);
    geo_.push_back(g);
  }
  /// A straight leg from the cursor on `course` [deg] of length `len` [m].
  void straight(Cursor& c, double course, double len, int next_wpt, int hold) {
    if (!(len > 0.0)) return;
    Geo g;
    g.line = GeographicLib::GeodesicLine(wgs84(), c.lat, c.lon, course);
    g.leg = knots_of(g.line, len);
    g.origin = c.s;
    PathSegment p;
    p.s0_m = c.s;
    p.s1_m = c.s + len;
    p.next_wpt = next_wpt;
    p.hold = hold;
    push(p, g);
    double azi;
    g.line.Position(len, c.lat, c.lon, azi);
    c.course_deg = azi;
    c.s += len;
  }
  /// A straight leg from the cursor to a point.
  void leg_to(Cursor& c, double lat, double lon, int next_wpt, int hold) {
    double s12, azi1, azi2;
    wgs84().Inverse(c.lat, c.lon, lat, lon, s12, azi1, azi2);
    if (!(s12 > 0.01)) return;
    straight(c, azi1, s12, next_wpt, hold);
    c.lat = lat;
    c.lon = lon;
    c.course_deg = azi2;
  }
  /// A turn of radius r [m] from the cursor's course through `sweep` [rad] (> 0) to the right
  /// (turn = +1) or left (−1); split in two segments at `split` of the sweep when 0 < split < 1
  /// (a fly-by's passage), the passage of waypoint `passage` recorded there.
  void arc(Cursor& c, double r, double turn, double sweep, int next_wpt, int hold, double split = 0.0,
           int passage = -1) {
    if (!(sweep > 1e-9) || !(r > 0.0)) return;
    Geo g;
    g.frame = GeographicLib::LocalCartesian(c.lat, c.lon, 0.0);
    const double ch = c.course_deg * units::deg;
    // The centre lies at r on the side of the turn: the right normal of the course is (cos χ, −sin χ).
    g.cx = turn * r * std::cos(ch);
    g.cy = -turn * r * std::sin(ch);
    g.theta0 = std::atan2(-g.cy, -g.cx);
    g.origin = c.s;
    const double len = r * sweep;
    auto add = [&](double a, double b, int nw) {
      PathSegment p;
      p.s0_m = c.s + a;
      p.s1_m = c.s + b;
      p.radius_m = r;
      p.turn = turn;
      p.next_wpt = nw;
      p.hold = hold;
      push(p, g);
    };
    if (split > 0.0 && split < 1.0) {
      add(0.0, split * len, passage >= 0 ? passage : next_wpt);
      add(split * len, len, next_wpt);
      if (passage >= 0) passage_m_[static_cast<std::size_t>(passage)] = c.s + split * len;
    } else {
      add(0.0, len, next_wpt);
    }
    const double th = g.theta0 - turn * sweep;
    double h;
    g.frame.Reverse(g.cx + r * std::cos(th), g.cy + r * std::sin(th), 0.0, c.lat, c.lon, h);
    c.course_deg = std::atan2(turn * std::sin(th), -turn * std::cos(th)) / units::deg;
    c.s += len;
  }
  /// Turn from the cursor onto a course [deg] in the shorter direction.
  void turn_to_course(Cursor& c, double course, double r, int next_wpt, int hold) {
    if (std::isnan(c.course_deg)) return;
    const double d = wrap180(course - c.course_deg);
    arc(c, r, d >= 0 ? 1.0 : -1.0, std::fabs(d) * units::deg, next_wpt, hold);
  }
  /// Turn from the cursor until the track points at (lat, lon) (the tangent from the point to the
  /// turn circle, in the turn's tangent plane), in the direction of the shorter turn. Returns false
  /// when the point lies inside the turn circle.
  bool turn_towards(Cursor& c, double lat, double lon, double r, int next_wpt, int hold, double turn = 0.0) {
    if (std::isnan(c.course_deg)) return true;
    double s12, azi1, azi2;
    wgs84().Inverse(c.lat, c.lon, lat, lon, s12, azi1, azi2);
    const double d = wrap180(azi1 - c.course_deg);
    if (turn == 0.0) turn = d >= 0 ? 1.0 : -1.0;
    if (std::fabs(d) < 1e-7) return true;
    const GeographicLib::LocalCartesian f(c.lat, c.lon, 0.0);
    double bx, by, bz;
    f.Forward(lat, lon, 0.0, bx, by, bz);
    const double ch = c.course_deg * units::deg;
    const double cx = turn * r * std::cos(ch), cy = -turn * r * std::sin(ch);
    const double dx = bx - cx, dy = by - cy, dist = std::hypot(dx, dy);
    if (!(dist > r)) return false;
    const double beta = std::atan2(dy, dx), alpha = std::acos(r / dist);
    const double th0 = std::atan2(-cy, -cx), tht = turn > 0 ? beta + alpha : beta - alpha;
    double sweep = turn > 0 ? th0 - tht : tht - th0;  // clockwise: the angle decreases
    sweep = std::fmod(sweep + 4.0 * kPi, 2.0 * kPi);
    arc(c, r, turn, sweep, next_wpt, hold);
    return true;
  }
  /// Turn from the cursor (at state s) towards a point: the shorter turn, or the other way when the
  /// point lies inside that turn's circle; a straight leg when it lies inside both.
  void turn_to_point(Cursor& c, const State& s, double lat, double lon, int next_wpt) {
    const double r = turn_radius_m(s.vtas + wind_mps_, gl_.phi_nom_civ_others_deg * units::deg);
    double s12, azi1, azi2;
    wgs84().Inverse(c.lat, c.lon, lat, lon, s12, azi1, azi2);
    const double turn = wrap180(azi1 - c.course_deg) >= 0 ? 1.0 : -1.0;
    if (!turn_towards(c, lat, lon, r, next_wpt, -1, turn)) turn_towards(c, lat, lon, r, next_wpt, -1, -turn);
  }

  /// Keep the path up to the state's distance (the segment holding it cut there) and return the
  /// cursor at the state.
  Cursor cut_at(const State& s) {
    if (segments_.empty()) throw std::logic_error("badatp::Route: a clearance needs a built route");
    const int i = segment_of(s.dist_m);
    const PathPoint p = position(i, s.dist_m);
    segments_.resize(static_cast<std::size_t>(i) + 1);
    geo_.resize(static_cast<std::size_t>(i) + 1);
    segments_.back().s1_m = std::max(s.dist_m, segments_.back().s0_m);
    if (segments_.back().s1_m <= segments_.back().s0_m) {
      segments_.pop_back();
      geo_.pop_back();
    }
    holds_.erase(std::remove_if(holds_.begin(), holds_.end(), [&](const HoldSpan& h) { return h.s1_m > s.dist_m; }),
                 holds_.end());
    for (double& at : passage_m_)  // the waypoints ahead are passed again (or not) on the new path
      if (at > s.dist_m) at = NAN;
    descents_.erase(std::remove_if(descents_.begin(), descents_.end(), [&](const auto& d) { return d.first > s.dist_m; }),
                    descents_.end());
    return Cursor{p.lat_deg, p.lon_deg, p.track_deg, std::max(s.dist_m, segments_.empty() ? 0.0 : segments_.back().s1_m)};
  }

  /// The nominal bank [rad] of 5.3 at waypoint i.
  double bank_at(std::size_t i) const {
    return (turns_[i].low_configuration ? gl_.phi_nom_civ_to_ld_deg : gl_.phi_nom_civ_others_deg) * units::deg;
  }
  /// The turn plan's radius at waypoint i: (V + W)² / (g tan φ) with the nominal bank of 5.3.
  double radius_at(std::size_t i) const {
    return turn_radius_m(std::max(turns_[i].vtas_mps, 1.0) + wind_mps_, bank_at(i));
  }

  /// Build the path from the cursor through waypoints first … and to the destination; `level` [m]
  /// is the level an altitude clearance set (used only after clear_altitude()).
  void build_from(Cursor& c, int first, double level) {
    const std::size_t n = plan_.route.size();
    auto point = [&](std::size_t j) -> std::pair<double, double> {
      if (j < n) return {plan_.route[j].lat_deg, plan_.route[j].lon_deg};
      return {plan_.destination.lat_deg, plan_.destination.lon_deg};
    };
    for (std::size_t j = static_cast<std::size_t>(std::max(first, 0)); j < n; ++j) {
      const Waypoint& w = plan_.route[j];
      const auto [nlat, nlon] = point(j + 1);
      const int wi = static_cast<int>(j);
      const std::string where = "/route/" + std::to_string(j);
      double s12, azi1, azi2;
      wgs84().Inverse(c.lat, c.lon, w.lat_deg, w.lon_deg, s12, azi1, azi2);
      if (!(s12 > 1.0)) throw FlightPlanError(where, "waypoint " + w.name + " coincides with the point before it");
      double o12, oazi1, oazi2;
      wgs84().Inverse(w.lat_deg, w.lon_deg, nlat, nlon, o12, oazi1, oazi2);
      if (!(o12 > 1.0)) throw FlightPlanError(where, "waypoint " + w.name + " coincides with the point after it");
      const double delta = wrap180(oazi1 - azi2);
      const bool fly_by = !w.fly_over && !w.hold && std::fabs(delta) > 1e-7;
      if (fly_by) {
        // Anticipation R tan(Δψ/2) on both legs, at most half of each (else a smaller radius).
        double r = radius_at(j);
        const double t = std::tan(0.5 * std::fabs(delta) * units::deg);
        const double d_max = 0.5 * std::min(s12, o12);
        if (r * t > d_max) r = d_max / t;
        // Shortened to fit, the turn's bank stays within the GPF's maximum; beyond, it is flown over.
        if (r >= radius_at(j) * std::tan(bank_at(j)) / std::tan(gl_.phi_max_civ_others_deg * units::deg)) {
          const double d = r * t;
          straight(c, azi1, s12 - d, wi, -1);
          arc(c, r, delta >= 0 ? 1.0 : -1.0, std::fabs(delta) * units::deg, static_cast<int>(j + 1), -1, 0.5, wi);
          continue;
        }
      }
      leg_to(c, w.lat_deg, w.lon_deg, wi, -1);  // over the waypoint
      passage_m_[j] = c.s;
      if (w.hold) fly_holding(c, j);
      if (std::isnan(c.course_deg)) continue;
      const double r = w.hold ? hold_radius(j) : radius_at(j);
      if (!turn_towards(c, nlat, nlon, r, static_cast<int>(j + 1), -1))
        throw FlightPlanError(where, "the point after fly-over waypoint " + w.name +
                                         " lies inside its turn circle (radius " + std::to_string(std::lround(r)) + " m)");
    }
    leg_to(c, plan_.destination.lat_deg, plan_.destination.lon_deg, static_cast<int>(n), -1);
    if (segments_.empty()) throw FlightPlanError("/destination", "the destination coincides with the departure");
    level_ = level;
    if (half_m_ == 0.0) half_m_ = 0.5 * length();  // the plan's own path (a clearance keeps it)
    finish_levels();
  }

  double hold_radius(std::size_t j) const {
    const double bank = std::min(gl_.phi_nom_civ_others_deg, gl_.phi_max_civ_hold_deg);
    return turn_radius_m(std::max(turns_[j].hold_vtas_mps, 1.0) + wind_mps_, bank * units::deg);
  }

  /// The laps of waypoint j's holding from the fix (direct entry).
  void fly_holding(Cursor& c, std::size_t j) {
    const Waypoint& w = plan_.route[j];
    const HoldingPattern& hp = *w.hold;
    const double turn = hp.right_turns ? 1.0 : -1.0;
    const double r = hold_radius(j);
    const double leg_time = hp.leg_time_s > 0 ? hp.leg_time_s : icao_leg_time_s(turns_[j].h_m);
    const double leg = std::max(turns_[j].hold_vtas_mps, 1.0) * leg_time;
    const double outbound = std::fmod(hp.inbound_course_deg + 180.0, 360.0);
    const int hi = static_cast<int>(j);
    const double s0 = c.s;
    for (int lap = 0; lap < hp.laps; ++lap) {
      // Turn in the holding's direction onto the outbound course.
      if (!std::isnan(c.course_deg)) {
        double sweep = turn > 0 ? outbound - c.course_deg : c.course_deg - outbound;
        sweep = std::fmod(std::fmod(sweep, 360.0) + 360.0, 360.0);
        if (sweep > 359.999) sweep = 0.0;
        arc(c, r, turn, sweep * units::deg, hi, hi);
      }
      straight(c, std::isnan(c.course_deg) ? outbound : c.course_deg, leg, hi, hi);
      arc(c, r, turn, kPi, hi, hi);
      leg_to(c, w.lat_deg, w.lon_deg, hi, hi);
    }
    holds_.push_back(HoldSpan{hi, s0, c.s, hp.laps});
  }

  /// The levels and speed limits of the segments (see the file's description).
  void finish_levels() {
    split_at_descents();
    for (PathSegment& g : segments_) set_level(g);
    for (PathSegment& g : segments_)
      if (std::isnan(g.assigned_cas_mps) && std::isnan(g.assigned_mach) && g.s0_m >= assigned_from_m_) {
        g.assigned_cas_mps = assigned_cas_;
        g.assigned_mach = assigned_mach_;
      }
    for (PathSegment& g : segments_) {  // a limit cleared replaces the plan's from where it was given
      const bool cleared = limit_cleared(g);
      g.cap_cas_mps = cleared ? limit_cas_ : HUGE_VAL;
      g.cap_mach = cleared ? limit_mach_ : HUGE_VAL;
    }
    cap_at_waypoint_limits();
    cap_at_holding_speeds();
  }

  /// Split the segment that holds a descent's start (descend_from()) there.
  void split_at_descents() {
    for (const auto& [d, h] : descents_) {
      (void)h;
      const std::size_t i = static_cast<std::size_t>(segment_of(d));
      if (d > segments_[i].s0_m + 1e-3 && d < segments_[i].s1_m - 1e-3) {
        PathSegment b = segments_[i];
        segments_[i].s1_m = d;
        b.s0_m = d;
        segments_.insert(segments_.begin() + static_cast<long>(i) + 1, b);
        geo_.insert(geo_.begin() + static_cast<long>(i) + 1, geo_[i]);
      }
    }
  }

  /// The level of a segment: the level cleared, else the plan's (its steps passed), capped by the
  /// climb constraints ahead in the first half of the path and by the descents started.
  void set_level(PathSegment& g) const {
    if (cleared_level_) {
      g.level_h_m = level_;
      return;
    }
    const std::size_t n = plan_.route.size();
    double level = plan_.cruise_h_m;
    for (std::size_t j = 0; j < n; ++j)  // steps passed
      if (!std::isnan(plan_.route[j].cruise_h_m) && passage_m_[j] <= g.s0_m) level = plan_.route[j].cruise_h_m;
    double ceiling = HUGE_VAL;
    for (std::size_t j = 0; j < n; ++j) {  // climb constraints ahead
      const Waypoint& w = plan_.route[j];
      if (!(passage_m_[j] < half_m_) || !(passage_m_[j] >= g.s1_m)) continue;
      if (!std::isnan(w.alt_max_m)) ceiling = std::min(ceiling, w.alt_max_m);
      if (!std::isnan(w.alt_m)) ceiling = std::min(ceiling, w.alt_m);
    }
    for (const auto& [d, h] : descents_)
      if (g.s0_m >= d - 1e-3) ceiling = std::min(ceiling, h);
    g.level_constrained = ceiling < (level < 0 ? HUGE_VAL : level);
    g.level_h_m = g.level_constrained ? ceiling : level;
  }

  /// Whether a speed limit cleared (limit_speed()) applies to a segment: one was given, before the
  /// segment's end.
  bool limit_cleared(const PathSegment& g) const {
    return g.s1_m > limit_from_m_ && (std::isfinite(limit_cas_) || std::isfinite(limit_mach_));
  }

  /// The plan's speed limits, each from its waypoint to the next one passed (where no limit cleared
  /// replaces them).
  void cap_at_waypoint_limits() {
    const std::size_t n = plan_.route.size();
    for (std::size_t j = 0; j < n; ++j) {
      const Waypoint& w = plan_.route[j];
      if (std::isnan(w.cas_max_mps) && std::isnan(w.mach_max)) continue;
      if (std::isnan(passage_m_[j])) continue;
      double end = HUGE_VAL;
      for (std::size_t k = j + 1; k < n; ++k)
        if (!std::isnan(passage_m_[k])) {
          end = passage_m_[k];
          break;
        }
      for (PathSegment& g : segments_)
        if (g.s0_m >= passage_m_[j] && g.s0_m < end && !limit_cleared(g)) {
          if (!std::isnan(w.cas_max_mps)) g.cap_cas_mps = std::min(g.cap_cas_mps, w.cas_max_mps);
          if (!std::isnan(w.mach_max)) g.cap_mach = std::min(g.cap_mach, w.mach_max);
        }
    }
  }

  /// The holding speed of 5.9 on the segments of each holding.
  void cap_at_holding_speeds() {
    for (const HoldSpan& h : holds_) {
      const HoldingSpeed v = holding_speed(gl_, turns_[static_cast<std::size_t>(h.waypoint)].h_m);
      for (PathSegment& g : segments_)
        if (g.hold == h.waypoint) (v.is_mach ? g.cap_mach : g.cap_cas_mps) = std::min(v.is_mach ? g.cap_mach : g.cap_cas_mps, v.value);
    }
  }

  FlightPlan plan_;
  Globals gl_;
  std::vector<TurnPlan> turns_;
  double wind_mps_ = 0.0;
  std::vector<Geo> geo_;
  std::vector<double> passage_m_;
  std::vector<HoldSpan> holds_;
  Settling settling_;
  double level_ = -1.0;        // the level the plan's steps start from
  bool cleared_level_ = false; // an altitude clearance replaced the plan's levels
  double limit_cas_ = HUGE_VAL, limit_mach_ = HUGE_VAL;  // speed limits cleared (limit_speed())
  double limit_from_m_ = HUGE_VAL;                       // where they were given
  double half_m_ = 0.0;        // half the plan's path: climb constraints before it, descent after
  int resume_to_ = -1;         // the waypoint a heading left
  double assigned_cas_ = NAN, assigned_mach_ = NAN;  // the speed assigned (NaN: the schedule)
  double assigned_from_m_ = 0.0;                     // where it was assigned
  std::vector<std::pair<double, double>> descents_;  // descend_from(): distance [m], level [m]
};

}  // namespace badatp
