// OPF, APF and GPF writers in the fixed-column layout of BADA 3 files.
#include "badatp/loader/writer.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <cstdlib>
#include <fstream>
#include <vector>

#include "fields.hpp"

namespace badatp {
namespace {
/// Pad (or cut) to `width` columns and close with '/'.
std::string row(std::string s, std::size_t width) {
  if (s.size() > width) s.resize(width);
  s.append(width - s.size(), ' ');
  return s + "/\n";
}
void put(std::string& s, int col, const std::string& text) { detail::put_at(s, col, text); }
std::string banner(const std::string& name, std::size_t width, std::size_t left) {
  std::string s(left, 'C');
  s += " " + name + " ";
  if (s.size() < width) s.append(width - s.size(), 'C');
  return s + "/\n";
}
std::string title(const std::string& name, std::size_t width, std::size_t eq) {
  std::string s = "CC" + std::string(eq, '=') + " " + name + " ";
  if (s.size() < width) s.append(width - s.size(), '=');
  return s + "/\n";
}
std::string num_line(const std::vector<double>& v) {
  std::string s = "CD   ";
  for (double x : v) s += "  " + format_e10_5(x) + " ";
  return s;
}
const char* engine_name(EngineType e) {
  switch (e) {
    case EngineType::Jet: return "Jet";
    case EngineType::Turboprop: return "Turboprop";
    case EngineType::Piston: return "Piston";
  }
  return "Jet";
}
std::string header(const char* what, const std::string& fname, const std::string& created, const std::string& modified,
                   std::size_t width, std::size_t left, bool apf) {
  std::string o = banner(fname, width, left);
  o += row("CC", width);
  o += row(std::string("CC") + std::string(apf ? 17 : 15, ' ') + what, width);
  o += row("CC", width);
  if (!apf) o += row("CC", width);
  o += row("CC      File_name: " + fname, width);
  o += row("CC", width);
  o += row("CC      Creation_date: " + created, width);
  o += row("CC", width);
  o += row("CC      Modification_date: " + modified, width);
  o += row("CC", width);
  o += row("CC", width);
  return o;
}
int i100(double m) { return static_cast<int>(std::lround(m * 100.0)); }
}  // namespace

std::string format_e10_5(double v) {
  if (v == 0 || !std::isfinite(v)) return ".00000E+00";
  const bool neg = v < 0;
  // 10 columns "[-].D...DE+XX": 5 mantissa digits (4 when negative); a three-digit exponent
  // (|v| >= 1e99 or < 1e-99) costs one more digit, so that the field still fits its 10 columns.
  for (int digits = neg ? 4 : 5;; --digits) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.*E", digits - 1, std::fabs(v));  // d.ddddE+xx
    // d.dddd E xx  ->  .ddddd E (xx+1)
    const std::string s(buf);
    const auto epos = s.find('E');
    std::string mant = s.substr(0, 1) + s.substr(2, epos - 2);
    int exp = std::atoi(s.c_str() + epos + 1) + 1;
    char out[32];
    std::snprintf(out, sizeof out, "%s.%sE%c%02d", neg ? "-" : "", mant.c_str(), exp < 0 ? '-' : '+', std::abs(exp));
    if (std::strlen(out) > 10 && digits > 1) continue;
    // Rounding up next to DBL_MAX would print a number that reads back as infinity.
    if (!std::isfinite(std::strtod(out, nullptr))) return neg ? "-.179E+309" : ".1797E+309";
    return out;
  }
}

namespace {
// The OPF's blocks (6.4.2 - 6.4.8), 70 columns wide, each from its title line on.
constexpr std::size_t kOpfWidth = 70;

std::string opf_actype_block(const Opf& o) {
  constexpr std::size_t W = kOpfWidth;
  std::string out = title("Actype", W, 6);
  std::string s = "CD";
  put(s, 6, o.actype);
  put(s, 21, std::to_string(o.n_engines) + " engines");
  put(s, 34, engine_name(o.engine));
  put(s, 60, std::string(1, o.wake));
  out += row(s, W);
  std::string c = "CC  " + o.engine_description;
  put(c, 59, "wake");
  out += row(c, W);
  out += row("CC", W);
  return out;
}

/// A caption line and the line of numbers under it ('CD', 2X, n(3X, E10.5)).
struct CaptionedNumbers {
  const char* caption;
  std::vector<double> numbers;
};

/// A block of caption and number lines (Mass, Flight envelope, Engine Thrust, Fuel Consumption, Ground).
std::string opf_numbers_block(const char* name, std::initializer_list<CaptionedNumbers> lines) {
  std::string out = title(name, kOpfWidth, 6);
  for (const auto& l : lines) out += row(l.caption, kOpfWidth) + row(num_line(l.numbers), kOpfWidth);
  return out;
}

/// The two lines of a spoiler, gear or brakes setting: the first (RET, UP, OFF) with no numbers, the
/// second (EXT, DOWN, ON) with its two coefficients (gear: from column 34, plus the unused third number).
std::string opf_device_lines(const Opf& o, const char* n1, const char* n2, double a, double b, bool gear) {
  constexpr std::size_t W = kOpfWidth;
  std::string s1 = "CD 1";
  put(s1, 11, n1);
  std::string s2 = "CD 2";
  put(s2, 11, n2);
  if (gear) {
    put(s2, 34, format_e10_5(a));
    put(s2, 47, format_e10_5(b));
    put(s2, 60, format_e10_5(o.gear_unused));
  } else {
    put(s2, 47, format_e10_5(a));
    put(s2, 60, format_e10_5(b));
  }
  return row(s1, W) + row(s2, W);
}

std::string opf_aerodynamics_block(const Opf& o) {
  constexpr std::size_t W = kOpfWidth;
  std::string out = title("Aerodynamics", W, 6);
  out += row("CC Wing Area and Buffet coefficients (SIM)", W);
  out += row("CCndrst Surf(m2)     Clbo(M=0)       k          CM16", W);
  std::string s = "CD " + std::to_string(o.n_drag_data_sets);
  put(s, 8, format_e10_5(o.s_m2));
  put(s, 21, format_e10_5(o.c_lbo));
  put(s, 34, format_e10_5(o.k_buffet));
  put(s, 47, format_e10_5(o.cm16));
  out += row(s, W);
  out += row("CC   Configuration characteristics", W);
  out += row("CC n Phase  Name    Vstall(KCAS)    CD0          CD2        unused", W);
  for (int i = 0; i < 5; ++i) {
    const auto& c = o.config[static_cast<std::size_t>(i)];
    std::string l = "CD " + std::to_string(i + 1) + " " + c.phase;
    put(l, c.name.size() <= 7 ? 11 : 9, c.name);
    put(l, 21, format_e10_5(c.vstall_kt));
    put(l, 34, format_e10_5(c.cd0));
    put(l, 47, format_e10_5(c.cd2));
    put(l, 60, format_e10_5(0));
    out += row(l, W);
  }
  out += row("CC   Spoiler", W);
  out += opf_device_lines(o, "RET", "EXT", o.cd0_spoiler, o.cd2_spoiler, false);
  out += row("CC   Gear", W);
  out += opf_device_lines(o, "UP", "DOWN", o.cd0_gear, o.cd2_gear, true);
  out += row("CC   Brakes", W);
  out += opf_device_lines(o, "OFF", "ON", o.cd0_brakes, o.cd2_brakes, false);
  return out;
}

}  // namespace

std::string format_opf(const Opf& o) {
  constexpr std::size_t W = kOpfWidth;
  std::string out = header("AIRCRAFT PERFORMANCE OPERATIONAL FILE", o.actype + ".OPF", o.creation_date, o.modification_date, W,
                           30, false);
  out += opf_actype_block(o);
  out += opf_numbers_block("Mass (t)", {{"CC    reference      minimum      maximum     max payload  mass grad",
                                         {o.m_ref_t, o.m_min_t, o.m_max_t, o.m_pyld_t, o.g_w_ft_per_kg}}});
  out += opf_numbers_block("Flight envelope", {{"CC     VMO(KCAS)       MMO        Max.Alt       Hmax       temp grad",
                                                {o.vmo_kt, o.mmo, o.h_mo_ft, o.h_max_ft, o.g_t_ft_per_K}}});
  out += opf_aerodynamics_block(o);
  out += opf_numbers_block(
      "Engine Thrust",
      {{"CC         Max climb thrust coefficients (SIM)", {o.ctc[0], o.ctc[1], o.ctc[2], o.ctc[3], o.ctc[4]}},
       {"CC     Desc(low)    Desc(high)   Desc level   Desc(app)     Desc(ld)",
        {o.ctdes_low, o.ctdes_high, o.h_des_ft, o.ctdes_app, o.ctdes_ld}},
       {"CC     Desc CAS     Desc Mach     unused       unused       unused", {o.v_des_ref_kt, o.m_des_ref, 0, 0, 0}}});
  out += opf_numbers_block("Fuel Consumption", {{"CC   Thrust Specific Fuel Consumption Coefficients", {o.cf1, o.cf2}},
                                                {"CC   Descent Fuel Flow Coefficients", {o.cf3, o.cf4}},
                                                {"CC   Cruise Corr.    unused       unused       unused       unused",
                                                 {o.cfcr, 0, 0, 0, 0}}});
  out += opf_numbers_block("Ground", {{"CC        TOL          LDL        span         length       unused",
                                       {o.tol_m, o.ldl_m, o.span_m, o.length_m, 0}}});
  out += "CC" + std::string(W - 2, '=') + "/\n";
  out += row("FI", W);
  return out;
}

std::string format_apf(const Apf& a, const std::string& stem_in) {
  constexpr std::size_t W = 99;
  const std::string stem = !stem_in.empty() ? stem_in : a.speeds[0].model;
  std::string out = header("AIRLINES PROCEDURES FILE", stem + ".APF", a.creation_date, a.modification_date, W, 44, true);
  out += row("CC   " + a.mass_range_comment, W);
  out += row("CC", W);
  out += "CC" + std::string(W - 2, '=') + "/\n";
  out += row("CC  COM CO    Company name ------climb-------  --cruise--  -----descent------  --approach-  model-", W);
  out += row("CC                    mass  lo  hi              lo  hi         hi  lo            (unused)", W);
  out += row("CC    version engines  ma  cas cas mc xxxx xx  cas cas mc  mc cas cas xxxx xx  xxx xxx xxx  opf___", W);
  const std::string ruler =
      "CC===:=======:=======::==::===:===:==:====:==::===:===:==::==:===:===:====:==::===:===:===::======:/\n";
  out += ruler;
  auto company = [&](const std::string& c3, const std::string& c2, const std::string& name,
                     const std::array<ApfSpeeds, 3>& sp) {
    std::string s = "CD";
    put(s, 5, c3);
    put(s, 9, c2);
    put(s, 15, name);
    out += row(s, W);
    for (const auto& x : sp) {
      std::string l = "CD";
      put(l, 7, x.version);
      put(l, 15, x.engine);
      put(l, 24, x.mass_class);
      char buf[128];
      std::snprintf(buf, sizeof buf, "%3d %3d %2d", static_cast<int>(std::lround(x.v_cl1_kt)),
                    static_cast<int>(std::lround(x.v_cl2_kt)), i100(x.m_cl));
      put(l, 28, buf);
      std::snprintf(buf, sizeof buf, "%3d %3d %2d  %2d %3d %3d", static_cast<int>(std::lround(x.v_cr1_kt)),
                    static_cast<int>(std::lround(x.v_cr2_kt)), i100(x.m_cr), i100(x.m_des),
                    static_cast<int>(std::lround(x.v_des2_kt)), static_cast<int>(std::lround(x.v_des1_kt)));
      put(l, 48, buf);
      put(l, 80, "  0   0   0");
      put(l, 93, x.model);
      out += row(l, W);
    }
  };
  company("***", "**", a.company, a.speeds);
  for (const auto& c : a.other_companies) company(c.code3, c.code2, c.name, c.speeds);
  out += ruler;
  out += "CC" + std::string(43, '/') + "THE END" + std::string(W + 1 - 2 - 43 - 7, '/') + "\n";
  return out;
}

namespace {
std::string list_text(const std::vector<FlightClass>& v) {
  std::string s;
  for (auto x : v) s += std::string(s.empty() ? "" : ",") + (x == FlightClass::Civil ? "civ" : "mil");
  return s;
}
std::string list_text(const std::vector<EngineType>& v) {
  std::string s;
  for (auto x : v)
    s += std::string(s.empty() ? "" : ",") + (x == EngineType::Jet ? "jet" : x == EngineType::Turboprop ? "turbo" : "piston");
  return s;
}
std::string list_text(const std::vector<GpfPhase>& v) {
  std::string s;
  for (auto x : v) s += std::string(s.empty() ? "" : ",") + to_string(x);
  return s;
}
}  // namespace

std::string format_gpf(const Gpf& g) {
  constexpr std::size_t W = 85;
  std::string out = banner("BADA.GPF", W, 44);
  out += row("CC", W);
  out += row("CC                             GLOBAL PARAMETERS FILE", W);
  out += row("CC", W);
  out += row("CC", W);
  out += row("CC      File_name: BADA.GPF", W);
  out += row("CC", W);
  out += row("CC      Creation_date: " + g.creation_date, W);
  out += row("CC", W);
  out += row("CC      Modification_date: " + g.modification_date, W);
  out += row("CC", W);
  out += row("CC", W);
  out += title("Class", W, 8);
  out += row("CC", W);
  out += row("CC Flight = civ,mil", W);
  out += row("CC Engine = jet,turbo,piston", W);
  out += row("CC Phase  = to,ic,cl,cr,des,hold,app,lnd,gnd", W);
  out += row("CC", W);
  out += title("Parameters List", W, 8);
  out += row("CC", W);
  out += row("CC Name             Unit", W);
  out += row("CC Parameter       Flight  Engine           Phase                        Value", W);
  out += row("CC", W);
  for (const auto& e : g.entries) {
    out += row("CC " + e.comment, W);
    std::string s = "CD";
    // 'CD', 1X, A15, 1X, A7, 1X, A16, 1X, A29, 1X, E10.5
    put(s, 4, e.name);
    put(s, 20, list_text(e.flight));
    put(s, 28, list_text(e.engines));
    put(s, 45, list_text(e.phases));
    put(s, 75, format_e10_5(e.value));
    out += row(s, W);
  }
  out += "FI" + std::string(W - 2, '=') + "/\n";
  out += "CC" + std::string(30, '/') + "  THE END  " + std::string(W + 1 - 2 - 30 - 11, '/') + "\n";
  return out;
}

void write_file(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw LoadError(path.string(), "cannot open file for writing");
  out << text;
  out.flush();
  if (!out) throw LoadError(path.string(), "write error");
}

}  // namespace badatp
