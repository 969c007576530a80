/// @file
/// @brief badatp loader: a BADA 3 release directory (BADA.GPF, synonym files, OPF/APF per model).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "badatp/loader/error.hpp"
#include "badatp/loader/gpf.hpp"
#include "badatp/loader/synonym.hpp"
#include "badatp/model/aircraft.hpp"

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
/// A description of a resolution, such as "ICAO designator in SYNONYM.NEW".
/// @param r any ResolvedBy
/// @return the description ("?" for a value outside the enum)
const char* to_string(ResolvedBy r) noexcept;

/// The files of one model in the directory.
struct ModelFiles {
  std::string stem;                    ///< as spelt by the OPF file name, without extension
  /// @var opf
  /// The OPF file (always present for a listed model).
  /// @var apf
  /// The APF file; empty when absent.
  /// @var ptf
  /// The PTF file; empty when absent.
  /// @var ptd
  /// The PTD file; empty when absent.
  std::filesystem::path opf, apf, ptf, ptd;  // empty when absent
};

/// Result of Database::resolve.
struct Resolution {
  std::string query;    ///< the code as given
  std::string stem;     ///< model stem it resolved to
  ResolvedBy how = ResolvedBy::FileStem;  ///< how the code was resolved
  std::string via;      ///< e.g. "SYNONYM.NEW:23" (empty for stems)
  ModelFiles files;     ///< the model's files
};

/// A loaded model with what it took to find it and the non-fatal findings.
struct LoadedModel {
  AircraftModel model;                ///< the OPF and APF as read
  Resolution resolution;              ///< how the code was resolved
  std::vector<LoadWarning> warnings;  ///< non-fatal findings of the OPF and APF readers and the checks
};

/// A BADA 3 release directory opened by Database::open(): the global parameters, the synonym files
/// and an index of the model files; models are read on demand by load() and load_checked().
class Database {
 public:
  /// Read `dir`: BADA.GPF (required), the synonym files present, and index OPF/APF/PTF/PTD files
  /// (names matched case-insensitively). LoadError if dir is not a readable directory or lacks BADA.GPF.
  /// @param dir the release directory
  /// @return the database
  /// @throws LoadError when dir does not exist, is not a directory, cannot be listed, has no BADA.GPF,
  ///         or when BADA.GPF or a synonym file is malformed
  static Database open(const std::filesystem::path& dir);

  /// @return the directory as given to open()
  const std::filesystem::path& dir() const noexcept { return dir_; }
  /// @return the BADA.GPF file as read
  const Gpf& gpf() const noexcept { return gpf_; }
  /// @return the global parameters mapped from BADA.GPF (to_globals())
  const Globals& globals() const noexcept { return globals_; }
  /// Notes of the GPF mapping (parameters missing from the file, unknown parameter names).
  /// @return the notes, one line each
  const std::vector<std::string>& globals_notes() const noexcept { return globals_notes_; }
  /// The synonym files read (SYNONYM.NEW, SYNONYM.LST, SYNONYM_ALL.LST, as present).
  /// @return the parsed files, in that order
  const std::vector<SynonymFile>& synonyms() const noexcept { return synonyms_; }

  /// All models with an OPF, sorted by stem.
  /// @return the models' files
  const std::vector<ModelFiles>& models() const noexcept { return models_; }

  /// Resolve an aircraft code (case-insensitive, surrounding blanks ignored; a file name such as
  /// "A306__.OPF" is accepted). Order: file stem, SYNONYM.NEW, SYNONYM.LST (designator or equivalence),
  /// SYNONYM_ALL.LST designator, stem without trailing underscores, old codes.
  /// @param code an ICAO designator, a file stem or an old code
  /// @return the model's stem and files and how they were found
  /// @throws LoadError for an empty or unknown code (suggestions(): closest known codes by edit
  ///         distance) or for a synonym whose file is not in the directory
  Resolution resolve(const std::string& code) const;
  /// Load the OPF and APF of a code.
  /// @param code as for resolve()
  /// @return the model
  /// @throws LoadError as resolve(), when the model has no APF, or when a file cannot be read or is
  ///         malformed
  AircraftModel load(const std::string& code) const;
  /// Load with the resolution and warnings (stall-speed order, APF model field mismatch, ...).
  /// @param code as for resolve()
  /// @return the model, its resolution and the non-fatal findings
  /// @throws LoadError as load()
  LoadedModel load_checked(const std::string& code) const;
  /// Every code the database knows (stems, stripped stems, synonym designators, old codes), sorted, unique.
  /// @return the codes, upper-case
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
/// @param a first string
/// @param b second string
/// @return the number of single-character insertions, deletions and substitutions from a to b
std::size_t edit_distance(const std::string& a, const std::string& b);

}  // namespace badatp
