// OPF reader (BADA 3.7 section 6.4): the data lines, field by field in the manual's Fortran formats.
//
// parse_opf reads in four steps: sort the lines into the 'CD' data lines of each block (and what the
// comment lines say), check that every block has its data lines, read the fields of each block, and
// reject values the model cannot use.
#include "badatp/loader/opf.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

#include "fields.hpp"

namespace badatp {
namespace {
using detail::block_title;
using detail::date_after;
using detail::FieldReader;
using detail::Line;
using detail::upper;

constexpr const char* kPhases[] = {"CR", "IC", "TO", "AP", "LD"};

/// Columns of Vstall on a configuration line ('CD', 15X, 3(3X, E10.5)): the first real.
constexpr int kVstallB = 21, kVstallE = 30;

void stall_order_warnings(const Opf& o, const std::string& file, const int* lines, std::vector<LoadWarning>& out) {
  // 3.5: V_stall,CR >= V_stall,IC >= V_stall,TO >= V_stall,AP >= V_stall,LD (file order CR IC TO AP LD).
  for (int i = 0; i + 1 < 5; ++i) {
    const double a = o.config[i].vstall_kt, b = o.config[i + 1].vstall_kt;
    if (a < b) {
      LoadWarning w;
      w.file = file;
      w.line = lines ? lines[i + 1] : 0;
      w.col_begin = w.line ? kVstallB : 0;
      w.col_end = w.line ? kVstallE : 0;
      w.field = std::string("Vstall,") + kPhases[i + 1];
      char buf[160];
      std::snprintf(buf, sizeof buf, "stall speed %g kt exceeds Vstall,%s = %g kt", b, kPhases[i], a);
      w.message = std::string(buf) + "; expected V_CR >= V_IC >= V_TO >= V_AP >= V_LD (3.5)";
      out.push_back(std::move(w));
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Step 1: the lines sorted out.

/// A 'CD' line and the title of the block it belongs to (upper case).
struct DataLine {
  const Line* line;
  std::string block;
};

/// The data lines of an OPF in file order, whether it has its 'FI' line, and its last line number.
struct OpfLines {
  std::vector<DataLine> cd;
  bool fi = false;
  int last_line = 0;
};

/// The engine description of the comment line after the Actype line ("CC<description>   wake /").
std::string engine_description(const std::string& t) {
  std::string desc = t.substr(2);
  if (auto slash = desc.rfind('/'); slash != std::string::npos) desc = desc.substr(0, slash);
  // The comment line reads "<description>   wake": drop the trailing column header word.
  std::string d(detail::trim(desc));
  if (d.size() >= 4 && d.compare(d.size() - 4, 4, "wake") == 0) d = std::string(detail::trim(d.substr(0, d.size() - 4)));
  return d;
}

/// Sorts the lines up to 'FI' into data lines by block; takes the dates and the engine description
/// of the comment lines into `o`. Any line other than 'CC', 'CD', 'FI' or blank is an error.
OpfLines sort_lines(const std::vector<Line>& lines, const std::string& file, Opf& o) {
  OpfLines out;
  out.last_line = lines.back().number;
  std::string block;
  const Line* actype_line = nullptr;
  for (const auto& l : lines) {
    const std::string& t = l.text;
    if (t.compare(0, 2, "FI") == 0) {
      out.fi = true;
      break;
    }
    if (t.compare(0, 2, "CC") == 0) {
      if (auto b = block_title(t); !b.empty()) block = b;
      if (auto d = date_after(t, "Creation_date:"); !d.empty()) o.creation_date = d;
      if (auto d = date_after(t, "Modification_date:"); !d.empty()) o.modification_date = d;
      if (actype_line && out.cd.size() == 1 && o.engine_description.empty() && &l == actype_line + 1)
        o.engine_description = engine_description(t);
      continue;
    }
    if (t.compare(0, 2, "CD") == 0) {
      out.cd.push_back(DataLine{&l, upper(block)});
      if (out.cd.size() == 1) actype_line = &l;
      continue;
    }
    if (detail::trim(t).empty()) continue;
    throw LoadError(file, l.number, 1, 2, "line type", "'CC', 'CD' or 'FI'", detail::printable(detail::columns(t, 1, 2)));
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// Step 2: every block with its data lines.

/// The blocks of an OPF and their number of data lines (6.4.2 - 6.4.8).
struct BlockShape {
  const char* block;
  int count;
};
constexpr BlockShape kBlocks[] = {{"ACTYPE", 1},       {"MASS", 1},          {"FLIGHT ENVELOPE", 1}, {"AERODYNAMICS", 12},
                                  {"ENGINE THRUST", 3}, {"FUEL CONSUMPTION", 3}, {"GROUND", 1}};

/// The data lines in file order: indices into OpfLines::cd once check_blocks has passed.
enum DataLineIndex : std::size_t {
  kActypeLine,
  kMassLine,
  kEnvelopeLine,
  kAeroLine,
  kConfigLine,  ///< the first of the five configuration lines CR, IC, TO, AP, LD
  kSpoilerRetLine = kConfigLine + 5,
  kSpoilerExtLine,
  kGearUpLine,
  kGearDownLine,
  kBrakesOffLine,
  kBrakesOnLine,
  kClimbThrustLine,
  kDescentThrustLine,
  kDescentReferenceLine,
  kFuelThrustLine,
  kFuelDescentLine,
  kFuelCruiseLine,
  kGroundLine,
};

constexpr std::size_t data_line_count() {
  std::size_t n = 0;
  for (const auto& shape : kBlocks) n += static_cast<std::size_t>(shape.count);
  return n;
}
static_assert(data_line_count() == kGroundLine + 1, "DataLineIndex names every data line of kBlocks");

bool in_block(const DataLine& d, const std::string& block) { return d.block.rfind(block, 0) == 0; }

/// Data line i (0-based) of `shape` should be at cd[k] and is not: the error that says what is missing.
[[noreturn]] void missing_data_line(const OpfLines& d, std::size_t k, int i, const BlockShape& shape,
                                    const std::string& file) {
  const std::string want(shape.block);
  const std::string what =
      "data line " + std::to_string(i + 1) + " of " + std::to_string(shape.count) + " of block '" + want + "'";
  if (k >= d.cd.size()) {
    // Ran out of data lines: a truncated file (no FI) or a missing block / line.
    throw LoadError(file, d.last_line, 1, 2, "block " + want, what,
                    d.fi ? std::string("the end-of-file line 'FI'") : std::string("end of file (truncated file)"));
  }
  if (want == "AERODYNAMICS") {
    // A missing configuration line shows as a phase out of order: report that field.
    const std::size_t first = k - static_cast<std::size_t>(i);
    for (std::size_t c = 0; c < 5 && first + 1 + c < d.cd.size(); ++c) {
      const auto& dl = d.cd[first + 1 + c];
      if (!in_block(dl, want)) break;
      if (upper(FieldReader(file, *dl.line).text(6, 8)) != kPhases[c])
        FieldReader(file, *dl.line).fail(6, 8, "configuration phase", std::string("'") + kPhases[c] + "'");
    }
  }
  throw LoadError(file, d.cd[k].line->number, 1, 2, "block " + want, what,
                  d.cd[k].block.empty() ? std::string("a data line outside any block")
                                        : "a data line of block '" + d.cd[k].block + "'");
}

/// Each block has its data lines, in order, and nothing follows them but 'FI'.
void check_blocks(const OpfLines& d, const std::string& file) {
  std::size_t k = 0;
  for (const auto& shape : kBlocks)
    for (int i = 0; i < shape.count; ++i, ++k)
      if (k >= d.cd.size() || !in_block(d.cd[k], shape.block)) missing_data_line(d, k, i, shape, file);
  if (d.cd.size() > k)
    throw LoadError(file, d.cd[k].line->number, 1, 2, "data line", "no further data line before 'FI'",
                    "an extra 'CD' line in block '" + d.cd[k].block + "'");
  if (!d.fi) throw LoadError(file, d.last_line, 1, 2, "FI", "the end-of-file line 'FI'", "end of file (truncated file)");
}

// ---------------------------------------------------------------------------------------------
// Step 3: the fields of each block.

/// A real (E10.5) of a data line: its columns, its name in messages, where it goes, and whether a
/// blank field reads as 0 rather than being an error.
struct RealField {
  int b, e;
  const char* name;
  double Opf::*to;
  bool blank_ok = false;
};

template <std::size_t N>
void read_reals(const FieldReader& r, const RealField (&fields)[N], Opf& o) {
  for (const auto& f : fields) o.*f.to = r.real(f.b, f.e, f.name, "E10.5", f.blank_ok);
}

// Mass (6.4.3): 'CD', 2X, 5(3X, E10.5)
constexpr RealField kMassFields[] = {{8, 17, "m_ref", &Opf::m_ref_t},
                                     {21, 30, "m_min", &Opf::m_min_t},
                                     {34, 43, "m_max", &Opf::m_max_t},
                                     {47, 56, "m_pyld", &Opf::m_pyld_t},
                                     {60, 69, "G_w", &Opf::g_w_ft_per_kg}};
// Flight envelope (6.4.4): 'CD', 2X, 5(3X, E10.5)
constexpr RealField kEnvelopeFields[] = {{8, 17, "VMO", &Opf::vmo_kt},
                                         {21, 30, "MMO", &Opf::mmo},
                                         {34, 43, "h_MO", &Opf::h_mo_ft},
                                         {47, 56, "h_max", &Opf::h_max_ft},
                                         {60, 69, "G_t", &Opf::g_t_ft_per_K}};
// Aerodynamics, first line (6.4.5): 'CD', 1X, I1, 4(3X, E10.5); the reals after ndrst (I1)
constexpr RealField kAeroFields[] = {{8, 17, "S", &Opf::s_m2},
                                     {21, 30, "C_Lbo(M=0)", &Opf::c_lbo},
                                     {34, 43, "k", &Opf::k_buffet},
                                     {47, 56, "CM16", &Opf::cm16, true}};
// Spoiler EXT, gear DOWN and brakes ON (6.4.5); the RET, UP and OFF lines are not read.
constexpr RealField kSpoilerExtFields[] = {{47, 56, "C_D0,spoiler", &Opf::cd0_spoiler, true},
                                           {60, 69, "C_D2,spoiler", &Opf::cd2_spoiler, true}};
constexpr RealField kGearDownFields[] = {{34, 43, "C_D0,deltaLDG", &Opf::cd0_gear, true},  // 'CD', 31X, E10.5
                                         {47, 56, "C_D2,gear", &Opf::cd2_gear, true},
                                         {60, 69, "unused,gear", &Opf::gear_unused, true}};
constexpr RealField kBrakesOnFields[] = {{47, 56, "C_D0,brakes", &Opf::cd0_brakes, true},
                                         {60, 69, "C_D2,brakes", &Opf::cd2_brakes, true}};
// Engine thrust (6.4.6): 'CD', 2X, 5(3X, E10.5); the first line (C_Tc,1..5) in read_climb_thrust.
constexpr RealField kDescentThrustFields[] = {{8, 17, "C_Tdes,low", &Opf::ctdes_low},
                                              {21, 30, "C_Tdes,high", &Opf::ctdes_high},
                                              {34, 43, "h_des", &Opf::h_des_ft},
                                              {47, 56, "C_Tdes,app", &Opf::ctdes_app},
                                              {60, 69, "C_Tdes,ld", &Opf::ctdes_ld}};
constexpr RealField kDescentReferenceFields[] = {{8, 17, "V_des,ref", &Opf::v_des_ref_kt, true},
                                                 {21, 30, "M_des,ref", &Opf::m_des_ref, true}};
// Fuel consumption (6.4.7): 'CD', 2X, n(3X, E10.5)
constexpr RealField kFuelThrustFields[] = {{8, 17, "C_f1", &Opf::cf1}, {21, 30, "C_f2", &Opf::cf2}};
constexpr RealField kFuelDescentFields[] = {{8, 17, "C_f3", &Opf::cf3}, {21, 30, "C_f4", &Opf::cf4}};
constexpr RealField kFuelCruiseFields[] = {{8, 17, "C_fcr", &Opf::cfcr}};
// Ground (6.4.8): 'CD', 2X, 4(3X, E10.5)
constexpr RealField kGroundFields[] = {{8, 17, "TOL", &Opf::tol_m},
                                       {21, 30, "LDL", &Opf::ldl_m},
                                       {34, 43, "span", &Opf::span_m},
                                       {47, 56, "length", &Opf::length_m}};

/// Actype (6.4.2): 'CD', 2X, A6, 10X, I1, 12X, A9, 17X, A1
void read_actype(const FieldReader& r, Opf& o) {
  // The manual's format reads A6 from column 5; real files start the code in column 6.
  o.actype = r.text(5, 11);
  if (o.actype.empty()) r.fail(5, 11, "Actype", "an aircraft code (A6)");
  o.n_engines = r.integer(21, 21, "number of engines", "I1");
  if (o.n_engines < 1) r.fail(21, 21, "number of engines", "a number of engines from 1 to 9 (I1)");
  const std::string eng = upper(r.text(34, 42));
  if (eng == "JET") o.engine = EngineType::Jet;
  else if (eng == "TURBOPROP" || eng == "TURBO") o.engine = EngineType::Turboprop;
  else if (eng == "PISTON") o.engine = EngineType::Piston;
  else r.fail(34, 42, "engine type", "'Jet', 'Turboprop' or 'Piston' (A9)");
  const std::string w = upper(r.text(60, 60));
  if (w != "H" && w != "M" && w != "L" && w != "J") r.fail(60, 60, "wake category", "'H', 'M', 'L' or 'J' (A1)");
  o.wake = w[0];
}

/// Aerodynamics, first line (6.4.5): ndrst (blank: 5), S, C_Lbo(M=0), k, CM16.
void read_aerodynamics(const FieldReader& r, Opf& o) {
  o.n_drag_data_sets = r.integer(4, 4, "ndrst", "I1", true, 5);
  read_reals(r, kAeroFields, o);
}

/// Configuration line i (6.4.5): 'CD', 15X, 3(3X, E10.5), the 15X holding the phase (6-8) and the
/// configuration's name (9-17).
void read_configuration(const FieldReader& r, int i, AeroConfig& c) {
  const std::string p = kPhases[i];
  c.phase = upper(r.text(6, 8));
  if (c.phase != p) r.fail(6, 8, "configuration phase", "'" + p + "'");
  c.name = r.text(9, 17);
  c.vstall_kt = r.real(kVstallB, kVstallE, "Vstall," + p, "E10.5");
  // Clean drag is required; the other configurations may leave it blank (then unused).
  c.cd0 = r.real(34, 43, "C_D0," + p, "E10.5", i != 0);
  c.cd2 = r.real(47, 56, "C_D2," + p, "E10.5", i != 0);
}

/// Engine thrust, first line (6.4.6): max climb thrust coefficients C_Tc,1..5, 'CD', 2X, 5(3X, E10.5).
void read_climb_thrust(const FieldReader& r, Opf& o) {
  for (int i = 0; i < 5; ++i) o.ctc[i] = r.real(8 + 13 * i, 17 + 13 * i, "C_Tc," + std::to_string(i + 1), "E10.5");
}

/// Reads every block's fields, in file order (the first malformed field is the error).
void read_data_lines(const std::vector<DataLine>& cd, const std::string& file, Opf& o) {
  auto at = [&](std::size_t i) { return FieldReader(file, *cd[i].line); };
  read_actype(at(kActypeLine), o);
  read_reals(at(kMassLine), kMassFields, o);
  read_reals(at(kEnvelopeLine), kEnvelopeFields, o);
  read_aerodynamics(at(kAeroLine), o);
  for (int i = 0; i < 5; ++i) read_configuration(at(kConfigLine + i), i, o.config[i]);
  read_reals(at(kSpoilerExtLine), kSpoilerExtFields, o);
  read_reals(at(kGearDownLine), kGearDownFields, o);
  read_reals(at(kBrakesOnLine), kBrakesOnFields, o);
  read_climb_thrust(at(kClimbThrustLine), o);
  read_reals(at(kDescentThrustLine), kDescentThrustFields, o);
  read_reals(at(kDescentReferenceLine), kDescentReferenceFields, o);
  read_reals(at(kFuelThrustLine), kFuelThrustFields, o);
  read_reals(at(kFuelDescentLine), kFuelDescentFields, o);
  read_reals(at(kFuelCruiseLine), kFuelCruiseFields, o);
  read_reals(at(kGroundLine), kGroundFields, o);
}

// ---------------------------------------------------------------------------------------------
// Step 4: validation (3.4, 3.5, 3.6): reject what the model cannot use.

void validate(const Opf& o, const std::vector<DataLine>& cd, const std::string& file) {
  auto bad = [&](std::size_t line, int b, int e, const std::string& field, const std::string& expected) {
    FieldReader(file, *cd[line].line).fail(b, e, field, expected);
  };
  if (!(o.m_min_t > 0)) bad(kMassLine, 21, 30, "m_min", "a positive mass");
  if (!(o.m_min_t <= o.m_ref_t)) bad(kMassLine, 21, 30, "m_min", "a minimum mass m_min <= m_ref");
  if (!(o.m_ref_t <= o.m_max_t)) bad(kMassLine, 34, 43, "m_max", "a maximum mass m_max >= m_ref");
  if (!(o.m_max_t > o.m_min_t)) bad(kMassLine, 34, 43, "m_max", "a maximum mass m_max > m_min");
  if (!(o.s_m2 > 0)) bad(kAeroLine, 8, 17, "S", "a positive wing area");
  if (!(o.h_mo_ft > 0)) bad(kEnvelopeLine, 34, 43, "h_MO", "a positive altitude");
  // The performance-table grid and the atmosphere need a bounded altitude (a fuzzed h_MO of 1e99 ft
  // overflowed the flight-level int; 1e7 ft gave zero density and infinite drag).
  if (!(o.h_mo_ft <= 100000)) bad(kEnvelopeLine, 34, 43, "h_MO", "an altitude of at most 100,000 ft");
  if (!(o.vmo_kt > 0)) bad(kEnvelopeLine, 8, 17, "VMO", "a positive speed");
  if (!(o.mmo > 0 && o.mmo < 1)) bad(kEnvelopeLine, 21, 30, "MMO", "a Mach number in (0, 1)");
  for (int i = 0; i < 5; ++i)
    if (!(o.config[i].vstall_kt > 0))
      bad(kConfigLine + i, kVstallB, kVstallE, std::string("Vstall,") + kPhases[i], "a positive stall speed");
  if (!(o.config[0].cd0 > 0)) bad(kConfigLine, 34, 43, "C_D0,CR", "a positive drag coefficient");
  if (!(o.config[0].cd2 > 0)) bad(kConfigLine, 47, 56, "C_D2,CR", "a positive drag coefficient");
  if (o.engine != EngineType::Piston && !(o.cf2 != 0)) bad(kFuelThrustLine, 21, 30, "C_f2", "a non-zero coefficient");
  if (o.engine != EngineType::Piston && !(o.cf4 != 0)) bad(kFuelDescentLine, 21, 30, "C_f4", "a non-zero coefficient");
  if (!(o.ctc[1] != 0)) bad(kClimbThrustLine, 21, 30, "C_Tc,2", "a non-zero coefficient");
}

}  // namespace

Opf parse_opf(const std::string& text, const std::string& file) {
  std::vector<LoadWarning> ignored;
  return parse_opf(text, file, ignored);
}

std::vector<LoadWarning> check_opf(const Opf& o, const std::string& file) {
  std::vector<LoadWarning> w;
  stall_order_warnings(o, file, nullptr, w);
  return w;
}

Opf parse_opf(const std::string& text, const std::string& file, std::vector<LoadWarning>& warnings) {
  const auto lines = detail::split_nonblank_lines(text, file, "an OPF (BADA 3.7 section 6.4)");
  Opf o;
  const OpfLines d = sort_lines(lines, file, o);
  check_blocks(d, file);
  read_data_lines(d.cd, file, o);
  validate(o, d.cd, file);
  int config_lines[5];
  for (int i = 0; i < 5; ++i) config_lines[i] = d.cd[kConfigLine + i].line->number;
  stall_order_warnings(o, file, config_lines, warnings);
  return o;
}

Opf load_opf(const std::filesystem::path& path) { return parse_opf(read_file(path), path.string()); }

}  // namespace badatp
