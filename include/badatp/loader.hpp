// badatp loader (compiled library badatp::loader): reads BADA 3 files (BADA 3.7 section 6) into the
// core's plain data. Every failure is a badatp::LoadError naming file, line, columns and field.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>

#include "badatp/model.hpp"

namespace badatp {

/// The one exception type of the loader.
class LoadError : public std::runtime_error {
 public:
  LoadError(std::string file, int line, int col_begin, int col_end, std::string field, std::string expected,
            std::string found);
  /// An error that concerns a whole file or directory (no line).
  LoadError(std::string file, std::string message);

  const std::string& file() const noexcept { return file_; }
  int line() const noexcept { return line_; }          ///< 1-based; 0 when not tied to a line
  int col_begin() const noexcept { return col_begin_; }  ///< 1-based, inclusive; 0 when none
  int col_end() const noexcept { return col_end_; }      ///< 1-based, inclusive
  const std::string& field() const noexcept { return field_; }
  const std::string& expected() const noexcept { return expected_; }
  const std::string& found() const noexcept { return found_; }

 private:
  std::string file_;
  int line_ = 0, col_begin_ = 0, col_end_ = 0;
  std::string field_, expected_, found_;
};

/// Parse an OPF (6.4) from its text; `file` names it in errors.
Opf parse_opf(const std::string& text, const std::string& file);
/// Parse an APF (6.5) from its text.
Apf parse_apf(const std::string& text, const std::string& file);
/// Read and parse an OPF file.
Opf load_opf(const std::filesystem::path& path);
/// Read and parse an APF file.
Apf load_apf(const std::filesystem::path& path);

/// Read a whole file as bytes; LoadError if it cannot be read.
std::string read_file(const std::filesystem::path& path);

}  // namespace badatp
