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
#include <stdexcept>
#include <utility>

#include "badatp/arrays/numeric_eigen.hpp"
#include "badatp/model/point.hpp"
#include "badatp/model/speed_schedule.hpp"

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
  /// @var isa_dev_K
  /// Input (optional): ΔT_ISA [K], one per condition (the same size as h_m); empty: the
  /// environment's ΔT_ISA for every condition.
  Eigen::ArrayXd h_m, mass_kg, isa_dev_K;         // inputs: altitude [m], mass [kg], ΔT_ISA [K]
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

namespace detail {

/// The band of schedule `sc` at every altitude of a block (the generic band, one per element), with
/// the crossover altitude of each element's atmosphere where `trans` is given.
inline generic::ScheduleBand<num::Block> schedule_bands(const SpeedSchedule& sc, const num::Block& h,
                                                        const num::Block* trans = nullptr) {
  auto C = [&](double v) { return num::constant_like(h, v); };
  const generic::ScheduleBand<double> b0 = schedule_band(sc, 0);
  generic::ScheduleBand<num::Block> r{C(b0.lo_m), C(b0.hi_m),      C(b0.inc_kt), C(b0.cap_kt),          C(b0.top),
                                      C(b0.mach), C(b0.h_trans_m), C(b0.c_vmin), C(b0.v_stall_ref_mps), C(b0.m_ref_kg)};
  for (int i = 1; i < sc.n; ++i) {
    const generic::ScheduleBand<double> bi = schedule_band(sc, i);
    const num::mask_t<num::Block> in = generic::in_band(bi, h);
    r.lo_m = num::select(in, bi.lo_m, r.lo_m);
    r.hi_m = num::select(in, bi.hi_m, r.hi_m);
    r.inc_kt = num::select(in, bi.inc_kt, r.inc_kt);
    r.cap_kt = num::select(in, bi.cap_kt, r.cap_kt);
    r.top = num::select(in, bi.top, r.top);
  }
  if (trans) r.h_trans_m = *trans;
  return r;
}

/// The coefficients of a block of conditions with one ΔT_ISA each: those of the flight (`k`, at any
/// ΔT_ISA) with the ΔT_ISA-dependent ones (generic::set_temperature_deviation()) of each element's,
/// and each element's crossover altitude of the schedule (crossover pressure ratio `delta_trans`).
inline generic::Coefficients<num::Block> block_coefficients(const generic::Coefficients<double>& k, const Opf& o,
                                                            const num::Block& dT, AtmosphereModel model,
                                                            double delta_trans, num::Block& h_trans) {
  generic::Coefficients<num::Block> kb{};
  generic::for_each_coefficient(kb, k, [&](num::Block& d, const double& v) { d = num::constant_like(dT, v); });
  h_trans.resize(dT.size());
  generic::Coefficients<double> ki = k;
  for (Eigen::Index j = 0; j < dT.size(); ++j) {
    const Environment env{dT[j], model};
    generic::set_temperature_deviation(ki, o, env);
    kb.atm.T0_p[j] = ki.atm.T0_p, kb.atm.h_trop[j] = ki.atm.h_trop, kb.atm.dT_T[j] = ki.atm.dT_T;
    kb.thrust_factor[j] = ki.thrust_factor;
    kb.hmax_base_ft[j] = ki.hmax_base_ft;
    h_trans[j] = generic::crossover_altitude_of_ratio(delta_trans, ki.atm);  // schedule_crossover_m() of the element
  }
  return kb;
}

/// One block of a batch: the point composition (generic::point_at(), the tables' control cases) at
/// every condition, written into b's outputs from j0.
template <Phase P, EngineType E, class Num, class C>
void batch_block(const generic::Coefficients<C>& k, const generic::ScheduleBand<num::Block>& band,
                 const num::Block& h, const num::Block& m, PointBatch& b, Eigen::Index j0) {
  using num::Block;
  const num::mask_t<Block> is_mach = generic::schedule_is_mach(band, h);  // 4.1 - 4.3: Mach above the crossover
  const generic::PointQuery<Block, num::mask_t<Block>> q{
      h, m, h, generic::laws_at(k, h, m), is_mach, Block(generic::band_cas<Num>(band, m)), band.mach, Block(),
      !is_mach, num::constant_like(h, -1.0), 1.0};
  const generic::PointValues<Block> v =
      generic::point_at<P, SpeedLaw::ConstantCas, E, Num, generic::Control::Table>(k, q);
  const Eigen::Index len = h.size();
  const std::pair<Eigen::ArrayXd*, const Block*> outputs[] = {
      {&b.T, &v.air.T},           {&b.p, &v.air.p},           {&b.rho, &v.air.rho},         {&b.a, &v.air.a},
      {&b.vcas, &v.speed.vcas},   {&b.vtas, &v.speed.vtas},   {&b.mach, &v.speed.mach},     {&b.thrust_N, &v.f.thrust_N},
      {&b.drag_N, &v.f.drag_N},   {&b.fuel_kgps, &v.f.fuel_kgps}, {&b.esf, &v.f.esf},       {&b.cpow_red, &v.f.cpow_red},
      {&b.rocd_mps, &v.f.rocd_mps}};
  for (const auto& [out, block] : outputs) out->segment(j0, len) = *block;
  b.config.segment(j0, len) = v.config.template cast<int>();
}

}  // namespace detail

/// Point performance of `phase` on the airline-procedure schedule at every condition (h_m[i],
/// mass_kg[i], and isa_dev_K[i] when given) of `b`, as point_performance() computes it for one
/// condition (PTF conventions: reduced climb power, thrust = drag in cruise, descent thrust by h_des
/// and configuration; field elevation 0): the point composition generic::point_at() on blocks.
/// `Num` is the numeric policy (num::Exact: bit for bit the scalar path; num::Fast: vectorised
/// pow/exp/log). Evaluated in blocks of num::kBlockSize on the stack; only the outputs are allocated.
/// @tparam Num the numeric policy, num::Exact (default) or num::Fast
/// @param ac the aircraft model
/// @param gl the global parameters
/// @param phase the phase (Landed counts as descent)
/// @param b in: h_m [m] and mass_kg [kg] of equal sizes (masses > 0), isa_dev_K [K] empty or of
///        their size (finite); out: the other arrays, resized
/// @param env temperature deviation ΔT_ISA [K] (finite; where b.isa_dev_K is empty) and atmosphere model
/// @throws std::invalid_argument when isa_dev_K is neither empty nor of h_m's size
template <class Num = num::Exact>
void point_performance_batch(const AircraftModel& ac, const Globals& gl, Phase phase, PointBatch& b,
                             const Environment& env = {}) {
  using num::Block;
  const Eigen::Index n = b.h_m.size();
  const bool per_element = b.isa_dev_K.size() != 0;
  if (per_element && b.isa_dev_K.size() != n)
    throw std::invalid_argument("badatp::point_performance_batch: isa_dev_K must be empty or of the size of h_m");
  b.resize(n);
  const Phase ph = phase == Phase::Landed ? Phase::Descent : phase;
  const generic::Coefficients<double> k = generic::coefficients(ac, gl, env);
  const SpeedSchedule sc = speed_schedule(ac, gl, ph, schedule_crossovers(ac, env).of(ph));
  const double delta_trans = schedule_crossover_ratio(ac, ph);
  for (Eigen::Index j0 = 0; j0 < n; j0 += num::kBlockSize) {
    const Eigen::Index len = std::min<Eigen::Index>(num::kBlockSize, n - j0);
    const Block h = b.h_m.segment(j0, len), m = b.mass_kg.segment(j0, len);
    detail::with_phase(ph, [&](auto p) {
      detail::with_engine(ac.opf.engine, [&](auto e) {
        constexpr Phase P = decltype(p)::value;
        constexpr EngineType E = decltype(e)::value;
        if (!per_element) {
          detail::batch_block<P, E, Num>(k, detail::schedule_bands(sc, h), h, m, b, j0);
        } else {
          Block h_trans;
          const generic::Coefficients<Block> kb =
              detail::block_coefficients(k, ac.opf, b.isa_dev_K.segment(j0, len), env.model, delta_trans, h_trans);
          detail::batch_block<P, E, Num>(kb, detail::schedule_bands(sc, h, &h_trans), h, m, b, j0);
        }
      });
    });
  }
}

}  // namespace badatp
