// PTF and PTD writers (BADA 3.7 sections 6.6 and 6.7) in the layout of EUROCONTROL's demo files.
#include "badatp/table_writer.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include <fmt/format.h>

namespace badatp {

double round_for_print(double x, int decimals) {
  const double scale = std::pow(10.0, decimals);
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.12g", x * scale);
  const double snapped = std::strtod(buf, nullptr);
  const double r = std::floor(std::fabs(snapped) + 0.5);
  return std::copysign(r, snapped) / scale;
}

namespace {
long iround(double x) { return static_cast<long>(round_for_print(x, 0)); }
std::string f(double x, int width, int decimals) {
  double r = round_for_print(x, decimals);
  if (r == 0.0) r = 0.0;  // no "-0.0"
  return fmt::format("{:{}.{}f}", r, width, decimals);
}
std::string i(double x, int width) { return fmt::format("{:{}d}", iround(x), width); }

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
    o += fmt::format("{:3} |", r.fl);
    if (r.has_cruise) {
      o += "  " + i(units::mps_to_kt(r.cruise[1].vtas), 3) + "  ";
      for (const auto& c : r.cruise) o += " " + f(kg_per_min(c.fuel_kgps), 5, 1);
      o += "  |";
    } else {
      o += std::string(27, ' ') + "|";
    }
    o += "  " + i(units::mps_to_kt(r.climb[1].vtas), 3) + "  ";
    for (const auto& c : r.climb) o += " " + i(std::max(0.0, fpm(c.rocd_mps)), 5);  // negative ROCD prints 0
    o += "   " + f(kg_per_min(r.climb[1].fuel_kgps), 5, 1) + "  |";
    o += "  " + i(units::mps_to_kt(r.descent.vtas), 3) + "  " + i(-fpm(r.descent.rocd_mps), 5) + "  " +
         f(kg_per_min(r.descent.fuel_kgps), 5, 1) + "  \n";
    o += "    |                           |                                   | \n";
  }
  o += rule + "\n";
  return o;
}

namespace {
std::string ptd_row(const PointPerformance& p, bool descent) {
  // I6, 1X, I3, 1X, I6, 1X, F7.3, 1X, I7, 2(1X, F8.2), 1X, F7.2, 1X, I6, 2(1X, I9), 1X, F7.1, 1X, F7.2,
  // 1X, I7, 1X, I8, 1X, F7.2 (climb) / F8.2 (descent)   (6.7)
  std::string o;
  o += i(units::m_to_ft(p.h_m) / 100.0, 6);
  o += " " + i(p.air.T, 3);
  o += " " + i(p.air.p, 6);
  o += " " + f(p.air.rho, 7, 3);
  o += " " + i(p.air.a, 7);
  o += " " + f(units::mps_to_kt(p.vtas), 8, 2);
  o += " " + f(units::mps_to_kt(p.vcas), 8, 2);
  o += " " + f(p.mach, 7, 2);
  o += " " + i(p.mass_kg, 6);
  o += " " + i(p.thrust_N, 9);
  o += " " + i(p.drag_N, 9);
  o += " " + f(kg_per_min(p.fuel_kgps), 7, 1);
  o += " " + f(p.esf, 7, 2);
  o += " " + i(descent ? -fpm(p.rocd_mps) : fpm(p.rocd_mps), 7);
  o += " " + i(p.tdc_N(), 8);
  if (descent)
    o += " " + f(p.gamma_rad() / units::deg, 8, 2);
  else
    o += " " + f(p.cpow_red, 7, 2);
  return o + " \n";
}
}  // namespace

std::string format_ptd(const AircraftModel&, const PerformanceTable& t) {
  std::string o = "BADA PERFORMANCE FILE RESULTS\n=============================\n=============================\n\n";
  static const char* const names[] = {"Low", "Medium", "High"};
  const std::string climb_head =
      " FL[-] T[K] p[Pa] rho[kg/m3] a[m/s] TAS[kt] CAS[kt]    M[-] mass[kg] Thrust[N] Drag[N] Fuel[kgm] ESF[-] "
      "ROC[fpm] TDC[N]  PWC[-]\n";
  for (int m = 0; m < 3; ++m) {
    const std::string title = fmt::format("{} mass CLIMBS", names[m]);
    o += title + "\n" + std::string(title.size(), '=') + "\n\n" + climb_head;
    for (const auto& r : t.rows) o += ptd_row(r.climb[m], false);
    o += m < 2 ? "\n\n" : "\n";
  }
  const std::string title = "Medium mass DESCENTS";
  o += title + "\n" + std::string(title.size(), '=') + "\n\n";
  o += " FL[-] T[K] p[Pa] rho[kg/m3] a[m/s] TAS[kt] CAS[kt]    M[-] mass[kg] Thrust[N] Drag[N] Fuel[kgm] ESF[-] "
       "ROD[fpm] TDC[N] gammaTAS[deg]\n";
  for (const auto& r : t.rows) o += ptd_row(r.descent, true);
  o += "\nTDC stands for (Thrust - Drag) * Cred\n";
  return o;
}

}  // namespace badatp
