// Shared pieces of the command-line tools: atomic output files, dates, the embedded A306.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>

#include "badatp/model.hpp"

namespace badatp::tools {

/// A usage or environment error: the tools print it and exit with status 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Write `text` to `path` atomically: into a temporary file in the same directory, then renamed over
/// `path`. On any failure the temporary file is removed and a std::runtime_error names the path.
void write_file_atomic(const std::filesystem::path& path, const std::string& text);

/// Today's date as "Mon DD YYYY" (the PTF header format).
std::string today();

/// Check a "Mon DD YYYY" date; UsageError otherwise.
void check_date(const std::string& date);

/// The manual's A306 example from data/, embedded in the tool (OPF 6.4, APF 6.5).
AircraftModel embedded_a306();
/// The manual's BADA.GPF (6.8) values, from the embedded data/BADA.GPF.
Globals embedded_globals();

/// A model picked on the command line.
struct LoadedModel {
  std::string stem;
  AircraftModel model;
};

/// The models named by `codes` (or every model with `all`) in the BADA directory `dir`, and its
/// globals; with an empty `dir`, the embedded A306 (codes "A306"/"A306__", the default when `codes`
/// is empty). UsageError for an unreadable directory or an unknown code (with the closest codes);
/// badatp::LoadError for bad data in a file.
std::vector<LoadedModel> load_models(const std::string& dir, std::vector<std::string> codes, bool all,
                                     Globals& globals);

}  // namespace badatp::tools
