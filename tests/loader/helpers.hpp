// Helpers for the loader tests: locating the data sets and editing file text in memory.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "badatp/loader.hpp"

namespace loader_test {

namespace fs = std::filesystem;

inline fs::path data_dir() { return fs::path(BADATP_DATA_DIR); }

/// EUROCONTROL's demo dataset (BADATP_DEMO_DIR, set by ctest); throws if unavailable.
inline fs::path demo_dir() {
  const char* d = std::getenv("BADATP_DEMO_DIR");
  if (!d || !*d) throw std::runtime_error("BADATP_DEMO_DIR is not set (run the tests through ctest)");
  fs::path p(d);
  if (!fs::exists(p / "BADA.GPF")) {
    // The fetch script may place the files one level down.
    for (const auto& e : fs::recursive_directory_iterator(p))
      if (e.path().filename() == "BADA.GPF") return e.path().parent_path();
    throw std::runtime_error("no BADA.GPF under BADATP_DEMO_DIR=" + p.string());
  }
  return p;
}

inline std::string demo_text(const std::string& name) { return badatp::read_file(demo_dir() / name); }
inline std::string data_text(const std::string& name) { return badatp::read_file(data_dir() / name); }

inline std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> out;
  std::size_t pos = 0;
  while (pos < text.size()) {
    auto e = text.find('\n', pos);
    if (e == std::string::npos) e = text.size();
    out.push_back(text.substr(pos, e - pos));
    pos = e + 1;
  }
  return out;
}

inline std::string join(const std::vector<std::string>& lines) {
  std::string s;
  for (const auto& l : lines) s += l + "\n";
  return s;
}

/// Replace 1-based columns [b, e] of 1-based line `line` by `with` (padded/cut to the same width).
inline std::string set_cols(const std::string& text, int line, int b, int e, std::string with) {
  auto lines = split(text);
  auto& l = lines.at(static_cast<std::size_t>(line - 1));
  const std::size_t w = static_cast<std::size_t>(e - b + 1);
  if (with.size() < w) with = std::string(w - with.size(), ' ') + with;  // right-aligned, like Fortran output
  if (with.size() > w) throw std::logic_error("replacement wider than field");
  if (l.size() < static_cast<std::size_t>(e)) l.resize(static_cast<std::size_t>(e), ' ');
  l.replace(static_cast<std::size_t>(b - 1), w, with);
  return join(lines);
}

inline std::string delete_line(const std::string& text, int line) {
  auto lines = split(text);
  lines.erase(lines.begin() + (line - 1));
  return join(lines);
}

inline std::string insert_line(const std::string& text, int before, const std::string& l) {
  auto lines = split(text);
  lines.insert(lines.begin() + (before - 1), l);
  return join(lines);
}

inline std::string line_of(const std::string& text, int line) { return split(text).at(static_cast<std::size_t>(line - 1)); }

inline std::string keep_lines(const std::string& text, int n) {
  auto lines = split(text);
  lines.resize(static_cast<std::size_t>(n));
  return join(lines);
}

inline std::string swap_lines(const std::string& text, int a, int b) {
  auto lines = split(text);
  std::swap(lines.at(static_cast<std::size_t>(a - 1)), lines.at(static_cast<std::size_t>(b - 1)));
  return join(lines);
}

inline std::string replace_first(std::string s, const std::string& from, const std::string& to) {
  const auto p = s.find(from);
  if (p == std::string::npos) throw std::logic_error("replace_first: '" + from + "' not found");
  return s.replace(p, from.size(), to);
}

/// A fresh empty directory under the system temp dir, removed by the destructor.
struct TempDir {
  fs::path path;
  explicit TempDir(const std::string& tag) {
    static int counter = 0;
    path = fs::temp_directory_path() /
           ("badatp_loader_" + tag + "_" + std::to_string(++counter) + "_" + std::to_string(std::rand()));
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  void write(const std::string& name, const std::string& text) const { badatp::write_file(path / name, text); }
};

}  // namespace loader_test
