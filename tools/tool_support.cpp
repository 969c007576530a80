#include "tool_support.hpp"

#include "badatp/loader/table_writer.hpp"

#include <CLI/CLI.hpp>

#include <cctype>
#include <charconv>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <iostream>
#include <random>
#include <string_view>
#include <system_error>

#include "badatp/loader.hpp"
#include "embedded_data.hpp"

namespace badatp::tools {

void print_error(const std::string& tool, const std::string& message) {
  std::cerr << tool << ": error: " << message << "\n";
}

int run_tool(CLI::App& app, int argc, char** argv, const std::function<int()>& body) {
  const auto fail = [&](const std::string& message, int status) {
    print_error(app.get_name(), message);
    return status;
  };
  try {
    app.parse(argc, argv);
    return body();
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    return fail(std::string(e.what()) + "\nRun with --help for more information.", 2);
  } catch (const UsageError& e) {
    return fail(e.what(), 2);
  } catch (const std::invalid_argument& e) {
    return fail(e.what(), 2);
  } catch (const std::exception& e) {  // LoadError, PredictionError, write errors
    return fail(e.what(), 1);
  }
}

void write_file_atomic(const std::filesystem::path& path, const std::string& text) {
  namespace fs = std::filesystem;
  const fs::path dir = path.has_parent_path() ? path.parent_path() : fs::path(".");
  {
    // A device or FIFO (/dev/stdout, /dev/null, /dev/full): write in place. Renaming a temporary
    // file over it would replace the device node with a regular file (the tools write to /dev/stdout).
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

std::string today() { return table_date_today(); }

std::string date_error(const std::string& d) { return table_date_error(d); }

Database open_bada_dir(const std::string& dir) {
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) throw UsageError("--bada-dir: '" + dir + "' is not a readable directory");
  return as_usage_error([&] { return Database::open(dir); });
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
  const Database db = open_bada_dir(dir);
  globals = db.globals();
  if (all) {
    if (!codes.empty()) throw UsageError("--all and --aircraft exclude each other");
    for (const auto& m : db.models()) codes.push_back(m.stem);
  } else if (codes.empty()) {
    throw UsageError("--bada-dir given without --aircraft CODE");
  }
  for (const auto& c : codes) {
    const Resolution r = as_usage_error([&] { return db.resolve(c); });
    out.push_back(LoadedModel{r.stem, db.load(r.stem)});
  }
  return out;
}

Globals embedded_globals() { return to_globals(parse_gpf(embedded("BADA.GPF"), "<embedded data/BADA.GPF>")); }

}  // namespace badatp::tools
