// badatp version.
#pragma once

#define BADATP_VERSION_MAJOR 0
#define BADATP_VERSION_MINOR 1
#define BADATP_VERSION_PATCH 0

namespace badatp {
inline constexpr const char* version_string = "0.1.0";
}  // namespace badatp
