// APF reader (BADA 3.7 section 6.5).
#include "badatp/loader/apf.hpp"

#include <algorithm>
#include <cctype>

#include "fields.hpp"

namespace badatp {
namespace {
using detail::FieldReader;
using detail::Line;

using detail::date_after;

/// One LO/AV/HI line: 'CD', 25X, 2(I3, 1X), I2, 10X, 2(I3, 1X), I2, 2X, I2, 2(1X, I3) plus the
/// version (7-13), engine (15-21), mass class (24-25) and model (93-98) fields of the column ruler.
ApfSpeeds read_speeds(const std::string& file, const Line& l, const char* expected_class) {
  FieldReader r(file, l);
  ApfSpeeds s;
  s.version = r.text(5, 13);
  s.engine = r.text(15, 21);
  s.mass_class = r.text(24, 25);
  if (s.mass_class != expected_class) r.fail(24, 25, "mass class", std::string("'") + expected_class + "'");
  s.v_cl1_kt = r.integer(28, 30, "V_cl,1", "I3");
  s.v_cl2_kt = r.integer(32, 34, "V_cl,2", "I3");
  s.m_cl = r.integer(36, 37, "M_cl", "I2") / 100.0;
  s.v_cr1_kt = r.integer(48, 50, "V_cr,1", "I3");
  s.v_cr2_kt = r.integer(52, 54, "V_cr,2", "I3");
  s.m_cr = r.integer(56, 57, "M_cr", "I2") / 100.0;
  s.m_des = r.integer(60, 61, "M_des", "I2") / 100.0;
  s.v_des2_kt = r.integer(63, 65, "V_des,2", "I3");
  s.v_des1_kt = r.integer(67, 69, "V_des,1", "I3");
  s.model = r.text(93, 98);
  const struct {
    double v;
    int b, e;
    const char* name;
  } checks[] = {{s.v_cl1_kt, 28, 30, "V_cl,1"}, {s.v_cl2_kt, 32, 34, "V_cl,2"}, {s.m_cl, 36, 37, "M_cl"},
                {s.v_cr1_kt, 48, 50, "V_cr,1"}, {s.v_cr2_kt, 52, 54, "V_cr,2"}, {s.m_cr, 56, 57, "M_cr"},
                {s.m_des, 60, 61, "M_des"},     {s.v_des2_kt, 63, 65, "V_des,2"}, {s.v_des1_kt, 67, 69, "V_des,1"}};
  for (const auto& c : checks)
    if (!(c.v > 0)) r.fail(c.b, c.e, c.name, "a positive speed");
  for (const auto& c : {checks[2], checks[5], checks[6]})
    if (!(c.v < 1)) r.fail(c.b, c.e, c.name, "a Mach number x100 below 100");
  return s;
}
}  // namespace

Apf parse_apf(const std::string& text, const std::string& file) {
  std::vector<LoadWarning> ignored;
  return parse_apf(text, file, ignored);
}

Apf parse_apf(const std::string& text, const std::string& file, std::vector<LoadWarning>& warnings) {
  const auto lines = detail::split_lines(text);
  if (std::all_of(lines.begin(), lines.end(), [](const Line& l) { return detail::trim(l.text).empty(); }))
    throw LoadError(file, "empty file, expected an APF (BADA 3.7 section 6.5)");
  Apf a;
  std::vector<const Line*> cd;
  for (const auto& l : lines) {
    const std::string& t = l.text;
    if (t.compare(0, 2, "CC") == 0) {
      if (auto d = date_after(t, "Creation_date:"); !d.empty()) a.creation_date = d;
      if (auto d = date_after(t, "Modification_date:"); !d.empty()) a.modification_date = d;
      if (t.find("LO=") != std::string::npos && t.find("HI=") != std::string::npos) {
        std::string c = t.substr(2);
        if (auto slash = c.rfind('/'); slash != std::string::npos && slash + 1 == c.size()) c.pop_back();
        a.mass_range_comment = std::string(detail::trim(c));
      }
    } else if (t.compare(0, 2, "CD") == 0) {
      cd.push_back(&l);
    } else if (t.compare(0, 2, "FI") == 0) {
      break;  // some releases end the APF with an 'FI' line like the other files
    } else if (!detail::trim(t).empty()) {
      throw LoadError(file, l.number, 1, 2, "line type", "'CC' or 'CD'", detail::printable(detail::columns(t, 1, 2)));
    }
  }
  if (cd.empty())
    throw LoadError(file, lines.back().number, 1, 2, "company line", "a company line and its LO/AV/HI lines",
                    "no data ('CD') line");
  static const char* const classes[] = {"LO", "AV", "HI"};
  std::size_t k = 0;
  bool first = true;
  while (k < cd.size()) {
    FieldReader r(file, *cd[k]);
    ApfCompany c;
    c.code3 = r.text(5, 7);
    c.code2 = r.text(9, 10);
    c.name = r.text(15, 100);
    if (auto slash = c.name.rfind('/'); slash != std::string::npos && slash + 1 == c.name.size())
      c.name = std::string(detail::trim(c.name.substr(0, slash)));
    if (c.code3.empty()) r.fail(5, 7, "company code", "a company line 'CD', 2X, A3, 1X, A2, 4X, A15");
    // A procedure line where the company line should be; a company name that merely has "LO",
    // "AV" or "HI" in columns 24-25 (e.g. "Default CAVpany") is not one. The test also runs on the
    // line as format_apf lays it out (codes at columns 5 and 9, name from column 15): a name whose
    // leading blanks hide a procedure-line layout would otherwise not survive a write and re-read.
    std::string canonical = "CD";
    detail::put_at(canonical, 5, c.code3);
    detail::put_at(canonical, 9, c.code2);
    detail::put_at(canonical, 15, c.name);
    const Line as_written{cd[k]->number, canonical};
    for (const Line* candidate : {cd[k], &as_written}) {
      const std::string mc(detail::trim(detail::columns(candidate->text, 24, 25)));
      bool procedure_line = false;
      if (mc == "LO" || mc == "AV" || mc == "HI") {
        try {
          (void)read_speeds(file, *candidate, mc.c_str());
          procedure_line = true;
        } catch (const LoadError&) {
        }
      }
      if (procedure_line)
        r.fail(5, 7, "company code",
               "a company line 'CD', 2X, A3, 1X, A2, 4X, A15 (found a " + mc + " procedure line" +
                   (candidate == cd[k] ? "" : " once the company name is written from column 15") +
                   ": extra or misplaced mass-class line?)");
    }
    ++k;
    for (int i = 0; i < 3; ++i, ++k) {
      if (k >= cd.size())
        throw LoadError(file, cd.back()->number, 24, 25, "mass class",
                        std::string("a ") + classes[i] + " line for company '" + c.name + "'", "end of data lines");
      c.speeds[i] = read_speeds(file, *cd[k], classes[i]);
    }
    for (int i = 1; i < 3; ++i)
      if (c.speeds[i].model != c.speeds[0].model)
        warnings.push_back(LoadWarning{file, cd[k - 3 + i]->number, 93, 98, "model",
                                       "model '" + c.speeds[i].model + "' differs from the LO line's '" +
                                           c.speeds[0].model + "'"});
    if (first) {
      a.company = c.name;
      a.speeds = c.speeds;
      first = false;
    } else {
      a.other_companies.push_back(std::move(c));
    }
  }
  return a;
}

Apf load_apf(const std::filesystem::path& path) { return parse_apf(read_file(path), path.string()); }

}  // namespace badatp
