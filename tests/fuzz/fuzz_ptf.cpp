// libFuzzer harness: PTF reader (parse_ptf); a parsed table compares equal to itself.
#include "harness.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return badatp_fuzz::run("ptf", [&] {
    const badatp::TableFile t = badatp::parse_ptf(badatp_fuzz::as_text(data, size), "fuzz.PTF");
    for (const auto& s : t.sections) {
      for (const auto& c : s.columns) (void)s.column(c);
      for (const auto& r : s.rows) {
        (void)s.row(r.fl);
        for (const auto& c : r.cells)
          badatp_fuzz::require(c.blank || std::isfinite(c.value), "ptf", "non-finite cell accepted");
      }
      (void)t.section(s.name);
    }
    const auto d = badatp::compare_tables(t, t);
    badatp_fuzz::require(d.empty(), "ptf", "a table differs from itself in " + std::to_string(d.size()) + " cells");
  });
}
