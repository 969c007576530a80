// trajectory-generator: a whole predicted flight (climb, cruise, descent) from BADA 3 performance and
// the airline procedures (BADA 3.7 sections 3-5), as CSV or JSON, with an optional SVG profile plot.
//
// Exit status: 0 success, 1 no complete profile (the reason is printed) or a write error, 2 usage errors.
#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>

#include "badatp/badatp.hpp"
#include "badatp/loader.hpp"
#include "svg_plot.hpp"
#include "cli.hpp"
#include "tool_support.hpp"

using namespace badatp;

namespace {

std::string flag_names(std::uint32_t f) {
  std::string s;
  auto add = [&](std::uint32_t bit, const char* n) {
    if (f & bit) s += std::string(s.empty() ? "" : "|") + n;
  };
  add(kFlagBelowMinSpeed, "vmin");
  add(kFlagAboveMaxSpeed, "vmo_mmo");
  add(kFlagMaxCruiseThrust, "max_cruise_thrust");
  add(kFlagCeiling, "ceiling");
  add(kFlagAccelLimited, "accel_limit");
  add(kFlagGlidePath, "glide_path");
  return s;
}

/// Wind: a number (tailwind in kt, negative for headwind) or a file of "altitude_ft tailwind_kt" lines.
WindProfile parse_wind(const std::string& arg) {
  if (arg.empty()) return {};
  char* end = nullptr;
  const double v = std::strtod(arg.c_str(), &end);
  if (end && *end == '\0' && std::isfinite(v)) return WindProfile::constant(units::kt_to_mps(v));
  std::ifstream in(arg);
  if (!in) throw tools::UsageError("--wind: '" + arg + "' is neither a number (kt) nor a readable file");
  WindProfile w;
  int n = 0;
  for (std::string line; std::getline(in, line);) {
    ++n;
    if (const auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    std::istringstream ss(line);
    double h_ft, w_kt;
    if (!(ss >> h_ft)) continue;
    std::string rest;
    if (!(ss >> w_kt) || (ss >> rest) || !std::isfinite(h_ft) || !std::isfinite(w_kt))
      throw tools::UsageError(fmt::format("{}:{}: expected 'altitude_ft tailwind_kt', found '{}'", arg, n, line));
    if (!w.h_m.empty() && units::ft_to_m(h_ft) <= w.h_m.back())
      throw tools::UsageError(fmt::format("{}:{}: altitudes must increase", arg, n));
    w.h_m.push_back(units::ft_to_m(h_ft));
    w.tailwind_mps.push_back(units::kt_to_mps(w_kt));
  }
  if (w.h_m.empty()) throw tools::UsageError("--wind: '" + arg + "' holds no 'altitude_ft tailwind_kt' line");
  return w;
}

std::string csv(const Prediction& p) {
  std::string o =
      "t_s,dist_nm,h_ft,cas_kt,tas_kt,mach,gs_kt,rocd_fpm,gamma_deg,mass_kg,fuel_flow_kgpm,fuel_kg,thrust_N,drag_N,"
      "esf,config,phase,flags\n";
  for (const auto& s : p.samples)
    o += fmt::format("{:.3f},{:.4f},{:.2f},{:.3f},{:.3f},{:.5f},{:.3f},{:.2f},{:.4f},{:.3f},{:.4f},{:.4f},{:.1f},{:.1f},"
                     "{:.5f},{},{},{}\n",
                     s.t_s, s.dist_m / units::nm, units::m_to_ft(s.h_m), units::mps_to_kt(s.vcas),
                     units::mps_to_kt(s.vtas), s.mach, units::mps_to_kt(s.ground_speed), units::mps_to_fpm(s.rocd_mps),
                     s.gamma_rad / units::deg, s.mass_kg, s.fuel_flow_kgps * 60.0, s.fuel_kg, s.thrust_N, s.drag_N,
                     s.esf, to_string(s.config), to_string(s.phase), flag_names(s.flags));
  return o;
}

std::string json(const Prediction& p, const std::string& stem) {
  auto totals = [](const PhaseTotals& t) {
    return fmt::format("{{\"time_s\": {:.3f}, \"distance_nm\": {:.4f}, \"fuel_kg\": {:.4f}}}", t.time_s,
                       t.distance_m / units::nm, t.fuel_kg);
  };
  std::string o = fmt::format(
      "{{\n  \"aircraft\": \"{}\",\n  \"cruise_fl\": {:.1f},\n  \"ceiling_limited\": {},\n  \"note\": \"{}\",\n"
      "  \"toc\": {{\"t_s\": {:.3f}, \"dist_nm\": {:.4f}}},\n  \"tod\": {{\"t_s\": {:.3f}, \"dist_nm\": {:.4f}}},\n"
      "  \"climb\": {},\n  \"cruise\": {},\n  \"descent\": {},\n  \"landing_error_m\": {:.4f},\n  \"samples\": [\n",
      stem, units::m_to_ft(p.cruise_h_m) / 100.0, p.ceiling_limited ? "true" : "false", tools::xml_escape(p.note),
      p.toc_t_s, p.toc_dist_m / units::nm, p.tod_t_s, p.tod_dist_m / units::nm, totals(p.climb), totals(p.cruise),
      totals(p.descent), p.landing_error_m);
  for (std::size_t i = 0; i < p.samples.size(); ++i) {
    const auto& s = p.samples[i];
    o += fmt::format(
        "    {{\"t_s\": {:.3f}, \"dist_nm\": {:.4f}, \"h_ft\": {:.2f}, \"cas_kt\": {:.3f}, \"tas_kt\": {:.3f}, "
        "\"mach\": {:.5f}, \"gs_kt\": {:.3f}, \"rocd_fpm\": {:.2f}, \"gamma_deg\": {:.4f}, \"mass_kg\": {:.3f}, "
        "\"fuel_flow_kgpm\": {:.4f}, \"fuel_kg\": {:.4f}, \"thrust_N\": {:.1f}, \"drag_N\": {:.1f}, \"esf\": {:.5f}, "
        "\"config\": \"{}\", \"phase\": \"{}\", \"flags\": \"{}\"}}{}\n",
        s.t_s, s.dist_m / units::nm, units::m_to_ft(s.h_m), units::mps_to_kt(s.vcas), units::mps_to_kt(s.vtas), s.mach,
        units::mps_to_kt(s.ground_speed), units::mps_to_fpm(s.rocd_mps), s.gamma_rad / units::deg, s.mass_kg,
        s.fuel_flow_kgps * 60.0, s.fuel_kg, s.thrust_N, s.drag_N, s.esf, to_string(s.config), to_string(s.phase),
        flag_names(s.flags), i + 1 < p.samples.size() ? "," : "");
  }
  return o + "  ]\n}\n";
}

std::string plot(const Prediction& p, const std::string& stem) {
  tools::Series alt{"altitude [ft]", "#1f77b4", {}, {}}, cas{"CAS [kt]", "#d62728", {}, {}},
      tas{"TAS [kt]", "#2ca02c", {}, {}}, gs{"ground speed [kt]", "#9467bd", {}, {}};
  // At most ~800 points per line (a 1 s flight has thousands of samples); keep phase changes and the end.
  const std::size_t every = std::max<std::size_t>(1, p.samples.size() / 800);
  for (std::size_t k = 0; k < p.samples.size(); ++k) {
    const auto& s = p.samples[k];
    const bool keep = k % every == 0 || k + 1 == p.samples.size() || (k > 0 && p.samples[k - 1].phase != s.phase);
    if (!keep) continue;
    const double x = s.dist_m / units::nm;
    alt.x.push_back(x);
    alt.y.push_back(units::m_to_ft(s.h_m));
    for (auto* ser : {&cas, &tas, &gs}) ser->x.push_back(x);
    cas.y.push_back(units::mps_to_kt(s.vcas));
    tas.y.push_back(units::mps_to_kt(s.vtas));
    gs.y.push_back(units::mps_to_kt(s.ground_speed));
  }
  const std::string title = fmt::format("{}: FL{:.0f}, {:.0f} NM, {:.0f} min, {:.0f} kg fuel (badatp)", stem,
                                        units::m_to_ft(p.cruise_h_m) / 100.0, p.samples.back().dist_m / units::nm,
                                        p.samples.back().t_s / 60.0, p.samples.back().fuel_kg);
  return tools::svg_chart(title, "distance [NM]", {tools::Panel{"altitude [ft]", {alt}}, tools::Panel{"speed [kt]", {cas, tas, gs}}});
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"trajectory-generator: a whole BADA 3 flight (climb, cruise, descent), fixed-step RK4.\n"
               "Without --bada-dir it flies the manual's A306 example embedded from data/.",
               "trajectory-generator"};
  std::string bada_dir, code, wind, format = "csv", plot_file, out;
  double mass = -1, cruise_fl = 350, distance_nm = 500, dt = 1.0, isa_dev = 0;
  bool expedited = false, no_reduced = false;
  app.add_option("--bada-dir", bada_dir, "BADA 3 directory (OPF, APF, BADA.GPF, synonym files)");
  app.add_option("--aircraft", code, "aircraft code: ICAO designator (via synonyms) or file stem");
  app.add_option("--mass", mass, "take-off mass [kg] (default m_ref)")->check(CLI::PositiveNumber);
  app.add_option("--cruise-fl", cruise_fl, "cruise flight level (0 or negative: the highest reachable); "
                                           "above the ceiling the climb levels off there")->capture_default_str();
  app.add_option("--distance-nm", distance_nm, "ground distance to the destination [NM]")
      ->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--dt", dt, "integration step [s]")->check(CLI::Range(0.01, 60.0))->capture_default_str();
  app.add_option("--isa-dev", isa_dev, "temperature deviation from ISA [K]")->check(CLI::Range(-50.0, 50.0));
  app.add_option("--wind", wind, "tailwind in kt (negative: headwind) or a file of 'altitude_ft tailwind_kt' lines");
  app.add_option("--format", format, "csv or json")->check(CLI::IsMember({"csv", "json"}))->capture_default_str();
  app.add_option("--plot", plot_file, "write an SVG of altitude and speeds against distance");
  app.add_option("--out", out, "output file (default standard output)");
  app.add_flag("--expedited-descent", expedited, "expedited descent: drag x C_des,exp (5.4)");
  app.add_flag("--no-reduced-power", no_reduced, "climb with full max climb thrust (no 3.8 reduction)");
  app.set_version_flag("--version", std::string("trajectory-generator (badatp) ") + version_string);
  if (const int rc = tools::parse_command_line(app, argc, argv); rc >= 0) return rc;
  try {
    Globals gl;
    const auto models = tools::load_models(bada_dir, code.empty() ? std::vector<std::string>{} : std::vector<std::string>{code}, false, gl);
    const auto& m = models.front();
    Intent in;
    in.distance_m = distance_nm * units::nm;
    in.takeoff_mass_kg = mass;
    in.reduced_power = !no_reduced;
    in.expedited_descent = expedited;
    if (mass > 0 && (mass < m.model.opf.m_min_t * 1000.0 || mass > m.model.opf.m_max_t * 1000.0))
      throw tools::UsageError(fmt::format("--mass: {} kg is outside the OPF range {} … {} kg of {}", mass,
                                          m.model.opf.m_min_t * 1000.0, m.model.opf.m_max_t * 1000.0, m.stem));
    // The default FL350 "or its ceiling": above h_max/act the climb levels off where it can.
    in.cruise_h_m = cruise_fl > 0 ? units::fl_to_m(cruise_fl) : -1.0;
    FlightEnvironment env;
    env.atmosphere.dT_isa_K = isa_dev;
    env.wind = parse_wind(wind);
    Prediction p;
    try {
      p = predict(m.model, gl, in, env, dt);
    } catch (const PredictionError& e) {
      std::cerr << "trajectory-generator: no complete profile for " << m.stem << ": " << e.what() << "\n";
      return 1;
    }
    const std::string text = format == "json" ? json(p, m.stem) : csv(p);
    if (out.empty()) std::cout << text << std::flush;
    else tools::write_file_atomic(out, text);
    if (!plot_file.empty()) tools::write_file_atomic(plot_file, plot(p, m.stem));
    auto line = [](const char* n, const PhaseTotals& t) {
      return fmt::format("  {:<8} {:8.1f} min {:9.1f} NM {:9.1f} kg\n", n, t.time_s / 60.0, t.distance_m / units::nm,
                         t.fuel_kg);
    };
    std::cerr << fmt::format("{}: mass {:.0f} kg, cruise FL{:.0f}{}\n", m.stem, p.samples.front().mass_kg,
                             units::m_to_ft(p.cruise_h_m) / 100.0, p.ceiling_limited ? " (ceiling)" : "")
              << fmt::format("  top of climb   {:8.1f} min {:9.1f} NM\n", p.toc_t_s / 60.0, p.toc_dist_m / units::nm)
              << fmt::format("  top of descent {:8.1f} min {:9.1f} NM\n", p.tod_t_s / 60.0, p.tod_dist_m / units::nm)
              << line("climb", p.climb) << line("cruise", p.cruise) << line("descent", p.descent)
              << fmt::format("  total    {:8.1f} min {:9.1f} NM {:9.1f} kg (landing {:+.1f} m from the destination)\n",
                             p.samples.back().t_s / 60.0, p.samples.back().dist_m / units::nm, p.samples.back().fuel_kg,
                             p.landing_error_m);
    if (!p.note.empty()) std::cerr << "  note: " << p.note << "\n";
    return 0;
  } catch (const tools::UsageError& e) {
    std::cerr << "trajectory-generator: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "trajectory-generator: error: " << e.what() << "\n";
    return 1;
  }
}
