/// @file
/// @brief badatp version: macros for the preprocessor and a string for run time.
#pragma once

/// Major version of badatp (the project version of CMakeLists.txt).
#define BADATP_VERSION_MAJOR 0
/// Minor version of badatp.
#define BADATP_VERSION_MINOR 1
/// Patch version of badatp.
#define BADATP_VERSION_PATCH 0

namespace badatp {
/// The version as "MAJOR.MINOR.PATCH", e.g. "0.1.0".
inline constexpr const char* version_string = "0.1.0";
}  // namespace badatp
