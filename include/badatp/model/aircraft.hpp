/// @file
/// @brief Aircraft model data (OPF + APF, BADA 3.7 sections 3.3-3.11, 4, 6.4, 6.5) and global parameters
/// (BADA.GPF, section 5, 6.8).
///
/// Plain aggregates in the units of the files; nothing derived lives here.
#pragma once

#include <array>
#include <string>
#include <type_traits>
#include <vector>

namespace badatp {

/// Engine type (3.3).
enum class EngineType { Jet, Turboprop, Piston };
/// @var EngineType::Jet
/// Jet engines. Thrust: eq. 3.7-1; thrust specific fuel consumption: eq. 3.9-1.
/// @var EngineType::Turboprop
/// Turboprop engines. Thrust: eq. 3.7-2; thrust specific fuel consumption: eq. 3.9-2.
/// @var EngineType::Piston
/// Piston engines. Thrust: eq. 3.7-3; fuel flow independent of thrust (3.9.2).

/// Aircraft configuration (3.5): take-off, initial climb, cruise (clean), approach, landing.
enum class Configuration { TO, IC, CR, AP, LD };
/// @var Configuration::TO
/// Take-off: below H_max,TO above the departure field (5.6).
/// @var Configuration::IC
/// Initial climb: below H_max,IC above the departure field.
/// @var Configuration::CR
/// Cruise (clean): the configuration of climb, cruise and descent away from the fields.
/// @var Configuration::AP
/// Approach: below H_max,AP above the destination field when slower than V_min,CR + 10 kt.
/// @var Configuration::LD
/// Landing: below H_max,LD above the destination field when slower than V_min,AP + 10 kt.

/// The OPF's two-letter name of a configuration.
/// @param c any Configuration
/// @return "TO", "IC", "CR", "AP" or "LD" ("?" for a value outside the enum)
constexpr const char* to_string(Configuration c) noexcept {
  switch (c) {
    case Configuration::TO: return "TO";
    case Configuration::IC: return "IC";
    case Configuration::CR: return "CR";
    case Configuration::AP: return "AP";
    case Configuration::LD: return "LD";
  }
  return "?";
}

/// Index of the OPF aerodynamic configuration lines (6.4.5): CR, IC, TO, AP, LD in file order.
enum class AeroConfigIndex { CR = 0, IC = 1, TO = 2, AP = 3, LD = 4 };
/// @var AeroConfigIndex::CR
/// The first aerodynamics line: cruise (clean).
/// @var AeroConfigIndex::IC
/// The second line: initial climb.
/// @var AeroConfigIndex::TO
/// The third line: take-off.
/// @var AeroConfigIndex::AP
/// The fourth line: approach.
/// @var AeroConfigIndex::LD
/// The fifth line: landing.

/// One configuration line of the OPF aerodynamics block (6.4.5).
struct AeroConfig {
  std::string phase;      ///< "CR", "IC", "TO", "AP", "LD"
  std::string name;       ///< flap setting name, e.g. "Clean", "Flap15"
  double vstall_kt = 0;   ///< (V_stall)_i, CAS [kt]
  double cd0 = 0;         ///< C_D0,i [-]
  double cd2 = 0;         ///< C_D2,i [-]
};

/// Contents of an Operations Performance File (6.4), in file units.
struct Opf {
  std::string actype;              ///< model code, e.g. "A306__"
  std::string engine_description;  ///< comment line after the Actype line
  /// Number of engines n_eng.
  int n_engines = 0;
  /// Engine type (Jet, Turboprop or Piston).
  EngineType engine = EngineType::Jet;
  char wake = 'M';                 ///< 'H', 'M', 'L' (later releases also 'J')
  // Mass block (6.4.3) [t], mass gradient G_w [ft/kg]
  /// @var m_ref_t
  /// Reference mass m_ref [t].
  /// @var m_min_t
  /// Minimum mass m_min [t].
  /// @var m_max_t
  /// Maximum mass m_max [t].
  /// @var m_pyld_t
  /// Maximum payload mass m_pyld [t].
  /// @var g_w_ft_per_kg
  /// Weight gradient on the maximum altitude G_w [ft/kg] (the "mass grad" column of the mass line).
  double m_ref_t = 0, m_min_t = 0, m_max_t = 0, m_pyld_t = 0, g_w_ft_per_kg = 0;
  // Flight envelope (6.4.4)
  /// @var vmo_kt
  /// Maximum operating speed V_MO [kt CAS].
  /// @var mmo
  /// Maximum operating Mach number M_MO [-].
  /// @var h_mo_ft
  /// Maximum operating altitude h_MO [ft].
  /// @var h_max_ft
  /// Maximum altitude at MTOW and ISA h_max [ft]; 0: h_max/act is h_MO (3.5 (a)).
  /// @var g_t_ft_per_K
  /// Temperature gradient on the maximum altitude G_t [ft/K] (usually negative).
  double vmo_kt = 0, mmo = 0, h_mo_ft = 0, h_max_ft = 0, g_t_ft_per_K = 0;
  // Aerodynamics (6.4.5)
  int n_drag_data_sets = 0;        ///< "ndrst"
  /// @var s_m2
  /// Reference wing surface area S [m^2].
  /// @var c_lbo
  /// Buffet onset lift coefficient C_Lbo(M=0) [-] (jets; 0 when not given).
  /// @var k_buffet
  /// Buffeting gradient k [-] (jets; 0 when not given).
  /// @var cm16
  /// CM16 [-] (read and written, unused by the model).
  double s_m2 = 0, c_lbo = 0, k_buffet = 0, cm16 = 0;
  std::array<AeroConfig, 5> config{};  ///< indexed by AeroConfigIndex
  /// @var cd0_spoiler
  /// C_D0 of the spoiler EXT line [-] (unused by the model).
  /// @var cd2_spoiler
  /// C_D2 of the spoiler EXT line [-] (unused by the model).
  /// @var cd0_gear
  /// C_D0,ΔLDG [-]: the parasitic drag of the landing gear (gear DOWN line).
  /// @var cd2_gear
  /// Second number of the gear DOWN line [-] (unused by the model).
  /// @var gear_unused
  /// Third number of the gear DOWN line (unused by the model).
  /// @var cd0_brakes
  /// C_D0 of the brakes ON line [-] (unused by the model).
  /// @var cd2_brakes
  /// C_D2 of the brakes ON line [-] (unused by the model).
  double cd0_spoiler = 0, cd2_spoiler = 0;   // spoiler EXT line (unused by the model)
  double cd0_gear = 0, cd2_gear = 0, gear_unused = 0;  // C_D0,ΔLDG (gear DOWN line)
  double cd0_brakes = 0, cd2_brakes = 0;     // brakes ON line (unused by the model)
  // Engine thrust (6.4.6)
  std::array<double, 5> ctc{};     ///< C_Tc,1..5
  /// @var ctc
  /// Max climb thrust coefficients C_Tc,1 … C_Tc,5 (3.7.1): C_Tc,1 [N] (jet, piston) or [kt·N]
  /// (turboprop); C_Tc,2 [ft]; C_Tc,3 [1/ft^2] (jet), [N] (turboprop) or [kt·N] (piston); C_Tc,4 [K];
  /// C_Tc,5 [1/K].
  /// @var ctdes_low
  /// Low altitude descent thrust coefficient C_Tdes,low [-] (3.7.3).
  /// @var ctdes_high
  /// High altitude descent thrust coefficient C_Tdes,high [-].
  /// @var h_des_ft
  /// Transition altitude of the descent thrust h_des [ft].
  /// @var ctdes_app
  /// Approach thrust coefficient C_Tdes,app [-].
  /// @var ctdes_ld
  /// Landing thrust coefficient C_Tdes,ld [-].
  /// @var v_des_ref_kt
  /// Reference descent speed V_des,ref [kt CAS] (informative: the APF's speeds are flown).
  /// @var m_des_ref
  /// Reference descent Mach number M_des,ref [-] (informative).
  double ctdes_low = 0, ctdes_high = 0, h_des_ft = 0, ctdes_app = 0, ctdes_ld = 0;
  double v_des_ref_kt = 0, m_des_ref = 0;
  // Fuel (6.4.7)
  /// @var cf1
  /// First thrust specific fuel consumption coefficient C_f1 (3.9): [kg/(min·kN)] (jet),
  /// [kg/(min·kN·kt)] (turboprop), [kg/min] (piston).
  /// @var cf2
  /// Second thrust specific fuel consumption coefficient C_f2 [kt].
  /// @var cf3
  /// First descent fuel flow coefficient C_f3 [kg/min].
  /// @var cf4
  /// Second descent fuel flow coefficient C_f4 [ft].
  /// @var cfcr
  /// Cruise fuel flow correction coefficient C_fcr [-].
  double cf1 = 0, cf2 = 0, cf3 = 0, cf4 = 0, cfcr = 0;
  // Ground (6.4.8)
  /// @var tol_m
  /// Take-off length TOL at MTOW, ISA, dry runway, no wind [m] (3.10).
  /// @var ldl_m
  /// Landing length LDL at MLW, ISA, dry runway, no wind [m].
  /// @var span_m
  /// Wingspan [m].
  /// @var length_m
  /// Aircraft length [m].
  double tol_m = 0, ldl_m = 0, span_m = 0, length_m = 0;
  // File identification (6.4.1)
  /// @var creation_date
  /// Creation date of the file as printed ("Jan 09 2009").
  /// @var modification_date
  /// Modification date of the file as printed ("Jan 09 2009").
  std::string creation_date, modification_date;  // e.g. "Jan 09 2009"

  /// The aerodynamics line of a configuration.
  /// @param i which of the five lines (CR, IC, TO, AP, LD)
  /// @return config[i]
  const AeroConfig& aero(AeroConfigIndex i) const { return config[static_cast<int>(i)]; }
};

/// Speeds of one APF mass class line (6.5.2). CAS in kt, Mach as a fraction (the file stores ×100).
struct ApfSpeeds {
  std::string version;       ///< e.g. "100"
  std::string engine;        ///< engine field (may be blank)
  std::string mass_class;    ///< "LO", "AV", "HI"
  /// @var v_cl1_kt
  /// Climb V1 [kt CAS]: the standard CAS below 10,000 ft (4.1).
  /// @var v_cl2_kt
  /// Climb V2 [kt CAS]: the CAS from 10,000 ft to the crossover altitude.
  /// @var m_cl
  /// Climb Mach number [-] above the crossover altitude.
  /// @var v_cr1_kt
  /// Cruise V1 [kt CAS] (4.2).
  /// @var v_cr2_kt
  /// Cruise V2 [kt CAS].
  /// @var m_cr
  /// Cruise Mach number [-].
  /// @var m_des
  /// Descent Mach number [-] (4.3).
  /// @var v_des2_kt
  /// Descent V2 [kt CAS].
  /// @var v_des1_kt
  /// Descent V1 [kt CAS].
  double v_cl1_kt = 0, v_cl2_kt = 0, m_cl = 0;
  double v_cr1_kt = 0, v_cr2_kt = 0, m_cr = 0;
  double m_des = 0, v_des2_kt = 0, v_des1_kt = 0;
  std::string model;         ///< OPF stem referenced, e.g. "J2M___"
};

/// One company block of an APF (6.5.2): the company line and its LO/AV/HI lines.
struct ApfCompany {
  /// @var code3
  /// Three-letter company code as printed ("***" in the default company).
  /// @var code2
  /// Two-letter company code as printed ("**" in the default company).
  /// @var name
  /// Company name ("Default Company").
  std::string code3, code2, name;    // e.g. "***", "**", "Default Company"
  std::array<ApfSpeeds, 3> speeds{}; ///< LO, AV, HI
};

/// Contents of an Airline Procedures File (6.5).
struct Apf {
  std::string company;               ///< company name of the first company block
  std::string mass_range_comment;    ///< "LO= ... / AV= ... / HI= ..." comment line
  std::array<ApfSpeeds, 3> speeds{}; ///< LO, AV, HI of the first company block (the one the model uses)
  std::vector<ApfCompany> other_companies;  ///< further company blocks, in file order
  /// @var creation_date
  /// Creation date of the file as printed.
  /// @var modification_date
  /// Modification date of the file as printed.
  std::string creation_date, modification_date;
  /// The speeds used for the nominal (reference-mass) procedures: the AV line.
  /// @return speeds[1], the AV line of the first company block
  const ApfSpeeds& nominal() const { return speeds[1]; }
};

/// An aircraft model: OPF and APF together.
struct AircraftModel {
  Opf opf;  ///< the Operations Performance File
  Apf apf;  ///< the Airline Procedures File
};

/// Global aircraft parameters of section 5 (BADA.GPF, 6.8). Defaults are the manual's values.
struct Globals {
  // 5.2 maximum acceleration [ft/s^2]
  double a_l_max_civ_fps2 = 2.0;   ///< longitudinal (5.2)
  double a_n_max_civ_fps2 = 5.0;   ///< normal (5.2; not applied by the predictor)
  // 5.3 bank angles [deg]
  /// @var phi_nom_civ_to_ld_deg
  /// Nominal bank angle of civil flights in take-off and landing [deg].
  /// @var phi_nom_civ_others_deg
  /// Nominal bank angle of civil flights in the other phases [deg].
  /// @var phi_nom_mil_deg
  /// Nominal bank angle of military flights [deg].
  /// @var phi_max_civ_to_ld_deg
  /// Maximum bank angle of civil flights in take-off and landing [deg].
  /// @var phi_max_civ_hold_deg
  /// Maximum bank angle of civil flights in holding [deg].
  /// @var phi_max_civ_others_deg
  /// Maximum bank angle of civil flights in the other phases [deg].
  /// @var phi_max_mil_deg
  /// Maximum bank angle of military flights [deg].
  double phi_nom_civ_to_ld_deg = 15, phi_nom_civ_others_deg = 35, phi_nom_mil_deg = 50;
  double phi_max_civ_to_ld_deg = 25, phi_max_civ_hold_deg = 35, phi_max_civ_others_deg = 45;
  double phi_max_mil_deg = 70;
  // 5.4 expedited descent
  double c_des_exp = 1.6;          ///< expedited descent drag factor C_des,exp (5.4)
  // 5.5 thrust factors
  double c_th_to = 1.2;            ///< not used since BADA 3.0
  double c_tcr = 0.95;             ///< maximum cruise thrust coefficient C_Tcr (3.7.2)
  // 5.6 configuration altitude thresholds [ft]
  /// @var h_max_to_ft
  /// H_max,TO [ft]: take-off configuration below this height above the departure field.
  /// @var h_max_ic_ft
  /// H_max,IC [ft]: initial climb configuration below this height above the departure field.
  /// @var h_max_ap_ft
  /// H_max,AP [ft]: approach configuration possible below this height above the destination.
  /// @var h_max_ld_ft
  /// H_max,LD [ft]: landing configuration possible below this height above the destination.
  double h_max_to_ft = 400, h_max_ic_ft = 2000, h_max_ap_ft = 8000, h_max_ld_ft = 3000;
  // 5.7 minimum speed coefficients
  /// @var c_vmin_to
  /// Minimum speed coefficient in take-off C_Vmin,TO [-].
  /// @var c_vmin
  /// Minimum speed coefficient in the other phases C_Vmin [-].
  double c_vmin_to = 1.2, c_vmin = 1.3;
  // 5.8 speed schedule increments [kt CAS]
  std::array<double, 8> v_dcl_kt{5, 10, 30, 60, 80, 20, 30, 35};   ///< V_dCL,1..8
  std::array<double, 7> v_ddes_kt{5, 10, 20, 50, 5, 10, 20};       ///< V_dDES,1..7
  /// @var v_dcl_kt
  /// Climb speed increments V_dCL,1 … V_dCL,8 [kt CAS] (4.1): 1-5 jets, 6-8 turboprops and pistons.
  /// @var v_ddes_kt
  /// Descent speed increments V_dDES,1 … V_dDES,7 [kt CAS] (4.3): 1-4 jets and turboprops, 5-7 pistons.
  // 5.9 holding speeds
  /// @var v_hold1_kt
  /// Holding speed below FL140 [kt CAS] (5.9).
  /// @var v_hold2_kt
  /// Holding speed between FL140 and FL200 [kt CAS].
  /// @var v_hold3_kt
  /// Holding speed between FL200 and FL340 [kt CAS].
  /// @var m_hold4
  /// Holding Mach number above FL340 [-].
  double v_hold1_kt = 230, v_hold2_kt = 240, v_hold3_kt = 265, m_hold4 = 0.83;
  // 5.10 ground speeds [kt]
  /// @var v_backtrack_kt
  /// Runway backtrack speed [kt] (5.10).
  /// @var v_taxi_kt
  /// Taxi speed [kt].
  /// @var v_apron_kt
  /// Apron speed [kt].
  /// @var v_gate_kt
  /// Gate speed [kt].
  double v_backtrack_kt = 35, v_taxi_kt = 15, v_apron_kt = 10, v_gate_kt = 5;
  // 5.11 reduced power coefficients
  /// @var c_red_turbo
  /// Reduced climb power coefficient C_red of turboprops [-] (3.8).
  /// @var c_red_piston
  /// Reduced climb power coefficient C_red of pistons [-].
  /// @var c_red_jet
  /// Reduced climb power coefficient C_red of jets [-].
  double c_red_turbo = 0.25, c_red_piston = 0.0, c_red_jet = 0.15;
};

namespace detail {
/// Call f with the engine type as a compile-time constant (std::integral_constant<EngineType, e>):
/// the generic model takes the engine type as a template argument.
template <class F>
decltype(auto) with_engine(EngineType e, F&& f) {
  switch (e) {
    case EngineType::Turboprop: return f(std::integral_constant<EngineType, EngineType::Turboprop>{});
    case EngineType::Piston: return f(std::integral_constant<EngineType, EngineType::Piston>{});
    case EngineType::Jet: break;
  }
  return f(std::integral_constant<EngineType, EngineType::Jet>{});
}
}  // namespace detail

}  // namespace badatp
