// Estimation from an observed track (badatp/estimation/observed_track.hpp): the mass of a climb and
// of a descent from the model's energy rate, and the fuel along a track, checked on tracks whose truth
// is known (the predictor's own samples, whose mass and fuel are the integrator's), and the errors.
#include <catch2/catch.hpp>
#include <fmt/format.h>

#include <cmath>
#include <string>
#include <vector>

#include "badatp/badatp.hpp"
#include "badatp/estimation/observed_track.hpp"
#include "badatp/lateral/route_prediction.hpp"
#include "badatp/loader.hpp"
#include "support/demo.hpp"

using namespace badatp;
using badatp::test::Model;

namespace {

/// The track of a prediction's samples of one phase (or all: Landed) above h_min: time, altitude,
/// TAS, rate of climb, the TAS rate by central differences; and the mean mass of those samples.
struct Observed {
  ObservedTrack x;
  double mean_mass_kg = 0;
};
Observed observed(const Prediction& p, Phase phase, double h_min_m = 0.0) {
  Observed o;
  int n = 0;
  for (std::size_t i = 0; i < p.samples.size(); ++i) {
    const Sample& s = p.samples[i];
    if ((phase != Phase::Landed && s.phase != phase) || s.h_m < h_min_m) continue;
    if (!o.x.t_s.empty() && !(s.t_s > o.x.t_s.back())) continue;
    const Sample& a = p.samples[i == 0 ? 0 : i - 1];
    const Sample& b = p.samples[i + 1 < p.samples.size() ? i + 1 : i];
    o.x.t_s.push_back(s.t_s);
    o.x.h_m.push_back(s.h_m);
    o.x.vtas.push_back(s.vtas);
    o.x.rocd_mps.push_back(s.phase == Phase::Landed ? 0.0 : s.rocd_mps);
    o.x.dv_dt.push_back(b.t_s > a.t_s ? (b.vtas - a.vtas) / (b.t_s - a.t_s) : 0.0);
    o.mean_mass_kg += s.mass_kg;
    ++n;
  }
  o.mean_mass_kg /= n;
  return o;
}

Prediction flight(const Model& m, double mass_kg, bool reduced_power) {
  FlightRequest rq;
  rq.distance_nm = m.name == "GA____" ? 150 : 400;
  rq.cruise_fl = m.name == "GA____" ? 80 : m.name == "TP2M__" ? 200 : 330;
  rq.mass_kg = mass_kg;
  rq.reduced_power = reduced_power;
  return predict(m.ac, m.gl, setup_flight(m.ac, rq));
}

}  // namespace

// The mass of a climb from its energy rate: the integrator's climb (max climb thrust with reduced power)
// of every demo model and the A306 at light, middle and heavy masses gives back the climb's mean mass
// within 0.5 % (measured: 0.02-0.3 %; the TAS rate by central differences straddles the schedule's
// switches); the residual RMS below 0.4 m/s (descent: 1 m/s, measured 0.2-0.9). A descent likewise (the descent thrust of the
// configuration) above FL110, where it flies at constant speed (below, its decelerations are flown at
// idle thrust and the approach on the 3° path: not the descent thrust the fit assumes).
// Fails when: the climb's reduced power is left out of the model's power, the drag uses m_ref for the
// lift, or the TAS rate's power is dropped.
TEST_CASE("the mass of a climb and of a descent from their energy rate", "[estimation][mass]") {
  int fitted = 0;
  for (const Model& m : badatp::test::demo_and_a306_models()) {
    const double lo = m.ac.opf.m_min_t * 1000, hi = m.ac.opf.m_max_t * 1000;
    for (const double frac : {0.3, 0.6, 0.9}) {
      const Prediction p = flight(m, lo + frac * (hi - lo), true);
      for (const Phase ph : {Phase::Climb, Phase::Descent}) {
        const Observed o = observed(p, ph, (ph == Phase::Climb ? 3000.0 : 11000.0) * units::ft);
        if (o.x.size() < 30) continue;  // (GA and TP2M cruise below FL110)
        const MassEstimate e = estimate_mass(m.ac, m.gl, o.x, 0, o.x.size(), ph);
        INFO(m.name << " " << to_string(ph) << " at " << o.mean_mass_kg << " kg: estimate " << e.mass_kg << " kg, bound "
                    << e.bound << ", RMS " << e.rms_mps << " m/s over " << e.points);
        CHECK(std::fabs(e.mass_kg / o.mean_mass_kg - 1.0) < 5e-3);
        CHECK(e.bound == 0);
        CHECK(e.rms_mps < (ph == Phase::Climb ? 0.4 : 1.0));  // (descent: its speed changes at the top of descent)
        ++fitted;
      }
    }
  }
  CHECK(fitted >= 36);
}

// Fails when: the bound flag is not set, or the estimate leaves [m_min, m_max].
TEST_CASE("a climb that asks for a mass beyond the envelope sits on its bound, flagged", "[estimation][mass]") {
  const AircraftModel& ac = badatp::test::a306();
  const Globals& gl = badatp::test::data_globals();
  const Model m{"A306__", ac, gl};
  const Observed o = observed(flight(m, 150000.0, true), Phase::Climb, 3000.0 * units::ft);
  ObservedTrack slow = o.x, fast = o.x;
  for (double& r : slow.rocd_mps) r *= 0.3;  // (the model at m_max climbs at about half the rate of 150 t)
  const MassEstimate heavy = estimate_mass(ac, gl, slow, 0, slow.size(), Phase::Climb);
  CHECK(heavy.bound == 1);
  CHECK(heavy.mass_kg == Approx(ac.opf.m_max_t * 1000).epsilon(1e-4));
  // Five times the rate: lighter than m_min (at m_min the model climbs at about 3.5 times the rate of
  // 150 t; without reduced power: with it the model's rate of climb peaks inside the mass range,
  // C_pow,red falling with the mass, and a faster climb fits at that peak).
  for (double& r : fast.rocd_mps) r *= 5.0;
  const MassEstimate light = estimate_mass(ac, gl, fast, 0, fast.size(), Phase::Climb, {}, 0.0, false);
  CHECK(light.bound == -1);
  CHECK(light.mass_kg == Approx(ac.opf.m_min_t * 1000).epsilon(1e-4));
}

// The fuel along a track from the thrust the observed rates need: on the integrator's whole flights
// without reduced power (whose thrust is the energy equation's) every jet and turboprop within 0.2 %
// of the predicted fuel (measured: 0.00-0.06 %), the piston within 3 % (its constant flows switch
// with the phase, here taken from the rate of climb: measured 0.9-2.3 %). With reduced power the
// thrust the rates need is less than the max climb thrust BADA takes for the climb's fuel (3.8
// reduces the power, 3.9 the fuel on the thrust): the estimate is then lower (measured 0.4-3.8 %).
// Fails when: the cruise fuel factor C_fcr is left out, the idle floor is dropped, the mass does not
// decrease with the fuel burnt, or the descent drag ignores the configuration.
TEST_CASE("the fuel along a track matches the predictor's fuel", "[estimation][fuel]") {
  for (const Model& m : badatp::test::demo_and_a306_models()) {
    const double mass = (m.ac.opf.m_min_t + 0.7 * (m.ac.opf.m_max_t - m.ac.opf.m_min_t)) * 1000;
    const Prediction p = flight(m, mass, false);
    const Observed o = observed(p, Phase::Landed);
    const TrackFuel f = fuel_along_track(m.ac, m.gl, o.x, mass);
    const double predicted = p.samples.back().fuel_kg, estimated = f.fuel_kg.back();
    INFO(m.name << ": predicted " << predicted << " kg, estimated " << estimated << " kg");
    CHECK(std::fabs(estimated / predicted - 1.0) < (m.ac.opf.engine == EngineType::Piston ? 0.03 : 2e-3));
    CHECK(f.mass_kg.back() == Approx(mass - estimated).epsilon(1e-12));
    const Prediction r = flight(m, mass, true);
    const TrackFuel g = fuel_along_track(m.ac, m.gl, observed(r, Phase::Landed).x, mass);
    if (m.ac.opf.engine != EngineType::Piston) CHECK(g.fuel_kg.back() < r.samples.back().fuel_kg);
  }
}

// Fails when: a check of track_error() is dropped, or a mass outside the envelope is refused.
TEST_CASE("track errors name the column and the point; any mass is flown and flagged", "[estimation][errors]") {
  const AircraftModel& ac = badatp::test::a306();
  const Globals& gl = badatp::test::data_globals();
  ObservedTrack x;
  x.t_s = {0, 10, 20};
  x.h_m = {3000, 3200, 3400};
  x.vtas = {150, 151, -1};
  x.rocd_mps = {20, 20, 20};
  x.dv_dt = {0.1, 0.1, 0.1};
  CHECK_THROWS_WITH(fuel_along_track(ac, gl, x, 150000.0), Catch::Contains("vtas[2]: must be positive and finite, got -1"));
  x.vtas[2] = 152;
  x.t_s[2] = 10;
  CHECK_THROWS_WITH(estimate_mass(ac, gl, x, 0, 3, Phase::Climb), Catch::Contains("t_s[2]: must be finite and increasing, got 10"));
  x.t_s[2] = 20;
  x.dv_dt.pop_back();
  CHECK_THROWS_WITH(estimate_mass(ac, gl, x, 0, 3, Phase::Climb), Catch::Contains("dv_dt: 2 points, t_s has 3"));
  x.dv_dt.push_back(0.1);
  CHECK_THROWS_WITH(estimate_mass(ac, gl, x, 1, 5, Phase::Climb), Catch::Contains("window [1, 5)"));
  const TrackFuel f = fuel_along_track(ac, gl, x, 250000.0);
  CHECK((f.flags[0] & kTrackMassOutside) != 0);
  CHECK(f.fuel_flow_kgps[0] > 0);
}
