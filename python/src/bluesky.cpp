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
#include "badatp/arrays/numeric_eigen.hpp"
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

using num::Block;
using Mask = num::mask_t<Block>;

/// The inputs of a block of aircraft of one engine type (SI), and where their outputs go.
struct StateBlock {
  generic::Coefficients<Block> k;  ///< each aircraft's coefficients (its model's at the ΔT_ISA)
  Block h, vtas, vs, m, h_field;
  Mask mach_hold, hold_given;      ///< constant Mach in the ESF where given (else by the tropopause)
  const std::size_t* index;        ///< the aircraft's positions in the outputs
};

/// The performance of a block of aircraft of engine type E at their states (see the docstring of
/// _state_performance): the point composition generic::point_at() on the block, three times:
/// climb at max climb thrust and descent at descent thrust (control case (a) of 3.1, the tables'
/// rules) for vsmax/vsmin, and level flight (thrust = drag of the configuration's polar, capped at
/// the max cruise thrust: the trajectory's rules), each at the aircraft's TAS; the phase by the
/// vertical speed selects which gives thrust, drag and fuel flow.
template <EngineType E>
void evaluate_block(const StateBlock& b, double level_vs, StateOut& o) {
  using namespace generic;
  const Laws<Mask> laws = laws_at(b.k, b.h, b.m);
  const BasicAir<Block> air = atmosphere<num::Exact>(b.h, b.k.atm, laws.above_trop);
  const Mask moving = b.vtas > 0.0;
  const Speeds<Block> spd{b.vtas, num::select(moving, Block(tas_to_cas(b.vtas, air)), 0.0),
                          Block(tas_to_mach(b.vtas, air))};
  const Mask cas_law = (b.hold_given && !b.mach_hold) || (!b.hold_given && !laws.above_trop);
  PointQuery<Block, Mask> q{b.h, b.m, Block(b.h - b.h_field), laws, !cas_law, spd.vcas, spd.mach, b.vtas,
                            cas_law, num::constant_like(b.h, -1.0), 1.0, &air, &spd};
  const PointValues<Block> cl = point_at<Phase::Climb, SpeedLaw::ConstantCas, E, num::Exact, Control::Table>(b.k, q);
  const PointValues<Block> de = point_at<Phase::Descent, SpeedLaw::ConstantCas, E, num::Exact, Control::Table>(b.k, q);
  q.config = de.config;  // level flight at the descent rule's configuration (3.5 (b))
  const PointValues<Block> lv = point_at<Phase::Cruise, SpeedLaw::ConstantCas, E, num::Exact, Control::Flight>(b.k, q);
  const Block idle = idle_fuel_flow<E>(b.k.fuel, Block(b.h / units::ft));
  for (Eigen::Index j = 0; j < b.h.size(); ++j) {
    const std::size_t i = b.index[j];
    const std::int8_t phase = b.vs[j] > level_vs ? kClimb : b.vs[j] < -level_vs ? kDescent : kLevel;
    const PointValues<Block>& p = phase == kClimb ? cl : phase == kDescent ? de : lv;
    o.phase[i] = phase;
    o.config[i] = static_cast<std::int8_t>(phase == kClimb ? cl.config[j] : de.config[j]);
    o.vcas[i] = spd.vcas[j];
    const bool at_rest = !moving[j];  // no aerodynamic forces; idle fuel flow, no vertical speed
    o.mach[i] = at_rest ? 0.0 : spd.mach[j];
    o.esf[i] = at_rest ? 1.0 : cl.f.esf[j];
    o.thrust_N[i] = at_rest ? 0.0 : p.f.thrust_N[j];
    o.drag_N[i] = at_rest ? 0.0 : p.f.drag_N[j];
    o.fuel_kgps[i] = at_rest ? idle[j] : p.f.fuel_kgps[j];
    o.vsmax[i] = at_rest ? 0.0 : cl.f.rocd_mps[j];
    o.vsmin[i] = at_rest ? 0.0 : de.f.rocd_mps[j];
  }
}

/// The envelope of aircraft i (3.5, 5.2): V_min = C_Vmin V_stall of its configuration, V_max = min(VMO,
/// MMO) as CAS, h_max/act at its mass and ΔT_ISA, the longitudinal acceleration limit.
void envelope(const AircraftModel& ac, const Globals& gl, const Environment& env, double h, double m, std::size_t i,
              StateOut& o) {
  const Configuration c = static_cast<Configuration>(o.config[i]);
  o.vmin_cas[i] = badatp::min_speed_stall(ac.opf, gl, c, m);  // C_Vmin V_stall of the configuration (3.5)
  o.vmax_cas[i] = max_speed(ac.opf, h, env);                   // min(V_MO, M_MO) (3.5 (a))
  o.hmax_m[i] = max_altitude_m(ac.opf, m, env.dT_isa_K);       // h_max/act (3.5 (a))
  o.axmax[i] = gl.a_l_max_civ_fps2 * units::ft;                // 5.2
}

template <class T>
nb::object np1(std::vector<T>&& v) {
  const std::vector<std::size_t> shape{v.size()};
  return to_numpy(std::move(v), shape);
}

/// The outputs of all aircraft: those of each engine type in blocks of num::kBlockSize (each
/// aircraft's coefficients gathered into the block), then each one's envelope.
void compute(const std::vector<const AircraftHandle*>& models, const std::int32_t* idx, std::ptrdiff_t istride,
             const Broadcast& b, const std::vector<std::int8_t>& hold, const Environment& env, double level_vs,
             StateOut& out) {
  const std::size_t n = b.n;
  std::vector<generic::Coefficients<double>> ks;
  ks.reserve(models.size());
  for (const AircraftHandle* a : models) ks.push_back(generic::coefficients(*a->model, *a->globals, env));
  auto model_of = [&](std::size_t i) { return static_cast<std::size_t>(idx[static_cast<std::ptrdiff_t>(i) * istride]); };
  out.resize(n);
  for (const EngineType e : {EngineType::Jet, EngineType::Turboprop, EngineType::Piston}) {
    std::vector<std::size_t> group;
    for (std::size_t i = 0; i < n; ++i)
      if (models[model_of(i)]->model->opf.engine == e) group.push_back(i);
    for (std::size_t j0 = 0; j0 < group.size(); j0 += num::kBlockSize) {
      const Eigen::Index len = static_cast<Eigen::Index>(std::min<std::size_t>(num::kBlockSize, group.size() - j0));
      StateBlock s;
      s.index = group.data() + j0;
      generic::for_each_coefficient(s.k, ks.front(), [len](Block& d, const double&) { d.resize(len); });
      for (Block* x : {&s.h, &s.vtas, &s.vs, &s.m, &s.h_field}) x->resize(len);
      s.mach_hold.resize(len);
      s.hold_given.resize(len);
      for (Eigen::Index j = 0; j < len; ++j) {
        const std::size_t i = s.index[j];
        generic::for_each_coefficient(s.k, ks[model_of(i)], [j](Block& d, const double& v) { d[j] = v; });
        s.h[j] = b.views[0][i], s.vtas[j] = b.views[1][i], s.vs[j] = b.views[2][i], s.m[j] = b.views[3][i];
        s.h_field[j] = b.views[4][i];
        s.hold_given[j] = !hold.empty();
        s.mach_hold[j] = !hold.empty() && hold[i] != 0;
      }
      detail::with_engine(e, [&](auto en) { evaluate_block<decltype(en)::value>(s, level_vs, out); });
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    const AircraftHandle& a = *models[model_of(i)];
    envelope(*a.model, *a.globals, env, b.views[0][i], b.views[3][i], i, out);
  }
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
    compute(models, idx, istride, b, hold, env, level_vs, out);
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
