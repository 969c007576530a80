// Internal: the vectorised step of badatp::Fleet (fleet.hpp).
//
// What is the kernel's own: grouping (by phase, speed law and engine type: one compiled kernel per
// group, no per-element branches on any of them), gathering a group's aircraft into blocks of up
// to num::kBlockSize on the stack, the RK4 of a block, and scattering the steps it could take back.
// The physics is not: the step is detail::rk4_stages() and rk4_increment(), every stage is detail::stage_values()
// (the point composition: generic::point_control(), point_at()'s last steps), the mode at the end of
// the step is detail::mode_at() and the end of the phase detail::phase_ends(): the functions that
// the scalar step() evaluates for one aircraft, here on arrays. With the exact numeric policy the
// block's numbers are therefore those of step(), bit for bit; with num::Fast the transcendental
// functions are Eigen's vectorised ones.
//
// A block integrates one RK4 piece per aircraft under the mode it had at the start of the step. An
// aircraft whose mode changes or whose phase ends inside the step (a speed band, the crossover,
// the tropopause, a configuration, h_des, the reduced-power cut-off, the end of a speed change,
// top of climb or descent, landing) is not taken: Fleet::step() gives it to the scalar advance()
// with its event location, from its untouched start state. A level flight (detail::level_of()) is
// not given to the kernel at all: detail::level_step() takes it for less (fleet.hpp).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <vector>

#include "badatp/flight/detail/stepper.hpp"
#include "badatp/arrays/numeric_eigen.hpp"

namespace badatp::detail {

/// Visit the fields of two instances of the kernel's per-aircraft structs pairwise.
template <class A, class B, class F>
void for_each_field(FlightFacts<A>& a, const FlightFacts<B>& b, F&& f) {
  f(a.h_dep_m, b.h_dep_m), f(a.h_dest_m, b.h_dest_m), f(a.cruise_h_m, b.cruise_h_m), f(a.reduced_on, b.reduced_on);
  f(a.floor_h_m, b.floor_h_m);
}
template <class A, class B, class F>
void for_each_field(generic::ScheduleBand<A>& a, const generic::ScheduleBand<B>& b, F&& f) {
  f(a.lo_m, b.lo_m), f(a.hi_m, b.hi_m), f(a.inc_kt, b.inc_kt), f(a.cap_kt, b.cap_kt), f(a.top, b.top);
  f(a.mach, b.mach), f(a.h_trans_m, b.h_trans_m), f(a.c_vmin, b.c_vmin), f(a.v_stall_ref_mps, b.v_stall_ref_mps);
  f(a.m_ref_kg, b.m_ref_kg);
}
template <class A, class B, class F>
void for_each_field(ModeNumbers<A>& a, const ModeNumbers<B>& b, F&& f) {
  f(a.band, b.band), f(a.law, b.law), f(a.config, b.config), f(a.above_trop, b.above_trop);
  f(a.high_thrust, b.high_thrust), f(a.reduced, b.reduced);
}
static_assert(sizeof(FlightFacts<double>) == 5 * sizeof(double), "add the new field to for_each_field()");
static_assert(sizeof(generic::ScheduleBand<double>) == 10 * sizeof(double), "add the new field to for_each_field()");
static_assert(sizeof(ModeNumbers<double>) == 6 * sizeof(double), "add the new field to for_each_field()");

/// What the kernel keeps about one aircraft between steps.
struct FleetLane {
  // The flight's numbers, copied from its Context: the lanes of a group are read in the order of the
  // fleet's arrays, from one contiguous vector (no pointer chasing in the gather).
  generic::Coefficients<double> k{};
  FlightFacts<double> flight{};
  FlightFacts<double> base{};  ///< the flight's own facts (Context::flight): `flight` is that at the state
  const WindProfile* wind = nullptr;    ///< the flight's wind (nullptr: none)
  const Path* path = nullptr;           ///< the flight's path (nullptr: none)
  const WindVectorProfile* vectors = nullptr;  ///< the flight's wind vectors on its path (nullptr: none)
  EngineType engine = EngineType::Jet;
  Flight* run = nullptr;  ///< the flight being flown (its context and weather reader)
  Mode mode{};                          ///< the mode of the state the aircraft had after its last step
  ModeNumbers<double> mode_numbers{};
  generic::ScheduleBand<double> band{}; ///< the band of the mode's speed (the top band for Mach)
  // What the end of the kernel's last step computed at the state it left (valid while the state is
  // that one: `cache_valid`): the air, the speeds the mode flies there (constant laws) and the
  // state's CAS. The next step starts from them instead of computing them again.
  bool cache_valid = false;
  Air air{};
  generic::Speeds<double> speed{};
  double state_cas = 0;
  // On a route: the kernel takes a step only while the path's distance stays below limit_m (the
  // end of the path segment, and the top of descent where it ends a climb or a step descent).
  double limit_m = HUGE_VAL;
  // The state the mode above belongs to (a direct write to the fleet's arrays is noticed).
  bool mode_known = false;
  double known_h = 0, known_mass = 0, known_vtas = 0;
  int known_phase = -1, known_config = -1;

  /// Take the numbers of flight `f` (a new aircraft, or a new intent or environment).
  void set_flight(Flight& f) {
    run = &f;
    const Context& c = f.c;
    engine = c.engine;
    k = c.k;
    flight = base = c.flight;
    wind = c.env->wind.h_m.empty() ? nullptr : &c.env->wind;
    path = c.path;
    vectors = c.path && !c.env->wind_vectors.empty() ? &c.env->wind_vectors : nullptr;
    mode_known = cache_valid = false;
  }

  /// Take `md` as the mode of the aircraft's state.
  void set_mode(const Mode& md) {
    mode = md;
    mode_numbers = md.numbers();
    const Local none{};  // (the kernel takes no lane in a weather field: Fleet::kernel_takes())
    band = band_of_mode(run->c, md, none);
    cache_valid = false;
  }
};

/// The kernel: steps a group of aircraft of one phase P, speed law L and engine type E.
template <class Num>
class FleetKernel {
 public:
  using Block = num::Block;
  static constexpr int kChunk = num::kBlockSize;

  /// The state arrays of the fleet, indexed by aircraft.
  struct StateArrays {
    Eigen::ArrayXd &t_s, &dist_m, &h_m, &vtas, &mass_kg, &fuel_kg;
    const Eigen::ArrayXd& tod_m;
    Eigen::ArrayXi& config;
  };

  /// Step the aircraft idx[0..n) (all of phase P, law L, engine type E; with `cached`, all with a
  /// valid cache) by dt; taken[i] = 1 where the step was taken (the state arrays are updated there),
  /// 0 where the scalar path must take it.
  // (`cached` is a run-time flag, not a template parameter: it decides a few whole-block copies per
  // chunk, and as a parameter it doubled the kernel's instantiations and its compile time.)
  template <Phase P, SpeedLaw L, EngineType E>
  void step(std::vector<FleetLane>& lanes, const int* idx, int n, bool cached, double dt, StateArrays st,
            Eigen::Array<std::uint8_t, Eigen::Dynamic, 1>& taken) {
    cached_ = cached;
    for (int j0 = 0; j0 < n; j0 += kChunk)
      chunk<P, L, E>(lanes, idx + j0, std::min(kChunk, n - j0), dt, st, taken);
  }

 private:
  using Mask = num::mask_t<Block>;

  template <Phase P, SpeedLaw L, EngineType E>
  void chunk(std::vector<FleetLane>& lanes, const int* idx, int n, double dt, StateArrays st,
             Eigen::Array<std::uint8_t, Eigen::Dynamic, 1>& taken) {
    constexpr bool constant = constant_speed(L);
    constexpr bool level = P == Phase::Cruise;  // the altitude, and so the air, stay those of the start
    gather<P>(lanes, idx, n, st);
    // The four stages of RK4 under the mode (as rk4() takes them), in the mode's layer of the
    // atmosphere, band and laws; the first one from the cache.
    generic::Speeds<Block> spd;
    Rates<Block> k[4];
    set_mode_query<P, L>(q_, b_, laws_of(md_), md_.config, 1.0, h0_);  // the mode's part of the query, once a chunk
    rk4_stages(Vars<Block>{h0_, x0_, v0_, m0_}, dt, [&](int s, const Vars<Block>& y, double, Rates<Block>& r) {
      stage<P, L, E>(lanes, idx, s, y, spd, r);
    }, k);
    const Block dm = rk4_increment(dt, k, &Rates<Block>::dm);
    End e{Block(h0_ + rk4_increment(dt, k, &Rates<Block>::dh)), Block(x0_ + rk4_increment(dt, k, &Rates<Block>::dx)),
          Block(v0_ + rk4_increment(dt, k, &Rates<Block>::dv)), Block(m0_ + dm), dm, Block()};
    // The end state: the mode's speed there (constrain_speed()), then its mode and the phase-end
    // tests (classify(), with the last stage's rate of climb as the ceiling test's hint). The air is
    // that of the mode's layer, which is the end state's own wherever the mode stays the same.
    if constexpr (!level) air_ = generic::atmosphere<Num>(e.h, k_.atm, Mask(md_.above_trop != 0.0));
    if constexpr (constant) {
      if (!level) {
        move_stage_query<P, L, Num>(q_, b_, f_, e.h, e.m, e.v);
        spd = generic::point_speeds<L, Num>(q_, air_);
      }
      e.v = spd.vtas;
    }
    // The state's CAS: at a constant law the speeds' own, the band's CAS whose TAS the state flies
    // (or the Mach's CAS, tas_to_cas() of it), which is EvalMemo::state_cas()'s rule wherever the
    // step is taken (its end in the mode's band and layer); in level flight the end state's TAS and
    // air are the start's (a cruise band's CAS does not depend on the mass, as the stages assume).
    // A speed change's from its TAS (the band's CAS does not give it: the step is taken only while
    // the speed error exceeds kSpeedTol).
    if constexpr (constant) e.cas = level && cached_ ? c_cas_ : spd.vcas;
    else e.cas = generic::tas_to_cas<Num>(e.v, air_);
    const ModeNumbers<Block> md1 = mode_at<P, Num>(k_, b_, f_, md_.band, e.h, e.m, e.v, config0_, air_, e.cas);
    const Mask ends = phase_ends<P>(k_, f_, e.h, e.x, e.m, tod_, L == SpeedLaw::Accelerate, k[3].dh, [&] {
      move_stage_query<P, L, Num>(q_, b_, f_, e.h, e.m, e.v, constant ? &spd : nullptr);
      if (!constant) spd = generic::point_speeds<L, Num>(q_, air_);  // (a speed change: the end's TAS)
      q_.air = &air_;
      q_.speed = &spd;
      return stage_values<P, L, E, Num>(k_, q_).f.rocd_mps;
    });
    const Mask take = in_band(e.h) && !ends && same_mode(md1, md_) && e.x < limit_;
    scatter<constant>(lanes, idx, n, dt, st, taken, take, e, spd);
  }

  /// The end of a block's step: altitude, distance, TAS, mass, the mass's increment, the CAS.
  struct End {
    Block h, x, v, m, dm, cas;
  };

  /// The rates of stage s (0 … 3) of a block at the variables y: the air of the mode's layer (the
  /// cache's at stage 0; in level flight the start's throughout), the speeds flown (the cache's, or
  /// in level flight at a constant law the first stage's), the point composition, the wind.
  template <Phase P, SpeedLaw L, EngineType E>
  void stage(const std::vector<FleetLane>& lanes, const int* idx, int s, const Vars<Block>& y,
             generic::Speeds<Block>& spd, Rates<Block>& r) {
    constexpr bool constant = constant_speed(L);
    constexpr bool level = P == Phase::Cruise;
    const bool cached = cached_;
    if (s == 0 && cached) air_ = c_air_;
    else if (s == 0 || !level) air_ = generic::atmosphere<Num>(y.h, k_.atm, q_.laws.above_trop);
    // A constant law in level flight flies the same speed at every stage (the band's CAS in
    // cruise does not depend on the mass; a Mach is a Mach): those of the first stage.
    if (s == 0 && cached && constant) spd = c_spd_;
    else if (s == 0 && cached) spd = generic::speeds_at_tas(y.v, c_cas_, air_);  // (a speed change: the state's TAS)
    const bool given = (s > 0 && level && constant) || (s == 0 && cached);
    move_stage_query<P, L, Num>(q_, b_, f_, y.h, y.m, y.v, given ? &spd : nullptr);
    if (!given) spd = generic::point_speeds<L, Num>(q_, air_);
    q_.air = &air_;
    q_.speed = &spd;
    const StageValues<Block> sv = stage_values<P, L, E, Num>(k_, q_);
    r.dh = sv.f.rocd_mps;
    r.dx = sv.gs_air;
    r.dv = sv.f.dv_dt;
    r.dm = -sv.f.fuel_kgps;
    wind(lanes, idx, y.h, y.x, r.dx);
  }

  /// Scatter the steps taken into the state arrays, with what the next step starts from (the air, the
  /// constant law's speeds and the state's CAS at the end).
  template <bool Constant>
  void scatter(std::vector<FleetLane>& lanes, const int* idx, int n, double dt, StateArrays& st,
               Eigen::Array<std::uint8_t, Eigen::Dynamic, 1>& taken, const Mask& take, const End& e,
               const generic::Speeds<Block>& spd) const {
    for (int j = 0; j < n; ++j) {
      const Eigen::Index i = idx[j];
      FleetLane& l = lanes[static_cast<std::size_t>(i)];
      taken[i] = take[j] ? 1 : 0;
      l.cache_valid = take[j];
      if (!take[j]) continue;
      st.h_m[i] = e.h[j];
      st.dist_m[i] = e.x[j];
      st.vtas[i] = e.v[j];
      st.mass_kg[i] = e.m[j];
      st.fuel_kg[i] -= e.dm[j];
      st.t_s[i] += dt;
      st.config[i] = static_cast<int>(md_.config[j]);  // advance(): the state takes the mode's configuration
      l.air = Air{air_.T[j], air_.p[j], air_.rho[j], air_.a[j]};
      if constexpr (Constant) l.speed = generic::Speeds<double>{spd.vtas[j], spd.vcas[j], spd.mach[j]};
      l.state_cas = e.cas[j];
    }
  }

  /// The coefficients (in the order of generic::for_each_coefficient()) that the model of phase P
  /// reads: bit i for the i-th. The others are not gathered; they hold NaN in the chunk, so that a
  /// read of one would show in every number it reaches (test_fleet compares them all with step()).
  template <Phase P>
  static constexpr std::uint64_t coefficients_read() noexcept {
    auto bits = [](std::initializer_list<int> l) {
      std::uint64_t b = 0;
      for (int i : l) b |= std::uint64_t{1} << i;
      return b;
    };
    // the atmosphere (0-2), max climb thrust (3-6), clean drag (13-15), TSFC (21, 22), 5.2 (40)
    const std::uint64_t all = bits({0, 1, 2, 3, 4, 5, 6, 13, 14, 15, 21, 22, 40});
    if constexpr (P == Phase::Climb)  // reduced power and h_max/act (27-32), TO/IC thresholds (36, 37)
      return all | bits({27, 28, 29, 30, 31, 32, 36, 37});
    else if constexpr (P == Phase::Cruise)  // C_Tcr (7), idle and cruise fuel (23-25)
      return all | bits({7, 23, 24, 25});
    else  // descent thrust (8-12), AP/LD polars and C_des,exp (16-20), idle fuel (23, 24),
          // minimum speeds (26, 33-35), AP/LD thresholds (38, 39)
      return all | bits({8, 9, 10, 11, 12, 16, 17, 18, 19, 20, 23, 24, 26, 33, 34, 35, 38, 39});
  }

  /// Gather a chunk's coefficients (those phase P reads), flight facts, band and mode, state, and
  /// (cached_) the cache; note the lanes with a wind.
  template <Phase P>
  BADATP_FLATTEN void gather(const std::vector<FleetLane>& lanes, const int* idx, int n, const StateArrays& st) {
    constexpr std::uint64_t read = coefficients_read<P>();
    resize(n);
    int field = 0;
    generic::for_each_coefficient(k_, generic::Coefficients<double>{}, [&field](Block& d, const double&) {
      if (!(read >> field++ & 1u)) d.setConstant(std::nan(""));
    });
    n_windy_ = 0;
    constexpr int kAhead = 4;  // lanes prefetched ahead: a group's lanes are spread over the fleet
    for (int j = 0; j < std::min(n, kAhead); ++j) prefetch(lanes[static_cast<std::size_t>(idx[j])]);
    for (int j = 0; j < n; ++j) {
      if (j + kAhead < n) prefetch(lanes[static_cast<std::size_t>(idx[j + kAhead])]);
      const FleetLane& l = lanes[static_cast<std::size_t>(idx[j])];
      auto put = [j](Block& d, const double& s) { d[j] = s; };
      int f = 0;
      generic::for_each_coefficient(k_, l.k, [j, &f](Block& d, const double& s) {
        if (read >> f++ & 1u) d[j] = s;
      });
      for_each_field(f_, l.flight, put);
      for_each_field(b_, l.band, put);
      for_each_field(md_, l.mode_numbers, put);
      const Eigen::Index i = idx[j];
      h0_[j] = st.h_m[i], x0_[j] = st.dist_m[i], v0_[j] = st.vtas[i], m0_[j] = st.mass_kg[i];
      tod_[j] = st.tod_m[i];
      limit_[j] = l.limit_m;
      config0_[j] = st.config[i];
      if (l.vectors || l.wind) windy_[static_cast<std::size_t>(n_windy_++)] = j;
      if (cached_) {
        c_air_.T[j] = l.air.T, c_air_.p[j] = l.air.p, c_air_.rho[j] = l.air.rho, c_air_.a[j] = l.air.a;
        c_spd_.vtas[j] = l.speed.vtas, c_spd_.vcas[j] = l.speed.vcas, c_spd_.mach[j] = l.speed.mach;
        c_cas_[j] = l.state_cas;
      }
    }
  }

  /// Ask for the cache lines of a lane before they are read.
  static void prefetch(const FleetLane& l) noexcept {
#if defined(__GNUC__) || defined(__clang__)
    const char* p = reinterpret_cast<const char*>(&l);
    for (std::size_t o = 0; o < sizeof(FleetLane); o += 64) __builtin_prefetch(p + o);
#else
    (void)l;
#endif
  }

  /// Whether altitude h lies in the mode's band (and on its side of the crossover): the condition
  /// under which scheduled_speed() gives the mode's band, as speeds_flown() and constrain_speed() test it.
  Mask in_band(const Block& h) const {
    return generic::in_band(b_, h) && (generic::schedule_is_mach(b_, h) == (md_.band == double(ScheduledSpeed::kMachBand)));
  }

  /// The ground speed from V cos γ at altitude h and path distance x: the wind triangle for the
  /// aircraft with wind vectors on a path (at the track of the lane's segment there, as evaluate()),
  /// plus the tailwind of those with a wind profile (the chunk's lanes with a wind: gather()).
  void wind(const std::vector<FleetLane>& lanes, const int* idx, const Block& h, const Block& x, Block& gs) const {
    for (int w = 0; w < n_windy_; ++w) {
      const int j = windy_[static_cast<std::size_t>(w)];
      const FleetLane& l = lanes[static_cast<std::size_t>(idx[j])];
      if (l.vectors) {
        const WindVector v = l.vectors->at(h[j]);
        gs[j] = wind_ground_speed(gs[j], l.path->track_rad(l.mode.segment, x[j]), v.east_mps, v.north_mps);
      }
      if (const WindProfile* p = l.wind) gs[j] += p->at(h[j]);
    }
  }

  void resize(int n) {
    auto sz = [n](Block& b, const double&) { b.resize(n); };
    generic::for_each_coefficient(k_, generic::Coefficients<double>{}, sz);
    for_each_field(f_, FlightFacts<double>{}, sz);
    for_each_field(b_, generic::ScheduleBand<double>{}, sz);
    for_each_field(md_, ModeNumbers<double>{}, sz);
    for (Block* b : {&h0_, &x0_, &v0_, &m0_, &tod_, &limit_, &config0_}) b->resize(n);
    if (cached_)
      for (Block* b : {&c_air_.T, &c_air_.p, &c_air_.rho, &c_air_.a, &c_spd_.vtas, &c_spd_.vcas, &c_spd_.mach, &c_cas_})
        b->resize(n);
  }

  generic::Coefficients<Block> k_{};
  FlightFacts<Block> f_{};
  generic::ScheduleBand<Block> b_{};
  ModeNumbers<Block> md_{};
  Block h0_, x0_, v0_, m0_, tod_, limit_, config0_;
  BasicAir<Block> c_air_{}, air_{};
  generic::Speeds<Block> c_spd_{};
  Block c_cas_;
  generic::PointQuery<Block, Mask, double, bool> q_{};  ///< the chunk's query (stage_query(), move_stage_query())
  std::array<int, kChunk> windy_{};  ///< the chunk's elements whose lane has a wind (the first n_windy_)
  int n_windy_ = 0;
  bool cached_ = false;  ///< whether the group being stepped has a valid cache (step())
};

}  // namespace badatp::detail
