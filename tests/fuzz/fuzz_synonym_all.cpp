// libFuzzer harness: SYNONYM_ALL.LST reader (parse_synonym_all).
#include "harness.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return badatp_fuzz::run("synonym_all", [&] {
    const badatp::SynonymFile f = badatp::parse_synonym_all(badatp_fuzz::as_text(data, size), "SYNONYM_ALL.LST");
    for (const auto& e : f.entries) {
      badatp_fuzz::require(!e.file.empty(), "synonym_all", "entry without a file stem at line " + std::to_string(e.line));
      (void)e.direct();
    }
  });
}
