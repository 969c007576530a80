/// @file
/// @brief Airline procedure speed schedules: BADA 3.7 section 4 (4.1 climb, 4.2 cruise, 4.3 descent) with
/// the increments of 5.8.
///
/// Altitude bands are half-open: a boundary altitude belongs to the upper band.
///
/// The functions of namespace badatp::generic in this header are templates over the number type T
/// (`double`, or an Eigen column array: a block of conditions or aircraft) and, where they call
/// sqrt/pow/exp/log, over the numeric policy `Num` (num::Exact, num::Fast); their documentation
/// gives the units, element by element.
#pragma once

#include <algorithm>
#include <cmath>
#include <initializer_list>

#include "badatp/model/airspeed.hpp"
#include "badatp/model/envelope.hpp"
#include "badatp/model/phase.hpp"

namespace badatp {

/// Speed asked for by a schedule: a CAS, or (above the crossover altitude) a Mach number.
struct ScheduledSpeed {
  bool is_mach = false;  ///< true: fly `mach`; false: fly `vcas`
  double vcas = 0.0;  ///< [m/s], when !is_mach
  double mach = 0.0;  ///< [-], when is_mach
  int band = 0;       ///< index of the altitude band (0 = lowest); kMachBand above the crossover
  static constexpr int kMachBand = 100;  ///< the `band` of a Mach speed
};

/// Optional overrides of the APF speeds (section 4 allows users to change V1, V2, M).
/// A value ≤ 0 means "use the APF".
struct SpeedOverride {
  /// @var v1_kt
  /// V1 [kt CAS]: the CAS below 10,000 ft; ≤ 0: the APF's.
  /// @var v2_kt
  /// V2 [kt CAS]: the CAS from 10,000 ft to the crossover altitude; ≤ 0: the APF's.
  /// @var mach
  /// M [-]: the Mach number above the crossover altitude; ≤ 0: the APF's.
  double v1_kt = 0, v2_kt = 0, mach = 0;
};

/// The speed schedule of one phase (4.1, 4.2 or 4.3) of one flight — aircraft, speed overrides,
/// field elevation and crossover altitude — as a table of altitude bands. Band b spans
/// [lower_m[b], lower_m[b+1]) (band 0 also everything below); its CAS [kt] at mass m is
/// min(C_Vmin·V_stall(m) + inc_kt[b], cap_kt[b]): the stall-based bands of 4.1 and 4.3 carry their
/// increment V_dCL/V_dDES (cap: the bands above), the others their speed as cap (inc = +inf), and
/// the top-down ceiling rule of 4.1 and 4.3 (each band capped by every band above) is folded in.
/// At or above the crossover altitude, in the top band, the schedule flies Mach.
struct SpeedSchedule {
  static constexpr int kMaxBands = 7;  ///< most bands of a schedule (jet climb and descent)
  int n = 0;                          ///< number of bands
  double lower_m[kMaxBands + 1]{};    ///< lower bounds [m], non-decreasing; lower_m[n] = +inf
  double inc_kt[kMaxBands]{};         ///< increment over C_Vmin·V_stall [kt] (+inf: not stall-based)
  double cap_kt[kMaxBands]{};         ///< CAS cap [kt] (+inf: none)
  double c_vmin = 1.3;                ///< C_Vmin (5.7)
  double v_stall_ref_mps = 0;         ///< (V_stall)_TO (climb) or (V_stall)_LD (descent) at m_ref [m/s CAS]
  double m_ref_kg = 1;                ///< reference mass [kg]
  double mach = 0;                    ///< Mach above the crossover
  double h_trans_m = HUGE_VAL;        ///< crossover altitude [m]
  /// @return the index of the top band, n − 1
  int top() const noexcept { return n - 1; }
};

namespace detail {

/// One band of a schedule as section 4 prints it: from `lower_ft` (inclusive) up, measured above
/// the field when `agl` (the stall-speed based bands, whose value is an increment [kt]), else above
/// sea level (whose value is a CAS [kt]).
struct PrintedBand {
  double lower_ft, value_kt;
  bool agl;
};

/// The bands of one schedule as section 4 prints them, lowest first.
struct PrintedBands {
  int n = 0;
  PrintedBand band[SpeedSchedule::kMaxBands]{};
  PrintedBands() = default;
  PrintedBands(std::initializer_list<PrintedBand> bands) noexcept : n(static_cast<int>(bands.size())) {
    std::copy(bands.begin(), bands.end(), band);
  }
};

/// The climb bands of 4.1: V1 and V2 [kt] with the overrides.
inline PrintedBands climb_bands(const Globals& gl, bool jet, double v1, double v2) noexcept {
  if (jet)
    return {{0, gl.v_dcl_kt[0], true},                                       // eq. 4.1-1
            {1500, gl.v_dcl_kt[1], true},                                    // eq. 4.1-2
            {3000, gl.v_dcl_kt[2], true},                                    // eq. 4.1-3
            {4000, gl.v_dcl_kt[3], true},                                    // eq. 4.1-4
            {5000, gl.v_dcl_kt[4], true},                                    // eq. 4.1-5
            {6000, std::min(v1, 250.0), false},
            {10000, v2, false}};
  return {{0, gl.v_dcl_kt[5], true},                                         // eq. 4.1-6
          {500, gl.v_dcl_kt[6], true},                                       // eq. 4.1-7
          {1000, gl.v_dcl_kt[7], true},                                      // eq. 4.1-8
          {1500, std::min(v1, 250.0), false},
          {10000, v2, false}};
}

/// The cruise bands of 4.2 (pistons follow the turboprop schedule): V1 and V2 [kt] with the overrides.
inline PrintedBands cruise_bands(bool jet, double v1, double v2) noexcept {
  return {{0, jet ? 170.0 : 150.0, false},
          {3000, std::min(v1, jet ? 220.0 : 180.0), false},
          {6000, std::min(v1, 250.0), false},
          {jet ? 14000.0 : 10000.0, v2, false}};
}

/// The descent bands of 4.3 (jets and turboprops, or pistons): V1 and V2 [kt] with the overrides.
inline PrintedBands descent_bands(const Globals& gl, bool piston, double v1, double v2) noexcept {
  if (!piston)
    return {{0, gl.v_ddes_kt[0], true},                                      // eq. 4.3-1
            {1000, gl.v_ddes_kt[1], true},                                   // eq. 4.3-2
            {1500, gl.v_ddes_kt[2], true},                                   // eq. 4.3-3
            {2000, gl.v_ddes_kt[3], true},                                   // eq. 4.3-4
            {3000, std::min(v1, 220.0), false},
            {6000, std::min(v1, 250.0), false},
            {10000, v2, false}};
  return {{0, gl.v_ddes_kt[4], true},                                        // eq. 4.3-5
          {500, gl.v_ddes_kt[5], true},                                      // eq. 4.3-6
          {1000, gl.v_ddes_kt[6], true},                                     // eq. 4.3-7
          {1500, v1, false},
          {10000, v2, false}};
}

/// The lower bounds of the schedule in one reference (altitude): the stall-based bands above the
/// field at `h_field_m`, the others above sea level; made non-decreasing so that at a high field
/// every band is still flown in order (at 6,000 ft the take-off bands come before the V1 band
/// instead of being skipped). Sets r.n and r.lower_m.
inline void set_lower_bounds(SpeedSchedule& r, const PrintedBands& b, double h_field_m) noexcept {
  r.n = b.n;
  double prev = -HUGE_VAL;
  for (int i = 0; i < SpeedSchedule::kMaxBands; ++i) {
    if (i < r.n) prev = std::max(prev, (b.band[i].agl ? h_field_m : 0.0) + units::ft_to_m(b.band[i].lower_ft));
    r.lower_m[i] = i < r.n ? prev : HUGE_VAL;
  }
  r.lower_m[SpeedSchedule::kMaxBands] = HUGE_VAL;
}

/// The speeds of the bands, r.inc_kt and r.cap_kt. With the top-down ceiling rule of 4.1 and 4.3
/// (`ceiling_rule`), band i is the minimum over the bands from i up; without it (cruise) band i
/// alone. The stall-based bands are base + increment with one base, so their minimum is
/// base + min(increment) (rounding is monotonic).
inline void set_band_speeds(SpeedSchedule& r, const PrintedBands& b, bool ceiling_rule) noexcept {
  double inc = HUGE_VAL, cap = HUGE_VAL;
  for (int i = SpeedSchedule::kMaxBands - 1; i >= 0; --i) {
    if (!ceiling_rule) inc = cap = HUGE_VAL;
    if (i < r.n) (b.band[i].agl ? inc : cap) = std::min(b.band[i].agl ? inc : cap, b.band[i].value_kt);
    r.inc_kt[i] = i < r.n ? inc : HUGE_VAL;
    r.cap_kt[i] = i < r.n ? cap : HUGE_VAL;
  }
}

}  // namespace detail

/// The schedule of `phase` for a model (4.1 – 4.3, with the increments of 5.8): `h_trans_m` is its
/// crossover altitude (schedule_crossovers()), `h_field_m` the elevation of the departure (climb)
/// or destination (descent) field; cruise bands are above sea level. Landed counts as descent.
/// @param ac the aircraft model (the APF's AV speeds, the OPF's stall speeds)
/// @param gl the global parameters (V_dCL, V_dDES, C_Vmin)
/// @param phase the phase
/// @param h_trans_m crossover altitude of the schedule [m] (schedule_crossover_m())
/// @param h_field_m field elevation [m] (climb: departure, descent: destination; unused in cruise)
/// @param ov APF speed overrides (values ≤ 0 keep the APF's)
/// @return the schedule's band table
inline SpeedSchedule speed_schedule(const AircraftModel& ac, const Globals& gl, Phase phase, double h_trans_m,
                                    double h_field_m = 0.0, const SpeedOverride& ov = {}) noexcept {
  const auto pick = [](double override_value, double apf_value) { return override_value > 0.0 ? override_value : apf_value; };
  const auto& s = ac.apf.nominal();
  const Opf& o = ac.opf;
  SpeedSchedule r;
  const bool jet = o.engine == EngineType::Jet, cruise = phase == Phase::Cruise;
  detail::PrintedBands b;
  if (phase == Phase::Climb) {
    r.mach = pick(ov.mach, s.m_cl);
    r.v_stall_ref_mps = units::kt_to_mps(o.aero(AeroConfigIndex::TO).vstall_kt);
    b = detail::climb_bands(gl, jet, pick(ov.v1_kt, s.v_cl1_kt), pick(ov.v2_kt, s.v_cl2_kt));
  } else if (cruise) {
    r.mach = pick(ov.mach, s.m_cr);
    b = detail::cruise_bands(jet, pick(ov.v1_kt, s.v_cr1_kt), pick(ov.v2_kt, s.v_cr2_kt));
  } else {
    r.mach = pick(ov.mach, s.m_des);
    r.v_stall_ref_mps = units::kt_to_mps(o.aero(AeroConfigIndex::LD).vstall_kt);
    const bool piston = o.engine == EngineType::Piston;
    b = detail::descent_bands(gl, piston, pick(ov.v1_kt, s.v_des1_kt), pick(ov.v2_kt, s.v_des2_kt));
  }
  r.c_vmin = gl.c_vmin;
  r.m_ref_kg = o.m_ref_t * units::tonne;
  r.h_trans_m = h_trans_m;
  detail::set_lower_bounds(r, b, cruise ? 0.0 : h_field_m);  // 4.2: the cruise bands above sea level
  detail::set_band_speeds(r, b, !cruise);
  return r;
}

namespace generic {

/// One band of a schedule with what its speed needs (C = double, or one per element): it spans
/// [lo_m, hi_m); its CAS at mass m is band_cas(); in the top band (`top` = 1) the schedule flies
/// `mach` at or above the crossover altitude h_trans_m.
template <class C>
struct ScheduleBand {
  /// @var lo_m
  /// Lower bound [m] (inclusive; −inf for band 0).
  /// @var hi_m
  /// Upper bound [m] (exclusive; +inf for the top band).
  /// @var inc_kt
  /// Increment over C_Vmin·V_stall(m) [kt] (+inf: not stall-based).
  /// @var cap_kt
  /// CAS cap [kt] (+inf: none); CAS = min(C_Vmin·V_stall(m) + inc, cap).
  /// @var mach
  /// The schedule's Mach number [-].
  /// @var h_trans_m
  /// The schedule's crossover altitude [m].
  /// @var c_vmin
  /// C_Vmin [-].
  /// @var v_stall_ref_mps
  /// V_stall at m_ref [m/s CAS].
  /// @var m_ref_kg
  /// Reference mass m_ref [kg].
  C lo_m, hi_m;                          // altitude bounds [m]
  C inc_kt, cap_kt;                      // CAS = min(C_Vmin·V_stall(m) + inc, cap) [kt]
  C top;                                 ///< 1 in the top band, else 0
  C mach, h_trans_m;                     // the schedule's Mach and crossover altitude [m]
  C c_vmin, v_stall_ref_mps, m_ref_kg;   // C_Vmin, V_stall at m_ref [m/s CAS], m_ref [kg]
};

/// Whether altitude h [m] lies in the band. The bands of a schedule partition the altitudes (the
/// lowest one also takes everything below), so exactly one band holds a given altitude.
/// @param b the band
/// @param h_m altitude [m]
/// @return true where lo_m ≤ h_m < hi_m (false for NaN)
template <class T, class C>
num::mask_t<T> in_band(const ScheduleBand<C>& b, const T& h_m) {
  return (h_m >= b.lo_m) && (h_m < b.hi_m);
}

/// CAS [m/s] of the band at mass m [kg]: min(C_Vmin·V_stall(m) + inc, cap) with V_stall mass-corrected
/// (4.1, 4.3 and their ceiling rule, 4.2).
/// @param b the band
/// @param m_kg mass [kg], ≥ 0
/// @return the band's CAS [m/s]
template <class Num = num::Exact, class T, class C>
T band_cas(const ScheduleBand<C>& b, const T& m_kg) {
  return num::min(b.c_vmin * (mass_corrected_speed<Num>(b.v_stall_ref_mps, m_kg, b.m_ref_kg) / units::kt) + b.inc_kt,
                  b.cap_kt) *
         units::kt;  // 4.1, 4.3 (the bands and their ceiling rule), 4.2
}

/// Whether the schedule flies Mach at altitude h [m] in the band: at or above the crossover
/// altitude, and only in the top band (a CAS/Mach pair whose crossover lies below it, possible with
/// user overrides, does not fly Mach off the runway).
/// @param b the band of h_m
/// @param h_m altitude [m]
/// @return true where the schedule flies the band's Mach
template <class T, class C>
num::mask_t<T> schedule_is_mach(const ScheduleBand<C>& b, const T& h_m) {
  return (h_m >= b.h_trans_m) && (b.top != 0.0);
}

}  // namespace generic

/// Band i of a schedule.
/// @param s the schedule
/// @param i band index, 0 ≤ i < s.n
/// @return the band with its bounds [m] and what its speed needs
inline generic::ScheduleBand<double> schedule_band(const SpeedSchedule& s, int i) noexcept {
  return generic::ScheduleBand<double>{i == 0 ? -HUGE_VAL : s.lower_m[i],
                                       s.lower_m[i + 1],
                                       s.inc_kt[i],
                                       s.cap_kt[i],
                                       i == s.top() ? 1.0 : 0.0,
                                       s.mach,
                                       s.h_trans_m,
                                       s.c_vmin,
                                       s.v_stall_ref_mps,
                                       s.m_ref_kg};
}

/// The band of altitude h [m] in a schedule (0 for NaN).
/// @param s the schedule
/// @param h_m altitude [m]
/// @return the band index, 0 … s.n − 1
inline int band_of(const SpeedSchedule& s, double h_m) noexcept {
  for (int i = 0; i < s.n; ++i)
    if (generic::in_band(schedule_band(s, i), h_m)) return i;
  return 0;
}

/// The speed of a schedule at altitude h [m] and mass m [kg].
/// @param s the schedule (speed_schedule())
/// @param h_m altitude [m]
/// @param m_kg mass [kg], ≥ 0 (unused in cruise)
/// @return the CAS [m/s] of the band, or the Mach number at or above the crossover
inline ScheduledSpeed scheduled_speed(const SpeedSchedule& s, double h_m, double m_kg) noexcept {
  const int i = band_of(s, h_m);
  const generic::ScheduleBand<double> b = schedule_band(s, i);
  if (generic::schedule_is_mach(b, h_m)) return ScheduledSpeed{true, 0.0, s.mach, ScheduledSpeed::kMachBand};
  return ScheduledSpeed{false, generic::band_cas(b, m_kg), 0.0, i};
}

/// Climb speed schedule (4.1) at altitude h [m] for mass m [kg]; the low-altitude bands are
/// measured above the departure field h_field [m] and use the mass-corrected (V_stall)_TO.
///
/// `h_trans_m` is the crossover altitude of the schedule (see `schedule_crossovers`).
/// @param ac the aircraft model
/// @param gl the global parameters
/// @param h_m altitude [m]
/// @param m_kg mass [kg], ≥ 0
/// @param h_trans_m crossover altitude of the climb schedule [m]
/// @param h_field_m departure field elevation [m]
/// @param ov APF speed overrides
/// @return the scheduled CAS [m/s] or Mach
inline ScheduledSpeed climb_speed_at(const AircraftModel& ac, const Globals& gl, double h_m, double m_kg,
                                     double h_trans_m, double h_field_m = 0.0, const SpeedOverride& ov = {}) noexcept {
  return scheduled_speed(speed_schedule(ac, gl, Phase::Climb, h_trans_m, h_field_m, ov), h_m, m_kg);
}

/// Cruise speed schedule (4.2) at altitude h [m]. Pistons follow the turboprop schedule.
/// @param ac the aircraft model
/// @param h_m altitude [m] (above sea level)
/// @param h_trans_m crossover altitude of the cruise schedule [m]
/// @param ov APF speed overrides
/// @return the scheduled CAS [m/s] or Mach
inline ScheduledSpeed cruise_speed_at(const AircraftModel& ac, double h_m, double h_trans_m,
                                      const SpeedOverride& ov = {}) noexcept {
  return scheduled_speed(speed_schedule(ac, Globals{}, Phase::Cruise, h_trans_m, 0.0, ov), h_m, 0.0);
}

/// Descent speed schedule (4.3) at altitude h [m] for mass m [kg]; the low-altitude bands are
/// measured above the destination field and use the mass-corrected (V_stall)_LD.
/// @param ac the aircraft model
/// @param gl the global parameters
/// @param h_m altitude [m]
/// @param m_kg mass [kg], ≥ 0
/// @param h_trans_m crossover altitude of the descent schedule [m]
/// @param h_field_m destination field elevation [m]
/// @param ov APF speed overrides
/// @return the scheduled CAS [m/s] or Mach
inline ScheduledSpeed descent_speed_at(const AircraftModel& ac, const Globals& gl, double h_m, double m_kg,
                                       double h_trans_m, double h_field_m = 0.0, const SpeedOverride& ov = {}) noexcept {
  return scheduled_speed(speed_schedule(ac, gl, Phase::Descent, h_trans_m, h_field_m, ov), h_m, m_kg);
}

/// Crossover altitudes [m] of the climb, cruise and descent schedules (section 3.2 (g) with the
/// V2/M pair of each phase). They depend only on the model, the overrides and the atmosphere, so a
/// trajectory computes them once.
struct Crossovers {
  /// @var climb_m
  /// Crossover altitude of the climb schedule [m].
  /// @var cruise_m
  /// Crossover altitude of the cruise schedule [m].
  /// @var descent_m
  /// Crossover altitude of the descent schedule [m].
  double climb_m = 0, cruise_m = 0, descent_m = 0;
  /// The crossover altitude of a phase (Landed counts as descent).
  /// @param p the phase
  /// @return climb_m, cruise_m or descent_m [m]
  double of(Phase p) const noexcept { return p == Phase::Climb ? climb_m : p == Phase::Cruise ? cruise_m : descent_m; }
};

/// The crossover pressure ratio δ_trans [-] of a phase's schedule (its V2 and M, with the
/// overrides): independent of the temperature deviation (3.2 (g)).
/// @param ac the aircraft model (the APF's AV speeds)
/// @param phase the phase (Landed counts as descent)
/// @param ov APF speed overrides of the phase
/// @return δ_trans (crossover_pressure_ratio())
inline double schedule_crossover_ratio(const AircraftModel& ac, Phase phase, const SpeedOverride& ov = {}) noexcept {
  const auto& s = ac.apf.nominal();
  const double v2 = phase == Phase::Climb ? s.v_cl2_kt : phase == Phase::Cruise ? s.v_cr2_kt : s.v_des2_kt;
  const double m = phase == Phase::Climb ? s.m_cl : phase == Phase::Cruise ? s.m_cr : s.m_des;
  return crossover_pressure_ratio(units::kt_to_mps(ov.v2_kt > 0.0 ? ov.v2_kt : v2), ov.mach > 0.0 ? ov.mach : m);
}

/// The crossover altitude [m] of a phase's schedule (its V2 and M, with the overrides).
/// @param ac the aircraft model (the APF's AV speeds)
/// @param phase the phase (Landed counts as descent)
/// @param env temperature deviation ΔT_ISA [K] and atmosphere model
/// @param ov APF speed overrides of the phase
/// @return the crossover altitude [m] (crossover_altitude_m())
inline double schedule_crossover_m(const AircraftModel& ac, Phase phase, const Environment& env,
                                   const SpeedOverride& ov = {}) noexcept {
  return generic::crossover_altitude_of_ratio(schedule_crossover_ratio(ac, phase, ov), generic::atmosphere_params(env));
}

/// The crossover altitudes of the three schedules (schedule_crossover_m() of each phase).
/// @param ac the aircraft model
/// @param env temperature deviation ΔT_ISA [K] and atmosphere model
/// @param climb APF speed overrides of the climb
/// @param cruise APF speed overrides of the cruise
/// @param descent APF speed overrides of the descent
/// @return the three crossover altitudes [m]
inline Crossovers schedule_crossovers(const AircraftModel& ac, const Environment& env, const SpeedOverride& climb = {},
                                      const SpeedOverride& cruise = {}, const SpeedOverride& descent = {}) noexcept {
  return Crossovers{schedule_crossover_m(ac, Phase::Climb, env, climb), schedule_crossover_m(ac, Phase::Cruise, env, cruise),
                    schedule_crossover_m(ac, Phase::Descent, env, descent)};
}

/// Climb speed schedule (4.1) at altitude h [m] for mass m [kg] (the crossover computed here).
/// @param ac the aircraft model
/// @param gl the global parameters
/// @param h_m altitude [m]
/// @param m_kg mass [kg], ≥ 0
/// @param env temperature deviation ΔT_ISA [K] and atmosphere model
/// @param h_field_m departure field elevation [m]
/// @param ov APF speed overrides
/// @return the scheduled CAS [m/s] or Mach
inline ScheduledSpeed climb_speed(const AircraftModel& ac, const Globals& gl, double h_m, double m_kg,
                                  const Environment& env, double h_field_m = 0.0,
                                  const SpeedOverride& ov = {}) noexcept {
  return climb_speed_at(ac, gl, h_m, m_kg, schedule_crossover_m(ac, Phase::Climb, env, ov), h_field_m, ov);
}

/// Cruise speed schedule (4.2) at altitude h [m] (the crossover computed here).
/// @param ac the aircraft model
/// @param h_m altitude [m]
/// @param env temperature deviation ΔT_ISA [K] and atmosphere model
/// @param ov APF speed overrides
/// @return the scheduled CAS [m/s] or Mach
inline ScheduledSpeed cruise_speed(const AircraftModel& ac, double h_m, const Environment& env,
                                   const SpeedOverride& ov = {}) noexcept {
  return cruise_speed_at(ac, h_m, schedule_crossover_m(ac, Phase::Cruise, env, ov), ov);
}

/// Descent speed schedule (4.3) at altitude h [m] for mass m [kg] (the crossover computed here).
/// @param ac the aircraft model
/// @param gl the global parameters
/// @param h_m altitude [m]
/// @param m_kg mass [kg], ≥ 0
/// @param env temperature deviation ΔT_ISA [K] and atmosphere model
/// @param h_field_m destination field elevation [m]
/// @param ov APF speed overrides
/// @return the scheduled CAS [m/s] or Mach
inline ScheduledSpeed descent_speed(const AircraftModel& ac, const Globals& gl, double h_m, double m_kg,
                                    const Environment& env, double h_field_m = 0.0,
                                    const SpeedOverride& ov = {}) noexcept {
  return descent_speed_at(ac, gl, h_m, m_kg, schedule_crossover_m(ac, Phase::Descent, env, ov), h_field_m, ov);
}

/// The schedule of a phase (climb, cruise or descent; landed counts as descent).
/// @param ac the aircraft model
/// @param gl the global parameters
/// @param phase the phase
/// @param h_m altitude [m]
/// @param m_kg mass [kg], ≥ 0
/// @param env temperature deviation ΔT_ISA [K] and atmosphere model
/// @param h_field_m field elevation [m] of the phase (ignored in cruise)
/// @param ov APF speed overrides of the phase
/// @return the scheduled CAS [m/s] or Mach
inline ScheduledSpeed scheduled_speed(const AircraftModel& ac, const Globals& gl, Phase phase, double h_m,
                                      double m_kg, const Environment& env, double h_field_m = 0.0,
                                      const SpeedOverride& ov = {}) noexcept {
  const Phase p = phase == Phase::Landed ? Phase::Descent : phase;
  return scheduled_speed(speed_schedule(ac, gl, p, schedule_crossover_m(ac, p, env, ov), p == Phase::Cruise ? 0.0 : h_field_m, ov),
                         h_m, m_kg);
}

}  // namespace badatp
