// Prediction from an observed airborne state (badatp/flight/from_state.hpp, route_prediction.hpp):
// a state taken from predict()'s own samples and fed back continues that flight; the phase rules;
// the horizon; a descent to a cleared level; the errors of bad states; the fleet with an airborne
// aircraft bit for bit with step().
#include <catch2/catch.hpp>
#include <fmt/format.h>

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "badatp/arrays.hpp"
#include "badatp/badatp.hpp"
#include "badatp/lateral/route_prediction.hpp"
#include "badatp/loader.hpp"
#include "support/demo.hpp"

using namespace badatp;
using badatp::test::Model;

namespace {

/// The observation a sample of a prediction is: its time, altitude, TAS, vertical rate, mass and
/// position (what radar/ADS-B and an estimated mass would give).
ObservedState observed(const Sample& x) {
  ObservedState o;
  o.t_s = x.t_s;
  o.h_m = x.h_m;
  o.vtas = x.vtas;
  o.rocd_mps = x.rocd_mps;
  o.mass_kg = x.mass_kg;
  o.lat_deg = x.lat_deg;
  o.lon_deg = x.lon_deg;
  o.track_deg = x.track_deg;
  return o;
}

/// The samples at about the given fractions of the flight's time (in climb, cruise and descent).
std::vector<const Sample*> cuts(const Prediction& p, std::initializer_list<double> fractions) {
  std::vector<const Sample*> out;
  const double t_end = p.samples.back().t_s;
  for (const double f : fractions) {
    const auto it = std::find_if(p.samples.begin(), p.samples.end(), [&](const Sample& x) { return x.t_s >= f * t_end; });
    if (it != p.samples.end() && it->phase != Phase::Landed) out.push_back(&*it);
  }
  return out;
}

/// The A306 flight plan of data/ (flight_plans/a306-route.json), a request on it, and its whole
/// flight from the departure field; read and flown once (the request points into the plan).
struct A306Route {
  A306Route()
      : lp(read_flight_plan(std::string(BADATP_DATA_DIR) + "/flight_plans/a306-route.json")) {
    rq.plan = &lp.plan;
    whole = predict(badatp::test::a306(), badatp::test::data_globals(), setup_flight(badatp::test::a306(), rq));
  }
  A306Route(const A306Route&) = delete;
  A306Route& operator=(const A306Route&) = delete;
  LoadedFlightPlan lp;
  FlightRequest rq;
  Prediction whole;
};

const A306Route& a306_route() {
  static const A306Route r;
  return r;
}

}  // namespace

// A state from predict()'s own samples, fed back with what remains (the distance, the cruise level,
// the mass), continues the flight: the same landing time within 1 s and the fuel within 1 kg, for
// every demo model and the A306 at states in the climb, the cruise and the descent.
// Fails when: the joined state's TAS is replaced by the schedule's (a jump in speed), the phase of a
// descending state is taken as cruise, the climb's reduced power is dropped, or the fuel counted from 0
// is not added to the sample's.
TEST_CASE("a state from predict()'s samples continues that flight (landing within 1 s, fuel within 1 kg)",
          "[from_state]") {
  int compared = 0;
  for (const Model& m : badatp::test::demo_and_a306_models()) {
    const double fl = m.name == "GA____" ? 80 : m.name == "TP2M__" ? 200 : 330;
    const double nm = m.name == "GA____" ? 150 : 400;
    FlightRequest rq;
    rq.distance_nm = nm;
    rq.cruise_fl = fl;
    const Prediction whole = predict(m.ac, m.gl, setup_flight(m.ac, rq));
    const Sample& end = whole.samples.back();
    for (const Sample* x : cuts(whole, {0.05, 0.15, 0.3, 0.5, 0.8, 0.9, 0.97})) {
      FlightRequest rest = rq;
      rest.distance_nm = nm - x->dist_m / units::nm;
      rest.cruise_fl = whole.cruise_h_m / units::ft / 100.0;
      const Prediction p = predict_from_state(m.ac, m.gl, observed(*x), rest);
      const Sample& e = p.samples.back();
      INFO(m.name << " from t = " << x->t_s << " s (" << to_string(x->phase) << ", FL" << x->h_m / units::ft / 100
                  << "): landing " << e.t_s << " s against " << end.t_s << " s, fuel " << x->fuel_kg + e.fuel_kg
                  << " kg against " << end.fuel_kg << " kg");
      CHECK(e.phase == Phase::Landed);
      CHECK(std::fabs(e.t_s - end.t_s) < 1.0);  // (measured: within 1 ms; the issue asks 1 s)
      CHECK(std::fabs(x->fuel_kg + e.fuel_kg - end.fuel_kg) < 1.0);
      CHECK(p.samples.front().phase == (x->phase == Phase::Descent ? Phase::Descent : x->phase));
      ++compared;
    }
  }
  CHECK(compared >= 40);
}

// Fails when: the remaining plan joins another waypoint than the next one, or the route's flights
// start from the departure field instead of the state.
TEST_CASE("a state on a flight plan's route continues that flight (landing within 1 s, fuel within 1 kg)",
          "[from_state][route]") {
  const AircraftModel& ac = badatp::test::a306();
  const Globals& gl = badatp::test::data_globals();
  const FlightRequest& rq = a306_route().rq;
  const Prediction& whole = a306_route().whole;
  const Sample& end = whole.samples.back();
  for (const Sample* x : cuts(whole, {0.1, 0.5, 0.9})) {
    const Prediction p = predict_from_state_on_route(ac, gl, observed(*x), rq);
    const Sample& e = p.samples.back();
    INFO("from t = " << x->t_s << " s (" << to_string(x->phase) << "): landing " << e.t_s << " s against " << end.t_s
                     << " s, fuel " << x->fuel_kg + e.fuel_kg << " kg against " << end.fuel_kg << " kg");
    CHECK(std::fabs(e.t_s - end.t_s) < 1.0);
    CHECK(std::fabs(x->fuel_kg + e.fuel_kg - end.fuel_kg) < 1.0);
    CHECK(std::fabs(p.samples.front().lat_deg - x->lat_deg) < 1e-9);
  }
}

// Fails when: the horizon is ignored, or the last step is not cut at it.
TEST_CASE("a horizon stops the prediction at the observation's time plus the horizon", "[from_state]") {
  const AircraftModel& ac = badatp::test::a306();
  const Globals& gl = badatp::test::data_globals();
  ObservedState x;
  x.t_s = 1000.0;
  x.h_m = units::fl_to_m(120);
  x.vcas = units::kt_to_mps(300);
  x.rocd_mps = units::fpm_to_mps(2000);
  FromStateOptions r;
  r.horizon_s = 600.0;
  FlightRequest rq;
  rq.cruise_fl = 330;
  rq.distance_nm = 500;
  const Prediction p = predict_from_state(ac, gl, x, rq, 1.0, r);
  CHECK(p.samples.front().t_s == 1000.0);
  CHECK(p.samples.back().t_s == Approx(1600.0).margin(1e-9));
  CHECK(p.samples.back().phase != Phase::Landed);
  // Open-ended (no destination): climbs to the cleared level and holds it.
  rq.distance_nm = NAN;
  r.horizon_s = 1800.0;
  const Prediction q = predict_from_state(ac, gl, x, rq, 1.0, r);
  CHECK(q.samples.back().t_s == Approx(2800.0).margin(1e-9));
  CHECK(q.samples.back().phase == Phase::Cruise);
  CHECK(q.samples.back().h_m == Approx(units::fl_to_m(330)).margin(1e-6));
  r.horizon_s = HUGE_VAL;
  CHECK_THROWS_WITH(predict_from_state(ac, gl, x, rq, 1.0, r), Catch::Contains("needs a finite horizon"));
}

// The phase of an observed state: at the cleared level (±300 ft) cruise, below it climb, above it a
// descent to it (held), descending towards the destination the descent.
// Fails when: the level tolerance is dropped (a state 100 ft off the level climbs), or a descending
// state with a destination is taken as a descent to its (higher) cruise level.
TEST_CASE("the phase of an observed state follows the state and the intent", "[from_state]") {
  const AircraftModel& ac = badatp::test::a306();
  const Globals& gl = badatp::test::data_globals();
  FlightRequest rq;
  rq.cruise_fl = 310;
  rq.distance_nm = 400;
  const FlightSetup s = setup_flight(ac, rq);
  auto phase_of = [&](double fl, double vs_fpm, bool destination = true) {
    ObservedState x;
    x.h_m = units::fl_to_m(fl);
    x.vcas = units::kt_to_mps(280);
    x.rocd_mps = units::fpm_to_mps(vs_fpm);
    const State st = airborne_state(ac, gl, x, s, destination);
    return std::pair{st.phase, st.tod_m};
  };
  CHECK(phase_of(310, 0).first == Phase::Cruise);
  CHECK(phase_of(311, 100).first == Phase::Cruise);
  CHECK(phase_of(250, 1500).first == Phase::Climb);
  CHECK(phase_of(250, 0).first == Phase::Climb);            // below its cleared level: climbs on
  CHECK(phase_of(250, -1500) == std::pair{Phase::Descent, 0.0});  // descending towards the destination
  CHECK(phase_of(350, 0) == std::pair{Phase::Descent, HUGE_VAL});  // above its level: down to it, held
  CHECK(phase_of(350, -1500, false) == std::pair{Phase::Descent, HUGE_VAL});
}

// Fails when: a descent before the top of descent ends at the destination field instead of the
// cleared level (descent_floor_m()).
TEST_CASE("a state above its cleared level descends to it, holds it and descends again at the top of descent",
          "[from_state]") {
  const AircraftModel& ac = badatp::test::a306();
  const Globals& gl = badatp::test::data_globals();
  ObservedState x;
  x.h_m = units::fl_to_m(330);
  x.mach = 0.79;
  x.rocd_mps = units::fpm_to_mps(-1500);
  FlightRequest rq;
  rq.cruise_fl = 250;
  rq.distance_nm = 300;
  FlightSetup s = setup_flight(ac, rq);
  const State st = airborne_state(ac, gl, x, s, true);
  REQUIRE(st.phase == Phase::Descent);
  const Prediction p = predict_from_state(ac, gl, x, rq);
  const auto level = std::find_if(p.samples.begin(), p.samples.end(), [](const Sample& a) { return a.phase == Phase::Cruise; });
  REQUIRE(level != p.samples.end());
  CHECK(level->h_m == Approx(units::fl_to_m(250)).margin(1e-6));
  CHECK(p.samples.back().phase == Phase::Landed);
  CHECK(std::fabs(p.landing_error_m) < 0.1 * units::nm);
}

// Fails when: a check is removed, or its message loses the field, the value or the range.
TEST_CASE("bad observed states are errors that name the field, the value and the range", "[from_state][errors]") {
  const AircraftModel& ac = badatp::test::a306();
  const Globals& gl = badatp::test::data_globals();
  FlightRequest rq;
  rq.cruise_fl = 310;
  rq.distance_nm = 300;
  auto good = [] {
    ObservedState x;
    x.h_m = units::fl_to_m(200);
    x.vcas = units::kt_to_mps(290);
    return x;
  };
  auto error = [&](ObservedState x) {
    try {
      (void)predict_from_state(ac, gl, x, rq);
    } catch (const FlightSetupError& e) {
      return std::string(e.field()) + " | " + e.what();
    }
    return std::string("no error");
  };
  ObservedState x = good();
  x.h_m = units::fl_to_m(450);
  CHECK_THAT(error(x), Catch::StartsWith("h_m | h_m: 45000 ft is above the ceiling h_MO = 41000 ft of A306__"));
  x = good();
  x.h_m = -200.0;
  CHECK_THAT(error(x), Catch::StartsWith("h_m | h_m: -656 ft is below the destination field 0 ft"));
  x = good();
  x.h_m = NAN;
  CHECK_THAT(error(x), Catch::Contains("h_m: the pressure altitude must be finite"));
  x = good();
  x.vcas = units::kt_to_mps(450);
  CHECK_THAT(error(x), Catch::StartsWith("vcas | vcas: CAS 450 kt") && Catch::Contains("is outside [V_stall,LD, V_MO] = ["));
  x = good();
  x.vcas = units::kt_to_mps(60);
  CHECK_THAT(error(x), Catch::StartsWith("vcas | vcas: CAS 60 kt"));
  x = good();
  x.vcas = NAN;
  CHECK_THAT(error(x), Catch::Contains("vtas: no airspeed"));
  x = good();
  x.mass_kg = 200000.0;
  CHECK_THAT(error(x), Catch::StartsWith("mass_kg | mass_kg: 200000 kg is outside [87000, 171700] kg (m_min, m_max of A306__'s OPF)"));
}

// TAS from TAS, else CAS, else Mach, else the ground speed corrected for the wind.
// Fails when: the wind is added instead of subtracted, or a source is skipped.
TEST_CASE("the airspeed of an observation: TAS, CAS, Mach or ground speed with the wind", "[from_state]") {
  ObservedState x;
  x.h_m = units::fl_to_m(300);
  const Environment env{};
  const Air air = atmosphere(x.h_m, env);
  x.mach = 0.78;
  CHECK(observed_tas(x, env).vtas == Approx(0.78 * air.a).epsilon(1e-15));
  CHECK(std::string(observed_tas(x, env).source) == "Mach");
  x.vcas = units::kt_to_mps(280);
  CHECK(observed_tas(x, env).vtas == Approx(cas_to_tas(x.vcas, air)).epsilon(1e-15));
  x.vtas = 230.0;
  CHECK(observed_tas(x, env).vtas == 230.0);
  ObservedState g;
  g.h_m = x.h_m;
  g.ground_speed = 250.0;
  g.track_deg = 90.0;
  g.wind = WindVector{30.0, 40.0};  // from the south-west: 30 m/s tailwind, 40 m/s from the right
  CHECK(observed_tas(g, env).vtas == Approx(std::hypot(220.0, 40.0)).epsilon(1e-12));
  CHECK(std::string(observed_tas(g, env).source) == "groundspeed+wind");
}

// An aircraft enters the fleet airborne (airborne_state() with its solved top of descent) and is
// stepped bit for bit as step() steps it.
// Fails when: the fleet's lanes keep the destination as the floor of a descent before the top of
// descent (a state above its cleared level), or the airborne state's configuration is not the rule's.
TEST_CASE("the fleet takes an airborne aircraft and steps it bit for bit with step()", "[from_state][fleet]") {
  const AircraftModel& ac = badatp::test::a306();
  const Globals& gl = badatp::test::data_globals();
  struct Case {
    double fl, vs_fpm, cleared_fl;
  };
  const std::vector<Case> cases{{120, 2000, 330}, {330, 0, 330}, {350, -1500, 250}, {150, -1800, 330}};
  std::vector<FlightSetup> setups;
  std::vector<State> states;
  for (const Case& c : cases) {
    FlightRequest rq;
    rq.cruise_fl = c.cleared_fl;
    rq.distance_nm = 400;
    setups.push_back(setup_flight(ac, rq));
    ObservedState x;
    x.h_m = units::fl_to_m(c.fl);
    x.vcas = units::kt_to_mps(290);
    x.rocd_mps = units::fpm_to_mps(c.vs_fpm);
    State s = airborne_state(ac, gl, x, setups.back(), true);
    if (s.tod_m != 0.0) s.tod_m = predict_from_state(ac, gl, x, rq).tod_dist_m;
    states.push_back(s);
  }
  Fleet fleet;
  std::vector<FleetId> ids;
  for (std::size_t k = 0; k < cases.size(); ++k) ids.push_back(fleet.add(ac, gl, setups[k].intent, setups[k].env, states[k]));
  int differing = 0;
  for (int n = 0; n < 4000; ++n) {
    fleet.step(2.0);
    for (std::size_t k = 0; k < cases.size(); ++k) {
      step(ac, gl, states[k], setups[k].intent, setups[k].env, 2.0);
      const State f = fleet.state(ids[k]);
      const double a[] = {f.t_s, f.dist_m, f.h_m, f.vtas, f.mass_kg, f.fuel_kg};
      const double b[] = {states[k].t_s, states[k].dist_m, states[k].h_m, states[k].vtas, states[k].mass_kg,
                          states[k].fuel_kg};
      if (std::memcmp(a, b, sizeof a) != 0 || f.phase != states[k].phase) ++differing;
    }
  }
  CHECK(differing == 0);
  CHECK(fleet.stats().vectorised > 0);
  for (const State& s : states) CHECK(s.phase == Phase::Landed);
}

namespace {

/// An A306 observed at `fl` at 300 kt CAS with the vertical rate `vs_fpm`.
ObservedState a306_at(double fl, double vs_fpm) {
  ObservedState x;
  x.h_m = units::fl_to_m(fl);
  x.vcas = units::kt_to_mps(300);
  x.rocd_mps = units::fpm_to_mps(vs_fpm);
  return x;
}

/// What remains of the intent of a306_at(120, 2000) near its destination: cleared FL330, 70 NM to go
/// (the climb to FL330 and the descent need 196 NM).
FlightRequest cleared_fl330_with_70_nm() {
  FlightRequest rq;
  rq.cruise_fl = 330;
  rq.distance_nm = 70;
  return rq;
}

/// The highest altitude of a prediction's samples [m].
double highest_m(const Prediction& p) {
  double h = -HUGE_VAL;
  for (const Sample& a : p.samples) h = std::max(h, a.h_m);
  return h;
}

}  // namespace

// A remaining distance shorter than the climb to the cleared level and the descent need (an ADS-B
// state near the destination with a stale or too high cleared level): a climbing state levels off at
// its altitude and the top of descent is solved from there, so it still lands at the destination.
// Measured: the climb to FL330 and the descent need 196 NM; levelled off at FL120 it lands within
// 0.1 NM of the 70 NM left.
// Fails when: the fallback is dropped (DistanceTooShortError), the level-off climbs on, or the note
// does not say so; with ShortDistance::Throw when it does not throw.
TEST_CASE("from_state_short_distance_climb_levels_off_at_the_observed_altitude", "[from_state][short]") {
  const AircraftModel& ac = badatp::test::a306();
  const Globals& gl = badatp::test::data_globals();
  const ObservedState x = a306_at(120, 2000);
  const FlightRequest rq = cleared_fl330_with_70_nm();
  const Prediction p = predict_from_state(ac, gl, x, rq);
  INFO(p.note);
  CHECK(p.samples.back().phase == Phase::Landed);
  CHECK(std::fabs(p.landing_error_m) < 0.1 * units::nm);
  CHECK(highest_m(p) <= x.h_m + 1e-6);
  CHECK(p.cruise_h_m == Approx(x.h_m).margin(1e-6));
  CHECK_THAT(p.note, Catch::Contains("distance too short") && Catch::Contains("levelled off at FL120, the observed altitude"));
  FromStateOptions strict;
  strict.short_distance = ShortDistance::Throw;
  CHECK_THROWS_AS(predict_from_state(ac, gl, x, rq, 1.0, strict), DistanceTooShortError);
}

// Too short even for the descent from the observed altitude: the descent starts at the state and
// lands beyond the destination, which the note and landing_error_m say (a prediction, not an error).
// Fails when: it throws, climbs first, or lands short; or the note or the horizon's cut are lost.
TEST_CASE("from_state_short_distance_descends_from_the_state_and_lands_beyond", "[from_state][short]") {
  const AircraftModel& ac = badatp::test::a306();
  const Globals& gl = badatp::test::data_globals();
  FlightRequest rq;
  rq.cruise_fl = 330;
  rq.distance_nm = 15;
  for (const double vs : {2000.0, 0.0, -1500.0}) {  // climbing, level below the level, descending (to the field)
    const ObservedState x = a306_at(120, vs);
    const Prediction p = predict_from_state(ac, gl, x, rq);
    INFO("vs " << vs << " fpm: " << p.note << ", landing error " << p.landing_error_m / units::nm << " NM");
    CHECK(p.samples.back().phase == Phase::Landed);
    CHECK(p.landing_error_m > 1.0 * units::nm);
    CHECK(highest_m(p) <= x.h_m + 1e-6);
    CHECK_THAT(p.note, Catch::Contains("NM beyond the destination"));
    if (vs >= 0) CHECK_THAT(p.note, Catch::Contains("descending from the observed state at FL120"));
  }
  // Above a cleared level on the way, too close to hold it: down through it.
  ObservedState high = a306_at(330, -1500);
  high.vcas = NAN;
  high.mach = 0.79;
  rq.cruise_fl = 250;
  rq.distance_nm = 60;
  const Prediction d = predict_from_state(ac, gl, high, rq);
  INFO(d.note);
  CHECK(d.samples.back().phase == Phase::Landed);
  CHECK(d.landing_error_m > 1.0 * units::nm);
  CHECK(std::none_of(d.samples.begin(), d.samples.end(), [](const Sample& a) { return a.phase == Phase::Cruise; }));
  CHECK_THAT(d.note, Catch::Contains("descending from the observed state at FL330"));
  // Descending far out (no cleared level): the descent reaches the field first, which the note says.
  rq.cruise_fl = NAN;
  rq.distance_nm = 200;
  const Prediction early = predict_from_state(ac, gl, a306_at(120, -1500), rq);
  INFO(early.note);
  CHECK(early.landing_error_m < -1.0 * units::nm);
  CHECK_THAT(early.note, Catch::Contains("NM before the destination"));
  rq.cruise_fl = 250;
  rq.distance_nm = 60;
  // With a horizon: cut there, the fallback noted.
  FromStateOptions r;
  r.horizon_s = 300.0;
  const Prediction h = predict_from_state(ac, gl, high, rq, 1.0, r);
  CHECK(h.samples.back().t_s == Approx(300.0).margin(1e-9));
  CHECK_THAT(h.note, Catch::Contains("descending from the observed state"));
}

// The same on a flight plan's route: a state level at FL250 a few minutes before the destination of
// the A306's plan (where its own flight descends already) descends from the state along the route.
// Fails when: the route's fallback is missing (DistanceTooShortError), or the positions beyond the
// destination are not finite.
TEST_CASE("from_state_short_distance_on_a_route_descends_from_the_state", "[from_state][short][route]") {
  const AircraftModel& ac = badatp::test::a306();
  const Globals& gl = badatp::test::data_globals();
  FlightRequest rq = a306_route().rq;
  const Sample* x = cuts(a306_route().whole, {0.97}).front();
  ObservedState o = observed(*x);
  o.h_m = units::fl_to_m(250);
  o.vtas = NAN;
  o.vcas = units::kt_to_mps(300);
  o.rocd_mps = 0.0;
  rq.cruise_fl = 250;
  const Prediction p = predict_from_state_on_route(ac, gl, o, rq);
  INFO(p.note);
  CHECK(p.samples.back().phase == Phase::Landed);
  CHECK(p.landing_error_m > 1.0 * units::nm);
  CHECK_THAT(p.note, Catch::Contains("descending from the observed state at FL250"));
  CHECK(std::all_of(p.samples.begin(), p.samples.end(),
                    [](const Sample& a) { return std::isfinite(a.lat_deg) && std::isfinite(a.lon_deg); }));
  const AirborneFlight a = airborne_flight(ac, gl, o, rq);
  CHECK(a.state.phase == Phase::Descent);
  CHECK(a.state.tod_m == 0.0);
  CHECK(a.prediction.samples.size() == p.samples.size());
}

// The fallback does not depend on the horizon: a climb whose top of climb lies beyond a 5-min
// horizon levels off as it does without one (the climb is flown to its level for the check). And an
// open-ended prediction (no destination) that lands says nothing of a destination.
// Fails when: the check before a finite horizon is dropped (the 5-min prediction climbs on to FL330),
// or the landing note reads the made-up distance of an open-ended prediction.
TEST_CASE("from_state_short_distance_is_the_same_with_a_horizon", "[from_state][short]") {
  const AircraftModel& ac = badatp::test::a306();
  const Globals& gl = badatp::test::data_globals();
  const ObservedState x = a306_at(120, 2000);
  const FlightRequest rq = cleared_fl330_with_70_nm();
  FromStateOptions r;
  r.horizon_s = 300.0;
  const Prediction whole = predict_from_state(ac, gl, x, rq);
  const Prediction cut = predict_from_state(ac, gl, x, rq, 1.0, r);
  INFO(cut.note);
  CHECK_THAT(cut.note, Catch::Contains("levelled off at FL120, the observed altitude"));
  CHECK(highest_m(cut) <= x.h_m + 1e-6);
  REQUIRE(cut.samples.size() <= whole.samples.size());
  for (std::size_t i = 0; i + 1 < cut.samples.size(); ++i) CHECK(cut.samples[i].h_m == whole.samples[i].h_m);
  // Open-ended, descending to the field within the horizon: no note of a destination.
  FlightRequest open;
  FromStateOptions far;
  far.horizon_s = 4 * 3600.0;
  const Prediction down = predict_from_state(ac, gl, a306_at(60, -1500), open, 1.0, far);
  CHECK(down.samples.back().phase == Phase::Landed);
  CHECK(down.note.find("destination") == std::string::npos);
}

// The state airborne_flight() gives a simulator steps with the top of descent of the whole flight,
// also when the prediction it returns stops at a horizon before it (cruise at FL330, 300 NM to go,
// 5 min ahead), over a distance and on a flight plan's route.
// Fails when: the state takes the cut prediction's top of descent (its start: it would descend at once).
TEST_CASE("airborne_flight_state_keeps_its_top_of_descent_with_a_horizon", "[from_state][fleet]") {
  const AircraftModel& ac = badatp::test::a306();
  const Globals& gl = badatp::test::data_globals();
  FromStateOptions r;
  r.horizon_s = 300.0;
  FlightRequest rq;
  rq.cruise_fl = 330;
  rq.distance_nm = 300;
  const ObservedState x = a306_at(330, 0);
  const AirborneFlight whole = airborne_flight(ac, gl, x, rq), cut = airborne_flight(ac, gl, x, rq, 1.0, r);
  CHECK(cut.prediction.samples.back().t_s == Approx(300.0).margin(1e-9));
  CHECK(whole.state.tod_m > 100 * units::nm);
  CHECK(cut.state.tod_m == whole.state.tod_m);
  const FlightRequest& on = a306_route().rq;
  const ObservedState y = observed(*cuts(a306_route().whole, {0.5}).front());
  const AirborneFlight rw = airborne_flight(ac, gl, y, on), rc = airborne_flight(ac, gl, y, on, 1.0, r);
  CHECK(rw.state.tod_m > 0.0);
  CHECK(rc.state.tod_m == rw.state.tod_m);
}
