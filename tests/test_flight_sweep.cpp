// Whole-flight sweep: predict() (trajectory.hpp) over a grid of masses, distances, cruise levels and
// constant winds for every demo model and the manual's A306 (data/), so that every input either
// gives a complete profile or fails with the reason.
//
// Each prediction either
//   - returns a complete profile: last sample Landed (and only the last), phases in order
//     climb → cruise → descent → landed, landing within 0.1 NM (|landing_error_m| ≤ 185.2 m), every
//     sample finite, fuel flow ≥ 0, mass non-increasing, time increasing; or
//   - throws PredictionError with a message that names the reason (one of the known reasons below).
// Anything else (another exception, a NaN, a truncated profile, a landing far off) fails. The run
// time of every prediction is bounded by predict() itself (24 h of flight per phase); the test prints
// the total and the slowest case.
//
// Grid per model: mass 1.05·m_min, m_ref, m_max × distance 50, 200, 1000, 3000 NM × cruise level
// low (FL100, or 40 % of h_MO if lower), typical (85 % of h_MO) and above the ceiling (h_MO + 2,000 ft)
// × wind −100, 0, +100 kt (WindProfile::constant). 108 flights per model, 756 in all, at dt = 1 s
// (the full grid: about 7-12 s in a RelWithDebInfo build; under AddressSanitizer the 3000 NM flights
// are skipped). The reference-mass 1000 NM flight at the
// typical level without wind must be complete for every model. Many others legitimately fail: at
// 1.05·m_min there is fuel for a short flight only ("fuel exhausted"), a −100 kt wind stops a GA
// aircraft ("no progress in cruise"). 50 NM is too short for a climb to FL300+: those flights are
// complete at a lower level (ShortDistance::Adapt, the default), which must be below the request and
// flagged on every sample (kFlagLevelLoweredForDistance); "distance too short" is left for a leg too
// short for any level.
#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "badatp/badatp.hpp"
#include "badatp/loader.hpp"
#include "support/demo.hpp"

using namespace badatp;

namespace {

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kSanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif
#else
constexpr bool kSanitized = false;
#endif

using test::Model;
std::vector<Model> sweep_models() { return test::demo_and_a306_models(); }

/// The reasons predict() gives; a PredictionError message must contain one of them.
const char* const kReasons[] = {"distance too short", "did not converge", "cannot take off", "top of descent not found",
                                "fuel exhausted",     "no progress in cruise", "did not end within 24 h"};


/// Empty if the profile is complete and sound, else what is wrong with it.
std::string check_profile(const Prediction& p) {
  if (p.samples.empty()) return "no samples";
  if (p.samples.back().phase != Phase::Landed)
    return std::string("truncated profile: last sample in ") + to_string(p.samples.back().phase);
  if (!(std::fabs(p.landing_error_m) <= 0.1 * units::nm))
    return "landing " + std::to_string(p.landing_error_m / units::nm) + " NM from the destination";
  for (std::size_t i = 0; i < p.samples.size(); ++i) {
    const Sample& s = p.samples[i];
    const double v[] = {s.t_s,    s.dist_m,        s.h_m,     s.vcas,     s.vtas,   s.mach, s.ground_speed, s.rocd_mps,
                        s.gamma_rad, s.mass_kg, s.fuel_flow_kgps, s.fuel_kg, s.thrust_N, s.drag_N, s.esf};
    for (double x : v)
      if (!std::isfinite(x)) return "non-finite value in sample " + std::to_string(i);
    if (!(s.fuel_flow_kgps >= 0)) return "negative fuel flow in sample " + std::to_string(i);
    if (s.phase == Phase::Landed && i + 1 != p.samples.size()) return "a Landed sample before the end";
    if (i > 0) {
      const Sample& q = p.samples[i - 1];
      if (s.mass_kg > q.mass_kg * (1 + 1e-12)) return "mass increases at sample " + std::to_string(i);
      if (s.t_s < q.t_s) return "time decreases at sample " + std::to_string(i);
      if (static_cast<int>(s.phase) < static_cast<int>(q.phase)) return "phases out of order at sample " + std::to_string(i);
    }
  }
  return {};
}

}  // namespace

TEST_CASE("flight sweep: complete profiles or a PredictionError with the reason", "[sweep][trajectory]") {
  const auto models = sweep_models();
  REQUIRE(models.size() == 7);
  const double distances_nm[] = {50, 200, 1000, 3000};
  const double winds_kt[] = {-100, 0, 100};
  int flights = 0, complete = 0, ceiling = 0, lowered = 0;
  std::map<std::string, int> errors;            // reason -> count
  std::vector<std::string> failures, examples;  // failures; one example per (model, reason)
  std::map<std::string, bool> seen;
  double total_s = 0, slowest_s = 0;
  std::string slowest;
  for (const auto& M : models) {
    const Opf& opf = M.ac.opf;
    const double masses[] = {1.05 * opf.m_min_t * units::tonne, opf.m_ref_t * units::tonne, opf.m_max_t * units::tonne};
    const double fl_low = std::min(100.0, std::floor(0.4 * opf.h_mo_ft / 1000.0) * 10.0);
    const double fl_typ = std::floor(0.85 * opf.h_mo_ft / 1000.0) * 10.0;
    const double fl_high = std::ceil((opf.h_mo_ft + 2000.0) / 1000.0) * 10.0;
    const double fls[] = {fl_low, fl_typ, fl_high};
    for (double m : masses)
      for (double nm : distances_nm)
        for (double fl : fls) {
          // Under AddressSanitizer (the asan preset, Debug) the 3000 NM flights, two thirds of the
          // run time, are left to the other builds: the sweep would take ~80 s there instead of ~35 s.
          if (kSanitized && nm >= 3000) continue;
          for (double w : winds_kt) {
            Intent in;
            in.takeoff_mass_kg = m;
            in.distance_m = nm * units::nm;
            in.cruise_h_m = units::fl_to_m(static_cast<int>(fl));
            FlightEnvironment env;
            env.wind = WindProfile::constant(w * 1852.0 / 3600.0);
            const double dt = 1.0;
            // A flight every model must complete: reference mass, 1000 NM, typical level, no wind.
            const bool must_complete = m == opf.m_ref_t * units::tonne && nm == 1000 && fl == fl_typ && w == 0;
            char label[160];
            std::snprintf(label, sizeof label, "%s m=%.0f kg %g NM FL%.0f wind %+g kt", M.name.c_str(), m, nm, fl, w);
            ++flights;
            const auto t0 = std::chrono::steady_clock::now();
            try {
              const Prediction p = predict(M.ac, M.gl, in, env, dt);
              const std::string bad = check_profile(p);
              if (bad.empty()) {
                ++complete;
                if (p.ceiling_limited) ++ceiling;
                if (p.level_lowered) ++lowered;
                const bool flagged = std::all_of(p.samples.begin(), p.samples.end(), [](const Sample& x) {
                  return (x.flags & kFlagLevelLoweredForDistance) != 0;
                });
                if (p.level_lowered && !(flagged && p.cruise_h_m < in.cruise_h_m))
                  failures.push_back(std::string(label) + ": lowered level not below the request or not flagged");
              } else {
                failures.push_back(std::string(label) + ": " + bad);
              }
            } catch (const PredictionError& e) {
              const std::string msg = e.what();
              std::string reason;
              for (const char* r : kReasons)
                if (msg.find(r) != std::string::npos) reason = r;
              if (must_complete) failures.push_back(std::string(label) + ": must complete, got: " + msg);
              if (reason.empty()) failures.push_back(std::string(label) + ": PredictionError without a known reason: '" + msg + "'");
              else {
                ++errors[reason];
                if (!seen[M.name + reason]) {
                  seen[M.name + reason] = true;
                  examples.push_back(std::string(label) + ": " + msg);
                }
              }
            } catch (const std::exception& e) {
              failures.push_back(std::string(label) + ": unexpected exception: " + e.what());
            }
            const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            total_s += s;
            if (s > slowest_s) {
              slowest_s = s;
              slowest = label;
            }
          }
        }
  }
  std::printf("flight sweep: %d flights, %d complete (%d levelled off below the intended level, %d at a level lowered "
              "for the distance), %d PredictionError, %zu failures; %.1f s in predict() (slowest %.2f s: %s)\n",
              flights, complete, ceiling, lowered, flights - complete - static_cast<int>(failures.size()),
              failures.size(), total_s, slowest_s, slowest.c_str());
  for (const auto& [r, n] : errors) std::printf("  PredictionError %4d x \"%s\"\n", n, r.c_str());
  for (const auto& e : examples) std::printf("  e.g. %s\n", e.c_str());
  for (const auto& f : failures) std::printf("  FAIL %s\n", f.c_str());
  CHECK(failures.empty());
  CHECK(complete >= 7);
  CHECK(lowered > 0);  // (the 50 NM flights at the typical level)
}
