// Internal: the steps of predict() (trajectory.hpp): fly the climb, integrate the cruise once,
// solve the top of descent by trial descents, add up the phases.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "badatp/flight/detail/stepper.hpp"

namespace badatp::detail {

/// Bound on the time a phase may take [s] (a phase that does not end is an error, not a hang).
inline constexpr double kMaxPhaseTime = 24.0 * 3600.0;
/// Required distance between the landing point and the destination [m].
inline constexpr double kLandingTol = 0.1 * units::nm;

inline std::string fl_text(double h_m) {
  return "FL" + std::to_string(static_cast<int>(std::lround(units::m_to_ft(h_m) / 100.0)));
}

/// Throw PredictionError when a state has left its weather field (kFlagOutsideWeather): the point
/// (time, position, altitude) and the field's extent, rather than a flight through held values.
inline void check_weather(const Context& c, const State& s) {
  if (!(s.flags & kFlagOutsideWeather) || !c.weather) return;
  char buf[160];
  std::snprintf(buf, sizeof buf, "%.4f°%c %.4f°%c", std::fabs(s.lat_deg), s.lat_deg < 0 ? 'S' : 'N', std::fabs(s.lon_deg),
                s.lon_deg < 0 ? 'W' : 'E');
  char t[32];
  std::snprintf(t, sizeof t, "%.1f", s.t_s);
  throw PredictionError("the weather field does not cover the flight at t = " + std::string(t) + " s (" +
                        iso8601_utc(c.env->departure_time_s + s.t_s) + "), " + buf + ", " + fl_text(s.h_m) +
                        ": the field covers " + c.weather->extent());
}

/// Fly from `s` on the fixed step grid until its phase becomes `until` (or landed), or its time
/// reaches `t_stop` (the horizon of a prediction: the last step is cut there), recording a sample per
/// step and one exactly at each phase change when `out` is given. Throws PredictionError when the
/// phase does not end within kMaxPhaseTime, the state stops being finite, or the fuel burnt takes the
/// mass below the OPF's m_min.
inline void fly(Flight& f, State& s, double dt, Phase until, std::vector<Sample>* out, double t_stop = HUGE_VAL) {
  const Context& c = f.c;
  const double t_end = s.t_s + kMaxPhaseTime;
  const double m_min = c.k.m_min_kg;
  double left = dt;
  while (s.phase != until && s.phase != Phase::Landed && s.t_s < t_stop - 1e-9 * dt) {
    const Phase before = s.phase;
    const double done = advance(f, s, std::min(left, t_stop - s.t_s), true);
    left -= done;
    if (out) out->push_back(sample(f, s));
    // A full step advanced, or (on a route) a step that stopped at a new path segment with nothing done.
    if (!(left > 1e-9 * dt) || (s.phase == before && (!c.path || !(done > 0.0)))) left = dt;
    if (!(s.t_s < t_end) || !std::isfinite(s.h_m) || !std::isfinite(s.dist_m) || !std::isfinite(s.vtas))
      throw PredictionError("the profile did not converge: the " + std::string(to_string(before)) + " did not end within " +
                            std::to_string(static_cast<int>(kMaxPhaseTime / 3600)) + " h");
    if (s.mass_kg < m_min)
      throw PredictionError("fuel exhausted: the mass fell below m_min = " + std::to_string(static_cast<int>(m_min)) +
                            " kg of the OPF in the " + std::string(to_string(before)));
    if (out) check_weather(c, s);  // (a trial descent, out == nullptr, may leave the field; the flight flown may not)
  }
}

/// The take-off needs a rate of climb at the departure field of at least the residual of 3.5 (the
/// climb ends where the rate of climb falls below it, so below it there is no climb to fly).
inline void check_takeoff(Flight& f, const State& s) {
  const double roc = evaluate(f, s, mode_of(f, s)).v.f.rocd_mps;
  if (!(roc >= kResidualRocMps))
    throw PredictionError("cannot take off: rate of climb at the departure field " +
                          std::to_string(static_cast<int>(std::lround(units::mps_to_fpm(roc)))) +
                          " fpm, below the residual 300 fpm of 3.5");
}

/// The cruise from the top of climb to the destination distance, flown once on the fixed step grid
/// (one state per step, the top of climb first). It stops early where the mass falls below m_min
/// (a top of descent beyond that point then fails in fly() with the reason). On a route, `between`
/// receives the states inside the steps where a path segment or a phase changes (for the samples).
inline std::vector<State> cruise_track(Flight& f, const State& toc, double distance_m, double dt,
                                       std::vector<State>* between = nullptr, double t_stop = HUGE_VAL) {
  const Context& c = f.c;
  std::vector<State> track{toc};
  State q = toc;
  const double t_end = q.t_s + kMaxPhaseTime;
  while (q.dist_m < distance_m && q.t_s < t_stop) {
    const double d0 = q.dist_m;
    if (between && c.path) {  // the states at the path's segment changes and phase changes inside the step
      double left = dt;
      for (int k = 0; k < 64 && left > 1e-9 * dt; ++k) {
        const double done = advance(f, q, left, true);
        left -= done;
        if (left > 1e-9 * dt) between->push_back(q);
        if (!(done > 0.0) && q.phase == Phase::Landed) break;
      }
    } else {
      advance(f, q, dt, false);
    }
    track.push_back(q);
    if (!(q.dist_m > d0))
      throw PredictionError("no progress in cruise at " + fl_text(q.h_m) + ": the headwind is not below the true airspeed");
    if (!(q.t_s < t_end)) throw PredictionError("the cruise did not end within 24 h");
    check_weather(c, q);
    if (q.mass_kg < c.k.m_min_kg) break;
  }
  return track;
}

/// Trial descents from a cruise track: the states before a top of descent are the same whatever
/// the top of descent, so each trial restarts from the last cruise state before it and costs one
/// descent.
class DescentTrials {
 public:
  DescentTrials(Flight& f, const std::vector<State>& cruise, double dt, const std::vector<State>* between = nullptr)
      : f_(f), cruise_(cruise), between_(between), dt_(dt) {}

  /// The landing state for a top of descent at `tod_m` (or the state at `t_stop`, a prediction's
  /// horizon, when it comes first); with `out`, the cruise samples up to it and the descent's are
  /// appended.
  State land(double tod_m, std::vector<Sample>* out, double t_stop = HUGE_VAL) {
    std::size_t k = last_before(tod_m);
    while (k > 0 && cruise_[k].t_s > t_stop) --k;  // the horizon inside the cruise: flown again from before it
    State q = cruise_[k];
    q.tod_m = tod_m;
    if (out) {
      std::size_t b = 0;
      for (std::size_t i = 1; i <= k; ++i) {
        for (; between_ && b < between_->size() && (*between_)[b].t_s < cruise_[i].t_s; ++b)
          out->push_back(sample(f_, (*between_)[b]));
        out->push_back(sample(f_, cruise_[i]));
      }
    }
    if (tod_m <= toc().dist_m) {  // descent from the top of climb: the TOD is the TOC, a sample of its own
      q.phase = Phase::Descent;
      if (out) out->push_back(sample(f_, q));
    }
    fly(f_, q, dt_, Phase::Landed, out, t_stop);
    return q;
  }
  const State& toc() const noexcept { return cruise_.front(); }

 private:
  std::size_t last_before(double tod_m) const {  // last cruise state strictly before the TOD
    const auto it = std::lower_bound(cruise_.begin(), cruise_.end(), tod_m,
                                     [](const State& a, double d) { return a.dist_m < d; });
    return it == cruise_.begin() ? 0 : static_cast<std::size_t>(it - cruise_.begin()) - 1;
  }
  Flight& f_;
  const std::vector<State>& cruise_;
  const std::vector<State>* between_;
  double dt_;
};

/// The DistanceTooShortError of a profile whose descent from its top of climb `toc` (or level-off)
/// lands `miss_m` beyond `distance_m`.
inline DistanceTooShortError distance_too_short(const State& toc, double miss_m, double distance_m) {
  return DistanceTooShortError("distance too short: the climb to " + fl_text(toc.h_m) + " and the descent need " +
                                   std::to_string(static_cast<int>((miss_m + distance_m) / units::nm)) +
                                   " NM, more than the " + std::to_string(static_cast<int>(distance_m / units::nm)) +
                                   " NM given",
                               toc.h_m, miss_m + distance_m, distance_m);
}

/// Throw the DistanceTooShortError that solve_top_of_descent() would throw for a state on its way to
/// a level (a climb, or a descent to a level), known before a horizon cuts that part: the state flown
/// to the level without samples, then one trial descent from there. Nothing for other states or a
/// given top of descent.
inline void check_level_fits(Flight& f, State s, double dt) {
  const Context& c = f.c;
  if (c.intent->tod_distance_m >= 0) return;
  if (!(s.phase == Phase::Climb || (s.phase == Phase::Descent && s.dist_m < s.tod_m))) return;
  fly(f, s, dt, Phase::Cruise, nullptr);
  if (s.phase != Phase::Cruise) return;
  const std::vector<State> level{s};
  DescentTrials trials(f, level, dt);
  const double miss = trials.land(s.dist_m, nullptr).dist_m - c.intent->distance_m;
  if (miss > kLandingTol) throw distance_too_short(s, miss, c.intent->distance_m);
}

/// The top of descent [m] that lands within kLandingTol/2 of `distance_m`, by a secant iteration
/// on the landing distance (which grows with the TOD almost one for one; it is smooth up to
/// metre-level jitter from the located switches): at most 12 trial descents after the first two.
inline double solve_top_of_descent(DescentTrials& trials, double distance_m, double h_dest_m) {
  const State& toc = trials.toc();
  auto miss = [&](double tod) { return trials.land(tod, nullptr).dist_m - distance_m; };
  // First guess: 3 NM per 1,000 ft to lose.
  double t0 = std::max(distance_m - 3.0 * units::m_to_ft(toc.h_m - h_dest_m) / 1000.0 * units::nm, toc.dist_m);
  double f0 = miss(t0);
  if (t0 <= toc.dist_m && f0 > kLandingTol) throw distance_too_short(toc, f0, distance_m);
  double t1 = std::max(toc.dist_m, t0 - f0);
  double f1 = miss(t1);
  for (int it = 0; it < 12 && std::fabs(f1) > 0.5 * kLandingTol; ++it) {
    const double slope = (t1 != t0 && f1 != f0) ? (f1 - f0) / (t1 - t0) : 1.0;
    const double t2 = std::max(toc.dist_m, t1 - f1 / (std::fabs(slope) > 0.2 ? slope : 1.0));
    t0 = t1;
    f0 = f1;
    t1 = t2;
    f1 = miss(t1);
    if (t1 <= toc.dist_m && f1 > kLandingTol)
      throw DistanceTooShortError("distance too short: climb and descent alone need " +
                            std::to_string(static_cast<int>((f1 + distance_m) / units::nm)) + " NM");
  }
  return t1;
}

/// The phase totals, the top of descent and the notes of a prediction from its samples, its start
/// (the take-off, or an observed state), the top of climb and the landing state.
inline void add_up(Prediction& pr, const State& start, const State& toc, const State& fin, double distance_m,
                   double tod_m) {
  pr.landing_error_m = fin.dist_m - distance_m;
  pr.climb = PhaseTotals{toc.t_s - start.t_s, toc.dist_m - start.dist_m, toc.fuel_kg - start.fuel_kg};
  // The top of descent is a sample of its own (fly() records one at each phase change).
  // (A step descent of a route before it is not the top of descent; the switch is located to far
  // better than the metre of tolerance, and samples lie a step apart.)
  const auto tod = std::find_if(pr.samples.begin(), pr.samples.end(), [&](const Sample& x) {
    return (x.phase == Phase::Descent || x.phase == Phase::Landed) && x.dist_m >= std::max(tod_m, toc.dist_m) - 1.0;
  });
  const bool found = tod != pr.samples.end();
  const double fuel_tod = found ? tod->fuel_kg : toc.fuel_kg;
  pr.tod_t_s = found ? tod->t_s : toc.t_s;
  pr.tod_dist_m = found ? tod->dist_m : toc.dist_m;
  pr.cruise = PhaseTotals{pr.tod_t_s - pr.toc_t_s, pr.tod_dist_m - pr.toc_dist_m, fuel_tod - toc.fuel_kg};
  pr.descent = PhaseTotals{fin.t_s - pr.tod_t_s, fin.dist_m - pr.tod_dist_m, fin.fuel_kg - fuel_tod};
  if (std::any_of(pr.samples.begin(), pr.samples.end(), [](const Sample& x) { return x.flags & kFlagMaxCruiseThrust; }))
    pr.note += std::string(pr.note.empty() ? "" : "; ") + "cruise drag exceeded the max cruise thrust (3.7-8)";
}

/// The state at the departure field on the climb schedule (initial_state() of trajectory.hpp).
inline State initial_state_of(Flight& f) {
  const Context& c = f.c;
  State s;
  s.h_m = c.env->h_departure_m;
  s.mass_kg = c.intent->takeoff_mass_kg > 0 ? c.intent->takeoff_mass_kg : reference_mass_kg(*c.ac);  // the one default
  s.phase = Phase::Climb;
  s.tod_m = HUGE_VAL;
  const ScheduledSpeed t = scheduled_speed(c.schedule_of(Phase::Climb), s.h_m, s.mass_kg);
  const Local& l = f.local(segment_of(c, s), s);
  const Air air = generic::atmosphere(s.h_m, coefficients_of(c, l).atm);
  s.vtas = t.is_mach ? generic::mach_to_tas(t.mach, air) : generic::cas_to_tas(t.vcas, air);
  locate(f, s);
  return s;
}

/// The flight of a context from state `s` (at the departure field, or airborne: climbing, cruising,
/// or descending to a level or to the destination) to the landing, or to `t_stop` (a horizon) when
/// that comes first: the climb, the cruise flown once, the top of descent solved (unless the intent
/// gives it, or the state descends already) and the descent. The inputs checked by the caller.
inline Prediction continue_flight(Flight& f, State s, double dt, double t_stop = HUGE_VAL) {
  const Context& c = f.c;
  Prediction pr;
  const State start = s;
  pr.samples.push_back(sample(f, s));
  // To the level: the climb to the top of climb, or a descent to a level (which then levels off).
  if (s.phase == Phase::Climb || (s.phase == Phase::Descent && s.dist_m < s.tod_m))
    fly(f, s, dt, Phase::Cruise, &pr.samples, t_stop);
  const State toc = s;
  pr.toc_t_s = toc.t_s;
  pr.toc_dist_m = toc.dist_m;
  pr.cruise_h_m = toc.phase == Phase::Cruise ? toc.cruise_h_m : toc.h_m;
  pr.ceiling_limited = (toc.flags & kFlagCeiling) != 0;
  if (pr.ceiling_limited)
    pr.note = "levelled off at " + fl_text(toc.cruise_h_m) +
              " below the intended cruise level (ceiling: residual ROC or h_max/act, 3.5)";
  State fin = s;
  double tod = s.tod_m;
  if (s.phase == Phase::Cruise) {
    // Cruise (once) and descent (from the solved or given top of descent).
    std::vector<State> between;
    const bool solve = c.intent->tod_distance_m < 0;
    const std::vector<State> cruise =
        cruise_track(f, toc, c.intent->distance_m, dt, &between, solve ? HUGE_VAL : t_stop);
    DescentTrials trials(f, cruise, dt, &between);
    tod = !solve ? c.intent->tod_distance_m : solve_top_of_descent(trials, c.intent->distance_m, c.env->h_destination_m);
    fin = trials.land(tod, &pr.samples, t_stop);
  } else if (s.phase == Phase::Descent) {
    fly(f, fin, dt, Phase::Landed, &pr.samples, t_stop);  // descending to the destination already
    tod = toc.dist_m;
  }
  add_up(pr, start, toc, fin, c.intent->distance_m, tod);
  if (fin.phase == Phase::Landed && c.intent->tod_distance_m < 0 && std::fabs(pr.landing_error_m) > kLandingTol &&
      toc.phase == Phase::Cruise)
    throw PredictionError("top of descent not found: landing point " + std::to_string(pr.landing_error_m / units::nm) +
                          " NM from the destination");
  return pr;
}

/// A whole flight of a context (predict() of trajectory.hpp; the inputs checked by the caller).
inline Prediction predict_flight(Flight& f, double dt) {
  State s = initial_state_of(f);
  check_takeoff(f, s);
  return continue_flight(f, s, dt);
}

}  // namespace badatp::detail
