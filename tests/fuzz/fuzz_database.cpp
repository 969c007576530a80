// libFuzzer harness: a whole BADA directory. The input is split into files at lines
// "@@@ <NAME>" (NAME: letters, digits, '_', '.', '-'; at most 32 characters; at most 16 files);
// they are written into a private temporary directory, which is opened with Database::open. Every
// model is loaded and its performance table computed (ISA/Bada37 and ISA+20/PressureAltitude):
// every number must be finite. Codes known to the database are resolved.
#include <stdlib.h>  // mkdtemp

#include <filesystem>
#include <fstream>
#include <cctype>
#include <map>

#include "harness.hpp"

namespace fs = std::filesystem;

namespace {

fs::path& work_dir_storage() {
  static fs::path d;
  return d;
}

void remove_work_dir() {
  std::error_code ec;
  if (!work_dir_storage().empty()) fs::remove_all(work_dir_storage(), ec);
}

const fs::path& work_dir() {
  fs::path& d = work_dir_storage();
  if (d.empty()) {
    std::string tmpl = (fs::temp_directory_path() / "badatp_fuzz_db_XXXXXX").string();
    if (!mkdtemp(tmpl.data())) badatp_fuzz::violation("database", "harness: mkdtemp failed");
    d = tmpl;
    std::atexit(remove_work_dir);
  }
  return d;
}

bool valid_name(const std::string& n) {
  if (n.empty() || n.size() > 32 || n[0] == '.') return false;
  for (unsigned char c : n)
    if (!(std::isalnum(c) || c == '_' || c == '.' || c == '-')) return false;
  return true;
}

/// The files of an input: name -> content (a later section of the same name replaces it).
std::map<std::string, std::string> split_files(const std::string& in) {
  std::map<std::string, std::string> files;
  std::string* cur = nullptr;
  std::size_t pos = 0;
  while (pos < in.size()) {
    std::size_t end = in.find('\n', pos);
    const std::size_t next = end == std::string::npos ? in.size() : end + 1;
    const std::string line = in.substr(pos, (end == std::string::npos ? in.size() : end) - pos);
    if (line.compare(0, 4, "@@@ ") == 0) {
      std::string name = line.substr(4);
      while (!name.empty() && (name.back() == '\r' || name.back() == ' ')) name.pop_back();
      cur = nullptr;
      if (valid_name(name) && (files.count(name) || files.size() < 16)) {
        cur = &files[name];
        cur->clear();
      }
    } else if (cur) {
      cur->append(in, pos, next - pos);
    }
    pos = next;
  }
  return files;
}

void check_model(const badatp::Database& db, const std::string& stem) {
  const badatp::LoadedModel lm = db.load_checked(stem);
  for (const auto& w : lm.warnings) (void)w.to_string();
  badatp::TableOptions isa;
  badatp_fuzz::check_table(badatp::performance_table(lm.model, db.globals(), isa), "database", stem + " ISA");
  badatp::TableOptions hot;
  hot.env.dT_isa_K = 20;
  hot.env.model = badatp::AtmosphereModel::PressureAltitude;
  badatp_fuzz::check_table(badatp::performance_table(lm.model, db.globals(), hot), "database", stem + " ISA+20");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const fs::path& dir = work_dir();
  {
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(dir, ec)) fs::remove_all(e.path(), ec);
  }
  for (const auto& [name, text] : split_files(badatp_fuzz::as_text(data, size))) {
    std::ofstream out(dir / name, std::ios::binary);
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    if (!out) badatp_fuzz::violation("database", "harness: cannot write " + (dir / name).string());
  }
  return badatp_fuzz::run("database", [&] {
    const badatp::Database db = badatp::Database::open(dir);
    for (const auto& m : db.models()) {
      try {
        check_model(db, m.stem);
      } catch (const badatp::LoadError&) {
        // a model that does not load is an accepted outcome; the others still get checked
      }
    }
    const auto codes = db.known_codes();
    for (std::size_t i = 0; i < codes.size() && i < 64; ++i) {
      try {
        (void)db.resolve(codes[i]);
      } catch (const badatp::LoadError&) {
      }
    }
    (void)db.resolve("ZZZZ-not-a-code");
  });
}
