// A leg too short for its cruise level (issue 22, item 2): predict() from the departure field flies the
// highest whole flight level whose climb and immediate descent land at the destination
// (detail/level_fit.hpp, ShortDistance::Adapt of Intent), flagged on every sample, in
// Prediction::level_lowered/requested_cruise_h_m and the note; ShortDistance::Throw keeps the
// DistanceTooShortError; a leg too short for any level still throws it. Over a distance and on a plan.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "badatp/badatp.hpp"
#include "badatp/lateral/route_prediction.hpp"
#include "badatp/loader.hpp"
#include "support/demo.hpp"

using namespace badatp;

namespace {

struct Demo {
  Database db = Database::open(test::demo_dir());
  AircraftModel j2m = db.load("J2M___");
};
const Demo& demo() {
  static const Demo d;
  return d;
}

Intent leg(double nm, double fl, ShortDistance how = ShortDistance::Adapt) {
  Intent in;
  in.distance_m = nm * units::nm;
  in.cruise_h_m = fl > 0 ? units::fl_to_m(fl) : -1.0;
  in.short_distance = how;
  return in;
}

/// The landing miss [m] of the climb to `fl` and the descent from its top of climb at once.
double immediate_miss(const Intent& in, int fl) {
  const Demo& d = demo();
  Intent at = in;
  at.cruise_h_m = units::fl_to_m(fl);
  const FlightEnvironment env{};  // (the Flight refers to it: it must outlive the flight)
  detail::Flight f(d.j2m, d.db.globals(), at, env);
  return detail::immediate_descent(f.c, detail::initial_state_of(f), at.cruise_h_m, 1.0).miss_m;
}

int fl_of(double h_m) { return static_cast<int>(std::lround(units::m_to_ft(h_m) / 100.0)); }

/// A plan from (50 N, 8 E) due east over `nm` NM with one waypoint half way, at `fl`.
FlightPlan short_plan(double nm, double fl) {
  FlightPlan p;
  p.aircraft = "J2M";
  p.cruise_h_m = units::fl_to_m(fl);
  p.departure = Airfield{"DEP", 50.0, 8.0, 0.0};
  const double dlon = nm * units::nm / (6371000.0 * std::cos(50.0 * units::deg)) / units::deg;
  p.route.push_back(Waypoint{});
  p.route.back().name = "MID";
  p.route.back().lat_deg = 50.0;
  p.route.back().lon_deg = 8.0 + dlon / 2;
  p.destination = Airfield{"ARR", 50.0, 8.0 + dlon, 0.0};
  return p;
}

}  // namespace

// Fails when: a 60 NM J2M leg at FL350 throws again, lands off the destination, loses the flag on a
// sample, the fields or the note, or flies a level that is not the highest that fits.
TEST_CASE("a 60 NM J2M leg at FL350 is flown at the highest flight level that fits", "[short_leg]") {
  const Demo& d = demo();
  const Intent in = leg(60, 350);
  const Prediction p = predict(d.j2m, d.db.globals(), in);
  REQUIRE(p.samples.back().phase == Phase::Landed);
  CHECK(std::fabs(p.landing_error_m) <= 0.1 * units::nm);
  CHECK(p.level_lowered);
  CHECK(p.requested_cruise_h_m == in.cruise_h_m);
  const int fl = fl_of(p.cruise_h_m);
  CHECK(p.cruise_h_m == Approx(units::fl_to_m(fl)).margin(1.0));
  CHECK(fl < 350);
  CHECK(fl > 50);
  for (const Sample& x : p.samples) REQUIRE((x.flags & kFlagLevelLoweredForDistance) != 0);
  CHECK_THAT(p.note, Catch::StartsWith("cruise level lowered from FL350 to FL" + std::to_string(fl) +
                                       ": the leg of 60 NM is too short for the climb to FL350 and the descent (") &&
                         Catch::Contains(" NM needed)"));
  // The highest: the level flown fits, the next one up does not (its immediate descent lands beyond).
  CHECK(immediate_miss(in, fl) <= detail::kLandingTol);
  CHECK(immediate_miss(in, fl + 1) > detail::kLandingTol);
  // The same profile as asking for that level (no samples of the search leak into it).
  const Prediction asked = predict(d.j2m, d.db.globals(), leg(60, fl, ShortDistance::Throw));
  CHECK_FALSE(asked.level_lowered);
  CHECK(std::isnan(asked.requested_cruise_h_m));
  REQUIRE(asked.samples.size() == p.samples.size());
  CHECK(asked.samples.back().t_s == p.samples.back().t_s);
  CHECK(asked.samples.back().fuel_kg == p.samples.back().fuel_kg);
  CHECK((asked.samples.front().flags & kFlagLevelLoweredForDistance) == 0);
  // The next level up, asked for with Throw, is refused.
  CHECK_THROWS_AS(predict(d.j2m, d.db.globals(), leg(60, fl + 1, ShortDistance::Throw)), DistanceTooShortError);
}

// Fails when: ShortDistance::Throw no longer gives today's DistanceTooShortError and message.
TEST_CASE("ShortDistance::Throw restores the DistanceTooShortError of a short leg", "[short_leg]") {
  const Demo& d = demo();
  try {
    (void)predict(d.j2m, d.db.globals(), leg(60, 350, ShortDistance::Throw));
    FAIL("expected DistanceTooShortError");
  } catch (const DistanceTooShortError& e) {
    CHECK_THAT(std::string(e.what()), Catch::Matches("distance too short: the climb to FL350 and the descent need [0-9]+ "
                                                     "NM, more than the 60 NM given"));
  }
}

// Fails when: a leg too short for the lowest level is flown, or its error stops naming the need and the distance.
TEST_CASE("a leg too short for any flight level still throws DistanceTooShortError", "[short_leg]") {
  const Demo& d = demo();
  try {
    (void)predict(d.j2m, d.db.globals(), leg(3, 350));
    FAIL("expected DistanceTooShortError");
  } catch (const DistanceTooShortError& e) {
    CHECK_THAT(std::string(e.what()),
               Catch::StartsWith("distance too short: the climb to FL10 and the descent need ") &&
                   Catch::Contains("NM, more than the 3 NM given") && Catch::Contains("no cruise level from FL10 to FL350 fits"));
  }
}

// Fails when: a flight without a requested level (the highest reachable) is refused or not flagged.
TEST_CASE("a short leg without a requested level flies below the highest reachable", "[short_leg]") {
  const Demo& d = demo();
  const Prediction p = predict(d.j2m, d.db.globals(), leg(60, -1));
  CHECK(p.level_lowered);
  CHECK(std::fabs(p.landing_error_m) <= 0.1 * units::nm);
  CHECK(p.requested_cruise_h_m > p.cruise_h_m);
  CHECK_THAT(p.note, Catch::StartsWith("cruise level lowered from the highest reachable, FL"));
}

// Fails when: a leg that fits at its level is flagged or changed by the option.
TEST_CASE("a leg long enough for its level is flown at it, unflagged", "[short_leg]") {
  const Demo& d = demo();
  const Prediction a = predict(d.j2m, d.db.globals(), leg(400, 350));
  const Prediction b = predict(d.j2m, d.db.globals(), leg(400, 350, ShortDistance::Throw));
  CHECK_FALSE(a.level_lowered);
  CHECK(a.note.find("lowered") == std::string::npos);
  CHECK(a.samples.size() == b.samples.size());
  CHECK(a.samples.back().fuel_kg == b.samples.back().fuel_kg);
  for (const Sample& x : a.samples) REQUIRE((x.flags & kFlagLevelLoweredForDistance) == 0);
}

// Fails when: a short plan throws again (or Throw stops throwing), lands off, or loses the flag or the note.
TEST_CASE("a short flight plan is flown at a lower level too", "[short_leg][route]") {
  const Demo& d = demo();
  const FlightPlan plan = short_plan(60, 350);
  Intent strict;
  strict.short_distance = ShortDistance::Throw;
  CHECK_THROWS_AS(predict(d.j2m, d.db.globals(), plan, strict), DistanceTooShortError);
  const Prediction p = predict(d.j2m, d.db.globals(), plan);
  REQUIRE(p.samples.back().phase == Phase::Landed);
  CHECK(std::fabs(p.landing_error_m) <= 0.1 * units::nm);
  CHECK(p.level_lowered);
  CHECK(p.requested_cruise_h_m == plan.cruise_h_m);
  const int fl = fl_of(p.cruise_h_m);
  CHECK(fl < 350);
  for (const Sample& x : p.samples) REQUIRE((x.flags & kFlagLevelLoweredForDistance) != 0);
  CHECK_THAT(p.note, Catch::StartsWith("cruise level lowered from FL350 to FL" + std::to_string(fl)));
  // The highest: the plan at the next level up is refused.
  FlightPlan up = plan;
  up.cruise_h_m = units::fl_to_m(fl + 1);
  CHECK_THROWS_AS(predict(d.j2m, d.db.globals(), up, strict), DistanceTooShortError);
}
