// The batch point performance (point_performance_batch: the generic model on Eigen arrays) against
// references that are not badatp, with both numeric policies:
// - EUROCONTROL's demo PTD and PTF (their own generator's output): every column of every climb
//   (three masses) and descent row of the six models, and the PTF's cruise TAS and fuel at the three
//   masses, each to the digits printed. Each batch holds the rows of all its masses in a shuffled
//   order, so neighbouring elements differ in mass and altitude (the phase is one per call: the API
//   takes one phase per batch).
// - The manual's equations (test_core_oracle.hpp: atmosphere, CAS/TAS, configuration, thrust, drag,
//   fuel, ESF, reduced power, ROCD) every 100 ft from 0 to h_MO, three masses, ΔT −20/0/+15 K, both
//   atmosphere readings, for the six demo models, the A306 and the hand-built turboprop and piston.
#include <catch2/catch.hpp>
#include <fmt/format.h>

#include <cmath>
#include <numeric>

#include "badatp/arrays/batch.hpp"
#include "badatp/loader.hpp"
#include "support/demo.hpp"
#include "support/demo_tables.hpp"
#include "test_core_oracle.hpp"

using namespace badatp;
using badatp::test::CellCheck;
namespace ptd = badatp::test::ptd;

namespace {

constexpr double kPi = 3.14159265358979323846;

AircraftModel load_demo(const std::string& stem) {
  const auto d = badatp::test::demo_dir();
  return AircraftModel{load_opf(d / (stem + ".OPF")), load_apf(d / (stem + ".APF"))};
}

/// 0 … n−1 in a fixed scrambled order (stride coprime to n): neighbours come from different rows.
std::vector<int> scrambled(int n) {
  int stride = 7;
  while (std::gcd(stride, n) != 1) ++stride;
  std::vector<int> p(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) p[static_cast<std::size_t>(i)] = (i * stride) % n;
  return p;
}

/// The PTD rows of one direction (all climb masses, or the descent) as one scrambled batch of policy
/// Num; every printed column compared.
template <class Num>
void check_ptd(const std::string& stem, bool climb, CellCheck& check) {
  const auto ac = load_demo(stem);
  struct Ref {
    const std::vector<std::string>* row;
    std::string where;
  };
  const auto sections = badatp::test::read_demo_ptd(stem);
  std::vector<Ref> rows;
  for (const auto& s : sections)
    if (s.climb == climb)
      for (const auto& r : s.rows) rows.push_back(Ref{&r, fmt::format("{} {} FL{}", stem, s.title, r[ptd::FL])});
  const auto order = scrambled(static_cast<int>(rows.size()));
  PointBatch b;
  b.h_m.resize(static_cast<Eigen::Index>(rows.size()));
  b.mass_kg.resize(b.h_m.size());
  for (Eigen::Index i = 0; i < b.h_m.size(); ++i) {
    const auto& row = *rows[static_cast<std::size_t>(order[static_cast<std::size_t>(i)])].row;
    b.h_m[i] = std::stod(row[ptd::FL]) * 100.0 * oracle::FT;
    b.mass_kg[i] = std::stod(row[ptd::MASS]);  // the PTD's own mass (low mass 1.2 m_min rounded, m_ref, m_max)
  }
  point_performance_batch<Num>(ac, Globals{}, climb ? Phase::Climb : Phase::Descent, b);
  const double fpm = badatp::test::kFpmPerMps;
  for (Eigen::Index i = 0; i < b.h_m.size(); ++i) {
    const Ref& ref = rows[static_cast<std::size_t>(order[static_cast<std::size_t>(i)])];
    const auto& row = *ref.row;
    const double last = climb ? b.cpow_red[i] : std::asin(b.rocd_mps[i] / b.vtas[i]) * 180.0 / kPi;  // 5.2-3
    const double v[ptd::LAST + 1] = {0,
                                     b.T[i],
                                     b.p[i],
                                     b.rho[i],
                                     b.a[i],
                                     b.vtas[i] / oracle::KT,
                                     b.vcas[i] / oracle::KT,
                                     b.mach[i],
                                     b.mass_kg[i],
                                     b.thrust_N[i],
                                     b.drag_N[i],
                                     b.fuel_kgps[i] * 60.0,
                                     b.esf[i],
                                     (climb ? 1.0 : -1.0) * b.rocd_mps[i] * fpm,  // the PTD prints ROD positive
                                     (b.thrust_N[i] - b.drag_N[i]) * b.cpow_red[i],
                                     last};
    for (int c = ptd::T; c <= ptd::LAST; ++c) check(ref.where, ptd::kNames[c], v[c], row[static_cast<std::size_t>(c)]);
  }
}

/// The PTF's cruise columns (TAS at nominal mass; fuel at the three masses of the PTD) from one
/// scrambled cruise batch of all masses and levels.
template <class Num>
void check_ptf_cruise(const std::string& stem, CellCheck& check) {
  const auto ac = load_demo(stem);
  const auto sections = badatp::test::read_demo_ptd(stem);
  double mass[3];
  for (int k = 0; k < 3; ++k) mass[k] = std::stod(sections[static_cast<std::size_t>(k)].rows.at(0)[ptd::MASS]);
  std::vector<std::pair<const badatp::test::PtfRow*, int>> cells;  // (row, mass index)
  const auto ptf = badatp::test::read_demo_ptf(stem);
  for (const auto& r : ptf)
    if (!r.cruise.empty())
      for (int k = 0; k < 3; ++k) cells.emplace_back(&r, k);
  REQUIRE(!cells.empty());
  const auto order = scrambled(static_cast<int>(cells.size()));
  PointBatch b;
  b.h_m.resize(static_cast<Eigen::Index>(cells.size()));
  b.mass_kg.resize(b.h_m.size());
  for (Eigen::Index i = 0; i < b.h_m.size(); ++i) {
    const auto& [r, k] = cells[static_cast<std::size_t>(order[static_cast<std::size_t>(i)])];
    b.h_m[i] = r->fl * 100.0 * oracle::FT;
    b.mass_kg[i] = mass[k];
  }
  point_performance_batch<Num>(ac, Globals{}, Phase::Cruise, b);
  const char* const fuel_name[] = {"cruise fuel lo", "cruise fuel nom", "cruise fuel hi"};
  for (Eigen::Index i = 0; i < b.h_m.size(); ++i) {
    const auto& [r, k] = cells[static_cast<std::size_t>(order[static_cast<std::size_t>(i)])];
    const std::string where = fmt::format("{} PTF FL{}", stem, r->fl);
    if (k == 1) check(where, "cruise TAS", b.vtas[i] / oracle::KT, r->cruise[0]);
    check(where, fuel_name[k], b.fuel_kgps[i] * 60.0, r->cruise[static_cast<std::size_t>(1 + k)]);
  }
}

template <class Num>
void check_demo_tables() {
  CellCheck check;
  for (const auto& stem : badatp::test::demo_models()) {
    check_ptd<Num>(stem, true, check);
    check_ptd<Num>(stem, false, check);
    check_ptf_cruise<Num>(stem, check);
  }
  check.report("batch vs the demo PTD/PTF");
  fmt::print("batch vs the demo PTD/PTF: {} cells compared, {} differ\n", check.compared, check.differing.size());
  // 15 columns of the 540 PTD rows, and 4 cruise cells of each of the PTF's cruise levels.
  CHECK(check.compared > 8000);
}

/// Largest difference between the batch of policy Num and the oracle, relative to the oracle's value
/// (ROCD relative to its terms T·V/(m g), which cancel near the ceiling). Fails at the first
/// condition beyond `tolerance` with the condition and both values.
template <class Num>
double largest_oracle_difference(double tolerance) {
  std::vector<std::pair<std::string, AircraftModel>> models;
  for (const auto& stem : badatp::test::demo_models()) models.emplace_back(stem, load_demo(stem));
  models.emplace_back("A306__", oracle::a306());
  models.emplace_back("TPX___", oracle::turboprop());
  models.emplace_back("PX____", oracle::piston());
  const Globals gl;  // the manual's section 5 values, as the oracle's
  long compared = 0, ties = 0;
  double worst = 0;
  for (const auto& [stem, ac] : models) {
    const auto& o = ac.opf;
    const auto& apf = ac.apf.nominal();
    for (const double dT : {-20.0, 0.0, 15.0}) {
      for (const auto model : {AtmosphereModel::Bada37, AtmosphereModel::PressureAltitude}) {
        const bool pa = model == AtmosphereModel::PressureAltitude;
        // Every 100 ft from 0 to h_MO, the three masses interleaved element by element.
        const int n_h = static_cast<int>(o.h_mo_ft / 100.0) + 1;
        const double masses[] = {o.m_min_t * 1000, o.m_ref_t * 1000, o.m_max_t * 1000};
        PointBatch b;
        b.h_m.resize(3 * n_h);
        b.mass_kg.resize(3 * n_h);
        for (int i = 0; i < 3 * n_h; ++i) {
          b.h_m[i] = 100.0 * (i / 3) * oracle::FT;
          b.mass_kg[i] = masses[i % 3];
        }
        for (const auto phase : {Phase::Climb, Phase::Cruise, Phase::Descent}) {
          point_performance_batch<Num>(ac, gl, phase, b, Environment{dT, model});
          const double sched_mach = phase == Phase::Climb ? apf.m_cl : phase == Phase::Cruise ? apf.m_cr : apf.m_des;
          for (Eigen::Index i = 0; i < b.h_m.size(); ++i) {
            const double h = b.h_m[i], m = b.mass_kg[i];
            const std::string where = fmt::format("{} {} h {:.0f} ft m {} kg dT {} {}", stem, to_string(phase),
                                                  h / oracle::FT, m, dT, pa ? "pressure-altitude" : "bada37");
            const oracle::Atm air = pa ? oracle::pressure_altitude(h, dT) : oracle::bada37(h, dT);
            const bool constant_mach = b.mach[i] == sched_mach;  // the Mach law flies the APF Mach exactly
            Configuration config = phase == Phase::Climb    ? oracle::climb_config(h)
                                   : phase == Phase::Cruise ? Configuration::CR
                                                            : oracle::descent_config(o, h, b.vcas[i], m);
            // On an exact speed tie the configuration is the test "descent configuration on the
            // AP/LD speed tie"; here the forces are compared in the configuration flown.
            if (phase == Phase::Descent && oracle::descent_speed_tie(o, h, b.vcas[i], m)) {
              ++ties;
              config = static_cast<Configuration>(b.config[i]);
            }
            if (b.config[i] != static_cast<int>(config))
              FAIL(fmt::format("{}: configuration {}, the manual's (3.5) {}", where, b.config[i], to_string(config)));
            const oracle::Condition c{phase, h, m, air, b.vtas[i], b.mach[i], constant_mach, config, dT, pa};
            const oracle::Forces f = oracle::forces(o, c);
            const double rocd_scale = f.thrust_N * b.vtas[i] / (m * oracle::g);
            const struct {
              const char* name;
              double batch, ref, scale;
            } v[] = {{"T", b.T[i], air.T, air.T},
                     {"p", b.p[i], air.p, air.p},
                     {"rho", b.rho[i], air.rho, air.rho},
                     {"a", b.a[i], air.a, air.a},
                     {"TAS of the CAS (3.2-12)", b.vtas[i], oracle::cas2tas(b.vcas[i], air.p, air.rho), b.vtas[i]},
                     {"Mach", b.mach[i], b.vtas[i] / air.a, b.mach[i]},
                     {"thrust", b.thrust_N[i], f.thrust_N, f.thrust_N},
                     {"drag", b.drag_N[i], f.drag_N, f.drag_N},
                     {"fuel", b.fuel_kgps[i], f.fuel_kgps, f.fuel_kgps},
                     {"ESF", b.esf[i], f.esf, f.esf},
                     {"C_pow,red", b.cpow_red[i], f.cpow_red, f.cpow_red},
                     {"ROCD", b.rocd_mps[i], f.rocd_mps, std::max(std::fabs(f.rocd_mps), std::fabs(rocd_scale))}};
            for (const auto& x : v) {
              const double diff = std::fabs(x.batch - x.ref);
              const double err = x.scale == 0.0 ? diff : diff / std::fabs(x.scale);
              if (!(err <= tolerance))
                FAIL(fmt::format("{}: {} batch {:.17g}, manual (oracle) {:.17g}, relative difference {:.3g}", where,
                                 x.name, x.batch, x.ref, err));
              worst = std::max(worst, err);
            }
            ++compared;
          }
        }
      }
    }
  }
  CHECK(compared > 100000);
  fmt::print("{} conditions compared, {} on a descent speed tie\n", compared, ties);
  return worst;
}

// Oracle and batch evaluate the same equations in a different order (pow against closed forms, the
// density's power law, unit conversions): measured (GCC 12, x86-64) at most 1.1e-13 with either
// policy; required 1e-12.
constexpr double kOracleTol = 1e-12;

}  // namespace

// Fails when: the batch drops the reduced climb power (C_pow,red = 1): 591 cells differ (ROC, TDC, PWC).
// Fails when: descent flies the clean polar in AP/LD: 84 cells differ (drag, ROD, TDC, gamma).
// Fails when: the ESF's k_T term takes M instead of M² (3.1-6/3.1-7): 1,089 cells differ.
TEST_CASE("batch reproduces the demo PTD (climbs at three masses, descent) and PTF cruise cells as printed",
          "[batch][demo]") {
  check_demo_tables<num::Exact>();
}

// Fails when: each mutation of the test above (checked with the fast policy too).
TEST_CASE("batch with the fast numeric policy reproduces the demo PTD and PTF cruise cells as printed",
          "[batch][fast][demo]") {
  check_demo_tables<num::Fast>();
}

// Fails when: the batch drops the reduced climb power (first: TP2M climb h 0, C_pow,red 1, manual 0.75).
// Fails when: descent flies the clean polar in AP/LD (first: TP2M descent h 0, drag 44 % low).
// Fails when: the ESF's k_T term takes M instead of M² (first: GA climb h 0, ESF 1.006, manual 0.994).
TEST_CASE("batch equals the manual's equations every 100 ft, three masses, ΔT −20/0/+15, both atmospheres",
          "[batch]") {
  const double worst = largest_oracle_difference<num::Exact>(kOracleTol);
  fmt::print("batch (exact policy) vs the manual's equations: largest relative difference {:.3g}\n", worst);
  CHECK(worst <= kOracleTol);
}

// Fails when: each mutation of the test above (checked with the fast policy too).
TEST_CASE("batch with the fast numeric policy equals the manual's equations within 1e-12", "[batch][fast]") {
  const double worst = largest_oracle_difference<num::Fast>(kOracleTol);
  fmt::print("batch (fast policy) vs the manual's equations: largest relative difference {:.3g}\n", worst);
  CHECK(worst <= kOracleTol);
}
