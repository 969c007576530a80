// ptf-diff: compare two PTF (BADA 3.7 section 6.6) or PTD (6.7) files cell by cell.
//
// Exit status: 0 the tables agree (within the tolerances), 1 cells differ, 2 usage or read errors.
#include <fmt/format.h>

#include "badatp/loader.hpp"
#include "badatp/version.hpp"
#include "cli.hpp"
#include "tool_support.hpp"

using namespace badatp;

int main(int argc, char** argv) {
  CLI::App app{"ptf-diff: compare two PTF or PTD files cell by cell (header fields are not compared).",
               "ptf-diff"};
  std::string a, b;
  std::vector<std::string> tols;
  double default_tol = 0;
  bool quiet = false;
  app.add_option("A", a, "first table (PTF or PTD)")->required();
  app.add_option("B", b, "second table")->required();
  app.add_option("--tol", tols, "absolute tolerance COLUMN=VALUE or SECTION.COLUMN=VALUE (repeatable), "
                               "e.g. --tol ROCD=10 --tol TAS[kt]=0.01");
  app.add_option("--default-tol", default_tol, "tolerance of the other columns (default 0: exact)")
      ->check(tools::non_negative_number());
  app.add_flag("-q,--quiet", quiet, "print only the summary line");
  app.set_version_flag("--version", std::string("ptf-diff (badatp) ") + version_string);
  return tools::run_tool(app, argc, argv, [&] {
    // The tables and tolerances are named on the command line: reading them is a usage error (2),
    // which keeps status 1 for "cells differ".
    Tolerances t;
    t.default_tol = default_tol;
    for (const auto& s : tols) tools::as_usage_error([&] { add_tolerance(t, s); });
    const TableFile ta = tools::as_usage_error([&] { return load_table(a); });
    const TableFile tb = tools::as_usage_error([&] { return load_table(b); });
    if (ta.kind != tb.kind)
      throw tools::UsageError(a + " and " + b + " are not the same kind of table (PTF vs PTD)");
    const auto diffs = compare_tables(ta, tb, t);
    int cells = 0;
    for (const auto& s : ta.sections)
      for (const auto& r : s.rows) cells += static_cast<int>(r.cells.size());
    if (!quiet) {
      for (const auto& d : diffs) {
        if (d.kind == CellDiff::Kind::Value)
          fmt::print("{} FL{:>3} {:<12} {:>10} {:>10}   ({}:{} vs {}:{})\n", d.section, d.fl, d.column, d.text_a,
                     d.text_b, a, d.line_a, b, d.line_b);
        else
          fmt::print("{} FL{:>3} {} only in {}\n", d.section, d.fl, d.column,
                     d.kind == CellDiff::Kind::OnlyInA ? a : b);
      }
    }
    fmt::print("ptf-diff: {} cells in {}, {} differ\n", cells, a, diffs.size());
    return diffs.empty() ? 0 : 1;
  });
}
