// PTF and PTD writers (BADA 3.7 sections 6.6 and 6.7) in the layout of EUROCONTROL's demo files.
#include "badatp/loader/table_writer.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <string>
#include <vector>

#include <fmt/format.h>

namespace badatp {

namespace {
constexpr double kP10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                           1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

/// round_for_print(x, decimals) · 10^decimals: the rounded value as a whole number (a double that
/// holds an integer), with x's sign; x finite and decimals in 0..6.
double rounded_units(double x, int decimals) {
  const double y = x * kP10[decimals];
  const double ay = std::fabs(y);
  if (ay == 0.0) return 0.0;
  // Away from a tie the snap cannot change the result: it moves |y| by at most 5e-12·|y| (half a
  // unit of the 12th digit), so where the fraction is more than 1e-10·|y| from 0.5 the rounding is
  // the integer part plus one above 0.5 (no exponent, no division: most of a table's fields).
  if (ay < 4.0e15) {
    const double whole = static_cast<double>(static_cast<long long>(ay));
    const double fraction = ay - whole;  // exact
    if (std::fabs(fraction - 0.5) > 1e-10 * ay) return std::copysign(fraction > 0.5 ? whole + 1.0 : whole, y);
  }
  // Snap |y| to 12 significant digits, then round half away from zero. The decimal exponent comes
  // from the exact powers of ten (they differ from floor(log10) only within an ulp or so of a power of
  // ten, where snapping to 12 or 13 digits gives that power either way) — log10 cost most of a field.
  int e;
  if (ay >= 1.0 && ay < 1e22) {
    // floor(log10 ay) is floor(b·log10 2) or one more, b the binary exponent; (b·1233) >> 12 is
    // floor(b·log10 2) for every b in 0..73 (1e22 < 2^74)
    std::uint64_t bits;
    std::memcpy(&bits, &ay, sizeof bits);
    const int b = static_cast<int>((bits >> 52) & 0x7ff) - 1023;
    e = (b * 1233) >> 12;
    if (kP10[e + 1] <= ay) ++e;
  } else {
    e = static_cast<int>(std::floor(std::log10(ay)));
  }
  const int k = 11 - e;
  // Round to an integer, half to even as nearbyint() in the default rounding mode: adding and
  // subtracting 2^52 leaves no fraction bits (the scaled value is below 10^12 < 2^52).
  constexpr double two52 = 4503599627370496.0;
  double snapped = ay;
  if (k >= 0 && k <= 22) snapped = (ay * kP10[k] + two52 - two52) / kP10[k];
  else if (k < 0 && -k <= 22) snapped = (ay / kP10[-k] + two52 - two52) * kP10[-k];
  // floor(snapped + 0.5) of a non-negative value: truncation, exact below 2^63 (else keep floor)
  const double half_up = snapped + 0.5;
  const double rounded = half_up < 9.2e18 ? static_cast<double>(static_cast<long long>(half_up)) : std::floor(half_up);
  return std::copysign(rounded, y);
}
}  // namespace

double round_for_print(double x, int decimals) {
  if (decimals < 0 || decimals > 6 || !std::isfinite(x)) return x;
  return rounded_units(x, decimals) / kP10[decimals];
}

namespace {
long iround(double x) { return static_cast<long>(round_for_print(x, 0)); }
/// One line of a table, built in a local buffer and appended to the output when it goes out of
/// scope (appending each field and separator cost a memmove call: 15 % of the PTD text).
class Line {
 public:
  explicit Line(std::string& out) : out_(out) {}
  Line(const Line&) = delete;
  Line& operator=(const Line&) = delete;
  ~Line() { flush(); }
  Line& operator+=(char c) {
    room(1);
    *w_++ = c;
    return *this;
  }
  Line& operator+=(const char* s) {
    for (; *s != '\0'; ++s) *this += *s;
    return *this;
  }
  void append(std::size_t n, char c) {
    for (std::size_t j = 0; j < n; ++j) *this += c;
  }
  void append(const char* s, std::size_t n) {
    for (std::size_t j = 0; j < n; ++j) *this += s[j];
  }
  /// A place in the line, for since().
  struct Mark {
    const char* at;
    unsigned flushes;
  };
  Mark here() const { return {w_, flushes_}; }
  /// The length of the text written since `m` (it starts at m.at), or 0 when the buffer was
  /// flushed in between.
  std::size_t since(const Mark& m) const {
    return m.flushes == flushes_ ? static_cast<std::size_t>(w_ - m.at) : 0;
  }
  /// Right-aligned decimal text of x rounded as round_for_print(x, decimals), at least `width`
  /// characters (Fortran Fw.d; Iw for decimals = 0), no "-0.0". A value that is not finite or too
  /// large to print fills the field with '*', as Fortran does.
  void fixed(double x, int width, int decimals) {
    constexpr int kMaxField = 48;
    if (width > kMaxField) width = kMaxField;
    room(kMaxField);
    const double units = std::fabs(x) * kP10[decimals] < 1e18 ? rounded_units(x, decimals) : HUGE_VAL;  // (NaN: HUGE_VAL)
    if (!(std::fabs(units) < 1e18)) {
      append(static_cast<std::size_t>(std::max(width, 1)), '*');
      return;
    }
    const bool neg = units < 0;  // false for the -0.0 of a negative value that rounds to zero
    const fmt::format_int text(static_cast<unsigned long long>(std::fabs(units)));
    const char* digits = text.data();
    const int n = static_cast<int>(text.size());
    const int whole = std::max(n - decimals, 1);  // digits before the point, "0" when none
    const int length = neg + whole + (decimals > 0 ? 1 + decimals : 0);
    for (int j = length; j < width; ++j) *w_++ = ' ';
    if (neg) *w_++ = '-';
    // the digits with zeros in front up to decimals + 1 of them, the point before the last decimals
    const int zeros = whole + decimals - n;
    for (int j = 0; j < zeros; ++j) {
      if (j == whole) *w_++ = '.';
      *w_++ = '0';
    }
    for (int j = zeros; j < whole + decimals; ++j) {
      if (j == whole) *w_++ = '.';
      *w_++ = digits[j - zeros];
    }
  }

 private:
  void room(std::ptrdiff_t n) {
    if (buf_ + sizeof buf_ - w_ < n) flush();
  }
  void flush() {
    out_.append(buf_, static_cast<std::size_t>(w_ - buf_));
    w_ = buf_;
    ++flushes_;
  }
  std::string& out_;
  char buf_[256];
  char* w_ = buf_;
  unsigned flushes_ = 0;
};
/// Fixed-point field (Fortran Fw.d): the value rounded as round_for_print, then printed.
void f(Line& o, double x, int width, int decimals) { o.fixed(x, width, decimals); }
/// Integer field (Fortran Iw).
void i(Line& o, double x, int width) { o.fixed(x, width, 0); }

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
    Line row(o);
    i(row, r.fl, 3);
    row += " |";
    if (r.has_cruise) {
      row += "  ";
      i(row, units::mps_to_kt(r.cruise[1].vtas), 3);
      row += "  ";
      for (const auto& c : r.cruise) {
        row += ' ';
        f(row, kg_per_min(c.fuel_kgps), 5, 1);
      }
      row += "  |";
    } else {
      row.append(27, ' ');
      row += '|';
    }
    row += "  ";
    i(row, units::mps_to_kt(r.climb[1].vtas), 3);
    row += "  ";
    for (const auto& c : r.climb) {
      row += ' ';
      i(row, std::max(0.0, fpm(c.rocd_mps)), 5);  // negative ROCD prints 0
    }
    row += "   ";
    f(row, kg_per_min(r.climb[1].fuel_kgps), 5, 1);
    row += "  |  ";
    i(row, units::mps_to_kt(r.descent.vtas), 3);
    row += "  ";
    i(row, -fpm(r.descent.rocd_mps), 5);
    row += "  ";
    f(row, kg_per_min(r.descent.fuel_kgps), 5, 1);
    row += "  \n    |                           |                                   | \n";
  }
  o += rule + "\n";
  return o;
}

namespace {
/// The text of a run of a row's fields, kept with the values it was printed from: the atmosphere
/// (FL, T, p, rho, a) of a table row is the same in its three climbs and its descent, and the
/// speeds (TAS, CAS, M) in its three climbs. Equal bits give equal text.
template <std::size_t N>
struct FieldsText {
  std::array<double, N> key{};
  std::array<char, 16 * N> text{};
  std::size_t length = 0;  // 0: nothing kept

  /// Appends the kept text if it was printed from `values`; false if not.
  bool reuse(Line& o, const std::array<double, N>& values) const {
    if (length == 0 || std::memcmp(key.data(), values.data(), sizeof key) != 0) return false;
    o.append(text.data(), length);
    return true;
  }
  /// Keeps the text written to `o` since `from`, printed from `values`.
  void keep(const std::array<double, N>& values, const Line& o, const Line::Mark& from) {
    const std::size_t n = o.since(from);
    key = values;
    length = n <= text.size() ? n : 0;
    if (length != 0) std::memcpy(text.data(), from.at, length);
  }
};
struct RowText {
  FieldsText<5> atmosphere;
  FieldsText<3> speeds;
};

void ptd_row(std::string& out, const PointPerformance& p, bool descent, RowText& kept) {
  Line o(out);
  // I6, 1X, I3, 1X, I6, 1X, F7.3, 1X, I7, 2(1X, F8.2), 1X, F7.2, 1X, I6, 2(1X, I9), 1X, F7.1, 1X, F7.2,
  // 1X, I7, 1X, I8, 1X, F7.2 (climb) / F8.2 (descent)   (6.7)
  const std::array<double, 5> atmosphere{p.h_m, p.air.T, p.air.p, p.air.rho, p.air.a};
  if (!kept.atmosphere.reuse(o, atmosphere)) {
    const Line::Mark from = o.here();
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
    kept.atmosphere.keep(atmosphere, o, from);
  }
  const std::array<double, 3> speeds{p.vtas, p.vcas, p.mach};
  if (!kept.speeds.reuse(o, speeds)) {
    const Line::Mark from = o.here();
    f(o, units::mps_to_kt(p.vtas), 8, 2);
    o += ' ';
    f(o, units::mps_to_kt(p.vcas), 8, 2);
    o += ' ';
    f(o, p.mach, 7, 2);
    o += ' ';
    kept.speeds.keep(speeds, o, from);
  }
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
  std::vector<RowText> kept(t.rows.size());
  for (int m = 0; m < 3; ++m) {
    const std::string title = fmt::format("{} mass CLIMBS", names[m]);
    o += title + "\n" + std::string(title.size(), '=') + "\n\n" + climb_head;
    for (std::size_t k = 0; k < t.rows.size(); ++k) ptd_row(o, t.rows[k].climb[m], false, kept[k]);
    o += m < 2 ? "\n\n" : "\n";
  }
  const std::string title = "Medium mass DESCENTS";
  o += title + "\n" + std::string(title.size(), '=') + "\n\n";
  o += " FL[-] T[K] p[Pa] rho[kg/m3] a[m/s] TAS[kt] CAS[kt]    M[-] mass[kg] Thrust[N] Drag[N] Fuel[kgm] ESF[-] "
       "ROD[fpm] TDC[N] gammaTAS[deg]\n";
  for (std::size_t k = 0; k < t.rows.size(); ++k) ptd_row(o, t.rows[k].descent, true, kept[k]);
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
