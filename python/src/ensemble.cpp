// badatp._badatp: many whole-flight predictions in one call (badatp.ensemble's chunks): per
// prediction an aircraft, a distance or a flight plan, and the member's perturbations of mass, ΔT,
// wind and the schedule's speeds. Each prediction is the core's predict() of its inputs alone, so a
// prediction's result does not depend on which chunk, process or order computes it.
#include <nanobind/stl/string.h>
#include <nanobind/stl/tuple.h>
#include <nanobind/stl/vector.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <tuple>
#include <type_traits>
#include <variant>
#include <vector>

#include "badatp/loader/error.hpp"
#include "badatp/loader/flight_plan_reader.hpp"
#include "badatp/lateral/route_prediction.hpp"
#include "badatp/flight/setup.hpp"
#include "badatp/flight/trajectory.hpp"
#include "badatp/model/units.hpp"
#include "flight_setup.hpp"

namespace badatp::py {

namespace {

using nb::literals::operator""_a;
using F64 = nb::ndarray<const double, nb::ndim<1>, nb::c_contig, nb::device::cpu>;
using I32 = nb::ndarray<const std::int32_t, nb::ndim<1>, nb::c_contig, nb::device::cpu>;

/// The per-prediction inputs (one array each, NaN: not given).
struct Inputs {
  const std::int32_t *aircraft, *plan;
  const double *cruise_fl, *distance_nm, *mass_kg, *isa_dev_K, *tailwind_kt, *wind_from_deg, *wind_speed_kt;
  const double *d_mass_kg, *d_mass_rel, *d_isa_K, *d_wind_u_kt, *d_wind_v_kt, *d_wind_rot_deg, *d_cas_kt, *d_mach;
};

/// What one prediction gives (NaN where the prediction failed or the value does not apply).
struct Outcome {
  double time_s = NAN, fuel_kg = NAN, toc_s = NAN, toc_dist_m = NAN, tod_s = NAN, tod_dist_m = NAN, distance_m = NAN;
  double cruise_fl = NAN, landing_error_m = NAN, climb_time_s = NAN, climb_fuel_kg = NAN, cruise_time_s = NAN,
         cruise_fuel_kg = NAN, descent_time_s = NAN, descent_fuel_kg = NAN;
  double mass_kg = NAN, isa_dev_K = NAN, tailwind_kt = NAN, wind_from_deg = NAN, wind_speed_kt = NAN;
  double cas_offset_kt = NAN, mach_offset = NAN, requested_cruise_fl = NAN;
  bool ceiling_limited = false, level_lowered = false;
  std::int32_t constraints_missed = 0, holdings = 0;
  std::string error, note;
  std::vector<Sample> samples;
};

[[noreturn]] void bad(const std::string& what) { throw std::invalid_argument(what); }

/// The member's take-off mass: the base (the row's or the plan's, else m_ref; in the OPF's envelope,
/// else the core's message) plus delta_kg plus rel × the base, clipped to the envelope.
double member_mass(const AircraftModel& ac, double base_kg, double delta_kg, double rel) {
  if (const std::string e = mass_range_error(ac, base_kg); !e.empty()) bad("mass_kg: " + e);
  if (delta_kg == 0.0 && rel == 0.0) return base_kg;
  return std::clamp(base_kg + delta_kg + rel * base_kg, ac.opf.m_min_t * units::tonne, ac.opf.m_max_t * units::tonne);
}

/// The APF's V1, V2 and M of every phase shifted by the member's offsets (none when both are 0, so
/// that a member without offsets is the plain prediction).
void offset_speeds(const AircraftModel& ac, double d_cas_kt, double d_mach, FlightRequest& in) {
  if (d_cas_kt == 0.0 && d_mach == 0.0) return;
  const ApfSpeeds& s = ac.apf.nominal();
  const auto set = [&](SpeedOverride& o, double v1, double v2, double m, const char* phase) {
    o = {v1 + d_cas_kt, v2 + d_cas_kt, m + d_mach};
    if (!(o.v1_kt > 0 && o.v2_kt > 0 && o.mach > 0))
      bad(std::string("speed offsets: the ") + phase + " schedule's V1/V2/M would not be positive (" + num_text(o.v1_kt) + " kt, " +
          num_text(o.v2_kt) + " kt, M" + num_text(o.mach) + ")");
  };
  set(in.climb_speeds, s.v_cl1_kt, s.v_cl2_kt, s.m_cl, "climb");
  set(in.cruise_speeds, s.v_cr1_kt, s.v_cr2_kt, s.m_cr, "cruise");
  set(in.descent_speeds, s.v_des1_kt, s.v_des2_kt, s.m_des, "descent");
}

/// The member's uniform wind on a route: the base wind turned by `rot_deg`, plus an error vector
/// (u east, v north) [kt]. Unchanged (bit for bit) when all three are 0.
std::optional<UniformWind> member_wind(std::optional<UniformWind> base, double rot_deg, double u_kt, double v_kt) {
  if (rot_deg == 0.0 && u_kt == 0.0 && v_kt == 0.0) return base;
  const UniformWind b = base.value_or(UniformWind{});
  const double from = (b.from_deg + rot_deg) * units::deg;
  // The vector the wind blows towards (from + 180°), east and north components [m/s].
  const double east = -b.speed_mps * std::sin(from) + units::kt_to_mps(u_kt);
  const double north = -b.speed_mps * std::cos(from) + units::kt_to_mps(v_kt);
  UniformWind w;
  w.speed_mps = std::hypot(east, north);
  w.from_deg = w.speed_mps > 0 ? std::fmod(std::atan2(-east, -north) / units::deg + 360.0, 360.0) : 0.0;
  return w;
}

void fill(const Prediction& p, Outcome& r, bool keep_samples) {
  // The landing's time, fuel and distance (the last sample's, as Prediction.total and the tools).
  const Sample& last = p.samples.back();
  r.time_s = last.t_s;
  r.fuel_kg = last.fuel_kg;
  r.distance_m = last.dist_m;
  r.toc_s = p.toc_t_s;
  r.toc_dist_m = p.toc_dist_m;
  r.tod_s = p.tod_t_s;
  r.tod_dist_m = p.tod_dist_m;
  r.cruise_fl = p.cruise_h_m / (100.0 * units::ft);
  r.landing_error_m = p.landing_error_m;
  r.climb_time_s = p.climb.time_s;
  r.climb_fuel_kg = p.climb.fuel_kg;
  r.cruise_time_s = p.cruise.time_s;
  r.cruise_fuel_kg = p.cruise.fuel_kg;
  r.descent_time_s = p.descent.time_s;
  r.descent_fuel_kg = p.descent.fuel_kg;
  r.ceiling_limited = p.ceiling_limited;
  r.level_lowered = p.level_lowered;
  r.requested_cruise_fl = p.requested_cruise_h_m / (100.0 * units::ft);
  r.constraints_missed = static_cast<std::int32_t>(p.misses.size());
  r.holdings = static_cast<std::int32_t>(p.holdings.size());
  r.note = p.note;
  if (keep_samples) r.samples = p.samples;
}

using Plan = std::variant<LoadedFlightPlan, std::string>;  // parsed, or why not

/// What every prediction of a call shares.
struct Options {
  AtmosphereModel model = AtmosphereModel::Bada37;
  double dt = 1.0;
  bool reduced_power = true, expedited = false, keep_samples = false;
};

/// The checks of a row's wind that the request cannot make (the two columns of a wind from a
/// direction come together) and of infinite inputs.
void check_row(const Inputs& x, std::size_t i) {
  const double from = x.wind_from_deg[i], speed = x.wind_speed_kt[i];
  if (std::isnan(from) != std::isnan(speed)) bad("wind_from_deg and wind_speed_kt: give both or neither");
  for (const double v : {x.cruise_fl[i], x.distance_nm[i], x.mass_kg[i], x.isa_dev_K[i], x.tailwind_kt[i], from, speed})
    if (std::isinf(v)) bad("an input is infinite");
}

/// The member's request on a flight plan `fp` (a copy the member's values are written into): the
/// row's level, mass, ΔT and wind over the plan's, perturbed by the member.
void plan_member(const AircraftModel& ac, const Inputs& x, std::size_t i, FlightPlan& fp, FlightRequest& rq) {
  if (!std::isnan(x.tailwind_kt[i])) bad("tailwind_kt: not with a flight_plan (give wind_from_deg and wind_speed_kt)");
  rq.plan = &fp;
  rq.distance_nm = x.distance_nm[i];
  rq.cruise_fl = x.cruise_fl[i];
  const double base = !std::isnan(x.mass_kg[i]) ? x.mass_kg[i] : fp.mass_kg > 0 ? fp.mass_kg : reference_mass_kg(ac);
  rq.mass_kg = member_mass(ac, base, x.d_mass_kg[i], x.d_mass_rel[i]);
  rq.isa_dev_K = (!std::isnan(x.isa_dev_K[i]) ? x.isa_dev_K[i] : fp.isa_dev_K) + x.d_isa_K[i];
  std::optional<UniformWind> w = fp.wind;
  if (!std::isnan(x.wind_from_deg[i])) w = UniformWind{x.wind_from_deg[i], units::kt_to_mps(x.wind_speed_kt[i])};
  rq.wind = member_wind(w, x.d_wind_rot_deg[i], x.d_wind_u_kt[i], x.d_wind_v_kt[i]);
}

/// The member's request over a distance: the row's level, mass, ΔT and tailwind, perturbed; returns
/// the tailwind [kt].
double distance_member(const AircraftModel& ac, const Inputs& x, std::size_t i, FlightRequest& rq) {
  if (!std::isnan(x.wind_from_deg[i])) bad("wind_from_deg: a wind from a direction needs a flight_plan (give tailwind_kt)");
  rq.distance_nm = x.distance_nm[i];
  if (!std::isnan(x.cruise_fl[i]) && !(x.cruise_fl[i] > 0))
    bad("cruise_fl must be positive, got " + num_text(x.cruise_fl[i]) + " (not given: the highest reachable)");
  rq.cruise_fl = x.cruise_fl[i];
  rq.mass_kg = member_mass(ac, !std::isnan(x.mass_kg[i]) ? x.mass_kg[i] : reference_mass_kg(ac), x.d_mass_kg[i],
                           x.d_mass_rel[i]);
  rq.isa_dev_K = (std::isnan(x.isa_dev_K[i]) ? 0.0 : x.isa_dev_K[i]) + x.d_isa_K[i];
  const double tail_kt = (std::isnan(x.tailwind_kt[i]) ? 0.0 : x.tailwind_kt[i]) + x.d_wind_u_kt[i];
  if (!std::isnan(x.tailwind_kt[i]) || x.d_wind_u_kt[i] != 0.0) rq.tailwind = WindProfile::constant(units::kt_to_mps(tail_kt));
  return tail_kt;
}

/// The member's inputs in its outcome (a member that fails in the predictor keeps them, to be flown
/// again; a rejected row has none).
void record_member(const FlightSetup& s, double tailwind_kt, Outcome& r) {
  r.mass_kg = s.intent.takeoff_mass_kg;
  r.isa_dev_K = s.env.atmosphere.dT_isa_K;
  if (s.plan) {
    r.wind_from_deg = s.plan->wind ? s.plan->wind->from_deg : 0.0;
    r.wind_speed_kt = s.plan->wind ? s.plan->wind->speed_mps / units::kt : 0.0;
  } else {
    r.tailwind_kt = tailwind_kt;
  }
}

/// One prediction: the member's request set up by the core (setup_flight()), the core's predict(),
/// the outcome. A flight plan's field errors name the plan's file, line and column.
void predict_one(const std::vector<AircraftHandle>& acs, const std::vector<Plan>& plans, const Inputs& x, std::size_t i,
                 const Options& o, Outcome& r) {
  const AircraftHandle& h = acs.at(static_cast<std::size_t>(x.aircraft[i]));
  const AircraftModel& ac = *h.model;
  check_row(x, i);
  FlightRequest rq;
  rq.model = o.model;
  rq.reduced_power = o.reduced_power;
  rq.expedited_descent = o.expedited;
  // (without samples asked for, only the phase ends' are built: the outcome reads the last)
  rq.samples = o.keep_samples ? SampleOutput::EveryStep : SampleOutput::PhaseEnds;
  offset_speeds(ac, x.d_cas_kt[i], x.d_mach[i], rq);
  r.cas_offset_kt = x.d_cas_kt[i];
  r.mach_offset = x.d_mach[i];
  const LoadedFlightPlan* lp = nullptr;
  FlightPlan fp;
  double tail_kt = NAN;
  if (x.plan[i] >= 0) {
    const Plan& pl = plans.at(static_cast<std::size_t>(x.plan[i]));
    if (const std::string* why = std::get_if<std::string>(&pl)) bad(*why);
    lp = &std::get<LoadedFlightPlan>(pl);
    fp = lp->plan;
    plan_member(ac, x, i, fp, rq);
  } else {
    tail_kt = distance_member(ac, x, i, rq);
  }
  const FlightSetup setup = setup_flight(ac, rq);
  record_member(setup, tail_kt, r);
  Prediction p;
  try {
    p = predict(ac, *h.globals, setup, o.dt);
  } catch (const FlightPlanError& e) {
    const TextPosition at = lp->position_of(e.field());
    std::string where = lp->file;
    if (at.line > 0) where += ":" + std::to_string(at.line) + ":" + std::to_string(at.column);
    throw std::invalid_argument(where + ": flight plan field '" + e.field() + "': " + e.what());
  }
  fill(p, r, o.keep_samples);
}

/// The data of column `key`: a contiguous 1-D array of exactly T (no conversion, so the pointer is
/// the caller's array; `keep` holds a reference to it while the GIL is released).
template <class T>
const T* data_of(nb::dict d, const char* key, std::vector<nb::object>& keep) {
  if (!d.contains(key)) throw nb::key_error(key);
  nb::object a = d[key];
  nb::ndarray<const T, nb::ndim<1>, nb::c_contig, nb::device::cpu> v;
  if (!nb::try_cast(a, v, false))
    throw nb::type_error((std::string("_predict_batch: column ") + key + " must be a contiguous 1-D array of " +
                          (std::is_same_v<T, double> ? "float64" : "int32"))
                             .c_str());
  keep.push_back(a);
  return v.data();
}

template <class T, class F>
nb::object out(const std::vector<Outcome>& rs, F&& f) {
  std::vector<T> v(rs.size());
  for (std::size_t i = 0; i < rs.size(); ++i) v[i] = static_cast<T>(f(rs[i]));
  return to_numpy(std::move(v), {rs.size()});
}

/// The columns of a call as the per-prediction inputs (each a contiguous 1-D array of n; `keep`
/// holds them while the GIL is released), the indices checked.
Inputs inputs_of(nb::dict columns, std::size_t n_aircraft, std::size_t n_plans, std::vector<nb::object>& keep, std::size_t& n) {
  n = nb::len(nb::object(columns["aircraft"]));
  for (auto [k, v] : columns)
    if (nb::len(v) != n) throw nb::value_error(("_predict_batch: column " + nb::cast<std::string>(k) + " has another length").c_str());
  const auto f64 = [&](const char* k) { return data_of<double>(columns, k, keep); };
  const Inputs x{data_of<std::int32_t>(columns, "aircraft", keep), data_of<std::int32_t>(columns, "plan", keep),
                 f64("cruise_fl"),   f64("distance_nm"), f64("mass_kg"),     f64("isa_dev_K"),   f64("tailwind_kt"),
                 f64("wind_from_deg"), f64("wind_speed_kt"), f64("d_mass_kg"), f64("d_mass_rel"),  f64("d_isa_K"),
                 f64("d_wind_u_kt"), f64("d_wind_v_kt"), f64("d_wind_rot_deg"), f64("d_cas_kt"), f64("d_mach")};
  for (std::size_t i = 0; i < n; ++i)
    if (x.aircraft[i] < 0 || static_cast<std::size_t>(x.aircraft[i]) >= n_aircraft || x.plan[i] < -1 ||
        x.plan[i] >= static_cast<std::int32_t>(n_plans))
      throw nb::index_error("_predict_batch: an aircraft or plan index out of range");
  return x;
}

/// Every prediction of a call (no GIL): the plans parsed once, then each prediction; an error is the
/// prediction's, which keeps the inputs set before it (a failed member can be flown again from them).
std::vector<Outcome> predict_all(const std::vector<AircraftHandle>& aircraft,
                                 const std::vector<std::tuple<std::string, std::string>>& plan_texts, const Inputs& x,
                                 std::size_t n, const Options& o) {
  std::vector<Outcome> rs(n);
  std::vector<Plan> plans;
  plans.reserve(plan_texts.size());
  for (const auto& [text, name] : plan_texts) {
    try {
      plans.emplace_back(parse_flight_plan(text, name));
    } catch (const std::exception& e) {
      plans.emplace_back(std::string(e.what()));
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    try {
      predict_one(aircraft, plans, x, i, o, rs[i]);
    } catch (const std::exception& e) {
      Outcome failed;
      failed.mass_kg = rs[i].mass_kg;
      failed.isa_dev_K = rs[i].isa_dev_K;
      failed.tailwind_kt = rs[i].tailwind_kt;
      failed.wind_from_deg = rs[i].wind_from_deg;
      failed.wind_speed_kt = rs[i].wind_speed_kt;
      failed.cas_offset_kt = x.d_cas_kt[i];
      failed.mach_offset = x.d_mach[i];
      rs[i] = std::move(failed);
      rs[i].error = e.what();
      if (rs[i].error.empty()) rs[i].error = "prediction failed";
    }
  }
  return rs;
}

/// The outcomes as a dict of arrays (and the samples concatenated, with the index of their prediction).
nb::dict outcome_dict(std::vector<Outcome>& rs, bool samples) {
  nb::dict d;
#define BADATP_OUT(name) d[#name] = out<double>(rs, [](const Outcome& r) { return r.name; })
  BADATP_OUT(time_s);
  BADATP_OUT(fuel_kg);
  BADATP_OUT(toc_s);
  BADATP_OUT(toc_dist_m);
  BADATP_OUT(tod_s);
  BADATP_OUT(tod_dist_m);
  BADATP_OUT(distance_m);
  BADATP_OUT(cruise_fl);
  BADATP_OUT(landing_error_m);
  BADATP_OUT(climb_time_s);
  BADATP_OUT(climb_fuel_kg);
  BADATP_OUT(cruise_time_s);
  BADATP_OUT(cruise_fuel_kg);
  BADATP_OUT(descent_time_s);
  BADATP_OUT(descent_fuel_kg);
  BADATP_OUT(mass_kg);
  BADATP_OUT(isa_dev_K);
  BADATP_OUT(tailwind_kt);
  BADATP_OUT(wind_from_deg);
  BADATP_OUT(wind_speed_kt);
  BADATP_OUT(cas_offset_kt);
  BADATP_OUT(mach_offset);
  BADATP_OUT(requested_cruise_fl);
#undef BADATP_OUT
  d["ceiling_limited"] = out<std::uint8_t>(rs, [](const Outcome& r) { return r.ceiling_limited; });
  d["level_lowered"] = out<std::uint8_t>(rs, [](const Outcome& r) { return r.level_lowered; });
  d["constraints_missed"] = out<std::int32_t>(rs, [](const Outcome& r) { return r.constraints_missed; });
  d["holdings"] = out<std::int32_t>(rs, [](const Outcome& r) { return r.holdings; });
  nb::list errors, notes;
  for (const Outcome& r : rs) {
    errors.append(r.error);
    notes.append(r.note);
  }
  d["error"] = errors;
  d["note"] = notes;
  if (samples) {
    std::vector<const std::vector<Sample>*> parts;
    std::vector<std::int32_t> index;
    for (std::size_t i = 0; i < rs.size(); ++i) {
      parts.push_back(&rs[i].samples);
      index.insert(index.end(), rs[i].samples.size(), static_cast<std::int32_t>(i));
    }
    nb::dict sm = sample_columns(parts, true);
    const std::size_t k = index.size();
    sm["prediction"] = to_numpy(std::move(index), {k});
    d["samples"] = sm;
  }
  return d;
}

nb::dict predict_batch(const std::vector<AircraftHandle>& aircraft,
                       const std::vector<std::tuple<std::string, std::string>>& plan_texts, nb::dict columns, double dt,
                       const std::string& model, bool reduced_power, bool expedited, bool samples) {
  finite(dt, "dt");
  if (!(dt > 0)) throw nb::value_error("dt must be positive");
  const Options o{parse_model(model), dt, reduced_power, expedited, samples};
  std::vector<nb::object> keep;  // the arrays read while the GIL is released
  std::size_t n = 0;
  const Inputs x = inputs_of(columns, aircraft.size(), plan_texts.size(), keep, n);
  std::vector<Outcome> rs;
  {
    nb::gil_scoped_release release;
    rs = predict_all(aircraft, plan_texts, x, n, o);
  }
  return outcome_dict(rs, samples);
}

}  // namespace

void bind_ensemble(nb::module_& m) {
  m.def("_predict_batch", &predict_batch, "aircraft"_a, "plans"_a, "columns"_a, "dt"_a = 1.0, "model"_a = "bada37",
        "reduced_power"_a = true, "expedited_descent"_a = false, "samples"_a = false,
        "Predict many whole flights in one call (badatp.ensemble's chunks; not a public API).\n\n"
        "aircraft: the Aircraft indexed by columns['aircraft']; plans: (JSON text, name) of the flight plans indexed\n"
        "by columns['plan'] (-1: a flight over distance_nm). columns: contiguous 1-D arrays of one length, int32\n"
        "'aircraft', 'plan' and float64 (NaN: not given) 'cruise_fl', 'distance_nm', 'mass_kg', 'isa_dev_K',\n"
        "'tailwind_kt', 'wind_from_deg', 'wind_speed_kt' and the member's perturbations 'd_mass_kg', 'd_mass_rel' (x the base mass), 'd_isa_K',\n"
        "'d_wind_u_kt', 'd_wind_v_kt' (east/north; along track without a plan), 'd_wind_rot_deg', 'd_cas_kt',\n"
        "'d_mach'. Returns a dict of arrays (NaN where a prediction failed; 'level_lowered' and 'requested_cruise_fl':\n"
        "a distance too short for the requested level, flown at the highest flight level that fits), 'error' and\n"
        "'note' (lists of str,\n"
        "'' when none) and with samples=True 'samples' (every prediction's samples concatenated, with the\n"
        "column 'prediction': the index of the prediction). The GIL is released while predicting.");
}

}  // namespace badatp::py
