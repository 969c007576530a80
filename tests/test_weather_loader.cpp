// The GRIB weather reader (badatp/loader/weather_grib.hpp) over files written by tests/support/
// grib_writer.hpp: analytic fields read back exactly (uniform, linear in latitude, in ln p, in time),
// the same content in every layout (message order, longitudes 0 … 360 or −180 … 180, scanning
// directions, GRIB1 or GRIB2, one file or one per time) giving the same lookups bit for bit, a global
// grid across its seam, points outside the field, and every broken file a LoadError naming the file,
// the message and the fault.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <random>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "badatp/loader/weather_grib.hpp"
#include "support/grib_writer.hpp"

using namespace badatp;
using badatp::test::GribMessage;
using badatp::test::SyntheticSpec;
namespace fs = std::filesystem;

namespace {

/// A fresh directory for one test case (ctest may run the cases in parallel).
fs::path case_dir(const std::string& name) {
  const fs::path d = fs::path(BADATP_WEATHER_TMP_DIR) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

/// The LoadError of reading `files` (the test fails when there is none).
LoadError error_of(const std::vector<fs::path>& files) {
  try {
    (void)read_grib_weather(files);
  } catch (const LoadError& e) {
    return e;
  }
  throw std::logic_error("no LoadError for " + files.front().string());
}

/// A small spec: 40 … 50°N, 10°W … 10°E at 1°, four levels, two times 6 h apart.
SyntheticSpec small_spec(const std::string& kind) {
  SyntheticSpec s;
  s.kind = kind;
  s.lat_min = 40;
  s.lat_max = 50;
  s.lon_min = -10;
  s.lon_max = 10;
  s.levels_hPa = {850, 500, 300, 200};
  return s;
}

double isa_T_of_h(double h) { return generic::atmosphere(h, generic::atmosphere_params(Environment{})).T; }
double isa_lnp_of_h(double h) { return std::log(generic::atmosphere(h, generic::atmosphere_params(Environment{})).p); }

const double t0 = utc_seconds(2026, 12, 16);

}  // namespace

TEST_CASE("weather: a uniform field reads back exactly at and between grid points", "[weather]") {
  const fs::path dir = case_dir("uniform");
  SyntheticSpec s;  // the full default: 30 … 70°N, 20°W … 30°E, 10 levels, 2 times
  s.wind_from_deg = 250.0;
  s.wind_kt = 80.0;
  s.isa_dev_K = 7.5;
  badatp::test::write_test_file(dir / "uniform.grib2", "uniform", s);
  const LoadedWeather w = read_grib_weather(dir / "uniform.grib2");
  CHECK(w.messages_used == 60);
  CHECK(w.messages_skipped == 0);
  CHECK(w.notes.empty());
  REQUIRE(w.files == std::vector<std::string>{(dir / "uniform.grib2").string()});
  CHECK(w.field.levels_Pa().size() == 10);
  CHECK(w.field.times_s() == std::vector<double>{t0, t0 + 6 * 3600.0});
  CHECK(w.field.lat_min_deg() == 30.0);
  CHECK(w.field.lat_max_deg() == 70.0);
  CHECK(w.field.lon_min_deg() == -20.0);
  CHECK(w.field.lon_max_deg() == 30.0);
  CHECK_FALSE(w.field.global());
  const WindVector expected = WindVector::from(250.0, 80.0 * units::kt);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> lat(30, 70), lon(-20, 30), h(-500, 18000), t(t0, t0 + 6 * 3600.0);
  for (int k = 0; k < 500; ++k) {
    // Grid points (every 5th point on a level altitude at a field time) and points between them.
    const bool node = k % 5 == 0;
    const double la = node ? 30.0 + (k % 41) : lat(rng), lo = node ? -20.0 + (k % 51) : lon(rng);
    const double hh = node ? w.field.level_altitudes_m()[static_cast<std::size_t>(k % 10)] : h(rng);
    const double tt = node ? t0 + 6 * 3600.0 * (k % 2) : t(rng);
    const Weather x = w.field.at(la, lo, hh, tt);
    INFO(la << " " << lo << " " << hh << " " << tt);
    CHECK(x.inside);
    CHECK(x.wind.east_mps == Approx(expected.east_mps).margin(1e-12));
    CHECK(x.wind.north_mps == Approx(expected.north_mps).margin(1e-12));
    CHECK(x.dT_isa_K == Approx(7.5).margin(1e-12));
  }
  // Longitudes 0 … 360 in the lookup: the same point.
  const Weather a = w.field.at(45.0, -10.5, 9000.0, t0), b = w.field.at(45.0, 349.5, 9000.0, t0);
  CHECK(a.inside);
  CHECK(b.inside);
  CHECK(a.wind.east_mps == b.wind.east_mps);
}

TEST_CASE("weather: bilinear in latitude, linear in ln p and in time, held beyond the levels", "[weather]") {
  const fs::path dir = case_dir("linear");
  std::mt19937 rng(11);
  SECTION("linear in latitude: exact between rows") {
    const SyntheticSpec s = small_spec("lat-linear");
    badatp::test::write_test_file(dir / "lat.grib2", "lat-linear", s);
    const LoadedWeather w = read_grib_weather(dir / "lat.grib2");
    std::uniform_real_distribution<double> lat(40, 50), lon(-10, 10), h(0, 12000), t(t0, t0 + 6 * 3600.0);
    for (int k = 0; k < 300; ++k) {
      const double la = lat(rng);
      const Weather x = w.field.at(la, lon(rng), h(rng), t(rng));
      const auto e = badatp::test::synthetic_value(s, la, 0, 50000, t0);
      CHECK(x.inside);
      CHECK(x.wind.east_mps == Approx(e.u).margin(1e-12));
      CHECK(x.wind.north_mps == Approx(e.v).margin(1e-12));
      CHECK(x.dT_isa_K == Approx(e.dT).margin(1e-12));
    }
  }
  SECTION("linear in ln p: exact at intermediate pressure altitudes, held below and above the levels") {
    SyntheticSpec s = small_spec("logp-linear");
    s.levels_hPa = {1000, 850, 700, 500, 400, 300, 250, 200, 150, 100};
    s.shuffle = true;
    badatp::test::write_test_file(dir / "logp.grib2", "logp-linear", s);
    const LoadedWeather w = read_grib_weather(dir / "logp.grib2");
    const double h_lo = isa_pressure_altitude_m(100000.0), h_hi = isa_pressure_altitude_m(10000.0);
    std::uniform_real_distribution<double> h(h_lo, h_hi), lat(40, 50), lon(-10, 10);
    for (int k = 0; k < 300; ++k) {
      const double hh = h(rng);
      const Weather x = w.field.at(lat(rng), lon(rng), hh, t0 + 3600.0);
      const double xl = isa_lnp_of_h(hh) - std::log(50000.0);
      INFO("h = " << hh);
      CHECK(x.wind.east_mps == Approx(10.0 * xl + 20.0).margin(1e-12));
      CHECK(x.wind.north_mps == Approx(-5.0 * xl).margin(1e-12));
      CHECK(x.dT_isa_K == Approx(2.0 * xl + 1.0).margin(1e-12));
      // The temperature the PressureAltitude atmosphere then gives: T_ISA(h) + ΔT.
      CHECK(isa_T_of_h(hh) + x.dT_isa_K > 0.0);
    }
    for (double hh : {-1000.0, 0.0, h_lo}) {  // below 1000 hPa: the 1000 hPa level
      const Weather x = w.field.at(45, 0, hh, t0);
      const double xl = std::log(100000.0) - std::log(50000.0);
      CHECK(x.wind.east_mps == Approx(10.0 * xl + 20.0).margin(1e-12));
      CHECK(x.dT_isa_K == Approx(2.0 * xl + 1.0).margin(1e-12));
    }
    for (double hh : {h_hi, h_hi + 1.0, 25000.0}) {  // above 100 hPa: the 100 hPa level
      const Weather x = w.field.at(45, 0, hh, t0);
      const double xl = std::log(10000.0) - std::log(50000.0);
      CHECK(x.wind.east_mps == Approx(10.0 * xl + 20.0).margin(1e-12));
      CHECK(x.wind.north_mps == Approx(-5.0 * xl).margin(1e-12));
    }
  }
  SECTION("linear in time: exact at the midpoint and at the times") {
    const SyntheticSpec s = small_spec("two-times");
    badatp::test::write_test_file(dir / "time.grib2", "two-times", s);
    const LoadedWeather w = read_grib_weather(dir / "time.grib2");
    for (double f : {0.0, 0.25, 0.5, 1.0}) {
      const Weather x = w.field.at(43.3, 2.7, 7000.0, t0 + f * 6 * 3600.0);
      CHECK(x.inside);
      CHECK(x.wind.east_mps == Approx(10.0 + 20.0 * f).margin(1e-12));
      CHECK(x.wind.north_mps == Approx(-5.0 + 10.0 * f).margin(1e-12));
      CHECK(x.dT_isa_K == Approx(3.0 * f).margin(1e-12));
    }
    const Weather mid = w.field.at(45, 0, 5000, t0 + 3 * 3600.0);
    CHECK(mid.wind.east_mps == Approx(20.0).margin(1e-12));
    CHECK(mid.wind.north_mps == Approx(0.0).margin(1e-12));
    CHECK(mid.dT_isa_K == Approx(1.5).margin(1e-12));
  }
}

namespace {

/// A layout of the same content.
struct Layout {
  int edition = 2;
  bool lon_0_360 = true, north_to_south = true, lon_westward = false, shuffle = false, levels_reversed = false;
  bool split_by_time = false;
};

/// A pseudo-random value of node (variable, row from the south, column from the west, level, time).
double node_value(int var, int j, int i, int k, int it) {
  std::uint64_t x = static_cast<std::uint64_t>(((var * 131 + j) * 257 + i) * 31 + k) * 7 + static_cast<std::uint64_t>(it);
  x ^= x >> 33;
  x *= 0xff51afd7ed558ccdULL;
  x ^= x >> 33;
  x *= 0xc4ceb9fe1a85ec53ULL;
  x ^= x >> 33;
  const double r = static_cast<double>(x >> 11) / 9007199254740992.0;  // [0, 1)
  return var == 2 ? 200.0 + 60.0 * r : -40.0 + 80.0 * r;
}

/// The same content (lat 40 … 50, lon −10 … 10 at 1°, 4 levels, 2 times) written in a layout.
std::vector<fs::path> write_layout(const fs::path& dir, const std::string& name, const Layout& L) {
  const std::vector<double> levels{850, 500, 300, 200};
  std::vector<std::vector<GribMessage>> by_file(L.split_by_time ? 2 : 1);
  for (int it = 0; it < 2; ++it)
    for (int kk = 0; kk < 4; ++kk) {
      const int k = L.levels_reversed ? 3 - kk : kk;
      for (int var = 0; var < 3; ++var) {
        GribMessage m;
        m.short_name = var == 0 ? "u" : var == 1 ? "v" : "t";
        m.level_hPa = levels[static_cast<std::size_t>(k)];
        m.date_yyyymmdd = 20261216;
        m.time_hhmm = it == 0 ? 0 : 600;  // two analyses (step 0)
        m.edition = L.edition;
        m.lat_first = L.north_to_south ? 50 : 40;
        m.lat_last = L.north_to_south ? 40 : 50;
        const double west = L.lon_0_360 ? 350 : -10, east = 10;
        m.lon_westward = L.lon_westward;
        m.lon_first = L.lon_westward ? east : west;
        m.lon_last = L.lon_westward ? west : east;
        for (int j = 0; j < m.nj(); ++j)
          for (int i = 0; i < m.ni(); ++i) {
            const int js = L.north_to_south ? 10 - j : j, iw = L.lon_westward ? 20 - i : i;
            m.values.push_back(node_value(var, js, iw, k, it));
          }
        by_file[L.split_by_time ? static_cast<std::size_t>(it) : 0].push_back(std::move(m));
      }
    }
  std::vector<fs::path> files;
  std::mt19937 rng(3);
  for (std::size_t f = 0; f < by_file.size(); ++f) {
    if (L.shuffle) std::shuffle(by_file[f].begin(), by_file[f].end(), rng);
    files.push_back(dir / (name + "-" + std::to_string(f) + (L.edition == 1 ? ".grib1" : ".grib2")));
    badatp::test::write_grib(files.back(), by_file[f]);
  }
  return files;
}

}  // namespace

TEST_CASE("weather: a column located once reads as at() bit for bit at every altitude", "[weather]") {
  // GriddedWeather::Column keeps the planes of the last two levels read and the levels around the last
  // altitude (across locate()): reads in random order over the levels, beyond them, at a NaN altitude,
  // at points relocated in and out of the grid and the times, against a fresh at() each.
  GriddedWeather f({50.0, -0.5, 21, -10.0, 0.5, 41}, {85000, 70000, 50000, 30000, 20000}, {t0, t0 + 6 * 3600.0});
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> val(-30, 30);
  std::vector<double> u(21 * 41), v(u.size()), T(u.size());
  for (double t : f.times_s())
    for (double p : f.levels_Pa()) {
      for (std::size_t k = 0; k < u.size(); ++k) u[k] = val(rng), v[k] = val(rng), T[k] = 230.0 + val(rng);
      f.set(t, p, u.data(), v.data(), T.data());
    }
  const auto same = [](const Weather& a, const Weather& b) {
    return a.wind.east_mps == b.wind.east_mps && a.wind.north_mps == b.wind.north_mps && a.dT_isa_K == b.dT_isa_K &&
           a.inside == b.inside;
  };
  std::uniform_real_distribution<double> lat(38, 52), lon(-12, 12), h(-500, 14000), t(t0 - 3600.0, t0 + 7 * 3600.0);
  GriddedWeather::Column c;
  int differing = 0, outside = 0;
  for (int k = 0; k < 400; ++k) {
    const double la = lat(rng), lo = lon(rng), tt = t(rng);
    f.locate(c, la, lo, tt);
    for (int r = 0; r < 5; ++r) {
      // fresh altitudes, one altitude at every point (the levels kept across locate()), now and then NaN
      const double hh = r == 4 && k % 50 == 0 ? NAN : r == 2 ? 9000.0 : h(rng);
      const Weather a = f.at(c, hh), b = f.at(la, lo, hh, tt);
      outside += !b.inside;
      if (!same(a, b)) {
        ++differing;
        INFO("lat " << la << " lon " << lo << " h " << hh << " t " << tt - t0 << ": column u " << a.wind.east_mps
                    << " at() u " << b.wind.east_mps);
        CHECK(same(a, b));
      }
    }
  }
  CHECK(differing == 0);
  CHECK(outside > 100);  // the points outside the area, the times and the levels were read too
  CHECK(outside < 1500);
  // The same column located in another field (two levels, one time) at the altitude it kept: it
  // forgets the first field's levels.
  GriddedWeather g({50.0, -1.0, 11, -10.0, 1.0, 21}, {50000, 20000}, {t0});
  std::vector<double> ug(11 * 21, 5.0), vg(ug.size(), -3.0), Tg(ug.size(), 250.0);
  for (std::size_t k = 0; k < ug.size(); ++k) ug[k] += static_cast<double>(k % 7);
  g.set(t0, 50000, ug.data(), vg.data(), Tg.data());
  for (double& x : Tg) x = 215.0;
  g.set(t0, 20000, ug.data(), vg.data(), Tg.data());
  for (double hh : {9000.0, 9000.0, 11000.0, 2000.0}) {
    f.locate(c, 45.3, 1.7, t0 + 100.0);
    CHECK(same(f.at(c, hh), f.at(45.3, 1.7, hh, t0 + 100.0)));
    g.locate(c, 45.3, 1.7, t0 + 100.0);
    CHECK(same(g.at(c, hh), g.at(45.3, 1.7, hh, t0 + 100.0)));
  }
  GriddedWeather::Column fresh;
  CHECK_FALSE(f.at(fresh, 9000.0).inside);  // not located: outside
}

TEST_CASE("weather: the same content in every layout gives the same lookups bit for bit", "[weather]") {
  const fs::path dir = case_dir("layouts");
  const LoadedWeather base = read_grib_weather(write_layout(dir, "base", Layout{}));
  CHECK(base.messages_used == 24);
  std::vector<std::pair<std::string, Layout>> layouts;
  Layout l;
  l.shuffle = true;
  layouts.emplace_back("messages shuffled", l);
  l = Layout{};
  l.levels_reversed = true;
  layouts.emplace_back("levels reversed", l);
  l = Layout{};
  l.edition = 1;
  l.lon_0_360 = false;
  layouts.emplace_back("GRIB1, longitudes -180 … 180", l);
  l.lon_0_360 = true;
  layouts.emplace_back("GRIB1, longitudes 0 … 360", l);
  l = Layout{};
  l.north_to_south = false;
  layouts.emplace_back("south to north", l);
  l = Layout{};
  l.lon_westward = true;
  layouts.emplace_back("east to west", l);
  l = Layout{};
  l.split_by_time = true;
  l.shuffle = true;
  layouts.emplace_back("one file per time", l);
  l = Layout{};
  l.edition = 1;
  l.lon_0_360 = false;
  l.north_to_south = false;
  l.lon_westward = true;
  l.split_by_time = true;
  l.shuffle = true;
  layouts.emplace_back("all at once", l);
  for (std::size_t n = 0; n < layouts.size(); ++n) {
    const auto& [what, layout] = layouts[n];
    INFO(what);
    const std::vector<fs::path> files = write_layout(dir, "layout" + std::to_string(n), layout);
    const LoadedWeather w = read_grib_weather(files);
    CHECK(w.files.size() == files.size());
    CHECK(w.messages_used == 24);
    CHECK(w.field.levels_Pa() == base.field.levels_Pa());
    CHECK(w.field.times_s() == base.field.times_s());
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> lat(39, 51), lon(-12, 12), h(0, 13000), t(t0 - 600, t0 + 6 * 3600.0 + 600);
    int differ = 0, inside = 0;
    for (int k = 0; k < 2000; ++k) {
      const double la = lat(rng), lo = lon(rng), hh = h(rng), tt = t(rng);
      const Weather a = base.field.at(la, lo, hh, tt), b = w.field.at(la, lo, hh, tt);
      if (a.wind.east_mps != b.wind.east_mps || a.wind.north_mps != b.wind.north_mps || a.dT_isa_K != b.dT_isa_K ||
          a.inside != b.inside)
        ++differ;
      inside += a.inside;
    }
    CHECK(differ == 0);
    CHECK(inside > 500);
    // Grid nodes hold exactly the values written.
    const Weather node = w.field.at(43.0, -7.0, w.field.level_altitudes_m()[2], t0 + 6 * 3600.0);
    CHECK(node.wind.east_mps == Approx(node_value(0, 3, 3, 2, 1)).margin(1e-12));
    CHECK(node.wind.north_mps == Approx(node_value(1, 3, 3, 2, 1)).margin(1e-12));
  }
}

TEST_CASE("weather: a global grid interpolates across the 359 -> 0 seam", "[weather]") {
  const fs::path dir = case_dir("global");
  std::vector<GribMessage> msgs;
  for (int var = 0; var < 3; ++var) {
    GribMessage m;
    m.short_name = var == 0 ? "u" : var == 1 ? "v" : "t";
    m.level_hPa = 250;
    m.lat_first = 60;
    m.lat_last = 40;
    m.d_lat = 5;
    m.lon_first = 0;
    m.lon_last = 359;
    for (int j = 0; j < m.nj(); ++j)
      for (int i = 0; i < m.ni(); ++i) m.values.push_back(node_value(var, j, i, 0, 0));
    msgs.push_back(std::move(m));
  }
  REQUIRE(msgs.front().ni() == 360);
  badatp::test::write_grib(dir / "global.grib2", msgs);
  const LoadedWeather w = read_grib_weather(dir / "global.grib2");
  REQUIRE(w.field.global());
  // Row j = 2 is 50°N (rows from the north); columns 359 and 0.
  const double u359 = node_value(0, 2, 359, 0, 0), u0 = node_value(0, 2, 0, 0, 0);
  for (double lon : {359.25, -0.75, 719.25}) {
    const Weather x = w.field.at(50.0, lon, 10000.0, t0);
    INFO(lon);
    CHECK(x.inside);
    CHECK(x.wind.east_mps == Approx(0.75 * u359 + 0.25 * u0).margin(1e-12));
  }
  const Weather at0 = w.field.at(50.0, 0.0, 10000.0, t0 + 86400.0);  // one time: held at every time
  CHECK(at0.inside);
  CHECK(at0.wind.east_mps == Approx(u0).margin(1e-12));
}

TEST_CASE("weather: points outside the area or the time span are not inside", "[weather]") {
  const fs::path dir = case_dir("outside");
  badatp::test::write_test_file(dir / "u.grib2", "uniform", small_spec("uniform"));
  const LoadedWeather w = read_grib_weather(dir / "u.grib2");
  const double e = WindVector::from(270.0, 50.0 * units::kt).east_mps;
  CHECK(w.field.at(45, 0, 9000, t0 + 3600).inside);
  for (const auto& [la, lo, tt] : std::vector<std::tuple<double, double, double>>{
           {55, 0, t0}, {35, 0, t0}, {45, 15, t0}, {45, -15, t0}, {45, 190, t0}, {45, 0, t0 - 1}, {45, 0, t0 + 6 * 3600.0 + 1}}) {
    const Weather x = w.field.at(la, lo, 9000, tt);
    INFO(la << " " << lo << " " << tt);
    CHECK_FALSE(x.inside);
    CHECK(x.wind.east_mps == Approx(e).margin(1e-12));  // the nearest point's values
  }
}

TEST_CASE("weather: broken files give a LoadError naming the file, the message and the fault", "[weather]") {
  const fs::path dir = case_dir("broken");
  SyntheticSpec s = small_spec("uniform");
  const auto error_text = [&](const std::string& kind) {
    const fs::path f = dir / (kind + ".grib2");
    badatp::test::write_test_file(f, kind, s);
    const std::string what = error_of({f}).what();
    CHECK(what.rfind(f.string() + ": ", 0) == 0);  // starts with the file
    return what;
  };
  SECTION("missing-t") {
    const std::string e = error_text("missing-t");
    CHECK_THAT(e, Catch::Contains("no temperature 't' on pressure levels"));
  }
  SECTION("reduced-gg") {
    const std::string e = error_text("reduced-gg");
    CHECK_THAT(e, Catch::Contains("message 3: grid 'reduced_gg' is not a regular latitude/longitude grid"));
  }
  SECTION("truncated") {
    const std::string e = error_text("truncated");  // 3 levels × 3 variables × 2 times
    CHECK_THAT(e, Catch::Contains("message 18: truncated"));
  }
  SECTION("bitmap") {
    const std::string e = error_text("bitmap");
    CHECK_THAT(e, Catch::Contains("message 18: t at 250 hPa at 2026-12-16T06:00Z: 2 missing values"));
  }
  SECTION("not-grib") {
    const std::string e = error_text("not-grib");
    CHECK_THAT(e, Catch::Contains("not a GRIB file"));
  }
  SECTION("mixed-grid") {
    const std::string e = error_text("mixed-grid");
    CHECK_THAT(e, Catch::Contains("message 3: t at 850 hPa at 2026-12-16T00:00Z: grid 22×11 points"));
    CHECK_THAT(e, Catch::Contains("differs from that of the first u/v/t message"));
  }
  SECTION("an empty file, a missing file, a directory") {
    { std::ofstream(dir / "empty.grib2"); }
    CHECK_THAT(error_of({dir / "empty.grib2"}).what(), Catch::Contains("empty.grib2: not a GRIB file"));
    CHECK_THAT(error_of({dir / "nope.grib2"}).what(), Catch::Contains("nope.grib2: cannot open"));
    CHECK_THAT(error_of({dir}).what(), Catch::Contains("is a directory"));
    CHECK_THROWS_AS(read_grib_weather(std::vector<fs::path>{}), LoadError);
  }
  SECTION("the same variable, level and time twice (across two files)") {
    std::vector<GribMessage> m = badatp::test::synthetic_messages(s);
    badatp::test::write_grib(dir / "a.grib2", m);
    badatp::test::write_grib(dir / "b.grib2", {m[4]});
    const std::string e = error_of({dir / "a.grib2", dir / "b.grib2"}).what();
    CHECK_THAT(e, Catch::Contains("b.grib2: message 1: v at 500 hPa at 2026-12-16T00:00Z is given twice (first in"));
    CHECK_THAT(e, Catch::Contains("a.grib2 message 5"));
  }
  SECTION("columns first (jPointsAreConsecutive)") {
    std::vector<GribMessage> m = badatp::test::synthetic_messages(s);
    m[1].j_consecutive = true;
    badatp::test::write_grib(dir / "j.grib2", m);
    CHECK_THAT(error_of({dir / "j.grib2"}).what(), Catch::Contains("message 2: unsupported scanning: columns first"));
  }
  SECTION("non-finite values and temperatures that are not positive") {
    std::vector<GribMessage> m = badatp::test::synthetic_messages(s);
    m[0].values[5] = INFINITY;
    badatp::test::write_grib(dir / "inf.grib2", m);
    CHECK_THAT(error_of({dir / "inf.grib2"}).what(), Catch::Contains("message 1: u at 850 hPa at 2026-12-16T00:00Z: value 6 is not finite"));
    m = badatp::test::synthetic_messages(s);
    m[2].values[0] = -5.0;
    badatp::test::write_grib(dir / "neg.grib2", m);
    CHECK_THAT(error_of({dir / "neg.grib2"}).what(), Catch::Contains("message 3: t at 850 hPa at 2026-12-16T00:00Z: value 1 is -5 K"));
  }
  SECTION("a file that cannot be read among good ones: that file is named") {
    SyntheticSpec later = s;  // other times than the truncated file's
    later.t0_s += 12 * 3600.0;
    badatp::test::write_test_file(dir / "good.grib2", "uniform", later);
    badatp::test::write_test_file(dir / "bad.grib2", "truncated", s);
    const std::string e = error_of({dir / "good.grib2", dir / "bad.grib2"}).what();
    INFO(e);
    CHECK(e.rfind((dir / "bad.grib2").string() + ": message 18: truncated", 0) == 0);
  }
}

TEST_CASE("weather: incomplete levels are dropped with a note, and no complete level is an error", "[weather]") {
  const fs::path dir = case_dir("incomplete");
  SyntheticSpec s = small_spec("uniform");
  s.levels_hPa = {850, 500, 250};
  std::vector<GribMessage> m = badatp::test::synthetic_messages(s);  // time-major, then level, then u, v, t
  // t at 850 hPa at the second time (message 3·3 + 3 = 12th) left out.
  std::vector<GribMessage> some = m;
  some.erase(some.begin() + 11);
  badatp::test::write_grib(dir / "drop.grib2", some);
  const LoadedWeather w = read_grib_weather(dir / "drop.grib2");
  CHECK(w.field.levels_Pa() == std::vector<double>{50000.0, 25000.0});
  CHECK(w.messages_used == 12);
  CHECK(w.messages_skipped == 5);
  REQUIRE(w.notes.size() == 1);
  CHECK(w.notes[0] == "level 850 hPa dropped: no t at 2026-12-16T06:00Z");
  // Every level lacks something: an error.
  some = m;
  some.erase(some.begin() + 17);  // t 250 hPa, second time
  some.erase(some.begin() + 13);  // v 500 hPa, second time
  some.erase(some.begin() + 0);   // u 850 hPa, first time
  badatp::test::write_grib(dir / "none.grib2", some);
  const std::string e = error_of({dir / "none.grib2"}).what();
  CHECK_THAT(e, Catch::Contains("no pressure level has u, v and t at every time"));
  CHECK_THAT(e, Catch::Contains("level 850 hPa dropped: no u at 2026-12-16T00:00Z"));
}

TEST_CASE("weather: gh and other messages are skipped with notes, isobaricInPa levels are read", "[weather]") {
  const fs::path dir = case_dir("skipped");
  SyntheticSpec s = small_spec("uniform");
  s.with_gh = true;
  std::vector<GribMessage> m = badatp::test::synthetic_messages(s);
  REQUIRE(m.size() == 32);
  GribMessage r = m[0], u10 = m[0];
  r.short_name = "r";
  u10.type_of_level = "surface";
  m.push_back(r);
  m.push_back(u10);
  badatp::test::write_grib(dir / "gh.grib2", m);
  const LoadedWeather w = read_grib_weather(dir / "gh.grib2");
  CHECK(w.messages_used == 24);
  CHECK(w.messages_skipped == 10);
  REQUIRE(w.notes.size() == 2);
  CHECK_THAT(w.notes[0], Catch::StartsWith("gh (geopotential height) ignored: 8 messages"));
  CHECK_THAT(w.notes[1], Catch::Contains("2 other messages skipped"));
  CHECK_THAT(w.notes[1], Catch::Contains("r ×1"));
  CHECK_THAT(w.notes[1], Catch::Contains("u on surface ×1"));
  CHECK(w.field.levels_Pa().size() == 4);

  // A level below 1 hPa (isobaricInPa, level in Pa) at both times.
  std::vector<GribMessage> pa = badatp::test::synthetic_messages(small_spec("uniform"));
  for (int it = 0; it < 2; ++it)
    for (int var = 0; var < 3; ++var) {
      GribMessage x = pa[static_cast<std::size_t>(it * 12 + var)];
      x.type_of_level = "isobaricInPa";
      x.level_hPa = 0.7;  // 70 Pa
      pa.push_back(x);
    }
  badatp::test::write_grib(dir / "pa.grib2", pa);
  const LoadedWeather wp = read_grib_weather(dir / "pa.grib2");
  CHECK(wp.field.levels_Pa() == std::vector<double>{85000.0, 50000.0, 30000.0, 20000.0, 70.0});
}

TEST_CASE("weather: a simple-packed GRIB2 file (a realistic one) reads to its packing precision", "[weather]") {
  const fs::path dir = case_dir("simple");
  SyntheticSpec s = small_spec("jetstream");
  s.levels_hPa = {500, 300, 250, 200};
  s.ieee = false;
  badatp::test::write_test_file(dir / "jet.grib2", "jetstream", s);
  const LoadedWeather w = read_grib_weather(dir / "jet.grib2");
  const double h = isa_pressure_altitude_m(25000.0);
  const Weather x = w.field.at(50.0, 0.0, h, t0);
  CHECK(x.wind.east_mps == Approx(150.0 * units::kt).margin(0.01));
  CHECK(x.wind.north_mps == Approx(0.0).margin(0.01));
  CHECK(x.dT_isa_K == Approx(0.0).margin(0.01));
}
