// Internal: the vectorised step of badatp::Fleet (fleet.hpp).
//
// It integrates the steps that the scalar detail::advance() (trajectory.hpp) takes in one RK4 piece
// — constant CAS or Mach in any phase, an acceleration in climb, a clean deceleration in descent, a
// level speed change in cruise, with no mode change within the step — with exactly the scalar path's
// floating-point operations in the same order, so the results are the same bit for bit. Aircraft are
// grouped by law, phase and engine type (one compiled kernel per group, no per-element branches on
// any of them); within a group, chunks of up to kChunk aircraft are gathered into Eigen arrays on the
// stack and evaluated with array expressions. The piecewise laws inside a group are flags of 1 or 0
// that multiply (tropopause, CAS/Mach energy share, reduced-power cut-off), an exact ratio of 1 for
// the Bada37 temperature ratio, min/max for the ceiling rule of the schedules and the cruise thrust
// cap, and one select (idle against descent thrust). The transcendental functions and square roots
// (std::pow, std::exp, std::sqrt) are called per aircraft, the library's own: Eigen's vectorised
// versions differ from them in the last bit (its sqrt under EIGEN_FAST_MATH with AVX-512), and the
// band test and the tropopause branch of the atmosphere sit in that same per-aircraft loop.
//
// An aircraft whose step the kernel cannot take exactly (an approach or landing configuration, a
// mode change or a phase end inside the step, a speed on a configuration threshold, a ceiling at the
// step's end) is flagged, and Fleet::step() gives it to the scalar detail::advance() instead.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "badatp/trajectory.hpp"

namespace badatp::detail {

/// Everything the kernel needs about one aircraft, in the numbers the scalar functions use.
struct FleetLane {
  static constexpr int kBands = 7;
  // Read at every RK4 stage (kept together: the first cache lines of the lane).
  double b_lo = 0, b_hi = 0;         ///< altitude band of the mode's speed band [m]
  double sched_hx = 0, sched_mach = 0;  ///< crossover altitude [m] and Mach of the schedule
  double h_trop = constants::h_trop_isa, T0_p = constants::T0, p_trop = constants::p0;
  double dT_T = 0;                   ///< ΔT added to T (PressureAltitude) or 0
  double h_des = 0, ctdes_high = 0, ctdes_low = 0;
  double cT = 0, crho = 0, ca = 0, cvtas = 0;  ///< air and TAS at the state (valid: cache_valid)
  const FlightEnvironment* env = nullptr;
  int b_mach_req = 0;  ///< +1: the band is Mach (h ≥ h_x needed); −1: top CAS band (h < h_x needed)
  bool md_mach = false, cache_valid = false;
  SpeedLaw md_law = SpeedLaw::ConstantCas;
  EngineType engine = EngineType::Jet;
  // Gathered once per step: engine, aerodynamics, masses (3.6 … 3.9), schedule numbers of the band.
  double c_vmin = 1, sched_vs_mps = 0, m_ref_kg = 1, b_inc = 0, b_cap = 0;
  double ctc0 = 0, ctc1 = 1, ctc2 = 0, thrust_factor = 1;
  double cf1 = 0, cf2 = 1, cf3 = 0, cf4 = 1, cfcr = 1;
  double s_m2 = 1, cd0 = 0, cd2 = 0;
  double m_max_kg = 1, m_min_kg = 0;
  double c_red_on = 0;   ///< C_red when reduced climb power is on, else 0 (eq. 3.8-1)
  double hmax_a_ft = 0;  ///< h_max + G_t ΔT_eff [ft] (eq. 3.5-1); +inf when h_max = 0 (h_MO then)
  double g_w = 0, h_mo_ft = 0;
  double c_tcr = 1, des_drag_factor = 1;
  double a_max = 0;      ///< longitudinal acceleration limit [m/s^2] (eq. 5.2-1)
  // Read at the end of a step: the mode and the phase-end tests.
  double cruise_h_target = -1, h_dep = 0, h_dest = 0, h_to_m = 0, h_ic_m = 0, h_ld_m = 0, h_ap_m = 0;
  double vs_cr_mps = 0, vs_ap_mps = 0;
  int md_band = 0, md_config = 0;
  bool md_above = false, md_reduced = false, md_high = false, reduced_on = false;
  // The schedule of the current phase: band lower bounds [m], CAS = min(base + inc, cap) [kt].
  double lower[kBands + 1]{}, inc[kBands]{}, cap[kBands]{};
  int sched_top = -1;
  int schedule_phase = -1;  ///< the Phase (as int) whose schedule this is
  // Fleet bookkeeping: the mode above is that of the state (h, mass, TAS, phase, configuration) the
  // aircraft had after its last step (`mode_known`), and whether the kernel integrates it (`steady`).
  bool mode_known = false, steady = false;
  double known_h = 0, known_mass = 0, known_vtas = 0;
  int known_phase = -1, known_config = -1;

  /// The constants of a flight (the aircraft, its intent and environment).
  void set_flight(const Context& c) {
    const Opf& o = c.ac.opf;
    const Globals& g = c.gl;
    const Environment& atm = c.env.atmosphere;
    const bool pa = atm.model == AtmosphereModel::PressureAltitude;
    engine = o.engine;
    ctc0 = o.ctc[0];
    ctc1 = o.ctc[1];
    ctc2 = o.ctc[2];
    thrust_factor = thrust_temperature_factor(o, atm.dT_isa_K);
    cf1 = o.cf1;
    cf2 = o.cf2;
    cf3 = o.cf3;
    cf4 = o.cf4;
    cfcr = o.cfcr;
    s_m2 = o.s_m2;
    cd0 = o.aero(AeroConfigIndex::CR).cd0;
    cd2 = o.aero(AeroConfigIndex::CR).cd2;
    m_ref_kg = o.m_ref_t * units::tonne;
    m_max_kg = o.m_max_t * units::tonne;
    m_min_kg = o.m_min_t * units::tonne;
    reduced_on = c.intent.reduced_power;
    c_red_on = reduced_on ? reduced_power_coefficient(o, g) : 0.0;
    hmax_a_ft = o.h_max_ft == 0.0 ? HUGE_VAL : o.h_max_ft + o.g_t_ft_per_K * std::max(0.0, atm.dT_isa_K - o.ctc[3]);
    g_w = o.g_w_ft_per_kg;
    h_mo_ft = o.h_mo_ft;
    dT_T = pa ? atm.dT_isa_K : 0.0;
    T0_p = pa ? constants::T0 : constants::T0 + atm.dT_isa_K;
    h_trop = c.h_trop;
    p_trop = constants::p0 * std::pow((T0_p + constants::kappa_T * c.h_trop) / T0_p, p_exponent);  // eq. 3.2-15
    ctdes_high = o.ctdes_high;
    ctdes_low = o.ctdes_low;
    h_des = c.h_des;
    c_tcr = g.c_tcr;
    des_drag_factor = c.intent.expedited_descent ? g.c_des_exp : 1.0;
    cruise_h_target = c.intent.cruise_h_m;
    h_dep = c.env.h_departure_m;
    h_dest = c.env.h_destination_m;
    h_to_m = units::ft_to_m(g.h_max_to_ft);
    h_ic_m = units::ft_to_m(g.h_max_ic_ft);
    h_ld_m = units::ft_to_m(g.h_max_ld_ft);
    h_ap_m = units::ft_to_m(g.h_max_ap_ft);
    vs_cr_mps = units::kt_to_mps(o.aero(AeroConfigIndex::CR).vstall_kt);
    vs_ap_mps = units::kt_to_mps(o.aero(AeroConfigIndex::AP).vstall_kt);
    c_vmin = g.c_vmin;
    a_max = g.a_l_max_civ_fps2 * units::ft;
    env = &c.env;
    sched_top = -1;
    schedule_phase = -1;
    mode_known = false;
    cache_valid = false;
  }

  /// The speed schedule of `phase` (4.1 … 4.3) as band tables, in the scalar schedules' numbers.
  void set_schedule(const Context& c, Phase phase) {
    const Opf& o = c.ac.opf;
    const Globals& g = c.gl;
    const auto& s = c.ac.apf.nominal();
    const bool jet = o.engine == EngineType::Jet;
    Band bands[kBands]{};
    int n = 0;
    bool monotonic = true;
    double field = 0.0, vs_kt = 0.0;
    auto take = [&](std::initializer_list<Band> b) {
      n = static_cast<int>(b.size());
      std::copy(b.begin(), b.end(), bands);
    };
    if (phase == Phase::Climb) {
      const SpeedOverride& ov = c.intent.climb_speeds;
      const double v1 = pick(ov.v1_kt, s.v_cl1_kt), v2 = pick(ov.v2_kt, s.v_cl2_kt);
      field = c.env.h_departure_m;
      vs_kt = o.aero(AeroConfigIndex::TO).vstall_kt;
      // stall-based bands hold their increment (eq. 4.1-1 … 4.1-8); the others their speed (4.1)
      if (jet)
        take({{0, g.v_dcl_kt[0], true}, {1500, g.v_dcl_kt[1], true}, {3000, g.v_dcl_kt[2], true},
              {4000, g.v_dcl_kt[3], true}, {5000, g.v_dcl_kt[4], true}, {6000, std::min(v1, 250.0), false},
              {10000, v2, false}});
      else
        take({{0, g.v_dcl_kt[5], true}, {500, g.v_dcl_kt[6], true}, {1000, g.v_dcl_kt[7], true},
              {1500, std::min(v1, 250.0), false}, {10000, v2, false}});
      sched_mach = pick(ov.mach, s.m_cl);
      sched_hx = c.x.climb_m;
    } else if (phase == Phase::Cruise) {
      const SpeedOverride& ov = c.intent.cruise_speeds;
      const double v1 = pick(ov.v1_kt, s.v_cr1_kt), v2 = pick(ov.v2_kt, s.v_cr2_kt);
      monotonic = false;
      take({{0, jet ? 170.0 : 150.0, false}, {3000, std::min(v1, jet ? 220.0 : 180.0), false},
            {6000, std::min(v1, 250.0), false}, {jet ? 14000.0 : 10000.0, v2, false}});  // 4.2
      sched_mach = pick(ov.mach, s.m_cr);
      sched_hx = c.x.cruise_m;
    } else {
      const SpeedOverride& ov = c.intent.descent_speeds;
      const double v1 = pick(ov.v1_kt, s.v_des1_kt), v2 = pick(ov.v2_kt, s.v_des2_kt);
      field = c.env.h_destination_m;
      vs_kt = o.aero(AeroConfigIndex::LD).vstall_kt;
      if (o.engine != EngineType::Piston)
        take({{0, g.v_ddes_kt[0], true}, {1000, g.v_ddes_kt[1], true}, {1500, g.v_ddes_kt[2], true},
              {2000, g.v_ddes_kt[3], true}, {3000, std::min(v1, 220.0), false}, {6000, std::min(v1, 250.0), false},
              {10000, v2, false}});  // eq. 4.3-1 … 4.3-4, 4.3
      else
        take({{0, g.v_ddes_kt[4], true}, {500, g.v_ddes_kt[5], true}, {1000, g.v_ddes_kt[6], true},
              {1500, v1, false}, {10000, v2, false}});  // eq. 4.3-5 … 4.3-7
      sched_mach = pick(ov.mach, s.m_des);
      sched_hx = c.x.descent_m;
    }
    // Lower bounds as band_speed_kt() makes them (non-decreasing, stall bands above the field).
    double prev = -HUGE_VAL;
    for (int b = 0; b <= kBands; ++b) {
      if (b < n) prev = std::max(prev, (bands[b].agl ? field : 0.0) + units::ft_to_m(bands[b].lower_ft));
      lower[b] = b < n ? prev : HUGE_VAL;
    }
    // CAS of band b = the minimum over the bands from b up (the ceiling rule, when monotonic). The
    // stall-based bands are base + increment with one base per aircraft, so their minimum is
    // base + min(increment) (rounding is monotonic); the other bands give a cap.
    for (int b = 0; b < kBands; ++b) {
      double m_inc = HUGE_VAL, m_cap = HUGE_VAL;
      for (int j = b; j < (b < n ? (monotonic ? n : b + 1) : b); ++j)
        (bands[j].agl ? m_inc : m_cap) = std::min(bands[j].agl ? m_inc : m_cap, bands[j].vcas_kt);
      inc[b] = m_inc;
      cap[b] = m_cap;
    }
    sched_vs_mps = units::kt_to_mps(vs_kt);
    sched_top = n - 1;
    schedule_phase = static_cast<int>(phase);
    cache_valid = false;
  }

  /// The mode at the start of a step (what the kernel must find again at its end).
  void set_mode(const Mode& md) {
    md_band = md.band;
    md_law = md.law;
    md_above = md.above_trop;
    md_config = static_cast<int>(md.config);
    md_reduced = md.reduced;
    md_high = md.high_descent_thrust;
    md_mach = md.band == ScheduledSpeed::kMachBand;
    // The band of target_speed() is b exactly while lower[b] ≤ h < lower[b+1] (band 0: h < lower[1]),
    // and, in the top band, h < h_x (else Mach); Mach needs the top band and h ≥ h_x.
    const int b = md_mach ? sched_top : std::clamp(md.band, 0, kBands - 1);
    b_lo = b == 0 && !md_mach ? -HUGE_VAL : lower[b];
    b_hi = lower[b + 1];
    b_inc = inc[b];
    b_cap = cap[b];
    b_mach_req = md_mach ? 1 : b == sched_top ? -1 : 0;
    cache_valid = false;
  }

  /// Whether altitude h is in the band of the mode (as target_speed() would find it).
  bool in_band(double h) const noexcept {
    if (!(h >= b_lo && h < b_hi)) return false;
    if (b_mach_req > 0) return h >= sched_hx;
    if (b_mach_req < 0) return !(h >= sched_hx);
    return true;
  }

  /// h_max/act at mass m [m] (eq. 3.5-1), as max_altitude_m().
  double max_altitude(double m) const noexcept {
    return units::ft_to_m(std::min(h_mo_ft, hmax_a_ft + g_w * (m_max_kg - m)));
  }
};

class FleetKernel {
 public:
  static constexpr int kChunk = 128;
  using Arr = Eigen::ArrayXd;

  /// The state arrays of the fleet, indexed by lane.
  struct StateArrays {
    Arr &t_s, &dist_m, &h_m, &vtas, &mass_kg, &fuel_kg;
    const Arr& tod_m;
  };

  /// Step the lanes `idx[0..n)` (all of phase P and engine type E; constant-speed laws, or with
  /// `Accel` the climb's acceleration or the clean descent's deceleration) by dt; ok[lane] = 1 where
  /// the step was taken exactly (the state arrays are updated there), 0 where the scalar path must.
  template <Phase P, EngineType E, bool Accel>
  void step(std::vector<FleetLane>& lanes, const int* idx, int n, double dt, StateArrays st, Arr& ok) {
    for (int j0 = 0; j0 < n; j0 += kChunk)
      chunk<P, E, Accel>(lanes, idx + j0, std::min(kChunk, n - j0), dt, st, ok);
  }

 private:
  using Blk = Eigen::Array<double, Eigen::Dynamic, 1, Eigen::ColMajor, kChunk, 1>;

  // Per-chunk data gathered from the lanes, and the scratch of one stage.
  Blk c_vmin_, vs_, mref_, inc_, cap_, ctc0_, ctc1_, ctc2_, tf_, cf1_, cf2_, cf3_, cf4_, cfcr_, s_, cd0_, cd2_;
  Blk mmax_, mmin_, cred_, hmaxa_, gw_, hmo_, dTT_, tcr_, ddf_, cflag_, amax_;
  Blk ok_, h_, m_, T_, p_, rho_, a_, vcas_, v_, mach_, below_, ctdes_, ctdes_low_, rocd_, gs_, fuel_, vs_state_, dv_;
  Blk rocd_end_;

  template <Phase P, EngineType E, bool Accel>
  void chunk(std::vector<FleetLane>& lanes, const int* idx, int n, double dt, StateArrays st, Arr& ok) {
    using namespace constants;
    for (Blk* b : {&c_vmin_, &vs_, &mref_, &inc_, &cap_, &ctc0_, &ctc1_, &ctc2_, &tf_, &cf1_, &cf2_, &cf3_, &cf4_,
                   &cfcr_, &s_, &cd0_, &cd2_, &mmax_, &mmin_, &cred_, &hmaxa_, &gw_, &hmo_, &dTT_, &tcr_, &ddf_,
                   &cflag_, &amax_, &ok_, &h_, &m_, &T_, &p_, &rho_, &a_, &vcas_, &v_, &mach_, &below_, &ctdes_, &rocd_,
                   &gs_, &fuel_, &vs_state_, &dv_, &ctdes_low_, &rocd_end_})
      b->resize(n);
    // Lanes dropped at a stage are not computed further; give their scratch defined values.
    for (Blk* b : {&T_, &p_, &rho_, &a_, &v_, &mach_, &below_, &ctdes_, &ctdes_low_}) b->setZero();
    Blk h0(n), m0(n), x0(n), v0(n);
    for (int j = 0; j < n; ++j) {
      const FleetLane& L = lanes[static_cast<std::size_t>(idx[j])];
      h0[j] = st.h_m[idx[j]];
      m0[j] = st.mass_kg[idx[j]];
      x0[j] = st.dist_m[idx[j]];
      v0[j] = st.vtas[idx[j]];
      amax_[j] = L.a_max;
      c_vmin_[j] = L.c_vmin;
      vs_[j] = L.sched_vs_mps;
      mref_[j] = L.m_ref_kg;
      inc_[j] = L.b_inc;
      cap_[j] = L.b_cap;
      ctc0_[j] = L.ctc0;
      ctc1_[j] = L.ctc1;
      ctc2_[j] = L.ctc2;
      tf_[j] = L.thrust_factor;
      cf1_[j] = L.cf1;
      cf2_[j] = L.cf2;
      cf3_[j] = L.cf3;
      cf4_[j] = L.cf4;
      cfcr_[j] = L.cfcr;
      s_[j] = L.s_m2;
      cd0_[j] = L.cd0;
      cd2_[j] = L.cd2;
      mmax_[j] = L.m_max_kg;
      // (m_max − m_min) divides only a zero C_red without reduced power: keep it non-zero then
      mmin_[j] = L.reduced_on ? L.m_min_kg : L.m_max_kg - 1.0;
      cred_[j] = L.c_red_on;
      hmaxa_[j] = L.hmax_a_ft;
      gw_[j] = L.g_w;
      hmo_[j] = L.h_mo_ft;
      dTT_[j] = L.dT_T;
      tcr_[j] = L.c_tcr;
      ddf_[j] = L.des_drag_factor;
      cflag_[j] = L.md_mach ? 0.0 : 1.0;
      ok_[j] = 1.0;
    }
    Blk dh[4], dx[4], dm[4];
    if constexpr (P == Phase::Cruise && Accel) {
      // Level acceleration (max cruise thrust, at most eq. 5.2-1) or deceleration (−a_max, never below
      // zero thrust or idle fuel) from the state's TAS through CAS and back, as evaluate().
      h_ = h0;
      Blk dv[4];
      for (int k = 0; k < 4; ++k) {
        const double f = k == 3 ? 1.0 : 0.5;
        m_ = k == 0 ? m0 : Blk(m0 + f * dt * dm[k - 1]);
        vs_state_ = k == 0 ? v0 : Blk(v0 + f * dt * dv[k - 1]);
        air_from_state(lanes, idx, n, k > 0);
        const Blk h_ft = h_ / units::ft, v_kt = v_ / units::kt;
        const Blk t_cr_max = tcr_ * max_climb_thrust<E>(h_ft, v_kt);                    // eq. 3.7-8
        const Blk d = clean_drag(m_);
        Blk thrust(n);
        for (int j = 0; j < n; ++j) {
          const FleetLane& L = lanes[static_cast<std::size_t>(idx[j])];
          const double a = L.md_law == SpeedLaw::Accelerate ? std::min(amax_[j], (t_cr_max[j] - d[j]) / m_[j]) : -amax_[j];
          thrust[j] = std::max(0.0, d[j] + m_[j] * a);
        }
        dv[k] = (thrust - d) / m_;
        if constexpr (E == EngineType::Piston) fuel_ = cf1_ * cfcr_ / units::minute;    // eq. 3.9-8
        else fuel_ = tsfc<E>(v_kt) * (thrust / 1000.0) * cfcr_ / units::minute;         // eq. 3.9-5
        for (int j = 0; j < n; ++j)                                                     // eq. 3.9-4 floor
          if (lanes[static_cast<std::size_t>(idx[j])].md_law == SpeedLaw::Decelerate)
            fuel_[j] = std::max(fuel_[j], E == EngineType::Piston ? cf3_[j] / units::minute
                                                                  : cf3_[j] * (1.0 - h_ft[j] / cf4_[j]) / units::minute);
        dh[k] = Blk::Zero(n);
        dx[k] = v_ * std::sqrt(1.0);
        wind(lanes, idx, n, h_, dx[k]);
        dm[k] = -fuel_;
      }
      v_ = v0 + rk4_increment(dt, dv);
    } else if constexpr (P == Phase::Cruise) {
      // Level flight at a constant-speed law: altitude, air and TAS are those of stage 1 throughout,
      // and so is everything that depends on them only (computed once, the same numbers).
      h_ = h0;
      m_ = m0;
      air_and_speed<P>(lanes, idx, n, true);
      const Blk h_ft = h_ / units::ft, v_kt = v_ / units::kt;
      const Blk t_cr_max = tcr_ * max_climb_thrust<E>(h_ft, v_kt);  // eq. 3.7-8
      const Blk eta = tsfc<E>(v_kt);
      for (int k = 0; k < 4; ++k) {
        const Blk m = k == 0 ? m0 : Blk(m0 + (k == 3 ? 1.0 : 0.5) * dt * dm[k - 1]);
        const Blk d = clean_drag(m);
        const Blk thrust = d.min(t_cr_max);                                              // 3.7.2, eq. 3.7-8
        if constexpr (E == EngineType::Piston) fuel_ = cf1_ * cfcr_ / units::minute;     // eq. 3.9-8
        else fuel_ = eta * (thrust / 1000.0) * cfcr_ / units::minute;                    // eq. 3.9-5
        dh[k] = Blk::Zero(n);
        dx[k] = v_ * std::sqrt(1.0);  // V cos γ with sin γ = 0, as evaluate() computes it
        wind(lanes, idx, n, h_, dx[k]);
        dm[k] = -fuel_;
      }
    } else {
      // Climb and descent: the altitude, mass (and for an acceleration the TAS) of each stage.
      Blk dv[4];
      for (int k = 0; k < 4; ++k) {
        const double f = k == 3 ? 1.0 : 0.5;
        h_ = k == 0 ? h0 : Blk(h0 + f * dt * dh[k - 1]);
        m_ = k == 0 ? m0 : Blk(m0 + f * dt * dm[k - 1]);
        if constexpr (Accel) {
          vs_state_ = k == 0 ? v0 : Blk(v0 + f * dt * dv[k - 1]);
          air_from_state(lanes, idx, n);
        } else {
          air_and_speed<P>(lanes, idx, n, k == 0);
        }
        evaluate<P, E, Accel>();
        dh[k] = rocd_;
        dx[k] = gs_;
        wind(lanes, idx, n, h_, dx[k]);
        if constexpr (Accel) dv[k] = dv_;
        dm[k] = -fuel_;
      }
      if constexpr (Accel) v_ = v0 + rk4_increment(dt, dv);
    }
    const Blk h1 = h0 + rk4_increment(dt, dh);
    const Blk x1 = x0 + rk4_increment(dt, dx);
    const Blk dmass = rk4_increment(dt, dm);
    const Blk m1 = m0 + dmass;
    // The end state: the schedule's speed there (constrain_speed; in cruise the same as stage 1),
    // then the mode and phase-end tests of classify() with the last stage's rate of climb as hint.
    if constexpr (Accel) {
      // the law at the end (mode_of): the speed error to the schedule keeps its sign beyond the tolerance
      h_ = h1;
      m_ = m1;
      vcas_ = scheduled_cas();
      for (int j = 0; j < n; ++j) {
        const FleetLane& L = lanes[static_cast<std::size_t>(idx[j])];
        const Air air = atmosphere(h1[j], L.env->atmosphere);
        const double err = L.md_mach ? (tas_to_mach(v_[j], air) - L.sched_mach) * speed_of_sound(constants::T0)
                                     : tas_to_cas(v_[j], air) - vcas_[j];
        const SpeedLaw law = err < -kSpeedTol ? SpeedLaw::Accelerate : err > kSpeedTol ? SpeedLaw::Decelerate
                                                                                        : SpeedLaw::ConstantCas;
        if (law != L.md_law) ok_[j] = 0.0;
        vcas_[j] = L.md_mach ? 0.0 : tas_to_cas(v_[j], air);  // the CAS mode_of() compares in descent
      }
    } else if constexpr (P != Phase::Cruise) {
      h_ = h1;
      m_ = m1;
      air_and_speed<P>(lanes, idx, n, false);
      if constexpr (P == Phase::Climb) {
        // classify(): a rate of climb hint not well above the residual is checked at the end state
        if (!(dh[3] > 2.0 * kResidualRocMps).all()) {
          evaluate<P, E, false>();
          rocd_end_ = rocd_;
        } else {
          rocd_end_ = Blk::Constant(n, HUGE_VAL);
        }
      }
    }
    for (int j = 0; j < n; ++j) {
      FleetLane& L = lanes[static_cast<std::size_t>(idx[j])];
      bool same = ok_[j] != 0 && L.in_band(h1[j]) && (h1[j] >= L.h_trop) == L.md_above;
      if constexpr (P == Phase::Climb) {
        const double hmax = L.max_altitude(m1[j]);
        const double target = L.cruise_h_target < 0 ? hmax : std::min(L.cruise_h_target, hmax);
        const double agl = h1[j] - L.h_dep;
        const int cfg = static_cast<int>(agl < L.h_to_m   ? Configuration::TO
                                         : agl < L.h_ic_m ? Configuration::IC
                                                          : Configuration::CR);
        same = same && cfg == L.md_config && (L.reduced_on && h1[j] < 0.8 * hmax) == L.md_reduced &&
               !(h1[j] >= target - 1e-6) &&
               (Accel || dh[3][j] > 2.0 * kResidualRocMps || !(rocd_end_[j] < kResidualRocMps));  // 3.5 residual
      } else if constexpr (P == Phase::Cruise) {
        same = same && x1[j] < st.tod_m[idx[j]];
      } else {
        // still clean (3.5), with a margin so that the CAS mode_of() derives from the TAS decides
        // the same; h_des not crossed; not yet at the field
        const double agl = h1[j] - L.h_dest;
        if (agl < L.h_ld_m || agl < L.h_ap_m) {
          const double sq = std::sqrt(m1[j] / L.m_ref_kg);
          const double thr = L.c_vmin * std::max(L.vs_cr_mps * sq, L.vs_ap_mps * sq) + units::kt_to_mps(10.0);
          same = same && !L.md_mach && vcas_[j] > thr * (1.0 + 1e-9);
        }
        same = same && (h1[j] > L.h_des) == L.md_high && h1[j] > L.h_dest;
      }
      ok[idx[j]] = same ? 1.0 : 0.0;
      L.cache_valid = same && !Accel;
      if (!same) continue;
      const Eigen::Index i = idx[j];
      st.h_m[i] = h1[j];
      st.dist_m[i] = x1[j];
      st.vtas[i] = v_[j];
      st.mass_kg[i] = m1[j];
      st.fuel_kg[i] -= dmass[j];
      st.t_s[i] += dt;
      L.cT = T_[j];
      L.crho = rho_[j];
      L.ca = a_[j];
      L.cvtas = v_[j];
    }
  }

  /// dt/6 (k1 + 2 k2 + 2 k3 + k4): the RK4 increment, in rk4()'s order of operations.
  static Blk rk4_increment(double dt, const Blk (&k)[4]) { return dt / 6.0 * (k[0] + 2 * k[1] + 2 * k[2] + k[3]); }

  /// Clean drag [N] at mass m with the stage's air and TAS (eq. 3.6-1, 3.6-2, 3.6-5), as drag().
  Blk clean_drag(const Blk& m) const {
    const Blk cl = 2.0 * m * constants::g0 / (rho_ * v_ * v_ * s_);
    return (cd0_ + cd2_ * cl * cl) * rho_ * v_ * v_ * s_ / 2.0;
  }

  /// Scheduled CAS [m/s] of the mode's band at mass m_: min(base + inc, cap), base = C_Vmin V_stall
  /// sqrt(m/m_ref) in kt (eq. 3.4-1), as band_speed_kt().
  Blk scheduled_cas() const {
    return (c_vmin_ * (vs_ * sqrt_exact(m_ / mref_) / units::kt) + inc_).min(cap_) * units::kt;
  }

  /// Square root, correctly rounded as std::sqrt: Eigen's vectorised sqrt is an approximation under
  /// EIGEN_FAST_MATH (its default) with AVX-512.
  template <class Expr>
  static Blk sqrt_exact(const Expr& x) {
    Blk r = x;
    for (Eigen::Index j = 0; j < r.size(); ++j) r[j] = std::sqrt(r[j]);
    return r;
  }

  /// Max climb thrust [N] at h [ft] and TAS [kt] (eq. 3.7-1 … 3.7-4).
  template <EngineType E>
  Blk max_climb_thrust(const Blk& h_ft, const Blk& v_kt) const {
    if constexpr (E == EngineType::Jet) return ctc0_ * (1.0 - h_ft / ctc1_ + ctc2_ * h_ft * h_ft) * tf_;   // eq. 3.7-1
    else if constexpr (E == EngineType::Turboprop) return (ctc0_ * (1.0 - h_ft / ctc1_) / v_kt + ctc2_) * tf_;  // eq. 3.7-2
    else return (ctc0_ * (1.0 - h_ft / ctc1_) + ctc2_ / v_kt) * tf_;                                   // eq. 3.7-3
  }

  /// Thrust specific fuel consumption [kg/(min kN)] at TAS [kt] (eq. 3.9-1, 3.9-2; unused for pistons).
  template <EngineType E>
  Blk tsfc(const Blk& v_kt) const {
    if constexpr (E == EngineType::Jet) return cf1_ * (1.0 + v_kt / cf2_);               // eq. 3.9-1
    else return cf1_ * (1.0 - v_kt / cf2_) * (v_kt / 1000.0);                            // eq. 3.9-2
  }

  /// Scheduled speed, air and TAS at (h_, m_): target_speed(), atmosphere(), cas_to_tas() or
  /// mach_to_tas(); lanes whose altitude has left the mode's band are dropped (ok_ = 0).
  template <Phase P>
  void air_and_speed(const std::vector<FleetLane>& lanes, const int* idx, int n, bool first) {
    using namespace constants;
    if constexpr (P == Phase::Cruise) vcas_ = cap_ * units::kt;  // the cruise bands' own speeds
    else vcas_ = scheduled_cas();
    for (int j = 0; j < n; ++j) {
      const FleetLane& L = lanes[static_cast<std::size_t>(idx[j])];
      const double h = h_[j];
      if (!L.in_band(h)) ok_[j] = 0.0;
      if (ok_[j] == 0) continue;
      below_[j] = !(h >= L.h_trop) ? 1.0 : 0.0;
      if constexpr (P == Phase::Descent) ctdes_[j] = h > L.h_des ? L.ctdes_high : L.ctdes_low;  // eq. 3.7-9/10
      if (first && L.cache_valid) {
        T_[j] = L.cT;
        rho_[j] = L.crho;
        a_[j] = L.ca;
        v_[j] = L.cvtas;
      } else {
        double Tp, p;
        if (!(h >= L.h_trop)) {
          Tp = L.T0_p + kappa_T * h;                                              // eq. 3.2-5
          p = p0 * std::pow(Tp / L.T0_p, p_exponent);                             // eq. 3.2-15
        } else {
          Tp = T_trop;                                                            // eq. 3.2-4
          p = L.p_trop * std::exp(-g0 / (R * T_trop) * (h - L.h_trop));           // eq. 3.2-16
        }
        const double T = Tp + L.dT_T;
        const Air air{T, p, p / (R * T), std::sqrt(gamma * R * T)};               // eq. 3.2-6, 3.2-17
        T_[j] = air.T;
        rho_[j] = air.rho;
        a_[j] = air.a;
        v_[j] = L.md_mach ? L.sched_mach * air.a : cas_to_tas(vcas_[j], air);     // eq. 3.2-17, 3.2-12
      }
      mach_[j] = L.md_mach ? L.sched_mach : v_[j] / a_[j];
    }
  }

  /// Air at h_ and the TAS an acceleration flies from the state's TAS vs_state_, as evaluate() gets
  /// it (the state's TAS through CAS and back: tas_to_cas(), then point_at_speed()'s cas_to_tas()).
  void air_from_state(const std::vector<FleetLane>& lanes, const int* idx, int n, bool same_altitude = false) {
    for (int j = 0; j < n; ++j) {
      const FleetLane& L = lanes[static_cast<std::size_t>(idx[j])];
      const double h = h_[j];
      // level flight: the air of the previous stage (the same altitude gives the same numbers)
      const Air air = same_altitude ? Air{T_[j], p_[j], rho_[j], a_[j]} : atmosphere(h, L.env->atmosphere);
      T_[j] = air.T;
      p_[j] = air.p;
      rho_[j] = air.rho;
      a_[j] = air.a;
      v_[j] = cas_to_tas(tas_to_cas(vs_state_[j], air), air);                  // eq. 3.2-13, 3.2-12
      mach_[j] = v_[j] / a_[j];
      below_[j] = !(h >= L.h_trop) ? 1.0 : 0.0;
      ctdes_[j] = h > L.h_des ? L.ctdes_high : L.ctdes_low;                     // eq. 3.7-9, 3.7-10
      ctdes_low_[j] = L.ctdes_low;
    }
  }


  /// Rate of climb, ground speed (without wind) and fuel flow of climb or descent at (h_, m_) under
  /// the constant-speed law, as evaluate() computes them.
  template <Phase P, EngineType E, bool Accel>
  void evaluate() {
    using namespace constants;
    const Blk& h = h_;
    const Blk& m = m_;
    const Blk& v = v_;
    const Blk h_ft = h / units::ft, v_kt = v / units::kt;
    const Blk t_max = max_climb_thrust<E>(h_ft, v_kt);
    const Blk d = clean_drag(m);
    // energy share factor of the constant-speed law (eq. 3.1-5 … 3.1-8); (T − ΔT)/T is 1 in Bada37
    const Blk tr = (T_ - dTT_) / T_;
    const Blk kt_term = gamma * R * kappa_T / (2.0 * g0) * mach_ * mach_ * tr * below_;
    const Blk b = 1.0 + (gamma - 1.0) / 2.0 * mach_ * mach_;
    const Blk esf = 1.0 / (1.0 + kt_term + (b - 1.0 / (b * b * sqrt_exact(b))) * cflag_);
    if constexpr (Accel) {
      // acceleration in climb / deceleration in descent (at idle, C_Tdes,low) with the constant
      // energy share of 3.1 (0.3), limited by eq. 5.2-1; ROCD from eq. 3.1-1
      Blk thrust, red;
      if constexpr (P == Phase::Climb) {
        const Blk hmax = hmo_.min(hmaxa_ + gw_ * (mmax_ - m)) * units::ft;
        red = 1.0 - cred_ * (h < 0.8 * hmax).cast<double>() * (mmax_ - m) / (mmax_ - mmin_);  // eq. 3.8-1
        thrust = t_max;
      } else {
        red = Blk::Ones(v.size());
        const Blk t_idle = ctdes_low_ * t_max;                                                      // eq. 3.7-10
        thrust = (t_idle < ctdes_ * t_max).select(t_idle, ctdes_ * t_max);
      }
      const Blk drag = P == Phase::Descent ? Blk(ddf_ * d) : d;
      const Blk power = (thrust - drag) * v * red;                                                  // eq. 3.8-2
      dv_ = ((1.0 - 0.3) * power / (m * v)).max(-amax_).min(amax_);                                 // eq. 3.1-1, 5.2-1
      rocd_ = tr * (power - m * v * dv_) / (m * g0);
      if constexpr (P == Phase::Climb && E == EngineType::Piston) fuel_ = cf1_ / units::minute;
      else if constexpr (P == Phase::Climb) fuel_ = tsfc<E>(v_kt) * (t_max / 1000.0) / units::minute;
      else if constexpr (E == EngineType::Piston) fuel_ = cf3_ / units::minute;
      else fuel_ = cf3_ * (1.0 - h_ft / cf4_) / units::minute;
    } else if constexpr (P == Phase::Climb) {
      // max climb thrust, reduced power below 0.8 h_max/act (eq. 3.8-1), ROCD (eq. 3.8-2)
      const Blk hmax = hmo_.min(hmaxa_ + gw_ * (mmax_ - m)) * units::ft;
      const Blk cut = (h < 0.8 * hmax).cast<double>();
      const Blk red = 1.0 - cred_ * cut * (mmax_ - m) / (mmax_ - mmin_);
      rocd_ = tr * (t_max - d) * v * red / (m * g0) * esf;
      if constexpr (E == EngineType::Piston) fuel_ = cf1_ / units::minute;                          // eq. 3.9-6
      else fuel_ = tsfc<E>(v_kt) * (t_max / 1000.0) / units::minute;                                // eq. 3.9-3
    } else {
      // clean descent: high/low thrust (eq. 3.7-9, 3.7-10), C_des,exp drag (eq. 5.4-1), idle fuel
      const Blk thrust = ctdes_ * t_max;
      rocd_ = tr * (thrust - ddf_ * d) * v * 1.0 / (m * g0) * esf;                                  // eq. 3.1-4
      if constexpr (E == EngineType::Piston) fuel_ = cf3_ / units::minute;                          // eq. 3.9-7
      else fuel_ = cf3_ * (1.0 - h_ft / cf4_) / units::minute;                                      // eq. 3.9-4
    }
    const Blk sin_gamma = (rocd_ / v).max(-1.0).min(1.0);
    gs_ = v * sqrt_exact(1.0 - sin_gamma * sin_gamma);  // V cos γ (eq. 5.2-3), as evaluate()
  }

  /// Add the tailwind at altitude h to the ground speed of the lanes that have a wind profile.
  static void wind(const std::vector<FleetLane>& lanes, const int* idx, int n, const Blk& h, Blk& gs) {
    for (int j = 0; j < n; ++j) {
      const WindProfile& w = lanes[static_cast<std::size_t>(idx[j])].env->wind;
      if (!w.h_m.empty()) gs[j] += w.at(h[j]);
    }
  }
};

}  // namespace badatp::detail
