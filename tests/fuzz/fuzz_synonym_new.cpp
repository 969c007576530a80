// libFuzzer harness: SYNONYM.NEW reader (parse_synonym_new).
#include "harness.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return badatp_fuzz::run("synonym_new", [&] {
    const badatp::SynonymFile f = badatp::parse_synonym_new(badatp_fuzz::as_text(data, size), "SYNONYM.NEW");
    for (const auto& e : f.entries) {
      badatp_fuzz::require(!e.file.empty(), "synonym_new", "entry without a file stem at line " + std::to_string(e.line));
      (void)e.direct();
    }
  });
}
