// Internal: the right-hand side at one state under one mode: the stage's query (rhs.hpp), the air,
// the speeds flown, a route's bank and wind triangle, and the point composition (generic::point_control()
// of point_at(), with the control cases of a flown trajectory). What the stepper integrates and what
// a sample shows.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>

#include "badatp/flight/detail/modes.hpp"
#include "badatp/flight/outputs.hpp"

namespace badatp::detail {

/// The bank angle [rad] that flies a turn segment of radius R at the ground speed the wind triangle
/// gives for TAS V (5.3: tan φ = V_gs²/(g R), the rate of turn of eq. 5.3-1 over the ground).
inline double bank_in_turn(const PathSegment& g, double vtas, double track_rad, const WindVector& w) noexcept {
  if (g.radius_m <= 0.0) return 0.0;
  const double gs = wind_ground_speed(vtas, track_rad, w.east_mps, w.north_mps);
  return generic::bank_for_turn_radius(gs, g.radius_m, g.turn);
}

/// The query of a state under a mode of phase P and law L (its band, laws and configuration).
template <Phase P, SpeedLaw L>
generic::PointQuery<double, bool> query_of(const Context& c, const State& s, const Mode& md, const Local& l) noexcept {
  const generic::Laws<bool> laws{md.above_trop, md.reduced, md.high_descent_thrust};
  static const generic::ScheduleBand<double> none{};
  const generic::ScheduleBand<double>& b = constant_speed(L) ? band_of_mode(c, md, l) : none;
  return stage_query<P, L, num::Exact>(b, c.flight, laws, s.h_m, s.mass_kg, s.vtas, generic::code(md.config), 1.0);
}

/// The right-hand side at a state under a mode of phase P, law L, engine type E (the mode's laws,
/// band and layer throughout), `l` read at the state on the mode's segment. On a route the lift
/// carries the bank of a turn (1/cos φ) and the ground speed comes from the wind triangle.
template <Phase P, SpeedLaw L, EngineType E>
Eval evaluate(const Context& c, const State& s, const Mode& md, const Local& l) noexcept {
  Eval e;
  const generic::Coefficients<double>& k = coefficients_of(c, l);
  generic::PointQuery<double, bool> q = query_of<P, L>(c, s, md, l);
  e.air = c.memo.air_at(s.h_m, k.atm, md.above_trop);
  e.speed = c.memo.speeds<L>(q);
  e.dT_isa_K = atmosphere_of(c, l).dT_isa_K;
  double track = 0.0;
  bool wind = false;  // a wind vector that is not zero (in still air the ground speed is the TAS's, exactly)
  if (c.path) {
    const PathSegment& g = c.path->segments()[static_cast<std::size_t>(md.segment)];
    if (l.field || !c.env->wind_vectors.empty()) {  // in still air the track does not matter
      track = c.path->track_rad(md.segment, s.dist_m);
      e.wind = wind_at(c, s, l);
      wind = e.wind.east_mps != 0.0 || e.wind.north_mps != 0.0;
    }
    e.bank_rad = bank_in_turn(g, e.speed.vtas, track, e.wind);
    if (e.bank_rad != 0.0) q.cos_phi = std::cos(e.bank_rad);
  }
  q.air = &e.air;
  q.speed = &e.speed;
  e.v = stage_values<P, L, E, num::Exact>(k, q);
  e.config = e.v.config;
  if (wind)
    e.gs = wind_ground_speed(e.v.gs_air, track, e.wind.east_mps, e.wind.north_mps) + c.env->wind.at(s.h_m);
  else
    e.gs = e.v.gs_air + c.env->wind.at(s.h_m);
  return e;
}

/// The right-hand side at a state under a mode (its phase, law and the flight's engine type).
inline Eval evaluate(const Context& c, const State& s, const Mode& md, const Local& l) noexcept {
  return with_mode(md.phase, md.law, c.engine, [&](auto p, auto law, auto en) {
    return evaluate<decltype(p)::value, decltype(law)::value, decltype(en)::value>(c, s, md, l);
  });
}

/// evaluate<Phase::Cruise, L, E>() of a state of a level flight's key at mass m and distance d
/// (LevelCache): its query with the mass set, its air, speeds and wind; in a wind triangle the track
/// at d, a turn's bank at its ground speed there and the ground speed.
template <SpeedLaw L, EngineType E>
Eval level_eval(const Context& c, const LevelCache& lv, double m, double d) noexcept {
  Eval e;
  generic::PointQuery<double, bool> q = lv.q;
  q.mass_kg = m;
  e.air = lv.air;
  e.speed = lv.speed;
  e.dT_isa_K = lv.dT_isa_K;
  e.bank_rad = lv.bank_rad;
  double track = 0.0;
  if (lv.triangle) {
    track = c.path->track_rad(lv.md.segment, d);
    e.wind = lv.wind;
    e.bank_rad = bank_in_turn(c.path->segments()[static_cast<std::size_t>(lv.md.segment)], e.speed.vtas, track, e.wind);
    if (e.bank_rad != 0.0) q.cos_phi = std::cos(e.bank_rad);
  }
  q.air = &e.air;
  q.speed = &e.speed;
  e.v = stage_values<Phase::Cruise, L, E, num::Exact>(c.k, q);
  e.config = e.v.config;
  if (lv.triangle && (e.wind.east_mps != 0.0 || e.wind.north_mps != 0.0))
    e.gs = wind_ground_speed(e.v.gs_air, track, e.wind.east_mps, e.wind.north_mps) + lv.wind_mps;
  else
    e.gs = e.v.gs_air + lv.wind_mps;
  return e;
}

/// Time derivatives of the integrated state (h, distance, TAS, mass).
using Deriv = Rates<double>;

/// The rates of the integrated state that an evaluation gives.
inline Deriv rates_of(const Eval& e) noexcept { return Deriv{e.v.f.rocd_mps, e.gs, e.v.f.dv_dt, -e.v.f.fuel_kgps}; }

/// The rates of level_eval<L, E>() of a level flight's key at mass m (LevelCache::rates): the model's
/// functions that the mass changes (lift_coefficient_of(), drag_coefficient(), drag_force(),
/// cruise_fuel_flow_of_tsfc()) and level_flight()'s thrust (constant speed: the drag, at most the
/// max cruise thrust), the parts that do not depend on the mass taken from the key, so the same bits
/// (key_level() checks them against level_eval() at the key's mass; test_level_flight at others).
template <EngineType E>
Rates<double> level_rates(const LevelCache& lv, double m) noexcept {
  const double cl = generic::lift_coefficient_of(m, lv.lift_den);
  const double drag = generic::drag_force(generic::drag_coefficient(lv.cd0, lv.cd2, cl), lv.air.rho, lv.speed.vtas, lv.s_m2);
  const double thrust = num::min(drag, lv.t_max_N);
  double fuel;
  if constexpr (E == EngineType::Piston) fuel = lv.tsfc;  // (cruise_fuel_flow(): a piston's does not depend on the thrust)
  else fuel = generic::cruise_fuel_flow_of_tsfc(lv.tsfc, thrust, lv.cfcr);
  return Rates<double>{0.0, lv.speed.vtas + lv.wind_mps, 0.0, -fuel};
}

/// Set LevelCache::rates and its numbers for a keyed level flight at state `s` where they apply
/// (a clean configuration at constant speed, no wind triangle), after a check at s's mass.
template <SpeedLaw L, EngineType E>
void key_level_rates(const Context& c, LevelCache& lv, const State& s) noexcept {
  lv.rates = nullptr;
  if (lv.triangle) return;
  const Eval e = level_eval<L, E>(c, lv, s.mass_kg, s.dist_m);  // (its configuration: the cruise's rule, or the mode's)
  if (e.config != generic::code(Configuration::CR)) return;
  lv.lift_den = generic::lift_denominator(lv.air.rho, lv.speed.vtas, c.k.s_m2, lv.q.cos_phi);
  lv.cd0 = c.k.cd0_cr, lv.cd2 = c.k.cd2_cr, lv.s_m2 = c.k.s_m2;
  lv.t_max_N = e.v.f.max_cruise_thrust_N;
  lv.cfcr = c.k.fuel.cfcr;
  const double v_kt = lv.speed.vtas / units::kt;
  if constexpr (E == EngineType::Piston) lv.tsfc = generic::cruise_fuel_flow<E>(c.k.fuel, 0.0, v_kt);
  else lv.tsfc = generic::tsfc_kg_per_min_kN<E>(c.k.fuel, v_kt);
  const Rates<double> quick = level_rates<E>(lv, s.mass_kg), full = rates_of(e);
  if (std::memcmp(&quick, &full, sizeof quick) == 0) lv.rates = &level_rates<E>;
}

/// Key f.level on the mode and altitude of `s` (level_of()).
BADATP_NOINLINE inline void key_level(Flight& f, const State& s, const Mode& md) noexcept {
  LevelCache& lv = f.level;
  const Context& c = f.c;
  lv.keyed = true, lv.md = md, lv.h_m = s.h_m;
  lv.level = false;
  lv.rates = nullptr;
  // On a route only without a weather field (it is read at the position).
  if (!constant_speed(md.law) || (c.path && c.weather)) return;
  const Local& l = f.local(md.segment, s);  // (no field: the flight's own coefficients and atmosphere)
  if (md.law == SpeedLaw::ConstantCas && !(band_of_mode(c, md, l).inc_kt == HUGE_VAL)) return;
  with_law(md.law, [&](auto law) {
    constexpr SpeedLaw L = decltype(law)::value;
    if constexpr (constant_speed(L)) {
      lv.q = query_of<Phase::Cruise, L>(c, s, md, l);
      lv.air = c.memo.air_at(s.h_m, c.k.atm, md.above_trop);
      lv.speed = c.memo.speeds<L>(lv.q);
      lv.eval = with_engine(c.engine, [](auto en) { return &level_eval<L, decltype(en)::value>; });
    }
  });
  lv.q.air = nullptr, lv.q.speed = nullptr;
  lv.bank_rad = 0.0;
  // With wind vectors evaluate() solves the wind triangle at each state's track (level_eval()).
  lv.triangle = c.path && !c.env->wind_vectors.empty();
  lv.wind = lv.triangle ? wind_at(c, s, l) : WindVector{};
  if (c.path && !lv.triangle) {  // the bank of a turn at the TAS in still air (evaluate(): track 0, no wind)
    lv.bank_rad = bank_in_turn(c.path->segments()[static_cast<std::size_t>(md.segment)], lv.speed.vtas, 0.0, WindVector{});
    if (lv.bank_rad != 0.0) lv.q.cos_phi = std::cos(lv.bank_rad);
  }
  lv.wind_mps = c.env->wind.at(s.h_m);
  lv.dT_isa_K = atmosphere_of(c, l).dT_isa_K;
  lv.level = true;
  with_law(md.law, [&](auto law) {
    constexpr SpeedLaw L = decltype(law)::value;
    if constexpr (constant_speed(L)) with_engine(c.engine, [&](auto en) { key_level_rates<L, decltype(en)::value>(c, lv, s); });
  });
}

/// The level flight of a state under a mode (LevelCache), or nullptr where it is none: a cruise
/// mode at a constant speed that the mass does not change (the Mach; a CAS band not based on
/// V_stall), without a route or on one without a weather field (which is read at the position).
/// Kept for the mode and altitude of the last call.
BADATP_ALWAYS_INLINE const LevelCache* level_of(Flight& f, const State& s, const Mode& md) noexcept {
  if (md.phase != Phase::Cruise) return nullptr;
  if (!f.level.matches(md, s.h_m)) key_level(f, s, md);
  return f.level.level ? &f.level : nullptr;
}

/// The right-hand side at a state under a mode (the weather read at it).
inline Eval evaluate(Flight& f, const State& s, const Mode& md) noexcept {
  if (f.last.matches(s, md)) return f.last.e;
  if (const LevelCache* lv = level_of(f, s, md)) return lv->eval(f.c, *lv, s.mass_kg, s.dist_m);
  return evaluate(f.c, s, md, f.local(md.segment, s));
}

/// The sample flags of an evaluation (limits that bound).
inline std::uint32_t limit_flags(const Eval& e) noexcept {
  return (e.v.f.thrust_limited ? kFlagMaxCruiseThrust : 0u) | (e.v.f.accel_limited ? kFlagAccelLimited : 0u) |
         (e.v.f.glide_path ? kFlagGlidePath : 0u);
}


/// The rates of a state under a mode.
inline Deriv deriv(Flight& f, const State& s, const Mode& md) noexcept { return rates_of(evaluate(f, s, md)); }

/// In a constant-speed law the TAS is not a state but follows the mode's schedule at the current h and m.
inline void constrain_speed(Flight& f, State& s, const Mode& md) noexcept {
  if (!constant_speed(md.law)) return;
  if (const LevelCache* lv = level_of(f, s, md)) {
    s.vtas = lv->speed.vtas;
    return;
  }
  const Local& l = f.local(md.segment, s);
  const generic::Coefficients<double>& k = coefficients_of(f.c, l);
  f.c.memo.air_at(s.h_m, k.atm, md.above_trop);  // the speeds' air
  s.vtas = with_phase(md.phase, [&](auto p) {
    return with_law(md.law, [&](auto law) {
      constexpr SpeedLaw L = decltype(law)::value;
      return f.c.memo.speeds<L>(query_of<decltype(p)::value, L>(f.c, s, md, l)).vtas;
    });
  });
}

}  // namespace badatp::detail
