#include "tool_support.hpp"

#include <cctype>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <random>
#include <system_error>

#include "badatp/loader.hpp"
#include "embedded_data.hpp"

namespace badatp::tools {

void write_file_atomic(const std::filesystem::path& path, const std::string& text) {
  namespace fs = std::filesystem;
  const fs::path dir = path.has_parent_path() ? path.parent_path() : fs::path(".");
  {
    // A device or FIFO (/dev/stdout, /dev/null, /dev/full): write in place. Renaming a temporary
    // file over it would replace the device node with a regular file (issue 7).
    std::error_code sec;
    const fs::file_status st = fs::status(path, sec);
    if (!sec && fs::exists(st) && !fs::is_regular_file(st) && !fs::is_directory(st)) {
      std::ofstream out(path, std::ios::binary);
      if (!out) throw std::runtime_error(path.string() + ": cannot open for writing");
      out.write(text.data(), static_cast<std::streamsize>(text.size()));
      out.flush();
      if (!out) throw std::runtime_error(path.string() + ": write failed (disk full?); output incomplete");
      return;
    }
  }
  std::random_device rd;
  const fs::path tmp = dir / ("." + path.filename().string() + ".tmp" + std::to_string(rd()));
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error(path.string() + ": cannot create output file in '" + dir.string() + "'");
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    out.flush();
    if (!out) {
      out.close();
      std::error_code ec;
      fs::remove(tmp, ec);
      throw std::runtime_error(path.string() + ": write failed (disk full?); no output file written");
    }
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    std::error_code ec2;
    fs::remove(tmp, ec2);
    throw std::runtime_error(path.string() + ": cannot rename temporary file into place: " + ec.message());
  }
}

std::string today() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%b %d %Y", &tm);
  return buf;
}

void check_date(const std::string& d) {
  static const char* const months[] = {"Jan", "Feb", "Mar", "Apr", "May", "Jun",
                                       "Jul", "Aug", "Sep", "Oct", "Nov", "Dec"};
  bool ok = d.size() == 11 && d[3] == ' ' && d[6] == ' ';
  if (ok) {
    bool month = false;
    for (const char* m : months) month = month || d.compare(0, 3, m) == 0;
    ok = month;
    for (int i : {4, 5, 7, 8, 9, 10}) ok = ok && d[static_cast<std::size_t>(i)] >= '0' && d[static_cast<std::size_t>(i)] <= '9';
  }
  if (!ok) throw UsageError("--date: expected \"Mon DD YYYY\" (e.g. \"Nov 17 2020\"), found \"" + d + "\"");
}

namespace {
const char* embedded(const char* name) {
  for (const auto& f : embedded_files())
    if (std::string(f.name) == name) return f.text;
  throw std::logic_error(std::string("embedded file missing: ") + name);
}
}  // namespace

AircraftModel embedded_a306() {
  return AircraftModel{parse_opf(embedded("A306__.OPF"), "<embedded data/A306__.OPF>"),
                       parse_apf(embedded("A306__.APF"), "<embedded data/A306__.APF>")};
}

std::vector<LoadedModel> load_models(const std::string& dir, std::vector<std::string> codes, bool all,
                                     Globals& globals) {
  std::vector<LoadedModel> out;
  if (dir.empty()) {
    if (all) throw UsageError("--all needs --bada-dir DIR");
    globals = embedded_globals();
    if (codes.empty()) codes.push_back("A306");
    for (const auto& c : codes) {
      std::string u = c;
      for (auto& ch : u) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
      if (u != "A306" && u != "A306__")
        throw UsageError("unknown aircraft code '" + c +
                         "': without --bada-dir only the embedded A306 (manual example) is available; closest known: A306");
      out.push_back(LoadedModel{"A306__", embedded_a306()});
    }
    return out;
  }
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) throw UsageError("--bada-dir: '" + dir + "' is not a readable directory");
  Database db = [&] {
    try {
      return Database::open(dir);
    } catch (const LoadError& e) {
      throw UsageError(e.what());
    }
  }();
  globals = db.globals();
  if (all) {
    if (!codes.empty()) throw UsageError("--all and --aircraft exclude each other");
    for (const auto& m : db.models()) codes.push_back(m.stem);
  } else if (codes.empty()) {
    throw UsageError("--bada-dir given without --aircraft CODE");
  }
  for (const auto& c : codes) {
    Resolution r;
    try {
      r = db.resolve(c);
    } catch (const LoadError& e) {
      throw UsageError(e.what());
    }
    out.push_back(LoadedModel{r.stem, db.load(r.stem)});
  }
  return out;
}

Globals embedded_globals() { return to_globals(parse_gpf(embedded("BADA.GPF"), "<embedded data/BADA.GPF>")); }

}  // namespace badatp::tools
