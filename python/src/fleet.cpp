// badatp._badatp: badatp::Fleet (badatp/arrays/fleet.hpp) for simulators: aircraft of mixed types stepped
// together, the state as NumPy views of the fleet's Eigen arrays.
#include <nanobind/stl/string.h>

#include <memory>
#include <mutex>
#include <unordered_map>
#include <vector>

#include "badatp/arrays/fleet.hpp"
#include "badatp/lateral/route_prediction.hpp"
#include "flight_setup.hpp"

namespace badatp::py {

namespace {

using nb::literals::operator""_a;

/// What the C++ fleet references for one aircraft (it must outlive the aircraft's membership).
struct Entry {
  std::shared_ptr<const AircraftModel> model;
  std::shared_ptr<const Globals> globals;
  Intent intent;
  FlightEnvironment env;
  std::unique_ptr<Route> route;
  std::shared_ptr<const LoadedWeather> weather;
};

class PyFleet {
 public:
  explicit PyFleet(std::size_t capacity) : fleet_(capacity) {}

  /// f() under the fleet's mutex, taken without the GIL (a thread that waits for the mutex must not
  /// hold the GIL that the holder needs back); f must not touch Python objects.
  template <class F>
  decltype(auto) locked(F&& f) {
    nb::gil_scoped_release release;
    std::lock_guard<std::mutex> lock(mu_);
    return f();
  }

  /// An aircraft that enters airborne: its observed state and what remains of its intent
  /// (airborne_flight(): the set-up, the remaining plan's route, the state with its top of descent).
  FleetId add_airborne(const AircraftHandle& ac, const FlightArgs& args, double dt, nb::handle tod_nm, nb::handle state,
                       const std::string& short_distance) {
    ObservedState x = observed_state_of(state);
    FromStateOptions r;
    r.short_distance = short_distance_of(short_distance);
    const PyFlight s = flight_request(args);
    x.mass_kg = s.request.mass_kg;
    finite(dt, "dt");
    const std::optional<double> tod_m = tod_of(tod_nm);
    auto e = std::make_unique<Entry>();
    e->model = ac.model;
    e->globals = ac.globals;
    e->weather = s.weather;
    State st;
    std::string note;
    try {
      nb::gil_scoped_release release;
      with_plan_errors(s, [&] {
        AirborneFlight a = airborne_flight(*e->model, *e->globals, x, s.request_of(), dt, r);
        note = a.prediction.note;
        e->intent = a.setup.intent;
        e->env = a.setup.env;
        if (a.route) e->route = std::make_unique<Route>(std::move(*a.route));
        st = a.state;
        if (tod_m) st.tod_m = *tod_m;
      });
    } catch (const FlightSetupError& err) {
      throw nb::value_error(err.what());
    }
    // A remaining distance too short for the profile, flown as short_distance says: said as a warning.
    if (note.find("distance too short") != std::string::npos &&
        PyErr_WarnEx(PyExc_UserWarning, ("Fleet.add: " + note).c_str(), 1) != 0)
      throw nb::python_error();
    return enter(std::move(e), st);
  }

  FleetId add(const AircraftHandle& ac, const FlightArgs& args, double dt, nb::handle tod_nm, nb::handle state,
              const std::string& short_distance) {
    if (state.is_valid() && !state.is_none()) return add_airborne(ac, args, dt, tod_nm, state, short_distance);
    FlightArgs a = args;
    a.short_distance = short_distance_of(short_distance);
    const PyFlight s = flight_setup(*ac.model, a);
    finite(dt, "dt");
    const std::optional<double> tod_m = tod_of(tod_nm);
    auto e = std::make_unique<Entry>();
    e->model = ac.model;
    e->globals = ac.globals;
    e->weather = s.weather;
    e->intent = s.core.intent;
    e->env = s.core.env;
    State st;
    std::string lowered;
    {
      nb::gil_scoped_release release;
      with_plan_errors(s, [&] {
        const AircraftModel& m = *e->model;
        const Globals& gl = *e->globals;
        if (s.core.plan) {
          e->route = std::make_unique<Route>(build_route(m, gl, *s.core.plan, e->intent, e->env, dt));
          Intent in = e->intent;
          in.distance_m = e->route->length();
          check_flight(m, in, e->env, dt);
          const double tod = tod_m ? *tod_m : predict(m, gl, *e->route, e->intent, e->env, dt).tod_dist_m;
          st = initial_state(m, gl, e->intent, e->env, e->route.get(), tod);
        } else {
          check_flight(m, e->intent, e->env, dt);
          const Prediction p = tod_m ? Prediction{} : predict(m, gl, e->intent, e->env, dt);
          if (p.level_lowered) e->intent.cruise_h_m = p.cruise_h_m, lowered = p.note;  // (stepped at the level flown)
          st = initial_state(m, gl, e->intent, e->env, tod_m ? *tod_m : p.tod_dist_m);
        }
      });
    }
    // A distance too short for the level, flown lower (short_distance 'adapt'): said as a warning.
    if (!lowered.empty() && PyErr_WarnEx(PyExc_UserWarning, ("Fleet.add: " + lowered).c_str(), 1) != 0)
      throw nb::python_error();
    return enter(std::move(e), st);
  }

  /// The top of descent of the argument [m] (None: solved by a prediction).
  static std::optional<double> tod_of(nb::handle tod_nm) {
    if (tod_nm.is_none()) return std::nullopt;
    const double t = nb::cast<double>(tod_nm);
    if (std::isnan(t) || t < 0) throw nb::value_error("tod_nm must be >= 0 [NM] (inf: never descend)");
    return t * units::nm;
  }

  /// Add an entry's aircraft in state st to the fleet (under the mutex); its id.
  FleetId enter(std::unique_ptr<Entry> e, const State& st) {
    return locked([&] {
      const FleetId id = fleet_.add(*e->model, *e->globals, e->intent, e->env, e->route.get(), st);
      entries_[id] = std::move(e);
      ids_.push_back(id);
      return id;
    });
  }

  void remove(FleetId id) {
    locked([&] {
      const std::size_t i = index_locked(id);
      fleet_.remove(id);  // the last aircraft takes its place (badatp::Fleet::remove)
      ids_[i] = ids_.back();
      ids_.pop_back();
      entries_.erase(id);
    });
  }

  void step(double dt) {
    finite(dt, "dt");
    if (!(dt > 0)) throw nb::value_error("dt must be positive [s]");
    locked([&] { fleet_.step(dt); });
  }

  std::size_t index(FleetId id) {
    return locked([&] { return index_locked(id); });
  }

  nb::dict state(FleetId id) {
    const State s = locked([&] {
      (void)index_locked(id);
      return fleet_.state(id);
    });
    nb::dict d;
    d["t_s"] = s.t_s;
    d["dist_m"] = s.dist_m;
    d["h_m"] = s.h_m;
    d["vtas"] = s.vtas;
    d["mass_kg"] = s.mass_kg;
    d["fuel_kg"] = s.fuel_kg;
    d["phase"] = static_cast<int>(s.phase);
    d["config"] = static_cast<int>(s.config);
    d["cruise_h_m"] = s.cruise_h_m;
    d["tod_m"] = s.tod_m;
    d["flags"] = s.flags;
    d["lat_deg"] = s.lat_deg;
    d["lon_deg"] = s.lon_deg;
    d["track_deg"] = s.track_deg;
    d["heading_deg"] = s.heading_deg;
    return d;
  }

  /// The sample (speeds, forces, fuel flow) of every aircraft's current state, in index order.
  nb::dict performance() {
    const std::vector<Sample> smp = locked([&] {
      std::vector<Sample> v(fleet_.size());
      for (std::size_t i = 0; i < v.size(); ++i) {
        const Entry& e = *entries_.at(ids_[i]);
        v[i] = sample_of(*e.model, *e.globals, fleet_.state(ids_[i]), e.intent, e.env, e.route.get());
      }
      return v;
    });
    const std::size_t n = smp.size();
    nb::dict d;
    auto col = [&](const char* name, auto f) {
      std::vector<double> v(n);
      for (std::size_t i = 0; i < n; ++i) v[i] = f(smp[i]);
      d[name] = to_numpy(std::move(v), {n});
    };
    col("vcas", [](const Sample& s) { return s.vcas; });
    col("vtas", [](const Sample& s) { return s.vtas; });
    col("mach", [](const Sample& s) { return s.mach; });
    col("ground_speed", [](const Sample& s) { return s.ground_speed; });
    col("rocd_mps", [](const Sample& s) { return s.rocd_mps; });
    col("gamma_rad", [](const Sample& s) { return s.gamma_rad; });
    col("thrust_N", [](const Sample& s) { return s.thrust_N; });
    col("drag_N", [](const Sample& s) { return s.drag_N; });
    col("fuel_flow_kgps", [](const Sample& s) { return s.fuel_flow_kgps; });
    col("esf", [](const Sample& s) { return s.esf; });
    col("bank_deg", [](const Sample& s) { return s.bank_deg; });
    return d;
  }

  nb::object ids() {
    std::vector<std::uint32_t> v = locked([&] { return std::vector<std::uint32_t>(ids_.begin(), ids_.end()); });
    const std::size_t n = v.size();
    return to_numpy(std::move(v), {n});
  }

  void reserve(std::size_t n) {
    locked([&] { fleet_.reserve(n); });
  }


  Fleet fleet_;
  std::mutex mu_;

 private:
  std::size_t index_locked(FleetId id) const {
    for (std::size_t i = 0; i < ids_.size(); ++i)
      if (ids_[i] == id) return i;
    throw nb::key_error(("no aircraft " + std::to_string(id) + " in the fleet").c_str());
  }
  std::unordered_map<FleetId, std::unique_ptr<Entry>> entries_;
  std::vector<FleetId> ids_;  ///< the ids by index (the order of the fleet's arrays)
};

/// A view of the live prefix of one of the fleet's arrays; the Python Fleet is its owner
/// (rv_policy::reference_internal), so the view keeps it alive.
template <class T, class A>
nb::ndarray<nb::numpy, T, nb::ndim<1>> view(PyFleet& f, A& a) {
  static T empty = T{};
  const std::size_t n = f.fleet_.size();
  return nb::ndarray<nb::numpy, T, nb::ndim<1>>(n == 0 ? &empty : a.data(), {n});
}

}  // namespace

namespace {

/// The Fleet's methods and properties other than the state arrays.
void bind_fleet_methods(nb::class_<PyFleet>& cls) {
  cls.def(nb::init<std::size_t>(), "capacity"_a = 0, "A fleet with room for `capacity` aircraft.")
      .def(
          "add",
          [](PyFleet& f, const AircraftHandle& ac, nb::handle cruise_fl, nb::handle distance_nm, nb::handle mass_kg,
             nb::handle isa, nb::handle wind, nb::handle flight_plan, nb::handle weather, nb::handle weather_time,
             nb::handle tod_nm, double dt, nb::handle model, bool reduced_power, bool expedited, nb::handle state,
             nb::handle speeds, const std::string& short_distance) {
            return f.add(ac,
                         FlightArgs{cruise_fl, distance_nm, mass_kg, isa, wind, flight_plan, weather, weather_time, model,
                                    reduced_power, expedited, speeds},
                         dt, tod_nm, state, short_distance);
          },
          "aircraft"_a, "cruise_fl"_a = nb::none(), "distance_nm"_a = nb::none(), "mass_kg"_a = nb::none(),
          "isa_dev_K"_a = nb::none(), "wind"_a = nb::none(), "flight_plan"_a = nb::none(), "weather"_a = nb::none(),
          "weather_time"_a = nb::none(), "tod_nm"_a = nb::none(), "dt"_a = 1.0, "model"_a = nb::none(),
          "reduced_power"_a = true, "expedited_descent"_a = false, "state"_a = nb::none(), "speeds"_a = nb::none(),
          "short_distance"_a = "adapt",
          nb::sig("def add(self, aircraft: Aircraft, cruise_fl: float | None = None, distance_nm: float | None = None, "
                  "mass_kg: float | None = None, isa_dev_K: float | None = None, wind: float | Mapping[str, Any] | None = None, "
                  "flight_plan: str | os.PathLike[str] | Mapping[str, Any] | None = None, "
                  "weather: Weather | str | os.PathLike[str] | Sequence[str | os.PathLike[str]] | None = None, "
                  "weather_time: str | float | None = None, tod_nm: float | None = None, dt: float = 1.0, "
                  "model: str | None = None, reduced_power: bool = True, expedited_descent: bool = False, "
                  "state: Mapping[str, float] | None = None, speeds: Mapping[str, Mapping[str, float]] | None = None, "
                  "short_distance: str = 'adapt') -> int"),
          "Add an aircraft at its departure field, on the climb schedule, or airborne (state: a dict of the observed\n"
          "state with the keys of Aircraft.predict_from_state: h_m, vcas_mps, rocd_mps, lat_deg, ...; the flight's\n"
          "arguments are then what remains of its intent, a flight plan joined at its next waypoint; short_distance as\n"
          "Aircraft.predict_from_state's, a UserWarning when it adapts; from the field over a distance as\n"
          "Aircraft.predict's: the aircraft then flies the lowered level, with a UserWarning); returns its id\n"
          "(ids of removed aircraft are reused). The flight's arguments are those of Aircraft.predict(). tod_nm:\n"
          "top-of-descent distance [NM] from where it enters (None: solved by a prediction with step dt [s], so that it\n"
          "lands at the destination; inf: never descends). Invalidates the views.")
      .def("remove", &PyFleet::remove, "id"_a,
           "Remove an aircraft (KeyError for an unknown id): the last aircraft takes its place. Invalidates the views.")
      .def("step", &PyFleet::step, "dt"_a,
           "Advance every aircraft by dt [s] (> 0), as the C++ step() advances each one (landed aircraft stay). Releases "
           "the GIL.")
      .def("index", &PyFleet::index, "id"_a, "The position of an aircraft in the state arrays (KeyError for an unknown id).")
      .def("state", &PyFleet::state, "id"_a, "A copy of an aircraft's state as a dict (SI; phase and config as int).")
      .def("performance", &PyFleet::performance,
           "The speeds [m/s], Mach, ROCD [m/s], flight-path angle [rad], thrust and drag [N], fuel flow [kg/s], energy share\n"
           "factor and bank angle [deg] of every aircraft's current state (new arrays, in the order of `ids`).")
      .def_prop_ro("ids", &PyFleet::ids, "the aircraft ids in the order of the state arrays (a copy, uint32)")
      .def_prop_ro("capacity", [](PyFleet& f) { return f.fleet_.capacity(); }, "aircraft the arrays hold without moving")
      .def("reserve", &PyFleet::reserve, "n"_a, "Make room for n aircraft (the arrays move: invalidates the views).")
      .def_prop_ro("stats", [](PyFleet& f) {
        nb::dict d;
        d["vectorised"] = f.fleet_.stats().vectorised;
        d["scalar"] = f.fleet_.stats().scalar;
        d["level"] = f.fleet_.stats().level;
        return d;
      }, "aircraft-steps taken by the vectorised kernel, by the scalar step and by the level flight's step")
      .def("__len__", [](PyFleet& f) { return f.fleet_.size(); })
      .def("__contains__", [](PyFleet& f, FleetId id) { return f.fleet_.contains(id); });
}

/// The state arrays: views of the fleet's own arrays.
void bind_fleet_views(nb::class_<PyFleet>& cls) {
#define BADATP_VIEW(T, name, doc)                                                                        \
  cls.def_prop_ro(                                                                                      \
      #name, [](PyFleet& f) { return view<T>(f, f.fleet_.name); }, nb::rv_policy::reference_internal, \
      doc " (a view, valid until the next add() or remove())")
  BADATP_VIEW(double, t_s, "time since take-off [s]");
  BADATP_VIEW(double, dist_m, "along-track ground distance [m]");
  BADATP_VIEW(double, h_m, "altitude [m]");
  BADATP_VIEW(double, vtas, "true airspeed [m/s]");
  BADATP_VIEW(double, mass_kg, "mass [kg]");
  BADATP_VIEW(double, fuel_kg, "fuel used [kg]");
  BADATP_VIEW(double, cruise_h_m, "altitude held in cruise [m]");
  BADATP_VIEW(double, tod_m, "top-of-descent distance [m]");
  BADATP_VIEW(double, lat_deg, "latitude [deg] on a route (NaN without one)");
  BADATP_VIEW(double, lon_deg, "longitude [deg] on a route (NaN without one)");
  BADATP_VIEW(double, track_deg, "true track [deg] on a route (NaN without one)");
  BADATP_VIEW(double, heading_deg, "true heading [deg] on a route (NaN without one)");
  BADATP_VIEW(int, phase, "phase: climb 0, cruise 1, descent 2, landed 3");
  BADATP_VIEW(int, config, "configuration: TO 0, IC 1, CR 2, AP 3, LD 4");
  BADATP_VIEW(std::uint32_t, flags, "sticky SampleFlag bits");
#undef BADATP_VIEW
}

}  // namespace

void bind_fleet(nb::module_& m) {
  auto cls = nb::class_<PyFleet>(
      m, "Fleet",
      "Aircraft of any mix of types stepped together by one fixed step (badatp::Fleet: a vectorised kernel with\n"
      "the scalar step's physics, bit for bit the C++ step()).\n\n"
      "The state arrays (t_s, dist_m, h_m, vtas, mass_kg, fuel_kg, cruise_h_m, tod_m, lat_deg, lon_deg,\n"
      "track_deg, heading_deg: float64; phase, config: int32; flags: uint32) are NumPy views of the fleet's\n"
      "own arrays, without a copy, in the order of `ids`; step() updates them in place. A view is valid\n"
      "until the next add() or remove() (which may move or reorder the arrays; Fleet(capacity) reserves\n"
      "room so that adding does not move them): take the views again after either. Elements may be written\n"
      "between steps (the next step re-derives that aircraft's mode).");
  bind_fleet_methods(cls);
  bind_fleet_views(cls);
}

}  // namespace badatp::py
