// Option checks shared by the tools (CLI11 validators). Every numeric option takes one: a failed check
// is a CLI11 parse error whose message names the option ("--cruise-fl: expected a finite number, got
// 'nan'"), and run_tool() exits with status 2. (CLI11's own range checks let NaN through.)
#pragma once

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <cmath>
#include <cstdlib>
#include <functional>
#include <string>

#include "tool_support.hpp"

namespace badatp::tools {

/// A finite number ("nan", "inf", "1e999" rejected) for which `ok` holds, described as `what` in the
/// message and as `help` in --help.
inline CLI::Validator finite_number(std::function<bool(double)> ok = {}, std::string what = "a finite number",
                                    std::string help = "") {
  return CLI::Validator(
      [ok = std::move(ok), what = std::move(what)](std::string& s) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(s.c_str(), &end);
        if (end != s.c_str() && *end == '\0' && std::isfinite(v) && (!ok || ok(v))) return {};
        return "expected " + what + ", got '" + s + "'";
      },
      std::move(help), "NUMBER");
}
inline CLI::Validator positive_number() {
  return finite_number([](double v) { return v > 0; }, "a positive number", "POSITIVE");
}
inline CLI::Validator non_negative_number() {
  return finite_number([](double v) { return v >= 0; }, "a number >= 0", "NONNEGATIVE");
}
inline CLI::Validator number_in(double lo, double hi) {
  const std::string range = fmt::format("[{}, {}]", lo, hi);
  return finite_number([=](double v) { return v >= lo && v <= hi; }, "a number in " + range, "in " + range);
}

/// A calendar date in "Mon DD YYYY" form (date_error()).
inline const CLI::Validator calendar_date([](std::string& s) { return date_error(s); }, "", "DATE");

}  // namespace badatp::tools
