// badatp consumer smoke test of badatp::arrays: a fleet of two A306 flights stepped to landing, and
// the same flights with step(): the states agree exactly (the exact numeric policy).
// Usage: badatp_consumer_fleet [DATA_DIR]   (DATA_DIR holds A306__.OPF and A306__.APF)
#include <badatp/arrays.hpp>
#include <badatp/loader.hpp>

#include <cstdio>
#include <string>

int main(int argc, char** argv) {
  using namespace badatp;
  const std::string dir = argc > 1 ? argv[1] : BADATP_CONSUMER_DATA_DIR;
  const AircraftModel ac{load_opf(dir + "/A306__.OPF"), load_apf(dir + "/A306__.APF")};
  const Globals gl;
  const FlightEnvironment env;
  Intent in[2];
  in[0].cruise_h_m = units::fl_to_m(330);
  in[0].distance_m = 300 * units::nm;
  in[1] = in[0];
  in[1].takeoff_mass_kg = 120000;
  Fleet fleet(2);
  State s[2];
  FleetId id[2];
  for (int i = 0; i < 2; ++i) {
    s[i] = initial_state(ac, gl, in[i], env, 200 * units::nm);
    id[i] = fleet.add(ac, gl, in[i], env, s[i]);
  }
  for (int k = 0; k < 20000 && (s[0].phase != Phase::Landed || s[1].phase != Phase::Landed); ++k) {
    fleet.step(1.0);
    for (int i = 0; i < 2; ++i) step(ac, gl, s[i], in[i], env, 1.0);
  }
  int failures = 0;
  for (int i = 0; i < 2; ++i) {
    const State f = fleet.state(id[i]);
    if (s[i].phase != Phase::Landed || f.h_m != s[i].h_m || f.dist_m != s[i].dist_m || f.fuel_kg != s[i].fuel_kg) {
      std::fprintf(stderr, "FAILED: flight %d: fleet %.17g m %.17g kg, step() %.17g m %.17g kg\n", i, f.dist_m,
                   f.fuel_kg, s[i].dist_m, s[i].fuel_kg);
      ++failures;
    }
  }
  std::printf("fleet: 2 flights landed, %.1f NM and %.1f NM, fleet = step(): %s\n", s[0].dist_m / units::nm,
              s[1].dist_m / units::nm, failures ? "no" : "yes");
  return failures ? 1 : 0;
}
