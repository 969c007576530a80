// libFuzzer harness: the flight-plan JSON reader (parse_flight_plan), then the route's geometry of
// what it accepted (Route: geodesic legs, turns, holdings; GeographicLib), with every error a
// LoadError (reader) or a FlightPlanError (geometry) and every accepted route finite and contiguous.
#include "badatp/loader/flight_plan_reader.hpp"
#include "badatp/lateral/route.hpp"
#include "harness.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return badatp_fuzz::run("flight_plan", [&] {
    const badatp::LoadedFlightPlan f = badatp::parse_flight_plan(badatp_fuzz::as_text(data, size), "fuzz.json");
    const badatp::FlightPlan& p = f.plan;
    badatp_fuzz::require(std::isfinite(p.departure.lat_deg) && std::isfinite(p.destination.lon_deg), "flight_plan",
                         "accepted plan with a non-finite field position");
    for (const auto& [pointer, at] : f.positions)
      badatp_fuzz::require(at.line >= 1 && at.column >= 1, "flight_plan", "position of " + pointer + " is not 1-based");
    std::vector<badatp::TurnPlan> turns(p.route.size());
    for (std::size_t i = 0; i < turns.size(); ++i) turns[i] = {230.0, badatp::units::fl_to_m(200), false, 200.0};
    try {
      const badatp::Route r(p, badatp::Globals{}, turns);
      double end = 0.0;
      for (std::size_t i = 0; i < r.segments().size(); ++i) {
        const badatp::PathSegment& g = r.segments()[i];
        badatp_fuzz::require(g.s0_m == end && g.s1_m > g.s0_m && std::isfinite(g.s1_m), "flight_plan",
                             "route segments not contiguous, empty or infinite");
        const badatp::PathPoint q = r.position(static_cast<int>(i), g.s0_m);
        badatp_fuzz::require(std::isfinite(q.lat_deg) && std::isfinite(q.lon_deg) && std::isfinite(q.track_deg),
                             "flight_plan", "route position not finite");
        end = g.s1_m;
      }
    } catch (const badatp::FlightPlanError& e) {
      badatp_fuzz::require(*e.what() != '\0', "flight_plan", "FlightPlanError with an empty message");
    }
  });
}
