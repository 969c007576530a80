/// @file
/// @brief The WGS84 ellipsoid's constants and radii of curvature, for moving a point a short way
/// along a track without a geodesic computation (the route's geodesics are GeographicLib's:
/// route.hpp).
#pragma once

#include <cmath>

#include "badatp/model/units.hpp"

namespace badatp::geodesy {

inline constexpr double kWgs84A = 6378137.0;              ///< WGS84 equatorial radius [m] (NIMA TR8350.2)
inline constexpr double kWgs84F = 1.0 / 298.257223563;    ///< WGS84 flattening [-]
inline constexpr double kWgs84E2 = kWgs84F * (2.0 - kWgs84F);  ///< first eccentricity squared [-]

/// The radii of curvature of the ellipsoid at a latitude.
struct Radii {
  double meridian_m;        ///< M = a (1 − e²) / (1 − e² sin²φ)^(3/2) [m] (north–south)
  double prime_vertical_m;  ///< N = a / (1 − e² sin²φ)^(1/2) [m] (east–west, × cos φ for a parallel)
};

/// The WGS84 radii of curvature at geodetic latitude φ.
/// @param lat_deg geodetic latitude [deg]
/// @return the meridian and prime-vertical radii [m]
inline Radii wgs84_radii(double lat_deg) noexcept {
  const double sp = std::sin(lat_deg * units::deg), w = 1.0 - kWgs84E2 * sp * sp;
  const double n = kWgs84A / std::sqrt(w);
  return Radii{n * (1.0 - kWgs84E2) / w, n};
}

/// Degrees of latitude and longitude per metre flown on a true track at a point (the local
/// linearisation on the radii of curvature; NaN east of 85° latitude, where it is not used).
struct DegreesPerMetre {
  double north;  ///< [deg/m] of latitude
  double east;   ///< [deg/m] of longitude (NaN poleward of ±85°)
};

/// The degrees per metre along a track at a point.
/// @param lat_deg geodetic latitude [deg]
/// @param track_deg true track [deg]
/// @return the rates of latitude and longitude [deg/m]
inline DegreesPerMetre degrees_per_metre(double lat_deg, double track_deg) noexcept {
  const Radii r = wgs84_radii(lat_deg);
  const double az = track_deg * units::deg;
  return DegreesPerMetre{std::cos(az) / r.meridian_m / units::deg,
                         std::fabs(lat_deg) < 85.0
                             ? std::sin(az) / (r.prime_vertical_m * std::cos(lat_deg * units::deg)) / units::deg
                             : NAN};
}

}  // namespace badatp::geodesy
