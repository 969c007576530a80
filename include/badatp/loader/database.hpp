// badatp loader: a BADA 3 release directory (BADA.GPF, synonym files, OPF/APF per model).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "badatp/loader/error.hpp"
#include "badatp/loader/gpf.hpp"
#include "badatp/loader/synonym.hpp"
#include "badatp/model.hpp"

namespace badatp {

/// How a code was resolved.
enum class ResolvedBy {
  FileStem,        ///< the code is a file stem ("J2M___"), case-insensitive
  PaddedStem,      ///< the stem without its trailing underscores ("F50" -> "F50___")
  SynonymNew,      ///< ICAO designator in SYNONYM.NEW
  SynonymLst,      ///< ICAO designator (or equivalence) in SYNONYM.LST
  SynonymAll,      ///< ICAO designator in SYNONYM_ALL.LST
  OldCode,         ///< old ICAO code: SYNONYM.NEW old-code column or a SYNONYM_ALL.LST history column
};
const char* to_string(ResolvedBy r) noexcept;

/// The files of one model in the directory.
struct ModelFiles {
  std::string stem;                    ///< as spelt by the OPF file name, without extension
  std::filesystem::path opf, apf, ptf, ptd;  ///< empty when absent
};

/// Result of Database::resolve.
struct Resolution {
  std::string query;    ///< the code as given
  std::string stem;     ///< model stem it resolved to
  ResolvedBy how = ResolvedBy::FileStem;
  std::string via;      ///< e.g. "SYNONYM.NEW:23" (empty for stems)
  ModelFiles files;
};

/// A loaded model with what it took to find it and the non-fatal findings.
struct LoadedModel {
  AircraftModel model;
  Resolution resolution;
  std::vector<LoadWarning> warnings;
};

class Database {
 public:
  /// Read `dir`: BADA.GPF (required), the synonym files present, and index OPF/APF/PTF/PTD files
  /// (names matched case-insensitively). LoadError if dir is not a readable directory or lacks BADA.GPF.
  static Database open(const std::filesystem::path& dir);

  const std::filesystem::path& dir() const noexcept { return dir_; }
  const Gpf& gpf() const noexcept { return gpf_; }
  const Globals& globals() const noexcept { return globals_; }
  /// Notes of the GPF mapping (parameters missing from the file, unknown parameter names).
  const std::vector<std::string>& globals_notes() const noexcept { return globals_notes_; }
  /// The synonym files read (SYNONYM.NEW, SYNONYM.LST, SYNONYM_ALL.LST, as present).
  const std::vector<SynonymFile>& synonyms() const noexcept { return synonyms_; }

  /// All models with an OPF, sorted by stem.
  const std::vector<ModelFiles>& models() const noexcept { return models_; }

  /// Resolve an aircraft code (case-insensitive, surrounding blanks ignored). Order: file stem, stem
  /// without trailing underscores, SYNONYM.NEW, SYNONYM.LST, SYNONYM_ALL.LST designator, old codes.
  /// LoadError for an unknown code (suggestions(): closest known codes by edit distance) or for a
  /// synonym whose file is not in the directory.
  Resolution resolve(const std::string& code) const;
  /// Load the OPF and APF of a code.
  AircraftModel load(const std::string& code) const;
  /// Load with the resolution and warnings (stall-speed order, APF model field mismatch, ...).
  LoadedModel load_checked(const std::string& code) const;
  /// Every code the database knows (stems, stripped stems, synonym designators, old codes), sorted, unique.
  std::vector<std::string> known_codes() const;

 private:
  std::filesystem::path dir_;
  Gpf gpf_;
  Globals globals_;
  std::vector<std::string> globals_notes_;
  std::vector<SynonymFile> synonyms_;
  std::vector<ModelFiles> models_;
  const ModelFiles* find_stem(const std::string& upper_stem) const;
};

/// Levenshtein distance (case-sensitive; callers upper-case).
std::size_t edit_distance(const std::string& a, const std::string& b);

}  // namespace badatp
