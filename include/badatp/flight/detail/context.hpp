// Internal: the flight's context, what a flight fixes before it is flown (the model's coefficients
// in the flight's atmosphere, the schedules of its three phases, its facts, its path), computed
// once and never changed while it is flown.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <type_traits>

#include "badatp/flight/detail/rhs.hpp"
#include "badatp/flight/inputs.hpp"
#include "badatp/flight/state.hpp"
#include "badatp/lateral/path.hpp"

namespace badatp::detail {

/// The air and speeds of the last evaluations of a flight: a step evaluates the state it starts from
/// more than once (its mode, its first stage, the sample of the step before and that sample's mode),
/// and a cruise at a constant Mach keeps its altitude and TAS from step to step. The same inputs give
/// the same values bit for bit, so the memo only skips work: each entry is keyed on every input of
/// its function (altitude, the atmosphere's constants and layer; the TAS, CAS or Mach in that air).
struct EvalMemo {
  /// The air at h_m in the layer `above` (generic::atmosphere()).
  const Air& air_at(double h_m, const AtmosphereParams<double>& a, bool above) noexcept {
    if (!(h_m == h_ && a.T0_p == atm_.T0_p && a.h_trop == atm_.h_trop && a.dT_T == atm_.dT_T && above == above_)) {
      h_ = h_m, atm_ = a, above_ = above;
      air_ = generic::atmosphere(h_m, a, above);
      ++gen_;
    }
    return air_;
  }
  /// The air at h_m in its own layer (generic::atmosphere(h, a)).
  const Air& air_at(double h_m, const AtmosphereParams<double>& a) noexcept {
    return air_at(h_m, a, generic::above_tropopause(a, h_m));
  }
  /// The CAS of TAS `vtas` [m/s] in the air of the last air_at() (generic::tas_to_cas()).
  double cas_of(double vtas) noexcept {
    if (kind_ == 2 && speed_gen_ == gen_ && vtas == speed_.vtas) return speed_.vcas;  // (speeds_at_mach(): the same conversion)
    if (!(vtas == tas_ && cas_gen_ == gen_)) tas_ = vtas, cas_gen_ = gen_, cas_ = generic::tas_to_cas(vtas, air_);
    return cas_;
  }
  /// The CAS [m/s] of a state of TAS `vtas` [m/s] in a CAS band whose CAS at the state's mass is
  /// `band_cas`, in the air of the last air_at(): `band_cas` where it gives that
  /// TAS there (a constant-CAS law's state: the TAS is cas_to_tas() of it, and tas_to_cas() of the
  /// TAS would give it again but for rounding), else cas_of(). A function of its arguments and the
  /// air only: the memo of speeds() at this band's CAS, when it holds one, saves the conversion.
  double state_cas(double vtas, double band_cas) noexcept {
    if (kind_ == 1 && in_ == band_cas && speed_gen_ == gen_) return speed_.vtas == vtas ? band_cas : cas_of(vtas);
    const double back = cas_of(vtas);
    // (tas_to_cas(cas_to_tas(x)) is x to 2.6e-14 relative at 60 m/s, 9e-11 at 1 m/s, 3e-7 at 0.01 m/s:
    // far from it, the band's CAS cannot give this TAS; at 1 m/s and below the check decides)
    if (band_cas > 1.0 && !(std::fabs(back - band_cas) <= kStateCasNear * band_cas)) return back;
    return generic::cas_to_tas(band_cas, air_) == vtas ? band_cas : back;
  }
  /// Relative distance between a TAS's conversion back and a band's CAS (above 1 m/s) beyond which
  /// the band's CAS does not give that TAS (state_cas()).
  static constexpr double kStateCasNear = 1e-6;
  /// The speeds of a point of law L in the air of the last air_at() (generic::point_speeds()).
  template <SpeedLaw L, class Q>
  const generic::Speeds<double>& speeds(const Q& q) noexcept {
    const int kind = !constant_speed(L) ? 0 : q.is_mach ? 2 : 1;
    const double in = kind == 0 ? q.vtas : kind == 2 ? q.mach : q.vcas;
    if (!(kind == kind_ && in == in_ && speed_gen_ == gen_)) {
      kind_ = kind, in_ = in, speed_gen_ = gen_;
      speed_ = kind == 0 ? generic::speeds_at_tas(q.vtas, cas_of(q.vtas), air_)
               : kind == 2 ? generic::speeds_at_mach(q.mach, air_) : generic::speeds_at_cas(q.vcas, air_);
    }
    return speed_;
  }

 private:
  double h_ = NAN;
  AtmosphereParams<double> atm_{NAN, NAN, NAN};
  bool above_ = false;
  Air air_{};
  unsigned gen_ = 0;
  double tas_ = NAN, cas_ = NAN;
  unsigned cas_gen_ = ~0u;
  int kind_ = -1;
  double in_ = NAN;
  unsigned speed_gen_ = ~0u;
  generic::Speeds<double> speed_{};
};

/// Discrete mode of the right-hand side (constant over an integration stage).
struct Mode {
  Phase phase = Phase::Climb;
  SpeedLaw law = SpeedLaw::ConstantCas;
  int band = 0;
  Configuration config = Configuration::CR;
  bool above_trop = false, high_descent_thrust = false, reduced = false;
  bool unused_ = false;  ///< (no padding: operator== compares the bytes)
  int segment = -1;  ///< the path segment (−1: no route)
  /// Every field equal: the object representations, compared at once (a step compares modes several
  /// times; field by field, with a branch each, cost 2 % of a flight's instructions).
  bool operator==(const Mode& o) const noexcept { return std::memcmp(this, &o, sizeof(Mode)) == 0; }
  bool operator!=(const Mode& o) const noexcept { return !(*this == o); }
  /// The mode's numbers (as a block holds them).
  ModeNumbers<double> numbers() const noexcept {
    return {static_cast<double>(band), law_code(law), generic::code(config), above_trop ? 1.0 : 0.0,
            high_descent_thrust ? 1.0 : 0.0, reduced ? 1.0 : 0.0};
  }
};
static_assert(std::has_unique_object_representations_v<Mode>, "Mode::operator== compares bytes: no padding");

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

/// The last evaluation of a flight (evaluation.hpp: evaluate(Flight&, ...)), keyed on what it reads
/// of its state (altitude, mass, TAS, distance and time: the weather and the path are read at
/// them) and on its mode: the sample at a step's end and the next step's first stage evaluate the
/// same state under the same mode.
struct LastEval {
  bool valid = false;
  double h_m = 0, mass_kg = 0, vtas = 0, dist_m = 0, t_s = 0;
  Mode md{};
  Eval e{};
  bool matches(const State& s, const Mode& m) const noexcept {
    return valid && s.h_m == h_m && s.mass_kg == mass_kg && s.vtas == vtas && s.dist_m == dist_m && s.t_s == t_s &&
           m == md;
  }
  void keep(const State& s, const Mode& m, const Eval& v) noexcept {
    valid = true, h_m = s.h_m, mass_kg = s.mass_kg, vtas = s.vtas, dist_m = s.dist_m, t_s = s.t_s, md = m, e = v;
  }
};

struct Context;

/// What a level flight keeps from state to state (evaluation.hpp: level_of()): a cruise (without a
/// route, or on one without a weather field) at a constant-speed law whose speed does not depend on
/// the mass (the Mach, or a CAS not based on V_stall) holds its altitude (ROCD exactly 0) and its
/// TAS, so its stages and steps differ only in mass and distance, which the right-hand side then
/// reads only as the mass and, in a wind triangle, as the track (a turn's bank is its segment's,
/// the mode's, at the ground speed of that track). The query, the air,
/// the speeds and the wind of the first state then serve every later one at the same altitude and
/// mode; an evaluation is the point composition at the mass alone (the same operations as
/// evaluate(), so the same bits). Keyed on the mode and the altitude.
struct LevelCache {
  bool keyed = false;  ///< md and h_m hold a key (and `level` says whether it is a level flight)
  bool level = false;  ///< the key is a level flight: what follows is set
  Mode md{};
  double h_m = NAN;
  generic::PointQuery<double, bool> q{};  ///< the query of the key's states but for the mass
  Air air{};
  generic::Speeds<double> speed{};
  double wind_mps = 0.0;  ///< the along-track wind at h_m
  double bank_rad = 0.0;  ///< the bank of the mode's path segment (a turn's) at the TAS, in still air
  /// On a route with wind vectors: the wind triangle is solved at each state's track (its bank in a
  /// turn and its ground speed), with the wind vector at h_m.
  bool triangle = false;
  WindVector wind{};  ///< the wind vector at h_m (with `triangle`)
  double dT_isa_K = 0.0;
  /// evaluate() of a state of the key at mass m and distance d (level_eval<L, E>() of the key's law
  /// and the engine)
  Eval (*eval)(const Context& c, const LevelCache& lv, double m, double d) noexcept = nullptr;
  /// The rates of eval() at mass m from the key's mass-independent numbers below (level_rates<E>():
  /// the lift's denominator, the polar, the max cruise thrust, the TSFC), where the key allows them
  /// (a clean configuration, no wind triangle) and gave eval()'s rates bit for bit; else nullptr.
  Rates<double> (*rates)(const LevelCache& lv, double m) noexcept = nullptr;
  double lift_den = 0.0;  ///< ρ V² S cos φ, as lift_coefficient() forms it
  double cd0 = 0.0, cd2 = 0.0, s_m2 = 0.0;  ///< the clean polar and the wing area
  double t_max_N = 0.0;   ///< the max cruise thrust at h_m and the TAS
  double tsfc = 0.0;      ///< the TSFC at the TAS (jets, turboprops) [kg/(min·kN)], or the piston's fuel flow [kg/s]
  double cfcr = 0.0;      ///< C_fcr
  bool matches(const Mode& m, double h) const noexcept { return keyed && h == h_m && m == md; }
};

/// What a flight fixes, computed once: the model's coefficients in the flight's atmosphere, the
/// schedules of its three phases, its facts, and its path when it flies a route. Refers to the
/// model, globals, intent, environment and path. In a weather field (on a route) the coefficients
/// that depend on ΔT_ISA and the crossovers are those of the local ΔT_ISA at each evaluation
/// (air_along_path.hpp); this context keeps the flight's own.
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
        delta_trans{schedule_crossover_ratio(a, Phase::Climb, i.climb_speeds),
                    schedule_crossover_ratio(a, Phase::Cruise, i.cruise_speeds),
                    schedule_crossover_ratio(a, Phase::Descent, i.descent_speeds)},
        weather(path ? e.weather : nullptr) {
    for (std::size_t ph = 0; ph < 3; ++ph) theta_trans[ph] = generic::crossover_theta(delta_trans[ph]);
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
  std::array<double, 3> theta_trans{};    ///< θ of the crossovers (pressure_theta(); ΔT-independent)
  static std::size_t index_of(Phase p) noexcept { return p == Phase::Climb ? 0 : p == Phase::Cruise ? 1 : 2; }
  const SpeedSchedule& schedule_of(Phase p) const noexcept { return schedule[index_of(p)]; }
  /// The last evaluations' air and speeds (a cache: not part of what the flight fixes).
  mutable EvalMemo memo;
  /// The band of the last mode asked for without a weather field (modes.hpp: band_of_mode()), a
  /// cache keyed on what it depends on there: the phase, the band and the path segment.
  mutable struct {
    bool valid = false;
    Phase phase = Phase::Climb;
    int band = 0, segment = -1;
    generic::ScheduleBand<double> b{};
    generic::ScheduleBand<double> field{};  ///< the band of the last call in a weather field (not kept: not a key)
  } band_memo;
  /// The path segment of the last lookup (segment_of(c, s)), where the next one starts.
  mutable int segment_hint = 0;
};

/// The path segment of a state (−1 without a route).
inline int segment_of(const Context& c, const State& s) noexcept {
  return c.path ? c.path->segment_of(s.dist_m, c.segment_hint) : -1;
}

}  // namespace badatp::detail
