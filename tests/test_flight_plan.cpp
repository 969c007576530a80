// The JSON flight-plan reader (badatp/loader/flight_plan_reader.hpp): the documented example read into its
// exact SI values; every rejected input a LoadError at the right line, column and JSON pointer
// (schema errors, zero-length legs, a holding at the destination, syntax errors, a missing file);
// the positions of values (position_of); the two sample plans of data/flight_plans.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "badatp/loader/flight_plan_reader.hpp"
#include "badatp/model/units.hpp"

using namespace badatp;

namespace {

constexpr double ft = 0.3048;
constexpr double kt = 1852.0 / 3600.0;

/// The LoadError that parsing `text` raises (the test fails when there is none).
LoadError error_of(const std::string& text) {
  try {
    (void)parse_flight_plan(text, "plan.json");
  } catch (const LoadError& e) {
    return e;
  }
  throw std::logic_error("no LoadError for:\n" + text);
}

/// Checks the position and field of the error that parsing `text` raises.
void check_error(const std::string& text, int line, int col, const std::string& field, const std::string& part = "") {
  const LoadError e = error_of(text);
  INFO(e.what());
  CHECK(e.file() == "plan.json");
  CHECK(e.line() == line);
  CHECK(e.col_begin() == col);
  CHECK(e.col_end() >= e.col_begin());
  CHECK(e.field() == field);
  if (!part.empty()) CHECK(std::string(e.what()).find(part) != std::string::npos);
}

/// A valid plan with `waypoint` as the only route point, on line 7 from column 5; `top` (if any) is
/// one more top-level member on line 2 from column 3 (the following lines move down by one).
std::string plan(const std::string& waypoint, const std::string& top = "") {
  std::string t = "{\n";
  if (!top.empty()) t += "  " + top + ",\n";
  t += "  \"aircraft\": \"A306\",\n"
       "  \"cruise_fl\": 330,\n"
       "  \"departure\": {\"name\": \"EDDF\", \"lat\": 50.0, \"lon\": 8.5},\n"
       "  \"destination\": {\"name\": \"LFPG\", \"lat\": 49.0, \"lon\": 2.5},\n"
       "  \"route\": [\n"
       "    " + waypoint + "\n"
       "  ]\n"
       "}\n";
  return t;
}

/// Column of the first occurrence of `marker` in the waypoint line of plan().
int waypoint_col(const std::string& waypoint, const std::string& marker) {
  const auto i = waypoint.find(marker);
  if (i == std::string::npos) throw std::logic_error("no '" + marker + "' in " + waypoint);
  return 5 + static_cast<int>(i);
}

/// Column of `marker` in the top-level line of plan().
int top_col(const std::string& top, const std::string& marker) { return 3 + static_cast<int>(top.find(marker)); }

const char* const example = R"({
  "aircraft": "A320",
  "mass_kg": 62000,
  "cruise_fl": 350,
  "isa_dev_K": 0,
  "wind": {"from_deg": 270, "speed_kt": 40},
  "departure":   {"name": "EDDF", "lat": 50.0333, "lon": 8.5706, "elevation_ft": 364},
  "destination": {"name": "LFPG", "lat": 49.0097, "lon": 2.5479, "elevation_ft": 392},
  "route": [
    {"name": "KOPAG", "lat": 49.95, "lon": 7.10},
    {"name": "RESMI", "lat": 49.45, "lon": 5.90, "fly_over": true, "alt_ft_max": 30000, "cas_kt_max": 280},
    {"name": "STEP1", "lat": 49.30, "lon": 4.90, "cruise_fl": 370},
    {"name": "HOLDX", "lat": 49.20, "lon": 3.60, "hold": {"inbound_course_deg": 270, "direction": "right", "laps": 2}}
  ]
}
)";

}  // namespace

TEST_CASE("the documented example is read into its SI values", "[flight_plan]") {
  const LoadedFlightPlan l = parse_flight_plan(example, "example.json");
  const FlightPlan& p = l.plan;
  CHECK(l.file == "example.json");
  CHECK(p.aircraft == "A320");
  CHECK(p.mass_kg == 62000.0);
  CHECK(p.cruise_h_m == Approx(350 * 100 * ft).epsilon(1e-15));
  CHECK(p.cruise_h_m == units::fl_to_m(350));
  CHECK(p.isa_dev_K == 0.0);
  REQUIRE(p.wind);
  CHECK(p.wind->from_deg == 270.0);
  CHECK(p.wind->speed_mps == Approx(40 * kt).epsilon(1e-15));
  CHECK(p.departure.name == "EDDF");
  CHECK(p.departure.lat_deg == 50.0333);
  CHECK(p.departure.lon_deg == 8.5706);
  CHECK(p.departure.elevation_m == Approx(364 * ft).epsilon(1e-15));
  CHECK(p.destination.name == "LFPG");
  CHECK(p.destination.lat_deg == 49.0097);
  CHECK(p.destination.lon_deg == 2.5479);
  CHECK(p.destination.elevation_m == Approx(392 * ft).epsilon(1e-15));
  REQUIRE(p.route.size() == 4);

  const Waypoint& k = p.route[0];
  CHECK(k.name == "KOPAG");
  CHECK(k.lat_deg == 49.95);
  CHECK(k.lon_deg == 7.10);
  CHECK_FALSE(k.fly_over);
  for (double c : {k.alt_m, k.alt_min_m, k.alt_max_m, k.cas_max_mps, k.mach_max, k.cruise_h_m}) CHECK(std::isnan(c));
  CHECK_FALSE(k.hold);

  const Waypoint& r = p.route[1];
  CHECK(r.name == "RESMI");
  CHECK(r.lat_deg == 49.45);
  CHECK(r.lon_deg == 5.90);
  CHECK(r.fly_over);
  CHECK(r.alt_max_m == Approx(30000 * ft).epsilon(1e-15));
  CHECK(r.cas_max_mps == Approx(280 * kt).epsilon(1e-15));
  for (double c : {r.alt_m, r.alt_min_m, r.mach_max, r.cruise_h_m}) CHECK(std::isnan(c));
  CHECK_FALSE(r.hold);

  const Waypoint& s = p.route[2];
  CHECK(s.name == "STEP1");
  CHECK(s.cruise_h_m == Approx(37000 * ft).epsilon(1e-15));
  CHECK_FALSE(s.fly_over);
  CHECK(std::isnan(s.alt_max_m));

  const Waypoint& h = p.route[3];
  CHECK(h.name == "HOLDX");
  CHECK(h.lat_deg == 49.20);
  CHECK(h.lon_deg == 3.60);
  REQUIRE(h.hold);
  CHECK(h.hold->inbound_course_deg == 270.0);
  CHECK(h.hold->right_turns);
  CHECK(h.hold->laps == 2);
  CHECK(h.hold->leg_time_s < 0);  // ICAO
}

TEST_CASE("defaults of the optional fields", "[flight_plan]") {
  const auto l = parse_flight_plan(R"({"aircraft": "A306", "cruise_fl": 330,
    "departure": {"lat": 50, "lon": 8}, "destination": {"lat": 49, "lon": 2}})", "p.json");
  CHECK(l.plan.mass_kg < 0);  // the OPF's reference mass
  CHECK(l.plan.isa_dev_K == 0.0);
  CHECK_FALSE(l.plan.wind);
  CHECK(l.plan.departure.name.empty());
  CHECK(l.plan.departure.elevation_m == 0.0);
  CHECK(l.plan.route.empty());

  const auto h = parse_flight_plan(
      plan(R"({"name": "H", "lat": 49.5, "lon": 5, "hold": {"inbound_course_deg": 90, "direction": "left", "leg_time_s": 45}})"),
      "p.json");
  REQUIRE(h.plan.route.size() == 1);
  REQUIRE(h.plan.route[0].hold);
  CHECK_FALSE(h.plan.route[0].hold->right_turns);
  CHECK(h.plan.route[0].hold->laps == 1);
  CHECK(h.plan.route[0].hold->leg_time_s == 45.0);
  CHECK(parse_flight_plan(plan(R"({"name": "A", "lat": 49.5, "lon": 5, "alt_ft": 12000, "mach_max": 0.78})"), "p.json")
            .plan.route[0]
            .alt_m == Approx(12000 * ft));
  CHECK(parse_flight_plan(plan(R"({"name": "A", "lat": 49.5, "lon": 5, "alt_ft_min": 9000, "alt_ft_max": 9000})"), "p.json")
            .plan.route[0]
            .alt_min_m == Approx(9000 * ft));
}

TEST_CASE("positions of values, and position_of a nested or missing pointer", "[flight_plan]") {
  const LoadedFlightPlan l = parse_flight_plan(example, "example.json");
  auto pos = [&](const std::string& p) {
    const TextPosition t = l.position_of(p);
    return std::to_string(t.line) + ":" + std::to_string(t.column);
  };
  CHECK(pos("") == "1:1");
  CHECK(pos("/aircraft") == "2:15");
  CHECK(pos("/wind") == "6:11");
  CHECK(pos("/wind/speed_kt") == "6:41");
  CHECK(pos("/route") == "9:12");
  CHECK(pos("/route/0") == "10:5");
  CHECK(pos("/route/1/alt_ft_max") == "11:82");
  CHECK(pos("/route/3/hold") == "13:58");
  CHECK(pos("/route/3/hold/laps") == "13:116");
  // Not in the file: the nearest ancestor.
  CHECK(pos("/route/3/hold/leg_time_s") == "13:58");
  CHECK(pos("/route/0/alt_ft_min") == "10:5");
  CHECK(pos("/route/7/lat") == "9:12");
  CHECK(pos("/nothing") == "1:1");
  CHECK(l.positions.count("/route/2/cruise_fl") == 1);
}

TEST_CASE("columns count characters; CRLF line ends; a BOM", "[flight_plan]") {
  // "Zürich" has one two-byte character before the bad latitude.
  check_error(plan(R"({"name": "Zürich", "lat": 95, "lon": 8.5})"), 7, 5 + 26, "/route/0/lat", "[-90, 90]");
  std::string crlf = plan(R"({"name": "A", "lat": 49.5, "lon": 500})");
  for (std::size_t i = 0; (i = crlf.find('\n', i)) != std::string::npos; i += 2) crlf.insert(i, "\r");
  check_error(crlf, 7, 5 + 34, "/route/0/lon", "[-180, 360]");
  // A UTF-8 byte-order mark is not a column.
  check_error("\xEF\xBB\xBF{\"aircraft\": 5}", 1, 14, "/aircraft", "a string");
}

TEST_CASE("values out of range or of the wrong type name their field and position", "[flight_plan]") {
  struct W {
    std::string waypoint, marker, field, part;
  };
  const std::vector<W> wps = {
      {R"({"name": "A", "lat": -90.5, "lon": 5})", "-90.5", "/route/0/lat", "[-90, 90]"},
      {R"({"name": "A", "lat": 49.5, "lon": -181})", "-181", "/route/0/lon", "[-180, 360]"},
      {R"({"name": "A", "lat": "49.5", "lon": 5})", "\"49.5\"", "/route/0/lat", "found '\"49.5\"'"},
      {R"({"name": "A", "lat": null, "lon": 5})", "null", "/route/0/lat", "a number"},
      {R"({"name": 7, "lat": 49.5, "lon": 5})", "7", "/route/0/name", "a string"},
      {R"({"name": "A", "lat": 49.5, "lon": 5, "fly_over": "yes"})", "\"yes\"", "/route/0/fly_over", "true or false"},
      {R"({"name": "A", "lat": 49.5, "lon": 5, "alt_ft": 100001})", "100001", "/route/0/alt_ft", "[-2000, 100000]"},
      {R"({"name": "A", "lat": 49.5, "lon": 5, "alt_ft_min": -2500})", "-2500", "/route/0/alt_ft_min", "[-2000"},
      {R"({"name": "A", "lat": 49.5, "lon": 5, "alt_ft_max": [30000]})", "[30000]", "/route/0/alt_ft_max", "a number"},
      {R"({"name": "A", "lat": 49.5, "lon": 5, "cas_kt_max": 0})", "0}", "/route/0/cas_kt_max", "(0, 1000]"},
      {R"({"name": "A", "lat": 49.5, "lon": 5, "cas_kt_max": 1000.5})", "1000.5", "/route/0/cas_kt_max", "(0, 1000]"},
      {R"({"name": "A", "lat": 49.5, "lon": 5, "mach_max": 1})", "1}", "/route/0/mach_max", "(0, 1)"},
      {R"({"name": "A", "lat": 49.5, "lon": 5, "cruise_fl": 0})", "0}", "/route/0/cruise_fl", "(0, 1000]"},
      {R"({"name": "A", "lat": 49.5, "lon": 5, "hold": {"inbound_course_deg": 361}})", "361", "/route/0/hold/inbound_course_deg", "[0, 360]"},
      {R"({"name": "A", "lat": 49.5, "lon": 5, "hold": {"inbound_course_deg": 90, "direction": "up"}})", "\"up\"", "/route/0/hold/direction", "\"right\" or \"left\""},
      {R"({"name": "A", "lat": 49.5, "lon": 5, "hold": {"inbound_course_deg": 90, "laps": 0}})", "0}", "/route/0/hold/laps", "an integer >= 1"},
      {R"({"name": "A", "lat": 49.5, "lon": 5, "hold": {"inbound_course_deg": 90, "laps": 1.5}})", "1.5", "/route/0/hold/laps", "an integer >= 1"},
      {R"({"name": "A", "lat": 49.5, "lon": 5, "hold": {"inbound_course_deg": 90, "laps": -2}})", "-2", "/route/0/hold/laps", "an integer >= 1"},
      {R"({"name": "A", "lat": 49.5, "lon": 5, "hold": {"inbound_course_deg": 90, "leg_time_s": 0}})", "0}", "/route/0/hold/leg_time_s", "> 0"},
      {R"({"name": "A", "lat": 49.5, "lon": 5, "hold": true})", "true", "/route/0/hold", "JSON object"},
      {R"("KOPAG")", "\"KOPAG\"", "/route/0", "a waypoint"},
  };
  for (const auto& w : wps) {
    SECTION(w.field + " " + w.marker) { check_error(plan(w.waypoint), 7, waypoint_col(w.waypoint, w.marker), w.field, w.part); }
  }

  struct T {
    std::string top, marker, field, part;
  };
  const std::vector<T> tops = {
      {R"("mass_kg": 0)", "0", "/mass_kg", "> 0"},
      {R"("mass_kg": "heavy")", "\"heavy\"", "/mass_kg", "> 0"},
      {R"("isa_dev_K": -100.5)", "-100.5", "/isa_dev_K", "[-100, 100]"},
      {R"("wind": {"from_deg": 400, "speed_kt": 10})", "400", "/wind/from_deg", "[0, 360]"},
      {R"("wind": {"from_deg": 40, "speed_kt": -1})", "-1", "/wind/speed_kt", ">= 0"},
      {R"("wind": {"from_deg": 40})", "{", "/wind/speed_kt", "required"},
      {R"("wind": 40)", "40", "/wind", "JSON object"},
  };
  for (const auto& t : tops) {
    SECTION(t.field + " " + t.marker) { check_error(plan(R"({"name": "A", "lat": 49.5, "lon": 5})", t.top), 2, top_col(t.top, t.marker), t.field, t.part); }
  }
}

TEST_CASE("errors of the whole plan's fields", "[flight_plan]") {
  SECTION("the document is not an object") { check_error("\n  [1, 2]\n", 2, 3, "", "a flight plan"); }
  SECTION("missing aircraft: at the plan's object") {
    check_error(R"({
  "cruise_fl": 330,
  "departure": {"lat": 50, "lon": 8},
  "destination": {"lat": 49, "lon": 2}
})",
                1, 1, "/aircraft", "required");
  }
  SECTION("empty aircraft") {
    check_error(R"({"cruise_fl": 330,
  "aircraft": "",
  "departure": {"lat": 50, "lon": 8}, "destination": {"lat": 49, "lon": 2}})",
                2, 15, "/aircraft", "non-empty");
  }
  SECTION("cruise_fl is required and a number") {
    check_error(R"({"aircraft": "A306",
  "departure": {"lat": 50, "lon": 8}, "destination": {"lat": 49, "lon": 2}})",
                1, 1, "/cruise_fl", "required");
    check_error(R"({"aircraft": "A306",
  "departure": {"lat": 50, "lon": 8}, "destination": {"lat": 49, "lon": 2},
  "cruise_fl": "350"})",
                3, 16, "/cruise_fl", "found '\"350\"'");
  }
  SECTION("missing departure, missing destination latitude") {
    check_error(R"({"aircraft": "A306", "cruise_fl": 330,
  "destination": {"lat": 49, "lon": 2}})",
                1, 1, "/departure", "required");
    check_error(R"({"aircraft": "A306", "cruise_fl": 330,
  "departure": {"lat": 50, "lon": 8},
  "destination": {"name": "LFPG", "lon": 2}})",
                3, 18, "/destination/lat", "required");
  }
  SECTION("departure elevation out of range") {
    check_error(R"({"aircraft": "A306", "cruise_fl": 330,
  "departure": {"lat": 50, "lon": 8, "elevation_ft": 200000},
  "destination": {"lat": 49, "lon": 2}})",
                2, 54, "/departure/elevation_ft", "[-2000, 100000]");
  }
  SECTION("route is not an array") {
    check_error(R"({"aircraft": "A306", "cruise_fl": 330,
  "departure": {"lat": 50, "lon": 8}, "destination": {"lat": 49, "lon": 2},
  "route": {"name": "A", "lat": 49.5, "lon": 5}})",
                3, 12, "/route", "an array");
  }
  SECTION("missing waypoint name") {
    check_error(plan(R"({"lat": 49.5, "lon": 5})"), 7, 5, "/route/0/name", "required");
  }
  SECTION("missing inbound course of a holding") {
    const std::string w = R"({"name": "A", "lat": 49.5, "lon": 5, "hold": {"laps": 2}})";
    check_error(plan(w), 7, waypoint_col(w, "{\"laps"), "/route/0/hold/inbound_course_deg", "required");
  }
}

TEST_CASE("unknown and duplicate fields are errors at the key", "[flight_plan]") {
  SECTION("misspelt constraint") {
    const std::string w = R"({"name": "A", "lat": 49.5, "lon": 5, "alt_max": 30000})";
    const LoadError e = error_of(plan(w));
    CHECK(e.line() == 7);
    CHECK(e.col_begin() == waypoint_col(w, "\"alt_max\""));
    CHECK(e.col_end() == waypoint_col(w, "\"alt_max\"") + 8);
    CHECK(e.field() == "/route/0/alt_max");
    CHECK(e.found() == "unknown field 'alt_max'");
    CHECK(e.expected().find("alt_ft_max") != std::string::npos);
    CHECK(e.expected().find("did you mean 'alt_ft_max'") != std::string::npos);
  }
  SECTION("unknown top-level field") {
    check_error(plan(R"({"name": "A", "lat": 49.5, "lon": 5})", R"("cruise_level": 330)"), 2, 3, "/cruise_level",
                "unknown field 'cruise_level'");
  }
  SECTION("unknown field of a holding") {
    const std::string w = R"({"name": "A", "lat": 49.5, "lon": 5, "hold": {"inbound_course_deg": 90, "leg_time_min": 1}})";
    check_error(plan(w), 7, waypoint_col(w, "\"leg_time_min\""), "/route/0/hold/leg_time_min", "leg_time_s");
  }
  SECTION("a field given twice") {
    const std::string w = R"({"name": "A", "lat": 49.5, "lon": 5, "lat": 49.6})";
    check_error(plan(w), 7, waypoint_col(w, "\"lat\": 49.6"), "/route/0/lat", "duplicate field 'lat'");
  }
}

TEST_CASE("altitude constraints that contradict each other", "[flight_plan]") {
  SECTION("alt_ft_min above alt_ft_max") {
    const std::string w = R"({"name": "A", "lat": 49.5, "lon": 5, "alt_ft_min": 31000, "alt_ft_max": 30000})";
    check_error(plan(w), 7, waypoint_col(w, "30000"), "/route/0/alt_ft_max", "alt_ft_min 31000");
  }
  SECTION("alt_ft with alt_ft_min") {
    const std::string w = R"({"name": "A", "lat": 49.5, "lon": 5, "alt_ft": 12000, "alt_ft_min": 11000})";
    check_error(plan(w), 7, waypoint_col(w, "\"alt_ft_min\""), "/route/0/alt_ft_min", "excludes");
  }
  SECTION("alt_ft with alt_ft_max") {
    const std::string w = R"({"name": "A", "lat": 49.5, "lon": 5, "alt_ft_max": 13000, "alt_ft": 12000})";
    check_error(plan(w), 7, waypoint_col(w, "\"alt_ft_max\""), "/route/0/alt_ft_max", "excludes");
  }
}

TEST_CASE("zero-length legs and a holding at the destination", "[flight_plan]") {
  SECTION("two equal consecutive waypoints: at the second") {
    check_error(R"({"aircraft": "A306", "cruise_fl": 330,
  "departure": {"name": "EDDF", "lat": 50.0333, "lon": 8.5706},
  "destination": {"name": "LFPG", "lat": 49.0097, "lon": 2.5479},
  "route": [
    {"name": "KOPAG", "lat": 49.95, "lon": 7.10},
    {"name": "RESMI", "lat": 49.45, "lon": 5.90},
    {"name": "STEP1", "lat": 49.30, "lon": 4.90},
      {"name": "STEP2", "lat": 49.3000000000001, "lon": 4.90}
  ]
})",
                8, 7, "/route/3", "zero length");
  }
  SECTION("first waypoint at the departure") {
    check_error(plan(R"({"name": "A", "lat": 50.0, "lon": 8.5})"), 7, 5, "/route/0", "/departure");
  }
  SECTION("longitudes 360 degrees apart are the same point") {
    check_error(R"({"aircraft": "A306", "cruise_fl": 330,
  "departure": {"lat": 50, "lon": -170},
  "destination": {"lat": 49, "lon": 2},
  "route": [{"name": "A", "lat": 50, "lon": 190}]})",
                4, 13, "/route/0", "zero length");
  }
  SECTION("last waypoint at the destination") {
    check_error(plan(R"({"name": "A", "lat": 49.0, "lon": 2.5})"), 5, 18, "/destination", "/route/0");
  }
  SECTION("departure equals destination (no route)") {
    check_error(R"({"aircraft": "A306", "cruise_fl": 330,
  "departure": {"lat": 50, "lon": 8},
  "destination": {"lat": 50, "lon": 8}})",
                3, 18, "/destination", "zero length");
  }
  SECTION("a holding at the destination") {
    const std::string w = R"({"name": "H", "lat": 49.0, "lon": 2.5, "hold": {"inbound_course_deg": 270}})";
    check_error(plan(w), 7, waypoint_col(w, "{\"inbound"), "/route/0/hold", "hold at a fix before it");
  }
}

TEST_CASE("syntax errors give their line and column", "[flight_plan]") {
  SECTION("missing comma") {
    const LoadError e = error_of(R"({
  "aircraft": "A306",
  "cruise_fl": 330
  "departure": {"lat": 50, "lon": 8}
})");
    INFO(e.what());
    CHECK(e.line() == 4);
    CHECK(e.col_begin() == 3);
    CHECK(e.field() == "/cruise_fl");
    CHECK(e.found() == "\"departure\"");
  }
  SECTION("missing comma in the route") {
    const LoadError e = error_of(plan(R"({"name": "A", "lat": 49.5 "lon": 5})"));
    INFO(e.what());
    CHECK(e.line() == 7);
    CHECK(e.col_begin() == 5 + 26);
    CHECK(e.field() == "/route/0/lat");
  }
  SECTION("truncated file: at its end") {
    const LoadError e = error_of("{\n  \"aircraft\": \"A306\",\n  \"cruise_fl\": 33\n\n");
    INFO(e.what());
    CHECK(e.line() == 3);
    CHECK(e.col_begin() == 18);
    CHECK(std::string(e.what()).find("end of input") != std::string::npos);
  }
  SECTION("truncated in a string") {
    const LoadError e = error_of("{\n  \"aircraft\": \"A3");
    INFO(e.what());
    CHECK(e.line() == 2);
    CHECK(e.field() == "/aircraft");
  }
  SECTION("empty file") {
    const LoadError e = error_of("");
    CHECK(e.line() == 1);
    CHECK(e.col_begin() == 1);
  }
  SECTION("trailing garbage") {
    const LoadError e = error_of(plan(R"({"name": "A", "lat": 49.5, "lon": 5})") + "x");
    CHECK(e.line() == 10);
    CHECK(e.col_begin() == 1);
  }
  SECTION("a comment is not JSON") { CHECK(error_of("{\n  // no\n}").line() == 2); }
}

TEST_CASE("files: the samples of data/flight_plans, and a missing one", "[flight_plan]") {
  const std::filesystem::path dir = std::filesystem::path(BADATP_DATA_DIR) / "flight_plans";
  const LoadedFlightPlan a = read_flight_plan(dir / "eddf-lfpg.json");
  CHECK(a.file == (dir / "eddf-lfpg.json").string());
  CHECK(a.plan.aircraft == "A306");
  CHECK(a.plan.mass_kg == 140000.0);
  CHECK(a.plan.cruise_h_m == units::fl_to_m(330));
  CHECK(a.plan.departure.name == "EDDF");
  CHECK(a.plan.destination.name == "LFPG");
  REQUIRE_FALSE(a.plan.route.empty());
  CHECK(a.plan.route.back().hold);

  const LoadedFlightPlan b = read_flight_plan(dir / "a306-route.json");
  CHECK(b.plan.aircraft == "A306");
  CHECK(b.plan.cruise_h_m == units::fl_to_m(350));
  REQUIRE(b.plan.route.size() == 10);
  int fly_over = 0;
  for (const auto& w : b.plan.route) {
    fly_over += w.fly_over;
    CHECK_FALSE(w.hold);
    for (double c : {w.alt_m, w.alt_min_m, w.alt_max_m, w.cas_max_mps, w.mach_max, w.cruise_h_m}) CHECK(std::isnan(c));
  }
  CHECK(fly_over == 1);
  // About 600 NM along the route (spherical Earth).
  double nm = 0, lat = b.plan.departure.lat_deg, lon = b.plan.departure.lon_deg;
  auto leg = [&](double la, double lo) {
    const double d = units::deg;
    const double h = std::pow(std::sin((la - lat) * d / 2), 2) +
                     std::cos(lat * d) * std::cos(la * d) * std::pow(std::sin((lo - lon) * d / 2), 2);
    nm += 2 * 6371008.8 * std::asin(std::sqrt(h)) / 1852.0;
    lat = la, lon = lo;
  };
  for (const auto& w : b.plan.route) leg(w.lat_deg, w.lon_deg);
  leg(b.plan.destination.lat_deg, b.plan.destination.lon_deg);
  CHECK(nm == Approx(600).margin(30));

  const std::filesystem::path missing = dir / "no-such-plan.json";
  try {
    (void)read_flight_plan(missing);
    FAIL("no LoadError");
  } catch (const LoadError& e) {
    CHECK(e.file() == missing.string());
    CHECK(e.line() == 0);
    CHECK(std::string(e.what()).find("no-such-plan.json") != std::string::npos);
  }
  CHECK_THROWS_AS(read_flight_plan(dir), LoadError);  // a directory
}
