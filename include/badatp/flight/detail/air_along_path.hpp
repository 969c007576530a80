// Internal: the air along the path. A flight in a weather field (on a route) reads the field at every
// evaluation: its wind in the wind triangle and its ΔT_ISA in the atmosphere, the thrust and the
// ceiling (the coefficients of the local ΔT_ISA). AirAlongPath is the reader, with what it
// remembers between reads (the last state read, the exact points of the path it continues from);
// Flight bundles it with the flight's Context: what the integrator's functions advance.
#pragma once

#include <algorithm>
#include <cmath>

#include "badatp/air/weather.hpp"
#include "badatp/flight/detail/context.hpp"
#include "badatp/lateral/geodesy.hpp"

namespace badatp::detail {

/// What a weather field makes local at a state: the coefficients and the atmosphere of the local
/// ΔT_ISA (the environment's plus the field's), the field's weather and the point it was read at.
/// Without a field (`field` false) the flight's own numbers apply and nothing else is set.
struct Local {
  bool field = false;
  generic::Coefficients<double> k;  ///< the coefficients at the local ΔT_ISA (when field)
  Environment atm;                  ///< the local atmosphere (when field)
  Weather w;                        ///< the field's weather (when field)
  PathPoint p;                      ///< the point the field was read at (when field)
};

/// Spacing of the exact points from which the reader continues along a straight segment [m].
inline constexpr double kWeatherAnchor_m = 2000.0;

/// Reads a flight's weather field at its states. Its value at a state depends only on the state
/// (and the context), never on what was read before: what it keeps only saves work.
class AirAlongPath {
 public:
  /// The weather field read at a state on path segment `segment` (the field's clock: the take-off
  /// time plus the state's time; at the state's pressure altitude), valid until the next call.
  /// Without a field, or off the path, a Local without a field.
  const Local& at(const Context& c, int segment, const State& s) noexcept {
    static const Local none{};
    if (c.weather == nullptr || segment < 0) return none;
    if (segment == memo_segment_ && s.dist_m == memo_dist_ && s.h_m == memo_h_ && s.t_s == memo_t_) return memo_;
    return read_at(c, segment, s);
  }

 private:
  /// at() where the state is not the last one read.
  BADATP_NOINLINE const Local& read_at(const Context& c, int segment, const State& s) noexcept {
    Local& l = memo_;
    l.field = true;
    if (!k_set_) l.k = c.k;  // the coefficients but for the ΔT_ISA-dependent ones, set below
    k_set_ = true;
    // (a trial descent may land beyond the destination: the field is read at most at the path's end)
    l.p = point(c, segment, std::min(s.dist_m, c.path->length()));
    const double t = c.env->departure_time_s + s.t_s;
    l.atm = c.env->atmosphere;
    // The field is on pressure levels: read at the state's pressure altitude. In Bada37 that depends
    // on the ΔT_ISA (3.2: p(h) moves with it), so the field is read at the pressure altitude of the
    // environment's ΔT_ISA, then at that of the ΔT_ISA this gives (the local ΔT_ISA varies slowly
    // with altitude: one correction leaves a residual far below the levels' spacing).
    l.w = read(c, l.p, pressure_altitude_m(s.h_m, l.atm), t, true);
    if (l.atm.model == AtmosphereModel::Bada37) {
      const Environment first{l.atm.dT_isa_K + l.w.dT_isa_K, AtmosphereModel::Bada37};
      l.w = read(c, l.p, pressure_altitude_m(s.h_m, first), t, false);
    }
    l.atm.dT_isa_K += l.w.dT_isa_K;
    generic::set_temperature_deviation(l.k, c.ac->opf, l.atm);
    memo_segment_ = segment;
    memo_dist_ = s.dist_m;
    memo_h_ = s.h_m;
    memo_t_ = s.t_s;
    return l;
  }

  /// The field's weather at point p, pressure altitude h and time t; `first` false: p and t are
  /// those of the last read. A GriddedWeather is located once per point (GriddedWeather::Column),
  /// any other field is asked at().
  Weather read(const Context& c, const PathPoint& p, double h_m, double t_s, bool first) noexcept {
    if (c.weather != field_) take_field(c.weather);
    if (gridded_ == nullptr) return field_->at(p.lat_deg, p.lon_deg, h_m, t_s);
    if (first) gridded_->locate(column_, p.lat_deg, p.lon_deg, t_s);
    return gridded_->at(column_, h_m);
  }

  /// Read `field` from now on (GriddedWeather::locate() starts its column afresh in a new field).
  BADATP_NOINLINE void take_field(const WeatherField* field) noexcept {
    field_ = field;
    gridded_ = dynamic_cast<const GriddedWeather*>(field);
  }

  /// The point of the path at distance s where the field is read: on a straight segment, the exact
  /// point at the last multiple of kWeatherAnchor_m (computed once per anchor) continued along its
  /// track on the WGS84 radii of curvature there (less than half a metre off the geodesic, a
  /// negligible fraction of a weather grid's spacing); on a turn, and near the poles, the exact point.
  PathPoint point(const Context& c, int segment, double s_m) noexcept {
    const PathSegment& g = c.path->segments()[static_cast<std::size_t>(segment)];
    if (g.radius_m > 0) return c.path->position(segment, s_m);
    const double a = std::max(g.s0_m, std::floor(s_m / kWeatherAnchor_m) * kWeatherAnchor_m);
    if (segment != anchor_segment_ || a != anchor_s_) {
      anchor_ = c.path->position(segment, a);
      anchor_segment_ = segment;
      anchor_s_ = a;
      rate_ = geodesy::degrees_per_metre(anchor_.lat_deg, anchor_.track_deg);
    }
    if (std::isnan(rate_.east)) return c.path->position(segment, s_m);
    const double d = s_m - a;
    PathPoint p = anchor_;
    p.lat_deg += d * rate_.north;
    p.lon_deg += d * rate_.east;
    return p;
  }

  bool k_set_ = false;
  const WeatherField* field_ = nullptr;     ///< the field of the last read
  const GriddedWeather* gridded_ = nullptr;  ///< field_, when it is a GriddedWeather
  GriddedWeather::Column column_{};         ///< the point of the last read, located in gridded_
  Local memo_{};  ///< the last state read (a step reads its end state several times; the next starts there)
  int memo_segment_ = -2;
  double memo_dist_ = NAN, memo_h_ = NAN, memo_t_ = NAN;
  int anchor_segment_ = -2;  ///< the exact point of the path at the last anchor
  double anchor_s_ = NAN;
  PathPoint anchor_{};
  geodesy::DegreesPerMetre rate_{0.0, 0.0};
};

/// How a flight's top of descent is solved where it is flown for less than a prediction:
/// build_route()'s flights, flown only for the speeds at the waypoints, take a coarser aim or a first
/// guess.
struct Tuning {
  /// The landing miss [m] a solve of the top of descent aims at (solve_top_of_descent()); 0:
  /// kLandingAim.
  double landing_aim_m = 0.0;
  /// A first guess of the top of descent [m] for its solve (NaN: 3 NM per 1,000 ft to lose).
  double tod_guess_m = NAN;
};

/// A flight being flown: its context and the reader of its weather field. The integrator's
/// functions take it (non-const: the reader remembers).
struct Flight {
  /// The context of a flight of `a` with intent `i` in environment `e` on path `p` (nullptr: a
  /// distance); the model, globals, intent, environment and path are referenced.
  Flight(const AircraftModel& a, const Globals& g, const Intent& i, const FlightEnvironment& e,
         const Path* p = nullptr) noexcept
      : c(a, g, i, e, p) {}
  Context c;
  AirAlongPath air;
  LastEval last;  ///< the last evaluation (evaluate(Flight&, ...))
  LevelCache level;  ///< a level flight's constant part (level_of())
  Tuning tuning;  ///< how it is flown (the defaults: as a prediction)
  /// Whether it builds only the samples that SampleOutput::PhaseEnds keeps as it flies (over a
  /// distance; on a route it keeps every sample, and the prediction is thinned at the end).
  bool phase_ends_only() const noexcept { return c.intent->samples == SampleOutput::PhaseEnds && !c.path; }
  /// The weather read at a state on its segment (segment_of()).
  const Local& local(int segment, const State& s) noexcept { return air.at(c, segment, s); }
};

/// The coefficients at a state: the flight's, or those of the local ΔT_ISA.
inline const generic::Coefficients<double>& coefficients_of(const Context& c, const Local& l) noexcept {
  return l.field ? l.k : c.k;
}
/// The atmosphere at a state: the flight's, or that of the local ΔT_ISA.
inline const Environment& atmosphere_of(const Context& c, const Local& l) noexcept {
  return l.field ? l.atm : c.env->atmosphere;
}

/// The wind vector at a state on a route: the profile's at its altitude, plus the weather field's at
/// its position and time.
inline WindVector wind_at(const Context& c, const State& s, const Local& l) noexcept {
  WindVector w = c.env->wind_vectors.at(s.h_m);
  if (l.field) {
    w.east_mps += l.w.wind.east_mps;
    w.north_mps += l.w.wind.north_mps;
  }
  return w;
}

}  // namespace badatp::detail
