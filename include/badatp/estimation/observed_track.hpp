/// @file
/// @brief What the model says about an observed track (radar, ADS-B; smoothed by the caller, e.g.
/// the Python package's badatp.track): the mass that explains a climb's or a descent's energy rate,
/// and the thrust, fuel flow and mass along the track (no prediction).
///
/// Both rest on the total-energy model of 3.1 at the observed TAS V, rate of climb ḣ and TAS rate
/// V̇: the power (T − D)·V·C_pow,red goes into m g ḣ (× the temperature ratio of the
/// PressureAltitude atmosphere) and m V V̇.
/// - Mass (estimate_mass()): the mass for which the model's thrust of the phase (max climb thrust
///   with reduced power in climb, the descent thrust of the configuration in descent) and its drag
///   give the observed energy rate: the least-squares fit of the model's rate of climb at the
///   observed V and V̇ to the observed ḣ over a window, bounded to [m_min, m_max] (the approach of
///   Alligier, Gianazza and Durand, IEEE T-ITS 16(2), 2015). It fits the flight's unknown (its mass),
///   never the model.
/// - Fuel (fuel_along_track()): the thrust the observed rates need (the energy equation solved for
///   T, with the drag of the model's configuration there), the fuel flow of 3.9 on it (never below
///   the idle flow), the mass decreasing by the fuel burnt. Any mass is accepted (flagged outside
///   the model's range): estimation needs no envelope.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "badatp/model/point.hpp"

namespace badatp {

/// An observed track, one element per point (SI; all of the same size), smoothed.
struct ObservedTrack {
  std::vector<double> t_s;       ///< time [s], increasing
  std::vector<double> h_m;       ///< pressure altitude [m]
  std::vector<double> vtas;      ///< TAS [m/s], > 0
  std::vector<double> rocd_mps;  ///< rate of climb dh/dt [m/s]
  std::vector<double> dv_dt;     ///< TAS rate dV/dt [m/s^2]
  std::vector<double> isa_dev_K; ///< ΔT_ISA [K] at each point (empty: the environment's)
  /// @return the number of points
  std::size_t size() const noexcept { return t_s.size(); }
};

/// Why a track cannot be used: "" when it can, else the field and the first point at fault.
/// @param x the track
/// @return "" or e.g. "vtas[12]: must be positive and finite, got -3"
inline std::string track_error(const ObservedTrack& x) {
  const std::size_t n = x.size();
  const std::pair<const char*, const std::vector<double>*> cols[] = {
      {"h_m", &x.h_m}, {"vtas", &x.vtas}, {"rocd_mps", &x.rocd_mps}, {"dv_dt", &x.dv_dt}};
  for (const auto& [name, v] : cols)
    if (v->size() != n) return std::string(name) + ": " + std::to_string(v->size()) + " points, t_s has " + std::to_string(n);
  if (!x.isa_dev_K.empty() && x.isa_dev_K.size() != n)
    return "isa_dev_K: " + std::to_string(x.isa_dev_K.size()) + " points, t_s has " + std::to_string(n) + " (or none)";
  for (std::size_t i = 0; i < n; ++i) {
    auto at = [&](const char* name, double v, const char* what) {
      return std::string(name) + "[" + std::to_string(i) + "]: " + what + ", got " + number_text(v);
    };
    if (!std::isfinite(x.t_s[i]) || (i > 0 && !(x.t_s[i] > x.t_s[i - 1]))) return at("t_s", x.t_s[i], "must be finite and increasing");
    if (!std::isfinite(x.h_m[i])) return at("h_m", x.h_m[i], "must be finite");
    if (!(x.vtas[i] > 0 && std::isfinite(x.vtas[i]))) return at("vtas", x.vtas[i], "must be positive and finite");
    if (!std::isfinite(x.rocd_mps[i])) return at("rocd_mps", x.rocd_mps[i], "must be finite");
    if (!std::isfinite(x.dv_dt[i])) return at("dv_dt", x.dv_dt[i], "must be finite");
    if (!x.isa_dev_K.empty() && !std::isfinite(x.isa_dev_K[i])) return at("isa_dev_K", x.isa_dev_K[i], "must be finite");
  }
  return {};
}

/// The mass that explains a window of a track (estimate_mass()). With reduced climb power the
/// model's rate of climb peaks inside the mass range (C_pow,red falls with the mass): a climb faster
/// than that peak fits at it, inside the range, with a large RMS.
struct MassEstimate {
  double mass_kg = NAN;     ///< the estimate [kg], within [m_min, m_max]
  int bound = 0;            ///< −1: on m_min, +1: on m_max (the data ask for a mass beyond it), 0: inside
  double rms_mps = NAN;     ///< RMS of the model's rate of climb minus the observed one at the estimate [m/s]
  std::size_t points = 0;   ///< the points fitted
};

namespace detail {

/// The coefficients of a flight at a point's ΔT_ISA (those of `k` but for the ΔT-dependent ones).
inline const generic::Coefficients<double>& coefficients_at(const generic::Coefficients<double>& k0, const Opf& o,
                                                            const ObservedTrack& x, std::size_t i, AtmosphereModel model,
                                                            generic::Coefficients<double>& buf) {
  if (x.isa_dev_K.empty()) return k0;
  buf = k0;
  generic::set_temperature_deviation(buf, o, Environment{x.isa_dev_K[i], model});
  return buf;
}

/// The model's rate of climb [m/s] at point i of a window at mass m: the power of the phase's thrust
/// and drag (climb: max climb thrust with reduced power, clean drag; descent: the descent thrust and
/// drag of the configuration of 3.5 at the point) at the observed V, less the power of the observed
/// TAS rate (rocd_for_tas_rate()).
template <EngineType E>
double model_rocd(const generic::Coefficients<double>& k, Phase phase, const ObservedTrack& x, std::size_t i, double m,
                  double h_field_m) {
  using namespace generic;
  const double h = x.h_m[i], v = x.vtas[i];
  const Laws<bool> laws = laws_at(k, h, m);
  const Air air = atmosphere(h, k.atm, laws.above_trop);
  Forces<double> f;
  if (phase == Phase::Climb) {
    f = climb_at_speed<E>(k, laws, h, m, air, v, 1.0, 1.0);
  } else {
    const double config = descent_configuration_of(k, h - h_field_m, tas_to_cas(v, air), m);
    f = descent_at_speed<E>(k, laws, h, m, air, v, 1.0, config, 1.0);
  }
  return rocd_for_tas_rate((f.thrust_N - f.drag_N) * v * f.cpow_red, v, m, x.dv_dt[i], temperature_ratio(air, k.atm));
}

/// Σ (model − observed rate of climb)² over the window at mass m.
template <EngineType E>
double fit_cost(const generic::Coefficients<double>& k, const Opf& o, AtmosphereModel model, Phase phase,
                const ObservedTrack& x, std::size_t i0, std::size_t i1, double m, double h_field_m) {
  generic::Coefficients<double> buf;
  double s = 0.0;
  for (std::size_t i = i0; i < i1; ++i) {
    const double r = model_rocd<E>(coefficients_at(k, o, x, i, model, buf), phase, x, i, m, h_field_m) - x.rocd_mps[i];
    s += r * r;
  }
  return s;
}

/// The minimum of a function of one variable on [lo, hi]: the best of a grid of `n` points, then a
/// golden-section search in the cells around it (the cost of a mass fit is smooth and, over the
/// masses of a model, has one minimum; the grid guards against a flat start).
template <class F>
double minimise_on(F&& cost, double lo, double hi, int n = 24) {
  int best = 0;
  double best_cost = HUGE_VAL;
  for (int j = 0; j <= n; ++j) {
    const double c = cost(lo + (hi - lo) * j / n);
    if (c < best_cost) best_cost = c, best = j;
  }
  double a = lo + (hi - lo) * std::max(best - 1, 0) / n, b = lo + (hi - lo) * std::min(best + 1, n) / n;
  const double g = (std::sqrt(5.0) - 1.0) / 2.0;
  double x1 = b - g * (b - a), x2 = a + g * (b - a), f1 = cost(x1), f2 = cost(x2);
  while (b - a > 1e-7 * (hi - lo)) {
    if (f1 < f2) b = x2, x2 = x1, f2 = f1, x1 = b - g * (b - a), f1 = cost(x1);
    else a = x1, x1 = x2, f1 = f2, x2 = a + g * (b - a), f2 = cost(x2);
  }
  const double x = 0.5 * (a + b);
  return best_cost < cost(x) ? lo + (hi - lo) * best / n : x;
}

}  // namespace detail

/// The mass [kg] that explains the energy rate of points [i0, i1) of a climb (phase Climb) or a
/// descent (Descent) of a track: the least-squares fit of the model's rate of climb at the observed
/// TAS and TAS rate to the observed one, over [m_min, m_max] of the OPF; on a bound it is flagged.
/// The mass is taken constant over the window (a few minutes: a fraction of a percent of fuel).
/// @param ac the aircraft model
/// @param gl the global parameters
/// @param x the track (track_error() empty)
/// @param i0 first point of the window
/// @param i1 one past its last point (i0 < i1 ≤ x.size())
/// @param phase Phase::Climb (max climb thrust, reduced power) or Phase::Descent (descent thrust)
/// @param env ΔT_ISA (where the track gives none) and atmosphere model
/// @param h_field_m the field elevation [m] of the descent's configuration thresholds
/// @param reduced_power whether reduced climb power applies (3.8)
/// @return the estimate, its bound flag and residual
/// @throws std::invalid_argument for a bad track or window
inline MassEstimate estimate_mass(const AircraftModel& ac, const Globals& gl, const ObservedTrack& x, std::size_t i0,
                                  std::size_t i1, Phase phase, const Environment& env = {}, double h_field_m = 0.0,
                                  bool reduced_power = true) {
  if (const std::string e = track_error(x); !e.empty()) throw std::invalid_argument("badatp::estimate_mass: " + e);
  if (!(i0 < i1 && i1 <= x.size()))
    throw std::invalid_argument("badatp::estimate_mass: the window [" + std::to_string(i0) + ", " + std::to_string(i1) +
                                ") is not within the track's " + std::to_string(x.size()) + " points");
  if (phase != Phase::Climb && phase != Phase::Descent)
    throw std::invalid_argument("badatp::estimate_mass: the phase must be climb or descent");
  const generic::Coefficients<double> k = generic::coefficients(ac, gl, env, reduced_power);
  const double lo = k.m_min_kg, hi = k.m_max_kg;
  const auto cost = [&](double m) {
    return detail::with_engine(ac.opf.engine, [&](auto e) {
      return detail::fit_cost<decltype(e)::value>(k, ac.opf, env.model, phase, x, i0, i1, m, h_field_m);
    });
  };
  MassEstimate r;
  r.mass_kg = detail::minimise_on(cost, lo, hi);
  r.points = i1 - i0;
  r.rms_mps = std::sqrt(cost(r.mass_kg) / static_cast<double>(r.points));
  const double tol = 1e-4 * (hi - lo);
  r.bound = r.mass_kg <= lo + tol ? -1 : r.mass_kg >= hi - tol ? 1 : 0;
  return r;
}

/// Flags of the points of fuel_along_track().
enum TrackFlag : std::uint32_t {
  kTrackMassOutside = 1u << 0,   ///< the mass lies outside [m_min, m_max] of the OPF
  kTrackAboveMaxThrust = 1u << 1,  ///< the thrust the rates need exceeds the max climb thrust (3.7.1)
  kTrackIdle = 1u << 2,          ///< the fuel flow is the idle flow (3.9-4): the thrust needed is less
};

/// Thrust, drag, fuel flow and mass along a track (fuel_along_track()), one element per point.
struct TrackFuel {
  std::vector<double> mass_kg;         ///< mass [kg] (the initial mass less the fuel burnt)
  std::vector<double> thrust_N;        ///< the thrust the observed rates need [N]
  std::vector<double> drag_N;          ///< drag of the configuration [N]
  std::vector<double> fuel_flow_kgps;  ///< fuel flow [kg/s]
  std::vector<double> fuel_kg;         ///< fuel burnt since the first point [kg]
  std::vector<int> phase;              ///< Phase as int: Climb 0, Cruise (level) 1, Descent 2
  std::vector<int> config;             ///< Configuration as int (3.5)
  std::vector<std::uint32_t> flags;    ///< TrackFlag bits
};

namespace detail {

/// Thrust, drag, fuel flow, configuration and flags at point i at mass m (see fuel_along_track()).
template <EngineType E>
void fuel_point(const generic::Coefficients<double>& k, const ObservedTrack& x, std::size_t i, double m, Phase phase,
                double h_field_m, TrackFuel& out) {
  using namespace generic;
  const double h = x.h_m[i], v = x.vtas[i], h_ft = h / units::ft, v_kt = v / units::kt;
  const Air air = atmosphere(h, k.atm);
  double config = code(Configuration::CR);
  if (phase == Phase::Climb) config = climb_configuration_of(k, h - h_field_m);
  if (phase == Phase::Descent) config = descent_configuration_of(k, h - h_field_m, tas_to_cas(v, air), m);
  // Clean drag in climb, as the model flies it (3.6-2; TO/IC set only the minimum speed).
  const double drag = phase == Phase::Climb ? clean_drag(k, m, air, v, 1.0) : descent_drag(k, config, m, air, v, 1.0);
  const double thrust = thrust_for_rates(drag, v, m, x.rocd_mps[i], x.dv_dt[i], temperature_ratio(air, k.atm));
  const double idle = idle_fuel_flow<E>(k.fuel, h_ft);
  // 3.9: cruise fuel flow in level flight, the nominal flow on the thrust otherwise (pistons: their
  // constant flows, the idle one in descent), never below the idle flow.
  const double ff = phase == Phase::Cruise ? cruise_fuel_flow<E>(k.fuel, std::max(thrust, 0.0), v_kt)
                    : E == EngineType::Piston && phase == Phase::Descent ? idle
                                                                         : nominal_fuel_flow<E>(k.fuel, std::max(thrust, 0.0), v_kt);
  std::uint32_t flags = 0;
  if (thrust > max_climb_thrust_at<E>(k, h, v)) flags |= kTrackAboveMaxThrust;
  if (!(ff > idle)) flags |= kTrackIdle;
  out.thrust_N[i] = thrust;
  out.drag_N[i] = drag;
  out.fuel_flow_kgps[i] = std::max(ff, idle);  // 3.9: never below the minimum (idle) fuel flow
  out.config[i] = static_cast<int>(config);
  out.flags[i] = flags;
}

}  // namespace detail

/// Thrust, drag, fuel flow and mass along an observed track (no prediction): at each point the phase
/// from the observed rate of climb (level within ±level_vs_mps), the configuration of 3.5 (climb: by
/// height above the departure field; descent: by height above the destination field and CAS), the
/// drag there (the clean polar in climb), the thrust the energy equation needs for the observed
/// rates, the fuel flow of 3.9 on it (nominal; cruise fuel flow in level flight; never below the
/// idle flow), and the mass from `initial_mass_kg` less the fuel burnt (trapezoidal in time). A
/// mass outside [m_min, m_max] is accepted and flagged.
/// @param ac the aircraft model
/// @param gl the global parameters
/// @param x the track (track_error() empty)
/// @param initial_mass_kg the mass at the first point [kg], > 0
/// @param env ΔT_ISA (where the track gives none) and atmosphere model
/// @param h_departure_m departure field elevation [m] (climb configuration)
/// @param h_destination_m destination field elevation [m] (descent configuration)
/// @param level_vs_mps the rates of climb within ±this are level flight [m/s]
/// @return the arrays of TrackFuel
/// @throws std::invalid_argument for a bad track or mass
inline TrackFuel fuel_along_track(const AircraftModel& ac, const Globals& gl, const ObservedTrack& x,
                                  double initial_mass_kg, const Environment& env = {}, double h_departure_m = 0.0,
                                  double h_destination_m = 0.0, double level_vs_mps = 300.0 * units::fpm) {
  if (const std::string e = track_error(x); !e.empty()) throw std::invalid_argument("badatp::fuel_along_track: " + e);
  if (!(initial_mass_kg > 0 && std::isfinite(initial_mass_kg)))
    throw std::invalid_argument("badatp::fuel_along_track: initial_mass_kg must be positive and finite, got " +
                                number_text(initial_mass_kg));
  const std::size_t n = x.size();
  TrackFuel out;
  for (auto* v : {&out.mass_kg, &out.thrust_N, &out.drag_N, &out.fuel_flow_kgps, &out.fuel_kg}) v->assign(n, 0.0);
  out.phase.assign(n, 0);
  out.config.assign(n, 0);
  out.flags.assign(n, 0);
  const generic::Coefficients<double> k0 = generic::coefficients(ac, gl, env);
  generic::Coefficients<double> buf;
  double m = initial_mass_kg, burnt = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Phase phase = x.rocd_mps[i] > level_vs_mps ? Phase::Climb : x.rocd_mps[i] < -level_vs_mps ? Phase::Descent
                                                                                                : Phase::Cruise;
    const double field = phase == Phase::Climb ? h_departure_m : h_destination_m;
    const generic::Coefficients<double>& k = detail::coefficients_at(k0, ac.opf, x, i, env.model, buf);
    auto at = [&](double mass) {
      detail::with_engine(ac.opf.engine, [&](auto e) { detail::fuel_point<decltype(e)::value>(k, x, i, mass, phase, field, out); });
    };
    if (i > 0) {  // Heun: the flow at the mass the previous flow leaves, then the trapezoid of the two flows
      const double dt = x.t_s[i] - x.t_s[i - 1], f_prev = out.fuel_flow_kgps[i - 1];
      at(m - dt * f_prev);
      burnt += 0.5 * dt * (f_prev + out.fuel_flow_kgps[i]);
      m = initial_mass_kg - burnt;
    }
    at(m);  // the point's values at its mass
    out.phase[i] = static_cast<int>(phase);
    out.mass_kg[i] = m;
    out.fuel_kg[i] = burnt;
    if (!mass_range_error(ac, m).empty()) out.flags[i] |= kTrackMassOutside;
  }
  return out;
}

}  // namespace badatp
