// GRIB reader (badatp::weather): u, v and t on pressure levels through the ecCodes C API into a
// badatp::GriddedWeather. Every ecCodes call's return code is checked; any failure is a LoadError
// naming the file and the message.
#include "badatp/loader/weather_grib.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <set>
#include <stdexcept>
#include <tuple>
#include <utility>

#include <eccodes.h>
#include <fmt/format.h>

namespace badatp {

namespace {

constexpr int kU = 0, kV = 1, kT = 2;
constexpr const char* kVarName[3] = {"u", "v", "t"};
constexpr const char* kVarLong[3] = {"eastward wind 'u'", "northward wind 'v'", "temperature 't'"};

/// Where a message is: its file and its 1-based number in the file.
struct Where {
  std::string file;
  int message = 0;
};

[[noreturn]] void fail(const Where& w, const std::string& what) {
  if (w.message > 0) throw LoadError(w.file, fmt::format("message {}: {}", w.message, what));
  throw LoadError(w.file, what);
}

/// Owns a codes_handle.
struct Handle {
  codes_handle* h = nullptr;
  explicit Handle(codes_handle* p) : h(p) {}
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  ~Handle() {
    if (h) codes_handle_delete(h);
  }
};

/// Owns a FILE*.
struct File {
  std::FILE* f = nullptr;
  explicit File(std::FILE* p) : f(p) {}
  File(const File&) = delete;
  File& operator=(const File&) = delete;
  ~File() {
    if (f) std::fclose(f);
  }
};

std::string codes_error(int err) {
  const char* m = codes_get_error_message(err);
  return m ? std::string(m) : fmt::format("ecCodes error {}", err);
}

/// Key readers: a missing or unreadable key is an error of the message.
class Message {
 public:
  Message(codes_handle* h, Where w) : h_(h), w_(std::move(w)) {}
  const Where& where() const noexcept { return w_; }

  std::string str(const char* key) const {
    char buf[512];
    std::size_t len = sizeof buf;
    const int err = codes_get_string(h_, key, buf, &len);
    if (err != CODES_SUCCESS) fail(w_, fmt::format("key '{}' cannot be read: {}", key, codes_error(err)));
    return std::string(buf, strnlen(buf, std::min(len, sizeof buf)));
  }
  long lng(const char* key) const {
    long v = 0;
    const int err = codes_get_long(h_, key, &v);
    if (err != CODES_SUCCESS) fail(w_, fmt::format("key '{}' cannot be read: {}", key, codes_error(err)));
    return v;
  }
  /// A long key that may be absent (such as alternativeRowScanning in GRIB1): `fallback` then.
  long lng_or(const char* key, long fallback) const {
    if (!codes_is_defined(h_, key)) return fallback;
    return lng(key);
  }
  double dbl(const char* key) const {
    double v = 0.0;
    const int err = codes_get_double(h_, key, &v);
    if (err != CODES_SUCCESS) fail(w_, fmt::format("key '{}' cannot be read: {}", key, codes_error(err)));
    return v;
  }
  /// A double key that may be absent or coded missing: NaN then.
  double dbl_or_nan(const char* key) const {
    int err = CODES_SUCCESS;
    if (!codes_is_defined(h_, key) || codes_is_missing(h_, key, &err) == 1 || err != CODES_SUCCESS) return NAN;
    double v = 0.0;
    if (codes_get_double(h_, key, &v) != CODES_SUCCESS || v == CODES_MISSING_DOUBLE) return NAN;
    return v;
  }
  std::vector<double> values(std::size_t expected) const {
    std::size_t n = 0;
    int err = codes_get_size(h_, "values", &n);
    if (err != CODES_SUCCESS) fail(w_, fmt::format("its values cannot be read: {}", codes_error(err)));
    if (n != expected) fail(w_, fmt::format("{} values for a grid of {} points", n, expected));
    std::vector<double> v(n);
    err = codes_get_double_array(h_, "values", v.data(), &n);
    if (err != CODES_SUCCESS) fail(w_, fmt::format("its values cannot be decoded: {}", codes_error(err)));
    if (n != expected) fail(w_, fmt::format("{} values decoded for a grid of {} points", n, expected));
    return v;
  }

 private:
  codes_handle* h_;
  Where w_;
};

/// The grid of a message as GriddedWeather takes it, plus the numbers to compare grids by.
struct GridInfo {
  GriddedWeather::Grid grid;
  long i_negative = 0, j_positive = 0;
  std::string text() const {
    return fmt::format("{}×{} points from {:g}°, {:g}° by {:g}°, {:g}° (latitude, longitude)", grid.n_lon, grid.n_lat,
                       grid.lat_first_deg, grid.lon_first_deg, grid.lat_step_deg, grid.lon_step_deg);
  }
  bool same_as(const GridInfo& o) const {
    const auto& a = grid;
    const auto& b = o.grid;
    if (a.n_lat != b.n_lat || a.n_lon != b.n_lon || i_negative != o.i_negative || j_positive != o.j_positive) return false;
    double dlon = std::fmod(a.lon_first_deg - b.lon_first_deg, 360.0);
    if (dlon > 180.0) dlon -= 360.0;
    if (dlon < -180.0) dlon += 360.0;
    // Positions at the far edge within 1e-5° (the same grid stored at different resolutions).
    return std::fabs(a.lat_first_deg - b.lat_first_deg) <= 1e-6 && std::fabs(dlon) <= 1e-6 &&
           std::fabs(a.lat_step_deg - b.lat_step_deg) * (a.n_lat - 1) <= 1e-5 &&
           std::fabs(a.lon_step_deg - b.lon_step_deg) * (a.n_lon - 1) <= 1e-5;
  }
};

/// The step of one axis from its first and last points, checked against the stated increment.
double axis_step(const Message& m, const char* axis, double first, double last, long n, double increment, bool negative,
                 bool longitude) {
  if (!std::isfinite(first) || !std::isfinite(last))
    fail(m.where(), fmt::format("the {} of the first or last grid point is missing", axis));
  double span;  // ≥ 0, in the scanning direction
  if (longitude) {
    span = std::fmod(negative ? first - last : last - first, 360.0);
    if (span < 0.0) span += 360.0;
  } else {
    span = negative ? first - last : last - first;
    if (span < 0.0)
      fail(m.where(), fmt::format("the latitudes run from {:g}° to {:g}°, against the scanning flag (jScansPositively = {})",
                                  first, last, negative ? 0 : 1));
  }
  double step = span / static_cast<double>(n - 1);
  if (std::isfinite(increment) && increment > 0.0) {
    if (!(step > 0.0)) step = increment;  // (a global grid whose last point is its first: not seen in practice)
    else if (std::fabs(step - increment) > 1e-3)
      fail(m.where(), fmt::format("the {} increment {:g}° does not match the first and last grid points ({:g}° to {:g}° "
                                  "in {} points: {:g}°)", axis, increment, first, last, n, step));
  }
  if (!(step > 0.0) || !std::isfinite(step))
    fail(m.where(), fmt::format("the {} step cannot be found ({:g}° to {:g}° in {} points)", axis, first, last, n));
  if (longitude) {
    // A global grid stored with rounded coordinates or increments: exactly 360° round.
    const double round = step * static_cast<double>(n);
    if (std::fabs(round - 360.0) <= 1e-3 * step) step = 360.0 / static_cast<double>(n);
  }
  return negative ? -step : step;
}

GridInfo read_grid(const Message& m) {
  const std::string type = m.str("gridType");
  if (type != "regular_ll") fail(m.where(), fmt::format("grid '{}' is not a regular latitude/longitude grid", type));
  const long ni = m.lng("Ni"), nj = m.lng("Nj");
  if (ni == CODES_MISSING_LONG || nj == CODES_MISSING_LONG || ni < 2 || nj < 2)
    fail(m.where(), fmt::format("a regular grid of {}×{} points (at least 2×2 are needed)", ni, nj));
  if (ni > 100'000'000 / nj)
    fail(m.where(), fmt::format("a regular grid of {}×{} points: more than 10⁸ points", ni, nj));
  if (m.lng("jPointsAreConsecutive") != 0)
    fail(m.where(), "unsupported scanning: columns first (jPointsAreConsecutive = 1)");
  if (m.lng_or("alternativeRowScanning", 0) != 0)
    fail(m.where(), "unsupported scanning: alternate rows in opposite directions (alternativeRowScanning = 1)");
  GridInfo g;
  g.i_negative = m.lng("iScansNegatively");
  g.j_positive = m.lng("jScansPositively");
  const double lat1 = m.dbl("latitudeOfFirstGridPointInDegrees"), lon1 = m.dbl("longitudeOfFirstGridPointInDegrees");
  const double lat2 = m.dbl_or_nan("latitudeOfLastGridPointInDegrees");
  const double lon2 = m.dbl_or_nan("longitudeOfLastGridPointInDegrees");
  const double di = m.dbl_or_nan("iDirectionIncrementInDegrees"), dj = m.dbl_or_nan("jDirectionIncrementInDegrees");
  g.grid.n_lon = static_cast<int>(ni);
  g.grid.n_lat = static_cast<int>(nj);
  g.grid.lat_first_deg = lat1;
  g.grid.lon_first_deg = lon1;
  g.grid.lat_step_deg = axis_step(m, "latitude", lat1, lat2, nj, dj, g.j_positive == 0, false);
  g.grid.lon_step_deg = axis_step(m, "longitude", lon1, lon2, ni, di, g.i_negative != 0, true);
  return g;
}

/// validityDate (yyyymmdd) and validityTime (hhmm) as seconds since 1970-01-01T00:00Z.
double validity_time(const Message& m) {
  const long date = m.lng("validityDate"), time = m.lng("validityTime");
  const long y = date / 10000, mo = date / 100 % 100, d = date % 100, hh = time / 100, mi = time % 100;
  if (date < 0 || time < 0 || mo < 1 || mo > 12 || d < 1 || d > 31 || hh > 23 || mi > 59)
    fail(m.where(), fmt::format("invalid validity date and time {} {:04}", date, time));
  return utc_seconds(static_cast<int>(y), static_cast<int>(mo), static_cast<int>(d), static_cast<int>(hh),
                     static_cast<int>(mi));
}

std::string hpa(double p_Pa) { return fmt::format("{:g} hPa", p_Pa / 100.0); }

struct Entry {
  std::vector<double> values;
  Where where;
};
/// (variable, level [Pa], time [s]).
using Key = std::tuple<int, double, double>;

std::string join(const std::vector<std::string>& v, const char* sep) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? sep : "") + v[i];
  return s;
}

// ---------------------------------------------------------------------------------------------
// Step 1: open the files and scan their messages.

/// What the scan of the files found: the u, v and t fields by (variable, level, time), the grid of
/// the first of them, and the count of the messages skipped.
struct Scan {
  std::map<Key, Entry> entries;
  bool have_grid = false;
  GridInfo grid0;
  Where grid0_where;
  int gh = 0, other = 0;
  std::map<std::string, int> other_kinds;  // "shortName/typeOfLevel" → count
  int dropped = 0;                         // messages of the levels dropped as incomplete (step 2)
};

/// Turns off ecCodes' multi-field support for a file when the scan of that file ends.
struct MultiFieldReset {
  std::FILE* f;
  ~MultiFieldReset() { codes_grib_multi_support_reset_file(nullptr, f); }
};

/// The pressure of a message's isobaric level [Pa], checked positive.
double pressure_Pa(const Message& m, const std::string& short_name, const std::string& level_type) {
  const double level = m.dbl("level");
  const double p_Pa = level_type == "isobaricInhPa" ? level * 100.0 : level;
  if (!(p_Pa > 0.0 && std::isfinite(p_Pa)))
    fail(m.where(), fmt::format("{} on pressure level {:g} ({}): not a positive pressure", short_name, level, level_type));
  return p_Pa;
}

/// Every u/v/t message is on the grid of the first.
void check_same_grid(Scan& scan, const GridInfo& g, const Where& where, const std::string& what) {
  if (!scan.have_grid) {
    scan.grid0 = g;
    scan.grid0_where = where;
    scan.have_grid = true;
  } else if (!g.same_as(scan.grid0)) {
    fail(where, fmt::format("{}: grid {} differs from that of the first u/v/t message ({} message {}: {})", what, g.text(),
                            scan.grid0_where.file, scan.grid0_where.message, scan.grid0.text()));
  }
}

/// The values of a u/v/t field: complete (no bitmap of missing values), finite, and a positive temperature.
std::vector<double> field_values(const Message& m, const GridInfo& g, int var, const std::string& what) {
  if (m.lng("bitmapPresent") != 0) {
    const long missing = m.lng("numberOfMissing");
    if (missing != 0) fail(m.where(), fmt::format("{}: {} missing values (bitmap); the field must be complete", what, missing));
  }
  const std::size_t points = static_cast<std::size_t>(g.grid.n_lat) * static_cast<std::size_t>(g.grid.n_lon);
  std::vector<double> values = m.values(points);
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i])) fail(m.where(), fmt::format("{}: value {} is not finite", what, i + 1));
    if (var == kT && !(values[i] > 0.0))
      fail(m.where(), fmt::format("{}: value {} is {:g} K, not a positive temperature", what, i + 1, values[i]));
  }
  return values;
}

/// One message: gh and anything but u, v, t on pressure levels counted as skipped; u, v and t taken
/// into the scan, each (variable, level, time) once.
void take_message(const Message& m, Scan& scan) {
  const std::string short_name = m.str("shortName");
  int var = -1;
  for (int k = 0; k < 3; ++k)
    if (short_name == kVarName[k]) var = k;
  if (short_name == "gh") {
    ++scan.gh;
    return;
  }
  std::string level_type;
  if (var >= 0) level_type = m.str("typeOfLevel");
  if (var < 0 || (level_type != "isobaricInhPa" && level_type != "isobaricInPa")) {
    ++scan.other;
    ++scan.other_kinds[var < 0 ? short_name : short_name + " on " + level_type];
    return;
  }
  const double p_Pa = pressure_Pa(m, short_name, level_type);
  const GridInfo g = read_grid(m);
  const double t_s = validity_time(m);
  const std::string what = fmt::format("{} at {} at {}", short_name, hpa(p_Pa), iso8601_utc(t_s));
  check_same_grid(scan, g, m.where(), what);
  std::vector<double> values = field_values(m, g, var, what);
  const Key key{var, p_Pa, t_s};
  if (const auto it = scan.entries.find(key); it != scan.entries.end())
    fail(m.where(), fmt::format("{} is given twice (first in {} message {})", what, it->second.where.file,
                                it->second.where.message));
  scan.entries.emplace(key, Entry{std::move(values), m.where()});
}

/// The error of a message that ecCodes cannot open (`first`: the first message of the file).
[[noreturn]] void unreadable_message(const Where& where, int err, bool first) {
  if (err == CODES_PREMATURE_END_OF_FILE)
    fail(where, fmt::format("truncated: the file ends inside the message ({})", codes_error(err)));
  if (first) fail(where, fmt::format("not a GRIB file, or a damaged one: {}", codes_error(err)));
  fail(where, fmt::format("cannot be read: {}", codes_error(err)));
}

/// Every message of one file into the scan.
void scan_file(const std::filesystem::path& path, Scan& scan) {
  const std::string name = path.string();
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw LoadError(name, "is a directory, not a GRIB file");
  errno = 0;
  File file(std::fopen(name.c_str(), "rb"));
  if (!file.f) throw LoadError(name, fmt::format("cannot open: {}", std::strerror(errno)));
  // Multi-field messages (several fields in one GRIB2 message, e.g. u and v together in some NCEP
  // products) are read field by field; "message N" then counts fields.
  codes_grib_multi_support_on(nullptr);
  const MultiFieldReset reset_multi{file.f};
  int n = 0;
  while (true) {
    int err = CODES_SUCCESS;
    Handle handle(codes_handle_new_from_file(nullptr, file.f, PRODUCT_GRIB, &err));
    const Where where{name, n + 1};
    if (!handle.h) {
      if (err == CODES_SUCCESS || err == CODES_END_OF_FILE) break;  // end of the file
      unreadable_message(where, err, n == 0);
    }
    if (err != CODES_SUCCESS) fail(where, fmt::format("cannot be read: {}", codes_error(err)));
    ++n;
    take_message(Message(handle.h, where), scan);
  }
  if (std::ferror(file.f)) throw LoadError(name, "read error");
  if (n == 0) throw LoadError(name, "not a GRIB file: no GRIB message found");
}

// ---------------------------------------------------------------------------------------------
// Step 2: the levels and times, and the levels complete at every time.

/// u, v and t are each there at some level and time.
void check_every_variable(const Scan& scan, std::size_t n_files, const std::string& all) {
  bool has[3] = {false, false, false};
  for (const auto& [key, e] : scan.entries) has[std::get<0>(key)] = true;
  const std::string in_files = n_files == 1 ? "in the file" : fmt::format("in the {} files", n_files);
  for (int k = 0; k < 3; ++k)
    if (!has[k]) {
      std::vector<std::string> found;
      for (int q = 0; q < 3; ++q)
        if (has[q]) found.push_back(kVarName[q]);
      throw LoadError(all, fmt::format("no {} on pressure levels {} (found on pressure levels: {})", kVarLong[k], in_files,
                                       found.empty() ? std::string("nothing") : join(found, ", ")));
    }
}

/// The notes on the messages skipped: gh, and the others by kind.
std::vector<std::string> skipped_notes(const Scan& scan) {
  std::vector<std::string> notes;
  if (scan.gh > 0)
    notes.push_back(fmt::format("gh (geopotential height) ignored: {} message{}; a level's altitude is the pressure "
                                "altitude of its pressure",
                                scan.gh, scan.gh == 1 ? "" : "s"));
  if (scan.other > 0) {
    std::vector<std::string> kinds;
    for (const auto& [k, c] : scan.other_kinds) kinds.push_back(fmt::format("{} ×{}", k, c));
    notes.push_back(fmt::format("{} other message{} skipped (not u, v or t on pressure levels): {}", scan.other,
                                scan.other == 1 ? "" : "s", join(kinds, ", ")));
  }
  return notes;
}

/// Why a level cannot be used ("no t at <time>"), or empty when it has u, v and t at every time.
std::string incomplete_because(const Scan& scan, double level, const std::set<double>& times) {
  for (double t : times)
    for (int k = 0; k < 3; ++k)
      if (!scan.entries.count(Key{k, level, t})) return fmt::format("no {} at {}", kVarName[k], iso8601_utc(t));
  return {};
}

/// The levels with u, v and t at every time (highest pressure first); the others are dropped from
/// the scan with a note each. None complete is an error.
std::vector<double> complete_levels(Scan& scan, const std::set<double>& levels, const std::set<double>& times,
                                    std::vector<std::string>& notes, const std::string& all) {
  std::vector<double> complete;
  std::string first_drop;
  for (auto lv = levels.rbegin(); lv != levels.rend(); ++lv) {
    const std::string why = incomplete_because(scan, *lv, times);
    if (why.empty()) {
      complete.push_back(*lv);
      continue;
    }
    const std::string note = fmt::format("level {} dropped: {}", hpa(*lv), why);
    if (first_drop.empty()) first_drop = note;
    notes.push_back(note);
    for (auto it = scan.entries.begin(); it != scan.entries.end();)
      if (std::get<1>(it->first) == *lv) {
        ++scan.dropped;
        it = scan.entries.erase(it);
      } else {
        ++it;
      }
  }
  if (complete.empty())
    throw LoadError(all, fmt::format("no pressure level has u, v and t at every time ({})", first_drop));
  return complete;
}

// ---------------------------------------------------------------------------------------------
// Steps 3 and 4: build the grid, fill in the values.

GriddedWeather make_field(const Scan& scan, const std::vector<double>& levels, const std::vector<double>& times) {
  try {
    return GriddedWeather(scan.grid0.grid, levels, times);
  } catch (const std::invalid_argument& e) {
    fail(scan.grid0_where, fmt::format("grid {}: {}", scan.grid0.text(), e.what()));
  }
}

/// u, v and t of every level and time into the field, freeing each message's values once copied.
void fill_values(Scan& scan, const std::vector<double>& levels, const std::vector<double>& times, LoadedWeather& out) {
  for (double t : times)
    for (double p : levels) {
      Entry& u = scan.entries.at(Key{kU, p, t});
      Entry& v = scan.entries.at(Key{kV, p, t});
      Entry& T = scan.entries.at(Key{kT, p, t});
      try {
        out.field.set(t, p, u.values.data(), v.values.data(), T.values.data());
      } catch (const std::invalid_argument& e) {
        fail(T.where, e.what());
      }
      out.messages_used += 3;
      for (Entry* e : {&u, &v, &T}) std::vector<double>().swap(e->values);  // free as we go
    }
}

}  // namespace

LoadedWeather read_grib_weather(const std::vector<std::filesystem::path>& files) {
  if (files.empty()) throw LoadError("(no file)", "no GRIB file given");
  std::vector<std::string> names;
  for (const auto& f : files) names.push_back(f.string());
  const std::string all = join(names, ", ");

  Scan scan;
  for (const auto& path : files) scan_file(path, scan);
  check_every_variable(scan, files.size(), all);
  std::set<double> levels, times;
  for (const auto& [key, e] : scan.entries) {
    levels.insert(std::get<1>(key));
    times.insert(std::get<2>(key));
  }
  std::vector<std::string> notes = skipped_notes(scan);
  const std::vector<double> complete = complete_levels(scan, levels, times, notes, all);
  const std::vector<double> time_list(times.begin(), times.end());
  LoadedWeather out{make_field(scan, complete, time_list), names, 0, 0, std::move(notes)};
  fill_values(scan, complete, time_list, out);
  out.messages_skipped = scan.gh + scan.other + scan.dropped;
  return out;
}

LoadedWeather read_grib_weather(const std::filesystem::path& file) {
  return read_grib_weather(std::vector<std::filesystem::path>{file});
}

}  // namespace badatp
