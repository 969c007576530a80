// ptf-generator (temporary minimal form): writes the PTF/PTD of an OPF/APF pair.
#include <cstdio>
#include <iostream>

#include "badatp/badatp.hpp"
#include "badatp/loader.hpp"
#include "badatp/table_writer.hpp"

int main(int argc, char** argv) {
  if (argc < 4) return 2;
  badatp::AircraftModel ac{badatp::load_opf(argv[1]), badatp::load_apf(argv[2])};
  const badatp::Globals gl;
  const auto t = badatp::performance_table(ac, gl);
  if (std::string(argv[3]) == "ptd") std::cout << badatp::format_ptd(ac, t);
  else std::cout << badatp::format_ptf(ac, t, {argc > 4 ? argv[4] : "Nov 17 2020"});
}
