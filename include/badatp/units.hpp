// badatp — BADA 3.7 trajectory predictor (header-only core).
// Units and physical constants of BADA 3.7 User Manual (EEC report 2009-003), sections 3.1 and 3.2.
// Every citation in this library has the form "BADA 3.7 eq. X" and refers to that manual revision.
#pragma once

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

/// Exact unit conversions (SI <-> aviation units). Names say the unit.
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

constexpr double ft_to_m(double h_ft) noexcept { return h_ft * ft; }
constexpr double m_to_ft(double h_m) noexcept { return h_m / ft; }
constexpr double kt_to_mps(double v_kt) noexcept { return v_kt * kt; }
constexpr double mps_to_kt(double v_mps) noexcept { return v_mps / kt; }
constexpr double fl_to_m(double fl) noexcept { return fl * 100.0 * ft; }
constexpr double mps_to_fpm(double v_mps) noexcept { return v_mps / fpm; }
constexpr double fpm_to_mps(double v_fpm) noexcept { return v_fpm * fpm; }
}  // namespace units

}  // namespace badatp
