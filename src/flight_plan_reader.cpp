// JSON flight-plan reader: nlohmann's SAX parser over a counting iterator records where every value
// starts; the DOM is then mapped into badatp::FlightPlan with errors at those positions.
#include "badatp/loader/flight_plan_reader.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <limits>
#include <set>
#include <vector>

#include <nlohmann/json.hpp>

#include "badatp/model/units.hpp"
#include "fields.hpp"

namespace badatp {

TextPosition LoadedFlightPlan::position_of(const std::string& pointer) const {
  std::string p = pointer;
  while (true) {
    if (auto it = positions.find(p); it != positions.end()) return it->second;
    if (p.empty()) return {};
    p.erase(p.rfind('/') == std::string::npos ? 0 : p.rfind('/'));
  }
}

namespace {

using json = nlohmann::json;

/// Byte offsets of a value in the text: [begin, end], end inclusive.
struct Span {
  std::size_t begin = 0, end = 0;
};

/// Line starts of a text, for offset → line:column.
class LineIndex {
 public:
  explicit LineIndex(std::string_view text) : text_(text) {
    starts_.push_back(0);
    for (std::size_t i = 0; i < text.size(); ++i)
      if (text[i] == '\n') starts_.push_back(i + 1);
  }
  /// 1-based line and column (in UTF-8 code points) of a byte offset (may be text.size()).
  TextPosition at(std::size_t offset) const {
    offset = std::min(offset, text_.size());
    const auto it = std::upper_bound(starts_.begin(), starts_.end(), offset) - 1;
    int column = 1;
    std::size_t from = *it;
    if (from == 0 && text_.substr(0, 3) == "\xEF\xBB\xBF") from = std::min<std::size_t>(3, offset);  // a BOM
    for (std::size_t i = from; i < offset; ++i)
      if ((static_cast<unsigned char>(text_[i]) & 0xC0) != 0x80) ++column;
    return {static_cast<int>(it - starts_.begin()) + 1, column};
  }

 private:
  std::string_view text_;
  std::vector<std::size_t> starts_;
};

/// Passes the text to nlohmann's lexer and counts how many characters it has taken.
class CountingIterator {
 public:
  using iterator_category = std::forward_iterator_tag;
  using value_type = char;
  using difference_type = std::ptrdiff_t;
  using pointer = const char*;
  using reference = const char&;
  CountingIterator(const char* p, const char* base, std::size_t* consumed) : p_(p), base_(base), consumed_(consumed) {}
  reference operator*() const { return *p_; }
  CountingIterator& operator++() {
    ++p_;
    *consumed_ = static_cast<std::size_t>(p_ - base_);
    return *this;
  }
  CountingIterator operator++(int) {
    CountingIterator old = *this;
    ++*this;
    return old;
  }
  bool operator==(const CountingIterator& o) const { return p_ == o.p_; }
  bool operator!=(const CountingIterator& o) const { return p_ != o.p_; }

 private:
  const char* p_;
  const char* base_;
  std::size_t* consumed_;
};

std::string escape_token(const std::string& key) {
  std::string out;
  for (char c : key) {
    if (c == '~') out += "~0";
    else if (c == '/') out += "~1";
    else out += c;
  }
  return out;
}

bool json_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

/// The SAX pass: the span of every value and of every key, by JSON pointer; syntax errors and
/// duplicate keys as LoadError.
///
/// In a callback, `consumed` is the offset just after the token that triggered it, or one character
/// further after a number (the lexer's lookahead). Between two callbacks the lexer has read at most
/// one separator (',' or ':') and the next token, so a token starts at the first character after the
/// previous callback's offset that is neither blank nor that separator.
class PositionRecorder {
 public:
  using number_integer_t = json::number_integer_t;
  using number_unsigned_t = json::number_unsigned_t;
  using number_float_t = json::number_float_t;
  using string_t = json::string_t;
  using binary_t = json::binary_t;

  PositionRecorder(std::string_view text, const std::string& file, const LineIndex& lines, const std::size_t& consumed)
      : text_(text), file_(file), lines_(lines), consumed_(consumed) {}

  std::map<std::string, Span> values;  ///< span of each value
  std::map<std::string, Span> keys;    ///< span of the key of each object member

  bool null() { return scalar(); }
  bool boolean(bool) { return scalar(); }
  bool number_integer(number_integer_t) { return number(); }
  bool number_unsigned(number_unsigned_t) { return number(); }
  bool number_float(number_float_t, const string_t&) { return number(); }
  bool string(string_t&) { return scalar(); }
  bool binary(binary_t&) { return scalar(); }

  bool start_object(std::size_t) { return open(false); }
  bool start_array(std::size_t) { return open(true); }
  bool end_object() { return close(); }
  bool end_array() { return close(); }

  bool key(string_t& k) {
    const Span s{token_start(), consumed_ - 1};
    Frame& f = frames_.back();
    f.key = k;
    const std::string ptr = f.pointer + "/" + escape_token(k);
    if (!f.keys.insert(k).second) {
      const TextPosition first = lines_.at(keys[ptr].begin);
      fail(s, ptr,
           "each field once (first given at " + std::to_string(first.line) + ":" + std::to_string(first.column) + ")",
           "duplicate field '" + k + "'");
    }
    keys[ptr] = s;
    anchor_ = consumed_;
    return true;
  }

  bool parse_error(std::size_t position, const std::string& last_token, const json::exception& ex) {
    // position counts the characters read, the offending one included: one past the text at its end.
    const std::size_t last = position > 0 ? position - 1 : 0;
    std::size_t b = text_.size(), e = b;
    const bool eof = last >= text_.size();
    if (eof) {  // just after the last character that is not blank
      while (b > 0 && json_space(text_[b - 1])) --b;
      e = b;
    } else {  // the offending token, from its first character to the one nlohmann stopped at
      b = anchor_;
      while (b < text_.size() && json_space(text_[b])) ++b;
      if (b < last && (text_[b] == ',' || text_[b] == ':')) {
        std::size_t c = b + 1;
        while (c < text_.size() && json_space(text_[c])) ++c;
        if (c <= last) b = c;
      }
      b = std::min(b, last);
      e = last;
    }
    // "[json.exception.parse_error.101] parse error at line 4, column 13: syntax error while parsing
    // object - unexpected string literal; expected '}'"
    std::string what = ex.what();
    if (auto c = what.find(" - "); c != std::string::npos) what = what.substr(c + 3);
    else if (auto d = what.find(": "); d != std::string::npos) what = what.substr(d + 2);
    if (auto c = what.find("; last read"); c != std::string::npos) what.erase(c);
    std::string expected;
    if (auto c = what.find("; expected "); c != std::string::npos) {
      expected = what.substr(c + 11);
      const std::string in = ex.what();
      if (expected == "'}'" && in.find("while parsing object -") != std::string::npos) expected = "',' or '}'";
      if (expected == "']'" && in.find("while parsing array -") != std::string::npos) expected = "',' or ']'";
      expected = "valid JSON: " + expected;
    } else {
      expected = "valid JSON (" + what + ")";
    }
    (void)last_token;  // nlohmann's token text may hold the preceding token too: quote the source instead
    std::string found = "end of input";
    if (!eof) {
      found = detail::printable(text_.substr(b, std::min<std::size_t>(e - b + 1, 40)));
      if (e - b + 1 > 40) found += "...";
    }
    fail(Span{b, e}, current_pointer(), expected, found);
  }

 private:
  struct Frame {
    bool array = false;
    std::size_t index = 0;
    std::string key;
    std::string pointer;  ///< of the container itself
    std::size_t begin = 0;
    std::set<std::string> keys;
  };

  static constexpr std::size_t max_depth = 64;

  std::size_t token_start() const {
    std::size_t i = anchor_;
    if (i == 0 && text_.substr(0, 3) == "\xEF\xBB\xBF") i = 3;
    while (i < text_.size() && json_space(text_[i])) ++i;
    if (i < text_.size() && (text_[i] == ',' || text_[i] == ':')) ++i;
    while (i < text_.size() && json_space(text_[i])) ++i;
    return i;
  }

  std::string current_pointer() const {
    if (frames_.empty()) return "";
    const Frame& f = frames_.back();
    return f.pointer + "/" + (f.array ? std::to_string(f.index) : escape_token(f.key));
  }

  void record(std::size_t begin, std::size_t end) { values[current_pointer()] = Span{begin, end}; }

  void done_value() {
    if (!frames_.empty() && frames_.back().array) ++frames_.back().index;
    anchor_ = consumed_;
  }

  bool scalar() {
    record(token_start(), consumed_ - 1);
    done_value();
    return true;
  }

  bool number() {
    const std::size_t b = token_start();
    std::size_t e = b;
    while (e < text_.size() && std::string_view("0123456789+-.eE").find(text_[e]) != std::string_view::npos) ++e;
    record(b, e > b ? e - 1 : b);
    done_value();
    return true;
  }

  bool open(bool array) {
    const std::size_t b = token_start();
    Frame f;
    f.array = array;
    f.pointer = current_pointer();
    f.begin = b;
    values[f.pointer] = Span{b, b};
    if (frames_.size() >= max_depth)
      fail(Span{b, b}, f.pointer, "at most " + std::to_string(max_depth) + " levels of nesting", array ? "[" : "{");
    frames_.push_back(std::move(f));
    anchor_ = consumed_;
    return true;
  }

  bool close() {
    const Frame f = std::move(frames_.back());
    frames_.pop_back();
    values[f.pointer] = Span{f.begin, consumed_ - 1};
    done_value();
    return true;
  }

  [[noreturn]] void fail(Span s, const std::string& ptr, const std::string& expected, const std::string& found) const {
    const TextPosition b = lines_.at(s.begin), e = lines_.at(s.end);
    throw LoadError(file_, b.line, b.column, e.line == b.line ? e.column : b.column, ptr, expected, found);
  }

  std::string_view text_;
  const std::string& file_;
  const LineIndex& lines_;
  const std::size_t& consumed_;
  std::size_t anchor_ = 0;
  std::vector<Frame> frames_;
};

// ---------------------------------------------------------------------------------------------------
// Mapping the DOM onto FlightPlan.

/// A closed or open interval of accepted numbers.
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_closed = true;
  bool hi_closed = true;
  bool contains(double x) const {
    return (lo_closed ? x >= lo : x > lo) && (hi_closed ? x <= hi : x < hi);
  }
};

std::string number_text(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", x);
  return buf;
}

std::string describe(const Range& r) {
  const bool has_lo = std::isfinite(r.lo), has_hi = std::isfinite(r.hi);
  if (has_lo && has_hi)
    return std::string("a number in ") + (r.lo_closed ? "[" : "(") + number_text(r.lo) + ", " + number_text(r.hi) +
           (r.hi_closed ? "]" : ")");
  if (has_lo) return std::string("a number ") + (r.lo_closed ? ">= " : "> ") + number_text(r.lo);
  if (has_hi) return std::string("a number ") + (r.hi_closed ? "<= " : "< ") + number_text(r.hi);
  return "a number";
}

Range closed(double lo, double hi) { return Range{lo, hi, true, true}; }
Range positive(double hi = std::numeric_limits<double>::infinity(), bool hi_closed = true) {
  return Range{0.0, hi, false, hi_closed};
}
Range at_least(double lo) { return Range{lo, std::numeric_limits<double>::infinity(), true, true}; }

const Range latitude = closed(-90.0, 90.0);
const Range longitude = closed(-180.0, 360.0);
const Range altitude_ft = closed(-2000.0, 100000.0);
const Range course_deg = closed(0.0, 360.0);
const Range flight_level = positive(1000.0);

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> d(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) d[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = d[0];
    d[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = d[j];
      d[j] = std::min({d[j] + 1, d[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return d[b.size()];
}

std::size_t common_subsequence(const std::string& a, const std::string& b) {
  std::vector<std::size_t> d(b.size() + 1, 0);
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = 0;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = d[j];
      d[j] = a[i - 1] == b[j - 1] ? diag + 1 : std::max(d[j], d[j - 1]);
      diag = up;
    }
  }
  return d[b.size()];
}

/// The text, file name and positions shared by the readers of the parts.
class Context {
 public:
  Context(std::string_view text, const std::string& file, const LineIndex& lines, const PositionRecorder& rec)
      : text_(text), file_(file), lines_(lines), rec_(rec) {}

  /// Error at the value of `ptr` (or at its nearest ancestor when absent).
  [[noreturn]] void fail(const std::string& ptr, const std::string& expected, const std::string& found) const {
    fail_at(value_span(ptr), ptr, expected, found);
  }
  /// Error at the key of `ptr`.
  [[noreturn]] void fail_key(const std::string& ptr, const std::string& expected, const std::string& found) const {
    auto it = rec_.keys.find(ptr);
    fail_at(it != rec_.keys.end() ? it->second : value_span(ptr), ptr, expected, found);
  }
  /// The value of `ptr` as written (shortened; "{...}" or "[...]" when it spans lines).
  std::string source(const std::string& ptr) const {
    const Span s = value_span(ptr);
    std::string_view t = text_.substr(s.begin, s.end - s.begin + 1);
    if (!t.empty() && (t.front() == '{' || t.front() == '[') && t.find('\n') != std::string_view::npos)
      return t.front() == '{' ? "{...}" : "[...]";
    std::string out = detail::printable(t.substr(0, 40));
    if (t.size() > 40) out += "...";
    return out;
  }

 private:
  Span value_span(std::string ptr) const {
    while (true) {
      if (auto it = rec_.values.find(ptr); it != rec_.values.end()) return it->second;
      if (ptr.empty()) return {};
      ptr.erase(ptr.rfind('/'));
    }
  }
  [[noreturn]] void fail_at(Span s, const std::string& ptr, const std::string& expected, const std::string& found) const {
    const TextPosition b = lines_.at(s.begin), e = lines_.at(s.end);
    throw LoadError(file_, b.line, b.column, e.line == b.line ? e.column : b.column, ptr, expected, found);
  }

  std::string_view text_;
  const std::string& file_;
  const LineIndex& lines_;
  const PositionRecorder& rec_;
};

/// One JSON object of the plan: its known keys checked, its fields read with their checks.
class Object {
 public:
  Object(const Context& cx, const json& j, std::string ptr, const std::string& what, std::vector<std::string> known)
      : cx_(cx), j_(j), ptr_(std::move(ptr)) {
    if (!j.is_object()) cx.fail(ptr_, what + " (a JSON object)", cx.source(ptr_));
    for (const auto& [k, v] : j.items()) {
      (void)v;
      if (std::find(known.begin(), known.end(), k) != known.end()) continue;
      std::string list, closest;
      std::size_t best = std::numeric_limits<std::size_t>::max(), best_common = 0;
      for (const auto& n : known) {
        list += (list.empty() ? "" : ", ") + n;
        const std::size_t d = edit_distance(k, n), common = common_subsequence(k, n);
        if (d < best || (d == best && common > best_common)) best = d, best_common = common, closest = n;
      }
      std::string expected = "one of the fields " + list;
      if (best <= std::max<std::size_t>(2, closest.size() / 3)) expected += " (did you mean '" + closest + "'?)";
      cx.fail_key(child(k), expected, "unknown field '" + k + "'");
    }
  }

  const std::string& pointer() const { return ptr_; }
  std::string child(const std::string& key) const { return ptr_ + "/" + escape_token(key); }
  bool has(const std::string& key) const { return j_.contains(key); }
  const json& at(const std::string& key) const { return j_.at(key); }

  /// Error for a required field that is absent: `expected (what, required)`.
  [[noreturn]] void missing(const std::string& key, const std::string& expected, const std::string& what) const {
    cx_.fail(child(key), expected + " (" + what + ", required)", "nothing (missing)");
  }

  double number(const std::string& key, const Range& r, const std::string& what) const {
    if (!has(key)) missing(key, describe(r), what);
    return checked_number(key, r, what);
  }
  double number_or(const std::string& key, const Range& r, const std::string& what, double fallback) const {
    return has(key) ? checked_number(key, r, what) : fallback;
  }
  std::string text(const std::string& key, const std::string& what, bool required, bool non_empty = false) const {
    if (!has(key)) {
      if (required) missing(key, "a string", what);
      return {};
    }
    const json& v = at(key);
    if (!v.is_string()) cx_.fail(child(key), "a string (" + what + ")", cx_.source(child(key)));
    std::string s = v.get<std::string>();
    if (non_empty && s.empty()) cx_.fail(child(key), "a non-empty string (" + what + ")", cx_.source(child(key)));
    return s;
  }
  bool boolean_or(const std::string& key, const std::string& what, bool fallback) const {
    if (!has(key)) return fallback;
    const json& v = at(key);
    if (!v.is_boolean()) cx_.fail(child(key), "true or false (" + what + ")", cx_.source(child(key)));
    return v.get<bool>();
  }

 private:
  double checked_number(const std::string& key, const Range& r, const std::string& what) const {
    const json& v = at(key);
    const std::string expected = describe(r) + " (" + what + ")";
    if (!v.is_number()) cx_.fail(child(key), expected, cx_.source(child(key)));
    const double x = v.get<double>();
    if (!std::isfinite(x) || !r.contains(x)) cx_.fail(child(key), expected, cx_.source(child(key)));
    return x;
  }

  const Context& cx_;
  const json& j_;
  std::string ptr_;
};

/// Same point within 1e-9 deg (longitudes modulo 360; any longitude at a pole).
bool same_point(double lat1, double lon1, double lat2, double lon2) {
  constexpr double eps = 1e-9;
  if (std::abs(lat1 - lat2) > eps) return false;
  if (std::abs(std::abs(lat1) - 90.0) <= eps) return true;
  return std::abs(std::remainder(lon1 - lon2, 360.0)) <= eps;
}

Airfield read_airfield(const Context& cx, const json& root, const std::string& key, const std::string& what) {
  if (!root.contains(key)) cx.fail("/" + key, what + " (a JSON object with lat and lon, required)", "nothing (missing)");
  Object o(cx, root.at(key), "/" + key, what, {"name", "lat", "lon", "elevation_ft"});
  Airfield a;
  a.name = o.text("name", "name of the field", false);
  a.lat_deg = o.number("lat", latitude, "latitude, deg");
  a.lon_deg = o.number("lon", longitude, "longitude, deg");
  a.elevation_m = units::ft_to_m(o.number_or("elevation_ft", altitude_ft, "field elevation, ft", 0.0));
  return a;
}

HoldingPattern read_hold(const Context& cx, const json& j, const std::string& ptr) {
  Object o(cx, j, ptr, "a holding", {"inbound_course_deg", "direction", "laps", "leg_time_s"});
  HoldingPattern h;
  h.inbound_course_deg = o.number("inbound_course_deg", course_deg, "true course of the inbound leg, deg");
  if (o.has("direction")) {
    const std::string d = o.text("direction", "\"right\" or \"left\"", false);
    if (d != "right" && d != "left") cx.fail(o.child("direction"), "\"right\" or \"left\"", cx.source(o.child("direction")));
    h.right_turns = d == "right";
  }
  if (o.has("laps")) {
    const json& v = o.at("laps");  // a non-negative JSON integer is stored unsigned
    if (!v.is_number_unsigned() || v.get<json::number_unsigned_t>() < 1 ||
        v.get<json::number_unsigned_t>() > static_cast<json::number_unsigned_t>(std::numeric_limits<int>::max()))
      cx.fail(o.child("laps"), "an integer >= 1 (number of laps)", cx.source(o.child("laps")));
    h.laps = static_cast<int>(v.get<json::number_unsigned_t>());
  }
  h.leg_time_s = o.number_or("leg_time_s", positive(), "time of each straight leg, s", -1.0);
  return h;
}

Waypoint read_waypoint(const Context& cx, const json& j, const std::string& ptr) {
  Object o(cx, j, ptr, "a waypoint",
           {"name", "lat", "lon", "fly_over", "alt_ft", "alt_ft_min", "alt_ft_max", "cas_kt_max", "mach_max", "cruise_fl",
            "hold"});
  Waypoint w;
  w.name = o.text("name", "name of the waypoint", true);
  w.lat_deg = o.number("lat", latitude, "latitude, deg");
  w.lon_deg = o.number("lon", longitude, "longitude, deg");
  w.fly_over = o.boolean_or("fly_over", "overflown or fly-by", false);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double at = o.number_or("alt_ft", altitude_ft, "altitude constraint 'at', ft", nan);
  const double lo = o.number_or("alt_ft_min", altitude_ft, "altitude constraint 'at or above', ft", nan);
  const double hi = o.number_or("alt_ft_max", altitude_ft, "altitude constraint 'at or below', ft", nan);
  if (!std::isnan(at)) {
    for (const char* k : {"alt_ft_min", "alt_ft_max"})
      if (o.has(k))
        cx.fail_key(o.child(k), std::string("no ") + k + " with alt_ft (an 'at' constraint excludes the others)",
                    std::string(k) + " with alt_ft " + number_text(at));
  }
  if (!std::isnan(lo) && !std::isnan(hi) && lo > hi)
    cx.fail(o.child("alt_ft_max"), "a number >= alt_ft_min " + number_text(lo) + " (altitude constraint 'at or below', ft)",
            cx.source(o.child("alt_ft_max")));
  w.alt_m = units::ft_to_m(at);
  w.alt_min_m = units::ft_to_m(lo);
  w.alt_max_m = units::ft_to_m(hi);
  w.cas_max_mps = units::kt_to_mps(o.number_or("cas_kt_max", positive(1000.0), "CAS limit, kt", nan));
  w.mach_max = o.number_or("mach_max", positive(1.0, false), "Mach limit", nan);
  w.cruise_h_m = units::fl_to_m(o.number_or("cruise_fl", flight_level, "new cruise flight level", nan));
  if (o.has("hold")) w.hold = read_hold(cx, o.at("hold"), o.child("hold"));
  return w;
}

FlightPlan read_plan(const Context& cx, const json& root) {
  Object o(cx, root, "", "a flight plan",
           {"aircraft", "mass_kg", "cruise_fl", "isa_dev_K", "wind", "departure", "destination", "route"});
  FlightPlan p;
  p.aircraft = o.text("aircraft", "aircraft type code", true, true);
  p.mass_kg = o.number_or("mass_kg", positive(), "take-off mass, kg", -1.0);
  p.cruise_h_m = units::fl_to_m(o.number("cruise_fl", flight_level, "requested cruise flight level"));
  p.isa_dev_K = o.number_or("isa_dev_K", closed(-100.0, 100.0), "temperature deviation from ISA, K", 0.0);
  if (o.has("wind")) {
    Object w(cx, o.at("wind"), "/wind", "a uniform wind", {"from_deg", "speed_kt"});
    UniformWind u;
    u.from_deg = w.number("from_deg", course_deg, "direction the wind blows from, deg");
    u.speed_mps = units::kt_to_mps(w.number("speed_kt", at_least(0.0), "wind speed, kt"));
    p.wind = u;
  }
  p.departure = read_airfield(cx, root, "departure", "the departure field");
  p.destination = read_airfield(cx, root, "destination", "the destination field");
  if (o.has("route")) {
    const json& r = o.at("route");
    if (!r.is_array()) cx.fail("/route", "an array of waypoints", cx.source("/route"));
    for (std::size_t i = 0; i < r.size(); ++i) {
      const std::string ptr = "/route/" + std::to_string(i);
      Waypoint w = read_waypoint(cx, r[i], ptr);
      if (w.hold && same_point(w.lat_deg, w.lon_deg, p.destination.lat_deg, p.destination.lon_deg))
        cx.fail(ptr + "/hold", "no holding at the destination (hold at a fix before it)",
                "a holding at " + number_text(w.lat_deg) + ", " + number_text(w.lon_deg));
      p.route.push_back(std::move(w));
    }
  }
  // Consecutive points of departure, route..., destination must differ: a leg of zero length has no course.
  double lat = p.departure.lat_deg, lon = p.departure.lon_deg;
  std::string prev = "/departure";
  auto next = [&](double la, double lo, const std::string& ptr) {
    if (same_point(lat, lon, la, lo))
      cx.fail(ptr, "a point other than the previous one (" + prev + "): a leg of zero length has no course",
              "the same position " + number_text(la) + ", " + number_text(lo));
    lat = la, lon = lo, prev = ptr;
  };
  for (std::size_t i = 0; i < p.route.size(); ++i)
    next(p.route[i].lat_deg, p.route[i].lon_deg, "/route/" + std::to_string(i));
  next(p.destination.lat_deg, p.destination.lon_deg, "/destination");
  return p;
}

}  // namespace

LoadedFlightPlan parse_flight_plan(std::string_view text, const std::string& file_name) {
  const LineIndex lines(text);
  std::size_t consumed = 0;
  PositionRecorder rec(text, file_name, lines, consumed);
  const char* base = text.data();
  json::sax_parse(CountingIterator(base, base, &consumed), CountingIterator(base + text.size(), base, &consumed), &rec);
  const json root = json::parse(text.begin(), text.end());
  const Context cx(text, file_name, lines, rec);
  LoadedFlightPlan out;
  out.plan = read_plan(cx, root);
  out.file = file_name;
  for (const auto& [ptr, span] : rec.values) out.positions[ptr] = lines.at(span.begin);
  return out;
}

LoadedFlightPlan read_flight_plan(const std::filesystem::path& file) {
  return parse_flight_plan(read_file(file), file.string());
}

}  // namespace badatp
