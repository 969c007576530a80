// libFuzzer harness: BADA.GPF reader (parse_gpf), its mapping onto Globals and the writer round trip.
#include "harness.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return badatp_fuzz::run("gpf", [&] {
    const badatp::Gpf g = badatp::parse_gpf(badatp_fuzz::as_text(data, size), "BADA.GPF");
    std::vector<std::string> notes;
    const badatp::Globals gl = badatp::to_globals(g, &notes);
    (void)g.unknown();
    (void)g.find("ang_bank_nom");
    try {
      (void)badatp::parse_gpf(badatp::format_gpf(g), "roundtrip.GPF");
      (void)badatp::parse_gpf(badatp::format_gpf(badatp::gpf_from_globals(gl)), "globals.GPF");
    } catch (const badatp::LoadError& e) {
      badatp_fuzz::violation("gpf", std::string("accepted GPF does not survive format_gpf -> parse_gpf: ") + e.what());
    }
  });
}
