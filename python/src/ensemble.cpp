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
  double cas_offset_kt = NAN, mach_offset = NAN;
  bool ceiling_limited = false;
  std::int32_t constraints_missed = 0, holdings = 0;
  std::string error, note;
  std::vector<Sample> samples;
};

[[noreturn]] void bad(const std::string& what) { throw std::invalid_argument(what); }

/// A take-off mass given (row or plan) must lie in the OPF's envelope; the member's (the base plus
/// delta_kg plus rel × the base) is clipped to it.
double member_mass(const AircraftModel& ac, double base_kg, double delta_kg, double rel) {
  const double lo = ac.opf.m_min_t * units::tonne, hi = ac.opf.m_max_t * units::tonne;
  if (!(base_kg >= lo && base_kg <= hi * (1 + 1e-12)))
    bad("mass_kg: " + num_text(base_kg) + " kg is outside [" + num_text(lo) + ", " + num_text(hi) + "] kg (m_min, m_max of " +
        ac.opf.actype + "'s OPF)");
  if (delta_kg == 0.0 && rel == 0.0) return base_kg;
  return std::clamp(base_kg + delta_kg + rel * base_kg, lo, hi);
}

/// The APF's V1, V2 and M of every phase shifted by the member's offsets (none when both are 0, so
/// that a member without offsets is the plain prediction).
void offset_speeds(const AircraftModel& ac, double d_cas_kt, double d_mach, Intent& in) {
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
  r.constraints_missed = static_cast<std::int32_t>(p.misses.size());
  r.holdings = static_cast<std::int32_t>(p.holdings.size());
  r.note = p.note;
  if (keep_samples) r.samples = p.samples;
}

using Plan = std::variant<LoadedFlightPlan, std::string>;  // parsed, or why not

/// One prediction: its inputs checked and turned into the core's, the core's predict(), the outcome.
void predict_one(const std::vector<AircraftHandle>& acs, const std::vector<Plan>& plans, const Inputs& x, std::size_t i,
                 AtmosphereModel model, double dt, bool reduced_power, bool expedited, bool keep_samples, Outcome& r) {
  const AircraftHandle& h = acs.at(static_cast<std::size_t>(x.aircraft[i]));
  const AircraftModel& ac = *h.model;
  Intent in;
  in.reduced_power = reduced_power;
  in.expedited_descent = expedited;
  FlightEnvironment env;
  env.atmosphere.model = model;
  const double fl = x.cruise_fl[i], dist = x.distance_nm[i], mass = x.mass_kg[i], isa = x.isa_dev_K[i];
  const double tail = x.tailwind_kt[i], from = x.wind_from_deg[i], speed = x.wind_speed_kt[i];
  offset_speeds(ac, x.d_cas_kt[i], x.d_mach[i], in);
  r.cas_offset_kt = x.d_cas_kt[i];
  r.mach_offset = x.d_mach[i];
  if (std::isnan(from) != std::isnan(speed)) bad("wind_from_deg and wind_speed_kt: give both or neither");
  if (!std::isnan(from) && !(from >= 0 && from <= 360)) bad("wind_from_deg must be within 0 ... 360 deg, got " + num_text(from));
  if (!std::isnan(speed) && !(speed >= 0)) bad("wind_speed_kt must be >= 0, got " + num_text(speed));
  for (const double v : {fl, dist, mass, isa, tail, from, speed})
    if (std::isinf(v)) bad("an input is infinite");
  Prediction p;
  if (x.plan[i] >= 0) {
    const Plan& pl = plans.at(static_cast<std::size_t>(x.plan[i]));
    if (const std::string* why = std::get_if<std::string>(&pl)) bad(*why);
    const LoadedFlightPlan& lp = std::get<LoadedFlightPlan>(pl);
    FlightPlan fp = lp.plan;
    if (!std::isnan(dist)) bad("distance_nm: not with a flight_plan (its route gives the distance)");
    if (!std::isnan(tail)) bad("tailwind_kt: not with a flight_plan (give wind_from_deg and wind_speed_kt)");
    if (!std::isnan(fl)) {
      if (!(fl > 0)) bad("cruise_fl: a flight plan needs a positive cruise flight level, got " + num_text(fl));
      fp.cruise_h_m = units::fl_to_m(fl);
    }
    fp.mass_kg = member_mass(ac, !std::isnan(mass) ? mass : fp.mass_kg > 0 ? fp.mass_kg : ac.opf.m_ref_t * units::tonne,
                             x.d_mass_kg[i], x.d_mass_rel[i]);
    if (!std::isnan(isa)) fp.isa_dev_K = isa;
    fp.isa_dev_K += x.d_isa_K[i];
    if (!std::isnan(from)) fp.wind = UniformWind{from, units::kt_to_mps(speed)};
    fp.wind = member_wind(fp.wind, x.d_wind_rot_deg[i], x.d_wind_u_kt[i], x.d_wind_v_kt[i]);
    r.mass_kg = fp.mass_kg;
    r.isa_dev_K = fp.isa_dev_K;
    r.wind_from_deg = fp.wind ? fp.wind->from_deg : 0.0;
    r.wind_speed_kt = fp.wind ? fp.wind->speed_mps / units::kt : 0.0;
    try {
      p = predict(ac, *h.globals, fp, in, env, dt);
    } catch (const FlightPlanError& e) {
      const TextPosition at = lp.position_of(e.field());
      std::string where = lp.file;
      if (at.line > 0) where += ":" + std::to_string(at.line) + ":" + std::to_string(at.column);
      throw std::invalid_argument(where + ": flight plan field '" + e.field() + "': " + e.what());
    }
  } else {
    if (std::isnan(dist)) bad("distance_nm or flight_plan: one of them is needed");
    if (!(dist > 0)) bad("distance_nm must be positive, got " + num_text(dist));
    if (!std::isnan(from)) bad("wind_from_deg: a wind from a direction needs a flight_plan (give tailwind_kt)");
    in.distance_m = dist * units::nm;
    if (!std::isnan(fl) && !(fl > 0)) bad("cruise_fl must be positive, got " + num_text(fl) + " (not given: the highest reachable)");
    in.cruise_h_m = std::isnan(fl) ? -1.0 : units::fl_to_m(fl);
    in.takeoff_mass_kg = member_mass(ac, !std::isnan(mass) ? mass : ac.opf.m_ref_t * units::tonne, x.d_mass_kg[i], x.d_mass_rel[i]);
    env.atmosphere.dT_isa_K = (std::isnan(isa) ? 0.0 : isa) + x.d_isa_K[i];
    const double tail_kt = (std::isnan(tail) ? 0.0 : tail) + x.d_wind_u_kt[i];
    if (!std::isnan(tail) || x.d_wind_u_kt[i] != 0.0) env.wind = WindProfile::constant(units::kt_to_mps(tail_kt));
    r.mass_kg = in.takeoff_mass_kg;
    r.isa_dev_K = env.atmosphere.dT_isa_K;
    r.tailwind_kt = tail_kt;
    p = predict(ac, *h.globals, in, env, dt);
  }
  fill(p, r, keep_samples);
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

}  // namespace

void bind_ensemble(nb::module_& m) {
  m.def(
      "_predict_batch",
      [](const std::vector<AircraftHandle>& aircraft, const std::vector<std::tuple<std::string, std::string>>& plan_texts,
         nb::dict columns, double dt, const std::string& model, bool reduced_power, bool expedited, bool samples) {
        finite(dt, "dt");
        if (!(dt > 0)) throw nb::value_error("dt must be positive");
        const AtmosphereModel atm = parse_model(model);
        const std::size_t n = nb::len(nb::object(columns["aircraft"]));
        // Every column is a contiguous 1-D array of n (badatp.ensemble makes them so).
        for (auto [k, v] : columns)
          if (nb::len(v) != n) throw nb::value_error(("_predict_batch: column " + nb::cast<std::string>(k) + " has another length").c_str());
        std::vector<nb::object> keep;  // the arrays read while the GIL is released
        const auto f64 = [&](const char* k) { return data_of<double>(columns, k, keep); };
        const Inputs x{data_of<std::int32_t>(columns, "aircraft", keep), data_of<std::int32_t>(columns, "plan", keep),
                       f64("cruise_fl"),   f64("distance_nm"), f64("mass_kg"),     f64("isa_dev_K"),   f64("tailwind_kt"),
                       f64("wind_from_deg"), f64("wind_speed_kt"), f64("d_mass_kg"), f64("d_mass_rel"),  f64("d_isa_K"),
                       f64("d_wind_u_kt"), f64("d_wind_v_kt"), f64("d_wind_rot_deg"), f64("d_cas_kt"), f64("d_mach")};
        for (std::size_t i = 0; i < n; ++i)
          if (x.aircraft[i] < 0 || static_cast<std::size_t>(x.aircraft[i]) >= aircraft.size() || x.plan[i] < -1 ||
              x.plan[i] >= static_cast<std::int32_t>(plan_texts.size()))
            throw nb::index_error("_predict_batch: an aircraft or plan index out of range");
        std::vector<Outcome> rs(n);
        {
          nb::gil_scoped_release release;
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
              predict_one(aircraft, plans, x, i, atm, dt, reduced_power, expedited, samples, rs[i]);
            } catch (const std::exception& e) {
              // The member's inputs stay (those set before the error: a failed member can be flown
              // again from them); its results go.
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
        }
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
#undef BADATP_OUT
        d["ceiling_limited"] = out<std::uint8_t>(rs, [](const Outcome& r) { return r.ceiling_limited; });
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
          for (std::size_t i = 0; i < n; ++i) {
            parts.push_back(&rs[i].samples);
            index.insert(index.end(), rs[i].samples.size(), static_cast<std::int32_t>(i));
          }
          nb::dict s = sample_columns(parts, true);
          const std::size_t k = index.size();
          s["prediction"] = to_numpy(std::move(index), {k});
          d["samples"] = s;
        }
        return d;
      },
      "aircraft"_a, "plans"_a, "columns"_a, "dt"_a = 1.0, "model"_a = "bada37", "reduced_power"_a = true,
      "expedited_descent"_a = false, "samples"_a = false,
      "Predict many whole flights in one call (badatp.ensemble's chunks; not a public API).\n\n"
      "aircraft: the Aircraft indexed by columns['aircraft']; plans: (JSON text, name) of the flight plans indexed\n"
      "by columns['plan'] (-1: a flight over distance_nm). columns: contiguous 1-D arrays of one length, int32\n"
      "'aircraft', 'plan' and float64 (NaN: not given) 'cruise_fl', 'distance_nm', 'mass_kg', 'isa_dev_K',\n"
      "'tailwind_kt', 'wind_from_deg', 'wind_speed_kt' and the member's perturbations 'd_mass_kg', 'd_mass_rel' (x the base mass), 'd_isa_K',\n"
      "'d_wind_u_kt', 'd_wind_v_kt' (east/north; along track without a plan), 'd_wind_rot_deg', 'd_cas_kt',\n"
      "'d_mach'. Returns a dict of arrays (NaN where a prediction failed), 'error' and 'note' (lists of str,\n"
      "'' when none) and with samples=True 'samples' (every prediction's samples concatenated, with the\n"
      "column 'prediction': the index of the prediction). The GIL is released while predicting.");
}

}  // namespace badatp::py
