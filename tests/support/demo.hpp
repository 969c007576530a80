// Test support: locate EUROCONTROL's demo dataset (fetched by the fetch_demo_data fixture) and
// compare two table texts cell by cell.
#pragma once

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "badatp/loader.hpp"

namespace badatp::test {

/// Two doubles with the same bits (a NaN equal only to a NaN of the same bits).
inline bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

/// Built with AddressSanitizer (GCC's macro, or clang's feature test): the sanitizer run checks
/// memory and undefined behaviour, so its tests may fly fewer or shorter flights than the main run,
/// which keeps the full sizes.
#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kSanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
inline constexpr bool kSanitized = true;
#else
inline constexpr bool kSanitized = false;
#endif
#else
inline constexpr bool kSanitized = false;
#endif

/// The six models of the demo dataset.
inline const std::vector<std::string>& demo_models() {
  static const std::vector<std::string> m{"GA____", "TP2M__", "J2H___", "J2M___", "J4H___", "BZJT__"};
  return m;
}

/// Directory of the demo dataset (env BADATP_DEMO_DIR, set by ctest).
inline std::filesystem::path demo_dir();

/// The database of data/ (the manual's A306), opened once.
inline const Database& data_db() {
  static const Database db = Database::open(BADATP_DATA_DIR);
  return db;
}
/// The manual's A306 of data/, loaded once.
inline const AircraftModel& a306() {
  static const AircraftModel ac = data_db().load("A306__");
  return ac;
}
/// The BADA.GPF of data/.
inline const Globals& data_globals() { return data_db().globals(); }

/// A model with its name and the globals of its directory.
struct Model {
  std::string name;
  AircraftModel ac;
  Globals gl;
};

/// Every demo model and the manual's A306 of data/ (with their directories' BADA.GPF).
inline std::vector<Model> demo_and_a306_models() {
  std::vector<Model> out;
  const Database demo = Database::open(demo_dir());
  for (const auto& stem : demo_models()) out.push_back(Model{stem, demo.load(stem), demo.globals()});
  const Database data = Database::open(BADATP_DATA_DIR);
  out.push_back(Model{"A306__", data.load("A306__"), data.globals()});
  return out;
}

/// Directory of the demo dataset (env BADATP_DEMO_DIR, set by ctest).
inline std::filesystem::path demo_dir() {
  const char* d = std::getenv("BADATP_DEMO_DIR");
  REQUIRE(d != nullptr);
  const std::filesystem::path p(d);
  REQUIRE(std::filesystem::is_regular_file(p / "J2M___.OPF"));
  return p;
}

inline std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

inline std::vector<std::string> tokens_of(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : line) {
    if (c == ' ' || c == '|' || c == '\t') {
      if (!cur.empty()) out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  if (!cur.empty()) out.push_back(cur);
  return out;
}

/// One differing cell of a table.
struct CellDiff {
  int line;            ///< 1-based line in the reference
  std::string fl;      ///< first token of the row (flight level)
  int column;          ///< 1-based column (FL is column 1)
  std::string generated, reference;
};

/// Result of comparing a generated table text with a reference text.
struct TableComparison {
  int cells = 0;                     ///< numeric cells compared (FL column excluded)
  std::vector<CellDiff> cells_differing;
  std::vector<int> other_lines_differing;  ///< header / layout lines that differ (1-based)
  bool same_line_count = true;
};

/// Compare line by line; rows (lines whose first token is an integer FL followed by data) are
/// compared token by token, other lines byte for byte.
inline TableComparison compare_table_text(const std::string& generated, const std::string& reference,
                                          bool (*is_row)(const std::string&)) {
  TableComparison r;
  const auto g = lines_of(generated), f = lines_of(reference);
  r.same_line_count = g.size() == f.size();
  for (std::size_t i = 0; i < f.size(); ++i) {
    const std::string gl = i < g.size() ? g[i] : std::string();
    if (is_row(f[i])) {
      const auto gt = tokens_of(gl), ft = tokens_of(f[i]);
      for (std::size_t c = 1; c < ft.size(); ++c) {
        ++r.cells;
        const std::string gv = c < gt.size() ? gt[c] : "<missing>";
        if (gv != ft[c] || (c == 1 && gt.empty()) || (!gt.empty() && gt[0] != ft[0]))
          r.cells_differing.push_back(CellDiff{static_cast<int>(i + 1), ft[0], static_cast<int>(c + 1), gv, ft[c]});
      }
      if (gt.size() != ft.size() || gl != f[i]) {
        if (gt.size() != ft.size()) r.other_lines_differing.push_back(static_cast<int>(i + 1));
        else if (gl != f[i] && r.cells_differing.empty()) r.other_lines_differing.push_back(static_cast<int>(i + 1));
      }
    } else if (gl != f[i]) {
      r.other_lines_differing.push_back(static_cast<int>(i + 1));
    }
  }
  return r;
}

inline bool is_ptf_row(const std::string& l) {
  const auto t = tokens_of(l);
  return t.size() > 1 && l.size() > 4 && l[4] == '|' && l.find_first_not_of(" 0123456789") == 4 &&
         t[0].find_first_not_of("0123456789") == std::string::npos;
}
inline bool is_ptd_row(const std::string& l) {
  const auto t = tokens_of(l);
  return t.size() == 16 && t[0].find_first_not_of("0123456789") == std::string::npos;
}

}  // namespace badatp::test
