// libFuzzer harness: SYNONYM.LST reader (parse_synonym_lst).
#include "harness.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return badatp_fuzz::run("synonym_lst", [&] {
    const badatp::SynonymFile f = badatp::parse_synonym_lst(badatp_fuzz::as_text(data, size), "SYNONYM.LST");
    for (const auto& e : f.entries) {
      badatp_fuzz::require(!e.file.empty(), "synonym_lst", "entry without a file stem at line " + std::to_string(e.line));
      (void)e.direct();
    }
  });
}
