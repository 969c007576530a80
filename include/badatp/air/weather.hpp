/// @file
/// @brief Weather by position, altitude and time: the WeatherField interface the integrator reads,
/// and GriddedWeather, a field on a regular latitude/longitude grid on pressure levels (the layout
/// of the GRIB2 forecasts and reanalyses that badatp::weather reads).
///
/// A field gives, at (latitude, longitude, pressure altitude, time), the wind vector and the
/// temperature deviation from ISA. The integrator adds both to the flight's own: the wind to
/// FlightEnvironment::wind_vectors in the wind triangle of a route, the ΔT to the environment's
/// ΔT_ISA in the atmosphere of 3.2 at every evaluation (thrust, ceiling, crossover).
/// Construction allocates; a lookup does not.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <functional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "badatp/model/atmosphere.hpp"
#include "badatp/air/wind.hpp"
#include "badatp/model/units.hpp"

namespace badatp {

/// The weather at one point.
struct Weather {
  WindVector wind{};      ///< the wind [m/s]
  double dT_isa_K = 0.0;  ///< temperature deviation from ISA [K] at the point's pressure altitude
  bool inside = true;     ///< false: the point lies outside the field's area or time span (values held at its edge)
};

/// Weather as a function of position, pressure altitude and time (a forecast, a reanalysis, or an
/// analytic field). Implementations must be safe to call from several threads at once.
class WeatherField {
 public:
  virtual ~WeatherField() = default;
  /// The weather at a point. Outside the field's area or time span: the values at the nearest point
  /// of the field, with Weather::inside false (the predictor reports the point as an error).
  /// @param lat_deg geodetic latitude [deg]
  /// @param lon_deg longitude [deg], any range (−180 … 180 or 0 … 360)
  /// @param h_m pressure altitude [m]
  /// @param t_s time on the field's clock [s]: seconds since 1970-01-01T00:00Z (UTC)
  /// @return the wind, the ΔT_ISA and whether the point is inside the field
  virtual Weather at(double lat_deg, double lon_deg, double h_m, double t_s) const noexcept = 0;
  /// A one-line description of the field's extent (for error messages).
  /// @return e.g. "lat 30 … 70°, lon −30 … 40°, 1000 … 100 hPa, 2026-12-16T00:00Z … 2026-12-16T12:00Z"
  virtual std::string extent() const { return "(extent unknown)"; }

 protected:
  /// Fields are made by derived classes.
  WeatherField() = default;
  /// Copied by derived classes.
  WeatherField(const WeatherField&) = default;
  /// Assigned by derived classes.
  /// @return this field
  WeatherField& operator=(const WeatherField&) = default;
};

/// ISA pressure altitude [m] of pressure p [Pa] (the two-layer ISA of 3.2 at ΔT_ISA = 0).
/// @param p_Pa pressure [Pa], > 0
/// @return the altitude [m]
inline double isa_pressure_altitude_m(double p_Pa) noexcept { return altitude_at_pressure(p_Pa, Environment{}); }

/// ISO 8601 text of a time on the field's clock (seconds since 1970-01-01T00:00Z), to the minute
/// ("2026-12-16T06:00Z"), or to the second when it is not on a minute ("2026-12-16T06:00:12Z").
/// @param t_s seconds since 1970-01-01T00:00Z
/// @return the UTC date and time
inline std::string iso8601_utc(double t_s) {
  if (!std::isfinite(t_s)) return "(no time)";
  // Days from the civil calendar (H. Hinnant's algorithm, proleptic Gregorian).
  const long long s = static_cast<long long>(std::floor(t_s + 0.5));
  long long z = (s >= 0 ? s : s - 86399) / 86400;
  const long long sod = s - z * 86400;
  z += 719468;
  const long long era = (z >= 0 ? z : z - 146096) / 146097;
  const long long doe = z - era * 146097;
  const long long yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
  const long long doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
  const long long mp = (5 * doy + 2) / 153;
  const long long d = doy - (153 * mp + 2) / 5 + 1;
  const long long m = mp < 10 ? mp + 3 : mp - 9;
  const long long y = yoe + era * 400 + (m <= 2);
  char buf[96];
  if (sod % 60 == 0)
    std::snprintf(buf, sizeof buf, "%04lld-%02lld-%02lldT%02lld:%02lldZ", y, m, d, sod / 3600, sod / 60 % 60);
  else
    std::snprintf(buf, sizeof buf, "%04lld-%02lld-%02lldT%02lld:%02lld:%02lldZ", y, m, d, sod / 3600, sod / 60 % 60, sod % 60);
  return buf;
}

/// Seconds since 1970-01-01T00:00Z of a UTC date and time.
/// @param year the year
/// @param month 1 … 12
/// @param day 1 … 31
/// @param hour 0 … 23
/// @param minute 0 … 59
/// @param second 0 … 60
/// @return the time on the field's clock [s]
inline double utc_seconds(int year, int month, int day, int hour = 0, int minute = 0, double second = 0.0) noexcept {
  const long long y = year - (month <= 2);
  const long long era = (y >= 0 ? y : y - 399) / 400;
  const long long yoe = y - era * 400;
  const long long mp = (month + 9) % 12;
  const long long doy = (153 * mp + 2) / 5 + day - 1;
  const long long doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  const long long days = era * 146097 + doe - 719468;
  return static_cast<double>(days * 86400 + hour * 3600 + minute * 60) + second;
}

/// Weather on a regular latitude/longitude grid, on pressure levels, at one or more times: wind
/// components u (east) and v (north) and temperature T, the layout of GFS and ERA5 on isobaric
/// levels. At a point:
/// - bilinear in latitude and longitude (longitude periodic when the grid goes round the globe);
/// - linear in ln p between the two levels around the point's ISA pressure (the point's altitude is
///   a pressure altitude); below the lowest level and above the highest the nearest level is held;
/// - linear in time between the two times around the point; a field with one time holds it at
///   every time;
/// - ΔT_ISA is T − T_ISA at the level's pressure altitude (the two-layer ISA of 3.2), so that the
///   PressureAltitude atmosphere gives back the field's temperature at every level.
/// Outside the grid's latitudes, its longitudes (a regional grid) or its times the point is not
/// inside (Weather::inside), and the values of the nearest point are returned.
class GriddedWeather final : public WeatherField {
  /// Where a point lies on one axis of the field: between index i and next (next = i + 1, but for
  /// the seam of a global grid's longitudes), at weight f of next.
  struct Bracket {
    std::size_t i = 0, next = 1;
    double f = 0.0;
  };

 public:
  /// A position and time located in the field (locate()), read at one or more pressure altitudes
  /// (at(Column&, h)): what a flight's state needs in the Bada37 atmosphere, where the field is read
  /// at the pressure altitude of the environment's ΔT_ISA and again at that of the corrected one.
  /// It keeps the rows, columns and times around the point, the bilinear values of the planes (two
  /// times × two levels) around the last altitude read, and the levels around that altitude (kept
  /// across locate() on the same field: a level flight reads one altitude). Owned by the caller:
  /// the field stays const and safe to read from several threads. A column not located reads as
  /// outside.
  class Column {
    friend class GriddedWeather;
    const GriddedWeather* field_ = nullptr;  ///< the field it was last located in
    Bracket row_{}, col_{}, time_{};
    bool inside_ = false;
    std::size_t planes_level_ = static_cast<std::size_t>(-1);  ///< the lower level of planes_ (−1: none)
    double planes_[2][2][3] = {};  ///< [time][level][u, v, ΔT] at the point's row and column weights
    double level_h_m_ = NAN;       ///< the altitude of level_ (NaN: none)
    Bracket level_{};
    bool level_inside_ = true;
  };

  /// Points within this fraction of a grid step outside the grid's first or last row or column are
  /// on it (1e-4: 2.8 m at 0.25°).
  static constexpr double kEdge = 1e-4;
  /// The horizontal grid: the first point and the signed increments, as in a GRIB2 grid definition
  /// (latitudes north to south have a negative step).
  struct Grid {
    double lat_first_deg = 0.0;  ///< latitude of the first row [deg]
    double lat_step_deg = 1.0;   ///< latitude increment from one row to the next [deg] (≠ 0)
    int n_lat = 0;               ///< rows (≥ 2)
    double lon_first_deg = 0.0;  ///< longitude of the first column [deg]
    double lon_step_deg = 1.0;   ///< longitude increment from one column to the next [deg] (≠ 0)
    int n_lon = 0;               ///< columns (≥ 2)
  };

  /// An empty field on a grid, levels and times; every (time, level) is then given by set().
  /// @param grid the horizontal grid
  /// @param levels_Pa the pressure levels [Pa] (> 0, distinct, any order)
  /// @param times_s the times [s since 1970-01-01T00:00Z] (finite, distinct, any order)
  /// @throws std::invalid_argument for a grid with fewer than 2 rows or columns, a zero or
  ///         non-finite step, latitudes beyond ±90°, a longitude span above 360°, or bad levels or times
  GriddedWeather(const Grid& grid, std::vector<double> levels_Pa, std::vector<double> times_s)
      : levels_Pa_(std::move(levels_Pa)), times_s_(std::move(times_s)) {
    const Grid& g = grid;
    if (g.n_lat < 2 || g.n_lon < 2) throw std::invalid_argument("weather grid: at least 2 latitudes and 2 longitudes are needed");
    if (!(std::isfinite(g.lat_first_deg) && std::isfinite(g.lat_step_deg) && g.lat_step_deg != 0.0 &&
          std::isfinite(g.lon_first_deg) && std::isfinite(g.lon_step_deg) && g.lon_step_deg != 0.0))
      throw std::invalid_argument("weather grid: first point and increments must be finite, increments non-zero");
    const double lat_last = g.lat_first_deg + (g.n_lat - 1) * g.lat_step_deg;
    if (std::fabs(g.lat_first_deg) > 90.0 + 1e-9 || std::fabs(lat_last) > 90.0 + 1e-9)
      throw std::invalid_argument("weather grid: latitudes beyond ±90°");
    // A global grid may repeat its first column at 360° (0 … 360, or −180 … 180): that column is dropped.
    const double tol = 1e-3 * std::fabs(g.lon_step_deg);
    seam_repeated_ = std::fabs(std::fabs(g.lon_step_deg) * (g.n_lon - 1) - 360.0) <= tol;
    const double span = std::fabs(g.lon_step_deg) * (seam_repeated_ ? g.n_lon - 1 : g.n_lon);
    if (span > 360.0 + tol) throw std::invalid_argument("weather grid: the longitudes span more than 360°");
    grid_ = g;
    n_lat_ = static_cast<std::size_t>(g.n_lat);
    n_lon_ = static_cast<std::size_t>(seam_repeated_ ? g.n_lon - 1 : g.n_lon);
    // Internally rows go south to north and columns west to east.
    lat0_ = std::min(g.lat_first_deg, lat_last);
    dlat_ = std::fabs(g.lat_step_deg);
    const double lon_last = g.lon_first_deg + (static_cast<double>(n_lon_) - 1) * g.lon_step_deg;
    lon0_ = std::min(g.lon_first_deg, lon_last);
    lon0_ -= 360.0 * std::floor((lon0_ + 180.0) / 360.0);  // in −180 … 180
    dlon_ = std::fabs(g.lon_step_deg);
    global_ = std::fabs(span - 360.0) <= tol;  // (increments such as 1/12° are printed rounded)
    if (levels_Pa_.empty()) throw std::invalid_argument("weather field: no pressure level");
    for (double p : levels_Pa_)
      if (!(p > 0.0 && std::isfinite(p))) throw std::invalid_argument("weather field: pressure levels must be positive");
    std::sort(levels_Pa_.begin(), levels_Pa_.end(), std::greater<double>());  // increasing altitude
    if (std::adjacent_find(levels_Pa_.begin(), levels_Pa_.end()) != levels_Pa_.end())
      throw std::invalid_argument("weather field: a pressure level is given twice");
    if (times_s_.empty()) throw std::invalid_argument("weather field: no time");
    for (double t : times_s_)
      if (!std::isfinite(t)) throw std::invalid_argument("weather field: times must be finite");
    std::sort(times_s_.begin(), times_s_.end());
    if (std::adjacent_find(times_s_.begin(), times_s_.end()) != times_s_.end())
      throw std::invalid_argument("weather field: a time is given twice");
    for (double p : levels_Pa_) {
      const double h = isa_pressure_altitude_m(p);
      level_h_m_.push_back(h);
      level_lnp_.push_back(std::log(p));
      level_T_isa_.push_back(generic::atmosphere(h, generic::atmosphere_params(Environment{})).T);
    }
    for (std::size_t k = 0; k + 1 < level_lnp_.size(); ++k) level_inv_dlnp_.push_back(1.0 / (level_lnp_[k + 1] - level_lnp_[k]));
    for (std::size_t i = 0; i + 1 < times_s_.size(); ++i) time_inv_dt_.push_back(1.0 / (times_s_[i + 1] - times_s_[i]));
    inv_dlat_ = 1.0 / dlat_;
    inv_dlon_ = 1.0 / dlon_;
    nodes_.assign(times_s_.size() * levels_Pa_.size() * n_lat_ * n_lon_, Node{NAN, NAN, NAN});
    filled_.assign(times_s_.size() * levels_Pa_.size(), 0);
  }

  /// Give the values of one time and level, in the grid's own order (row by row from the first
  /// point, each row from its first column: GRIB2's scanning of the Grid as given). Until every
  /// (time, level) is given, at() finds every point outside.
  /// @param t_s the time (one of the constructor's)
  /// @param p_Pa the level (one of the constructor's)
  /// @param u_mps eastward wind, n_lat·n_lon values [m/s]
  /// @param v_mps northward wind, n_lat·n_lon values [m/s]
  /// @param T_K temperature, n_lat·n_lon values [K]
  /// @throws std::invalid_argument for a time or level not in the field, a non-finite value, or a
  ///         temperature that is not positive
  void set(double t_s, double p_Pa, const double* u_mps, const double* v_mps, const double* T_K) {
    const std::size_t it = index_of(times_s_, t_s, "time"), k = index_of(levels_Pa_, p_Pa, "pressure level");
    const bool flip_lat = grid_.lat_step_deg < 0, flip_lon = grid_.lon_step_deg < 0;
    const std::size_t row = static_cast<std::size_t>(grid_.n_lon);  // values per row as given (a repeated seam column too)
    for (std::size_t j = 0; j < n_lat_; ++j)
      for (std::size_t i = 0; i < n_lon_; ++i) {
        // With a repeated seam column, the first n_lon − 1 columns are kept (the last repeats the first).
        const std::size_t src = j * row + i;
        if (!(std::isfinite(u_mps[src]) && std::isfinite(v_mps[src]) && T_K[src] > 0.0 && std::isfinite(T_K[src])))
          throw std::invalid_argument("weather field: value " + std::to_string(src) + " of the level at " +
                                      std::to_string(p_Pa / 100.0) + " hPa is not a finite wind and positive temperature");
        const std::size_t jj = flip_lat ? n_lat_ - 1 - j : j, ii = flip_lon ? n_lon_ - 1 - i : i;
        nodes_[node_index(it, k, jj, ii)] = Node{u_mps[src], v_mps[src], T_K[src] - level_T_isa_[k]};
      }
    filled_[it * levels_Pa_.size() + k] = 1;
    complete_ = complete();
  }

  /// Whether every (time, level) has been given by set().
  /// @return true when the field is complete
  bool complete() const noexcept { return std::find(filled_.begin(), filled_.end(), 0) == filled_.end(); }

  /// The first (time, level) not given yet, as text ("… hPa at …"); empty when complete().
  /// @return the missing time and level
  std::string first_missing() const {
    for (std::size_t it = 0; it < times_s_.size(); ++it)
      for (std::size_t k = 0; k < levels_Pa_.size(); ++k)
        if (!filled_[it * levels_Pa_.size() + k]) return hpa_text(levels_Pa_[k]) + " at " + iso8601_utc(times_s_[it]);
    return {};
  }

  Weather at(double lat_deg, double lon_deg, double h_m, double t_s) const noexcept override {
    Column c;
    locate(c, lat_deg, lon_deg, t_s);
    return at(c, h_m);
  }

  /// Locate a position and time in the field for at(Column&, h).
  /// @param c the column (its levels around the last altitude read are kept)
  /// @param lat_deg geodetic latitude [deg]
  /// @param lon_deg longitude [deg], any range
  /// @param t_s time on the field's clock [s]
  void locate(Column& c, double lat_deg, double lon_deg, double t_s) const noexcept {
    if (c.field_ != this) {  // (the levels kept are another field's)
      c.field_ = this;
      c.level_h_m_ = NAN;
    }
    c.inside_ = complete_;
    c.row_ = locate_latitude(lat_deg, c.inside_);
    c.col_ = locate_longitude(lon_deg, c.inside_);
    c.time_ = locate_time(t_s, c.inside_);
    c.planes_level_ = static_cast<std::size_t>(-1);
  }

  /// The weather at the column's position and time and pressure altitude h: at(lat, lon, h, t) bit
  /// for bit (which is this), the planes computed once for reads between the same two levels.
  /// @param c a column located in this field by locate()
  /// @param h_m pressure altitude [m]
  /// @return the wind, the ΔT_ISA and whether the point is inside the field
  Weather at(Column& c, double h_m) const noexcept {
    if (!(h_m == c.level_h_m_)) {
      c.level_inside_ = true;
      c.level_ = locate_level(h_m, c.level_inside_);
      c.level_h_m_ = h_m;
    }
    Weather w;
    w.inside = c.inside_ && c.level_inside_;
    if (c.planes_level_ != c.level_.i) set_planes(c);
    interpolate(c, w);
    return w;
  }

  std::string extent() const override {
    char buf[200];
    std::snprintf(buf, sizeof buf, "lat %g … %g°, lon %g … %g°, %s … %s", lat0_,
                  lat0_ + dlat_ * static_cast<double>(n_lat_ - 1), global_ ? -180.0 : lon0_,
                  global_ ? 180.0 : lon0_ + dlon_ * static_cast<double>(n_lon_ - 1), hpa_text(levels_Pa_.front()).c_str(),
                  hpa_text(levels_Pa_.back()).c_str());
    std::string s = buf;
    s += ", " + iso8601_utc(times_s_.front());
    if (times_s_.size() > 1) s += " … " + iso8601_utc(times_s_.back());
    else s += " (one time, held at every time)";
    return s;
  }

  /// @return the grid as given to the constructor
  const Grid& grid() const noexcept { return grid_; }
  /// @return the pressure levels [Pa], decreasing (increasing altitude)
  const std::vector<double>& levels_Pa() const noexcept { return levels_Pa_; }
  /// @return the ISA pressure altitudes of the levels [m], increasing
  const std::vector<double>& level_altitudes_m() const noexcept { return level_h_m_; }
  /// @return the times [s since 1970-01-01T00:00Z], increasing
  const std::vector<double>& times_s() const noexcept { return times_s_; }
  /// @return whether the longitudes go round the globe (interpolation across the seam)
  bool global() const noexcept { return global_; }
  /// @return the southernmost latitude [deg]
  double lat_min_deg() const noexcept { return lat0_; }
  /// @return the northernmost latitude [deg]
  double lat_max_deg() const noexcept { return lat0_ + dlat_ * static_cast<double>(n_lat_ - 1); }
  /// @return the westernmost longitude [deg] (of a regional grid; the seam of a global one)
  double lon_min_deg() const noexcept { return lon0_; }
  /// @return the easternmost longitude [deg], lon_min_deg() + (n_lon − 1)·step
  double lon_max_deg() const noexcept { return lon0_ + dlon_ * static_cast<double>(n_lon_ - 1); }
  /// @return the memory the field's values take [bytes]
  std::size_t bytes() const noexcept { return nodes_.size() * sizeof(Node); }

 private:
  struct Node {
    double u, v, dT;
  };
  std::size_t node_index(std::size_t it, std::size_t k, std::size_t j, std::size_t i) const noexcept {
    return ((it * levels_Pa_.size() + k) * n_lat_ + j) * n_lon_ + i;
  }
  static std::string hpa_text(double p_Pa) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g hPa", p_Pa / 100.0);
    return buf;
  }
  /// The rows around a latitude; outside the grid's latitudes, its nearest row (inside = false).
  Bracket locate_latitude(double lat_deg, bool& inside) const noexcept {
    const double last_row = static_cast<double>(n_lat_ - 1);
    double y = (lat_deg - lat0_) * inv_dlat_;
    // Within kEdge of a step of the first or last row is on it (a step such as 0.1° is not exact in
    // binary, and the point of a path is continued from an exact one: a path that ends on the edge).
    if (y > last_row && y < last_row + kEdge) y = last_row;
    if (y < 0.0 && y > -kEdge) y = 0.0;
    if (!(y >= 0.0 && y <= last_row)) {
      inside = false;
      y = std::isnan(y) ? 0.0 : std::clamp(y, 0.0, last_row);
    }
    const std::size_t j = std::min(static_cast<std::size_t>(y), n_lat_ - 2);
    return Bracket{j, j + 1, y - static_cast<double>(j)};
  }
  /// The columns around a longitude, from the grid's western edge: across the seam of a global
  /// grid; beyond the edges of a regional one, its nearer edge (inside = false).
  Bracket locate_longitude(double lon_deg, bool& inside) const noexcept {
    double l = lon_deg - lon0_;
    if (!(l >= 0.0 && l < 360.0)) {
      l = std::fmod(l, 360.0);
      if (l < 0.0) l += 360.0;
      if (l >= 360.0 - kEdge * dlon_) l = 0.0;  // on the western edge
    }
    if (!(l >= 0.0 && l < 360.0)) {  // NaN or infinite
      l = 0.0;
      inside = false;
    }
    double x = l * inv_dlon_;
    std::size_t i, i1;
    if (global_) {
      i = std::min(static_cast<std::size_t>(x), n_lon_ - 1);
      i1 = i + 1 == n_lon_ ? 0 : i + 1;
    } else {
      const double last = static_cast<double>(n_lon_ - 1);
      if (x > last && x < last + kEdge) x = last;  // on the eastern edge
      if (x > last) {  // beyond the eastern edge: the nearer edge
        inside = false;
        x = (x - last) < (360.0 * inv_dlon_ - x) ? last : 0.0;
      }
      i = std::min(static_cast<std::size_t>(x), n_lon_ - 2);
      i1 = i + 1;
    }
    return Bracket{i, i1, x - static_cast<double>(i)};
  }
  /// The levels around altitude h, the weight linear in ln p; below the lowest level and above the
  /// highest, the nearest level (NaN: not inside).
  Bracket locate_level(double h_m, bool& inside) const noexcept {
    const std::size_t nk = level_h_m_.size();
    std::size_t k = 0;
    double fk = 0.0;
    if (std::isnan(h_m)) inside = false;
    if (nk > 1) {
      if (!(h_m > level_h_m_.front())) {
        k = 0;
      } else if (h_m >= level_h_m_.back()) {
        k = nk - 2;
        fk = 1.0;
      } else {
        k = static_cast<std::size_t>(std::upper_bound(level_h_m_.begin(), level_h_m_.end(), h_m) - level_h_m_.begin()) - 1;
        fk = (isa_log_pressure(h_m) - level_lnp_[k]) * level_inv_dlnp_[k];
      }
    }
    return Bracket{k, k + 1, fk};
  }
  /// The times around t, linear; outside the field's times, the nearest (inside = false).
  Bracket locate_time(double t_s, bool& inside) const noexcept {
    const std::size_t nt = times_s_.size();
    std::size_t it = 0;
    double ft = 0.0;
    if (nt > 1) {
      if (!(t_s >= times_s_.front() && t_s <= times_s_.back())) {
        inside = false;
        if (t_s > times_s_.back()) it = nt - 2, ft = 1.0;
      } else {
        it = static_cast<std::size_t>(std::upper_bound(times_s_.begin(), times_s_.end(), t_s) - times_s_.begin()) - 1;
        it = std::min(it, nt - 2);
        ft = (t_s - times_s_[it]) * time_inv_dt_[it];
      }
    }
    return Bracket{it, it + 1, ft};
  }
  /// The bilinear values over the four corners of the column's row and column of up to four planes
  /// (two times × two levels: those around c.level_; one of a field with one time or one level).
  void set_planes(Column& c) const noexcept {
    const std::size_t nk = level_h_m_.size(), nt = times_s_.size();
    const std::size_t plane = n_lat_ * n_lon_, row0 = c.row_.i * n_lon_, row1 = row0 + n_lon_;
    const std::size_t i = c.col_.i, i1 = c.col_.next;
    const double fy = c.row_.f, fx = c.col_.f;
    const double w00 = (1.0 - fy) * (1.0 - fx), w01 = (1.0 - fy) * fx, w10 = fy * (1.0 - fx), w11 = fy * fx;
    const std::size_t na = nt > 1 ? 2 : 1, nb = nk > 1 ? 2 : 1;
    for (std::size_t a = 0; a < na; ++a)
      for (std::size_t b = 0; b < nb; ++b) {
        const Node* n = nodes_.data() + ((c.time_.i + a) * nk + c.level_.i + b) * plane;
        const Node &p00 = n[row0 + i], &p01 = n[row0 + i1], &p10 = n[row1 + i], &p11 = n[row1 + i1];
        double* q = c.planes_[a][b];
        q[0] = w00 * p00.u + w01 * p01.u + w10 * p10.u + w11 * p11.u;
        q[1] = w00 * p00.v + w01 * p01.v + w10 * p10.v + w11 * p11.v;
        q[2] = w00 * p00.dT + w01 * p01.dT + w10 * p10.dT + w11 * p11.dT;
      }
    c.planes_level_ = c.level_.i;
  }
  /// The wind and ΔT of w at a located point: its planes weighted linearly in time and in ln p.
  void interpolate(const Column& c, Weather& w) const noexcept {
    const std::size_t na = times_s_.size() > 1 ? 2 : 1, nb = level_h_m_.size() > 1 ? 2 : 1;
    double u = 0.0, v = 0.0, d = 0.0;
    for (std::size_t a = 0; a < na; ++a) {
      const double wt = na > 1 ? (a ? c.time_.f : 1.0 - c.time_.f) : 1.0;
      for (std::size_t b = 0; b < nb; ++b) {
        const double wk = wt * (nb > 1 ? (b ? c.level_.f : 1.0 - c.level_.f) : 1.0);
        const double* q = c.planes_[a][b];
        u += wk * q[0];
        v += wk * q[1];
        d += wk * q[2];
      }
    }
    w.wind = WindVector{u, v};
    w.dT_isa_K = d;
  }
  static std::size_t index_of(const std::vector<double>& v, double x, const char* what) {
    const auto it = std::find(v.begin(), v.end(), x);
    if (it == v.end()) throw std::invalid_argument(std::string("weather field: ") + what + " not in the field");
    return static_cast<std::size_t>(it - v.begin());
  }
  Grid grid_{};
  std::size_t n_lat_ = 0, n_lon_ = 0;
  double lat0_ = 0, dlat_ = 1, lon0_ = 0, dlon_ = 1, inv_dlat_ = 1, inv_dlon_ = 1;
  bool global_ = false, seam_repeated_ = false, complete_ = false;
  std::vector<double> levels_Pa_, times_s_, time_inv_dt_, level_h_m_, level_lnp_, level_inv_dlnp_, level_T_isa_;
  std::vector<Node> nodes_;
  std::vector<char> filled_;
};

}  // namespace badatp
