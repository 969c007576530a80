// The loader's catalogue of malformed inputs: one realistic fault per case, each built by editing the
// demo or data/ file text in memory; every case asserts file, line, columns and field of the LoadError.
#include <catch2/catch.hpp>

#include <functional>

#include "badatp/loader.hpp"
#include "loader/helpers.hpp"

using namespace badatp;
using namespace loader_test;

namespace {

struct Case {
  std::string name;
  std::function<void()> run;
  std::string file;
  int line, b, e;
  std::string field;
  std::string what_contains;  ///< part of the message
};

std::string j2m_opf() { return demo_text("J2M___.OPF"); }
std::string j2m_apf() { return demo_text("J2M___.APF"); }
void opf(const std::string& t) { (void)parse_opf(t, "J2M___.OPF"); }
void apf(const std::string& t) { (void)parse_apf(t, "J2M___.APF"); }
void gpf(const std::string& t) { (void)parse_gpf(t, "BADA.GPF"); }
void a306(const std::string& t) { (void)parse_opf(t, "A306__.OPF"); }

std::vector<Case> catalogue() {
  std::vector<Case> c;
  const std::string O = "J2M___.OPF", A = "J2M___.APF", G = "BADA.GPF";
  // ---- OPF: file structure
  c.push_back({"empty OPF", [] { opf(""); }, O, 0, 0, 0, "", "empty file"});
  c.push_back({"OPF of blank lines only", [] { opf("\n  \r\n\n"); }, O, 0, 0, 0, "", "empty file"});
  c.push_back({"truncated OPF (cut in the aerodynamics block)", [] { opf(keep_lines(j2m_opf(), 40)); }, O, 40, 1, 2,
               "block AERODYNAMICS", "truncated"});
  c.push_back({"missing FI line", [] { opf(delete_line(j2m_opf(), 61)); }, O, 60, 1, 2, "FI", "end-of-file line"});
  c.push_back({"missing Ground block", [] { opf(delete_line(delete_line(delete_line(j2m_opf(), 59), 58), 57)); }, O, 58, 1, 2,
               "block GROUND", "'FI'"});
  c.push_back({"missing block title (Mass)", [] { opf(delete_line(j2m_opf(), 17)); }, O, 18, 1, 2, "block MASS",
               "block 'ACTYPE'"});
  c.push_back({"extra data line in Ground block", [] { opf(insert_line(j2m_opf(), 60, line_of(j2m_opf(), 59))); }, O, 60, 1, 2,
               "data line", "extra 'CD' line"});
  c.push_back({"missing configuration line (AP)", [] { opf(delete_line(j2m_opf(), 32)); }, O, 32, 6, 8,
               "configuration phase", "expected 'AP'"});
  c.push_back({"unknown line type", [] { opf(insert_line(j2m_opf(), 20, "XX this line has no type")); }, O, 20, 1, 2,
               "line type", "found 'XX'"});
  // ---- OPF: numbers
  c.push_back({"bad number .4770xE-01", [] { opf(set_cols(j2m_opf(), 32, 34, 43, ".4770xE-01")); }, O, 32, 34, 43, "C_D0,AP",
               "J2M___.OPF:32:34-43: field 'C_D0,AP': expected a number in E10.5 format, found '.4770xE-01'"});
  c.push_back({"trailing garbage 12.3x", [] { opf(set_cols(j2m_opf(), 19, 8, 17, "12.3x")); }, O, 19, 8, 17, "m_ref", "found '     12.3x'"});
  c.push_back({"blank required field (VMO)", [] { opf(set_cols(j2m_opf(), 22, 8, 17, "")); }, O, 22, 8, 17, "VMO", "E10.5"});
  c.push_back({"NaN wing area", [] { opf(set_cols(j2m_opf(), 26, 8, 17, "NaN")); }, O, 26, 8, 17, "S", "NaN"});
  c.push_back({"inf thrust coefficient", [] { opf(set_cols(j2m_opf(), 45, 8, 17, "inf")); }, O, 45, 8, 17, "C_Tc,1", "inf"});
  c.push_back({"overflowing exponent", [] { opf(set_cols(j2m_opf(), 52, 8, 17, ".1E+999")); }, O, 52, 8, 17, "C_f1", ".1E+999"});
  c.push_back({"two numbers in one field", [] { opf(set_cols(j2m_opf(), 59, 8, 17, "2664 1539")); }, O, 59, 8, 17, "TOL", "2664 1539"});
  c.push_back({"exponent without digits", [] { opf(set_cols(j2m_opf(), 47, 21, 30, ".34663E+")); }, O, 47, 21, 30, "C_Tdes,high", ".34663E+"});
  c.push_back({"blank clean-configuration CD0", [] { opf(set_cols(j2m_opf(), 29, 34, 43, "")); }, O, 29, 34, 43, "C_D0,CR", "E10.5"});
  c.push_back({"letter O for zero in ndrst", [] { opf(set_cols(j2m_opf(), 26, 4, 4, "O")); }, O, 26, 4, 4, "ndrst", "I1"});
  // ---- OPF: identification and validation
  c.push_back({"wrong engine type", [] { opf(set_cols(j2m_opf(), 14, 34, 42, "Rocket   ")); }, O, 14, 34, 42, "engine type", "Rocket"});
  c.push_back({"wrong wake category", [] { opf(set_cols(j2m_opf(), 14, 60, 60, "X")); }, O, 14, 60, 60, "wake category", "'X'"});
  c.push_back({"zero engines", [] { opf(set_cols(j2m_opf(), 14, 21, 21, "0")); }, O, 14, 21, 21, "number of engines", "1 to 9"});
  c.push_back({"blank actype", [] { opf(set_cols(j2m_opf(), 14, 5, 11, "")); }, O, 14, 5, 11, "Actype", "aircraft code"});
  c.push_back({"m_min > m_ref", [] { opf(set_cols(j2m_opf(), 19, 21, 30, ".60000E+02")); }, O, 19, 21, 30, "m_min", "m_min <= m_ref"});
  c.push_back({"m_ref > m_max", [] { opf(set_cols(j2m_opf(), 19, 34, 43, ".50000E+02")); }, O, 19, 34, 43, "m_max", "m_max >= m_ref"});
  c.push_back({"zero minimum mass", [] { opf(set_cols(j2m_opf(), 19, 21, 30, ".00000E+00")); }, O, 19, 21, 30, "m_min", "positive mass"});
  c.push_back({"zero wing area", [] { opf(set_cols(j2m_opf(), 26, 8, 17, ".00000E+00")); }, O, 26, 8, 17, "S", "positive wing area"});
  c.push_back({"negative stall speed", [] { opf(set_cols(j2m_opf(), 30, 21, 30, "-.1310E+03")); }, O, 30, 21, 30, "Vstall,IC", "positive stall speed"});
  c.push_back({"MMO of 1.2", [] { opf(set_cols(j2m_opf(), 22, 21, 30, ".12000E+01")); }, O, 22, 21, 30, "MMO", "Mach number"});
  c.push_back({"wrong configuration order (TO/AP swapped)", [] { opf(swap_lines(j2m_opf(), 31, 32)); }, O, 31, 6, 8,
               "configuration phase", "'TO'"});
  c.push_back({"zero fuel coefficient C_f2", [] { opf(set_cols(j2m_opf(), 52, 21, 30, ".00000E+00")); }, O, 52, 21, 30, "C_f2", "non-zero"});
  c.push_back({"zero descent fuel coefficient C_f4", [] { opf(set_cols(j2m_opf(), 54, 21, 30, ".00000E+00")); }, O, 54, 21, 30, "C_f4", "non-zero"});
  c.push_back({"data/ A306: bad gear drag", [] { a306(set_cols(data_text("A306__.OPF"), 39, 34, 43, ".2250E-0l")); }, "A306__.OPF", 39, 34, 43,
               "C_D0,deltaLDG", ".2250E-0l"});
  // ---- APF
  c.push_back({"empty APF", [] { apf(""); }, A, 0, 0, 0, "", "empty file"});
  c.push_back({"missing APF mass-class line (AV)", [] { apf(delete_line(j2m_apf(), 22)); }, A, 22, 24, 25, "mass class", "expected 'AV', found 'HI'"});
  c.push_back({"truncated APF (no HI line)", [] { apf(keep_lines(j2m_apf(), 22)); }, A, 22, 24, 25, "mass class", "HI line"});
  c.push_back({"non-numeric APF speed", [] { apf(set_cols(j2m_apf(), 21, 32, 34, "2x0")); }, A, 21, 32, 34, "V_cl,2", "I3"});
  c.push_back({"blank APF descent speed", [] { apf(set_cols(j2m_apf(), 23, 67, 69, "")); }, A, 23, 67, 69, "V_des,1", "I3"});
  c.push_back({"APF Mach of zero", [] { apf(set_cols(j2m_apf(), 21, 56, 57, " 0")); }, A, 21, 56, 57, "M_cr", "positive"});
  c.push_back({"APF decimal speed 29.5", [] { apf(set_cols(j2m_apf(), 22, 48, 50, "2.5")); }, A, 22, 48, 50, "V_cr,1", "I3"});
  c.push_back({"APF company line missing", [] { apf(delete_line(j2m_apf(), 20)); }, A, 20, 5, 7, "company code", "procedure line"});
  // A company name written one column late ("x" in column 16, then the LO line's columns 16-98): its
  // own columns 24-25 are " L", but format_apf writes names from column 15, where it reads as a LO
  // line (found by fuzz_apf; tests/fuzz/regressions/apf/company_name_with_leading_blank_hiding_a_LO_line).
  c.push_back({"APF company name that is a shifted procedure line",
               [] { apf(set_cols(j2m_apf(), 20, 15, 99, " x" + line_of(j2m_apf(), 21).substr(15, 83))); }, A, 20, 5, 7,
               "company code", "procedure line once the company name is written from column 15"});
  c.push_back({"APF without data lines", [] { apf(keep_lines(j2m_apf(), 19)); }, A, 19, 1, 2, "company line", "no data"});
  // ---- GPF
  c.push_back({"empty GPF", [] { gpf(""); }, G, 0, 0, 0, "", "empty file"});
  c.push_back({"GPF unknown engine class", [] { gpf(set_cols(demo_text("BADA.GPF"), 25, 28, 43, "jet,rocket")); }, G, 25, 28, 43,
               "engine class of parameter acc_long_max", "jet,rocket"});
  c.push_back({"GPF bad value", [] { gpf(set_cols(demo_text("BADA.GPF"), 43, 75, 84, ".1600xE+01")); }, G, 43, 75, 84, "C_des_exp", "E10.5"});
  c.push_back({"GPF unknown phase", [] { gpf(set_cols(demo_text("BADA.GPF"), 43, 45, 73, "descent")); }, G, 43, 45, 73, "phase of parameter C_des_exp", "descent"});
  c.push_back({"GPF unknown flight class", [] { gpf(set_cols(demo_text("BADA.GPF"), 43, 20, 26, "civ,xyz")); }, G, 43, 20, 26, "flight class of parameter C_des_exp", "civ,xyz"});
  c.push_back({"GPF missing FI (truncated)", [] { gpf(keep_lines(demo_text("BADA.GPF"), 60)); }, G, 60, 1, 2, "FI", "truncated"});
  c.push_back({"GPF blank parameter name", [] { gpf(set_cols(data_text("BADA.GPF"), 25, 4, 18, "")); }, G, 25, 4, 18, "parameter name", "A15"});
  // ---- SYNONYM.NEW
  c.push_back({"SYNONYM.NEW bad support type", [] { (void)parse_synonym_new(set_cols(demo_text("SYNONYM.NEW"), 18, 4, 4, "#"), "SYNONYM.NEW"); },
               "SYNONYM.NEW", 18, 4, 4, "support type", "'#'"});
  c.push_back({"SYNONYM.NEW missing file field", [] { (void)parse_synonym_new(set_cols(demo_text("SYNONYM.NEW"), 19, 58, 63, ""), "SYNONYM.NEW"); },
               "SYNONYM.NEW", 19, 58, 63, "file", "file stem"});
  c.push_back({"SYNONYM.NEW bad ICAO flag", [] { (void)parse_synonym_new(set_cols(demo_text("SYNONYM.NEW"), 19, 66, 66, "X"), "SYNONYM.NEW"); },
               "SYNONYM.NEW", 19, 66, 69, "ICAO", "'Y' or 'N'"});
  c.push_back({"SYNONYM.LST line without file field", [] { (void)parse_synonym_lst("- A306__ AIRBUS A300B4-600\n", "SYNONYM.LST"); },
               "SYNONYM.LST", 1, 3, 26, "file", "file stem"});
  // ---- PTF / PTD
  c.push_back({"PTF bad number", [] { (void)parse_ptf(set_cols(demo_text("J2M___.PTF"), 17, 43, 46, "3x26"), "J2M___.PTF"); },
               "J2M___.PTF", 17, 43, 46, "CLIMB.ROCD_lo", "3x26"});
  c.push_back({"PTF climb section with a missing number", [] { (void)parse_ptf(set_cols(demo_text("J2M___.PTF"), 19, 43, 46, ""), "J2M___.PTF"); },
               "J2M___.PTF", 19, 34, 68, "CLIMB", "5 numbers"});
  c.push_back({"PTF truncated (no closing rule)", [] { (void)parse_ptf(keep_lines(demo_text("J2M___.PTF"), 40), "J2M___.PTF"); },
               "J2M___.PTF", 40, 1, 1, "table", "closing rule"});
  c.push_back({"PTD bad number", [] { (void)parse_ptd(replace_first(demo_text("J2M___.PTD"), "138990", "13899O"), "J2M___.PTD"); },
               "J2M___.PTD", 9, 71, 76, "Low mass CLIMBS.Thrust[N]", "13899O"});
  c.push_back({"PTD line with a missing column", [] { (void)parse_ptd(replace_first(demo_text("J2M___.PTD"), "   142.93   142.93", "   142.93"), "J2M___.PTD"); },
               "J2M___.PTD", 9, 6, 118, "Low mass CLIMBS", "16 numbers"});
  return c;
}

void check_case(const Case& k) {
  INFO("case: " << k.name);
  try {
    k.run();
    FAIL("no LoadError thrown");
  } catch (const LoadError& e) {
    INFO("message: " << e.what());
    CHECK(e.file() == k.file);
    CHECK(e.line() == k.line);
    CHECK(e.col_begin() == k.b);
    CHECK(e.col_end() == k.e);
    CHECK(e.field() == k.field);
    CHECK_THAT(std::string(e.what()), Catch::Matchers::Contains(k.what_contains));
  }
}

}  // namespace

TEST_CASE("malformed inputs: catalogue", "[loader][malformed][demo]") {
  const auto cases = catalogue();
  CHECK(cases.size() >= 30);
  for (const auto& k : cases) check_case(k);
}

TEST_CASE("malformed inputs: files and directories", "[loader][malformed][demo]") {
  SECTION("directory without BADA.GPF") {
    TempDir d("nogpf");
    d.write("J2M___.OPF", j2m_opf());
    d.write("J2M___.APF", j2m_apf());
    check_case({"directory without BADA.GPF", [&] { (void)Database::open(d.path); }, d.path.string(), 0, 0, 0, "BADA.GPF",
                "directory has no BADA.GPF"});
  }
  SECTION("unknown aircraft code lists the closest known codes") {
    const Database db = Database::open(demo_dir());
    try {
      (void)db.resolve("A32O");
      FAIL("no error");
    } catch (const LoadError& e) {
      INFO(e.what());
      CHECK(e.field() == "aircraft code");
      CHECK(e.line() == 0);
      REQUIRE_FALSE(e.suggestions().empty());
      CHECK(e.suggestions()[0] == "A320");
      CHECK_THAT(std::string(e.what()), Catch::Matchers::Contains("unknown aircraft code 'A32O'; closest known codes: A320"));
    }
    CHECK_THROWS_AS(db.load("ZZZZZZZZ"), LoadError);
  }
  SECTION("unreadable files") {
    const fs::path missing = demo_dir() / "NOPE__.OPF";
    check_case({"missing file", [&] { (void)load_opf(missing); }, missing.string(), 0, 0, 0, "", "cannot open"});
    check_case({"directory instead of a file", [&] { (void)load_apf(demo_dir()); }, demo_dir().string(), 0, 0, 0, "", "is a directory"});
    check_case({"not a directory", [&] { (void)Database::open(demo_dir() / "BADA.GPF"); }, (demo_dir() / "BADA.GPF").string(), 0, 0, 0, "",
                "not a directory"});
    check_case({"no such directory", [&] { (void)Database::open(demo_dir() / "nope"); }, (demo_dir() / "nope").string(), 0, 0, 0, "",
                "no such directory"});
  }
  SECTION("broken files in a directory") {
    TempDir d("broken");
    d.write("BADA.GPF", data_text("BADA.GPF"));
    d.write("A306__.OPF", set_cols(data_text("A306__.OPF"), 19, 8, 17, "12.3x"));
    d.write("A306__.APF", data_text("A306__.APF"));
    d.write("SYNONYM.NEW", replace_first(data_text("SYNONYM.NEW"), "A306__  A306", "B744__  B744"));
    const Database db = Database::open(d.path);
    const std::string opf_path = (d.path / "A306__.OPF").string();
    check_case({"bad OPF through the database", [&] { (void)db.load("A306__"); }, opf_path, 19, 8, 17, "m_ref", "12.3x"});
    check_case({"synonym to a missing model file", [&] { (void)db.resolve("A306"); }, d.path.string(), 0, 0, 0, "aircraft code",
                "B744__.OPF is not in the directory"});
    // OPF without APF.
    d.write("A306__.OPF", data_text("A306__.OPF"));
    fs::remove(d.path / "A306__.APF");
    const Database db2 = Database::open(d.path);
    check_case({"OPF without APF", [&] { (void)db2.load("A306__"); }, opf_path, 0, 0, 0, "APF", "no APF"});
    // Broken GPF: Database::open reports it.
    d.write("BADA.GPF", set_cols(data_text("BADA.GPF"), 25, 75, 84, "nan"));
    check_case({"NaN in GPF", [&] { (void)Database::open(d.path); }, (d.path / "BADA.GPF").string(), 25, 75, 84, "acc_long_max", "nan"});
  }
}

TEST_CASE("malformed inputs never hang or crash: every single-line deletion and truncation", "[loader][malformed][demo]") {
  // Robustness sweep: each outcome is a complete model or a LoadError, never anything else.
  for (const std::string& name : {std::string("J2M___.OPF"), std::string("J2M___.APF"), std::string("BADA.GPF")}) {
    const std::string text = demo_text(name);
    const auto n = static_cast<int>(split(text).size());
    for (int i = 1; i <= n; ++i) {
      for (const std::string& t : {delete_line(text, i), keep_lines(text, i)}) {
        INFO(name << " variant at line " << i);
        try {
          if (name.find("OPF") != std::string::npos) (void)parse_opf(t, name);
          else if (name.find("APF") != std::string::npos) (void)parse_apf(t, name);
          else (void)parse_gpf(t, name);
        } catch (const LoadError& e) {
          CHECK(e.file() == name);
        }
      }
    }
  }
}
