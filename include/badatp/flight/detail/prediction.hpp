// Internal: the steps of predict() (trajectory.hpp): fly the climb, the cruise once as far as needed,
// solve the top of descent by trial descents, add up the phases.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <stdexcept>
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
  Mode md;  // the mode of s once a step has decided it
  const Mode* known = nullptr;
  const auto flies_on = [&] { return s.phase != until && s.phase != Phase::Landed && s.t_s < t_stop - 1e-9 * dt; };
  // SampleOutput::PhaseEnds: a phase's first sample and the last, and those of cruise states (a top
  // of descent given beyond the cruise's end: their max-cruise-thrust flag makes the note, and
  // continue_flight() drops them after)
  const bool ends = out && f.phase_ends_only();
  while (flies_on()) {
    const Phase before = s.phase;
    const double done = advance(f, s, std::min(left, t_stop - s.t_s), true, &md, known);
    known = &md;
    left -= done;
    if (out && (!ends || s.phase != before || s.phase == Phase::Cruise || !flies_on()))
      out->push_back(sample(f, s, &md));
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

/// Room for a cruise track whose first step is `track[0..1]`: the steps to `distance_m` at that
/// step's ground distance, 5 % more, within the horizon and kMaxPhaseTime (a hint for reserve(): the
/// track grows by doubling beyond it, and a long cruise's doublings and fresh pages cost a fifth of
/// its steps' time).
inline std::size_t cruise_steps_hint(const std::vector<State>& track, double distance_m, double dt, double t_stop) {
  const double step_m = track[1].dist_m - track[0].dist_m;
  double steps = 1.05 * (distance_m - track[1].dist_m) / step_m;
  steps = std::min({steps, (t_stop - track[1].t_s) / dt, kMaxPhaseTime / dt}) + 8.0;
  return track.size() + static_cast<std::size_t>(std::isfinite(steps) && steps > 0.0 ? std::min(steps, 1e6) : 0.0);
}

/// Room for the samples of a descent over `ground_m` [m]: twice its steps at the cruise's ground
/// distance per step `step_m` (a descent's ground speed is rarely below half the cruise's), at most
/// `steps_left` (the horizon), and 64 more (a hint for reserve()).
inline std::size_t descent_samples_hint(double ground_m, double step_m, double steps_left) {
  const double d = std::min({2.0 * ground_m / step_m, steps_left, 1e6});
  return 64 + static_cast<std::size_t>(std::isfinite(d) && d > 0.0 ? d : 0.0);
}

/// The cruise from the top of climb towards the destination distance on the fixed step grid (one
/// state per step, the top of climb first), flown once and only as far as it is asked for
/// (extend_to(): the trial descents need it up to their tops of descent, not to the destination; the
/// steps are those of a track flown to the end, the same states). It stops where the mass falls
/// below m_min (a top of descent beyond that point then fails in fly() with the reason).
class CruiseTrack {
 public:
  /// With `out`, the sample of each state flown is appended to it as the state is flown, so that the
  /// next step's first stage reuses its evaluation (Flight::last), and on a route also those of the
  /// states inside a step where a path segment or a phase changes; DescentTrials::cruise_samples()
  /// cuts them at a top of descent. A flight that builds only a phase's first sample and the last
  /// (Flight::phase_ends_only()) appends none: it keeps their limit flags (kept_flags()).
  CruiseTrack(Flight& f, const State& toc, double distance_m, double dt, double t_stop = HUGE_VAL,
              std::vector<Sample>* out = nullptr)
      : f_(f), out_(out), ends_(out && f.phase_ends_only()), distance_m_(distance_m), dt_(dt), t_stop_(t_stop),
        t_end_(toc.t_s + kMaxPhaseTime), track_{toc}, sample_end_{out ? out->size() : 0} {
    if (ends_) flags_.push_back(0u);
  }
  CruiseTrack(const CruiseTrack&) = delete;
  CruiseTrack& operator=(const CruiseTrack&) = delete;

  /// The states flown so far (references into it are invalidated by extend_to()).
  const std::vector<State>& states() const noexcept { return track_; }
  /// Whether the samples of the states are appended to `out` as they are flown.
  bool samples_to(const std::vector<Sample>* out) const noexcept { return out && out == out_; }
  /// Keep in the samples appended those up to and including state k's (the cruise samples of a
  /// descent from state k); with only the phase ends built, their limit flags (kept_flags()).
  void cut_samples_after(std::size_t k) {
    if (ends_) kept_flags_ = flags_[k];
    else out_->resize(sample_end_[k]);
  }
  /// The limit flags of the cruise samples the last cut_samples_after() kept, where they were not
  /// built (phase ends only; 0 otherwise): their kFlagMaxCruiseThrust makes the prediction's note.
  std::uint32_t kept_flags() const noexcept { return kept_flags_; }
  /// Fly on until the last state is at or beyond `dist_m`, or the cruise ends (the destination
  /// distance, the horizon, m_min). A step that fails (no progress, 24 h, outside the weather field)
  /// adds no state, so every later call that needs the cruise beyond it fails the same way (a caller
  /// that caught the PredictionError, the solve's estimate, cannot fly past it).
  void extend_to(double dist_m) {
    while (!ended_ && track_.back().dist_m < dist_m) step();
  }

 private:
  void step() {
    const Context& c = f_.c;
    State q = track_.back();
    if (!(q.dist_m < distance_m_ && q.t_s < t_stop_)) {
      ended_ = true;
      return;
    }
    const double d0 = q.dist_m;
    if (out_ && c.path) {  // the samples at the path's segment changes and phase changes inside the step
      double left = dt_;
      for (int k = 0; k < 64 && left > 1e-9 * dt_; ++k) {
        const double done = known_ && level_step<true>(f_, q, left, md_) ? left : advance(f_, q, left, true, &md_, known_);
        known_ = &md_;
        left -= done;
        if (left > 1e-9 * dt_) out_->push_back(sample(f_, q));
        if (!(done > 0.0) && q.phase == Phase::Landed) break;
      }
    } else if (!(known_ && level_step<false>(f_, q, dt_, md_))) {
      advance(f_, q, dt_, false, &md_, known_);
      known_ = &md_;
    }
    if (!(q.dist_m > d0))
      throw PredictionError("no progress in cruise at " + fl_text(q.h_m) + ": the headwind is not below the true airspeed");
    if (!(q.t_s < t_end_)) throw PredictionError("the cruise did not end within 24 h");
    check_weather(c, q);
    track_.push_back(q);
    if (ends_) {
      flags_.push_back(flags_.back() | sample_limit_flags(f_, q, md_));
    } else if (out_) {
      out_->push_back(sample(f_, q, &md_));
      sample_end_.push_back(out_->size());
    }
    if (track_.size() == 2) {  // (the cruise's room, and for the samples a descent's: 160 NM when none is known)
      const std::size_t n = cruise_steps_hint(track_, distance_m_, dt_, t_stop_);
      track_.reserve(n);
      if (ends_) {
        flags_.reserve(n);
      } else if (out_) {
        const double ground_m = std::min(160.0 * units::nm, distance_m_ - track_[0].dist_m);
        out_->reserve(out_->size() + n + descent_samples_hint(ground_m, q.dist_m - d0, (t_stop_ - q.t_s) / dt_));
        sample_end_.reserve(n);
      }
    }
    if (q.mass_kg < c.k.m_min_kg) ended_ = true;
  }

  Flight& f_;
  std::vector<Sample>* out_;
  bool ends_;  // the samples are not built (phase ends only): flags_ instead
  double distance_m_, dt_, t_stop_, t_end_;
  std::vector<State> track_;
  std::vector<std::size_t> sample_end_;  // the size of out_ after state i's sample (i = 0: before the first)
  std::vector<std::uint32_t> flags_;      // phase ends only: the limit flags of states 1 … i's samples, or-ed
  std::uint32_t kept_flags_ = 0;
  Mode md_;  // the mode of the last state once a step has decided it
  const Mode* known_ = nullptr;
  bool ended_ = false;
};

/// Trial descents from a cruise track: the states before a top of descent are the same whatever
/// the top of descent, so each trial restarts from the last cruise state before it and costs one
/// descent. The track is flown on as far as the trials need it.
class DescentTrials {
 public:
  DescentTrials(Flight& f, CruiseTrack& cruise, double dt) : f_(f), track_(cruise), cruise_(cruise.states()), dt_(dt) {}

  /// The landing state for a top of descent at `tod_m` (or the state at `t_stop`, a prediction's
  /// horizon, when it comes first); with `out`, the cruise samples up to it and the descent's are
  /// appended.
  State land(double tod_m, std::vector<Sample>* out, double t_stop = HUGE_VAL) {
    cruise_samples(tod_m, t_stop, out);
    if (out && !f_.phase_ends_only()) out->reserve(out->size() + descent_hint(tod_m, t_stop));
    const State fin = descend(tod_m, out, t_stop);
    // With only the phase ends built, the last sample where no descent step was flown (a horizon
    // inside the cruise): the cruise state's, which the cruise samples would have ended with.
    if (out && f_.phase_ends_only() && (out->empty() || out->back().t_s != fin.t_s)) out->push_back(sample(f_, fin));
    return fin;
  }
  /// The descent of land() alone: its samples (the top of descent's own when it is the top of
  /// climb, then the descent's) appended to `out` when given; flown in steps of `dt` (0: the
  /// trials' step; a longer one estimates the landing for less).
  State descend(double tod_m, std::vector<Sample>* out, double t_stop = HUGE_VAL, double dt = 0.0) {
    State q = cruise_[start_of(tod_m, t_stop)];
    q.tod_m = tod_m;
    if (tod_m <= toc().dist_m) {  // descent from the top of climb: the TOD is the TOC, a sample of its own
      q.phase = Phase::Descent;
      if (out) out->push_back(sample(f_, q));
    }
    fly(f_, q, dt > 0.0 ? dt : dt_, Phase::Landed, out, t_stop);
    return q;
  }
  /// The cruise samples of land() (those after the top of climb, up to the state its descent starts
  /// from): the track's, taken as it was flown, cut there. `out` is the track's samples (or nullptr).
  void cruise_samples(double tod_m, double t_stop, std::vector<Sample>* out) {
    if (!out) return;
    if (!track_.samples_to(out)) throw std::logic_error("DescentTrials::cruise_samples: not the track's samples");
    track_.cut_samples_after(start_of(tod_m, t_stop));
  }
  /// Room for the samples of the descent from `tod_m` (descent_samples_hint()).
  std::size_t descent_hint(double tod_m, double t_stop) {
    const std::size_t k = start_of(tod_m, t_stop);
    if (cruise_.size() < 2) return descent_samples_hint(0.0, 1.0, 0.0);
    return descent_samples_hint(f_.c.intent->distance_m - std::max(tod_m, cruise_[0].dist_m),
                                cruise_[1].dist_m - cruise_[0].dist_m, (t_stop - cruise_[k].t_s) / dt_);
  }
  /// The top of climb (a copy: the track may grow).
  State toc() const noexcept { return cruise_.front(); }
  /// Whether the flight builds only the samples of its phase ends (Flight::phase_ends_only()).
  bool phase_ends_only() const noexcept { return f_.phase_ends_only(); }
  /// The time of the cruise state a descent from `tod_m` starts from [s].
  double start_time(double tod_m) { return cruise_[start_of(tod_m, HUGE_VAL)].t_s; }
  double dt() const noexcept { return dt_; }

 private:
  std::size_t start_of(double tod_m, double t_stop) {  // the last cruise state before the TOD and the horizon
    track_.extend_to(tod_m);
    const auto it = std::lower_bound(cruise_.begin(), cruise_.end(), tod_m,
                                     [](const State& a, double d) { return a.dist_m < d; });
    std::size_t k = it == cruise_.begin() ? 0 : static_cast<std::size_t>(it - cruise_.begin()) - 1;
    while (k > 0 && cruise_[k].t_s > t_stop) --k;  // the horizon inside the cruise: flown again from before it
    return k;
  }
  Flight& f_;
  CruiseTrack& track_;
  const std::vector<State>& cruise_;  // (track_.states(): it grows as the track is flown on)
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
  CruiseTrack level(f, s, c.intent->distance_m, dt);  // (the descent from the level-off: none of it is flown)
  DescentTrials trials(f, level, dt);
  const double miss = trials.land(s.dist_m, nullptr).dist_m - c.intent->distance_m;
  if (miss > kLandingTol) throw distance_too_short(s, miss, c.intent->distance_m);
}

/// A solved top of descent: where it is, the landing it gives (with the descent's samples when they
/// were asked for) and, where the landing point jumps across the destination, what the jump is.
struct TodSolution {
  double tod_m = 0.0;           ///< the top of descent [m]
  State fin{};                  ///< the landing state of the descent from it
  std::vector<Sample> descent;  ///< that descent's samples (DescentTrials::descend()), when `recorded`
  bool recorded = false;        ///< `descent` holds them
  std::string jump;             ///< the note of a landing point that jumps across the destination (empty: none)
  int exact_trials = 0;         ///< the exact trial descents flown (the estimates not counted)
  int descents = 0;             ///< all the descents flown: the estimates and the exact trials
};

/// Most trial descents of a solve: a 30 NM bracket halves down to kLandingTol in 9 halvings of at most
/// two trials each, then to kJumpWidth by 18 bisections.
inline constexpr int kMaxTodTrials = 80;
/// Width of a bracket of tops of descent [m] below which a sign change of the landing miss that is
/// still larger than kLandingTol is a jump of the landing point, not a slope.
inline constexpr double kJumpWidth = 1e-3;
/// Step of the estimating descents, in steps of the flight, and at most kEstimateMaxStep [s] (or the
/// flight's step, when longer: RK4 in steps of minutes would estimate little).
inline constexpr double kEstimateSteps = 8.0;
inline constexpr double kEstimateMaxStep = 8.0;
/// The landing miss a solve aims at [m]: within it a flight's totals do not depend on where inside
/// kLandingTol the solve stopped (test "whole-flight totals at dt = 8 s agree with dt = 0.25 s":
/// 1e-2 s). Exact trials after the first within kLandingTol/2 try for it at most kAimTrials times.
inline constexpr double kLandingAim = 1.0;
inline constexpr int kAimTrials = 2;
/// The landing miss [m] the speed flights of a route aim at (Tuning::landing_aim_m, build_route(),
/// iterate_route()): the flight over the geodesic distance and each flight on a route give only the
/// next route its turn radii and the next flight a first guess of its top of descent; 50 m moves a
/// radius by centimetres (test `route_turn_radii_from_10s_speed_flights_match_1s_ones`), and from
/// the guess the solve then ends in one descent (test `tod_solve_from_a_guess_at_a_coarse_aim_in_one_descent`).
inline constexpr double kSpeedFlightLandingAim = 50.0;

/// The bracket of a top-of-descent solve: the trials nearest the destination on either side.
struct TodBracket {
  double t_short = NAN, f_short = NAN;  ///< a TOD that lands before the destination, and its miss (< 0) [m]
  double t_long = NAN, f_long = NAN;    ///< one that lands beyond it, and its miss (> 0) [m]
  void keep(double t, double f) {
    if (f < 0 && !(t <= t_short)) t_short = t, f_short = f;
    if (f > 0 && !(t >= t_long)) t_long = t, f_long = f;
  }
  double ref_width = HUGE_VAL;  ///< the width the next trials must halve
  int stalls = 0;               ///< trials since it was last halved
  bool closed() const { return !std::isnan(t_short) && !std::isnan(t_long); }
  double width() const { return std::fabs(t_long - t_short); }
};

/// The note of a landing point that jumps across the destination at a top of descent.
inline std::string landing_jump_note(const TodBracket& br, double miss_m) {
  char buf[320];
  std::snprintf(buf, sizeof buf,
                "top of descent at %.3f NM: the landing point jumps from %.2f to %+.2f NM from the destination there "
                "(a decision of the descent, such as its configuration (3.5), changes with the state at the top of "
                "descent); the nearer is flown, %+.2f NM",
                0.5 * (br.t_short + br.t_long) / units::nm, br.f_short / units::nm, br.f_long / units::nm, miss_m / units::nm);
  return buf;
}

/// Smallest slope of the landing distance in the top of descent that a secant before the bracket
/// trusts (below it: a step of the miss, slope 1). Near the top of climb of a short leg the landing
/// moves 0.2 m per metre of TOD (J2M 120 NM at FL221, test
/// `tod_solve_secant_trusts_the_small_slope_near_the_top_of_climb`); a step of the miss there creeps
/// 20 % closer per trial.
inline constexpr double kMinSecantSlope = 0.05;

/// The secant of a solve through (t0, f0) and (t, f): the top of descent where the landing miss
/// would be zero, the slope taken as one where it is unknown or below kMinSecantSlope in size, not
/// before the top of climb.
inline double secant_tod(double t0, double f0, double t, double f, double toc_m) {
  const double slope = (t != t0 && f != f0) ? (f - f0) / (t - t0) : 1.0;
  return std::max(toc_m, t - f / (std::fabs(slope) > kMinSecantSlope ? slope : 1.0));
}

/// The next top of descent of a solve from the last trial (t, f) and the one before (t0, f0): inside a
/// closed bracket the secant of its ends (regula falsi), or its midpoint after a trial that did not
/// halve it, or once it is narrower than kLandingTol with both ends missing by more (a jump of the
/// landing point, not a slope); before one, the secant of the last two (the landing distance grows
/// with the TOD almost one for one; a slope below kMinSecantSlope is taken as one), not before the
/// top of climb.
inline double next_tod(TodBracket& br, double t0, double f0, double t, double f, double toc_m) {
  if (br.closed()) {
    const double w = br.width(), lo = std::min(br.t_short, br.t_long), hi = std::max(br.t_short, br.t_long);
    const double rf = br.t_short - br.f_short * (br.t_long - br.t_short) / (br.f_long - br.f_short);
    const bool jump = w < kLandingTol && -br.f_short > kLandingTol && br.f_long > kLandingTol;
    if (w <= 0.5 * br.ref_width) br.ref_width = w, br.stalls = 0;
    else ++br.stalls;
    if (!jump && br.stalls < 1 && rf > lo && rf < hi) return rf;
    br.ref_width = w, br.stalls = 0;  // the midpoint halves it
    return 0.5 * (lo + hi);
  }
  return secant_tod(t0, f0, t, f, toc_m);
}

/// Shortest move of the top of descent [m] over which a second estimate measures the slope of the
/// landing distance in it.
inline constexpr double kSlopeBase = 10.0;

/// The top of descent `t` that the first estimate (from `t_est`, missing by `f_est`) gives, corrected
/// by a second estimate from `t`: the landing distance grows with the top of descent a little less
/// than one for one (the cruise flown in between burns fuel, and a lighter aircraft descends in a
/// shorter distance: J2M FL350, 2 m over 790 m), and the two estimates give that slope; the
/// estimates' step barely changes it (their misses differ from an exact trial's alike): the secant
/// of the two (secant_tod(), as the exact trials' before a bracket). A second estimate that fails
/// leaves `t`. `descents` counts the descent flown.
inline double corrected_by_second_estimate(DescentTrials& trials, double t, double t_est, double f_est, double step,
                                           double distance_m, double toc_m, int& descents) {
  try {
    ++descents;
    return secant_tod(t_est, f_est, t, trials.descend(t, nullptr, HUGE_VAL, step).dist_m - distance_m, toc_m);
  } catch (const PredictionError&) {
    return t;
  }
}

/// The ground distance of a descent by the rule of thumb, 3 NM per 1,000 ft to lose [m] (the
/// solve's first guess, and first_speeds_profile()'s first descent).
inline double rule_of_thumb_descent_m(double dh_m) { return 3.0 * units::m_to_ft(dh_m) / 1000.0 * units::nm; }

/// The top of descent that lands within `aim_m` (kLandingAim) of `distance_m` (or the nearest trial,
/// within kLandingTol/2 after kAimTrials more), with its landing (and the descent's samples when
/// `record`). One estimating descent in kEstimateSteps-times longer steps from a first guess (`guess_m`,
/// or 3 NM per 1,000 ft to lose) moves the TOD by
/// its miss (a later top of descent flies the same descent, shifted, up to the fuel burnt in between),
/// and a second estimate from there corrects that move by the slope of the two
/// (corrected_by_second_estimate()); the trials from there on are exact, usually one. Where the
/// estimates' step would be the flight's own (dt ≥ kEstimateMaxStep) an estimate would fly the first
/// exact trial's descent, so none is flown and the trials start at the guess. Where a trial misses by more,
/// a secant, then a safeguarded regula falsi in the bracket. Where the landing point jumps across
/// the destination (a discrete decision of the descent changes with the state at the top of descent)
/// the nearer side is flown and `jump` says so. DistanceTooShortError when the descent from the top
/// of climb lands beyond the destination.
inline TodSolution solve_top_of_descent(DescentTrials& trials, double distance_m, double h_dest_m, bool record = false,
                                        double aim_m = kLandingAim, double guess_m = NAN) {
  const State toc = trials.toc();
  TodSolution best;
  double best_f = HUGE_VAL;
  std::size_t room = 0;  // samples of the last descent flown: room for the next
  const auto trial = [&](double tod) {
    std::vector<Sample> samples;
    if (record && !trials.phase_ends_only()) samples.reserve(room);
    const State fin = trials.descend(tod, record ? &samples : nullptr);
    ++best.exact_trials;
    ++best.descents;
    room = samples.size() + 16;
    const double f = fin.dist_m - distance_m;
    if (std::fabs(f) < best_f) best_f = std::fabs(f), best.tod_m = tod, best.fin = fin, best.descent = std::move(samples);
    if (tod <= toc.dist_m && f > kLandingTol) throw distance_too_short(toc, f, distance_m);
    return f;
  };
  // First guess: the caller's, or the rule of thumb; its estimate moves it.
  double t = std::max(std::isfinite(guess_m) ? std::min(guess_m, distance_m)
                                             : distance_m - rule_of_thumb_descent_m(toc.h_m - h_dest_m),
                      toc.dist_m);
  const double step = std::max(trials.dt(), std::min(kEstimateSteps * trials.dt(), kEstimateMaxStep));
  if (t > toc.dist_m && step > trials.dt()) {
    try {
      ++best.descents;
      const State est = trials.descend(t, nullptr, HUGE_VAL, step);
      room = static_cast<std::size_t>(std::max(0.0, std::min((est.t_s - trials.start_time(t)) / trials.dt(), 1e6))) + 32;
      const double f_est = est.dist_m - distance_m, t_est = t;
      t = std::max(toc.dist_m, t - f_est);
      if (std::fabs(t - t_est) > kSlopeBase)
        t = corrected_by_second_estimate(trials, t, t_est, f_est, step, distance_m, toc.dist_m, best.descents);
    } catch (const PredictionError&) {  // (the guess's descent fails, e.g. below m_min: the trials decide)
    }
  }
  double f = trial(t), t0 = t, f0 = f;
  TodBracket br;
  br.keep(t, f);
  int aiming = 0;  // trials since the first within kLandingTol/2
  for (int it = 0; it < kMaxTodTrials && std::fabs(f) > aim_m; ++it) {
    if (br.closed() && br.width() < kJumpWidth) break;
    if (best_f <= 0.5 * kLandingTol && aiming++ >= kAimTrials) break;
    const double next = next_tod(br, t0, f0, t, f, toc.dist_m);
    if (next == t) break;  // (the top of climb again: the descent from it lands beyond, within kLandingTol)
    t0 = t, f0 = f;
    t = next;
    f = trial(t);
    br.keep(t, f);
  }
  best.recorded = record;
  if (best_f > kLandingTol && br.closed() && br.width() < kJumpWidth) best.jump = landing_jump_note(br, best.fin.dist_m - distance_m);
  return best;
}

/// The phase totals, the top of descent and the notes of a prediction from its samples, its start
/// (the take-off, or an observed state), the top of climb and the landing state; `dropped_flags`:
/// the limit flags of the cruise samples not built (phase ends only).
inline void add_up(Prediction& pr, const State& start, const State& toc, const State& fin, double distance_m,
                   double tod_m, std::uint32_t dropped_flags = 0) {
  pr.landing_error_m = fin.dist_m - distance_m;
  pr.climb = PhaseTotals{toc.t_s - start.t_s, toc.dist_m - start.dist_m, toc.fuel_kg - start.fuel_kg};
  // The top of descent is a sample of its own (fly() records one at each phase change), not before
  // the top of climb (a descent to a level before it, from an observed state, is not the top of
  // descent even within the metre of tolerance of a top of descent at the level-off).
  // (A step descent of a route before it is not the top of descent; the switch is located to far
  // better than the metre of tolerance, and samples lie a step apart.)
  const auto tod = std::find_if(pr.samples.begin(), pr.samples.end(), [&](const Sample& x) {
    return (x.phase == Phase::Descent || x.phase == Phase::Landed) && x.t_s >= toc.t_s &&
           x.dist_m >= std::max(tod_m, toc.dist_m) - 1.0;
  });
  const bool found = tod != pr.samples.end();
  const double fuel_tod = found ? tod->fuel_kg : toc.fuel_kg;
  pr.tod_t_s = found ? tod->t_s : toc.t_s;
  pr.tod_dist_m = found ? tod->dist_m : toc.dist_m;
  pr.cruise = PhaseTotals{pr.tod_t_s - pr.toc_t_s, pr.tod_dist_m - pr.toc_dist_m, fuel_tod - toc.fuel_kg};
  pr.descent = PhaseTotals{fin.t_s - pr.tod_t_s, fin.dist_m - pr.tod_dist_m, fin.fuel_kg - fuel_tod};
  if ((dropped_flags & kFlagMaxCruiseThrust) ||
      std::any_of(pr.samples.begin(), pr.samples.end(), [](const Sample& x) { return x.flags & kFlagMaxCruiseThrust; }))
    pr.note += std::string(pr.note.empty() ? "" : "; ") + "cruise drag exceeded the max cruise thrust (3.7-8)";
}

/// The samples an intent keeps (Intent::samples) of a prediction flown with every sample (on a
/// route): with SampleOutput::PhaseEnds the first, each one whose phase differs from the one before
/// it, and the last.
inline void keep_samples(const Intent& intent, Prediction& pr) {
  if (intent.samples != SampleOutput::PhaseEnds || pr.samples.size() <= 2) return;
  std::vector<Sample>& v = pr.samples;
  std::size_t n = 1;
  Phase before = v[0].phase;
  for (std::size_t i = 1; i < v.size(); ++i) {
    const bool keep = v[i].phase != before || i + 1 == v.size();
    before = v[i].phase;
    if (keep) v[n++] = v[i];
  }
  v.resize(n);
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

/// The cruise from the top of climb `toc` (flown once) and the descent from the solved or the
/// intent's top of descent, to the landing or to `t_stop`: their samples appended, the last state in
/// `fin`, a landing point's jump across the destination in `jump`, the limit flags of the cruise
/// samples not built in `dropped_flags` (CruiseTrack::kept_flags()); returns the top of descent [m].
/// Without a horizon the solve keeps the samples of the descent it lands with (none is flown twice).
inline double cruise_and_descent(Flight& f, const State& toc, double dt, double t_stop, std::vector<Sample>& samples,
                                 State& fin, std::string& jump, std::uint32_t& dropped_flags) {
  const Context& c = f.c;
  const bool solve = c.intent->tod_distance_m < 0;
  CruiseTrack cruise(f, toc, c.intent->distance_m, dt, solve ? HUGE_VAL : t_stop, &samples);
  DescentTrials trials(f, cruise, dt);
  if (!solve) {
    fin = trials.land(c.intent->tod_distance_m, &samples, t_stop);
    dropped_flags = cruise.kept_flags();
    return c.intent->tod_distance_m;
  }
  const bool whole = !(t_stop < HUGE_VAL);
  TodSolution sol = solve_top_of_descent(trials, c.intent->distance_m, c.env->h_destination_m, whole,
                                         f.tuning.landing_aim_m > 0.0 ? f.tuning.landing_aim_m : kLandingAim,
                                         f.tuning.tod_guess_m);
  jump = sol.jump;
  if (!whole) {
    fin = trials.land(sol.tod_m, &samples, t_stop);
    dropped_flags = cruise.kept_flags();
    return sol.tod_m;
  }
  trials.cruise_samples(sol.tod_m, HUGE_VAL, &samples);
  dropped_flags = cruise.kept_flags();
  samples.reserve(samples.size() + sol.descent.size());
  samples.insert(samples.end(), sol.descent.begin(), sol.descent.end());
  fin = sol.fin;
  return sol.tod_m;
}

/// The flight of a context from state `s` (at the departure field, or airborne: climbing, cruising,
/// or descending to a level or to the destination) to the landing, or to `t_stop` (a horizon) when
/// that comes first: the climb, the cruise flown once, the top of descent solved (unless the intent
/// gives it, or the state descends already) and the descent. The inputs checked by the caller.
inline Prediction continue_flight(Flight& f, State s, double dt, double t_stop = HUGE_VAL) {
  const Context& c = f.c;
  Prediction pr;
  const State start = s;
  // Room for the climb's samples at 3 m/s (most climb faster; land() makes room for the rest): a
  // vector grown by doubling in fresh pages cost a fifth of a 300 NM flight.
  const double climb_steps = (std::max(c.intent->cruise_h_m - s.h_m, 0.0) / 3.0) / dt;
  if (!f.phase_ends_only())
    pr.samples.reserve(64 + static_cast<std::size_t>(std::max(0.0, std::min({climb_steps, (t_stop - s.t_s) / dt, 1e5}))));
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
  std::string jump;
  std::uint32_t dropped_flags = 0;
  if (s.phase == Phase::Cruise) {
    tod = cruise_and_descent(f, toc, dt, t_stop, pr.samples, fin, jump, dropped_flags);
  } else if (s.phase == Phase::Descent) {
    fly(f, fin, dt, Phase::Landed, &pr.samples, t_stop);  // descending to the destination already
    tod = toc.dist_m;
  }
  add_up(pr, start, toc, fin, c.intent->distance_m, tod, dropped_flags);
  if (f.phase_ends_only()) keep_samples(*c.intent, pr);  // (the cruise samples fly() built for their flags)
  if (!jump.empty()) pr.note += std::string(pr.note.empty() ? "" : "; ") + jump;
  if (fin.phase == Phase::Landed && c.intent->tod_distance_m < 0 && std::fabs(pr.landing_error_m) > kLandingTol &&
      toc.phase == Phase::Cruise && jump.empty())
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
