// Test support: EUROCONTROL's demo PTD and PTF files read as printed cells (strings), and the
// comparison of a computed value with a printed cell at the cell's own number of decimals. The
// expected values of the tests that use this come from these files, never from badatp.
#pragma once

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>
#include <fmt/format.h>

#include "badatp/loader.hpp"
#include "demo.hpp"

namespace badatp::test {

/// One section of a PTD ("Low mass CLIMBS", …, "Medium mass DESCENTS"): its 16-cell rows as printed.
/// Columns: 0 FL, 1 T[K], 2 p[Pa], 3 rho, 4 a[m/s], 5 TAS[kt], 6 CAS[kt], 7 M, 8 mass[kg], 9 Thrust[N],
/// 10 Drag[N], 11 Fuel[kg/min], 12 ESF, 13 ROC (climb, signed) or ROD (descent, positive) [fpm],
/// 14 TDC[N], 15 PWC (climb) or gammaTAS [deg] (descent).
struct PtdSection {
  std::string title;  ///< e.g. "Low mass CLIMBS"
  bool climb = true;  ///< false: the descent section
  std::vector<std::vector<std::string>> rows;
};

namespace ptd {
enum Column { FL, T, P, RHO, A, TAS, CAS, M, MASS, THRUST, DRAG, FUEL, ESF, ROCD, TDC, LAST };
inline const char* const kNames[] = {"FL", "T[K]", "p[Pa]", "rho", "a[m/s]", "TAS[kt]", "CAS[kt]", "M", "mass[kg]",
                                     "Thrust[N]", "Drag[N]", "Fuel[kgm]", "ESF", "ROC/ROD[fpm]", "TDC[N]",
                                     "PWC/gamma"};
}  // namespace ptd

/// The four sections of a demo model's PTD (three climbs, one descent), in file order.
inline std::vector<PtdSection> read_demo_ptd(const std::string& stem) {
  const auto lines = lines_of(read_file(demo_dir() / (stem + ".PTD")));
  std::vector<PtdSection> out;
  for (const auto& l : lines) {
    if (l.find("CLIMBS") != std::string::npos || l.find("DESCENTS") != std::string::npos) {
      out.push_back(PtdSection{l, l.find("CLIMBS") != std::string::npos, {}});
    } else if (is_ptd_row(l)) {
      REQUIRE(!out.empty());
      out.back().rows.push_back(tokens_of(l));
    }
  }
  REQUIRE(out.size() == 4);
  return out;
}

/// One data row of a PTF: the FL and its three blocks' cells as printed (cruise: TAS, fuel lo/nom/hi,
/// empty below FL30; climb: TAS, ROCD lo/nom/hi, fuel nom; descent: TAS, ROD nom, fuel nom).
struct PtfRow {
  int fl = 0;
  std::vector<std::string> cruise, climb, descent;
};

inline std::vector<PtfRow> read_demo_ptf(const std::string& stem) {
  std::vector<PtfRow> out;
  for (const auto& l : lines_of(read_file(demo_dir() / (stem + ".PTF")))) {
    if (!is_ptf_row(l)) continue;
    std::vector<std::string> part;
    std::string cur;
    for (char c : l + "|") {
      if (c == '|') part.push_back(cur), cur.clear();
      else cur += c;
    }
    REQUIRE(part.size() >= 4);
    PtfRow r;
    r.fl = std::stoi(part[0]);
    r.cruise = tokens_of(part[1]);
    r.climb = tokens_of(part[2]);
    r.descent = tokens_of(part[3]);
    REQUIRE((r.cruise.empty() || r.cruise.size() == 4));
    REQUIRE(r.climb.size() == 5);
    REQUIRE(r.descent.size() == 3);
    out.push_back(r);
  }
  REQUIRE(!out.empty());
  return out;
}

/// Number of decimals printed in a cell ("0.97" → 2, "138990" → 0).
inline int decimals_of(const std::string& cell) {
  const auto dot = cell.find('.');
  return dot == std::string::npos ? 0 : static_cast<int>(cell.size() - dot - 1);
}

/// Whether x prints as `cell` at the cell's decimals: |x − cell| ≤ half a unit of the last printed
/// digit (plus 1e-9 of that half unit, so that an exact decimal tie such as the J2M FL0 climb TAS of
/// 167.5 kt, printed 168, is accepted on either side). False for a non-finite x.
inline bool prints_as(double x, const std::string& cell) {
  const double half = 0.5 * std::pow(10.0, -decimals_of(cell));
  return std::isfinite(x) && std::fabs(x - std::stod(cell)) <= half * (1.0 + 1e-9);
}

/// One cell compared: counts it, and when it differs records it for the failure message.
struct CellCheck {
  int compared = 0;
  std::vector<std::string> differing;
  void operator()(const std::string& where, const char* column, double x, const std::string& cell) {
    ++compared;
    if (!prints_as(x, cell))
      differing.push_back(fmt::format("{} {}: computed {:.10g}, printed {}", where, column, x, cell));
  }
  /// Print every differing cell (up to 60) and fail if there is one.
  void report(const std::string& what) const {
    std::string msg = fmt::format("{}: {} cells compared, {} differ", what, compared, differing.size());
    for (std::size_t i = 0; i < differing.size() && i < 60; ++i) msg += "\n  " + differing[i];
    INFO(msg);
    CHECK(compared > 0);
    CHECK(differing.empty());
  }
};

/// m/s → ft/min as EUROCONTROL's generator converts ROCD: the factor 196.85 (60/0.3048 = 196.8504
/// moves the BZJT FL5 descent ROD of the PTF and PTD across a rounding boundary).
inline constexpr double kFpmPerMps = 196.85;

}  // namespace badatp::test
