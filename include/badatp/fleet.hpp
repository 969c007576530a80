// Fleet: N aircraft of mixed types stepped together by one fixed dt, state held as a structure of
// arrays (Eigen::Array), with the same physics as the scalar step() of trajectory.hpp.
//
// A step has two paths. The steps that the scalar integrator takes in one RK4 piece (constant CAS or
// Mach in any phase, the climb's accelerations, the clean descent's decelerations, level speed
// changes in cruise: most of a flight) are taken for all aircraft at once by detail::FleetKernel,
// grouped by law, phase and engine type, with Eigen array expressions inside a group. The others
// (approach and landing configurations, and every step in which a mode changes or a phase ends) go
// to the scalar detail::advance() with its event location. Both paths make the same floating-point
// operations, so the fleet and step() agree bit for bit (test_fleet; see there for FMA builds).
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <stdexcept>
#include <type_traits>
#include <vector>

#include "badatp/detail/fleet_kernel.hpp"
#include "badatp/trajectory.hpp"

namespace badatp {

/// Identifier of an aircraft in a Fleet; stays valid until that aircraft is removed.
using FleetId = std::uint32_t;

class Fleet {
 public:
  /// Reserve room for `capacity` aircraft (adding beyond it grows the arrays geometrically).
  explicit Fleet(std::size_t capacity = 0) { reserve(capacity); }

  /// Add an aircraft in state `s`; the model, globals, intent and environment are referenced, not
  /// copied: they must outlive the aircraft's membership, and may change only together with a
  /// set_state() of that aircraft (which reads them again). Returns its id.
  FleetId add(const AircraftModel& ac, const Globals& gl, const Intent& intent, const FlightEnvironment& env,
              const State& s) {
    if (size_ == capacity()) reserve(capacity() == 0 ? 64 : 2 * capacity());
    const Eigen::Index i = static_cast<Eigen::Index>(size_);
    put(i, s);
    {
      const detail::Context c(ac, gl, intent, env);  // the flight constants, computed once per aircraft
      slots_[size_] = Slot{&ac, &gl, &intent, &env, c.x, c.h_trop, c.h_des};
      lanes_[size_].set_flight(c);
    }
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

  /// Remove an aircraft (e.g. landed): the last aircraft takes its place; no reallocation.
  void remove(FleetId id) {
    const std::size_t i = index(id);
    const std::size_t last = size_ - 1;
    if (i != last) {
      put(static_cast<Eigen::Index>(i), state(id_of_index_[last]));
      lanes_[i] = lanes_[last];
      slots_[i] = slots_[last];
      id_of_index_[i] = id_of_index_[last];
      index_of_id_[id_of_index_[i]] = i;
    }
    index_of_id_[id] = kNone;
    free_ids_.push_back(id);
    --size_;
  }

  /// Advance every aircraft by dt [s] (> 0, finite; std::invalid_argument otherwise), exactly as
  /// step() advances each one. Landed aircraft stay where they are. No allocation once the fleet has
  /// been stepped at its size.
  void step(double dt) {
    if (!(dt > 0.0) || !std::isfinite(dt)) throw std::invalid_argument("badatp::Fleet::step: dt must be positive and finite");
    const Eigen::Index n = static_cast<Eigen::Index>(size_);
    if (take_.size() < n) take_.resize(std::max<Eigen::Index>(n, static_cast<Eigen::Index>(capacity())));
    // 1. Which aircraft the vectorised kernel may step (steady()), grouped by law, phase and engine
    //    type. The mode of a state (mode_of) is kept from the last step while the state is unchanged;
    //    otherwise it is derived again, as advance() does at its start.
    for (auto& g : groups_) g.clear();
    for (Eigen::Index i = 0; i < n; ++i) {
      const Phase ph = static_cast<Phase>(phase[i]);
      take_[i] = 0.0;
      if (ph == Phase::Landed) continue;
      detail::FleetLane& L = lanes_[static_cast<std::size_t>(i)];
      if (!(L.mode_known && L.known_h == h_m[i] && L.known_mass == mass_kg[i] && L.known_vtas == vtas[i] &&
            L.known_phase == phase[i] && L.known_config == config[i])) {
        const detail::Context c = context(static_cast<std::size_t>(i));
        learn_mode(L, c, detail::mode_of(c, get(i)), i);
      }
      if (L.steady) groups_[group_of(L, ph)].push_back(static_cast<int>(i));
    }
    // 2. The vectorised step, group by group, then 3. the scalar step (with its event location) for
    //    the others.
    const detail::FleetKernel::StateArrays st{t_s, dist_m, h_m, vtas, mass_kg, fuel_kg, tod_m};
    run<Phase::Climb>(dt, st);
    run<Phase::Cruise>(dt, st);
    run<Phase::Descent>(dt, st);
    for (Eigen::Index i = 0; i < n; ++i) {
      detail::FleetLane& L = lanes_[static_cast<std::size_t>(i)];
      if (take_[i] != 0.0) {
        ++stats_.vectorised;
        config[i] = L.md_config;  // advance(): s.config = the mode's
        remember(L, i);
        continue;
      }
      L.mode_known = false;
      if (static_cast<Phase>(phase[i]) == Phase::Landed) continue;
      State s = get(i);
      const detail::Context c = context(static_cast<std::size_t>(i));
      detail::Mode md;
      detail::advance(c, s, dt, false, &md);
      put(i, s);
      ++stats_.scalar;
      // advance() knows the mode of the state it leaves: the next step need not derive it again.
      if (s.phase != Phase::Landed) learn_mode(L, c, md, i);
    }
  }

  /// Aircraft-steps taken so far by each path (landed aircraft are not counted).
  struct Stats {
    std::uint64_t vectorised = 0;  ///< by the vectorised kernel (one RK4 piece, no mode change)
    std::uint64_t scalar = 0;      ///< by the scalar step with event location
  };
  const Stats& stats() const noexcept { return stats_; }
  /// Memory of the vectorised kernel's per-aircraft constants and caches [bytes].
  static constexpr std::size_t kernel_bytes_per_aircraft() noexcept {
    return sizeof(detail::FleetLane) + sizeof(double) + 18 * sizeof(int);
  }

  /// The state of an aircraft.
  State state(FleetId id) const { return get(static_cast<Eigen::Index>(index(id))); }
  /// Overwrite the state of an aircraft and read its intent and environment again (the fleet keeps
  /// what it derives from them): call it when a controller's new clearance changed the Intent.
  void set_state(FleetId id, const State& s) {
    const std::size_t i = index(id);
    put(static_cast<Eigen::Index>(i), s);
    Slot& sl = slots_[i];
    const detail::Context c(*sl.ac, *sl.gl, *sl.intent, *sl.env);
    sl.x = c.x;
    sl.h_trop = c.h_trop;
    sl.h_des = c.h_des;
    lanes_[i].set_flight(c);
  }
  /// Whether an id names an aircraft of the fleet.
  bool contains(FleetId id) const noexcept { return id < index_of_id_.size() && index_of_id_[id] != kNone; }

  std::size_t size() const noexcept { return size_; }
  std::size_t capacity() const noexcept { return static_cast<std::size_t>(h_m.size()); }

  /// Grow the arrays to hold `n` aircraft (never shrinks).
  void reserve(std::size_t n) {
    if (n <= capacity()) return;
    const Eigen::Index c = static_cast<Eigen::Index>(n);
    for (auto* a : {&t_s, &dist_m, &h_m, &vtas, &mass_kg, &fuel_kg, &cruise_h_m, &tod_m}) a->conservativeResize(c);
    for (auto* a : {&phase, &config}) a->conservativeResize(c);
    flags.conservativeResize(c);
    lanes_.resize(n);
    for (auto& g : groups_) g.reserve(n);
    slots_.resize(n);
    id_of_index_.resize(n);
  }

  // Structure of arrays (the first size() elements are live), in the units of State, for vectorised
  // reads by the caller (e.g. all altitudes at once). Element values may be written between steps
  // (the next step notices and re-derives that aircraft's mode; or use set_state); never resize
  // these arrays: reserve() does, consistently.
  Eigen::ArrayXd t_s, dist_m, h_m, vtas, mass_kg, fuel_kg, cruise_h_m, tod_m;
  Eigen::ArrayXi phase, config;
  Eigen::Array<std::uint32_t, Eigen::Dynamic, 1> flags;

 private:
  struct Slot {
    const AircraftModel* ac = nullptr;
    const Globals* gl = nullptr;
    const Intent* intent = nullptr;
    const FlightEnvironment* env = nullptr;
    Crossovers x{};           ///< crossover altitudes of the aircraft's schedules
    double h_trop = 0, h_des = 0;
  };
  static constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  /// Whether the kernel integrates a mode: constant speed, the climb's accelerations, clean constant
  /// speed or deceleration in descent, any law in cruise.
  static bool steady(const detail::Mode& md) noexcept {
    const bool constant = md.law == SpeedLaw::ConstantCas || md.law == SpeedLaw::ConstantMach;
    switch (md.phase) {
      case Phase::Climb: return constant || md.law == SpeedLaw::Accelerate;
      case Phase::Cruise: return true;
      case Phase::Descent: return md.config == Configuration::CR && (constant || md.law == SpeedLaw::Decelerate);
      default: return false;
    }
  }
  /// Kernel group of a lane: [acceleration][phase][engine type].
  static std::size_t group_of(const detail::FleetLane& L, Phase ph) noexcept {
    const bool accel = L.md_law == SpeedLaw::Accelerate || L.md_law == SpeedLaw::Decelerate;
    return 9 * accel + 3 * static_cast<std::size_t>(ph) + static_cast<std::size_t>(L.engine);
  }
  /// Give the kernel the mode `md` of aircraft i's current state (and the schedule of its phase).
  void learn_mode(detail::FleetLane& L, const detail::Context& c, const detail::Mode& md, Eigen::Index i) const {
    if (L.schedule_phase != phase[i]) L.set_schedule(c, static_cast<Phase>(phase[i]));
    L.set_mode(md);
    L.steady = steady(md);
    remember(L, i);
  }
  /// The lane's mode is that of aircraft i's current state.
  void remember(detail::FleetLane& L, Eigen::Index i) const noexcept {
    L.mode_known = true;
    L.known_h = h_m[i];
    L.known_mass = mass_kg[i];
    L.known_vtas = vtas[i];
    L.known_phase = phase[i];
    L.known_config = config[i];
  }

  template <Phase P>
  void run(double dt, const detail::FleetKernel::StateArrays& st) {
    auto go = [&](auto e, auto accel) {
      const std::vector<int>& idx = groups_[9 * accel.value + 3 * static_cast<std::size_t>(P) + static_cast<std::size_t>(e.value)];
      if (!idx.empty())
        kernel_.step<P, decltype(e)::value, decltype(accel)::value>(lanes_, idx.data(), static_cast<int>(idx.size()), dt,
                                                                    st, take_);
    };
    using Jet = std::integral_constant<EngineType, EngineType::Jet>;
    using Turboprop = std::integral_constant<EngineType, EngineType::Turboprop>;
    using Piston = std::integral_constant<EngineType, EngineType::Piston>;
    go(Jet{}, std::false_type{});
    go(Turboprop{}, std::false_type{});
    go(Piston{}, std::false_type{});
    go(Jet{}, std::true_type{});
    go(Turboprop{}, std::true_type{});
    go(Piston{}, std::true_type{});
  }

  detail::Context context(std::size_t k) const noexcept {
    const Slot& sl = slots_[k];
    return detail::Context(*sl.ac, *sl.gl, *sl.intent, *sl.env, sl.x, sl.h_trop, sl.h_des);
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
  }

  std::size_t size_ = 0;
  Stats stats_;
  detail::FleetKernel kernel_;
  std::vector<detail::FleetLane> lanes_;
  std::array<std::vector<int>, 18> groups_;  ///< aircraft for the kernel, by law, phase and engine type
  Eigen::ArrayXd take_;
  std::vector<Slot> slots_;
  std::vector<FleetId> id_of_index_;
  std::vector<std::size_t> index_of_id_;
  std::vector<FleetId> free_ids_;
};

/// The initial state of a flight (at the departure field on the climb schedule, take-off mass from
/// the intent or m_ref) with its top of descent at `tod_m` — for stepping with step() or a Fleet.
inline State initial_state(const AircraftModel& ac, const Globals& gl, const Intent& intent,
                           const FlightEnvironment& env, double tod_m) {
  State s = detail::initial_state(ac, gl, intent, env);
  s.tod_m = tod_m;
  return s;
}

}  // namespace badatp
