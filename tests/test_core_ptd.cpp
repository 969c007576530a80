// Core unit tests, part 4: the manual's A306 low-mass climb PTD listing (BADA 3.7 section 6.7,
// tests/reference/manual_a306_ptd_lowmass.txt) against the core on the manual's A306 OPF/APF.
//
// Compared: T, p, ρ, a, TAS, CAS, Mach, mass, ESF and C_pow,red — they do not depend on the OPF
// revision the PTD was made from. Each value is rounded to the printed number of decimals and must
// equal the printed text exactly (tolerance: zero at the printed digit, i.e. the computed value is
// within half a unit of the last printed digit and on the same side of every rounding boundary).
// Thrust, drag, fuel, ROC and TDC are not compared (later OPF).
#include <catch2/catch.hpp>
#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "badatp/badatp.hpp"
#include "test_core_oracle.hpp"

using namespace badatp;

namespace {

struct PtdRow {
  std::vector<std::string> cells;  // 16 printed fields
};

std::vector<PtdRow> read_reference() {
  std::ifstream in(std::string(BADATP_TEST_DIR) + "/reference/manual_a306_ptd_lowmass.txt");
  REQUIRE(in.good());
  std::vector<PtdRow> rows;
  bool header_seen = false;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    if (!header_seen) {
      REQUIRE(line.rfind("FL[-] T[K] p[Pa]", 0) == 0);
      header_seen = true;
      continue;
    }
    std::istringstream ss(line);
    PtdRow r;
    for (std::string t; ss >> t;) r.cells.push_back(t);
    REQUIRE(r.cells.size() == 16);
    rows.push_back(r);
  }
  return rows;
}

}  // namespace

TEST_CASE("manual PTD (6.7): A306 low-mass climb, atmosphere/speed/mass/ESF/PWC columns match as printed", "[core][ptd]") {
  const auto rows = read_reference();
  REQUIRE(rows.size() == 26);
  const auto ac = oracle::a306();
  const Globals gl;
  const Environment isa;
  const double m_low = table_masses(ac.opf, TableOptions{})[0];
  // Column index in the listing, caption and printed decimals.
  struct Col {
    int idx;
    const char* name;
    int decimals;
  };
  const Col cols[] = {{1, "T[K]", 0},     {2, "p[Pa]", 0},  {3, "rho[kg/m3]", 3}, {4, "a[m/s]", 0},
                      {5, "TAS[kt]", 2},  {6, "CAS[kt]", 2}, {7, "M[-]", 2},       {8, "mass[kg]", 0},
                      {12, "ESF[-]", 2},  {15, "PWC[-]", 2}};
  int compared = 0, mismatches = 0;
  for (const auto& r : rows) {
    const int fl = std::stoi(r.cells[0]);
    const auto p = point_performance(ac, gl, Phase::Climb, units::fl_to_m(fl), m_low, isa);
    const double values[16] = {double(fl), p.air.T, p.air.p, p.air.rho, p.air.a, units::mps_to_kt(p.vtas),
                               units::mps_to_kt(p.vcas), p.mach, p.mass_kg, 0, 0, 0, p.esf, 0, 0, p.cpow_red};
    for (const Col& c : cols) {
      const double x = values[c.idx];
      const std::string computed = oracle::printed(x, c.decimals);
      const std::string& printed = r.cells[static_cast<std::size_t>(c.idx)];
      ++compared;
      INFO(fmt::format("FL{} column {}: computed {} ({:.10g}), printed {}", fl, c.name, computed, x, printed));
      CHECK(std::isfinite(x));
      CHECK(computed == printed);
      if (computed != printed) ++mismatches;
    }
  }
  CHECK(compared == 26 * 10);
  CHECK(mismatches == 0);
}

TEST_CASE("manual PTD (6.7): the listing's speed laws — CAS bands below FL310, M0.79 from FL310", "[core][ptd]") {
  // Independent of the printed digits: rows up to FL290 fly a constant CAS, from FL310 the Mach
  // 0.79 exactly; PWC drops to 1 from FL330 (0.8·41000 ft = 32800 ft); ESF 1 from FL370 (tropopause).
  const auto ac = oracle::a306();
  const Globals gl;
  for (const auto& r : read_reference()) {
    const int fl = std::stoi(r.cells[0]);
    INFO("FL" << fl);
    const auto p = point_performance(ac, gl, Phase::Climb, units::fl_to_m(fl), 104400.0, Environment{});
    CHECK(p.constant_mach == (fl >= 310));
    if (fl >= 310) CHECK(p.mach == 0.79);
    CHECK((p.cpow_red == 1.0) == (fl >= 330));
    CHECK((p.esf == 1.0) == (fl >= 370));
    CHECK(p.config == (fl < 4 ? Configuration::TO : fl < 20 ? Configuration::IC : Configuration::CR));
  }
}
