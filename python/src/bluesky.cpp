// badatp._badatp: performance at an aircraft's actual state (the BlueSky performance model
// badatp.bluesky), and the C++-side timing of the batch kernel (benchmarks/bench_python.py).
//
// _state_performance evaluates, element by element, what the core's generic functions of
// badatp/model/point.hpp, thrust.hpp, aerodynamics.hpp, fuel.hpp, envelope.hpp and configuration.hpp give
// at (model, h, TAS, vertical speed, mass): it composes them, it computes nothing of its own.
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include <Eigen/Core>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "badatp/arrays/batch.hpp"
#include "badatp/model/coefficients.hpp"
#include "badatp/model/configuration.hpp"
#include "badatp/model/envelope.hpp"
#include "badatp/model/point.hpp"
#include "common.hpp"

namespace badatp::py {

namespace {

using nb::literals::operator""_a;

/// The outputs of _state_performance, one value per aircraft (SI; CAS where the name says so).
struct StateOut {
  std::vector<double> thrust_N, drag_N, fuel_kgps, vcas, mach, esf, vmin_cas, vmax_cas, vsmin, vsmax, hmax_m, axmax;
  std::vector<std::int8_t> phase, config;
  void resize(std::size_t n) {
    for (auto* v : {&thrust_N, &drag_N, &fuel_kgps, &vcas, &mach, &esf, &vmin_cas, &vmax_cas, &vsmin, &vsmax, &hmax_m,
                    &axmax})
      v->resize(n);
    phase.resize(n);
    config.resize(n);
  }
};

constexpr std::int8_t kClimb = 0, kLevel = 1, kDescent = 2;  // badatp.PHASES: climb, cruise, descent

/// One aircraft's performance at its state (see the docstring of _state_performance).
template <EngineType E>
void evaluate(const generic::Coefficients<double>& k, const AircraftModel& ac, const Globals& gl, const Environment& env,
              double h, double vtas, double vs, double m, double h_field, int mach_hold, double level_vs,
              StateOut& o, std::size_t i) {
  using namespace generic;
  const Opf& opf = ac.opf;
  const Air air = atmosphere<num::Exact>(h, k.atm);
  const Laws<bool> laws = laws_at(k, h, m);
  const std::int8_t phase = vs > level_vs ? kClimb : vs < -level_vs ? kDescent : kLevel;
  const double h_agl = h - h_field;
  // Configuration (3.5 (b), 5.6, 5.7): the climb rule climbing, the descent rule level and descending.
  const double vmin_cr = min_speed_stall(opf, gl, Configuration::CR, m);
  const double vmin_ap = min_speed_stall(opf, gl, Configuration::AP, m);
  const double vcas = vtas > 0.0 ? tas_to_cas(vtas, air) : 0.0;
  const double cfg_des = descent_configuration(h_agl, vcas, vmin_cr, vmin_ap, k.h_max_ap_m, k.h_max_ld_m);
  const double cfg = phase == kClimb ? climb_configuration_of(k, h_agl) : cfg_des;
  const Configuration c = static_cast<Configuration>(static_cast<int>(cfg));
  o.phase[i] = phase;
  o.config[i] = static_cast<std::int8_t>(cfg);
  o.vmin_cas[i] = badatp::min_speed_stall(opf, gl, c, m);  // C_Vmin V_stall of the configuration (3.5)
  o.vmax_cas[i] = max_speed(opf, h, env);                   // min(V_MO, M_MO) (3.5 (a))
  o.hmax_m[i] = max_altitude_m(opf, m, env.dT_isa_K);       // h_max/act (3.5 (a))
  o.axmax[i] = k.a_l_max_mps2;                              // 5.2
  o.vcas[i] = vcas;
  if (!(vtas > 0.0)) {  // at rest: no aerodynamic forces; idle fuel flow, no vertical speed
    o.mach[i] = 0.0;
    o.esf[i] = 1.0;
    o.thrust_N[i] = o.drag_N[i] = 0.0;
    o.fuel_kgps[i] = idle_fuel_flow<E>(k.fuel, h / units::ft);
    o.vsmin[i] = o.vsmax[i] = 0.0;
    return;
  }
  const double mach = tas_to_mach(vtas, air);
  const bool cas_law = mach_hold < 0 ? !laws.above_trop : mach_hold == 0;
  const double esf = energy_share_constant_speed(mach, cas_law, !laws.above_trop, temperature_ratio(air, k.atm));
  o.mach[i] = mach;
  o.esf[i] = esf;
  // Control case (a) of 3.1: max climb thrust (vsmax) and the descent thrust of the configuration (vsmin).
  const Forces<double> cl = climb_at_speed<E>(k, laws, h, m, air, vtas, esf, 1.0);
  const Forces<double> de = descent_at_speed<E>(k, laws, h, m, air, vtas, esf, cfg_des, 1.0);
  o.vsmax[i] = cl.rocd_mps;
  o.vsmin[i] = de.rocd_mps;
  if (phase == kClimb) {
    o.thrust_N[i] = cl.thrust_N, o.drag_N[i] = cl.drag_N, o.fuel_kgps[i] = cl.fuel_kgps;
  } else if (phase == kDescent) {
    o.thrust_N[i] = de.thrust_N, o.drag_N[i] = de.drag_N, o.fuel_kgps[i] = de.fuel_kgps;
  } else {  // level flight (3.7.2): T = D of the configuration's polar, capped at (T_cruise)_MAX; cruise fuel flow
    const double d = descent_drag(k, cfg, m, air, vtas, 1.0);
    const double t = std::min(d, max_cruise_thrust(max_climb_thrust_at<E>(k, h, vtas), k.c_tcr));
    o.thrust_N[i] = t, o.drag_N[i] = d, o.fuel_kgps[i] = cruise_fuel_flow<E>(k.fuel, t, vtas / units::kt);
  }
}

template <class T>
nb::object np1(std::vector<T>&& v) {
  const std::vector<std::size_t> shape{v.size()};
  return to_numpy(std::move(v), shape);
}

nb::dict state_performance(const std::vector<const AircraftHandle*>& models,
                           nb::ndarray<const std::int32_t, nb::ndim<1>, nb::c_contig, nb::device::cpu> model,
                           nb::handle h, nb::handle vtas, nb::handle vs, nb::handle mass, double isa, nb::handle h_field,
                           nb::object mach_hold, double level_vs, const std::string& atm) {
  const AtmosphereModel md = parse_model(atm);
  const Environment env{finite(isa, "isa_dev_K"), md};
  if (!(level_vs >= 0.0 && std::isfinite(level_vs))) throw nb::value_error("level_vs_mps must be finite and >= 0");
  if (models.empty()) throw nb::value_error("models: at least one Aircraft");
  for (const AircraftHandle* a : models)
    if (a == nullptr) throw nb::type_error("models: Aircraft objects, not None");
  const Broadcast b = broadcast({{"h_m", h}, {"vtas_mps", vtas}, {"vs_mps", vs}, {"mass_kg", mass}, {"h_field_m", h_field}});
  const std::size_t n = b.n;
  if (b.shape.size() > 1) throw nb::value_error("the state arrays must be 1-D (one element per aircraft)");
  if (model.shape(0) != n && model.shape(0) != 1)
    throw nb::value_error(("model: " + std::to_string(model.shape(0)) + " indices for " + std::to_string(n) +
                           " aircraft").c_str());
  const char* names[] = {"h_m", "vtas_mps", "vs_mps", "mass_kg", "h_field_m"};
  for (int a = 0; a < 5; ++a) require_finite(b.views[static_cast<std::size_t>(a)], n, names[a]);
  const std::int32_t* idx = model.data();
  const std::ptrdiff_t istride = model.shape(0) == 1 ? 0 : 1;
  for (std::size_t i = 0; i < n; ++i) {
    const std::int32_t mi = idx[static_cast<std::ptrdiff_t>(i) * istride];
    if (mi < 0 || static_cast<std::size_t>(mi) >= models.size())
      throw nb::value_error(("model: element " + std::to_string(i) + " is " + std::to_string(mi) + ", not an index of " +
                             std::to_string(models.size()) + " models").c_str());
    if (!(b.views[3][i] > 0.0))
      throw nb::value_error(("mass_kg must be positive: element " + std::to_string(i) + " is " + num_text(b.views[3][i]))
                                .c_str());
  }
  std::vector<std::int8_t> hold;  // -1: by the tropopause
  if (!mach_hold.is_none()) {
    nb::object a = nb::module_::import_("numpy").attr("ascontiguousarray")(mach_hold, "dtype"_a = "int8");
    auto arr = nb::cast<nb::ndarray<const std::int8_t, nb::ndim<1>, nb::c_contig, nb::device::cpu>>(a);
    if (arr.shape(0) != n) throw nb::value_error("mach_hold: one flag per aircraft");
    hold.assign(arr.data(), arr.data() + n);
  }
  StateOut out;
  {
    nb::gil_scoped_release release;
    std::vector<generic::Coefficients<double>> ks;
    ks.reserve(models.size());
    for (const AircraftHandle* a : models) ks.push_back(generic::coefficients(*a->model, *a->globals, env));
    out.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t mi = static_cast<std::size_t>(idx[static_cast<std::ptrdiff_t>(i) * istride]);
      const AircraftHandle& a = *models[mi];
      detail::with_engine(a.model->opf.engine, [&](auto e) {
        evaluate<decltype(e)::value>(ks[mi], *a.model, *a.globals, env, b.views[0][i], b.views[1][i], b.views[2][i],
                                     b.views[3][i], b.views[4][i], hold.empty() ? -1 : (hold[i] != 0 ? 1 : 0), level_vs,
                                     out, i);
      });
    }
  }
  nb::dict d;
  d["phase"] = np1(std::move(out.phase));
  d["config"] = np1(std::move(out.config));
  d["thrust_N"] = np1(std::move(out.thrust_N));
  d["drag_N"] = np1(std::move(out.drag_N));
  d["fuel_kgps"] = np1(std::move(out.fuel_kgps));
  d["vcas_mps"] = np1(std::move(out.vcas));
  d["mach"] = np1(std::move(out.mach));
  d["esf"] = np1(std::move(out.esf));
  d["vmin_cas_mps"] = np1(std::move(out.vmin_cas));
  d["vmax_cas_mps"] = np1(std::move(out.vmax_cas));
  d["vsmin_mps"] = np1(std::move(out.vsmin));
  d["vsmax_mps"] = np1(std::move(out.vsmax));
  d["hmax_m"] = np1(std::move(out.hmax_m));
  d["axmax_mps2"] = np1(std::move(out.axmax));
  return d;
}

/// Seconds [s] of the fastest of `repeats` runs of the batch kernel over (h, m) as
/// Aircraft.point_performance runs it (inputs copied into a fresh PointBatch, scalar ΔT).
double time_batch(const AircraftHandle& ac, const std::string& phase, nb::handle h, nb::handle m, int repeats,
                  double isa) {
  const Phase ph = parse_phase(phase);
  const Broadcast b = broadcast({{"h_m", h}, {"mass_kg", m}});
  if (repeats < 1) throw nb::value_error("repeats must be >= 1");
  const Environment env{finite(isa, "isa_dev_K"), AtmosphereModel::Bada37};
  nb::gil_scoped_release release;
  double best = HUGE_VAL;
  const Eigen::Index n = static_cast<Eigen::Index>(b.n);
  for (int r = 0; r < repeats; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    auto out = std::make_unique<PointBatch>();
    out->h_m.resize(n);
    out->mass_kg.resize(n);
    for (Eigen::Index i = 0; i < n; ++i) {
      out->h_m[i] = b.views[0][static_cast<std::size_t>(i)];
      out->mass_kg[i] = b.views[1][static_cast<std::size_t>(i)];
    }
    point_performance_batch(*ac.model, *ac.globals, ph, *out, env);
    const auto t1 = std::chrono::steady_clock::now();
    best = std::min(best, std::chrono::duration<double>(t1 - t0).count());
  }
  return best;
}

}  // namespace

void bind_bluesky(nb::module_& m) {
  m.def("_state_performance", &state_performance, "models"_a, "model"_a, "h_m"_a, "vtas_mps"_a, "vs_mps"_a,
        "mass_kg"_a, "isa_dev_K"_a = 0.0, "h_field_m"_a = 0.0, "mach_hold"_a = nb::none(), "level_vs_mps"_a = 0.5,
        "atmosphere"_a = "bada37",
        "Performance at the actual state of aircraft i (badatp.bluesky): models[model[i]] at altitude h_m [m],\n"
        "TAS vtas_mps [m/s], vertical speed vs_mps [m/s], mass mass_kg [kg] (> 0), field elevation h_field_m [m]\n"
        "(configuration thresholds), ΔT isa_dev_K [K]. Phase: climb where vs > level_vs_mps, descent where\n"
        "vs < -level_vs_mps, else level. Configuration (3.5 (b)): the climb rule climbing, the descent rule level\n"
        "and descending. Thrust: max climb (climb), descent thrust of the configuration (descent), drag capped at\n"
        "the max cruise thrust (level); drag of the configuration's polar; fuel flow nominal/descent/cruise (3.9).\n"
        "Limits: vmin_cas_mps = C_Vmin V_stall of the configuration [m/s CAS], vmax_cas_mps = min(VMO, MMO)\n"
        "[m/s CAS], hmax_m = h_max/act [m], vsmax_mps/vsmin_mps = ROCD of the total-energy model at max climb\n"
        "thrust / descent thrust [m/s], axmax_mps2 = the 5.2 longitudinal limit [m/s^2]. ESF: constant Mach where\n"
        "mach_hold (None: at or above the tropopause), constant CAS elsewhere. TAS <= 0: thrust = drag = 0, idle\n"
        "fuel flow, vsmin = vsmax = 0. Returns a dict of 1-D arrays (phase, config: int8).");
  m.def("_time_batch", &time_batch, "aircraft"_a, "phase"_a, "h_m"_a, "mass_kg"_a, "repeats"_a = 10,
        "isa_dev_K"_a = 0.0,
        "Seconds [s] of the fastest of `repeats` runs of Aircraft.point_performance's batch kernel timed in C++.");
}

}  // namespace badatp::py
