// badatp._badatp: the module, its exceptions, the BADA data (Database, Aircraft and the OPF, APF and
// GPF values), the atmosphere and airspeed conversions, and the shared helpers of common.hpp.
#include <nanobind/stl/filesystem.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <string>

#include "badatp/model/airspeed.hpp"
#include "badatp/flight/inputs.hpp"
#include "badatp/flight/outputs.hpp"
#include "badatp/flight/state.hpp"
#include "badatp/lateral/flight_plan.hpp"
#include "badatp/loader.hpp"
#include "badatp/loader/weather_grib.hpp"
#include "badatp/version.hpp"
#include "badatp/air/weather.hpp"
#include "common.hpp"

namespace badatp::py {

using nb::literals::operator""_a;

namespace {

PyObject* g_load_error = nullptr;
PyObject* g_prediction_error = nullptr;
PyObject* g_flight_plan_error = nullptr;

nb::object numpy() {
  static nb::object* np = new nb::object(nb::module_::import_("numpy"));  // never destroyed (interpreter exit)
  return *np;
}

/// A 0 of the C++ side as None (a line, a column or a field that the error has not).
nb::object or_none(int v) { return v == 0 ? nb::none() : nb::object(nb::int_(v)); }
nb::object or_none(const std::string& s) { return s.empty() ? nb::none() : nb::object(nb::str(s.c_str())); }

void raise_with(PyObject* type, const char* message, const std::vector<std::pair<const char*, nb::object>>& attrs) {
  nb::object e = nb::steal(PyObject_CallFunction(type, "s", message));
  if (!e.is_valid()) return;  // the error of the call stays set
  for (const auto& [k, v] : attrs) nb::setattr(e, k, v);
  PyErr_SetObject(type, e.ptr());
}

void translate(const std::exception_ptr& p, void*) {
  try {
    std::rethrow_exception(p);
  } catch (const LoadError& e) {
    nb::object cols = e.col_begin() == 0 ? nb::none() : nb::object(nb::make_tuple(e.col_begin(), e.col_end()));
    nb::list sugg;
    for (const auto& s : e.suggestions()) sugg.append(nb::str(s.c_str()));
    raise_with(g_load_error, e.what(),
               {{"file", or_none(e.file())}, {"line", or_none(e.line())}, {"columns", cols}, {"field", or_none(e.field())},
                {"expected", or_none(e.expected())}, {"found", or_none(e.found())}, {"suggestions", sugg}});
  } catch (const PlanError& e) {
    raise_with(g_flight_plan_error, e.message.c_str(),
               {{"field", nb::str(e.field.c_str())}, {"file", or_none(e.file)}, {"line", or_none(e.line)},
                {"column", or_none(e.column)}});
  } catch (const FlightPlanError& e) {
    raise_with(g_flight_plan_error, e.what(),
               {{"field", nb::str(e.field().c_str())}, {"file", nb::none()}, {"line", nb::none()}, {"column", nb::none()}});
  } catch (const PredictionError& e) {
    PyErr_SetString(g_prediction_error, e.what());
  }
}

/// A BADA directory opened once; models are loaded from it on demand.
struct DatabaseHandle {
  std::shared_ptr<const Database> db;
  std::shared_ptr<const Globals> globals;
};

const char* engine_name(EngineType e) {
  switch (e) {
    case EngineType::Turboprop: return "turboprop";
    case EngineType::Piston: return "piston";
    case EngineType::Jet: break;
  }
  return "jet";
}

template <std::size_t N>
nb::tuple as_tuple(const std::array<double, N>& a) {
  nb::list l;
  for (double x : a) l.append(nb::float_(x));
  return nb::tuple(l);
}

/// One value per element of a broadcast, from a scalar function of the core.
template <class F>
nb::object elementwise(const Broadcast& b, F&& f) {
  std::vector<double> out(b.n);
  {
    nb::gil_scoped_release release;
    for (std::size_t i = 0; i < b.n; ++i) out[i] = f(i);
  }
  return to_numpy(std::move(out), b.shape);
}

/// The air at element i of (h_m, isa_dev_K) of a broadcast.
Air air_at(const Broadcast& b, std::size_t ih, std::size_t iisa, std::size_t i, AtmosphereModel md) {
  return atmosphere(b.views[ih][i], Environment{b.views[iisa][i], md});
}

}  // namespace

AtmosphereModel parse_model(const std::string& model) {
  if (model == "bada37") return AtmosphereModel::Bada37;
  if (model == "pressure-altitude" || model == "pressure_altitude") return AtmosphereModel::PressureAltitude;
  throw nb::value_error(("unknown atmosphere model '" + model + "': expected 'bada37' (BADA 3.7 section 3.2 as printed) "
                         "or 'pressure-altitude'").c_str());
}

Phase parse_phase(const std::string& phase) {
  if (phase == "climb") return Phase::Climb;
  if (phase == "cruise") return Phase::Cruise;
  if (phase == "descent") return Phase::Descent;
  throw nb::value_error(("unknown phase '" + phase + "': expected 'climb', 'cruise' or 'descent'").c_str());
}

double finite(double x, const char* name) {
  if (!std::isfinite(x)) throw nb::value_error((std::string(name) + " must be finite, got " + num_text(x)).c_str());
  return x;
}

void require_finite(const View& v, std::size_t n, const char* name) {
  for (std::size_t i = 0; i < n; ++i)
    if (!std::isfinite(v[i])) {
      const std::string what = std::isnan(v[i]) ? "NaN" : "infinite";
      throw nb::value_error((std::string(name) + " must be finite: element " + std::to_string(i) + " is " + what).c_str());
    }
}

namespace {

/// A shape as text: "(3,)", "(2,3)".
std::string shape_text(const std::vector<std::size_t>& v) {
  std::string t = "(";
  for (std::size_t i = 0; i < v.size(); ++i) t += std::to_string(v[i]) + (v.size() == 1 || i + 1 < v.size() ? "," : "");
  return t + ")";
}

/// An argument as a float64 array (numpy.asarray; TypeError naming the argument otherwise) and its shape.
std::pair<nb::object, std::vector<std::size_t>> as_float_array(const nb::object& np, const char* name, nb::handle x) {
  nb::object a;
  try {
    a = np.attr("asarray")(x, "dtype"_a = "float64");
  } catch (nb::python_error& e) {
    throw nb::type_error((std::string(name) + ": expected a number or an array of numbers (" + e.what() + ")").c_str());
  }
  std::vector<std::size_t> s;
  for (nb::handle d : nb::tuple(a.attr("shape"))) s.push_back(nb::cast<std::size_t>(d));
  return {a, s};
}

/// The shape the arguments' shapes broadcast to (NumPy rules); ValueError naming two that do not.
std::vector<std::size_t> common_shape(const std::vector<const char*>& names,
                                      const std::vector<std::vector<std::size_t>>& shapes) {
  std::size_t nd = 0;
  for (const auto& s : shapes) nd = std::max(nd, s.size());
  std::vector<std::size_t> shape(nd, 1);
  std::vector<std::size_t> set_by(nd, 0);  // the argument that gave each axis its length
  for (std::size_t k = 0; k < shapes.size(); ++k) {
    const auto& s = shapes[k];
    for (std::size_t j = 0; j < s.size(); ++j) {
      const std::size_t axis = nd - s.size() + j;
      std::size_t& d = shape[axis];
      if (s[j] == 1) continue;
      if (d == 1) {
        d = s[j];
        set_by[axis] = k;
      } else if (d != s[j]) {
        throw nb::value_error((std::string("arguments do not broadcast: ") + names[k] + " has shape " + shape_text(s) +
                               " and " + names[set_by[axis]] + " has shape " + shape_text(shapes[set_by[axis]]))
                                  .c_str());
      }
    }
  }
  return shape;
}

/// The view of an argument `a` of shape `s` in a broadcast of shape `shape`: scalars and 1-D arrays
/// in place, other layouts through one contiguous copy; the array read is appended to `keep`.
View view_of(const nb::object& np, nb::object a, const std::vector<std::size_t>& s,
             const std::vector<std::size_t>& shape, std::vector<nb::object>& keep) {
  std::size_t size = 1;
  for (std::size_t d : s) size *= d;
  View v;
  if (size == 1) {
    v.stride = 0;
  } else if (!(s.size() == 1 && shape.size() == 1) &&
             !(s == shape && nb::cast<bool>(a.attr("flags").attr("c_contiguous")))) {
    a = np.attr("ascontiguousarray")(np.attr("broadcast_to")(a, nb::tuple(nb::cast(shape))));
  }
  const auto t = nb::cast<nb::ndarray<const double, nb::device::cpu>>(a);
  v.p = t.data();
  if (size != 1) v.stride = t.ndim() == 1 ? static_cast<std::ptrdiff_t>(t.stride(0)) : 1;
  keep.push_back(a);
  return v;
}

}  // namespace

Broadcast broadcast(std::initializer_list<std::pair<const char*, nb::handle>> args) {
  nb::object np = numpy();
  std::vector<nb::object> arrays;
  std::vector<std::vector<std::size_t>> shapes;
  std::vector<const char*> names;
  for (const auto& [name, x] : args) {
    auto [a, s] = as_float_array(np, name, x);
    arrays.push_back(a);
    shapes.push_back(s);
    names.push_back(name);
  }
  Broadcast r;
  r.shape = common_shape(names, shapes);
  r.n = 1;
  for (std::size_t d : r.shape) r.n *= d;
  for (std::size_t i = 0; i < arrays.size(); ++i) r.views.push_back(view_of(np, arrays[i], shapes[i], r.shape, r.keep));
  return r;
}

nb::object result_type(const char* name) {
  static nb::object* mod = new nb::object(nb::module_::import_("badatp._results"));
  return mod->attr(name);
}

double utc_time(nb::handle t, const char* name) {
  if (nb::isinstance<nb::float_>(t) || nb::isinstance<nb::int_>(t)) return finite(nb::cast<double>(t), name);
  if (!nb::isinstance<nb::str>(t))
    throw nb::type_error((std::string(name) + ": expected an ISO 8601 UTC time (str) or seconds since 1970 (float)").c_str());
  const std::string s = nb::cast<std::string>(t);
  int y = 0, mo = 0, d = 0, h = 0, mi = 0, n = 0;
  double sec = 0;
  bool ok = std::sscanf(s.c_str(), "%4d-%2d-%2d%n", &y, &mo, &d, &n) == 3 && n == 10;
  std::size_t at = 10;
  if (ok && at < s.size() && (s[at] == 'T' || s[at] == ' ')) {
    int m2 = 0;
    ok = std::sscanf(s.c_str() + at + 1, "%2d:%2d%n", &h, &mi, &m2) == 2 && m2 == 5;
    at += 1 + static_cast<std::size_t>(m2);
    if (ok && at < s.size() && s[at] == ':') {
      char* end = nullptr;
      sec = std::strtod(s.c_str() + at + 1, &end);
      ok = end != s.c_str() + at + 1 && sec >= 0 && sec < 61;
      at = static_cast<std::size_t>(end - s.c_str());
    }
  }
  const std::string zone = ok ? s.substr(at) : "";
  ok = ok && (zone.empty() || zone == "Z" || zone == "+00:00") && mo >= 1 && mo <= 12 && d >= 1 && d <= 31 && h >= 0 &&
       h <= 23 && mi >= 0 && mi <= 59;
  if (!ok)
    throw nb::value_error((std::string(name) + ": expected an ISO 8601 UTC time such as '2026-12-16T06:00Z', got '" + s + "'")
                              .c_str());
  return utc_seconds(y, mo, d, h, mi, sec);
}

// --- The module's parts: one function per class or topic, called by NB_MODULE in this order (the
// order in which the classes are registered). -----------------------------------------------------
namespace {

void bind_exceptions(nb::module_& m) {
  g_load_error = PyErr_NewExceptionWithDoc(
      "badatp.LoadError",
      "A BADA file, a flight plan or a GRIB file that cannot be read, or an unknown aircraft code.\n\n"
      "Attributes: file (str or None), line (int or None, 1-based), columns ((begin, end), 1-based and\n"
      "inclusive, or None), field (str or None), expected, found (str or None), suggestions (the closest\n"
      "known aircraft codes for an unknown code, best first).",
      PyExc_Exception, nullptr);
  g_prediction_error = PyErr_NewExceptionWithDoc(
      "badatp.PredictionError",
      "No complete profile exists (distance too short, cannot take off, fuel exhausted, a headwind that\n"
      "stops the aircraft, the flight leaves its weather field); the message gives the reason.",
      PyExc_RuntimeError, nullptr);
  g_flight_plan_error = PyErr_NewExceptionWithDoc(
      "badatp.FlightPlanError",
      "A flight plan that the aircraft cannot fly (a ValueError). Attributes: field (its JSON pointer, such as\n"
      "'/route/2/alt_ft_max'), file, line, column (where the field is written; None when unknown).",
      PyExc_ValueError, nullptr);
  m.attr("LoadError") = nb::handle(g_load_error);
  m.attr("PredictionError") = nb::handle(g_prediction_error);
  m.attr("FlightPlanError") = nb::handle(g_flight_plan_error);
  nb::register_exception_translator(translate);
}

void bind_aero_config(nb::module_& m) {
  nb::class_<AeroConfig>(m, "AeroConfig", "One aerodynamic configuration line of the OPF (6.4.5), read-only.")
      .def_ro("phase", &AeroConfig::phase, "'CR', 'IC', 'TO', 'AP' or 'LD'")
      .def_ro("name", &AeroConfig::name, "flap setting name, e.g. 'Clean'")
      .def_ro("vstall_kt", &AeroConfig::vstall_kt, "stall speed (V_stall)_i [kt CAS]")
      .def_ro("cd0", &AeroConfig::cd0, "parasitic drag coefficient C_D0,i [-]")
      .def_ro("cd2", &AeroConfig::cd2, "induced drag coefficient C_D2,i [-]")
      .def("__repr__", [](const AeroConfig& a) {
        return "AeroConfig(" + a.phase + " '" + a.name + "', vstall_kt=" + num_text(a.vstall_kt) + ")";
      });
}

/// The OPF's identification, masses and flight envelope.
void bind_opf_envelope(nb::class_<Opf>& c) {
  c.def_ro("actype", &Opf::actype, "model code, e.g. 'A306__'")
      .def_ro("engine_description", &Opf::engine_description, "comment line after the Actype line")
      .def_ro("n_engines", &Opf::n_engines, "number of engines")
      .def_prop_ro("engine", [](const Opf& o) { return engine_name(o.engine); }, "'jet', 'turboprop' or 'piston'")
      .def_prop_ro("wake", [](const Opf& o) { return std::string(1, o.wake); }, "wake category 'H', 'M', 'L' (or 'J')")
      .def_ro("m_ref_t", &Opf::m_ref_t, "reference mass m_ref [t]")
      .def_ro("m_min_t", &Opf::m_min_t, "minimum mass m_min [t]")
      .def_ro("m_max_t", &Opf::m_max_t, "maximum mass m_max [t]")
      .def_ro("m_pyld_t", &Opf::m_pyld_t, "maximum payload m_pyld [t]")
      .def_ro("g_w_ft_per_kg", &Opf::g_w_ft_per_kg, "weight gradient on the maximum altitude G_w [ft/kg]")
      .def_ro("vmo_kt", &Opf::vmo_kt, "maximum operating speed V_MO [kt CAS]")
      .def_ro("mmo", &Opf::mmo, "maximum operating Mach number M_MO [-]")
      .def_ro("h_mo_ft", &Opf::h_mo_ft, "maximum operating altitude h_MO [ft]")
      .def_ro("h_max_ft", &Opf::h_max_ft, "maximum altitude at MTOW and ISA h_max [ft] (0: h_MO)")
      .def_ro("g_t_ft_per_K", &Opf::g_t_ft_per_K, "temperature gradient on the maximum altitude G_t [ft/K]");
}

/// The OPF's aerodynamics.
void bind_opf_aerodynamics(nb::class_<Opf>& c) {
  c.def_ro("n_drag_data_sets", &Opf::n_drag_data_sets, "'ndrst'")
      .def_ro("s_m2", &Opf::s_m2, "reference wing surface area S [m^2]")
      .def_ro("c_lbo", &Opf::c_lbo, "buffet onset lift coefficient C_Lbo(M=0) [-] (jets)")
      .def_ro("k_buffet", &Opf::k_buffet, "buffeting gradient k [-] (jets)")
      .def_ro("cm16", &Opf::cm16, "CM16 [-] (unused by the model)")
      .def_prop_ro("config", [](const Opf& o) { return nb::make_tuple(o.config[0], o.config[1], o.config[2], o.config[3], o.config[4]); },
                   "the five aerodynamic configuration lines, in file order CR, IC, TO, AP, LD (AeroConfig)")
      .def_prop_ro("aero", [](const Opf& o) {
        nb::dict d;
        for (const AeroConfig& c : o.config) d[nb::str(c.phase.c_str())] = nb::cast(c);
        return d;
      }, "the configuration lines by phase: {'CR': AeroConfig, ...}")
      .def_ro("cd0_gear", &Opf::cd0_gear, "C_D0,deltaLDG [-]: parasitic drag of the landing gear")
      .def_ro("cd2_gear", &Opf::cd2_gear, "second number of the gear DOWN line [-] (unused)")
      .def_ro("cd0_spoiler", &Opf::cd0_spoiler, "C_D0 of the spoiler line [-] (unused)")
      .def_ro("cd2_spoiler", &Opf::cd2_spoiler, "C_D2 of the spoiler line [-] (unused)")
      .def_ro("cd0_brakes", &Opf::cd0_brakes, "C_D0 of the brakes line [-] (unused)")
      .def_ro("cd2_brakes", &Opf::cd2_brakes, "C_D2 of the brakes line [-] (unused)");
}

/// The OPF's thrust, fuel and ground lines.
void bind_opf_engine_and_ground(nb::class_<Opf>& c) {
  c.def_prop_ro("ctc", [](const Opf& o) { return as_tuple(o.ctc); },
                "max climb thrust coefficients (C_Tc,1 .. C_Tc,5): [N] or [kt N], [ft], [1/ft^2] or [N] or [kt N], [K], [1/K]")
      .def_ro("ctdes_low", &Opf::ctdes_low, "low altitude descent thrust coefficient C_Tdes,low [-]")
      .def_ro("ctdes_high", &Opf::ctdes_high, "high altitude descent thrust coefficient C_Tdes,high [-]")
      .def_ro("h_des_ft", &Opf::h_des_ft, "transition altitude of the descent thrust h_des [ft]")
      .def_ro("ctdes_app", &Opf::ctdes_app, "approach thrust coefficient C_Tdes,app [-]")
      .def_ro("ctdes_ld", &Opf::ctdes_ld, "landing thrust coefficient C_Tdes,ld [-]")
      .def_ro("v_des_ref_kt", &Opf::v_des_ref_kt, "reference descent speed V_des,ref [kt CAS]")
      .def_ro("m_des_ref", &Opf::m_des_ref, "reference descent Mach number M_des,ref [-]")
      .def_ro("cf1", &Opf::cf1, "thrust specific fuel consumption C_f1 [kg/(min kN)] (jet), [kg/(min kN kt)] (turboprop), [kg/min] (piston)")
      .def_ro("cf2", &Opf::cf2, "thrust specific fuel consumption C_f2 [kt]")
      .def_ro("cf3", &Opf::cf3, "descent fuel flow C_f3 [kg/min]")
      .def_ro("cf4", &Opf::cf4, "descent fuel flow C_f4 [ft]")
      .def_ro("cfcr", &Opf::cfcr, "cruise fuel flow correction C_fcr [-]")
      .def_ro("tol_m", &Opf::tol_m, "take-off length [m]")
      .def_ro("ldl_m", &Opf::ldl_m, "landing length [m]")
      .def_ro("span_m", &Opf::span_m, "wingspan [m]")
      .def_ro("length_m", &Opf::length_m, "length [m]")
      .def_ro("creation_date", &Opf::creation_date, "creation date as printed")
      .def_ro("modification_date", &Opf::modification_date, "modification date as printed")
      .def("__repr__", [](const Opf& o) { return "OPF(" + o.actype + ", " + engine_name(o.engine) + ")"; });
}

void bind_opf(nb::module_& m) {
  auto c = nb::class_<Opf>(m, "OPF",
                           "The Operations Performance File of a model (BADA 3.7 section 6.4) in the file's units (t, kt, "
                           "ft, m^2), read-only.");
  bind_opf_envelope(c);
  bind_opf_aerodynamics(c);
  bind_opf_engine_and_ground(c);
}

void bind_apf(nb::module_& m) {
  nb::class_<ApfSpeeds>(m, "ApfSpeeds", "One mass class line of the APF (6.5.2): CAS [kt], Mach [-]; read-only.")
      .def_ro("version", &ApfSpeeds::version, "version field, e.g. '100'")
      .def_ro("engine", &ApfSpeeds::engine, "engine field (may be blank)")
      .def_ro("mass_class", &ApfSpeeds::mass_class, "'LO', 'AV' or 'HI'")
      .def_ro("v_cl1_kt", &ApfSpeeds::v_cl1_kt, "climb CAS below 10,000 ft [kt]")
      .def_ro("v_cl2_kt", &ApfSpeeds::v_cl2_kt, "climb CAS from 10,000 ft to the crossover [kt]")
      .def_ro("m_cl", &ApfSpeeds::m_cl, "climb Mach [-]")
      .def_ro("v_cr1_kt", &ApfSpeeds::v_cr1_kt, "cruise CAS V1 [kt]")
      .def_ro("v_cr2_kt", &ApfSpeeds::v_cr2_kt, "cruise CAS V2 [kt]")
      .def_ro("m_cr", &ApfSpeeds::m_cr, "cruise Mach [-]")
      .def_ro("m_des", &ApfSpeeds::m_des, "descent Mach [-]")
      .def_ro("v_des2_kt", &ApfSpeeds::v_des2_kt, "descent CAS V2 [kt]")
      .def_ro("v_des1_kt", &ApfSpeeds::v_des1_kt, "descent CAS V1 [kt]")
      .def_ro("model", &ApfSpeeds::model, "OPF stem referenced")
      .def("__repr__", [](const ApfSpeeds& s) { return "ApfSpeeds(" + s.mass_class + ")"; });

  nb::class_<ApfCompany>(m, "ApfCompany", "A company block of the APF (6.5.2), read-only.")
      .def_ro("code3", &ApfCompany::code3, "three-letter company code")
      .def_ro("code2", &ApfCompany::code2, "two-letter company code")
      .def_ro("name", &ApfCompany::name, "company name")
      .def_prop_ro("speeds", [](const ApfCompany& c) { return nb::make_tuple(c.speeds[0], c.speeds[1], c.speeds[2]); },
                   "(LO, AV, HI) ApfSpeeds");

  nb::class_<Apf>(m, "APF", "The Airline Procedures File of a model (BADA 3.7 section 6.5), read-only.")
      .def_ro("company", &Apf::company, "company name of the first company block")
      .def_ro("mass_range_comment", &Apf::mass_range_comment, "the 'LO= ... / AV= ... / HI= ...' comment line")
      .def_prop_ro("speeds", [](const Apf& a) { return nb::make_tuple(a.speeds[0], a.speeds[1], a.speeds[2]); },
                   "(LO, AV, HI) ApfSpeeds of the first company block")
      .def_prop_ro("nominal", [](const Apf& a) { return a.nominal(); }, "the AV line: the speeds the model flies")
      .def_ro("other_companies", &Apf::other_companies, "further company blocks (ApfCompany)")
      .def_ro("creation_date", &Apf::creation_date, "creation date as printed")
      .def_ro("modification_date", &Apf::modification_date, "modification date as printed")
      .def("__repr__", [](const Apf& a) { return "APF(" + a.company + ")"; });
}

void bind_globals(nb::module_& m) {
  nb::class_<Globals>(m, "Globals",
                      "The global aircraft parameters of BADA.GPF (section 5) in the file's units (ft/s^2, deg, ft, kt), "
                      "read-only.")
      .def_ro("a_l_max_civ_fps2", &Globals::a_l_max_civ_fps2, "maximum longitudinal acceleration [ft/s^2] (5.2)")
      .def_ro("a_n_max_civ_fps2", &Globals::a_n_max_civ_fps2, "maximum normal acceleration [ft/s^2] (5.2)")
      .def_ro("phi_nom_civ_to_ld_deg", &Globals::phi_nom_civ_to_ld_deg, "nominal bank, civil, take-off and landing [deg]")
      .def_ro("phi_nom_civ_others_deg", &Globals::phi_nom_civ_others_deg, "nominal bank, civil, other phases [deg]")
      .def_ro("phi_nom_mil_deg", &Globals::phi_nom_mil_deg, "nominal bank, military [deg]")
      .def_ro("phi_max_civ_to_ld_deg", &Globals::phi_max_civ_to_ld_deg, "maximum bank, civil, take-off and landing [deg]")
      .def_ro("phi_max_civ_hold_deg", &Globals::phi_max_civ_hold_deg, "maximum bank, civil, holding [deg]")
      .def_ro("phi_max_civ_others_deg", &Globals::phi_max_civ_others_deg, "maximum bank, civil, other phases [deg]")
      .def_ro("phi_max_mil_deg", &Globals::phi_max_mil_deg, "maximum bank, military [deg]")
      .def_ro("c_des_exp", &Globals::c_des_exp, "expedited descent drag factor C_des,exp [-] (5.4)")
      .def_ro("c_th_to", &Globals::c_th_to, "take-off thrust coefficient C_th,to [-] (unused since BADA 3.0)")
      .def_ro("c_tcr", &Globals::c_tcr, "maximum cruise thrust coefficient C_Tcr [-] (5.5)")
      .def_ro("h_max_to_ft", &Globals::h_max_to_ft, "H_max,TO [ft] (5.6)")
      .def_ro("h_max_ic_ft", &Globals::h_max_ic_ft, "H_max,IC [ft]")
      .def_ro("h_max_ap_ft", &Globals::h_max_ap_ft, "H_max,AP [ft]")
      .def_ro("h_max_ld_ft", &Globals::h_max_ld_ft, "H_max,LD [ft]")
      .def_ro("c_vmin_to", &Globals::c_vmin_to, "minimum speed coefficient in take-off C_Vmin,TO [-] (5.7)")
      .def_ro("c_vmin", &Globals::c_vmin, "minimum speed coefficient C_Vmin [-]")
      .def_prop_ro("v_dcl_kt", [](const Globals& g) { return as_tuple(g.v_dcl_kt); }, "climb speed increments V_dCL,1..8 [kt CAS] (5.8)")
      .def_prop_ro("v_ddes_kt", [](const Globals& g) { return as_tuple(g.v_ddes_kt); }, "descent speed increments V_dDES,1..7 [kt CAS]")
      .def_ro("v_hold1_kt", &Globals::v_hold1_kt, "holding speed below FL140 [kt CAS] (5.9)")
      .def_ro("v_hold2_kt", &Globals::v_hold2_kt, "holding speed FL140-FL200 [kt CAS]")
      .def_ro("v_hold3_kt", &Globals::v_hold3_kt, "holding speed FL200-FL340 [kt CAS]")
      .def_ro("m_hold4", &Globals::m_hold4, "holding Mach above FL340 [-]")
      .def_ro("v_backtrack_kt", &Globals::v_backtrack_kt, "runway backtrack speed [kt] (5.10)")
      .def_ro("v_taxi_kt", &Globals::v_taxi_kt, "taxi speed [kt]")
      .def_ro("v_apron_kt", &Globals::v_apron_kt, "apron speed [kt]")
      .def_ro("v_gate_kt", &Globals::v_gate_kt, "gate speed [kt]")
      .def_ro("c_red_turbo", &Globals::c_red_turbo, "reduced climb power coefficient, turboprops [-] (5.11)")
      .def_ro("c_red_piston", &Globals::c_red_piston, "reduced climb power coefficient, pistons [-]")
      .def_ro("c_red_jet", &Globals::c_red_jet, "reduced climb power coefficient, jets [-]")
      .def("__repr__", [](const Globals&) { return std::string("Globals(BADA.GPF)"); });
}

nb::class_<AircraftHandle> bind_aircraft(nb::module_& m) {
  auto aircraft = nb::class_<AircraftHandle>(
      m, "Aircraft",
      "An aircraft model (OPF and APF) with the global parameters of its database; made by Database.load().\n"
      "Its methods evaluate the C++ core: point_performance(), ptf(), ptd(), predict().");
  aircraft.def_ro("code", &AircraftHandle::code, "the code as given to Database.load()")
      .def_ro("stem", &AircraftHandle::stem, "the model's file stem, e.g. 'A306__'")
      .def_ro("resolved_by", &AircraftHandle::resolved_by, "how the code was resolved, e.g. 'ICAO designator in SYNONYM.NEW'")
      .def_ro("via", &AircraftHandle::via, "synonym file and line, e.g. 'SYNONYM.NEW:23' ('' for a file stem)")
      .def_ro("warnings", &AircraftHandle::warnings, "non-fatal findings of the OPF and APF readers and checks")
      .def_prop_ro("opf", [](const AircraftHandle& a) -> const Opf& { return a.model->opf; }, nb::rv_policy::reference_internal,
                   "the OPF values (OPF, file units)")
      .def_prop_ro("apf", [](const AircraftHandle& a) -> const Apf& { return a.model->apf; }, nb::rv_policy::reference_internal,
                   "the APF values (APF)")
      .def_prop_ro("globals", [](const AircraftHandle& a) -> const Globals& { return *a.globals; },
                   nb::rv_policy::reference_internal, "the global parameters of the database (Globals)")
      .def_prop_ro("engine", [](const AircraftHandle& a) { return engine_name(a.model->opf.engine); },
                   "'jet', 'turboprop' or 'piston'")
      .def("__repr__", [](const AircraftHandle& a) {
        return "Aircraft(" + a.stem + ", " + engine_name(a.model->opf.engine) + ", m_ref " + num_text(a.model->opf.m_ref_t) + " t)";
      });
  return aircraft;
}

/// Database(path): the directory opened (None: the package's data, badatp.DATA_DIR).
void open_database(DatabaseHandle* self, nb::handle path) {
  std::filesystem::path dir;
  if (path.is_none()) dir = nb::cast<std::filesystem::path>(nb::module_::import_("badatp").attr("DATA_DIR"));
  else dir = nb::cast<std::filesystem::path>(path);
  new (self) DatabaseHandle{};
  auto db = std::make_shared<const Database>(Database::open(dir));
  self->globals = std::make_shared<const Globals>(db->globals());
  self->db = std::move(db);
}

/// Database.load(code): the model with the database's globals.
AircraftHandle load_aircraft(const DatabaseHandle& d, const std::string& code) {
  LoadedModel lm = d.db->load_checked(code);
  AircraftHandle a;
  a.model = std::make_shared<const AircraftModel>(std::move(lm.model));
  a.globals = d.globals;
  a.code = code;
  a.stem = lm.resolution.stem;
  a.resolved_by = to_string(lm.resolution.how);
  a.via = lm.resolution.via;
  for (const auto& w : lm.warnings) a.warnings.push_back(w.to_string());
  return a;
}

void bind_database(nb::module_& m) {
  nb::class_<DatabaseHandle>(m, "Database",
                             "A BADA 3 release directory: BADA.GPF, the synonym files and the OPF/APF files of its models.")
      .def("__init__", [](DatabaseHandle* self, nb::handle path) { open_database(self, path); }, "path"_a = nb::none(),
           nb::sig("def __init__(self, path: str | os.PathLike[str] | None = None) -> None"),
           "Open a BADA 3 directory (None: the manual's A306 example carried by the package, badatp.DATA_DIR).\n\n"
           "Raises LoadError when the directory cannot be read, has no BADA.GPF, or a synonym file is malformed.")
      .def_prop_ro("path", [](const DatabaseHandle& d) { return d.db->dir().string(); }, "the directory")
      .def("codes", [](const DatabaseHandle& d) { return d.db->known_codes(); },
           "Every code the database knows (file stems, ICAO designators of the synonym files, old codes), "
           "upper-case, sorted.")
      .def("models", [](const DatabaseHandle& d) {
        std::vector<std::string> s;
        for (const auto& f : d.db->models()) s.push_back(f.stem);
        return s;
      }, "The file stems of the models with an OPF, sorted.")
      .def("load", &load_aircraft, "code"_a,
           "Load a model: an ICAO designator (through the synonym files), a file stem ('A306__') or an old code,\n"
           "case-insensitive. Raises LoadError for an unknown code (its suggestions are the closest known codes)\n"
           "or a malformed file (file, line, columns and field named).")
      .def_prop_ro("globals", [](const DatabaseHandle& d) -> const Globals& { return *d.globals; },
                   nb::rv_policy::reference_internal, "the global parameters of BADA.GPF (Globals)")
      .def_prop_ro("globals_notes", [](const DatabaseHandle& d) { return d.db->globals_notes(); },
                   "notes of the GPF mapping (parameters missing from the file, unknown names)")
      .def("__contains__", [](const DatabaseHandle& d, const std::string& code) {
        try {
          (void)d.db->resolve(code);
          return true;
        } catch (const LoadError&) {
          return false;
        }
      })
      .def("__repr__", [](const DatabaseHandle& d) {
        return "Database('" + d.db->dir().string() + "', " + std::to_string(d.db->models().size()) + " models)";
      });
}

void bind_weather(nb::module_& m) {
  nb::class_<WeatherHandle>(m, "Weather",
                            "A GRIB weather field (u, v, t on pressure levels) read by read_weather(); give it to "
                            "Aircraft.predict(weather=...) or Fleet.add(weather=...).")
      .def_prop_ro("files", [](const WeatherHandle& w) { return w.weather->files; }, "the files read")
      .def_prop_ro("notes", [](const WeatherHandle& w) { return w.weather->notes; }, "what was left out and why")
      .def_prop_ro("times_s", [](const WeatherHandle& w) { return w.weather->field.times_s(); },
                   "the field's times [s since 1970-01-01T00:00Z], increasing")
      .def_prop_ro("times", [](const WeatherHandle& w) {
        std::vector<std::string> t;
        for (double s : w.weather->field.times_s()) t.push_back(iso8601_utc(s));
        return t;
      }, "the field's times as ISO 8601 UTC text")
      .def_prop_ro("levels_Pa", [](const WeatherHandle& w) { return w.weather->field.levels_Pa(); },
                   "the pressure levels [Pa], decreasing")
      .def_prop_ro("extent", [](const WeatherHandle& w) { return w.weather->field.extent(); }, "the field's extent as text")
      .def_prop_ro("messages_used", [](const WeatherHandle& w) { return w.weather->messages_used; }, "u, v and t messages used")
      .def_prop_ro("messages_skipped", [](const WeatherHandle& w) { return w.weather->messages_skipped; }, "messages not used")
      .def("__repr__", [](const WeatherHandle& w) { return "Weather(" + w.weather->field.extent() + ")"; });
  m.def(
      "read_weather",
      [](nb::handle files) {
        std::vector<std::filesystem::path> paths;
        if (nb::isinstance<nb::str>(files) || nb::hasattr(files, "__fspath__")) paths.push_back(nb::cast<std::filesystem::path>(files));
        else
          for (nb::handle f : files) paths.push_back(nb::cast<std::filesystem::path>(f));
        nb::gil_scoped_release release;
        return WeatherHandle{std::make_shared<const LoadedWeather>(read_grib_weather(paths))};
      },
      "files"_a, nb::sig("def read_weather(files: str | os.PathLike[str] | Sequence[str | os.PathLike[str]]) -> Weather"),
      "Read u, v and t on pressure levels from GRIB2/GRIB1 files (ecCodes) into one weather field.\n"
      "Raises LoadError naming the file and message for an unreadable or unsupported file.");
}

void bind_atmosphere(nb::module_& m) {
  m.def(
      "atmosphere",
      [](nb::handle h, nb::handle isa, const std::string& model) {
        const AtmosphereModel md = parse_model(model);
        const Broadcast b = broadcast({{"h_m", h}, {"isa_dev_K", isa}});
        require_finite(b.views[1], b.n, "isa_dev_K");
        std::vector<double> T(b.n), p(b.n), rho(b.n), a(b.n);
        {
          nb::gil_scoped_release release;
          for (std::size_t i = 0; i < b.n; ++i) {
            const Air x = air_at(b, 0, 1, i, md);
            T[i] = x.T, p[i] = x.p, rho[i] = x.rho, a[i] = x.a;
          }
        }
        return result_type("Air")(to_numpy(std::move(T), b.shape), to_numpy(std::move(p), b.shape),
                                  to_numpy(std::move(rho), b.shape), to_numpy(std::move(a), b.shape));
      },
      "h_m"_a, "isa_dev_K"_a = 0.0, "model"_a = "bada37",
      nb::sig("def atmosphere(h_m: ArrayLike, isa_dev_K: ArrayLike = 0.0, model: str = 'bada37') -> Air"),
      "The air at altitude h_m [m] with temperature deviation isa_dev_K [K] (BADA 3.7 section 3.2).\n\n"
      "model: 'bada37' (the manual as printed: the pressure profile moves with the temperature deviation) or\n"
      "'pressure-altitude' (h_m is pressure altitude; T = T_ISA(h) + isa_dev_K). Arguments broadcast (NumPy\n"
      "rules); NaN altitudes give NaN. Returns Air(T_K [K], p_Pa [Pa], rho_kgm3 [kg/m^3], a_mps [m/s]).");
}

/// f(x, air) element by element over the broadcast of (x, h_m, isa_dev_K), the argument x named
/// x_name: the airspeed conversions.
template <class F>
nb::object at_altitude(const char* x_name, nb::handle x, nb::handle h, nb::handle isa, const std::string& model, F f) {
  const AtmosphereModel md = parse_model(model);
  const Broadcast b = broadcast({{x_name, x}, {"h_m", h}, {"isa_dev_K", isa}});
  require_finite(b.views[2], b.n, "isa_dev_K");
  return elementwise(b, [&](std::size_t i) { return f(b.views[0][i], air_at(b, 1, 2, i, md)); });
}

void bind_airspeeds(nb::module_& m) {
  m.def(
      "cas_to_tas",
      [](nb::handle v, nb::handle h, nb::handle isa, const std::string& model) {
        return at_altitude("vcas_mps", v, h, isa, model, [](double x, const Air& air) { return cas_to_tas(x, air); });
      },
      "vcas_mps"_a, "h_m"_a, "isa_dev_K"_a = 0.0, "model"_a = "bada37",
      nb::sig("def cas_to_tas(vcas_mps: ArrayLike, h_m: ArrayLike, isa_dev_K: ArrayLike = 0.0, model: str = 'bada37') -> NDArray[numpy.float64]"),
      "True airspeed [m/s] from calibrated airspeed vcas_mps [m/s] at altitude h_m [m] (eq. 3.2-12).");
  m.def(
      "tas_to_cas",
      [](nb::handle v, nb::handle h, nb::handle isa, const std::string& model) {
        return at_altitude("vtas_mps", v, h, isa, model, [](double x, const Air& air) { return tas_to_cas(x, air); });
      },
      "vtas_mps"_a, "h_m"_a, "isa_dev_K"_a = 0.0, "model"_a = "bada37",
      nb::sig("def tas_to_cas(vtas_mps: ArrayLike, h_m: ArrayLike, isa_dev_K: ArrayLike = 0.0, model: str = 'bada37') -> NDArray[numpy.float64]"),
      "Calibrated airspeed [m/s] from true airspeed vtas_mps [m/s] at altitude h_m [m] (eq. 3.2-13).");
  m.def(
      "mach_to_tas",
      [](nb::handle mach, nb::handle h, nb::handle isa, const std::string& model) {
        return at_altitude("mach", mach, h, isa, model, [](double x, const Air& air) { return mach_to_tas(x, air); });
      },
      "mach"_a, "h_m"_a, "isa_dev_K"_a = 0.0, "model"_a = "bada37",
      nb::sig("def mach_to_tas(mach: ArrayLike, h_m: ArrayLike, isa_dev_K: ArrayLike = 0.0, model: str = 'bada37') -> NDArray[numpy.float64]"),
      "True airspeed [m/s] from Mach number [-] at altitude h_m [m] (eq. 3.2-17).");
  m.def(
      "tas_to_mach",
      [](nb::handle v, nb::handle h, nb::handle isa, const std::string& model) {
        return at_altitude("vtas_mps", v, h, isa, model, [](double x, const Air& air) { return tas_to_mach(x, air); });
      },
      "vtas_mps"_a, "h_m"_a, "isa_dev_K"_a = 0.0, "model"_a = "bada37",
      nb::sig("def tas_to_mach(vtas_mps: ArrayLike, h_m: ArrayLike, isa_dev_K: ArrayLike = 0.0, model: str = 'bada37') -> NDArray[numpy.float64]"),
      "Mach number [-] from true airspeed vtas_mps [m/s] at altitude h_m [m].");
  m.def(
      "crossover_altitude",
      [](nb::handle v, nb::handle mach, nb::handle isa, const std::string& model) {
        const AtmosphereModel md = parse_model(model);
        const Broadcast b = broadcast({{"vcas_mps", v}, {"mach", mach}, {"isa_dev_K", isa}});
        require_finite(b.views[2], b.n, "isa_dev_K");
        return elementwise(b, [&](std::size_t i) {
          return crossover_altitude_m(b.views[0][i], b.views[1][i], Environment{b.views[2][i], md});
        });
      },
      "vcas_mps"_a, "mach"_a, "isa_dev_K"_a = 0.0, "model"_a = "bada37",
      nb::sig("def crossover_altitude(vcas_mps: ArrayLike, mach: ArrayLike, isa_dev_K: ArrayLike = 0.0, model: str = 'bada37') -> NDArray[numpy.float64]"),
      "Crossover (CAS/Mach transition) altitude [m] of calibrated airspeed vcas_mps [m/s] (> 0) and Mach [-] (> 0)\n"
      "(section 3.2 (g)).");
}

}  // namespace

}  // namespace badatp::py

using namespace badatp;
using namespace badatp::py;

NB_MODULE(_badatp, m) {
  m.doc() = "badatp's C++ core (BADA 3.7 models, tables, trajectories, fleets); use the package badatp.";
  m.attr("__version__") = version_string;
  bind_exceptions(m);
  bind_aero_config(m);
  bind_opf(m);
  bind_apf(m);
  bind_globals(m);
  auto aircraft = bind_aircraft(m);
  bind_database(m);
  bind_weather(m);
  bind_atmosphere(m);
  bind_airspeeds(m);
  bind_performance(m, aircraft);
  bind_predict(m, aircraft);
  bind_fleet(m);
  bind_bluesky(m);
  bind_ensemble(m);
  bind_real_flights(m, aircraft);
}
