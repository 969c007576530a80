/// @file
/// @brief Fleet: N aircraft of mixed types stepped together by one fixed dt, state held as a structure of
/// arrays (Eigen::Array), with the physics of the scalar step() (trajectory.hpp) evaluated on blocks.
///
/// A step has three paths. An aircraft in a level flight (a cruise at a constant speed that the mass
/// does not change: detail::level_of()) takes detail::level_step(), whose stages differ only in mass
/// (the key's mass-independent numbers computed once per level): about 460 instructions per
/// aircraft-step against 1,170 in the kernel's cruise blocks. Every other aircraft goes to the vectorised
/// kernel (detail/fleet_kernel.hpp), grouped by phase, speed law and engine type, which integrates
/// one RK4 piece under its current mode with the generic model on arrays. The aircraft whose mode
/// changes or whose phase ends inside the step (in either) are given to the scalar detail::advance()
/// with its event location instead. With the exact numeric policy (Fleet) all paths make the same
/// floating-point operations, so the fleet and step() agree bit for bit (test_fleet; see there for
/// FMA builds); FastFleet uses vectorised pow/exp/log in the kernel (agreement to about 1e-12
/// relative over whole flights, test_fleet).
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <type_traits>
#include <vector>

#include "badatp/arrays/detail/fleet_kernel.hpp"
#include "badatp/flight/trajectory.hpp"

namespace badatp {

/// Identifier of an aircraft in a Fleet; stays valid until that aircraft is removed.
using FleetId = std::uint32_t;

/// A fleet whose vectorised kernel uses the numeric policy Num (num::Exact or num::Fast).
/// @tparam Num the numeric policy of the kernel (the scalar path is exact in both)
template <class Num>
class BasicFleet {
 public:
  /// Reserve room for `capacity` aircraft (adding beyond it grows the arrays geometrically).
  /// @param capacity number of aircraft to reserve room for
  explicit BasicFleet(std::size_t capacity = 0) { reserve(capacity); }

  /// Add an aircraft in state `s`; the model, globals, intent and environment are referenced, not
  /// copied: they must outlive the aircraft's membership, and may change only together with a
  /// set_state() of that aircraft (which reads them again). Returns its id.
  /// @param ac the aircraft model (referenced)
  /// @param gl the global parameters (referenced)
  /// @param intent the flight's intent (referenced)
  /// @param env the flight's environment (referenced)
  /// @param s the initial state (e.g. initial_state()), copied into the arrays
  /// @return the aircraft's id (ids of removed aircraft are reused)
  FleetId add(const AircraftModel& ac, const Globals& gl, const Intent& intent, const FlightEnvironment& env,
              const State& s) {
    return add(ac, gl, intent, env, nullptr, s);
  }
  /// Add an aircraft that flies a path (a Route, referenced like the intent: a clearance changes the
  /// route and is followed by set_state()). Its steps are those of step() with the path, bit for bit.
  /// @param ac the aircraft model (referenced)
  /// @param gl the global parameters (referenced)
  /// @param intent the flight's intent (referenced)
  /// @param env the flight's environment (referenced)
  /// @param path the path flown (referenced; nullptr: none)
  /// @param s the initial state (e.g. initial_state() with the path), copied into the arrays
  /// @return the aircraft's id (ids of removed aircraft are reused)
  FleetId add(const AircraftModel& ac, const Globals& gl, const Intent& intent, const FlightEnvironment& env,
              const Path* path, const State& s) {
    check_weather_inputs(env, path, "badatp::Fleet::add");
    if (size_ == capacity()) reserve(capacity() == 0 ? 64 : 2 * capacity());
    const Eigen::Index i = static_cast<Eigen::Index>(size_);
    put(i, s);
    flights_[size_] = std::make_unique<detail::Flight>(ac, gl, intent, env, path);  // the flight's constants, once
    lanes_[size_] = detail::FleetLane{};
    lanes_[size_].set_flight(*flights_[size_]);
    FleetId id;
    if (!free_ids_.empty()) {
      id = free_ids_.back();
      free_ids_.pop_back();
    } else {
      id = static_cast<FleetId>(index_of_id_.size());
      index_of_id_.push_back(0);
    }
    index_of_id_[id] = size_;
    id_of_index_[size_] = id;
    ++size_;
    return id;
  }

  /// Remove an aircraft (a landed one, for instance): the last aircraft takes its place; no reallocation.
  /// @param id an id of the fleet
  /// @throws std::out_of_range when id names no aircraft of the fleet
  void remove(FleetId id) {
    const std::size_t i = index(id);
    const std::size_t last = size_ - 1;
    if (i != last) {
      put(static_cast<Eigen::Index>(i), state(id_of_index_[last]));
      lanes_[i] = lanes_[last];
      std::swap(flights_[i], flights_[last]);
      id_of_index_[i] = id_of_index_[last];
      index_of_id_[id_of_index_[i]] = i;
    }
    flights_[last].reset();
    index_of_id_[id] = kNone;
    free_ids_.push_back(id);
    --size_;
  }

  /// Advance every aircraft by dt [s] (> 0, finite; std::invalid_argument otherwise), exactly as
  /// step() advances each one. Landed aircraft stay where they are. No allocation once the fleet has
  /// been stepped at its size.
  /// @param dt the time step [s], > 0 and finite
  /// @throws std::invalid_argument when dt is not positive and finite
  void step(double dt) {
    if (!(dt > 0.0) || !std::isfinite(dt)) throw std::invalid_argument("badatp::Fleet::step: dt must be positive and finite");
    const Eigen::Index n = static_cast<Eigen::Index>(size_);
    if (taken_.size() < n) {
      const Eigen::Index c = std::max<Eigen::Index>(n, static_cast<Eigen::Index>(capacity()));
      taken_.resize(c);
      group_.resize(c);
      order_.resize(static_cast<std::size_t>(c));
    }
    // 1. The mode of every aircraft and its kernel group, the aircraft ordered by group; 2. the
    //    vectorised step, group by group; 3. the scalar step (with its event location) for the
    //    aircraft the kernel did not take.
    group_aircraft(n);
    const typename detail::FleetKernel<Num>::StateArrays st{t_s, dist_m, h_m, vtas, mass_kg, fuel_kg, tod_m, config};
    run_all(dt, st);
    for (Eigen::Index i = 0; i < n; ++i) finish(i, dt);
  }

  /// Aircraft-steps taken so far by each path (landed aircraft are not counted).
  struct Stats {
    std::uint64_t vectorised = 0;  ///< by the vectorised kernel (one RK4 piece, no mode change)
    std::uint64_t scalar = 0;      ///< by the scalar step with event location
    std::uint64_t level = 0;       ///< by the level flight's step (detail::level_step(): a cruise at constant speed)
  };
  /// @return the aircraft-steps taken so far by each path
  const Stats& stats() const noexcept { return stats_; }
  /// Memory of the fleet's per-aircraft data beyond the state arrays [bytes]: the flight's
  /// constants (coefficients, schedules), the kernel's lane, the group lists and index maps.
  /// @return the number of bytes per aircraft
  static constexpr std::size_t bytes_per_aircraft() noexcept {
    return sizeof(detail::Flight) + sizeof(std::unique_ptr<detail::Flight>) + sizeof(detail::FleetLane) +
           2 * sizeof(std::uint8_t) + sizeof(int) + sizeof(FleetId) + sizeof(std::size_t);
  }

  /// The state of an aircraft.
  /// @param id an id of the fleet
  /// @return a copy of its state
  /// @throws std::out_of_range when id names no aircraft of the fleet
  State state(FleetId id) const { return get(static_cast<Eigen::Index>(index(id))); }
  /// Overwrite the state of an aircraft and read its intent and environment again (the fleet keeps
  /// what it derives from them): call it when a controller's new clearance changed the Intent.
  /// @param id an id of the fleet
  /// @param s the new state
  /// @throws std::out_of_range when id names no aircraft of the fleet
  void set_state(FleetId id, const State& s) {
    const std::size_t i = index(id);
    put(static_cast<Eigen::Index>(i), s);
    const detail::Context& c = flights_[i]->c;
    flights_[i] = std::make_unique<detail::Flight>(*c.ac, *c.gl, *c.intent, *c.env, c.path);
    lanes_[i].set_flight(*flights_[i]);
  }
  /// Whether an id names an aircraft of the fleet.
  /// @param id any id
  /// @return true while the aircraft of id is in the fleet
  bool contains(FleetId id) const noexcept { return id < index_of_id_.size() && index_of_id_[id] != kNone; }

  /// @return the number of aircraft in the fleet (the live prefix of the arrays)
  std::size_t size() const noexcept { return size_; }
  /// @return the number of aircraft the arrays hold without growing
  std::size_t capacity() const noexcept { return static_cast<std::size_t>(h_m.size()); }

  /// Grow the arrays to hold `n` aircraft (never shrinks).
  /// @param n number of aircraft
  void reserve(std::size_t n) {
    if (n <= capacity()) return;
    const Eigen::Index c = static_cast<Eigen::Index>(n);
    for (auto* a : {&t_s, &dist_m, &h_m, &vtas, &mass_kg, &fuel_kg, &cruise_h_m, &tod_m, &lat_deg, &lon_deg, &track_deg,
                    &heading_deg})
      a->conservativeResize(c);
    for (auto* a : {&phase, &config}) a->conservativeResize(c);
    flags.conservativeResize(c);
    lanes_.resize(n);
    flights_.resize(n);
    id_of_index_.resize(n);
  }

  // Structure of arrays (the first size() elements are live), in the units of State, for vectorised
  // reads by the caller (e.g. all altitudes at once). Element values may be written between steps
  // (the next step notices and re-derives that aircraft's mode; or use set_state); never resize
  // these arrays: reserve() does, consistently.
  /// @var t_s
  /// Time since take-off [s] of each aircraft (State::t_s).
  /// @var dist_m
  /// Along-track ground distance [m] (State::dist_m).
  /// @var h_m
  /// Altitude [m] (State::h_m).
  /// @var vtas
  /// True airspeed [m/s] (State::vtas).
  /// @var mass_kg
  /// Mass [kg] (State::mass_kg).
  /// @var fuel_kg
  /// Fuel used [kg] (State::fuel_kg).
  /// @var cruise_h_m
  /// Altitude held in cruise [m] (State::cruise_h_m).
  /// @var tod_m
  /// Top-of-descent distance [m] (State::tod_m).
  /// @var phase
  /// Phase as int (State::phase: Climb 0, Cruise 1, Descent 2, Landed 3).
  /// @var config
  /// Configuration as int (State::config: TO 0 … LD 4).
  /// @var flags
  /// Sticky SampleFlag bits (State::flags).
  /// @var lat_deg
  /// Latitude [deg] on a route (State::lat_deg; NaN without one).
  /// @var lon_deg
  /// Longitude [deg] on a route (State::lon_deg).
  /// @var track_deg
  /// True track [deg] on a route (State::track_deg).
  /// @var heading_deg
  /// True heading [deg] on a route (State::heading_deg).
  Eigen::ArrayXd t_s, dist_m, h_m, vtas, mass_kg, fuel_kg, cruise_h_m, tod_m, lat_deg, lon_deg, track_deg, heading_deg;
  Eigen::ArrayXi phase, config;
  Eigen::Array<std::uint32_t, Eigen::Dynamic, 1> flags;

 private:
  static constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  static constexpr std::size_t kGroups = 72;
  static constexpr std::uint8_t kNoGroup = 0xff;
  /// Kernel group of a mode: [phase][speed law][engine type][cache valid].
  static std::size_t group_of(Phase p, SpeedLaw l, EngineType e, bool cached) noexcept {
    return 24 * static_cast<std::size_t>(p) + 6 * static_cast<std::size_t>(l) + 2 * static_cast<std::size_t>(e) + cached;
  }
  /// Whether the vectorised kernel takes a lane's step: on a route, only on a straight segment and
  /// without a wind or weather field (turns, winds and temperatures by position and time, the
  /// segment changes are the scalar step's).
  static bool kernel_takes(const detail::FleetLane& l) noexcept {
    if (!l.path) return true;
    const detail::Context& c = l.run->c;
    return l.limit_m > 0.0 && c.path->segments()[static_cast<std::size_t>(l.mode.segment)].radius_m == 0.0 &&
           c.weather == nullptr;
  }
  /// Whether aircraft i flies a level flight (detail::level_of()): its step is detail::level_step()'s
  /// (finish()), which costs less than the kernel's for it.
  bool level_lane(detail::FleetLane& l, Eigen::Index i) const noexcept {
    return l.mode.phase == Phase::Cruise && constant_speed(l.mode.law) && detail::level_of(*l.run, get(i), l.mode);
  }
  /// A route lane's facts (the segment's level and floor) and distance limit at aircraft i's state.
  void on_route(detail::FleetLane& l, Eigen::Index i) const noexcept {
    const detail::Context& c = l.run->c;
    if (l.mode.segment < 0) return;
    const State s = get(i);
    l.flight = detail::facts_at(c, l.mode.segment, s);
    const PathSegment& g = c.path->segments()[static_cast<std::size_t>(l.mode.segment)];
    l.limit_m = g.s1_m;
    if (s.phase == Phase::Climb || (s.phase == Phase::Descent && s.dist_m < s.tod_m)) l.limit_m = std::min(l.limit_m, s.tod_m);
    // A cruise whose level is no longer the path's (a clearance, a step) ends at once: classify()'s,
    // the scalar step's (limit −inf: the kernel does not take it).
    if (detail::level_changed(l.flight, s)) l.limit_m = -HUGE_VAL;
  }
  /// The lane's mode is that of aircraft i's current state.
  void remember(detail::FleetLane& l, Eigen::Index i) const noexcept {
    l.mode_known = true;
    l.known_h = h_m[i];
    l.known_mass = mass_kg[i];
    l.known_vtas = vtas[i];
    l.known_phase = phase[i];
    l.known_config = config[i];
  }

  /// The mode of every aircraft (kept from its last step while its state is unchanged, otherwise
  /// derived again as advance() does at its start) and its kernel group; the aircraft ordered by
  /// group (a counting sort into order_).
  void group_aircraft(Eigen::Index n) {
    std::fill(group_begin_.begin(), group_begin_.end(), 0);
    for (Eigen::Index i = 0; i < n; ++i) {
      taken_[i] = 0;
      group_[i] = kNoGroup;
      if (static_cast<Phase>(phase[i]) == Phase::Landed) continue;
      detail::FleetLane& l = lanes_[static_cast<std::size_t>(i)];
      if (!(l.mode_known && l.known_h == h_m[i] && l.known_mass == mass_kg[i] && l.known_vtas == vtas[i] &&
            l.known_phase == phase[i] && l.known_config == config[i])) {
        l.set_mode(detail::mode_of(*l.run, get(i)));
        remember(l, i);
      }
      if (l.path) on_route(l, i);  // (the lane's copies: no read of the aircraft's Flight, a cache miss)
      else l.flight.floor_h_m = detail::descent_floor_m(l.base, static_cast<Phase>(phase[i]), dist_m[i], tod_m[i]);
      if (!kernel_takes(l) || level_lane(l, i)) continue;  // the level or the scalar step
      group_[i] = static_cast<std::uint8_t>(group_of(l.mode.phase, l.mode.law, l.engine, l.cache_valid));
      ++group_begin_[group_[i] + 1u];
    }
    for (std::size_t g = 0; g < kGroups; ++g) group_begin_[g + 1] += group_begin_[g];
    std::array<int, kGroups + 1> next = group_begin_;
    for (Eigen::Index i = 0; i < n; ++i)
      if (group_[i] != kNoGroup) order_[static_cast<std::size_t>(next[group_[i]]++)] = static_cast<int>(i);
  }

  /// After the kernel: aircraft i's position on its route where the kernel took its step, else the
  /// level flight's step where it takes it (level_step(), from the mode of the state), else the
  /// scalar step (advance(), which also gives the mode of the state it leaves).
  void finish(Eigen::Index i, double dt) {
    detail::FleetLane& l = lanes_[static_cast<std::size_t>(i)];
    if (taken_[i]) {
      ++stats_.vectorised;
      remember(l, i);
      if (l.path) {  // the position at the new distance, as advance() sets it
        State s = get(i);
        detail::locate(*l.run, s);
        put(i, s);
      }
      return;
    }
    if (static_cast<Phase>(phase[i]) == Phase::Landed) return;
    State s = get(i);
    detail::Mode md = l.mode;  // (group_aircraft(): mode_of() of the state)
    const bool level = l.mode_known && l.mode.phase == Phase::Cruise && detail::level_step<true>(*l.run, s, dt, md);
    if (!level) detail::advance(*l.run, s, dt, false, &md);
    put(i, s);
    ++(level ? stats_.level : stats_.scalar);
    l.mode_known = false;
    if (s.phase != Phase::Landed) {
      l.set_mode(md);
      remember(l, i);
    }
  }

  void run_all(double dt, const typename detail::FleetKernel<Num>::StateArrays& st) {
    for (const Phase p : {Phase::Climb, Phase::Cruise, Phase::Descent})
      for (const SpeedLaw l : {SpeedLaw::ConstantMach, SpeedLaw::ConstantCas, SpeedLaw::Accelerate, SpeedLaw::Decelerate})
        for (const EngineType e : {EngineType::Jet, EngineType::Turboprop, EngineType::Piston})
          for (const bool cached : {false, true}) {
            const std::size_t g = group_of(p, l, e, cached);
            const int* idx = order_.data() + group_begin_[g];
            const int count = group_begin_[g + 1] - group_begin_[g];
            if (count == 0) continue;
            detail::with_mode(p, l, e, [&](auto P, auto L, auto E) {
              kernel_.template step<decltype(P)::value, decltype(L)::value, decltype(E)::value>(
                  lanes_, idx, count, cached, dt, st, taken_);
            });
          }
  }

  std::size_t index(FleetId id) const {
    if (!contains(id)) throw std::out_of_range("badatp::Fleet: unknown aircraft id");
    return index_of_id_[id];
  }
  State get(Eigen::Index i) const {
    State s;
    s.t_s = t_s[i];
    s.dist_m = dist_m[i];
    s.h_m = h_m[i];
    s.vtas = vtas[i];
    s.mass_kg = mass_kg[i];
    s.fuel_kg = fuel_kg[i];
    s.phase = static_cast<Phase>(phase[i]);
    s.config = static_cast<Configuration>(config[i]);
    s.cruise_h_m = cruise_h_m[i];
    s.tod_m = tod_m[i];
    s.flags = flags[i];
    s.lat_deg = lat_deg[i];
    s.lon_deg = lon_deg[i];
    s.track_deg = track_deg[i];
    s.heading_deg = heading_deg[i];
    return s;
  }
  void put(Eigen::Index i, const State& s) {
    t_s[i] = s.t_s;
    dist_m[i] = s.dist_m;
    h_m[i] = s.h_m;
    vtas[i] = s.vtas;
    mass_kg[i] = s.mass_kg;
    fuel_kg[i] = s.fuel_kg;
    phase[i] = static_cast<int>(s.phase);
    config[i] = static_cast<int>(s.config);
    cruise_h_m[i] = s.cruise_h_m;
    tod_m[i] = s.tod_m;
    flags[i] = s.flags;
    lat_deg[i] = s.lat_deg;
    lon_deg[i] = s.lon_deg;
    track_deg[i] = s.track_deg;
    heading_deg[i] = s.heading_deg;
  }

  std::size_t size_ = 0;
  Stats stats_;
  detail::FleetKernel<Num> kernel_;
  std::vector<detail::FleetLane> lanes_;
  std::vector<std::unique_ptr<detail::Flight>> flights_;
  Eigen::Array<std::uint8_t, Eigen::Dynamic, 1> taken_;       ///< whether the kernel took an aircraft's step
  Eigen::Array<std::uint8_t, Eigen::Dynamic, 1> group_;       ///< kernel group of each aircraft (kNoGroup: landed)
  std::vector<int> order_;                                     ///< the aircraft, by group
  std::array<int, kGroups + 1> group_begin_{};                 ///< where each group starts in order_
  std::vector<FleetId> id_of_index_;
  std::vector<std::size_t> index_of_id_;
  std::vector<FleetId> free_ids_;
};

/// The fleet with the exact numeric policy: bit for bit the scalar step().
using Fleet = BasicFleet<num::Exact>;
/// The fleet with vectorised pow/exp/log in its kernel (num::Fast).
using FastFleet = BasicFleet<num::Fast>;

}  // namespace badatp
