// PTF and PTD writers (BADA 3.7 sections 6.6 and 6.7) in the layout of EUROCONTROL's demo files.
#include "badatp/loader/table_writer.hpp"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>

#include <fmt/format.h>

namespace badatp {

double round_for_print(double x, int decimals) {
  static constexpr double p10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                                   1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
  if (decimals < 0 || decimals > 6 || !std::isfinite(x)) return x;
  const double y = x * p10[decimals];
  const double ay = std::fabs(y);
  if (ay == 0.0) return 0.0;
  // Snap |y| to 12 significant digits, then round half away from zero. The decimal exponent comes
  // from the exact powers of ten (they differ from floor(log10) only within an ulp or so of a power of
  // ten, where snapping to 12 or 13 digits gives that power either way) — log10 cost most of a field.
  int e;
  if (ay >= 1.0 && ay < 1e22) {
    e = 0;
    while (p10[e + 1] <= ay) ++e;
  } else {
    e = static_cast<int>(std::floor(std::log10(ay)));
  }
  const int k = 11 - e;
  // Round to an integer, half to even as nearbyint() in the default rounding mode: adding and
  // subtracting 2^52 leaves no fraction bits (the scaled value is below 10^12 < 2^52).
  constexpr double two52 = 4503599627370496.0;
  double snapped = ay;
  if (k >= 0 && k <= 22) snapped = (ay * p10[k] + two52 - two52) / p10[k];
  else if (k < 0 && -k <= 22) snapped = (ay / p10[-k] + two52 - two52) * p10[-k];
  // floor(snapped + 0.5) of a non-negative value: truncation, exact below 2^63 (else keep floor)
  const double half_up = snapped + 0.5;
  const double rounded = half_up < 9.2e18 ? static_cast<double>(static_cast<long long>(half_up)) : std::floor(half_up);
  return std::copysign(rounded, y) / p10[decimals];
}

namespace {
long iround(double x) { return static_cast<long>(round_for_print(x, 0)); }
/// Right-aligned decimal text of the already rounded value r with `decimals` digits after the point
/// (the field is built from the right in a local buffer and appended once).
void put_fixed(std::string& o, double r, int width, int decimals) {
  static constexpr double p10[] = {1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6};
  unsigned long long n = static_cast<unsigned long long>(std::llround(std::fabs(r) * p10[decimals]));
  const bool neg = r < 0 && n != 0;  // no "-0.0"
  char buf[64];
  char* end = buf + sizeof buf;
  char* b = end;
  for (int j = 0; j < decimals; ++j, n /= 10) *--b = static_cast<char>('0' + n % 10);
  if (decimals > 0) *--b = '.';
  do {
    *--b = static_cast<char>('0' + n % 10);
    n /= 10;
  } while (n != 0 && b > buf + 1);
  if (neg) *--b = '-';
  while (end - b < width && b > buf) *--b = ' ';
  o.append(b, static_cast<std::size_t>(end - b));
}
/// Fixed-point field (Fortran Fw.d): the value rounded as round_for_print, then printed.
void f(std::string& o, double x, int width, int decimals) { put_fixed(o, round_for_print(x, decimals), width, decimals); }
/// Integer field (Fortran Iw).
void i(std::string& o, double x, int width) { put_fixed(o, round_for_print(x, 0), width, 0); }

constexpr double kg_per_min(double kgps) { return kgps * units::minute; }
double fpm(double mps) { return mps * units::fpm_per_mps_tables; }

std::string temperature_label(const Environment& env) {
  if (env.dT_isa_K == 0.0) return "ISA";
  return fmt::format("ISA{:+g}", env.dT_isa_K);
}

std::string header_speeds(double v1, double v2, double m) {
  return fmt::format("{:>3}/{:>3}     {:.2f}", iround(std::min(v1, 250.0)), iround(v2), round_for_print(m, 2));
}
}  // namespace

std::string format_ptf(const AircraftModel& ac, const PerformanceTable& t, const TableHeader& h) {
  const auto& s = ac.apf.nominal();
  const std::string rule(90, '=');
  std::string o;
  o += fmt::format("BADA PERFORMANCE FILE{:40}{}\n\n", "", h.date);
  o += fmt::format("AC/Type: {}\n", ac.opf.actype);
  o += fmt::format("{:30}Source OPF File:{:15}{}\n", "", "", ac.opf.modification_date);
  o += fmt::format("{:30}Source APF file:{:15}{}\n\n", "", "", ac.apf.modification_date);
  o += fmt::format(" Speeds:   CAS(LO/HI)  Mach   Mass Levels [kg]         Temperature:  {}\n", temperature_label(t.env));
  o += fmt::format(" climb   - {}   low     -  {}\n", header_speeds(s.v_cl1_kt, s.v_cl2_kt, s.m_cl), iround(t.mass_kg[0]));
  o += fmt::format(" cruise  - {}   nominal -  {:<14}Max Alt. [ft]:{:>7}\n", header_speeds(s.v_cr1_kt, s.v_cr2_kt, s.m_cr),
                   iround(t.mass_kg[1]), iround(ac.opf.h_mo_ft));
  o += fmt::format(" descent - {}   high    -  {}\n", header_speeds(s.v_des1_kt, s.v_des2_kt, s.m_des), iround(t.mass_kg[2]));
  o += rule + "\n";
  o += " FL |          CRUISE           |               CLIMB               |       DESCENT       \n";
  o += "    |  TAS          fuel        |  TAS          ROCD         fuel   |  TAS  ROCD    fuel  \n";
  o += "    | [kts]       [kg/min]      | [kts]        [fpm]       [kg/min] | [kts] [fpm] [kg/min]\n";
  o += "    |          lo   nom    hi   |         lo    nom    hi    nom    |        nom    nom   \n";
  o += rule + "\n";
  for (const auto& r : t.rows) {
    // I3, 4X, I3, 2X, 3(1X, F5.1), 5X, I3, 2X, 3(1X, I5), 3X, F5.1, 5X, I3, 2X, I5, 2X, F5.1 (6.6, with separators)
    fmt::format_to(std::back_inserter(o), "{:3} |", r.fl);
    if (r.has_cruise) {
      o += "  ";
      i(o, units::mps_to_kt(r.cruise[1].vtas), 3);
      o += "  ";
      for (const auto& c : r.cruise) {
        o += ' ';
        f(o, kg_per_min(c.fuel_kgps), 5, 1);
      }
      o += "  |";
    } else {
      o.append(27, ' ');
      o += '|';
    }
    o += "  ";
    i(o, units::mps_to_kt(r.climb[1].vtas), 3);
    o += "  ";
    for (const auto& c : r.climb) {
      o += ' ';
      i(o, std::max(0.0, fpm(c.rocd_mps)), 5);  // negative ROCD prints 0
    }
    o += "   ";
    f(o, kg_per_min(r.climb[1].fuel_kgps), 5, 1);
    o += "  |  ";
    i(o, units::mps_to_kt(r.descent.vtas), 3);
    o += "  ";
    i(o, -fpm(r.descent.rocd_mps), 5);
    o += "  ";
    f(o, kg_per_min(r.descent.fuel_kgps), 5, 1);
    o += "  \n    |                           |                                   | \n";
  }
  o += rule + "\n";
  return o;
}

namespace {
void ptd_row(std::string& o, const PointPerformance& p, bool descent) {
  // I6, 1X, I3, 1X, I6, 1X, F7.3, 1X, I7, 2(1X, F8.2), 1X, F7.2, 1X, I6, 2(1X, I9), 1X, F7.1, 1X, F7.2,
  // 1X, I7, 1X, I8, 1X, F7.2 (climb) / F8.2 (descent)   (6.7)
  i(o, units::m_to_ft(p.h_m) / 100.0, 6);
  o += ' ';
  i(o, p.air.T, 3);
  o += ' ';
  i(o, p.air.p, 6);
  o += ' ';
  f(o, p.air.rho, 7, 3);
  o += ' ';
  i(o, p.air.a, 7);
  o += ' ';
  f(o, units::mps_to_kt(p.vtas), 8, 2);
  o += ' ';
  f(o, units::mps_to_kt(p.vcas), 8, 2);
  o += ' ';
  f(o, p.mach, 7, 2);
  o += ' ';
  i(o, p.mass_kg, 6);
  o += ' ';
  i(o, p.thrust_N, 9);
  o += ' ';
  i(o, p.drag_N, 9);
  o += ' ';
  f(o, kg_per_min(p.fuel_kgps), 7, 1);
  o += ' ';
  f(o, p.esf, 7, 2);
  o += ' ';
  i(o, descent ? -fpm(p.rocd_mps) : fpm(p.rocd_mps), 7);
  o += ' ';
  i(o, p.tdc_N(), 8);
  o += ' ';
  if (descent)
    f(o, p.gamma_rad() / units::deg, 8, 2);
  else
    f(o, p.cpow_red, 7, 2);
  o += " \n";
}
}  // namespace

std::string format_ptd(const AircraftModel&, const PerformanceTable& t) {
  std::string o;
  o.reserve(200 * (4 * t.rows.size() + 20));
  o += "BADA PERFORMANCE FILE RESULTS\n=============================\n=============================\n\n";
  static const char* const names[] = {"Low", "Medium", "High"};
  const std::string climb_head =
      " FL[-] T[K] p[Pa] rho[kg/m3] a[m/s] TAS[kt] CAS[kt]    M[-] mass[kg] Thrust[N] Drag[N] Fuel[kgm] ESF[-] "
      "ROC[fpm] TDC[N]  PWC[-]\n";
  for (int m = 0; m < 3; ++m) {
    const std::string title = fmt::format("{} mass CLIMBS", names[m]);
    o += title + "\n" + std::string(title.size(), '=') + "\n\n" + climb_head;
    for (const auto& r : t.rows) ptd_row(o, r.climb[m], false);
    o += m < 2 ? "\n\n" : "\n";
  }
  const std::string title = "Medium mass DESCENTS";
  o += title + "\n" + std::string(title.size(), '=') + "\n\n";
  o += " FL[-] T[K] p[Pa] rho[kg/m3] a[m/s] TAS[kt] CAS[kt]    M[-] mass[kg] Thrust[N] Drag[N] Fuel[kgm] ESF[-] "
       "ROD[fpm] TDC[N] gammaTAS[deg]\n";
  for (const auto& r : t.rows) ptd_row(o, r.descent, true);
  o += "\nTDC stands for (Thrust - Drag) * Cred\n";
  return o;
}

std::string table_date_today() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%b %d %Y", &tm);
  return buf;
}

std::string table_date_error(const std::string& d) {
  static constexpr const char* months[] = {"Jan", "Feb", "Mar", "Apr", "May", "Jun",
                                           "Jul", "Aug", "Sep", "Oct", "Nov", "Dec"};
  const auto number = [&](std::size_t at, std::size_t n, int& v) {  // n digits at `at`
    v = 0;
    for (std::size_t i = at; i < at + n; ++i) {
      if (!std::isdigit(static_cast<unsigned char>(d[i]))) return false;
      v = 10 * v + (d[i] - '0');
    }
    return true;
  };
  int month = 0, day = 0, year = 0;
  if (d.size() == 11 && d[3] == ' ' && d[6] == ' ' && number(4, 2, day) && number(7, 4, year))
    for (int m = 0; m < 12; ++m)
      if (d.compare(0, 3, months[m]) == 0) month = m + 1;
  if (month == 0) return "expected \"Mon DD YYYY\" (e.g. \"Nov 17 2020\"), found \"" + d + "\"";
  static constexpr int days[] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  const bool leap = (year % 4 == 0 && year % 100 != 0) || year % 400 == 0;
  if (day < 1 || day > days[month - 1] + (month == 2 && leap ? 1 : 0)) return "\"" + d + "\" is not a calendar date";
  return {};
}

}  // namespace badatp
