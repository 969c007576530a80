// Airline procedure speed schedules: BADA 3.7 section 4 (4.1 climb, 4.2 cruise, 4.3 descent) with
// the increments of 5.8. Altitude bands are half-open: a boundary altitude belongs to the upper band.
#pragma once

#include <algorithm>
#include <cmath>
#include <iterator>

#include "badatp/airspeed.hpp"
#include "badatp/envelope.hpp"
#include "badatp/phase.hpp"

namespace badatp {

/// Speed asked for by a schedule: a CAS, or (above the crossover altitude) a Mach number.
struct ScheduledSpeed {
  bool is_mach = false;
  double vcas = 0.0;  ///< [m/s], when !is_mach
  double mach = 0.0;  ///< [-], when is_mach
  int band = 0;       ///< index of the altitude band (0 = lowest); kMachBand above the crossover
  static constexpr int kMachBand = 100;
};

/// Optional overrides of the APF speeds (section 4 allows users to change V1, V2, M).
/// A value ≤ 0 means "use the APF".
struct SpeedOverride {
  double v1_kt = 0, v2_kt = 0, mach = 0;
};

namespace detail {
inline double pick(double override_value, double apf_value) noexcept {
  return override_value > 0.0 ? override_value : apf_value;
}

/// One CAS band of a schedule: applies from `lower_ft` (inclusive) to the next band's lower bound.
struct Band {
  double lower_ft;
  double vcas_kt;
  bool agl;  ///< band bounds measured above the field (the stall-speed based bands)
};

/// CAS of the band containing h, with the top-down ceiling rule when `monotonic`: each band is
/// capped by every band above it (notes of 4.1 and 4.3).
template <std::size_t N>
inline double band_speed_kt(const Band (&bands)[N], double h_m, double h_field_m, bool monotonic,
                            int* band = nullptr) noexcept {
  // Lower bounds in one reference (altitude): the stall-based bands above the field, the others above
  // sea level; made non-decreasing so that at a high field every band is still flown in order (at
  // 6,000 ft the take-off bands come before the V1 band instead of being skipped).
  std::size_t k = 0;
  double lower_prev = -HUGE_VAL;
  for (std::size_t i = 0; i < N; ++i) {
    const double lower = std::max(lower_prev, (bands[i].agl ? h_field_m : 0.0) + units::ft_to_m(bands[i].lower_ft));
    lower_prev = lower;
    if (h_m >= lower) k = i;
  }
  double v = bands[k].vcas_kt;
  if (monotonic)
    for (std::size_t i = k + 1; i < N; ++i) v = std::min(v, bands[i].vcas_kt);
  if (band) *band = static_cast<int>(k);
  return v;
}

/// Mach above the crossover altitude, but only from the V2 band up (`top_band`): a CAS/Mach pair
/// whose crossover lies below that band (possible with user overrides) does not fly Mach off the runway.
inline ScheduledSpeed above_crossover(double h_m, double h_trans_m, double mach, double v_below_kt, int band,
                                      int top_band) noexcept {
  if (h_m >= h_trans_m && band == top_band) return ScheduledSpeed{true, 0.0, mach, ScheduledSpeed::kMachBand};  // 3.2 (g), 4
  return ScheduledSpeed{false, units::kt_to_mps(v_below_kt), 0.0, band};
}
}  // namespace detail

/// Climb speed schedule (4.1) at altitude h [m] for mass m [kg]; the low-altitude bands are
/// measured above the departure field h_field [m] and use the mass-corrected (V_stall)_TO (eq. 3.4-1).
///
/// `h_trans_m` is the crossover altitude of the schedule (see `schedule_crossovers`).
inline ScheduledSpeed climb_speed_at(const AircraftModel& ac, const Globals& gl, double h_m, double m_kg,
                                     double h_trans_m, double h_field_m = 0.0, const SpeedOverride& ov = {}) noexcept {
  const auto& s = ac.apf.nominal();
  const double v1 = detail::pick(ov.v1_kt, s.v_cl1_kt), v2 = detail::pick(ov.v2_kt, s.v_cl2_kt);
  const double m = detail::pick(ov.mach, s.m_cl);
  const double vs_to = units::mps_to_kt(stall_speed(ac.opf, AeroConfigIndex::TO, m_kg));  // eq. 3.4-1
  const double base = gl.c_vmin * vs_to;
  double v;
  int band = 0, top = 0;
  if (ac.opf.engine == EngineType::Jet) {
    const detail::Band bands[] = {
        {0, base + gl.v_dcl_kt[0], true},     {1500, base + gl.v_dcl_kt[1], true},  // eq. 4.1-1, 4.1-2
        {3000, base + gl.v_dcl_kt[2], true},  {4000, base + gl.v_dcl_kt[3], true},  // eq. 4.1-3, 4.1-4
        {5000, base + gl.v_dcl_kt[4], true},  {6000, std::min(v1, 250.0), false},  // eq. 4.1-5, 4.1
        {10000, v2, false}};
    v = detail::band_speed_kt(bands, h_m, h_field_m, true, &band);
    top = static_cast<int>(std::size(bands)) - 1;
  } else {
    const detail::Band bands[] = {
        {0, base + gl.v_dcl_kt[5], true},    {500, base + gl.v_dcl_kt[6], true},   // eq. 4.1-6, 4.1-7
        {1000, base + gl.v_dcl_kt[7], true}, {1500, std::min(v1, 250.0), false},   // eq. 4.1-8, 4.1
        {10000, v2, false}};
    v = detail::band_speed_kt(bands, h_m, h_field_m, true, &band);
    top = static_cast<int>(std::size(bands)) - 1;
  }
  return detail::above_crossover(h_m, h_trans_m, m, v, band, top);
}

/// Cruise speed schedule (4.2) at altitude h [m]. Pistons follow the turboprop schedule.
inline ScheduledSpeed cruise_speed_at(const AircraftModel& ac, double h_m, double h_trans_m,
                                      const SpeedOverride& ov = {}) noexcept {
  const auto& s = ac.apf.nominal();
  const double v1 = detail::pick(ov.v1_kt, s.v_cr1_kt), v2 = detail::pick(ov.v2_kt, s.v_cr2_kt);
  const double m = detail::pick(ov.mach, s.m_cr);
  double v;
  int band = 0, top = 0;
  if (ac.opf.engine == EngineType::Jet) {
    const detail::Band bands[] = {{0, 170.0, false}, {3000, std::min(v1, 220.0), false},
                                  {6000, std::min(v1, 250.0), false}, {14000, v2, false}};  // 4.2
    v = detail::band_speed_kt(bands, h_m, 0.0, false, &band);
    top = static_cast<int>(std::size(bands)) - 1;
  } else {
    const detail::Band bands[] = {{0, 150.0, false}, {3000, std::min(v1, 180.0), false},
                                  {6000, std::min(v1, 250.0), false}, {10000, v2, false}};  // 4.2
    v = detail::band_speed_kt(bands, h_m, 0.0, false, &band);
    top = static_cast<int>(std::size(bands)) - 1;
  }
  return detail::above_crossover(h_m, h_trans_m, m, v, band, top);
}

/// Descent speed schedule (4.3) at altitude h [m] for mass m [kg]; the low-altitude bands are
/// measured above the destination field and use the mass-corrected (V_stall)_LD (eq. 3.4-1).
inline ScheduledSpeed descent_speed_at(const AircraftModel& ac, const Globals& gl, double h_m, double m_kg,
                                       double h_trans_m, double h_field_m = 0.0, const SpeedOverride& ov = {}) noexcept {
  const auto& s = ac.apf.nominal();
  const double v1 = detail::pick(ov.v1_kt, s.v_des1_kt), v2 = detail::pick(ov.v2_kt, s.v_des2_kt);
  const double m = detail::pick(ov.mach, s.m_des);
  const double vs_ld = units::mps_to_kt(stall_speed(ac.opf, AeroConfigIndex::LD, m_kg));  // eq. 3.4-1
  const double base = gl.c_vmin * vs_ld;
  double v;
  int band = 0, top = 0;
  if (ac.opf.engine != EngineType::Piston) {
    const detail::Band bands[] = {
        {0, base + gl.v_ddes_kt[0], true},    {1000, base + gl.v_ddes_kt[1], true},  // eq. 4.3-1, 4.3-2
        {1500, base + gl.v_ddes_kt[2], true}, {2000, base + gl.v_ddes_kt[3], true},  // eq. 4.3-3, 4.3-4
        {3000, std::min(v1, 220.0), false},   {6000, std::min(v1, 250.0), false},    // 4.3
        {10000, v2, false}};
    v = detail::band_speed_kt(bands, h_m, h_field_m, true, &band);
    top = static_cast<int>(std::size(bands)) - 1;
  } else {
    const detail::Band bands[] = {
        {0, base + gl.v_ddes_kt[4], true},    {500, base + gl.v_ddes_kt[5], true},   // eq. 4.3-5, 4.3-6
        {1000, base + gl.v_ddes_kt[6], true}, {1500, v1, false},                     // eq. 4.3-7, 4.3
        {10000, v2, false}};
    v = detail::band_speed_kt(bands, h_m, h_field_m, true, &band);
    top = static_cast<int>(std::size(bands)) - 1;
  }
  return detail::above_crossover(h_m, h_trans_m, m, v, band, top);
}

/// Crossover altitudes [m] of the climb, cruise and descent schedules (eq. 3.2-18 … 3.2-20 with the
/// V2/M pair of each phase). They depend only on the model, the overrides and the atmosphere, so a
/// trajectory computes them once.
struct Crossovers {
  double climb_m = 0, cruise_m = 0, descent_m = 0;
};

inline Crossovers schedule_crossovers(const AircraftModel& ac, const Environment& env, const SpeedOverride& climb = {},
                                      const SpeedOverride& cruise = {}, const SpeedOverride& descent = {}) noexcept {
  const auto& s = ac.apf.nominal();
  auto h = [&](double v2_kt, double m) { return crossover_altitude_m(units::kt_to_mps(v2_kt), m, env); };  // eq. 3.2-18
  return Crossovers{h(detail::pick(climb.v2_kt, s.v_cl2_kt), detail::pick(climb.mach, s.m_cl)),
                    h(detail::pick(cruise.v2_kt, s.v_cr2_kt), detail::pick(cruise.mach, s.m_cr)),
                    h(detail::pick(descent.v2_kt, s.v_des2_kt), detail::pick(descent.mach, s.m_des))};
}

/// Climb speed schedule (4.1) at altitude h [m] for mass m [kg] (the crossover computed here).
inline ScheduledSpeed climb_speed(const AircraftModel& ac, const Globals& gl, double h_m, double m_kg,
                                  const Environment& env, double h_field_m = 0.0,
                                  const SpeedOverride& ov = {}) noexcept {
  const auto& s = ac.apf.nominal();
  const double h_x = crossover_altitude_m(units::kt_to_mps(detail::pick(ov.v2_kt, s.v_cl2_kt)), detail::pick(ov.mach, s.m_cl), env);
  return climb_speed_at(ac, gl, h_m, m_kg, h_x, h_field_m, ov);
}

/// Cruise speed schedule (4.2) at altitude h [m] (the crossover computed here).
inline ScheduledSpeed cruise_speed(const AircraftModel& ac, double h_m, const Environment& env,
                                   const SpeedOverride& ov = {}) noexcept {
  const auto& s = ac.apf.nominal();
  const double h_x = crossover_altitude_m(units::kt_to_mps(detail::pick(ov.v2_kt, s.v_cr2_kt)), detail::pick(ov.mach, s.m_cr), env);
  return cruise_speed_at(ac, h_m, h_x, ov);
}

/// Descent speed schedule (4.3) at altitude h [m] for mass m [kg] (the crossover computed here).
inline ScheduledSpeed descent_speed(const AircraftModel& ac, const Globals& gl, double h_m, double m_kg,
                                    const Environment& env, double h_field_m = 0.0,
                                    const SpeedOverride& ov = {}) noexcept {
  const auto& s = ac.apf.nominal();
  const double h_x = crossover_altitude_m(units::kt_to_mps(detail::pick(ov.v2_kt, s.v_des2_kt)), detail::pick(ov.mach, s.m_des), env);
  return descent_speed_at(ac, gl, h_m, m_kg, h_x, h_field_m, ov);
}

/// The schedule of a phase (climb, cruise or descent).
inline ScheduledSpeed scheduled_speed(const AircraftModel& ac, const Globals& gl, Phase phase, double h_m,
                                      double m_kg, const Environment& env, double h_field_m = 0.0,
                                      const SpeedOverride& ov = {}) noexcept {
  switch (phase) {
    case Phase::Climb: return climb_speed(ac, gl, h_m, m_kg, env, h_field_m, ov);
    case Phase::Cruise: return cruise_speed(ac, h_m, env, ov);
    case Phase::Descent:
    case Phase::Landed: return descent_speed(ac, gl, h_m, m_kg, env, h_field_m, ov);
  }
  return {};
}

}  // namespace badatp
