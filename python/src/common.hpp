// badatp._badatp: what the binding's translation units share (the aircraft handle, argument parsing,
// broadcasting of array arguments, NumPy results). Every number comes from the C++ core; this layer
// only moves arrays in and out.
#pragma once

#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>

#include <cstddef>
#include <cstdio>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "badatp/model/atmosphere.hpp"
#include "badatp/loader/weather_grib.hpp"
#include "badatp/model/aircraft.hpp"
#include "badatp/model/phase.hpp"

namespace badatp::py {

namespace nb = nanobind;

/// An aircraft loaded from a database: the model and the database's globals, shared (a Fleet keeps
/// them alive after the Python objects are gone).
struct AircraftHandle {
  std::shared_ptr<const AircraftModel> model;
  std::shared_ptr<const Globals> globals;
  std::string code;         ///< the code as given to Database.load()
  std::string stem;         ///< the model's file stem
  std::string resolved_by;  ///< how the code was resolved
  std::string via;          ///< synonym file and line ("" for stems)
  std::vector<std::string> warnings;
};

/// A GRIB weather field read once (badatp.read_weather), shared by predictions and fleets.
struct WeatherHandle {
  std::shared_ptr<const LoadedWeather> weather;
};

/// "bada37" or "pressure-altitude" (also "pressure_altitude"); ValueError otherwise.
AtmosphereModel parse_model(const std::string& model);
/// "climb", "cruise" or "descent"; ValueError otherwise.
Phase parse_phase(const std::string& phase);
/// A number as short text for messages ("170000", "-5", "0.25", "nan").
inline std::string num_text(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.15g", x);
  return buf;
}
/// A finite float argument; ValueError naming it otherwise.
double finite(double x, const char* name);

/// One broadcast argument: element i is p[i * stride].
struct View {
  const double* p = nullptr;
  std::ptrdiff_t stride = 0;
  double operator[](std::size_t i) const noexcept { return p[static_cast<std::ptrdiff_t>(i) * stride]; }
  bool scalar() const noexcept { return stride == 0; }
};

/// Array arguments broadcast together (NumPy rules): the common shape and one view per argument.
/// Inputs are converted with numpy.asarray(x, dtype=float64); 1-D strided arrays and scalars are read
/// in place, other layouts through one contiguous copy.
struct Broadcast {
  std::vector<std::size_t> shape;
  std::size_t n = 1;
  std::vector<View> views;
  std::vector<nb::object> keep;  ///< the arrays the views read
};
Broadcast broadcast(std::initializer_list<std::pair<const char*, nb::handle>> args);

/// ValueError naming the argument and the element when an element is not finite.
void require_finite(const View& v, std::size_t n, const char* name);

/// A NumPy array of `shape` that owns `data` (a std::vector or an Eigen array, moved in); 0-d:
/// a NumPy scalar.
template <class Container>
nb::object to_numpy(Container&& data, const std::vector<std::size_t>& shape) {
  using C = std::decay_t<Container>;
  using T = std::remove_cv_t<std::remove_pointer_t<decltype(std::declval<C&>().data())>>;
  auto* heap = new C(std::forward<Container>(data));
  nb::capsule owner(heap, [](void* p) noexcept { delete static_cast<C*>(p); });
  nb::object a = nb::cast(nb::ndarray<nb::numpy, T>(heap->data(), shape.size(), shape.data(), owner));
  if (shape.empty()) return a[nb::tuple()];
  return a;
}

/// A flight plan that cannot be flown (badatp::FlightPlanError) with where its field is written:
/// translated into badatp.FlightPlanError (a ValueError).
struct PlanError {
  std::string message, field, file;
  int line = 0, column = 0;
};

/// A result type of badatp._results (NamedTuples and the Prediction class), by name.
nb::object result_type(const char* name);

/// An ISO 8601 UTC time ("2026-12-16T06:00Z", "2026-12-16T06:00:00", "2026-12-16") or seconds since
/// 1970-01-01T00:00Z (a number) as seconds; ValueError otherwise.
double utc_time(nb::handle t, const char* name);

// The parts of the module, one translation unit each.
void bind_performance(nb::module_& m, nb::class_<AircraftHandle>& aircraft);
void bind_predict(nb::module_& m, nb::class_<AircraftHandle>& aircraft);
void bind_fleet(nb::module_& m);
void bind_bluesky(nb::module_& m);
void bind_ensemble(nb::module_& m);
void bind_real_flights(nb::module_& m, nb::class_<AircraftHandle>& aircraft);

}  // namespace badatp::py
