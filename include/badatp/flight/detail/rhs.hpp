// Internal: what the trajectory integrator does at a state, generic over the number type, for one
// aircraft (double: step(), predict()) and a block of aircraft (arrays: the fleet kernel): the
// query of a stage and its right-hand side (the point composition: generic::point_control(),
// point_at()'s last steps), the RK4 step, the discrete mode of a state (mode_at()) and the end of its
// phase (phase_ends()). Both paths make the same floating-point operations through these functions.
#pragma once

#include "badatp/model/airspeed.hpp"
#include "badatp/model/point.hpp"

namespace badatp::detail {

/// Residual rate of climb defining the ceiling (3.5 (a): h_max allows about 300 fpm of residual ROC).
inline constexpr double kResidualRocMps = 300.0 * units::fpm;
/// Speed tolerance [m/s] within which an acceleration counts as complete (the switch is located by
/// bisection to far better than this; this only decides the law at a step start).
inline constexpr double kSpeedTol = 1e-6;

/// A speed law as a number (SpeedLaw's value), for the modes of a block.
constexpr double law_code(SpeedLaw l) noexcept { return static_cast<double>(static_cast<int>(l)); }

/// What the intent and the fields fix for the modes of a flight (C = double, or one per element).
template <class C>
struct FlightFacts {
  C h_dep_m, h_dest_m;  ///< departure and destination field elevations [m]
  C cruise_h_m;         ///< intended cruise altitude [m]; < 0: the highest reachable
  C reduced_on;         ///< 1 with reduced climb power (3.8), else 0
  C floor_h_m;          ///< where a descent ends [m]: the destination field, or the level of a step descent
};

/// The discrete mode of a state in numbers: band (ScheduledSpeed::kMachBand above the crossover),
/// speed law (law_code), configuration (generic::code), and 1/0 for the tropopause, the high descent
/// thrust (above h_des) and the reduced climb power.
template <class T>
struct ModeNumbers {
  T band, law, config, above_trop, high_thrust, reduced;
};

/// Element-wise equality of two modes.
template <class T>
num::mask_t<T> same_mode(const ModeNumbers<T>& a, const ModeNumbers<T>& b) {
  return (a.band == b.band) && (a.law == b.law) && (a.config == b.config) && (a.above_trop == b.above_trop) &&
         (a.high_thrust == b.high_thrust) && (a.reduced == b.reduced);
}

/// The speed law of a state from its speed error to the schedule [m/s] (Mach errors scaled by a0):
/// a speed change beyond kSpeedTol, else the constant law of the band.
template <class T, class M>
T speed_law(const T& err, const M& is_mach) {
  return num::select(err < -kSpeedTol, law_code(SpeedLaw::Accelerate),
                     num::select(err > kSpeedTol, law_code(SpeedLaw::Decelerate),
                                 num::select(is_mach, law_code(SpeedLaw::ConstantMach), law_code(SpeedLaw::ConstantCas))));
}

/// The descent configuration flown: the rule of 3.5, except that extended flaps are not retracted
/// (a speed on a threshold, e.g. the piston's V_dDES,6 schedule equal to V_min,AP + 10 kt, would
/// otherwise alternate AP and LD).
template <class T>
T sticky_configuration(const T& rule, const T& state_config) {
  return num::select(state_config >= generic::code(Configuration::AP) && state_config > rule, state_config, rule);
}

/// The mode of a state of phase P (Climb, Cruise or Descent) whose altitude lies in band `b` of its
/// schedule, `band_code` being that band's number (or kMachBand). `air` is the air at h and `cas`
/// the state's CAS (EvalMemo::state_cas(): in a CAS band the band's CAS where the state's TAS is
/// that CAS's, else tas_to_cas() of its TAS there).
template <Phase P, class Num, class T, class C, class B>
ModeNumbers<T> mode_at(const generic::Coefficients<C>& k, const generic::ScheduleBand<B>& b, const FlightFacts<B>& f,
                       const T& band_code, const T& h, const T& m, const T& vtas, const T& state_config,
                       const BasicAir<T>& air, const T& cas) {
  using namespace generic;
  const num::mask_t<T> is_mach = schedule_is_mach(b, h);
  const T err = num::select(is_mach, (tas_to_mach(vtas, air) - b.mach) * sea_level_speed_of_sound(),
                            cas - band_cas<Num>(b, m));
  ModeNumbers<T> md{band_code, speed_law(err, is_mach), num::constant_like(h, code(Configuration::CR)),
                    num::flag(above_tropopause(k.atm, h)), num::constant_like(h, 0.0), num::constant_like(h, 0.0)};
  if constexpr (P == Phase::Climb) {
    md.config = climb_configuration_of(k, T(h - f.h_dep_m));
    md.reduced = num::flag(f.reduced_on != 0.0 && below_reduced_power_cutoff(k, h, m));
  } else if constexpr (P == Phase::Descent) {
    const T rule = descent_configuration_of<Num>(k, T(h - f.h_dest_m), cas, m);
    md.config = sticky_configuration(rule, state_config);
    md.high_thrust = num::flag(above_h_des(k.des, h));
  }
  return md;
}

/// Whether a state of phase P ends its phase by its altitude or distance: top of climb at the
/// cruise level or h_max/act (the residual-ROC test of the ceiling needs an evaluation and is the
/// caller's), top of descent at `tod_m`, landing at the destination field (or the level of a step
/// descent: f.floor_h_m).
template <Phase P, class T, class C, class B, class D>
num::mask_t<T> reaches_phase_end(const generic::Coefficients<C>& k, const FlightFacts<B>& f, const T& h, const T& x,
                                 const T& m, const D& tod_m) {
  if constexpr (P == Phase::Climb) {
    const T h_max = generic::max_altitude_of(k, m);
    const T target = num::select(f.cruise_h_m < 0.0, h_max, num::min(f.cruise_h_m, h_max));
    return h >= target - 1e-6;
  } else if constexpr (P == Phase::Cruise) {
    return x >= tod_m;
  } else {
    return h <= f.floor_h_m;
  }
}

/// Whether a state of phase P ends its phase (reaches_phase_end()), or, climbing at a constant speed,
/// has reached its ceiling: a rate of climb below the residual of 3.5 (a). `rocd_hint` estimates the
/// state's rate of climb (NaN: none); where it is well above the residual the exact test is skipped,
/// else `rocd_at` (a callable giving the state's rate of climb [m/s]) is asked once.
template <Phase P, class T, class C, class B, class D, class F>
num::mask_t<T> phase_ends(const generic::Coefficients<C>& k, const FlightFacts<B>& f, const T& h, const T& x, const T& m,
                          const D& tod_m, bool accelerating, const T& rocd_hint, F&& rocd_at) {
  num::mask_t<T> ends = reaches_phase_end<P>(k, f, h, x, m, tod_m);
  if constexpr (P == Phase::Climb) {
    if (accelerating) return ends;
    const num::mask_t<T> check = !(rocd_hint > 2.0 * kResidualRocMps) && !ends;
    if (num::any(check)) ends = ends || (check && T(rocd_at()) < kResidualRocMps);  // 3.5: residual ROC
  }
  return ends;
}

/// The integrated variables of one aircraft (T = double) or a block: altitude [m], distance [m],
/// TAS [m/s], mass [kg].
template <class T>
struct Vars {
  T h, x, v, m;
};
/// Their time derivatives: ROCD [m/s], ground speed [m/s], TAS rate [m/s^2], −fuel flow [kg/s].
template <class T>
struct Rates {
  T dh, dx, dv, dm;
};

/// The four stages of one classical RK4 step of length dt [s] from y0: `rates(s, y, f, k[s])`
/// writes the rates of stage s (0 … 3) at the variables y = y0 + f·dt·k(s−1) (f = 0, ½, ½, 1) into
/// k[s] (in place: on a block no copy of the stage's arrays). The step is then y0 + rk4_increment().
template <class T, class F>
void rk4_stages(const Vars<T>& y0, double dt, F&& rates, Rates<T> (&k)[4]) {
  rates(0, y0, 0.0, k[0]);
  for (int s = 1; s < 4; ++s) {
    const double f = s == 3 ? 1.0 : 0.5;
    const Rates<T>& d = k[s - 1];
    rates(s, Vars<T>{y0.h + f * dt * d.dh, y0.x + f * dt * d.dx, y0.v + f * dt * d.dv, y0.m + f * dt * d.dm}, f, k[s]);
  }
}

/// The RK4 increment dt/6 (k1 + 2 k2 + 2 k3 + k4) of the variable whose rate is `r` (on a block an
/// expression, evaluated where it is used: y0 + rk4_increment() is one pass over the block).
template <class T>
auto rk4_increment(double dt, const Rates<T> (&k)[4], T Rates<T>::*r) {
  return dt / 6.0 * (k[0].*r + 2 * (k[1].*r) + 2 * (k[2].*r) + k[3].*r);
}

/// The part of a stage's query that its mode (P, L) fixes: the mode's laws, the law's flags (one law
/// for all the elements), the Mach of a constant-Mach band `b`, the configuration (the mode's in
/// descent; by the rule of its phase elsewhere: the climb's by height above the departure field, clean
/// in cruise) and the bank's cos φ; `like` gives the arrays' size.
template <Phase P, SpeedLaw L, class T, class B, class M, class CP>
void set_mode_query(generic::PointQuery<T, M, CP, bool>& q, const generic::ScheduleBand<B>& b,
                    const generic::Laws<M>& laws, const T& mode_config, const CP& cos_phi, const T& like) {
  q.laws = laws;
  q.is_mach = L == SpeedLaw::ConstantMach;
  q.cas_law = L == SpeedLaw::ConstantCas;
  if constexpr (L == SpeedLaw::ConstantMach) q.mach = num::constant_like(like, b.mach);
  if constexpr (P == Phase::Descent) q.config = mode_config;
  else q.config = num::constant_like(like, -1.0);
  q.cos_phi = cos_phi;
}

/// The part of a stage's query that the stage sets: altitude h [m], mass m [kg], TAS v [m/s] (a speed
/// change's), the height above the departure field (the climb's: the other phases fly the mode's
/// configuration, or clean), the CAS of a constant-CAS band `b` at the mass (not read with `given`
/// speeds). The fleet kernel keeps one query per block and mode and moves it from stage to stage.
template <Phase P, SpeedLaw L, class Num, class T, class B, class M, class CP>
void move_stage_query(generic::PointQuery<T, M, CP, bool>& q, const generic::ScheduleBand<B>& b, const FlightFacts<B>& f,
                      const T& h, const T& m, const T& v, const generic::Speeds<T>* given = nullptr) {
  q.h_m = h;
  q.mass_kg = m;
  if constexpr (P == Phase::Climb) q.h_agl_m = h - f.h_dep_m;
  if constexpr (!constant_speed(L)) q.vtas = v;
  q.speed = given;
  if constexpr (L == SpeedLaw::ConstantCas)
    if (!given) q.vcas = generic::band_cas<Num>(b, m);
}

/// The query of a stage of mode (P, L) at altitude h [m], mass m [kg] and TAS v [m/s]
/// (set_mode_query(), move_stage_query()): the mode's laws and configuration, its band `b` (the CAS
/// at the mass, or the Mach; not read with `given` speeds or for a speed change), the flight's facts
/// `f` and the bank's cos φ.
template <Phase P, SpeedLaw L, class Num, class T, class B, class M, class CP>
generic::PointQuery<T, M, CP, bool> stage_query(const generic::ScheduleBand<B>& b, const FlightFacts<B>& f,
                                                const generic::Laws<M>& laws, const T& h, const T& m, const T& v,
                                                const T& mode_config, const CP& cos_phi,
                                                const generic::Speeds<T>* given = nullptr) {
  generic::PointQuery<T, M, CP, bool> q{};
  set_mode_query<P, L>(q, b, laws, mode_config, cos_phi, h);
  move_stage_query<P, L, Num>(q, b, f, h, m, v, given);
  return q;
}

/// The physical quantities of a stage beyond its air and speeds: the forces and rates, the
/// configuration flown and the ground speed in still air.
template <class T>
struct StageValues : generic::PointControl<T> {
  T gs_air;  ///< V cos γ [m/s]
};

/// V cos γ [m/s] with sin γ = ROCD/V; cos(asin x) = sqrt(1 − x²) needs no transcendental call.
template <class Num, class T>
T ground_speed_still_air(const T& vtas, const T& rocd_mps) {
  const T sin_gamma = generic::sin_path_angle(rocd_mps, vtas);
  return vtas * Num::sqrt(1.0 - sin_gamma * sin_gamma);
}

/// The right-hand side at a stage of mode (P, L) for engine type E: the point composition at the
/// query `q` (the mode's laws, speed and configuration) whose air and speeds the stepper has (q.air,
/// q.speed: generic::point_control(), the control cases of a flown trajectory), and the ground speed
/// in still air. P is Climb, Cruise or Descent.
template <Phase P, SpeedLaw L, EngineType E, class Num, class T, class C, class M, class B, class S>
StageValues<T> stage_values(const generic::Coefficients<C>& k, const generic::PointQuery<T, M, B, S>& q) {
  StageValues<T> r{generic::point_control<P, L, E, Num, generic::Control::Flight>(k, q, *q.air, *q.speed), T()};
  // In cruise the rate of climb is exactly 0 (level flight), so V cos γ is V itself: the same bits
  // as V·sqrt(1 − 0²) for every TAS > 0, without the division and the root.
  if constexpr (P == Phase::Cruise) r.gs_air = q.speed->vtas;
  else r.gs_air = ground_speed_still_air<Num>(q.speed->vtas, r.f.rocd_mps);
  return r;
}

/// The laws of a mode (its numbers) as masks.
template <class T>
generic::Laws<num::mask_t<T>> laws_of(const ModeNumbers<T>& md) {
  return {md.above_trop != 0.0, md.reduced != 0.0, md.high_thrust != 0.0};
}

}  // namespace badatp::detail
