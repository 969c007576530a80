// badatp loader: the error and warning types shared by every BADA file reader.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace badatp {

/// The one exception type of the loader.
class LoadError : public std::runtime_error {
 public:
  /// An error at a field: "file:line:b-e: field 'F': expected E, found 'X'".
  LoadError(std::string file, int line, int col_begin, int col_end, std::string field, std::string expected,
            std::string found);
  /// An error that concerns a whole file or directory (no line): "file: message".
  LoadError(std::string file, std::string message);
  /// A whole-file error about a named field or item: "file: field 'F': message".
  LoadError(std::string file, std::string field, std::string message, std::vector<std::string> suggestions);

  const std::string& file() const noexcept { return file_; }
  int line() const noexcept { return line_; }          ///< 1-based; 0 when not tied to a line
  int col_begin() const noexcept { return col_begin_; }  ///< 1-based, inclusive; 0 when none
  int col_end() const noexcept { return col_end_; }      ///< 1-based, inclusive
  const std::string& field() const noexcept { return field_; }
  const std::string& expected() const noexcept { return expected_; }
  const std::string& found() const noexcept { return found_; }
  /// Closest known names (e.g. aircraft codes for an unknown code), best first; may be empty.
  const std::vector<std::string>& suggestions() const noexcept { return suggestions_; }

 private:
  std::string file_;
  int line_ = 0, col_begin_ = 0, col_end_ = 0;
  std::string field_, expected_, found_;
  std::vector<std::string> suggestions_;
};

/// A finding that does not stop loading (e.g. the stall-speed ordering of 3.5).
struct LoadWarning {
  std::string file;
  int line = 0;  ///< 0 when not tied to a line
  int col_begin = 0, col_end = 0;
  std::string field;
  std::string message;
  /// "file:line:b-e: field 'F': message" (parts omitted when unknown).
  std::string to_string() const;
};

/// Read a whole file as bytes; LoadError if it cannot be read.
std::string read_file(const std::filesystem::path& path);

}  // namespace badatp
