// Internal: the fixed-step integrator behind step(), predict() and the fleet's scalar path
// (trajectory.hpp, fleet.hpp).
//
// Scheme: classical RK4 over a fixed step dt for the state (h, distance, TAS, mass). The right-hand
// side (rhs.hpp) is piecewise: speed bands, CAS/Mach switch, tropopause, configurations, h_des,
// reduced-power cut-off, end of an acceleration, top of climb/descent. At the start of a step the
// discrete *mode* is fixed; if the mode at the end of the step differs, the switching instant is
// located by bisection on the step fraction (probing the step's continuous extension, to 1e-6 of
// the step), the state there is integrated by RK4, and the rest of the step is integrated under the
// new mode, so the scheme keeps its order across switches instead of dropping to first order.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include "badatp/flight/detail/rhs.hpp"
#include "badatp/air/wind.hpp"
#include "badatp/flight/inputs.hpp"
#include "badatp/flight/outputs.hpp"
#include "badatp/flight/state.hpp"
#include "badatp/lateral/path.hpp"
#include "badatp/air/weather.hpp"

namespace badatp::detail {

/// Resolution of the switch location, as a fraction of the step: 1e-6 s at dt = 1 s, a quarter of a
/// millimetre at 250 m/s (20 bisection probes).
inline constexpr double kEventTimeTol = 1e-6;
/// Altitude difference [m] below which a level held is the path's level.
inline constexpr double kLevelTol = 1.0;

/// What a weather field makes local at a state: the coefficients and the atmosphere of the local
/// ΔT_ISA (the environment's plus the field's), the field's weather and the point it was read at.
/// Without a field (`field` false) the flight's own numbers apply and nothing else is set.
struct Local {
  bool field = false;
  generic::Coefficients<double> k;  ///< the coefficients at the local ΔT_ISA (when field)
  Environment atm;                  ///< the local atmosphere (when field)
  Weather w;                        ///< the field's weather (when field)
  PathPoint p;                      ///< the point the field was read at (when field; weather_point())
};

/// What a flight fixes, computed once: the model's coefficients in the flight's atmosphere, the
/// schedules of its three phases, its fields, and its path when it flies a route. Refers to the
/// model, globals, intent, environment and path. In a weather field (on a route) the coefficients
/// that depend on ΔT_ISA and the crossovers are those of the local ΔT_ISA at each evaluation (Local).
struct Context {
  Context(const AircraftModel& a, const Globals& g, const Intent& i, const FlightEnvironment& e,
          const Path* p = nullptr) noexcept
      : ac(&a), gl(&g), intent(&i), env(&e), path(p && !p->segments().empty() ? p : nullptr), engine(a.opf.engine),
        k(generic::coefficients(a, g, e.atmosphere, i.reduced_power, i.expedited_descent)),
        flight{e.h_departure_m, e.h_destination_m, i.cruise_h_m, i.reduced_power ? 1.0 : 0.0, e.h_destination_m},
        x(schedule_crossovers(a, e.atmosphere, i.climb_speeds, i.cruise_speeds, i.descent_speeds)),
        schedule{speed_schedule(a, g, Phase::Climb, x.climb_m, e.h_departure_m, i.climb_speeds),
                 speed_schedule(a, g, Phase::Cruise, x.cruise_m, 0.0, i.cruise_speeds),
                 speed_schedule(a, g, Phase::Descent, x.descent_m, e.h_destination_m, i.descent_speeds)},
        delta_trans{schedule_crossover_ratio(a, Phase::Climb, i.climb_speeds), schedule_crossover_ratio(a, Phase::Cruise, i.cruise_speeds),
                    schedule_crossover_ratio(a, Phase::Descent, i.descent_speeds)},
        weather(path ? e.weather : nullptr) {
    memo.k = k;
    for (std::size_t ph = 0; ph < 3; ++ph)  // as generic::altitude_at_pressure() computes θ for δ_trans·p0
      theta_trans[ph] = std::pow(delta_trans[ph] * constants::p0 / constants::p0, 1.0 / generic::p_exponent);
  }
  const AircraftModel* ac;
  const Globals* gl;
  const Intent* intent;
  const FlightEnvironment* env;
  const Path* path;                 ///< the route's path (nullptr: a distance is flown)
  EngineType engine;
  generic::Coefficients<double> k;  ///< the coefficients of the flight (constant over it)
  FlightFacts<double> flight;
  Crossovers x;                     ///< crossover altitudes of the three schedules
  std::array<SpeedSchedule, 3> schedule;  ///< climb, cruise, descent
  std::array<double, 3> delta_trans;      ///< crossover pressure ratios of the three schedules (ΔT-independent)
  const WeatherField* weather;            ///< the weather field (on a route only), or nullptr
  std::array<double, 3> theta_trans{};    ///< θ = δ_trans^(1/5.25588) of the crossovers (ΔT-independent)
  // The last state read in the weather field (an integration step reads its end state several
  // times: constrained speed, classification, position; and the next step starts there).
  mutable Local memo{};
  mutable int memo_segment = -2;
  mutable double memo_dist = NAN, memo_h = NAN, memo_t = NAN;
  // The exact point of the path at the last anchor where the field was read (weather_point()).
  mutable int anchor_segment = -2;
  mutable double anchor_s = NAN, anchor_north = 0.0, anchor_east = 0.0;
  mutable PathPoint anchor{};
  static std::size_t index_of(Phase p) noexcept { return p == Phase::Climb ? 0 : p == Phase::Cruise ? 1 : 2; }
  const SpeedSchedule& schedule_of(Phase p) const noexcept { return schedule[index_of(p)]; }
};

/// Spacing of the exact points from which weather_point() continues along a straight segment [m].
inline constexpr double kWeatherAnchor_m = 2000.0;

/// The point of the path at distance s where a weather field is read: on a straight segment, the
/// exact point at the last multiple of kWeatherAnchor_m (computed once per anchor) continued along its
/// track on the WGS84 radii of curvature there (less than half a metre off the geodesic, a
/// negligible fraction of a weather grid's spacing); on a turn, and near the poles, the exact point.
/// The value depends only on (segment, s), never on what was read before.
inline PathPoint weather_point(const Context& c, int segment, double s_m) noexcept {
  const PathSegment& g = c.path->segments()[static_cast<std::size_t>(segment)];
  if (g.radius_m > 0) return c.path->position(segment, s_m);
  const double a = std::max(g.s0_m, std::floor(s_m / kWeatherAnchor_m) * kWeatherAnchor_m);
  if (segment != c.anchor_segment || a != c.anchor_s) {
    c.anchor = c.path->position(segment, a);
    c.anchor_segment = segment;
    c.anchor_s = a;
    // Degrees per metre north and east at the anchor: the meridian's and the prime vertical's radii.
    constexpr double ra = 6378137.0, f = 1.0 / 298.257223563, e2 = f * (2.0 - f);
    const double phi = c.anchor.lat_deg * units::deg, sp = std::sin(phi), w = 1.0 - e2 * sp * sp;
    const double n = ra / std::sqrt(w), m = n * (1.0 - e2) / w;
    const double az = c.anchor.track_deg * units::deg;
    c.anchor_north = std::cos(az) / m / units::deg;
    c.anchor_east = std::fabs(c.anchor.lat_deg) < 85.0 ? std::sin(az) / (n * std::cos(phi)) / units::deg : NAN;
  }
  if (std::isnan(c.anchor_east)) return c.path->position(segment, s_m);
  const double d = s_m - a;
  PathPoint p = c.anchor;
  p.lat_deg += d * c.anchor_north;
  p.lon_deg += d * c.anchor_east;
  return p;
}

/// The weather field read at a state on path segment `segment` (the field's clock: the take-off
/// time plus the state's time; at the state's pressure altitude): the Context's memo, valid until
/// the next call with another state (no caller reads the field again while it holds the result).
/// Without a field, or off the path, a Local without a field.
inline const Local& localize(const Context& c, int segment, const State& s) noexcept {
  static const Local none{};
  if (c.weather == nullptr || segment < 0) return none;
  if (segment == c.memo_segment && s.dist_m == c.memo_dist && s.h_m == c.memo_h && s.t_s == c.memo_t) return c.memo;
  Local& l = c.memo;
  l.field = true;
  // (a trial descent may land beyond the destination: the field is read at most at the path's end)
  l.p = weather_point(c, segment, std::min(s.dist_m, c.path->length()));
  const double t = c.env->departure_time_s + s.t_s;
  l.atm = c.env->atmosphere;
  // The field is on pressure levels: read at the state's pressure altitude. In Bada37 that depends
  // on the ΔT_ISA (3.2: p(h) moves with it), so the field is read at the pressure altitude of the
  // environment's ΔT_ISA, then at that of the ΔT_ISA this gives (the local ΔT_ISA varies slowly
  // with altitude: one correction leaves a residual far below the levels' spacing).
  l.w = c.weather->at(l.p.lat_deg, l.p.lon_deg, pressure_altitude_m(s.h_m, l.atm), t);
  if (l.atm.model == AtmosphereModel::Bada37) {
    const Environment first{l.atm.dT_isa_K + l.w.dT_isa_K, AtmosphereModel::Bada37};
    l.w = c.weather->at(l.p.lat_deg, l.p.lon_deg, pressure_altitude_m(s.h_m, first), t);
  }
  l.atm.dT_isa_K += l.w.dT_isa_K;
  generic::set_temperature_deviation(l.k, c.ac->opf, l.atm);  // (memo.k is c.k but for these)
  c.memo_segment = segment;
  c.memo_dist = s.dist_m;
  c.memo_h = s.h_m;
  c.memo_t = s.t_s;
  return l;
}

/// The coefficients at a state: the flight's, or those of the local ΔT_ISA.
inline const generic::Coefficients<double>& coefficients_of(const Context& c, const Local& l) noexcept {
  return l.field ? l.k : c.k;
}
/// The atmosphere at a state: the flight's, or that of the local ΔT_ISA.
inline const Environment& atmosphere_of(const Context& c, const Local& l) noexcept {
  return l.field ? l.atm : c.env->atmosphere;
}
/// The path segment of a state (−1 without a route).
inline int segment_of(const Context& c, const State& s) noexcept { return c.path ? c.path->segment_of(s.dist_m) : -1; }

/// The flight's facts at a state on its path: the segment's level to climb to (and hold), and the
/// floor of a step descent (a descent before the top of descent ends at the segment's level).
inline FlightFacts<double> facts_at(const Context& c, int segment, const State& s) noexcept {
  FlightFacts<double> f = c.flight;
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
    const double below = l.k.atm.T0_p * (1.0 - c.theta_trans[x]) / -constants::kappa_T;
    b.h_trans_m = below < l.k.atm.h_trop ? below : generic::altitude_at_pressure(c.delta_trans[x] * constants::p0, l.k.atm);
  }
  return capped(b, c, segment, l);
}

/// Discrete mode of the right-hand side (constant over an integration stage).
struct Mode {
  Phase phase = Phase::Climb;
  SpeedLaw law = SpeedLaw::ConstantCas;
  int band = 0;
  Configuration config = Configuration::CR;
  bool above_trop = false, high_descent_thrust = false, reduced = false;
  int segment = -1;  ///< the path segment (−1: no route)
  bool operator==(const Mode& o) const noexcept {
    return phase == o.phase && law == o.law && band == o.band && config == o.config && above_trop == o.above_trop &&
           high_descent_thrust == o.high_descent_thrust && reduced == o.reduced && segment == o.segment;
  }
  bool operator!=(const Mode& o) const noexcept { return !(*this == o); }
  /// The mode's numbers (as a block holds them).
  ModeNumbers<double> numbers() const noexcept {
    return {static_cast<double>(band), law_code(law), generic::code(config), above_trop ? 1.0 : 0.0,
            high_descent_thrust ? 1.0 : 0.0, reduced ? 1.0 : 0.0};
  }
};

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
  const Air air = generic::atmosphere(s.h_m, k.atm);
  const double cas = generic::tas_to_cas(s.vtas, air);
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
inline Mode mode_of(const Context& c, const State& s) noexcept {
  const Local& l = localize(c, s.phase == Phase::Landed ? -1 : segment_of(c, s), s);
  return mode_of(c, s, l);
}

/// The physical quantities at one state under one mode.
struct Eval {
  Air air;
  generic::Speeds<double> speed;
  double config;    ///< configuration code
  StageValues<double> v;
  double gs = 0.0;  ///< ground speed [m/s] (with the wind)
  double bank_rad = 0.0;  ///< bank angle [rad] (> 0 in a right turn)
  double dT_isa_K = 0.0;  ///< the ΔT_ISA evaluated at [K]
  WindVector wind{};      ///< the wind of the wind triangle (on a route)
};

/// The band of a mode's schedule (the top band for Mach).
inline generic::ScheduleBand<double> band_of_mode(const Context& c, const Mode& md, const Local& l) noexcept {
  const SpeedSchedule& s = c.schedule_of(md.phase);
  return band_at(c, md.phase, md.band == ScheduledSpeed::kMachBand ? s.top() : std::clamp(md.band, 0, s.n - 1), md.segment, l);
}

/// The air of a state under a mode: in the mode's layer of the atmosphere.
inline Air air_of(const Context& c, const State& s, const Mode& md, const Local& l) noexcept {
  return generic::atmosphere(s.h_m, coefficients_of(c, l).atm, md.above_trop);
}

/// The speeds flown by a state under a mode: its band's in a constant law, else the state's TAS.
inline generic::Speeds<double> speeds_flown(const Context& c, const State& s, const Mode& md, const Air& air,
                                            const Local& l) noexcept {
  if (md.law == SpeedLaw::ConstantMach)
    return scheduled_speeds<SpeedLaw::ConstantMach, num::Exact>(band_of_mode(c, md, l), air, s.mass_kg);
  if (md.law == SpeedLaw::ConstantCas)
    return scheduled_speeds<SpeedLaw::ConstantCas, num::Exact>(band_of_mode(c, md, l), air, s.mass_kg);
  return state_speeds<num::Exact>(air, s.vtas);
}

/// The configuration (code) of a state under a mode: by height above the departure field in
/// climb, clean in cruise, the mode's in descent.
inline double configuration_of(const Context& c, const State& s, const Mode& md) noexcept {
  if (md.phase == Phase::Climb)
    return generic::climb_configuration_of(c.k, s.h_m - c.flight.h_dep_m);
  if (md.phase == Phase::Cruise) return generic::code(Configuration::CR);
  return generic::code(md.config);
}

/// The wind vector at a state on a route: the profile's at its altitude, plus the weather field's at
/// its position and time.
inline WindVector wind_at(const Context& c, const State& s, const Local& l) noexcept {
  WindVector w = c.env->wind_vectors.at(s.h_m);
  if (l.field) {
    w.east_mps += l.w.wind.east_mps;
    w.north_mps += l.w.wind.north_mps;
  }
  return w;
}

/// The bank angle [rad] that flies a turn segment of radius R at the ground speed the wind triangle
/// gives for TAS V (5.3: tan φ = V_gs²/(g R), the rate of turn of eq. 5.3-1 over the ground).
inline double bank_in_turn(const PathSegment& g, double vtas, double track_rad, const WindVector& w) noexcept {
  if (g.radius_m <= 0.0) return 0.0;
  const double gs = wind_triangle(vtas, track_rad, w.east_mps, w.north_mps).ground_speed;
  return g.turn * std::atan(gs * gs / (constants::g0 * g.radius_m));
}

/// The right-hand side at a state under a mode (the mode's laws, band and layer throughout), `l`
/// localized at the state on the mode's segment. On a route the lift carries the bank of a turn
/// (1/cos φ) and the ground speed comes from the wind triangle.
inline Eval evaluate(const Context& c, const State& s, const Mode& md, const Local& l) noexcept {
  Eval e;
  const generic::Coefficients<double>& k = coefficients_of(c, l);
  e.air = air_of(c, s, md, l);
  e.speed = speeds_flown(c, s, md, e.air, l);
  e.config = configuration_of(c, s, md);
  e.dT_isa_K = atmosphere_of(c, l).dT_isa_K;
  const generic::Laws<bool> laws{md.above_trop, md.reduced, md.high_descent_thrust};
  double cos_phi = 1.0, track = 0.0;
  WindVector w{};
  if (c.path) {
    const PathSegment& g = c.path->segments()[static_cast<std::size_t>(md.segment)];
    if (l.field || !c.env->wind_vectors.empty()) {  // in still air the track does not matter
      track = c.path->track_rad(md.segment, s.dist_m);
      w = wind_at(c, s, l);
    }
    e.bank_rad = bank_in_turn(g, e.speed.vtas, track, w);
    cos_phi = std::cos(e.bank_rad);
    e.wind = w;
  }
  e.v = with_mode(md.phase, md.law, c.engine, [&](auto p, auto law, auto en) {
    return stage_values<decltype(p)::value, decltype(law)::value, decltype(en)::value, num::Exact>(
        k, laws, s.h_m, s.mass_kg, e.air, e.speed, md.law == SpeedLaw::ConstantCas, e.config, cos_phi);
  });
  if (c.path)
    e.gs = wind_triangle(e.v.gs_air, track, w.east_mps, w.north_mps).ground_speed + c.env->wind.at(s.h_m);
  else
    e.gs = e.v.gs_air + c.env->wind.at(s.h_m);
  return e;
}

/// The right-hand side at a state under a mode (the weather read at it).
inline Eval evaluate(const Context& c, const State& s, const Mode& md) noexcept {
  const Local& l = localize(c, md.segment, s);
  return evaluate(c, s, md, l);
}

/// The sample flags of an evaluation (limits that bound).
inline std::uint32_t limit_flags(const Eval& e) noexcept {
  return (e.v.f.thrust_limited ? kFlagMaxCruiseThrust : 0u) | (e.v.f.accel_limited ? kFlagAccelLimited : 0u) |
         (e.v.f.glide_path ? kFlagGlidePath : 0u);
}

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
    const double mb = buffet_onset_mach(o, s.mass_kg, e.air.p);
    if (std::isnan(mb) || e.speed.mach < mb * (1.0 - 1e-12)) f |= kFlagBelowMinSpeed;  // NaN: above the buffet ceiling
  }
  if (e.speed.vcas > units::kt_to_mps(o.vmo_kt) * (1.0 + 1e-12) || e.speed.mach > o.mmo * (1.0 + 1e-12))
    f |= kFlagAboveMaxSpeed;
  return f;
}

/// Time derivatives of the integrated state (h, distance, TAS, mass).
struct Deriv {
  double dh, dx, dv, dm;
};

inline Deriv deriv(const Context& c, const State& s, const Mode& md) noexcept {
  const Eval e = evaluate(c, s, md);
  return Deriv{e.v.f.rocd_mps, e.gs, e.v.f.dv_dt, -e.v.f.fuel_kgps};
}

/// In a constant-speed law the TAS is not a state but follows the mode's schedule at the current h and m.
inline void constrain_speed(const Context& c, State& s, const Mode& md) noexcept {
  if (!is_constant(md.law)) return;
  const Local& l = localize(c, md.segment, s);
  s.vtas = speeds_flown(c, s, md, air_of(c, s, md, l), l).vtas;
}

/// One classical RK4 step of length dt under a fixed mode.
/// `k4_dh`, when given, receives the last stage's rate of climb (a cheap estimate of the end state's);
/// `stages`, when given, receives the four stage derivatives (for dense_output()).
inline State rk4(const Context& c, const State& s0, const Mode& md, double dt, double* k4_dh = nullptr,
                 Deriv* stages = nullptr) noexcept {
  auto shifted = [&](const Deriv& d, double f) {
    State s = s0;
    s.h_m += f * dt * d.dh;
    s.dist_m += f * dt * d.dx;
    s.vtas += f * dt * d.dv;
    s.mass_kg += f * dt * d.dm;
    s.t_s += f * dt;  // the stage's time (a wind field may depend on it)
    return s;  // a constant-speed law takes its TAS from the schedule inside evaluate()
  };
  const Deriv k1 = deriv(c, s0, md);
  const Deriv k2 = deriv(c, shifted(k1, 0.5), md);
  const Deriv k3 = deriv(c, shifted(k2, 0.5), md);
  const Deriv k4 = deriv(c, shifted(k3, 1.0), md);
  if (k4_dh) *k4_dh = k4.dh;
  if (stages) {
    stages[0] = k1;
    stages[1] = k2;
    stages[2] = k3;
    stages[3] = k4;
  }
  State s = s0;
  s.h_m += dt / 6.0 * (k1.dh + 2 * k2.dh + 2 * k3.dh + k4.dh);
  s.dist_m += dt / 6.0 * (k1.dx + 2 * k2.dx + 2 * k3.dx + k4.dx);
  s.vtas += dt / 6.0 * (k1.dv + 2 * k2.dv + 2 * k3.dv + k4.dv);
  const double dm = dt / 6.0 * (k1.dm + 2 * k2.dm + 2 * k3.dm + k4.dm);
  s.mass_kg += dm;
  s.fuel_kg -= dm;
  s.t_s += dt;
  constrain_speed(c, s, md);
  return s;
}

/// The state at fraction theta of an RK4 step of length dt from s0 with stage derivatives k, from
/// the step's third-order continuous extension (b1 = θ − 3θ²/2 + 2θ³/3, b2 = b3 = θ² − 2θ³/3,
/// b4 = −θ²/2 + 2θ³/3; θ = 1 gives the step's own end). `dh_dt` receives the interpolant's rate of
/// climb there. Used to locate a switch inside a step without an RK4 step per bisection probe.
inline State dense_output(const Context& c, const State& s0, const Mode& md, const Deriv (&k)[4], double dt,
                          double theta, double* dh_dt) noexcept {
  const double t2 = theta * theta, t3 = t2 * theta;
  const double b1 = theta - 1.5 * t2 + 2.0 / 3.0 * t3, b23 = t2 - 2.0 / 3.0 * t3, b4 = -0.5 * t2 + 2.0 / 3.0 * t3;
  auto y = [&](double Deriv::*f) { return dt * (b1 * (k[0].*f) + b23 * (k[1].*f + k[2].*f) + b4 * (k[3].*f)); };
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
  constrain_speed(c, s, md);
  return s;
}

/// The mode of a state and whether it ends its phase (top of climb: cruise level, h_max/act or a
/// rate of climb below the residual of 3.5; top of descent: s.tod_m; landing: the destination field).
struct Classified {
  Mode mode;
  bool ends_phase = false;
};

/// Whether a cruise on a route ends because the path's level is no longer the one held (a step, a
/// constraint released, a clearance). A flight that levelled off at its ceiling does not try a
/// higher level again.
inline bool level_changed(const FlightFacts<double>& facts, const State& s) noexcept {
  return s.phase == Phase::Cruise && facts.cruise_h_m >= 0 &&
         (facts.cruise_h_m < s.cruise_h_m - kLevelTol ||
          (facts.cruise_h_m > s.cruise_h_m + kLevelTol && !(s.flags & kFlagCeiling)));
}

/// `rocd_hint`: an estimate of the state's rate of climb; when it is well above the residual the
/// exact evaluation of the ceiling test is skipped.
inline Classified classify(const Context& c, const State& s, double rocd_hint = std::nan("")) noexcept {
  const Local& l = localize(c, s.phase == Phase::Landed ? -1 : segment_of(c, s), s);
  Classified r{mode_of(c, s, l), false};
  if (s.phase == Phase::Landed) return r;
  const FlightFacts<double> facts = facts_at(c, r.mode.segment, s);
  r.ends_phase = with_phase(s.phase, [&](auto p) {
    return reaches_phase_end<decltype(p)::value>(coefficients_of(c, l), facts, s.h_m, s.dist_m, s.mass_kg, s.tod_m);
  });
  // On a route a level held in cruise ends where the path's level changes (a step, a constraint).
  // On a route the top of descent ends a step climb too (the landing distance then grows
  // continuously with the top of descent, and a step after it is not flown).
  if (c.path && s.phase == Phase::Climb && !r.ends_phase) r.ends_phase = s.dist_m >= s.tod_m;
  if (c.path && !r.ends_phase) r.ends_phase = level_changed(facts, s);
  if (s.phase == Phase::Climb && !r.ends_phase && r.mode.law != SpeedLaw::Accelerate &&
      !(rocd_hint > 2.0 * kResidualRocMps))
    r.ends_phase = evaluate(c, s, r.mode, l).v.f.rocd_mps < kResidualRocMps;  // 3.5: residual ROC
  return r;
}

/// Apply the phase change of a state that ends its phase. On a route, a cruise may end in a climb or
/// a descent to the path's next level, and such a descent ends in cruise at that level.
inline void next_phase(const Context& c, State& s) noexcept {
  const FlightFacts<double> f = facts_at(c, c.path ? c.path->segment_of(s.dist_m) : -1, s);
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

/// Set the position of a state on its route (latitude, longitude, track at its distance; the heading
/// from the wind triangle with the TAS as the air speed); nothing without a route. A state outside
/// its weather field's area or time span gets kFlagOutsideWeather.
inline void locate(const Context& c, State& s) noexcept {
  if (!c.path) return;
  const int seg = c.path->segment_of(s.dist_m);
  const Local& l = localize(c, seg, s);
  const PathPoint p = c.path->position(seg, s.dist_m);
  if (l.field && !l.w.inside) s.flags |= kFlagOutsideWeather;
  s.lat_deg = p.lat_deg;
  s.lon_deg = p.lon_deg;
  s.track_deg = p.track_deg;
  const WindVector w = wind_at(c, s, l);
  const double drift = s.vtas > 0 ? wind_triangle(s.vtas, p.track_deg * units::deg, w.east_mps, w.north_mps).drift_rad : 0.0;
  s.heading_deg = std::fmod(p.track_deg - drift / units::deg + 360.0, 360.0);
}

/// Advance `s` by up to `dt` under the piecewise law, locating every switch inside the interval by
/// bisection. With `stop_on_phase`, return right after a phase change (top of climb, top of descent,
/// landing) and, on a route, after a change of path segment (so that a profile has a sample at each
/// turn's ends and waypoint). Returns the time advanced. `final_mode`, when given, receives mode_of()
/// of the final state.
inline double advance(const Context& c, State& s, double dt, bool stop_on_phase, Mode* final_mode = nullptr) noexcept {
  double left = dt;
  int events = 0;
  constexpr int kMaxEvents = 16;  // bound on switches per step (a chattering law cannot hang the step)
  Mode md = mode_of(c, s);
  while (left > 0.0 && s.phase != Phase::Landed) {
    constrain_speed(c, s, md);
    double hint;
    Deriv k[4];
    const State end = rk4(c, s, md, left, &hint, k);
    const Classified ce = classify(c, end, hint);
    // After kMaxEvents switches in one step, mode changes are taken at the step's end, but a phase
    // end (top of climb/descent, landing) is always located.
    if (!ce.ends_phase && (ce.mode == md || events >= kMaxEvents)) {
      s = end;
      s.config = ce.mode.config;
      // mode_of(s) is ce.mode: only the sticky descent configuration reads s.config, and it is
      // idempotent (the configuration it returns gives itself again).
      if (final_mode) *final_mode = ce.mode;
      locate(c, s);
      return dt;
    }
    // Bisection on the step fraction for the first point where the mode changes or the phase ends,
    // probing the step's continuous extension (one classification per probe, no RK4 step); the
    // state at the switch is then integrated by RK4 from the step's start.
    double lo = 0.0, hi = left;
    Classified ch = ce;
    for (int it = 0; it < 48 && hi - lo > kEventTimeTol * dt; ++it) {
      const double mid = 0.5 * (lo + hi);
      const State sm = dense_output(c, s, md, k, left, mid / left, &hint);
      const Classified cm = classify(c, sm, hint);
      if (cm.ends_phase || (cm.mode != md && events < kMaxEvents)) {
        hi = mid;
        ch = cm;
      } else {
        lo = mid;
      }
    }
    const int segment = md.segment;
    s = rk4(c, s, md, hi);
    left -= hi;
    ++events;
    md = ch.mode;
    s.config = md.config;
    if (ch.ends_phase) {
      next_phase(c, s);
      md = mode_of(c, s);
      if (stop_on_phase) break;
    } else if (stop_on_phase && c.path && md.segment != segment) {
      break;
    }
  }
  if (final_mode) *final_mode = mode_of(c, s);  // the switch was located on the continuous extension
  locate(c, s);
  return dt - left;
}

/// The sample of a state: the quantities the integrator uses there.
inline Sample sample(const Context& c, const State& s) noexcept {
  State q = s;
  if (q.phase == Phase::Landed) q.phase = Phase::Descent;
  const Mode md = mode_of(c, q);
  const Eval e = evaluate(c, q, md);
  Sample r{};
  r.t_s = s.t_s;
  r.dist_m = s.dist_m;
  r.h_m = s.h_m;
  r.vcas = e.speed.vcas;
  r.vtas = e.speed.vtas;
  r.mach = e.speed.mach;
  r.ground_speed = e.gs;
  r.rocd_mps = s.phase == Phase::Landed ? 0.0 : e.v.f.rocd_mps;
  r.gamma_rad = std::asin(std::clamp(r.rocd_mps / r.vtas, -1.0, 1.0));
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
