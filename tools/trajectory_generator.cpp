// trajectory-generator: a whole predicted flight (climb, cruise, descent) from BADA 3 performance and
// the airline procedures (BADA 3.7 sections 3-5), as CSV or JSON, with an optional SVG profile plot;
// over a ground distance, or along the route of a JSON flight plan (--flight-plan; then also GeoJSON,
// and the plot gets a ground-track panel); on a route through a GRIB weather field (--weather: u, v
// and t on pressure levels, read with badatp::weather), whose wind and ΔT_ISA are added to the plan's.
//
// Exit status (tools::run_tool): 0 success, 1 no complete profile (the reason is printed) or a write
// error, 2 usage errors (unknown option, bad option value such as --cruise-fl nan or a --mass outside
// the OPF's range, unreadable directory, unknown aircraft code) and errors of the flight plan (its
// syntax, a value out of range, a plan the aircraft cannot fly: "FILE:LINE:COL: field 'POINTER': ..."),
// errors of the weather (a GRIB file the reader rejects: "FILE: message N: ..."; --weather without
// --flight-plan; a bad --weather-time or one outside the field's times) and a flight the weather field
// does not cover ("PLAN: the weather field does not cover the flight at t = ...").
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "badatp/badatp.hpp"
#include "badatp/loader.hpp"
#include "badatp/loader/flight_plan_reader.hpp"
#include "badatp/loader/weather_grib.hpp"
#include "badatp/lateral/route_prediction.hpp"
#include "badatp/air/weather.hpp"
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
  add(kFlagTurn, "turn");
  add(kFlagHolding, "holding");
  add(kFlagConstraint, "constraint");
  add(kFlagSpeedLimit, "speed_limit");
  add(kFlagLevelLoweredForDistance, "level_lowered");
  return s;
}

/// A full match of a finite number.
std::optional<double> number_of(const std::string& s) {
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

/// A UTC time "YYYY-MM-DDTHH:MM[:SS][Z]" (or a space for the T) as seconds since 1970-01-01T00:00Z;
/// nullopt when `s` is not of that form or not a calendar date and time.
std::optional<double> parse_utc_time(const std::string& s) {
  const auto digits = [&s](std::size_t at, std::size_t n, int& v) {
    if (at + n > s.size()) return false;
    v = 0;
    for (std::size_t i = at; i < at + n; ++i) {
      if (s[i] < '0' || s[i] > '9') return false;
      v = 10 * v + (s[i] - '0');
    }
    return true;
  };
  int y, mo, d, h, mi, sec = 0;
  if (!(digits(0, 4, y) && s.size() > 4 && s[4] == '-' && digits(5, 2, mo) && s.size() > 7 && s[7] == '-' &&
        digits(8, 2, d) && s.size() > 10 && (s[10] == 'T' || s[10] == ' ') && digits(11, 2, h) && s.size() > 13 &&
        s[13] == ':' && digits(14, 2, mi)))
    return std::nullopt;
  std::size_t at = 16;
  if (at < s.size() && s[at] == ':') {
    if (!digits(at + 1, 2, sec)) return std::nullopt;
    at += 3;
  }
  if (at < s.size() && s[at] == 'Z') ++at;
  if (at != s.size()) return std::nullopt;
  static constexpr int kDays[] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  const bool leap = (y % 4 == 0 && y % 100 != 0) || y % 400 == 0;
  if (mo < 1 || mo > 12 || d < 1 || d > kDays[mo - 1] + (mo == 2 && leap) || h > 23 || mi > 59 || sec > 59)
    return std::nullopt;
  return utc_seconds(y, mo, d, h, mi, sec);
}

/// A time on the field's clock as ISO 8601 UTC: to the minute ("2026-12-16T06:00Z"), with the seconds
/// when it has any ("2026-12-16T06:00:30Z").
std::string utc_text(double t_s) {
  const double sec = t_s - 60.0 * std::floor(t_s / 60.0);
  std::string s = iso8601_utc(t_s - sec);
  if (sec != 0.0) s.insert(s.size() - 1, fmt::format(":{:02.0f}", std::floor(sec)));
  return s;
}

/// A uniform wind "DDD/SS": from DDD degrees true at SS kt; nullopt when `arg` is not of that form.
std::optional<UniformWind> parse_wind_vector(const std::string& arg) {
  const auto slash = arg.find('/');
  if (slash == std::string::npos) return std::nullopt;
  const auto from = number_of(arg.substr(0, slash)), speed = number_of(arg.substr(slash + 1));
  if (!from || !speed) return std::nullopt;
  if (!(*from >= 0 && *from <= 360))
    throw tools::UsageError("--wind: '" + arg + "': the direction DDD (from, true) must be within 0 … 360°");
  if (!(*speed >= 0)) throw tools::UsageError("--wind: '" + arg + "': the speed SS must be >= 0 kt");
  return UniformWind{*from, units::kt_to_mps(*speed)};
}

/// Wind: a number (tailwind in kt, negative for headwind) or a file of "altitude_ft tailwind_kt" lines.
WindProfile parse_wind(const std::string& arg) {
  if (arg.empty()) return {};
  if (parse_wind_vector(arg))
    throw tools::UsageError("--wind: '" + arg + "' (DDD/SS, a wind from a direction) needs --flight-plan: a flight "
                            "over a distance has no track; give it a tailwind in kt (negative: headwind)");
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
/// in the name), and the value of a number (printed with `decimals` digits) or of a text column (which
/// may need the flight plan: the name of the next waypoint).
struct Column {
  const char* name;
  int decimals;
  double (*number)(const Sample&);
  std::string (*text)(const Sample&, const FlightPlan*) = nullptr;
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
    {"config", 0, nullptr, [](const Sample& s, const FlightPlan*) { return std::string(to_string(s.config)); }},
    {"phase", 0, nullptr, [](const Sample& s, const FlightPlan*) { return std::string(to_string(s.phase)); }},
    {"flags", 0, nullptr, [](const Sample& s, const FlightPlan*) { return flag_names(s.flags); }},
};

/// The columns of a flight on a route, after those of kColumns. dist_nm is then the distance flown
/// along the path (turns and holdings included); next_wpt is the name of the waypoint the flight
/// flies to (the destination's on the last leg, "" past it).
const Column kRouteColumns[] = {
    {"lat_deg", 6, [](const Sample& s) { return s.lat_deg; }},
    {"lon_deg", 6, [](const Sample& s) { return s.lon_deg; }},
    {"track_deg", 3, [](const Sample& s) { return s.track_deg; }},
    {"heading_deg", 3, [](const Sample& s) { return s.heading_deg; }},
    {"bank_deg", 3, [](const Sample& s) { return s.bank_deg; }},
    {"next_wpt", 0, nullptr,
     [](const Sample& s, const FlightPlan* plan) {
       if (!plan || s.next_wpt < 0) return std::string();
       const auto i = static_cast<std::size_t>(s.next_wpt);
       return i < plan->route.size() ? plan->route[i].name : i == plan->route.size() ? plan->destination.name : std::string();
     }},
};

/// The columns of a flight in a weather field (--weather), after kRouteColumns: the ΔT_ISA and the wind
/// of the wind triangle at the sample (the field's plus the plan's or --isa-dev's and --wind's).
const Column kWeatherColumns[] = {
    {"isa_dev_K", 3, [](const Sample& s) { return s.isa_dev_K; }},
    {"wind_east_kt", 3, [](const Sample& s) { return units::mps_to_kt(s.wind_east_mps); }},
    {"wind_north_kt", 3, [](const Sample& s) { return units::mps_to_kt(s.wind_north_mps); }},
};

/// The weather of a flight (--weather): the field read and the take-off time on its clock.
struct WeatherRun {
  LoadedWeather loaded;
  double departure_time_s;
};

/// The columns of the output: kColumns, kRouteColumns on a route, kWeatherColumns in a weather field.
std::vector<const Column*> columns(const FlightPlan* plan, const WeatherRun* wx) {
  std::vector<const Column*> c;
  for (const auto& x : kColumns) c.push_back(&x);
  if (plan)
    for (const auto& x : kRouteColumns) c.push_back(&x);
  if (wx)
    for (const auto& x : kWeatherColumns) c.push_back(&x);
  return c;
}

std::string fixed(double v, int decimals) { return fmt::format("{:.{}f}", v, decimals); }

/// The number a CSV cell prints: JSON carries the same values as CSV.
double rounded(double v, int decimals) { return std::strtod(fixed(v, decimals).c_str(), nullptr); }

/// A CSV cell: quoted when it holds a comma, a quote or a line break (a waypoint's name may).
std::string csv_cell(const std::string& v) {
  if (v.find_first_of(",\"\r\n") == std::string::npos) return v;
  std::string o = "\"";
  for (char ch : v) o += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return o + "\"";
}

std::string csv(const Prediction& p, const FlightPlan* plan, const WeatherRun* wx) {
  const auto cols = columns(plan, wx);
  std::string o;
  const auto row = [&o, &cols](auto&& cell) {
    for (std::size_t k = 0; k < cols.size(); ++k) {
      if (k) o += ',';
      o += cell(*cols[k]);
    }
    o += '\n';
  };
  row([](const Column& c) { return std::string(c.name); });
  for (const auto& s : p.samples)
    row([&s, plan](const Column& c) { return c.text ? csv_cell(c.text(s, plan)) : fixed(c.number(s), c.decimals); });
  return o;
}

using Json = nlohmann::ordered_json;

/// The route's part of the JSON summary: the path's length, the waypoints passed, the holdings and
/// the constraints missed (by in ft for altitudes, kt for CAS, Mach for Mach; `unit` says which).
void json_route(Json& doc, const Prediction& p) {
  doc["route_distance_nm"] = rounded(p.route_distance_m / units::nm, 4);
  // (how the turn radii settled: routes built, the last rebuilding's relative change, null when one)
  doc["route_builds"] = p.route_builds;
  doc["route_radius_change"] = std::isfinite(p.route_radius_change) ? Json(p.route_radius_change) : Json(nullptr);
  doc["route_unsettled"] = p.route_unsettled;
  Json wpts = Json::array();
  for (const auto& w : p.waypoints)
    wpts.push_back(Json{{"name", w.name},
                        {"t_s", rounded(w.t_s, 3)},
                        {"dist_nm", rounded(w.dist_m / units::nm, 4)},
                        {"h_ft", rounded(units::m_to_ft(w.h_m), 2)},
                        {"cas_kt", rounded(units::mps_to_kt(w.vcas), 3)},
                        {"tas_kt", rounded(units::mps_to_kt(w.vtas), 3)},
                        {"fuel_kg", rounded(w.fuel_kg, 4)},
                        {"lat_deg", rounded(w.lat_deg, 6)},
                        {"lon_deg", rounded(w.lon_deg, 6)}});
  doc["waypoints"] = std::move(wpts);
  Json holds = Json::array();
  for (const auto& h : p.holdings)
    holds.push_back(Json{{"name", h.name},
                         {"laps", h.laps},
                         {"time_s", rounded(h.time_s, 3)},
                         {"fuel_kg", rounded(h.fuel_kg, 4)},
                         {"distance_nm", rounded(h.distance_m / units::nm, 4)}});
  doc["holdings"] = std::move(holds);
  Json misses = Json::array();
  for (const auto& m : p.misses) {
    const bool alt = m.what.rfind("alt", 0) == 0, cas = m.what.rfind("cas", 0) == 0;
    const double by = alt ? rounded(units::m_to_ft(m.by), 1) : cas ? rounded(units::mps_to_kt(m.by), 2) : rounded(m.by, 4);
    misses.push_back(
        Json{{"name", m.name}, {"what", m.what}, {"by", by}, {"unit", alt ? "ft" : cas ? "kt" : "-"}, {"why", m.why}});
  }
  doc["constraint_misses"] = std::move(misses);
}

std::string json(const Prediction& p, const std::string& stem, const FlightPlan* plan, const WeatherRun* wx) {
  const auto totals = [](const PhaseTotals& t) {
    return Json{{"time_s", rounded(t.time_s, 3)}, {"distance_nm", rounded(t.distance_m / units::nm, 4)},
                {"fuel_kg", rounded(t.fuel_kg, 4)}};
  };
  const auto event = [](double t_s, double dist_m) {
    return Json{{"t_s", rounded(t_s, 3)}, {"dist_nm", rounded(dist_m / units::nm, 4)}};
  };
  const auto cols = columns(plan, wx);
  Json samples = Json::array();
  for (const auto& s : p.samples) {
    Json row = Json::object();
    for (const Column* c : cols)
      row[c->name] = c->text ? Json(c->text(s, plan)) : Json(rounded(c->number(s), c->decimals));
    samples.push_back(std::move(row));
  }
  Json doc = {{"aircraft", stem},
                    {"cruise_fl", rounded(units::m_to_ft(p.cruise_h_m) / 100.0, 1)},
                    {"ceiling_limited", p.ceiling_limited},
                    {"level_lowered", p.level_lowered},
                    {"requested_cruise_fl",
                     p.level_lowered ? Json(rounded(units::m_to_ft(p.requested_cruise_h_m) / 100.0, 1)) : Json(nullptr)},
                    {"note", p.note},
                    {"toc", event(p.toc_t_s, p.toc_dist_m)},
                    {"tod", event(p.tod_t_s, p.tod_dist_m)},
                    {"climb", totals(p.climb)},
                    {"cruise", totals(p.cruise)},
                    {"descent", totals(p.descent)},
                    {"landing_error_m", rounded(p.landing_error_m, 4)}};
  if (plan) {
    doc["departure"] = plan->departure.name;
    doc["destination"] = plan->destination.name;
    json_route(doc, p);
  }
  if (wx)
    doc["weather"] = Json{{"files", wx->loaded.files},
                          {"extent", wx->loaded.field.extent()},
                          {"departure_time", utc_text(wx->departure_time_s)},
                          {"messages_used", wx->loaded.messages_used},
                          {"messages_skipped", wx->loaded.messages_skipped},
                          {"notes", wx->loaded.notes}};
  doc["samples"] = std::move(samples);
  return doc.dump(2) + "\n";
}

/// A GeoJSON Point feature at (lon, lat) with the properties `props`.
Json point_feature(double lon, double lat, Json props) {
  return Json{{"type", "Feature"},
              {"geometry", {{"type", "Point"}, {"coordinates", Json::array({rounded(lon, 6), rounded(lat, 6)})}}},
              {"properties", std::move(props)}};
}

/// The feature of the plan's waypoint `i`: its passage (t_s null when not passed), its constraints,
/// its holding and the constraints missed at it.
Json waypoint_feature(const Prediction& p, const FlightPlan& plan, std::size_t i) {
  const Waypoint& w = plan.route[i];
  Json props = {{"kind", "waypoint"}, {"name", w.name}, {"index", i}};
  const auto passage = std::find_if(p.waypoints.begin(), p.waypoints.end(),
                                    [i](const Prediction::Passage& q) { return q.index == static_cast<int>(i); });
  if (passage != p.waypoints.end()) {
    props["t_s"] = rounded(passage->t_s, 3);
    props["dist_nm"] = rounded(passage->dist_m / units::nm, 4);
    props["h_ft"] = rounded(units::m_to_ft(passage->h_m), 2);
    props["cas_kt"] = rounded(units::mps_to_kt(passage->vcas), 3);
    props["fuel_kg"] = rounded(passage->fuel_kg, 4);
  } else {
    props["t_s"] = nullptr;  // not passed
  }
  const auto opt = [&props](const char* key, double v, int decimals) {
    if (!std::isnan(v)) props[key] = rounded(v, decimals);
  };
  opt("alt_ft", units::m_to_ft(w.alt_m), 1);
  opt("alt_ft_min", units::m_to_ft(w.alt_min_m), 1);
  opt("alt_ft_max", units::m_to_ft(w.alt_max_m), 1);
  opt("cas_kt_max", units::mps_to_kt(w.cas_max_mps), 2);
  opt("mach_max", w.mach_max, 4);
  opt("cruise_fl", units::m_to_ft(w.cruise_h_m) / 100.0, 1);
  props["fly_over"] = w.fly_over;
  if (w.hold) {
    Json hold = {{"inbound_course_deg", w.hold->inbound_course_deg},
                 {"direction", w.hold->right_turns ? "right" : "left"},
                 {"laps", w.hold->laps}};
    if (w.hold->leg_time_s > 0) hold["leg_time_s"] = w.hold->leg_time_s;
    props["hold"] = std::move(hold);
  }
  Json misses = Json::array();
  for (const auto& m : p.misses)
    if (m.index == static_cast<int>(i)) misses.push_back(m.what);
  if (!misses.empty()) props["constraint_misses"] = std::move(misses);
  return point_feature(w.lon_deg, w.lat_deg, std::move(props));
}

/// GeoJSON (RFC 7946) of a flight on a route: a FeatureCollection of the flown path (a LineString of
/// [lon, lat, altitude m], one position per sample, with `times_s` one per position), the departure,
/// every waypoint of the plan (waypoint_feature()) and the destination.
std::string geojson(const Prediction& p, const std::string& stem, const FlightPlan& plan) {
  Json coords = Json::array(), times = Json::array();
  for (const auto& s : p.samples) {
    coords.push_back(Json::array({rounded(s.lon_deg, 6), rounded(s.lat_deg, 6), rounded(s.h_m, 2)}));
    times.push_back(rounded(s.t_s, 3));
  }
  const Sample& last = p.samples.back();
  Json features = Json::array();
  features.push_back(Json{{"type", "Feature"},
                          {"geometry", {{"type", "LineString"}, {"coordinates", std::move(coords)}}},
                          {"properties",
                           {{"kind", "flown path"},
                            {"aircraft", stem},
                            {"departure", plan.departure.name},
                            {"destination", plan.destination.name},
                            {"cruise_fl", rounded(units::m_to_ft(p.cruise_h_m) / 100.0, 1)},
                            {"route_distance_nm", rounded(p.route_distance_m / units::nm, 4)},
                            {"time_s", rounded(last.t_s, 3)},
                            {"fuel_kg", rounded(last.fuel_kg, 4)},
                            {"times_s", std::move(times)}}}});
  const auto field = [&](const Airfield& a, const char* kind, const Sample& s) {
    return point_feature(a.lon_deg, a.lat_deg,
                         Json{{"kind", kind},
                              {"name", a.name},
                              {"elevation_ft", rounded(units::m_to_ft(a.elevation_m), 1)},
                              {"t_s", rounded(s.t_s, 3)},
                              {"fuel_kg", rounded(s.fuel_kg, 4)}});
  };
  features.push_back(field(plan.departure, "departure", p.samples.front()));
  for (std::size_t i = 0; i < plan.route.size(); ++i) features.push_back(waypoint_feature(p, plan, i));
  features.push_back(field(plan.destination, "destination", last));
  const Json doc = {{"type", "FeatureCollection"}, {"features", std::move(features)}};
  return doc.dump(1) + "\n";
}

std::string plot(const Prediction& p, const std::string& stem, const FlightPlan* plan, const WeatherRun* wx) {
  tools::Series alt{"altitude [ft]", "#1f77b4", {}, {}}, cas{"CAS [kt]", "#d62728", {}, {}},
      tas{"TAS [kt]", "#2ca02c", {}, {}}, gs{"ground speed [kt]", "#9467bd", {}, {}};
  // In a weather field: the wind along the track and its speed, and ΔT_ISA, at the samples.
  tools::Series tailwind{"tailwind [kt]", "#ff7f0e", {}, {}}, wind_speed{"wind speed [kt]", "#8c564b", {}, {}},
      dT{"ISA deviation [K]", "#17becf", {}, {}};
  tools::GroundTrack track;
  // At most ~800 points per line (a 1 s flight has thousands of samples); keep phase changes and the end.
  const std::size_t every = std::max<std::size_t>(1, p.samples.size() / 800);
  for (std::size_t k = 0; k < p.samples.size(); ++k) {
    const auto& s = p.samples[k];
    const bool turn = k > 0 && (p.samples[k - 1].bank_deg != s.bank_deg || p.samples[k - 1].next_wpt != s.next_wpt);
    const bool keep = k % every == 0 || k + 1 == p.samples.size() || (k > 0 && p.samples[k - 1].phase != s.phase);
    if (plan && (keep || turn)) {  // the map keeps the turns' ends too
      track.lon_deg.push_back(s.lon_deg);
      track.lat_deg.push_back(s.lat_deg);
    }
    if (!keep) continue;
    const double x = s.dist_m / units::nm;
    alt.x.push_back(x);
    alt.y.push_back(units::m_to_ft(s.h_m));
    for (auto* ser : {&cas, &tas, &gs}) ser->x.push_back(x);
    cas.y.push_back(units::mps_to_kt(s.vcas));
    tas.y.push_back(units::mps_to_kt(s.vtas));
    gs.y.push_back(units::mps_to_kt(s.ground_speed));
    if (wx) {
      const double tr = s.track_deg * units::deg;
      for (auto* ser : {&tailwind, &wind_speed, &dT}) ser->x.push_back(x);
      tailwind.y.push_back(units::mps_to_kt(s.wind_east_mps * std::sin(tr) + s.wind_north_mps * std::cos(tr)));
      wind_speed.y.push_back(units::mps_to_kt(std::hypot(s.wind_east_mps, s.wind_north_mps)));
      dT.y.push_back(s.isa_dev_K);
    }
  }
  const std::string title = fmt::format("{}: FL{:.0f}, {:.0f} NM, {:.0f} min, {:.0f} kg fuel (badatp)", stem,
                                        units::m_to_ft(p.cruise_h_m) / 100.0, p.samples.back().dist_m / units::nm,
                                        p.samples.back().t_s / units::minute, p.samples.back().fuel_kg);
  std::vector<tools::Panel> panels{tools::Panel{"altitude [ft]", {alt}}, tools::Panel{"speed [kt]", {cas, tas, gs}}};
  if (wx) {
    panels.push_back(tools::Panel{"wind [kt]", {tailwind, wind_speed}});
    panels.push_back(tools::Panel{"ISA deviation [K]", {dT}});
  }
  if (!plan) return tools::svg_chart(title, "distance [NM]", panels);
  track.marks.push_back({plan->departure.name, plan->departure.lon_deg, plan->departure.lat_deg, true});
  for (const auto& w : plan->route) track.marks.push_back({w.name, w.lon_deg, w.lat_deg, false});
  track.marks.push_back({plan->destination.name, plan->destination.lon_deg, plan->destination.lat_deg, true});
  return tools::svg_chart(title + fmt::format(", {} to {}", plan->departure.name, plan->destination.name),
                          "distance flown [NM]", panels, track);
}

/// "FILE:LINE:COL: field 'POINTER'" for a field of a flight plan (the nearest position the reader kept).
std::string at_field(const LoadedFlightPlan& lp, const std::string& pointer) {
  const TextPosition at = lp.position_of(pointer);
  std::string o = lp.file;
  if (at.line > 0) o += fmt::format(":{}:{}", at.line, at.column);
  return o + ": field '" + pointer + "'";
}

/// The command line, as CLI11 fills it (add_options()), and the options whose presence matters
/// (count()): --mass, --cruise-fl and --isa-dev given override the flight plan's values; --weather
/// needs --flight-plan, --weather-time needs --weather.
struct Options {
  std::string bada_dir, code, wind, format = "csv", plot_file, out, plan_file, weather_time, atmosphere;
  std::string short_distance = "adapt", samples = "every";
  std::vector<std::string> weather_files;
  double mass = -1, cruise_fl = 350, distance_nm = 500, dt = 1.0, isa_dev = 0;
  bool expedited = false, no_reduced = false;
  const CLI::Option *plan_opt = nullptr, *mass_opt = nullptr, *cruise_opt = nullptr, *isa_opt = nullptr,
                    *weather_opt = nullptr, *weather_time_opt = nullptr;
};

/// The options of what is written (--format, --plot, --out, --samples) and of the flight's laws
/// (--expedited-descent, --no-reduced-power, --short-distance).
void add_output_options(CLI::App& app, Options& o) {
  app.add_option("--format", o.format, "csv, json, or geojson (with --flight-plan)")
      ->check(CLI::IsMember({"csv", "json", "geojson"}))->capture_default_str();
  app.add_option("--plot", o.plot_file, "write an SVG of altitude and speeds against distance (and the ground track "
                                        "with --flight-plan)");
  app.add_option("--out", o.out, "output file (default standard output)");
  app.add_flag("--expedited-descent", o.expedited, "expedited descent: drag x C_des,exp (5.4)");
  app.add_flag("--no-reduced-power", o.no_reduced, "climb with full max climb thrust (no 3.8 reduction)");
  app.add_option("--short-distance", o.short_distance, "a distance too short for the climb to the cruise level and "
                                                       "the descent: adapt (fly the highest flight level that fits, "
                                                       "flagged level_lowered) or raise (no flight, exit status 1)")
      ->check(CLI::IsMember({"adapt", "raise"}))->capture_default_str();
  app.add_option("--samples", o.samples, "every (a sample per step and one at each phase change; on a flight plan "
                                         "also at each turn's ends and waypoint) or phase-ends (the first sample, "
                                         "each phase's first and the last: the same numbers, the others not written; "
                                         "--plot and geojson then draw only those points)")
      ->check(CLI::IsMember({"every", "phase-ends"}))->capture_default_str();
}

void add_options(CLI::App& app, Options& o) {
  app.add_option("--bada-dir", o.bada_dir, "BADA 3 directory (OPF, APF, BADA.GPF, synonym files)");
  app.add_option("--aircraft", o.code, "aircraft code: ICAO designator (via synonyms) or file stem (default: the "
                                       "flight plan's \"aircraft\")");
  auto* plan_opt = app.add_option("--flight-plan", o.plan_file,
                                  "JSON flight plan (route, fields, aircraft, mass, cruise level, ISA deviation, wind; "
                                  "see data/flight_plans); --aircraft, --mass, --cruise-fl, --isa-dev and --wind override it");
  o.plan_opt = plan_opt;
  o.mass_opt = app.add_option("--mass", o.mass, "take-off mass [kg] within the OPF's [m_min, m_max] (default m_ref)")
                   ->check(tools::positive_number());
  o.cruise_opt = app.add_option("--cruise-fl", o.cruise_fl, "cruise flight level (0 or negative: the highest reachable); "
                                                            "above the ceiling the climb levels off there "
                                                            "(with --flight-plan: the plan's unless given)")
                     ->check(tools::finite_number())->capture_default_str();
  app.add_option("--distance-nm", o.distance_nm, "ground distance to the destination [NM] (not with --flight-plan)")
      ->check(tools::positive_number())->capture_default_str()->excludes(plan_opt);
  app.add_option("--dt", o.dt, "integration step [s]")->check(tools::number_in(0.01, 60))->capture_default_str();
  o.isa_opt = app.add_option("--isa-dev", o.isa_dev, "temperature deviation from ISA [K] (with --weather: added to "
                                                     "the field's)")->check(tools::number_in(-50, 50));
  app.add_option("--atmosphere", o.atmosphere, "atmosphere model: bada37 (manual 3.2: p(h) moves with ΔT, and ΔT does "
                                               "not reach above the tropopause) or pressure-altitude (altitude is pressure "
                                               "altitude, as flight levels and GRIB data on pressure levels are; T = T_ISA + "
                                               "ΔT at every altitude); default: pressure-altitude with --weather, else bada37")
      ->check(CLI::IsMember({"bada37", "pressure-altitude"}));
  app.add_option("--wind", o.wind, "without --flight-plan: a tailwind in kt (negative: headwind) or a file of "
                                   "'altitude_ft tailwind_kt' lines; with it: DDD/SS, from DDD deg true at SS kt (e.g. 270/40; "
                                   "with --weather: added to the field's wind)");
  o.weather_opt = app.add_option(
      "--weather", o.weather_files,
      "GRIB file (GRIB2 or GRIB1: u, v, t on pressure levels of a regular lat/lon grid, e.g. GFS or ERA5); "
      "repeatable (e.g. one file per forecast step: merged over their times); needs --flight-plan. The field's "
      "wind and ISA deviation are added to the uniform conditions of the plan (or of --wind and --isa-dev); "
      "the output gets the columns isa_dev_K, wind_east_kt, wind_north_kt")
      ->type_name("FILE");
  o.weather_time_opt = app.add_option(
      "--weather-time", o.weather_time,
      "take-off time on the field's clock, UTC: 2026-12-16T06:00Z, 2026-12-16T06:00:00Z, 2026-12-16T06:00 or "
      "\"2026-12-16 06:00\" (default: the field's first time)")
      ->check(CLI::Validator(
          [](std::string& s) -> std::string {
            if (parse_utc_time(s)) return {};
            return "expected a UTC date and time such as 2026-12-16T06:00Z (YYYY-MM-DDTHH:MM[:SS][Z]), got '" + s + "'";
          },
          "", "TIME"))
      ->type_name("TIME");
  add_output_options(app, o);
  app.set_version_flag("--version", std::string("trajectory-generator (badatp) ") + version_string);
}

/// --weather without --flight-plan, --weather-time without --weather: UsageError.
void check_weather_options(const Options& o) {
  if (o.weather_opt->count() && !o.plan_opt->count())
    throw tools::UsageError("--weather needs --flight-plan: the field is read at the flight's position");
  if (o.weather_time_opt->count() && !o.weather_opt->count())
    throw tools::UsageError("--weather-time needs --weather: it is the take-off time on the weather field's clock");
}

/// The uniform wind of --wind on a route, DDD/SS; UsageError when it is not of that form.
UniformWind route_wind(const std::string& wind) {
  const auto w = parse_wind_vector(wind);
  if (!w)
    throw tools::UsageError("--wind: with --flight-plan give the wind as DDD/SS (from DDD deg true at SS kt, "
                            "e.g. 270/40), not '" + wind + "'");
  return *w;
}

/// The flight plan of --flight-plan, if given (a LoadError names file, line and column: an input error,
/// status 2). UsageError for --format geojson without one, and for a --wind that is not DDD/SS with one
/// (checked here, before the weather and the model are read; flight_inputs() applies it).
std::optional<LoadedFlightPlan> load_plan(const Options& o) {
  std::optional<LoadedFlightPlan> loaded;
  if (o.plan_opt->count()) loaded = tools::as_usage_error([&] { return read_flight_plan(o.plan_file); });
  if (o.format == "geojson" && !loaded)
    throw tools::UsageError("--format geojson needs --flight-plan (a flight over a distance has no positions)");
  if (loaded && !o.wind.empty()) route_wind(o.wind);
  return loaded;
}

/// The weather field of --weather, if given (a GRIB error names the file and message: an input error,
/// status 2), and the take-off time on its clock: --weather-time (UsageError outside the field's
/// times), else the field's first time.
std::optional<WeatherRun> load_weather(const Options& o) {
  if (!o.weather_opt->count()) return std::nullopt;
  std::vector<std::filesystem::path> files(o.weather_files.begin(), o.weather_files.end());
  LoadedWeather lw = tools::as_usage_error([&] { return read_grib_weather(files); });
  const std::vector<double>& times = lw.field.times_s();
  double t0 = times.front();
  if (o.weather_time_opt->count()) {
    t0 = *parse_utc_time(o.weather_time);
    if (times.size() > 1 && !(t0 >= times.front() && t0 <= times.back()))
      throw tools::UsageError(fmt::format("--weather-time: {} is outside the times of the weather field, {} … {}",
                                          utc_text(t0), utc_text(times.front()), utc_text(times.back())));
  }
  return WeatherRun{std::move(lw), t0};
}

/// The aircraft of --aircraft, else of the flight plan, else the default (tools::load_models()), and
/// the globals into `gl`; an unknown code from the plan is reported at its field.
tools::LoadedModel load_model(const Options& o, const LoadedFlightPlan* loaded, Globals& gl) {
  const std::string aircraft = !o.code.empty() ? o.code : loaded ? loaded->plan.aircraft : std::string();
  try {
    return std::move(tools::load_models(o.bada_dir, aircraft.empty() ? std::vector<std::string>{} : std::vector<std::string>{aircraft},
                                        false, gl)
                         .front());
  } catch (const tools::UsageError& e) {
    // An unknown code from the plan: say where it is written.
    if (!loaded || !o.code.empty() || std::string(e.what()).find("unknown aircraft code") == std::string::npos) throw;
    throw tools::UsageError(at_field(*loaded, "/aircraft") + ": " + e.what() + " (or give --aircraft)");
  }
}

/// The option of trajectory-generator that gives a FlightRequest's field (for its messages).
std::string option_of(const std::string& field, const LoadedFlightPlan* loaded) {
  if (field == "mass_kg") return "--mass";
  if (field == "cruise_fl") return "--cruise-fl";
  if (field == "isa_dev_K") return "--isa-dev";
  if (field == "distance_nm") return "--distance-nm";
  if (field == "wind" || field == "tailwind") return "--wind";
  if (field == "weather" || field == "departure_time_s") return "--weather";
  return loaded ? loaded->file : field;
}

/// The flight set up by the core (setup_flight()) from the options `o`, the flight plan (`loaded`,
/// null for a flight over a distance) and the weather field (`wx`, may be null). On a route the
/// options given override the plan's take-off mass, cruise level, ΔT_ISA and wind (--wind as DDD/SS);
/// without one --distance-nm, --cruise-fl (0 or less: the highest reachable), --isa-dev and --wind
/// (parse_wind()). --mass default: the plan's, else m_ref. The atmosphere model: default
/// pressure-altitude in a weather field, else bada37. A request the core refuses is a UsageError
/// naming the option (or the plan's field, for its mass).
FlightSetup flight_inputs(const Options& o, const tools::LoadedModel& m, const LoadedFlightPlan* loaded,
                          const WeatherRun* wx) {
  FlightRequest r;
  r.plan = loaded ? &loaded->plan : nullptr;
  if (!loaded) r.distance_nm = o.distance_nm;
  if (!loaded || o.cruise_opt->count()) r.cruise_fl = o.cruise_fl;
  if (o.mass_opt->count()) r.mass_kg = o.mass;
  if (!loaded || o.isa_opt->count()) r.isa_dev_K = o.isa_dev;
  if (loaded && !o.wind.empty()) r.wind = route_wind(o.wind);
  if (!loaded) r.tailwind = parse_wind(o.wind);
  if (!o.atmosphere.empty())
    r.model = o.atmosphere == "bada37" ? AtmosphereModel::Bada37 : AtmosphereModel::PressureAltitude;
  r.reduced_power = !o.no_reduced;
  r.expedited_descent = o.expedited;
  r.short_distance = o.short_distance == "raise" ? ShortDistance::Throw : ShortDistance::Adapt;
  r.samples = o.samples == "phase-ends" ? SampleOutput::PhaseEnds : SampleOutput::EveryStep;
  if (wx) {
    r.weather = &wx->loaded.field;
    r.departure_time_s = wx->departure_time_s;
  }
  try {
    return setup_flight(m.model, r);
  } catch (const FlightSetupError& e) {
    const std::string what = e.what();
    if (e.field() == "mass_kg" && loaded && !o.mass_opt->count())  // the plan's mass
      throw tools::UsageError(at_field(*loaded, "/mass_kg") + what.substr(what.find(':')));
    throw tools::UsageError(option_of(e.field(), loaded) + what.substr(e.field().size()));
  }
}

/// The predicted flight (the core's predict() of the set-up flight). Errors of the inputs are
/// UsageErrors (status 2): a field of the plan (named by file, line and column), a flight the weather
/// field does not cover; no complete profile is a PredictionError (status 1) that names the aircraft.
Prediction predict_flight(const tools::LoadedModel& m, const Globals& gl, const FlightSetup& f, const Options& o,
                          const LoadedFlightPlan* loaded, const WeatherRun* wx) {
  try {
    return predict(m.model, gl, f, o.dt);
  } catch (const FlightPlanError& e) {
    throw tools::UsageError(at_field(*loaded, e.field()) + ": " + e.what());
  } catch (const PredictionError& e) {
    // A flight out of the weather field's area or times: an input error (the plan, the field or
    // --weather-time), status 2.
    if (wx && std::string(e.what()).find("the weather field does not cover") != std::string::npos)
      throw tools::UsageError(o.plan_file + ": " + e.what());
    throw PredictionError(fmt::format("no complete profile for {}: {}", m.stem, e.what()));
  }
}

/// The samples as --format says (to --out, else standard output) and the SVG of --plot.
void write_outputs(const Options& o, const Prediction& p, const std::string& stem, const FlightPlan* plan,
                   const WeatherRun* wx) {
  const std::string text = o.format == "json"      ? json(p, stem, plan, wx)
                           : o.format == "geojson" ? geojson(p, stem, *plan)
                                                   : csv(p, plan, wx);
  if (o.out.empty()) std::cout << text << std::flush;
  else tools::write_file_atomic(o.out, text);
  if (!o.plot_file.empty()) tools::write_file_atomic(o.plot_file, plot(p, stem, plan, wx));
}

/// The summary on standard error: mass and cruise level, the route and the weather, the tops of climb
/// and descent, the phases' totals, the holdings, the constraints missed and the prediction's note.
void print_summary(const Prediction& p, const std::string& stem, const FlightPlan* plan, const WeatherRun* w) {
  auto line = [](const char* n, const PhaseTotals& t) {
    return fmt::format("  {:<8} {:8.1f} min {:9.1f} NM {:9.1f} kg\n", n, t.time_s / units::minute,
                       t.distance_m / units::nm, t.fuel_kg);
  };
  const std::string lowered = p.level_lowered ? fmt::format(" (lowered from FL{:.0f}: distance too short)",
                                                          units::m_to_ft(p.requested_cruise_h_m) / 100.0)
                                              : "";
  std::cerr << fmt::format("{}: mass {:.0f} kg, cruise FL{:.0f}{}{}\n", stem, p.samples.front().mass_kg,
                           units::m_to_ft(p.cruise_h_m) / 100.0, p.ceiling_limited ? " (ceiling)" : "", lowered);
  if (plan)
    std::cerr << fmt::format("  route    {} to {}: {} of {} waypoints passed, path {:.1f} NM, {} routes built{}\n",
                             plan->departure.name, plan->destination.name, p.waypoints.size(), plan->route.size(),
                             p.route_distance_m / units::nm, p.route_builds,
                             p.route_unsettled ? " (turn radii not settled)" : "");
  if (w) {
    std::string names;
    for (const auto& f : w->loaded.files) names += (names.empty() ? "" : ", ") + f;
    std::cerr << fmt::format("  weather  {}: {}; {} messages used, {} skipped; take-off {}\n", names,
                             w->loaded.field.extent(), w->loaded.messages_used, w->loaded.messages_skipped,
                             utc_text(w->departure_time_s));
    for (const auto& n : w->loaded.notes) std::cerr << "  weather note: " << n << "\n";
  }
  std::cerr << fmt::format("  top of climb   {:8.1f} min {:9.1f} NM\n", p.toc_t_s / units::minute,
                           p.toc_dist_m / units::nm)
            << fmt::format("  top of descent {:8.1f} min {:9.1f} NM\n", p.tod_t_s / units::minute,
                           p.tod_dist_m / units::nm)
            << line("climb", p.climb) << line("cruise", p.cruise) << line("descent", p.descent)
            << fmt::format("  total    {:8.1f} min {:9.1f} NM {:9.1f} kg (landing {:+.1f} m from the destination)\n",
                           p.samples.back().t_s / units::minute, p.samples.back().dist_m / units::nm,
                           p.samples.back().fuel_kg, p.landing_error_m);
  for (const auto& h : p.holdings)
    std::cerr << fmt::format("  holding at {}: {} laps, {:.1f} min, {:.1f} NM, {:.1f} kg\n", h.name, h.laps,
                             h.time_s / units::minute, h.distance_m / units::nm, h.fuel_kg);
  for (const auto& x : p.misses) {
    const bool alt = x.what.rfind("alt", 0) == 0, cas = x.what.rfind("cas", 0) == 0;
    std::cerr << fmt::format("  constraint missed at {}: {} by {}: {}\n", x.name, x.what,
                             alt   ? fmt::format("{:.0f} ft", units::m_to_ft(x.by))
                             : cas ? fmt::format("{:.1f} kt", units::mps_to_kt(x.by))
                                   : fmt::format("M{:.3f}", x.by),
                             x.why);
  }
  if (!p.note.empty()) std::cerr << "  note: " << p.note << "\n";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"trajectory-generator: a whole BADA 3 flight (climb, cruise, descent), fixed-step RK4, over a ground\n"
               "distance or along the route of a JSON flight plan (--flight-plan).\n"
               "Without --bada-dir it flies the manual's A306 example embedded from data/.",
               "trajectory-generator"};
  Options o;
  add_options(app, o);
  return tools::run_tool(app, argc, argv, [&] {
    check_weather_options(o);
    const std::optional<LoadedFlightPlan> loaded = load_plan(o);
    const std::optional<WeatherRun> wx = load_weather(o);
    const WeatherRun* w = wx ? &*wx : nullptr;
    Globals gl;
    const tools::LoadedModel m = load_model(o, loaded ? &*loaded : nullptr, gl);
    const FlightSetup f = flight_inputs(o, m, loaded ? &*loaded : nullptr, w);
    const FlightPlan* plan = f.plan ? &*f.plan : nullptr;
    const Prediction p = predict_flight(m, gl, f, o, loaded ? &*loaded : nullptr, w);
    write_outputs(o, p, m.stem, plan, w);
    print_summary(p, m.stem, plan, w);
    return 0;
  });
}
