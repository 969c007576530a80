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

/// An integer of an LO/AV/HI line (6.5.2): its columns, name and Fortran format, where it goes, and
/// whether it is a Mach number (stored x100 in the file).
struct SpeedField {
  int b, e;
  const char* name;
  const char* format;
  double ApfSpeeds::*to;
  bool mach = false;
};
// 'CD', 25X, 2(I3, 1X), I2, 10X, 2(I3, 1X), I2, 2X, I2, 2(1X, I3)
constexpr SpeedField kSpeedFields[] = {
    {28, 30, "V_cl,1", "I3", &ApfSpeeds::v_cl1_kt},  {32, 34, "V_cl,2", "I3", &ApfSpeeds::v_cl2_kt},
    {36, 37, "M_cl", "I2", &ApfSpeeds::m_cl, true},  {48, 50, "V_cr,1", "I3", &ApfSpeeds::v_cr1_kt},
    {52, 54, "V_cr,2", "I3", &ApfSpeeds::v_cr2_kt},  {56, 57, "M_cr", "I2", &ApfSpeeds::m_cr, true},
    {60, 61, "M_des", "I2", &ApfSpeeds::m_des, true}, {63, 65, "V_des,2", "I3", &ApfSpeeds::v_des2_kt},
    {67, 69, "V_des,1", "I3", &ApfSpeeds::v_des1_kt}};

/// One LO/AV/HI line: the speeds of kSpeedFields plus the version (7-13), engine (15-21), mass
/// class (24-25) and model (93-98) fields of the column ruler.
ApfSpeeds read_speeds(const std::string& file, const Line& l, const char* expected_class) {
  FieldReader r(file, l);
  ApfSpeeds s;
  s.version = r.text(5, 13);
  s.engine = r.text(15, 21);
  s.mass_class = r.text(24, 25);
  if (s.mass_class != expected_class) r.fail(24, 25, "mass class", std::string("'") + expected_class + "'");
  for (const auto& f : kSpeedFields) {
    const int v = r.integer(f.b, f.e, f.name, f.format);
    s.*f.to = f.mach ? v / 100.0 : v;
  }
  s.model = r.text(93, 98);
  for (const auto& f : kSpeedFields)
    if (!(s.*f.to > 0)) r.fail(f.b, f.e, f.name, "a positive speed");
  for (const auto& f : kSpeedFields)
    if (f.mach && !(s.*f.to < 1)) r.fail(f.b, f.e, f.name, "a Mach number x100 below 100");
  return s;
}

/// The 'CD' lines of an APF up to an 'FI' line; the dates and the mass-range comment
/// ("LO= ... / AV= ... / HI= ...") of the comment lines into `a`.
std::vector<const Line*> data_lines(const std::vector<Line>& lines, const std::string& file, Apf& a) {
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
  return cd;
}

/// A procedure line where the company line should be is an error; a company name that merely has
/// "LO", "AV" or "HI" in columns 24-25 (e.g. "Default CAVpany") is not one. The test also runs on the
/// line as format_apf lays it out (codes at columns 5 and 9, name from column 15): a name whose
/// leading blanks hide a procedure-line layout would otherwise not survive a write and re-read.
void check_not_a_procedure_line(const FieldReader& r, const std::string& file, const Line& l, const ApfCompany& c) {
  std::string canonical = "CD";
  detail::put_at(canonical, 5, c.code3);
  detail::put_at(canonical, 9, c.code2);
  detail::put_at(canonical, 15, c.name);
  const Line as_written{l.number, canonical};
  for (const Line* candidate : {&l, &as_written}) {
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
                 (candidate == &l ? "" : " once the company name is written from column 15") +
                 ": extra or misplaced mass-class line?)");
  }
}

/// A company line: 'CD', 2X, A3, 1X, A2, 4X, A15 (codes and name; a trailing '/' dropped).
ApfCompany read_company_line(const std::string& file, const Line& l) {
  FieldReader r(file, l);
  ApfCompany c;
  c.code3 = r.text(5, 7);
  c.code2 = r.text(9, 10);
  c.name = r.text(15, 100);
  if (auto slash = c.name.rfind('/'); slash != std::string::npos && slash + 1 == c.name.size())
    c.name = std::string(detail::trim(c.name.substr(0, slash)));
  if (c.code3.empty()) r.fail(5, 7, "company code", "a company line 'CD', 2X, A3, 1X, A2, 4X, A15");
  check_not_a_procedure_line(r, file, l, c);
  return c;
}

/// A company block from cd[k]: its company line and LO, AV, HI lines (k then past them). A model
/// field that differs from the LO line's is a warning.
ApfCompany read_company(const std::string& file, const std::vector<const Line*>& cd, std::size_t& k,
                        std::vector<LoadWarning>& warnings) {
  static const char* const classes[] = {"LO", "AV", "HI"};
  ApfCompany c = read_company_line(file, *cd[k]);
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
                                     "model '" + c.speeds[i].model + "' differs from the LO line's '" + c.speeds[0].model +
                                         "'"});
  return c;
}
}  // namespace

Apf parse_apf(const std::string& text, const std::string& file) {
  std::vector<LoadWarning> ignored;
  return parse_apf(text, file, ignored);
}

Apf parse_apf(const std::string& text, const std::string& file, std::vector<LoadWarning>& warnings) {
  const auto lines = detail::split_nonblank_lines(text, file, "an APF (BADA 3.7 section 6.5)");
  Apf a;
  const std::vector<const Line*> cd = data_lines(lines, file, a);
  // The first company block is the one the model uses; the others are kept as they are.
  for (std::size_t k = 0; k < cd.size();) {
    const bool first = k == 0;
    ApfCompany c = read_company(file, cd, k, warnings);
    if (first) {
      a.company = c.name;
      a.speeds = c.speeds;
    } else {
      a.other_companies.push_back(std::move(c));
    }
  }
  return a;
}

Apf load_apf(const std::filesystem::path& path) { return parse_apf(read_file(path), path.string()); }

}  // namespace badatp
