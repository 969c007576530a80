// Test support: write GRIB messages (GRIB2 by default, GRIB1 on request) through the ecCodes C API,
// and the synthetic weather fields of the tests and of badatp-make-test-grib (uniform wind and ΔT,
// a jet stream, fields linear in latitude, ln p or time). IEEE 64-bit packing by default, so that
// values read back bit for bit; simple packing (16 bits) for a realistic file.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <eccodes.h>

#include "badatp/model/units.hpp"
#include "badatp/air/weather.hpp"

namespace badatp::test {

/// One GRIB message: variable, level, time, grid and values.
struct GribMessage {
  std::string short_name = "t";                 ///< u, v, t, gh, r, ... (as ecCodes names them)
  double level_hPa = 500.0;                     ///< the level [hPa] (written in Pa for isobaricInPa)
  std::string type_of_level = "isobaricInhPa";  ///< isobaricInhPa, isobaricInPa, surface, ...
  int date_yyyymmdd = 20261216;                 ///< reference date
  int time_hhmm = 0;                            ///< reference time
  int step_h = 0;                               ///< forecast step [h]: validity = reference + step
  // The grid (regular_ll): first and last points, positive increments; the scanning follows from
  // them (lat_first > lat_last: north to south) and from lon_westward (iScansNegatively).
  double lat_first = 70.0, lat_last = 30.0, lon_first = -20.0, lon_last = 30.0, d_lat = 1.0, d_lon = 1.0;
  bool lon_westward = false;
  bool j_consecutive = false;  ///< jPointsAreConsecutive = 1 (columns first; the reader refuses it)
  std::vector<double> values;  ///< Nj rows of Ni values in the scanning order; NaN: missing (bitmap)
  bool ieee = true;            ///< IEEE 64-bit packing (exact); false: simple packing, 16 bits
  int edition = 2;             ///< 1 or 2
  /// A sample with its own grid (such as "reduced_gg_pl_32_grib2"): the grid members are then unused
  /// and values must have the sample's number of points (empty: filled with a constant).
  std::string sample;

  /// @return the points per row
  int ni() const {
    double span = lon_westward ? lon_first - lon_last : lon_last - lon_first;
    span = std::fmod(span, 360.0);
    if (span < 0) span += 360.0;
    return static_cast<int>(std::lround(span / d_lon)) + 1;
  }
  /// @return the rows
  int nj() const { return static_cast<int>(std::lround(std::fabs(lat_last - lat_first) / d_lat)) + 1; }
  /// @return the latitude of row j
  double lat(int j) const { return lat_first + (lat_first > lat_last ? -d_lat : d_lat) * j; }
  /// @return the longitude of column i (not wrapped)
  double lon(int i) const { return lon_first + (lon_westward ? -d_lon : d_lon) * i; }
};

namespace grib_detail {
inline void check(int err, const char* what) {
  if (err != CODES_SUCCESS) throw std::runtime_error(std::string("grib writer: ") + what + ": " + codes_get_error_message(err));
}
inline void set_str(codes_handle* h, const char* key, const std::string& v) {
  std::size_t len = v.size();
  check(codes_set_string(h, key, v.c_str(), &len), key);
}
}  // namespace grib_detail

/// The encoded bytes of one message.
inline std::string encode_grib(const GribMessage& m) {
  using namespace grib_detail;
  const std::string sample = !m.sample.empty() ? m.sample : m.edition == 1 ? "regular_ll_pl_grib1" : "regular_ll_pl_grib2";
  codes_handle* h = codes_grib_handle_new_from_samples(nullptr, sample.c_str());
  if (!h) throw std::runtime_error("grib writer: no ecCodes sample " + sample);
  struct Deleter {
    codes_handle* h;
    ~Deleter() { codes_handle_delete(h); }
  } del{h};
  set_str(h, "shortName", m.short_name);
  set_str(h, "typeOfLevel", m.type_of_level);
  if (m.type_of_level == "isobaricInPa")
    check(codes_set_long(h, "level", std::lround(m.level_hPa * 100.0)), "level");
  else if (m.type_of_level == "isobaricInhPa")
    check(codes_set_long(h, "level", std::lround(m.level_hPa)), "level");
  check(codes_set_long(h, "dataDate", m.date_yyyymmdd), "dataDate");
  check(codes_set_long(h, "dataTime", m.time_hhmm), "dataTime");
  check(codes_set_long(h, "stepRange", m.step_h), "stepRange");
  std::size_t n = 0;
  if (m.sample.empty()) {
    check(codes_set_long(h, "Ni", m.ni()), "Ni");
    check(codes_set_long(h, "Nj", m.nj()), "Nj");
    check(codes_set_long(h, "iScansNegatively", m.lon_westward ? 1 : 0), "iScansNegatively");
    check(codes_set_long(h, "jScansPositively", m.lat_first > m.lat_last ? 0 : 1), "jScansPositively");
    check(codes_set_long(h, "jPointsAreConsecutive", m.j_consecutive ? 1 : 0), "jPointsAreConsecutive");
    check(codes_set_double(h, "latitudeOfFirstGridPointInDegrees", m.lat_first), "latitudeOfFirstGridPointInDegrees");
    check(codes_set_double(h, "latitudeOfLastGridPointInDegrees", m.lat_last), "latitudeOfLastGridPointInDegrees");
    check(codes_set_double(h, "longitudeOfFirstGridPointInDegrees", m.lon_first), "longitudeOfFirstGridPointInDegrees");
    check(codes_set_double(h, "longitudeOfLastGridPointInDegrees", m.lon_last), "longitudeOfLastGridPointInDegrees");
    check(codes_set_double(h, "iDirectionIncrementInDegrees", m.d_lon), "iDirectionIncrementInDegrees");
    check(codes_set_double(h, "jDirectionIncrementInDegrees", m.d_lat), "jDirectionIncrementInDegrees");
    n = static_cast<std::size_t>(m.ni()) * static_cast<std::size_t>(m.nj());
  } else {
    check(codes_get_size(h, "values", &n), "values size");
  }
  std::vector<double> values = m.values;
  if (values.empty() && !m.sample.empty()) values.assign(n, m.short_name == "t" ? 250.0 : 10.0);
  if (values.size() != n)
    throw std::runtime_error("grib writer: " + std::to_string(values.size()) + " values for " + std::to_string(n) + " points");
  if (m.ieee) {
    set_str(h, "packingType", "grid_ieee");
    check(codes_set_long(h, "precision", 2), "precision");  // 64-bit
  } else {
    set_str(h, "packingType", "grid_simple");
    check(codes_set_long(h, "bitsPerValue", 16), "bitsPerValue");
  }
  if (std::any_of(values.begin(), values.end(), [](double x) { return std::isnan(x); })) {
    const double missing = 9999.0;
    for (double& x : values)
      if (std::isnan(x)) x = missing;
    check(codes_set_double(h, "missingValue", missing), "missingValue");
    check(codes_set_long(h, "bitmapPresent", 1), "bitmapPresent");
  }
  check(codes_set_double_array(h, "values", values.data(), values.size()), "values");
  const void* msg = nullptr;
  std::size_t size = 0;
  check(codes_get_message(h, &msg, &size), "codes_get_message");
  return std::string(static_cast<const char*>(msg), size);
}

/// Write messages to a GRIB file.
/// @param file the file
/// @param msgs the messages, in order
/// @param append add to the end of the file instead of replacing it
inline void write_grib(const std::filesystem::path& file, const std::vector<GribMessage>& msgs, bool append = false) {
  std::string bytes;
  for (const auto& m : msgs) bytes += encode_grib(m);
  std::FILE* f = std::fopen(file.string().c_str(), append ? "ab" : "wb");
  if (!f) throw std::runtime_error("grib writer: cannot open " + file.string());
  const bool ok = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
  if (std::fclose(f) != 0 || !ok) throw std::runtime_error("grib writer: cannot write " + file.string());
}

/// ISA temperature [K] at the pressure altitude of pressure p [Pa] (two-layer ISA of 3.2).
inline double isa_temperature_at_pressure(double p_Pa) {
  return generic::atmosphere(isa_pressure_altitude_m(p_Pa), generic::atmosphere_params(Environment{})).T;
}

/// A synthetic field and how to write it.
struct SyntheticSpec {
  std::string kind = "uniform";  ///< uniform, jetstream, front, lat-linear, logp-linear, two-times
  double lat_min = 30.0, lat_max = 70.0, lon_min = -20.0, lon_max = 30.0, step = 1.0;
  bool lon_0_360 = false;       ///< write longitudes in 0 … 360 (GRIB2 always does)
  bool north_to_south = true;   ///< rows from the north (GFS) or from the south
  bool shuffle = false;         ///< messages in a scrambled order
  unsigned seed = 1;            ///< of the scrambling
  std::vector<double> levels_hPa{1000, 850, 700, 500, 400, 300, 250, 200, 150, 100};
  double t0_s = utc_seconds(2026, 12, 16);  ///< the first time (the reference time of the steps)
  int n_times = 2, dt_h = 6;                ///< times t0, t0 + dt, ...
  double wind_from_deg = 270.0, wind_kt = 50.0, isa_dev_K = 0.0;  ///< uniform
  double max_kt = 150.0;                                           ///< jetstream
  bool ieee = true;
  int edition = 2;
  bool with_gh = false;  ///< also a gh message per level and time (ignored by the reader)
};

/// The wind and ΔT of a synthetic field at a point.
struct SyntheticValue {
  double u = 0.0, v = 0.0, dT = 0.0;
};

/// The analytic value of a synthetic field (lat, lon [deg], p [Pa], t [s]).
inline SyntheticValue synthetic_value(const SyntheticSpec& s, double lat, double lon, double p_Pa, double t_s) {
  (void)lon;
  if (s.kind == "uniform") {
    const WindVector w = WindVector::from(s.wind_from_deg, s.wind_kt * units::kt);
    return {w.east_mps, w.north_mps, s.isa_dev_K};
  }
  if (s.kind == "jetstream") {
    const double a = (lat - 50.0) / 5.0, b = (std::log(p_Pa) - std::log(25000.0)) / 0.5;
    return {s.max_kt * units::kt * std::exp(-a * a) * std::exp(-b * b), 0.0, 0.0};
  }
  if (s.kind == "front") {  // a jet over a polar front: warm air south of it, cold north, moving north with time
    const double core = 48.0 + 2.0 * (t_s - s.t0_s) / (6 * 3600.0);
    const double a = (lat - core) / 6.0, b = (std::log(p_Pa) - std::log(25000.0)) / 0.6;
    const double u = s.max_kt * units::kt * std::exp(-a * a) * std::exp(-b * b);
    const double v = 25.0 * units::kt * std::sin(lon * units::deg * 9.0) * std::exp(-b * b);
    return {u, v, -8.0 * std::tanh((lat - core) / 5.0) - 2.0};
  }
  if (s.kind == "lat-linear") return {0.5 * (lat - 50.0) + 10.0, -0.25 * (lat - 50.0) + 3.0, 0.125 * (lat - 50.0)};
  if (s.kind == "logp-linear") {
    const double x = std::log(p_Pa) - std::log(50000.0);
    return {10.0 * x + 20.0, -5.0 * x, 2.0 * x + 1.0};
  }
  if (s.kind == "two-times") {
    const double f = (t_s - s.t0_s) / (s.dt_h * 3600.0);
    return {10.0 + 20.0 * f, -5.0 + 10.0 * f, 3.0 * f};
  }
  throw std::invalid_argument("synthetic field: unknown kind '" + s.kind + "'");
}

/// Reference date (yyyymmdd) and time (hhmm) of a time [s since 1970].
inline void grib_date_time(double t_s, int& date, int& hhmm) {
  const std::string iso = iso8601_utc(t_s);  // 2026-12-16T06:00Z
  int y = 0, mo = 0, d = 0, h = 0, mi = 0;
  if (std::sscanf(iso.c_str(), "%d-%d-%dT%d:%d", &y, &mo, &d, &h, &mi) != 5)
    throw std::invalid_argument("grib writer: bad time " + iso);
  date = y * 10000 + mo * 100 + d;
  hhmm = h * 100 + mi;
}

/// A message on the grid of a spec (values to be filled), at time index it.
inline GribMessage synthetic_message(const SyntheticSpec& s, const std::string& name, double level_hPa, int it) {
  GribMessage m;
  m.short_name = name;
  m.level_hPa = level_hPa;
  grib_date_time(s.t0_s, m.date_yyyymmdd, m.time_hhmm);
  m.step_h = it * s.dt_h;
  m.lat_first = s.north_to_south ? s.lat_max : s.lat_min;
  m.lat_last = s.north_to_south ? s.lat_min : s.lat_max;
  m.d_lat = m.d_lon = s.step;
  m.lon_first = s.lon_min;
  m.lon_last = s.lon_max;
  if (s.lon_0_360) {
    if (m.lon_first < 0) m.lon_first += 360.0;
    if (m.lon_last < 0) m.lon_last += 360.0;
  }
  m.ieee = s.ieee;
  m.edition = s.edition;
  return m;
}

/// Every u, v, t (and gh) message of a synthetic field: T = T_ISA(level) + ΔT.
inline std::vector<GribMessage> synthetic_messages(const SyntheticSpec& s) {
  std::vector<GribMessage> out;
  for (int it = 0; it < s.n_times; ++it) {
    const double t = s.t0_s + it * s.dt_h * 3600.0;
    for (double lv : s.levels_hPa) {
      const double p = lv * 100.0;
      const double T_isa = isa_temperature_at_pressure(p);
      GribMessage u = synthetic_message(s, "u", lv, it), v = u, T = u, gh = u;
      v.short_name = "v";
      T.short_name = "t";
      gh.short_name = "gh";
      for (int j = 0; j < u.nj(); ++j)
        for (int i = 0; i < u.ni(); ++i) {
          const SyntheticValue x = synthetic_value(s, u.lat(j), u.lon(i), p, t);
          u.values.push_back(x.u);
          v.values.push_back(x.v);
          T.values.push_back(T_isa + x.dT);
          gh.values.push_back(isa_pressure_altitude_m(p));
        }
      out.push_back(std::move(u));
      out.push_back(std::move(v));
      out.push_back(std::move(T));
      if (s.with_gh) out.push_back(std::move(gh));
    }
  }
  if (s.shuffle) {
    std::mt19937 rng(s.seed);
    std::shuffle(out.begin(), out.end(), rng);
  }
  return out;
}

/// A file of badatp-make-test-grib: its bytes, its messages (none for not-grib) and a description.
struct TestFile {
  std::string bytes;                  ///< the file's contents
  std::vector<GribMessage> messages;  ///< the messages written (the truncated file: all of them, the last one cut)
  std::string what;                   ///< one line on the contents
};

/// The synthetic fields (uniform, jetstream, lat-linear, logp-linear, two-times: the spec's levels
/// and times) and the broken files (missing-t, reduced-gg, truncated, bitmap, not-grib, mixed-grid:
/// u, v and t on 850, 500 and 250 hPa at the spec's times, the fault described in `what`).
inline TestFile make_test_file(const std::string& kind, SyntheticSpec s) {
  TestFile f;
  const auto encode_all = [&f] {
    for (const auto& m : f.messages) f.bytes += encode_grib(m);
  };
  if (kind == "uniform" || kind == "jetstream" || kind == "front" || kind == "lat-linear" || kind == "logp-linear" || kind == "two-times") {
    s.kind = kind;
    f.messages = synthetic_messages(s);
    f.what = kind;
    encode_all();
    return f;
  }
  if (kind == "not-grib") {
    f.bytes = "This is not a GRIB file.\nu v t 500 hPa\n";
    f.what = "a text file";
    return f;
  }
  s.kind = "uniform";
  s.levels_hPa = {850, 500, 250};
  f.messages = synthetic_messages(s);
  if (kind == "missing-t") {
    std::vector<GribMessage> uv;
    for (auto& m : f.messages)
      if (m.short_name != "t") uv.push_back(m);
    f.messages = uv;
    f.what = "u and v only (no t)";
  } else if (kind == "reduced-gg") {
    GribMessage gh;
    gh.short_name = "gh";
    gh.sample = "reduced_gg_pl_32_grib2";
    GribMessage r = f.messages.front();
    r.short_name = "r";  // relative humidity on the regular grid: skipped
    f.messages = {gh, r};
    for (const char* name : {"u", "v", "t"}) {
      GribMessage m;
      m.short_name = name;
      m.sample = "reduced_gg_pl_32_grib2";
      f.messages.push_back(m);
    }
    f.what = "gh, r, then u, v, t on a reduced Gaussian grid (N32): message 3 is the first u/v/t";
  } else if (kind == "truncated") {
    f.what = "cut in the middle of its last message";
  } else if (kind == "bitmap") {
    const auto t = std::find_if(f.messages.rbegin(), f.messages.rend(), [](const GribMessage& m) { return m.short_name == "t"; });
    t->values[3] = NAN;
    t->values[7] = NAN;
    f.what = "two missing values (bitmap) in its last t message";
  } else if (kind == "mixed-grid") {
    for (auto& m : f.messages)
      if (m.short_name == "t") {  // one more column (a uniform field: T is the same at every point of a level)
        m.lon_last += m.d_lon;
        m.values.assign(static_cast<std::size_t>(m.ni()) * static_cast<std::size_t>(m.nj()), m.values.front());
      }
    f.what = "t on a grid one column wider than u and v";
  } else {
    throw std::invalid_argument("test GRIB file: unknown kind '" + kind + "'");
  }
  encode_all();
  if (kind == "truncated") f.bytes.resize(f.bytes.size() - encode_grib(f.messages.back()).size() / 2);
  return f;
}

/// Write a file of make_test_file().
/// @param file the file
/// @param kind the kind
/// @param s the field's grid, levels and times
/// @return the file's messages and description
inline TestFile write_test_file(const std::filesystem::path& file, const std::string& kind, const SyntheticSpec& s) {
  TestFile f = make_test_file(kind, s);
  std::FILE* out = std::fopen(file.string().c_str(), "wb");
  if (!out) throw std::runtime_error("grib writer: cannot open " + file.string());
  const bool ok = std::fwrite(f.bytes.data(), 1, f.bytes.size(), out) == f.bytes.size();
  if (std::fclose(out) != 0 || !ok) throw std::runtime_error("grib writer: cannot write " + file.string());
  return f;
}

}  // namespace badatp::test
