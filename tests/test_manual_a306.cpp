// The manual's A306 PTF (BADA 3.7 section 6.6) against the table engine on the A306 files of data/
// (the manual's own OPF/APF of section 6.4/6.5, the only published table for them). The manual's table was printed on Apr 23 2002 by a generator older
// than the 3.7 rules, so it is compared cell by cell with the known differences documented below;
// the test prints the full table of differences every time it runs.
#include <catch2/catch.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "badatp/badatp.hpp"
#include "badatp/loader.hpp"
#include "badatp/loader/table_writer.hpp"

using namespace badatp;

namespace {

const char* const kColumns[] = {"FL",      "cruise TAS", "cruise fuel lo", "cruise fuel nom", "cruise fuel hi",
                                "climb TAS", "ROCD lo",  "ROCD nom",       "ROCD hi",         "climb fuel",
                                "descent TAS", "ROD",    "descent fuel"};

struct Row {
  int fl;
  std::array<double, 12> v;  // NaN where the manual prints nothing
};

std::vector<Row> read_manual_table() {
  std::ifstream in(std::string(BADATP_TEST_DIR) + "/reference/manual_a306_ptf.txt");
  REQUIRE(in.good());
  std::vector<Row> rows;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ss(line);
    Row r{};
    ss >> r.fl;
    for (auto& x : r.v) {
      std::string t;
      ss >> t;
      x = t == "-" ? std::nan("") : std::stod(t);
    }
    REQUIRE(ss);
    rows.push_back(r);
  }
  return rows;
}

// Tolerances, from the printed digits of the 2002 table:
// - ROCD: the 2002 generator printed climb and descent rates rounded to 10 fpm; descent ROD is compared
//   after rounding ours to 10 fpm (exact), climb ROCD within 100 fpm (the 2002 climb model differs
//   by 10-90 fpm, notably g = 9.81).
// - cruise fuel: one unit of the printed last digit (0.1 kg/min): the 2002 generator used g = 9.81,
//   which raises lift-induced drag by about 0.07 %, enough to move some cells across a rounding boundary.
constexpr double kClimbRocdTolFpm = 100.0;
constexpr double kCruiseFuelTol = 0.1 + 1e-9;

// Cells known to differ, with the reason (the 2002 generator's conventions). Keyed by (FL, column).
const std::map<std::pair<int, int>, const char*>& documented() {
  static const std::map<std::pair<int, int>, const char*> d{
      {{140, 1}, "cruise TAS: 2002 generator put FL140 in the band below 14,000 ft"},
      {{140, 2}, "cruise fuel lo: FL140 band (speed 250 vs 310 kt)"},
      {{140, 3}, "cruise fuel nom: FL140 band"},
      {{140, 4}, "cruise fuel hi: FL140 band"},
      {{100, 5}, "climb TAS: 2002 generator put FL100 in the band below 10,000 ft"},
      {{100, 6}, "ROCD lo: FL100 band"},
      {{100, 7}, "ROCD nom: FL100 band"},
      {{100, 8}, "ROCD hi: FL100 band"},
      {{100, 9}, "climb fuel: FL100 band"},
      {{60, 10}, "descent TAS: 2002 generator put FL60 in the band below 6,000 ft"},
      {{60, 11}, "ROD: FL60 band"},
      {{100, 10}, "descent TAS: FL100 band"},
      {{100, 11}, "ROD: FL100 band"},
      {{80, 11}, "ROD: 2002 generator used the high-altitude descent thrust at exactly h_des = 8,000 ft"},
      // Low-mass climb above the reduced-power cut-off (0.8 h_max/act = 32,800 ft at 104,400 kg, eq. 3.5-1
      // and 3.8): the 2002 table is 109-194 fpm lower than the 3.7 rules give, with a ratio that drifts
      // from 0.91 (FL330) to 0.97 (FL410); no single convention we tried (reduced power with C_red,
      // h_max from the OPF, m_min speeds) explains it. Cause not identified; recorded, not tuned.
      {{330, 6}, "ROCD lo above the 0.8 h_max/act cut-off: cause not identified (2002 generator)"},
      {{350, 6}, "ROCD lo above the 0.8 h_max/act cut-off: cause not identified (2002 generator)"},
      {{370, 6}, "ROCD lo above the 0.8 h_max/act cut-off: cause not identified (2002 generator)"},
  };
  return d;
}

}  // namespace

TEST_CASE("manual_a306_ptf_2002_table_cell_by_cell", "[tables][manual]") {
  const std::string dir = BADATP_DATA_DIR;
  const AircraftModel ac{load_opf(dir + "/A306__.OPF"), load_apf(dir + "/A306__.APF")};
  const Globals gl;
  const auto table = performance_table(ac, gl);
  const auto manual = read_manual_table();
  REQUIRE(manual.size() == table.rows.size());

  std::set<std::pair<int, int>> outside;
  std::string report = "FL   column            generated   manual   note\n";
  int compared = 0;
  for (std::size_t i = 0; i < manual.size(); ++i) {
    const auto& m = manual[i];
    const auto& r = table.rows[i];
    REQUIRE(m.fl == r.fl);
    const double h = units::fl_to_m(r.fl);
    std::array<double, 12> g{};
    g.fill(std::nan(""));
    if (r.has_cruise) {
      g[0] = round_for_print(units::mps_to_kt(r.cruise[1].vtas), 0);
      for (int k = 0; k < 3; ++k) {
        // The 2002 table capped cruise thrust at (T_cruise)_MAX of eq. 3.7-8; the demo files of the 3.7
        // generator do not (see test ptf_cruise_fuel_is_not_capped_by_max_cruise_thrust).
        const auto& c = r.cruise[k];
        const double t = std::min(c.drag_N, c.max_cruise_thrust_N);
        g[1 + k] = round_for_print(cruise_fuel_flow(ac.opf, t, c.vtas) * 60.0, 1);
      }
    }
    g[4] = round_for_print(units::mps_to_kt(r.climb[1].vtas), 0);
    // The 2002 generator flew the low-mass climb at the speeds of m_min (the mass-corrected stall
    // speeds below FL60); the 3.7 demo files use the low mass itself.
    const auto low_speed = climb_speed(ac, gl, h, ac.opf.m_min_t * units::tonne, {});
    const auto low = point_at_speed(ac, gl, Phase::Climb, h, table.mass_kg[0], low_speed, {});
    g[5] = std::max(0.0, units::mps_to_fpm(low.rocd_mps));
    g[6] = std::max(0.0, units::mps_to_fpm(r.climb[1].rocd_mps));
    g[7] = std::max(0.0, units::mps_to_fpm(r.climb[2].rocd_mps));
    g[8] = round_for_print(r.climb[1].fuel_kgps * 60.0, 1);
    g[9] = round_for_print(units::mps_to_kt(r.descent.vtas), 0);
    g[10] = round_for_print(-units::mps_to_fpm(r.descent.rocd_mps) / 10.0, 0) * 10.0;
    g[11] = round_for_print(r.descent.fuel_kgps * 60.0, 1);

    for (int k = 0; k < 12; ++k) {
      if (std::isnan(m.v[k])) {
        CHECK(std::isnan(g[k]));
        continue;
      }
      REQUIRE(std::isfinite(g[k]));
      ++compared;
      double tol = 0.0;
      if (k >= 5 && k <= 7) tol = kClimbRocdTolFpm;
      if (k >= 1 && k <= 3) tol = kCruiseFuelTol;
      const bool differs = std::fabs(g[k] - m.v[k]) > tol;
      const bool exact = g[k] == m.v[k];
      const auto key = std::make_pair(r.fl, k + 1);
      if (differs) outside.insert(key);
      if (!exact) {
        const auto it = documented().find(key);
        report += fmt::format("{:3}  {:16} {:9.1f} {:9.1f}   {}\n", r.fl, kColumns[k + 1], g[k], m.v[k],
                              differs ? (it != documented().end() ? it->second : "UNDOCUMENTED DIFFERENCE")
                                      : "within tolerance");
      }
    }
  }
  fmt::print("A306 manual PTF (2002) vs badatp: {} cells compared, {} outside tolerance "
             "(all documented: {})\n{}",
             compared, outside.size(), outside.size() == documented().size() ? "yes" : "no", report);
  std::set<std::pair<int, int>> expected;
  for (const auto& [k, v] : documented()) expected.insert(k);
  CHECK(outside == expected);
}
