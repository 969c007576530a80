// Fleet: N aircraft of mixed types stepped together by one fixed dt, state held as a structure of
// arrays (Eigen::Array), with the same physics as the scalar step() of trajectory.hpp.
//
// The integrator of trajectory.hpp locates every switch of the piecewise model inside a step
// (bisection per aircraft), so the fleet advances each aircraft with that same kernel: the scalar
// and the fleet paths agree bit for bit. Vectorising the steady part of a step across aircraft
// (Eigen's select(), as batch.hpp does for point performance) is the next step; see README.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "badatp/trajectory.hpp"

namespace badatp {

/// Identifier of an aircraft in a Fleet; stays valid until that aircraft is removed.
using FleetId = std::uint32_t;

class Fleet {
 public:
  /// Reserve room for `capacity` aircraft (adding beyond it grows the arrays geometrically).
  explicit Fleet(std::size_t capacity = 0) { reserve(capacity); }

  /// Add an aircraft in state `s`; the model, globals, intent and environment are referenced, not
  /// copied: they must outlive the aircraft's membership. Returns its id.
  FleetId add(const AircraftModel& ac, const Globals& gl, const Intent& intent, const FlightEnvironment& env,
              const State& s) {
    if (size_ == capacity()) reserve(capacity() == 0 ? 64 : 2 * capacity());
    const Eigen::Index i = static_cast<Eigen::Index>(size_);
    put(i, s);
    {
      const detail::Context c(ac, gl, intent, env);  // the flight constants, computed once per aircraft
      slots_[size_] = Slot{&ac, &gl, &intent, &env, c.x, c.h_trop, c.h_des};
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
      slots_[i] = slots_[last];
      id_of_index_[i] = id_of_index_[last];
      index_of_id_[id_of_index_[i]] = i;
    }
    index_of_id_[id] = kNone;
    free_ids_.push_back(id);
    --size_;
  }

  /// Advance every aircraft by dt [s] (> 0). Landed aircraft stay where they are.
  void step(double dt) {
    if (!(dt > 0.0) || !std::isfinite(dt)) throw std::invalid_argument("badatp::Fleet::step: dt must be positive and finite");
    for (std::size_t k = 0; k < size_; ++k) {
      const Eigen::Index i = static_cast<Eigen::Index>(k);
      if (static_cast<FlightPhase>(phase[i]) == FlightPhase::Landed) continue;
      State s = get(i);
      const Slot& sl = slots_[k];
      const detail::Context c(*sl.ac, *sl.gl, *sl.intent, *sl.env, sl.x, sl.h_trop, sl.h_des);
      detail::advance(c, s, dt, false);
      put(i, s);
    }
  }

  /// The state of an aircraft.
  State state(FleetId id) const { return get(static_cast<Eigen::Index>(index(id))); }
  /// Overwrite the state of an aircraft (e.g. a controller's new intent took effect).
  void set_state(FleetId id, const State& s) { put(static_cast<Eigen::Index>(index(id)), s); }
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
    slots_.resize(n);
    id_of_index_.resize(n);
  }

  // Structure of arrays (the first size() elements are live), in the units of State, for vectorised
  // reads by the caller (e.g. all altitudes at once). Element values may be written between steps
  // (or use set_state); never resize these arrays: reserve() does, consistently.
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
    s.phase = static_cast<FlightPhase>(phase[i]);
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
