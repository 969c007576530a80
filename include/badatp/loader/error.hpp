/// @file
/// @brief badatp loader: the error and warning types shared by every BADA file reader.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace badatp {

/// The one exception type of the loader. what() is the whole message; the accessors give its parts
/// (empty or 0 when the error has none).
class LoadError : public std::runtime_error {
 public:
  /// An error at a field: "file:line:b-e: field 'F': expected E, found 'X'".
  /// @param file the file (path as given)
  /// @param line line number, 1-based
  /// @param col_begin first column of the field, 1-based
  /// @param col_end last column of the field, 1-based, inclusive
  /// @param field the field's name
  /// @param expected what the field should hold
  /// @param found what it holds (printable)
  LoadError(std::string file, int line, int col_begin, int col_end, std::string field, std::string expected,
            std::string found);
  /// An error that concerns a whole file or directory (no line): "file: message".
  /// @param file the file or directory
  /// @param message what is wrong
  LoadError(std::string file, std::string message);
  /// A whole-file error about a named field or item: "file: field 'F': message".
  /// @param file the file or directory
  /// @param field the field or item concerned (e.g. "aircraft code")
  /// @param message what is wrong
  /// @param suggestions closest known names, best first (may be empty)
  LoadError(std::string file, std::string field, std::string message, std::vector<std::string> suggestions);

  /// @return the file or directory the error concerns
  const std::string& file() const noexcept { return file_; }
  /// @return the line, 1-based; 0 when not tied to a line
  int line() const noexcept { return line_; }          ///< 1-based; 0 when not tied to a line
  /// @return the first column of the field, 1-based, inclusive; 0 when none
  int col_begin() const noexcept { return col_begin_; }  ///< 1-based, inclusive; 0 when none
  /// @return the last column of the field, 1-based, inclusive; 0 when none
  int col_end() const noexcept { return col_end_; }      ///< 1-based, inclusive
  /// @return the field or item concerned (empty when none)
  const std::string& field() const noexcept { return field_; }
  /// @return what the field should hold (empty when not a field error)
  const std::string& expected() const noexcept { return expected_; }
  /// @return what the field holds (empty when not a field error)
  const std::string& found() const noexcept { return found_; }
  /// Closest known names (aircraft codes for an unknown code), best first; may be empty.
  /// @return the suggestions
  const std::vector<std::string>& suggestions() const noexcept { return suggestions_; }

 private:
  std::string file_;
  int line_ = 0, col_begin_ = 0, col_end_ = 0;
  std::string field_, expected_, found_;
  std::vector<std::string> suggestions_;
};

/// A finding that does not stop loading (such as the stall-speed ordering of 3.5).
struct LoadWarning {
  std::string file;  ///< the file (path as given)
  int line = 0;  ///< 0 when not tied to a line
  /// @var col_begin
  /// First column of the field (1-based, inclusive); 0 when none.
  /// @var col_end
  /// Last column of the field (1-based, inclusive); 0 when none.
  int col_begin = 0, col_end = 0;
  std::string field;    ///< the field or item concerned, e.g. "Vstall,IC"
  std::string message;  ///< what was found
  /// "file:line:b-e: field 'F': message" (parts omitted when unknown).
  /// @return the warning as one line of text
  std::string to_string() const;
};

/// Read a whole file as bytes; LoadError if it cannot be read.
/// @param path the file
/// @return its contents, unchanged (no newline conversion)
/// @throws LoadError when path is a directory or cannot be opened or read
std::string read_file(const std::filesystem::path& path);

}  // namespace badatp
