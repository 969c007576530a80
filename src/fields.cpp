#include "fields.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace badatp {

namespace {
std::string format_message(const std::string& file, int line, int b, int e, const std::string& field,
                           const std::string& expected, const std::string& found) {
  std::string m = file + ":" + std::to_string(line) + ":" + std::to_string(b);
  if (e != b) m += "-" + std::to_string(e);
  m += ": field '" + field + "': expected " + expected + ", found '" + found + "'";
  return m;
}
}  // namespace

LoadError::LoadError(std::string file, int line, int col_begin, int col_end, std::string field, std::string expected,
                     std::string found)
    : std::runtime_error(format_message(file, line, col_begin, col_end, field, expected, found)),
      file_(std::move(file)), line_(line), col_begin_(col_begin), col_end_(col_end), field_(std::move(field)),
      expected_(std::move(expected)), found_(std::move(found)) {}

LoadError::LoadError(std::string file, std::string message)
    : std::runtime_error(file + ": " + message), file_(std::move(file)), expected_(std::move(message)) {}

LoadError::LoadError(std::string file, std::string field, std::string message, std::vector<std::string> suggestions)
    : std::runtime_error(file + ": field '" + field + "': " + message), file_(std::move(file)),
      field_(std::move(field)), expected_(std::move(message)), suggestions_(std::move(suggestions)) {}

std::string LoadWarning::to_string() const {
  std::string m = file;
  if (line > 0) {
    m += ":" + std::to_string(line);
    if (col_begin > 0) {
      m += ":" + std::to_string(col_begin);
      if (col_end != col_begin) m += "-" + std::to_string(col_end);
    }
  }
  m += ": ";
  if (!field.empty()) m += "field '" + field + "': ";
  return m + message;
}

std::string read_file(const std::filesystem::path& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw LoadError(path.string(), "is a directory, expected a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw LoadError(path.string(), "cannot open file for reading");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw LoadError(path.string(), "read error");
  return ss.str();
}

namespace detail {

std::vector<Line> split_lines(std::string_view text) {
  std::vector<Line> lines;
  int n = 0;
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::string_view l = text.substr(pos, end - pos);
    if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
    lines.push_back(Line{++n, std::string(l)});
    pos = end + 1;
  }
  return lines;
}

std::vector<Line> split_nonblank_lines(std::string_view text, const std::string& file, const std::string& expected) {
  auto lines = split_lines(text);
  if (std::all_of(lines.begin(), lines.end(), [](const Line& l) { return trim(l.text).empty(); }))
    throw LoadError(file, "empty file, expected " + expected);
  return lines;
}

std::string_view columns(const std::string& s, int b, int e) {
  const std::size_t begin = static_cast<std::size_t>(b - 1);
  if (begin >= s.size()) return {};
  const std::size_t len = std::min(static_cast<std::size_t>(e - b + 1), s.size() - begin);
  return std::string_view(s).substr(begin, len);
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

void put_at(std::string& s, int col, std::string_view text) {
  const std::size_t at = static_cast<std::size_t>(col - 1);
  if (s.size() < at) s.append(at - s.size(), ' ');
  if (s.size() > at) s.resize(at);
  s += text;
}

std::string printable(std::string_view s) {
  std::string out;
  for (unsigned char c : s) {
    if (c >= 0x20 && c < 0x7f) {
      out += static_cast<char>(c);
    } else {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02X", c);
      out += buf;
    }
  }
  return out;
}

bool parse_fortran_real(std::string_view s, double& out) {
  if (s.empty() || s.size() > 64) return false;
  std::string t;
  // Mantissa: sign, digits, one point; then optional exponent: E/D [sign] digits, or sign digits.
  std::size_t i = 0;
  if (s[i] == '+' || s[i] == '-') t += s[i++];
  bool digits = false, point = false;
  for (; i < s.size(); ++i) {
    const char c = s[i];
    if (std::isdigit(static_cast<unsigned char>(c))) {
      digits = true;
      t += c;
    } else if (c == '.' && !point) {
      point = true;
      t += c;
    } else {
      break;
    }
  }
  if (!digits) return false;
  if (i < s.size()) {
    char c = s[i];
    if (c == 'E' || c == 'e' || c == 'D' || c == 'd') {
      ++i;
    } else if (c != '+' && c != '-') {
      return false;
    }
    t += 'E';
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) t += s[i++];
    bool edigits = false;
    for (; i < s.size(); ++i) {
      if (!std::isdigit(static_cast<unsigned char>(s[i]))) return false;
      edigits = true;
      t += s[i];
    }
    if (!edigits) return false;
  }
  char* end = nullptr;
  const double v = std::strtod(t.c_str(), &end);
  if (end != t.c_str() + t.size() || !std::isfinite(v)) return false;
  out = v;
  return true;
}

std::string upper(std::string s) {
  for (auto& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

bool iequals(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::toupper(static_cast<unsigned char>(a[i])) != std::toupper(static_cast<unsigned char>(b[i]))) return false;
  return true;
}

std::string block_title(const std::string& t) {
  if (t.size() < 3 || t.compare(0, 2, "CC") != 0 || t[2] != '=') return {};
  const std::size_t b = t.find_first_not_of('=', 2);
  if (b == std::string::npos) return {};
  std::size_t e = t.find('=', b);
  if (e == std::string::npos) e = t.find('/', b);
  std::string name(trim(std::string_view(t).substr(b, e == std::string::npos ? std::string::npos : e - b)));
  while (!name.empty() && name.back() == '/') name.pop_back();
  return std::string(trim(name));
}

std::string date_after(const std::string& t, const std::string& key) {
  const auto p = t.find(key);
  if (p == std::string::npos) return {};
  std::string rest = t.substr(p + key.size());
  if (auto slash = rest.find('/'); slash != std::string::npos) rest = rest.substr(0, slash);
  return std::string(trim(rest));
}

std::vector<Token> tokens(std::string_view s, int first_col) {
  std::vector<Token> out;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) ++i;
    if (i >= s.size()) break;
    std::size_t j = i;
    while (j < s.size() && s[j] != ' ' && s[j] != '\t') ++j;
    out.push_back(Token{std::string(s.substr(i, j - i)), first_col + static_cast<int>(i), first_col + static_cast<int>(j) - 1});
    i = j;
  }
  return out;
}

void FieldReader::fail(int b, int e, const std::string& field, const std::string& expected) const {
  throw LoadError(file_, line_.number, b, e, field, expected, printable(columns(line_.text, b, e)));
}

double FieldReader::real(int b, int e, const std::string& field, const std::string& format, bool blank_ok,
                         double blank_value) const {
  const std::string_view raw = columns(line_.text, b, e);
  const std::string_view s = trim(raw);
  if (s.empty()) {
    if (blank_ok) return blank_value;
    fail(b, e, field, "a number in " + format + " format");
  }
  double v = 0;
  if (!parse_fortran_real(s, v)) fail(b, e, field, "a number in " + format + " format");
  return v;
}

int FieldReader::integer(int b, int e, const std::string& field, const std::string& format, bool blank_ok,
                         int blank_value) const {
  const std::string_view s = trim(columns(line_.text, b, e));
  if (s.empty()) {
    if (blank_ok) return blank_value;
    fail(b, e, field, "an integer in " + format + " format");
  }
  std::size_t i = 0;
  if (s[0] == '+' || s[0] == '-') ++i;
  if (i == s.size() || s.size() > 9) fail(b, e, field, "an integer in " + format + " format");
  for (std::size_t k = i; k < s.size(); ++k)
    if (!std::isdigit(static_cast<unsigned char>(s[k]))) fail(b, e, field, "an integer in " + format + " format");
  return std::atoi(std::string(s).c_str());
}

}  // namespace detail
}  // namespace badatp
