// Internal: a leg too short for its cruise level (ShortDistance::Adapt of Intent). predict() from the
// departure field throws DistanceTooShortError when the descent from the top of climb lands beyond
// the destination (solve_top_of_descent()); here the flight is flown instead at the highest whole flight
// level (100 ft steps) not above the level it climbed to whose climb and immediate descent land at or
// before the destination (the lowest level: within kLandingTol), with the top of descent solved there as usual.
//
// BADA 3.7 leaves the choice of the cruise level to the user (section 4 gives the speed schedules of
// the phases, not the level). The lowest level tried is the first flight level at least 1,000 ft above
// the higher field: at 1,000 ft the descent has left the lowest band of its schedule (0-999 ft above the
// field, 4.3) and a cruise there is still a level flight of the cruise schedule (4.2); below it a
// "cruise" would be a pattern at the field, not a level of the route.
#pragma once

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "badatp/flight/detail/prediction.hpp"
#include "badatp/model/envelope.hpp"

namespace badatp::detail {

/// The lowest cruise level tried above the higher of the two fields [ft].
inline constexpr double kLowestLevelAboveFieldFt = 1000.0;

/// A climb from the departure field to a level and the descent from its top of climb at once.
struct LevelTrial {
  double miss_m;  ///< landing distance − intended distance [m] (≤ 0: the level fits; the lowest, ≤ kLandingTol)
  State toc;      ///< the top of climb (the level reached)
};

/// The climb from `start` to `h_m` (< 0: the highest reachable) under the context's intent and the
/// descent from its top of climb at once, without samples (as check_level_fits() of prediction.hpp).
inline LevelTrial immediate_descent(const Context& c, const State& start, double h_m, double dt) {
  Intent in = *c.intent;
  in.cruise_h_m = h_m;
  Flight g(*c.ac, *c.gl, in, *c.env);
  State s = start;
  fly(g, s, dt, Phase::Cruise, nullptr);
  CruiseTrack level(g, s, in.distance_m, dt);  // (the descent from the level-off: none of it is flown)
  DescentTrials trials(g, level, dt);
  return {trials.land(s.dist_m, nullptr).dist_m - in.distance_m, s};
}

/// The flight level [FL] of an altitude, as a real number.
inline double fl_of(double h_m) noexcept { return units::m_to_ft(h_m) / 100.0; }

/// The highest whole flight level strictly below an altitude reached (a level reached within 1 ft of
/// a whole FL is that FL).
inline int whole_fl_below(double h_m) noexcept {
  const double fl = fl_of(h_m), r = std::round(fl);
  return std::fabs(fl - r) < 0.01 ? static_cast<int>(r) - 1 : static_cast<int>(std::floor(fl));
}

/// The highest flight level in [lo, hi) that fits, `lo` fitting with miss m_lo [m] and the level
/// x_hi [FL] (≥ hi − 1) not fitting with miss m_hi. A level above `lo` fits when its immediate
/// descent lands at or before the destination, so that the top of descent is then solved to the
/// metre (kLandingAim) rather than flown from the top of climb up to kLandingTol beyond. The landing
/// distance of "climb to h, descend at once" grows with h: the probe is where the secant through the
/// last two levels tried reaches the destination (rounded down, inside the bracket), a bisection once
/// the bracket has not halved six times in a row; each probe one climb and one descent.
inline int highest_fitting_fl(const Context& c, const State& start, double dt, int lo, double m_lo, int hi, double x_hi,
                              double m_hi) {
  double x0 = x_hi, f0 = m_hi, x1 = lo, f1 = m_lo;  // the last two levels tried
  int slow = 0;
  while (hi - lo > 1) {
    int probe = lo + (hi - lo) / 2;
    if (slow < 6 && f1 != f0)
      probe = static_cast<int>(std::floor(std::clamp(x1 - f1 * (x1 - x0) / (f1 - f0), lo + 1.0, hi - 1.0)));
    const int before = hi - lo;
    const double f = immediate_descent(c, start, units::fl_to_m(probe), dt).miss_m;
    (f <= 0.0 ? lo : hi) = probe;
    x0 = x1, f0 = f1, x1 = probe, f1 = f;
    slow = 2 * (hi - lo) > before ? slow + 1 : 0;
  }
  return lo;
}

/// The first whole flight level at least kLowestLevelAboveFieldFt above the higher field.
inline int lowest_fl(const FlightEnvironment& env) noexcept {
  const double field_ft = units::m_to_ft(std::max(env.h_departure_m, env.h_destination_m));
  return static_cast<int>(std::ceil((field_ft + kLowestLevelAboveFieldFt) / 100.0 - 1e-9));
}

/// The note of a lowered level: from the requested level (`requested_m` < 0: none, the highest
/// reachable, `too_short`'s level) to the one flown, and why (the numbers of `too_short`).
inline std::string level_lowered_note(double requested_m, double flown_m, const DistanceTooShortError& too_short) {
  const auto nm = [](double m) { return number_text(std::round(m / units::nm * 10.0) / 10.0); };
  const std::string top = fl_text(too_short.level_h_m);
  const std::string from = requested_m >= 0 ? fl_text(requested_m) : "the highest reachable, " + top;
  const std::string why =
      std::isfinite(too_short.need_m)
          ? "the leg of " + nm(too_short.given_m) + " NM is too short for the climb to " + top + " and the descent (" +
                nm(too_short.need_m) + " NM needed)"
          : std::string(too_short.what());
  return "cruise level lowered from " + from + " to " + fl_text(flown_m) + ": " + why;
}

/// Flag a prediction flown at a lowered level: every sample, level_lowered, requested_cruise_h_m
/// (`requested_m` < 0: the level of `too_short`) and the note (first).
inline void mark_level_lowered(Prediction& pr, double requested_m, const DistanceTooShortError& too_short) {
  for (Sample& x : pr.samples) x.flags |= kFlagLevelLoweredForDistance;
  pr.level_lowered = true;
  pr.requested_cruise_h_m = requested_m >= 0 ? requested_m : too_short.level_h_m;
  pr.note = level_lowered_note(requested_m, pr.cruise_h_m, too_short) + (pr.note.empty() ? "" : "; " + pr.note);
}

/// The highest whole flight level at which the flight of a context from the departure field state
/// `start` fits (see the file's comment). `too_short`: the error of the flight at the intent's level,
/// thrown again when no lower level is left to try; a DistanceTooShortError naming the lowest level
/// when even that does not fit.
inline int fitting_fl(const Context& c, const State& start, double dt, const DistanceTooShortError& too_short) {
  const Intent& in = *c.intent;
  LevelTrial top{too_short.need_m - too_short.given_m, start};  // (the flight that threw: its numbers)
  top.toc.h_m = too_short.level_h_m;
  if (!std::isfinite(top.miss_m) || !std::isfinite(top.toc.h_m)) top = immediate_descent(c, start, in.cruise_h_m, dt);
  const int lo = lowest_fl(*c.env), hi = whole_fl_below(top.toc.h_m);
  if (!(top.miss_m > kLandingTol) || lo > hi) throw too_short;  // (nothing lower to try)
  const LevelTrial low = immediate_descent(c, start, units::fl_to_m(lo), dt);
  if (low.miss_m > kLandingTol) {
    const DistanceTooShortError e = distance_too_short(low.toc, low.miss_m, in.distance_m);
    throw DistanceTooShortError(std::string(e.what()) + " (no cruise level from " + fl_text(low.toc.h_m) + " to " +
                                    fl_text(top.toc.h_m) + " fits)",
                                e.level_h_m, e.need_m, e.given_m);
  }
  return highest_fitting_fl(c, start, dt, lo, low.miss_m, hi + 1, fl_of(top.toc.h_m), top.miss_m);
}

/// The flight of a context from the departure field state `start` at the highest flight level that
/// fits (fitting_fl()), flagged (mark_level_lowered()).
inline Prediction fly_at_fitting_level(const Context& c, const State& start, double dt,
                                       const DistanceTooShortError& too_short) {
  Intent at = *c.intent;
  at.cruise_h_m = units::fl_to_m(fitting_fl(c, start, dt, too_short));
  Flight g(*c.ac, *c.gl, at, *c.env);
  Prediction pr = continue_flight(g, start, dt);
  mark_level_lowered(pr, c.intent->cruise_h_m, too_short);
  return pr;
}

/// A whole flight over a distance from the departure field (predict() of trajectory.hpp): as
/// predict_flight(), and a distance too short for the intent's level flown at the highest level that
/// fits (fly_at_fitting_level()) unless the intent asks for ShortDistance::Throw. (On a path the levels
/// are the route's: predict() on a flight plan lowers the plan's level, route_prediction.hpp.)
inline Prediction predict_flight_fitting(Flight& f, double dt) {
  const Context& c = f.c;
  if (c.path || c.intent->short_distance == ShortDistance::Throw || c.intent->tod_distance_m >= 0)
    return predict_flight(f, dt);
  try {
    return predict_flight(f, dt);
  } catch (const DistanceTooShortError& e) {
    State s = initial_state_of(f);
    return fly_at_fitting_level(c, s, dt, e);
  }
}

}  // namespace badatp::detail
