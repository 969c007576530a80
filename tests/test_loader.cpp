// Loader tests: every demo and data/ file loads, spot values, round trips, synonyms, database, PTF/PTD.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <set>

#include "badatp/loader.hpp"
#include "loader/helpers.hpp"

using namespace badatp;
using namespace loader_test;

namespace {

const char* const kDemoModels[] = {"BZJT__", "GA____", "J2H___", "J2M___", "J4H___", "TP2M__"};

std::vector<std::string> opf_differences(const Opf& a, const Opf& b) {
  std::vector<std::string> d;
#define CMP(f) \
  if (!(a.f == b.f)) d.push_back(#f);
  CMP(actype) CMP(engine_description) CMP(n_engines) CMP(engine) CMP(wake) CMP(m_ref_t) CMP(m_min_t) CMP(m_max_t)
  CMP(m_pyld_t) CMP(g_w_ft_per_kg) CMP(vmo_kt) CMP(mmo) CMP(h_mo_ft) CMP(h_max_ft) CMP(g_t_ft_per_K)
  CMP(n_drag_data_sets) CMP(s_m2) CMP(c_lbo) CMP(k_buffet) CMP(cm16) CMP(cd0_spoiler) CMP(cd2_spoiler) CMP(cd0_gear)
  CMP(cd2_gear) CMP(gear_unused) CMP(cd0_brakes) CMP(cd2_brakes) CMP(ctc) CMP(ctdes_low) CMP(ctdes_high) CMP(h_des_ft)
  CMP(ctdes_app) CMP(ctdes_ld) CMP(v_des_ref_kt) CMP(m_des_ref) CMP(cf1) CMP(cf2) CMP(cf3) CMP(cf4) CMP(cfcr)
  CMP(tol_m) CMP(ldl_m) CMP(span_m) CMP(length_m) CMP(creation_date) CMP(modification_date)
  for (std::size_t i = 0; i < 5; ++i) {
    CMP(config[i].phase) CMP(config[i].name) CMP(config[i].vstall_kt) CMP(config[i].cd0) CMP(config[i].cd2)
  }
  return d;
}

std::vector<std::string> speeds_differences(const ApfSpeeds& a, const ApfSpeeds& b) {
  std::vector<std::string> d;
  CMP(version) CMP(engine) CMP(mass_class) CMP(v_cl1_kt) CMP(v_cl2_kt) CMP(m_cl) CMP(v_cr1_kt) CMP(v_cr2_kt) CMP(m_cr)
  CMP(m_des) CMP(v_des2_kt) CMP(v_des1_kt) CMP(model)
  return d;
}

std::vector<std::string> apf_differences(const Apf& a, const Apf& b) {
  std::vector<std::string> d;
  CMP(company) CMP(mass_range_comment) CMP(creation_date) CMP(modification_date) CMP(other_companies.size())
  for (std::size_t i = 0; i < 3; ++i)
    for (const auto& x : speeds_differences(a.speeds[i], b.speeds[i])) d.push_back("speeds[" + std::to_string(i) + "]." + x);
  return d;
}

std::vector<std::string> gpf_differences(const Gpf& a, const Gpf& b) {
  std::vector<std::string> d;
  CMP(creation_date) CMP(modification_date) CMP(entries.size())
  for (std::size_t i = 0; i < std::min(a.entries.size(), b.entries.size()); ++i) {
    CMP(entries[i].name) CMP(entries[i].flight) CMP(entries[i].engines) CMP(entries[i].phases) CMP(entries[i].value)
    CMP(entries[i].comment)
  }
#undef CMP
  return d;
}

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

}  // namespace

TEST_CASE("every demo aircraft loads (OPF + APF)", "[loader][demo]") {
  for (const char* m : kDemoModels) {
    INFO("model " << m);
    std::vector<LoadWarning> w;
    const Opf o = parse_opf(demo_text(std::string(m) + ".OPF"), std::string(m) + ".OPF", w);
    const Apf a = parse_apf(demo_text(std::string(m) + ".APF"), std::string(m) + ".APF", w);
    CHECK(o.actype == m);
    CHECK(a.nominal().model == m);
    CHECK(a.company == "Default Company");
    for (const auto& x : w) WARN(x.to_string());
  }
}

TEST_CASE("demo J2M___ spot values from the file text", "[loader][demo]") {
  const Opf o = load_opf(demo_dir() / "J2M___.OPF");
  CHECK(o.ctc[0] == 0.13899E+06);
  CHECK(o.ctc[2] == 0.10941E-09);
  CHECK(o.engine == EngineType::Jet);
  CHECK(o.n_engines == 2);
  CHECK(o.wake == 'M');
  CHECK(o.engine_description == "Medium twin jet with XXX engines");
  CHECK(o.m_ref_t == 58.0);
  CHECK(o.m_min_t == 34.82);
  CHECK(o.g_t_ft_per_K == -38.85);
  CHECK(o.s_m2 == 91.09);
  CHECK(o.config[3].phase == "AP");
  CHECK(o.config[3].name == "Flap15");
  CHECK(o.config[3].cd0 == 0.0477);
  CHECK(o.cd0_gear == 0.0228);
  CHECK(o.cfcr == 0.97905);
  CHECK(o.creation_date == "Apr 30 2002");
  CHECK(o.modification_date == "Jan 09 2009");
  const Apf a = load_apf(demo_dir() / "J2M___.APF");
  CHECK(a.nominal().v_cl1_kt == 290);
  CHECK(a.nominal().m_cl == Approx(0.74));
  CHECK(a.nominal().v_cr2_kt == 280);
  CHECK(a.modification_date == "Mar 05 2009");
  CHECK(a.mass_range_comment.rfind("LO= 034.82", 0) == 0);
  const Opf tp = load_opf(demo_dir() / "TP2M__.OPF");
  CHECK(tp.engine == EngineType::Turboprop);
  const Opf ga = load_opf(demo_dir() / "GA____.OPF");
  CHECK(ga.engine == EngineType::Piston);
}

TEST_CASE("manual A306 (data/) spot values", "[loader]") {
  std::vector<LoadWarning> w;
  const Opf o = parse_opf(data_text("A306__.OPF"), "A306__.OPF", w);
  CHECK(w.empty());
  CHECK(o.actype == "A306__");
  CHECK(o.cfcr == 1.038);
  CHECK(o.ctc[0] == 0.304E+06);
  CHECK(o.g_t_ft_per_K == -67.0);
  CHECK(o.wake == 'H');
  CHECK(o.config[4].vstall_kt == 97.0);
  CHECK(o.cd0_gear == 0.0225);
  const Apf a = parse_apf(data_text("A306__.APF"), "A306__.APF");
  CHECK(a.nominal().version == "B4_622");
  CHECK(a.speeds[2].engine == "PW4158C");
  CHECK(a.nominal().v_des1_kt == 250);
  CHECK(a.nominal().m_des == Approx(0.79));
}

TEST_CASE("GPF: manual and demo files map onto Globals", "[loader][gpf][demo]") {
  const Gpf manual = load_gpf(data_dir() / "BADA.GPF");
  const Gpf demo = load_gpf(demo_dir() / "BADA.GPF");
  CHECK(manual.entries.size() == 44);
  CHECK(demo.entries.size() == 44);
  std::vector<std::string> notes;
  const Globals gm = to_globals(manual, &notes);
  INFO(joined(notes));
  CHECK(notes.empty());
  CHECK(gm.c_red_turbo == 0.25);  // ".250000+00": Fortran exponent without 'E'
  CHECK(gm.c_red_jet == 0.15);
  CHECK(gm.c_red_piston == 0.0);
  CHECK(gm.c_des_exp == 1.6);
  CHECK(gm.phi_nom_civ_others_deg == 35);
  CHECK(gm.phi_max_civ_hold_deg == 35);
  CHECK(gm.phi_max_mil_deg == 70);
  CHECK(gm.v_dcl_kt[7] == 35);
  CHECK(gm.v_ddes_kt[6] == 20);
  CHECK(gm.m_hold4 == 0.83);
  CHECK(gm.h_max_ap_ft == 8000);
  CHECK(gm.c_vmin_to == 1.2);
  CHECK(gm.v_gate_kt == 5);
  const Globals gd = to_globals(demo);
  // The demo GPF differs from the manual in one value: the civil nominal bank angle outside TO/LD.
  CHECK(gd.phi_nom_civ_others_deg == 30);
  CHECK(gd.c_red_turbo == 0.25);
  std::vector<std::string> diff;
  for (std::size_t i = 0; i < 44; ++i)
    if (manual.entries[i].value != demo.entries[i].value)
      diff.push_back(manual.entries[i].name + " " + manual.entries[i].phase_text);
  CHECK(diff == std::vector<std::string>{"ang_bank_nom ic,cl,cr,des,hold,app"});
  // Entry details.
  const auto bank = demo.find("ANG_BANK_MAX");
  REQUIRE(bank.size() == 4);
  CHECK(bank[1]->has(GpfPhase::HOLD));
  CHECK(bank[1]->phases.size() == 1);
  CHECK(bank[3]->has(FlightClass::Military));
  CHECK(bank[0]->engines == std::vector<EngineType>{EngineType::Jet, EngineType::Turboprop, EngineType::Piston});
  CHECK(demo.entries[0].comment == "max. long. acc.  [fps2]");
  CHECK(demo.entries[0].line == 25);
  CHECK(demo.modification_date == "Mar 30 2015");
  // gpf_from_globals maps back onto the same Globals.
  const Globals back = to_globals(gpf_from_globals(gm));
  CHECK(gpf_differences(parse_gpf(format_gpf(gpf_from_globals(gm)), "x"), manual).size() <= 3);  // dates, C_red texts
  CHECK(back.phi_nom_civ_others_deg == gm.phi_nom_civ_others_deg);
  CHECK(back.v_ddes_kt == gm.v_ddes_kt);
  CHECK(back.c_red_turbo == gm.c_red_turbo);
}

TEST_CASE("GPF: upper-case / abbreviated engine classes and unknown parameters are kept", "[loader][gpf]") {
  std::string t = data_text("BADA.GPF");
  t = replace_first(t, "CD C_red_jet       mil,civ jet      ", "CD C_red_jet       MIL,CIV JET      ");
  t = replace_first(t, "CD C_red_turbo     mil,civ turbo    ", "CD C_red_turbo     mil,civ TP       ");
  t = replace_first(t, "CD C_red_piston    mil,civ piston   ", "CD C_red_piston    mil,civ PISTON   ");
  t = replace_first(t, "CD acc_long_max    civ     jet,turbo,piston", "CD acc_long_max    civ     JET,TURBOPROP,P ");
  // A parameter this library does not know: kept as a raw entry.
  const std::string extra = std::string("CD V_future_x") + std::string(6, ' ') + "civ     " + "jet" + std::string(14, ' ') +
                            "cr" + std::string(28, ' ') + ".12500E+01 /";
  REQUIRE(extra.size() == 86);
  t = replace_first(t, "FI====", extra + "\nFI====");
  const Gpf g = parse_gpf(t, "BADA.GPF");
  REQUIRE(g.entries.size() == 45);
  CHECK(g.entries[0].engines.size() == 3);
  CHECK(g.find("C_red_turbo").at(0)->engines == std::vector<EngineType>{EngineType::Turboprop});
  CHECK(g.find("c_red_jet").at(0)->has(FlightClass::Military));
  const auto unk = g.unknown();
  REQUIRE(unk.size() == 1);
  CHECK(unk[0]->name == "V_future_x");
  CHECK(unk[0]->value == 1.25);
  CHECK(unk[0]->line == 112);
  CHECK(unk[0]->phase_text == "cr");
  std::vector<std::string> notes;
  const Globals gl = to_globals(g, &notes);
  CHECK(gl.c_red_turbo == 0.25);
  REQUIRE(notes.size() == 1);
  CHECK(notes[0].find("V_future_x") != std::string::npos);
}

TEST_CASE("round trip read -> write -> read: every demo and data/ OPF, APF, GPF", "[loader][writer][demo]") {
  std::vector<std::pair<fs::path, std::string>> files;
  for (const char* m : kDemoModels) {
    files.emplace_back(demo_dir(), std::string(m) + ".OPF");
    files.emplace_back(demo_dir(), std::string(m) + ".APF");
  }
  files.emplace_back(demo_dir(), "BADA.GPF");
  files.emplace_back(data_dir(), "A306__.OPF");
  files.emplace_back(data_dir(), "A306__.APF");
  files.emplace_back(data_dir(), "BADA.GPF");
  for (const auto& [dir, name] : files) {
    INFO(dir / name);
    const std::string text = read_file(dir / name);
    const std::string ext = name.substr(name.size() - 3);
    if (ext == "OPF") {
      const Opf a = parse_opf(text, name);
      const std::string w = format_opf(a);
      INFO(w);
      const Opf b = parse_opf(w, name + " (written)");
      CHECK(joined(opf_differences(a, b)) == "");
      CHECK(format_opf(b) == w);  // stable
      if (dir == demo_dir() || name == "A306__.OPF") {
        // The data lines are written exactly as in the files.
        auto lt = split(text), lw = split(w);
        std::vector<std::string> dt, dw;
        for (const auto& l : lt)
          if (l.rfind("CD", 0) == 0) dt.push_back(l);
        for (const auto& l : lw)
          if (l.rfind("CD", 0) == 0) dw.push_back(l);
        CHECK(dt == dw);
      }
    } else if (ext == "APF") {
      const Apf a = parse_apf(text, name);
      const std::string w = format_apf(a);
      INFO(w);
      const Apf b = parse_apf(w, name + " (written)");
      CHECK(joined(apf_differences(a, b)) == "");
      std::vector<std::string> dt, dw;
      for (const auto& l : split(text))
        if (l.rfind("CD", 0) == 0) dt.push_back(l);
      for (const auto& l : split(w))
        if (l.rfind("CD", 0) == 0) dw.push_back(l);
      CHECK(dt == dw);
    } else {
      const Gpf a = parse_gpf(text, name);
      const std::string w = format_gpf(a);
      INFO(w);
      const Gpf b = parse_gpf(w, name + " (written)");
      CHECK(joined(gpf_differences(a, b)) == "");
      if (dir == demo_dir()) CHECK(w == text);  // demo GPF: byte-identical
    }
  }
}

TEST_CASE("writer: a tweaked APF speed survives the round trip", "[loader][writer]") {
  Apf a = parse_apf(data_text("A306__.APF"), "A306__.APF");
  a.speeds[1].v_cr2_kt = 320;
  a.speeds[1].m_cr = 0.80;
  const Apf b = parse_apf(format_apf(a), "A306__.APF");
  CHECK(b.nominal().v_cr2_kt == 320);
  CHECK(b.nominal().m_cr == Approx(0.80));
  CHECK(format_e10_5(0.13899E+06) == ".13899E+06");
  CHECK(format_e10_5(-38.85) == "-.3885E+02");
  CHECK(format_e10_5(0.0) == ".00000E+00");
  CHECK(format_e10_5(0.10941E-09) == ".10941E-09");
  CHECK(format_e10_5(99999.5) == ".10000E+06");
}

TEST_CASE("tolerance: CRLF, Latin-1 comments, any number of '=', no trailing '/'", "[loader]") {
  std::string t = data_text("A306__.OPF");
  std::string crlf;
  for (char c : t) {
    if (c == '\n') crlf += '\r';
    crlf += c;
  }
  CHECK(parse_opf(crlf, "crlf.OPF").cfcr == 1.038);
  std::string odd = replace_first(t, "CC====== Mass (t) ====================================================/", "CC= Mass (t) =");
  odd = replace_first(odd, "CC====== Ground ======================================================/", "CC=============== Ground");
  odd = replace_first(odd, "CC  Airbus A300-B4-622 with PW4158 engines", "CC  Airbus A300-B4-622 \xE9quip\xE9 PW4158 ");
  // Lines without the '/' terminator and trailing blanks.
  auto lines = split(odd);
  for (auto& l : lines)
    if (!l.empty() && l.back() == '/') {
      l.pop_back();
      while (!l.empty() && l.back() == ' ') l.pop_back();
    }
  const Opf o = parse_opf(join(lines), "odd.OPF");
  CHECK(o.m_ref_t == 140.0);
  CHECK(o.tol_m == 2362.0);
  CHECK(o.engine_description.find("\xE9quip\xE9") != std::string::npos);
  // Fortran exponent without 'E' in an OPF field, and blank unused fields.
  std::string f = set_cols(t, 56, 8, 17, ".103800+01");
  f = set_cols(f, 56, 21, 69, "");
  CHECK(parse_opf(f, "f.OPF").cfcr == 1.038);
  // The demo APF has no final newline; the data/ APF has one.
  CHECK(parse_apf(demo_text("J2M___.APF"), "J2M___.APF").nominal().v_cr1_kt == 250);
}

TEST_CASE("stall-speed ordering is a warning, not an error", "[loader]") {
  // IC stall speed above the clean one.
  const std::string t = set_cols(data_text("A306__.OPF"), 30, 21, 30, ".16000E+03");
  std::vector<LoadWarning> w;
  const Opf o = parse_opf(t, "A306__.OPF", w);
  CHECK(o.config[1].vstall_kt == 160);
  REQUIRE(w.size() == 1);
  INFO(w[0].to_string());
  CHECK(w[0].line == 30);
  CHECK(w[0].col_begin == 21);
  CHECK(w[0].col_end == 30);
  CHECK(w[0].field == "Vstall,IC");
  CHECK(w[0].to_string().rfind("A306__.OPF:30:21-30: field 'Vstall,IC': stall speed 160 kt exceeds Vstall,CR", 0) == 0);
  CHECK(check_opf(o, "x").size() == 1);
  CHECK(check_opf(parse_opf(data_text("A306__.OPF"), "a"), "a").empty());
}

TEST_CASE("SYNONYM.NEW: demo (ICAO Y/N column) and manual (old code column)", "[loader][synonym][demo]") {
  const SynonymFile d = parse_synonym_new(demo_text("SYNONYM.NEW"), "SYNONYM.NEW");
  CHECK(d.entries.size() == 130 + 6);
  CHECK(d.modification_date == "Nov 24 2020");
  const auto it = std::find_if(d.entries.begin(), d.entries.end(), [](const SynonymEntry& e) { return e.code == "A320"; });
  REQUIRE(it != d.entries.end());
  CHECK(it->file == "J2M___");
  CHECK(it->manufacturer == "AIRBUS");
  CHECK(it->model == "A320-231");
  CHECK(it->support == '*');
  REQUIRE(it->icao.has_value());
  CHECK(*it->icao);
  CHECK(it->old_code.empty());
  const auto bz = std::find_if(d.entries.begin(), d.entries.end(), [](const SynonymEntry& e) { return e.code == "BZJT"; });
  REQUIRE(bz != d.entries.end());
  CHECK(bz->direct());
  CHECK(bz->icao == false);
  CHECK(bz->model == "Business jet");
  const SynonymFile m = parse_synonym_new(data_text("SYNONYM.NEW"), "SYNONYM.NEW");
  REQUIRE(m.entries.size() == 1);
  CHECK(m.entries[0].code == "A306");
  CHECK(m.entries[0].file == "A306__");
  CHECK(m.entries[0].old_code == "A306");
  CHECK(m.entries[0].model == "A300B4-600");
  CHECK_FALSE(m.entries[0].icao.has_value());
  CHECK(m.entries[0].line == 18);
}

TEST_CASE("SYNONYM.LST and SYNONYM_ALL.LST (manual layouts)", "[loader][synonym]") {
  const std::string lst =
      "CCCCCCCCCCCCCCCCCCCC SYNONYM.LST CCCCCCCCCCCCCC/\n"
      "CC          Creation_date: Mar 26 2002                                /\n"
      "CC          ===== Aircraft List =====                          /\n"
      "- A306__ AIRBUS A300B4-600    A306__      A306\n"
      "- A30B__ AIRBUS A300B4-200    A30B__      A30B    IL76\n"
      "- ATP__  ADVANCED TURBOPROP  ATP__       ATP     G222\n"
      "- B703__ BOEING 707-300      B703__      B703    B720    K35R\r\n"
      "                                           E3TF    E3CF    C135\n"
      "                                           VC10    IL62\n";
  const SynonymFile l = parse_synonym_lst(lst, "SYNONYM.LST");
  REQUIRE(l.entries.size() == 4);
  CHECK(l.creation_date == "Mar 26 2002");
  CHECK(l.entries[0].code == "A306");
  CHECK(l.entries[0].file == "A306__");
  CHECK(l.entries[0].model == "AIRBUS A300B4-600");
  CHECK(l.entries[1].synonyms == std::vector<std::string>{"A30B", "IL76"});
  CHECK(l.entries[2].file == "ATP__");
  CHECK(l.entries[2].model == "ADVANCED TURBOPROP");
  CHECK(l.entries[3].synonyms.size() == 8);
  CHECK(l.entries[3].synonyms.back() == "IL62");

  const std::string all =
      "CCCCCCCCCCCCCCCC SYNONYM_ALL.LST CCCCCCCCCCCCCC/\n"
      "CC          Modification_date: May 22 2003             /\n"
      "CC=====\n"
      "CC          A/C      NAME OR MODEL      MANUFACTURER  FILE      ICAO      ICAO      ICAO\n"
      "CC          A/C      NAME OR MODEL      MANUFACTURER  FILE      CODE      CODE      CODE\n"
      "CC          A/C      NAME OR MODEL      MANUFACTURER  FILE      BADA 3.5  V24       V25\n"
      "CC\n"
      "CD * A10      THUNDERBOLT II      FAIRCHILD      FGTN__      A10A      A10      A10\n"
      "CD - A30B     A300B4-200          AIRBUS      A30B__      EA30      A300      A30B\n";
  const SynonymFile a = parse_synonym_all(all, "SYNONYM_ALL.LST");
  REQUIRE(a.entries.size() == 2);
  CHECK(a.modification_date == "May 22 2003");
  CHECK(a.history_labels == std::vector<std::string>{"BADA 3.5", "V24", "V25"});
  CHECK(a.entries[0].code == "A10");
  CHECK(a.entries[0].model == "THUNDERBOLT II");
  CHECK(a.entries[0].manufacturer == "FAIRCHILD");
  CHECK(a.entries[0].file == "FGTN__");
  CHECK(a.entries[1].history == std::vector<std::string>{"EA30", "A300", "A30B"});
}

TEST_CASE("Database: demo directory, synonym resolution", "[loader][database][demo]") {
  const Database db = Database::open(demo_dir());
  REQUIRE(db.models().size() == 6);
  CHECK(db.models()[0].stem == "BZJT__");
  CHECK_FALSE(db.models()[0].ptf.empty());
  CHECK(db.globals().phi_nom_civ_others_deg == 30);
  CHECK(db.globals_notes().empty());
  const Resolution r = db.resolve("A320");
  CHECK(r.stem == "J2M___");
  CHECK(r.how == ResolvedBy::SynonymNew);
  CHECK(r.via.rfind("SYNONYM.NEW:", 0) == 0);
  CHECK(db.resolve("a320").stem == "J2M___");
  CHECK(db.resolve(" A306 ").stem == "J2H___");
  CHECK(db.resolve("J2M___").how == ResolvedBy::FileStem);
  CHECK(db.resolve("j2m___").stem == "J2M___");
  CHECK(db.resolve("J2M").how == ResolvedBy::SynonymNew);  // the demo lists its generic models too
  CHECK(db.resolve("J2M").stem == "J2M___");
  CHECK(db.resolve("GA").stem == "GA____");
  CHECK(db.resolve("tp2m").stem == "TP2M__");
  CHECK(db.resolve("J2M___.OPF").stem == "J2M___");
  for (const auto& m : db.models()) {
    INFO(m.stem);
    const LoadedModel lm = db.load_checked(m.stem);
    CHECK(lm.model.opf.actype == m.stem);
    for (const auto& w : lm.warnings) WARN(w.to_string());
  }
  const AircraftModel b738 = db.load("B738");
  CHECK(b738.opf.actype == "J2M___");
  CHECK(b738.opf.ctc[0] == 0.13899E+06);
}

TEST_CASE("Database: data/ directory (manual A306), case-insensitive names, old codes", "[loader][database]") {
  const Database db = Database::open(data_dir());
  REQUIRE(db.models().size() == 1);
  const Resolution r = db.resolve("A306");
  CHECK(r.stem == "A306__");
  CHECK(r.how == ResolvedBy::SynonymNew);
  CHECK(db.load("a306__").opf.cfcr == 1.038);
  CHECK(db.globals().c_red_jet == 0.15);

  // Lower-case file names, SYNONYM.NEW with an old code, SYNONYM_ALL.LST history, underscores.
  TempDir d("names");
  d.write("bada.gpf", data_text("BADA.GPF"));
  d.write("f50___.opf", replace_first(data_text("A306__.OPF"), "CD   A306__ ", "CD   F50___ "));
  d.write("F50___.apf", data_text("A306__.APF"));
  d.write("synonym.new", replace_first(data_text("SYNONYM.NEW"), "A306__  A306", "F50___  EA30"));
  d.write("Synonym_All.lst",
          "CC SYNONYM_ALL.LST\nCD - FK50     FOKKER 50           FOKKER      F50___      F27B      FK5O      FK50\n");
  const Database t = Database::open(d.path);
  REQUIRE(t.models().size() == 1);
  CHECK(t.models()[0].stem == "f50___");
  CHECK(t.resolve("F50").how == ResolvedBy::PaddedStem);
  CHECK(t.resolve("F50___").how == ResolvedBy::FileStem);
  CHECK(t.resolve("A306").how == ResolvedBy::SynonymNew);
  CHECK(t.resolve("EA30").how == ResolvedBy::OldCode);
  CHECK(t.resolve("FK50").how == ResolvedBy::SynonymAll);
  CHECK(t.resolve("F27B").how == ResolvedBy::OldCode);
  CHECK(t.resolve("fk5o").stem == "f50___");
  const LoadedModel lm = t.load_checked("F50");
  // The APF still names A306__: reported as a warning.
  REQUIRE(lm.warnings.size() == 1);
  CHECK(lm.warnings[0].field == "model");
  const auto codes = t.known_codes();
  CHECK(std::find(codes.begin(), codes.end(), "FK50") != codes.end());
}

TEST_CASE("edit distance", "[loader][database]") {
  CHECK(edit_distance("A320", "A320") == 0);
  CHECK(edit_distance("A320", "A321") == 1);
  CHECK(edit_distance("J2M", "J2M___") == 3);
  CHECK(edit_distance("", "ABC") == 3);
}

TEST_CASE("PTF: demo files parse; header and cells", "[loader][tables][demo]") {
  for (const char* m : kDemoModels) {
    INFO(m);
    const TableFile f = parse_ptf(demo_text(std::string(m) + ".PTF"), std::string(m) + ".PTF");
    CHECK(f.header.actype == m);
    CHECK(f.sections.size() == 3);
    CHECK(f.sections[1].rows.size() == f.sections[2].rows.size());
  }
  const TableFile f = load_table(demo_dir() / "J2M___.PTF");
  CHECK(f.kind == TableFile::Kind::PTF);
  CHECK(f.header.date == "Nov 17 2020");
  CHECK(f.header.opf_date == "Jan 09 2009");
  CHECK(f.header.apf_date == "Mar 05 2009");
  CHECK(f.header.climb.v1_kt == 250);
  CHECK(f.header.climb.v2_kt == 290);
  CHECK(f.header.cruise.v2_kt == 280);
  CHECK(f.header.descent.mach == 0.74);
  CHECK(f.header.climb.mass_kg == 41784);
  CHECK(f.header.cruise.mass_kg == 58000);
  CHECK(f.header.descent.mass_kg == 68000);
  CHECK(f.header.temperature == "ISA");
  CHECK(f.header.max_alt_ft == 37000);
  const TableSection* climb = f.section("climb");
  REQUIRE(climb);
  const TableLine* r0 = climb->row(0);
  REQUIRE(r0);
  CHECK(r0->cells[0].value == 168);
  CHECK(r0->cells[1].value == 3226);
  CHECK(r0->cells[1].text == "3226");
  CHECK(r0->cells[4].value == 123.4);
  CHECK(f.section("CRUISE")->row(0)->cells[0].blank);
  CHECK(f.section("CRUISE")->row(30)->cells[1].value == 26.6);
  CHECK(f.section("DESCENT")->row(370)->cells[2].text == "4.3");
  const TableFile ga = load_table(demo_dir() / "GA____.PTF");
  CHECK(ga.header.climb.v1_kt == 79);  // "-  79/ 79"
  CHECK(ga.header.cruise.mass_kg == 1055);
}

TEST_CASE("PTF: the manual's layout (no '|' separators)", "[loader][tables]") {
  const std::string t =
      "BADA PERFORMANCE FILE                                        Apr 23 2002\n\nAC/Type: A306\n"
      "   Source OPF File:   Mar 26 2002\n   Source APF file:   Mar 26 2002\n\n"
      " Speeds:   CAS(LO/HI)  Mach   Mass Levels [kg]         Temperature:  ISA\n"
      " climb   - 250/300     0.79   low     -  104400\n"
      " cruise  - 250/310     0.79   nominal -  140000         Max Alt. [ft]:  41000\n"
      " descent - 250/280     0.79   high    -  171700\n"
      "=====\n FL  CRUISE CLIMB DESCENT\n=====\n"
      "  0                                 157    2210  1990  1620   270.3     131    760   97.2\n"
      " 30    230    61.2  81.4 104.3      190    2750  2360  1920   253.0     230   1360   25.0\n"
      "=====\n";
  const TableFile f = parse_ptf(t, "A306.PTF");
  CHECK(f.header.actype == "A306");
  CHECK(f.header.date == "Apr 23 2002");
  CHECK(f.header.max_alt_ft == 41000);
  CHECK(f.section("CRUISE")->row(0)->cells[3].blank);
  CHECK(f.section("CRUISE")->row(30)->cells[3].value == 104.3);
  CHECK(f.section("CLIMB")->row(0)->cells[4].value == 270.3);
  CHECK(f.section("DESCENT")->row(30)->cells[1].value == 1360);
}

TEST_CASE("PTD: demo files parse", "[loader][tables][demo]") {
  for (const char* m : kDemoModels) {
    INFO(m);
    const TableFile f = load_table(demo_dir() / (std::string(m) + ".PTD"));
    CHECK(f.kind == TableFile::Kind::PTD);
    REQUIRE(f.sections.size() == 4);
    CHECK(f.sections[3].name == "Medium mass DESCENTS");
    CHECK(f.sections[0].columns.size() == 15);
    CHECK(f.sections[3].columns.back() == "gammaTAS[deg]");
  }
  const TableFile f = load_table(demo_dir() / "J2M___.PTD");
  CHECK_FALSE(f.header.present);
  const auto* low = f.section("Low mass CLIMBS");
  REQUIRE(low);
  CHECK(low->row(0)->cells[low->column("Thrust")].value == 138990);
  CHECK(low->row(0)->cells[low->column("ROC[fpm]")].value == 3226);
  CHECK(low->row(10)->cells[low->column("rho")].text == "1.190");
}

TEST_CASE("compare_tables: identical, one differing cell, tolerances", "[loader][tables][demo]") {
  const std::string text = demo_text("J2M___.PTF");
  const TableFile a = parse_ptf(text, "a.PTF");
  CHECK(compare_tables(a, a).empty());
  // Change climb ROCD lo at FL0 (line 17, "3226" -> "3230") and cruise fuel hi at FL30.
  std::string t2 = set_cols(text, 17, 43, 46, "3230");
  t2 = replace_first(t2, " 30 |  230    26.6  35.5  42.5", " 30 |  230    26.6  35.5  42.7");
  const TableFile b = parse_ptf(t2, "b.PTF");
  auto d = compare_tables(a, b);
  REQUIRE(d.size() == 2);
  CHECK(d[0].section == "CRUISE");
  CHECK(d[0].fl == 30);
  CHECK(d[0].column == "fuel_hi");
  CHECK(d[0].text_a == "42.5");
  CHECK(d[0].text_b == "42.7");
  CHECK(d[1].section == "CLIMB");
  CHECK(d[1].fl == 0);
  CHECK(d[1].column == "ROCD_lo");
  CHECK(d[1].a == 3226);
  CHECK(d[1].b == 3230);
  CHECK(d[1].line_a == 17);
  Tolerances tol;
  add_tolerance(tol, "ROCD_lo=5");
  CHECK(compare_tables(a, b, tol).size() == 1);
  add_tolerance(tol, "CRUISE.fuel_hi=0.25");
  CHECK(compare_tables(a, b, tol).empty());
  Tolerances other;
  add_tolerance(other, "CLIMB.fuel_hi=1");  // wrong section: no effect
  CHECK(compare_tables(a, b, other).size() == 2);
  CHECK_THROWS_AS(add_tolerance(other, "TAS"), LoadError);
  CHECK_THROWS_AS(add_tolerance(other, "TAS=-1"), LoadError);
  // A row present on one side only.
  const TableFile c = parse_ptf(delete_line(delete_line(text, 63), 63), "c.PTF");
  d = compare_tables(a, c);
  REQUIRE(d.size() == 3);
  CHECK(d[0].kind == CellDiff::Kind::OnlyInA);
  CHECK(d[0].fl == 370);
  // PTD: cell difference with the unit-suffixed column names.
  const std::string ptd = demo_text("J2M___.PTD");
  const TableFile pa = parse_ptd(ptd, "a.PTD");
  const TableFile pb = parse_ptd(replace_first(ptd, "138990     32680", "138991     32680"), "b.PTD");
  d = compare_tables(pa, pb);
  REQUIRE(d.size() == 1);
  CHECK(d[0].section == "Low mass CLIMBS");
  CHECK(d[0].column == "Thrust[N]");
  Tolerances t3;
  add_tolerance(t3, "thrust=2");
  CHECK(compare_tables(pa, pb, t3).empty());
}
