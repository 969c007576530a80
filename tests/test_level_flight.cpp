// The level flight's memo (flight/detail: LevelCache, level_of(), level_eval(), level_classified()):
// a cruise at a constant speed that the mass does not change keeps its query, air, speeds and wind
// from state to state, and its steps keep their mode. It only skips work, so every evaluation, step
// and classification it gives must be the general path's bit for bit: evaluate() of the context,
// the RK4 step from those evaluations, classify().
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <utility>
#include <vector>

#include "badatp/flight/detail/prediction.hpp"
#include "badatp/lateral/route_prediction.hpp"
#include "badatp/loader.hpp"
#include "badatp/loader/flight_plan_reader.hpp"
#include "support/demo.hpp"

using namespace badatp;
using namespace badatp::detail;

namespace {

using test::same_bits;

/// Every number of two evaluations equal bit for bit (the first differing one in `what`).
bool same_eval(const Eval& a, const Eval& b, std::string& what) {
  const std::pair<const char*, std::pair<double, double>> v[] = {
      {"air.p", {a.air.p, b.air.p}},           {"air.T", {a.air.T, b.air.T}},
      {"air.rho", {a.air.rho, b.air.rho}},     {"speed.vtas", {a.speed.vtas, b.speed.vtas}},
      {"speed.vcas", {a.speed.vcas, b.speed.vcas}}, {"speed.mach", {a.speed.mach, b.speed.mach}},
      {"config", {a.config, b.config}},        {"thrust", {a.v.f.thrust_N, b.v.f.thrust_N}},
      {"drag", {a.v.f.drag_N, b.v.f.drag_N}},  {"fuel", {a.v.f.fuel_kgps, b.v.f.fuel_kgps}},
      {"rocd", {a.v.f.rocd_mps, b.v.f.rocd_mps}}, {"dv_dt", {a.v.f.dv_dt, b.v.f.dv_dt}},
      {"esf", {a.v.f.esf, b.v.f.esf}},         {"gs_air", {a.v.gs_air, b.v.gs_air}},
      {"gs", {a.gs, b.gs}},                    {"bank", {a.bank_rad, b.bank_rad}},
      {"dT", {a.dT_isa_K, b.dT_isa_K}}};
  for (const auto& [name, p] : v)
    if (!same_bits(p.first, p.second)) {
      what = std::string(name) + ": " + std::to_string(p.first) + " against " + std::to_string(p.second);
      return false;
    }
  if (a.v.f.thrust_limited != b.v.f.thrust_limited || a.v.f.accel_limited != b.v.f.accel_limited) {
    what = "limit flags";
    return false;
  }
  return true;
}

/// a306-route flown by the A306 at the plan's level: its intent (the path's length), still air, wind
/// vectors, and the route (the flights keep a pointer to it).
struct A306Route {
  Intent in;
  FlightEnvironment still, windy;
  Route r;
};
A306Route a306_route() {
  const FlightPlan p = read_flight_plan(std::string(BADATP_DATA_DIR) + "/flight_plans/a306-route.json").plan;
  Intent in;
  FlightEnvironment still;
  apply_flight_plan(p, {}, {}, in, still);
  Route r = build_route(test::a306(), test::data_globals(), p, in, still);
  in.distance_m = r.length();
  FlightEnvironment windy = still;
  windy.wind_vectors.h_m = {0.0, 12000.0};
  windy.wind_vectors.wind = {WindVector{5.0, -3.0}, WindVector{38.0, -21.0}};
  return A306Route{in, still, windy, std::move(r)};
}

/// The state of flight `f` at its top of climb, flown from its take-off in steps of dt.
State top_of_climb(Flight& f, double dt) {
  State s = initial_state_of(f);
  fly(f, s, dt, Phase::Cruise, nullptr);
  return s;
}

/// The RK4 step of the general path: the stages evaluated by evaluate() of the context (no memo of
/// the flight), the TAS of the constant-speed law kept (the schedule's at the step's altitude).
State general_rk4(Flight& f, const State& s0, const Mode& md, double dt) {
  Deriv k[4];
  const Vars<double> y0{s0.h_m, s0.dist_m, s0.vtas, s0.mass_kg};
  rk4_stages(y0, dt, [&](int, const Vars<double>& y, double frac, Deriv& out) {
    State s = s0;
    s.h_m = y.h, s.dist_m = y.x, s.vtas = y.v, s.mass_kg = y.m;
    s.t_s += frac * dt;
    out = rates_of(evaluate(f.c, s, md, f.local(md.segment, s)));
  }, k);
  State s = s0;
  const double dm = rk4_increment(dt, k, &Deriv::dm);
  s.h_m += rk4_increment(dt, k, &Deriv::dh);
  s.dist_m += rk4_increment(dt, k, &Deriv::dx);
  s.mass_kg += dm;
  s.fuel_kg -= dm;
  s.t_s += dt;
  return s;
}

/// Flies `steps` cruise steps from the top of climb of `f` (flown from its take-off), after the
/// acceleration to the cruise speed there, and checks each step's evaluations, end state and
/// classification against the general path; returns the steps that the level flight's memo served.
int check_cruise(Flight& f, int steps, double dt) {
  State s = top_of_climb(f, dt);
  REQUIRE(s.phase == Phase::Cruise);
  for (int i = 0; i < 2000 && !constant_speed(mode_of(f, s).law); ++i) advance(f, s, dt, false);
  int served = 0;
  for (int i = 0; i < steps && s.phase == Phase::Cruise; ++i) {
    const Mode md = mode_of(f, s);
    const bool level = level_of(f, s, md) != nullptr;
    served += level;
    std::string what;
    INFO("step " << i << " at h " << s.h_m << " m, mass " << s.mass_kg << " kg, d " << s.dist_m << " m, segment "
                 << md.segment << (level ? " (level)" : ""));
    f.last = LastEval{};  // (evaluate(Flight&) without the sample's memo)
    CHECK(same_eval(evaluate(f, s, md), evaluate(f.c, s, md, f.local(md.segment, s)), what));
    INFO(what);
    State fast = s;
    constrain_speed(f, fast, md);
    CHECK(same_bits(fast.vtas, s.vtas));
    const State end = rk4(f, s, md, dt), ref = general_rk4(f, s, md, dt);
    CHECK(same_bits(end.mass_kg, ref.mass_kg));
    CHECK(same_bits(end.dist_m, ref.dist_m));
    CHECK(same_bits(end.h_m, ref.h_m));
    if (level) CHECK(same_bits(end.vtas, s.vtas));
    Classified quick;
    if (level_classified(f, s, end, md, quick)) {
      const Classified c = classify(f, end);
      CHECK(quick.mode == c.mode);
      CHECK(quick.ends_phase == c.ends_phase);
    }
    advance(f, s, dt, false);
  }
  return served;
}

}  // namespace

// Fails when: the memo is keyed on less than what the cruise's evaluation reads (the altitude, the
// mode), its query or wind differs from evaluate()'s, a turn's bank is not the segment's at the
// ground speed of the state's track, or a step's mode is kept across a path segment's end.
TEST_CASE("level_flight_memo_is_the_general_path_bit_for_bit", "[level]") {
  const Database demo = Database::open(test::demo_dir());
  for (const std::string& stem : test::demo_models()) {
    const AircraftModel ac = demo.load(stem);
    Intent in;
    // (the turboprop at FL150: at FL200 its max cruise thrust does not reach its cruise speed)
    in.cruise_h_m = units::fl_to_m(ac.opf.engine == EngineType::Piston ? 80 : ac.opf.engine == EngineType::Turboprop ? 150 : 330);
    in.distance_m = 2000 * units::nm;
    FlightEnvironment env;
    env.atmosphere.dT_isa_K = 7.5;
    env.wind.h_m = {0.0, 12000.0};
    env.wind.tailwind_mps = {-10.0, 35.0};
    Flight f(ac, demo.globals(), in, env);
    INFO(stem);
    const int served = check_cruise(f, 60, 1.0);
    CHECK(served == 60);  // every demo model cruises at its Mach or a fixed CAS
  }
  // Two levels of one mode alternating in one Flight: the memo re-keys on the altitude.
  {
    const AircraftModel ac = demo.load("J2M___");
    Intent in;
    in.cruise_h_m = units::fl_to_m(350);
    in.distance_m = 900 * units::nm;
    const FlightEnvironment still{};
    Flight f(ac, demo.globals(), in, still);
    State a = initial_state_of(f);
    fly(f, a, 1.0, Phase::Cruise, nullptr);
    State b = a;  // a lower level in the same mode at another mass, its TAS on the cruise schedule there
    b.h_m = units::fl_to_m(330);
    b.mass_kg *= 0.9;
    const ScheduledSpeed v = scheduled_speed(f.c.schedule_of(Phase::Cruise), b.h_m, b.mass_kg);
    const Air air = generic::atmosphere(b.h_m, f.c.k.atm);
    b.vtas = v.is_mach ? generic::mach_to_tas(v.mach, air) : generic::cas_to_tas(v.vcas, air);
    REQUIRE(mode_of(f, a) == mode_of(f, b));  // (only the altitude keys the memo anew)
    for (int i = 0; i < 6; ++i) {
      const State& s = i % 2 ? b : a;
      const Mode md = mode_of(f, s);
      REQUIRE(level_of(f, s, md) != nullptr);
      f.last = LastEval{};
      std::string what;
      CHECK(same_eval(evaluate(f, s, md), evaluate(f.c, s, md, f.local(md.segment, s)), what));
      INFO(what);
    }
  }
  // On a route, turns included: in still air, and in wind vectors (the wind triangle at each
  // stage's track, a turn's bank at its ground speed there).
  {
    const A306Route route = a306_route();
    const Intent& in = route.in;
    const FlightEnvironment &still = route.still, &windy = route.windy;
    const Route& r = route.r;
    for (const FlightEnvironment* env : {&still, &windy}) {
      INFO((env == &still ? "still air" : "wind vectors"));
      Flight f(test::a306(), test::data_globals(), in, *env, &r);
      State s = top_of_climb(f, 1.0);
      int turns = 0, classified = 0, steps = 0;
      for (int i = 0; i < 1500 && s.phase == Phase::Cruise; ++i) {
        const Mode md = mode_of(f, s);
        INFO("step " << i << " at d " << s.dist_m << " m, segment " << md.segment);
        REQUIRE(level_of(f, s, md) != nullptr);
        ++steps;
        f.last = LastEval{};
        std::string what;
        CHECK(same_eval(evaluate(f, s, md), evaluate(f.c, s, md, f.local(md.segment, s)), what));
        INFO(what);
        const State end = rk4(f, s, md, 1.0), ref = general_rk4(f, s, md, 1.0);
        CHECK(same_bits(end.mass_kg, ref.mass_kg));
        CHECK(same_bits(end.dist_m, ref.dist_m));
        Classified quick;
        if (level_classified(f, s, end, md, quick)) {  // (not where the step leaves md's segment)
          const Classified c = classify(f, end);
          CHECK(quick.mode == c.mode);
          CHECK(quick.ends_phase == c.ends_phase);
          ++classified;
        }
        if (r.segments()[static_cast<std::size_t>(md.segment)].radius_m > 0) {
          ++turns;
          CHECK(evaluate(f, s, md).bank_rad != 0.0);
        }
        advance(f, s, 1.0, false);
      }
      CHECK(turns > 3);  // (a306-route's cruise has turns at four waypoints)
      CHECK(classified > 0.98 * steps);
    }
  }
}

// Long cruises in 4 s steps at other levels (a heavy jet, the turboprop, the piston at FL60): every
// step is the memo's, and each is the general path's.
// Fails when: a cruise step taken by the memo differs from one of the general path by a bit.
TEST_CASE("level_flight_memo_steps_are_the_general_steps", "[level]") {
  const Database demo = Database::open(test::demo_dir());
  for (const std::string& stem : {std::string("J4H___"), std::string("TP2M__"), std::string("GA____")}) {
    const AircraftModel ac = demo.load(stem);
    Intent in;
    in.cruise_h_m = units::fl_to_m(ac.opf.engine == EngineType::Piston ? 60 : 240);
    in.distance_m = 1500 * units::nm;
    const FlightEnvironment still{};
    Flight f(ac, demo.globals(), in, still);
    INFO(stem);
    CHECK(check_cruise(f, 400, 4.0) == 400);
  }
}

namespace {

/// Every field of two states equal bit for bit (the first differing one in `what`).
bool same_state(const State& a, const State& b, std::string& what) {
  const std::pair<const char*, std::pair<double, double>> v[] = {
      {"t_s", {a.t_s, b.t_s}},         {"dist_m", {a.dist_m, b.dist_m}},   {"h_m", {a.h_m, b.h_m}},
      {"vtas", {a.vtas, b.vtas}},      {"mass_kg", {a.mass_kg, b.mass_kg}}, {"fuel_kg", {a.fuel_kg, b.fuel_kg}},
      {"cruise_h_m", {a.cruise_h_m, b.cruise_h_m}}, {"tod_m", {a.tod_m, b.tod_m}}, {"lat", {a.lat_deg, b.lat_deg}},
      {"lon", {a.lon_deg, b.lon_deg}}, {"track", {a.track_deg, b.track_deg}}, {"heading", {a.heading_deg, b.heading_deg}}};
  for (const auto& [name, p] : v)
    if (!same_bits(p.first, p.second)) {
      what = std::string(name) + ": " + std::to_string(p.first) + " against " + std::to_string(p.second);
      return false;
    }
  if (a.phase != b.phase || a.config != b.config || a.flags != b.flags) {
    what = "phase, configuration or flags";
    return false;
  }
  return true;
}

}  // namespace

// level_step() (the cruise track's step of a level flight) against advance() from the same state
// and mode: every demo model, ΔT and a tailwind profile, three steps (one not a divisor of a
// second), the first stage from the sample's evaluation (f.last) and without it, and steps that reach
// the top of descent, which level_step() must leave to advance() without touching the state.
// Fails when: level_step() skips something advance() does to a level step (the speed's constraint,
// the configuration, a stage), takes f.last's evaluation for another state, or takes a step that
// ends the phase.
TEST_CASE("level_step_is_advance_bit_for_bit", "[level]") {
  const Database demo = Database::open(test::demo_dir());
  int taken = 0, refused_at_tod = 0, compared = 0;
  for (const std::string& stem : test::demo_models()) {
    const AircraftModel ac = demo.load(stem);
    for (const double dt : {1.0, 4.0, 0.37}) {
      Intent in;
      in.cruise_h_m = units::fl_to_m(ac.opf.engine == EngineType::Piston ? 70 : ac.opf.engine == EngineType::Turboprop ? 150 : 310);
      in.distance_m = 1500 * units::nm;
      FlightEnvironment env;
      env.atmosphere.dT_isa_K = dt == 4.0 ? -12.0 : 9.0;
      env.wind.h_m = {0.0, 12000.0};
      env.wind.tailwind_mps = {-10.0, 35.0};
      Flight f(ac, demo.globals(), in, env);
      State s = top_of_climb(f, dt);
      REQUIRE(s.phase == Phase::Cruise);
      for (int i = 0; i < 5000 && !constant_speed(mode_of(f, s).law); ++i) advance(f, s, dt, false);  // (the acceleration to the cruise speed)
      Mode md = mode_of(f, s);
      State prev = s;
      const int before = taken;
      INFO(stem << " dt " << dt);
      for (int i = 0; i < 300 && s.phase == Phase::Cruise; ++i) {
        INFO(stem << " dt " << dt << " step " << i << " at h " << s.h_m << " m, mass " << s.mass_kg << " kg");
        // f.last: none, the state's (as the cruise track keeps it) or the state's before (not to be
        // taken); every tenth step with the top of descent inside it.
        if (i % 3 == 0) f.last = LastEval{};
        else sample_limit_flags(f, i % 3 == 1 ? s : prev, md);
        prev = s;
        State at = s;
        if (i % 10 == 9) at.tod_m = at.dist_m + 0.5 * dt * at.vtas;
        State fast = at, ref = at;
        Mode md_ref;
        const bool took = level_step<true>(f, fast, dt, md);
        advance(f, ref, dt, false, &md_ref, &md);
        std::string what;
        const bool same = took ? same_state(fast, ref, what) : same_state(fast, at, what);  // (refused: untouched)
        INFO((took ? "taken: " : "refused: ") << what);
        CHECK(same);
        if (took) CHECK(md_ref == md);
        taken += took;
        refused_at_tod += !took && i % 10 == 9;
        ++compared;
        if (i % 10 == 9) continue;  // (the state before the top of descent flies on)
        s = ref;
        md = md_ref;
      }
      CHECK(taken - before == 270);  // (each of the 300 steps but the 30 at the top of descent)
    }
  }
  CHECK(taken + refused_at_tod == compared);
  // On a route (a306-route: four turns in its cruise), in still air and in wind vectors: the steps
  // inside a path segment are taken, with the position advance() gives; those that reach the
  // segment's end are refused, and level_step<false>() refuses every one.
  const A306Route route = a306_route();
  const Intent& in = route.in;
  const FlightEnvironment &still = route.still, &windy = route.windy;
  const Route& r = route.r;
  for (const FlightEnvironment* env : {&still, &windy}) {
    INFO((env == &still ? "still air" : "wind vectors"));
    Flight f(test::a306(), test::data_globals(), in, *env, &r);
    State s = top_of_climb(f, 1.0);
    Mode md = mode_of(f, s);
    int on_route = 0, at_segment_end = 0, steps = 0;
    for (int i = 0; i < 3000 && s.phase == Phase::Cruise; ++i, ++steps) {
      INFO("step " << i << " at d " << s.dist_m << " m, segment " << md.segment);
      if (i % 2) sample_limit_flags(f, s, md);
      else f.last = LastEval{};
      State fast = s, ref = s, none = s;
      Mode md_ref;
      CHECK_FALSE(level_step<false>(f, none, 1.0, md));
      const bool took = level_step<true>(f, fast, 1.0, md);
      advance(f, ref, 1.0, true, &md_ref, &md);
      std::string what;
      const bool same = took ? same_state(fast, ref, what) : same_state(fast, s, what);
      INFO((took ? "taken: " : "refused: ") << what);
      CHECK(same);
      if (took) CHECK(md_ref == md);
      on_route += took;
      at_segment_end += !took && md_ref.segment != md.segment;
      s = ref;
      md = md_ref;
    }
    CHECK(on_route > 0.97 * steps);
    CHECK(at_segment_end >= 4);
  }
}

// LevelCache::rates (level_rates<E>(): a level step's stages from the key's mass-independent
// numbers) against the rates of the full evaluation, bit for bit, over the mass range: every demo
// model, three levels, three ΔT, a tailwind profile; and in the turns of a306-route (a bank: the
// lift's denominator has cos φ). A mass difference in a rate's last bit hides in the state's mass,
// so the states' equality alone cannot show one.
// Fails when: level_rates() reorders an expression of lift_coefficient(), drag_coefficient(),
// drag_force(), level_flight() or cruise_fuel_flow(), or takes a number from the key that depends on
// the mass; or the key does not set the rates for a clean cruise.
TEST_CASE("level_rates_are_level_eval_bit_for_bit", "[level]") {
  const Database demo = Database::open(test::demo_dir());
  int compared = 0;
  const auto check = [&compared](Flight& f, const State& s, const Mode& md, double m_lo, double m_hi) {
    const LevelCache* lv = level_of(f, s, md);
    if (!lv) return;  // (not a level flight: still accelerating to a speed its thrust barely reaches)
    REQUIRE(lv->rates != nullptr);
    for (int i = 0; i <= 200; ++i) {
      const double m = m_lo + (m_hi - m_lo) * (i / 200.0) + 0.123456789 * i;
      const Deriv quick = lv->rates(*lv, m), full = rates_of(lv->eval(f.c, *lv, m, s.dist_m));
      INFO("mass " << m << " kg: fuel " << -quick.dm << " against " << -full.dm << ", gs " << quick.dx << " against " << full.dx);
      CHECK(std::memcmp(&quick, &full, sizeof quick) == 0);
      ++compared;
    }
  };
  for (const std::string& stem : test::demo_models()) {
    const AircraftModel ac = demo.load(stem);
    const bool piston = ac.opf.engine == EngineType::Piston, turboprop = ac.opf.engine == EngineType::Turboprop;
    for (const int fl : piston ? std::vector<int>{50, 70, 90} : turboprop ? std::vector<int>{110, 150, 190} : std::vector<int>{250, 310, 370})
      for (const double dT : {-15.0, 0.0, 20.0}) {
        INFO(stem << " FL" << fl << " dT " << dT);
        Intent in;
        in.cruise_h_m = units::fl_to_m(fl);
        in.distance_m = 1500 * units::nm;
        FlightEnvironment env;
        env.atmosphere.dT_isa_K = dT;
        env.wind.h_m = {0.0, 12000.0};
        env.wind.tailwind_mps = {-10.0, 35.0};
        Flight f(ac, demo.globals(), in, env);
        State s = top_of_climb(f, 1.0);
        if (s.phase != Phase::Cruise) continue;  // (not reached: the ceiling)
        for (int i = 0; i < 5000 && !constant_speed(mode_of(f, s).law); ++i) advance(f, s, 1.0, false);
        check(f, s, mode_of(f, s), ac.opf.m_min_t * units::tonne, ac.opf.m_max_t * units::tonne);
      }
  }
  const int distances = compared;
  CHECK(distances >= 6 * 8 * 201);  // (nearly every model, level and ΔT of the 6 × 9)
  const A306Route route = a306_route();
  const Route& r = route.r;
  Flight f(test::a306(), test::data_globals(), route.in, route.still, &r);
  State s = top_of_climb(f, 1.0);
  int turns = 0;
  for (int i = 0; i < 3000 && s.phase == Phase::Cruise; ++i) {
    const Mode md = mode_of(f, s);
    if (r.segments()[static_cast<std::size_t>(md.segment)].radius_m > 0 && constant_speed(md.law) && i % 5 == 0) {
      INFO("turn at d " << s.dist_m << " m");
      check(f, s, md, 0.9 * s.mass_kg, s.mass_kg);
      ++turns;
    }
    advance(f, s, 1.0, true);
  }
  CHECK(turns >= 4);
}
