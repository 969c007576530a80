// The batch point performance (the generic model on Eigen arrays) equals the scalar
// point_performance() condition by condition, for every demo model and the A306, in climb, cruise
// and descent: bit for bit with the exact numeric policy, within a printed bound with num::Fast.
#include <catch2/catch.hpp>
#include <fmt/format.h>

#include <cmath>

#include "badatp/arrays/batch.hpp"
#include "badatp/loader.hpp"
#include "support/demo.hpp"

using namespace badatp;

namespace {
// The exact policy makes the scalar path's operations in its order: no difference at all, unless
// the compiler contracts a*b+c into fused multiply-adds differently in array and scalar code
// (-march=native on an FMA machine; see test_fleet).
#if defined(__FMA__)
constexpr double kExactTol = 1e-11;
#else
constexpr double kExactTol = 0.0;
#endif

/// Compare the batch of policy Num with point_performance() over the grid; the largest relative
/// difference (ROCD relative to its terms T·V/(m g), which cancel near the ceiling).
template <class Num>
double largest_difference(double tolerance) {
  const auto demo = badatp::test::demo_dir();
  std::vector<std::pair<std::string, AircraftModel>> models;
  for (const auto& stem : badatp::test::demo_models())
    models.emplace_back(stem, AircraftModel{load_opf(demo / (stem + ".OPF")), load_apf(demo / (stem + ".APF"))});
  const std::string data = BADATP_DATA_DIR;
  models.emplace_back("A306__", AircraftModel{load_opf(data + "/A306__.OPF"), load_apf(data + "/A306__.APF")});
  const Globals gl;
  int compared = 0;
  double worst = 0;
  for (const auto& [stem, ac] : models) {
    for (const double dT : {-20.0, 0.0, 15.0}) {
      for (const auto model : {AtmosphereModel::Bada37, AtmosphereModel::PressureAltitude}) {
        const Environment env{dT, model};
        // Every 100 ft from 0 to h_MO (band edges included), at three masses.
        PointBatch b;
        const int n_h = static_cast<int>(ac.opf.h_mo_ft / 100.0) + 1;
        b.h_m.resize(3 * n_h);
        b.mass_kg.resize(3 * n_h);
        const double masses[] = {ac.opf.m_min_t * 1000, ac.opf.m_ref_t * 1000, ac.opf.m_max_t * 1000};
        for (int k = 0; k < 3; ++k)
          for (int i = 0; i < n_h; ++i) {
            b.h_m[k * n_h + i] = units::ft_to_m(100.0 * i);
            b.mass_kg[k * n_h + i] = masses[k];
          }
        for (const auto phase : {Phase::Climb, Phase::Cruise, Phase::Descent}) {
          point_performance_batch<Num>(ac, gl, phase, b, env);
          for (Eigen::Index i = 0; i < b.h_m.size(); ++i) {
            const auto q = point_performance(ac, gl, phase, b.h_m[i], b.mass_kg[i], env);
            const std::pair<double, double> pairs[] = {
                {b.T[i], q.air.T},        {b.p[i], q.air.p},         {b.rho[i], q.air.rho},  {b.a[i], q.air.a},
                {b.vcas[i], q.vcas},      {b.vtas[i], q.vtas},       {b.mach[i], q.mach},    {b.thrust_N[i], q.thrust_N},
                {b.drag_N[i], q.drag_N},  {b.fuel_kgps[i], q.fuel_kgps}, {b.esf[i], q.esf},  {b.cpow_red[i], q.cpow_red},
                {b.rocd_mps[i], q.rocd_mps}};
            // ROCD = (T − D)·V·f/(m g) cancels near the ceiling: its error is relative to the
            // terms, T·V/(m g) (tens of m/s), not to the small difference.
            const double rocd_scale = q.thrust_N * q.vtas / (q.mass_kg * constants::g0);
            int k = 0;
            for (const auto& [x, y] : pairs) {
              REQUIRE(std::isfinite(x));
              const double scale = ++k == 13 ? std::max(std::fabs(y), rocd_scale) : std::fabs(y);
              const double err = scale == 0.0 ? std::fabs(x - y) : std::fabs(x - y) / scale;
              worst = std::max(worst, err);
              if (!(err <= tolerance))
                FAIL(fmt::format("{} phase {} h {} ft m {} dT {}: batch {} scalar {}", stem, static_cast<int>(phase),
                                 units::m_to_ft(b.h_m[i]), b.mass_kg[i], dT, x, y));
            }
            if (b.config[i] != static_cast<int>(q.config))
              FAIL(fmt::format("{} phase {} h {} ft: configuration {} vs {}", stem, static_cast<int>(phase),
                               units::m_to_ft(b.h_m[i]), b.config[i], static_cast<int>(q.config)));
            ++compared;
          }
        }
      }
    }
  }
  CHECK(compared > 100000);
  return worst;
}
}  // namespace

TEST_CASE("batch point performance equals the scalar path condition by condition", "[batch]") {
  const double worst = largest_difference<num::Exact>(kExactTol);
  fmt::print("batch (exact policy) vs scalar: largest relative difference {:.3g}\n", worst);
  CHECK(worst <= kExactTol);
}

// num::Fast: vectorised exp/log/pow. Measured 2026-12-16 (GCC 12, x86-64 baseline): 3.3e-14 relative
// at most; required: 1e-12 (thirty times that: the policy's roundings, whatever the vector width).
TEST_CASE("batch point performance with the fast numeric policy stays within 1e-12 of the scalar path", "[batch][fast]") {
  const double worst = largest_difference<num::Fast>(1e-12);
  fmt::print("batch (fast policy) vs scalar: largest relative difference {:.3g}\n", worst);
  CHECK(worst <= 1e-12);
}
