// badatp._badatp: real flights. Prediction from an observed airborne state (badatp/flight/from_state.hpp,
// on a flight plan's route badatp/lateral/route_prediction.hpp) and estimation from an observed
// track (badatp/estimation/observed_track.hpp): the mass of a climb or descent window, the fuel along
// the track. badatp.track turns an ADS-B track into the smoothed arrays these take; badatp.traffic
// plugs them into the traffic library.
#include <GeographicLib/Geodesic.hpp>
#include <nanobind/stl/string.h>

#include <cmath>
#include <algorithm>
#include <cstdint>
#include <iterator>
#include <string>
#include <vector>

#include "badatp/estimation/observed_track.hpp"
#include "badatp/flight/from_state.hpp"
#include "badatp/lateral/route_prediction.hpp"
#include "flight_setup.hpp"

namespace badatp::py {

namespace {

using nb::literals::operator""_a;

double opt_number(nb::handle h, const char* name, double fallback = NAN) {
  if (!h.is_valid() || h.is_none()) return fallback;
  double x;
  if (!nb::try_cast<double>(h, x)) throw nb::type_error((std::string(name) + ": expected a number or None").c_str());
  if (std::isinf(x)) throw nb::value_error((std::string(name) + " must be finite or None").c_str());
  return x;
}

/// The observed state of the keyword arguments (SI).
struct StateArgs {
  nb::handle t_s, h_m, vtas, vcas, mach, ground_speed, track_deg, wind_east, wind_north, rocd, lat, lon;
};

ObservedState observed_state(const StateArgs& a) {
  ObservedState x;
  x.t_s = opt_number(a.t_s, "t_s", 0.0);
  x.h_m = opt_number(a.h_m, "h_m");
  x.vtas = opt_number(a.vtas, "vtas_mps");
  x.vcas = opt_number(a.vcas, "vcas_mps");
  x.mach = opt_number(a.mach, "mach");
  x.ground_speed = opt_number(a.ground_speed, "ground_speed_mps");
  x.track_deg = opt_number(a.track_deg, "track_deg");
  x.wind = WindVector{opt_number(a.wind_east, "wind_east_mps", 0.0), opt_number(a.wind_north, "wind_north_mps", 0.0)};
  x.rocd_mps = opt_number(a.rocd, "rocd_mps", 0.0);
  x.lat_deg = opt_number(a.lat, "lat_deg");
  x.lon_deg = opt_number(a.lon, "lon_deg");
  return x;
}

}  // namespace

ObservedState observed_state_of(nb::handle state) {
  if (!nb::isinstance<nb::dict>(state)) throw nb::type_error("state: expected a dict of the observed state (h_m, vcas_mps, ...)");
  static const char* keys[] = {"t_s", "h_m", "vtas_mps", "vcas_mps", "mach", "ground_speed_mps", "track_deg",
                               "wind_east_mps", "wind_north_mps", "rocd_mps", "lat_deg", "lon_deg"};
  nb::dict d = nb::borrow<nb::dict>(state);
  for (auto [k, v] : d) {
    const std::string key = nb::cast<std::string>(k);
    if (std::find(std::begin(keys), std::end(keys), key) == std::end(keys))
      throw nb::value_error(("state: unknown key '" + key + "' (expected those of Aircraft.predict_from_state)").c_str());
  }
  auto get = [&](const char* key) { return d.contains(key) ? nb::handle(d[key]) : nb::handle(); };
  return observed_state(StateArgs{get("t_s"), get("h_m"), get("vtas_mps"), get("vcas_mps"), get("mach"),
                                  get("ground_speed_mps"), get("track_deg"), get("wind_east_mps"), get("wind_north_mps"),
                                  get("rocd_mps"), get("lat_deg"), get("lon_deg")});
}

SampleOutput sample_output_of(const std::string& name) {
  if (name != "every" && name != "phase-ends")
    throw nb::value_error(("samples must be 'every' or 'phase-ends', got '" + name + "'").c_str());
  return name == "every" ? SampleOutput::EveryStep : SampleOutput::PhaseEnds;
}

ShortDistance short_distance_of(const std::string& name) {
  if (name != "adapt" && name != "raise")
    throw nb::value_error(("short_distance must be 'adapt' or 'raise', got '" + name + "'").c_str());
  return name == "adapt" ? ShortDistance::Adapt : ShortDistance::Throw;
}

namespace {

nb::object predict_from_state_py(const AircraftHandle& ac, const StateArgs& sa, const FlightArgs& fa, nb::handle horizon,
                                 double dt, const std::string& short_distance) {
  const ObservedState x0 = observed_state(sa);
  PyFlight s = flight_request(fa);
  ObservedState x = x0;
  x.mass_kg = s.request.mass_kg;
  FromStateOptions r;
  r.horizon_s = opt_number(horizon, "horizon_s", HUGE_VAL);
  if (!(r.horizon_s > 0)) throw nb::value_error(("horizon_s must be positive, got " + num_text(r.horizon_s)).c_str());
  r.short_distance = short_distance_of(short_distance);
  finite(dt, "dt");
  const FlightRequest rq = s.request_of();
  Prediction p;
  try {
    nb::gil_scoped_release release;
    p = with_plan_errors(s, [&] { return predict_from_state_on_route(*ac.model, *ac.globals, x, rq, dt, r); });
  } catch (const FlightSetupError& e) {
    throw nb::value_error(e.what());
  }
  return result_type("Prediction")(prediction_dict(p, rq.plan != nullptr));
}

/// The track of the array arguments (same length; ΔT_ISA a number or one per point).
ObservedTrack track_of(nb::handle t, nb::handle h, nb::handle v, nb::handle rocd, nb::handle dv, nb::handle isa) {
  const Broadcast b = broadcast({{"t_s", t}, {"h_m", h}, {"vtas_mps", v}, {"rocd_mps", rocd}, {"dv_dt_mps2", dv}});
  if (b.shape.size() != 1) throw nb::value_error("the track's arrays must be 1-D (one element per point)");
  ObservedTrack x;
  std::vector<double>* cols[] = {&x.t_s, &x.h_m, &x.vtas, &x.rocd_mps, &x.dv_dt};
  for (std::size_t c = 0; c < 5; ++c) {
    cols[c]->resize(b.n);
    for (std::size_t i = 0; i < b.n; ++i) (*cols[c])[i] = b.views[c][i];
  }
  if (isa.is_valid() && !isa.is_none()) {
    const Broadcast d = broadcast({{"isa_dev_K", isa}, {"t_s", t}});
    x.isa_dev_K.resize(b.n);
    for (std::size_t i = 0; i < b.n; ++i) x.isa_dev_K[i] = d.views[0][i];
  }
  if (const std::string e = track_error(x); !e.empty()) throw nb::value_error(e.c_str());
  return x;
}

nb::dict estimate_mass_py(const AircraftHandle& ac, nb::handle t, nb::handle h, nb::handle v, nb::handle rocd,
                          nb::handle dv, const std::string& phase, nb::handle isa, double h_field, bool reduced_power,
                          const std::string& model, std::size_t start, nb::handle stop) {
  const ObservedTrack x = track_of(t, h, v, rocd, dv, isa);
  const Phase ph = parse_phase(phase);
  if (ph == Phase::Cruise) throw nb::value_error("phase: 'climb' or 'descent' (a level flight's energy rate does not fix the mass)");
  const std::size_t i1 = stop.is_none() ? x.size() : nb::cast<std::size_t>(stop);
  const Environment env{0.0, parse_model(model)};
  MassEstimate e;
  try {
    nb::gil_scoped_release release;
    e = estimate_mass(*ac.model, *ac.globals, x, start, i1, ph, env, finite(h_field, "h_field_m"), reduced_power);
  } catch (const std::invalid_argument& err) {
    throw nb::value_error(err.what());
  }
  nb::dict d;
  d["mass_kg"] = e.mass_kg;
  d["bound"] = e.bound;
  d["rms_mps"] = e.rms_mps;
  d["points"] = e.points;
  return d;
}

nb::dict fuel_along_track_py(const AircraftHandle& ac, nb::handle t, nb::handle h, nb::handle v, nb::handle rocd,
                             nb::handle dv, double m0, nb::handle isa, double h_dep, double h_dest, double level_vs,
                             const std::string& model) {
  const ObservedTrack x = track_of(t, h, v, rocd, dv, isa);
  const Environment env{0.0, parse_model(model)};
  TrackFuel f;
  try {
    nb::gil_scoped_release release;
    f = fuel_along_track(*ac.model, *ac.globals, x, m0, env, finite(h_dep, "h_departure_m"), finite(h_dest, "h_destination_m"),
                         finite(level_vs, "level_vs_mps"));
  } catch (const std::invalid_argument& err) {
    throw nb::value_error(err.what());
  }
  const std::size_t n = x.size();
  nb::dict d;
  d["mass_kg"] = to_numpy(std::move(f.mass_kg), {n});
  d["thrust_N"] = to_numpy(std::move(f.thrust_N), {n});
  d["drag_N"] = to_numpy(std::move(f.drag_N), {n});
  d["fuel_flow_kgps"] = to_numpy(std::move(f.fuel_flow_kgps), {n});
  d["fuel_kg"] = to_numpy(std::move(f.fuel_kg), {n});
  d["phase"] = to_numpy(std::move(f.phase), {n});
  d["config"] = to_numpy(std::move(f.config), {n});
  d["flags"] = to_numpy(std::move(f.flags), {n});
  return d;
}

const char* kPredictFromStateDoc =
    "Predict from an observed airborne state: h_m pressure altitude [m], one airspeed (vtas_mps, else vcas_mps,\n"
    "else mach, else ground_speed_mps with track_deg and the wind wind_east_mps/wind_north_mps [m/s]), rocd_mps\n"
    "the vertical rate [m/s], t_s the observation's time [s] (the samples continue it), lat_deg/lon_deg (needed\n"
    "with a flight plan: it is joined at its next waypoint), mass_kg (None: m_ref). What remains of the intent:\n"
    "cruise_fl the cleared level (None: the highest reachable, or the altitude held), distance_nm the remaining\n"
    "distance or flight_plan (as Aircraft.predict; neither: the level is held, a finite horizon_s is needed),\n"
    "isa_dev_K, wind, weather, weather_time (the observation's time on the field's clock), speeds (APF overrides\n"
    "{'climb'|'cruise'|'descent': {'v1_kt', 'v2_kt', 'mach'}}, e.g. the observed CAS/Mach). The phase: at the\n"
    "cleared level (+-300 ft) cruise, below it climb, above it a descent to it, descending (< -300 fpm) towards\n"
    "the destination the descent; the aircraft joins its schedule from the observed speed. horizon_s: stop\n"
    "that long after the observation (None: at the landing). short_distance: a remaining distance shorter than\n"
    "the profile needs: 'adapt' (a climb levels off at the observed altitude; if that is still too long, or not\n"
    "climbing, the descent starts at the state and may land beyond the destination; the Prediction's note says\n"
    "which) or 'raise' (PredictionError, as Aircraft.predict). Returns a Prediction; ValueError naming the field,\n"
    "the value and the allowed range for a state or request that cannot be flown.";

void bind_geodesic(nb::module_& m) {
  m.def(
      "geodesic_direct",
      [](double lat, double lon, double azi, double s) {
        if (!(std::fabs(lat) <= 90.0) || !std::isfinite(lon) || !std::isfinite(azi) || !std::isfinite(s))
          throw nb::value_error("geodesic_direct: a finite position (|lat| <= 90), azimuth and distance");
        double lat2, lon2, azi2;
        GeographicLib::Geodesic::WGS84().Direct(lat, lon, azi, s, lat2, lon2, azi2);
        return nb::make_tuple(lat2, lon2, azi2);
      },
      "lat_deg"_a, "lon_deg"_a, "azimuth_deg"_a, "distance_m"_a,
      nb::sig("def geodesic_direct(lat_deg: float, lon_deg: float, azimuth_deg: float, distance_m: float) -> tuple[float, float, float]"),
      "The point distance_m [m] from (lat_deg, lon_deg) [deg] on the WGS84 geodesic of initial azimuth\n"
      "azimuth_deg [deg true] (GeographicLib's direct problem): (lat [deg], lon [deg], azimuth there [deg]).");
}

void bind_predict_from_state(nb::class_<AircraftHandle>& aircraft) {
  aircraft.def(
      "predict_from_state",
      [](const AircraftHandle& ac, nb::handle h_m, nb::handle t_s, nb::handle vtas, nb::handle vcas, nb::handle mach,
         nb::handle gs, nb::handle track, nb::handle we, nb::handle wn, nb::handle rocd, nb::handle lat, nb::handle lon,
         nb::handle mass, nb::handle cruise_fl, nb::handle distance_nm, nb::handle flight_plan, nb::handle isa,
         nb::handle wind, nb::handle weather, nb::handle weather_time, nb::handle speeds, nb::handle horizon, double dt,
         nb::handle model, bool reduced_power, bool expedited, const std::string& short_distance) {
        return predict_from_state_py(ac, StateArgs{t_s, h_m, vtas, vcas, mach, gs, track, we, wn, rocd, lat, lon},
                                     FlightArgs{cruise_fl, distance_nm, mass, isa, wind, flight_plan, weather, weather_time,
                                                model, reduced_power, expedited, speeds},
                                     horizon, dt, short_distance);
      },
      "h_m"_a, nb::kw_only(), "t_s"_a = 0.0, "vtas_mps"_a = nb::none(), "vcas_mps"_a = nb::none(), "mach"_a = nb::none(),
      "ground_speed_mps"_a = nb::none(), "track_deg"_a = nb::none(), "wind_east_mps"_a = 0.0, "wind_north_mps"_a = 0.0,
      "rocd_mps"_a = 0.0, "lat_deg"_a = nb::none(), "lon_deg"_a = nb::none(), "mass_kg"_a = nb::none(),
      "cruise_fl"_a = nb::none(), "distance_nm"_a = nb::none(), "flight_plan"_a = nb::none(), "isa_dev_K"_a = nb::none(),
      "wind"_a = nb::none(), "weather"_a = nb::none(), "weather_time"_a = nb::none(), "speeds"_a = nb::none(),
      "horizon_s"_a = nb::none(), "dt"_a = 1.0, "model"_a = nb::none(), "reduced_power"_a = true,
      "expedited_descent"_a = false, "short_distance"_a = "adapt",
      nb::sig("def predict_from_state(self, h_m: float, *, t_s: float = 0.0, vtas_mps: float | None = None, "
              "vcas_mps: float | None = None, mach: float | None = None, ground_speed_mps: float | None = None, "
              "track_deg: float | None = None, wind_east_mps: float = 0.0, wind_north_mps: float = 0.0, "
              "rocd_mps: float = 0.0, lat_deg: float | None = None, lon_deg: float | None = None, "
              "mass_kg: float | None = None, cruise_fl: float | None = None, distance_nm: float | None = None, "
              "flight_plan: str | os.PathLike[str] | Mapping[str, Any] | None = None, isa_dev_K: float | None = None, "
              "wind: float | Mapping[str, Any] | None = None, "
              "weather: Weather | str | os.PathLike[str] | Sequence[str | os.PathLike[str]] | None = None, "
              "weather_time: str | float | None = None, speeds: Mapping[str, Mapping[str, float]] | None = None, "
              "horizon_s: float | None = None, dt: float = 1.0, model: str | None = None, reduced_power: bool = True, "
              "expedited_descent: bool = False, short_distance: str = 'adapt') -> Prediction"),
      kPredictFromStateDoc);
}

}  // namespace

void bind_real_flights(nb::module_& m, nb::class_<AircraftHandle>& aircraft) {
  bind_geodesic(m);
  bind_predict_from_state(aircraft);
  aircraft.def("estimate_mass", &estimate_mass_py, "t_s"_a, "h_m"_a, "vtas_mps"_a, "rocd_mps"_a, "dv_dt_mps2"_a,
               "phase"_a = "climb", "isa_dev_K"_a = nb::none(), "h_field_m"_a = 0.0, "reduced_power"_a = true,
               "model"_a = "bada37", "start"_a = 0, "stop"_a = nb::none(),
               nb::sig("def estimate_mass(self, t_s: ArrayLike, h_m: ArrayLike, vtas_mps: ArrayLike, rocd_mps: ArrayLike, "
                       "dv_dt_mps2: ArrayLike, phase: str = 'climb', isa_dev_K: ArrayLike | None = None, "
                       "h_field_m: float = 0.0, reduced_power: bool = True, model: str = 'bada37', start: int = 0, "
                       "stop: int | None = None) -> dict[str, Any]"),
               "The mass [kg] that explains the energy rate of points [start, stop) of an observed, smoothed track\n"
               "(t_s [s], pressure altitude h_m [m], TAS [m/s], rate of climb [m/s], TAS rate [m/s^2]; isa_dev_K a\n"
               "number or one per point) in phase 'climb' (max climb thrust, reduced power) or 'descent' (the descent\n"
               "thrust of the configuration): the least-squares fit of the model's rate of climb at the observed TAS\n"
               "and TAS rate, within [m_min, m_max]. Returns {'mass_kg', 'bound' (-1 on m_min, +1 on m_max, 0 inside),\n"
               "'rms_mps', 'points'}.");
  aircraft.def("fuel_along_track", &fuel_along_track_py, "t_s"_a, "h_m"_a, "vtas_mps"_a, "rocd_mps"_a, "dv_dt_mps2"_a,
               "initial_mass_kg"_a, "isa_dev_K"_a = nb::none(), "h_departure_m"_a = 0.0, "h_destination_m"_a = 0.0,
               "level_vs_mps"_a = 300.0 * units::fpm, "model"_a = "bada37",
               nb::sig("def fuel_along_track(self, t_s: ArrayLike, h_m: ArrayLike, vtas_mps: ArrayLike, "
                       "rocd_mps: ArrayLike, dv_dt_mps2: ArrayLike, initial_mass_kg: float, isa_dev_K: ArrayLike | None = None, "
                       "h_departure_m: float = 0.0, h_destination_m: float = 0.0, level_vs_mps: float = 1.524, "
                       "model: str = 'bada37') -> dict[str, NDArray[Any]]"),
               "Thrust, drag, fuel flow and mass along an observed track (no prediction): the thrust the observed rates\n"
               "need (the energy equation), the drag of the configuration of 3.5, the fuel flow of 3.9 on it (cruise flow\n"
               "in level flight, within +-level_vs_mps; never below idle), the mass from initial_mass_kg less the fuel\n"
               "burnt. Any mass is accepted (flags bit 0: outside [m_min, m_max]; bit 1: thrust above max climb; bit 2:\n"
               "idle flow). Returns arrays mass_kg, thrust_N, drag_N, fuel_flow_kgps, fuel_kg (burnt so far), phase\n"
               "(0 climb, 1 level, 2 descent), config, flags.");
}

}  // namespace badatp::py
