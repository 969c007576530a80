// Envelope sweep property test: point performance over the whole envelope of every demo model and
// the manual's A306 (data/), so that no corner of the envelope yields NaN, a negative fuel flow or a
// silently wrong configuration.
//
// Grid: altitude 0 … h_MO in 500 ft steps (and h_MO itself) × ΔT_ISA −30 … +30 K in 10 K steps ×
// mass m_min, m_ref, m_max × climb, cruise, descent (point_performance on the APF schedules) × both
// atmosphere models (Bada37, PressureAltitude).
//
// Fails on: a non-finite quantity; thrust < 0 (except descent thrust from a negative C_Tdes of
// the OPF, which is data: counted), drag ≤ 0, fuel flow < 0; a schedule that breaks the
// monotonic rule below; a buffet root that is not a root, or a NaN where the cubic has a root.
// Counts and prints (does not fail on): scheduled CAS below V_min (min_speed) or above VMO/MMO
// (max_speed) — the APF speeds are not guaranteed inside the envelope at every mass/ΔT/altitude.
//
// Monotonic rule (notes of 4.1 and 4.3, the "top-down" cap of band_speed_kt): each CAS band is capped
// by every band above it, so on the CAS part of the climb and the descent schedules (below the
// crossover altitude) the CAS is non-decreasing with altitude — in climb the speed never drops as the
// aircraft climbs, in descent it never rises as the aircraft descends. Above the crossover the
// schedule holds Mach, so CAS falls with altitude and TAS falls up to the tropopause: TAS is not
// monotonic and is not checked. At the crossover itself the Mach law takes over at CAS ≈ V2, so the
// CAS just above the crossover is not above the CAS just below it (checked with 1e-9 relative slack).
// The cruise schedule (4.2) has no such rule (band_speed_kt with monotonic = false) and is not checked.
#include <catch2/catch.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "badatp/badatp.hpp"
#include "badatp/loader.hpp"
#include "support/demo.hpp"

using namespace badatp;

namespace {

using test::Model;
std::vector<Model> sweep_models() { return test::demo_and_a306_models(); }


std::vector<double> altitudes_ft(const Opf& opf) {
  std::vector<double> h;
  for (double ft = 0; ft < opf.h_mo_ft; ft += 500) h.push_back(ft);
  h.push_back(opf.h_mo_ft);
  return h;
}

struct Where {
  std::string text;
  int count = 0;
};

/// Counts of flagged points by (model, phase, kind), with the first example of each.
struct Flags {
  std::map<std::string, Where> by_key;
  long total = 0;
  void add(const std::string& key, const std::string& example) {
    auto& w = by_key[key];
    if (w.count++ == 0) w.text = example;
    ++total;
  }
};

std::string at(const std::string& model, Phase ph, double h_ft, double dT, double m, AtmosphereModel am) {
  char buf[200];
  std::snprintf(buf, sizeof buf, "%s %s h=%.0f ft dT=%+.0f K m=%.0f kg %s", model.c_str(), to_string(ph), h_ft, dT, m,
                am == AtmosphereModel::Bada37 ? "Bada37" : "PressureAltitude");
  return buf;
}

}  // namespace

TEST_CASE("envelope sweep: every point finite and physical, schedules monotonic, buffet roots", "[sweep][envelope]") {
  const auto t0 = std::chrono::steady_clock::now();
  const auto models = sweep_models();
  REQUIRE(models.size() == 7);
  long points = 0, failures = 0, buffet_roots = 0, buffet_nan = 0;
  Flags flagged;
  std::vector<std::string> failed;  // first failures, printed
  auto fail = [&](const std::string& what) {
    if (failed.size() < 20) failed.push_back(what);
    ++failures;
  };
  const double dTs[] = {-30, -20, -10, 0, 10, 20, 30};
  const AtmosphereModel ams[] = {AtmosphereModel::Bada37, AtmosphereModel::PressureAltitude};
  const Phase phases[] = {Phase::Climb, Phase::Cruise, Phase::Descent};
  for (const auto& M : models) {
    const Opf& opf = M.ac.opf;
    const double masses[] = {opf.m_min_t * units::tonne, opf.m_ref_t * units::tonne, opf.m_max_t * units::tonne};
    const auto hs = altitudes_ft(opf);
    for (AtmosphereModel am : ams)
      for (double dT : dTs) {
        const Environment env{dT, am};
        const Crossovers x = schedule_crossovers(M.ac, env);
        for (double m : masses) {
          for (Phase ph : phases) {
            double prev_cas = -1, prev_h = 0;
            bool prev_mach = false;
            for (double h_ft : hs) {
              const double h = units::ft_to_m(h_ft);
              const PointPerformance p = point_performance(M.ac, M.gl, ph, h, m, env);
              ++points;
              const std::string where = at(M.name, ph, h_ft, dT, m, am);
              const double v[] = {p.air.T, p.air.p, p.air.rho, p.air.a, p.vtas, p.vcas, p.mach, p.thrust_N, p.drag_N,
                                  p.fuel_kgps, p.esf, p.cpow_red, p.rocd_mps, p.max_cruise_thrust_N, p.tdc_N(),
                                  p.gamma_rad()};
              static const char* const names[] = {"T", "p", "rho", "a", "TAS", "CAS", "Mach", "thrust", "drag",
                                                  "fuel flow", "ESF", "C_pow,red", "ROCD", "max cruise thrust",
                                                  "TDC", "gamma"};
              for (std::size_t i = 0; i < sizeof v / sizeof v[0]; ++i)
                if (!std::isfinite(v[i])) fail(where + ": " + names[i] + " not finite");
              if (!(p.thrust_N >= 0)) {
                // Descent thrust is C_Tdes × T_max,climb (eq. 3.7-9 … 3.7-12). A negative coefficient
                // in the OPF (the demo BZJT__ has C_Tdes,high = −0.1861 above h_des = 38,290 ft) gives a
                // negative thrust; EUROCONTROL's own BZJT__.PTD prints it (−1010 N at FL390), so it is
                // data, counted here, not a failure. Any other negative thrust fails.
                double ct = 1;
                if (ph == Phase::Descent) {
                  if (h > descent_thrust_altitude_m(opf, M.gl)) ct = opf.ctdes_high;
                  else if (p.config == Configuration::AP) ct = opf.ctdes_app;
                  else if (p.config == Configuration::LD) ct = opf.ctdes_ld;
                  else ct = opf.ctdes_low;
                }
                if (ct < 0) flagged.add(M.name + " descent thrust < 0 from a negative C_Tdes in the OPF", where);
                else fail(where + ": thrust " + std::to_string(p.thrust_N) + " N < 0");
              }
              if (!(p.drag_N > 0)) fail(where + ": drag " + std::to_string(p.drag_N) + " N <= 0");
              if (!(p.fuel_kgps >= 0)) fail(where + ": fuel flow " + std::to_string(p.fuel_kgps) + " kg/s < 0");
              // Envelope: the scheduled speed within [V_min, min(VMO, MMO)] (counted, not failed).
              const double vmin = min_speed(opf, M.gl, p.config, m, h, env);
              const double vmax = max_speed(opf, h, env);
              if (std::isinf(vmin)) flagged.add(M.name + " " + to_string(ph) + " above buffet ceiling (V_min = inf)", where);
              else if (p.vcas < vmin * (1 - 1e-12)) flagged.add(M.name + " " + to_string(ph) + " CAS < V_min", where);
              if (p.vcas > vmax * (1 + 1e-12)) flagged.add(M.name + " " + to_string(ph) + " CAS > VMO/MMO", where);
              // Monotonic rule (see the file comment).
              if (ph != Phase::Cruise) {
                const double xover = ph == Phase::Climb ? x.climb_m : x.descent_m;
                const bool mach = h >= xover;
                if (prev_cas >= 0 && !prev_mach && p.vcas < prev_cas * (1 - 1e-9) && !mach)
                  fail(where + ": CAS " + std::to_string(units::mps_to_kt(p.vcas)) + " kt below the " +
                       std::to_string(units::mps_to_kt(prev_cas)) + " kt at " +
                       std::to_string(units::m_to_ft(prev_h)) + " ft (CAS schedule must be non-decreasing with altitude)");
                if (prev_cas >= 0 && !prev_mach && mach && p.vcas > prev_cas * (1 + 1e-9))
                  fail(where + ": CAS rises across the crossover");
                prev_cas = p.vcas;
                prev_h = h;
                prev_mach = mach;
              }
            }
          }
          // Buffet onset cubic k M^3 − C_Lbo M^2 + W/(S p 0.583) = 0 (eq. 3.6-6, App. B) at each altitude.
          if (opf.engine == EngineType::Jet && opf.c_lbo != 0 && opf.k_buffet != 0) {
            for (double h_ft : hs) {
              const double h = units::ft_to_m(h_ft);
              const double pr = atmosphere(h, env).p;
              const double k = opf.k_buffet, c = opf.c_lbo, a = m * constants::g0 / (opf.s_m2 * pr * 0.583);
              const double mb = buffet_onset_mach(opf, m, pr);
              // For k > 0 the cubic falls from a > 0 at M = 0 to its minimum at M* = 2 C_Lbo/(3k):
              // a positive root exists iff f(M*) <= 0.
              const double ms = 2 * c / (3 * k);
              const double fmin = k * ms * ms * ms - c * ms * ms + a;
              const std::string where = at(M.name, Phase::Cruise, h_ft, env.dT_isa_K, m, am);
              if (std::isnan(mb)) {
                ++buffet_nan;
                if (fmin < -1e-9 * a) fail(where + ": buffet_onset_mach NaN but the cubic has a root (f(M*) = " +
                                           std::to_string(fmin) + ")");
              } else {
                ++buffet_roots;
                const double f = k * mb * mb * mb - c * mb * mb + a;
                const double scale = std::max({k * mb * mb * mb, c * mb * mb, a});
                if (!(mb > 0 && mb <= ms * (1 + 1e-9))) fail(where + ": buffet Mach " + std::to_string(mb) + " not in (0, M*]");
                if (!(std::fabs(f) <= 1e-9 * scale))
                  fail(where + ": buffet Mach " + std::to_string(mb) + " residual " + std::to_string(f / scale));
              }
            }
          }
        }
      }
  }
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("envelope sweep: %ld points (7 models), %ld failures, %ld flagged envelope points; buffet: %ld roots "
              "checked, %ld NaN (above the buffet ceiling); %.2f s\n",
              points, failures, flagged.total, buffet_roots, buffet_nan, secs);
  for (const auto& [key, w] : flagged.by_key) std::printf("  flagged %6d x %s (first: %s)\n", w.count, key.c_str(), w.text.c_str());
  for (const auto& f : failed) std::printf("  FAIL %s\n", f.c_str());
  CHECK(failures == 0);
  CHECK(points > 50000);
}

TEST_CASE("below_buffet_onset_equals_the_comparison_with_the_roots", "[envelope][buffet]") {
  // below_buffet_onset() skips the roots where the cubic is clearly negative at the Mach; it must
  // answer as isnan(M_b) || M < M_b (1 − 1e-12) everywhere: every jet with buffet data, masses from
  // m_min to m_max, FL150–FL510, Machs on a grid and at M_b (1 ± 10^-j), j = 2 … 14; also the
  // A306 with a negative k or C_Lbo (data the loader accepts).
  // Fails when: the shortcut's margin is too narrow (a Mach just above M_b, or near the buffet
  // ceiling where the roots meet, answered without the roots and wrongly).
  long n = 0, differ = 0;
  std::vector<Model> models = test::demo_and_a306_models();
  // and OPFs the loader accepts with a negative k or C_Lbo (g(0) < 0: the shortcut must not apply)
  for (const auto& [k_sign, c_sign] : {std::pair{-1.0, 1.0}, std::pair{-1.0, -1.0}, std::pair{1.0, -1.0}}) {
    Model v = models.back();  // (the manual's A306)
    v.name += k_sign < 0 ? " k<0" : " k>0";
    v.name += c_sign < 0 ? " C_Lbo<0" : "";
    v.ac.opf.k_buffet *= k_sign;
    v.ac.opf.c_lbo *= c_sign;
    models.push_back(v);
  }
  for (const Model& M : models) {
    const Opf& opf = M.ac.opf;
    if (opf.engine != EngineType::Jet || opf.c_lbo == 0 || opf.k_buffet == 0) continue;
    for (int im = 0; im <= 8; ++im) {
      const double m = (opf.m_min_t + (opf.m_max_t - opf.m_min_t) * im / 8.0) * units::tonne;
      for (double fl = 150; fl <= 510; fl += 5) {
        const double p = atmosphere(units::ft_to_m(fl * 100), Environment{}).p;
        const double mb = buffet_onset_mach(opf, m, p);
        std::vector<double> machs;
        for (double x = 0.2; x < 0.96; x += 0.005) machs.push_back(x);
        if (!std::isnan(mb))
          for (int j = 2; j <= 14; ++j)
            for (double sgn : {-1.0, 1.0}) machs.push_back(mb * (1 + sgn * std::pow(10.0, -j)));
        for (double x : machs) {
          ++n;
          const bool want = std::isnan(mb) || x < mb * (1.0 - 1e-12);
          const bool got = below_buffet_onset(opf, m, p, x);
          if (got != want && ++differ <= 5)
            UNSCOPED_INFO(M.name << " m " << m << " FL" << fl << " M " << x << " M_b " << mb << ": " << got);
        }
      }
    }
  }
  INFO(differ << " of " << n << " differ");
  CHECK(differ == 0);
  CHECK(n > 20000);
}
