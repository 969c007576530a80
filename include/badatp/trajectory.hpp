// Trajectory predictor: fixed-step integration of the total-energy model (BADA 3.7 eq. 3.1-1 … 3.1-8)
// along the airline procedures of section 4, from take-off to landing.
//
// Scheme: classical RK4 over a fixed step dt for the state (h, distance, TAS, mass). The right-hand
// side is piecewise (speed bands, CAS/Mach switch, tropopause, configurations, h_des, reduced-power
// cut-off, end of an acceleration, top of climb/descent, landing). At the start of a step the
// discrete *mode* is fixed; if the mode at the end of the step differs, the switching instant is
// located by bisection on the step fraction (probing the step's continuous extension, to 1e-6 of
// the step), the state there is integrated by RK4, and the rest of the step is integrated under the
// new mode, so the scheme keeps its order across switches instead of dropping to first order.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "badatp/point.hpp"

namespace badatp {

/// Bit flags of a sample: a limit bound or was violated.
enum SampleFlag : std::uint32_t {
  kFlagBelowMinSpeed = 1u << 0,     ///< CAS below V_min (stall, buffet above 15,000 ft for jets) (3.5, 3.6.2)
  kFlagAboveMaxSpeed = 1u << 1,     ///< CAS above VMO or Mach above MMO (3.5)
  kFlagMaxCruiseThrust = 1u << 2,   ///< cruise drag above (T_cruise)_MAX (3.7-8): thrust capped
  kFlagCeiling = 1u << 3,           ///< the climb levelled off below the intended cruise level
  kFlagAccelLimited = 1u << 4,      ///< the longitudinal acceleration limit (5.2-1) bound
  kFlagGlidePath = 1u << 5,         ///< approach/landing flown on the 3° path (thrust from case (c) of 3.1)
};

/// Along-track wind as a function of altitude: piecewise linear in a table, constant beyond it.
struct WindProfile {
  std::vector<double> h_m;          ///< increasing altitudes [m]
  std::vector<double> tailwind_mps; ///< tailwind (>0) or headwind (<0) [m/s]
  /// Tailwind [m/s] at altitude h [m]; 0 for an empty table.
  double at(double h) const noexcept {
    if (h_m.empty()) return 0.0;
    if (h <= h_m.front()) return tailwind_mps.front();
    if (h >= h_m.back()) return tailwind_mps.back();
    const auto it = std::upper_bound(h_m.begin(), h_m.end(), h);
    const std::size_t i = static_cast<std::size_t>(it - h_m.begin());
    const double f = (h - h_m[i - 1]) / (h_m[i] - h_m[i - 1]);
    return tailwind_mps[i - 1] + f * (tailwind_mps[i] - tailwind_mps[i - 1]);
  }
  static WindProfile constant(double tailwind_mps) { return WindProfile{{0.0}, {tailwind_mps}}; }
};

/// Everything about the flight that is not the aircraft or the intent.
struct FlightEnvironment {
  Environment atmosphere{};      ///< ΔT_ISA and atmosphere model
  WindProfile wind{};            ///< along-track wind
  double h_departure_m = 0.0;    ///< departure field elevation [m]
  double h_destination_m = 0.0;  ///< destination field elevation [m]
};

/// What the flight is asked to do.
struct Intent {
  double cruise_h_m = -1.0;       ///< cruise altitude [m]; < 0: the highest reachable (h_max/act, eq. 3.5-1)
  double distance_m = 0.0;        ///< ground distance from departure to destination [m]
  double tod_distance_m = -1.0;   ///< explicit top-of-descent distance [m]; < 0: solved so the flight lands at distance_m
  double takeoff_mass_kg = -1.0;  ///< take-off mass [kg]; < 0: m_ref
  SpeedOverride climb_speeds{}, cruise_speeds{}, descent_speeds{};  ///< APF overrides (section 4)
  bool reduced_power = true;      ///< reduced climb power (3.8)
  bool expedited_descent = false; ///< drag × C_des,exp in descent (5.4)
};

/// State of one aircraft: plain data the caller owns, copies and rolls back.
struct State {
  double t_s = 0.0;        ///< time since take-off [s]
  double dist_m = 0.0;     ///< along-track ground distance [m]
  double h_m = 0.0;        ///< altitude [m]
  double vtas = 0.0;       ///< true airspeed [m/s]
  double mass_kg = 0.0;    ///< mass [kg]
  double fuel_kg = 0.0;    ///< fuel used [kg]
  Phase phase = Phase::Climb;
  Configuration config = Configuration::TO;  ///< configuration flown (3.5); in descent it never goes back
  double cruise_h_m = 0.0; ///< altitude held in cruise [m] (set at top of climb)
  double tod_m = 0.0;      ///< top-of-descent distance [m] used by step()
  std::uint32_t flags = 0; ///< sticky flags (kFlagCeiling once the climb levelled off early)
};

/// One recorded point of a profile (SI).
struct Sample {
  double t_s, dist_m, h_m, vcas, vtas, mach, ground_speed, rocd_mps, gamma_rad, mass_kg;
  double fuel_flow_kgps, fuel_kg, thrust_N, drag_N, esf;
  Configuration config;
  Phase phase;
  std::uint32_t flags;
};

namespace detail {

/// Discrete mode of the right-hand side (constant over an integration stage).
struct Mode {
  Phase phase = Phase::Climb;
  SpeedLaw law = SpeedLaw::ConstantCas;
  int band = 0;
  Configuration config = Configuration::CR;
  bool above_trop = false, high_descent_thrust = false, reduced = false;
  bool operator==(const Mode& o) const noexcept {
    return phase == o.phase && law == o.law && band == o.band && config == o.config && above_trop == o.above_trop &&
           high_descent_thrust == o.high_descent_thrust && reduced == o.reduced;
  }
  bool operator!=(const Mode& o) const noexcept { return !(*this == o); }
};

struct Context {
  Context(const AircraftModel& a, const Globals& g, const Intent& i, const FlightEnvironment& e) noexcept
      : ac(a), gl(g), intent(i), env(e),
        x(schedule_crossovers(a, e.atmosphere, i.climb_speeds, i.cruise_speeds, i.descent_speeds)),
        h_trop(tropopause_m(e.atmosphere)), h_des(descent_thrust_altitude_m(a.opf, g)) {}
  /// With the flight constants precomputed (a fleet keeps them per aircraft).
  Context(const AircraftModel& a, const Globals& g, const Intent& i, const FlightEnvironment& e, const Crossovers& xo,
          double trop, double des) noexcept
      : ac(a), gl(g), intent(i), env(e), x(xo), h_trop(trop), h_des(des) {}
  const AircraftModel& ac;
  const Globals& gl;
  const Intent& intent;
  const FlightEnvironment& env;
  Crossovers x;     ///< crossover altitudes of the three schedules (constant over a flight)
  double h_trop;    ///< tropopause altitude [m]
  double h_des;     ///< altitude of the descent thrust change [m]
};

/// Residual rate of climb defining the ceiling (3.5 (a): h_max allows about 300 fpm of residual ROC).
inline constexpr double kResidualRocMps = 300.0 * units::fpm;
/// Speed tolerance [m/s] within which an acceleration counts as complete (the switch is located by
/// bisection to far better than this; this only decides the law at a step start).
inline constexpr double kSpeedTol = 1e-6;
/// Resolution of the switch location, as a fraction of the step: 1e-6 s at dt = 1 s, a quarter of a
/// millimetre at 250 m/s (20 bisection probes).
inline constexpr double kEventTimeTol = 1e-6;

inline ScheduledSpeed target_speed(const Context& c, Phase ph, double h, double m) noexcept {
  switch (ph) {
    case Phase::Climb:
      return climb_speed_at(c.ac, c.gl, h, m, c.x.climb_m, c.env.h_departure_m, c.intent.climb_speeds);
    case Phase::Cruise: return cruise_speed_at(c.ac, h, c.x.cruise_m, c.intent.cruise_speeds);
    default:
      return descent_speed_at(c.ac, c.gl, h, m, c.x.descent_m, c.env.h_destination_m, c.intent.descent_speeds);
  }
}

/// TAS [m/s] of a scheduled speed at altitude h.
inline double scheduled_tas(const ScheduledSpeed& s, double h, const Environment& env) noexcept {
  const Air air = atmosphere(h, env);
  return s.is_mach ? mach_to_tas(s.mach, air) : cas_to_tas(s.vcas, air);
}

/// The physical quantities at one state under one mode.
struct Eval {
  PointPerformance p;   ///< thrust, drag, fuel, ESF, ROCD, speeds, configuration
  double dv_dt = 0.0;   ///< TAS rate [m/s^2] (0 for constant-speed laws)
  double gs = 0.0;      ///< ground speed [m/s]
  std::uint32_t flags = 0;
};

inline Eval evaluate(const Context& c, const State& s, const Mode& md) noexcept {
  const Environment& atm = c.env.atmosphere;
  Eval e;
  const double h = s.h_m, m = s.mass_kg;
  const Phase ph = md.phase;
  PointOptions opt;
  opt.h_field_m = md.phase == Phase::Climb ? c.env.h_departure_m : c.env.h_destination_m;
  opt.reduced_power = c.intent.reduced_power;
  opt.expedited = c.intent.expedited_descent;
  opt.force_config = md.phase == Phase::Descent;
  opt.config = md.config;
  const bool constant = md.law == SpeedLaw::ConstantCas || md.law == SpeedLaw::ConstantMach;
  // The speed flown: the schedule's (constant laws) or the state's TAS (accelerations).
  // A stage that has crossed into the next speed band (only inside a step that the event search
  // is about to cut) keeps the state's speed rather than jumping to the next band's.
  ScheduledSpeed spd = target_speed(c, md.phase, h, m);
  if (!constant || spd.band != md.band) spd = ScheduledSpeed{false, tas_to_cas(s.vtas, atmosphere(h, atm)), 0.0, spd.band};
  e.p = point_at_speed(c.ac, c.gl, ph, h, m, spd, atm, opt);
  const double a_max = c.gl.a_l_max_civ_fps2 * units::ft;  // eq. 5.2-1
  const double tr = temperature_ratio(e.p.air, atm);
  if (md.phase == Phase::Cruise) {
    const double t_max = e.p.max_cruise_thrust_N;
    if (constant) {
      // T = D, capped at (T_cruise)_MAX (3.7.2, eq. 3.7-8); the speed is held and the sample flagged.
      if (e.p.thrust_limited) {
        e.flags |= kFlagMaxCruiseThrust;
        e.p.thrust_N = t_max;
      }
    } else {
      // Level acceleration/deceleration to the cruise speed within the limit of eq. 5.2-1.
      const double a = md.law == SpeedLaw::Accelerate ? std::min(a_max, (t_max - e.p.drag_N) / m) : -a_max;
      if (md.law == SpeedLaw::Accelerate && a == a_max) e.flags |= kFlagAccelLimited;
      // Max cruise thrust barely above the drag: the schedule's speed is (almost) out of reach.
      if (md.law == SpeedLaw::Accelerate && t_max - e.p.drag_N < 1e-3 * m * a_max) e.flags |= kFlagMaxCruiseThrust;
      e.p.thrust_N = std::max(0.0, e.p.drag_N + m * a);
      e.dv_dt = (e.p.thrust_N - e.p.drag_N) / m;
    }
    // eq. 3.9-5; throttled back to decelerate, never below idle (eq. 3.9-4)
    e.p.fuel_kgps = cruise_fuel_flow(c.ac.opf, e.p.thrust_N, e.p.vtas);
    if (md.law == SpeedLaw::Decelerate) e.p.fuel_kgps = std::max(e.p.fuel_kgps, idle_fuel_flow(c.ac.opf, h));
    e.p.rocd_mps = 0.0;
    e.p.esf = 1.0;
  } else if (constant && md.phase == Phase::Descent &&
             (e.p.config == Configuration::AP || e.p.config == Configuration::LD)) {
    // C_Tdes,app and C_Tdes,ld are set to give a 3° descent gradient (3.7.3 note); away from the
    // reference mass that fixed thrust fraction can give a shallower path or even a climb, and the
    // descent would never end. Where it is shallower than 3°, fly the 3° path with the thrust of
    // control case (c) of 3.1 (speed and ROCD given), never below zero or above max climb thrust.
    const double rocd_3deg = -e.p.vtas * std::sin(3.0 * units::deg);
    if (e.p.rocd_mps > rocd_3deg) {
      const double t_max = max_climb_thrust(c.ac.opf, h, e.p.vtas, atm.dT_isa_K);
      const double t = std::clamp(thrust_for_rocd(rocd_3deg, e.p.drag_N, e.p.vtas, m, e.p.esf, tr), 0.0, t_max);
      e.p.thrust_N = t;
      e.p.rocd_mps = rocd_total_energy(t, e.p.drag_N, e.p.vtas, m, e.p.esf, 1.0, tr);  // eq. 3.1-4
      e.p.fuel_kgps = descent_fuel_flow(c.ac.opf, e.p.config, h, t, e.p.vtas);         // 3.9
      e.flags |= kFlagGlidePath;
    }
  } else if (!constant) {
    // Acceleration (climb) or deceleration (descent) with the constant ESF of 3.1, limited by 5.2-1.
    const Phase dir = md.phase == Phase::Climb ? Phase::Climb : Phase::Descent;
    if (md.phase == Phase::Descent && md.law == SpeedLaw::Decelerate) {
      // Decelerations in descent are flown at idle (C_Tdes,low, eq. 3.7-10): the approach and landing
      // thrust fractions (3.7-11, 3.7-12) can equal the drag at low mass and would never slow down.
      const double t_idle = c.ac.opf.ctdes_low * max_climb_thrust(c.ac.opf, h, e.p.vtas, atm.dT_isa_K);
      if (t_idle < e.p.thrust_N) {
        e.p.thrust_N = t_idle;
        e.p.fuel_kgps = descent_fuel_flow(c.ac.opf, e.p.config, h, t_idle, e.p.vtas);  // 3.9
      }
    }
    const double f = energy_share_factor(md.law, e.p.mach, md.above_trop, dir);
    const double power = (e.p.thrust_N - e.p.drag_N) * e.p.vtas * e.p.cpow_red;  // 3.8-2
    double dv = (1.0 - f) * power / (m * e.p.vtas);                              // eq. 3.1-1 with f{M}
    if (std::fabs(dv) > a_max) {
      dv = std::copysign(a_max, dv);
      e.flags |= kFlagAccelLimited;
    }
    e.dv_dt = dv;
    e.p.esf = f;
    e.p.rocd_mps = tr * (power - m * e.p.vtas * dv) / (m * constants::g0);  // eq. 3.1-1 solved for dh/dt
  }
  // Ground speed: V cos γ + tailwind with sin γ = ROCD/V (eq. 5.2-3); cos(asin x) = sqrt(1 − x²)
  // needs no transcendental call (the fleet kernel uses the same expression, bit for bit).
  const double sin_gamma = std::clamp(e.p.rocd_mps / e.p.vtas, -1.0, 1.0);
  e.gs = e.p.vtas * std::sqrt(1.0 - sin_gamma * sin_gamma) + c.env.wind.at(h);
  return e;
}

/// Envelope flags of an evaluated state (3.5, 3.6.2): computed for samples only, not in the
/// integrator's right-hand side (the buffet cubic costs more than the rest of an evaluation).
inline std::uint32_t envelope_flags(const Context& c, const State& s, const Eval& e) noexcept {
  std::uint32_t f = 0;
  const Opf& o = c.ac.opf;
  // V_min from stall (3.5-2/3.5-3) in CAS; above 15,000 ft for jets with buffet data the buffet onset
  // Mach (3.6-6), compared as Mach at the same air (the MAX of 3.6.2 in either unit; no conversion).
  if (e.p.vcas < min_speed_stall(o, c.gl, e.p.config, s.mass_kg) * (1.0 - 1e-12)) f |= kFlagBelowMinSpeed;
  if (o.engine == EngineType::Jet && o.c_lbo != 0.0 && o.k_buffet != 0.0 && s.h_m > units::ft_to_m(15000.0)) {
    const double mb = buffet_onset_mach(o, s.mass_kg, e.p.air.p);
    if (std::isnan(mb) || e.p.mach < mb * (1.0 - 1e-12)) f |= kFlagBelowMinSpeed;  // NaN: above the buffet ceiling
  }
  if (e.p.vcas > units::kt_to_mps(c.ac.opf.vmo_kt) * (1.0 + 1e-12) || e.p.mach > c.ac.opf.mmo * (1.0 + 1e-12))
    f |= kFlagAboveMaxSpeed;
  return f;
}

inline Mode mode_of(const Context& c, const State& s) noexcept {
  Mode md;
  md.phase = s.phase;
  const Environment& atm = c.env.atmosphere;
  const ScheduledSpeed t = target_speed(c, s.phase, s.h_m, s.mass_kg);
  md.band = t.band;
  const Air air = atmosphere(s.h_m, atm);
  const double cas = tas_to_cas(s.vtas, air);
  // Speed error in the target's own measure (Mach scaled by a0 so the tolerance is in m/s).
  const double err = t.is_mach ? (tas_to_mach(s.vtas, air) - t.mach) * speed_of_sound(constants::T0) : cas - t.vcas;
  if (err < -kSpeedTol) md.law = SpeedLaw::Accelerate;
  else if (err > kSpeedTol) md.law = SpeedLaw::Decelerate;
  else md.law = t.is_mach ? SpeedLaw::ConstantMach : SpeedLaw::ConstantCas;
  md.above_trop = s.h_m >= c.h_trop;
  if (s.phase == Phase::Climb) {
    md.config = climb_configuration(s.h_m - c.env.h_departure_m, c.gl);
    md.reduced = c.intent.reduced_power &&
                 s.h_m < 0.8 * max_altitude_m(c.ac.opf, s.mass_kg, atm.dT_isa_K);  // 3.8 cut-off
  } else if (s.phase == Phase::Descent) {
    // 3.5 by altitude and speed; once extended, flaps are not retracted in descent (a speed on the
    // threshold, e.g. the piston's V_dDES,6 schedule equal to V_min,AP + 10 kt, would otherwise flap).
    const Configuration rule = descent_configuration(s.h_m - c.env.h_destination_m, cas, s.mass_kg, c.ac.opf, c.gl);
    const bool extended = s.config == Configuration::AP || s.config == Configuration::LD;
    md.config = extended && static_cast<int>(s.config) > static_cast<int>(rule) ? s.config : rule;
    md.high_descent_thrust = s.h_m > c.h_des;
  }
  return md;
}

struct Deriv {
  double dh, dx, dv, dm;
};

inline Deriv deriv(const Context& c, const State& s, const Mode& md) noexcept {
  const Eval e = evaluate(c, s, md);
  return Deriv{e.p.rocd_mps, e.gs, e.dv_dt, -e.p.fuel_kgps};
}

/// In a constant-speed law the TAS is not a state but follows the schedule at the current h and m.
inline void constrain_speed(const Context& c, State& s, const Mode& md) noexcept {
  if (md.law == SpeedLaw::ConstantCas || md.law == SpeedLaw::ConstantMach) {
    const ScheduledSpeed t = target_speed(c, md.phase, s.h_m, s.mass_kg);
    if (t.band == md.band) s.vtas = scheduled_tas(t, s.h_m, c.env.atmosphere);
  }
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

/// `rocd_hint`: an estimate of the state's rate of climb; when it is well above the residual the
/// exact evaluation of the ceiling test is skipped.
inline Classified classify(const Context& c, const State& s, double rocd_hint = std::nan("")) noexcept {
  Classified r{mode_of(c, s), false};
  switch (s.phase) {
    case Phase::Climb: {
      const double h_max = max_altitude_m(c.ac.opf, s.mass_kg, c.env.atmosphere.dT_isa_K);  // eq. 3.5-1
      const double target = c.intent.cruise_h_m < 0 ? h_max : std::min(c.intent.cruise_h_m, h_max);
      r.ends_phase = s.h_m >= target - 1e-6;
      if (!r.ends_phase && r.mode.law != SpeedLaw::Accelerate && !(rocd_hint > 2.0 * kResidualRocMps))
        r.ends_phase = evaluate(c, s, r.mode).p.rocd_mps < kResidualRocMps;  // 3.5: residual ROC
      break;
    }
    case Phase::Cruise: r.ends_phase = s.dist_m >= s.tod_m; break;
    case Phase::Descent: r.ends_phase = s.h_m <= c.env.h_destination_m; break;
    default: break;
  }
  return r;
}

/// Apply the phase change of a state that ends its phase.
inline void next_phase(const Context& c, State& s) noexcept {
  switch (s.phase) {
    case Phase::Climb:
      if (c.intent.cruise_h_m >= 0 && s.h_m < c.intent.cruise_h_m - 1.0) s.flags |= kFlagCeiling;
      s.cruise_h_m = s.h_m;
      s.phase = Phase::Cruise;
      break;
    case Phase::Cruise: s.phase = Phase::Descent; break;
    case Phase::Descent:
      s.h_m = std::max(s.h_m, c.env.h_destination_m);
      s.phase = Phase::Landed;
      break;
    default: break;
  }
}

}  // namespace detail

namespace detail {
/// Advance `s` by up to `dt` under the piecewise law, locating every switch inside the interval by
/// bisection. With `stop_on_phase`, return right after a phase change (top of climb, top of descent,
/// landing). Returns the time advanced. `final_mode`, when given, receives mode_of() of the final state.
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
    s = rk4(c, s, md, hi);
    left -= hi;
    ++events;
    md = ch.mode;
    s.config = md.config;
    if (ch.ends_phase) {
      next_phase(c, s);
      md = mode_of(c, s);
      if (stop_on_phase) break;
    }
  }
  if (final_mode) *final_mode = mode_of(c, s);  // the switch was located on the continuous extension
  return dt - left;
}
}  // namespace detail

/// Advance `s` by one fixed step dt [s] (> 0, finite; std::invalid_argument otherwise). Switches
/// inside the step (speed bands, end of an acceleration, configuration, tropopause, h_des,
/// reduced-power cut-off, top of climb, top of descent at s.tod_m, landing) are located by bisection
/// and the rest of the step is flown under the new law. A landed state does not move. No allocation.
inline void step(const AircraftModel& ac, const Globals& gl, State& s, const Intent& intent,
                 const FlightEnvironment& env, double dt) {
  if (!(dt > 0.0) || !std::isfinite(dt)) throw std::invalid_argument("badatp::step: dt must be a positive finite time");
  const detail::Context c(ac, gl, intent, env);
  detail::advance(c, s, dt, false);
}

namespace detail {
inline Sample sample(const Context& c, const State& s) noexcept {
  State q = s;
  if (q.phase == Phase::Landed) q.phase = Phase::Descent;
  const Mode md = mode_of(c, q);
  const Eval e = evaluate(c, q, md);
  Sample r{};
  r.t_s = s.t_s;
  r.dist_m = s.dist_m;
  r.h_m = s.h_m;
  r.vcas = e.p.vcas;
  r.vtas = e.p.vtas;
  r.mach = e.p.mach;
  r.ground_speed = e.gs;
  r.rocd_mps = s.phase == Phase::Landed ? 0.0 : e.p.rocd_mps;
  r.gamma_rad = std::asin(std::clamp(r.rocd_mps / r.vtas, -1.0, 1.0));
  r.mass_kg = s.mass_kg;
  r.fuel_flow_kgps = e.p.fuel_kgps;
  r.fuel_kg = s.fuel_kg;
  r.thrust_N = e.p.thrust_N;
  r.drag_N = e.p.drag_N;
  r.esf = e.p.esf;
  r.config = md.phase == Phase::Cruise ? Configuration::CR : e.p.config;
  r.phase = s.phase;
  r.flags = e.flags | envelope_flags(c, q, e) | s.flags;
  return r;
}
}  // namespace detail

/// The sample of a state (the quantities the integrator uses at that state).
inline Sample sample_of(const AircraftModel& ac, const Globals& gl, const State& s, const Intent& intent,
                        const FlightEnvironment& env) noexcept {
  return detail::sample(detail::Context(ac, gl, intent, env), s);
}

/// Why a prediction could not produce a complete profile.
struct PredictionError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Totals of one phase.
struct PhaseTotals {
  double time_s = 0, distance_m = 0, fuel_kg = 0;
};

/// A whole predicted profile.
struct Prediction {
  std::vector<Sample> samples;
  double toc_t_s = 0, toc_dist_m = 0, tod_t_s = 0, tod_dist_m = 0;
  double cruise_h_m = 0;          ///< altitude of the cruise (may be below the intent: see ceiling_limited)
  bool ceiling_limited = false;   ///< the climb levelled off below the intended cruise level
  std::string note;               ///< human-readable remarks (ceiling, capped thrust)
  PhaseTotals climb, cruise, descent;
  double landing_error_m = 0;     ///< landing distance − intended distance
};

namespace detail {

inline State initial_state(const AircraftModel& ac, const Globals& gl, const Intent& intent,
                           const FlightEnvironment& env) {
  State s;
  s.h_m = env.h_departure_m;
  s.mass_kg = intent.takeoff_mass_kg > 0 ? intent.takeoff_mass_kg : ac.opf.m_ref_t * units::tonne;
  s.phase = Phase::Climb;
  s.tod_m = HUGE_VAL;
  const Context c(ac, gl, intent, env);
  s.vtas = scheduled_tas(target_speed(c, Phase::Climb, s.h_m, s.mass_kg), s.h_m, env.atmosphere);
  return s;
}

/// Fly from `s` on the fixed step grid until its phase becomes `until` (or landed), recording a
/// sample per step and one exactly at each phase change when `out` is given. Bounded in time:
/// throws PredictionError if the phase does not end within max_time_s.
inline void fly(const AircraftModel& ac, const Globals& gl, State& s, const Intent& intent,
                const FlightEnvironment& env, double dt, Phase until, std::vector<Sample>* out,
                double max_time_s) {
  const Context c(ac, gl, intent, env);
  const double t_end = s.t_s + max_time_s;
  double left = dt;
  while (s.phase != until && s.phase != Phase::Landed) {
    const Phase before = s.phase;
    left -= advance(c, s, left, true);
    if (out) out->push_back(sample(c, s));
    if (!(left > 1e-9 * dt) || s.phase == before) left = dt;
    if (!(s.t_s < t_end) || !std::isfinite(s.h_m) || !std::isfinite(s.dist_m) || !std::isfinite(s.vtas))
      throw PredictionError("the profile did not converge: the " +
                            std::string(to_string(before)) +
                            " did not end within " + std::to_string(static_cast<int>(max_time_s / 3600)) + " h");
    if (s.mass_kg < ac.opf.m_min_t * units::tonne)  // issue 7: fuel burnt below the minimum mass (OPF)
      throw PredictionError("fuel exhausted: the mass fell below m_min = " +
                            std::to_string(static_cast<int>(ac.opf.m_min_t * units::tonne)) + " kg of the OPF in the " +
                            std::string(to_string(before)));
  }
}

}  // namespace detail

/// Predict a whole flight: climb from the departure field, cruise, descent to the destination field.
/// The top of descent is solved (unless given) so that the landing point is within 0.1 NM of
/// intent.distance_m. Throws PredictionError with the reason if no complete profile exists (e.g. the
/// distance is too short for the climb and the descent) and std::invalid_argument for bad input.
inline Prediction predict(const AircraftModel& ac, const Globals& gl, const Intent& intent,
                          const FlightEnvironment& env = {}, double dt = 1.0) {
  if (!(dt > 0.0) || !std::isfinite(dt)) throw std::invalid_argument("badatp::predict: dt must be positive and finite");
  if (!(intent.distance_m > 0.0) || !std::isfinite(intent.distance_m))
    throw std::invalid_argument("badatp::predict: distance must be positive and finite");
  if (intent.takeoff_mass_kg > 0 && (intent.takeoff_mass_kg > ac.opf.m_max_t * units::tonne * (1 + 1e-12) ||
                                     intent.takeoff_mass_kg < ac.opf.m_min_t * units::tonne))
    throw std::invalid_argument("badatp::predict: take-off mass outside [m_min, m_max] of the OPF");
  if (std::isnan(intent.takeoff_mass_kg))  // issue 7: NaN failed "> 0" and silently flew m_ref
    throw std::invalid_argument("badatp::predict: NaN take-off mass");
  if (std::isnan(intent.cruise_h_m) || std::isnan(env.h_departure_m) || std::isnan(env.h_destination_m))
    throw std::invalid_argument("badatp::predict: NaN altitude");
  if (!std::isfinite(env.atmosphere.dT_isa_K))
    throw std::invalid_argument("badatp::predict: temperature deviation must be finite");
  if (intent.cruise_h_m >= 0 && intent.cruise_h_m < std::max(env.h_departure_m, env.h_destination_m))
    throw std::invalid_argument("badatp::predict: cruise altitude below a field elevation");
  {
    const auto& w = env.wind;
    bool ok = w.h_m.size() == w.tailwind_mps.size();
    for (std::size_t i = 0; ok && i < w.h_m.size(); ++i)
      ok = std::isfinite(w.h_m[i]) && std::isfinite(w.tailwind_mps[i]) && (i == 0 || w.h_m[i] > w.h_m[i - 1]);
    if (!ok)
      throw std::invalid_argument("badatp::predict: wind table needs equal sizes, finite values and increasing altitudes");
  }
  constexpr double kLandingTol = 0.1 * units::nm;
  const double bound = 24.0 * 3600.0;
  Prediction pr;
  State s = detail::initial_state(ac, gl, intent, env);
  pr.samples.push_back(sample_of(ac, gl, s, intent, env));
  {
    const detail::Context c(ac, gl, intent, env);
    // The climb ends where the rate of climb falls below the residual of 3.5; below it at the field
    // there is no climb to fly.
    const double roc = detail::evaluate(c, s, detail::mode_of(c, s)).p.rocd_mps;
    if (!(roc >= detail::kResidualRocMps))
      throw PredictionError("cannot take off: rate of climb at the departure field " +
                            std::to_string(static_cast<int>(std::lround(units::mps_to_fpm(roc)))) +
                            " fpm, below the residual 300 fpm of 3.5");
  }
  detail::fly(ac, gl, s, intent, env, dt, Phase::Cruise, &pr.samples, bound);
  pr.toc_t_s = s.t_s;
  pr.toc_dist_m = s.dist_m;
  pr.cruise_h_m = s.cruise_h_m;
  pr.ceiling_limited = (s.flags & kFlagCeiling) != 0;
  pr.climb = PhaseTotals{s.t_s, s.dist_m, s.fuel_kg};
  if (pr.ceiling_limited)
    pr.note = "levelled off at FL" + std::to_string(static_cast<int>(std::lround(units::m_to_ft(s.cruise_h_m) / 100.0))) +
              " below the intended cruise level (ceiling: residual ROC or h_max/act, 3.5)";
  const State toc = s;

  // The cruise is flown once, from the top of climb to the destination distance, on the fixed step
  // grid; a trial top of descent then restarts from the last cruise state before it, so each trial
  // costs one descent (the states before the TOD are the same whatever the TOD).
  std::vector<State> cruise{toc};
  const detail::Context cx(ac, gl, intent, env);
  {
    const detail::Context& c = cx;
    State q = toc;
    const double t_end = q.t_s + bound;
    while (q.dist_m < intent.distance_m) {
      const double d0 = q.dist_m;
      detail::advance(c, q, dt, false);
      cruise.push_back(q);
      if (!(q.dist_m > d0))
        throw PredictionError("no progress in cruise at FL" +
                              std::to_string(static_cast<int>(std::lround(units::m_to_ft(q.h_m) / 100.0))) +
                              ": the headwind is not below the true airspeed");
      if (!(q.t_s < t_end)) throw PredictionError("the cruise did not end within 24 h");
      // issue 7: no further cruise below the minimum mass of the OPF (fuel exhausted); a trial top of
      // descent beyond this point fails in fly() with the reason.
      if (q.mass_kg < ac.opf.m_min_t * units::tonne) break;
    }
  }
  auto cruise_start = [&](double tod) -> std::size_t {  // last cruise state strictly before the TOD
    const auto it = std::lower_bound(cruise.begin(), cruise.end(), tod,
                                     [](const State& a, double d) { return a.dist_m < d; });
    return it == cruise.begin() ? 0 : static_cast<std::size_t>(it - cruise.begin()) - 1;
  };
  // Landing distance for a top of descent at `tod`.
  auto landing_distance = [&](double tod, std::vector<Sample>* out, State* final_state) {
    const std::size_t k = cruise_start(tod);
    State q = cruise[k];
    q.tod_m = tod;
    if (out)
      for (std::size_t i = 1; i <= k; ++i) out->push_back(detail::sample(cx, cruise[i]));
    if (tod <= toc.dist_m) {  // descent from the top of climb: the TOD is the TOC, a sample of its own
      q.phase = Phase::Descent;
      if (out) out->push_back(detail::sample(cx, q));
    }
    detail::fly(ac, gl, q, intent, env, dt, Phase::Landed, out, bound);
    if (final_state) *final_state = q;
    return q.dist_m;
  };
  double tod;
  if (intent.tod_distance_m >= 0) {
    tod = intent.tod_distance_m;
  } else {
    // Secant iteration on the TOD; the landing distance grows with the TOD almost one for one.
    double t0 = intent.distance_m - 3.0 * units::m_to_ft(toc.h_m - env.h_destination_m) / 1000.0 * units::nm;
    t0 = std::max(t0, toc.dist_m);
    double f0 = landing_distance(t0, nullptr, nullptr) - intent.distance_m;
    if (t0 <= toc.dist_m && f0 > kLandingTol)
      throw PredictionError("distance too short: the climb to FL" +
                            std::to_string(static_cast<int>(std::lround(units::m_to_ft(toc.h_m) / 100.0))) +
                            " and the descent need " + std::to_string(static_cast<int>((f0 + intent.distance_m) / units::nm)) +
                            " NM, more than the " + std::to_string(static_cast<int>(intent.distance_m / units::nm)) +
                            " NM given");
    double t1 = std::max(toc.dist_m, t0 - f0);
    double f1 = landing_distance(t1, nullptr, nullptr) - intent.distance_m;
    // The landing distance is smooth in the TOD up to metre-level jitter from the located switches;
    // iterate to 0.05 NM (half the required accuracy), at most 12 descents.
    for (int it = 0; it < 12 && std::fabs(f1) > 0.5 * kLandingTol; ++it) {
      const double slope = (t1 != t0 && f1 != f0) ? (f1 - f0) / (t1 - t0) : 1.0;
      const double t2 = std::max(toc.dist_m, t1 - f1 / (std::fabs(slope) > 0.2 ? slope : 1.0));
      t0 = t1;
      f0 = f1;
      t1 = t2;
      f1 = landing_distance(t1, nullptr, nullptr) - intent.distance_m;
      if (t1 <= toc.dist_m && f1 > kLandingTol)
        throw PredictionError("distance too short: climb and descent alone need " +
                              std::to_string(static_cast<int>((f1 + intent.distance_m) / units::nm)) + " NM");
    }
    tod = t1;
  }
  State fin;
  landing_distance(tod, &pr.samples, &fin);
  pr.landing_error_m = fin.dist_m - intent.distance_m;
  // The top of descent is a sample of its own (fly() records one at each phase change).
  const Sample* tod_sample = nullptr;
  for (const auto& x : pr.samples)
    if (x.phase == Phase::Descent || x.phase == Phase::Landed) {
      tod_sample = &x;
      break;
    }
  const double fuel_tod = tod_sample ? tod_sample->fuel_kg : toc.fuel_kg;
  pr.tod_t_s = tod_sample ? tod_sample->t_s : toc.t_s;
  pr.tod_dist_m = tod_sample ? tod_sample->dist_m : toc.dist_m;
  pr.cruise = PhaseTotals{pr.tod_t_s - pr.toc_t_s, pr.tod_dist_m - pr.toc_dist_m, fuel_tod - toc.fuel_kg};
  pr.descent = PhaseTotals{fin.t_s - pr.tod_t_s, fin.dist_m - pr.tod_dist_m, fin.fuel_kg - fuel_tod};
  if (intent.tod_distance_m < 0 && std::fabs(pr.landing_error_m) > kLandingTol)
    throw PredictionError("top of descent not found: landing point " +
                          std::to_string(pr.landing_error_m / units::nm) + " NM from the destination");
  for (const auto& x : pr.samples)
    if (x.flags & kFlagMaxCruiseThrust) {
      pr.note += std::string(pr.note.empty() ? "" : "; ") + "cruise drag exceeded the max cruise thrust (3.7-8)";
      break;
    }
  return pr;
}

}  // namespace badatp
