// trajectory-generator: a whole predicted flight (climb, cruise, descent) from BADA 3 performance and
// the airline procedures (BADA 3.7 sections 3-5), as CSV or JSON, with an optional SVG profile plot.
//
// Exit status (tools::run_tool): 0 success, 1 no complete profile (the reason is printed) or a write
// error, 2 usage errors (unknown option, bad option value such as --cruise-fl nan or a --mass outside
// the OPF's range, unreadable directory, unknown aircraft code).
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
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

/// A column of the samples, the one schema of both outputs: its CSV header and JSON key (the unit is
/// in the name), and the value of a number (printed with `decimals` digits) or of a text column.
struct Column {
  const char* name;
  int decimals;
  double (*number)(const Sample&);
  std::string (*text)(const Sample&) = nullptr;
};

const Column kColumns[] = {
    {"t_s", 3, [](const Sample& s) { return s.t_s; }},
    {"dist_nm", 4, [](const Sample& s) { return s.dist_m / units::nm; }},
    {"h_ft", 2, [](const Sample& s) { return units::m_to_ft(s.h_m); }},
    {"cas_kt", 3, [](const Sample& s) { return units::mps_to_kt(s.vcas); }},
    {"tas_kt", 3, [](const Sample& s) { return units::mps_to_kt(s.vtas); }},
    {"mach", 5, [](const Sample& s) { return s.mach; }},
    {"gs_kt", 3, [](const Sample& s) { return units::mps_to_kt(s.ground_speed); }},
    {"rocd_fpm", 2, [](const Sample& s) { return units::mps_to_fpm(s.rocd_mps); }},
    {"gamma_deg", 4, [](const Sample& s) { return s.gamma_rad / units::deg; }},
    {"mass_kg", 3, [](const Sample& s) { return s.mass_kg; }},
    {"fuel_flow_kgpm", 4, [](const Sample& s) { return s.fuel_flow_kgps * units::minute; }},
    {"fuel_kg", 4, [](const Sample& s) { return s.fuel_kg; }},
    {"thrust_N", 1, [](const Sample& s) { return s.thrust_N; }},
    {"drag_N", 1, [](const Sample& s) { return s.drag_N; }},
    {"esf", 5, [](const Sample& s) { return s.esf; }},
    {"config", 0, nullptr, [](const Sample& s) { return std::string(to_string(s.config)); }},
    {"phase", 0, nullptr, [](const Sample& s) { return std::string(to_string(s.phase)); }},
    {"flags", 0, nullptr, [](const Sample& s) { return flag_names(s.flags); }},
};

std::string fixed(double v, int decimals) { return fmt::format("{:.{}f}", v, decimals); }

/// The number a CSV cell prints: JSON carries the same values as CSV.
double rounded(double v, int decimals) { return std::strtod(fixed(v, decimals).c_str(), nullptr); }

std::string csv(const Prediction& p) {
  std::string o;
  const auto row = [&o](auto&& cell) {
    for (const auto& c : kColumns) {
      if (&c != kColumns) o += ',';
      o += cell(c);
    }
    o += '\n';
  };
  row([](const Column& c) { return std::string(c.name); });
  for (const auto& s : p.samples)
    row([&s](const Column& c) { return c.text ? c.text(s) : fixed(c.number(s), c.decimals); });
  return o;
}

std::string json(const Prediction& p, const std::string& stem) {
  using Json = nlohmann::ordered_json;
  const auto totals = [](const PhaseTotals& t) {
    return Json{{"time_s", rounded(t.time_s, 3)}, {"distance_nm", rounded(t.distance_m / units::nm, 4)},
                {"fuel_kg", rounded(t.fuel_kg, 4)}};
  };
  const auto event = [](double t_s, double dist_m) {
    return Json{{"t_s", rounded(t_s, 3)}, {"dist_nm", rounded(dist_m / units::nm, 4)}};
  };
  Json samples = Json::array();
  for (const auto& s : p.samples) {
    Json row = Json::object();
    for (const auto& c : kColumns) row[c.name] = c.text ? Json(c.text(s)) : Json(rounded(c.number(s), c.decimals));
    samples.push_back(std::move(row));
  }
  const Json doc = {{"aircraft", stem},
                    {"cruise_fl", rounded(units::m_to_ft(p.cruise_h_m) / 100.0, 1)},
                    {"ceiling_limited", p.ceiling_limited},
                    {"note", p.note},
                    {"toc", event(p.toc_t_s, p.toc_dist_m)},
                    {"tod", event(p.tod_t_s, p.tod_dist_m)},
                    {"climb", totals(p.climb)},
                    {"cruise", totals(p.cruise)},
                    {"descent", totals(p.descent)},
                    {"landing_error_m", rounded(p.landing_error_m, 4)},
                    {"samples", std::move(samples)}};
  return doc.dump(2) + "\n";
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
                                        p.samples.back().t_s / units::minute, p.samples.back().fuel_kg);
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
  auto* mass_opt = app.add_option("--mass", mass, "take-off mass [kg] within the OPF's [m_min, m_max] (default m_ref)")
                       ->check(tools::positive_number());
  app.add_option("--cruise-fl", cruise_fl, "cruise flight level (0 or negative: the highest reachable); "
                                           "above the ceiling the climb levels off there")
      ->check(tools::finite_number())->capture_default_str();
  app.add_option("--distance-nm", distance_nm, "ground distance to the destination [NM]")
      ->check(tools::positive_number())->capture_default_str();
  app.add_option("--dt", dt, "integration step [s]")->check(tools::number_in(0.01, 60))->capture_default_str();
  app.add_option("--isa-dev", isa_dev, "temperature deviation from ISA [K]")->check(tools::number_in(-50, 50));
  app.add_option("--wind", wind, "tailwind in kt (negative: headwind) or a file of 'altitude_ft tailwind_kt' lines");
  app.add_option("--format", format, "csv or json")->check(CLI::IsMember({"csv", "json"}))->capture_default_str();
  app.add_option("--plot", plot_file, "write an SVG of altitude and speeds against distance");
  app.add_option("--out", out, "output file (default standard output)");
  app.add_flag("--expedited-descent", expedited, "expedited descent: drag x C_des,exp (5.4)");
  app.add_flag("--no-reduced-power", no_reduced, "climb with full max climb thrust (no 3.8 reduction)");
  app.set_version_flag("--version", std::string("trajectory-generator (badatp) ") + version_string);
  return tools::run_tool(app, argc, argv, [&] {
    Globals gl;
    const auto models = tools::load_models(bada_dir, code.empty() ? std::vector<std::string>{} : std::vector<std::string>{code}, false, gl);
    const auto& m = models.front();
    Intent in;
    in.distance_m = distance_nm * units::nm;
    in.takeoff_mass_kg = mass;
    in.reduced_power = !no_reduced;
    in.expedited_descent = expedited;
    // The default FL350 "or its ceiling": above h_max/act the climb levels off where it can.
    in.cruise_h_m = cruise_fl > 0 ? units::fl_to_m(cruise_fl) : -1.0;
    FlightEnvironment env;
    env.atmosphere.dT_isa_K = isa_dev;
    env.wind = parse_wind(wind);
    Prediction p;
    try {
      p = predict(m.model, gl, in, env, dt);
    } catch (const std::invalid_argument& e) {
      // predict() checks the take-off mass against the OPF; the other inputs were checked above.
      if (mass_opt->count() == 0) throw;
      throw tools::UsageError(
          fmt::format("--mass: {} kg is outside the OPF range of {} ({})", mass, m.stem, e.what()));
    } catch (const PredictionError& e) {
      throw PredictionError(fmt::format("no complete profile for {}: {}", m.stem, e.what()));
    }
    const std::string text = format == "json" ? json(p, m.stem) : csv(p);
    if (out.empty()) std::cout << text << std::flush;
    else tools::write_file_atomic(out, text);
    if (!plot_file.empty()) tools::write_file_atomic(plot_file, plot(p, m.stem));
    auto line = [](const char* n, const PhaseTotals& t) {
      return fmt::format("  {:<8} {:8.1f} min {:9.1f} NM {:9.1f} kg\n", n, t.time_s / units::minute,
                         t.distance_m / units::nm, t.fuel_kg);
    };
    std::cerr << fmt::format("{}: mass {:.0f} kg, cruise FL{:.0f}{}\n", m.stem, p.samples.front().mass_kg,
                             units::m_to_ft(p.cruise_h_m) / 100.0, p.ceiling_limited ? " (ceiling)" : "")
              << fmt::format("  top of climb   {:8.1f} min {:9.1f} NM\n", p.toc_t_s / units::minute,
                             p.toc_dist_m / units::nm)
              << fmt::format("  top of descent {:8.1f} min {:9.1f} NM\n", p.tod_t_s / units::minute,
                             p.tod_dist_m / units::nm)
              << line("climb", p.climb) << line("cruise", p.cruise) << line("descent", p.descent)
              << fmt::format("  total    {:8.1f} min {:9.1f} NM {:9.1f} kg (landing {:+.1f} m from the destination)\n",
                             p.samples.back().t_s / units::minute, p.samples.back().dist_m / units::nm,
                             p.samples.back().fuel_kg, p.landing_error_m);
    if (!p.note.empty()) std::cerr << "  note: " << p.note << "\n";
    return 0;
  });
}
