/// @file
/// @brief badatp::weather: the GRIB reader (GRIB2 and GRIB1, through ecCodes) that fills a
/// badatp::GriddedWeather from forecasts or reanalyses on pressure levels (GFS, ERA5, ...).
///
/// What is read: the messages whose `shortName` is `u` (eastward wind [m/s]), `v` (northward wind
/// [m/s]) or `t` (temperature [K]) on isobaric levels (`typeOfLevel` isobaricInhPa, level in hPa, or
/// isobaricInPa, level in Pa), on a regular latitude/longitude grid (`gridType` regular_ll), at their
/// validity time (`validityDate`, `validityTime`, UTC). Every other message (other variables, other
/// level types such as surface or 10 m winds) is skipped and counted. Geopotential height `gh` is
/// skipped too, with a note: the field's altitude is the pressure altitude of each level's
/// pressure (the BADA atmosphere's own), so geopotential height is not needed.
///
/// Messages may come in any order, levels in any order, and from several files (such as one GFS
/// file per forecast step): they are merged into one field over the union of their times. Grids may
/// scan north to south or south to north, west to east or east to west, with longitudes in
/// 0 … 360 or −180 … 180. The grid step is that of the first and last grid points (the stated
/// increment, stored to a finite resolution, must agree with it to 0.001°); a grid that closes round
/// the globe within that resolution is taken as global.
///
/// Errors (a badatp::LoadError naming the file and, where there is one, the message number, 1-based
/// within its file): a file that cannot be read, holds no GRIB message, is truncated or that ecCodes
/// cannot decode; a u/v/t message on a grid that is not regular_ll, on a grid other than the first
/// u/v/t message's, with columns scanned first (jPointsAreConsecutive) or alternate row scanning, with
/// missing values (a bitmap), with a non-finite value or a temperature that is not positive; the same
/// variable, level and time twice; no u, no v or no t at all. A level that lacks a variable at one of
/// the times is dropped, with a note; when no level is complete at every time, that is an error.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "badatp/loader/error.hpp"
#include "badatp/air/weather.hpp"

namespace badatp {

/// A weather field read from GRIB files, with what was read.
struct LoadedWeather {
  GriddedWeather field;            ///< the field: the complete levels at the union of the files' times
  std::vector<std::string> files;  ///< the files read (paths as given)
  int messages_used = 0;           ///< u, v and t messages taken into the field
  /// messages not taken: other variables, other level types, geopotential height (gh), and the
  /// messages of dropped levels
  int messages_skipped = 0;
  /// What was left out and why, one line each: "gh (geopotential height) ignored: …", "level
  /// 925 hPa dropped: no t at 2026-12-16T06:00Z"
  std::vector<std::string> notes;
};

/// Read u, v and t on pressure levels from GRIB files (GRIB2 or GRIB1) into one field.
/// @param files the files, in any order (their messages are merged; at least one file)
/// @return the field, the files, the counts of messages used and skipped, and notes
/// @throws LoadError for an unreadable, empty, truncated or undecodable file, an unsupported or
///         inconsistent grid, missing or non-finite values, a duplicate message, no u, v or t at all,
///         or no level complete at every time (the file and, where there is one, the message number
///         are named)
LoadedWeather read_grib_weather(const std::vector<std::filesystem::path>& files);

/// Read u, v and t on pressure levels from one GRIB file.
/// @param file the file
/// @return the field, the file, the counts of messages used and skipped, and notes
/// @throws LoadError as read_grib_weather(const std::vector<std::filesystem::path>&)
LoadedWeather read_grib_weather(const std::filesystem::path& file);

}  // namespace badatp
