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

using test::kSanitized;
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
  // (A landing point that jumps across the destination at the top of descent is flown on its nearer
  // side and noted: test "tod_solve_GA_34nm_landing_point_jumps_across_the_destination".)
  if (!(std::fabs(p.landing_error_m) <= 0.1 * units::nm) && p.note.find("the landing point jumps") == std::string::npos)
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

namespace {

/// A member of the ensemble summary that "top of descent not found" lost (issue 22): a demo model,
/// its distance, level, mass, ΔT, tailwind and the offsets of every phase's APF V1/V2 [kt] and M.
struct Member {
  const char* code;
  double nm, fl, mass_kg, dT_K, tail_kt, d_cas_kt, d_mach;
};

Prediction fly_member(const Member& m, double tod_nm = -1.0, double tod_m = -1.0) {
  const Database db = Database::open(test::demo_dir());
  const AircraftModel ac = db.load(m.code);
  Intent in;
  in.cruise_h_m = units::fl_to_m(static_cast<int>(m.fl));
  in.distance_m = m.nm * units::nm;
  in.takeoff_mass_kg = m.mass_kg;
  in.tod_distance_m = tod_m >= 0 ? tod_m : tod_nm < 0 ? -1.0 : tod_nm * units::nm;
  const ApfSpeeds& s = ac.apf.nominal();
  in.climb_speeds = {s.v_cl1_kt + m.d_cas_kt, s.v_cl2_kt + m.d_cas_kt, s.m_cl + m.d_mach};
  in.cruise_speeds = {s.v_cr1_kt + m.d_cas_kt, s.v_cr2_kt + m.d_cas_kt, s.m_cr + m.d_mach};
  in.descent_speeds = {s.v_des1_kt + m.d_cas_kt, s.v_des2_kt + m.d_cas_kt, s.m_des + m.d_mach};
  FlightEnvironment env;
  env.atmosphere.dT_isa_K = m.dT_K;
  env.wind = WindProfile::constant(units::kt_to_mps(m.tail_kt));
  return predict(ac, db.globals(), in, env, 1.0);
}

}  // namespace

// The landing point jumps by 0.85 NM where the top of descent passes 2,365.32 NM: the descent slows
// to 220 kt at 5,600 ft, at this mass V_min,CR + 10 kt, and from a top of descent a metre earlier it is
// just below it and extends the approach configuration (3.5 (b)), which it keeps. A TOD 0.06 NM short
// of the destination lies beside the jump. Fails when: the solve oscillates across the jump again (the
// secant of 12 trials: "top of descent not found: landing point 0.848 NM"), or stops outside 0.1 NM.
TEST_CASE("tod_solve_J4H_2476nm_landing_point_jumps_beside_the_destination", "[trajectory][tod]") {
  const Member m{"J4H___", 2476, 340, 327360.090761, 1.602118, -5.148868, 6.781368, -0.010183};
  const Prediction p = fly_member(m);
  INFO("TOD " << p.tod_dist_m / units::nm << " NM, landing error " << p.landing_error_m << " m, note: " << p.note);
  CHECK(std::fabs(p.landing_error_m) <= 0.1 * units::nm);
  CHECK(p.note.find("jumps") == std::string::npos);
  // The jump: 0.05 NM later the landing point is 0.8 NM further on.
  const Prediction later = fly_member(m, p.tod_dist_m / units::nm + 0.05);
  CHECK(later.landing_error_m - p.landing_error_m > 0.8 * units::nm);
}

// GA on a 34.6 NM leg: from a top of descent in the first 0.13 NM of its cruise the aircraft is still
// accelerating below V_min,CR + 10 kt and descends in the approach configuration (3.5 (b)), landing
// 0.58 NM short; from one later it descends clean and lands 0.39 NM beyond. No top of descent lands
// within 0.1 NM: the nearer side is flown and the note says so. Fails when: the solve throws "top of
// descent not found" (as before), flies the farther side, or does not say why it misses.
TEST_CASE("tod_solve_GA_34nm_landing_point_jumps_across_the_destination", "[trajectory][tod]") {
  const Member m{"GA____", 34.6, 60, 928.852722, 4.797082, -3.179847, -15.193864, -0.009816};
  const Prediction p = fly_member(m);
  INFO("TOD " << p.tod_dist_m / units::nm << " NM, landing error " << p.landing_error_m / units::nm << " NM, note: " << p.note);
  CHECK_THAT(p.note, Catch::Contains("the landing point jumps from -0.58 to +0.39 NM") &&
                         Catch::Contains("the nearer is flown, +0.39 NM"));
  CHECK(p.landing_error_m > 0.1 * units::nm);
  CHECK(p.landing_error_m < 0.45 * units::nm);
  CHECK(p.samples.back().phase == Phase::Landed);
  // Either side of the jump misses by more than 0.1 NM, and the side flown is the nearer: a metre
  // earlier it lands 0.5 NM short.
  const Prediction before = fly_member(m, p.tod_dist_m / units::nm - 1.0 / units::nm);
  CHECK(before.landing_error_m < -0.5 * units::nm);
  CHECK(-before.landing_error_m > p.landing_error_m);
}

// The solve keeps the samples of the trial it lands with and of the cruise as it was flown (the
// cruise only as far as the trials asked for it, its samples cut at the top of descent); a flight
// given that top of descent flies the cruise to it and the descent in one pass. Both must be the
// same samples, bit for bit, for short and long legs, winds and ΔT, and a landing point that jumps.
// Fails when: the cut leaves a cruise sample beyond the top of descent (times then go back), the
// cruise flown on demand differs from the cruise flown at once, or a kept trial is not the flight.
TEST_CASE("solved_top_of_descent_gives_the_samples_of_the_flight_given_it_bit_for_bit", "[trajectory][tod]") {
  const Member members[] = {
      {"J2M___", 300, 350, 60000, 0, 0, 0, 0},          {"J2M___", 120, 250, 50000, 12, 60, 4, 0.005},
      {"J2H___", 1400, 370, 150000, -8, -40, -6, -0.01}, {"J4H___", 2476, 340, 327360.090761, 1.602118, -5.148868, 6.781368, -0.010183},
      {"TP2M__", 200, 200, 18000, 5, 30, 0, 0},         {"BZJT__", 500, 370, 6500, -15, -20, 3, 0.004},
      {"GA____", 90, 80, 900, 3, -10, -5, 0},           {"GA____", 40, 60, 950, 4, -3, -10, 0},
  };
  // (Not the GA 34.6 NM reproducer above: where the landing point jumps, the flight given the
  // reported TOD — the located state's distance, a few 1e-5 m past the solve's parameter — lands
  // 2e-5 m elsewhere, as before the cruise was flown on demand.)
  for (const Member& m : members) {
    const Prediction solved = fly_member(m);
    Member at = m;  // (a leg too short for its level is flown lower: the given flight flies that level)
    at.fl = std::round(units::m_to_ft(solved.cruise_h_m) / 100.0);
    const Prediction given = fly_member(at, -1.0, solved.tod_dist_m);
    // The cut at the top of descent: times strictly increase, the phases follow each other, and the
    // last cruise sample lies before the top of descent.
    std::size_t backwards = 0;
    for (std::size_t i = 1; i < solved.samples.size(); ++i)
      if (!(solved.samples[i].t_s > solved.samples[i - 1].t_s) || solved.samples[i].phase < solved.samples[i - 1].phase) ++backwards;
    CHECK(backwards == 0);
    const auto first_descent = std::find_if(solved.samples.begin(), solved.samples.end(),
                                            [](const Sample& x) { return x.phase == Phase::Descent; });
    REQUIRE(first_descent != solved.samples.begin());
    REQUIRE(first_descent != solved.samples.end());
    CHECK((first_descent - 1)->dist_m <= solved.tod_dist_m);
    INFO(m.code << " " << m.nm << " NM FL" << m.fl << ": TOD " << solved.tod_dist_m << " m, " << solved.samples.size() << " and "
                << given.samples.size() << " samples");
    REQUIRE(solved.samples.size() == given.samples.size());
    std::size_t differ = 0;
    for (std::size_t i = 0; i < solved.samples.size(); ++i) {
      const Sample &a = solved.samples[i], &b = given.samples[i];
      const bool same = a.t_s == b.t_s && a.dist_m == b.dist_m && a.h_m == b.h_m && a.vtas == b.vtas && a.vcas == b.vcas &&
                        a.mass_kg == b.mass_kg && a.fuel_kg == b.fuel_kg && a.thrust_N == b.thrust_N && a.drag_N == b.drag_N &&
                        a.rocd_mps == b.rocd_mps && (a.flags & ~kFlagLevelLoweredForDistance) == b.flags && a.phase == b.phase &&
                        a.config == b.config;
      if (!same && ++differ <= 3) UNSCOPED_INFO("sample " << i << " at t = " << a.t_s << " / " << b.t_s << " s differs");
    }
    CHECK(differ == 0);
    CHECK(solved.landing_error_m == given.landing_error_m);
  }
}

// The top of descent from two estimating descents: the first moves the guess by its miss, the second
// measures how the landing distance moves with the top of descent (a little less than one for one:
// the fuel of the cruise in between), and the one exact trial from the corrected top of descent
// lands within the aim (kLandingAim, 1 m). Over the demo models and the A306, short and long legs,
// light and heavy, winds ±50 kt: one exact trial in at least 90 % of the solves (87 of 94 when
// written; without the second estimate 1 of 94), every landing within 0.1 NM, the median miss below
// 1 cm (6 mm; 4 cm without). Fails when: the second estimate is dropped or its slope is wrong (the
// first exact trial then misses by metres after a move of kilometres, and a second one is flown),
// or the estimates' correction overshoots.
TEST_CASE("tod_solve_second_estimate_lands_the_first_exact_trial", "[trajectory][tod]") {
  int solves = 0, one_trial = 0;
  std::vector<double> miss;
  std::string more;  // the solves with more than one exact trial
  for (const test::Model& m : test::demo_and_a306_models()) {
    const Opf& o = m.ac.opf;
    for (double nm : {150.0, 400.0, 1200.0})
      for (double mass_t : {o.m_ref_t, 0.5 * (o.m_ref_t + o.m_max_t)})
        for (double tail_kt : {-50.0, 0.0, 50.0}) {
          Intent in;
          in.cruise_h_m = 0.85 * units::ft_to_m(o.h_mo_ft);
          in.distance_m = nm * units::nm;
          in.takeoff_mass_kg = mass_t * units::tonne;
          FlightEnvironment env;
          env.wind = WindProfile::constant(units::kt_to_mps(tail_kt));
          detail::Flight f(m.ac, m.gl, in, env);
          State s = detail::initial_state_of(f);
          detail::fly(f, s, 1.0, Phase::Cruise, nullptr);
          if (s.phase != Phase::Cruise) continue;
          detail::CruiseTrack cruise(f, s, in.distance_m, 1.0);
          detail::DescentTrials trials(f, cruise, 1.0);
          detail::TodSolution sol;
          try {
            sol = detail::solve_top_of_descent(trials, in.distance_m, env.h_destination_m);
          } catch (const PredictionError& e) {
            UNSCOPED_INFO(m.name << " " << nm << " NM " << mass_t << " t " << tail_kt << " kt: " << e.what());
            continue;
          }
          ++solves;
          const double f_m = sol.fin.dist_m - in.distance_m;
          miss.push_back(std::fabs(f_m));
          if (sol.exact_trials == 1) ++one_trial;
          else
            more += m.name + " " + std::to_string(nm) + " NM " + std::to_string(mass_t) + " t " + std::to_string(tail_kt) +
                    " kt: " + std::to_string(sol.exact_trials) + " exact trials, landing " + std::to_string(f_m) + " m\n";
          CHECK(std::fabs(f_m) <= 0.1 * units::nm);
        }
  }
  std::sort(miss.begin(), miss.end());
  REQUIRE(solves >= 80);
  INFO(one_trial << " of " << solves << " solves in one exact trial; median miss " << miss[miss.size() / 2] << " m\n" << more);
  CHECK(one_trial >= 0.9 * solves);
  CHECK(miss[miss.size() / 2] < 0.01);
}

// The flights that give a route's turn radii their speeds fly in 10 s steps and solve their tops
// of descent from what they know (build_route()): the flight over the geodesic distance has no guess,
// each flight on a route starts from the top of descent of the flight before, moved by the change of
// the path's length, and all aim at 50 m (kSpeedFlightLandingAim). At 10 s an estimating descent would
// fly the first exact trial's descent, so the trials start at the guess. Over the demo models and
// the A306 at 10 s (28 solves when written), counting every descent flown: a route's flight (the
// guess, 50 m) lands in one descent in 27 (29 descents in all; an estimate first made it 2 in each);
// from the guess at 1 m, 59 descents; the geodesic flight (no guess, 50 m) 69; neither 87, never in
// one. Fails when: the guess is not where the solve starts, an estimate is flown at the flight's own
// step, or the aim is not what ends it.
TEST_CASE("tod_solve_from_a_guess_at_a_coarse_aim_in_one_descent", "[trajectory][tod]") {
  int solves = 0;
  int one[4] = {0, 0, 0, 0}, total[4] = {0, 0, 0, 0};  // route, guessed, geodesic, plain
  std::string more;
  for (const test::Model& m : test::demo_and_a306_models()) {
    const Opf& o = m.ac.opf;
    for (double nm : {400.0, 1200.0})
      for (double tail_kt : {-40.0, 30.0}) {
        Intent in;
        in.cruise_h_m = 0.85 * units::ft_to_m(o.h_mo_ft);
        in.distance_m = nm * units::nm;
        FlightEnvironment env;
        env.wind = WindProfile::constant(units::kt_to_mps(tail_kt));
        const auto solve = [&](double distance_m, double aim_m, double guess_m) {
          Intent i = in;
          i.distance_m = distance_m;
          detail::Flight f(m.ac, m.gl, i, env);
          State s = detail::initial_state_of(f);
          detail::fly(f, s, 10.0, Phase::Cruise, nullptr);
          REQUIRE(s.phase == Phase::Cruise);
          detail::CruiseTrack cruise(f, s, distance_m, 10.0);
          detail::DescentTrials trials(f, cruise, 10.0);
          return detail::solve_top_of_descent(trials, distance_m, env.h_destination_m, false, aim_m, guess_m);
        };
        const detail::TodSolution first = solve(in.distance_m, detail::kSpeedFlightLandingAim, NAN);
        const double longer = in.distance_m + 3000.0;
        const double guess = first.tod_m - (first.fin.dist_m - in.distance_m) + 3000.0;
        const detail::TodSolution sol[4] = {solve(longer, detail::kSpeedFlightLandingAim, guess),
                                            solve(longer, detail::kLandingAim, guess),
                                            solve(longer, detail::kSpeedFlightLandingAim, NAN),
                                            solve(longer, detail::kLandingAim, NAN)};
        ++solves;
        for (int k = 0; k < 4; ++k) {
          one[k] += sol[k].descents == 1;
          total[k] += sol[k].descents;
          // No estimate at 10 s: every descent is an exact trial.
          CHECK(sol[k].descents == sol[k].exact_trials);
        }
        const double miss[4] = {sol[0].fin.dist_m - longer, sol[1].fin.dist_m - longer, sol[2].fin.dist_m - longer,
                                sol[3].fin.dist_m - longer};
        if (sol[0].descents > 1)
          more += m.name + " " + std::to_string(nm) + " NM " + std::to_string(tail_kt) + " kt: a route's flight " +
                  std::to_string(sol[0].descents) + " descents (" + std::to_string(miss[0]) + " m)\n";
        CHECK(std::fabs(miss[0]) <= detail::kSpeedFlightLandingAim);
        CHECK(std::fabs(miss[1]) <= 0.5 * detail::kLandingTol);  // (the aim, or kLandingTol/2 after kAimTrials more)
        CHECK(std::fabs(miss[2]) <= detail::kSpeedFlightLandingAim);
        CHECK(std::fabs(miss[3]) <= 0.5 * detail::kLandingTol);
        CHECK(sol[0].descents <= sol[1].descents);
        CHECK(sol[2].descents <= sol[3].descents);
      }
  }
  INFO(solves << " solves at 10 s; in one descent / descents in all: a route's flight (the guess, 50 m) " << one[0]
              << " / " << total[0] << ", from the guess at 1 m " << one[1] << " / " << total[1]
              << ", the geodesic flight (50 m) " << one[2] << " / " << total[2] << ", neither " << one[3] << " / "
              << total[3] << "\n" << more);
  REQUIRE(solves >= 25);
  CHECK(one[0] >= 0.9 * solves);
  CHECK(total[0] < total[1]);
  CHECK(total[1] < total[3]);
  CHECK(one[3] == 0);
}

// A J2M member of the README's ensemble day on a 120 NM leg, lowered from FL250 to FL221: near its
// top of climb the landing moves only 0.2 m per metre of top of descent. Fails when: the secant
// before the bracket ignores such a slope and steps by the miss (kMinSecantSlope at 0.2: 20 % closer
// per trial, and the solve stops 59 m off, inside 0.05 NM, after kAimTrials more).
TEST_CASE("tod_solve_secant_trusts_the_small_slope_near_the_top_of_climb", "[trajectory][tod]") {
  const Member m{"J2M___", 120.0015906365, 250, 50900.8193132366, 11.3861373736, 22.6726511597, 7.5886207928, 0.0081735248};
  const Prediction p = fly_member(m);
  INFO("FL " << units::m_to_ft(p.cruise_h_m) / 100.0 << ", TOD " << p.tod_dist_m / units::nm << " NM, landing error "
             << p.landing_error_m << " m");
  REQUIRE(p.level_lowered);
  CHECK(std::fabs(p.landing_error_m) <= 1.0);
}
