// Weather fields (weather.hpp) in the core: GriddedWeather's interpolation against fields whose
// value is known exactly, flights in a uniform field against the same wind and ΔT given uniformly
// (both atmosphere models), east- and west-bound flights in a west-east jet against the times their
// ground speeds imply, a flight that leaves its field, and the fleet in a field against step() bit
// for bit. The GRIB reader's own tests are in test_weather_loader.cpp. A306 of data/.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

#include "badatp/arrays/fleet.hpp"
#include "badatp/loader.hpp"
#include "support/demo.hpp"
#include "badatp/lateral/route_prediction.hpp"
#include "badatp/air/weather.hpp"

using namespace badatp;
using badatp::test::a306;
using badatp::test::data_db;

namespace {

const Globals& globals() { return test::data_globals(); }

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

struct UVT {
  double u, v, T;
};
using FieldFn = std::function<UVT(double lat, double lon, double p_Pa, double t_s)>;

const std::vector<double> kLevels_hPa = {1000, 925, 850, 700, 600, 500, 400, 300, 250, 200, 150, 100};
const double kT0 = utc_seconds(2026, 12, 16, 0, 0);

// The ISA temperature [K] at the pressure altitude of p [Pa].
double t_isa(double p_Pa) {
  return generic::atmosphere(isa_pressure_altitude_m(p_Pa), generic::atmosphere_params(Environment{})).T;
}

// A field on `grid` at the levels and times, its values from f at each node (in the grid's order).
GriddedWeather make_field(const GriddedWeather::Grid& grid, const std::vector<double>& times, const FieldFn& f,
                          const std::vector<double>& levels_hPa = kLevels_hPa) {
  std::vector<double> levels;
  for (double l : levels_hPa) levels.push_back(l * 100.0);
  GriddedWeather w(grid, levels, times);
  const std::size_t n = static_cast<std::size_t>(grid.n_lat) * static_cast<std::size_t>(grid.n_lon);
  std::vector<double> u(n), v(n), T(n);
  for (double t : times)
    for (double p : levels) {
      for (int j = 0; j < grid.n_lat; ++j)
        for (int i = 0; i < grid.n_lon; ++i) {
          const UVT x = f(grid.lat_first_deg + j * grid.lat_step_deg, grid.lon_first_deg + i * grid.lon_step_deg, p, t);
          const std::size_t k = static_cast<std::size_t>(j) * static_cast<std::size_t>(grid.n_lon) + static_cast<std::size_t>(i);
          u[k] = x.u;
          v[k] = x.v;
          T[k] = x.T;
        }
      w.set(t, p, u.data(), v.data(), T.data());
    }
  REQUIRE(w.complete());
  return w;
}

// Europe at 1°, north to south as GFS gives it.
const GriddedWeather::Grid kEurope{70.0, -1.0, 41, -20.0, 1.0, 51};

FlightPlan plan_between(double lat0, double lon0, double lat1, double lon1, double fl, double mass_kg = 140000.0) {
  FlightPlan p;
  p.aircraft = "A306";
  p.cruise_h_m = units::fl_to_m(fl);
  p.mass_kg = mass_kg;
  p.departure = {"DEP", lat0, lon0, 100.0};
  p.destination = {"DST", lat1, lon1, 120.0};
  return p;
}
Waypoint wpt(const std::string& name, double lat, double lon) {
  Waypoint w;
  w.name = name;
  w.lat_deg = lat;
  w.lon_deg = lon;
  return w;
}

}  // namespace

TEST_CASE("GriddedWeather interpolates fields linear in latitude, longitude, ln p and time exactly", "[weather]") {
  const std::vector<double> times = {kT0, kT0 + 6 * 3600.0};
  // u linear in latitude and longitude, v linear in ln p, T − T_ISA linear in time.
  const GriddedWeather w = make_field(kEurope, times, [&](double lat, double lon, double p, double t) {
    return UVT{2.0 * lat - 0.5 * lon, 10.0 * std::log(p), t_isa(p) + (t - kT0) / 3600.0};
  });
  int n = 0;
  for (double lat = 30.25; lat < 70.0; lat += 3.7)
    for (double lon = -19.6; lon < 30.0; lon += 4.3)
      for (double h_ft : {1500.0, 9000.0, 23456.0, 34000.0, 41000.0})
        for (double dt_h : {0.0, 1.5, 4.25, 6.0}) {
          const double h = units::ft_to_m(h_ft);
          const Weather x = w.at(lat, lon, h, kT0 + dt_h * 3600.0);
          CAPTURE(lat, lon, h_ft, dt_h);
          REQUIRE(x.inside);
          REQUIRE(x.wind.east_mps == Approx(2.0 * lat - 0.5 * lon).margin(1e-12));
          // ln p of the ISA at the pressure altitude, as the atmosphere of 3.2 gives p.
          const double lnp = std::log(generic::atmosphere(h, generic::atmosphere_params(Environment{})).p);
          REQUIRE(x.wind.north_mps == Approx(10.0 * lnp).epsilon(1e-13));
          REQUIRE(x.dT_isa_K == Approx(dt_h).margin(1e-11));
          ++n;
        }
  CHECK(n > 1000);
  // Below the lowest level and above the highest the nearest level is held.
  CHECK(w.at(50.0, 5.0, -300.0, kT0).wind.north_mps == Approx(10.0 * std::log(100000.0)).epsilon(1e-15));
  CHECK(w.at(50.0, 5.0, 20000.0, kT0).wind.north_mps == Approx(10.0 * std::log(10000.0)).epsilon(1e-15));
  CHECK(w.at(50.0, 5.0, 20000.0, kT0).inside);
  // Outside the area or the time span: not inside, the nearest point's values.
  const Weather south = w.at(29.0, 5.0, 9000.0, kT0);
  CHECK_FALSE(south.inside);
  CHECK(south.wind.east_mps == Approx(2.0 * 30.0 - 2.5).margin(1e-12));
  CHECK_FALSE(w.at(50.0, 31.0, 9000.0, kT0).inside);
  CHECK_FALSE(w.at(50.0, -21.0, 9000.0, kT0).inside);
  CHECK(w.at(50.0, 340.0, 9000.0, kT0).inside);  // −20° given as 340°
  CHECK(w.at(50.0, 340.0, 9000.0, kT0).wind.east_mps == Approx(100.0 + 10.0).margin(1e-12));
  CHECK_FALSE(w.at(50.0, 5.0, 9000.0, kT0 - 1.0).inside);
  CHECK_FALSE(w.at(50.0, 5.0, 9000.0, kT0 + 6 * 3600.0 + 1.0).inside);
  CHECK_FALSE(w.at(NAN, 5.0, 9000.0, kT0).inside);
  CHECK(w.extent() == "lat 30 … 70°, lon -20 … 30°, 1000 hPa … 100 hPa, 2026-12-16T00:00Z … 2026-12-16T06:00Z");
}

TEST_CASE("a global grid interpolates across the 0/360 seam; one time is held at every time", "[weather]") {
  const GriddedWeather::Grid global{-90.0, 2.0, 91, 0.0, 2.0, 180};  // 0 … 358°
  const GriddedWeather w = make_field(global, {kT0}, [](double lat, double lon, double p, double) {
    // Periodic in longitude: cos of the longitude, so that the seam's two sides agree.
    return UVT{std::cos(lon * units::deg), lat / 10.0, t_isa(p)};
  }, {500, 250});
  REQUIRE(w.global());
  for (double lon : {-1.0, 359.0, 359.5, -0.25, 1.0}) {
    CAPTURE(lon);
    // Between 358° and 360° (= 0°) the interpolation is linear between cos 358° and cos 0° = 1.
    double l = std::fmod(lon + 360.0, 360.0);
    const double f = l >= 358.0 ? (l - 358.0) / 2.0 : l / 2.0;
    const double expect = l >= 358.0 ? (1 - f) * std::cos(358.0 * units::deg) + f * 1.0
                                     : (1 - f) * 1.0 + f * std::cos(2.0 * units::deg);
    const Weather x = w.at(10.0, lon, 8000.0, kT0 + 123456.0);
    CHECK(x.inside);
    CHECK(x.wind.east_mps == Approx(expect).epsilon(1e-14));
    CHECK(x.wind.north_mps == Approx(1.0).epsilon(1e-14));
  }
  CHECK(w.at(-90.0, 0.0, 8000.0, kT0).inside);
  CHECK(w.at(90.0, 0.0, 8000.0, kT0).inside);
  // The same field given 0 … 360° with the seam column repeated, and east to west from 360°:
  // the same values everywhere, bit for bit.
  const auto f = [](double lat, double lon, double p, double) { return UVT{std::cos(lon * units::deg), lat / 10.0, t_isa(p)}; };
  const GriddedWeather w361 = make_field(GriddedWeather::Grid{-90.0, 2.0, 91, 0.0, 2.0, 181}, {kT0}, f, {500, 250});
  const GriddedWeather west = make_field(GriddedWeather::Grid{90.0, -2.0, 91, 360.0, -2.0, 181}, {kT0}, f, {500, 250});
  for (double lat = -89.0; lat < 90.0; lat += 7.3)
    for (double lon = -180.0; lon < 360.0; lon += 11.7) {
      CAPTURE(lat, lon);
      const Weather a = w.at(lat, lon, 8000.0, kT0), b = w361.at(lat, lon, 8000.0, kT0), c = west.at(lat, lon, 8000.0, kT0);
      REQUIRE(b.inside);
      REQUIRE(a.wind.east_mps == Approx(b.wind.east_mps).margin(1e-15));
      REQUIRE(a.wind.east_mps == Approx(c.wind.east_mps).margin(1e-15));
      REQUIRE(a.wind.north_mps == Approx(c.wind.north_mps).margin(1e-15));
    }
  // A huge longitude is not undefined behaviour: wrapped, or outside.
  CHECK(std::isfinite(w.at(10.0, 1e18, 8000.0, kT0).wind.east_mps));
}

TEST_CASE("GriddedWeather rejects bad grids, levels, times and values", "[weather]") {
  using G = GriddedWeather::Grid;
  CHECK_THROWS_AS(GriddedWeather(G{50, 1, 1, 0, 1, 10}, {50000}, {0}), std::invalid_argument);
  CHECK_THROWS_AS(GriddedWeather(G{50, 0, 10, 0, 1, 10}, {50000}, {0}), std::invalid_argument);
  CHECK_THROWS_AS(GriddedWeather(G{85, 1, 10, 0, 1, 10}, {50000}, {0}), std::invalid_argument);
  CHECK_THROWS_AS(GriddedWeather(G{0, 1, 10, 0, 1, 362}, {50000}, {0}), std::invalid_argument);
  // 0 … 360° (or 180° … −180° east to west): the repeated seam column is dropped, the grid is global.
  CHECK(GriddedWeather(G{0, 1, 10, 0, 1, 361}, {50000}, {0}).global());
  CHECK(GriddedWeather(G{0, 1, 10, 180, -1, 361}, {50000}, {0}).global());
  CHECK_THROWS_AS(GriddedWeather(G{0, 1, 10, 0, 1, 10}, {}, {0}), std::invalid_argument);
  CHECK_THROWS_AS(GriddedWeather(G{0, 1, 10, 0, 1, 10}, {50000, 50000}, {0}), std::invalid_argument);
  CHECK_THROWS_AS(GriddedWeather(G{0, 1, 10, 0, 1, 10}, {-5}, {0}), std::invalid_argument);
  CHECK_THROWS_AS(GriddedWeather(G{0, 1, 10, 0, 1, 10}, {50000}, {}), std::invalid_argument);
  CHECK_THROWS_AS(GriddedWeather(G{0, 1, 10, 0, 1, 10}, {50000}, {NAN}), std::invalid_argument);
  GriddedWeather w(G{0, 1, 2, 0, 1, 2}, {50000, 25000}, {0});
  const double ok[4] = {1, 2, 3, 4}, T[4] = {250, 250, 250, 250}, bad[4] = {1, NAN, 3, 4}, cold[4] = {250, 0, 250, 250};
  CHECK_THROWS_AS(w.set(0, 40000, ok, ok, T), std::invalid_argument);
  CHECK_THROWS_AS(w.set(1, 50000, ok, ok, T), std::invalid_argument);
  CHECK_THROWS_AS(w.set(0, 50000, ok, bad, T), std::invalid_argument);
  CHECK_THROWS_AS(w.set(0, 50000, ok, ok, cold), std::invalid_argument);
  w.set(0, 50000, ok, ok, T);
  CHECK_FALSE(w.complete());
  CHECK(w.first_missing() == "250 hPa at 1970-01-01T00:00Z");
}

// A flight on the route built for `plan` in `env`, and the flight of plan `other` in `other_env` on
// that same route: the two solve their tops of descent from the same guess (the route's,
// Route::Settling::speeds_tod_m), so that they differ only where the physics does. (Each plan built
// into its own route starts from its own build's guess, and the two solves stop at different points
// within the landing aim: millimetres apart.)
namespace {
struct SameRoute {
  Prediction a, b;
};
SameRoute on_the_same_route(const FlightPlan& plan, const FlightEnvironment& env, const FlightPlan& other,
                            const FlightEnvironment& other_env) {
  Intent in_a, in_b;
  FlightEnvironment env_a, env_b;
  apply_flight_plan(plan, Intent{}, env, in_a, env_a);
  apply_flight_plan(other, Intent{}, other_env, in_b, env_b);
  const Route r = build_route(a306(), globals(), plan, in_a, env_a);
  return {predict(a306(), globals(), r, in_a, env_a), predict(a306(), globals(), r, in_b, env_b)};
}
}  // namespace

// Fails when: the field's wind or local ΔT is not what the uniform ones give (the flights on one
// route differ by more than a micrometre), or a flight built in the field lands off its aim.
TEST_CASE("a uniform weather field flies as the same wind and ΔT given uniformly, in both atmosphere models",
          "[weather]") {
  const double K = GENERATE(15.0, -10.0);
  const AtmosphereModel model = GENERATE(AtmosphereModel::Bada37, AtmosphereModel::PressureAltitude);
  const WindVector wind = WindVector::from(250.0, units::kt_to_mps(80.0));
  const GriddedWeather field = make_field(kEurope, {kT0, kT0 + 12 * 3600.0}, [&](double, double, double p, double) {
    return UVT{wind.east_mps, wind.north_mps, t_isa(p) + K};
  });
  FlightPlan p = plan_between(50.03, 8.57, 51.47, -0.45, 350);  // Frankfurt to London, one turn
  p.route = {wpt("KOK", 51.09, 2.65)};
  FlightPlan uniform = p;
  uniform.isa_dev_K = K;
  uniform.wind = UniformWind{250.0, units::kt_to_mps(80.0)};
  FlightEnvironment env;
  env.atmosphere.model = model;
  FlightEnvironment in_field = env;
  in_field.weather = &field;
  in_field.departure_time_s = kT0 + 3600.0;
  const SameRoute same = on_the_same_route(uniform, env, p, in_field);
  const Prediction &a = same.a, &b = same.b;
  CAPTURE(K, static_cast<int>(model), a.samples.size(), b.samples.size());
  const double t_a = a.samples.back().t_s, t_b = b.samples.back().t_s;
  const double f_a = a.samples.back().fuel_kg, f_b = b.samples.back().fuel_kg;
  CAPTURE(t_a, t_b, f_a, f_b, a.toc_dist_m, b.toc_dist_m, a.tod_dist_m, b.tod_dist_m);
  CHECK(t_b == Approx(t_a).epsilon(1e-9));
  CHECK(f_b == Approx(f_a).epsilon(1e-9));
  CHECK(b.toc_dist_m == Approx(a.toc_dist_m).margin(1e-4));
  CHECK(b.tod_dist_m == Approx(a.tod_dist_m).margin(1e-4));
  CHECK(b.cruise_h_m == Approx(a.cruise_h_m).margin(1e-6));
  REQUIRE(a.samples.size() == b.samples.size());
  double worst = 0.0;
  for (std::size_t i = 0; i < a.samples.size(); ++i) {
    worst = std::max({worst, std::fabs(a.samples[i].h_m - b.samples[i].h_m), std::fabs(a.samples[i].dist_m - b.samples[i].dist_m),
                      std::fabs(a.samples[i].heading_deg - b.samples[i].heading_deg)});
    REQUIRE(b.samples[i].isa_dev_K == Approx(K).margin(1e-9));
    REQUIRE(b.samples[i].wind_east_mps == Approx(wind.east_mps).margin(1e-9));
    REQUIRE_FALSE(b.samples[i].flags & kFlagOutsideWeather);
  }
  INFO("largest difference of altitude, distance [m] or heading [deg] over the samples: " << worst);
  CHECK(worst < 1e-6);
  // Each plan built into its own route (the field's flights over the geodesic distance fly in ISA:
  // they drop the weather, the uniform plan's keep its ΔT): the tops of descent within the solves'
  // aim of each other, and each lands within it.
  const Prediction a_built = predict(a306(), globals(), uniform, Intent{}, env);
  const Prediction b_built = predict(a306(), globals(), p, Intent{}, in_field);
  CAPTURE(a_built.tod_dist_m, b_built.tod_dist_m, a_built.landing_error_m, b_built.landing_error_m);
  CHECK(std::fabs(a_built.landing_error_m) <= detail::kLandingAim);
  CHECK(std::fabs(b_built.landing_error_m) <= detail::kLandingAim);
  CHECK(b_built.tod_dist_m == Approx(a_built.tod_dist_m).margin(2.0 * detail::kLandingAim));
  CHECK(b_built.samples.back().t_s == Approx(a_built.samples.back().t_s).epsilon(1e-6));
}

TEST_CASE("a hot weather field lowers the ceiling as a hot ISA does (thrust and h_max of the local ΔT)", "[weather]") {
  const GriddedWeather hot = make_field(kEurope, {kT0}, [](double, double, double p, double) { return UVT{0.0, 0.0, t_isa(p) + 25.0}; });
  FlightPlan p = plan_between(45.0, -5.0, 52.0, 20.0, 410, 165000.0);
  FlightPlan uniform = p;
  uniform.isa_dev_K = 25.0;
  FlightEnvironment env;
  env.weather = &hot;
  env.departure_time_s = kT0;
  const SameRoute same = on_the_same_route(uniform, FlightEnvironment{}, p, env);
  const Prediction &a = same.a, &b = same.b;
  const Prediction b_built = predict(a306(), globals(), p, Intent{}, env);
  const Prediction cool = predict(a306(), globals(), p);
  CAPTURE(a.cruise_h_m, b.cruise_h_m, b_built.cruise_h_m, cool.cruise_h_m);
  CHECK(a.ceiling_limited);
  CHECK(b.ceiling_limited);
  CHECK(b_built.ceiling_limited);
  CHECK(b.cruise_h_m == Approx(a.cruise_h_m).margin(1e-6));
  CHECK(b_built.cruise_h_m == Approx(a.cruise_h_m).margin(1e-6));
  CHECK(b.cruise_h_m < cool.cruise_h_m - 300.0);
  CHECK(b.samples.back().fuel_kg == Approx(a.samples.back().fuel_kg).epsilon(1e-9));
}

TEST_CASE("a west-east jet: the east-bound and west-bound times change by what their ground speeds imply",
          "[weather]") {
  // Along the equator (a geodesic of constant track 90° or 270°): a jet from the west whose speed
  // grows with altitude, peaking at 250 hPa; ΔT = 0.
  const double U = units::kt_to_mps(150.0);
  auto jet = [&](double p) { return U * std::exp(-std::pow((std::log(p) - std::log(25000.0)) / 0.7, 2.0)); };
  const GriddedWeather::Grid tropics{-10.0, 1.0, 21, -5.0, 1.0, 46};
  const GriddedWeather field = make_field(tropics, {kT0}, [&](double, double, double p, double) { return UVT{jet(p), 0.0, t_isa(p)}; });
  // The wind at an altitude as the field interpolates it (linear in ln p between levels).
  auto wind_at = [&](double h) { return field.at(0.0, 10.0, h, kT0).wind.east_mps; };
  FlightEnvironment env;
  env.weather = &field;
  env.departure_time_s = kT0;
  for (const int dir : {+1, -1}) {
    const FlightPlan p = dir > 0 ? plan_between(0.0, 0.0, 0.0, 30.0, 350) : plan_between(0.0, 30.0, 0.0, 0.0, 350);
    const Prediction still = predict(a306(), globals(), p);
    const Prediction windy = predict(a306(), globals(), p, Intent{}, env);
    // The climb takes the same time in any wind (the total-energy model has no wind term) and
    // covers ∫W dt more ground; the descent (from another mass at the top of descent) covers its
    // air distance plus ∫W dt; the cruise flies the rest at V_TAS ± W.
    auto gained = [&](const Prediction& q, double t0, double t1) {
      double g = 0.0;
      for (std::size_t i = 1; i < q.samples.size(); ++i) {
        const Sample &a = q.samples[i - 1], &b = q.samples[i];
        if (a.t_s >= t0 && b.t_s <= t1) g += 0.5 * (b.t_s - a.t_s) * (wind_at(a.h_m) + wind_at(b.h_m));
      }
      return dir * g;
    };
    const double climb_gain = gained(still, 0.0, still.toc_t_s);
    const double descent_gain = gained(windy, windy.tod_t_s, windy.samples.back().t_s);
    const double descent_air = windy.descent.distance_m - descent_gain;
    const double w_cruise = dir * wind_at(still.cruise_h_m);
    const double v_cruise = still.cruise.distance_m / still.cruise.time_s;
    const double cruise_dist = still.route_distance_m - still.climb.distance_m - climb_gain - descent_air - descent_gain;
    const double expect = still.climb.time_s + windy.descent.time_s + cruise_dist / (v_cruise + w_cruise);
    const double t = windy.samples.back().t_s;
    INFO((dir > 0 ? "east" : "west") << "-bound: still air " << still.samples.back().t_s << " s, in the jet " << t
         << " s, implied " << expect << " s; cruise wind " << w_cruise << " m/s");
    CHECK(std::fabs(t - still.samples.back().t_s) > 600.0);
    CHECK(t == Approx(expect).margin(0.5));
    CHECK(windy.climb.time_s == Approx(still.climb.time_s).margin(0.5));
    // In cruise the ground speed is the TAS plus the wind along the equator.
    for (const Sample& s : windy.samples)
      if (s.phase == Phase::Cruise) {
        REQUIRE(s.ground_speed == Approx(s.vtas + dir * wind_at(s.h_m)).epsilon(1e-9));
        REQUIRE(s.wind_north_mps == 0.0);
      }
  }
}

TEST_CASE("a flight that leaves its weather field is a PredictionError naming the point", "[weather]") {
  const GriddedWeather::Grid small{52.0, -1.0, 5, 5.0, 1.0, 6};  // 48 … 52°N, 5 … 10°E
  const GriddedWeather area = make_field(small, {kT0, kT0 + 3600.0}, [](double, double, double p, double) { return UVT{5.0, 0.0, t_isa(p)}; });
  FlightEnvironment env;
  env.weather = &area;
  env.departure_time_s = kT0;
  // East of the field's area.
  try {
    (void)predict(a306(), globals(), plan_between(50.0, 8.5, 50.0, 14.0, 290), Intent{}, env);
    FAIL("no PredictionError");
  } catch (const PredictionError& e) {
    const std::string m = e.what();
    INFO(m);
    CHECK(m.find("the weather field does not cover the flight at t = ") != std::string::npos);
    CHECK(m.find("°N 10.0") != std::string::npos);
    CHECK(m.find("lat 48 … 52°, lon 5 … 10°") != std::string::npos);
  }
  // Inside the area but beyond the field's last time.
  env.departure_time_s = kT0 + 3000.0;
  try {
    (void)predict(a306(), globals(), plan_between(48.5, 5.5, 51.5, 9.5, 290), Intent{}, env);
    FAIL("no PredictionError");
  } catch (const PredictionError& e) {
    const std::string m = e.what();
    INFO(m);
    CHECK(m.find("(2026-12-16T01:00") != std::string::npos);
  }
  // A distance flight cannot read a field.
  Intent in;
  in.distance_m = 500e3;
  in.cruise_h_m = units::fl_to_m(290);
  CHECK_THROWS_AS(predict(a306(), globals(), in, env), std::invalid_argument);
}

TEST_CASE("a fleet in a weather field steps bit for bit as step()", "[weather][fleet]") {
  const GriddedWeather field = make_field(kEurope, {kT0, kT0 + 6 * 3600.0}, [](double lat, double lon, double p, double t) {
    const double jet = 40.0 * std::exp(-std::pow((lat - 50.0) / 6.0, 2.0)) * (1.0 + (t - kT0) / 21600.0);
    return UVT{jet * std::sqrt(100000.0 / p) / 3.0, 0.3 * lon, t_isa(p) + 0.2 * (lat - 45.0)};
  });
  FlightPlan p = plan_between(48.0, 0.0, 52.0, 14.0, 330);
  p.route = {wpt("A", 49.5, 4.0), wpt("B", 51.0, 9.0)};
  const AircraftModel& ac = a306();
  const Globals& gl = globals();
  Intent in;
  FlightEnvironment en, base;
  base.weather = &field;
  base.departure_time_s = kT0 + 600.0;
  apply_flight_plan(p, {}, base, in, en);
  const Route route = build_route(ac, gl, p, in, en);
  const double tod = predict(ac, gl, p, Intent{}, base).tod_dist_m;
  constexpr int kN = 3;
  const double masses[kN] = {115e3, 140e3, 160e3};
  std::vector<Intent> intents(kN, in);
  std::vector<State> single(kN);
  std::vector<FleetId> ids(kN);
  Fleet fleet(kN);
  for (std::size_t i = 0; i < kN; ++i) {
    intents[i].takeoff_mass_kg = masses[i];
    single[i] = initial_state(ac, gl, intents[i], en, &route, tod);
    ids[i] = fleet.add(ac, gl, intents[i], en, &route, single[i]);
  }
  long differing = 0;
  int landed = 0;
  for (int k = 1; k <= 3000; ++k) {
    fleet.step(2.0);
    for (std::size_t i = 0; i < kN; ++i) {
      step(ac, gl, single[i], intents[i], en, &route, 2.0);
      const State f = fleet.state(ids[i]), &s = single[i];
      const bool same = same_bits(f.t_s, s.t_s) && same_bits(f.dist_m, s.dist_m) && same_bits(f.h_m, s.h_m) &&
                        same_bits(f.vtas, s.vtas) && same_bits(f.mass_kg, s.mass_kg) && f.phase == s.phase &&
                        f.flags == s.flags && same_bits(f.lat_deg, s.lat_deg) && same_bits(f.heading_deg, s.heading_deg);
      if (!same && differing++ < 3) {
        CAPTURE(k, i, f.t_s, s.t_s, f.h_m, s.h_m, f.dist_m, s.dist_m, f.vtas, s.vtas);
        CHECK(same);
      }
      if (k == 3000 && s.phase == Phase::Landed) ++landed;
      REQUIRE_FALSE(s.flags & kFlagOutsideWeather);
    }
  }
  CHECK(differing == 0);
  CHECK(landed == kN);
}

TEST_CASE("in Bada37 the field is read at the pressure altitude of the local ΔT, in PressureAltitude at the altitude",
          "[weather]") {
  // u grows linearly with ln p, ΔT = +15 K everywhere: the wind read at a state shows which
  // pressure altitude the field was read at.
  const GriddedWeather field = make_field(kEurope, {kT0}, [](double, double, double p, double) {
    return UVT{5.0 * (std::log(100000.0) - std::log(p)), 0.0, t_isa(p) + 15.0};
  });
  FlightPlan p = plan_between(48.0, 0.0, 50.0, 12.0, 350);
  for (const AtmosphereModel model : {AtmosphereModel::Bada37, AtmosphereModel::PressureAltitude}) {
    FlightEnvironment env;
    env.atmosphere.model = model;
    env.weather = &field;
    env.departure_time_s = kT0;
    const Prediction pr = predict(a306(), globals(), p, Intent{}, env);
    int n = 0;
    for (const Sample& s : pr.samples) {
      if (s.h_m < 3000.0) continue;
      const double hp = model == AtmosphereModel::Bada37 ? pressure_altitude_m(s.h_m, Environment{15.0, model}) : s.h_m;
      const double expect = 5.0 * (std::log(100000.0) - isa_log_pressure(hp));
      CAPTURE(static_cast<int>(model), s.t_s, s.h_m, hp);
      REQUIRE(s.wind_east_mps == Approx(expect).margin(1e-9));
      ++n;
    }
    CHECK(n > 1000);
  }
  // The pressure altitude has the pressure of the altitude, in both layers and for either sign of ΔT.
  for (const double dT : {-20.0, 7.5, 25.0})
    for (double h = -500.0; h < 16000.0; h += 97.0) {
      const Environment bada{dT, AtmosphereModel::Bada37};
      CAPTURE(dT, h);
      REQUIRE(atmosphere(pressure_altitude_m(h, bada), Environment{}).p == Approx(atmosphere(h, bada).p).epsilon(1e-12));
    }
  // At FL350 and ISA+15 the Bada37 altitude is about 530 m above its pressure altitude.
  CHECK(units::fl_to_m(350) - pressure_altitude_m(units::fl_to_m(350), Environment{15.0, AtmosphereModel::Bada37}) ==
        Approx(units::fl_to_m(350) * (1 - 288.15 / 303.15)).margin(1.0));
}

TEST_CASE("a field cropped at the destination: trial descents beyond it do not fail the flight; a field needs a route",
          "[weather]") {
  // The field's eastern edge is the destination's longitude: the top-of-descent search tries
  // descents that land beyond it, the flight flown does not leave the field.
  const GriddedWeather::Grid crop{52.0, -1.0, 5, 0.0, 0.5, 25};  // 48 … 52°N, 0 … 12°E
  const GriddedWeather field = make_field(crop, {kT0}, [](double, double, double p, double) { return UVT{-15.0, 0.0, t_isa(p)}; });
  FlightEnvironment env;
  env.weather = &field;
  env.departure_time_s = kT0;
  const Prediction p = predict(a306(), globals(), plan_between(50.0, 1.0, 50.0, 12.0, 310), Intent{}, env);
  CHECK(std::fabs(p.landing_error_m) <= 0.1 * units::nm);
  // Without a route (step, initial_state, Fleet::add) a field cannot be read: an error, not still air.
  Intent in;
  in.distance_m = 300e3;
  in.cruise_h_m = units::fl_to_m(290);
  State s = initial_state(a306(), globals(), in, FlightEnvironment{});
  CHECK_THROWS_AS(step(a306(), globals(), s, in, env, 1.0), std::invalid_argument);
  CHECK_THROWS_AS(initial_state(a306(), globals(), in, env), std::invalid_argument);
  Fleet fleet;
  CHECK_THROWS_AS(fleet.add(a306(), globals(), in, env, s), std::invalid_argument);
  FlightEnvironment no_time = env;
  no_time.departure_time_s = NAN;
  const Route r = build_route(a306(), globals(), plan_between(50.0, 1.0, 50.0, 12.0, 310), in, FlightEnvironment{});
  CHECK_THROWS_AS(step(a306(), globals(), s, in, no_time, &r, 1.0), std::invalid_argument);
  // A field not complete yet reads as outside everywhere.
  GriddedWeather partial(crop, {50000.0, 25000.0}, {kT0});
  std::vector<double> u(125, 1.0), T(125, 250.0);
  partial.set(kT0, 50000.0, u.data(), u.data(), T.data());
  CHECK_FALSE(partial.at(50.0, 5.0, 8000.0, kT0).inside);
  partial.set(kT0, 25000.0, u.data(), u.data(), T.data());
  CHECK(partial.at(50.0, 5.0, 8000.0, kT0).inside);
}
