// Regression against EUROCONTROL's own tables: the PTF and PTD of the six demo models must be
// reproduced cell for cell: they are the only reference output of EUROCONTROL's own generator for
// BADA 3.7 data. Any differing cell is printed.
#include <fmt/format.h>

#include <cmath>

#include "badatp/badatp.hpp"
#include "badatp/loader.hpp"
#include "badatp/loader/table_writer.hpp"
#include "support/demo.hpp"

using namespace badatp;
using badatp::test::compare_table_text;

namespace {

AircraftModel load_demo(const std::string& stem) {
  const auto d = badatp::test::demo_dir();
  return AircraftModel{load_opf(d / (stem + ".OPF")), load_apf(d / (stem + ".APF"))};
}

/// The creation date printed at the end of the first line of a reference PTF ("Mon DD YYYY").
std::string ptf_date(const std::string& ptf) {
  const std::string first = ptf.substr(0, ptf.find('\n'));
  return first.substr(first.size() - 11);
}

void report(const std::string& what, const badatp::test::TableComparison& c) {
  for (const auto& d : c.cells_differing)
    UNSCOPED_INFO(fmt::format("{} line {} FL {} column {}: generated '{}', reference '{}'", what, d.line, d.fl,
                              d.column, d.generated, d.reference));
  for (int l : c.other_lines_differing) UNSCOPED_INFO(fmt::format("{}: layout line {} differs", what, l));
}

}  // namespace

TEST_CASE("demo PTF files are reproduced cell for cell", "[tables][demo]") {
  int cells = 0, differing = 0;
  for (const auto& stem : badatp::test::demo_models()) {
    const auto ac = load_demo(stem);
    const std::string ref = read_file(badatp::test::demo_dir() / (stem + ".PTF"));
    const auto table = performance_table(ac, Globals{});
    const std::string gen = format_ptf(ac, table, TableHeader{ptf_date(ref)});
    const auto c = compare_table_text(gen, ref, badatp::test::is_ptf_row);
    report(stem + ".PTF", c);
    cells += c.cells;
    differing += static_cast<int>(c.cells_differing.size());
    CHECK(c.same_line_count);
    CHECK(c.other_lines_differing.empty());
    CHECK(c.cells_differing.empty());
    CHECK(gen == ref);  // byte for byte, including header and layout
  }
  fmt::print("demo PTF: {} cells compared, {} differ\n", cells, differing);
  CHECK(cells == 1500);
}

TEST_CASE("demo PTD files are reproduced cell for cell", "[tables][demo]") {
  int cells = 0, differing = 0;
  for (const auto& stem : badatp::test::demo_models()) {
    const auto ac = load_demo(stem);
    const std::string ref = read_file(badatp::test::demo_dir() / (stem + ".PTD"));
    const std::string gen = format_ptd(ac, performance_table(ac, Globals{}));
    const auto c = compare_table_text(gen, ref, badatp::test::is_ptd_row);
    report(stem + ".PTD", c);
    cells += c.cells;
    differing += static_cast<int>(c.cells_differing.size());
    CHECK(c.same_line_count);
    CHECK(c.other_lines_differing.empty());
    CHECK(c.cells_differing.empty());
    CHECK(gen == ref);
  }
  fmt::print("demo PTD: {} cells compared, {} differ\n", cells, differing);
  CHECK(cells == 8100);
}

// The one fragile cell of the demo files (every other cell is at least 2.4e-9 relative from a
// rounding boundary): J2M FL0 climb TAS at nominal mass is
// an exact decimal tie, CAS = TAS = 1.3·125 + 5 = 167.5 kt at MSL, printed 168. In double the
// computed TAS lands within a few ulps of 167.5; the printer snaps to 12 significant digits before
// rounding half away from zero, so it prints 168 whichever side it landed.
TEST_CASE("j2m_fl0_climb_tas_exact_tie", "[tables][demo]") {
  const auto ac = load_demo("J2M___");
  const auto p = point_performance(ac, Globals{}, Phase::Climb, 0.0, 58000.0);
  const double tas_kt = units::mps_to_kt(p.vtas);
  fmt::print("J2M FL0 climb TAS unrounded: {:.17g} kt\n", tas_kt);
  CHECK(std::fabs(tas_kt - 167.5) < 1e-9);
  CHECK(round_for_print(tas_kt, 0) == 168.0);
  // Both sides of the tie print the same.
  CHECK(round_for_print(std::nextafter(167.5, 0.0), 0) == 168.0);
  CHECK(round_for_print(std::nextafter(167.5, 1000.0), 0) == 168.0);
  // Negative values round away from zero (PTD prints signed ROC and TDC).
  CHECK(round_for_print(-15.5, 0) == -16.0);
  CHECK(round_for_print(2.45, 1) == 2.5);
}

// The demo files print cruise fuel from thrust = drag even where drag exceeds the max cruise thrust
// of eq. 3.7-8 (J2M at FL370, high mass): the table is point performance, the cap binds in the
// trajectory predictor. The point result flags it.
TEST_CASE("ptf_cruise_fuel_is_not_capped_by_max_cruise_thrust", "[tables][demo]") {
  const auto ac = load_demo("J2M___");
  const auto p = point_performance(ac, Globals{}, Phase::Cruise, units::fl_to_m(370), 68000.0);
  CHECK(p.thrust_limited);
  CHECK(p.thrust_N == p.drag_N);
  CHECK(p.drag_N > p.max_cruise_thrust_N);
  // The printed 48.7 kg/min (J2M___.PTF, FL370, cruise fuel hi) follows from T = D.
  CHECK(round_for_print(p.fuel_kgps * 60.0, 1) == 48.7);
}
