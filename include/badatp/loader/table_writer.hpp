/// @file
/// @brief PTF (6.6) and PTD (6.7) text in the layout of EUROCONTROL's files (compiled: badatp::loader).
#pragma once

#include <string>

#include "badatp/model/aircraft.hpp"
#include "badatp/model/performance_table.hpp"

namespace badatp {

/// Header facts of a PTF that are not in the table itself.
struct TableHeader {
  std::string date;  ///< creation date as "Mon DD YYYY"
};

/// Round half away from zero to `decimals` after snapping x to 12 significant digits, so a value
/// that is an exact decimal tie in real arithmetic prints the same whichever side of .5 the binary
/// result landed (test "ptf_rounding_of_exact_ties").
/// @param x the value (any unit); non-finite values are returned unchanged
/// @param decimals number of decimals, ≥ 0
/// @return x rounded to `decimals` decimals
double round_for_print(double x, int decimals);

/// The PTF text (6.6) of a table.
/// @param ac the aircraft model (header: type, files' dates, speeds)
/// @param t the table (performance_table())
/// @param h header facts not in the table (creation date)
/// @return the file's text
std::string format_ptf(const AircraftModel& ac, const PerformanceTable& t, const TableHeader& h);
/// The PTD text (6.7) of a table, as in EUROCONTROL's demo PTD files (no header block).
/// @param ac the aircraft model
/// @param t the table (performance_table())
/// @return the file's text
std::string format_ptd(const AircraftModel& ac, const PerformanceTable& t);

/// Today's UTC date as a table header gives it by default: "Mon DD YYYY" (e.g. "Dec 16 2026").
/// @return the date
std::string table_date_today();

/// Why a header date is not a "Mon DD YYYY" calendar date.
/// @param date the date, e.g. "Nov 17 2020"
/// @return what is wrong; empty when it is a calendar date in that form
std::string table_date_error(const std::string& date);

}  // namespace badatp
