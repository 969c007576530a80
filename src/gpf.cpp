// BADA.GPF reader (BADA 3.7 section 6.8) and the mapping onto Globals (section 5).
#include "badatp/loader/gpf.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "fields.hpp"

namespace badatp {
namespace {
using detail::FieldReader;
using detail::Line;
using detail::upper;

// 'CD', 1X, A15, 1X, A7, 1X, A16, 1X, A29, 1X, E10.5 (6.8.3): 1-based columns.
constexpr int kNameB = 4, kNameE = 18, kFlightB = 20, kFlightE = 26, kEngB = 28, kEngE = 43, kPhB = 45,
              kPhE = 73, kValB = 75, kValE = 84;

std::vector<std::string> split_list(const std::string& s) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : s) {
    if (c == ',' || c == ' ' || c == '/' || c == ';') {
      if (!cur.empty()) out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  if (!cur.empty()) out.push_back(cur);
  return out;
}

template <class T>
void add_unique(std::vector<T>& v, T x) {
  if (std::find(v.begin(), v.end(), x) == v.end()) v.push_back(x);
}

bool engine_token(const std::string& t, std::vector<EngineType>& out) {
  const std::string u = upper(t);
  if (u == "JET" || u == "J" || u == "JETS") add_unique(out, EngineType::Jet);
  else if (u == "TURBO" || u == "TURBOPROP" || u == "TURBOPROPS" || u == "TP" || u == "T" || u == "TRB" || u == "TURB")
    add_unique(out, EngineType::Turboprop);
  else if (u == "PISTON" || u == "PISTONS" || u == "PIST" || u == "PST" || u == "P" || u == "PIS")
    add_unique(out, EngineType::Piston);
  else if (u == "ALL" || u == "*") {
    add_unique(out, EngineType::Jet);
    add_unique(out, EngineType::Turboprop);
    add_unique(out, EngineType::Piston);
  } else {
    return false;
  }
  return true;
}

bool phase_token(const std::string& t, std::vector<GpfPhase>& out) {
  const std::string u = upper(t);
  static const struct {
    const char* name;
    GpfPhase p;
  } names[] = {{"TO", GpfPhase::TO},     {"IC", GpfPhase::IC},     {"CL", GpfPhase::CL},   {"CR", GpfPhase::CR},
               {"DES", GpfPhase::DES},   {"DS", GpfPhase::DES},    {"HOLD", GpfPhase::HOLD}, {"HO", GpfPhase::HOLD},
               {"APP", GpfPhase::APP},   {"AP", GpfPhase::APP},    {"LND", GpfPhase::LND}, {"LD", GpfPhase::LND},
               {"LAND", GpfPhase::LND},  {"GND", GpfPhase::GND},   {"GD", GpfPhase::GND},  {"GROUND", GpfPhase::GND}};
  if (u == "ALL" || u == "*") {
    for (int i = 0; i <= static_cast<int>(GpfPhase::GND); ++i) add_unique(out, static_cast<GpfPhase>(i));
    return true;
  }
  for (const auto& n : names)
    if (u == n.name) {
      add_unique(out, n.p);
      return true;
    }
  return false;
}

bool flight_token(const std::string& t, std::vector<FlightClass>& out) {
  const std::string u = upper(t);
  if (u == "CIV" || u == "CIVIL" || u == "C") add_unique(out, FlightClass::Civil);
  else if (u == "MIL" || u == "MILITARY" || u == "M") add_unique(out, FlightClass::Military);
  else if (u == "ALL" || u == "*") {
    add_unique(out, FlightClass::Civil);
    add_unique(out, FlightClass::Military);
  } else {
    return false;
  }
  return true;
}

std::string comment_text(const std::string& t) {
  std::string c = t.size() > 2 ? t.substr(2) : std::string();
  while (!c.empty() && (c.back() == '/' || c.back() == ' ')) c.pop_back();
  return std::string(detail::trim(c));
}
}  // namespace

bool GpfEntry::has(FlightClass f) const { return std::find(flight.begin(), flight.end(), f) != flight.end(); }
bool GpfEntry::has(EngineType e) const { return std::find(engines.begin(), engines.end(), e) != engines.end(); }
bool GpfEntry::has(GpfPhase p) const { return std::find(phases.begin(), phases.end(), p) != phases.end(); }

const char* to_string(GpfPhase p) noexcept {
  switch (p) {
    case GpfPhase::TO: return "to";
    case GpfPhase::IC: return "ic";
    case GpfPhase::CL: return "cl";
    case GpfPhase::CR: return "cr";
    case GpfPhase::DES: return "des";
    case GpfPhase::HOLD: return "hold";
    case GpfPhase::APP: return "app";
    case GpfPhase::LND: return "lnd";
    case GpfPhase::GND: return "gnd";
  }
  return "?";
}

std::vector<const GpfEntry*> Gpf::find(const std::string& name) const {
  std::vector<const GpfEntry*> out;
  for (const auto& e : entries)
    if (detail::iequals(e.name, name)) out.push_back(&e);
  return out;
}

std::vector<const GpfEntry*> Gpf::unknown() const {
  std::vector<const GpfEntry*> out;
  for (const auto& e : entries)
    if (!is_known_gpf_parameter(e.name)) out.push_back(&e);
  return out;
}

namespace {
const char* const kKnown[] = {"acc_long_max", "acc_norm_max", "ang_bank_nom", "ang_bank_max", "C_des_exp",
                              "C_th_to",      "C_th_cr",      "H_max_to",     "H_max_ic",     "H_max_app",
                              "H_max_ld",     "C_v_min",      "C_v_min_to",   "V_cl_1",       "V_cl_2",
                              "V_cl_3",       "V_cl_4",       "V_cl_5",       "V_cl_6",       "V_cl_7",
                              "V_cl_8",       "V_des_1",      "V_des_2",      "V_des_3",      "V_des_4",
                              "V_des_5",      "V_des_6",      "V_des_7",      "V_hold_1",     "V_hold_2",
                              "V_hold_3",     "V_hold_4",     "V_backtrack",  "V_taxi",       "V_apron",
                              "V_gate",       "C_red_piston", "C_red_turbo",  "C_red_jet"};
}

bool is_known_gpf_parameter(const std::string& name) {
  for (const char* k : kKnown)
    if (detail::iequals(name, k)) return true;
  return false;
}

namespace {

/// A class-list field (flight, engine or phase classes): at least one token, each one `token` knows.
template <class T>
void read_class_list(const FieldReader& r, int b, int e, const std::string& text, const std::string& field,
                     const char* expected, bool (*token)(const std::string&, std::vector<T>&), std::vector<T>& out) {
  const auto toks = split_list(text);
  if (toks.empty()) r.fail(b, e, field, expected);
  for (const auto& x : toks)
    if (!token(x, out)) r.fail(b, e, field, expected);
}

/// A parameter line (6.8.3): 'CD', 1X, A15, 1X, A7, 1X, A16, 1X, A29, 1X, E10.5, with the comment line before it.
GpfEntry read_parameter_line(const std::string& file, const Line& l, const std::string& comment) {
  FieldReader r(file, l);
  GpfEntry e;
  e.line = l.number;
  e.comment = comment;
  e.name = r.text(kNameB, kNameE);
  if (e.name.empty()) r.fail(kNameB, kNameE, "parameter name", "a parameter name (A15)");
  e.flight_text = r.text(kFlightB, kFlightE);
  e.engine_text = r.text(kEngB, kEngE);
  e.phase_text = r.text(kPhB, kPhE);
  e.value_text = r.text(kValB, kValE);
  const std::string what = " of parameter " + e.name;
  read_class_list(r, kFlightB, kFlightE, e.flight_text, "flight class" + what, "'civ', 'mil' or 'civ,mil' (A7)", flight_token,
                  e.flight);
  read_class_list(r, kEngB, kEngE, e.engine_text, "engine class" + what, "a list of 'jet', 'turbo', 'piston' (A16)",
                  engine_token, e.engines);
  read_class_list(r, kPhB, kPhE, e.phase_text, "phase" + what,
                  "a list of 'to', 'ic', 'cl', 'cr', 'des', 'hold', 'app', 'lnd', 'gnd' (A29)", phase_token, e.phases);
  e.value = r.real(kValB, kValE, e.name, "E10.5");
  // Anything beyond the value field other than the '/' terminator is a misplaced value.
  const std::string rest(detail::trim(detail::columns(l.text, kValE + 1, 1000)));
  if (!rest.empty() && rest != "/")
    r.fail(kValB, static_cast<int>(l.text.size()), e.name, "a number in E10.5 format in columns 75-84");
  return e;
}

}  // namespace

Gpf parse_gpf(const std::string& text, const std::string& file) {
  const auto lines = detail::split_nonblank_lines(text, file, "BADA.GPF (BADA 3.7 section 6.8)");
  Gpf g;
  bool fi = false;
  std::string last_comment;
  for (const auto& l : lines) {
    const std::string& t = l.text;
    if (t.compare(0, 2, "FI") == 0) {
      fi = true;
      break;
    }
    if (t.compare(0, 2, "CC") == 0) {
      if (auto d = detail::date_after(t, "Creation_date:"); !d.empty()) g.creation_date = d;
      if (auto d = detail::date_after(t, "Modification_date:"); !d.empty()) g.modification_date = d;
      last_comment = comment_text(t);
      continue;
    }
    if (t.compare(0, 2, "CD") == 0) {
      g.entries.push_back(read_parameter_line(file, l, last_comment));
      continue;
    }
    if (detail::trim(t).empty()) continue;
    throw LoadError(file, l.number, 1, 2, "line type", "'CC', 'CD' or 'FI'", detail::printable(detail::columns(t, 1, 2)));
  }
  if (g.entries.empty())
    throw LoadError(file, lines.back().number, 1, 2, "parameter line", "at least one 'CD' parameter line", "none");
  if (!fi)
    throw LoadError(file, lines.back().number, 1, 2, "FI", "the end-of-file line 'FI'", "end of file (truncated file)");
  return g;
}

Gpf load_gpf(const std::filesystem::path& path) { return parse_gpf(read_file(path), path.string()); }

namespace {
bool only_phases(const GpfEntry& e, std::initializer_list<GpfPhase> ps) {
  if (e.phases.size() != ps.size()) return false;
  for (auto p : ps)
    if (!e.has(p)) return false;
  return true;
}

/// The labels of the parameters to_globals has set (for the notes on those absent).
using Found = std::vector<std::string>;

void set(Found& found, const std::string& label, double& dst, double v) {
  dst = v;
  found.push_back(label);
}

/// The parameters that map onto one Globals member whatever their classes (5.4 - 5.11), in the
/// order of the notes on those absent; V_cl_n and V_des_n (5.8) are mapped apart.
struct ScalarParameter {
  const char* name;  ///< as EUROCONTROL's BADA.GPF spells it (matched case-insensitively)
  double Globals::*to;
};
constexpr ScalarParameter kScalarParameters[] = {
    {"C_des_exp", &Globals::c_des_exp},       {"C_th_to", &Globals::c_th_to},         {"C_th_cr", &Globals::c_tcr},
    {"H_max_to", &Globals::h_max_to_ft},      {"H_max_ic", &Globals::h_max_ic_ft},    {"H_max_app", &Globals::h_max_ap_ft},
    {"H_max_ld", &Globals::h_max_ld_ft},      {"C_v_min", &Globals::c_vmin},          {"C_v_min_to", &Globals::c_vmin_to},
    {"V_hold_1", &Globals::v_hold1_kt},       {"V_hold_2", &Globals::v_hold2_kt},     {"V_hold_3", &Globals::v_hold3_kt},
    {"V_hold_4", &Globals::m_hold4},          {"V_backtrack", &Globals::v_backtrack_kt}, {"V_taxi", &Globals::v_taxi_kt},
    {"V_apron", &Globals::v_apron_kt},        {"V_gate", &Globals::v_gate_kt},        {"C_red_piston", &Globals::c_red_piston},
    {"C_red_turbo", &Globals::c_red_turbo},   {"C_red_jet", &Globals::c_red_jet}};

/// The labels of the class-dependent parameters (5.2, 5.3), in the order of the notes.
constexpr const char* kClassLabels[] = {"acc_long_max civ",        "acc_norm_max civ",      "ang_bank_nom civ to,lnd",
                                        "ang_bank_nom civ others", "ang_bank_nom mil",      "ang_bank_max civ to,lnd",
                                        "ang_bank_max civ hold",   "ang_bank_max civ others", "ang_bank_max mil"};

/// ang_bank_nom / ang_bank_max (5.3): military, or civil by phase (take-off and landing, holding
/// (maximum only), the others).
void map_bank_angle(const GpfEntry& e, bool nom, Globals& g, Found& found) {
  const bool civ = e.has(FlightClass::Civil), mil = e.has(FlightClass::Military);
  if (mil && !civ) {
    set(found, nom ? "ang_bank_nom mil" : "ang_bank_max mil", nom ? g.phi_nom_mil_deg : g.phi_max_mil_deg, e.value);
  } else if (civ) {
    if (only_phases(e, {GpfPhase::TO, GpfPhase::LND}))
      set(found, nom ? "ang_bank_nom civ to,lnd" : "ang_bank_max civ to,lnd",
          nom ? g.phi_nom_civ_to_ld_deg : g.phi_max_civ_to_ld_deg, e.value);
    else if (!nom && only_phases(e, {GpfPhase::HOLD}))
      set(found, "ang_bank_max civ hold", g.phi_max_civ_hold_deg, e.value);
    else
      set(found, nom ? "ang_bank_nom civ others" : "ang_bank_max civ others",
          nom ? g.phi_nom_civ_others_deg : g.phi_max_civ_others_deg, e.value);
  }
}

/// One entry onto its Globals member; false when the name maps onto none.
bool map_entry(const GpfEntry& e, Globals& g, Found& found) {
  const std::string n = upper(e.name);
  const bool civ = e.has(FlightClass::Civil);
  if (n == "ACC_LONG_MAX" && civ) set(found, "acc_long_max civ", g.a_l_max_civ_fps2, e.value);
  else if (n == "ACC_NORM_MAX" && civ) set(found, "acc_norm_max civ", g.a_n_max_civ_fps2, e.value);
  else if (n == "ANG_BANK_NOM" || n == "ANG_BANK_MAX") map_bank_angle(e, n == "ANG_BANK_NOM", g, found);
  else if (n.size() == 6 && n.compare(0, 5, "V_CL_") == 0 && n[5] >= '1' && n[5] <= '8')
    set(found, e.name, g.v_dcl_kt[static_cast<std::size_t>(n[5] - '1')], e.value);
  else if (n.size() == 7 && n.compare(0, 6, "V_DES_") == 0 && n[6] >= '1' && n[6] <= '7')
    set(found, e.name, g.v_ddes_kt[static_cast<std::size_t>(n[6] - '1')], e.value);
  else {
    for (const auto& p : kScalarParameters)
      if (n == upper(p.name)) {
        set(found, p.name, g.*p.to, e.value);
        return true;
      }
    return false;
  }
  return true;
}

/// A note for each parameter to_globals did not find (its default kept).
void absent_notes(const Found& found, std::vector<std::string>& notes) {
  auto has = [&](const std::string& s) {
    return std::any_of(found.begin(), found.end(), [&](const std::string& f) { return detail::iequals(f, s); });
  };
  auto note = [&](const std::string& x) {
    if (!has(x)) notes.push_back("BADA.GPF: parameter '" + x + "' absent, default kept");
  };
  for (const char* x : kClassLabels) note(x);
  for (const auto& p : kScalarParameters) note(p.name);
  for (int i = 1; i <= 8; ++i) note("V_cl_" + std::to_string(i));
  for (int i = 1; i <= 7; ++i) note("V_des_" + std::to_string(i));
}
}  // namespace

Globals to_globals(const Gpf& gpf, std::vector<std::string>* notes) {
  Globals g;
  Found found;
  for (const auto& e : gpf.entries)
    if (!map_entry(e, g, found) && notes && !is_known_gpf_parameter(e.name))
      notes->push_back("BADA.GPF:" + std::to_string(e.line) + ": unknown parameter '" + e.name + "' kept, not mapped");
  if (notes) absent_notes(found, *notes);
  return g;
}

namespace {
using F = FlightClass;
using E = EngineType;
using P = GpfPhase;

/// Appends the entries of BADA.GPF, in the order and with the classes of EUROCONTROL's file.
struct GpfEntries {
  std::vector<GpfEntry>& out;
  const std::vector<F> civ{F::Civil}, mil{F::Military}, milciv{F::Military, F::Civil}, civmil{F::Civil, F::Military};
  const std::vector<E> all{E::Jet, E::Turboprop, E::Piston}, jet{E::Jet}, tp{E::Turboprop, E::Piston},
      jt{E::Jet, E::Turboprop}, pst{E::Piston}, turbo{E::Turboprop};
  const std::vector<P> all_air{P::TO, P::IC, P::CL, P::CR, P::DES, P::HOLD, P::APP, P::LND};

  void add(const char* comment, const char* name, std::vector<F> f, std::vector<E> e, std::vector<P> p, double v) {
    GpfEntry x;
    x.comment = comment;
    x.name = name;
    x.flight = std::move(f);
    x.engines = std::move(e);
    x.phases = std::move(p);
    x.value = v;
    out.push_back(std::move(x));
  }

  /// 5.2 maximum accelerations, 5.3 bank angles.
  void accelerations_and_bank_angles(const Globals& g) {
    add("max. long. acc.  [fps2]", "acc_long_max", civ, all, all_air, g.a_l_max_civ_fps2);
    add("max. norm. acc.  [fps2]", "acc_norm_max", civ, all, all_air, g.a_n_max_civ_fps2);
    add("nom. bank angle  [deg]", "ang_bank_nom", civ, all, {P::TO, P::LND}, g.phi_nom_civ_to_ld_deg);
    add("nom. bank angle  [deg]", "ang_bank_nom", civ, all, {P::IC, P::CL, P::CR, P::DES, P::HOLD, P::APP}, g.phi_nom_civ_others_deg);
    add("nom. bank angle  [deg]", "ang_bank_nom", mil, all, all_air, g.phi_nom_mil_deg);
    add("max. bank angle  [deg]", "ang_bank_max", civ, all, {P::TO, P::LND}, g.phi_max_civ_to_ld_deg);
    add("max. bank angle  [deg]", "ang_bank_max", civ, all, {P::HOLD}, g.phi_max_civ_hold_deg);
    add("max. bank angle  [deg]", "ang_bank_max", civ, all, {P::IC, P::CL, P::CR, P::DES, P::APP}, g.phi_max_civ_others_deg);
    add("max. bank angle  [deg]", "ang_bank_max", mil, all, all_air, g.phi_max_mil_deg);
  }

  /// 5.4 expedited descent, 5.5 thrust factors, 5.6 configuration altitudes, 5.7 minimum speeds.
  void thrust_altitudes_and_minimum_speeds(const Globals& g) {
    add("exp. desc. fact. [-]", "C_des_exp", civmil, all, {P::DES}, g.c_des_exp);
    add("to thrust factor [-]", "C_th_to", milciv, all, {P::TO}, g.c_th_to);
    add("cr thrust factor [-]", "C_th_cr", milciv, all, {P::CR}, g.c_tcr);
    add("max alt for to  [ft]", "H_max_to", milciv, all, {P::TO}, g.h_max_to_ft);
    add("max alt for ic  [ft]", "H_max_ic", milciv, all, {P::IC}, g.h_max_ic_ft);
    add("max alt for app  [ft]", "H_max_app", milciv, all, {P::APP}, g.h_max_ap_ft);
    add("max alt for ld  [ft]", "H_max_ld", milciv, all, {P::LND}, g.h_max_ld_ft);
    add("min speed coef.  [-]", "C_v_min", milciv, all, {P::CR, P::IC, P::CL, P::DES, P::HOLD, P::APP, P::LND}, g.c_vmin);
    add("min speed coef.  [-]", "C_v_min_to", milciv, all, {P::TO}, g.c_vmin_to);
  }

  /// 5.8 speed schedule increments: climb (jets, then turboprops and pistons), descent (jets and
  /// turboprops, then pistons).
  void speed_increments(const Globals& g) {
    static const char* const cl_comments[] = {"spd incr FL < 15 [KCAS]", "spd incr FL < 30 [KCAS]", "spd incr FL < 40 [KCAS]",
                                              "spd incr FL < 50 [KCAS]", "spd incr FL < 60 [KCAS]", "spd incr FL < 5  [KCAS]",
                                              "spd incr FL < 10 [KCAS]", "spd incr FL < 15 [KCAS]"};
    static const char* const cl_names[] = {"V_cl_1", "V_cl_2", "V_cl_3", "V_cl_4", "V_cl_5", "V_cl_6", "V_cl_7", "V_cl_8"};
    for (std::size_t i = 0; i < 8; ++i) add(cl_comments[i], cl_names[i], milciv, i < 5 ? jet : tp, {P::CL}, g.v_dcl_kt[i]);
    static const char* const des_comments[] = {"spd incr FL < 10 [KCAS]", "spd incr FL < 15 [KCAS]", "spd incr FL < 20 [KCAS]",
                                               "spd incr FL < 30 [KCAS]", "spd incr FL < 5  [KCAS]", "spd incr FL < 10 [KCAS]",
                                               "spd incr FL < 15 [KCAS]"};
    static const char* const des_names[] = {"V_des_1", "V_des_2", "V_des_3", "V_des_4", "V_des_5", "V_des_6", "V_des_7"};
    for (std::size_t i = 0; i < 7; ++i) add(des_comments[i], des_names[i], milciv, i < 4 ? jt : pst, {P::DES}, g.v_ddes_kt[i]);
  }

  /// 5.9 holding speeds, 5.10 ground speeds, 5.11 reduced power coefficients.
  void holding_ground_and_reduced_power(const Globals& g) {
    add("hold. spd FL < 140 [KCAS]", "V_hold_1", milciv, all, {P::HOLD}, g.v_hold1_kt);
    add("hold. spd FL < 200 [KCAS]", "V_hold_2", milciv, all, {P::HOLD}, g.v_hold2_kt);
    add("hold. spd FL < 340 [KCAS]", "V_hold_3", milciv, all, {P::HOLD}, g.v_hold3_kt);
    add("hold. spd FL > 340 [M]", "V_hold_4", milciv, all, {P::HOLD}, g.m_hold4);
    add("backtrack spd    [KCAS]", "V_backtrack", milciv, all, {P::GND}, g.v_backtrack_kt);
    add("taxi spd         [KCAS]", "V_taxi", milciv, all, {P::GND}, g.v_taxi_kt);
    add("apron spd        [KCAS]", "V_apron", milciv, all, {P::GND}, g.v_apron_kt);
    add("gate spd         [KCAS]", "V_gate", milciv, all, {P::GND}, g.v_gate_kt);
    add("Piston pow. red. [-]", "C_red_piston", milciv, pst, {P::IC, P::CL}, g.c_red_piston);
    add("Turbo pow. red.  [-]", "C_red_turbo", milciv, turbo, {P::IC, P::CL}, g.c_red_turbo);
    add("Jet power red.   [-]", "C_red_jet", milciv, jet, {P::IC, P::CL}, g.c_red_jet);
  }
};
}  // namespace

Gpf gpf_from_globals(const Globals& g, const std::string& creation_date, const std::string& modification_date) {
  Gpf out;
  out.creation_date = creation_date;
  out.modification_date = modification_date;
  GpfEntries entries{out.entries};
  entries.accelerations_and_bank_angles(g);
  entries.thrust_altitudes_and_minimum_speeds(g);
  entries.speed_increments(g);
  entries.holding_ground_and_reduced_power(g);
  return out;
}

}  // namespace badatp
