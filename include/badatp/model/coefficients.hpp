/// @file
/// @brief The numbers of one flight that the generic model reads.
///
/// The OPF and GPF coefficients in the units the formulas take, and what the atmosphere and the
/// intent fix for the whole flight (ΔT_ISA's thrust factor, reduced power, expedited descent).
/// C = double for one flight; a fleet gathers one per aircraft into arrays (C = an array) to evaluate
/// a block of different aircraft at once.
#pragma once

#include <cmath>

#include "badatp/model/aerodynamics.hpp"
#include "badatp/model/atmosphere.hpp"
#include "badatp/model/fuel.hpp"
#include "badatp/model/aircraft.hpp"
#include "badatp/model/thrust.hpp"

namespace badatp::generic {

/// The coefficients of one flight (C = double) or of a block of aircraft (C = an array, one per
/// aircraft), in the units the generic formulas take; made by coefficients().
/// @tparam C the number type
template <class C>
struct Coefficients {
  AtmosphereParams<C> atm;          ///< the atmosphere (3.2)
  // Thrust (3.7)
  /// @var ctc1
  /// C_Tc,1: [N] (jet, piston) or [kt·N] (turboprop).
  /// @var ctc2
  /// C_Tc,2 [ft].
  /// @var ctc3
  /// C_Tc,3: [1/ft^2] (jet), [N] (turboprop) or [kt·N] (piston).
  C ctc1, ctc2, ctc3;               // C_Tc,1 … C_Tc,3
  C thrust_factor;                  ///< (1 − C_Tc,5 (ΔT_ISA)_eff) of the flight's ΔT_ISA (3.7.1)
  C c_tcr;                          ///< C_Tcr (5.5)
  DescentThrust<C> des;             ///< descent thrust coefficients and h_des (3.7.3)
  // Aerodynamics (3.6.1) and the expedited descent (5.4)
  C s_m2;                           ///< wing area [m^2]
  /// @var cd0_cr
  /// C_D0 [-] of the clean polar (TO, IC, CR; drag_polar()).
  /// @var cd2_cr
  /// C_D2 [-] of the clean polar.
  /// @var cd0_ap
  /// C_D0 [-] of the polar flown in AP.
  /// @var cd2_ap
  /// C_D2 [-] of the polar flown in AP.
  /// @var cd0_ld
  /// C_D0 [-] of the polar flown in LD (with the gear's C_D0,ΔLDG).
  /// @var cd2_ld
  /// C_D2 [-] of the polar flown in LD.
  C cd0_cr, cd2_cr, cd0_ap, cd2_ap, cd0_ld, cd2_ld;  // the polars flown in CR, AP and LD (drag_polar())
  C des_drag_factor;                ///< C_des,exp in an expedited descent, else 1
  // Fuel (3.9)
  FuelCoefficients<C> fuel;         ///< C_f1 … C_f4, C_fcr in the OPF's units
  // Mass, maximum altitude, reduced power (3.4, 3.5, 3.8)
  /// @var m_ref_kg
  /// Reference mass [kg].
  /// @var m_max_kg
  /// Maximum mass [kg].
  /// @var m_min_kg
  /// Minimum mass [kg].
  C m_ref_kg, m_max_kg, m_min_kg;
  C hmax_base_ft;                   ///< h_max + G_t (ΔT − C_Tc,4)_{≥0} [ft], +inf when h_max = 0
  /// @var g_w_ft_per_kg
  /// Weight gradient on the maximum altitude G_w [ft/kg].
  /// @var h_mo_ft
  /// Maximum operating altitude h_MO [ft].
  C g_w_ft_per_kg, h_mo_ft;
  C c_red;                          ///< C_red of the engine type (5.11); 0 without reduced power
  // Minimum speeds and configurations (3.5, 5.6, 5.7), acceleration limit (5.2)
  /// @var vs_cr_mps
  /// (V_stall)_CR at m_ref [m/s CAS].
  /// @var vs_ap_mps
  /// (V_stall)_AP at m_ref [m/s CAS].
  C vs_cr_mps, vs_ap_mps;           // (V_stall)_CR, (V_stall)_AP at m_ref [m/s CAS]
  C c_vmin;                         ///< C_Vmin
  /// @var h_max_to_m
  /// H_max,TO [m] (5.6).
  /// @var h_max_ic_m
  /// H_max,IC [m].
  /// @var h_max_ap_m
  /// H_max,AP [m].
  /// @var h_max_ld_m
  /// H_max,LD [m].
  C h_max_to_m, h_max_ic_m, h_max_ap_m, h_max_ld_m;  // configuration thresholds [m]
  C a_l_max_mps2;                   ///< longitudinal acceleration limit [m/s^2] (5.2)
};

/// Visit the coefficients of a and b pairwise (one number at a time): `f(a.x, b.x)` for every x.
/// A fleet gathers its aircraft's coefficients into arrays with it.
/// @param a the coefficients visited first (written through f)
/// @param b the coefficients visited second
/// @param f called as f(a.x, b.x) for each of the kCoefficientCount numbers
template <class A, class B, class F>
void for_each_coefficient(A& a, const B& b, F&& f) {
  f(a.atm.T0_p, b.atm.T0_p), f(a.atm.h_trop, b.atm.h_trop), f(a.atm.dT_T, b.atm.dT_T);
  f(a.ctc1, b.ctc1), f(a.ctc2, b.ctc2), f(a.ctc3, b.ctc3), f(a.thrust_factor, b.thrust_factor), f(a.c_tcr, b.c_tcr);
  f(a.des.low, b.des.low), f(a.des.high, b.des.high), f(a.des.app, b.des.app), f(a.des.ld, b.des.ld);
  f(a.des.h_des_m, b.des.h_des_m);
  f(a.s_m2, b.s_m2), f(a.cd0_cr, b.cd0_cr), f(a.cd2_cr, b.cd2_cr), f(a.cd0_ap, b.cd0_ap), f(a.cd2_ap, b.cd2_ap);
  f(a.cd0_ld, b.cd0_ld), f(a.cd2_ld, b.cd2_ld), f(a.des_drag_factor, b.des_drag_factor);
  f(a.fuel.cf1, b.fuel.cf1), f(a.fuel.cf2, b.fuel.cf2), f(a.fuel.cf3, b.fuel.cf3), f(a.fuel.cf4, b.fuel.cf4);
  f(a.fuel.cfcr, b.fuel.cfcr);
  f(a.m_ref_kg, b.m_ref_kg), f(a.m_max_kg, b.m_max_kg), f(a.m_min_kg, b.m_min_kg), f(a.hmax_base_ft, b.hmax_base_ft);
  f(a.g_w_ft_per_kg, b.g_w_ft_per_kg), f(a.h_mo_ft, b.h_mo_ft), f(a.c_red, b.c_red);
  f(a.vs_cr_mps, b.vs_cr_mps), f(a.vs_ap_mps, b.vs_ap_mps), f(a.c_vmin, b.c_vmin);
  f(a.h_max_to_m, b.h_max_to_m), f(a.h_max_ic_m, b.h_max_ic_m), f(a.h_max_ap_m, b.h_max_ap_m);
  f(a.h_max_ld_m, b.h_max_ld_m), f(a.a_l_max_mps2, b.a_l_max_mps2);
}
/// Number of coefficients visited by for_each_coefficient() (a test checks that it visits them all).
inline constexpr int kCoefficientCount = 41;
static_assert(sizeof(Coefficients<double>) == kCoefficientCount * sizeof(double),
              "a coefficient was added to Coefficients: add it to for_each_coefficient() too");

/// Set the coefficients that depend on the temperature deviation (the atmosphere's constants, the
/// thrust's temperature factor, the maximum altitude's base) to those of `env`: a flight in a
/// weather field sets them at every evaluation from the local ΔT_ISA.
/// @param k the coefficients (the others are kept)
/// @param o the OPF of the aircraft
/// @param env temperature deviation ΔT_ISA [K] (finite) and atmosphere model
inline void set_temperature_deviation(Coefficients<double>& k, const Opf& o, const Environment& env) noexcept {
  k.atm = atmosphere_params(env);
  k.thrust_factor = thrust_temperature_factor(o, env.dT_isa_K);
  k.hmax_base_ft = max_altitude_base_ft(o, env.dT_isa_K);
}

/// The coefficients of a flight of `ac` in `env`, with reduced climb power (3.8) and an expedited
/// descent (5.4) as given.
/// @param ac the aircraft model
/// @param gl the global parameters
/// @param env temperature deviation ΔT_ISA [K] (finite) and atmosphere model
/// @param reduced_power whether reduced climb power applies (else C_red = 0)
/// @param expedited_descent whether the descent drag is multiplied by C_des,exp
/// @return the flight's coefficients in SI units (ft where the name says so)
inline Coefficients<double> coefficients(const AircraftModel& ac, const Globals& gl, const Environment& env,
                                         bool reduced_power = true, bool expedited_descent = false) noexcept {
  const Opf& o = ac.opf;
  const bool nc = has_non_clean_data(o);
  const DragPolar cr = drag_polar(o, Configuration::CR, nc), ap = drag_polar(o, Configuration::AP, nc),
                  ld = drag_polar(o, Configuration::LD, nc);
  Coefficients<double> k{};
  set_temperature_deviation(k, o, env);
  k.ctc1 = o.ctc[0];
  k.ctc2 = o.ctc[1];
  k.ctc3 = o.ctc[2];
  k.c_tcr = gl.c_tcr;
  k.des = {o.ctdes_low, o.ctdes_high, o.ctdes_app, o.ctdes_ld, descent_thrust_altitude_m(o, gl, nc)};
  k.s_m2 = o.s_m2;
  k.cd0_cr = cr.cd0, k.cd2_cr = cr.cd2, k.cd0_ap = ap.cd0, k.cd2_ap = ap.cd2, k.cd0_ld = ld.cd0, k.cd2_ld = ld.cd2;
  k.des_drag_factor = expedited_descent ? gl.c_des_exp : 1.0;
  k.fuel = fuel_coefficients(o);
  k.m_ref_kg = o.m_ref_t * units::tonne;
  k.m_max_kg = o.m_max_t * units::tonne;
  k.m_min_kg = o.m_min_t * units::tonne;
  k.g_w_ft_per_kg = o.g_w_ft_per_kg;
  k.h_mo_ft = o.h_mo_ft;
  k.c_red = reduced_power ? reduced_power_coefficient(o, gl) : 0.0;
  k.vs_cr_mps = units::kt_to_mps(o.aero(AeroConfigIndex::CR).vstall_kt);
  k.vs_ap_mps = units::kt_to_mps(o.aero(AeroConfigIndex::AP).vstall_kt);
  k.c_vmin = gl.c_vmin;
  k.h_max_to_m = units::ft_to_m(gl.h_max_to_ft);
  k.h_max_ic_m = units::ft_to_m(gl.h_max_ic_ft);
  k.h_max_ap_m = units::ft_to_m(gl.h_max_ap_ft);
  k.h_max_ld_m = units::ft_to_m(gl.h_max_ld_ft);
  k.a_l_max_mps2 = gl.a_l_max_civ_fps2 * units::ft;
  return k;
}

}  // namespace badatp::generic
