// Aircraft model data (OPF + APF, BADA 3.7 sections 3.3-3.11, 4, 6.4, 6.5) and global parameters
// (BADA.GPF, section 5, 6.8). Plain aggregates in the units of the files; nothing derived lives here.
#pragma once

#include <array>
#include <string>
#include <type_traits>
#include <vector>

namespace badatp {

/// Engine type (3.3).
enum class EngineType { Jet, Turboprop, Piston };

/// Aircraft configuration (3.5): take-off, initial climb, cruise (clean), approach, landing.
enum class Configuration { TO, IC, CR, AP, LD };

/// "TO", "IC", "CR", "AP" or "LD".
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
  int n_engines = 0;
  EngineType engine = EngineType::Jet;
  char wake = 'M';                 ///< 'H', 'M', 'L' (later releases also 'J')
  // Mass block (6.4.3) [t], mass gradient G_w [ft/kg]
  double m_ref_t = 0, m_min_t = 0, m_max_t = 0, m_pyld_t = 0, g_w_ft_per_kg = 0;
  // Flight envelope (6.4.4)
  double vmo_kt = 0, mmo = 0, h_mo_ft = 0, h_max_ft = 0, g_t_ft_per_K = 0;
  // Aerodynamics (6.4.5)
  int n_drag_data_sets = 0;        ///< "ndrst"
  double s_m2 = 0, c_lbo = 0, k_buffet = 0, cm16 = 0;
  std::array<AeroConfig, 5> config{};  ///< indexed by AeroConfigIndex
  double cd0_spoiler = 0, cd2_spoiler = 0;   ///< spoiler EXT line (unused by the model)
  double cd0_gear = 0, cd2_gear = 0, gear_unused = 0;  ///< C_D0,ΔLDG (gear DOWN line)
  double cd0_brakes = 0, cd2_brakes = 0;     ///< brakes ON line (unused by the model)
  // Engine thrust (6.4.6)
  std::array<double, 5> ctc{};     ///< C_Tc,1..5
  double ctdes_low = 0, ctdes_high = 0, h_des_ft = 0, ctdes_app = 0, ctdes_ld = 0;
  double v_des_ref_kt = 0, m_des_ref = 0;
  // Fuel (6.4.7)
  double cf1 = 0, cf2 = 0, cf3 = 0, cf4 = 0, cfcr = 0;
  // Ground (6.4.8)
  double tol_m = 0, ldl_m = 0, span_m = 0, length_m = 0;
  // File identification (6.4.1)
  std::string creation_date, modification_date;  ///< e.g. "Jan 09 2009"

  const AeroConfig& aero(AeroConfigIndex i) const { return config[static_cast<int>(i)]; }
};

/// Speeds of one APF mass class line (6.5.2). CAS in kt, Mach as a fraction (the file stores ×100).
struct ApfSpeeds {
  std::string version;       ///< e.g. "100"
  std::string engine;        ///< engine field (may be blank)
  std::string mass_class;    ///< "LO", "AV", "HI"
  double v_cl1_kt = 0, v_cl2_kt = 0, m_cl = 0;
  double v_cr1_kt = 0, v_cr2_kt = 0, m_cr = 0;
  double m_des = 0, v_des2_kt = 0, v_des1_kt = 0;
  std::string model;         ///< OPF stem referenced, e.g. "J2M___"
};

/// One company block of an APF (6.5.2): the company line and its LO/AV/HI lines.
struct ApfCompany {
  std::string code3, code2, name;    ///< e.g. "***", "**", "Default Company"
  std::array<ApfSpeeds, 3> speeds{}; ///< LO, AV, HI
};

/// Contents of an Airline Procedures File (6.5).
struct Apf {
  std::string company;               ///< company name of the first company block
  std::string mass_range_comment;    ///< "LO= ... / AV= ... / HI= ..." comment line
  std::array<ApfSpeeds, 3> speeds{}; ///< LO, AV, HI of the first company block (the one the model uses)
  std::vector<ApfCompany> other_companies;  ///< further company blocks, in file order
  std::string creation_date, modification_date;
  /// The speeds used for the nominal (reference-mass) procedures: the AV line.
  const ApfSpeeds& nominal() const { return speeds[1]; }
};

/// An aircraft model: OPF and APF together.
struct AircraftModel {
  Opf opf;
  Apf apf;
};

/// Global aircraft parameters of section 5 (BADA.GPF, 6.8). Defaults are the manual's values.
struct Globals {
  // 5.2 maximum acceleration [ft/s^2]
  double a_l_max_civ_fps2 = 2.0;   ///< longitudinal (5.2)
  double a_n_max_civ_fps2 = 5.0;   ///< normal (5.2; not applied by the predictor)
  // 5.3 bank angles [deg]
  double phi_nom_civ_to_ld_deg = 15, phi_nom_civ_others_deg = 35, phi_nom_mil_deg = 50;
  double phi_max_civ_to_ld_deg = 25, phi_max_civ_hold_deg = 35, phi_max_civ_others_deg = 45;
  double phi_max_mil_deg = 70;
  // 5.4 expedited descent
  double c_des_exp = 1.6;          ///< expedited descent drag factor C_des,exp (5.4)
  // 5.5 thrust factors
  double c_th_to = 1.2;            ///< not used since BADA 3.0
  double c_tcr = 0.95;             ///< maximum cruise thrust coefficient C_Tcr (3.7.2)
  // 5.6 configuration altitude thresholds [ft]
  double h_max_to_ft = 400, h_max_ic_ft = 2000, h_max_ap_ft = 8000, h_max_ld_ft = 3000;
  // 5.7 minimum speed coefficients
  double c_vmin_to = 1.2, c_vmin = 1.3;
  // 5.8 speed schedule increments [kt CAS]
  std::array<double, 8> v_dcl_kt{5, 10, 30, 60, 80, 20, 30, 35};   ///< V_dCL,1..8
  std::array<double, 7> v_ddes_kt{5, 10, 20, 50, 5, 10, 20};       ///< V_dDES,1..7
  // 5.9 holding speeds
  double v_hold1_kt = 230, v_hold2_kt = 240, v_hold3_kt = 265, m_hold4 = 0.83;
  // 5.10 ground speeds [kt]
  double v_backtrack_kt = 35, v_taxi_kt = 15, v_apron_kt = 10, v_gate_kt = 5;
  // 5.11 reduced power coefficients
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
