// Regression profiles for a jet (J2M), a turboprop (TP2M) and a piston (GA) of the demo dataset.
// The expected summaries are not badatp's own output: for the jet and the turboprop they are pyBADA
// 0.1.14's TCL missions (an independent implementation; 1,000 ft steps in climb/descent,
// accelerations "BEFORE" the thresholds in 10 kt steps, no reduced power), read from
// tests/reference/pybada_regression.csv, which tests/reference/pybada_regression.py writes (see
// tests/reference/README.md to regenerate it); for the piston they follow from its constant fuel
// flows (3.9.2) and from EUROCONTROL's GA____.PTF. Tolerances are set by the known differences of
// the two methods.
#include <catch2/catch.hpp>
#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "badatp/badatp.hpp"
#include "badatp/loader.hpp"
#include "support/demo.hpp"

using namespace badatp;

namespace {

struct Totals {
  double time_s, dist_nm, fuel_kg;
};

/// One pyBADA mission of tests/reference/pybada_regression.csv: its cruise level and length and
/// the totals of each segment (climb, cruise_speed_change if any, cruise, descent).
struct Reference {
  double cruise_fl = 0, cruise_nm = 0;
  std::map<std::string, Totals> segment;
  const Totals& at(const std::string& name) const {
    const auto it = segment.find(name);
    INFO("segment " << name);
    REQUIRE(it != segment.end());
    return it->second;
  }
};

Reference pybada_reference(const std::string& code) {
  const std::string path = std::string(BADATP_TEST_DIR) + "/reference/pybada_regression.csv";
  std::ifstream in(path);
  INFO(path);
  REQUIRE(in.good());
  Reference r;
  bool header = false;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> c;
    std::istringstream ls(line);
    for (std::string cell; std::getline(ls, cell, ',');) c.push_back(cell);
    if (!header) {  // the column order the script writes
      REQUIRE(line.rfind("aircraft,cruise_fl,cruise_nm,segment,time_s,dist_nm,fuel_kg,", 0) == 0);
      header = true;
      continue;
    }
    REQUIRE(c.size() >= 7);
    if (c[0] != code) continue;
    r.cruise_fl = std::stod(c[1]);
    r.cruise_nm = std::stod(c[2]);
    const Totals t{std::stod(c[4]), std::stod(c[5]), std::stod(c[6])};
    INFO(line);
    REQUIRE(std::isfinite(t.time_s));
    REQUIRE(std::isfinite(t.dist_nm));
    REQUIRE(std::isfinite(t.fuel_kg));
    REQUIRE(t.time_s > 0.0);
    r.segment[c[3]] = t;
  }
  INFO("aircraft " << code);
  REQUIRE(!r.segment.empty());
  return r;
}

/// A mission with `cruise_nm` of cruise (the distance is iterated so that the cruise has that length).
Prediction mission(const Database& db, const std::string& code, double fl, double cruise_nm) {
  const AircraftModel ac = db.load(code);
  Intent in;
  in.cruise_h_m = units::fl_to_m(fl);
  in.reduced_power = false;  // as pyBADA's TCL mission
  in.distance_m = 1000 * units::nm;
  Prediction p = predict(ac, db.globals(), in);
  in.distance_m = p.climb.distance_m + cruise_nm * units::nm + p.descent.distance_m;
  for (int i = 0; i < 3; ++i) {
    p = predict(ac, db.globals(), in);
    in.distance_m += cruise_nm * units::nm - p.cruise.distance_m;
  }
  return p;
}

void compare(const char* what, const PhaseTotals& ours, const Totals& ref, double tol_time, double tol_dist,
             double tol_fuel) {
  const double dt = ours.time_s / ref.time_s - 1, dd = ours.distance_m / units::nm / ref.dist_nm - 1,
               df = ours.fuel_kg / ref.fuel_kg - 1;
  fmt::print("  {:<8} badatp {:7.1f} s {:7.2f} NM {:7.1f} kg | pyBADA {:7.1f} s {:7.2f} NM {:7.1f} kg | "
             "{:+.2f}% {:+.2f}% {:+.2f}%\n",
             what, ours.time_s, ours.distance_m / units::nm, ours.fuel_kg, ref.time_s, ref.dist_nm, ref.fuel_kg, 100 * dt, 100 * dd,
             100 * df);
  INFO(what);
  REQUIRE(std::isfinite(dt));
  REQUIRE(std::isfinite(dd));
  REQUIRE(std::isfinite(df));
  CHECK(std::fabs(dt) <= tol_time);
  CHECK(std::fabs(dd) <= tol_dist);
  CHECK(std::fabs(df) <= tol_fuel);
}

}  // namespace

// Climb and cruise follow the same BADA equations in both tools and agree to a fraction of a percent
// (pyBADA's 1,000 ft steps average the rates of each step). The descents differ by more: pyBADA
// decelerates before each altitude threshold ("BEFORE"), badatp after crossing it (the speed bands
// of 4.3 are half-open), and badatp decelerates at idle and flies the approach at ≥ 3° (README); so
// the descent is compared to 10 % in time and distance and 15 % in fuel.
TEST_CASE("J2M mission against pyBADA's TCL", "[trajectory][regression]") {
  const Database db = Database::open(badatp::test::demo_dir());
  const Reference ref = pybada_reference("J2M");
  REQUIRE(ref.cruise_fl == 350);  // the mission this test's explanations are about
  REQUIRE(ref.cruise_nm == 300);
  const auto p = mission(db, "J2M", ref.cruise_fl, ref.cruise_nm);
  fmt::print("J2M FL350, 300 NM cruise:\n");
  compare("climb", p.climb, ref.at("climb"), 0.02, 0.01, 0.02);
  compare("cruise", p.cruise, ref.at("cruise"), 0.005, 0.001, 0.005);
  compare("descent", p.descent, ref.at("descent"), 0.10, 0.10, 0.15);
  CHECK(p.cruise_h_m == Approx(units::fl_to_m(350)));
}

TEST_CASE("TP2M mission against pyBADA's TCL", "[trajectory][regression]") {
  const Database db = Database::open(badatp::test::demo_dir());
  const Reference ref = pybada_reference("TP2M");
  REQUIRE(ref.cruise_fl == 200);
  REQUIRE(ref.cruise_nm == 200);
  const auto p = mission(db, "TP2M", ref.cruise_fl, ref.cruise_nm);
  fmt::print("TP2M FL200, 200 NM cruise:\n");
  compare("climb", p.climb, ref.at("climb"), 0.02, 0.01, 0.02);
  // pyBADA reports the level acceleration to the cruise speed as a segment of its own (174.3 s,
  // 12.52 NM, 30.3 kg) and then flies 200 NM at 276.43 kt (200 NM in 2,604.5 s) burning 498.1 kg,
  // i.e. 0.19125 kg/s; badatp's cruise includes the acceleration, so compare the steady part: the
  // speed and fuel flow at the end of the cruise (the mass differs slightly: 0.5 % in fuel flow).
  REQUIRE(ref.segment.count("cruise_speed_change") == 1);
  const Totals& cr = ref.at("cruise");
  const double v_ref_kt = cr.dist_nm * 3600 / cr.time_s, ff_ref = cr.fuel_kg / cr.time_s;
  const Sample* last_cruise = nullptr;
  for (const auto& x : p.samples)
    if (x.phase == Phase::Cruise) last_cruise = &x;
  REQUIRE(last_cruise != nullptr);
  fmt::print("  cruise   badatp {:.2f} kt, {:.5f} kg/s at the end | pyBADA {:.2f} kt, {:.5f} kg/s (average)\n",
             units::mps_to_kt(last_cruise->vtas), last_cruise->fuel_flow_kgps, v_ref_kt, ff_ref);
  CHECK(units::mps_to_kt(last_cruise->vtas) == Approx(v_ref_kt).epsilon(0.001));
  CHECK(last_cruise->fuel_flow_kgps == Approx(ff_ref).epsilon(0.01));
  compare("descent", p.descent, ref.at("descent"), 0.10, 0.10, 0.15);
}

// The piston burns constant flows (3.9.2): C_f1 in climb (eq. 3.9-6), C_f1·C_fcr in cruise
// (eq. 3.9-8), C_f3 in descent (eq. 3.9-7) — so each phase's fuel is its time times the OPF
// coefficient, to rounding. At m_ref it cannot reach FL100: EUROCONTROL's GA____.PTF gives a
// nominal-mass climb rate of 324 fpm at FL80 and 261 fpm at FL100, so the residual 300 fpm of 3.5 is
// crossed between FL80 and FL100 and the climb must level off there and say so.
TEST_CASE("GA mission: constant piston fuel flows and the ceiling from the PTF", "[trajectory][regression]") {
  const Database db = Database::open(badatp::test::demo_dir());
  const AircraftModel ac = db.load("GA");
  const auto p = mission(db, "GA", 100, 100);
  const Opf& o = ac.opf;
  fmt::print("GA FL100 intent: levelled at FL{:.1f}; climb {:.1f} s {:.3f} kg, cruise {:.1f} s {:.3f} kg, descent "
             "{:.1f} s {:.3f} kg\n",
             units::m_to_ft(p.cruise_h_m) / 100, p.climb.time_s, p.climb.fuel_kg, p.cruise.time_s, p.cruise.fuel_kg,
             p.descent.time_s, p.descent.fuel_kg);
  CHECK(p.ceiling_limited);
  CHECK(p.note.find("levelled off") != std::string::npos);
  CHECK(p.cruise_h_m > units::fl_to_m(80));
  CHECK(p.cruise_h_m < units::fl_to_m(100));
  CHECK(p.climb.fuel_kg == Approx(o.cf1 / 60.0 * p.climb.time_s).epsilon(1e-9));
  CHECK(p.cruise.fuel_kg == Approx(o.cf1 * o.cfcr / 60.0 * p.cruise.time_s).epsilon(1e-9));
  CHECK(p.descent.fuel_kg == Approx(o.cf3 / 60.0 * p.descent.time_s).epsilon(1e-9));
}
