// libFuzzer harness: APF reader (parse_apf), then write -> read round trip of what it accepted.
#include "harness.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return badatp_fuzz::run("apf", [&] {
    std::vector<badatp::LoadWarning> warnings;
    const badatp::Apf a = badatp::parse_apf(badatp_fuzz::as_text(data, size), "fuzz.APF", warnings);
    for (const auto& w : warnings) (void)w.to_string();
    try {
      (void)badatp::parse_apf(badatp::format_apf(a), "roundtrip.APF");
    } catch (const badatp::LoadError& e) {
      badatp_fuzz::violation("apf", std::string("accepted APF does not survive format_apf -> parse_apf: ") + e.what());
    }
  });
}
