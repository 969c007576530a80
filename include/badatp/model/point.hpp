/// @file
/// @brief A point of flight: every quantity of one flight condition (or a block of conditions) from
/// its phase, altitude, mass, atmosphere and speed law, composed once (generic::point_at()), and the
/// scalar point performance of the tables on it (BADA 3.7 6.6 note j).
///
/// The composition is the chain that every consumer of the model follows:
///
///     air (3.2, the layer of the laws) → speeds flown (3.2 (e)-(g): the law's CAS or Mach, or a TAS)
///       → configuration (3.5 (b)) → energy share factor (3.1) → engine type → control case (3.1)
///
/// written once here over the number type T (`double`: one aircraft or condition; an Eigen column
/// array: a block of conditions or aircraft, each element with its own altitude, mass, coefficients
/// and so ΔT_ISA). The scalar point functions below, the batch (arrays/batch.hpp), the right-hand
/// side of the trajectory integrator (flight/detail/rhs.hpp), the fleet kernel and the BlueSky model
/// of the Python package all call generic::point_at(). Its control cases are those of the tables
/// (Control::Table) or of a flown trajectory (Control::Flight); see Control.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <type_traits>

#include "badatp/model/control.hpp"

namespace badatp {

/// Options of a point calculation.
struct PointOptions {
  double h_field_m = 0.0;       ///< field elevation [m] (departure in climb, destination in descent)
  bool reduced_power = true;    ///< apply C_pow,red in climb (3.8)
  bool expedited = false;       ///< expedited descent drag factor (5.4)
  double bank_rad = 0.0;        ///< bank angle [rad] in the lift coefficient (3.6.1)
  SpeedOverride speeds{};       ///< APF speed overrides
  /// Use `config` instead of the configuration rule of 3.5 (the trajectory predictor keeps the
  /// descent configuration from going back, as LD → AP, when the speed sits on a threshold).
  bool force_config = false;
  Configuration config = Configuration::CR;  ///< the configuration flown in descent when force_config
};

/// Result of a point calculation (SI, except where the name says otherwise).
struct PointPerformance {
  Phase phase = Phase::Climb;  ///< the phase computed (Landed is computed as descent)
  /// @var h_m
  /// Altitude [m].
  /// @var mass_kg
  /// Mass [kg].
  double h_m = 0, mass_kg = 0;
  Air air{};  ///< the air at h_m: T [K], p [Pa], ρ [kg/m^3], a [m/s]
  /// @var vtas
  /// True airspeed [m/s].
  /// @var vcas
  /// Calibrated airspeed [m/s].
  /// @var mach
  /// Mach number [-].
  double vtas = 0, vcas = 0, mach = 0;
  bool constant_mach = false;         ///< speed law: constant Mach (else constant CAS)
  Configuration config = Configuration::CR;  ///< the configuration (3.5)
  /// @var thrust_N
  /// Thrust [N]: max climb (climb), = drag (cruise) or descent thrust.
  /// @var drag_N
  /// Drag [N].
  double thrust_N = 0, drag_N = 0;
  double fuel_kgps = 0;               ///< fuel flow [kg/s]
  double esf = 1;                     ///< energy share factor [-]
  double cpow_red = 1;                ///< reduced climb power coefficient [-] (1 outside climb)
  double rocd_mps = 0;                ///< rate of climb (>0) or descent (<0) [m/s]
  bool thrust_limited = false;        ///< cruise: drag exceeds max cruise thrust (3.7-8)
  double max_cruise_thrust_N = 0;     ///< cruise: (T_cruise)_MAX
  /// (T − D)·C_pow,red [N], the PTD's "TDC" column.
  /// @return (thrust_N − drag_N)·cpow_red [N]
  double tdc_N() const noexcept { return (thrust_N - drag_N) * cpow_red; }
  /// Flight-path angle [rad] = asin(ROCD/TAS) (5.2), the PTD's descent gradient.
  /// @return asin(rocd_mps/vtas) [rad] (±π/2 where |ROCD| ≥ TAS)
  double gamma_rad() const noexcept { return std::asin(generic::sin_path_angle(rocd_mps, vtas)); }
};

namespace generic {

/// Which control cases of 3.1 a point flies.
enum class Control {
  /// The performance tables (6.6 note j): cruise thrust = drag, not capped by the max cruise thrust
  /// (the cap is only reported: thrust_limited); the descent at descent thrust whatever its path.
  Table,
  /// A flown trajectory: level flight at most at the max cruise thrust (3.7-8) and its speed changes
  /// within the limit of 5.2; approach and landing on at least the 3° path (glide_path()).
  Flight,
};

/// What a point is flown at, element by element (T a number or an array; M its mask type; B the
/// type of cos φ; S the type of the speed law's flags, M or, where all the elements fly one law as a
/// trajectory step's mode does, bool). The phase, the kind of speed law and the engine type are
/// point_at()'s template arguments; everything else is here.
/// @tparam T the number type
/// @tparam M the mask type (bool, or an array of bool)
/// @tparam B the type of cos φ (a number, or one per element)
/// @tparam S the type of is_mach and cas_law (M, or bool: one law for all the elements)
template <class T, class M, class B = double, class S = M>
struct PointQuery {
  T h_m;          ///< altitude [m]
  T mass_kg;      ///< mass [kg], > 0
  T h_agl_m;      ///< height above the phase's field [m] (climb: departure, descent: destination; 3.5 (b))
  Laws<M> laws;   ///< tropopause, reduced power, h_des: laws_at() of the point, or a trajectory step's mode
  S is_mach;      ///< a constant law flies `mach` where set, `vcas` elsewhere
  T vcas;         ///< the CAS of a constant law [m/s] (the schedule's band_cas(), an assigned CAS)
  T mach;         ///< the Mach number of a constant law [-]
  T vtas;         ///< the TAS [m/s] of a speed change (the speeds flown: this TAS, its CAS and Mach)
  S cas_law;      ///< a constant law's energy share factor is the constant-CAS one (else constant Mach)
  /// The configuration (code()) flown in descent (the rule of 3.5 where < 0) and whose polar gives
  /// the drag of level flight (CR where < 0).
  T config;
  B cos_phi;      ///< cos φ of the bank angle [-]
  const BasicAir<T>* air = nullptr;  ///< the air at h_m in the laws' layer when the caller has it (else computed)
  const Speeds<T>* speed = nullptr;  ///< the speeds flown when the caller has them (else computed)
};

/// What a point flies at its air and speeds: its configuration and its control case (SI).
/// @tparam T the number type
template <class T>
struct PointControl {
  T config;          ///< the configuration flown (code())
  Forces<T> f;       ///< thrust, drag, fuel flow, ESF, C_pow,red, ROCD, TAS rate, the limits' flags
};

/// Every quantity of a point, element by element (SI): its air and speeds, and what it flies at
/// them (PointControl: config, f).
/// @tparam T the number type
template <class T>
struct PointValues : PointControl<T> {
  BasicAir<T> air;   ///< the air: T [K], p [Pa], ρ [kg/m^3], a [m/s]
  Speeds<T> speed;   ///< TAS, CAS [m/s], Mach [-]
};

/// The speeds a point flies at the air `air`: a constant law's CAS or Mach (per element, q.is_mach),
/// or the TAS of a speed change; q.speed when given.
/// @tparam L the speed law (ConstantCas and ConstantMach alike: q.is_mach decides)
/// @tparam Num the numeric policy
/// @param q the point
/// @param air the air at the point
/// @return TAS, CAS [m/s] and Mach [-]
template <SpeedLaw L, class Num = num::Exact, class T, class M, class B, class S>
BADATP_ALWAYS_INLINE Speeds<T> point_speeds(const PointQuery<T, M, B, S>& q, const BasicAir<T>& air) {
  if (q.speed) return *q.speed;
  if constexpr (!constant_speed(L)) {
    return speeds_at_tas(q.vtas, T(tas_to_cas<Num>(q.vtas, air)), air);
  } else {
    if (!num::any(q.is_mach)) return speeds_at_cas<Num>(q.vcas, air);
    if (num::all(q.is_mach)) return speeds_at_mach<Num>(q.mach, air);
    const Speeds<T> c = speeds_at_cas<Num>(q.vcas, air), m = speeds_at_mach<Num>(q.mach, air);
    return Speeds<T>{num::select(q.is_mach, m.vtas, c.vtas), num::select(q.is_mach, m.vcas, c.vcas),
                     num::select(q.is_mach, m.mach, c.mach)};
  }
}

/// The configuration (code()) of a point of phase P at CAS v [m/s] (3.5 (b)): by height above the
/// departure field in climb; the given one or clean in level flight; the given one or the rule of
/// 3.5 at the point in descent.
/// @tparam P Phase::Climb, Phase::Cruise or Phase::Descent
/// @tparam Num the numeric policy
/// @param k the flight's coefficients
/// @param q the point
/// @param vcas the CAS flown [m/s]
/// @return the configuration code
template <Phase P, class Num = num::Exact, class C, class T, class M, class B, class S>
BADATP_ALWAYS_INLINE T point_configuration(const Coefficients<C>& k, const PointQuery<T, M, B, S>& q, const T& vcas) {
  const auto by_rule = q.config < 0.0;
  if constexpr (P == Phase::Climb) {
    return climb_configuration_of(k, q.h_agl_m);
  } else if constexpr (P == Phase::Cruise) {
    return num::select(by_rule, code(Configuration::CR), q.config);
  } else {
    if (!num::any(by_rule)) return q.config;
    return num::select(by_rule, descent_configuration_of<Num>(k, q.h_agl_m, vcas, q.mass_kg), q.config);
  }
}

/// The control case of a point (3.1) for phase P, speed law L, engine type E and control rules R at
/// its air, speeds and configuration: climb at max climb thrust, cruise or level flight, descent at
/// descent thrust (and on the 3° path, Control::Flight), or a speed change; the energy share factor
/// of a constant law from its Mach number, q.cas_law and the layer.
/// @param k the flight's coefficients
/// @param q the point
/// @param air the air at the point
/// @param spd the speeds flown
/// @param config the configuration code
/// @return thrust, drag, fuel flow, ESF, C_pow,red, ROCD, TAS rate and the limits' flags
template <Phase P, SpeedLaw L, EngineType E, class Num = num::Exact, Control R = Control::Table, class C, class T,
          class M, class B, class S>
BADATP_ALWAYS_INLINE Forces<T> point_forces(const Coefficients<C>& k, const PointQuery<T, M, B, S>& q,
                                            const BasicAir<T>& air, const Speeds<T>& spd, const T& config) {
  if constexpr (P == Phase::Cruise) {
    if constexpr (R == Control::Table) {
      return cruise_at_speed<E>(k, q.h_m, q.mass_kg, air, spd.vtas, config, q.cos_phi);
    } else {
      constexpr int law = L == SpeedLaw::Accelerate ? 1 : L == SpeedLaw::Decelerate ? -1 : 0;
      return level_flight<E>(k, law, q.h_m, q.mass_kg, air, spd.vtas, config, q.cos_phi);
    }
  } else if constexpr (!constant_speed(L)) {
    return speed_change<P, E>(k, q.laws, L == SpeedLaw::Accelerate, q.h_m, q.mass_kg, air, spd.vtas, config, q.cos_phi);
  } else {
    const T esf = energy_share_constant_speed<Num>(spd.mach, q.cas_law, !q.laws.above_trop, temperature_ratio(air, k.atm));
    if constexpr (P == Phase::Climb) {
      return climb_at_speed<E>(k, q.laws, q.h_m, q.mass_kg, air, spd.vtas, esf, q.cos_phi);
    } else {
      Forces<T> f = descent_at_speed<E>(k, q.laws, q.h_m, q.mass_kg, air, spd.vtas, esf, config, q.cos_phi);
      if constexpr (R == Control::Flight) glide_path<E>(k, q.h_m, q.mass_kg, air, spd.vtas, config, f);
      return f;
    }
  }
}

/// What a point flies at the air `air` and the speeds `spd`: its configuration (point_configuration())
/// and the control case of phase P, speed law L, engine type E under the control rules R at it
/// (point_forces()); point_at()'s last steps, for a caller that has the air and the speeds (the
/// trajectory integrator's stages). The forces are built in place (no copy of a block's arrays).
/// @param k the flight's coefficients
/// @param q the point
/// @param air the air at the point
/// @param spd the speeds flown
/// @return the configuration and the forces
template <Phase P, SpeedLaw L, EngineType E, class Num = num::Exact, Control R = Control::Table, class C, class T,
          class M, class B, class S>
BADATP_ALWAYS_INLINE PointControl<T> point_control(const Coefficients<C>& k, const PointQuery<T, M, B, S>& q,
                                                   const BasicAir<T>& air, const Speeds<T>& spd) {
  const T config = point_configuration<P, Num>(k, q, spd.vcas);
  return PointControl<T>{config, point_forces<P, L, E, Num, R>(k, q, air, spd, config)};
}

/// Every quantity of a point: the air in the layer of q.laws (3.2), the speeds flown, the
/// configuration (3.5), the energy share factor (3.1) and the control case of phase P, speed law L,
/// engine type E under the control rules R. Element by element; with num::Exact a block's numbers
/// are those of the same call on each element alone, bit for bit.
/// @tparam P Phase::Climb, Phase::Cruise or Phase::Descent
/// @tparam L the speed law: a constant one (ConstantCas or ConstantMach; q.is_mach decides which
///         speed, q.cas_law which energy share), Accelerate or Decelerate (q.vtas is flown)
/// @tparam E the engine type
/// @tparam Num the numeric policy
/// @tparam R the control rules (Control::Table or Control::Flight)
/// @param k the flight's coefficients (C = double, or one per element)
/// @param q the point
/// @return air, speeds, configuration and forces
template <Phase P, SpeedLaw L, EngineType E, class Num = num::Exact, Control R = Control::Table, class C, class T,
          class M, class B, class S>
BADATP_ALWAYS_INLINE PointValues<T> point_at(const Coefficients<C>& k, const PointQuery<T, M, B, S>& q) {
  static_assert(P != Phase::Landed, "a landed state is computed as a descent");
  const BasicAir<T> air = q.air ? *q.air : atmosphere<Num>(q.h_m, k.atm, q.laws.above_trop);
  const Speeds<T> speed = point_speeds<L, Num>(q, air);
  return PointValues<T>{point_control<P, L, E, Num, R>(k, q, air, speed), air, speed};
}

}  // namespace generic

namespace detail {

/// Call f with the phase (Climb, Cruise or Descent; Landed counts as Descent) as a compile-time constant.
/// @param p the phase
/// @param f called as f(std::integral_constant<Phase, P>{})
/// @return what f returns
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

/// Call f with the speed law as a compile-time constant.
/// @param l the law
/// @param f called as f(std::integral_constant<SpeedLaw, L>{})
/// @return what f returns
template <class F>
decltype(auto) with_law(SpeedLaw l, F&& f) {
  switch (l) {
    case SpeedLaw::ConstantMach: return f(std::integral_constant<SpeedLaw, SpeedLaw::ConstantMach>{});
    case SpeedLaw::Accelerate: return f(std::integral_constant<SpeedLaw, SpeedLaw::Accelerate>{});
    case SpeedLaw::Decelerate: return f(std::integral_constant<SpeedLaw, SpeedLaw::Decelerate>{});
    case SpeedLaw::ConstantCas: break;
  }
  return f(std::integral_constant<SpeedLaw, SpeedLaw::ConstantCas>{});
}

/// Call f with the phase (Climb, Cruise or Descent), the speed law and the engine type as
/// compile-time constants.
/// @param p the phase
/// @param l the speed law
/// @param e the engine type
/// @param f called as f(phase, law, engine) with integral constants
/// @return what f returns
template <class F>
decltype(auto) with_mode(Phase p, SpeedLaw l, EngineType e, F&& f) {
  return with_phase(p, [&](auto ph) -> decltype(auto) {
    return with_law(l, [&](auto law) -> decltype(auto) { return with_engine(e, [&](auto en) { return f(ph, law, en); }); });
  });
}

/// The query of a table point at altitude h [m] and mass m [kg] flying `speed` (its laws from h and m).
inline generic::PointQuery<double, bool> table_query(const generic::Coefficients<double>& k, Phase phase, double h_m,
                                                      double m_kg, const ScheduledSpeed& speed, const PointOptions& opt) {
  const bool forced = opt.force_config && (phase == Phase::Descent || phase == Phase::Landed);
  return {h_m,           m_kg,        h_m - opt.h_field_m, generic::laws_at(k, h_m, m_kg),
          speed.is_mach, speed.vcas,  speed.mach,          0.0,
          !speed.is_mach, forced ? generic::code(opt.config) : -1.0,
          opt.bank_rad == 0.0 ? 1.0 : std::cos(opt.bank_rad)};  // (cos 0 = 1 without the call)
}

/// Point performance with the coefficients of the flight given (the table engine computes them once).
inline PointPerformance point_at_speed(const generic::Coefficients<double>& k, EngineType engine, Phase phase, double h_m,
                                       double m_kg, const ScheduledSpeed& speed, const PointOptions& opt) noexcept {
  using generic::Control;
  const generic::PointQuery<double, bool> q = table_query(k, phase, h_m, m_kg, speed, opt);
  const generic::PointValues<double> v = with_mode(phase, SpeedLaw::ConstantCas, engine, [&](auto p, auto l, auto e) {
    return generic::point_at<decltype(p)::value, decltype(l)::value, decltype(e)::value, num::Exact, Control::Table>(k, q);
  });
  PointPerformance r;
  r.phase = phase;
  r.h_m = h_m;
  r.mass_kg = m_kg;
  r.air = v.air;
  r.vtas = v.speed.vtas, r.vcas = v.speed.vcas, r.mach = v.speed.mach;
  r.constant_mach = speed.is_mach;
  r.config = static_cast<Configuration>(static_cast<int>(v.config));
  r.thrust_N = v.f.thrust_N;
  r.drag_N = v.f.drag_N;
  r.fuel_kgps = v.f.fuel_kgps;
  r.esf = v.f.esf;
  r.cpow_red = v.f.cpow_red;
  r.rocd_mps = v.f.rocd_mps;
  r.thrust_limited = v.f.thrust_limited;
  r.max_cruise_thrust_N = v.f.max_cruise_thrust_N;
  return r;
}
}  // namespace detail

/// Point performance at altitude h [m] and mass m [kg] in `phase`, flying the given speed, with
/// max climb thrust (climb), thrust = drag (cruise) or descent thrust (descent), as in the PTF/PTD
/// (6.6 note j). Landed counts as descent.
/// @param ac the aircraft model
/// @param gl the global parameters
/// @param phase the phase
/// @param h_m altitude [m], below about 20 km; NaN in, NaN out
/// @param m_kg mass [kg], > 0 (normally within [m_min, m_max])
/// @param speed the speed flown: a CAS [m/s] or a Mach number (e.g. scheduled_speed())
/// @param env temperature deviation ΔT_ISA [K] (finite) and atmosphere model
/// @param opt field elevation, reduced power, expedited descent, bank angle, forced configuration
/// @return the point: air, speeds, configuration, thrust, drag, fuel flow, ESF, ROCD (SI)
inline PointPerformance point_at_speed(const AircraftModel& ac, const Globals& gl, Phase phase, double h_m,
                                       double m_kg, const ScheduledSpeed& speed, const Environment& env,
                                       const PointOptions& opt = {}) noexcept {
  return detail::point_at_speed(generic::coefficients(ac, gl, env, opt.reduced_power, opt.expedited), ac.opf.engine,
                                phase, h_m, m_kg, speed, opt);
}

/// Point performance on the airline procedure speed schedule of `phase` (section 4).
/// @param ac the aircraft model
/// @param gl the global parameters
/// @param phase the phase (Landed counts as descent)
/// @param h_m altitude [m], below about 20 km; NaN in, NaN out
/// @param m_kg mass [kg], > 0 (normally within [m_min, m_max])
/// @param env temperature deviation ΔT_ISA [K] (finite) and atmosphere model
/// @param opt field elevation, reduced power, expedited descent, bank angle, speed overrides
/// @return the point: air, speeds, configuration, thrust, drag, fuel flow, ESF, ROCD (SI)
inline PointPerformance point_performance(const AircraftModel& ac, const Globals& gl, Phase phase, double h_m,
                                          double m_kg, const Environment& env = {},
                                          const PointOptions& opt = {}) noexcept {
  const ScheduledSpeed s = scheduled_speed(ac, gl, phase, h_m, m_kg, env, opt.h_field_m, opt.speeds);
  return point_at_speed(ac, gl, phase, h_m, m_kg, s, env, opt);
}

/// A flight's point performance prepared once: its coefficients in its atmosphere (with the options'
/// reduced power and expedited descent), its crossover altitudes and the speed schedules of its three
/// phases (section 4, with the options' field elevation and speed overrides). at() then costs the
/// point's arithmetic alone, and gives point_performance()'s result bit for bit: the same functions
/// of the same values. What a caller evaluating many points of one aircraft in one atmosphere keeps
/// (a simulator's tick, the PTF/PTD engine).
class PreparedPoint {
 public:
  /// Prepare the points of a model in an atmosphere.
  /// @param ac the aircraft model (not referenced afterwards)
  /// @param gl the global parameters
  /// @param env temperature deviation ΔT_ISA [K] (finite) and atmosphere model
  /// @param opt field elevation, reduced power, expedited descent, bank angle, speed overrides, forced configuration
  PreparedPoint(const AircraftModel& ac, const Globals& gl, const Environment& env = {}, const PointOptions& opt = {}) noexcept
      : k_(generic::coefficients(ac, gl, env, opt.reduced_power, opt.expedited)), engine_(ac.opf.engine), opt_(opt) {
    for (const Phase p : {Phase::Climb, Phase::Cruise, Phase::Descent})
      schedule_[index(p)] = speed_schedule(ac, gl, p, schedule_crossover_m(ac, p, env, opt.speeds),
                                           p == Phase::Cruise ? 0.0 : opt.h_field_m, opt.speeds);
  }
  /// Point performance on the speed schedule of `phase` (point_performance()).
  /// @param phase the phase (Landed counts as descent)
  /// @param h_m altitude [m], below about 20 km; NaN in, NaN out
  /// @param m_kg mass [kg], > 0 (normally within [m_min, m_max])
  /// @return the point: air, speeds, configuration, thrust, drag, fuel flow, ESF, ROCD (SI)
  PointPerformance at(Phase phase, double h_m, double m_kg) const noexcept {
    return at_speed(phase, h_m, m_kg, scheduled_speed(schedule(phase), h_m, m_kg));
  }
  /// Point performance flying a given speed (point_at_speed()).
  /// @param phase the phase (Landed counts as descent)
  /// @param h_m altitude [m]
  /// @param m_kg mass [kg], > 0
  /// @param speed the speed flown: a CAS [m/s] or a Mach number
  /// @return the point (SI)
  PointPerformance at_speed(Phase phase, double h_m, double m_kg, const ScheduledSpeed& speed) const noexcept {
    return detail::point_at_speed(k_, engine_, phase, h_m, m_kg, speed, opt_);
  }
  /// @param phase the phase (Landed counts as descent)
  /// @return its speed schedule
  const SpeedSchedule& schedule(Phase phase) const noexcept { return schedule_[index(phase)]; }
  /// @return the coefficients of the model in the atmosphere
  const generic::Coefficients<double>& coefficients() const noexcept { return k_; }

 private:
  static std::size_t index(Phase p) noexcept { return p == Phase::Climb ? 0 : p == Phase::Cruise ? 1 : 2; }
  generic::Coefficients<double> k_;
  EngineType engine_;
  PointOptions opt_;
  std::array<SpeedSchedule, 3> schedule_{};
};

}  // namespace badatp
