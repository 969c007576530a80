// libFuzzer harness: OPF reader (parse_opf), then write -> read round trip of what it accepted.
#include "harness.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return badatp_fuzz::run("opf", [&] {
    std::vector<badatp::LoadWarning> warnings;
    const badatp::Opf o = badatp::parse_opf(badatp_fuzz::as_text(data, size), "fuzz.OPF", warnings);
    for (const auto& w : warnings) (void)w.to_string();
    (void)badatp::check_opf(o, "fuzz.OPF");
    // What the reader accepted, the writer writes and the reader reads back (writer.hpp promise).
    try {
      (void)badatp::parse_opf(badatp::format_opf(o), "roundtrip.OPF");
    } catch (const badatp::LoadError& e) {
      badatp_fuzz::violation("opf", std::string("accepted OPF does not survive format_opf -> parse_opf: ") + e.what());
    }
  });
}
