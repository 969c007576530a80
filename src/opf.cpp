// OPF reader (BADA 3.7 section 6.4): the data lines, field by field in the manual's Fortran formats.
#include "badatp/loader/opf.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

#include "fields.hpp"

namespace badatp {
namespace {
using detail::FieldReader;
using detail::Line;

/// Column of field i (0-based) of a "'CD', 2X, n(3X, E10.5)" line: 8 + 13 i … 17 + 13 i.
constexpr int col_b(int i) { return 8 + 13 * i; }
constexpr int col_e(int i) { return 17 + 13 * i; }
/// Column of field i of a "'CD', 15X, n(3X, E10.5)" line (configuration lines): 21 + 13 i.
constexpr int cfg_b(int i) { return 21 + 13 * i; }
constexpr int cfg_e(int i) { return 30 + 13 * i; }

using detail::block_title;
using detail::date_after;
using detail::upper;

struct DataLine {
  const Line* line;
  std::string block;  ///< title of the block it belongs to
};

}  // namespace

Opf parse_opf(const std::string& text, const std::string& file) {
  std::vector<LoadWarning> ignored;
  return parse_opf(text, file, ignored);
}

namespace {
constexpr const char* kPhases[] = {"CR", "IC", "TO", "AP", "LD"};

void stall_order_warnings(const Opf& o, const std::string& file, const int* lines, std::vector<LoadWarning>& out) {
  // 3.5: V_stall,CR >= V_stall,IC >= V_stall,TO >= V_stall,AP >= V_stall,LD (file order CR IC TO AP LD).
  for (int i = 0; i + 1 < 5; ++i) {
    const double a = o.config[i].vstall_kt, b = o.config[i + 1].vstall_kt;
    if (a < b) {
      LoadWarning w;
      w.file = file;
      w.line = lines ? lines[i + 1] : 0;
      w.col_begin = w.line ? cfg_b(0) : 0;
      w.col_end = w.line ? cfg_e(0) : 0;
      w.field = std::string("Vstall,") + kPhases[i + 1];
      char buf[160];
      std::snprintf(buf, sizeof buf, "stall speed %g kt exceeds Vstall,%s = %g kt", b, kPhases[i], a);
      w.message = std::string(buf) + "; expected V_CR >= V_IC >= V_TO >= V_AP >= V_LD (3.5)";
      out.push_back(std::move(w));
    }
  }
}
}  // namespace

std::vector<LoadWarning> check_opf(const Opf& o, const std::string& file) {
  std::vector<LoadWarning> w;
  stall_order_warnings(o, file, nullptr, w);
  return w;
}

Opf parse_opf(const std::string& text, const std::string& file, std::vector<LoadWarning>& warnings) {
  const auto lines = detail::split_lines(text);
  if (lines.empty() || std::all_of(lines.begin(), lines.end(), [](const Line& l) { return detail::trim(l.text).empty(); }))
    throw LoadError(file, "empty file, expected an OPF (BADA 3.7 section 6.4)");
  Opf o;
  std::vector<DataLine> cd;
  std::string block;
  bool fi = false;
  const Line* actype_line = nullptr;
  for (const auto& l : lines) {
    const std::string& t = l.text;
    if (t.compare(0, 2, "FI") == 0) {
      fi = true;
      break;
    }
    if (t.compare(0, 2, "CC") == 0) {
      if (auto b = block_title(t); !b.empty()) block = b;
      if (auto d = date_after(t, "Creation_date:"); !d.empty()) o.creation_date = d;
      if (auto d = date_after(t, "Modification_date:"); !d.empty()) o.modification_date = d;
      if (actype_line && cd.size() == 1 && o.engine_description.empty() && &l == actype_line + 1) {
        std::string desc = t.substr(2);
        if (auto slash = desc.rfind('/'); slash != std::string::npos) desc = desc.substr(0, slash);
        // The comment line reads "<description>   wake": drop the trailing column header word.
        std::string d(detail::trim(desc));
        if (d.size() >= 4 && d.compare(d.size() - 4, 4, "wake") == 0) d = std::string(detail::trim(d.substr(0, d.size() - 4)));
        o.engine_description = d;
      }
      continue;
    }
    if (t.compare(0, 2, "CD") == 0) {
      cd.push_back(DataLine{&l, upper(block)});
      if (cd.size() == 1) actype_line = &l;
      continue;
    }
    if (detail::trim(t).empty()) continue;
    throw LoadError(file, l.number, 1, 2, "line type", "'CC', 'CD' or 'FI'", detail::printable(detail::columns(t, 1, 2)));
  }
  // Expected data lines per block (6.4.2 - 6.4.8).
  struct Expect {
    const char* block;
    int count;
  };
  static constexpr Expect expect[] = {{"ACTYPE", 1}, {"MASS", 1}, {"FLIGHT ENVELOPE", 1}, {"AERODYNAMICS", 12},
                                      {"ENGINE THRUST", 3}, {"FUEL CONSUMPTION", 3}, {"GROUND", 1}};
  const int last_line = lines.empty() ? 0 : lines.back().number;
  std::size_t k = 0;
  for (const auto& e : expect) {
    for (int i = 0; i < e.count; ++i, ++k) {
      const bool have = k < cd.size();
      const std::string want(e.block);
      if (!have || cd[k].block.rfind(want, 0) != 0) {
        const std::string what = "data line " + std::to_string(i + 1) + " of " + std::to_string(e.count) +
                                 " of block '" + want + "'";
        if (!have) {
          // Ran out of data lines: a truncated file (no FI) or a missing block / line.
          throw LoadError(file, last_line, 1, 2, "block " + want, what,
                          fi ? std::string("the end-of-file line 'FI'") : std::string("end of file (truncated file)"));
        }
        if (want == "AERODYNAMICS") {
          // A missing configuration line shows as a phase out of order: report that field.
          std::size_t first = k - static_cast<std::size_t>(i);
          for (std::size_t c = 0; c < 5 && first + 1 + c < cd.size(); ++c) {
            const auto& dl = cd[first + 1 + c];
            if (dl.block.rfind(want, 0) != 0) break;
            if (upper(FieldReader(file, *dl.line).text(6, 8)) != kPhases[c])
              FieldReader(file, *dl.line).fail(6, 8, "configuration phase", std::string("'") + kPhases[c] + "'");
          }
        }
        throw LoadError(file, cd[k].line->number, 1, 2, "block " + want, what,
                        cd[k].block.empty() ? std::string("a data line outside any block")
                                            : "a data line of block '" + cd[k].block + "'");
      }
    }
  }
  if (cd.size() > k)
    throw LoadError(file, cd[k].line->number, 1, 2, "data line", "no further data line before 'FI'",
                    "an extra 'CD' line in block '" + cd[k].block + "'");
  if (!fi) throw LoadError(file, last_line, 1, 2, "FI", "the end-of-file line 'FI'", "end of file (truncated file)");

  k = 0;
  {  // Actype: 'CD', 2X, A6, 10X, I1, 12X, A9, 17X, A1 (6.4.2)
    FieldReader r(file, *cd[k++].line);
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
  {  // Mass: 'CD', 2X, 5(3X, E10.5) (6.4.3)
    FieldReader r(file, *cd[k++].line);
    o.m_ref_t = r.real(col_b(0), col_e(0), "m_ref", "E10.5");
    o.m_min_t = r.real(col_b(1), col_e(1), "m_min", "E10.5");
    o.m_max_t = r.real(col_b(2), col_e(2), "m_max", "E10.5");
    o.m_pyld_t = r.real(col_b(3), col_e(3), "m_pyld", "E10.5");
    o.g_w_ft_per_kg = r.real(col_b(4), col_e(4), "G_w", "E10.5");
  }
  {  // Flight envelope (6.4.4)
    FieldReader r(file, *cd[k++].line);
    o.vmo_kt = r.real(col_b(0), col_e(0), "VMO", "E10.5");
    o.mmo = r.real(col_b(1), col_e(1), "MMO", "E10.5");
    o.h_mo_ft = r.real(col_b(2), col_e(2), "h_MO", "E10.5");
    o.h_max_ft = r.real(col_b(3), col_e(3), "h_max", "E10.5");
    o.g_t_ft_per_K = r.real(col_b(4), col_e(4), "G_t", "E10.5");
  }
  {  // Aerodynamics first line: ndrst, S, C_Lbo(M=0), k, CM16 (6.4.5)
    FieldReader r(file, *cd[k++].line);
    o.n_drag_data_sets = r.integer(4, 4, "ndrst", "I1", true, 5);
    o.s_m2 = r.real(col_b(0), col_e(0), "S", "E10.5");
    o.c_lbo = r.real(col_b(1), col_e(1), "C_Lbo(M=0)", "E10.5");
    o.k_buffet = r.real(col_b(2), col_e(2), "k", "E10.5");
    o.cm16 = r.real(col_b(3), col_e(3), "CM16", "E10.5", true);
  }
  const auto& phases = kPhases;
  int cfg_lines[5] = {0, 0, 0, 0, 0};
  for (int i = 0; i < 5; ++i) {  // configuration lines: 'CD', 15X, 3(3X, E10.5) (6.4.5)
    cfg_lines[i] = cd[k].line->number;
    FieldReader r(file, *cd[k++].line);
    AeroConfig& c = o.config[i];
    c.phase = upper(r.text(6, 8));
    if (c.phase != phases[i]) r.fail(6, 8, "configuration phase", std::string("'") + phases[i] + "'");
    c.name = r.text(9, 17);
    const std::string p = phases[i];
    c.vstall_kt = r.real(cfg_b(0), cfg_e(0), "Vstall," + p, "E10.5");
    // Clean drag is required; the other configurations may leave it blank (then unused).
    c.cd0 = r.real(cfg_b(1), cfg_e(1), "C_D0," + p, "E10.5", i != 0);
    c.cd2 = r.real(cfg_b(2), cfg_e(2), "C_D2," + p, "E10.5", i != 0);
  }
  k++;  // spoiler RET (unused)
  {
    FieldReader r(file, *cd[k++].line);  // spoiler EXT
    o.cd0_spoiler = r.real(cfg_b(2), cfg_e(2), "C_D0,spoiler", "E10.5", true);
    o.cd2_spoiler = r.real(cfg_b(3), cfg_e(3), "C_D2,spoiler", "E10.5", true);
  }
  k++;  // gear UP (unused)
  {  // gear DOWN: 'CD', 31X, E10.5 (6.4.5)
    FieldReader r(file, *cd[k++].line);
    o.cd0_gear = r.real(34, 43, "C_D0,deltaLDG", "E10.5", true);
    o.cd2_gear = r.real(cfg_b(2), cfg_e(2), "C_D2,gear", "E10.5", true);
    o.gear_unused = r.real(cfg_b(3), cfg_e(3), "unused,gear", "E10.5", true);
  }
  k++;  // brakes OFF (unused)
  {
    FieldReader r(file, *cd[k++].line);  // brakes ON
    o.cd0_brakes = r.real(cfg_b(2), cfg_e(2), "C_D0,brakes", "E10.5", true);
    o.cd2_brakes = r.real(cfg_b(3), cfg_e(3), "C_D2,brakes", "E10.5", true);
  }
  {  // thrust (6.4.6)
    FieldReader r(file, *cd[k++].line);
    for (int i = 0; i < 5; ++i) o.ctc[i] = r.real(col_b(i), col_e(i), "C_Tc," + std::to_string(i + 1), "E10.5");
  }
  {
    FieldReader r(file, *cd[k++].line);
    o.ctdes_low = r.real(col_b(0), col_e(0), "C_Tdes,low", "E10.5");
    o.ctdes_high = r.real(col_b(1), col_e(1), "C_Tdes,high", "E10.5");
    o.h_des_ft = r.real(col_b(2), col_e(2), "h_des", "E10.5");
    o.ctdes_app = r.real(col_b(3), col_e(3), "C_Tdes,app", "E10.5");
    o.ctdes_ld = r.real(col_b(4), col_e(4), "C_Tdes,ld", "E10.5");
  }
  {
    FieldReader r(file, *cd[k++].line);
    o.v_des_ref_kt = r.real(col_b(0), col_e(0), "V_des,ref", "E10.5", true);
    o.m_des_ref = r.real(col_b(1), col_e(1), "M_des,ref", "E10.5", true);
  }
  {  // fuel (6.4.7)
    FieldReader r(file, *cd[k++].line);
    o.cf1 = r.real(col_b(0), col_e(0), "C_f1", "E10.5");
    o.cf2 = r.real(col_b(1), col_e(1), "C_f2", "E10.5");
  }
  {
    FieldReader r(file, *cd[k++].line);
    o.cf3 = r.real(col_b(0), col_e(0), "C_f3", "E10.5");
    o.cf4 = r.real(col_b(1), col_e(1), "C_f4", "E10.5");
  }
  {
    FieldReader r(file, *cd[k++].line);
    o.cfcr = r.real(col_b(0), col_e(0), "C_fcr", "E10.5");
  }
  {  // ground (6.4.8)
    FieldReader r(file, *cd[k++].line);
    o.tol_m = r.real(col_b(0), col_e(0), "TOL", "E10.5");
    o.ldl_m = r.real(col_b(1), col_e(1), "LDL", "E10.5");
    o.span_m = r.real(col_b(2), col_e(2), "span", "E10.5");
    o.length_m = r.real(col_b(3), col_e(3), "length", "E10.5");
  }
  // Validation (3.4, 3.5, 3.6): reject what the model cannot use.
  auto bad = [&](int cd_index, int b, int e, const std::string& field, const std::string& expected) {
    FieldReader(file, *cd[cd_index].line).fail(b, e, field, expected);
  };
  if (!(o.m_min_t > 0)) bad(1, col_b(1), col_e(1), "m_min", "a positive mass");
  if (!(o.m_min_t <= o.m_ref_t)) bad(1, col_b(1), col_e(1), "m_min", "a minimum mass m_min <= m_ref");
  if (!(o.m_ref_t <= o.m_max_t)) bad(1, col_b(2), col_e(2), "m_max", "a maximum mass m_max >= m_ref");
  if (!(o.m_max_t > o.m_min_t)) bad(1, col_b(2), col_e(2), "m_max", "a maximum mass m_max > m_min");
  if (!(o.s_m2 > 0)) bad(3, col_b(0), col_e(0), "S", "a positive wing area");
  if (!(o.h_mo_ft > 0)) bad(2, col_b(2), col_e(2), "h_MO", "a positive altitude");
  // The performance-table grid and the atmosphere need a bounded altitude (a fuzzed h_MO of 1e99 ft
  // overflowed the flight-level int; 1e7 ft gave zero density and infinite drag).
  if (!(o.h_mo_ft <= 100000)) bad(2, col_b(2), col_e(2), "h_MO", "an altitude of at most 100,000 ft");
  if (!(o.vmo_kt > 0)) bad(2, col_b(0), col_e(0), "VMO", "a positive speed");
  if (!(o.mmo > 0 && o.mmo < 1)) bad(2, col_b(1), col_e(1), "MMO", "a Mach number in (0, 1)");
  for (int i = 0; i < 5; ++i)
    if (!(o.config[i].vstall_kt > 0)) bad(4 + i, cfg_b(0), cfg_e(0), std::string("Vstall,") + phases[i], "a positive stall speed");
  if (!(o.config[0].cd0 > 0)) bad(4, cfg_b(1), cfg_e(1), "C_D0,CR", "a positive drag coefficient");
  if (!(o.config[0].cd2 > 0)) bad(4, cfg_b(2), cfg_e(2), "C_D2,CR", "a positive drag coefficient");
  if (o.engine != EngineType::Piston && !(o.cf2 != 0)) bad(18, col_b(1), col_e(1), "C_f2", "a non-zero coefficient");
  if (o.engine != EngineType::Piston && !(o.cf4 != 0)) bad(19, col_b(1), col_e(1), "C_f4", "a non-zero coefficient");
  if (!(o.ctc[1] != 0)) bad(15, col_b(1), col_e(1), "C_Tc,2", "a non-zero coefficient");
  stall_order_warnings(o, file, cfg_lines, warnings);
  return o;
}

Opf load_opf(const std::filesystem::path& path) { return parse_opf(read_file(path), path.string()); }

}  // namespace badatp
