/// @file
/// @brief badatp loader: synonym files (BADA 3.7 section 6.3): SYNONYM.LST, SYNONYM.NEW, SYNONYM_ALL.LST.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "badatp/loader/error.hpp"

namespace badatp {

/// Which synonym file an entry comes from.
enum class SynonymFormat { Lst, New, All };
/// @var SynonymFormat::Lst
/// SYNONYM.LST (6.3.1).
/// @var SynonymFormat::New
/// SYNONYM.NEW (6.3.2).
/// @var SynonymFormat::All
/// SYNONYM_ALL.LST (6.3.3).

/// One aircraft entry of a synonym file.
struct SynonymEntry {
  char support = ' ';          ///< '-' or '_' direct support, '*' by equivalence
  std::string code;            ///< ICAO designator, e.g. "A320" (SYNONYM.LST: the A/C code without underscores)
  std::string manufacturer;    ///< blank in SYNONYM.LST (merged into model there)
  std::string model;           ///< name or model
  std::string file;            ///< OPF/APF stem, e.g. "J2M___"
  std::string old_code;        ///< SYNONYM.NEW 3.7 layout: old ICAO code (else empty)
  std::optional<bool> icao;    ///< SYNONYM.NEW newer layout: ICAO designator flag Y/N
  std::vector<std::string> synonyms;     ///< SYNONYM.LST: equivalence codes (continuation lines included)
  std::vector<std::string> history;      ///< SYNONYM_ALL.LST: ICAO codes per history column
  int line = 0;                ///< line of the entry
  /// @return whether the model is supported directly ('-' or '_'), not by equivalence ('*')
  bool direct() const noexcept { return support == '-' || support == '_'; }
};

/// A parsed synonym file.
struct SynonymFile {
  SynonymFormat format = SynonymFormat::New;  ///< which of the three files
  std::string file;  ///< name used in errors
  /// @var creation_date
  /// Creation date of the file as printed (empty when not found).
  /// @var modification_date
  /// Modification date of the file as printed (empty when not found).
  std::string creation_date, modification_date;
  std::vector<std::string> history_labels;  ///< SYNONYM_ALL.LST column labels ("BADA 3.5", "V24", ...), if found
  std::vector<SynonymEntry> entries;  ///< the aircraft entries, in file order
};

/// SYNONYM.LST (6.3.1): "- A306__ AIRBUS A300B4-600   A306__   A306 ..." plus continuation lines.
/// @param text the file's contents
/// @param file the name used in errors
/// @return the entries
/// @throws LoadError for an empty file or a malformed line (support type, missing file stem, ...)
SynonymFile parse_synonym_lst(const std::string& text, const std::string& file);
/// SYNONYM.NEW (6.3.2): 'CD', 1X, A1, 1X, A4, 3X, A18, 1X, A25, 1X, A6, 2X, A4; the last field is the
/// old code (3.7) or an ICAO Y/N flag (newer releases).
/// @param text the file's contents
/// @param file the name used in errors
/// @return the entries
/// @throws LoadError for an empty file or a malformed line
SynonymFile parse_synonym_new(const std::string& text, const std::string& file);
/// SYNONYM_ALL.LST (6.3.3): code, model, manufacturer, file, then ICAO-code history columns.
/// @param text the file's contents
/// @param file the name used in errors
/// @return the entries and the history column labels
/// @throws LoadError for an empty file or a malformed line
SynonymFile parse_synonym_all(const std::string& text, const std::string& file);
/// Read a synonym file, choosing the parser by file name (case-insensitive): SYNONYM.LST, a name
/// containing "ALL" (SYNONYM_ALL.LST), else SYNONYM.NEW.
/// @param path the file
/// @return the parsed file
/// @throws LoadError when the file cannot be read or is malformed
SynonymFile load_synonyms(const std::filesystem::path& path);

}  // namespace badatp
