// libFuzzer harness: PTD reader (parse_ptd); a parsed table compares equal to itself.
#include "harness.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return badatp_fuzz::run("ptd", [&] {
    const badatp::TableFile t = badatp::parse_ptd(badatp_fuzz::as_text(data, size), "fuzz.PTD");
    for (const auto& s : t.sections) {
      for (const auto& c : s.columns) (void)s.column(c);
      for (const auto& r : s.rows) {
        (void)s.row(r.fl);
        for (const auto& c : r.cells)
          badatp_fuzz::require(c.blank || std::isfinite(c.value), "ptd", "non-finite cell accepted");
      }
      (void)t.section(s.name);
    }
    const auto d = badatp::compare_tables(t, t);
    badatp_fuzz::require(d.empty(), "ptd", "a table differs from itself in " + std::to_string(d.size()) + " cells");
  });
}
