/// @file
/// @brief badatp loader: PTF (BADA 3.7 section 6.6) and PTD (6.7) readers and a cell-by-cell comparison.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "badatp/loader/error.hpp"

namespace badatp {

/// One speed line of a PTF/PTD header: "climb - 250/290 0.74 low - 41784".
struct TableSpeedLine {
  /// @var v1_kt
  /// V1 [kt CAS].
  /// @var v2_kt
  /// V2 [kt CAS].
  /// @var mach
  /// Mach number [-].
  double v1_kt = 0, v2_kt = 0, mach = 0;
  double mass_kg = 0;  ///< the line's mass [kg]
};

/// The header block of a PTF (and of the manual's PTD; EUROCONTROL's demo PTD files have none).
struct TableFileHeader {
  bool present = false;              ///< whether the file has a header block
  std::string title;                 ///< "BADA PERFORMANCE FILE"
  std::string date;                  ///< creation date, e.g. "Nov 17 2020"
  std::string actype;                ///< "J2M___"
  /// @var opf_date
  /// Modification date of the source OPF.
  /// @var apf_date
  /// Modification date of the source APF.
  std::string opf_date, apf_date;    // source OPF/APF modification dates
  /// @var climb
  /// The climb speed line (its mass_kg: the low mass).
  /// @var cruise
  /// The cruise speed line (its mass_kg: the nominal mass).
  /// @var descent
  /// The descent speed line (its mass_kg: the high mass).
  TableSpeedLine climb, cruise, descent;  // mass_kg: low, nominal, high respectively
  std::string temperature;           ///< "ISA", "ISA+10", ...
  double max_alt_ft = 0;             ///< the header's maximum altitude [ft]
};

/// One cell: the number and the text as printed. Blank cells (PTF cruise below FL30) have blank == true.
struct TableCell {
  double value = 0;  ///< the number (0 when blank)
  std::string text;  ///< the text as printed
  /// @var col_begin
  /// First column of the cell, 1-based, inclusive.
  /// @var col_end
  /// Last column of the cell, 1-based, inclusive.
  int col_begin = 0, col_end = 0;  // 1-based, inclusive
  bool blank = true;  ///< true for a blank cell
};

/// One table line: flight level and its cells (one per column of the section, FL excluded).
struct TableLine {
  int fl = 0;                    ///< flight level [100 ft]
  int line = 0;                  ///< line number in the file, 1-based
  std::vector<TableCell> cells;  ///< one per column of the section
};

/// A section: PTF "CRUISE", "CLIMB", "DESCENT"; PTD "Low mass CLIMBS", ..., "Medium mass DESCENTS".
struct TableSection {
  std::string name;  ///< the section's title
  std::vector<std::string> columns;  ///< PTF: "TAS", "fuel_lo", ...; PTD: "T[K]", "p[Pa]", ... (as printed)
  std::vector<TableLine> rows;  ///< in file order
  /// The row of a flight level.
  /// @param fl flight level [100 ft]
  /// @return the row, or nullptr when the section has none
  const TableLine* row(int fl) const;
  /// The index of a column.
  /// @param name column name, compared as in tolerance keys (case-insensitive, unit suffix ignored)
  /// @return the index into `columns` and TableLine::cells, or -1
  int column(const std::string& name) const;
};

/// A parsed PTF or PTD file.
struct TableFile {
  /// Which kind of file.
  enum class Kind { PTF, PTD } kind = Kind::PTF;
  /// @var Kind::PTF
  /// A Performance Table File (6.6).
  /// @var Kind::PTD
  /// A Performance Table Data file (6.7).
  /// @var kind
  /// Which kind of file this is.
  std::string file;                    ///< name used in errors
  TableFileHeader header;              ///< the header block (PTF; present == false in demo PTDs)
  std::vector<TableSection> sections;  ///< in file order
  /// The section of a name (case-insensitive).
  /// @param name e.g. "CLIMB" or "Low mass CLIMBS"
  /// @return the section, or nullptr when the file has none of that name
  const TableSection* section(const std::string& name) const;
};

/// Parse a PTF (6.6): the header block and the table's CRUISE, CLIMB and DESCENT sections.
/// @param text the file's contents
/// @param file the name used in errors
/// @return the header and the sections with their cells
/// @throws LoadError for an empty file, a malformed line or cell, a repeated flight level or a
///         missing rule line
TableFile parse_ptf(const std::string& text, const std::string& file);
/// Parse a PTD (6.7): the sections "Low mass CLIMBS" … "Medium mass DESCENTS" and their columns.
/// @param text the file's contents
/// @param file the name used in errors
/// @return the sections with their cells
/// @throws LoadError for an empty file, a malformed line, a repeated section, column or flight level
TableFile parse_ptd(const std::string& text, const std::string& file);
/// Read a PTF or PTD, telling them apart by content (PTD section titles) or extension.
/// @param path the file
/// @return the parsed file
/// @throws LoadError when the file cannot be read or is malformed
TableFile load_table(const std::filesystem::path& path);

/// Tolerances for compare_tables: absolute, per column. Keys are "COLUMN" (any section) or
/// "SECTION.COLUMN"; names compare case-insensitively with a unit suffix "[...]" ignored, so
/// "TAS", "tas" and "TAS[kt]" are the same key. Columns without a key use `default_tol`.
struct Tolerances {
  std::map<std::string, double> by_column;  ///< key "COLUMN" or "SECTION.COLUMN" → tolerance (≥ 0)
  double default_tol = 0;                   ///< tolerance of the columns without a key (≥ 0)
  /// The tolerance of a column: a "SECTION.COLUMN" key first, then "COLUMN", then default_tol.
  /// @param section the section's name
  /// @param column the column's name
  /// @return the absolute tolerance, in the column's unit
  double for_column(const std::string& section, const std::string& column) const;
};
/// Add a "COL=VAL" (or "SECTION.COL=VAL") specification, as given to "ptf-diff --tol"; LoadError if malformed.
/// @param t the tolerances to add to
/// @param spec "COL=VAL" or "SECTION.COL=VAL", VAL ≥ 0 in the column's unit
/// @throws LoadError when spec has no '=', no name or a value that is not a number ≥ 0
void add_tolerance(Tolerances& t, const std::string& spec);

/// One differing cell (or a row/section present on one side only).
struct CellDiff {
  /// What differs.
  enum class Kind { Value, OnlyInA, OnlyInB } kind = Kind::Value;
  /// @var Kind::Value
  /// A cell whose values differ by more than the tolerance, or blank on one side only.
  /// @var Kind::OnlyInA
  /// A row or section present in a only.
  /// @var Kind::OnlyInB
  /// A row or section present in b only.
  /// @var kind
  /// What differs.
  std::string section;  ///< the section's name
  int fl = 0;           ///< flight level [100 ft]
  std::string column;     ///< "(row)" / "(section)" when a whole row/section is missing
  /// @var a
  /// The value in a; NaN for a blank or missing cell.
  /// @var b
  /// The value in b; NaN for a blank or missing cell.
  double a = 0, b = 0;    // NaN for a blank or missing cell
  /// @var text_a
  /// The cell's text in a.
  /// @var text_b
  /// The cell's text in b.
  /// @var line_a
  /// Line number in a (0 when absent).
  /// @var line_b
  /// Line number in b (0 when absent).
  std::string text_a, text_b;
  int line_a = 0, line_b = 0;
};

/// Cells that differ by more than the tolerance (or blank on one side only), in the order of `a`,
/// then rows/sections only in `b`. Header fields are not compared.
/// @param a the first file
/// @param b the second file
/// @param tolerances absolute tolerances per column (default: 0 everywhere)
/// @return the differences (empty when the tables agree)
std::vector<CellDiff> compare_tables(const TableFile& a, const TableFile& b, const Tolerances& tolerances = {});

}  // namespace badatp
