// PTF (BADA 3.7 section 6.6) and PTD (6.7) readers, and the cell-by-cell comparison behind ptf-diff.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <optional>
#include <regex>

#include "badatp/loader/table_reader.hpp"
#include "fields.hpp"

namespace badatp {
namespace {
using detail::Line;
using detail::Token;
using detail::trim;

bool is_rule(const std::string& t) {
  const auto s = trim(t);
  return s.size() >= 3 && std::all_of(s.begin(), s.end(), [](char c) { return c == '='; });
}

bool number(const std::string& s, double& v) { return detail::parse_fortran_real(s, v); }

bool integer_text(const std::string& s) {
  std::size_t i = (!s.empty() && (s[0] == '-' || s[0] == '+')) ? 1 : 0;
  if (i >= s.size() || s.size() - i > 9) return false;  // at most 9 digits: std::stoi must not overflow
  for (; i < s.size(); ++i)
    if (!std::isdigit(static_cast<unsigned char>(s[i]))) return false;
  return true;
}

TableCell cell_from(const std::string& file, const Line& l, const Token& t, const std::string& column) {
  TableCell c;
  c.text = t.text;
  c.col_begin = t.b;
  c.col_end = t.e;
  c.blank = false;
  if (!number(t.text, c.value)) throw LoadError(file, l.number, t.b, t.e, column, "a number", detail::printable(t.text));
  return c;
}

TableCell blank_cell() {
  TableCell c;
  c.value = std::numeric_limits<double>::quiet_NaN();
  return c;
}

std::string norm_key(std::string s) {
  if (auto p = s.find('['); p != std::string::npos) s = s.substr(0, p);
  s = std::string(trim(s));
  return detail::upper(s);
}

/// Header lines common to PTF and PTD (6.6): title+date, AC/Type, sources, speeds, masses, temperature, max alt.
void parse_header_line(const std::string& t, TableFileHeader& h) {
  static const std::regex date_re(R"(([A-Z][a-z]{2}\s+\d{1,2}\s+\d{4})\s*$)");
  static const std::regex speed_re(
      R"(^\s*(climb|cruise|descent)\s*-\s*(\d+)\s*/\s*(\d+)\s+([0-9.]+)\s+(low|nominal|high)\s*-\s*(\d+))",
      std::regex::icase);
  static const std::regex maxalt_re(R"(Max\.?\s*Alt\.?\s*\[ft\]:\s*(\d+))", std::regex::icase);
  static const std::regex temp_re(R"(Temperature:\s*(\S+))", std::regex::icase);
  std::smatch m;
  if (t.find("BADA PERFORMANCE") != std::string::npos) {
    std::string title = t;
    if (std::regex_search(t, m, date_re)) {
      h.present = true;
      h.date = m[1];
      title = t.substr(0, static_cast<std::size_t>(m.position(0)));
    }
    h.title = std::string(trim(title));
    return;
  }
  if (auto p = t.find("AC/Type:"); p != std::string::npos) {
    h.present = true;
    h.actype = std::string(trim(t.substr(p + 8)));
    return;
  }
  if (t.find("Source OPF") != std::string::npos) {
    if (std::regex_search(t, m, date_re)) h.opf_date = m[1];
    return;
  }
  if (t.find("Source APF") != std::string::npos) {
    if (std::regex_search(t, m, date_re)) h.apf_date = m[1];
    return;
  }
  if (std::regex_search(t, m, temp_re)) h.temperature = m[1];
  if (std::regex_search(t, m, speed_re)) {
    const std::string which = detail::upper(m[1]);
    TableSpeedLine& s = which == "CLIMB" ? h.climb : which == "CRUISE" ? h.cruise : h.descent;
    // The header is informational: a field that is not a number ("." for the Mach, 400 digits)
    // is left at 0. (std::stod threw std::invalid_argument/out_of_range on such a field: found by fuzz_ptf.)
    (void)number(m[2], s.v1_kt);
    (void)number(m[3], s.v2_kt);
    (void)number(m[4], s.mach);
    (void)number(m[6], s.mass_kg);
  }
  if (std::regex_search(t, m, maxalt_re)) (void)number(m[1], h.max_alt_ft);
}

// The three sections of a PTF (6.6) and their columns, in the order of a table line.
const char* const kCruiseCols[] = {"TAS", "fuel_lo", "fuel_nom", "fuel_hi"};
const char* const kClimbCols[] = {"TAS", "ROCD_lo", "ROCD_nom", "ROCD_hi", "fuel_nom"};
const char* const kDescentCols[] = {"TAS", "ROCD_nom", "fuel_nom"};
}  // namespace

const TableLine* TableSection::row(int fl) const {
  for (const auto& r : rows)
    if (r.fl == fl) return &r;
  return nullptr;
}

int TableSection::column(const std::string& n) const {
  for (std::size_t i = 0; i < columns.size(); ++i)
    if (norm_key(columns[i]) == norm_key(n)) return static_cast<int>(i);
  return -1;
}

const TableSection* TableFile::section(const std::string& n) const {
  for (const auto& s : sections)
    if (detail::iequals(s.name, n)) return &s;
  return nullptr;
}

namespace {

/// A PTF with its three sections and their columns, and no rows yet.
TableFile empty_ptf(const std::string& file) {
  TableFile f;
  f.kind = TableFile::Kind::PTF;
  f.file = file;
  f.sections.resize(3);
  f.sections[0].name = "CRUISE";
  f.sections[0].columns.assign(std::begin(kCruiseCols), std::end(kCruiseCols));
  f.sections[1].name = "CLIMB";
  f.sections[1].columns.assign(std::begin(kClimbCols), std::end(kClimbCols));
  f.sections[2].name = "DESCENT";
  f.sections[2].columns.assign(std::begin(kDescentCols), std::end(kDescentCols));
  return f;
}

/// One table line of a PTF split into its flight level and the numbers of each section (none for a
/// blank section: no cruise below FL30).
struct PtfLine {
  Token fl;
  std::vector<std::vector<Token>> groups;  ///< cruise, climb, descent
};

/// EUROCONTROL layout: "FL | cruise | climb | descent". Nothing for a separator line "    |    |    | ".
std::optional<PtfLine> split_at_bars(const std::string& file, const Line& l, const TableFile& f) {
  const std::string& t = l.text;
  std::vector<std::pair<std::size_t, std::size_t>> parts;
  std::size_t b = 0;
  for (std::size_t i = 0; i <= t.size(); ++i)
    if (i == t.size() || t[i] == '|') {
      parts.emplace_back(b, i);
      b = i + 1;
    }
  auto part = [&](std::size_t k) { return std::string_view(t).substr(parts[k].first, parts[k].second - parts[k].first); };
  const auto fl_toks = detail::tokens(part(0), 1);
  if (fl_toks.empty()) return std::nullopt;
  if (parts.size() != 4)
    throw LoadError(file, l.number, 1, static_cast<int>(t.size()), "table line",
                    "'FL | cruise | climb | descent' (4 parts separated by '|')", detail::printable(t));
  if (fl_toks.size() != 1)
    throw LoadError(file, l.number, 1, static_cast<int>(parts[0].second), "FL", "a flight level (I3)",
                    detail::printable(t.substr(0, parts[0].second)));
  PtfLine out;
  out.fl = fl_toks[0];
  for (std::size_t g = 0; g < 3; ++g) {
    const auto& p = parts[g + 1];
    auto toks = detail::tokens(part(g + 1), static_cast<int>(p.first) + 1);
    const std::size_t width = f.sections[g].columns.size();
    if (!toks.empty() && toks.size() != width)
      throw LoadError(file, l.number, static_cast<int>(p.first) + 1, static_cast<int>(p.second), f.sections[g].name,
                      std::to_string(width) + " numbers or a blank section", detail::printable(trim(part(g + 1))));
    out.groups.push_back(std::move(toks));
  }
  return out;
}

/// Manual's layout: I3, 4X, I3, 2X, 3(1X, F5.1), 5X, I3, 2X, 3(1X, I5), 3X, F5.1, 5X, I3, 2X, I5, 3X, F4.1
PtfLine split_at_blanks(const std::string& file, const Line& l, const TableFile& f) {
  const std::string& t = l.text;
  const auto toks = detail::tokens(t, 1);
  if (toks.size() != 13 && toks.size() != 9)
    throw LoadError(file, l.number, 1, static_cast<int>(t.size()), "table line",
                    "13 numbers (FL, cruise, climb, descent) or 9 (no cruise below FL30)", detail::printable(t));
  PtfLine out;
  out.fl = toks[0];
  std::size_t k = 1;
  for (std::size_t g = 0; g < 3; ++g) {
    std::vector<Token> grp;
    if (!(g == 0 && toks.size() == 9))
      for (std::size_t i = 0; i < f.sections[g].columns.size(); ++i) grp.push_back(toks[k++]);
    out.groups.push_back(std::move(grp));
  }
  return out;
}

/// The row of each section at the line's flight level (each flight level once).
void add_ptf_rows(const std::string& file, const Line& l, const PtfLine& p, TableFile& f) {
  if (!integer_text(p.fl.text))
    throw LoadError(file, l.number, p.fl.b, p.fl.e, "FL", "a flight level (I3)", detail::printable(p.fl.text));
  const int fl = std::stoi(p.fl.text);
  for (std::size_t g = 0; g < 3; ++g) {
    TableSection& s = f.sections[g];
    if (s.row(fl)) throw LoadError(file, l.number, p.fl.b, p.fl.e, "FL", "each flight level once", std::to_string(fl));
    TableLine row;
    row.fl = fl;
    row.line = l.number;
    if (p.groups[g].empty()) {
      row.cells.assign(s.columns.size(), blank_cell());
    } else {
      for (std::size_t i = 0; i < s.columns.size(); ++i)
        row.cells.push_back(cell_from(file, l, p.groups[g][i], s.name + "." + s.columns[i]));
    }
    s.rows.push_back(std::move(row));
  }
}

}  // namespace

TableFile parse_ptf(const std::string& text, const std::string& file) {
  const auto lines = detail::split_nonblank_lines(text, file, "a PTF (BADA 3.7 section 6.6)");
  TableFile f = empty_ptf(file);
  // Header, rule, column captions, rule, table body, closing rule.
  int rules = 0;
  bool ended = false;
  for (const auto& l : lines) {
    const std::string& t = l.text;
    if (is_rule(t)) {
      ++rules;
      if (rules >= 3) {
        ended = true;
        break;
      }
      continue;
    }
    if (rules == 0) {
      parse_header_line(t, f.header);
      continue;
    }
    if (rules == 1 || trim(t).empty()) continue;  // column captions, blank lines
    if (t.find('|') == std::string::npos) add_ptf_rows(file, l, split_at_blanks(file, l, f), f);
    else if (const auto p = split_at_bars(file, l, f)) add_ptf_rows(file, l, *p, f);
  }
  if (rules < 2)
    throw LoadError(file, lines.back().number, 1, 1, "table", "the header rule lines '=====' of a PTF", "end of file");
  if (!ended)
    throw LoadError(file, lines.back().number, 1, 1, "table", "the closing rule line '=====' (truncated file?)", "end of file");
  if (f.sections[1].rows.empty())
    throw LoadError(file, lines.back().number, 1, 1, "table", "at least one flight level", "none");
  return f;
}

namespace {

/// A PTD section's column caption line "FL[-] T[K] ...": the columns after FL, each name once.
void read_ptd_captions(const std::string& file, const Line& l, const std::vector<Token>& toks, TableSection& s) {
  const std::string& t = l.text;
  if (toks.empty() || norm_key(toks[0].text) != "FL")
    throw LoadError(file, l.number, 1, static_cast<int>(t.size()), s.name, "a column caption line 'FL[-] T[K] ...'",
                    detail::printable(t));
  for (std::size_t i = 1; i < toks.size(); ++i) {
    // Columns are looked up by name (TableSection::column): each name once.
    if (s.column(toks[i].text) >= 0)
      throw LoadError(file, l.number, toks[i].b, toks[i].e, s.name, "each column name once", detail::printable(toks[i].text));
    s.columns.push_back(toks[i].text);
  }
}

/// A PTD table line: the flight level and a number per column (each flight level once).
void read_ptd_row(const std::string& file, const Line& l, const std::vector<Token>& toks, TableSection& s) {
  if (toks.size() != s.columns.size() + 1)
    throw LoadError(file, l.number, toks.front().b, toks.back().e, s.name, std::to_string(s.columns.size() + 1) + " numbers",
                    std::to_string(toks.size()) + " fields");
  TableLine row;
  row.fl = std::stoi(toks[0].text);
  row.line = l.number;
  if (s.row(row.fl)) throw LoadError(file, l.number, toks[0].b, toks[0].e, "FL", "each flight level once", toks[0].text);
  for (std::size_t i = 1; i < toks.size(); ++i) row.cells.push_back(cell_from(file, l, toks[i], s.name + "." + s.columns[i - 1]));
  s.rows.push_back(std::move(row));
}

}  // namespace

TableFile parse_ptd(const std::string& text, const std::string& file) {
  const auto lines = detail::split_nonblank_lines(text, file, "a PTD (BADA 3.7 section 6.7)");
  static const std::regex title_re(R"(^\s*(Low|Medium|Nominal|High)\s+mass\s+(CLIMBS?|DESCENTS?)\s*$)", std::regex::icase);
  TableFile f;
  f.kind = TableFile::Kind::PTD;
  f.file = file;
  // Each section: its title line, the column captions, then the table lines up to a footer or the next title.
  TableSection* cur = nullptr;
  bool have_columns = false;
  for (const auto& l : lines) {
    const std::string& t = l.text;
    if (std::regex_match(t, title_re)) {
      // Sections are looked up by name (TableFile::section, compare_tables): each name once.
      if (f.section(std::string(trim(t))))
        throw LoadError(file, l.number, 1, static_cast<int>(t.size()), "section", "each section title once",
                        detail::printable(trim(t)));
      cur = &f.sections.emplace_back();
      cur->name = std::string(trim(t));
      have_columns = false;
      continue;
    }
    if (!cur) {
      parse_header_line(t, f.header);
      continue;
    }
    if (is_rule(t) || trim(t).empty()) continue;
    const auto toks = detail::tokens(t, 1);
    if (!have_columns) {
      read_ptd_captions(file, l, toks, *cur);
      have_columns = true;
    } else if (!integer_text(toks[0].text)) {
      cur = nullptr;  // footer text such as "TDC stands for ..."
    } else {
      read_ptd_row(file, l, toks, *cur);
    }
  }
  if (f.sections.empty())
    throw LoadError(file, lines.back().number, 1, 1, "section", "a section title such as 'Low mass CLIMBS'", "none");
  for (const auto& s : f.sections)
    if (s.rows.empty()) throw LoadError(file, lines.back().number, 1, 1, s.name, "at least one table line", "none");
  return f;
}

TableFile load_table(const std::filesystem::path& path) {
  const std::string text = read_file(path);
  const std::string ext = detail::upper(path.extension().string());
  static const std::regex ptd_re(R"((^|\n)\s*(Low|Medium|Nominal|High)\s+mass\s+(CLIMBS?|DESCENTS?)\s*\r?\n)", std::regex::icase);
  if (ext == ".PTD" || (ext != ".PTF" && std::regex_search(text, ptd_re))) return parse_ptd(text, path.string());
  return parse_ptf(text, path.string());
}

double Tolerances::for_column(const std::string& section, const std::string& column) const {
  const std::string c = norm_key(column);
  const std::string s = norm_key(section);
  for (const auto& [k, v] : by_column) {
    const auto dot = k.rfind('.');
    if (dot != std::string::npos && norm_key(k.substr(0, dot)) == s && norm_key(k.substr(dot + 1)) == c) return v;
  }
  for (const auto& [k, v] : by_column)
    if (k.find('.') == std::string::npos && norm_key(k) == c) return v;
  return default_tol;
}

void add_tolerance(Tolerances& t, const std::string& spec) {
  const auto eq = spec.find('=');
  double v = 0;
  if (eq == std::string::npos || eq == 0 || !number(std::string(trim(spec.substr(eq + 1))), v) || v < 0)
    throw LoadError("--tol", "tolerance", "expected COL=VAL or SECTION.COL=VAL with VAL >= 0, found '" + spec + "'", {});
  t.by_column[std::string(trim(spec.substr(0, eq)))] = v;
}

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// A section of one table that the other has not.
CellDiff missing_section(CellDiff::Kind kind, const std::string& section) {
  CellDiff d;
  d.kind = kind;
  d.section = section;
  d.column = "(section)";
  d.a = d.b = kNaN;
  return d;
}

/// A row (flight level) of one table's section that the other's has not.
CellDiff missing_row(CellDiff::Kind kind, const std::string& section, const TableLine& row) {
  CellDiff d;
  d.kind = kind;
  d.section = section;
  d.fl = row.fl;
  d.column = "(row)";
  d.a = d.b = kNaN;
  (kind == CellDiff::Kind::OnlyInA ? d.line_a : d.line_b) = row.line;
  return d;
}

/// Whether a cell of a differs from the cell of b's same column (`cb`: none when b lacks the column).
bool cells_differ(const TableCell& ca, const TableCell* cb, const Tolerances& tol, const std::string& section,
                  const std::string& column) {
  if (!cb) return !ca.blank;
  if (ca.blank || cb->blank) return ca.blank != cb->blank;
  return !(std::fabs(ca.value - cb->value) <= tol.for_column(section, column));
}

/// The cells of one flight level, column by column of a (b's columns found by name).
void compare_rows(const TableSection& sa, const TableLine& ra, const TableSection& sb, const TableLine& rb,
                  const Tolerances& tol, std::vector<CellDiff>& out) {
  for (std::size_t i = 0; i < sa.columns.size() && i < ra.cells.size(); ++i) {
    const int j = sb.column(sa.columns[i]);
    const TableCell* cb = (j >= 0 && static_cast<std::size_t>(j) < rb.cells.size()) ? &rb.cells[static_cast<std::size_t>(j)] : nullptr;
    const TableCell& ca = ra.cells[i];
    if (!cells_differ(ca, cb, tol, sa.name, sa.columns[i])) continue;
    CellDiff d;
    d.section = sa.name;
    d.fl = ra.fl;
    d.column = sa.columns[i];
    d.a = ca.blank ? kNaN : ca.value;
    d.b = (!cb || cb->blank) ? kNaN : cb->value;
    d.text_a = ca.text;
    d.text_b = cb ? cb->text : "";
    d.line_a = ra.line;
    d.line_b = rb.line;
    out.push_back(d);
  }
}

/// One section of both tables: a's rows (missing in b, or cell by cell), then the rows only b has.
void compare_sections(const TableSection& sa, const TableSection& sb, const Tolerances& tol, std::vector<CellDiff>& out) {
  for (const auto& ra : sa.rows) {
    if (const TableLine* rb = sb.row(ra.fl)) compare_rows(sa, ra, sb, *rb, tol, out);
    else out.push_back(missing_row(CellDiff::Kind::OnlyInA, sa.name, ra));
  }
  for (const auto& rb : sb.rows)
    if (!sa.row(rb.fl)) out.push_back(missing_row(CellDiff::Kind::OnlyInB, sa.name, rb));
}

}  // namespace

std::vector<CellDiff> compare_tables(const TableFile& a, const TableFile& b, const Tolerances& tol) {
  std::vector<CellDiff> out;
  for (const auto& sa : a.sections) {
    if (const TableSection* sb = b.section(sa.name)) compare_sections(sa, *sb, tol, out);
    else out.push_back(missing_section(CellDiff::Kind::OnlyInA, sa.name));
  }
  for (const auto& sb : b.sections)
    if (!a.section(sb.name)) out.push_back(missing_section(CellDiff::Kind::OnlyInB, sb.name));
  return out;
}

}  // namespace badatp
