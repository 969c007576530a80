// Shared pieces of the command-line tools: run_tool() (exit statuses), atomic output files, dates,
// the BADA directory and the embedded A306.
#pragma once

#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "badatp/loader/database.hpp"
#include "badatp/loader/error.hpp"
#include "badatp/model/aircraft.hpp"

namespace CLI {
class App;
}

namespace badatp::tools {

/// A usage or environment error: the tools print it and exit with status 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// The main() of every tool: parse the command line with `app` (its name is the tool's), run `body`
/// and return its status, mapping what escapes to one exit status and one message on standard error,
/// "<tool>: error: <message>":
///   0  --help, --version (printed by CLI11 on standard output)
///   2  CLI11 parse errors: unknown option, missing or bad value, failed check (the message names
///      the option; "Run with --help" follows); UsageError (unreadable directory, unknown aircraft
///      code, ...); std::invalid_argument (input the library rejects)
///   1  badatp::LoadError (bad data in a model file: "file:line:columns: field ..."; a file or value
///      named on the command line is a UsageError, see as_usage_error); badatp::PredictionError (no
///      complete profile, with the reason); any other std::exception (e.g. a write error)
/// `body` may return other statuses of its own (ptf-diff: 1 when cells differ).
int run_tool(CLI::App& app, int argc, char** argv, const std::function<int()>& body);

/// Print "<tool>: error: <message>" on standard error (as run_tool does).
void print_error(const std::string& tool, const std::string& message);

/// f(), with a badatp::LoadError turned into a UsageError (status 2): for files and values named on
/// the command line (a directory without BADA.GPF, an unknown code, ptf-diff's tables, --tol).
template <class F>
decltype(auto) as_usage_error(F&& f) {
  try {
    return f();
  } catch (const LoadError& e) {
    throw UsageError(e.what());
  }
}

/// Open the BADA directory named by --bada-dir: UsageError if it is not a readable directory or has
/// no valid BADA.GPF.
Database open_bada_dir(const std::string& dir);

/// Write `text` to `path` atomically: into a temporary file in the same directory, then renamed over
/// `path`. On any failure the temporary file is removed and a std::runtime_error names the path.
void write_file_atomic(const std::filesystem::path& path, const std::string& text);

/// Today's date as "Mon DD YYYY" (the PTF header format).
std::string today();

/// Why `date` is not a calendar date in "Mon DD YYYY" form (the PTF header's), e.g. "Feb 31 2020";
/// empty when it is one.
std::string date_error(const std::string& date);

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
