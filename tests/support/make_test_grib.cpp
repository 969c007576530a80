// badatp-make-test-grib: synthetic GRIB files for the tool tests and the README example (built with
// the tests, not installed).
//
//   badatp-make-test-grib KIND OUT.grib2 [options]
//
// KIND: uniform, jetstream, front (a jet over a polar front: ΔT by latitude; the README's example),
// lat-linear, logp-linear, two-times (fields, see tests/support/grib_writer.hpp)
// or a broken file: missing-t, reduced-gg, truncated, bitmap, not-grib, mixed-grid.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <set>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "grib_writer.hpp"

namespace {

using badatp::test::GribMessage;
using badatp::test::SyntheticSpec;

/// "2026-12-16T00:00Z", "2026-12-16T00:00" or "2026-12-16" as seconds since 1970.
double parse_time(const std::string& s) {
  int y = 0, mo = 0, d = 0, h = 0, mi = 0;
  char tail[8] = {0};
  const int n = std::sscanf(s.c_str(), "%d-%d-%dT%d:%d%7s", &y, &mo, &d, &h, &mi, tail);
  const std::string t = tail;
  if (!((n == 3 && s.size() == 10) || n == 5 || (n == 6 && (t == "Z" || t == ":00Z" || t == ":00"))) || mo < 1 || mo > 12 ||
      d < 1 || d > 31 || h < 0 || h > 23 || mi < 0 || mi > 59)
    throw CLI::ValidationError("--time", "expected an ISO 8601 UTC time such as 2026-12-16T00:00Z, got '" + s + "'");
  return badatp::utc_seconds(y, mo, d, h, mi);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Write a synthetic GRIB file (badatp's tests and examples)", "badatp-make-test-grib"};
  static const std::vector<std::string> kinds{"uniform",   "jetstream", "front",  "lat-linear", "logp-linear", "two-times",
                                              "missing-t", "reduced-gg", "truncated", "bitmap",      "not-grib",
                                              "mixed-grid"};
  std::string kind, out, time = "2026-12-16T00:00Z";
  SyntheticSpec s;
  bool south_to_north = false, north_to_south = false, simple = false;
  app.add_option("KIND", kind, "the field or broken file")->required()->check(CLI::IsMember(kinds));
  app.add_option("OUT", out, "the file to write")->required();
  app.add_option("--wind-from", s.wind_from_deg, "uniform: wind direction, from [deg]")->check(CLI::Range(0.0, 360.0));
  app.add_option("--wind-kt", s.wind_kt, "uniform: wind speed [kt]")->check(CLI::Range(0.0, 500.0));
  app.add_option("--isa-dev", s.isa_dev_K, "uniform: temperature deviation from ISA [K]")->check(CLI::Range(-80.0, 80.0));
  app.add_option("--max-kt", s.max_kt, "jetstream, front: the jet's core speed [kt]")->check(CLI::Range(0.0, 500.0));
  app.add_option("--time", time, "the first time (ISO 8601 UTC); the second is 6 h later");
  app.add_option("--lat-min", s.lat_min, "southern edge [deg]")->check(CLI::Range(-90.0, 90.0));
  app.add_option("--lat-max", s.lat_max, "northern edge [deg]")->check(CLI::Range(-90.0, 90.0));
  app.add_option("--lon-min", s.lon_min, "western edge [deg]")->check(CLI::Range(-180.0, 360.0));
  app.add_option("--lon-max", s.lon_max, "eastern edge [deg]")->check(CLI::Range(-180.0, 360.0));
  app.add_option("--step", s.step, "grid step [deg]")->check(CLI::Range(0.01, 30.0));
  app.add_flag("--lon-0-360", s.lon_0_360, "longitudes in 0 … 360 (GRIB1; GRIB2 always stores them so)");
  auto* n2s = app.add_flag("--north-to-south", north_to_south, "rows from the north (GFS order, the default)");
  auto* s2n = app.add_flag("--south-to-north", south_to_north, "rows from the south");
  n2s->excludes(s2n);
  app.add_flag("--shuffle", s.shuffle, "messages in a scrambled order");
  app.add_option("--seed", s.seed, "seed of --shuffle");
  app.add_option("--edition", s.edition, "GRIB edition")->check(CLI::IsMember({1, 2}));
  app.add_flag("--simple-packing", simple, "simple packing, 16 bits (a realistic file) instead of IEEE 64-bit");
  app.add_flag("--gh", s.with_gh, "also geopotential height (gh) messages");
  try {
    app.parse(argc, argv);
    s.t0_s = parse_time(time);
    if (!(s.lat_min < s.lat_max) || !(s.lon_min < s.lon_max))
      throw CLI::ValidationError("--lat-min/--lat-max/--lon-min/--lon-max", "need min < max");
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);  // prints the help or the error
    return rc == 0 ? 0 : 2;
  }
  s.north_to_south = !south_to_north;
  s.ieee = !simple;
  try {
    const badatp::test::TestFile f = badatp::test::write_test_file(out, kind, s);
    std::set<double> levels;
    for (const auto& m : f.messages) levels.insert(m.level_hPa);
    if (f.messages.empty() || kind == "reduced-gg") {
      fmt::print("badatp-make-test-grib: {}: {}, {} messages ({} bytes)\n", out, f.what, f.messages.size(), f.bytes.size());
    } else {
      const GribMessage& m = f.messages.front();
      fmt::print("badatp-make-test-grib: {}: {}, {} GRIB{} messages, {} levels, {} times from {} every {} h, {}x{} points "
                 "(lat {:g} … {:g}, lon {:g} … {:g}, step {:g}°) ({} bytes)\n",
                 out, f.what, f.messages.size(), s.edition, levels.size(), s.n_times, badatp::iso8601_utc(s.t0_s), s.dt_h,
                 m.ni(), m.nj(), s.lat_min, s.lat_max, s.lon_min, s.lon_max, s.step, f.bytes.size());
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "badatp-make-test-grib: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
