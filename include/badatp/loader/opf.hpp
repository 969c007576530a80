/// @file
/// @brief badatp loader: the OPF reader (BADA 3.7 section 6.4) and its checks (src/opf.cpp).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "badatp/loader/error.hpp"
#include "badatp/model/aircraft.hpp"

namespace badatp {

/// Parse an OPF (6.4) from its text; `file` names it in errors.
/// @param text the file's contents
/// @param file the name used in errors
/// @return the OPF's contents in the file's units
/// @throws LoadError naming line, columns and field for a malformed or truncated file
Opf parse_opf(const std::string& text, const std::string& file);
/// As parse_opf, appending non-fatal findings (stall-speed ordering, ...) to `warnings`.
/// @param text the file's contents
/// @param file the name used in errors and warnings
/// @param warnings where the findings are appended
/// @return the OPF's contents in the file's units
/// @throws LoadError for a malformed or truncated file
Opf parse_opf(const std::string& text, const std::string& file, std::vector<LoadWarning>& warnings);
/// Read and parse an OPF file.
/// @param path the file
/// @return the OPF's contents
/// @throws LoadError when the file cannot be read or is malformed
Opf load_opf(const std::filesystem::path& path);
/// Checks of a parsed OPF that do not reject it (3.5: V_CR >= V_IC >= V_TO >= V_AP >= V_LD).
/// Line numbers are those of the standard layout (0 if the model was not read from a file).
/// @param opf the model
/// @param file the name used in the warnings
/// @return the findings (empty when none)
std::vector<LoadWarning> check_opf(const Opf& opf, const std::string& file);

}  // namespace badatp
