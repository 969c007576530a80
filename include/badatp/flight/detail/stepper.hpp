// Internal: the stepper. Classical RK4 over a fixed step dt for the state (h, distance, TAS, mass),
// the right-hand side evaluation.hpp's. The right-hand side is piecewise: speed bands, CAS/Mach
// switch, tropopause, configurations, h_des, reduced-power cut-off, end of an acceleration, top of
// climb/descent. At the start of a step the discrete mode (modes.hpp) is fixed; if the mode at the
// end of the step differs, the switching instant is located by bisection on the step fraction
// (probing the step's continuous extension, to 1e-6 of the step), the state there is integrated by
// RK4, and the rest of the step is integrated under the new mode, so the scheme keeps its order
// across switches instead of dropping to first order.
#pragma once

#include <algorithm>
#include <cmath>

#include "badatp/flight/detail/sampling.hpp"

namespace badatp::detail {

/// Resolution of the switch location, as a fraction of the step: 1e-6 s at dt = 1 s, a quarter of a
/// millimetre at 250 m/s (20 bisection probes).
inline constexpr double kEventTimeTol = 1e-6;

/// Add the RK4 step of length dt with stage derivatives k to s: rk4_increment() of each variable,
/// the fuel burnt as the mass lost, the time.
inline void add_rk4_increment(State& s, double dt, const Deriv (&k)[4]) noexcept {
  const double dm = rk4_increment(dt, k, &Deriv::dm);
  s.h_m += rk4_increment(dt, k, &Deriv::dh);
  s.dist_m += rk4_increment(dt, k, &Deriv::dx);
  s.vtas += rk4_increment(dt, k, &Deriv::dv);
  s.mass_kg += dm;
  s.fuel_kg -= dm;
  s.t_s += dt;
}

/// One classical RK4 step of length dt under a fixed mode (rk4_stages(), the stages' states at
/// their times: a weather field may depend on it). `k4_dh`, when given, receives the last stage's
/// rate of climb (a cheap estimate of the end state's); `stages`, when given, the four stage
/// derivatives (for dense_output()).
inline State rk4(Flight& f, const State& s0, const Mode& md, double dt, double* k4_dh = nullptr,
                 Deriv* stages = nullptr) noexcept {
  Deriv k[4];
  const Vars<double> y0{s0.h_m, s0.dist_m, s0.vtas, s0.mass_kg};
  if (const LevelCache* lv = level_of(f, s0, md)) {
    // A level flight: its stages are at y0's altitude (ROCD is exactly 0) and differ only in mass
    // (and in a wind triangle in the track at their distance).
    rk4_stages(y0, dt, [&](int, const Vars<double>& y, double, Deriv& out) {
      out = lv->rates ? lv->rates(*lv, y.m) : rates_of(lv->eval(f.c, *lv, y.m, y.x));
    }, k);
  } else {
    rk4_stages(y0, dt, [&](int, const Vars<double>& y, double frac, Deriv& out) {
      State s = s0;  // a constant-speed law takes its TAS from the schedule inside evaluate()
      s.h_m = y.h, s.dist_m = y.x, s.vtas = y.v, s.mass_kg = y.m;
      s.t_s += frac * dt;  // the stage's time (a weather field may depend on it)
      out = deriv(f, s, md);
    }, k);
  }
  if (k4_dh) *k4_dh = k[3].dh;
  if (stages)
    for (int i = 0; i < 4; ++i) stages[i] = k[i];
  State s = s0;
  add_rk4_increment(s, dt, k);
  constrain_speed(f, s, md);
  return s;
}

/// The state at fraction theta of an RK4 step of length dt from s0 with stage derivatives k, from
/// the step's third-order continuous extension (b1 = θ − 3θ²/2 + 2θ³/3, b2 = b3 = θ² − 2θ³/3,
/// b4 = −θ²/2 + 2θ³/3; θ = 1 gives the step's own end). `dh_dt` receives the interpolant's rate of
/// climb there. Used to locate a switch inside a step without an RK4 step per bisection probe.
inline State dense_output(Flight& f, const State& s0, const Mode& md, const Deriv (&k)[4], double dt,
                          double theta, double* dh_dt) noexcept {
  const double t2 = theta * theta, t3 = t2 * theta;
  const double b1 = theta - 1.5 * t2 + 2.0 / 3.0 * t3, b23 = t2 - 2.0 / 3.0 * t3, b4 = -0.5 * t2 + 2.0 / 3.0 * t3;
  auto y = [&](double Deriv::*r) { return dt * (b1 * (k[0].*r) + b23 * (k[1].*r + k[2].*r) + b4 * (k[3].*r)); };
  State s = s0;
  s.h_m += y(&Deriv::dh);
  s.dist_m += y(&Deriv::dx);
  s.vtas += y(&Deriv::dv);
  const double dm = y(&Deriv::dm);
  s.mass_kg += dm;
  s.fuel_kg -= dm;
  s.t_s += theta * dt;
  const double d1 = 1.0 - 3.0 * theta + 2.0 * t2, d23 = 2.0 * theta - 2.0 * t2, d4 = -theta + 2.0 * t2;
  *dh_dt = d1 * k[0].dh + d23 * (k[1].dh + k[2].dh) + d4 * k[3].dh;
  constrain_speed(f, s, md);
  return s;
}

/// The mode of a state and whether it ends its phase (top of climb: cruise level, h_max/act or a
/// rate of climb below the residual of 3.5; top of descent: s.tod_m; landing: the destination field).
struct Classified {
  Mode mode;
  bool ends_phase = false;
};

/// The mode of a state and whether it ends its phase (phase_ends(): top of climb at the cruise
/// level, h_max/act or a rate of climb below the residual of 3.5; top of descent at s.tod_m; landing
/// at the destination field; on a route also the path's level changing and the top of descent ending
/// a step climb). `rocd_hint`: an estimate of the state's rate of climb (NaN: none).
inline Classified classify(Flight& f, const State& s, double rocd_hint = std::nan("")) noexcept {
  const Context& c = f.c;
  const Local& l = f.local(s.phase == Phase::Landed ? -1 : segment_of(c, s), s);
  Classified r{mode_of(c, s, l), false};
  if (s.phase == Phase::Landed) return r;
  const FlightFacts<double> facts = facts_at(c, r.mode.segment, s);
  r.ends_phase = with_phase(s.phase, [&](auto p) {
    return phase_ends<decltype(p)::value>(coefficients_of(c, l), facts, s.h_m, s.dist_m, s.mass_kg, s.tod_m,
                                          r.mode.law == SpeedLaw::Accelerate, rocd_hint,
                                          [&] { return evaluate(c, s, r.mode, l).v.f.rocd_mps; });
  });
  // On a route a level held in cruise ends where the path's level changes (a step, a constraint).
  // On a route the top of descent ends a step climb too (the landing distance then grows
  // continuously with the top of descent, and a step after it is not flown).
  if (c.path && s.phase == Phase::Climb && !r.ends_phase) r.ends_phase = s.dist_m >= s.tod_m;
  if (c.path && !r.ends_phase) r.ends_phase = level_changed(facts, s);
  return r;
}

/// classify() of the end `end` of a level flight's step from `s` under its mode `md` (mode_of(s)),
/// where the step kept the altitude and the TAS and stayed on md's path segment: mode_of() reads
/// nothing else of such a cruise (its speed does not depend on the mass; level_of()), so the mode is
/// md, and the phase ends at the top of descent or, on a route, where the path's level changes.
/// False (and `out` untouched) where that does not hold: classify() decides.
inline bool level_classified(Flight& f, const State& s, const State& end, const Mode& md, Classified& out) noexcept {
  if (!(end.h_m == s.h_m && end.vtas == s.vtas) || !level_of(f, s, md)) return false;
  const Context& c = f.c;
  if (c.path && segment_of(c, end) != md.segment) return false;
  out.mode = md;
  out.ends_phase = end.dist_m >= end.tod_m;
  if (c.path && !out.ends_phase) out.ends_phase = level_changed(facts_at(c, md.segment, end), end);
  return true;
}

/// Apply the phase change of a state that ends its phase. On a route, a cruise may end in a climb or
/// a descent to the path's next level, and such a descent ends in cruise at that level.
inline void next_phase(const Context& c, State& s) noexcept {
  const FlightFacts<double> f = facts_at(c, segment_of(c, s), s);
  switch (s.phase) {
    case Phase::Climb:
      if (c.path && s.dist_m >= s.tod_m) {
        s.phase = Phase::Descent;
        break;
      }
      if (f.cruise_h_m >= 0 && s.h_m < f.cruise_h_m - 1.0) s.flags |= kFlagCeiling;
      s.cruise_h_m = s.h_m;
      s.phase = Phase::Cruise;
      break;
    case Phase::Cruise:
      if (c.path && s.dist_m < s.tod_m && f.cruise_h_m >= 0 && f.cruise_h_m > s.h_m + kLevelTol) s.phase = Phase::Climb;
      else s.phase = Phase::Descent;
      break;
    case Phase::Descent:
      if (f.floor_h_m > c.flight.h_dest_m) {  // a step descent levels off (or climbs again from there)
        s.cruise_h_m = s.h_m;
        s.phase = Phase::Cruise;
        break;
      }
      s.h_m = std::max(s.h_m, c.flight.h_dest_m);
      s.phase = Phase::Landed;
      break;
    default: break;
  }
}

/// Advance `s` by up to `dt` under the piecewise law, locating every switch inside the interval by
/// bisection. With `stop_on_phase`, return right after a phase change (top of climb, top of descent,
/// landing) and, on a route, after a change of path segment (so that a profile has a sample at each
/// turn's ends and waypoint). Returns the time advanced. `final_mode`, when given, receives mode_of()
/// of the final state; `start_mode`, when given, is mode_of() of `s` (a previous advance()'s
/// `final_mode`: a flight flown step by step decides each state's mode once).
inline double advance(Flight& f, State& s, double dt, bool stop_on_phase, Mode* final_mode = nullptr,
                      const Mode* start_mode = nullptr) noexcept {
  double left = dt;
  int events = 0;
  constexpr int kMaxEvents = 16;  // bound on switches per step (a chattering law cannot hang the step)
  Mode md = start_mode ? *start_mode : mode_of(f, s);
  while (left > 0.0 && s.phase != Phase::Landed) {
    constrain_speed(f, s, md);
    double hint;
    Deriv k[4];
    const State end = rk4(f, s, md, left, &hint, k);
    Classified ce;
    if (!(events == 0 && level_classified(f, s, end, md, ce))) ce = classify(f, end, hint);
    // After kMaxEvents switches in one step, mode changes are taken at the step's end, but a phase
    // end (top of climb/descent, landing) is always located.
    if (!ce.ends_phase && (ce.mode == md || events >= kMaxEvents)) {
      s = end;
      s.config = ce.mode.config;
      // mode_of(s) is ce.mode: only the sticky descent configuration reads s.config, and it is
      // idempotent (the configuration it returns gives itself again).
      if (final_mode) *final_mode = ce.mode;
      locate(f, s);
      return dt;
    }
    // Bisection on the step fraction for the first point where the mode changes or the phase ends,
    // probing the step's continuous extension (one classification per probe, no RK4 step); the
    // state at the switch is then integrated by RK4 from the step's start.
    double lo = 0.0, hi = left;
    Classified ch = ce;
    for (int it = 0; it < 48 && hi - lo > kEventTimeTol * dt; ++it) {
      const double mid = 0.5 * (lo + hi);
      const State sm = dense_output(f, s, md, k, left, mid / left, &hint);
      const Classified cm = classify(f, sm, hint);
      if (cm.ends_phase || (cm.mode != md && events < kMaxEvents)) {
        hi = mid;
        ch = cm;
      } else {
        lo = mid;
      }
    }
    const int segment = md.segment;
    s = rk4(f, s, md, hi);
    left -= hi;
    ++events;
    md = ch.mode;
    s.config = md.config;
    if (ch.ends_phase) {
      next_phase(f.c, s);
      md = mode_of(f, s);
      if (stop_on_phase) break;
    } else if (stop_on_phase && f.c.path && md.segment != segment) {
      break;
    }
  }
  if (final_mode) *final_mode = mode_of(f, s);  // the switch was located on the continuous extension
  locate(f, s);
  return dt - left;
}

/// advance() of a whole step of a level flight (level_of(): its stages differ only in mass and
/// distance) that neither ends the phase nor leaves the mode `md` (mode_of(s)) or, on a route, its
/// path segment: rk4()'s stages and increments, the mode level_classified() gives and the position
/// (locate()), so the same bits, without advance()'s general bookkeeping. The first stage is
/// f.last's evaluation where it holds the state (a step's sample or limit flags evaluated its end:
/// the same level_eval() of the same mass and distance). False, and `s` untouched, where that does
/// not hold (not a level flight, the top of descent or a path segment's end inside the step, the
/// path's level changing): advance() takes the step. `OnRoute`: whether the flight may have a route
/// (without, its checks are not compiled: a flight on a route is then refused).
template <bool OnRoute>
inline bool level_step(Flight& f, State& s, double dt, const Mode& md) noexcept {
  if (!OnRoute && f.c.path) return false;
  const LevelCache* lv = level_of(f, s, md);
  if (!lv) return false;
  State e = s;
  e.vtas = lv->speed.vtas;  // constrain_speed()
  const bool kept = f.last.matches(e, md);
  Deriv k[4];
  rk4_stages(Vars<double>{e.h_m, e.dist_m, e.vtas, e.mass_kg}, dt, [&](int i, const Vars<double>& y, double, Deriv& out) {
    out = i == 0 && kept ? rates_of(f.last.e) : lv->rates ? lv->rates(*lv, y.m) : rates_of(lv->eval(f.c, *lv, y.m, y.x));
  }, k);
  const double h = e.h_m;
  add_rk4_increment(e, dt, k);
  if (!(e.h_m == h)) return false;  // (constrain_speed() would key another level)
  e.vtas = lv->speed.vtas;          // constrain_speed(), and level_classified()'s same TAS
  if (e.dist_m >= e.tod_m) return false;  // level_classified(): the phase ends inside the step
  if constexpr (OnRoute) {
    const Context& c = f.c;
    if (c.path && (segment_of(c, e) != md.segment || level_changed(facts_at(c, md.segment, e), e))) return false;
  }
  e.config = md.config;  // (advance(): the state takes the mode's configuration)
  if constexpr (OnRoute) locate(f, e);
  s = e;
  return true;
}

}  // namespace badatp::detail
