// Internal: the sampling of a flown profile: a state's position on its route (locate()) and its
// sample (sample(): the quantities the integrator uses there, with the flags of the limits, the
// envelope and the route).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "badatp/flight/detail/evaluation.hpp"

namespace badatp::detail {

/// Envelope flags of an evaluated state (3.5, 3.6.2): computed for samples only, not in the
/// integrator's right-hand side (the buffet cubic costs more than the rest of an evaluation).
inline std::uint32_t envelope_flags(const Context& c, const State& s, const Eval& e) noexcept {
  std::uint32_t f = 0;
  const Opf& o = c.ac->opf;
  const Configuration config = static_cast<Configuration>(static_cast<int>(e.config));
  // V_min from stall (3.5 (b)) in CAS; above 15,000 ft for jets with buffet data the buffet onset
  // Mach (3.6.2), compared as Mach at the same air (the MAX of 3.6.2 in either unit; no conversion).
  if (e.speed.vcas < min_speed_stall(o, *c.gl, config, s.mass_kg) * (1.0 - 1e-12)) f |= kFlagBelowMinSpeed;
  if (o.engine == EngineType::Jet && o.c_lbo != 0.0 && o.k_buffet != 0.0 && s.h_m > units::ft_to_m(15000.0)) {
    if (below_buffet_onset(o, s.mass_kg, e.air.p, e.speed.mach)) f |= kFlagBelowMinSpeed;  // (or above the buffet ceiling)
  }
  if (e.speed.vcas > units::kt_to_mps(o.vmo_kt) * (1.0 + 1e-12) || e.speed.mach > o.mmo * (1.0 + 1e-12))
    f |= kFlagAboveMaxSpeed;
  return f;
}

/// Set the position of a state on its route (latitude, longitude, track at its distance; the heading
/// from the wind triangle with the TAS as the air speed); nothing without a route. A state outside
/// its weather field's area or time span gets kFlagOutsideWeather.
inline void locate(Flight& f, State& s) noexcept {
  const Context& c = f.c;
  if (!c.path) return;
  const int seg = segment_of(c, s);
  const Local& l = f.local(seg, s);
  const PathPoint p = c.path->position(seg, s.dist_m);
  if (l.field && !l.w.inside) s.flags |= kFlagOutsideWeather;
  s.lat_deg = p.lat_deg;
  s.lon_deg = p.lon_deg;
  s.track_deg = p.track_deg;
  const WindVector w = wind_at(c, s, l);
  // (in still air the triangle's drift is ±0: the heading is the track)
  const bool wind = w.east_mps != 0.0 || w.north_mps != 0.0;
  const double drift =
      s.vtas > 0 && wind ? wind_triangle(s.vtas, p.track_deg * units::deg, w.east_mps, w.north_mps).drift_rad : 0.0;
  s.heading_deg = plus_360_mod_360(p.track_deg - drift / units::deg);
}

/// The limit flags (limit_flags()) of the sample of a state under its mode `md`, without the sample:
/// sample()'s evaluation, kept as sample() keeps it. What a flight that builds only some samples
/// (SampleOutput::PhaseEnds) notes of the others (their kFlagMaxCruiseThrust, for the note).
inline std::uint32_t sample_limit_flags(Flight& f, const State& s, const Mode& md) noexcept {
  const Eval e = evaluate(f, s, md);
  f.last.keep(s, md, e);
  return limit_flags(e);
}

/// The sample of a state: the quantities the integrator uses there.
inline Sample sample(Flight& f, const State& s, const Mode* mode = nullptr) noexcept {
  const Context& c = f.c;
  State q = s;
  if (q.phase == Phase::Landed) q.phase = Phase::Descent;
  const Mode md = mode && s.phase != Phase::Landed ? *mode : mode_of(f, q);
  const Eval e = evaluate(f, q, md);
  f.last.keep(q, md, e);  // (the next step's first stage evaluates it again)
  Sample r{};
  r.t_s = s.t_s;
  r.dist_m = s.dist_m;
  r.h_m = s.h_m;
  r.vcas = e.speed.vcas;
  r.vtas = e.speed.vtas;
  r.mach = e.speed.mach;
  r.ground_speed = e.gs;
  r.rocd_mps = s.phase == Phase::Landed ? 0.0 : e.v.f.rocd_mps;
  const double sin_gamma = generic::sin_path_angle(r.rocd_mps, r.vtas);
  r.gamma_rad = sin_gamma == 0.0 ? sin_gamma : std::asin(sin_gamma);  // (asin(±0) = ±0: level flight needs no call)
  r.mass_kg = s.mass_kg;
  r.fuel_flow_kgps = e.v.f.fuel_kgps;
  r.fuel_kg = s.fuel_kg;
  r.thrust_N = e.v.f.thrust_N;
  r.drag_N = e.v.f.drag_N;
  r.esf = e.v.f.esf;
  r.lat_deg = s.lat_deg;
  r.lon_deg = s.lon_deg;
  r.track_deg = s.track_deg;
  r.heading_deg = s.heading_deg;
  r.bank_deg = e.bank_rad / units::deg;
  r.isa_dev_K = e.dT_isa_K;
  r.wind_east_mps = e.wind.east_mps;
  r.wind_north_mps = e.wind.north_mps;
  r.next_wpt = -1;
  r.config = static_cast<Configuration>(static_cast<int>(e.config));
  r.phase = s.phase;
  r.flags = limit_flags(e) | envelope_flags(c, q, e) | s.flags;
  if (c.path) {
    const PathSegment& g = c.path->segments()[static_cast<std::size_t>(md.segment)];
    r.next_wpt = g.next_wpt;
    if (g.radius_m > 0) r.flags |= kFlagTurn;
    if (g.hold >= 0) r.flags |= kFlagHolding;
    if (g.level_constrained && s.phase == Phase::Cruise && std::fabs(s.h_m - g.level_h_m) <= kLevelTol)
      r.flags |= kFlagConstraint;
    if (e.speed.vcas >= g.cap_cas_mps * (1 - 1e-9) || e.speed.mach >= g.cap_mach * (1 - 1e-9)) r.flags |= kFlagSpeedLimit;
  }
  return r;
}

}  // namespace badatp::detail
