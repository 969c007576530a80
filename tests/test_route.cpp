// Routes on WGS84 (route.hpp, route_prediction.hpp): the geometry of the legs and turns against
// GeographicLib's direct and inverse problems, turns, wind triangle, holdings, step climbs and
// constraints in the profile, the route flight against the distance flight, the fleet on routes
// against step() bit for bit, and the errors of bad plans. A306 of data/.
#include <catch2/catch.hpp>

#include <GeographicLib/Geodesic.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

#include "badatp/arrays/fleet.hpp"
#include "badatp/loader.hpp"
#include "support/demo.hpp"
#include "badatp/lateral/route_prediction.hpp"

using namespace badatp;
using badatp::test::a306;
using badatp::test::data_db;
using GeographicLib::Geodesic;

namespace {

const Globals& globals() { return test::data_globals(); }
const Geodesic& wgs84() { return Geodesic::WGS84(); }

double wrap180(double a) {
  a = std::fmod(a, 360.0);
  if (a > 180.0) a -= 360.0;
  if (a <= -180.0) a += 360.0;
  return a;
}

struct LatLon {
  double lat, lon;
};
// The point at distance s [m] from (lat, lon) on azimuth azi [deg].
LatLon direct(double lat, double lon, double azi, double s) {
  LatLon p{};
  wgs84().Direct(lat, lon, azi, s, p.lat, p.lon);
  return p;
}
double distance_m(double lat1, double lon1, double lat2, double lon2) {
  double s12;
  wgs84().Inverse(lat1, lon1, lat2, lon2, s12);
  return s12;
}

Waypoint wpt(const std::string& name, LatLon p) {
  Waypoint w;
  w.name = name;
  w.lat_deg = p.lat;
  w.lon_deg = p.lon;
  return w;
}

FlightPlan plan_of(LatLon dep, LatLon dest, double fl, double mass_kg = 140000.0) {
  FlightPlan p;
  p.aircraft = "A306";
  p.cruise_h_m = units::fl_to_m(fl);
  p.mass_kg = mass_kg;
  p.departure = {"DEP", dep.lat, dep.lon, 100.0};
  p.destination = {"DST", dest.lat, dest.lon, 120.0};
  return p;
}

// The nominal turn radius V²/(g tan 35°) of 5.3 in still air.
double nominal_radius(double v) { return v * v / (constants::g0 * std::tan(35.0 * units::deg)); }

// Points spaced along one geodesic from `start` on azimuth `azi` at the given distances [m].
std::vector<LatLon> along(LatLon start, double azi, std::initializer_list<double> at_m) {
  std::vector<LatLon> r;
  for (double s : at_m) r.push_back(direct(start.lat, start.lon, azi, s));
  return r;
}

bool same_bits(double a, double b) { return (std::isnan(a) && std::isnan(b)) || std::memcmp(&a, &b, sizeof a) == 0; }

// The field of a FlightPlanError thrown by predict() ("" when none is thrown or another exception).
std::string error_field(const FlightPlan& p) {
  try {
    (void)predict(a306(), globals(), p);
  } catch (const FlightPlanError& e) {
    INFO("FlightPlanError " << e.field() << ": " << e.what());
    return e.field();
  }
  return "";
}

// A route of three waypoints with small course changes (fly-by, fly-over, fly-by), built directly.
Route small_turns_route() {
  FlightPlan p = plan_of({48.0, 2.0}, {48.8, 10.0}, 330);
  p.route = {wpt("W0", {48.30, 4.0}), wpt("W1", {48.50, 6.0}), wpt("W2", {48.60, 8.0})};
  p.route[1].fly_over = true;
  const std::vector<TurnPlan> turns(3, TurnPlan{230.0, 10000.0, false, 200.0});
  return Route(p, globals(), turns);
}

struct Direct {
  double lat, lon, azi;  // [deg]
};
// Each straight leg of a route at the fractions `at` of its length: f(segment, distance, the route's
// position there, the direct problem's point from the leg's start); returns the straight legs.
template <class F>
int for_leg_points(const Route& r, const std::vector<double>& at, F&& f) {
  const auto& sg = r.segments();
  int straight = 0;
  for (std::size_t i = 0; i < sg.size(); ++i) {
    if (sg[i].radius_m > 0) continue;
    ++straight;
    const int k = static_cast<int>(i);
    const PathPoint a = r.position(k, sg[i].s0_m);
    for (double u : at) {
      const double s = sg[i].s0_m + u * (sg[i].s1_m - sg[i].s0_m);
      Direct d{};
      wgs84().Direct(a.lat_deg, a.lon_deg, a.track_deg, s - sg[i].s0_m, d.lat, d.lon, d.azi);
      f(k, s, r.position(k, s), d);
    }
  }
  return straight;
}

}  // namespace

TEST_CASE("straight legs of a route are geodesics: length and start azimuth equal the inverse problem", "[route]") {
  const Route r = small_turns_route();
  const auto& sg = r.segments();
  REQUIRE(sg.size() > 4);
  // The path starts at the departure and ends at the destination, contiguous.
  const PathPoint first = r.position(0, 0.0), last = r.position(static_cast<int>(sg.size()) - 1, r.length());
  CHECK(distance_m(first.lat_deg, first.lon_deg, 48.0, 2.0) < 1e-6);
  CHECK(distance_m(last.lat_deg, last.lon_deg, 48.8, 10.0) < 1e-6);
  for (std::size_t i = 1; i < sg.size(); ++i) CHECK(sg[i].s0_m == sg[i - 1].s1_m);
  // The fly-over waypoint is overflown.
  const double s1 = r.passage_m(1);
  const PathPoint over = r.position(r.segment_of(s1), s1);
  CHECK(distance_m(over.lat_deg, over.lon_deg, 48.50, 6.0) < 1e-6);
  int straight = 0;
  for (std::size_t i = 0; i < sg.size(); ++i) {
    if (sg[i].radius_m > 0) continue;
    ++straight;
    const int k = static_cast<int>(i);
    const PathPoint a = r.position(k, sg[i].s0_m), b = r.position(k, sg[i].s1_m);
    double s12, azi1, azi2;
    wgs84().Inverse(a.lat_deg, a.lon_deg, b.lat_deg, b.lon_deg, s12, azi1, azi2);
    CAPTURE(i, sg[i].s0_m, sg[i].s1_m, s12, azi1, a.track_deg, azi2, b.track_deg);
    CHECK(std::fabs(s12 - (sg[i].s1_m - sg[i].s0_m)) <= 1e-6);
    CHECK(std::fabs(wrap180(azi1 - a.track_deg)) <= 1e-9);
    CHECK(std::fabs(wrap180(azi2 - b.track_deg)) <= 1e-9);
  }
  CHECK(straight >= 4);
}

TEST_CASE("positions along a straight leg equal the direct problem from its start", "[route]") {
  const Route r = small_turns_route();
  const int straight = for_leg_points(r, {0.37, 1.0}, [](int k, double s, const PathPoint& b, const Direct& d) {
    CAPTURE(k, s, b.lat_deg, d.lat, b.lon_deg, d.lon, b.track_deg, d.azi);
    CHECK(std::fabs(b.lat_deg - d.lat) <= 1e-9);
    CHECK(std::fabs(wrap180(b.lon_deg - d.lon)) <= 1e-9);
    CHECK(std::fabs(wrap180(b.track_deg - d.azi)) <= 1e-9);
  });
  CHECK(straight >= 4);
}

// Fails when: the interpolation between a leg's exact points (route.hpp: Knots) drifts from the
// geodesic by more than 5 µm or 1e-9° of azimuth anywhere (spacing too wide for the latitude, a
// wrong rate, the longitude or azimuth not unrolled across ±180°), or the polar fallback is off.
TEST_CASE("interpolated positions on a leg are within 5 µm of GeographicLib's", "[route]") {
  struct Case {
    const char* name;
    LatLon dep, dest;
    std::vector<LatLon> via;
  };
  const std::vector<Case> cases = {
      {"mid-latitudes", {48.0, 2.0}, {40.0, -74.0}, {{52.0, -10.0}, {55.0, -30.0}}},
      {"across the antimeridian", {35.0, 140.0}, {21.0, -158.0}, {{45.0, 170.0}, {40.0, -170.0}}},
      {"southbound across 180° of azimuth", {60.0, 10.0}, {-30.0, 18.0}, {{20.0, 12.0}}},
      {"high latitudes", {70.0, 20.0}, {64.0, -150.0}, {{80.0, 60.0}, {84.0, -120.0}}},
      {"over the pole (no knots)", {80.0, 0.0}, {80.0, 180.0}, {}},
      {"equator", {0.0, -10.0}, {0.5, 30.0}, {{0.0, 10.0}}}};
  for (const Case& c : cases) {
    FlightPlan p = plan_of(c.dep, c.dest, 330);
    for (std::size_t i = 0; i < c.via.size(); ++i) p.route.push_back(wpt("V" + std::to_string(i), c.via[i]));
    const Route r(p, globals(), std::vector<TurnPlan>(p.route.size(), TurnPlan{230.0, 10000.0, false, 200.0}));
    double worst_m = 0.0, worst_deg = 0.0, worst_track = 0.0;
    std::vector<double> at;
    for (int j = 0; j <= 400; ++j) at.push_back((j + 0.5 * std::sin(j)) / 401.0);
    const int straight = for_leg_points(r, at, [&](int k, double s, const PathPoint& b, const Direct& d) {
      worst_m = std::max(worst_m, distance_m(b.lat_deg, b.lon_deg, d.lat, d.lon));
      worst_deg = std::max({worst_deg, std::fabs(b.lat_deg - d.lat), std::fabs(wrap180(b.lon_deg - d.lon))});
      worst_track = std::max({worst_track, std::fabs(wrap180(b.track_deg - d.azi)),
                              std::fabs(wrap180(r.track_rad(k, s) / units::deg - d.azi))});
      REQUIRE(b.lon_deg >= -180.0);
      REQUIRE(b.lon_deg <= 180.0);
      REQUIRE(b.track_deg >= 0.0);
      REQUIRE(b.track_deg < 360.0);
    });
    INFO(c.name << ": " << straight << " legs, worst " << worst_m << " m, " << worst_deg << "°, track " << worst_track << "°");
    CHECK(straight >= 1);
    CHECK(worst_m <= 5e-6);
    CHECK(worst_deg <= 1e-10);
    CHECK(worst_track <= 1e-9);
  }
}

namespace {
// East onto the waypoint, then north from it: a 90° left fly-by turn at W.
const LatLon kTurnW{47.0, 5.0};
FlightPlan turn90_plan() {
  const LatLon dep = direct(kTurnW.lat, kTurnW.lon, 270.0, 500e3);  // the leg from dep arrives at W on 090°
  const LatLon dest = direct(kTurnW.lat, kTurnW.lon, 0.0, 500e3);   // and leaves it on 000°
  FlightPlan p = plan_of(dep, dest, 330);
  p.route = {wpt("TURN", kTurnW)};
  return p;
}
}  // namespace

TEST_CASE("a 90 degree fly-by turn: radius V^2/(g tan 35), closest approach R(1/cos 45 - 1)", "[route]") {
  const FlightPlan p = turn90_plan();
  const double v = 236.0;
  const Route r(p, globals(), {TurnPlan{v, 10058.4, false, 220.0}});
  const double R = nominal_radius(v);
  double s0 = HUGE_VAL, s1 = -HUGE_VAL;
  int arcs = 0;
  for (const PathSegment& g : r.segments())
    if (g.radius_m > 0) {
      ++arcs;
      CAPTURE(g.radius_m, R);
      CHECK(std::fabs(g.radius_m / R - 1.0) <= 1e-9);
      CHECK(g.turn == -1.0);
      s0 = std::min(s0, g.s0_m);
      s1 = std::max(s1, g.s1_m);
    }
  REQUIRE(arcs == 2);  // split at the passage
  // The sweep: the arrival (090°) to the departure (000°) course of the geodesics at W.
  double s12, azi1, azi2, o12, oazi1, oazi2;
  wgs84().Inverse(p.departure.lat_deg, p.departure.lon_deg, kTurnW.lat, kTurnW.lon, s12, azi1, azi2);
  wgs84().Inverse(kTurnW.lat, kTurnW.lon, p.destination.lat_deg, p.destination.lon_deg, o12, oazi1, oazi2);
  const double sweep = std::fabs(wrap180(oazi1 - azi2)) * units::deg;
  CAPTURE(azi2, oazi1, s1 - s0, R * sweep);
  CHECK(std::fabs(sweep - kPi / 2) <= 1e-9);
  CHECK(std::fabs((s1 - s0) - R * sweep) <= 1e-6);
  CHECK(std::fabs(r.passage_m(0) - 0.5 * (s0 + s1)) <= 1e-6);
  // Closest approach over dense positions of the arc. The turn is a circle in the tangent plane of
  // its start (LocalCartesian) and the distance a geodesic on the ellipsoid: over the ~R tan 45° =
  // 8 km of the turn, the plane departs from the ellipsoid by O(d³/R_earth²) (millimetres) and the
  // plane's north from true north by R tan(lat)/R_earth (~0.08°, which moves the arc's far end by a
  // few metres but its middle, where the waypoint is closest, by far less): 0.5 m.
  double dmin = HUGE_VAL, at = NAN;
  const int n = 40000;
  for (int i = 0; i <= n; ++i) {
    const double s = s0 + (s1 - s0) * i / n;
    const PathPoint q = r.position(r.segment_of(s), s);
    const double d = distance_m(q.lat_deg, q.lon_deg, kTurnW.lat, kTurnW.lon);
    if (d < dmin) {
      dmin = d;
      at = s;
    }
  }
  const double expect = R * (1.0 / std::cos(45.0 * units::deg) - 1.0);
  CAPTURE(R, dmin, expect, at, r.passage_m(0));
  CHECK(std::fabs(dmin - expect) <= 0.5);
  CHECK(std::fabs(at - r.passage_m(0)) <= (s1 - s0) / n + 1e-6);
}

TEST_CASE("a 90 degree fly-by turn predicted in cruise: bank 35 degrees in still air, track through 90 degrees",
          "[route]") {
  const FlightPlan p = turn90_plan();
  const Prediction pr = predict(a306(), globals(), p);
  Intent in;
  FlightEnvironment en;
  apply_flight_plan(p, {}, {}, in, en);
  const Route r = build_route(a306(), globals(), p, in, en);
  REQUIRE(pr.waypoints.size() == 1);
  const double v = pr.waypoints[0].vtas;  // the cruise TAS at the passage: the turn plan's TAS
  double s0 = HUGE_VAL, s1 = -HUGE_VAL, radius = 0;
  for (const PathSegment& g : r.segments())
    if (g.radius_m > 0) {
      s0 = std::min(s0, g.s0_m);
      s1 = std::max(s1, g.s1_m);
      radius = g.radius_m;
    }
  CAPTURE(v, radius, nominal_radius(v), pr.toc_dist_m, pr.tod_dist_m, s0, s1);
  REQUIRE(pr.toc_dist_m < s0);
  REQUIRE(pr.tod_dist_m > s1);
  CHECK(std::fabs(radius / nominal_radius(v) - 1.0) <= 1e-9);
  CHECK(std::fabs((s1 - s0) / radius - kPi / 2) <= 1e-9);  // the track rotates by 90°
  // The profile has a sample where the turn starts (located to the bisection's precision).
  const auto first = std::find_if(pr.samples.begin(), pr.samples.end(), [](const Sample& x) { return (x.flags & kFlagTurn) != 0; });
  REQUIRE(first != pr.samples.end());
  REQUIRE(first != pr.samples.begin());
  const double d0 = first->dist_m, track0 = first->track_deg;
  CAPTURE(d0, track0, (first - 1)->track_deg);
  CHECK(std::fabs(d0 - s0) <= 1e-3);
  // Entering the turn, the track is the arriving leg's (the geodesic's 090° at W, 89.92° at R tan 45° before it).
  CHECK(std::fabs(wrap180(track0 - r.position(r.segment_of(s0) - 1, s0).track_deg)) <= 1e-6);
  int in_turn = 0;
  for (auto it = first; it != pr.samples.end(); ++it) {
    const Sample& x = *it;
    if (!(x.flags & kFlagTurn)) continue;
    ++in_turn;
    CAPTURE(x.dist_m, x.vtas, x.bank_deg, x.track_deg, static_cast<int>(x.phase));
    CHECK(x.phase == Phase::Cruise);
    CHECK(x.vtas == Approx(v).epsilon(1e-12));
    CHECK(std::fabs(x.bank_deg + 35.0) <= 1e-6);  // a left turn: negative bank
    // The track decreases linearly with the distance along the arc: 90° over R π/2.
    CHECK(std::fabs(wrap180(x.track_deg - (track0 - (x.dist_m - d0) / radius / units::deg))) <= 1e-9);
  }
  CHECK(in_turn >= 10);
  // The first sample after the turn flies north (the plane's north at the arc's end, within the
  // meridian convergence over the turn: < 0.1°).
  const auto after = std::find_if(pr.samples.begin(), pr.samples.end(), [&](const Sample& x) { return x.dist_m > s1; });
  REQUIRE(after != pr.samples.end());
  CAPTURE(after->track_deg);
  CHECK(std::fabs(wrap180(after->track_deg)) < 0.1);
  CHECK(after->bank_deg == 0.0);
}

TEST_CASE("a crosswind leg: drift angle and ground speed of the wind triangle in cruise", "[route]") {
  FlightPlan p = plan_of({52.0, 5.0}, {46.0, 5.5}, 330);  // about 180°
  p.wind = UniformWind{270.0, units::kt_to_mps(60.0)};     // from the west: from the right
  const Prediction pr = predict(a306(), globals(), p);
  const WindVector w = WindVector::from(270.0, units::kt_to_mps(60.0));
  const double ws = std::hypot(w.east_mps, w.north_mps), to = std::atan2(w.east_mps, w.north_mps);
  int n = 0;
  double max_drift = 0;
  for (const Sample& x : pr.samples) {
    if (x.phase != Phase::Cruise) continue;
    ++n;
    const double t = x.track_deg * units::deg;
    const double drift = wrap180(x.track_deg - x.heading_deg) * units::deg;
    const double expect = std::asin(ws * std::sin(to - t) / x.vtas);
    const double gs = x.vtas * std::cos(expect) + (w.east_mps * std::sin(t) + w.north_mps * std::cos(t));
    CAPTURE(x.dist_m, x.track_deg, x.heading_deg, x.vtas, drift, expect, x.ground_speed, gs);
    CHECK(std::fabs(drift - expect) <= 1e-9);
    CHECK(std::fabs(x.ground_speed - gs) <= 1e-9);
    max_drift = std::max(max_drift, std::fabs(drift));
  }
  INFO("cruise samples " << n << ", largest drift " << max_drift / units::deg << " deg");
  CHECK(n > 100);
  CHECK(max_drift > 5.0 * units::deg);  // the wind is across the track: a real drift (left: wind from the right)
}

TEST_CASE("a racetrack holding in cruise lasts laps x (2 pi R / V + 2 t_leg)", "[route]") {
  const LatLon dep{50.0, 2.0};
  const LatLon fix = direct(dep.lat, dep.lon, 80.0, 600e3);
  const LatLon dest = direct(fix.lat, fix.lon, 100.0, 500e3);
  double s12, azi1, azi2;
  wgs84().Inverse(dep.lat, dep.lon, fix.lat, fix.lon, s12, azi1, azi2);
  // FL350: above FL340 the holding speed is M0.83, faster than the A306's cruise M0.79, so the
  // holding is flown at the cruise TAS (constant at constant Mach below the tropopause).
  FlightPlan p = plan_of(dep, dest, 350);
  p.route = {wpt("HOLD", fix)};
  p.route[0].hold = HoldingPattern{azi2, true, 2, -1.0};  // inbound on the arriving course: a plain racetrack
  const Prediction pr = predict(a306(), globals(), p);
  REQUIRE(pr.holdings.size() == 1);
  const Prediction::Holding& h = pr.holdings[0];
  const double s_fix = pr.waypoints.at(0).dist_m;
  double v = NAN, vmin = HUGE_VAL, vmax = 0, mach_max = 0;
  int in_hold = 0, flagged = 0;
  for (const Sample& x : pr.samples) {
    if (x.dist_m <= s_fix || x.dist_m >= s_fix + h.distance_m) continue;
    ++in_hold;
    flagged += (x.flags & kFlagHolding) ? 1 : 0;
    CHECK(x.phase == Phase::Cruise);
    v = x.vtas;
    vmin = std::min(vmin, x.vtas);
    vmax = std::max(vmax, x.vtas);
    mach_max = std::max(mach_max, x.mach);
  }
  const double R = nominal_radius(v), t_leg = 90.0;
  const double expect_t = h.laps * (2 * kPi * R / v + 2 * t_leg);
  const double expect_d = h.laps * (2 * kPi * R + 2 * v * t_leg);
  CAPTURE(h.laps, h.time_s, expect_t, h.distance_m, expect_d, v, vmin, vmax, mach_max, R, in_hold, flagged);
  CHECK(h.laps == 2);
  CHECK(in_hold > 20);
  CHECK(flagged == in_hold);
  CHECK(vmax - vmin <= 1e-9 * v);
  CHECK(mach_max <= globals().m_hold4 + 1e-12);
  CHECK(std::fabs(h.time_s - expect_t) <= 0.05);
  CHECK(std::fabs(h.distance_m - expect_d) <= 0.05 * v);
}

TEST_CASE("a step climb at a waypoint: level at the first cruise level, climb from the passage, level at the new one",
          "[route]") {
  const LatLon dep{50.0, 0.0};
  const auto pts = along(dep, 90.0, {300e3, 500e3, 1300e3});
  FlightPlan p = plan_of(dep, pts[2], 330);
  p.route = {wpt("A", pts[0]), wpt("STEP", pts[1])};
  // FL350: within the A306's ceiling at 140 t after the climb (FL370 is not: it levels off at 36,825 ft).
  p.route[1].cruise_h_m = units::fl_to_m(350);
  const Prediction pr = predict(a306(), globals(), p);
  REQUIRE(pr.waypoints.size() == 2);
  const double s_step = pr.waypoints[1].dist_m, h1 = units::fl_to_m(330), h2 = units::fl_to_m(350);
  CAPTURE(pr.toc_dist_m, s_step, pr.tod_dist_m);
  REQUIRE(pr.toc_dist_m < s_step);
  double climb_from = NAN, level_from = NAN;
  for (const Sample& x : pr.samples) {
    if (x.dist_m < pr.toc_dist_m || x.dist_m > pr.tod_dist_m) continue;
    CAPTURE(x.dist_m, units::m_to_ft(x.h_m), static_cast<int>(x.phase));
    if (x.dist_m < s_step) {
      CHECK(std::fabs(x.h_m - h1) <= 1e-6);
      CHECK(x.phase == Phase::Cruise);
    } else if (std::isnan(climb_from) && x.phase == Phase::Climb) {
      climb_from = x.dist_m;
    }
    if (std::isnan(level_from) && std::fabs(x.h_m - h2) <= 1e-6) level_from = x.dist_m;
    if (!std::isnan(level_from)) CHECK(std::fabs(x.h_m - h2) <= 1e-6);
  }
  INFO("climb from " << climb_from / units::nm << " NM, level at FL350 from " << level_from / units::nm << " NM");
  REQUIRE(!std::isnan(climb_from));
  REQUIRE(!std::isnan(level_from));
  // The climb starts at the passage (the switch located by bisection, to a millimetre): the last
  // sample at FL330 is the first of the climb.
  CHECK(climb_from >= s_step);
  CHECK(climb_from - s_step <= 1e-3);
  const auto last_low = std::find_if(pr.samples.rbegin(), pr.samples.rend(),
                                     [&](const Sample& x) { return x.dist_m <= pr.tod_dist_m && std::fabs(x.h_m - h1) <= 1e-6; });
  REQUIRE(last_low != pr.samples.rend());
  CAPTURE(last_low->dist_m);
  CHECK(std::fabs(last_low->dist_m - s_step) <= 1e-3);
  CHECK(level_from > s_step);
  CHECK(level_from < pr.tod_dist_m);
  CHECK(pr.misses.empty());
}

TEST_CASE("an at-or-below constraint in the climb levels the climb off until the waypoint", "[route]") {
  const LatLon dep{50.0, 0.0};
  const auto pts = along(dep, 90.0, {200e3, 500e3, 1000e3});
  FlightPlan p = plan_of(dep, pts[2], 330);
  p.route = {wpt("LOW", pts[0]), wpt("B", pts[1])};
  const double cap = units::fl_to_m(180);
  p.route[0].alt_max_m = cap;
  const Prediction pr = predict(a306(), globals(), p);
  REQUIRE(pr.waypoints.size() == 2);
  const double s_low = pr.waypoints[0].dist_m;
  CAPTURE(s_low, units::m_to_ft(pr.waypoints[0].h_m), pr.toc_dist_m);
  CHECK(pr.waypoints[0].h_m <= cap + 1e-6);
  // The climb reaches FL180 at 71 km and holds it; the passage altitude is interpolated (Hermite with
  // the climb's slope of the next sample): within 1e-4 m of the level.
  CHECK(std::fabs(pr.waypoints[0].h_m - cap) <= 1e-4);
  int constrained = 0;
  double first_above = NAN;
  for (const Sample& x : pr.samples) {
    CAPTURE(x.dist_m, units::m_to_ft(x.h_m), static_cast<int>(x.phase), x.flags);
    // The level-off is located by bisection: the level held is within 1e-5 m of FL180 (2.3e-6 m above it).
    if (x.dist_m < s_low) CHECK(x.h_m <= cap + 1e-5);
    if (x.flags & kFlagConstraint) {
      ++constrained;
      CHECK(std::fabs(x.h_m - cap) <= 1e-5);
      CHECK(x.dist_m <= s_low + 1e-6);
    }
    if (x.dist_m > s_low && std::isnan(first_above) && x.h_m > cap + 1.0) {
      first_above = x.dist_m;
      CHECK(x.phase == Phase::Climb);
    }
  }
  INFO("constrained samples " << constrained << ", above FL180 again from " << first_above / units::nm << " NM");
  CHECK(constrained > 10);
  REQUIRE(!std::isnan(first_above));
  CHECK(first_above - s_low < 5e3);  // the climb resumes right after the waypoint
  const double h_max = std::max_element(pr.samples.begin(), pr.samples.end(), [](const Sample& a, const Sample& b) {
                         return a.h_m < b.h_m;
                       })->h_m;
  CHECK(std::fabs(h_max - units::fl_to_m(330)) <= 1e-6);  // and reaches the cruise level
  CHECK(pr.misses.empty());
}

TEST_CASE("an at-or-below constraint in the descent is met or reported as missed", "[route]") {
  const LatLon dep{50.0, 0.0};
  const auto pts = along(dep, 90.0, {400e3, 850e3, 1000e3});
  FlightPlan p = plan_of(dep, pts[2], 330);
  p.route = {wpt("A", pts[0]), wpt("LOW", pts[1])};
  const double cap = units::fl_to_m(120);
  p.route[1].alt_max_m = cap;
  // The idle descent without the constraint passes 150 km before the destination far above FL120.
  FlightPlan free = p;
  free.route[1].alt_max_m = NAN;
  const Prediction pf = predict(a306(), globals(), free);
  const double h_free = pf.waypoints.at(1).h_m;
  const Prediction pr = predict(a306(), globals(), p);
  REQUIRE(pr.waypoints.size() == 2);
  const double h = pr.waypoints[1].h_m;
  const bool met = h <= cap + 0.5 * units::ft;
  const bool reported = std::any_of(pr.misses.begin(), pr.misses.end(), [](const Prediction::ConstraintMiss& m) {
    return m.name == "LOW" && m.index == 1 && m.what == "alt_ft_max";
  });
  INFO("without the constraint: FL" << units::m_to_ft(h_free) / 100 << "; with it: passage at "
                                    << units::m_to_ft(h) << " ft, " << (met ? "met" : "not met") << ", "
                                    << (reported ? "reported in misses" : "not in misses") << "; tod "
                                    << pr.tod_dist_m / units::nm << " NM (free " << pf.tod_dist_m / units::nm << ")");
  for (const auto& m : pr.misses) INFO("miss " << m.name << " " << m.what << " by " << m.by << ": " << m.why);
  CHECK(h_free > cap + units::ft_to_m(5000));
  CHECK((met || reported));
  CHECK(met != reported);
  // Met by an earlier descent: level at FL120 from before LOW to the top of descent, which is that of
  // the landing (after LOW), not the start of the early descent.
  CHECK(met);
  CHECK(pr.tod_dist_m > pr.waypoints[1].dist_m);
  for (const Sample& x : pr.samples)
    if (x.dist_m >= pr.waypoints[1].dist_m && x.dist_m < pr.tod_dist_m) {
      CAPTURE(x.dist_m, x.h_m);
      REQUIRE(x.h_m == Approx(cap).margin(1e-3));
    }
  CHECK(pr.descent.distance_m + pr.tod_dist_m == Approx(pr.route_distance_m).margin(0.1 * units::nm));
}

TEST_CASE("a plan without waypoints flies the distance flight of its geodesic and lands at the destination",
          "[route]") {
  const FlightPlan p = plan_of({50.0333, 8.5706}, {51.4700, -0.4543}, 330);  // EDDF-EGLL, 355 NM
  const Prediction pr = predict(a306(), globals(), p);
  Intent in;
  in.distance_m = distance_m(p.departure.lat_deg, p.departure.lon_deg, p.destination.lat_deg, p.destination.lon_deg);
  in.cruise_h_m = p.cruise_h_m;
  in.takeoff_mass_kg = p.mass_kg;
  FlightEnvironment env;
  env.h_departure_m = p.departure.elevation_m;
  env.h_destination_m = p.destination.elevation_m;
  const Prediction pd = predict(a306(), globals(), in, env);
  const Sample &a = pr.samples.back(), &b = pd.samples.back();
  const double miss = distance_m(a.lat_deg, a.lon_deg, p.destination.lat_deg, p.destination.lon_deg);
  CAPTURE(in.distance_m, pr.route_distance_m, a.t_s, b.t_s, a.fuel_kg, b.fuel_kg, a.dist_m, b.dist_m, miss);
  CHECK(std::fabs(pr.route_distance_m - in.distance_m) <= 1e-6);
  CHECK(std::fabs(a.t_s / b.t_s - 1.0) <= 1e-3);
  CHECK(std::fabs(a.fuel_kg / b.fuel_kg - 1.0) <= 1e-3);
  CHECK(miss <= 0.1 * units::nm);
  CHECK(a.phase == Phase::Landed);
}

TEST_CASE("a fleet on routes steps bit for bit as step() with the route, through a direct-to clearance", "[route][fleet]") {
  const LatLon dep{50.0, 2.0};
  const LatLon w0 = direct(dep.lat, dep.lon, 95.0, 120e3);
  const LatLon w1 = direct(w0.lat, w0.lon, 60.0, 200e3);
  const LatLon w2 = direct(w1.lat, w1.lon, 120.0, 250e3);
  const LatLon w3 = direct(w2.lat, w2.lon, 90.0, 200e3);
  const LatLon dest = direct(w3.lat, w3.lon, 160.0, 300e3);
  FlightPlan p = plan_of(dep, dest, 330);
  p.route = {wpt("W0", w0), wpt("W1", w1), wpt("W2", w2), wpt("W3", w3)};
  p.route[1].fly_over = true;
  p.route[3].hold = HoldingPattern{90.0, true, 1, -1.0};
  p.wind = UniformWind{300.0, 25.0};
  const AircraftModel& ac = a306();
  const Globals& gl = globals();
  Intent in;
  FlightEnvironment en;
  apply_flight_plan(p, {}, {}, in, en);
  const Route route = build_route(ac, gl, p, in, en);
  const double tod = predict(ac, gl, p).tod_dist_m;
  REQUIRE(route.holds().size() == 1);
  constexpr int kN = 5;
  const double masses[kN] = {110e3, 125e3, 140e3, 152e3, 165e3};
  std::vector<Intent> intents(kN, in);
  std::vector<Route> routes(kN, route);  // one copy per aircraft, flown by both the fleet and step()
  std::vector<State> single(kN);
  std::vector<FleetId> ids(kN);
  Fleet fleet(kN);
  for (int i = 0; i < kN; ++i) {
    intents[static_cast<std::size_t>(i)].takeoff_mass_kg = masses[i];
    single[static_cast<std::size_t>(i)] = initial_state(ac, gl, intents[static_cast<std::size_t>(i)], en,
                                                         &routes[static_cast<std::size_t>(i)], tod);
    ids[static_cast<std::size_t>(i)] = fleet.add(ac, gl, intents[static_cast<std::size_t>(i)], en,
                                                 &routes[static_cast<std::size_t>(i)], single[static_cast<std::size_t>(i)]);
  }
  const double dt = 2.0;
  long differing = 0;
  int landed = 0, cleared = 0;
  for (int k = 1; k <= 4000; ++k) {
    fleet.step(dt);
    for (int i = 0; i < kN; ++i) {
      const std::size_t u = static_cast<std::size_t>(i);
      step(ac, gl, single[u], intents[u], en, &routes[u], dt);
      const State f = fleet.state(ids[u]), &s = single[u];
      const bool same = same_bits(f.t_s, s.t_s) && same_bits(f.dist_m, s.dist_m) && same_bits(f.h_m, s.h_m) &&
                        same_bits(f.vtas, s.vtas) && same_bits(f.mass_kg, s.mass_kg) && same_bits(f.fuel_kg, s.fuel_kg) &&
                        f.phase == s.phase && f.config == s.config && same_bits(f.cruise_h_m, s.cruise_h_m) &&
                        same_bits(f.tod_m, s.tod_m) && f.flags == s.flags && same_bits(f.lat_deg, s.lat_deg) &&
                        same_bits(f.lon_deg, s.lon_deg) && same_bits(f.track_deg, s.track_deg) &&
                        same_bits(f.heading_deg, s.heading_deg);
      if (!same && differing++ < 5) {
        INFO("step " << k << " aircraft " << i);
        CAPTURE(f.t_s, s.t_s, f.dist_m, s.dist_m, f.h_m, s.h_m, f.vtas, s.vtas, f.mass_kg, s.mass_kg, f.fuel_kg,
                s.fuel_kg, static_cast<int>(f.phase), static_cast<int>(s.phase), f.lat_deg, s.lat_deg, f.lon_deg,
                s.lon_deg, f.track_deg, s.track_deg, f.heading_deg, s.heading_deg, f.flags, s.flags);
        CHECK(same);
      }
      if (k == 500) {  // a clearance: direct to W2 (skipping W1) on this aircraft's route
        REQUIRE(s.dist_m < routes[u].passage_m(1));
        routes[u].direct_to(s, 2);
        fleet.set_state(ids[u], s);
        ++cleared;
      }
      if (k == 4000 && s.phase == Phase::Landed) ++landed;
    }
  }
  INFO("differing aircraft-steps: " << differing << "; landed at the end: " << landed << " of " << kN);
  CHECK(differing == 0);
  CHECK(cleared == kN);
  CHECK(landed == kN);
  // The clearance changed the path: W1 is no longer passed.
  CHECK(std::isnan(routes[0].passage_m(1)));
  CHECK(routes[0].length() < route.length());
}

TEST_CASE("bad flight plans are FlightPlanErrors naming the field", "[route]") {
  const LatLon dep{50.0, 0.0};
  const auto pts = along(dep, 90.0, {300e3, 500e3, 900e3});
  FlightPlan good = plan_of(dep, pts[2], 330);
  good.route = {wpt("A", pts[0]), wpt("B", pts[1])};
  REQUIRE_NOTHROW(predict(a306(), globals(), good));
  SECTION("latitude 91") {
    FlightPlan p = good;
    p.route[0].lat_deg = 91.0;
    CHECK(error_field(p) == "/route/0/lat");
  }
  SECTION("a constraint above h_MO") {
    FlightPlan p = good;
    p.route[1].alt_min_m = units::ft_to_m(a306().opf.h_mo_ft + 1000.0);
    CHECK(error_field(p) == "/route/1/alt_ft_min");
  }
  SECTION("a holding at the destination") {
    FlightPlan p = good;
    Waypoint w = wpt("DST", pts[2]);
    w.hold = HoldingPattern{90.0, true, 1, -1.0};
    p.route.push_back(w);
    CHECK(error_field(p) == "/route/2/hold");
  }
}

TEST_CASE("two equal consecutive waypoints are a FlightPlanError naming the second", "[route]") {
  const LatLon dep{50.0, 0.0};
  const auto pts = along(dep, 90.0, {300e3, 500e3, 900e3});
  FlightPlan p = plan_of(dep, pts[2], 330);
  p.route = {wpt("A", pts[0]), wpt("A2", pts[0]), wpt("B", pts[1])};
  const std::string field = error_field(p);
  CAPTURE(field);
  CHECK(!field.empty());
  CHECK(field.rfind("/route/1", 0) == 0);
  CHECK_THROWS_AS(check_flight_plan(p, a306(), globals()), FlightPlanError);
}

// ---- Clearances and the wind field ------------------------------------------------------------

namespace {

// A cruise flight east from 50° N (FL330, 900 km), its route, intent, environment and the state
// in cruise at about 300 km.
struct Cruising {
  FlightPlan plan;
  Intent intent;
  FlightEnvironment env;
  Route route;
  State s;
};
Cruising cruising() {
  Cruising c;
  const LatLon dep{50.0, 0.0};
  const auto pts = along(dep, 90.0, {350e3, 550e3, 900e3});
  c.plan = plan_of(dep, pts[2], 330);
  c.plan.route = {wpt("A", pts[0]), wpt("B", pts[1])};
  apply_flight_plan(c.plan, Intent{}, FlightEnvironment{}, c.intent, c.env);
  c.route = build_route(a306(), globals(), c.plan, c.intent, c.env);
  c.intent.distance_m = c.route.length();
  c.s = initial_state(a306(), globals(), c.intent, c.env, &c.route, HUGE_VAL);
  while (c.s.dist_m < 300e3) step(a306(), globals(), c.s, c.intent, c.env, &c.route, 1.0);
  REQUIRE(c.s.phase == Phase::Cruise);
  return c;
}
void fly(Cruising& c, double seconds) {
  for (double t = 0; t < seconds; t += 1.0) step(a306(), globals(), c.s, c.intent, c.env, &c.route, 1.0);
}

}  // namespace

TEST_CASE("a heading clearance turns onto the heading and holds it; resume flies to the next waypoint", "[route][clearance]") {
  Cruising c = cruising();
  c.route.fly_heading(c.s, 20.0);
  fly(c, 240.0);
  CAPTURE(c.s.track_deg, c.s.heading_deg);
  // Still air: track = heading; along the open geodesic the azimuth drifts by the meridians'
  // convergence, 0.12° over the 4 minutes here.
  CHECK(std::fabs(wrap180(c.s.track_deg - 20.0)) < 0.2);
  CHECK(c.s.heading_deg == Approx(c.s.track_deg).margin(1e-9));
  c.route.resume(c.s);
  double closest = HUGE_VAL;
  const Waypoint& b = c.plan.route[1];
  for (int i = 0; i < 3000 && c.s.phase == Phase::Cruise; ++i) {
    fly(c, 1.0);
    closest = std::min(closest, distance_m(c.s.lat_deg, c.s.lon_deg, b.lat_deg, b.lon_deg));
  }
  CAPTURE(closest);
  CHECK(closest < 0.6 * 240.0);  // passes B within one step of flight (still air, ~236 m/s)
}

TEST_CASE("an altitude clearance descends or climbs to the cleared level and holds it", "[route][clearance]") {
  Cruising c = cruising();
  c.route.clear_altitude(c.s, units::fl_to_m(250));
  fly(c, 600.0);
  CHECK(c.s.phase == Phase::Cruise);
  CHECK(c.s.h_m == Approx(units::fl_to_m(250)).margin(1e-5));
  c.route.clear_altitude(c.s, units::fl_to_m(290));
  fly(c, 10.0);
  CHECK(c.s.phase == Phase::Climb);
  fly(c, 600.0);
  CHECK(c.s.phase == Phase::Cruise);
  CHECK(c.s.h_m == Approx(units::fl_to_m(290)).margin(1e-5));
}

TEST_CASE("an assigned speed is flown instead of the schedule (CAS, then Mach)", "[route][clearance]") {
  Cruising c = cruising();
  c.route.assign_speed(c.s, false, units::kt_to_mps(250));
  fly(c, 300.0);
  Sample x = sample_of(a306(), globals(), c.s, c.intent, c.env, &c.route);
  CHECK(units::mps_to_kt(x.vcas) == Approx(250.0).margin(1e-6));
  c.route.assign_speed(c.s, true, 0.74);
  fly(c, 300.0);
  x = sample_of(a306(), globals(), c.s, c.intent, c.env, &c.route);
  CHECK(x.mach == Approx(0.74).margin(1e-9));
  c.route.assign_speed(c.s, true, NAN);  // back to the schedule (A306 cruise: M0.79 at FL330)
  fly(c, 400.0);
  x = sample_of(a306(), globals(), c.s, c.intent, c.env, &c.route);
  CHECK(x.mach == Approx(0.79).margin(1e-9));
}

TEST_CASE("a speed limit caps the schedule from the clearance on", "[route][clearance]") {
  Cruising c = cruising();
  c.route.limit_speed(c.s, true, 0.70);
  fly(c, 400.0);
  const Sample x = sample_of(a306(), globals(), c.s, c.intent, c.env, &c.route);
  CHECK(x.mach == Approx(0.70).margin(1e-9));
  CHECK((x.flags & kFlagSpeedLimit) != 0);
}

TEST_CASE("the fleet follows altitude, speed and heading clearances bit for bit with step()", "[route][clearance][fleet]") {
  Cruising c = cruising();
  std::vector<Route> routes(3, c.route);
  std::vector<State> s(3, c.s);
  Fleet fleet;
  std::vector<FleetId> ids;
  for (int k = 0; k < 3; ++k) ids.push_back(fleet.add(a306(), globals(), c.intent, c.env, &routes[k], s[k]));
  int differing = 0;
  for (int n = 0; n < 1500; ++n) {
    if (n == 100) {
      routes[0].clear_altitude(s[0], units::fl_to_m(270));
      routes[1].assign_speed(s[1], false, units::kt_to_mps(260));
      routes[2].fly_heading(s[2], 120.0);
    }
    if (n == 700) routes[2].resume(s[2]);
    if (n == 100 || n == 700)
      for (int k = 0; k < 3; ++k) fleet.set_state(ids[k], s[k]);
    fleet.step(2.0);
    for (int k = 0; k < 3; ++k) {
      step(a306(), globals(), s[k], c.intent, c.env, &routes[k], 2.0);
      const State f = fleet.state(ids[k]);
      const double a[] = {f.t_s, f.dist_m, f.h_m, f.vtas, f.mass_kg, f.fuel_kg, f.lat_deg, f.lon_deg, f.track_deg, f.heading_deg};
      const double b[] = {s[k].t_s, s[k].dist_m, s[k].h_m, s[k].vtas, s[k].mass_kg, s[k].fuel_kg,
                          s[k].lat_deg, s[k].lon_deg, s[k].track_deg, s[k].heading_deg};
      if (std::memcmp(a, b, sizeof a) != 0 || f.phase != s[k].phase) {
        if (differing == 0) UNSCOPED_INFO("first difference: aircraft " << k << " at step " << n << ": h " << f.h_m << " "
                                           << s[k].h_m << ", dist " << f.dist_m << " " << s[k].dist_m);
        ++differing;
      }
    }
  }
  CHECK(differing == 0);
  CHECK(fleet.stats().vectorised > 0);
}

TEST_CASE("a higher altitude cleared during a step descent is climbed to, not jumped to", "[route][clearance]") {
  Cruising c = cruising();
  c.route.clear_altitude(c.s, units::fl_to_m(250));
  fly(c, 60.0);
  REQUIRE(c.s.phase == Phase::Descent);
  c.route.clear_altitude(c.s, units::fl_to_m(310));
  double h = c.s.h_m, largest = 0;
  for (int i = 0; i < 900; ++i) {
    fly(c, 1.0);
    largest = std::max(largest, std::fabs(c.s.h_m - h));
    h = c.s.h_m;
  }
  CAPTURE(largest);
  CHECK(largest < 30.0);  // at most a rate of climb or descent of 30 m/s (6,000 fpm) in 1 s
  CHECK(c.s.h_m == Approx(units::fl_to_m(310)).margin(1e-5));
}

TEST_CASE("resume without a heading clearance leaves the route as it is", "[route][clearance]") {
  Cruising c = cruising();
  const std::size_t n = c.route.segments().size();
  const double len = c.route.length();
  c.route.resume(c.s);
  CHECK(c.route.segments().size() == n);
  CHECK(c.route.length() == len);
}

TEST_CASE("a speed limit survives a later direct-to", "[route][clearance]") {
  Cruising c = cruising();
  c.route.limit_speed(c.s, true, 0.70);
  c.route.direct_to(c.s, 1);
  for (const PathSegment& g : c.route.segments())
    if (g.s1_m > c.s.dist_m) CHECK(g.cap_mach == 0.70);
  CHECK(std::isnan(c.route.passage_m(0)));  // A (ahead at the clearance) is skipped: not on the path
  CHECK(c.route.passage_m(1) > c.s.dist_m);   // B is
}

TEST_CASE("a Mach limit below the schedule's crossover is flown as a Mach (the crossover moved down)", "[route]") {
  const LatLon dep{50.0, 0.0};
  const auto pts = along(dep, 90.0, {60e3, 700e3, 900e3});
  FlightPlan p = plan_of(dep, pts[2], 330);
  p.route = {wpt("A", pts[0]), wpt("B", pts[1])};
  p.route[0].mach_max = 0.70;
  const Prediction pr = predict(a306(), globals(), p);
  REQUIRE(pr.waypoints.size() == 2);
  // From the end of the deceleration after A to B: at most M0.70.
  double worst = 0;
  for (const Sample& x : pr.samples)
    if (x.dist_m > pr.waypoints[0].dist_m + 60e3 && x.dist_m < pr.waypoints[1].dist_m) worst = std::max(worst, x.mach);
  CAPTURE(worst);
  CHECK(worst <= 0.70 + 1e-9);
  CHECK(pr.misses.empty());
}

// The route is rebuilt from the flight on it until its turn radii settle. On eddf-lfpg.json the
// radius of the holding at BANOX follows a speed that moves with the path's length (the holding's
// laps are in it): 3.9 km from the flight over the geodesic distance, then 8.8 and 9.5 km, and two
// routes (the count before) left it 687 m (7 %) off the speeds flown on it and the path 12 km short. a306-route.json
// settles in two (3 m of 8 km), so its route is the two-route one, bit for bit.
// Route::settling() and the prediction record the routes built and the last change; an unsettled
// route (two routes on eddf-lfpg) is flown, flagged and noted.
// Fails when: the rebuilding stops at `iterations` whatever the radii did, stops on an unsettled
// radius, builds more routes than needed where two settle, or an unsettled route is not reported.
TEST_CASE("route_rebuilt_until_its_turn_radii_settle", "[route]") {
  const auto plan_of = [](const char* file) {
    return read_flight_plan(std::string(BADATP_DATA_DIR) + "/flight_plans/" + file).plan;
  };
  // How far one more rebuilding moves the turn radii of route r (relative): 0 for a settled route.
  const auto moved_by_one_more = [](const FlightPlan& p, const Intent& in, const FlightEnvironment& en, const Route& r) {
    RouteOptions o;
    const detail::RouteFlight f(a306(), globals(), in, en, 1.0, o.start, o.speeds_dt_s);
    const double wind = detail::turn_wind_mps(o, en, p, detail::geodesic_flight(f, p));
    RouteOptions one;
    one.iterations = one.max_iterations = 2;
    return detail::radius_change(r, detail::iterate_route(f, p, r, one, wind));
  };
  RouteOptions settled, two;
  settled.descent_constraints = two.descent_constraints = false;
  two.max_iterations = 2;  // the rule before: two routes, settled or not
  {
    const FlightPlan p = plan_of("eddf-lfpg.json");
    Intent in;
    FlightEnvironment en;
    apply_flight_plan(p, {}, {}, in, en);
    const Route r = build_route(a306(), globals(), p, in, en, 1.0, settled), r2 = build_route(a306(), globals(), p, in, en, 1.0, two);
    const double now = moved_by_one_more(p, in, en, r), before = moved_by_one_more(p, in, en, r2);
    INFO("eddf-lfpg: one more rebuilding moves a radius by " << now << " (settled) and " << before << " (two routes); paths "
                                                            << r.length() << " and " << r2.length() << " m");
    CHECK(now <= settled.radius_tolerance);
    CHECK(before > 0.05);
    CHECK(r.length() - r2.length() > 10e3);
    CAPTURE(r.settling().routes, r.settling().radius_change, r2.settling().radius_change);
    CHECK(r.settling().settled);
    CHECK(r.settling().routes > 2);
    CHECK(r.settling().routes <= settled.max_iterations);
    CHECK(r.settling().radius_change <= settled.radius_tolerance);
    CHECK(!r2.settling().settled);
    CHECK(r2.settling().routes == 2);
    CHECK(r2.settling().radius_change > 0.05);
    const Prediction ok = predict(a306(), globals(), p, {}, {}, 1.0, settled), off = predict(a306(), globals(), p, {}, {}, 1.0, two);
    CHECK(ok.route_builds == r.settling().routes);
    CHECK(!ok.route_unsettled);
    CHECK(ok.note.find("turn radii") == std::string::npos);
    CHECK(off.route_builds == 2);
    CHECK(off.route_unsettled);
    CHECK(off.route_radius_change == r2.settling().radius_change);
    INFO("note: " << off.note);
    CHECK(off.note.find("turn radii not settled after 2 routes") != std::string::npos);
  }
  {
    const FlightPlan p = plan_of("a306-route.json");
    Intent in;
    FlightEnvironment en;
    apply_flight_plan(p, {}, {}, in, en);
    const Route r = build_route(a306(), globals(), p, in, en, 1.0, settled), r2 = build_route(a306(), globals(), p, in, en, 1.0, two);
    REQUIRE(r.segments().size() == r2.segments().size());
    std::size_t differ = 0;
    for (std::size_t i = 0; i < r.segments().size(); ++i)
      differ += r.segments()[i].radius_m != r2.segments()[i].radius_m || r.segments()[i].s1_m != r2.segments()[i].s1_m;
    CHECK(differ == 0);
    CHECK(moved_by_one_more(p, in, en, r) <= settled.radius_tolerance);
    CHECK(r.settling().routes == 2);
    CHECK(r.settling().settled);
  }
}

// A route's first speeds come from a climb and one descent, not a whole flight over the geodesic
// distance (first_speeds_profile()): the cruise is not flown and the descent is placed where it lands
// at the destination, its mass from the cruise it leaves. Against that whole flight (10 s steps, its
// top of descent solved to 1 m), on every demo model and plan it can fly: the top of descent within
// kSpeedFlightLandingAim (what the whole flight aimed at before, 50 m), and at every waypoint the
// altitude within 3 m and the TAS within 0.02 % (a turn radius within 0.04 %, under the route's
// 0.1 % tolerance of settling). Both of the descent's mass corrections are taken: to first order
// (descent_stretch(), e.g. the J2M) and, where that moves it by more than kProfileLinearM, a second
// descent (the BZJT: 18 m per kg). Fails when: the cruise's fuel is not estimated (BZJT 0.8 km off),
// the first-order correction is dropped or has the wrong sign, the samples are not moved to land at
// the destination, or the cruise's speed is taken from the climb's end. In along-track winds (a
// tailwind of 40 m/s, a headwind growing from 10 to 45 m/s at 11 km: the geodesic flight's only
// wind) the unflown cruise is crossed at its ground speed (at its TAS, dc6113a's first version, the
// top of descent was up to 3.2 km off, median 0.73 km, in the 29 wind cases), the rule of thumb is
// made a ground distance by the climb's wind (climb_wind_factor(): without it 27 of the 44 cases
// were flown again, with it 15), and a descent whose mass moves by more than kProfileLinearMass is
// flown again: taken to first order, J4H at +40 m/s over a306-route misses by 2.2 km (its
// configurations change with the mass), and the descents of TP2M and J4H keep a mass 0.10–0.20 %
// off the whole flight's (the check of the descent's mass, within kProfileLinearMass). With the
// wind, the altitude and TAS tolerances are those of a waypoint in a deceleration (where a few
// metres move the speed: 0.43 % at most, 4.4 m); the top of descent's is the still air's (a long
// leg's cruise fuel, lppt-epwa's 2,600 km, gives the largest miss: 47.5 m). When written: 44 cases (15 in still
// air), 29 corrected to first order, 15 flown again; in still air within 20.7 m, 0.70 m and
// 3.3e-5; the descent's mass within 0.0998 % of the whole flight's.
TEST_CASE("route_first_speeds_from_a_climb_and_one_descent", "[route][tod]") {
  const Database db = Database::open(test::demo_dir());
  int cases = 0, linear = 0, again = 0;
  double worst_tod[2] = {}, worst_h[2] = {}, worst_v[2] = {};  // [still air]
  // Still air, a tailwind, and a headwind that grows with altitude (the geodesic flight keeps an
  // along-track wind: the unflown cruise is crossed at its ground speed).
  const WindProfile winds[] = {{}, WindProfile::constant(40.0), WindProfile{{0.0, 11000.0}, {-10.0, -45.0}}};
  // The mass at the top of descent of the samples (the profile's descent, or the whole flight's).
  const auto mass_at = [](const std::vector<Sample>& ss, double tod_m) {
    for (const Sample& y : ss)
      if (y.dist_m >= tod_m) return y.mass_kg;
    return static_cast<double>(NAN);
  };
  double worst_m = 0;
  for (const char* file : {"a306-route.json", "eddf-lfpg.json", "lppt-epwa.json"}) {
    const FlightPlan p = read_flight_plan(std::string(BADATP_DATA_DIR) + "/flight_plans/" + file).plan;
    for (const WindProfile& wind : winds)
    for (const std::string& code : test::demo_models()) {
      const AircraftModel ac = db.load(code);
      Intent in;
      FlightEnvironment en;
      apply_flight_plan(p, {}, {}, in, en);
      en.wind = wind;
      in.takeoff_mass_kg = 0.0;  // (the plans' masses are the A306's: each model's reference mass)
      try {
        check_flight_plan(p, ac, db.globals());
      } catch (const FlightPlanError&) {
        continue;  // (above the model's ceiling)
      }
      const detail::RouteFlight f(ac, db.globals(), in, en, 1.0, nullptr, RouteOptions{}.speeds_dt_s);
      detail::GeodesicFlight g;
      Prediction whole;
      try {
        g = detail::geodesic_flight(f, p);
        Intent i0 = f.intent;
        i0.distance_m = g.distance_m;
        i0.short_distance = ShortDistance::Throw;
        detail::Flight fl(ac, db.globals(), i0, en);
        whole = detail::predict_flight(fl, f.speeds_dt);
      } catch (const PredictionError&) {
        continue;  // (the BZJT's fuel over lppt-epwa)
      }
      ++cases;
      linear += g.profile_descents == 1;
      again += g.profile_descents == 2;
      if (!(std::fabs(g.profile_move_m) <= detail::kProfileLinearM)) CHECK(g.profile_descents == 2);
      const double tod = detail::landing_tod_m(whole);
      const std::vector<TurnPlan> a = detail::turn_plans(f.c, p, g.samples, g.along),
                                  b = detail::turn_plans(f.c, p, whole.samples, g.along);
      double dh = 0, dv = 0;
      for (std::size_t j = 0; j < a.size(); ++j) {
        dh = std::max(dh, std::fabs(a[j].h_m - b[j].h_m));
        dv = std::max(dv, std::fabs(a[j].vtas_mps - b[j].vtas_mps) / b[j].vtas_mps);
        CHECK(a[j].low_configuration == b[j].low_configuration);
      }
      INFO(file << " " << code << " wind " << wind.at(10000.0) << " m/s at 10 km: profile TOD " << g.tod_m << " m (" << g.profile_descents << " descents), whole flight "
                << tod << " m; waypoints' altitude " << dh << " m, TAS " << dv << " off at most");
      CHECK(g.profile_descents > 0);
      const bool still = wind.h_m.empty();
      CHECK(std::fabs(g.tod_m - tod) <= detail::kSpeedFlightLandingAim);
      // (the descent's samples keep the mass they were flown at: within kProfileLinearMass of the
      // whole flight's, where its configurations and low speeds would otherwise be another mass's)
      const double m_off = std::fabs(mass_at(g.samples, g.tod_m) / mass_at(whole.samples, whole.tod_dist_m) - 1.0);
      CHECK(m_off <= detail::kProfileLinearMass);
      worst_m = std::max(worst_m, m_off);
      CHECK(dh <= (still ? 3.0 : 5.0));
      CHECK(dv <= (still ? 2e-4 : 5e-3));
      worst_tod[still] = std::max(worst_tod[still], std::fabs(g.tod_m - tod));
      worst_h[still] = std::max(worst_h[still], dh);
      worst_v[still] = std::max(worst_v[still], dv);
    }
  }
  INFO(cases << " cases: " << linear << " corrected to first order, " << again << " flown again; worst TOD " << worst_tod[1]
             << " m, altitude " << worst_h[1] << " m, TAS " << worst_v[1] << " in still air; " << worst_tod[0] << " m, "
             << worst_h[0] << " m, " << worst_v[0] << " in along-track winds; the descent's mass " << worst_m << " off");
  CHECK(cases >= 40);
  CHECK(linear > 0);
  CHECK(again > 0);
}

// The flights that give the turn radii their speeds fly in 10 s steps (RouteOptions::speeds_dt_s):
// against 1 s ones the A306's radii move by 45 mm at most on a306-route.json (the coarse flight's top
// of descent is solved in its own steps, and each speed flight lands within kSpeedFlightLandingAim, 50 m:
// 30 mm when they aimed at 1 m), the turns' ends by 2.7 mm (1.8 mm); on eddf-lfpg.json,
// whose descent constraints are solved to 10 m on the fine flight, by 0.10 m and 1.9 m. Fails when: the speeds come from a coarse flight flown with another intent or
// environment, its profile is not RK4's (radii metres off), or the fallback to dt is taken always.
TEST_CASE("route_turn_radii_from_10s_speed_flights_match_1s_ones", "[route]") {
  const struct {
    const char* file;
    double radius_tol_m, end_tol_m;
  } plans[] = {{"a306-route.json", 0.06, 0.004}, {"eddf-lfpg.json", 0.15, 2.5}};
  for (const auto& c : plans) {
    const FlightPlan p = read_flight_plan(std::string(BADATP_DATA_DIR) + "/flight_plans/" + c.file).plan;
    Intent in;
    FlightEnvironment en;
    apply_flight_plan(p, {}, {}, in, en);
    RouteOptions fine;
    fine.speeds_dt_s = 0.0;
    const Route a = build_route(a306(), globals(), p, in, en), b = build_route(a306(), globals(), p, in, en, 1.0, fine);
    REQUIRE(a.segments().size() == b.segments().size());
    double dr = 0, de = 0;
    for (std::size_t i = 0; i < a.segments().size(); ++i) {
      dr = std::max(dr, std::fabs(a.segments()[i].radius_m - b.segments()[i].radius_m));
      de = std::max(de, std::fabs(a.segments()[i].s1_m - b.segments()[i].s1_m));
    }
    INFO(c.file << ": radii differ by " << dr << " m at most, segment ends by " << de << " m");
    CHECK(dr <= c.radius_tol_m);
    CHECK(de <= c.end_tol_m);
    CHECK(dr > 0.0);  // (the coarse flights are flown: equal radii would mean the option is ignored)
  }
}

// build_route() leaves its last speed flight's top of descent on the route (Settling::speeds_tod_m,
// moved by the change of the path's length), and a flight on the route starts its solve there, with
// the estimating descent. For the flight the route was built for, the estimate moves it by less than
// kSlopeBase (so no second estimate is flown) and the flight lands within the aim, on both plans;
// predict() on the plan is the same flight. A flight of another intent on the route (10 % heavier:
// its top of descent 0.3 and 7 km from the guess) lands within the aim as the same flight on the route
// without the guess does. Fails when: the route carries no guess or keeps it after a clearance, the
// flight does not start at it (it then stops where the flight without the guess stops), or a guess
// that is off leaves the solve short of the aim.
TEST_CASE("route_guess_of_the_top_of_descent_lands_the_flight_it_was_built_for", "[route][tod]") {
  for (const char* file : {"a306-route.json", "eddf-lfpg.json"}) {
    const FlightPlan p = read_flight_plan(std::string(BADATP_DATA_DIR) + "/flight_plans/" + file).plan;
    Intent in;
    FlightEnvironment en;
    apply_flight_plan(p, {}, {}, in, en);
    const Route r = build_route(a306(), globals(), p, in, en);
    const double guess = r.settling().speeds_tod_m;
    INFO(file << ": the route's guess " << guess << " m");
    REQUIRE(std::isfinite(guess));
    const Prediction f = predict(a306(), globals(), r, in, en);
    CAPTURE(f.tod_dist_m, f.landing_error_m);
    CHECK(std::fabs(f.tod_dist_m - guess) < detail::kSlopeBase);
    CHECK(std::fabs(f.landing_error_m) <= detail::kLandingAim);
    const Prediction g = predict(a306(), globals(), p, in, en);  // (the plan: built and flown)
    CHECK(g.tod_dist_m == f.tod_dist_m);
    CHECK(g.samples.back().fuel_kg == f.samples.back().fuel_kg);

    Intent heavy = in;
    heavy.takeoff_mass_kg = 1.1 * (in.takeoff_mass_kg > 0 ? in.takeoff_mass_kg : reference_mass_kg(a306()));
    Route unguessed = r;
    Route::Settling how = r.settling();
    how.speeds_tod_m = NAN;
    unguessed.set_settling(how);
    // The solve starts at the guess: without it the same flight starts from the rule of thumb and
    // stops elsewhere inside the aim.
    const Prediction fu = predict(a306(), globals(), unguessed, in, en);
    CAPTURE(fu.tod_dist_m);
    CHECK(fu.tod_dist_m != f.tod_dist_m);
    CHECK(std::fabs(fu.landing_error_m) <= detail::kLandingAim);
    // A clearance forgets the guess.
    Route cleared = r;
    cleared.limit_speed(State{}, false, HUGE_VAL);
    CHECK(std::isnan(cleared.settling().speeds_tod_m));
    const Prediction h = predict(a306(), globals(), r, heavy, en), u = predict(a306(), globals(), unguessed, heavy, en);
    CAPTURE(h.tod_dist_m, u.tod_dist_m, h.landing_error_m, u.landing_error_m);
    CHECK(std::fabs(h.tod_dist_m - guess) > 100.0);
    CHECK(std::fabs(h.landing_error_m) <= detail::kLandingAim);
    CHECK(std::fabs(u.landing_error_m) <= detail::kLandingAim);
    CHECK(h.tod_dist_m == Approx(u.tod_dist_m).margin(2.0 * detail::kLandingAim));
  }
}
