// badatp-bench-native: rows 2 and 5 of badatp-bench (the batch and the fleet, both numeric
// policies) compiled with -march=native, so that the vector width of the machine is used; run by
// badatp-bench, which prints its figures as rows 6. Prints a JSON object of medians per call [s].
#include <fmt/format.h>

#include <cstdio>

#include "badatp/arrays.hpp"
#include "badatp/loader.hpp"
#include "bench_support.hpp"
#include "cli.hpp"
#include "tool_support.hpp"

using namespace badatp;

int main(int argc, char** argv) {
  CLI::App app{"badatp-bench-native: the batch and fleet rows of badatp-bench built with -march=native",
               "badatp-bench-native"};
  std::string dir;
  double budget = 1.0;
  int fleet_n = 10000;
  app.add_option("--bada-dir", dir, "EUROCONTROL's BADA 3 demo dataset")->required();
  app.add_option("--budget", budget, "seconds per measurement")->check(tools::positive_number());
  app.add_option("--fleet", fleet_n, "aircraft in the fleet step")->check(tools::positive_number());
  return tools::run_tool(app, argc, argv, [&] {
    const Database db = tools::open_bada_dir(dir);
    const Globals gl = db.globals();
    std::vector<AircraftModel> models;
    for (const auto& m : db.models()) models.push_back(db.load(m.stem));
    const AircraftModel j2m = db.load("J2M___");
    const double be = tools::batch_points<num::Exact>(j2m, gl, budget).median_s;
    const double bf = tools::batch_points<num::Fast>(j2m, gl, budget).median_s;
    const double fe = tools::fleet_traffic<num::Exact>(models, gl, fleet_n, budget).step.median_s;
    const double ff = tools::fleet_traffic<num::Fast>(models, gl, fleet_n, budget).step.median_s;
    std::printf("%s\n", fmt::format(R"({{"batch_exact": {:.6e}, "batch_fast": {:.6e}, "fleet_exact": {:.6e}, "fleet_fast": {:.6e}}})",
                                    be, bf, fe, ff).c_str());
    return 0;
  });
}
