// badatp-py-reference: the C++ results that python/tests compare the Python package with, exactly
// (the scalar functions of the core, compiled by the C++ build). One record per line, numbers as
// %.17g (they read back as the same doubles):
//
//   badatp-py-reference DATA_DIR atmosphere   "atm MODEL ISA H  T p rho a  cas_to_tas(VCAS) tas_to_cas(VTAS) mach_to_tas(M) tas_to_mach(VTAS) crossover(VCAS, M)"
//   badatp-py-reference DATA_DIR point        "point PHASE MODEL ISA H MASS  vcas vtas mach thrust drag fuel rocd esf cpow_red config T p rho a"
//   badatp-py-reference DATA_DIR predict      "flight NAME ..." totals, then "sample NAME t dist h vcas vtas mass fuel phase config" rows
//   badatp-py-reference DATA_DIR plan FILE    the same for a flight plan's route (samples with lat lon)
//   badatp-py-reference DATA_DIR fleet        "state K STEP t dist h vtas mass fuel phase config": step() of three A306 flights
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "badatp/badatp.hpp"
#include "badatp/loader.hpp"
#include "badatp/loader/flight_plan_reader.hpp"
#include "badatp/lateral/route_prediction.hpp"

using namespace badatp;

namespace {

void num(double x) { std::printf(" %.17g", x); }

const char* model_name(AtmosphereModel m) { return m == AtmosphereModel::Bada37 ? "bada37" : "pressure-altitude"; }

void atmosphere_records() {
  for (AtmosphereModel md : {AtmosphereModel::Bada37, AtmosphereModel::PressureAltitude})
    for (double isa : {-20.0, 0.0, 15.0})
      for (double h : {-500.0, 0.0, 1234.5, 6000.0, 10999.0, 11000.0, 12500.0, 15000.0}) {
        const Environment env{isa, md};
        const Air a = atmosphere(h, env);
        std::printf("atm %s", model_name(md));
        for (double x : {isa, h, a.T, a.p, a.rho, a.a, cas_to_tas(150.0, a), tas_to_cas(250.0, a), mach_to_tas(0.8, a),
                         tas_to_mach(250.0, a), crossover_altitude_m(155.0, 0.8, env)})
          num(x);
        std::printf("\n");
      }
}

void point_records(const AircraftModel& ac, const Globals& gl) {
  for (Phase ph : {Phase::Climb, Phase::Cruise, Phase::Descent})
    for (AtmosphereModel md : {AtmosphereModel::Bada37, AtmosphereModel::PressureAltitude})
      for (double isa : {-10.0, 0.0, 20.0})
        for (double h = 0.0; h <= 12000.0; h += 250.0)
          for (double m : {100000.0, 140000.0, 171700.0}) {
            const PointPerformance p = point_performance(ac, gl, ph, h, m, Environment{isa, md});
            std::printf("point %s %s", to_string(ph), model_name(md));
            for (double x : {isa, h, m, p.vcas, p.vtas, p.mach, p.thrust_N, p.drag_N, p.fuel_kgps, p.rocd_mps, p.esf,
                             p.cpow_red, static_cast<double>(static_cast<int>(p.config)), p.air.T, p.air.p, p.air.rho, p.air.a})
              num(x);
            std::printf("\n");
          }
}

void flight_records(const char* name, const Prediction& p, bool route) {
  std::printf("flight %s", name);
  for (double x : {p.toc_t_s, p.toc_dist_m, p.tod_t_s, p.tod_dist_m, p.cruise_h_m, p.climb.time_s, p.climb.distance_m,
                   p.climb.fuel_kg, p.cruise.time_s, p.cruise.distance_m, p.cruise.fuel_kg, p.descent.time_s,
                   p.descent.distance_m, p.descent.fuel_kg, p.landing_error_m, p.route_distance_m,
                   static_cast<double>(p.route_builds), static_cast<double>(p.route_unsettled),
                   static_cast<double>(p.samples.size())})
    num(x);
  std::printf("\n");
  for (const Sample& s : p.samples) {
    std::printf("sample %s", name);
    for (double x : {s.t_s, s.dist_m, s.h_m, s.vcas, s.vtas, s.mass_kg, s.fuel_kg, s.thrust_N, s.fuel_flow_kgps,
                     static_cast<double>(static_cast<int>(s.phase)), static_cast<double>(static_cast<int>(s.config))})
      num(x);
    if (route) num(s.lat_deg), num(s.lon_deg), num(s.bank_deg);
    std::printf("\n");
  }
}

void predict_records(const AircraftModel& ac, const Globals& gl) {
  {
    Intent in;
    in.cruise_h_m = units::fl_to_m(350);
    in.distance_m = 500 * units::nm;
    flight_records("fl350-500nm", predict(ac, gl, in, FlightEnvironment{}, 1.0), false);
  }
  {
    Intent in;
    in.cruise_h_m = units::fl_to_m(330);
    in.distance_m = 300 * units::nm;
    in.takeoff_mass_kg = 150000;
    FlightEnvironment env;
    env.atmosphere = Environment{10.0, AtmosphereModel::PressureAltitude};
    env.wind = WindProfile::constant(-15.0);
    flight_records("fl330-300nm-m150t-isa10-pa-head15", predict(ac, gl, in, env, 2.0), false);
  }
}

// Three flights stepped by step(): what a Fleet of the same three must give, bit for bit.
void fleet_records(const AircraftModel& ac, const Globals& gl) {
  const double masses[] = {120000.0, 140000.0, 160000.0};
  for (int k = 0; k < 3; ++k) {
    Intent in;
    in.cruise_h_m = units::fl_to_m(330);
    in.distance_m = 300 * units::nm;
    in.takeoff_mass_kg = masses[k];
    const FlightEnvironment env{};
    const double tod = predict(ac, gl, in, env, 1.0).tod_dist_m;
    State s = initial_state(ac, gl, in, env, tod);
    for (int n = 0; n <= 3000; ++n) {
      if (n % 50 == 0) {
        std::printf("state %d %d", k, n);
        for (double x : {s.t_s, s.dist_m, s.h_m, s.vtas, s.mass_kg, s.fuel_kg, static_cast<double>(static_cast<int>(s.phase)),
                         static_cast<double>(static_cast<int>(s.config))})
          num(x);
        std::printf("\n");
      }
      step(ac, gl, s, in, env, 1.0);
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: badatp-py-reference DATA_DIR atmosphere|point|predict|plan FILE|fleet\n");
    return 2;
  }
  try {
    const Database db = Database::open(argv[1]);
    const AircraftModel ac = db.load("A306");
    const Globals& gl = db.globals();
    const std::string what = argv[2];
    if (what == "atmosphere") atmosphere_records();
    else if (what == "point") point_records(ac, gl);
    else if (what == "predict") predict_records(ac, gl);
    else if (what == "fleet") fleet_records(ac, gl);
    else if (what == "plan" && argc > 3) flight_records("plan", predict(ac, gl, read_flight_plan(argv[3]).plan, Intent{}, FlightEnvironment{}, 1.0), true);
    else {
      std::fprintf(stderr, "badatp-py-reference: unknown record kind '%s'\n", argv[2]);
      return 2;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "badatp-py-reference: %s\n", e.what());
    return 1;
  }
  return 0;
}
