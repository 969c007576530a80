// Batch point performance over many flight conditions with Eigen arrays (structure of arrays):
// the same physics as point_performance() (BADA 3.7 sections 3 and 4, 6.6 note j), with the
// piecewise laws (tropopause, speed bands, CAS/Mach, configuration, h_des, reduced-power cut-off)
// evaluated branch-free with Eigen's select().
#pragma once

#include <Eigen/Core>
#include <cmath>

#include "badatp/point.hpp"

namespace badatp {

/// Inputs and outputs of a batch, one element per flight condition (SI, like PointPerformance).
struct PointBatch {
  Eigen::ArrayXd h_m, mass_kg;                    ///< inputs: altitude [m], mass [kg]
  Eigen::ArrayXd T, p, rho, a;                    ///< atmosphere
  Eigen::ArrayXd vcas, vtas, mach;                ///< scheduled speed [m/s], Mach [-]
  Eigen::ArrayXd thrust_N, drag_N, fuel_kgps, esf, cpow_red, rocd_mps;
  Eigen::ArrayXi config;                          ///< Configuration as int

  /// Resize the outputs for n conditions (the inputs are set by the caller).
  void resize(Eigen::Index n) {
    for (auto* x : {&T, &p, &rho, &a, &vcas, &vtas, &mach, &thrust_N, &drag_N, &fuel_kgps, &esf, &cpow_red, &rocd_mps})
      x->resize(n);
    config.resize(n);
  }
};

namespace detail {
using Arr = Eigen::ArrayXd;

/// Speed of a band schedule: bands (lower bound [m], CAS [kt]) from the bottom; the element's band
/// is the last with h ≥ lower; with `monotonic`, capped by every band above (notes of 4.1, 4.3).
template <int N>
inline Arr band_cas_kt(const Arr& h_agl, const Arr& h, const double (&lower_ft)[N], const bool (&agl)[N],
                       const Arr (&v_kt)[N], bool monotonic) {
  Arr v = v_kt[0];
  Arr cap = Arr::Constant(h.size(), HUGE_VAL);
  if (monotonic) {
    // cap_i = min over bands above i; computed from the top down.
    Arr caps[N];
    caps[N - 1] = Arr::Constant(h.size(), HUGE_VAL);
    for (int i = N - 2; i >= 0; --i) caps[i] = caps[i + 1].min(v_kt[i + 1]);
    v = v_kt[0].min(caps[0]);
    for (int i = 1; i < N; ++i) {
      const Arr& hh = agl[i] ? h_agl : h;
      v = (hh >= units::ft_to_m(lower_ft[i])).select(v_kt[i].min(caps[i]), v);
    }
  } else {
    for (int i = 1; i < N; ++i) {
      const Arr& hh = agl[i] ? h_agl : h;
      v = (hh >= units::ft_to_m(lower_ft[i])).select(v_kt[i], v);
    }
  }
  return v;
}
}  // namespace detail

/// Point performance of `phase` on the airline-procedure schedule at every (h_m[i], mass_kg[i]) of
/// `b`, as point_performance() computes it for one condition (PTF conventions: reduced climb power,
/// thrust = drag in cruise, descent thrust by h_des and configuration). Field elevation 0.
inline void point_performance_batch(const AircraftModel& ac, const Globals& gl, Phase phase, PointBatch& b,
                                    const Environment& env = {}) {
  using detail::Arr;
  using namespace constants;
  const Opf& opf = ac.opf;
  const Eigen::Index n = b.h_m.size();
  b.resize(n);
  const Arr& h = b.h_m;
  const Arr& m = b.mass_kg;
  const bool pa = env.model == AtmosphereModel::PressureAltitude;
  // Atmosphere (3.2): T, p, rho, a with select() at the tropopause.
  const double h_trop = tropopause_m(env);
  const double T0_p = pa ? T0 : T0 + env.dT_isa_K;
  const double T_trop_p = T0_p + kappa_T * h_trop;
  const double p_trop = p0 * std::pow(T_trop_p / T0_p, detail::p_exponent);
  const auto below = (h < h_trop);
  const Arr T_lin = T0_p + kappa_T * h;                                               // eq. 3.2-5
  const Arr p_below = p0 * (T_lin / T0_p).pow(detail::p_exponent);                    // eq. 3.2-15
  const Arr p_above = p_trop * (-g0 / (R * T_trop) * (h - h_trop)).exp();             // eq. 3.2-16
  b.p = below.select(p_below, p_above);
  const Arr T_p = below.select(T_lin, Arr::Constant(n, T_trop));                      // eq. 3.2-4
  b.T = pa ? Arr(T_p + env.dT_isa_K) : T_p;
  b.rho = b.p / (R * b.T);
  b.a = (gamma * R * b.T).sqrt();                                                     // eq. 3.2-17
  // Speed schedule (4.1 - 4.3): CAS by band, Mach above the crossover.
  const auto& s = ac.apf.nominal();
  const Crossovers x = schedule_crossovers(ac, env);
  const Arr sq = (m / (opf.m_ref_t * units::tonne)).sqrt();                           // eq. 3.4-1
  // Stall speed of a configuration at each mass [m/s], in the scalar path's order of operations
  // (so that a speed on a configuration threshold compares the same way in both).
  auto vstall = [&](AeroConfigIndex i) -> Arr { return units::kt_to_mps(opf.aero(i).vstall_kt) * sq; };
  Arr cas_kt;
  double mach_sched, h_x, top_lower_ft;
  const bool jet = opf.engine == EngineType::Jet, piston = opf.engine == EngineType::Piston;
  auto C = [n](double v) { return Arr::Constant(n, v); };
  auto I = [n](Configuration c) { return Eigen::ArrayXi::Constant(n, static_cast<int>(c)); };
  if (phase == Phase::Climb) {
    const Arr base = gl.c_vmin * (vstall(AeroConfigIndex::TO) / units::kt);
    if (jet) {
      const double lo[] = {0, 1500, 3000, 4000, 5000, 6000, 10000};
      const bool agl[] = {true, true, true, true, true, false, false};
      const Arr v[] = {base + gl.v_dcl_kt[0], base + gl.v_dcl_kt[1], base + gl.v_dcl_kt[2], base + gl.v_dcl_kt[3],
                       base + gl.v_dcl_kt[4], C(std::min(s.v_cl1_kt, 250.0)), C(s.v_cl2_kt)};  // eq. 4.1-1 … 4.1-5
      cas_kt = detail::band_cas_kt(h, h, lo, agl, v, true);
    } else {
      const double lo[] = {0, 500, 1000, 1500, 10000};
      const bool agl[] = {true, true, true, false, false};
      const Arr v[] = {base + gl.v_dcl_kt[5], base + gl.v_dcl_kt[6], base + gl.v_dcl_kt[7],
                       C(std::min(s.v_cl1_kt, 250.0)), C(s.v_cl2_kt)};  // eq. 4.1-6 … 4.1-8
      cas_kt = detail::band_cas_kt(h, h, lo, agl, v, true);
    }
    mach_sched = s.m_cl;
    h_x = x.climb_m;
    top_lower_ft = 10000;
  } else if (phase == Phase::Cruise) {
    const double lo[] = {0, 3000, 6000, jet ? 14000.0 : 10000.0};
    const bool agl[] = {false, false, false, false};
    const Arr v[] = {C(jet ? 170.0 : 150.0), C(std::min(s.v_cr1_kt, jet ? 220.0 : 180.0)), C(std::min(s.v_cr1_kt, 250.0)),
                     C(s.v_cr2_kt)};  // 4.2
    cas_kt = detail::band_cas_kt(h, h, lo, agl, v, false);
    mach_sched = s.m_cr;
    h_x = x.cruise_m;
    top_lower_ft = jet ? 14000 : 10000;
  } else {
    const Arr base = gl.c_vmin * (vstall(AeroConfigIndex::LD) / units::kt);
    if (!piston) {
      const double lo[] = {0, 1000, 1500, 2000, 3000, 6000, 10000};
      const bool agl[] = {true, true, true, true, false, false, false};
      const Arr v[] = {base + gl.v_ddes_kt[0], base + gl.v_ddes_kt[1], base + gl.v_ddes_kt[2], base + gl.v_ddes_kt[3],
                       C(std::min(s.v_des1_kt, 220.0)), C(std::min(s.v_des1_kt, 250.0)), C(s.v_des2_kt)};  // 4.3-1 … 4.3-4
      cas_kt = detail::band_cas_kt(h, h, lo, agl, v, true);
    } else {
      const double lo[] = {0, 500, 1000, 1500, 10000};
      const bool agl[] = {true, true, true, false, false};
      const Arr v[] = {base + gl.v_ddes_kt[4], base + gl.v_ddes_kt[5], base + gl.v_ddes_kt[6], C(s.v_des1_kt),
                       C(s.v_des2_kt)};  // eq. 4.3-5 … 4.3-7
      cas_kt = detail::band_cas_kt(h, h, lo, agl, v, true);
    }
    mach_sched = s.m_des;
    h_x = x.descent_m;
    top_lower_ft = 10000;
  }
  const auto is_mach = (h >= h_x) && (h >= units::ft_to_m(top_lower_ft));  // Mach only from the V2 band up
  // CAS -> TAS (eq. 3.2-12) and Mach -> TAS (eq. 3.2-17), selected at the crossover.
  const Arr vc = cas_kt * units::kt;
  const Arr inner_c = (1.0 + mu / 2.0 * rho0 / p0 * vc * vc);
  const Arr inner = inner_c * inner_c * inner_c * inner_c.sqrt() - 1.0;  // x^(1/μ), as detail::pow_inv_mu
  const Arr tas_from_cas = (2.0 * b.p / (mu * b.rho) * ((1.0 + p0 / b.p * inner).pow(mu) - 1.0)).sqrt();
  const Arr tas_from_mach = mach_sched * b.a;
  b.vtas = is_mach.select(tas_from_mach, tas_from_cas);
  b.mach = b.vtas / b.a;
  {  // TAS -> CAS for the Mach elements (eq. 3.2-13); the CAS elements keep their schedule value.
    const Arr ii = 1.0 + mu / 2.0 * b.rho / b.p * b.vtas * b.vtas;
    const Arr in2 = ii * ii * ii * ii.sqrt() - 1.0;
    const Arr cas_from_tas = (2.0 * p0 / (mu * rho0) * ((1.0 + b.p / p0 * in2).pow(mu) - 1.0)).sqrt();
    b.vcas = is_mach.select(cas_from_tas, vc);
  }
  // Thrust (3.7), drag (3.6), fuel (3.9), ESF (3.1), ROCD (3.1-4, 3.8-2).
  const Arr h_ft = h / units::ft, v_kt = b.vtas / units::kt;
  const auto& c = opf.ctc;
  Arr t_isa;
  switch (opf.engine) {
    case EngineType::Jet: t_isa = c[0] * (1.0 - h_ft / c[1] + c[2] * h_ft * h_ft); break;  // eq. 3.7-1
    case EngineType::Turboprop: t_isa = c[0] * (1.0 - h_ft / c[1]) / v_kt + c[2]; break;   // eq. 3.7-2
    case EngineType::Piston: t_isa = c[0] * (1.0 - h_ft / c[1]) + c[2] / v_kt; break;      // eq. 3.7-3
  }
  const Arr t_max = t_isa * thrust_temperature_factor(opf, env.dT_isa_K);                  // eq. 3.7-4
  const Arr cl = 2.0 * m * g0 / (b.rho * b.vtas * b.vtas * opf.s_m2);                      // eq. 3.6-1
  const auto& cr = opf.aero(AeroConfigIndex::CR);
  const Arr q_s = b.rho * b.vtas * b.vtas * opf.s_m2 / 2.0;
  const Arr d_clean = (cr.cd0 + cr.cd2 * cl * cl) * q_s;                                   // eq. 3.6-2, 3.6-5
  const Arr eta = jet ? Arr(opf.cf1 * (1.0 + v_kt / opf.cf2))
                      : Arr(opf.cf1 * (1.0 - v_kt / opf.cf2) * (v_kt / 1000.0));           // eq. 3.9-1, 3.9-2
  // ESF for the constant-speed law of each element (eq. 3.1-5 … 3.1-8).
  const Arr tr = pa ? Arr((b.T - env.dT_isa_K) / b.T) : Arr::Ones(n);
  const Arr kt_term = below.select(gamma * R * kappa_T / (2.0 * g0) * b.mach * b.mach * tr, 0.0);
  const Arr bb = 1.0 + (gamma - 1.0) / 2.0 * b.mach * b.mach;
  const Arr cas_term = bb - 1.0 / (bb * bb * bb.sqrt());
  b.esf = is_mach.select(1.0 / (1.0 + kt_term), 1.0 / (1.0 + kt_term + cas_term));
  b.cpow_red.setOnes();
  if (phase == Phase::Climb) {
    b.config = (h < units::ft_to_m(gl.h_max_to_ft))
                   .select(I(Configuration::TO),
                           (h < units::ft_to_m(gl.h_max_ic_ft)).select(I(Configuration::IC), I(Configuration::CR)));
    b.drag_N = d_clean;
    b.thrust_N = t_max;
    b.fuel_kgps = piston ? Arr::Constant(n, opf.cf1 / units::minute) : Arr(eta * (t_max / 1000.0) / units::minute);
    // Reduced power below 0.8 h_max/act (eq. 3.5-1, 3.8-1).
    const double m_max = opf.m_max_t * units::tonne, m_min = opf.m_min_t * units::tonne;
    Arr hmax_act;
    if (opf.h_max_ft == 0.0) {
      hmax_act = Arr::Constant(n, units::ft_to_m(opf.h_mo_ft));
    } else {
      const double dT_eff = std::max(0.0, env.dT_isa_K - opf.ctc[3]);
      hmax_act = (opf.h_max_ft + opf.g_t_ft_per_K * dT_eff + opf.g_w_ft_per_kg * (m_max - m)).min(opf.h_mo_ft) * units::ft;
    }
    const double c_red = reduced_power_coefficient(opf, gl);
    b.cpow_red = (h < 0.8 * hmax_act).select(1.0 - c_red * (m_max - m) / (m_max - m_min), 1.0);
    b.rocd_mps = tr * (b.thrust_N - b.drag_N) * b.vtas * b.cpow_red / (m * g0) * b.esf;   // eq. 3.8-2
  } else if (phase == Phase::Cruise) {
    b.config.setConstant(static_cast<int>(Configuration::CR));
    b.drag_N = d_clean;
    b.thrust_N = d_clean;
    b.fuel_kgps = piston ? Arr::Constant(n, opf.cf1 * opf.cfcr / units::minute)
                         : Arr(eta * (d_clean / 1000.0) * opf.cfcr / units::minute);       // eq. 3.9-5, 3.9-8
    b.esf.setOnes();
    b.rocd_mps.setZero();
  } else {
    // Configuration by altitude and CAS (3.5), thrust by h_des and configuration (3.7.3).
    const Arr vmin_cr = gl.c_vmin * vstall(AeroConfigIndex::CR);
    const Arr vmin_ap = gl.c_vmin * vstall(AeroConfigIndex::AP);
    const double dv = units::kt_to_mps(10.0);
    const int CR = static_cast<int>(Configuration::CR), AP = static_cast<int>(Configuration::AP),
              LD = static_cast<int>(Configuration::LD);
    const Eigen::ArrayXi below_ap = (b.vcas < vmin_cr + dv).select(I(Configuration::AP), I(Configuration::CR));
    const Eigen::ArrayXi below_ld = (b.vcas < vmin_ap + dv).select(I(Configuration::LD), below_ap);
    b.config = (h < units::ft_to_m(gl.h_max_ld_ft))
                   .select(below_ld, (h < units::ft_to_m(gl.h_max_ap_ft)).select(below_ap, I(Configuration::CR)));
    const bool nc = has_non_clean_data(opf);
    const auto& ap = opf.aero(AeroConfigIndex::AP);
    const auto& ld = opf.aero(AeroConfigIndex::LD);
    const Arr d_ap = nc ? Arr((ap.cd0 + ap.cd2 * cl * cl) * q_s) : d_clean;                      // eq. 3.6-3
    const Arr d_ld = nc ? Arr((ld.cd0 + opf.cd0_gear + ld.cd2 * cl * cl) * q_s) : d_clean;       // eq. 3.6-4
    b.drag_N = (b.config == LD).select(d_ld, (b.config == AP).select(d_ap, d_clean));
    const double h_des = descent_thrust_altitude_m(opf, gl);
    const Arr t_low = (b.config == LD).select(opf.ctdes_ld * t_max, (b.config == AP).select(opf.ctdes_app * t_max,
                                                                                           opf.ctdes_low * t_max));
    b.thrust_N = (b.config == CR && h > h_des).select(opf.ctdes_high * t_max, t_low);          // eq. 3.7-9 … 3.7-12
    const Arr f_min = piston ? Arr::Constant(n, opf.cf3 / units::minute)
                             : Arr(opf.cf3 * (1.0 - h_ft / opf.cf4) / units::minute);         // eq. 3.9-4, 3.9-7
    const Arr f_nom = eta * (b.thrust_N / 1000.0) / units::minute;                              // eq. 3.9-3
    b.fuel_kgps = piston ? f_min : Arr((b.config == CR).select(f_min, f_min.max(f_nom)));
    b.rocd_mps = tr * (b.thrust_N - b.drag_N) * b.vtas / (m * g0) * b.esf;                     // eq. 3.1-4
  }
}

}  // namespace badatp
