// Internal: the vectorised step of badatp::Fleet (fleet.hpp). One lane per aircraft, structure of
// arrays, Eigen array expressions with select() for the piecewise laws (engine type, phase, speed
// band, CAS/Mach, tropopause, h_des, reduced-power cut-off).
//
// It integrates the steps that the scalar detail::advance() (trajectory.hpp) takes in one RK4 piece
// — a constant-CAS or constant-Mach law whose mode does not change within the step — with exactly
// the scalar path's floating-point operations, in the same order, so the results are the same bit
// for bit. The transcendental functions (std::pow, std::exp) are called per lane, the library's own:
// Eigen's vectorised pow/exp would differ from them in the last bit. A lane whose step the kernel
// cannot take exactly (an acceleration, approach or landing configuration, a mode change or a phase
// end inside the step, a speed on a configuration threshold, a rate of climb near the ceiling
// residual) is flagged, and Fleet::step() gives it to the scalar detail::advance() instead.
#pragma once

#include <Eigen/Core>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <vector>

#include "badatp/trajectory.hpp"

namespace badatp::detail {

class FleetKernel {
 public:
  using Arr = Eigen::ArrayXd;
  using Int = Eigen::ArrayXi;
  static constexpr int kBands = 7;
  /// Number of per-lane arrays of doubles (constants, mode, cache).
  static constexpr std::size_t kLaneDoubles = 59 + 3 * kBands;

  FleetKernel() {
    darrays_ = {&jet, &turboprop, &piston, &ctc0, &ctc1, &ctc2, &thrust_factor, &cf1, &cf2, &cf3, &cf4, &cfcr,
                &s_m2, &cd0, &cd2, &m_ref_kg, &m_max_kg, &m_min_kg, &c_red, &reduced_on, &hmax_zero, &hmax_a_ft,
                &g_w, &h_mo_ft, &dT, &pressure_alt, &T0_p, &h_trop, &p_trop, &ctdes_high, &ctdes_low, &h_des,
                &c_tcr, &des_drag_factor, &cruise_h_target, &h_dep, &h_dest, &h_to_m, &h_ic_m, &h_ld_m, &h_ap_m,
                &vs_cr_mps, &vs_ap_mps, &c_vmin, &sched_vs_mps, &sched_hx, &sched_mach, &sched_top, &md_band,
                &md_above, &md_config, &md_reduced, &md_high, &cache_valid, &cT, &cp, &crho, &ca, &cvtas};
    for (int b = 0; b < kBands; ++b) darrays_.insert(darrays_.end(), {&lower[b], &inc[b], &cap[b]});
    assert(darrays_.size() == kLaneDoubles);
  }

  // ---- per-lane constants of the flight (set by set_flight, set_schedule and set_mode) ----
  Arr jet, turboprop, piston;                     ///< engine type masks (1/0)
  Arr ctc0, ctc1, ctc2, thrust_factor;            ///< eq. 3.7-1 … 3.7-4
  Arr cf1, cf2, cf3, cf4, cfcr;                   ///< eq. 3.9-1 … 3.9-8
  Arr s_m2, cd0, cd2;                             ///< clean polar, eq. 3.6-2
  Arr m_ref_kg, m_max_kg, m_min_kg, c_red, reduced_on;
  Arr hmax_zero, hmax_a_ft, g_w, h_mo_ft;         ///< eq. 3.5-1: h_max + G_t·ΔT_eff (ft), G_w, h_MO
  Arr dT, pressure_alt, T0_p, h_trop, p_trop;     ///< atmosphere (3.2)
  Arr ctdes_high, ctdes_low, h_des, c_tcr, des_drag_factor;
  Arr cruise_h_target, h_dep, h_dest, h_to_m, h_ic_m, h_ld_m, h_ap_m;
  Arr vs_cr_mps, vs_ap_mps, c_vmin;
  // speed schedule of the lane's current phase: band lower bounds [m], CAS = min(base + inc, cap) [kt]
  Arr lower[kBands], inc[kBands], cap[kBands];
  Arr sched_vs_mps, sched_hx, sched_mach, sched_top;
  // the lane's mode at the start of the step (Mode of trajectory.hpp, as numbers)
  Arr md_band, md_above, md_config, md_reduced, md_high;
  // the air and TAS at the lane's state, valid after a step the kernel took (the next step's stage 1)
  Arr cache_valid, cT, cp, crho, ca, cvtas;

  std::vector<const FlightEnvironment*> env;  ///< for the wind profile

  void resize(Eigen::Index n) {
    for (Arr* a : darrays_) a->conservativeResize(n);
    env.resize(static_cast<std::size_t>(n), nullptr);
  }
  /// Copy lane `from` into lane `to` (Fleet::remove).
  void move_lane(Eigen::Index to, Eigen::Index from) {
    for (Arr* a : darrays_) (*a)[to] = (*a)[from];
    env[static_cast<std::size_t>(to)] = env[static_cast<std::size_t>(from)];
  }

  /// The constants of a flight (the aircraft, its intent and environment).
  void set_flight(Eigen::Index i, const Context& c) {
    const Opf& o = c.ac.opf;
    const Globals& g = c.gl;
    const Environment& atm = c.env.atmosphere;
    jet[i] = o.engine == EngineType::Jet;
    turboprop[i] = o.engine == EngineType::Turboprop;
    piston[i] = o.engine == EngineType::Piston;
    ctc0[i] = o.ctc[0];
    ctc1[i] = o.ctc[1];
    ctc2[i] = o.ctc[2];
    thrust_factor[i] = thrust_temperature_factor(o, atm.dT_isa_K);
    cf1[i] = o.cf1;
    cf2[i] = o.cf2;
    cf3[i] = o.cf3;
    cf4[i] = o.cf4;
    cfcr[i] = o.cfcr;
    s_m2[i] = o.s_m2;
    cd0[i] = o.aero(AeroConfigIndex::CR).cd0;
    cd2[i] = o.aero(AeroConfigIndex::CR).cd2;
    m_ref_kg[i] = o.m_ref_t * units::tonne;
    m_max_kg[i] = o.m_max_t * units::tonne;
    m_min_kg[i] = o.m_min_t * units::tonne;
    c_red[i] = reduced_power_coefficient(o, g);
    reduced_on[i] = c.intent.reduced_power;
    hmax_zero[i] = o.h_max_ft == 0.0;
    hmax_a_ft[i] = o.h_max_ft + o.g_t_ft_per_K * std::max(0.0, atm.dT_isa_K - o.ctc[3]);  // eq. 3.5-1
    g_w[i] = o.g_w_ft_per_kg;
    h_mo_ft[i] = o.h_mo_ft;
    dT[i] = atm.dT_isa_K;
    pressure_alt[i] = atm.model == AtmosphereModel::PressureAltitude;
    T0_p[i] = atm.model == AtmosphereModel::PressureAltitude ? constants::T0 : constants::T0 + atm.dT_isa_K;
    h_trop[i] = c.h_trop;
    p_trop[i] = constants::p0 * std::pow((T0_p[i] + constants::kappa_T * c.h_trop) / T0_p[i], p_exponent);
    ctdes_high[i] = o.ctdes_high;
    ctdes_low[i] = o.ctdes_low;
    h_des[i] = c.h_des;
    c_tcr[i] = g.c_tcr;
    des_drag_factor[i] = c.intent.expedited_descent ? g.c_des_exp : 1.0;
    cruise_h_target[i] = c.intent.cruise_h_m;
    h_dep[i] = c.env.h_departure_m;
    h_dest[i] = c.env.h_destination_m;
    h_to_m[i] = units::ft_to_m(g.h_max_to_ft);
    h_ic_m[i] = units::ft_to_m(g.h_max_ic_ft);
    h_ld_m[i] = units::ft_to_m(g.h_max_ld_ft);
    h_ap_m[i] = units::ft_to_m(g.h_max_ap_ft);
    vs_cr_mps[i] = units::kt_to_mps(o.aero(AeroConfigIndex::CR).vstall_kt);
    vs_ap_mps[i] = units::kt_to_mps(o.aero(AeroConfigIndex::AP).vstall_kt);
    c_vmin[i] = g.c_vmin;
    env[static_cast<std::size_t>(i)] = &c.env;
    sched_top[i] = -1;  // no schedule yet
    cache_valid[i] = 0;
  }

  /// The speed schedule of `phase` (4.1 … 4.3) as band tables, in the scalar schedules' numbers.
  void set_schedule(Eigen::Index i, const Context& c, FlightPhase phase) {
    const Opf& o = c.ac.opf;
    const Globals& g = c.gl;
    const auto& s = c.ac.apf.nominal();
    const bool jet_ac = o.engine == EngineType::Jet;
    Band bands[kBands];
    int n = 0;
    bool monotonic = true;
    double field = 0.0, vs_kt = 0.0;
    SpeedOverride ov;
    if (phase == FlightPhase::Climb) {
      ov = c.intent.climb_speeds;
      const double v1 = pick(ov.v1_kt, s.v_cl1_kt), v2 = pick(ov.v2_kt, s.v_cl2_kt);
      field = c.env.h_departure_m;
      vs_kt = o.aero(AeroConfigIndex::TO).vstall_kt;
      if (jet_ac) {
        const Band b[] = {{0, g.v_dcl_kt[0], true},    {1500, g.v_dcl_kt[1], true}, {3000, g.v_dcl_kt[2], true},
                          {4000, g.v_dcl_kt[3], true}, {5000, g.v_dcl_kt[4], true}, {6000, std::min(v1, 250.0), false},
                          {10000, v2, false}};  // eq. 4.1-1 … 4.1-5 (increments; constant bands as speeds)
        n = 7;
        std::copy(std::begin(b), std::end(b), bands);
      } else {
        const Band b[] = {{0, g.v_dcl_kt[5], true}, {500, g.v_dcl_kt[6], true}, {1000, g.v_dcl_kt[7], true},
                          {1500, std::min(v1, 250.0), false}, {10000, v2, false}};  // eq. 4.1-6 … 4.1-8
        n = 5;
        std::copy(std::begin(b), std::end(b), bands);
      }
      sched_mach[i] = pick(ov.mach, s.m_cl);
      sched_hx[i] = c.x.climb_m;
    } else if (phase == FlightPhase::Cruise) {
      ov = c.intent.cruise_speeds;
      const double v1 = pick(ov.v1_kt, s.v_cr1_kt), v2 = pick(ov.v2_kt, s.v_cr2_kt);
      monotonic = false;
      const Band b[] = {{0, jet_ac ? 170.0 : 150.0, false},
                        {3000, std::min(v1, jet_ac ? 220.0 : 180.0), false},
                        {6000, std::min(v1, 250.0), false},
                        {jet_ac ? 14000.0 : 10000.0, v2, false}};  // 4.2
      n = 4;
      std::copy(std::begin(b), std::end(b), bands);
      sched_mach[i] = pick(ov.mach, s.m_cr);
      sched_hx[i] = c.x.cruise_m;
    } else {
      ov = c.intent.descent_speeds;
      const double v1 = pick(ov.v1_kt, s.v_des1_kt), v2 = pick(ov.v2_kt, s.v_des2_kt);
      field = c.env.h_destination_m;
      vs_kt = o.aero(AeroConfigIndex::LD).vstall_kt;
      if (o.engine != EngineType::Piston) {
        const Band b[] = {{0, g.v_ddes_kt[0], true},    {1000, g.v_ddes_kt[1], true}, {1500, g.v_ddes_kt[2], true},
                          {2000, g.v_ddes_kt[3], true}, {3000, std::min(v1, 220.0), false},
                          {6000, std::min(v1, 250.0), false}, {10000, v2, false}};  // eq. 4.3-1 … 4.3-4
        n = 7;
        std::copy(std::begin(b), std::end(b), bands);
      } else {
        const Band b[] = {{0, g.v_ddes_kt[4], true}, {500, g.v_ddes_kt[5], true}, {1000, g.v_ddes_kt[6], true},
                          {1500, v1, false}, {10000, v2, false}};  // eq. 4.3-5 … 4.3-7
        n = 5;
        std::copy(std::begin(b), std::end(b), bands);
      }
      sched_mach[i] = pick(ov.mach, s.m_des);
      sched_hx[i] = c.x.descent_m;
    }
    // Lower bounds as band_speed_kt() makes them (non-decreasing, stall bands above the field).
    double prev = -HUGE_VAL;
    for (int b = 0; b < kBands; ++b) {
      if (b < n) {
        prev = std::max(prev, (bands[b].agl ? field : 0.0) + units::ft_to_m(bands[b].lower_ft));
        lower[b][i] = prev;
      } else {
        lower[b][i] = HUGE_VAL;
      }
    }
    // CAS of band b = min over the bands from b up (the ceiling rule, when monotonic). The stall-based
    // bands are base + increment with one base per lane, so min(base + inc_j) = base + min(inc_j)
    // (rounding is monotonic); the constant bands give a cap.
    for (int b = 0; b < kBands; ++b) {
      double m_inc = HUGE_VAL, m_cap = HUGE_VAL;
      if (b < n) {
        for (int j = b; j < (monotonic ? n : b + 1); ++j) {
          if (bands[j].agl) m_inc = std::min(m_inc, bands[j].vcas_kt);
          else m_cap = std::min(m_cap, bands[j].vcas_kt);
        }
      }
      inc[b][i] = m_inc;
      cap[b][i] = m_cap;
    }
    sched_vs_mps[i] = units::kt_to_mps(vs_kt);
    sched_top[i] = n - 1;
    cache_valid[i] = 0;
  }

  /// The mode of a lane (what the kernel must find again at the end of a step it takes).
  void set_mode(Eigen::Index i, const Mode& md) {
    md_band[i] = md.band;
    md_above[i] = md.above_trop;
    md_config[i] = static_cast<int>(md.config);
    md_reduced[i] = md.reduced;
    md_high[i] = md.high_descent_thrust;
  }

  /// One RK4 step of dt for lanes [0, n) from (h, dist, mass, fuel, t) under their modes, with
  /// `phase` per lane and `take` = 1 where the lane is to be stepped here. On return, take = 1 where
  /// the step was taken exactly (the state arrays are updated there) and 0 where the scalar path
  /// must step it. Works in chunks of kChunk lanes on the stack: no allocation.
  void step(Eigen::Index n, double dt, const Eigen::ArrayXi& phase, const Arr& tod_m, Arr& take, Arr& t_s,
            Arr& dist_m, Arr& h_m, Arr& vtas, Arr& mass_kg, Arr& fuel_kg) {
    for (i0_ = 0; i0_ < n; i0_ += kChunk) {
      len_ = std::min<Eigen::Index>(kChunk, n - i0_);
      if ((take.segment(i0_, len_) == 0).all()) continue;
      step_chunk(dt, phase, tod_m, take, t_s, dist_m, h_m, vtas, mass_kg, fuel_kg);
    }
  }

 private:
  static constexpr int kChunk = 256;
  using Blk = Eigen::Array<double, Eigen::Dynamic, 1, Eigen::ColMajor, kChunk, 1>;
  using BBlk = Eigen::Array<bool, Eigen::Dynamic, 1, Eigen::ColMajor, kChunk, 1>;
  std::vector<Arr*> darrays_;
  Eigen::Index i0_ = 0, len_ = 0;  // the chunk being stepped
  // scratch of one stage
  Blk ok_, hs_, ms_, T_, p_, rho_, a_, vcas_, vtas_, mach_, band_, rocd_, gs_, fuel_;
  BBlk climb_, cruise_, descent_;

  /// The chunk's part of a lane array.
  auto sg(const Arr& a) const { return a.segment(i0_, len_); }

  void step_chunk(double dt, const Eigen::ArrayXi& phase, const Arr& tod_m, Arr& take, Arr& t_s, Arr& dist_m,
                  Arr& h_m, Arr& vtas, Arr& mass_kg, Arr& fuel_kg) {
    const auto ph = phase.segment(i0_, len_);
    climb_ = ph == static_cast<int>(FlightPhase::Climb);
    cruise_ = ph == static_cast<int>(FlightPhase::Cruise);
    descent_ = ph == static_cast<int>(FlightPhase::Descent);
    ok_ = sg(take);
    for (Blk* x : {&T_, &p_, &rho_, &a_, &vtas_, &mach_}) x->resize(len_);
    const Blk h0 = sg(h_m), m0 = sg(mass_kg);
    // Stage 1 at the state; stages 2-4 at the shifted states (rk4() of trajectory.hpp).
    Blk dh[4], dx[4], dm[4];
    for (int k = 0; k < 4; ++k) {
      if (k == 0) {
        hs_ = h0;
        ms_ = m0;
      } else {
        const double f = (k == 3 ? 1.0 : 0.5);
        hs_ = h0 + f * dt * dh[k - 1];
        ms_ = m0 + f * dt * dm[k - 1];
      }
      evaluate(k);
      dh[k] = rocd_;
      dx[k] = gs_;
      dm[k] = -fuel_;
    }
    const Blk h1 = h0 + dt / 6.0 * (dh[0] + 2 * dh[1] + 2 * dh[2] + dh[3]);
    const Blk x1 = sg(dist_m) + dt / 6.0 * (dx[0] + 2 * dx[1] + 2 * dx[2] + dx[3]);
    const Blk dmass = dt / 6.0 * (dm[0] + 2 * dm[1] + 2 * dm[2] + dm[3]);
    const Blk m1 = m0 + dmass;
    // The end state: the schedule's speed there (constrain_speed), then the mode and phase-end tests
    // of classify() with the rate-of-climb hint of the last stage.
    hs_ = h1;
    ms_ = m1;
    speed_at_stage(4);
    const Blk hmax = max_altitude(m1);
    const Blk target = (sg(cruise_h_target) < 0).select(hmax, sg(cruise_h_target).min(hmax));
    const Blk h_agl_dep = h1 - sg(h_dep);
    const Blk cfg_ic_cr = (h_agl_dep < sg(h_ic_m))
                              .select(Blk::Constant(len_, static_cast<int>(Configuration::IC)),
                                      Blk::Constant(len_, static_cast<int>(Configuration::CR)));
    const Blk climb_cfg = (h_agl_dep < sg(h_to_m)).select(Blk::Constant(len_, static_cast<int>(Configuration::TO)), cfg_ic_cr);
    const Blk reduced_end = ((sg(reduced_on) != 0) && (h1 < 0.8 * hmax)).cast<double>();
    const BBlk climb_same = (climb_cfg == sg(md_config)) && (reduced_end == sg(md_reduced)) &&
                            !(h1 >= target - 1e-6) && (dh[3] > 2.0 * kResidualRocMps);
    // Descent: still clean (3.5), with a margin so that the CAS mode_of() derives from the TAS decides
    // the same; h_des not crossed; not yet at the field.
    const Blk sq = (m1 / sg(m_ref_kg)).sqrt();
    const Blk thr = sg(c_vmin) * (sg(vs_cr_mps) * sq).max(sg(vs_ap_mps) * sq) + units::kt_to_mps(10.0);
    const Blk h_agl = h1 - sg(h_dest);
    const BBlk low = (h_agl < sg(h_ld_m)) || (h_agl < sg(h_ap_m));
    const BBlk clean = !low || ((band_ != double(ScheduledSpeed::kMachBand)) && (vcas_ > thr * (1.0 + 1e-9)));
    const BBlk descent_same = (sg(md_config) == double(static_cast<int>(Configuration::CR))) && clean &&
                              ((h1 > sg(h_des)).cast<double>() == sg(md_high)) && (h1 > sg(h_dest));
    const BBlk cruise_same = x1 < sg(tod_m);
    const BBlk same = (band_ == sg(md_band)) && ((h1 >= sg(h_trop)).cast<double>() == sg(md_above)) &&
                      ((climb_ && climb_same) || (cruise_ && cruise_same) || (descent_ && descent_same));
    ok_ = (ok_ != 0 && same).select(ok_, 0.0);
    // Commit the lanes taken; the end state's air and TAS are the next step's stage 1.
    const BBlk taken = ok_ != 0;
    h_m.segment(i0_, len_) = taken.select(h1, sg(h_m));
    dist_m.segment(i0_, len_) = taken.select(x1, sg(dist_m));
    vtas.segment(i0_, len_) = taken.select(vtas_, sg(vtas));
    mass_kg.segment(i0_, len_) = taken.select(m1, sg(mass_kg));
    fuel_kg.segment(i0_, len_) = taken.select(sg(fuel_kg) - dmass, sg(fuel_kg));
    t_s.segment(i0_, len_) = taken.select(sg(t_s) + dt, sg(t_s));
    cache_valid.segment(i0_, len_) = ok_;
    cT.segment(i0_, len_) = T_;
    cp.segment(i0_, len_) = p_;
    crho.segment(i0_, len_) = rho_;
    ca.segment(i0_, len_) = a_;
    cvtas.segment(i0_, len_) = vtas_;
    take.segment(i0_, len_) = ok_;
  }

  /// h_max/act at mass m (eq. 3.5-1), as max_altitude_m().
  Blk max_altitude(const Blk& m) const {
    const Blk h_ft = sg(h_mo_ft).min(sg(hmax_a_ft) + sg(g_w) * (sg(m_max_kg) - m));
    return (sg(hmax_zero) != 0).select(sg(h_mo_ft) * units::ft, h_ft * units::ft);
  }

  /// Speed band, scheduled speed, air and TAS at (hs_, ms_): target_speed(), atmosphere(),
  /// cas_to_tas() / mach_to_tas(). Stages 1-4 of a level (cruise) lane keep stage 0's values.
  void speed_at_stage(int stage) {
    using namespace constants;
    // band: the last with h ≥ lower (lower bounds non-decreasing); Mach from the top band above h_x
    Blk k = Blk::Zero(len_);
    for (int b = 1; b < kBands; ++b) k += (hs_ >= sg(lower[b])).cast<double>();
    const BBlk is_mach = (hs_ >= sg(sched_hx)) && (k == sg(sched_top));
    band_ = is_mach.select(double(ScheduledSpeed::kMachBand), k);
    // CAS [kt] of the band: min(base + inc, cap), base = C_Vmin V_stall sqrt(m/m_ref) in kt (eq. 3.4-1)
    const Blk base = sg(c_vmin) * (sg(sched_vs_mps) * (ms_ / sg(m_ref_kg)).sqrt() / units::kt);
    Blk cas_kt = (base + sg(inc[0])).min(sg(cap[0]));
    for (int b = 1; b < kBands; ++b) cas_kt = (k == b).select((base + sg(inc[b])).min(sg(cap[b])), cas_kt);
    vcas_ = cas_kt * units::kt;
    // atmosphere (3.2) and TAS (3.2-12, 3.2-17), lane by lane for the library's own pow and exp
    for (Eigen::Index j = 0; j < len_; ++j) {
      const Eigen::Index i = i0_ + j;
      if (ok_[j] == 0) continue;
      if (stage > 0 && cruise_[j]) continue;  // level flight: stage 0's altitude and speed
      if (stage == 0 && cache_valid[i] != 0) {
        T_[j] = cT[i];
        p_[j] = cp[i];
        rho_[j] = crho[i];
        a_[j] = ca[i];
        vtas_[j] = cvtas[i];
        mach_[j] = is_mach[j] ? sched_mach[i] : vtas_[j] / a_[j];
        continue;
      }
      const double h = hs_[j];
      double Tp, pp;
      if (!(h >= h_trop[i])) {
        Tp = T0_p[i] + kappa_T * h;                                         // eq. 3.2-5
        pp = p0 * std::pow(Tp / T0_p[i], p_exponent);                       // eq. 3.2-15
      } else {
        Tp = T_trop;                                                        // eq. 3.2-4
        pp = p_trop[i] * std::exp(-g0 / (R * T_trop) * (h - h_trop[i]));    // eq. 3.2-16
      }
      T_[j] = pressure_alt[i] != 0 ? Tp + dT[i] : Tp;
      p_[j] = pp;
      rho_[j] = pp / (R * T_[j]);
      a_[j] = std::sqrt(gamma * R * T_[j]);                                 // eq. 3.2-17
      if (is_mach[j]) {
        mach_[j] = sched_mach[i];
        vtas_[j] = mach_[j] * a_[j];                                        // eq. 3.2-17
      } else {
        vtas_[j] = cas_to_tas(vcas_[j], Air{T_[j], p_[j], rho_[j], a_[j]});  // eq. 3.2-12
        mach_[j] = vtas_[j] / a_[j];
      }
    }
  }

  /// Rate of climb, ground speed and fuel flow at (hs_, ms_) under each lane's constant-speed law,
  /// as evaluate() of trajectory.hpp computes them; a lane whose band is not its mode's is dropped.
  void evaluate(int stage) {
    using namespace constants;
    speed_at_stage(stage);
    ok_ = (band_ == sg(md_band)).select(ok_, 0.0);
    const Blk& h = hs_;
    const Blk& m = ms_;
    const Blk& v = vtas_;
    const Blk h_ft = h / units::ft, v_kt = v / units::kt;
    // max climb thrust (eq. 3.7-1 … 3.7-4)
    const Blk t_jet = sg(ctc0) * (1.0 - h_ft / sg(ctc1) + sg(ctc2) * h_ft * h_ft);
    const Blk t_tp = sg(ctc0) * (1.0 - h_ft / sg(ctc1)) / v_kt + sg(ctc2);
    const Blk t_pi = sg(ctc0) * (1.0 - h_ft / sg(ctc1)) + sg(ctc2) / v_kt;
    const Blk t_max = (sg(jet) != 0).select(t_jet, (sg(turboprop) != 0).select(t_tp, t_pi)) * sg(thrust_factor);
    // clean drag (eq. 3.6-1, 3.6-2, 3.6-5); × C_des,exp in an expedited descent (eq. 5.4-1)
    const Blk cl = 2.0 * m * g0 / (rho_ * v * v * sg(s_m2));
    const Blk d_clean = (sg(cd0) + sg(cd2) * cl * cl) * rho_ * v * v * sg(s_m2) / 2.0;
    const Blk drag = descent_.select(sg(des_drag_factor) * d_clean, d_clean);
    // thrust: max climb; cruise T = D capped at C_Tcr T_max (eq. 3.7-8); descent high/low (eq. 3.7-9, 3.7-10)
    const Blk t_cr_max = sg(c_tcr) * t_max;
    const Blk t_des = (h > sg(h_des)).select(sg(ctdes_high) * t_max, sg(ctdes_low) * t_max);
    const Blk thrust = climb_.select(t_max, cruise_.select((d_clean > t_cr_max).select(t_cr_max, d_clean), t_des));
    // fuel flow (eq. 3.9-1 … 3.9-8)
    const Blk eta = (sg(jet) != 0)
                        .select(sg(cf1) * (1.0 + v_kt / sg(cf2)), sg(cf1) * (1.0 - v_kt / sg(cf2)) * (v_kt / 1000.0));
    const BBlk pist = sg(piston) != 0;
    const Blk f_nom = pist.select(sg(cf1) / units::minute, eta * (thrust / 1000.0) / units::minute);
    const Blk f_cr = pist.select(sg(cf1) * sg(cfcr) / units::minute, eta * (thrust / 1000.0) * sg(cfcr) / units::minute);
    const Blk f_idle = pist.select(sg(cf3) / units::minute, sg(cf3) * (1.0 - h_ft / sg(cf4)) / units::minute);
    fuel_ = climb_.select(f_nom, cruise_.select(f_cr, f_idle));
    // energy share factor of the constant-speed law (eq. 3.1-5 … 3.1-8), C_pow,red (eq. 3.8-1), ROCD
    // (eq. 3.1-4, 3.8-2)
    const Blk tr = (sg(pressure_alt) != 0).select((T_ - sg(dT)) / T_, 1.0);
    const Blk kt_term = (h >= sg(h_trop)).select(0.0, gamma * R * kappa_T / (2.0 * g0) * mach_ * mach_ * tr);
    const Blk b = 1.0 + (gamma - 1.0) / 2.0 * mach_ * mach_;
    const Blk cas_term = b - 1.0 / (b * b * b.sqrt());
    const Blk esf =
        (band_ == double(ScheduledSpeed::kMachBand)).select(1.0 / (1.0 + kt_term), 1.0 / (1.0 + kt_term + cas_term));
    const Blk c_red_h = (h < 0.8 * max_altitude(m)).select(sg(c_red), 0.0);
    const Blk red = (sg(reduced_on) != 0 && climb_)
                        .select(1.0 - c_red_h * (sg(m_max_kg) - m) / (sg(m_max_kg) - sg(m_min_kg)), 1.0);
    rocd_ = cruise_.select(0.0, tr * (thrust - drag) * v * red / (m * g0) * esf);
    // ground speed V cos γ + tailwind with sin γ = ROCD/V (eq. 5.2-3), as evaluate()
    const Blk sin_gamma = (rocd_ / v).max(-1.0).min(1.0);
    gs_ = v * (1.0 - sin_gamma * sin_gamma).sqrt();
    for (Eigen::Index j = 0; j < len_; ++j) {
      const FlightEnvironment* e = env[static_cast<std::size_t>(i0_ + j)];
      if (ok_[j] != 0 && !e->wind.h_m.empty()) gs_[j] += e->wind.at(h[j]);
    }
  }
};

}  // namespace badatp::detail
