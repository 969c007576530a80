// badatp._badatp: whole-flight predictions over a distance (badatp/flight/trajectory.hpp) or on a flight
// plan's route (badatp/lateral/route_prediction.hpp), in still air, a wind or a GRIB weather field.
#include <nanobind/stl/filesystem.h>
#include <nanobind/stl/string.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "badatp/loader/flight_plan_reader.hpp"
#include "badatp/loader/weather_grib.hpp"
#include "badatp/lateral/route_prediction.hpp"
#include "badatp/flight/trajectory.hpp"
#include "flight_setup.hpp"

namespace badatp::py {

namespace {

using nb::literals::operator""_a;

std::optional<double> opt_double(nb::handle h, const char* name) {
  if (!h.is_valid() || h.is_none()) return std::nullopt;
  double x;
  if (!nb::try_cast<double>(h, x)) throw nb::type_error((std::string(name) + ": expected a number or None").c_str());
  return finite(x, name);
}

bool path_like(nb::handle h) { return nb::isinstance<nb::str>(h) || nb::hasattr(h, "__fspath__"); }

bool given(nb::handle h) { return h.is_valid() && !h.is_none(); }

double item(nb::handle d, const char* key) {
  double x;
  if (!nb::try_cast<double>(d[key], x)) throw nb::type_error((std::string("wind['") + key + "']: expected a number").c_str());
  return finite(x, (std::string("wind['") + key + "']").c_str());
}

std::vector<double> numbers(nb::handle seq) {
  std::vector<double> v;
  nb::object a = nb::module_::import_("numpy").attr("asarray")(seq, "dtype"_a = "float64").attr("ravel")();
  for (nb::handle x : a) v.push_back(nb::cast<double>(x));
  return v;
}

/// A time series of a sample member over one or more predictions (concatenated), one NumPy array.
template <class T, class F>
nb::object column(const std::vector<const std::vector<Sample>*>& parts, std::size_t n, F&& f) {
  std::vector<T> v;
  v.reserve(n);
  for (const std::vector<Sample>* s : parts)
    for (const Sample& x : *s) v.push_back(static_cast<T>(f(x)));
  return to_numpy(std::move(v), {n});
}

nb::dict totals(const PhaseTotals& t) {
  nb::dict d;
  d["time_s"] = t.time_s;
  d["distance_m"] = t.distance_m;
  d["fuel_kg"] = t.fuel_kg;
  return d;
}

}  // namespace

nb::dict sample_columns(const std::vector<const std::vector<Sample>*>& parts, bool route) {
  std::size_t n = 0;
  for (const std::vector<Sample>* s : parts) n += s->size();
  nb::dict c;
#define BADATP_COLUMN(name) c[#name] = column<double>(parts, n, [](const Sample& x) { return x.name; })
  BADATP_COLUMN(t_s);
  BADATP_COLUMN(dist_m);
  BADATP_COLUMN(h_m);
  BADATP_COLUMN(vcas);
  BADATP_COLUMN(vtas);
  BADATP_COLUMN(mach);
  BADATP_COLUMN(ground_speed);
  BADATP_COLUMN(rocd_mps);
  BADATP_COLUMN(gamma_rad);
  BADATP_COLUMN(mass_kg);
  BADATP_COLUMN(fuel_flow_kgps);
  BADATP_COLUMN(fuel_kg);
  BADATP_COLUMN(thrust_N);
  BADATP_COLUMN(drag_N);
  BADATP_COLUMN(esf);
  BADATP_COLUMN(isa_dev_K);
  if (route) {
    BADATP_COLUMN(lat_deg);
    BADATP_COLUMN(lon_deg);
    BADATP_COLUMN(track_deg);
    BADATP_COLUMN(heading_deg);
    BADATP_COLUMN(bank_deg);
    BADATP_COLUMN(wind_east_mps);
    BADATP_COLUMN(wind_north_mps);
    c["next_wpt"] = column<std::int32_t>(parts, n, [](const Sample& x) { return x.next_wpt; });
  }
#undef BADATP_COLUMN
  c["phase"] = column<std::int32_t>(parts, n, [](const Sample& x) { return static_cast<int>(x.phase); });
  c["config"] = column<std::int32_t>(parts, n, [](const Sample& x) { return static_cast<int>(x.config); });
  c["flags"] = column<std::uint32_t>(parts, n, [](const Sample& x) { return x.flags; });
  return c;
}

/// The samples and totals of a prediction as plain Python data (badatp._results.Prediction wraps it).
nb::dict prediction_dict(const Prediction& p, bool route) {
  const nb::dict c = sample_columns({&p.samples}, route);
  nb::dict d;
  d["samples"] = c;
  d["toc_t_s"] = p.toc_t_s;
  d["toc_dist_m"] = p.toc_dist_m;
  d["tod_t_s"] = p.tod_t_s;
  d["tod_dist_m"] = p.tod_dist_m;
  d["cruise_h_m"] = p.cruise_h_m;
  d["ceiling_limited"] = p.ceiling_limited;
  d["level_lowered"] = p.level_lowered;
  d["requested_cruise_h_m"] = p.requested_cruise_h_m;
  d["note"] = p.note;
  d["climb"] = totals(p.climb);
  d["cruise"] = totals(p.cruise);
  d["descent"] = totals(p.descent);
  d["landing_error_m"] = p.landing_error_m;
  d["on_route"] = route;
  d["route_distance_m"] = p.route_distance_m;
  d["route_builds"] = p.route_builds;
  d["route_radius_change"] = p.route_radius_change;
  d["route_unsettled"] = p.route_unsettled;
  nb::list wpts, holds, misses;
  for (const auto& w : p.waypoints) {
    nb::dict x;
    x["name"] = w.name;
    x["index"] = w.index;
    x["t_s"] = w.t_s;
    x["dist_m"] = w.dist_m;
    x["h_m"] = w.h_m;
    x["vcas"] = w.vcas;
    x["vtas"] = w.vtas;
    x["fuel_kg"] = w.fuel_kg;
    x["lat_deg"] = w.lat_deg;
    x["lon_deg"] = w.lon_deg;
    wpts.append(x);
  }
  for (const auto& h : p.holdings) {
    nb::dict x;
    x["name"] = h.name;
    x["laps"] = h.laps;
    x["time_s"] = h.time_s;
    x["fuel_kg"] = h.fuel_kg;
    x["distance_m"] = h.distance_m;
    holds.append(x);
  }
  for (const auto& m : p.misses) {
    nb::dict x;
    x["name"] = m.name;
    x["index"] = m.index;
    x["what"] = m.what;
    x["by"] = m.by;
    x["why"] = m.why;
    misses.append(x);
  }
  d["waypoints"] = wpts;
  d["holdings"] = holds;
  d["misses"] = misses;
  return d;
}

namespace {

/// The flight plan argument: a path to a JSON file or a dict of its layout.
void read_plan(nb::handle h, PyFlight& s) {
  if (path_like(h)) {
    s.plan = read_flight_plan(nb::cast<std::filesystem::path>(h));
    s.plan_from_file = true;
  } else if (nb::isinstance<nb::dict>(h)) {
    const std::string text = nb::cast<std::string>(nb::module_::import_("json").attr("dumps")(h));
    s.plan = parse_flight_plan(text, "<flight_plan dict>");
  } else {
    throw nb::type_error("flight_plan: expected a path to a JSON flight plan or a dict of its layout");
  }
}

/// The wind argument: {'from_deg', 'speed_mps'} on a plan; a tailwind [m/s] or a table by altitude
/// without one (a wind from a direction there is the core's error).
void read_wind(nb::handle w, bool on_plan, FlightRequest& r) {
  const bool vector = nb::isinstance<nb::dict>(w) && nb::borrow<nb::dict>(w).contains("from_deg");
  if (vector || on_plan) {
    if (!vector) throw nb::value_error("wind: on a flight plan give {'from_deg': direction [deg true], 'speed_mps': speed [m/s]}");
    r.wind = UniformWind{item(w, "from_deg"), item(w, "speed_mps")};
    return;
  }
  double tail;
  if (nb::try_cast<double>(w, tail)) {
    r.tailwind = WindProfile::constant(finite(tail, "wind"));
  } else if (nb::isinstance<nb::dict>(w)) {
    nb::dict d = nb::borrow<nb::dict>(w);
    if (!d.contains("h_m") || !d.contains("tailwind_mps"))
      throw nb::value_error("wind: expected {'h_m': altitudes [m], 'tailwind_mps': tailwinds [m/s]}");
    r.tailwind.h_m = numbers(d["h_m"]);
    r.tailwind.tailwind_mps = numbers(d["tailwind_mps"]);
  } else {
    throw nb::type_error("wind: expected a tailwind [m/s], {'h_m': [...], 'tailwind_mps': [...]} or, on a flight plan, "
                         "{'from_deg': ..., 'speed_mps': ...}");
  }
}

/// The weather argument (GRIB file(s) or a Weather) and the take-off time on its clock.
void read_weather(const FlightArgs& a, PyFlight& s, FlightRequest& r) {
  const bool has_weather = given(a.weather);
  if (!has_weather) {
    if (given(a.weather_time)) throw nb::value_error("weather_time: given without a weather field");
    return;
  }
  // (the core's check of a weather field without a plan, made before a GRIB file is read)
  if (!r.plan) throw nb::value_error("weather: a weather field needs a flight plan (it is read at the flight's position)");
  WeatherHandle w;
  if (nb::try_cast<WeatherHandle>(a.weather, w)) {
    s.weather = w.weather;
  } else {
    std::vector<std::filesystem::path> files;
    if (path_like(a.weather)) files.push_back(nb::cast<std::filesystem::path>(a.weather));
    else
      for (nb::handle f : a.weather) files.push_back(nb::cast<std::filesystem::path>(f));
    nb::gil_scoped_release release;
    s.weather = std::make_shared<const LoadedWeather>(read_grib_weather(files));
  }
  r.weather = &s.weather->field;
  r.departure_time_s = given(a.weather_time) ? utc_time(a.weather_time, "weather_time") : s.weather->field.times_s().front();
}

}  // namespace

/// APF speed overrides of the phases: {'climb'|'cruise'|'descent': {'v1_kt', 'v2_kt', 'mach'}}.
void read_speeds(nb::handle h, FlightRequest& r) {
  if (!nb::isinstance<nb::dict>(h)) throw nb::type_error("speeds: expected {'climb'|'cruise'|'descent': {'v1_kt', 'v2_kt', 'mach'}}");
  for (auto [key, value] : nb::borrow<nb::dict>(h)) {
    const std::string phase = nb::cast<std::string>(key);
    SpeedOverride* o = phase == "climb" ? &r.climb_speeds : phase == "cruise" ? &r.cruise_speeds
                       : phase == "descent" ? &r.descent_speeds : nullptr;
    if (!o || !nb::isinstance<nb::dict>(value))
      throw nb::value_error(("speeds: expected the phases 'climb', 'cruise', 'descent' with a dict each, got '" + phase + "'").c_str());
    for (auto [k, v] : nb::borrow<nb::dict>(value)) {
      const std::string name = nb::cast<std::string>(k);
      double* field = name == "v1_kt" ? &o->v1_kt : name == "v2_kt" ? &o->v2_kt : name == "mach" ? &o->mach : nullptr;
      if (!field) throw nb::value_error(("speeds['" + phase + "']: expected 'v1_kt', 'v2_kt' or 'mach', got '" + name + "'").c_str());
      if (v.is_none()) continue;
      const double x = finite(nb::cast<double>(v), ("speeds['" + phase + "']['" + name + "']").c_str());
      if (!(x > 0)) throw nb::value_error(("speeds['" + phase + "']['" + name + "'] must be positive, got " + num_text(x)).c_str());
      *field = x;
    }
  }
}

PyFlight flight_request(const FlightArgs& a) {
  PyFlight s;
  FlightRequest& r = s.request;
  r.reduced_power = a.reduced_power;
  r.expedited_descent = a.expedited_descent;
  r.short_distance = a.short_distance;
  if (given(a.model)) r.model = parse_model(nb::cast<std::string>(a.model));
  r.cruise_fl = opt_double(a.cruise_fl, "cruise_fl").value_or(NAN);
  r.distance_nm = opt_double(a.distance_nm, "distance_nm").value_or(NAN);
  r.mass_kg = opt_double(a.mass_kg, "mass_kg").value_or(NAN);
  r.isa_dev_K = opt_double(a.isa_dev_K, "isa_dev_K").value_or(NAN);
  if (given(a.flight_plan)) {
    read_plan(a.flight_plan, s);
    r.plan = &s.plan->plan;
  }
  if (given(a.wind)) read_wind(a.wind, r.plan != nullptr, r);
  if (given(a.speeds)) read_speeds(a.speeds, r);
  read_weather(a, s, r);
  r.plan = nullptr;  // (request_of() points them into the result, which may move)
  r.weather = nullptr;
  return s;
}

PyFlight flight_setup(const AircraftModel& ac, const FlightArgs& a) {
  PyFlight s = flight_request(a);
  try {
    s.core = setup_flight(ac, s.request_of());
  } catch (const FlightSetupError& e) {
    throw nb::value_error(e.what());
  }
  return s;
}

void bind_predict(nb::module_&, nb::class_<AircraftHandle>& aircraft) {
  aircraft.def(
      "predict",
      [](const AircraftHandle& ac, nb::handle cruise_fl, nb::handle distance_nm, nb::handle mass_kg, double dt,
         nb::handle isa, nb::handle wind, nb::handle flight_plan, nb::handle weather, nb::handle weather_time,
         nb::handle model, bool reduced_power, bool expedited, const std::string& short_distance,
         const std::string& samples) {
        PyFlight s = flight_setup(
            *ac.model, FlightArgs{cruise_fl, distance_nm, mass_kg, isa, wind, flight_plan, weather, weather_time, model,
                                  reduced_power, expedited, nb::handle(), short_distance_of(short_distance)});
        s.core.intent.samples = sample_output_of(samples);
        finite(dt, "dt");
        Prediction p;
        {
          nb::gil_scoped_release release;
          p = with_plan_errors(s, [&] { return predict(*ac.model, *ac.globals, s.core, dt); });
        }
        return result_type("Prediction")(prediction_dict(p, s.core.plan.has_value()));
      },
      "cruise_fl"_a = nb::none(), "distance_nm"_a = nb::none(), "mass_kg"_a = nb::none(), "dt"_a = 1.0,
      "isa_dev_K"_a = nb::none(), "wind"_a = nb::none(), "flight_plan"_a = nb::none(), "weather"_a = nb::none(),
      "weather_time"_a = nb::none(), "model"_a = nb::none(), "reduced_power"_a = true, "expedited_descent"_a = false,
      "short_distance"_a = "adapt", "samples"_a = "every",
      nb::sig("def predict(self, cruise_fl: float | None = None, distance_nm: float | None = None, mass_kg: float | None = None, "
              "dt: float = 1.0, isa_dev_K: float | None = None, wind: float | Mapping[str, Any] | None = None, "
              "flight_plan: str | os.PathLike[str] | Mapping[str, Any] | None = None, "
              "weather: Weather | str | os.PathLike[str] | Sequence[str | os.PathLike[str]] | None = None, "
              "weather_time: str | float | None = None, model: str | None = None, reduced_power: bool = True, "
              "expedited_descent: bool = False, short_distance: str = 'adapt', samples: str = 'every') -> Prediction"),
      "Predict a whole flight (climb, cruise, descent; fixed-step RK4 of step dt [s]) with the top of descent\n"
      "solved so that it lands at the destination.\n\n"
      "Over a distance: distance_nm [NM] (required), cruise_fl [FL] (None or <= 0: the highest reachable),\n"
      "mass_kg take-off mass [kg] (None: m_ref; within [m_min, m_max]), isa_dev_K [K] (None: 0), wind: a tailwind\n"
      "[m/s] (negative: headwind) or {'h_m': [...], 'tailwind_mps': [...]} (a table by altitude).\n\n"
      "On a route: flight_plan, a JSON file of the layout of data/flight_plans or a dict of it (its 'aircraft' is\n"
      "not used: the route is flown by this aircraft); cruise_fl, mass_kg, isa_dev_K (None: the plan's) and wind\n"
      "{'from_deg': [deg true], 'speed_mps': [m/s]} override the plan's. weather: GRIB file(s) or a Weather\n"
      "(read_weather()), its wind and temperature read along the route; weather_time: the take-off time, ISO 8601\n"
      "UTC ('2026-12-16T06:00Z') or seconds since 1970 (None: the field's first time).\n\n"
      "model: 'bada37' or 'pressure-altitude' (None: 'pressure-altitude' with weather, else 'bada37');\n"
      "reduced_power: reduced climb power (3.8); expedited_descent:\n"
      "descent drag x C_des,exp (5.4). short_distance: a distance too short for the climb to the cruise level and\n"
      "the descent, 'adapt' (the highest flight level that fits is flown: Prediction.level_lowered, the note, the\n"
      "sample flag badatp.FLAG_LEVEL_LOWERED) or 'raise' (PredictionError). samples: 'every' (a sample per step) or\n"
      "'phase-ends' (the first, the first of each phase and the last: the same numbers otherwise, bit for bit, for\n"
      "less work when only the totals are used). Returns a Prediction. Raises ValueError\n"
      "for bad arguments (the core's checks included), FlightPlanError for a plan the aircraft cannot fly,\n"
      "LoadError for an unreadable plan or GRIB file, PredictionError when no complete profile exists.");
}

}  // namespace badatp::py
