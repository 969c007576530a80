/// @file
/// @brief badatp loader: the APF reader (BADA 3.7 section 6.5; src/apf.cpp).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "badatp/loader/error.hpp"
#include "badatp/model/aircraft.hpp"

namespace badatp {

/// Parse an APF (6.5) from its text.
/// @param text the file's contents
/// @param file the name used in errors
/// @return the APF's contents (CAS in kt, Mach as a fraction)
/// @throws LoadError naming line, columns and field for a malformed or truncated file
Apf parse_apf(const std::string& text, const std::string& file);
/// As parse_apf, appending non-fatal findings to `warnings`.
/// @param text the file's contents
/// @param file the name used in errors and warnings
/// @param warnings where the findings are appended
/// @return the APF's contents
/// @throws LoadError for a malformed or truncated file
Apf parse_apf(const std::string& text, const std::string& file, std::vector<LoadWarning>& warnings);
/// Read and parse an APF file.
/// @param path the file
/// @return the APF's contents
/// @throws LoadError when the file cannot be read or is malformed
Apf load_apf(const std::filesystem::path& path);

}  // namespace badatp
