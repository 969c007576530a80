// badatp._badatp: point performance over arrays of conditions (the batch kernel, badatp/arrays/batch.hpp)
// and the PTF/PTD text (badatp/loader/table_writer.hpp), as ptf-generator writes them.
#include <nanobind/stl/optional.h>
#include <nanobind/stl/string.h>

#include <Eigen/Core>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <optional>
#include <string>
#include <string_view>

#include "badatp/arrays/batch.hpp"
#include "badatp/loader/table_writer.hpp"
#include "badatp/model/performance_table.hpp"
#include "common.hpp"

namespace badatp::py {

namespace {

using nb::literals::operator""_a;

/// The outputs of a batch, one NumPy array each, all owned by one capsule around the batch.
nb::object batch_result(std::unique_ptr<PointBatch> b, const std::vector<std::size_t>& shape) {
  PointBatch* raw = b.release();
  nb::capsule owner(raw, [](void* p) noexcept { delete static_cast<PointBatch*>(p); });
  auto arr = [&](auto& a) {
    using T = std::remove_cv_t<std::remove_pointer_t<decltype(a.data())>>;
    nb::object o = nb::cast(nb::ndarray<nb::numpy, T>(a.data(), shape.size(), shape.data(), owner));
    return shape.empty() ? nb::object(o[nb::tuple()]) : o;
  };
  return result_type("PointPerformance")(arr(raw->vcas), arr(raw->vtas), arr(raw->mach), arr(raw->thrust_N),
                                         arr(raw->drag_N), arr(raw->fuel_kgps), arr(raw->rocd_mps), arr(raw->esf),
                                         arr(raw->cpow_red), arr(raw->config), arr(raw->T), arr(raw->p), arr(raw->rho),
                                         arr(raw->a));
}

nb::object point_performance_py(const AircraftHandle& ac, const std::string& phase, nb::handle h, nb::handle m,
                                nb::handle isa, const std::string& model) {
  const Phase ph = parse_phase(phase);
  const AtmosphereModel md = parse_model(model);
  const Broadcast b = broadcast({{"h_m", h}, {"mass_kg", m}, {"isa_dev_K", isa}});
  const View &vh = b.views[0], &vm = b.views[1], &vi = b.views[2];
  require_finite(vh, b.n, "h_m");
  for (std::size_t i = 0; i < b.n; ++i)
    if (!(vm[i] > 0.0 && std::isfinite(vm[i])))
      throw nb::value_error(("mass_kg must be positive and finite: element " + std::to_string(i) + " is " +
                             num_text(vm[i]))
                                .c_str());
  require_finite(vi, b.n, "isa_dev_K");
  auto out = std::make_unique<PointBatch>();
  const Eigen::Index n = static_cast<Eigen::Index>(b.n);
  {
    nb::gil_scoped_release release;
    out->h_m.resize(n);
    out->mass_kg.resize(n);
    for (Eigen::Index i = 0; i < n; ++i) {
      out->h_m[i] = vh[static_cast<std::size_t>(i)];
      out->mass_kg[i] = vm[static_cast<std::size_t>(i)];
    }
    // One ΔT_ISA per condition where they differ (the batch takes them per element).
    if (!vi.scalar() && n > 0) {
      out->isa_dev_K.resize(n);
      for (Eigen::Index i = 0; i < n; ++i) out->isa_dev_K[i] = vi[static_cast<std::size_t>(i)];
    }
    point_performance_batch(*ac.model, *ac.globals, ph, *out, Environment{n == 0 ? 0.0 : vi[0], md});
  }
  return batch_result(std::move(out), b.shape);
}

TableOptions table_options(const AircraftHandle& ac, double isa, const std::string& model, std::optional<double> lo,
                           std::optional<double> nom, std::optional<double> hi) {
  TableOptions o;
  o.env = Environment{finite(isa, "isa_dev_K"), parse_model(model)};
  auto mass = [](std::optional<double> m, const char* name) {
    if (!m) return 0.0;
    if (!(*m > 0.0 && std::isfinite(*m)))
      throw nb::value_error((std::string(name) + " must be a positive finite mass [kg], got " + num_text(*m)).c_str());
    return *m;
  };
  o.mass_low_kg = mass(lo, "mass_low_kg");
  o.mass_nominal_kg = mass(nom, "mass_nominal_kg");
  o.mass_high_kg = mass(hi, "mass_high_kg");
  const auto [l, n, h] = table_masses(ac.model->opf, o);
  (void)n;
  if (l > h)
    throw nb::value_error((ac.stem + ": low mass " + num_text(l) + " kg above high mass " + num_text(h) + " kg").c_str());
  return o;
}

const char* kTableArgs =
    "isa_dev_K: temperature deviation from ISA [K]; model: 'bada37' or 'pressure-altitude';\n"
    "mass_low_kg, mass_nominal_kg, mass_high_kg: the table's masses [kg] (None: 1.2 m_min rounded to kg, m_ref, m_max).";

}  // namespace

void bind_performance(nb::module_&, nb::class_<AircraftHandle>& aircraft) {
  static const std::string ptf_doc =
      std::string("The Performance Table File (BADA 3.7 section 6.6) as text, byte for byte what ptf-generator writes\n"
                  "with the same options. ") +
      kTableArgs + "\ndate: the header's creation date \"Mon DD YYYY\" (None: today's UTC date, as ptf-generator).";
  static const std::string ptd_doc =
      std::string("The Performance Table Data (BADA 3.7 section 6.7) as text, byte for byte what ptf-generator --ptd\n"
                  "writes with the same options. ") +
      kTableArgs;
  aircraft.def("point_performance", &point_performance_py, "phase"_a, "h_m"_a, "mass_kg"_a, "isa_dev_K"_a = 0.0,
               "model"_a = "bada37",
               nb::sig("def point_performance(self, phase: str, h_m: ArrayLike, mass_kg: ArrayLike, isa_dev_K: ArrayLike = 0.0, "
                       "model: str = 'bada37') -> PointPerformance"),
               "Point performance of phase 'climb', 'cruise' or 'descent' on the airline-procedure speed schedule at\n"
               "altitudes h_m [m] and masses mass_kg [kg] (> 0), as in the PTF/PTD (6.6 note j: max climb thrust with\n"
               "reduced power in climb, thrust = drag in cruise, descent thrust by h_des and configuration; field\n"
               "elevation 0). h_m, mass_kg and isa_dev_K [K] broadcast; the batch kernel evaluates every condition in\n"
               "one call, bit for bit the scalar C++ point_performance(), without the GIL.\n\n"
               "Returns PointPerformance of arrays of the broadcast shape: vcas, vtas [m/s], mach [-], thrust_N,\n"
               "drag_N [N], fuel_kgps [kg/s], rocd_mps [m/s], esf [-], cpow_red [-], config (int32: TO 0, IC 1, CR 2,\n"
               "AP 3, LD 4), T_K [K], p_Pa [Pa], rho_kgm3 [kg/m^3], a_mps [m/s]. ValueError for NaN or infinite\n"
               "altitudes or ΔT, masses that are not positive, an unknown phase or model.");
  aircraft.def(
      "ptf",
      [](const AircraftHandle& ac, double isa, const std::string& model, std::optional<double> lo,
         std::optional<double> nom, std::optional<double> hi, std::optional<std::string> date) {
        const TableOptions o = table_options(ac, isa, model, lo, nom, hi);
        std::string d = date ? *date : table_date_today();
        if (const std::string e = table_date_error(d); !e.empty()) throw nb::value_error(("date: " + e).c_str());
        nb::gil_scoped_release release;
        return format_ptf(*ac.model, performance_table(*ac.model, *ac.globals, o), TableHeader{d});
      },
      "isa_dev_K"_a = 0.0, "model"_a = "bada37", "mass_low_kg"_a = nb::none(), "mass_nominal_kg"_a = nb::none(),
      "mass_high_kg"_a = nb::none(), "date"_a = nb::none(),
      ptf_doc.c_str());
  aircraft.def(
      "ptd",
      [](const AircraftHandle& ac, double isa, const std::string& model, std::optional<double> lo,
         std::optional<double> nom, std::optional<double> hi) {
        const TableOptions o = table_options(ac, isa, model, lo, nom, hi);
        nb::gil_scoped_release release;
        return format_ptd(*ac.model, performance_table(*ac.model, *ac.globals, o));
      },
      "isa_dev_K"_a = 0.0, "model"_a = "bada37", "mass_low_kg"_a = nb::none(), "mass_nominal_kg"_a = nb::none(),
      "mass_high_kg"_a = nb::none(),
      ptd_doc.c_str());
}

}  // namespace badatp::py
