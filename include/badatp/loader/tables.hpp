// badatp loader: PTF (BADA 3.7 section 6.6) and PTD (6.7) readers and a cell-by-cell comparison.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "badatp/loader/error.hpp"

namespace badatp {

/// One speed line of a PTF/PTD header: "climb - 250/290 0.74 low - 41784".
struct TableSpeedLine {
  double v1_kt = 0, v2_kt = 0, mach = 0;
  double mass_kg = 0;
};

/// The header block of a PTF (and of the manual's PTD; EUROCONTROL's demo PTD files have none).
struct TableFileHeader {
  bool present = false;
  std::string title;                 ///< "BADA PERFORMANCE FILE"
  std::string date;                  ///< creation date, e.g. "Nov 17 2020"
  std::string actype;                ///< "J2M___"
  std::string opf_date, apf_date;    ///< source OPF/APF modification dates
  TableSpeedLine climb, cruise, descent;  ///< mass_kg: low, nominal, high respectively
  std::string temperature;           ///< "ISA", "ISA+10", ...
  double max_alt_ft = 0;
};

/// One cell: the number and the text as printed. Blank cells (PTF cruise below FL30) have blank == true.
struct TableCell {
  double value = 0;
  std::string text;
  int col_begin = 0, col_end = 0;  ///< 1-based, inclusive
  bool blank = true;
};

/// One table line: flight level and its cells (one per column of the section, FL excluded).
struct TableLine {
  int fl = 0;
  int line = 0;
  std::vector<TableCell> cells;
};

/// A section: PTF "CRUISE", "CLIMB", "DESCENT"; PTD "Low mass CLIMBS", ..., "Medium mass DESCENTS".
struct TableSection {
  std::string name;
  std::vector<std::string> columns;  ///< PTF: "TAS", "fuel_lo", ...; PTD: "T[K]", "p[Pa]", ... (as printed)
  std::vector<TableLine> rows;
  const TableLine* row(int fl) const;
  int column(const std::string& name) const;  ///< index or -1 (name compared as in tolerance keys)
};

/// A parsed PTF or PTD file.
struct TableFile {
  enum class Kind { PTF, PTD } kind = Kind::PTF;
  std::string file;
  TableFileHeader header;
  std::vector<TableSection> sections;
  const TableSection* section(const std::string& name) const;  ///< case-insensitive
};

TableFile parse_ptf(const std::string& text, const std::string& file);
TableFile parse_ptd(const std::string& text, const std::string& file);
/// Read a PTF or PTD, telling them apart by content (PTD section titles) or extension.
TableFile load_table(const std::filesystem::path& path);

/// Tolerances for compare_tables: absolute, per column. Keys are "COLUMN" (any section) or
/// "SECTION.COLUMN"; names compare case-insensitively with a unit suffix "[...]" ignored, so
/// "TAS", "tas" and "TAS[kt]" are the same key. Columns without a key use `default_tol`.
struct Tolerances {
  std::map<std::string, double> by_column;
  double default_tol = 0;
  double for_column(const std::string& section, const std::string& column) const;
};
/// Add a "COL=VAL" (or "SECTION.COL=VAL") specification, as given to "ptf-diff --tol"; LoadError if malformed.
void add_tolerance(Tolerances& t, const std::string& spec);

/// One differing cell (or a row/section present on one side only).
struct CellDiff {
  enum class Kind { Value, OnlyInA, OnlyInB } kind = Kind::Value;
  std::string section;
  int fl = 0;
  std::string column;     ///< "(row)" / "(section)" when a whole row/section is missing
  double a = 0, b = 0;    ///< NaN for a blank or missing cell
  std::string text_a, text_b;
  int line_a = 0, line_b = 0;
};

/// Cells that differ by more than the tolerance (or blank on one side only), in the order of `a`,
/// then rows/sections only in `b`. Header fields are not compared.
std::vector<CellDiff> compare_tables(const TableFile& a, const TableFile& b, const Tolerances& tolerances = {});

}  // namespace badatp
