// Internal: fixed-column (Fortran format) field reading shared by the BADA readers.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "badatp/loader.hpp"

namespace badatp::detail {

/// One line of a text file: number (1-based) and text without line terminator.
struct Line {
  int number;
  std::string text;
};

/// Split text into lines, accepting LF and CRLF.
std::vector<Line> split_lines(std::string_view text);

/// split_lines for a reader: a text of blank lines only (or none) is LoadError(file, "empty file,
/// expected <expected>").
std::vector<Line> split_nonblank_lines(std::string_view text, const std::string& file, const std::string& expected);

/// Columns [b, e] (1-based, inclusive) of a line; shorter lines yield the available part.
std::string_view columns(const std::string& s, int b, int e);

/// Trim spaces and tabs.
std::string_view trim(std::string_view s);

/// Place text at 1-based column `col` of a line being written: pads with blanks, and cuts whatever
/// the line already holds from that column on (the writers' layout, also used by the APF reader to
/// check what format_apf would write).
void put_at(std::string& s, int col, std::string_view text);

/// Reads fields of one line, reporting errors with file, line and columns.
class FieldReader {
 public:
  FieldReader(const std::string& file, const Line& line) : file_(file), line_(line) {}
  /// A Fortran real (E10.5 etc.); accepts exponents without 'E' (".150000+00") and 'D'.
  /// Blank is an error unless `blank_value` is given (blank_ok).
  double real(int b, int e, const std::string& field, const std::string& format, bool blank_ok = false,
              double blank_value = 0.0) const;
  /// A Fortran integer (I3 etc.). Blank is an error unless blank_ok.
  int integer(int b, int e, const std::string& field, const std::string& format, bool blank_ok = false,
              int blank_value = 0) const;
  /// Trimmed text of the columns.
  std::string text(int b, int e) const { return std::string(trim(columns(line_.text, b, e))); }
  [[noreturn]] void fail(int b, int e, const std::string& field, const std::string& expected) const;

 private:
  const std::string& file_;
  const Line& line_;
};

/// Parse a Fortran real from a trimmed field; false if malformed or not finite.
bool parse_fortran_real(std::string_view s, double& out);

/// Printable form of a field for messages (non-printable bytes as \xNN).
std::string printable(std::string_view s);

/// ASCII upper case.
std::string upper(std::string s);
/// Case-insensitive (ASCII) equality.
bool iequals(std::string_view a, std::string_view b);
/// Block title of a "CC====== Name ====/" line (any number of '=', trailing '/' or not), or empty.
std::string block_title(const std::string& line);
/// The date after "Creation_date:" etc. in a comment line ("" if absent), up to a '/'.
std::string date_after(const std::string& line, const std::string& key);
/// Whitespace-separated tokens with their 1-based column ranges.
struct Token {
  std::string text;
  int b, e;
};
std::vector<Token> tokens(std::string_view s, int first_col = 1);

}  // namespace badatp::detail
