/// @file
/// @brief Whole flights on a flight plan's route: the route built (its turn radii from the predicted
/// speeds), the profile predicted along it with the top of descent solved on the flown path, the
/// waypoints passed, the holdings flown and the constraints checked.
///
/// The turn radii depend on the speed at each turn and the speed on the profile: the route is first
/// built with the speeds of a profile over the waypoints' geodesic distance (first_speeds_profile():
/// a climb and one descent, the cruise between them not flown), then rebuilt with the speeds of the
/// flight on it, and again until the turn radii settle (RouteOptions::iterations routes
/// at least, max_iterations at most; a306-route.json settles in two, within 3 m of 8 km, and the
/// holding of eddf-lfpg.json in four).
///
/// Constraints. At-or-below and at constraints of the first half of the path level the climb off
/// (route.hpp). In the second half (the descent), an at-or-below or at constraint that the idle
/// descent from the top of descent would pass too high moves the descent earlier: the flight
/// descends with the descent law of the model to the constraint's level so as to reach it at the
/// waypoint (route.hpp: Route::descend_from), holds it, and leaves it at the top of descent solved
/// for the landing. A constraint that still cannot be met (an at-or-above that the climb reaches too
/// late, a descent constraint too close to the top of climb, a speed limit that the deceleration
/// does not reach before the next waypoint) does not stop the prediction: it is listed in
/// Prediction::misses with the waypoint, the amount and the reason, and the samples carry the flags.
/// A plan that cannot be flown at all (no cruise level, a constraint above the aircraft's maximum
/// operating altitude or below a field, a CAS limit below its minimum speed, a holding at the
/// destination, equal consecutive points) is a FlightPlanError before any integration
/// (check_flight_plan()).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "badatp/lateral/route.hpp"
#include "badatp/flight/from_state.hpp"
#include "badatp/flight/setup.hpp"
#include "badatp/flight/trajectory.hpp"
#include "badatp/air/weather.hpp"

namespace badatp {

/// Options of a prediction on a route.
struct RouteOptions {
  /// Routes built at least (≥ 1): the first from a profile over the geodesic distance, each next one
  /// from the speeds of the flight on the route before.
  int iterations = 2;
  /// Routes built at most: beyond `iterations`, the route is rebuilt while a turn radius still moves
  /// by more than `radius_tolerance` of itself from the route before (or the segments change): the
  /// holding of eddf-lfpg.json, whose radius follows a speed that moves with the path's length (its
  /// laps are in it), settles in four routes (3.9 → 8.8 → 9.5 km for the A306, the path 12 km longer).
  int max_iterations = 6;
  double radius_tolerance = 1e-3;  ///< relative change of every turn radius under which the rebuilding stops
  bool descent_constraints = true;  ///< move the descent earlier for at-or-below constraints of the descent
  /// The wind speed [m/s] the turn radii allow for; < 0: the largest of FlightEnvironment::wind_vectors
  /// plus, in a weather field, the field's largest at the waypoints (at the altitude and time a
  /// first flight in still air passes them).
  double turn_wind_mps = -1.0;
  /// An airborne state the route's flights start from (prediction from an observed state; its
  /// distance 0 is the path's start), instead of the departure field; not owned (nullptr: none).
  const State* start = nullptr;
  /// The time step [s] of the flights that give the turn radii their speeds (the profile over the
  /// geodesic distance, then one on each route before the last): the larger of this and the
  /// prediction's own dt. RK4 at 10 s flies the profile of 1 s to within milliseconds
  /// (test_trajectory), so the radii barely move, and the route costs one fine prediction instead of
  /// `iterations` + 1. ≤ 0 or not finite: the prediction's dt.
  double speeds_dt_s = 10.0;
};

/// Check a flight plan against an aircraft: a cruise level, finite positions in range, no two equal
/// consecutive points (departure, waypoints, destination), no holding at the destination, altitude
/// constraints and steps at most the maximum operating altitude h_MO of the OPF and not below the
/// lower field, CAS limits at least the clean minimum speed at the OPF's minimum mass.
/// @param plan the flight plan
/// @param ac the aircraft model
/// @param gl the global parameters
/// @throws FlightPlanError naming the field (JSON pointer) and what is wrong
inline void check_flight_plan(const FlightPlan& plan, const AircraftModel& ac, const Globals& gl) {
  auto where = [](std::size_t i, const char* f) { return "/route/" + std::to_string(i) + (*f ? "/" : "") + f; };
  auto position = [](const std::string& at, double lat, double lon) {
    if (!(lat >= -90.0 && lat <= 90.0)) throw FlightPlanError(at + "/lat", "latitude must be within −90 … 90°");
    if (!(lon >= -180.0 && lon <= 360.0)) throw FlightPlanError(at + "/lon", "longitude must be within −180 … 360°");
  };
  if (!(plan.cruise_h_m > 0)) throw FlightPlanError("/cruise_fl", "a flight plan needs a cruise level");
  position("/departure", plan.departure.lat_deg, plan.departure.lon_deg);
  const double h_field = std::min(plan.departure.elevation_m, plan.destination.elevation_m);
  position("/destination", plan.destination.lat_deg, plan.destination.lon_deg);
  const double h_mo = units::ft_to_m(ac.opf.h_mo_ft);
  const double v_min = min_speed_stall(ac.opf, gl, Configuration::CR, ac.opf.m_min_t * units::tonne);
  const std::string code = ac.opf.actype.empty() ? std::string("the aircraft") : ac.opf.actype;
  double lat = plan.departure.lat_deg, lon = plan.departure.lon_deg;
  auto distinct = [&](const std::string& at, double la, double lo) {  // a leg needs a length for its course
    double s12;
    GeographicLib::Geodesic::WGS84().Inverse(lat, lon, la, lo, s12);
    if (!(s12 > 1.0)) throw FlightPlanError(at, "the same point as the one before it: a leg needs a length");
    lat = la;
    lon = lo;
  };
  for (std::size_t i = 0; i < plan.route.size(); ++i) {
    const Waypoint& w = plan.route[i];
    position(where(i, ""), w.lat_deg, w.lon_deg);
    distinct(where(i, ""), w.lat_deg, w.lon_deg);
    for (const auto& [v, f] : {std::pair{w.alt_m, "alt_ft"}, {w.alt_max_m, "alt_ft_max"}, {w.cruise_h_m, "cruise_fl"}})
      if (v < h_field)
        throw FlightPlanError(where(i, f), "waypoint " + w.name + ": " + std::to_string(std::lround(units::m_to_ft(v))) +
                                               " ft is below the field elevation " +
                                               std::to_string(std::lround(units::m_to_ft(h_field))) + " ft");
    for (const auto& [v, f] : {std::pair{w.alt_m, "alt_ft"}, {w.alt_min_m, "alt_ft_min"}, {w.cruise_h_m, "cruise_fl"}})
      if (v > h_mo)
        throw FlightPlanError(where(i, f), "waypoint " + w.name + ": " + std::to_string(std::lround(units::m_to_ft(v))) +
                                               " ft is above the maximum operating altitude " +
                                               std::to_string(std::lround(ac.opf.h_mo_ft)) + " ft of " + code);
    if (w.cas_max_mps < v_min)
      throw FlightPlanError(where(i, "cas_kt_max"), "waypoint " + w.name + ": " +
                                                        std::to_string(std::lround(units::mps_to_kt(w.cas_max_mps))) +
                                                        " kt is below the minimum speed " +
                                                        std::to_string(std::lround(units::mps_to_kt(v_min))) + " kt of " + code);
    if (w.hold && std::fabs(w.lat_deg - plan.destination.lat_deg) < 1e-9 &&
        std::fabs(w.lon_deg - plan.destination.lon_deg) < 1e-9)
      throw FlightPlanError(where(i, "hold"), "a holding at the destination: hold at a fix before it");
  }
  distinct("/destination", plan.destination.lat_deg, plan.destination.lon_deg);
}

/// The intent and environment of a flight plan: its cruise level, mass, fields, ΔT and wind set on
/// copies of the given ones (which keep the speed overrides, power and atmosphere model).
/// @param plan the flight plan
/// @param intent the intent to start from
/// @param env the environment to start from
/// @param[out] out_intent the intent of the plan
/// @param[out] out_env the environment of the plan
inline void apply_flight_plan(const FlightPlan& plan, const Intent& intent, const FlightEnvironment& env,
                              Intent& out_intent, FlightEnvironment& out_env) {
  out_intent = intent;
  out_env = env;
  out_intent.cruise_h_m = plan.cruise_h_m;
  if (plan.mass_kg > 0) out_intent.takeoff_mass_kg = plan.mass_kg;
  out_env.h_departure_m = plan.departure.elevation_m;
  out_env.h_destination_m = plan.destination.elevation_m;
  out_env.atmosphere.dT_isa_K = plan.isa_dev_K;
  if (plan.wind) out_env.wind_vectors = WindVectorProfile::constant(WindVector::from(plan.wind->from_deg, plan.wind->speed_mps));
}

namespace detail {

/// The largest wind speed of an environment's vector profile [m/s] (for the turn radii).
inline double largest_wind_mps(const FlightEnvironment& env) {
  double w = 0.0;
  for (const WindVector& v : env.wind_vectors.wind) w = std::max(w, std::hypot(v.east_mps, v.north_mps));
  return w;
}

/// Interpolation in a profile at a distance along the path: cubic Hermite in the distance for the
/// time (dt/ds = 1/V_gs), the altitude (dh/ds = ROCD/V_gs) and the fuel (dm/ds = ff/V_gs); linear
/// for the speeds. Samples must be in order of distance (the recorded profile is).
struct ProfileAt {
  double t_s, h_m, fuel_kg, vcas, vtas;
  Configuration config;
  Phase phase;
};
inline ProfileAt profile_at(const std::vector<Sample>& sm, double s_m) {
  const auto it = std::lower_bound(sm.begin(), sm.end(), s_m, [](const Sample& a, double d) { return a.dist_m < d; });
  if (it == sm.begin() || it == sm.end()) {
    const Sample& x = it == sm.end() ? sm.back() : sm.front();
    return {x.t_s, x.h_m, x.fuel_kg, x.vcas, x.vtas, x.config, x.phase};
  }
  const Sample& a = *(it - 1);
  const Sample& b = *it;
  const double ds = b.dist_m - a.dist_m;
  if (!(ds > 0)) return {b.t_s, b.h_m, b.fuel_kg, b.vcas, b.vtas, b.config, b.phase};
  const double u = (s_m - a.dist_m) / ds, u2 = u * u, u3 = u2 * u;
  const double h00 = 2 * u3 - 3 * u2 + 1, h10 = u3 - 2 * u2 + u, h01 = -2 * u3 + 3 * u2, h11 = u3 - u2;
  auto herm = [&](double ya, double yb, double da, double db) { return h00 * ya + h10 * ds * da + h01 * yb + h11 * ds * db; };
  const double ga = std::max(a.ground_speed, 1e-3), gb = std::max(b.ground_speed, 1e-3);
  ProfileAt r;
  r.t_s = herm(a.t_s, b.t_s, 1 / ga, 1 / gb);
  r.h_m = herm(a.h_m, b.h_m, a.rocd_mps / ga, b.rocd_mps / gb);
  r.fuel_kg = herm(a.fuel_kg, b.fuel_kg, a.fuel_flow_kgps / ga, b.fuel_flow_kgps / gb);
  r.vcas = a.vcas + u * (b.vcas - a.vcas);
  r.vtas = a.vtas + u * (b.vtas - a.vtas);
  r.config = u < 0.5 ? a.config : b.config;
  r.phase = u < 0.5 ? a.phase : b.phase;
  return r;
}

/// The turn plans of a route from a profile whose distances are those of `passage` (one per waypoint).
inline std::vector<TurnPlan> turn_plans(const Context& c, const FlightPlan& plan, const std::vector<Sample>& sm,
                                        const std::vector<double>& passage) {
  std::vector<TurnPlan> t(plan.route.size());
  for (std::size_t j = 0; j < t.size(); ++j) {
    const ProfileAt p = profile_at(sm, passage[j]);
    t[j].vtas_mps = p.vtas;
    t[j].h_m = p.h_m;
    t[j].low_configuration = p.config == Configuration::TO || p.config == Configuration::LD;
    // Holding TAS: the holding speed of 5.9 where the schedule is not slower.
    const HoldingSpeed v = holding_speed(*c.gl, p.h_m);
    const Air air = generic::atmosphere(p.h_m, c.k.atm);
    const double hold_tas = v.is_mach ? generic::mach_to_tas(v.value, air) : generic::cas_to_tas(v.value, air);
    t[j].hold_vtas_mps = std::min(hold_tas, p.vtas);
  }
  return t;
}

/// The route's Settling in a prediction on it, and a note when its turn radii did not settle.
inline void record_settling(const Route& route, Prediction& pr) {
  const Route::Settling& how = route.settling();
  pr.route_builds = how.routes;
  pr.route_radius_change = how.radius_change;
  pr.route_unsettled = !how.settled;
  if (!pr.route_unsettled) return;
  char what[160];
  if (std::isfinite(how.radius_change))
    std::snprintf(what, sizeof what, "turn radii not settled after %d routes (the last rebuilding moved one by %.2g %%)",
                  how.routes, 100.0 * how.radius_change);
  else
    std::snprintf(what, sizeof what, "turn radii not settled after %d routes (the last rebuilding changed the turns)", how.routes);
  pr.note += (pr.note.empty() ? "" : "; ") + std::string(what);
}

/// `t` for a flight on `route`: without a guess of its own, the solve starts from build_route()'s
/// last flight's top of descent (Route::Settling::speeds_tod_m) with its estimating descent. For the
/// flight the route was built for, the estimate then moves it by centimetres and the second
/// estimate is not flown; a flight of another intent moves it as far as from the rule of thumb.
inline Tuning tuning_on_route(Tuning t, const Route& route) {
  if (!std::isfinite(t.tod_guess_m)) t.tod_guess_m = route.settling().speeds_tod_m;
  return t;
}

/// A prediction on a path with the route's passages, holdings and constraint checks.
inline Prediction predict_on_route(const AircraftModel& ac, const Globals& gl, const Route& route, const Intent& intent,
                                   const FlightEnvironment& env, double dt, const State* start = nullptr,
                                   double t_stop = HUGE_VAL, const Tuning& tuning = {}) {
  Intent in = intent;
  in.distance_m = route.length();
  check_flight(ac, in, env, dt);
  Flight f(ac, gl, in, env, &route);
  f.tuning = tuning_on_route(tuning, route);
  Prediction pr;
  if (start) {
    State s = *start;
    locate(f, s);  // the path's start (the observed position) with its track and heading
    pr = continue_flight(f, s, dt, t_stop);
  } else {
    pr = predict_flight(f, dt);
  }
  pr.route_distance_m = route.length();
  record_settling(route, pr);
  // The top of climb of a route: where the flight first holds a level that no constraint imposes
  // (a level-off at a climb constraint is not it).
  const auto toc = std::find_if(pr.samples.begin(), pr.samples.end(), [](const Sample& x) {
    return x.phase == Phase::Cruise && !(x.flags & kFlagConstraint);
  });
  if (toc != pr.samples.end() && toc->dist_m > pr.toc_dist_m && toc->dist_m <= pr.tod_dist_m) {
    pr.toc_t_s = toc->t_s;
    pr.toc_dist_m = toc->dist_m;
    pr.cruise_h_m = toc->h_m;
    pr.ceiling_limited = (toc->flags & kFlagCeiling) != 0;
    if (pr.ceiling_limited && pr.note.empty())
      pr.note = "levelled off at " + fl_text(toc->h_m) +
                " below the intended cruise level (ceiling: residual ROC or h_max/act, 3.5)";
    const double fuel_tod = pr.climb.fuel_kg + pr.cruise.fuel_kg;
    pr.climb = PhaseTotals{toc->t_s, toc->dist_m, toc->fuel_kg};
    pr.cruise = PhaseTotals{pr.tod_t_s - toc->t_s, pr.tod_dist_m - toc->dist_m, fuel_tod - toc->fuel_kg};
  }
  const FlightPlan& plan = route.plan();
  const double flown = pr.samples.back().dist_m;  // (less than the path at a horizon)
  for (std::size_t j = 0; j < plan.route.size(); ++j) {
    const double s = route.passage_m(static_cast<int>(j));
    if (std::isnan(s) || s > flown) continue;
    const ProfileAt p = profile_at(pr.samples, s);
    const PathPoint q = route.position(route.segment_of(s), s);
    pr.waypoints.push_back({plan.route[j].name, static_cast<int>(j), p.t_s, s, p.h_m, p.vcas, p.vtas, p.fuel_kg,
                            q.lat_deg, q.lon_deg});
  }
  for (const Route::HoldSpan& h : route.holds()) {
    if (h.s1_m > flown) continue;
    const ProfileAt a = profile_at(pr.samples, h.s0_m), b = profile_at(pr.samples, h.s1_m);
    pr.holdings.push_back({plan.route[static_cast<std::size_t>(h.waypoint)].name, h.laps, b.t_s - a.t_s,
                           b.fuel_kg - a.fuel_kg, h.s1_m - h.s0_m});
  }
  return pr;
}

/// The constraints a prediction on a route misses (altitudes at the passages, speed limits at the
/// end of their span).
inline void check_constraints(const Route& route, Prediction& pr) {
  const FlightPlan& plan = route.plan();
  pr.misses.clear();
  constexpr double kTol = 0.5 * units::ft;  // half of the printed foot
  for (const Prediction::Passage& p : pr.waypoints) {
    const Waypoint& w = plan.route[static_cast<std::size_t>(p.index)];
    const ProfileAt at = profile_at(pr.samples, p.dist_m);
    const bool climbing = at.phase == Phase::Climb || p.dist_m <= pr.toc_dist_m;
    auto miss = [&](const char* what, double by, const std::string& why) {
      pr.misses.push_back({w.name, p.index, what, by, why});
    };
    const double lo = !std::isnan(w.alt_m) ? w.alt_m : w.alt_min_m;
    const double hi = !std::isnan(w.alt_m) ? w.alt_m : w.alt_max_m;
    const char* lo_name = !std::isnan(w.alt_m) ? "alt_ft" : "alt_ft_min";
    const char* hi_name = !std::isnan(w.alt_m) ? "alt_ft" : "alt_ft_max";
    if (p.h_m < lo - kTol)
      miss(lo_name, lo - p.h_m,
           climbing ? "the climb reaches it only after the waypoint (the rate of climb of the model is not enough)"
                    : "the descent passes the waypoint below it");
    if (p.h_m > hi + kTol)
      miss(hi_name, p.h_m - hi,
           climbing ? "the climb passes the waypoint above it"
                    : "the idle descent (the steepest the model allows without speed brakes) passes the waypoint above it");
    // A speed limit: met where the flight flies at most the limit before the next waypoint.
    if (!std::isnan(w.cas_max_mps) || !std::isnan(w.mach_max)) {
      double end = pr.route_distance_m;
      for (const Prediction::Passage& q : pr.waypoints)
        if (q.index > p.index) {
          end = q.dist_m;
          break;
        }
      const auto it = std::lower_bound(pr.samples.begin(), pr.samples.end(), end,
                                       [](const Sample& a, double d) { return a.dist_m < d; });
      if (it != pr.samples.begin()) {
        const Sample& x = *(it - 1);
        if (x.vcas > w.cas_max_mps + 0.5 * units::kt)
          miss("cas_kt_max", x.vcas - w.cas_max_mps, "the deceleration does not reach the limit before the next waypoint");
        else if (x.mach > w.mach_max + 5e-4)
          miss("mach_max", x.mach - w.mach_max, "the deceleration does not reach the limit before the next waypoint");
      }
    }
  }
}

/// The intent `i` with every sample kept (SampleOutput::EveryStep): the flights whose samples give a
/// route its turns, levels and constraints.
inline Intent with_every_sample(Intent i) noexcept {
  i.samples = SampleOutput::EveryStep;
  return i;
}

/// The flight build_route() predicts on its routes: the aircraft, its intent (with every sample:
/// the turn plans and constraints read them) and environment, the time step, and their context (for
/// the turn plans).
struct RouteFlight {
  RouteFlight(const AircraftModel& a, const Globals& g, const Intent& i, const FlightEnvironment& e, double step,
              const State* from = nullptr, double step_for_speeds = 0.0)
      : ac(a), gl(g), intent(with_every_sample(i)), env(e), dt(step),
        speeds_dt(std::isfinite(step_for_speeds) ? std::max(step, step_for_speeds) : step), start(from),
        c(a, g, intent, e) {}
  RouteFlight(const RouteFlight&) = delete;
  RouteFlight& operator=(const RouteFlight&) = delete;
  const AircraftModel& ac;
  const Globals& gl;
  const Intent intent;
  const FlightEnvironment& env;
  double dt;
  double speeds_dt;    ///< the step of the flights that give the turn radii their speeds (RouteOptions::speeds_dt_s)
  const State* start;  ///< the airborne state the flights start from (nullptr: the departure field)
  Context c;
  /// The prediction on a route (predict_on_route()), at the step `step` (0: dt), flown as `tuning` says.
  Prediction on(const Route& r, double step = 0.0, const Tuning& tuning = {}) const {
    return predict_on_route(ac, gl, r, intent, env, step > 0.0 ? step : dt, start, HUGE_VAL, tuning);
  }
  /// fly(speeds_dt), or fly(dt) where that fails (a profile at the edge of its fuel or distance).
  template <class F>
  auto with_speeds_step(F&& fly) const {
    if (speeds_dt == dt) return fly(dt);
    try {
      return fly(speeds_dt);
    } catch (const PredictionError&) {
      return fly(dt);
    }
  }
};

/// The first speeds of a route: over the waypoints' geodesic distance, in still air (the vector wind
/// and the weather left out; an along-track wind kept), a profile (first_speeds_profile()) or a whole
/// flight.
struct GeodesicFlight {
  std::vector<double> along;    ///< the geodesic distance of each waypoint from the departure [m]
  std::vector<Sample> samples;  ///< the profile of the flight
  double distance_m = NAN;      ///< the geodesic distance flown [m]
  double tod_m = NAN;           ///< its top of descent less its landing miss [m] (landing_tod_m())
  /// The descents first_speeds_profile() flew for it: 1, or 2 where its mass correction was too
  /// large to take to first order; 0: it is a whole flight (from an airborne state, or where the
  /// profile does not apply).
  int profile_descents = 0;
  /// The move of the profile's first descent to the fixed point of its mass [m] (NaN where it
  /// could not be estimated): taken to first order up to kProfileLinearM (and kProfileLinearMass),
  /// flown again beyond.
  double profile_move_m = NAN;
};

/// The top of descent that would have landed a prediction at its destination, to first order: its
/// own less its landing miss (the landing moves about one for one with the top of descent).
inline double landing_tod_m(const Prediction& p) { return p.tod_dist_m - p.landing_error_m; }

/// How long the profile of first_speeds_profile() flies the cruise at most [s]: until its speed
/// holds (the acceleration from the climb's last speed to the cruise's).
inline constexpr double kProfileCruiseS = 600.0;
/// The largest change of first_speeds_profile()'s descent [m] that its first-order mass correction
/// takes; beyond it the descent is flown again at the corrected mass.
inline constexpr double kProfileLinearM = 300.0;
/// The largest change of that descent's mass, as a fraction of it, that the first-order correction
/// takes: the correction moves the samples, not their speeds, and a descent's decisions (its
/// configurations, from speeds with the mass's stall speeds) change with the mass (J4H in a 40 m/s
/// tailwind over a306-route: taken to first order, its landing moved by 2.2 km).
inline constexpr double kProfileLinearMass = 1e-3;

/// How much farther [m] each sample of a descent is from its landing when its mass is larger by dm
/// [kg], to first order (the first sample, its top of descent, last in the result): each altitude band
/// between two samples is crossed at the ground distance per metre of altitude (V_g / ROD) of the
/// heavier aircraft instead of its own, its speeds and configurations being the schedule's at the
/// band's altitude (the landing sample: the last band's upper end's). Empty where a sample below
/// the top of descent does not descend (no band to scale).
inline std::vector<double> descent_stretch(Flight& fl, const std::vector<Sample>& d, State x, double dm) {
  std::vector<double> r(d.size());  // the change of V_g / ROD at each sample
  for (std::size_t k = 1; k < d.size(); ++k) {
    const Sample& y = d[k];
    if (y.phase == Phase::Landed && k > 1) {  // (its rates are a landed aircraft's: the band's upper end's)
      r[k] = r[k - 1];
      continue;
    }
    x.t_s = y.t_s, x.dist_m = y.dist_m, x.h_m = y.h_m, x.vtas = y.vtas, x.mass_kg = y.mass_kg;
    x.fuel_kg = y.fuel_kg, x.phase = Phase::Descent, x.config = y.config;
    const Mode md = mode_of(fl, x);
    const Eval e0 = evaluate(fl, x, md);
    x.mass_kg += dm;
    const Eval e1 = evaluate(fl, x, md);
    if (!(e0.v.f.rocd_mps < -0.1 && e1.v.f.rocd_mps < -0.1)) return {};
    r[k] = e1.gs / -e1.v.f.rocd_mps - e0.gs / -e0.v.f.rocd_mps;
  }
  std::vector<double> out(d.size(), 0.0);  // summed from the landing up (the trapezoid rule; the first band: its lower end's)
  for (std::size_t k = d.size() - 1; k-- > 0;)
    out[k] = out[k + 1] + (d[k].h_m - d[k + 1].h_m) * (k == 0 ? r[1] : 0.5 * (r[k] + r[k + 1]));
  return out;
}

/// The ratio of the ground distance to the air distance of the climb in `out` (its samples from the
/// departure field): what an along-track wind (a function of altitude) makes of a descent's air
/// distance through the same altitudes, to first order. 1 without a wind.
inline double climb_wind_factor(const Context& c, const std::vector<Sample>& out) {
  if (c.env->wind.h_m.empty()) return 1.0;
  double ground = 0.0, air = 0.0;  // (the trapezoid rule over the climb's samples)
  for (std::size_t k = 1; k < out.size() && out[k].phase == Phase::Climb; ++k) {
    const Sample &a = out[k - 1], &b = out[k];
    ground += 0.5 * (b.t_s - a.t_s) * (a.ground_speed + b.ground_speed);
    air += 0.5 * (b.t_s - a.t_s) * (a.ground_speed - c.env->wind.at(a.h_m) + b.ground_speed - c.env->wind.at(b.h_m));
  }
  return air > 0.0 && ground > 0.0 ? ground / air : 1.0;
}

/// The climb from the departure field and the cruise after it until its speed holds (the
/// acceleration from the climb's last speed to the cruise's; kProfileCruiseS at most), their samples
/// appended to `out`: the last state (a cruise state, unless the flight ends before).
inline State climb_to_held_cruise(Flight& fl, double dt, std::vector<Sample>& out) {
  State s = initial_state_of(fl);
  check_takeoff(fl, s);
  out.push_back(sample(fl, s));
  fly(fl, s, dt, Phase::Cruise, &out);
  const double t_hold = s.t_s + kProfileCruiseS;
  for (double v = NAN; s.phase == Phase::Cruise && s.vtas != v && s.t_s < t_hold && s.dist_m < fl.c.intent->distance_m;) {
    v = s.vtas;
    fly(fl, s, dt, Phase::Descent, &out, s.t_s + dt);
  }
  return s;
}

/// The state at the top of descent of a profile's descent of length `l_m`, the cruise from its last
/// state flown `s` (at ground speed gs, fuel flow ff) up to it estimated by the midpoint rule.
inline State profile_tod_state(Flight& fl, const State& s, double ff, double gs, double l_m) {
  const double cruise_s = (fl.c.intent->distance_m - s.dist_m - l_m) / gs;
  State q = s;
  q.mass_kg -= 0.5 * cruise_s * ff;
  const double burnt = cruise_s * sample(fl, q).fuel_flow_kgps;
  q = s;
  q.dist_m = fl.c.intent->distance_m - l_m;
  q.t_s += cruise_s;
  q.mass_kg -= burnt;
  q.fuel_kg += burnt;
  q.tod_m = q.dist_m;
  return q;
}

/// Move a profile's descent `d` to land at `distance_m`, each sample farther from the landing by its
/// stretch `st`, the times with the top of descent (the cruise before it crossed at gs).
inline void land_profile_descent(std::vector<Sample>& d, const std::vector<double>& st, double distance_m, double gs) {
  const double land_m = d.back().dist_m, shift_s = (land_m - distance_m + st.front()) / gs;
  for (std::size_t k = 0; k < d.size(); ++k) {
    d[k].t_s -= shift_s;
    d[k].dist_m = distance_m - (land_m - d[k].dist_m + st[k]);
  }
}

/// The first speeds of a route from the departure field without a whole flight: the climb flown,
/// the cruise flown only until its speed holds, then one descent from the cruise level placed so that
/// it lands at the destination. The rest of the cruise is not flown: profile_at() interpolates it
/// between the last cruise sample and the descent's first, at the same level and speed. The
/// descent's mass is the one the rest of the cruise leaves (its fuel by the midpoint rule), and the
/// cruise's length depends on the descent's: the descent is flown at the mass of the solve's rule of
/// thumb (made a ground distance by the climb's wind, climb_wind_factor()), then its samples are
/// moved to the mass of the fixed point, to first order (descent_stretch(): on the BZJT a descent
/// is 18 m longer per kg, on the J2M 0.8 m), or it is flown again at that mass where the move
/// exceeds kProfileLinearM or the mass's kProfileLinearMass. Off a path, in an along-track wind (a
/// function of altitude: the geodesic flight's only wind), a descent is the same wherever it starts,
/// and the cruise is crossed at its ground speed. Its top of descent is then within tens of metres
/// of a solve's. The descent's samples keep the mass they were flown at (the turn plans read their
/// altitudes, speeds and configurations), and their times are moved with the top of descent.
/// Empty where the climb and the descent do not fit the distance, or the climb does not end in a
/// cruise: the whole flight then says why (as it does for a PredictionError of the profile).
inline std::optional<GeodesicFlight> first_speeds_profile(Flight& fl, double dt) {
  const Context& c = fl.c;
  const double distance_m = c.intent->distance_m;
  GeodesicFlight p;
  const State s = climb_to_held_cruise(fl, dt, p.samples);
  if (s.phase != Phase::Cruise) return std::nullopt;
  const Sample cruise = sample(fl, s);
  const double ff = cruise.fuel_flow_kgps, gs = cruise.ground_speed;
  if (!(gs > 0.0)) return std::nullopt;
  const auto at_tod = [&](double l_m) { return profile_tod_state(fl, s, ff, gs, l_m); };
  // The descent from a top of descent q, and its length.
  std::vector<Sample> d;
  const auto descend = [&](State q) {
    ++p.profile_descents;
    d.assign(1, sample(fl, q));
    fly(fl, q, dt, Phase::Landed, &d);
    return q.phase == Phase::Landed ? q.dist_m - d.front().dist_m : NAN;
  };
  // (at most from the cruise's last state flown: the fixed point and the last check below decide)
  const double rule_m = std::min(rule_of_thumb_descent_m(s.h_m - c.env->h_destination_m) * climb_wind_factor(c, p.samples),
                                 distance_m - s.dist_m);
  if (!(rule_m > 0.0)) return std::nullopt;
  State q = at_tod(rule_m);
  double len = descend(q);
  // The fixed point L = len + a (m(L) − q.mass) of the descent's length, a = dL/dm from the stretch
  // at the mass its own length gives, m(L) = q.mass + b (L − rule_m) (a longer descent, a shorter cruise).
  const double dm = at_tod(len).mass_kg - q.mass_kg;
  std::vector<double> st = dm != 0.0 ? descent_stretch(fl, d, q, dm) : std::vector<double>(d.size(), 0.0);
  const double ab = dm == 0.0 ? 0.0 : !st.empty() ? st.front() / (len - rule_m) : NAN;  // a·b
  const double fixed = (len - ab * rule_m) / (1.0 - ab);
  p.profile_move_m = fixed - len;
  const double dm_fixed = dm == 0.0 ? 0.0 : dm * (fixed - rule_m) / (len - rule_m);  // (the fixed point's mass less q's)
  if (!(std::isfinite(fixed) && std::fabs(fixed - len) <= kProfileLinearM && std::fabs(ab) < 0.5 &&
        std::fabs(dm_fixed) <= kProfileLinearMass * q.mass_kg)) {
    q = at_tod(std::isfinite(fixed) && std::fabs(ab) < 0.5 ? fixed : len);  // (flown again at the corrected mass)
    len = descend(q);
    st.assign(d.size(), 0.0);
  } else {
    const double scale = st.front() != 0.0 ? (fixed - len) / st.front() : 0.0;  // (the stretch was for dm)
    for (double& x : st) x *= scale;
  }
  if (!std::isfinite(len)) return std::nullopt;
  land_profile_descent(d, st, distance_m, gs);
  if (!(d.front().dist_m > s.dist_m)) return std::nullopt;
  p.samples.insert(p.samples.end(), d.begin(), d.end());
  p.tod_m = d.front().dist_m;
  return p;
}

/// The flight over the geodesic distance of a plan (its first speeds): from the departure field
/// with its top of descent to solve, first_speeds_profile().
inline GeodesicFlight geodesic_flight(const RouteFlight& f, const FlightPlan& plan) {
  GeodesicFlight g;
  g.along.resize(plan.route.size());
  double d = 0.0, lat = plan.departure.lat_deg, lon = plan.departure.lon_deg;
  for (std::size_t j = 0; j < plan.route.size(); ++j) {
    double s12;
    GeographicLib::Geodesic::WGS84().Inverse(lat, lon, plan.route[j].lat_deg, plan.route[j].lon_deg, s12);
    d += s12;
    g.along[j] = d;
    lat = plan.route[j].lat_deg;
    lon = plan.route[j].lon_deg;
  }
  double s12;
  GeographicLib::Geodesic::WGS84().Inverse(lat, lon, plan.destination.lat_deg, plan.destination.lon_deg, s12);
  Intent i0 = f.intent;
  i0.distance_m = d + s12;
  i0.short_distance = ShortDistance::Throw;  // (the route's level is the plan's: predict() on a plan lowers it)
  FlightEnvironment e0 = f.env;
  e0.wind_vectors = {};
  e0.weather = nullptr;
  const auto fly = [&](double step) {
    check_flight(f.ac, i0, e0, step);
    Flight fl(f.ac, f.gl, i0, e0);
    fl.tuning.landing_aim_m = kSpeedFlightLandingAim;  // (its radii are only the first route's)
    if (!f.start && i0.tod_distance_m < 0) {
      try {
        if (std::optional<GeodesicFlight> p = first_speeds_profile(fl, step)) return std::move(*p);
      } catch (const PredictionError&) {  // (the whole flight says why, as it would without the profile)
      }
    }
    // (from an airborne state: its flight over the geodesic distance)
    Prediction p = f.start ? continue_flight(fl, *f.start, step) : predict_flight(fl, step);
    GeodesicFlight w;
    w.samples = std::move(p.samples);
    w.tod_m = landing_tod_m(p);
    return w;
  };
  GeodesicFlight w = f.with_speeds_step(fly);
  w.along = std::move(g.along);
  w.distance_m = i0.distance_m;
  return w;
}

/// The wind speed [m/s] the turn radii allow for (RouteOptions::turn_wind_mps): the option's, or
/// the largest of the vector profile plus, in a weather field, the field's largest at the waypoints
/// when the first flight passes them.
inline double turn_wind_mps(const RouteOptions& opt, const FlightEnvironment& env, const FlightPlan& plan,
                            const GeodesicFlight& first) {
  double wind = opt.turn_wind_mps >= 0 ? opt.turn_wind_mps : largest_wind_mps(env);
  if (opt.turn_wind_mps < 0 && env.weather) {
    double w = 0.0;
    for (std::size_t j = 0; j < plan.route.size(); ++j) {
      const ProfileAt p = profile_at(first.samples, first.along[j]);
      const Weather x = env.weather->at(plan.route[j].lat_deg, plan.route[j].lon_deg,
                                        pressure_altitude_m(p.h_m, env.atmosphere), env.departure_time_s + p.t_s);
      w = std::max(w, std::hypot(x.wind.east_mps, x.wind.north_mps));
    }
    wind += w;
  }
  return wind;
}

/// The largest relative change of a turn radius from route a to route b, |Δr|/max(r_a, r_b) over
/// their segments; +inf where their segments differ in number or direction of turn.
inline double radius_change(const Route& a, const Route& b) {
  const std::vector<PathSegment>&sa = a.segments(), &sb = b.segments();
  if (sa.size() != sb.size()) return HUGE_VAL;
  double worst = 0.0;
  for (std::size_t i = 0; i < sa.size(); ++i) {
    if (sa[i].turn != sb[i].turn) return HUGE_VAL;
    const double r = std::max(sa[i].radius_m, sb[i].radius_m);
    if (r > 0.0) worst = std::max(worst, std::fabs(sa[i].radius_m - sb[i].radius_m) / r);
  }
  return worst;
}

/// The route rebuilt, each time with the turn plans of the flight on the one before, until
/// `opt.iterations` routes are built in all and the last rebuilding moved no turn radius by more than
/// opt.radius_tolerance of itself, or opt.max_iterations routes are built. Each flight's top of
/// descent is solved from a guess: that of the flight before (landing_tod_m(); `tod_m` on a path of
/// `length_m` first: the flight over the geodesic distance), moved by the change of the path's length,
/// and lands within kSpeedFlightLandingAim: it gives only the next route's radii and the next guess.
inline Route iterate_route(const RouteFlight& f, const FlightPlan& plan, Route r, const RouteOptions& opt, double wind,
                           double tod_m = NAN, double length_m = NAN) {
  const int least = std::max(opt.iterations, 1), most = std::max(opt.max_iterations, least);
  Route::Settling how;
  // The last flight's top of descent on a path of length_m, moved to route x's length.
  const auto guess_on = [&](const Route& x) { return tod_m + (x.length() - length_m); };
  for (int built = 1; built < most; ++built) {
    Tuning tuning;
    tuning.tod_guess_m = guess_on(r);
    tuning.landing_aim_m = kSpeedFlightLandingAim;
    const Prediction p = f.with_speeds_step([&](double step) { return f.on(r, step, tuning); });
    tod_m = landing_tod_m(p);
    length_m = r.length();
    std::vector<double> at(plan.route.size());
    for (std::size_t j = 0; j < at.size(); ++j) at[j] = r.passage_m(static_cast<int>(j));
    Route next(plan, f.gl, turn_plans(f.c, plan, p.samples, at), wind);
    how.routes = built + 1;
    how.radius_change = radius_change(r, next);
    how.settled = how.radius_change <= opt.radius_tolerance;
    r = std::move(next);
    if (built + 1 >= least && how.settled) break;
  }
  how.speeds_tod_m = guess_on(r);
  r.set_settling(how);
  return r;
}

/// Where a profile, after distance from_m [m], first comes down to `level` [m] (linear between
/// its samples); +inf: never.
inline double distance_reaching(const Prediction& q, double from_m, double level) {
  for (std::size_t k = 1; k < q.samples.size(); ++k)
    if (q.samples[k].dist_m > from_m && q.samples[k].h_m <= level + 1e-3 && q.samples[k - 1].h_m > level + 1e-3) {
      const Sample &a = q.samples[k - 1], &b = q.samples[k];
      return a.dist_m + (a.h_m - level) / (a.h_m - b.h_m) * (b.dist_m - a.dist_m);
    }
  return HUGE_VAL;
}

/// One descent constraint: the flight on r passes s_j [m] above `level` [m]: descend to the level
/// early enough to pass the waypoint at it (Route::descend_from()). The distance the descent needs
/// from the level it leaves to the constraint's comes from the profile, where it passes the two
/// levels; then corrected by a secant on the level-off point. A level the flight does not reach
/// leaves r as it is (a miss, reported).
inline void descend_for_constraint(const RouteFlight& f, Route& r, double s_j, double level) {
  const Prediction p = f.on(r);
  if (!(profile_at(p.samples, s_j).h_m > level + 0.5 * units::ft)) return;
  const double need = distance_reaching(p, 0.0, level) - p.tod_dist_m;
  if (!std::isfinite(need)) return;  // the profile never reaches the level: a miss, reported
  // Secant on the start of the early descent x: g(x) = where the level is reached − s_j.
  double x = std::max(s_j - need, p.toc_dist_m), x_prev = NAN, g_prev = NAN;
  for (int it = 0; it < 6; ++it) {
    Route trial = r;
    trial.descend_from(x, level);
    trial.set_settling(r.settling());  // (the clearance forgets the guess: the flight before's, a guess still)
    const Prediction q = f.on(trial);
    const double g = distance_reaching(q, x - 1.0, level) - s_j;
    if (!std::isfinite(g)) break;  // not reached: the unconstrained route stays, the miss is reported
    r = trial;
    Route::Settling how = r.settling();
    how.speeds_tod_m = landing_tod_m(q);  // (the flight on the route as it now is)
    r.set_settling(how);
    if (std::fabs(g) < 10.0 || (x <= p.toc_dist_m && g > 0)) break;
    const double slope = std::isfinite(g_prev) && std::fabs(g - g_prev) > 1e-6 ? (g - g_prev) / (x - x_prev) : 1.0;
    x_prev = x;
    g_prev = g;
    x = std::max(x - g / (std::fabs(slope) > 0.2 ? slope : 1.0), p.toc_dist_m);
  }
}

/// The descent constraints of a plan (at-or-below and at, in the second half of the path), in
/// order of the waypoints, each on the route of the ones before.
inline void apply_descent_constraints(const RouteFlight& f, const FlightPlan& plan, Route& r) {
  for (std::size_t j = 0; j < plan.route.size(); ++j) {
    const Waypoint& w = plan.route[j];
    const double level = !std::isnan(w.alt_m) ? w.alt_m : w.alt_max_m;
    const double s_j = r.passage_m(static_cast<int>(j));
    if (std::isnan(level) || !(s_j >= 0.5 * r.length())) continue;
    descend_for_constraint(f, r, s_j, level);
  }
}

}  // namespace detail

/// The route of a flight plan for an aircraft, its turn radii from the predicted speeds (see the
/// file's description), for step() and Fleet::add() with a path, or for clearances.
/// @param ac the aircraft model
/// @param gl the global parameters
/// @param plan the flight plan (check_flight_plan() is called)
/// @param intent the intent of the plan (apply_flight_plan())
/// @param env the environment of the plan (apply_flight_plan())
/// @param dt the time step [s] of the predictions that give the speeds
/// @param opt iterations and the descent constraints
/// @return the route
/// @throws FlightPlanError for a plan that cannot be flown
/// @throws PredictionError when no complete profile exists
inline Route build_route(const AircraftModel& ac, const Globals& gl, const FlightPlan& plan, const Intent& intent,
                         const FlightEnvironment& env, double dt = 1.0, const RouteOptions& opt = {}) {
  check_flight_plan(plan, ac, gl);
  const detail::RouteFlight f(ac, gl, intent, env, dt, opt.start, opt.speeds_dt_s);
  const detail::GeodesicFlight first = detail::geodesic_flight(f, plan);
  std::vector<TurnPlan> turns = detail::turn_plans(f.c, plan, first.samples, first.along);
  const double wind = detail::turn_wind_mps(opt, env, plan, first);
  Route r = detail::iterate_route(f, plan, Route(plan, gl, turns, wind), opt, wind, first.tod_m, first.distance_m);
  if (opt.descent_constraints) detail::apply_descent_constraints(f, plan, r);
  return r;
}

namespace detail {

/// predict() on a flight plan at the plan's levels (DistanceTooShortError where they do not fit).
inline Prediction predict_plan(const AircraftModel& ac, const Globals& gl, const FlightPlan& plan, const Intent& intent,
                               const FlightEnvironment& env, double dt, const RouteOptions& opt) {
  Intent in;
  FlightEnvironment en;
  apply_flight_plan(plan, intent, env, in, en);
  const Route r = build_route(ac, gl, plan, in, en, dt, opt);
  Prediction pr = detail::predict_on_route(ac, gl, r, in, en, dt);
  detail::check_constraints(r, pr);
  detail::keep_samples(in, pr);
  return pr;
}

/// A plan at a lower cruise level `h_m`: its level, and its steps above it, at `h_m`.
inline FlightPlan plan_at_level(FlightPlan p, double h_m) {
  p.cruise_h_m = h_m;
  for (Waypoint& w : p.route)
    if (w.cruise_h_m > h_m) w.cruise_h_m = h_m;
  return p;
}

/// The flight level that fits a plan over its geodesic length, from the departure field in still air
/// (level_fit.hpp: one climb and descent per level tried): the first guess of the route's level.
inline int plan_level_guess(const AircraftModel& ac, const Globals& gl, const FlightPlan& plan, const Intent& intent,
                            const FlightEnvironment& env, double dt) {
  Intent in;
  FlightEnvironment en;
  apply_flight_plan(plan, intent, env, in, en);
  const GeographicLib::Geodesic& g = GeographicLib::Geodesic::WGS84();
  double d = 0.0, lat = plan.departure.lat_deg, lon = plan.departure.lon_deg, s12;
  for (const Waypoint& w : plan.route) {
    g.Inverse(lat, lon, w.lat_deg, w.lon_deg, s12);
    d += s12, lat = w.lat_deg, lon = w.lon_deg;
  }
  g.Inverse(lat, lon, plan.destination.lat_deg, plan.destination.lon_deg, s12);
  in.distance_m = d + s12;
  en.wind_vectors = {};
  en.weather = nullptr;
  try {
    return static_cast<int>(std::lround(fl_of(badatp::predict(ac, gl, in, en, dt).cruise_h_m)));
  } catch (const PredictionError&) {
    return lowest_fl(en);
  }
}

/// The plan's prediction at flight level `fl` with ShortDistance::Throw into `out`; the
/// DistanceTooShortError when it does not fit.
inline std::optional<DistanceTooShortError> plan_fits(const AircraftModel& ac, const Globals& gl,
                                                      const FlightPlan& plan, Intent intent,
                                                      const FlightEnvironment& env, double dt, const RouteOptions& opt,
                                                      int fl, Prediction& out) {
  intent.short_distance = ShortDistance::Throw;
  try {
    out = predict_plan(ac, gl, plan_at_level(plan, units::fl_to_m(fl)), intent, env, dt, opt);
    return std::nullopt;
  } catch (const DistanceTooShortError& e) {
    return e;
  }
}

/// predict() on a flight plan too short for its level (`too_short`: its error): the plan flown at the
/// highest whole flight level that fits (from the first at least 1,000 ft above the higher field,
/// lowest_fl()), each level tried a whole prediction on the plan's route at it. From the guess of
/// plan_level_guess(), steps doubling away from it up to a level that does not fit (or down to one
/// that does), then a bisection. Flagged as over a distance (mark_level_lowered()).
inline Prediction predict_plan_at_fitting_level(const AircraftModel& ac, const Globals& gl, const FlightPlan& plan,
                                                const Intent& intent, const FlightEnvironment& env, double dt,
                                                const RouteOptions& opt, const DistanceTooShortError& too_short) {
  FlightEnvironment en = env;
  en.h_departure_m = plan.departure.elevation_m;
  en.h_destination_m = plan.destination.elevation_m;
  const int lo = lowest_fl(en), hi = whole_fl_below(plan.cruise_h_m);
  if (lo > hi) throw too_short;
  int fit = lo - 1, fail = hi + 1, step = 1;  // a level known to fit (lo - 1: none yet), the lowest known not to
  bool fail_probed = false;
  int probe = std::clamp(plan_level_guess(ac, gl, plan, intent, env, dt), lo, hi);
  Prediction best, q;
  for (;;) {
    const std::optional<DistanceTooShortError> e = plan_fits(ac, gl, plan, intent, env, dt, opt, probe, q);
    if (!e) fit = probe, best = std::move(q);
    else fail = probe, fail_probed = true;
    if (e && probe == lo)
      throw DistanceTooShortError(std::string(e->what()) + " (no cruise level from " + fl_text(units::fl_to_m(lo)) +
                                      " to " + fl_text(plan.cruise_h_m) + " fits)",
                                  e->level_h_m, e->need_m, e->given_m);
    if (fit >= lo && fail - fit <= 1) break;
    if (fit < lo) probe = std::max(lo, fail - step), step *= 2;  // down from the guess to a level that fits
    else if (!fail_probed) probe = std::min(fail - 1, fit + step), step *= 2;  // up from it to one that does not
    else probe = fit + (fail - fit) / 2;
  }
  mark_level_lowered(best, plan.cruise_h_m, too_short);
  return best;
}

}  // namespace detail

/// Predict a whole flight on a flight plan's route: the route built (build_route()), the profile
/// from the departure field along the path to the destination field, the top of descent solved on
/// the flown path so that the landing is within 0.1 NM of the destination, the waypoints passed,
/// the holdings (time, fuel, distance) and the constraints missed (Prediction::misses).
/// @param ac the aircraft model
/// @param gl the global parameters
/// @param plan the flight plan
/// @param intent speed overrides, power, and what the plan does not give (apply_flight_plan())
/// @param env atmosphere model and winds (the plan's ΔT, fields and uniform wind are applied on it)
/// @param dt the time step [s], > 0 and finite
/// @param opt iterations and the descent constraints
/// @return the prediction (samples with position, track, heading, bank and next waypoint)
/// @throws FlightPlanError for a plan that cannot be flown (names the field)
/// @throws std::invalid_argument for inputs outside their domain (check_flight())
/// @throws PredictionError when no complete profile exists
inline Prediction predict(const AircraftModel& ac, const Globals& gl, const FlightPlan& plan, const Intent& intent = {},
                          const FlightEnvironment& env = {}, double dt = 1.0, const RouteOptions& opt = {}) {
  if (intent.short_distance == ShortDistance::Throw || opt.start || intent.tod_distance_m >= 0)
    return detail::predict_plan(ac, gl, plan, intent, env, dt, opt);
  try {
    return detail::predict_plan(ac, gl, plan, intent, env, dt, opt);
  } catch (const DistanceTooShortError& e) {
    return detail::predict_plan_at_fitting_level(ac, gl, plan, intent, env, dt, opt, e);
  }
}

/// Predict a whole flight on a route already built (build_route(), perhaps after clearances): the
/// profile along its path with the top of descent solved on it, the passages, holdings and
/// constraints missed. The intent and environment are those of the plan (apply_flight_plan()).
/// @param ac the aircraft model
/// @param gl the global parameters
/// @param route the route
/// @param intent the intent (its distance is the path's length)
/// @param env the environment
/// @param dt the time step [s], > 0 and finite
/// @return the prediction
/// @throws std::invalid_argument for inputs outside their domain (check_flight())
/// @throws PredictionError when no complete profile exists
inline Prediction predict(const AircraftModel& ac, const Globals& gl, const Route& route, const Intent& intent,
                          const FlightEnvironment& env, double dt = 1.0) {
  Prediction pr = detail::predict_on_route(ac, gl, route, intent, env, dt);
  detail::check_constraints(route, pr);
  detail::keep_samples(intent, pr);
  return pr;
}

/// Predict a flight set up by setup_flight(): on its plan's route (predict() on a flight plan) or
/// over its distance (predict() of trajectory.hpp).
/// @param ac the aircraft model
/// @param gl the global parameters
/// @param setup the flight (setup_flight())
/// @param dt the time step [s], > 0 and finite
/// @param opt on a route: iterations and the descent constraints
/// @return the prediction
/// @throws FlightPlanError for a plan that cannot be flown (names the field)
/// @throws std::invalid_argument for inputs outside their domain (check_flight())
/// @throws PredictionError when no complete profile exists
inline Prediction predict(const AircraftModel& ac, const Globals& gl, const FlightSetup& setup, double dt = 1.0,
                          const RouteOptions& opt = {}) {
  if (setup.plan) return predict(ac, gl, *setup.plan, setup.intent, setup.env, dt, opt);
  return predict(ac, gl, setup.intent, setup.env, dt);
}

/// The index of the waypoint an aircraft at a position flies to next on a plan's route: the end of
/// the leg (departure → first waypoint, …, last waypoint → destination) whose detour through the
/// position is the shortest (on WGS84 geodesics); the route's size means the destination.
/// @param plan the flight plan
/// @param lat_deg latitude of the position [deg]
/// @param lon_deg longitude of the position [deg]
/// @return the index of the next waypoint, plan.route.size() for the destination
inline std::size_t next_waypoint(const FlightPlan& plan, double lat_deg, double lon_deg) {
  const GeographicLib::Geodesic& g = GeographicLib::Geodesic::WGS84();
  auto dist = [&](double la1, double lo1, double la2, double lo2) {
    double s12;
    g.Inverse(la1, lo1, la2, lo2, s12);
    return s12;
  };
  std::size_t best = plan.route.size();
  double best_detour = HUGE_VAL, la = plan.departure.lat_deg, lo = plan.departure.lon_deg;
  for (std::size_t k = 0; k <= plan.route.size(); ++k) {
    const bool last = k == plan.route.size();
    const double la2 = last ? plan.destination.lat_deg : plan.route[k].lat_deg;
    const double lo2 = last ? plan.destination.lon_deg : plan.route[k].lon_deg;
    const double detour = dist(la, lo, lat_deg, lon_deg) + dist(lat_deg, lon_deg, la2, lo2) - dist(la, lo, la2, lo2);
    if (detour < best_detour) best_detour = detour, best = k;
    la = la2, lo = lo2;
  }
  return best;
}

/// What remains of a flight plan from a position: the position as the departure (at the plan's
/// departure elevation, which the climb's configuration thresholds read), the waypoints from the
/// next one on (next_waypoint()), the destination; the plan's aircraft, mass, level, ΔT and wind.
/// @param plan the flight plan
/// @param lat_deg latitude of the position [deg]
/// @param lon_deg longitude of the position [deg]
/// @return the remaining plan
inline FlightPlan remaining_plan(const FlightPlan& plan, double lat_deg, double lon_deg) {
  FlightPlan r = plan;
  const std::size_t next = next_waypoint(plan, lat_deg, lon_deg);
  r.route.assign(plan.route.begin() + static_cast<std::ptrdiff_t>(next), plan.route.end());
  r.departure = Airfield{"(position)", lat_deg, lon_deg, plan.departure.elevation_m};
  return r;
}

/// A flight from an observed airborne state, ready to be flown by step() or a Fleet: its set-up (the
/// intent and environment the stepping references), its route on a flight plan (what remains of it
/// from the observed position), the state (airborne_state() at distance 0, located on the route)
/// with the top of descent of its prediction, and that prediction.
struct AirborneFlight {
  FlightSetup setup;           ///< intent, environment and (on a plan) the remaining plan
  std::optional<Route> route;  ///< on a plan: the route of the remaining plan, its speeds from the state
  State state;                 ///< the observed state in its phase, tod_m the prediction's top of descent
  Prediction prediction;       ///< the prediction from the state (to the options' horizon)
};

namespace detail {

/// The top of descent [m] an airborne flight's state steps with: the intent's, else its prediction's;
/// where a horizon may have cut that prediction before it, the one of a prediction to the landing.
inline double airborne_tod(const AircraftModel& ac, const Globals& gl, const AirborneFlight& a, bool destination,
                           const FromStateOptions& r, double dt) {
  const FlightSetup& s = a.setup;
  if (s.intent.tod_distance_m >= 0) return s.intent.tod_distance_m;
  if (!destination || !std::isfinite(r.horizon_s)) return a.prediction.tod_dist_m;
  if (a.route) return predict_on_route(ac, gl, *a.route, s.intent, s.env, dt, &a.state).tod_dist_m;
  Flight f(ac, gl, s.intent, s.env);
  return continue_flight(f, a.state, dt).tod_dist_m;
}

/// airborne_flight() of one attempt (FromStateAttempt) of a request whose plan is the remaining one;
/// `phase` receives the observed state's phase before the flight (which may throw) is flown.
inline AirborneFlight airborne_flight_of(const AircraftModel& ac, const Globals& gl, const ObservedState& x,
                                         const FlightRequest& q, double dt, const FromStateOptions& r,
                                         RouteOptions opt, FromStateAttempt how, Phase& phase) {
  AirborneFlight a;
  bool destination = true;
  a.setup = detail::observed_setup(ac, x, q, r, destination);
  const FlightSetup& s = a.setup;
  check_observed_state(ac, gl, x, s, r);
  a.state = airborne_state(ac, gl, x, s, destination, r);
  if (how == FromStateAttempt::AsObserved) phase = a.state.phase;
  apply_attempt(ac, gl, s, how, a.state);
  if (!s.plan) {
    check_flight(ac, s.intent, s.env, dt);
    detail::Flight f(ac, gl, s.intent, s.env);
    if (destination && std::isfinite(r.horizon_s)) check_level_fits(f, a.state, dt);  // (as without a horizon)
    a.prediction = detail::continue_flight(f, a.state, dt, x.t_s + r.horizon_s);
  } else {
    opt.start = &a.state;
    a.route.emplace(build_route(ac, gl, *s.plan, s.intent, s.env, dt, opt));
    a.prediction = detail::predict_on_route(ac, gl, *a.route, s.intent, s.env, dt, &a.state, x.t_s + r.horizon_s);
    detail::check_constraints(*a.route, a.prediction);
    detail::keep_samples(s.intent, a.prediction);
    detail::Flight f(ac, gl, s.intent, s.env, &*a.route);
    detail::locate(f, a.state);
  }
  if (a.state.tod_m != 0.0) a.state.tod_m = airborne_tod(ac, gl, a, destination, r, dt);
  return a;
}

}  // namespace detail

/// A flight from an observed state (see AirborneFlight): over a distance (or open-ended) as
/// predict_from_state(), on a flight plan joined at its next waypoint from the observed position
/// (remaining_plan()) with the route built from flights from the state.
/// @param ac the aircraft model
/// @param gl the global parameters
/// @param x the observation (its latitude and longitude are needed with a plan)
/// @param rq what remains of the intent (the plan or the remaining distance, the cleared level as cruise_fl, …)
/// @param dt the time step [s], > 0 and finite
/// @param r the phase rules and the horizon
/// @param opt the route's options (its start is the observed state)
/// @return the set-up, route, state and prediction
/// @throws FlightSetupError for a request or a state that cannot be flown (names the field)
/// @throws FlightPlanError for a plan the aircraft cannot fly
/// @throws PredictionError when no profile exists (a remaining distance too short: see ShortDistance)
inline AirborneFlight airborne_flight(const AircraftModel& ac, const Globals& gl, const ObservedState& x,
                                      const FlightRequest& rq, double dt = 1.0, const FromStateOptions& r = {},
                                      RouteOptions opt = {}) {
  if (rq.plan && (!(std::fabs(x.lat_deg) <= 90.0) || !std::isfinite(x.lon_deg)))
    throw FlightSetupError("lat_deg", "lat_deg, lon_deg: a flight plan is joined from the observed position: give it");
  const std::optional<FlightPlan> rest =
      rq.plan ? std::optional<FlightPlan>(remaining_plan(*rq.plan, x.lat_deg, x.lon_deg)) : std::nullopt;
  auto fly = [&](const FlightRequest& attempt, detail::FromStateAttempt how, Phase& phase) {
    FlightRequest q = detail::attempt_request(attempt, x, how);
    if (rest) q.plan = &*rest;
    return detail::airborne_flight_of(ac, gl, x, q, dt, r, opt, how, phase);
  };
  return detail::with_short_distance(x, rq, r, fly, [](AirborneFlight& a) -> Prediction& { return a.prediction; });
}

/// Predict a flight from an observed airborne state (from_state.hpp) on what remains of a flight
/// plan's route: the plan joined at its next waypoint from the observed position (remaining_plan()),
/// the route built with the speeds of flights from the state, the profile from the state along it
/// to the rules' horizon or to the landing (the top of descent solved on the path), the waypoints
/// passed, holdings and constraints missed up to there. Without a plan: predict_from_state().
/// @param ac the aircraft model
/// @param gl the global parameters
/// @param x the observation (its latitude and longitude are needed with a plan)
/// @param rq what remains of the intent (the plan, its level or the cleared level as cruise_fl, …)
/// @param dt the time step [s], > 0 and finite
/// @param r the phase rules and the horizon
/// @param opt the route's options (its start is the observed state)
/// @return the prediction from the state
/// @throws FlightSetupError for a request or a state that cannot be flown (names the field)
/// @throws FlightPlanError for a plan the aircraft cannot fly
/// @throws PredictionError when no profile exists (a remaining distance too short: see ShortDistance)
inline Prediction predict_from_state_on_route(const AircraftModel& ac, const Globals& gl, const ObservedState& x,
                                              const FlightRequest& rq, double dt = 1.0, const FromStateOptions& r = {},
                                              RouteOptions opt = {}) {
  if (!rq.plan) return predict_from_state(ac, gl, x, rq, dt, r);
  return airborne_flight(ac, gl, x, rq, dt, r, opt).prediction;
}

}  // namespace badatp
