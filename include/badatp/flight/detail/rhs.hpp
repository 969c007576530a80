// Internal: the right-hand side of the trajectory integrator and its discrete modes, generic over
// the number type. One stage of an RK4 step is evaluated by forces_at() for one aircraft
// (double: step(), predict()) and for a block of aircraft (arrays: Fleet); the mode of a state is
// derived by mode_at() in both. Both paths therefore make the same floating-point operations.
#pragma once

#include "badatp/model/point.hpp"

namespace badatp::detail {

/// Residual rate of climb defining the ceiling (3.5 (a): h_max allows about 300 fpm of residual ROC).
inline constexpr double kResidualRocMps = 300.0 * units::fpm;
/// Speed tolerance [m/s] within which an acceleration counts as complete (the switch is located by
/// bisection to far better than this; this only decides the law at a step start).
inline constexpr double kSpeedTol = 1e-6;

/// A speed law as a number (SpeedLaw's value), for the modes of a block.
constexpr double law_code(SpeedLaw l) noexcept { return static_cast<double>(static_cast<int>(l)); }
constexpr bool is_constant(SpeedLaw l) noexcept { return l == SpeedLaw::ConstantCas || l == SpeedLaw::ConstantMach; }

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
/// the state's CAS (tas_to_cas() of its TAS there).
template <Phase P, class Num, class T, class C, class B>
ModeNumbers<T> mode_at(const generic::Coefficients<C>& k, const generic::ScheduleBand<B>& b, const FlightFacts<B>& f,
                       const T& band_code, const T& h, const T& m, const T& vtas, const T& state_config,
                       const BasicAir<T>& air, const T& cas) {
  using namespace generic;
  const num::mask_t<T> is_mach = schedule_is_mach(b, h);
  const T err = num::select(is_mach, (tas_to_mach(vtas, air) - b.mach) * speed_of_sound(constants::T0),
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

/// The physical quantities of a stage beyond its air and speeds: the forces and rates, and the
/// ground speed in still air.
template <class T>
struct StageValues {
  generic::Forces<T> f;
  T gs_air;  ///< V cos γ [m/s]
};

/// V cos γ [m/s] with sin γ = ROCD/V; cos(asin x) = sqrt(1 − x²) needs no transcendental call.
template <class Num, class T>
T ground_speed_still_air(const T& vtas, const T& rocd_mps) {
  const T sin_gamma = num::clamp(rocd_mps / vtas, -1.0, 1.0);  // eq. 5.2-3
  return vtas * Num::sqrt(1.0 - sin_gamma * sin_gamma);
}

/// The right-hand side at a stage of mode (P, L) for engine type E: the control case of the mode at
/// the air `air` and the speeds `spd` flown (the mode's schedule, or the state's for a speed change),
/// with the mode's discrete choices `laws` (tropopause, reduced power, h_des) rather than the
/// stage's own. `cas_law` says whether a constant law's energy share factor is the CAS one; `config`
/// is the configuration code (the mode's in descent). P is Climb, Cruise or Descent.
template <Phase P, SpeedLaw L, EngineType E, class Num, class T, class C, class M, class B>
StageValues<T> stage_values(const generic::Coefficients<C>& k, const generic::Laws<M>& laws, const T& h, const T& m,
                            const BasicAir<T>& air, const generic::Speeds<T>& spd, bool cas_law, const T& config,
                            const B& cos_phi) {
  using namespace generic;
  StageValues<T> r{};
  if constexpr (P == Phase::Cruise) {
    r.f = level_flight<E>(k, L == SpeedLaw::Accelerate ? 1 : L == SpeedLaw::Decelerate ? -1 : 0, h, m, air, spd.vtas,
                          cos_phi);
  } else if constexpr (!is_constant(L)) {
    r.f = speed_change<P, E>(k, laws, L == SpeedLaw::Accelerate, h, m, air, spd.vtas, config, cos_phi);
  } else {
    const T esf = energy_share_constant_speed<Num>(spd.mach, cas_law, !laws.above_trop, temperature_ratio(air, k.atm));
    if constexpr (P == Phase::Climb) {
      r.f = climb_at_speed<E>(k, laws, h, m, air, spd.vtas, esf, cos_phi);
    } else {
      r.f = descent_at_speed<E>(k, laws, h, m, air, spd.vtas, esf, config, cos_phi);
      glide_path<E>(k, h, m, air, spd.vtas, config, r.f);
    }
  }
  r.gs_air = ground_speed_still_air<Num>(spd.vtas, r.f.rocd_mps);
  return r;
}

/// The laws of a mode (its numbers) as masks.
template <class T>
generic::Laws<num::mask_t<T>> laws_of(const ModeNumbers<T>& md) {
  return {md.above_trop != 0.0, md.reduced != 0.0, md.high_thrust != 0.0};
}

/// The speeds a mode of constant law L flies at air `air` and mass m [kg] in its band `b`: the
/// band's CAS (mass-corrected), or its Mach above the crossover. The mode's band holds over its
/// whole step, also where a stage lies beyond the band's bounds (the switch is located instead).
template <SpeedLaw L, class Num, class T, class B>
generic::Speeds<T> scheduled_speeds(const generic::ScheduleBand<B>& b, const BasicAir<T>& air, const T& m) {
  static_assert(is_constant(L), "a speed change flies the state's speed");
  if constexpr (L == SpeedLaw::ConstantMach) return generic::speeds_at_mach<Num>(b.mach, air);
  else return generic::speeds_at_cas<Num>(T(generic::band_cas<Num>(b, m)), air);
}

/// The speeds of a speed change: the state's TAS v, through CAS (as a point calculation takes a speed).
template <class Num, class T>
generic::Speeds<T> state_speeds(const BasicAir<T>& air, const T& vtas) {
  return generic::speeds_at_cas<Num>(T(generic::tas_to_cas<Num>(vtas, air)), air);
}

/// Call f with the phase (Climb, Cruise or Descent; Landed counts as Descent) as a compile-time constant.
template <class F>
decltype(auto) with_phase(Phase p, F&& f) {
  switch (p) {
    case Phase::Climb: return f(std::integral_constant<Phase, Phase::Climb>{});
    case Phase::Cruise: return f(std::integral_constant<Phase, Phase::Cruise>{});
    case Phase::Descent:
    case Phase::Landed: break;
  }
  return f(std::integral_constant<Phase, Phase::Descent>{});
}

/// Call f with the phase (Climb, Cruise or Descent), the speed law and the engine type as
/// compile-time constants.
template <class F>
decltype(auto) with_mode(Phase p, SpeedLaw l, EngineType e, F&& f) {
  auto law = [&](auto ph) -> decltype(auto) {
    switch (l) {
      case SpeedLaw::ConstantMach:
        return with_engine(e, [&](auto en) { return f(ph, std::integral_constant<SpeedLaw, SpeedLaw::ConstantMach>{}, en); });
      case SpeedLaw::Accelerate:
        return with_engine(e, [&](auto en) { return f(ph, std::integral_constant<SpeedLaw, SpeedLaw::Accelerate>{}, en); });
      case SpeedLaw::Decelerate:
        return with_engine(e, [&](auto en) { return f(ph, std::integral_constant<SpeedLaw, SpeedLaw::Decelerate>{}, en); });
      case SpeedLaw::ConstantCas: break;
    }
    return with_engine(e, [&](auto en) { return f(ph, std::integral_constant<SpeedLaw, SpeedLaw::ConstantCas>{}, en); });
  };
  return with_phase(p, law);
}

}  // namespace badatp::detail
