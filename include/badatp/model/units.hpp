/// @file
/// @brief Units and physical constants of the BADA 3.7 User Manual (EEC report 2009-003), sections
/// 3.1 and 3.2.
///
/// badatp — BADA 3.7 trajectory predictor (header-only core). Every citation in this library has the
/// form "BADA 3.7 eq. X" or "section X.Y" and refers to that manual revision.
#pragma once

/// badatp: the BADA 3.7 aircraft performance model and trajectory predictor.
///
/// The scalar API (one aircraft, one condition, SI units unless a name says otherwise: `_ft`,
/// `_kt`, `_t`, ...) is in this namespace; the formulas over a number type in badatp::generic, their
/// numeric layer in badatp::num, constants and unit conversions in badatp::constants and
/// badatp::units. The loader (badatp/loader.hpp) reads BADA files into the plain aggregates of
/// model.hpp. Sections and equations cited ("3.7.1", "eq. 3.7-1") are those of the BADA 3.7 User
/// Manual (EEC Technical/Scientific Report No. 2009-003).
namespace badatp {

/// Physical constants of the BADA 3.7 atmosphere (SI).
namespace constants {
inline constexpr double g0 = 9.80665;        ///< gravitational acceleration [m/s^2] (3.1)
inline constexpr double R = 287.05287;       ///< real gas constant of air [m^2/(K s^2)] (3.1)
inline constexpr double gamma = 1.4;         ///< isentropic expansion coefficient [-] (3.1)
inline constexpr double kappa_T = -0.0065;   ///< ISA temperature gradient below tropopause [K/m] (3.1)
inline constexpr double T0 = 288.15;         ///< ISA sea-level temperature [K], eq. 3.2-3
inline constexpr double T_trop = 216.65;     ///< ISA tropopause temperature [K] (3.2 (b))
inline constexpr double p0 = 101325.0;       ///< ISA sea-level pressure [Pa] (3.2 (e))
inline constexpr double rho0_printed = 1.225; ///< ISA sea-level density as printed [kg/m^3], eq. 3.2-8
inline constexpr double h_trop_isa = 11000.0; ///< ISA tropopause altitude [m] (3.2 (a))
/// mu = (gamma - 1) / gamma
inline constexpr double mu = (gamma - 1.0) / gamma;  // eq. 3.2-14
/// Sea-level density used everywhere: p0 / (R T0) = 1.2250000181 kg/m^3. EUROCONTROL's tables use this
/// value, not the printed 1.225 (test "cas_tas_uses_rho0_from_p0_over_R_T0").
inline constexpr double rho0 = p0 / (R * T0);
}  // namespace constants

/// Exact unit conversions (SI <-> aviation units). Names say the unit. The conversion functions are
/// plain multiplications: any finite argument is accepted, NaN in gives NaN out, ±inf stays ±inf.
namespace units {
inline constexpr double ft = 0.3048;               ///< metres per foot (exact)
inline constexpr double nm = 1852.0;               ///< metres per nautical mile (exact)
inline constexpr double kt = 1852.0 / 3600.0;      ///< m/s per knot (exact)
inline constexpr double fpm = 0.3048 / 60.0;       ///< m/s per ft/min (exact)
/// ft/min per m/s as used by EUROCONTROL's table generator (196.85, not 60/0.3048 = 196.8504);
/// see test "ptf_rocd_factor_196_85". Use only for printing reference tables.
inline constexpr double fpm_per_mps_tables = 196.85;
inline constexpr double tonne = 1000.0;            ///< kg per tonne
inline constexpr double deg = 3.14159265358979323846 / 180.0;  ///< radians per degree
inline constexpr double minute = 60.0;             ///< seconds per minute

/// Feet to metres.
/// @param h_ft altitude or length [ft], any value
/// @return the same length [m] (h_ft · 0.3048)
constexpr double ft_to_m(double h_ft) noexcept { return h_ft * ft; }
/// Metres to feet.
/// @param h_m altitude or length [m], any value
/// @return the same length [ft] (h_m / 0.3048)
constexpr double m_to_ft(double h_m) noexcept { return h_m / ft; }
/// Knots to metres per second.
/// @param v_kt speed [kt], any value
/// @return the same speed [m/s] (v_kt · 1852/3600)
constexpr double kt_to_mps(double v_kt) noexcept { return v_kt * kt; }
/// Metres per second to knots.
/// @param v_mps speed [m/s], any value
/// @return the same speed [kt]
constexpr double mps_to_kt(double v_mps) noexcept { return v_mps / kt; }
/// Flight level to altitude: FL · 100 ft.
/// @param fl flight level [hundreds of ft], any value (not rounded)
/// @return the altitude [m]
constexpr double fl_to_m(double fl) noexcept { return fl * 100.0 * ft; }
/// Metres per second to feet per minute (exact factor 60/0.3048, not the tables' 196.85).
/// @param v_mps vertical speed [m/s], any value
/// @return the same speed [ft/min]
constexpr double mps_to_fpm(double v_mps) noexcept { return v_mps / fpm; }
/// Feet per minute to metres per second.
/// @param v_fpm vertical speed [ft/min], any value
/// @return the same speed [m/s]
constexpr double fpm_to_mps(double v_fpm) noexcept { return v_fpm * fpm; }
}  // namespace units

}  // namespace badatp
