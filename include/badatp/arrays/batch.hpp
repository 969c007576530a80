/// @file
/// @brief Batch point performance over many flight conditions with Eigen arrays (structure of arrays).
///
/// The generic model of point_performance() (BADA 3.7 sections 3 and 4, 6.6 note j) evaluated on
/// blocks of conditions. With the exact numeric policy (the default) every element is bit for bit the
/// scalar point_performance() of its condition; num::Fast uses vectorised pow/exp/log.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <utility>

#include "badatp/arrays/numeric_eigen.hpp"
#include "badatp/model/point.hpp"

namespace badatp {

/// Inputs and outputs of a batch, one element per flight condition (SI, like PointPerformance).
struct PointBatch {
  /// @var h_m
  /// Input: altitude [m], one per condition.
  /// @var mass_kg
  /// Input: mass [kg], one per condition (the same size as h_m).
  /// @var T
  /// Output: temperature [K].
  /// @var p
  /// Output: pressure [Pa].
  /// @var rho
  /// Output: density [kg/m^3].
  /// @var a
  /// Output: speed of sound [m/s].
  /// @var vcas
  /// Output: calibrated airspeed of the schedule [m/s].
  /// @var vtas
  /// Output: true airspeed [m/s].
  /// @var mach
  /// Output: Mach number [-].
  /// @var thrust_N
  /// Output: thrust [N].
  /// @var drag_N
  /// Output: drag [N].
  /// @var fuel_kgps
  /// Output: fuel flow [kg/s].
  /// @var esf
  /// Output: energy share factor [-].
  /// @var cpow_red
  /// Output: reduced climb power coefficient [-] (1 outside climb).
  /// @var rocd_mps
  /// Output: rate of climb (> 0) or descent (< 0) [m/s].
  Eigen::ArrayXd h_m, mass_kg;                    // inputs: altitude [m], mass [kg]
  Eigen::ArrayXd T, p, rho, a;                    // atmosphere
  Eigen::ArrayXd vcas, vtas, mach;                // scheduled speed [m/s], Mach [-]
  Eigen::ArrayXd thrust_N, drag_N, fuel_kgps, esf, cpow_red, rocd_mps;
  Eigen::ArrayXi config;                          ///< output: Configuration as int (TO 0 … LD 4)

  /// Resize the outputs for n conditions (the inputs are set by the caller).
  /// @param n number of conditions, ≥ 0 (the size of h_m and mass_kg)
  void resize(Eigen::Index n) {
    for (auto* x : {&T, &p, &rho, &a, &vcas, &vtas, &mach, &thrust_N, &drag_N, &fuel_kgps, &esf, &cpow_red, &rocd_mps})
      x->resize(n);
    config.resize(n);
  }
};

/// Point performance of `phase` on the airline-procedure schedule at every (h_m[i], mass_kg[i]) of
/// `b`, as point_performance() computes it for one condition (PTF conventions: reduced climb power,
/// thrust = drag in cruise, descent thrust by h_des and configuration; field elevation 0). `Num` is
/// the numeric policy (num::Exact: bit for bit the scalar path; num::Fast: vectorised pow/exp/log).
/// Evaluated in blocks of num::kBlockSize on the stack; only the outputs are allocated.
/// @tparam Num the numeric policy, num::Exact (default) or num::Fast
/// @param ac the aircraft model
/// @param gl the global parameters
/// @param phase the phase (Landed counts as descent)
/// @param b in: h_m [m] and mass_kg [kg] of equal sizes (masses > 0); out: the other arrays, resized
/// @param env temperature deviation ΔT_ISA [K] (finite) and atmosphere model
template <class Num = num::Exact>
void point_performance_batch(const AircraftModel& ac, const Globals& gl, Phase phase, PointBatch& b,
                             const Environment& env = {}) {
  using num::Block;
  const Eigen::Index n = b.h_m.size();
  b.resize(n);
  const Phase ph = phase == Phase::Landed ? Phase::Descent : phase;
  const generic::Coefficients<double> k = generic::coefficients(ac, gl, env);
  const SpeedSchedule sc = speed_schedule(ac, gl, ph, schedule_crossovers(ac, env).of(ph));
  // The band of the schedule at every altitude of a block (the generic band, one per element).
  const auto band_at = [&sc](const Block& h) {
    auto C = [&](double v) { return num::constant_like(h, v); };
    const generic::ScheduleBand<double> b0 = schedule_band(sc, 0);
    generic::ScheduleBand<Block> r{C(b0.lo_m), C(b0.hi_m),      C(b0.inc_kt), C(b0.cap_kt),          C(b0.top),
                                   C(b0.mach), C(b0.h_trans_m), C(b0.c_vmin), C(b0.v_stall_ref_mps), C(b0.m_ref_kg)};
    for (int i = 1; i < sc.n; ++i) {
      const generic::ScheduleBand<double> bi = schedule_band(sc, i);
      const num::mask_t<Block> in = generic::in_band(bi, h);
      r.lo_m = num::select(in, bi.lo_m, r.lo_m);
      r.hi_m = num::select(in, bi.hi_m, r.hi_m);
      r.inc_kt = num::select(in, bi.inc_kt, r.inc_kt);
      r.cap_kt = num::select(in, bi.cap_kt, r.cap_kt);
      r.top = num::select(in, bi.top, r.top);
    }
    return r;
  };
  for (Eigen::Index j0 = 0; j0 < n; j0 += num::kBlockSize) {
    const Eigen::Index len = std::min<Eigen::Index>(num::kBlockSize, n - j0);
    const Block h = b.h_m.segment(j0, len), m = b.mass_kg.segment(j0, len);
    // The schedule's speed (4.1 - 4.3): CAS by band, Mach above the crossover.
    const generic::ScheduleBand<Block> band = band_at(h);
    const num::mask_t<Block> is_mach = generic::schedule_is_mach(band, h);
    const BasicAir<Block> air = generic::atmosphere<Num>(h, k.atm);
    const generic::Speeds<Block> at_cas = generic::speeds_at_cas<Num>(Block(generic::band_cas<Num>(band, m)), air);
    const generic::Speeds<Block> at_mach = generic::speeds_at_mach<Num>(sc.mach, air);
    const generic::Speeds<Block> spd{num::select(is_mach, at_mach.vtas, at_cas.vtas),
                                     num::select(is_mach, at_mach.vcas, at_cas.vcas),
                                     num::select(is_mach, at_mach.mach, at_cas.mach)};
    // Configuration (3.5), energy share factor (3.1), the point of the phase.
    Block config;
    if (ph == Phase::Climb) {
      config = generic::climb_configuration_of(k, h);
    } else if (ph == Phase::Cruise) {
      config = num::constant_like(h, generic::code(Configuration::CR));
    } else {
      config = generic::descent_configuration_of<Num>(k, h, spd.vcas, m);
    }
    const generic::Laws<num::mask_t<Block>> laws = generic::laws_at(k, h, m);
    const Block esf = generic::energy_share_constant_speed<Num>(spd.mach, !is_mach, !laws.above_trop,
                                                                generic::temperature_ratio(air, k.atm));
    const generic::Forces<Block> f = detail::with_engine(ac.opf.engine, [&](auto e) {
      constexpr EngineType E = decltype(e)::value;
      if (ph == Phase::Climb) return generic::climb_at_speed<E>(k, laws, h, m, air, spd.vtas, esf, 1.0);
      if (ph == Phase::Cruise) return generic::cruise_at_speed<E>(k, h, m, air, spd.vtas, 1.0);
      return generic::descent_at_speed<E>(k, laws, h, m, air, spd.vtas, esf, config, 1.0);
    });
    const std::pair<Eigen::ArrayXd*, const Block*> outputs[] = {
        {&b.T, &air.T},           {&b.p, &air.p},           {&b.rho, &air.rho},           {&b.a, &air.a},
        {&b.vcas, &spd.vcas},     {&b.vtas, &spd.vtas},     {&b.mach, &spd.mach},         {&b.thrust_N, &f.thrust_N},
        {&b.drag_N, &f.drag_N},   {&b.fuel_kgps, &f.fuel_kgps}, {&b.esf, &f.esf},         {&b.cpow_red, &f.cpow_red},
        {&b.rocd_mps, &f.rocd_mps}};
    for (const auto& [out, block] : outputs) out->segment(j0, len) = *block;
    b.config.segment(j0, len) = config.cast<int>();
  }
}


}  // namespace badatp
