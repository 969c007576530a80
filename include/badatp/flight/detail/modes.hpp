// Internal: the speed bands and the modes of a flight. A state's mode is the discrete part of the
// right-hand side that stays fixed over an integration stage: the phase, the schedule's band (with a
// route's speed limits and a weather field's crossover), the speed law, the configuration, the
// layer of the atmosphere, h_des and the reduced-power cut-off. The integrator locates every change
// of mode inside its step (stepper.hpp).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "badatp/flight/detail/air_along_path.hpp"

namespace badatp::detail {

/// Altitude difference [m] below which a level held is the path's level.
inline constexpr double kLevelTol = 1.0;

/// Where a descent of a flight over a distance ends: at the destination field, or, for a descent
/// before the top of descent (a state that descends to its cleared level: prediction from an observed
/// state), at the intent's cruise level.
inline double descent_floor_m(const FlightFacts<double>& flight, Phase phase, double dist_m, double tod_m) noexcept {
  if (phase == Phase::Descent && dist_m < tod_m && flight.cruise_h_m >= 0) return std::max(flight.cruise_h_m, flight.h_dest_m);
  return flight.floor_h_m;
}

/// The flight's facts at a state on its path: the segment's level to climb to (and hold), and the
/// floor of a step descent (a descent before the top of descent ends at the segment's level).
/// Without a path, a descent before the top of descent ends at the cruise level (descent_floor_m()).
inline FlightFacts<double> facts_at(const Context& c, int segment, const State& s) noexcept {
  FlightFacts<double> f = c.flight;
  if (!c.path) f.floor_h_m = descent_floor_m(c.flight, s.phase, s.dist_m, s.tod_m);
  if (!c.path || segment < 0) return f;
  const PathSegment& g = c.path->segments()[static_cast<std::size_t>(segment)];
  f.cruise_h_m = g.level_h_m;
  if (s.phase == Phase::Descent && s.dist_m < s.tod_m && g.level_h_m >= 0)
    f.floor_h_m = std::max(g.level_h_m, c.flight.h_dest_m);
  return f;
}

/// A schedule band with the speed limits of a path segment: the CAS capped at its CAS limit, the
/// Mach at its Mach limit, and the crossover moved up to that of the CAS limit and the Mach; or the
/// speed a clearance assigned, at every altitude.
inline generic::ScheduleBand<double> capped(generic::ScheduleBand<double> b, const Context& c, int segment,
                                            const Local& l) noexcept {
  if (!c.path || segment < 0) return b;
  const PathSegment& g = c.path->segments()[static_cast<std::size_t>(segment)];
  if (!std::isnan(g.assigned_mach)) {  // an assigned Mach at every altitude
    b.mach = g.assigned_mach;
    b.top = 1.0;
    b.h_trans_m = -HUGE_VAL;
    return b;
  }
  if (!std::isnan(g.assigned_cas_mps)) {  // an assigned CAS at every altitude
    b.inc_kt = HUGE_VAL;
    b.cap_kt = g.assigned_cas_mps / units::kt;
    b.h_trans_m = HUGE_VAL;
    return b;
  }
  if (g.cap_mach < b.mach) {
    b.mach = g.cap_mach;
    // The top band flies the Mach limit from the crossover of its CAS and the limit down (3.2 (g)).
    if (b.top != 0.0 && std::isfinite(b.cap_kt))
      b.h_trans_m = std::min(b.h_trans_m, crossover_altitude_m(b.cap_kt * units::kt, b.mach, atmosphere_of(c, l)));
  }
  if (g.cap_cas_mps < b.cap_kt * units::kt) {
    b.cap_kt = g.cap_cas_mps / units::kt;
    // The Mach band flies the CAS limit up to the crossover of the limit and its Mach (3.2 (g)).
    b.h_trans_m = std::max(b.h_trans_m, crossover_altitude_m(g.cap_cas_mps, b.mach, atmosphere_of(c, l)));
  }
  return b;
}

/// Band i of the schedule of a phase at a state: with the local ΔT_ISA's crossover in a weather
/// field (in Bada37 the crossover altitude moves with ΔT_ISA, 3.2 (g); not in PressureAltitude), and
/// the path segment's speed limits.
inline generic::ScheduleBand<double> band_at(const Context& c, Phase phase, int i, int segment, const Local& l) noexcept {
  generic::ScheduleBand<double> b = schedule_band(c.schedule_of(phase), i);
  if (l.field && b.top != 0.0 && l.atm.model == AtmosphereModel::Bada37) {
    // generic::altitude_at_pressure() of δ_trans·p0 in the local atmosphere, its θ computed once.
    const std::size_t x = Context::index_of(phase);
    const double below = generic::altitude_below_tropopause(c.theta_trans[x], l.k.atm);
    b.h_trans_m = below < l.k.atm.h_trop ? below : generic::crossover_altitude_of_ratio(c.delta_trans[x], l.k.atm);
  }
  return capped(b, c, segment, l);
}

/// The mode of a state (the schedule's band at its altitude, the law from its speed error, ...);
/// `l` localized at the state on its segment (segment_of()).
inline Mode mode_of(const Context& c, const State& s, const Local& l) noexcept {
  Mode md;
  md.phase = s.phase;
  if (s.phase == Phase::Landed) {
    md.config = s.config;
    return md;
  }
  md.segment = segment_of(c, s);
  const generic::Coefficients<double>& k = coefficients_of(c, l);
  const int i = band_of(c.schedule_of(s.phase), s.h_m);
  const generic::ScheduleBand<double> b = band_at(c, s.phase, i, md.segment, l);
  const FlightFacts<double> facts = facts_at(c, md.segment, s);
  const int band = generic::schedule_is_mach(b, s.h_m) ? ScheduledSpeed::kMachBand : i;
  const Air air = c.memo.air_at(s.h_m, k.atm);
  // The state's CAS (EvalMemo::state_cas(): in a CAS band its CAS where the TAS is that CAS's)
  const double cas = band == ScheduledSpeed::kMachBand ? c.memo.cas_of(s.vtas)
                                                       : c.memo.state_cas(s.vtas, generic::band_cas<num::Exact>(b, s.mass_kg));
  const ModeNumbers<double> n = with_phase(s.phase, [&](auto p) {
    return mode_at<decltype(p)::value, num::Exact>(k, b, facts, static_cast<double>(band), s.h_m, s.mass_kg, s.vtas,
                                                   generic::code(s.config), air, cas);
  });
  md.band = band;
  md.law = static_cast<SpeedLaw>(static_cast<int>(n.law));
  md.config = static_cast<Configuration>(static_cast<int>(n.config));
  md.above_trop = n.above_trop != 0.0;
  md.high_descent_thrust = n.high_thrust != 0.0;
  md.reduced = n.reduced != 0.0;
  return md;
}

/// The mode of a state (the weather read at it).
inline Mode mode_of(Flight& f, const State& s) noexcept {
  const Local& l = f.local(s.phase == Phase::Landed ? -1 : segment_of(f.c, s), s);
  return mode_of(f.c, s, l);
}

/// band_of_mode() where the memo does not hold the mode's band (out of line: the memo's hit is
/// inlined at each evaluation).
BADATP_NOINLINE inline const generic::ScheduleBand<double>& band_of_mode_computed(const Context& c, const Mode& md,
                                                                                 const Local& l) noexcept {
  const SpeedSchedule& s = c.schedule_of(md.phase);
  const generic::ScheduleBand<double> b =
      band_at(c, md.phase, md.band == ScheduledSpeed::kMachBand ? s.top() : std::clamp(md.band, 0, s.n - 1), md.segment, l);
  auto& m = c.band_memo;
  if (l.field) return m.field = b;  // (the local ΔT_ISA moves a crossover: not kept)
  m.b = b;
  m.valid = true, m.phase = md.phase, m.band = md.band, m.segment = md.segment;
  return m.b;
}

/// The band of a mode's schedule (the top band for Mach): a reference into the context's memo, valid
/// until the next call.
inline const generic::ScheduleBand<double>& band_of_mode(const Context& c, const Mode& md, const Local& l) noexcept {
  const auto& m = c.band_memo;
  if (!l.field && m.valid && m.phase == md.phase && m.band == md.band && m.segment == md.segment) return m.b;
  return band_of_mode_computed(c, md, l);
}

/// Whether a cruise on a route ends because the path's level is no longer the one held (a step, a
/// constraint released, a clearance). A flight that levelled off at its ceiling does not try a
/// higher level again.
inline bool level_changed(const FlightFacts<double>& facts, const State& s) noexcept {
  return s.phase == Phase::Cruise && facts.cruise_h_m >= 0 &&
         (facts.cruise_h_m < s.cruise_h_m - kLevelTol ||
          (facts.cruise_h_m > s.cruise_h_m + kLevelTol && !(s.flags & kFlagCeiling)));
}

}  // namespace badatp::detail
