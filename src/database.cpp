// A BADA 3 release directory: BADA.GPF, synonym files and the OPF/APF files of each model.
#include "badatp/loader/database.hpp"

#include <algorithm>
#include <map>
#include <optional>
#include <set>

#include "badatp/loader/apf.hpp"
#include "badatp/loader/opf.hpp"
#include "fields.hpp"

namespace badatp {
namespace {
using detail::upper;

std::string strip_underscores(std::string s) {
  while (!s.empty() && s.back() == '_') s.pop_back();
  return s;
}

std::string trim_upper(const std::string& s) { return upper(std::string(detail::trim(s))); }

/// The model whose stem is `u` (upper case), or none.
const ModelFiles* find_model(const std::vector<ModelFiles>& models, const std::string& u) {
  for (const auto& m : models)
    if (upper(m.stem) == u) return &m;
  return nullptr;
}
}  // namespace

const char* to_string(ResolvedBy r) noexcept {
  switch (r) {
    case ResolvedBy::FileStem: return "file stem";
    case ResolvedBy::PaddedStem: return "file stem without trailing underscores";
    case ResolvedBy::SynonymNew: return "ICAO designator in SYNONYM.NEW";
    case ResolvedBy::SynonymLst: return "designator in SYNONYM.LST";
    case ResolvedBy::SynonymAll: return "ICAO designator in SYNONYM_ALL.LST";
    case ResolvedBy::OldCode: return "old ICAO code";
  }
  return "?";
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

Database Database::open(const std::filesystem::path& dir) {
  std::error_code ec;
  if (!std::filesystem::exists(dir, ec)) throw LoadError(dir.string(), "no such directory");
  if (!std::filesystem::is_directory(dir, ec)) throw LoadError(dir.string(), "not a directory, expected a BADA release directory");
  Database db;
  db.dir_ = dir;
  std::filesystem::path gpf, syn_new, syn_lst, syn_all;
  std::map<std::string, ModelFiles> by_stem;  // key: upper-case stem
  std::filesystem::directory_iterator it(dir, ec), end;
  if (ec) throw LoadError(dir.string(), "cannot list directory: " + ec.message());
  for (; it != end; it.increment(ec)) {
    if (ec) throw LoadError(dir.string(), "cannot list directory: " + ec.message());
    const auto& p = it->path();
    std::error_code ec2;
    if (!it->is_regular_file(ec2) && !it->is_symlink(ec2)) continue;
    const std::string name = upper(p.filename().string());
    if (name == "BADA.GPF") gpf = p;
    else if (name == "SYNONYM.NEW") syn_new = p;
    else if (name == "SYNONYM.LST") syn_lst = p;
    else if (name == "SYNONYM_ALL.LST") syn_all = p;
    else {
      const std::string ext = upper(p.extension().string());
      if (ext != ".OPF" && ext != ".APF" && ext != ".PTF" && ext != ".PTD") continue;
      const std::string stem = p.stem().string();
      auto& m = by_stem[upper(stem)];
      if (ext == ".OPF") {
        m.opf = p;
        m.stem = stem;
      } else if (ext == ".APF") m.apf = p;
      else if (ext == ".PTF") m.ptf = p;
      else m.ptd = p;
      if (m.stem.empty()) m.stem = stem;
    }
  }
  if (gpf.empty())
    throw LoadError(dir.string(), "BADA.GPF", "directory has no BADA.GPF (global parameters, BADA 3.7 section 6.8)", {});
  db.gpf_ = load_gpf(gpf);
  db.globals_ = to_globals(db.gpf_, &db.globals_notes_);
  if (!syn_new.empty()) db.synonyms_.push_back(parse_synonym_new(read_file(syn_new), syn_new.string()));
  if (!syn_lst.empty()) db.synonyms_.push_back(parse_synonym_lst(read_file(syn_lst), syn_lst.string()));
  if (!syn_all.empty()) db.synonyms_.push_back(parse_synonym_all(read_file(syn_all), syn_all.string()));
  for (auto& [k, m] : by_stem)
    if (!m.opf.empty()) db.models_.push_back(m);
  std::sort(db.models_.begin(), db.models_.end(), [](const ModelFiles& a, const ModelFiles& b) { return upper(a.stem) < upper(b.stem); });
  return db;
}

const ModelFiles* Database::find_stem(const std::string& u) const { return find_model(models_, u); }

std::vector<std::string> Database::known_codes() const {
  std::set<std::string> s;
  for (const auto& m : models_) {
    s.insert(upper(m.stem));
    if (auto x = strip_underscores(upper(m.stem)); !x.empty()) s.insert(x);
  }
  for (const auto& f : synonyms_)
    for (const auto& e : f.entries) {
      if (!e.code.empty()) s.insert(upper(e.code));
      if (!e.old_code.empty()) s.insert(upper(e.old_code));
      for (const auto& x : e.synonyms) s.insert(upper(x));
      for (const auto& x : e.history) s.insert(upper(x));
    }
  return {s.begin(), s.end()};
}

namespace {

/// The code as looked up: trimmed, upper case, without the extension of a file name ("J2M___.OPF").
std::string lookup_key(const std::string& code) {
  std::string u = trim_upper(code);
  for (const char* ext : {".OPF", ".APF", ".PTF", ".PTD"})
    if (u.size() > 4 && u.compare(u.size() - 4, 4, ext) == 0) u.resize(u.size() - 4);
  return u;
}

Resolution resolution(const std::string& query, const ModelFiles& m, ResolvedBy how, std::string via) {
  Resolution r;
  r.query = query;
  r.stem = m.stem;
  r.how = how;
  r.via = std::move(via);
  r.files = m;
  return r;
}

/// A synonym-file entry that names the code, and how it does.
struct SynonymMatch {
  const SynonymFile* file;
  const SynonymEntry* entry;
  ResolvedBy how;
};

/// The code as a designator: SYNONYM.NEW, then SYNONYM.LST (its equivalences too), then SYNONYM_ALL.LST.
std::optional<SynonymMatch> find_designator(const std::vector<SynonymFile>& synonyms, const std::string& u) {
  static const SynonymFormat order[] = {SynonymFormat::New, SynonymFormat::Lst, SynonymFormat::All};
  for (auto fmt : order)
    for (const auto& f : synonyms) {
      if (f.format != fmt) continue;
      const ResolvedBy how = fmt == SynonymFormat::New   ? ResolvedBy::SynonymNew
                             : fmt == SynonymFormat::Lst ? ResolvedBy::SynonymLst
                                                         : ResolvedBy::SynonymAll;
      for (const auto& e : f.entries) {
        if (upper(e.code) == u) return SynonymMatch{&f, &e, how};
        if (fmt == SynonymFormat::Lst)
          for (const auto& s : e.synonyms)
            if (s == u) return SynonymMatch{&f, &e, ResolvedBy::SynonymLst};
      }
    }
  return std::nullopt;
}

/// The code as an old ICAO code: SYNONYM.NEW's old-code column or a SYNONYM_ALL.LST history column.
std::optional<SynonymMatch> find_old_code(const std::vector<SynonymFile>& synonyms, const std::string& u) {
  for (const auto& f : synonyms)
    for (const auto& e : f.entries) {
      if (!e.old_code.empty() && upper(e.old_code) == u) return SynonymMatch{&f, &e, ResolvedBy::OldCode};
      for (const auto& h : e.history)
        if (h == u) return SynonymMatch{&f, &e, ResolvedBy::OldCode};
    }
  return std::nullopt;
}

/// The model whose stem without trailing underscores is the code's ("F50" -> "F50___").
const ModelFiles* find_padded_stem(const std::vector<ModelFiles>& models, const std::string& u) {
  for (const auto& m : models)
    if (strip_underscores(upper(m.stem)) == strip_underscores(u) && !strip_underscores(u).empty()) return &m;
  return nullptr;
}

/// An unknown code: the error, with the closest known codes (by edit distance) as suggestions.
[[noreturn]] void unknown_code(const std::string& dir, const std::string& code, const std::string& u,
                               const std::vector<std::string>& known) {
  std::vector<std::pair<std::size_t, std::string>> scored;
  for (const auto& k : known) scored.emplace_back(edit_distance(u, k), k);
  std::sort(scored.begin(), scored.end());
  std::vector<std::string> best;
  for (const auto& [d, k] : scored) {
    if (best.size() >= 5) break;
    if (!best.empty() && d > scored.front().first + 1) break;
    best.push_back(k);
  }
  std::string msg = "unknown aircraft code '" + code + "'";
  if (!best.empty()) {
    msg += "; closest known codes: ";
    for (std::size_t i = 0; i < best.size(); ++i) msg += (i ? ", " : "") + best[i];
  }
  throw LoadError(dir, "aircraft code", msg, best);
}

}  // namespace

Resolution Database::resolve(const std::string& code) const {
  const std::string u = lookup_key(code);
  if (u.empty()) throw LoadError(dir_.string(), "aircraft code", "empty aircraft code", {});
  if (const auto* m = find_stem(u)) return resolution(code, *m, ResolvedBy::FileStem, "");
  // An entry of a synonym file resolves to its model, which must be in the directory.
  auto via_entry = [&](const SynonymMatch& s) -> Resolution {
    const std::string via = std::filesystem::path(s.file->file).filename().string() + ":" + std::to_string(s.entry->line);
    if (const auto* m = find_stem(upper(s.entry->file))) return resolution(code, *m, s.how, via);
    throw LoadError(dir_.string(), "aircraft code",
                    "'" + code + "' maps to model '" + s.entry->file + "' (" + via + ") but " + s.entry->file +
                        ".OPF is not in the directory",
                    {});
  };
  // Synonym designators, then stems without underscores, then old codes.
  if (const auto s = find_designator(synonyms_, u)) return via_entry(*s);
  if (const auto* m = find_padded_stem(models_, u)) return resolution(code, *m, ResolvedBy::PaddedStem, "");
  if (const auto s = find_old_code(synonyms_, u)) return via_entry(*s);
  unknown_code(dir_.string(), code, u, known_codes());
}

LoadedModel Database::load_checked(const std::string& code) const {
  LoadedModel out;
  out.resolution = resolve(code);
  const auto& f = out.resolution.files;
  if (f.apf.empty())
    throw LoadError(f.opf.string(), "APF", "model '" + f.stem + "' has an OPF but no APF file in the directory", {});
  out.model.opf = parse_opf(read_file(f.opf), f.opf.string(), out.warnings);
  out.model.apf = parse_apf(read_file(f.apf), f.apf.string(), out.warnings);
  for (const auto& s : out.model.apf.speeds)
    if (!s.model.empty() && upper(s.model) != upper(out.model.opf.actype)) {
      out.warnings.push_back(LoadWarning{f.apf.string(), 0, 93, 98, "model",
                                         "APF " + s.mass_class + " line names model '" + s.model + "', the OPF is '" +
                                             out.model.opf.actype + "'"});
      break;
    }
  return out;
}

AircraftModel Database::load(const std::string& code) const { return load_checked(code).model; }

}  // namespace badatp
