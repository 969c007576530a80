// Bad input at the API edges: the domain behaviour of the public core and loader functions, as
// documented in their headers, pinned down by tests, so that NaN, infinite or out-of-range input
// fails loudly (an exception with the reason) instead of producing a plausible-looking number.
//
//   predict(): dt ≤ 0/NaN/inf, distance ≤ 0/NaN/inf, take-off mass outside [m_min, m_max] or NaN,
//              NaN altitudes → std::invalid_argument; take-off mass < 0 → m_ref (documented default);
//              infeasible flights → PredictionError with the reason.
//   step():    dt ≤ 0/NaN/inf → std::invalid_argument; a landed state does not move.
//   atmosphere/point_performance: NaN altitude in → NaN out (no exception, noexcept).
//   buffet_onset_mach: NaN without buffet data or above the buffet ceiling; min_speed → +inf there.
//   Loader: missing directory/file, empty text, empty or unknown code → badatp::LoadError.
//   format_e10_5: every finite double fits 10 columns and reads back.
#include <catch2/catch.hpp>

#include <cfloat>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <limits>
#include <random>
#include <stdexcept>

#include "badatp/badatp.hpp"
#include "badatp/loader.hpp"
#include "support/demo.hpp"
#include "badatp/loader/table_writer.hpp"

using namespace badatp;
using badatp::test::a306;
using badatp::test::data_db;

namespace {
const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

Intent flight(double nm = 300, int fl = 250) {
  Intent in;
  in.distance_m = nm * units::nm;
  in.cruise_h_m = units::fl_to_m(fl);
  return in;
}
}  // namespace

TEST_CASE("predict rejects bad arguments with std::invalid_argument", "[api][edges]") {
  const auto& ac = a306();
  const Globals& gl = data_db().globals();
  for (double dt : {0.0, -1.0, kNaN, kInf}) CHECK_THROWS_AS(predict(ac, gl, flight(), {}, dt), std::invalid_argument);
  for (double d : {0.0, -1.0, kNaN, kInf}) {
    Intent in = flight();
    in.distance_m = d;
    CHECK_THROWS_AS(predict(ac, gl, in), std::invalid_argument);
  }
  for (double m : {ac.opf.m_max_t * 1000 * 1.01, ac.opf.m_min_t * 1000 * 0.99, 1.0, kInf, kNaN}) {
    Intent in = flight();
    in.takeoff_mass_kg = m;
    CHECK_THROWS_AS(predict(ac, gl, in), std::invalid_argument);
  }
  {
    Intent in = flight();
    in.cruise_h_m = kNaN;
    CHECK_THROWS_AS(predict(ac, gl, in), std::invalid_argument);
    FlightEnvironment env;
    env.h_departure_m = kNaN;
    CHECK_THROWS_AS(predict(ac, gl, flight(), env), std::invalid_argument);
    env = {};
    env.h_destination_m = kNaN;
    CHECK_THROWS_AS(predict(ac, gl, flight(), env), std::invalid_argument);
  }
}

TEST_CASE("predict: negative mass means m_ref; infeasible flights give PredictionError", "[api][edges]") {
  const auto& ac = a306();
  const Globals& gl = data_db().globals();
  Intent in = flight();
  in.takeoff_mass_kg = -5;  // documented: < 0 → m_ref
  const Prediction p = predict(ac, gl, in);
  CHECK(p.samples.front().mass_kg == ac.opf.m_ref_t * units::tonne);
  CHECK(p.samples.back().phase == Phase::Landed);
  // Too short for the climb and the descent: with ShortDistance::Throw the error (the default flies a
  // lower level, test_short_leg.cpp), and too short for any level even by default.
  Intent strict = flight(20, 350);
  strict.short_distance = ShortDistance::Throw;
  for (const Intent& q : {strict, flight(2, 350)}) {
    try {
      (void)predict(ac, gl, q);
      FAIL("expected PredictionError");
    } catch (const PredictionError& e) {
      CHECK(std::string(e.what()).find("distance too short") != std::string::npos);
    }
  }
  // Far more fuel than the aircraft carries at 1.05 m_min.
  in = flight(3000, 100);
  in.takeoff_mass_kg = 1.05 * ac.opf.m_min_t * units::tonne;
  try {
    (void)predict(ac, gl, in);
    FAIL("expected PredictionError");
  } catch (const PredictionError& e) {
    CHECK(std::string(e.what()).find("fuel exhausted") != std::string::npos);
  }
}

TEST_CASE("step rejects dt <= 0, NaN and inf; a landed state does not move", "[api][edges]") {
  const auto& ac = a306();
  const Globals& gl = data_db().globals();
  const Intent in = flight();
  State s;
  s.mass_kg = ac.opf.m_ref_t * units::tonne;
  s.vtas = 80;
  s.tod_m = HUGE_VAL;
  for (double dt : {0.0, -1.0, kNaN, kInf, -kInf}) CHECK_THROWS_AS(step(ac, gl, s, in, {}, dt), std::invalid_argument);
  State landed = s;
  landed.phase = Phase::Landed;
  const State before = landed;
  step(ac, gl, landed, in, {}, 10.0);
  CHECK(landed.t_s == before.t_s);
  CHECK(landed.dist_m == before.dist_m);
  CHECK(landed.h_m == before.h_m);
}

TEST_CASE("NaN altitude in the core gives NaN out, no exception", "[api][edges]") {
  const auto& ac = a306();
  const Globals& gl = data_db().globals();
  const Air air = atmosphere(kNaN, {});
  CHECK(std::isnan(air.p));
  CHECK(std::isnan(air.rho));
  CHECK(std::isnan(air.T));  // (a NaN once took the tropopause branch and gave T = 216.65 K)
  CHECK(std::isnan(air.a));
  const PointPerformance p = point_performance(ac, gl, Phase::Cruise, kNaN, ac.opf.m_ref_t * units::tonne);
  CHECK(std::isnan(p.vtas));
  // Altitude of a pressure: finite for p > 0 (documented domain), and the inverse of atmosphere().
  CHECK(altitude_at_pressure(atmosphere(5000.0, {}).p, {}) == Approx(5000.0).epsilon(1e-12));
}

TEST_CASE("buffet onset: NaN without data or above the ceiling, min_speed +inf there", "[api][edges]") {
  AircraftModel ac = a306();
  const Globals& gl = data_db().globals();
  const double m = ac.opf.m_max_t * units::tonne;
  CHECK(std::isfinite(buffet_onset_mach(ac.opf, m, atmosphere(units::ft_to_m(30000), {}).p)));
  CHECK(std::isnan(buffet_onset_mach(ac.opf, m, 100.0)));  // 100 Pa: far above any buffet ceiling
  CHECK(std::isinf(min_speed(ac.opf, gl, Configuration::CR, m, units::ft_to_m(60000), {})));
  ac.opf.c_lbo = 0;
  CHECK(std::isnan(buffet_onset_mach(ac.opf, m, 30000.0)));
  CHECK(min_speed(ac.opf, gl, Configuration::CR, m, units::ft_to_m(30000), {}) ==
        min_speed_stall(ac.opf, gl, Configuration::CR, m));
}

TEST_CASE("loader: bad paths, empty text and unknown codes are LoadError", "[api][edges]") {
  CHECK_THROWS_AS(Database::open("/nonexistent/badatp"), LoadError);
  CHECK_THROWS_AS(Database::open(std::filesystem::path(BADATP_DATA_DIR) / "A306__.OPF"), LoadError);
  CHECK_THROWS_AS(read_file(BADATP_DATA_DIR), LoadError);
  CHECK_THROWS_AS(read_file("/nonexistent/badatp/A306__.OPF"), LoadError);
  CHECK_THROWS_AS(parse_opf("", "x.OPF"), LoadError);
  CHECK_THROWS_AS(parse_apf("\n\n", "x.APF"), LoadError);
  CHECK_THROWS_AS(parse_gpf("", "BADA.GPF"), LoadError);
  CHECK_THROWS_AS(parse_ptf("", "x.PTF"), LoadError);
  CHECK_THROWS_AS(parse_ptd("", "x.PTD"), LoadError);
  CHECK_THROWS_AS(parse_synonym_new("", "SYNONYM.NEW"), LoadError);
  CHECK_THROWS_AS(data_db().resolve(""), LoadError);
  CHECK_THROWS_AS(data_db().resolve("   "), LoadError);
  try {
    (void)data_db().resolve("A30B");
    FAIL("expected LoadError");
  } catch (const LoadError& e) {
    CHECK_FALSE(e.suggestions().empty());
  }
}

TEST_CASE("format_e10_5 fits 10 columns for every finite double and reads back", "[api][edges][writer]") {
  for (double v : {1.0, -1.0, 0.5e-5, 1e99, 9.99996e98, 1e100, -1e100, 1e200, -1e-200, 1e-320, DBL_MAX, -DBL_MAX, DBL_MIN}) {
    const std::string s = format_e10_5(v);
    INFO(v << " -> " << s);
    CHECK(s.size() <= 10);
    const double back = std::strtod(s.c_str(), nullptr);
    CHECK(std::isfinite(back));
    if (v != 0) CHECK(back == Approx(v).epsilon(v == DBL_MAX || v == -DBL_MAX ? 5e-3 : 1e-4));
  }
  CHECK(format_e10_5(0.0) == ".00000E+00");
  CHECK(format_e10_5(kNaN) == ".00000E+00");
}

TEST_CASE("table_field_that_is_not_finite_prints_asterisks", "[api][writer]") {
  // A field the writer cannot print (NaN, infinite, beyond 18 digits) fills its width with '*' as a
  // Fortran edit descriptor does, rather than printing the digits of an undefined conversion.
  // Fails when: a NaN or an overflowing value reaches the text as digits or as "nan".
  PerformanceTable t = performance_table(test::a306(), Globals{});
  t.rows[0].climb[0].thrust_N = std::numeric_limits<double>::quiet_NaN();
  t.rows[0].climb[0].drag_N = 1e300;
  for (auto& r : t.rows)
    if (r.has_cruise) r.cruise[0].fuel_kgps = -std::numeric_limits<double>::infinity();
  const std::string ptd = format_ptd(test::a306(), t);
  const std::string ptf = format_ptf(test::a306(), t, TableHeader{"Dec 24 2026"});
  CHECK(ptd.find(" ********* ********* ") != std::string::npos);  // I9 thrust, I9 drag
  CHECK(ptf.find("*****") != std::string::npos);                   // F5.1 cruise fuel
  CHECK(ptd.find("nan") == std::string::npos);
  CHECK(ptf.find("inf") == std::string::npos);
}

TEST_CASE("round_for_print equals its definition with log10 (snap to 12 digits, half away from zero)", "[api][writer]") {
  // The writer finds the decimal exponent by comparing with exact powers of ten; the definition uses
  // floor(log10). They may disagree only within an ulp or so of a power of ten, where snapping to 12
  // or 13 significant digits gives the same power of ten. Check both on random values and on the
  // neighbours of every power of ten and of decimal ties.
  auto reference = [](double x, int d) {
    if (!std::isfinite(x)) return x;
    const double y = x * std::pow(10.0, d), ay = std::fabs(y);
    if (ay == 0.0) return 0.0;
    const int k = 11 - static_cast<int>(std::floor(std::log10(ay)));
    const double snapped = k >= 0 ? std::nearbyint(ay * std::pow(10.0, k)) / std::pow(10.0, k)
                                   : std::nearbyint(ay / std::pow(10.0, -k)) * std::pow(10.0, -k);
    return std::copysign(std::floor(snapped + 0.5), y) / std::pow(10.0, d);
  };
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> exponent(-6.0, 9.0);
  long n = 0, differ = 0;
  auto check = [&](double x, int d) {
    ++n;
    if (round_for_print(x, d) != reference(x, d)) {
      if (++differ <= 5) UNSCOPED_INFO("x = " << std::setprecision(17) << x << ", decimals " << d);
    }
  };
  for (int i = 0; i < 1000000; ++i) check(std::pow(10.0, exponent(rng)) * ((rng() & 1) ? 1.0 : -1.0), static_cast<int>(rng() % 7));
  for (int e = -6; e <= 15; ++e)
    for (int d = 0; d < 7; ++d) {
      double up = std::pow(10.0, e), down = up;
      for (int j = 0; j < 64; ++j, up = std::nextafter(up, HUGE_VAL), down = std::nextafter(down, 0.0)) {
        check(up / std::pow(10.0, d), d);
        check(down / std::pow(10.0, d), d);
        check((std::round(up * 1e3) + 0.5) / 1e3, d);
      }
    }
  // The writer skips the snap where the fraction of |y| is more than 1e-10·|y| from 0.5 (the snap
  // moves |y| by at most 5e-12·|y|). Values on both sides of that edge and of the 5e-12 band, over
  // the magnitudes a table prints (Fails when: the fast path's margin is too narrow).
  std::uniform_real_distribution<double> magnitude(-1.0, 10.5), factor(0.05, 2.0);
  for (int i = 0; i < 200000; ++i) {
    const double ay = std::pow(10.0, magnitude(rng)), whole = std::floor(ay);
    for (double c : {factor(rng), 0.05, 0.5, 0.9, 1.0, 1.1}) {
      for (double band : {1e-10, 1e-11, 5e-12}) {
        const double d_tie = c * band * ay;
        const int d = static_cast<int>(rng() % 4);
        check((whole + 0.5 + d_tie) / std::pow(10.0, d), d);
        check(-(whole + 0.5 - d_tie) / std::pow(10.0, d), d);
      }
    }
  }
  INFO(differ << " of " << n << " values differ");
  CHECK(differ == 0);
}
