/// @file
/// @brief Umbrella header of the BADA file loader (compiled library badatp::loader; the GRIB reader
/// of badatp/loader/weather_grib.hpp is in the library badatp::weather, which adds ecCodes).
///
/// The loader reads BADA 3 files (BADA 3.7 section 6) into the core's plain data. Every failure is a
/// badatp::LoadError naming file, line, columns and field. The parts live in badatp/loader/\*.hpp.
#pragma once

#include "badatp/loader/error.hpp"
#include "badatp/loader/apf.hpp"
#include "badatp/loader/opf.hpp"
#include "badatp/loader/gpf.hpp"
#include "badatp/loader/synonym.hpp"
#include "badatp/loader/table_reader.hpp"
#include "badatp/loader/database.hpp"
#include "badatp/loader/writer.hpp"
#include "badatp/loader/table_writer.hpp"
#include "badatp/loader/flight_plan_reader.hpp"
#include "badatp/loader/weather_grib.hpp"
