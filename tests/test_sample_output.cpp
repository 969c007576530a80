// Intent::samples (SampleOutput, issue 22 item 4): SampleOutput::PhaseEnds keeps of a prediction's
// samples the first, each one whose phase differs from the one before it, and the last, and leaves
// every other number of the prediction as SampleOutput::EveryStep gives it, bit for bit. Over a
// distance the flight does not build the samples it drops (fly(), CruiseTrack, DescentTrials::land());
// on a route it is thinned at the end (detail::keep_samples()). Each case flies both and compares
// them field by field and sample by sample, printing the first difference.
#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "badatp/badatp.hpp"
#include "badatp/lateral/route_prediction.hpp"
#include "badatp/loader.hpp"
#include "support/demo.hpp"

using namespace badatp;

namespace {

const Database& demo_db() {
  static const Database db = Database::open(test::demo_dir());
  return db;
}
const AircraftModel& demo(const std::string& stem) {
  static std::map<std::string, AircraftModel> loaded;  // (a node's reference stays valid)
  const auto it = loaded.find(stem);
  return it != loaded.end() ? it->second : loaded.emplace(stem, demo_db().load(stem)).first->second;
}

using test::same_bits;

/// The fields of a sample that differ from another's ("" when none).
std::string sample_difference(const Sample& a, const Sample& b) {
  std::ostringstream o;
  o.precision(17);
  const std::pair<const char*, std::pair<double, double>> fields[] = {
      {"t_s", {a.t_s, b.t_s}}, {"dist_m", {a.dist_m, b.dist_m}}, {"h_m", {a.h_m, b.h_m}}, {"vcas", {a.vcas, b.vcas}},
      {"vtas", {a.vtas, b.vtas}}, {"mach", {a.mach, b.mach}}, {"ground_speed", {a.ground_speed, b.ground_speed}},
      {"rocd_mps", {a.rocd_mps, b.rocd_mps}}, {"gamma_rad", {a.gamma_rad, b.gamma_rad}}, {"mass_kg", {a.mass_kg, b.mass_kg}},
      {"fuel_flow_kgps", {a.fuel_flow_kgps, b.fuel_flow_kgps}}, {"fuel_kg", {a.fuel_kg, b.fuel_kg}},
      {"thrust_N", {a.thrust_N, b.thrust_N}}, {"drag_N", {a.drag_N, b.drag_N}}, {"esf", {a.esf, b.esf}},
      {"lat_deg", {a.lat_deg, b.lat_deg}}, {"lon_deg", {a.lon_deg, b.lon_deg}}, {"track_deg", {a.track_deg, b.track_deg}},
      {"heading_deg", {a.heading_deg, b.heading_deg}}, {"bank_deg", {a.bank_deg, b.bank_deg}},
      {"isa_dev_K", {a.isa_dev_K, b.isa_dev_K}}, {"wind_east_mps", {a.wind_east_mps, b.wind_east_mps}},
      {"wind_north_mps", {a.wind_north_mps, b.wind_north_mps}}};
  for (const auto& [name, v] : fields)
    if (!same_bits(v.first, v.second)) o << name << " " << v.first << " against " << v.second << "; ";
  if (a.phase != b.phase) o << "phase " << to_string(a.phase) << " against " << to_string(b.phase) << "; ";
  if (a.config != b.config) o << "config; ";
  if (a.flags != b.flags) o << "flags " << a.flags << " against " << b.flags << "; ";
  if (a.next_wpt != b.next_wpt) o << "next_wpt " << a.next_wpt << " against " << b.next_wpt << "; ";
  return o.str();
}

/// EveryStep's samples thinned as PhaseEnds keeps them, written out (not detail::keep_samples()).
std::vector<Sample> phase_ends_of(const std::vector<Sample>& v) {
  std::vector<Sample> r;
  for (std::size_t i = 0; i < v.size(); ++i)
    if (i == 0 || i + 1 == v.size() || v[i].phase != v[i - 1].phase) r.push_back(v[i]);
  return r;
}

/// The first difference between a prediction with every sample and one with its phase ends ("" when
/// none): every field, then the samples against phase_ends_of() of the first's.
std::string prediction_difference(const Prediction& all, const Prediction& ends) {
  std::ostringstream o;
  o.precision(17);
  const std::pair<const char*, std::pair<double, double>> fields[] = {
      {"toc_t_s", {all.toc_t_s, ends.toc_t_s}}, {"toc_dist_m", {all.toc_dist_m, ends.toc_dist_m}},
      {"tod_t_s", {all.tod_t_s, ends.tod_t_s}}, {"tod_dist_m", {all.tod_dist_m, ends.tod_dist_m}},
      {"cruise_h_m", {all.cruise_h_m, ends.cruise_h_m}}, {"requested_cruise_h_m", {all.requested_cruise_h_m, ends.requested_cruise_h_m}},
      {"climb.time_s", {all.climb.time_s, ends.climb.time_s}}, {"climb.distance_m", {all.climb.distance_m, ends.climb.distance_m}},
      {"climb.fuel_kg", {all.climb.fuel_kg, ends.climb.fuel_kg}}, {"cruise.time_s", {all.cruise.time_s, ends.cruise.time_s}},
      {"cruise.distance_m", {all.cruise.distance_m, ends.cruise.distance_m}}, {"cruise.fuel_kg", {all.cruise.fuel_kg, ends.cruise.fuel_kg}},
      {"descent.time_s", {all.descent.time_s, ends.descent.time_s}}, {"descent.distance_m", {all.descent.distance_m, ends.descent.distance_m}},
      {"descent.fuel_kg", {all.descent.fuel_kg, ends.descent.fuel_kg}}, {"landing_error_m", {all.landing_error_m, ends.landing_error_m}},
      {"route_distance_m", {all.route_distance_m, ends.route_distance_m}}, {"route_radius_change", {all.route_radius_change, ends.route_radius_change}}};
  for (const auto& [name, v] : fields)
    if (!same_bits(v.first, v.second)) o << name << " " << v.first << " against " << v.second << "; ";
  if (all.ceiling_limited != ends.ceiling_limited) o << "ceiling_limited; ";
  if (all.level_lowered != ends.level_lowered) o << "level_lowered; ";
  if (all.note != ends.note) o << "note '" << all.note << "' against '" << ends.note << "'; ";
  if (all.route_builds != ends.route_builds) o << "route_builds; ";
  // The route's passages, holdings and misses, every field.
  const auto passage = [](const Prediction::Passage& p) {
    return std::vector<double>{double(p.index), p.t_s, p.dist_m, p.h_m, p.vcas, p.vtas, p.fuel_kg, p.lat_deg, p.lon_deg};
  };
  const auto holding = [](const Prediction::Holding& x) { return std::vector<double>{double(x.laps), x.time_s, x.fuel_kg, x.distance_m}; };
  const auto miss = [](const Prediction::ConstraintMiss& x) { return std::vector<double>{double(x.index), x.by}; };
  const auto differs = [](const auto& a, const auto& b, const auto& numbers) {
    if (a.size() != b.size()) return true;
    for (std::size_t i = 0; i < a.size(); ++i) {
      const std::vector<double> x = numbers(a[i]), y = numbers(b[i]);
      for (std::size_t j = 0; j < x.size(); ++j)
        if (!same_bits(x[j], y[j])) return true;
      if (a[i].name != b[i].name) return true;
    }
    return false;
  };
  if (differs(all.waypoints, ends.waypoints, passage)) o << "waypoints; ";
  if (differs(all.holdings, ends.holdings, holding)) o << "holdings; ";
  if (differs(all.misses, ends.misses, miss)) o << "misses; ";
  const std::vector<Sample> want = phase_ends_of(all.samples);
  if (want.size() != ends.samples.size()) {
    o << ends.samples.size() << " samples against " << want.size() << " phase ends of " << all.samples.size() << "; ";
    return o.str();
  }
  for (std::size_t i = 0; i < want.size(); ++i)
    if (const std::string d = sample_difference(want[i], ends.samples[i]); !d.empty()) {
      o << "sample " << i << " (t = " << want[i].t_s << " s): " << d;
      break;
    }
  return o.str();
}

Intent with_samples(Intent in, SampleOutput s) {
  in.samples = s;
  return in;
}

/// A flight over a distance, flown with every sample and with its phase ends.
void check_distance_flight(const AircraftModel& ac, const Intent& in, const FlightEnvironment& env = {}, double dt = 1.0) {
  const Globals& gl = demo_db().globals();
  const Prediction all = predict(ac, gl, in, env, dt);
  const Prediction ends = predict(ac, gl, with_samples(in, SampleOutput::PhaseEnds), env, dt);
  CAPTURE(ac.opf.actype, in.distance_m / units::nm, in.cruise_h_m, in.takeoff_mass_kg, in.tod_distance_m, env.atmosphere.dT_isa_K);
  INFO(all.samples.size() << " samples, " << ends.samples.size() << " phase ends");
  CHECK(prediction_difference(all, ends) == "");
  CHECK(ends.samples.size() < all.samples.size());
}

}  // namespace

// Fails when: a sample dropped changes a number of the prediction (the note of the max cruise
// thrust, the top of descent read from the samples), a phase's first sample or the last is not
// built, or one more is.
TEST_CASE("sample_output_phase_ends_of_every_demo_model_over_a_distance_are_every_step_s_bit_for_bit", "[samples]") {
  for (const std::string& stem : test::demo_models()) {
    const AircraftModel& ac = demo(stem);
    for (const double nm : {90.0, 400.0}) {
      Intent in;
      in.distance_m = nm * units::nm;
      check_distance_flight(ac, in);
      FlightEnvironment hot;
      hot.atmosphere.dT_isa_K = 15.0;
      hot.wind = WindProfile::constant(-20.0);
      in.takeoff_mass_kg = ac.opf.m_max_t * units::tonne;
      check_distance_flight(ac, in, hot);
    }
  }
}

// Fails when: the phase ends of a flight with its top of descent given (also beyond the
// destination), of a leg flown at a lowered level, at a longer step, or of a cruise whose drag
// exceeds the max cruise thrust differ.
TEST_CASE("sample_output_phase_ends_of_given_tod_lowered_level_and_thrust_limited_cruise", "[samples]") {
  const AircraftModel& j2m = demo("J2M___");
  const Globals& gl = demo_db().globals();
  Intent in;
  in.cruise_h_m = units::fl_to_m(350);
  in.distance_m = 500 * units::nm;
  in.tod_distance_m = predict(j2m, gl, in).tod_dist_m;
  check_distance_flight(j2m, in);
  check_distance_flight(j2m, in, {}, 8.0);
  // A top of descent given beyond the destination: the descent's fly() cruises past the cruise's
  // end (those cruise samples are built for their flags and dropped).
  Intent beyond = in;
  beyond.tod_distance_m = in.distance_m + 20 * units::nm;
  check_distance_flight(j2m, beyond);
  Intent lowered;
  lowered.cruise_h_m = units::fl_to_m(350);
  lowered.distance_m = 60 * units::nm;
  REQUIRE(predict(j2m, gl, lowered).level_lowered);
  check_distance_flight(j2m, lowered);
  // A heavy turboprop at the highest level it reaches: the cruise drag exceeds the max cruise
  // thrust (its samples' kFlagMaxCruiseThrust, none of them a phase end, make the note).
  const AircraftModel& tp2m = demo("TP2M__");
  Intent heavy;
  heavy.distance_m = 600 * units::nm;
  heavy.takeoff_mass_kg = (tp2m.opf.m_min_t + 0.9 * (tp2m.opf.m_max_t - tp2m.opf.m_min_t)) * units::tonne;
  const Prediction all = predict(tp2m, gl, heavy);
  REQUIRE(all.note.find("max cruise thrust") != std::string::npos);
  const Prediction ends = predict(tp2m, gl, with_samples(heavy, SampleOutput::PhaseEnds));
  CHECK(prediction_difference(all, ends) == "");
}

// Fails when: a prediction from an observed state, cut by a horizon in the climb, the cruise or the
// descent, loses its last sample (the horizon's) or its numbers with the phase ends.
TEST_CASE("sample_output_phase_ends_from_an_observed_state_to_a_horizon", "[samples]") {
  const AircraftModel& j2m = demo("J2M___");
  const Globals& gl = demo_db().globals();
  struct Case {
    double fl, cas_kt, rocd_fpm, nm, horizon_s;
  };
  for (const Case k : {Case{150, 290, 2000, 400, 600}, Case{150, 290, 2000, 400, 2400}, Case{350, NAN, 0, 400, 900},
                       Case{350, NAN, 0, 400, HUGE_VAL}, Case{250, 300, -2000, 60, 300}, Case{250, 300, -2000, 60, HUGE_VAL}}) {
    ObservedState x;
    x.t_s = 100.0;
    x.h_m = units::fl_to_m(k.fl);
    if (std::isnan(k.cas_kt)) x.mach = 0.74;
    else x.vcas = units::kt_to_mps(k.cas_kt);
    x.rocd_mps = units::fpm_to_mps(k.rocd_fpm);
    FlightRequest rq;
    rq.cruise_fl = k.rocd_fpm < 0 ? 100 : 350;
    rq.distance_nm = k.nm;
    FromStateOptions r;
    r.horizon_s = k.horizon_s;
    CAPTURE(k.fl, k.rocd_fpm, k.nm, k.horizon_s);
    const Prediction all = predict_from_state(j2m, gl, x, rq, 1.0, r);
    rq.samples = SampleOutput::PhaseEnds;
    const Prediction ends = predict_from_state(j2m, gl, x, rq, 1.0, r);
    INFO(all.samples.size() << " samples, the last at " << all.samples.back().t_s << " s in the "
                            << to_string(all.samples.back().phase));
    CHECK(prediction_difference(all, ends) == "");
  }
}

// Fails when: a route flight's phase ends differ from its samples' (the waypoints, holdings,
// constraints and turns read from every sample), or the route's own speed flights lose their
// samples (the route, and so every number, would change).
TEST_CASE("sample_output_phase_ends_on_a_flight_plan_thin_the_route_flight", "[samples]") {
  const AircraftModel& ac = test::a306();
  const Globals& gl = test::data_globals();
  for (const char* file : {"a306-route.json", "eddf-lfpg.json"}) {
    const LoadedFlightPlan lp = read_flight_plan(std::string(BADATP_DATA_DIR) + "/flight_plans/" + file);
    const Prediction all = predict(ac, gl, lp.plan);
    const Prediction ends = predict(ac, gl, lp.plan, with_samples(Intent{}, SampleOutput::PhaseEnds));
    INFO(file << ": " << all.samples.size() << " samples, " << ends.samples.size() << " phase ends, "
              << all.waypoints.size() << " waypoints, " << all.holdings.size() << " holdings");
    CHECK(prediction_difference(all, ends) == "");
    CHECK(ends.samples.size() < 10);
    if (std::string(file) == "eddf-lfpg.json") CHECK_FALSE(all.holdings.empty());  // (the holdings are compared)
  }
  // A constraint the climb cannot meet (at or above FL250 30 NM out): its miss is read from every
  // sample, before the thinning.
  FlightPlan p;
  p.aircraft = "A306";
  p.cruise_h_m = units::fl_to_m(330);
  const double dlon_per_nm = units::nm / (6371000.0 * std::cos(50.0 * units::deg)) / units::deg;
  p.departure = Airfield{"DEP", 50.0, 8.0, 0.0};
  p.route.push_back(Waypoint{});
  p.route.back().name = "HIGH";
  p.route.back().lat_deg = 50.0;
  p.route.back().lon_deg = 8.0 + 30.0 * dlon_per_nm;
  p.route.back().alt_min_m = units::fl_to_m(250);
  p.destination = Airfield{"ARR", 50.0, 8.0 + 400.0 * dlon_per_nm, 0.0};
  const Prediction all = predict(ac, gl, p);
  REQUIRE_FALSE(all.misses.empty());
  CHECK(prediction_difference(all, predict(ac, gl, p, with_samples(Intent{}, SampleOutput::PhaseEnds))) == "");
}
