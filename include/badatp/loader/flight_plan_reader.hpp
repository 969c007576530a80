/// @file
/// @brief badatp loader: the JSON flight-plan reader (the layout of `trajectory-generator --flight-plan`),
/// with the line and column of every value for the messages.
///
/// The layout (units at the edge: ft, kt, FL, deg; read into the SI badatp::FlightPlan):
/// @code{.json}
/// {
///   "aircraft": "A306", "mass_kg": 140000, "cruise_fl": 330, "isa_dev_K": 0,
///   "wind": {"from_deg": 270, "speed_kt": 40},
///   "departure":   {"name": "EDDF", "lat": 50.0333, "lon": 8.5706, "elevation_ft": 364},
///   "destination": {"name": "LFPG", "lat": 49.0097, "lon": 2.5479, "elevation_ft": 392},
///   "route": [
///     {"name": "RESMI", "lat": 49.45, "lon": 5.90, "fly_over": true, "alt_ft_max": 30000, "cas_kt_max": 280},
///     {"name": "STEP1", "lat": 49.30, "lon": 4.90, "cruise_fl": 350},
///     {"name": "HOLDX", "lat": 49.20, "lon": 3.60,
///      "hold": {"inbound_course_deg": 270, "direction": "right", "laps": 2, "leg_time_s": 60}}
///   ]
/// }
/// @endcode
/// Required: `aircraft` (non-empty string), `cruise_fl` (0 < FL ≤ 1000), `departure` and `destination`
/// (`lat` in [−90, 90], `lon` in [−180, 360]; `name` default "", `elevation_ft` in [−2000, 100000]
/// default 0). Optional: `mass_kg` (> 0), `isa_dev_K` (|x| ≤ 100), `wind` (`from_deg` in [0, 360] and
/// `speed_kt` ≥ 0, both required), `route` (array, may be empty). A waypoint needs `name` (string),
/// `lat` and `lon`; optional: `fly_over` (bool), `alt_ft` ("at"), `alt_ft_min`, `alt_ft_max` (each in
/// [−2000, 100000] ft; "at" excludes the other two; min ≤ max), `cas_kt_max` (in (0, 1000]), `mach_max`
/// (in (0, 1)), `cruise_fl` (step climb or descent, in (0, 1000]) and `hold` (`inbound_course_deg` in
/// [0, 360] required, `direction` "right" or "left" default right, `laps` integer ≥ 1 default 1,
/// `leg_time_s` > 0 default ICAO). Unknown and duplicate keys are errors (a misspelt constraint must
/// not be ignored), as are two consecutive equal points of departure, route, destination (a leg of
/// zero length has no course) and a holding at the destination.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <string_view>

#include "badatp/lateral/flight_plan.hpp"
#include "badatp/loader/error.hpp"

namespace badatp {

/// A place in a text file.
struct TextPosition {
  int line = 0;    ///< line, 1-based; 0 when unknown
  int column = 0;  ///< column, 1-based, counted in characters (UTF-8 code points); 0 when unknown
};

/// A flight plan read from JSON, with where each of its values stands in the file.
struct LoadedFlightPlan {
  FlightPlan plan;   ///< the plan, in SI units
  std::string file;  ///< the file name used in messages
  /// The position of the first character of every value of the file, by JSON pointer ("" the whole
  /// document, "/route/2/lat" a waypoint's latitude).
  std::map<std::string, TextPosition> positions;
  /// Where a field is written, such as the field of a badatp::FlightPlanError raised later.
  /// @param pointer a JSON pointer, e.g. "/route/2/alt_ft_max"
  /// @return the position of the pointer's value, or of its nearest ancestor present in the file (a
  ///         missing optional field: its object); {0, 0} when not even the document has one
  TextPosition position_of(const std::string& pointer) const;
};

/// Parse a JSON flight plan held in memory.
/// @param text the JSON text (UTF-8)
/// @param file_name the file name used in messages
/// @return the plan in SI units, with the positions of its values
/// @throws LoadError for a syntax error, a value of the wrong type or out of its range, a missing
///         required field, an unknown or duplicate field, a leg of zero length or a holding at the
///         destination; line and columns are those of the value concerned and field() is its JSON
///         pointer (such as "/route/2/lat")
LoadedFlightPlan parse_flight_plan(std::string_view text, const std::string& file_name);

/// Read a JSON flight-plan file.
/// @param file the file
/// @return the plan in SI units, with the positions of its values (file: the path as given)
/// @throws LoadError when the file cannot be read, or as parse_flight_plan()
LoadedFlightPlan read_flight_plan(const std::filesystem::path& file);

}  // namespace badatp
