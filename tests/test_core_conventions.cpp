// Core unit tests, part 3: the cases where EUROCONTROL's table generator decides between readings
// of the manual. They were established by reproducing every cell of the six demo PTF/PTD files; the
// "N demo cells" quoted below are the cells that change when the convention is flipped. Each test
// names the convention, explains it, and checks a value that differs between the two readings, so
// that flipping the convention fails.
#include <catch2/catch.hpp>
#include <fmt/format.h>

#include <cmath>
#include <string>

#include "badatp/badatp.hpp"
#include "badatp/loader.hpp"
#include "badatp/loader/table_writer.hpp"
#include "support/demo.hpp"
#include "support/demo_tables.hpp"
#include "test_core_oracle.hpp"

using namespace badatp;

namespace {
constexpr double kRound = 1e-12;  // same formula, different evaluation order (see test_core.cpp)
constexpr double KT = oracle::KT;
constexpr double FT = oracle::FT;
const Globals gl{};
const Environment isa{};
}  // namespace

TEST_CASE("cas_tas_uses_rho0_from_p0_over_R_T0", "[core][convention]") {
  // (ρ0)ISA in 3.2-12/3.2-13 is P0/(R T0) = 1.2250000181 kg/m^3, not the printed 1.225 (3.2-8):
  // with 1.225 the sea-level CAS→TAS is not the identity (ρ(0) = P0/(R T0) in the atmosphere) and
  // two demo cells change. The two choices differ by 1.5e-8 in ρ0, ~7e-9 in TAS.
  const Air msl = atmosphere(0.0, isa);
  // J2M FL0 climb: CAS = 1.3·125 + 5 = 167.5 kt must give TAS = 167.5 kt at MSL (the demo's tie cell).
  const double v = 167.5 * KT;
  CHECK_REL(cas_to_tas(v, msl), v, 1e-13);
  const double tas_1225 = oracle::cas2tas(v, msl.p, msl.rho, 1.225);
  CHECK(std::abs(tas_1225 - v) / v > 1e-9);  // what the other reading would give
  // away from MSL: the library agrees with the P0/(R T0) oracle and not with the 1.225 one
  const Air a = atmosphere(10000.0 * FT, isa);
  const double t = cas_to_tas(300.0 * KT, a);
  CHECK_REL(t, oracle::cas2tas(300.0 * KT, a.p, a.rho), kRound);
  CHECK(std::abs(t - oracle::cas2tas(300.0 * KT, a.p, a.rho, 1.225)) / t > 1e-9);
}

namespace {
AircraftModel demo_model(const std::string& stem) {
  const auto d = badatp::test::demo_dir();
  return AircraftModel{load_opf(d / (stem + ".OPF")), load_apf(d / (stem + ".APF"))};
}
/// The tokens of the PTF row of flight level `fl` in a PTF text.
std::vector<std::string> ptf_row(const std::string& ptf, int fl) {
  for (const auto& l : badatp::test::lines_of(ptf))
    if (badatp::test::is_ptf_row(l) && std::stoi(l.substr(0, 3)) == fl) return badatp::test::tokens_of(l);
  FAIL("no PTF row for FL" << fl);
  return {};
}
std::string printed_int(double x) { return fmt::format("{:.0f}", round_for_print(x, 0)); }
}  // namespace

TEST_CASE("ptf_rocd_factor_196_85", "[core][convention][demo]") {
  // EUROCONTROL's tables convert m/s to ft/min with 196.85, not 60/0.3048 = 196.850394. Through the
  // writer: format_ptf() of the demo BZJT prints the FL5 descent ROD cell of BZJT__.PTF, "588", and
  // that cell is a witness: the ROD behind it times 60/0.3048 rounds to 589 (the factor must be
  // below 588.5/ROD = 196.85023). Then over every ROCD/ROD cell of the six demo PTFs: 196.85
  // reproduces them all, 60/0.3048 does not.
  const auto bz = demo_model("BZJT__");
  const std::string ref = read_file(badatp::test::demo_dir() / "BZJT__.PTF");
  const auto table = performance_table(bz, Globals{});
  const std::string gen = format_ptf(bz, table, TableHeader{"Apr 06 2012"});
  const auto g5 = ptf_row(gen, 5), r5 = ptf_row(ref, 5);
  REQUIRE(r5.size() == 9);  // FL5: no cruise columns; the descent ROD is the 8th field
  REQUIRE(g5.size() == r5.size());
  CHECK(r5[7] == "588");
  CHECK(g5[7] == r5[7]);
  const TableRow* row5 = nullptr;
  for (const auto& r : table.rows)
    if (r.fl == 5) row5 = &r;
  REQUIRE(row5 != nullptr);
  const double rod = -row5->descent.rocd_mps;
  REQUIRE(std::isfinite(rod));
  INFO(fmt::format("BZJT FL5 descent ROD {:.9f} m/s: x196.85 = {:.6f}, x60/0.3048 = {:.6f} ft/min", rod, rod * 196.85,
                   rod * 60.0 / 0.3048));
  CHECK(printed_int(rod * 196.85) == r5[7]);
  CHECK(printed_int(rod * 60.0 / 0.3048) != r5[7]);
  CHECK(oracle::printed(588.5 / rod, 5) == "196.85023");

  // Every climb ROCD (lo, nom, hi; negative prints 0) and descent ROD cell of the demo PTFs.
  int cells = 0, rows_in_files = 0, wrong_196_85 = 0, wrong_exact = 0;
  for (const auto& stem : badatp::test::demo_models()) {
    const auto ac = demo_model(stem);
    const std::string text = read_file(badatp::test::demo_dir() / (stem + ".PTF"));
    for (const auto& l : badatp::test::lines_of(text)) rows_in_files += badatp::test::is_ptf_row(l) ? 1 : 0;
    for (const auto& r : performance_table(ac, Globals{}).rows) {
      const auto t = ptf_row(text, r.fl);
      REQUIRE(t.size() >= 9);
      const std::size_t n = t.size();  // ..., ROCD lo, nom, hi, climb fuel, descent TAS, ROD, descent fuel
      const double mps[4] = {std::max(0.0, r.climb[0].rocd_mps), std::max(0.0, r.climb[1].rocd_mps),
                             std::max(0.0, r.climb[2].rocd_mps), -r.descent.rocd_mps};
      const std::string cell[4] = {t[n - 7], t[n - 6], t[n - 5], t[n - 2]};
      for (int k = 0; k < 4; ++k) {
        ++cells;
        if (printed_int(mps[k] * 196.85) != cell[k]) {
          ++wrong_196_85;
          UNSCOPED_INFO(fmt::format("{} FL{} cell {}: 196.85 gives {}, file {}", stem, r.fl, k, printed_int(mps[k] * 196.85),
                                    cell[k]));
        }
        if (printed_int(mps[k] * 60.0 / 0.3048) != cell[k]) ++wrong_exact;
      }
    }
  }
  fmt::print("demo PTF ROCD/ROD cells: {}; not reproduced with 196.85: {}, with 60/0.3048: {}\n", cells, wrong_196_85,
             wrong_exact);
  CHECK(cells == 4 * rows_in_files);  // every row of every file: 3 climb ROCD and 1 descent ROD each
  CHECK(wrong_196_85 == 0);
  CHECK(wrong_exact >= 1);
}

TEST_CASE("speed_of_sound_is_sqrt_gamma_R_T_not_340_29", "[core][convention]") {
  // 3.2-17 a = sqrt(γ R T) everywhere — not 3.2-11's 340.29·sqrt(T/T0) (1.2e-5 lower) nor the
  // rounded 295.07 of 3.2-10 above the tropopause (1.7e-6 higher).
  for (double T : {216.65, 250.0, 288.15, 303.15}) {
    const double a = speed_of_sound(T);
    CHECK_REL(a, std::sqrt(1.4 * 287.05287 * T), 1e-15);
    CHECK(std::abs(a - 340.29 * std::sqrt(T / 288.15)) / a > 5e-6);
  }
  const Air s = atmosphere(11500.0, isa);
  CHECK_REL(s.a, std::sqrt(1.4 * 287.05287 * 216.65), 1e-15);
  CHECK(std::abs(s.a - 295.07) / s.a > 1e-6);
  // and the crossover's (a0)ISA is sqrt(γ R T0) = 340.294, not 340.29 (3.2-20)
  const double a0 = std::sqrt(1.4 * 287.05287 * 288.15);
  CHECK(oracle::printed(atmosphere(0.0, isa).a, 3) == "340.294");
  CHECK_REL(crossover_pressure_ratio(300.0 * KT, 0.79),
            (std::pow(1.0 + 0.2 * std::pow(300.0 * KT / a0, 2), 3.5) - 1.0) / (std::pow(1.0 + 0.2 * 0.79 * 0.79, 3.5) - 1.0),
            kRound);
}

TEST_CASE("pressure_exponent_is_computed_not_5_25583", "[core][convention]") {
  // −g/(κ_T R) is computed from g = 9.80665 and R = 287.05287: 5.2558798… The manual prints
  // "≈ 5.25583" (3.2-15; a value that the 3.7 constants do not give — they were changed in 3.7,
  // see the revision table), and 249 demo cells break with it. At 10,000 m the two differ by 1.3e-5 in p.
  const double n = 9.80665 / (0.0065 * 287.05287);  // the exponent of 3.2-15, from the manual's g, κ_T, R
  const double T = 288.15 - 65.0;  // 10,000 m
  const double p = atmosphere(10000.0, isa).p;
  CHECK_REL(p, 101325.0 * std::pow(T / 288.15, n), kRound);
  CHECK(std::abs(p - 101325.0 * std::pow(T / 288.15, 5.25583)) / p > 1e-6);
  // the exponent read off the library's atmosphere, printed as the manual prints 3.2-15's
  CHECK(oracle::printed(std::log(p / 101325.0) / std::log(T / 288.15), 5) == "5.25588");
}

TEST_CASE("low_mass_is_rounded_to_kg", "[core][convention][demo]") {
  // 6.6: low mass = 1.2·m_min = 735.6 kg for the demo GA (m_min 0.613 t); EUROCONTROL's tables round
  // it to whole kg: GA____.PTF's header says "low     -  736" (23 cells change with 735.6).
  const auto ga = demo_model("GA____");
  REQUIRE(ga.opf.m_min_t == 0.613);
  const std::string ga_ptf = read_file(badatp::test::demo_dir() / "GA____.PTF");
  CHECK(ga_ptf.find(" climb   -  79/ 79     0.24   low     -  736\n") != std::string::npos);
  const auto g = table_masses(ga.opf, TableOptions{});
  CHECK(g[0] == 736.0);
  const std::string gen = format_ptf(ga, performance_table(ga, Globals{}), TableHeader{"Nov 17 2020"});
  CHECK(gen.find("   low     -  736\n") != std::string::npos);
  // The hand-built piston has the same m_min; nominal and high are m_ref and m_max.
  const auto px = oracle::piston();
  const auto m = table_masses(px.opf, TableOptions{});
  CHECK(m[0] == 736.0);
  CHECK(m[1] == 1050.0);
  CHECK(m[2] == 1100.0);
  // A306: 1.2·87000 = 104400 (the 104399.99999999999 of 1.2·87·1000 in double rounds back to it)
  const auto a = table_masses(oracle::a306().opf, TableOptions{});
  CHECK(a[0] == 104400.0);
  CHECK(a[1] == 140000.0);
  CHECK(a[2] == 171700.0);
  // explicit masses are taken as given
  TableOptions o;
  o.mass_low_kg = 735.6;
  CHECK(table_masses(px.opf, o)[0] == 735.6);
}

TEST_CASE("speed_bands_are_half_open", "[core][convention][schedule]") {
  // Section 4 prints bands as "from 1,500 to 2,999 ft", "from 10,000 ft to …": a boundary altitude
  // belongs to the upper band (854 demo cells). At exactly 10,000 ft the A306 climbs at V_cl2 = 300
  // kt (the manual's PTD prints CAS 300.00 at FL100), at exactly 1,500 ft at base + 10 (PTD FL15: 141.35).
  const auto ac = oracle::a306();
  const double m = 104400.0, base = 1.3 * 117.0 * std::sqrt(m / 140000.0);
  CHECK_REL(climb_speed(ac, gl, 10000.0 * FT, m, isa).vcas, 300.0 * KT, kRound);
  CHECK_REL(climb_speed(ac, gl, std::nextafter(10000.0 * FT, 0.0), m, isa).vcas, 250.0 * KT, kRound);
  CHECK_REL(climb_speed(ac, gl, 1500.0 * FT, m, isa).vcas, (base + 10.0) * KT, kRound);
  CHECK_REL(climb_speed(ac, gl, std::nextafter(1500.0 * FT, 0.0), m, isa).vcas, (base + 5.0) * KT, kRound);
  CHECK_REL(climb_speed(ac, gl, 6000.0 * FT, m, isa).vcas, 250.0 * KT, kRound);
  // cruise: 14,000 ft (jet) is V_cr2, 3,000 ft is min(V_cr1, 220)
  CHECK_REL(cruise_speed(ac, 14000.0 * FT, isa).vcas, 310.0 * KT, kRound);
  CHECK_REL(cruise_speed(ac, std::nextafter(14000.0 * FT, 0.0), isa).vcas, 250.0 * KT, kRound);
  CHECK_REL(cruise_speed(ac, 3000.0 * FT, isa).vcas, 220.0 * KT, kRound);
  // descent at m_ref: 3,000 ft is min(V_des1, 220) = 220, not 1.3·97 + 50 = 176.1; 1,000 ft is +10
  CHECK_REL(descent_speed(ac, gl, 3000.0 * FT, 140000.0, isa).vcas, 220.0 * KT, kRound);
  CHECK_REL(descent_speed(ac, gl, std::nextafter(3000.0 * FT, 0.0), 140000.0, isa).vcas, 176.1 * KT, kRound);
  CHECK_REL(descent_speed(ac, gl, 1000.0 * FT, 140000.0, isa).vcas, (1.3 * 97.0 + 10.0) * KT, kRound);
  CHECK_REL(descent_speed(ac, gl, 10000.0 * FT, 140000.0, isa).vcas, 280.0 * KT, kRound);
}

TEST_CASE("climb_drag_uses_clean_polar", "[core][convention]") {
  // 3.6-2 is "valid for all situations except approach and landing": in TO and IC the climb drag
  // is the clean polar; the configuration only sets the minimum speed (156 demo cells).
  const auto ac = oracle::a306();
  // (At these speeds C_L ≈ 1.2-1.3, where the clean and TO polars of the A306 are close: they
  // differ by 0.7-4 %, still nine orders of magnitude above kRound.)
  for (double h_ft : {0.0, 1000.0, 1500.0}) {
    const auto p = point_performance(ac, gl, Phase::Climb, h_ft * FT, 140000.0, isa);
    INFO("h = " << h_ft << " ft, config " << int(p.config));
    CHECK(p.config == (h_ft < 400.0 ? Configuration::TO : Configuration::IC));
    const oracle::Atm o = oracle::bada37(h_ft * FT, 0.0);
    const double cl = 2.0 * 140000.0 * 9.80665 / (o.rho * p.vtas * p.vtas * 260.0);
    const double d_clean = (0.019 + 0.053 * cl * cl) * o.rho * p.vtas * p.vtas * 260.0 / 2.0;
    const double d_to = (0.033057 + 0.045362 * cl * cl) * o.rho * p.vtas * p.vtas * 260.0 / 2.0;
    CHECK_REL(p.drag_N, d_clean, kRound);
    CHECK(std::abs(p.drag_N - d_to) / d_to > 1e-3);
  }
}

TEST_CASE("approach_landing_fuel_is_max_of_idle_and_nominal", "[core][convention][fuel]") {
  // 3.9.1: in approach/landing the fuel flow is 3.9-3 on the AP/LD descent thrust. EUROCONTROL's
  // tables never go below the idle flow 3.9-4: f = max(f_min, f_nom) (8 demo cells with f_nom alone).
  const auto ac = oracle::a306();
  const double v = 140.0 * KT, h = 1000.0 * FT;
  const double idle = 26.805 * (1.0 - 1000.0 / 45700.0) / 60.0;
  const double eta = 0.881 * (1.0 + 140.0 / 16900.0);
  // small thrust: f_nom = η·5 kN = 4.4 kg/min < idle 26.2 kg/min → idle
  const double f_small = descent_fuel_flow(ac.opf, Configuration::LD, h, 5000.0, v);
  CHECK_REL(f_small, idle, kRound);
  CHECK(eta * 5.0 / 60.0 < idle);
  // large thrust: f_nom = η·100 kN = 88.9 kg/min > idle → nominal
  CHECK_REL(descent_fuel_flow(ac.opf, Configuration::AP, h, 100000.0, v), eta * 100.0 / 60.0, kRound);
  // clean descent: idle even at large thrust
  CHECK_REL(descent_fuel_flow(ac.opf, Configuration::CR, h, 100000.0, v), idle, kRound);
  // the A306 descent at FL0 is LD (1.3·97 + 5 = 131.1 kt < 1.3·109 + 10) with 0.36·T_max: nominal wins
  const auto p = point_performance(ac, gl, Phase::Descent, 0.0, 140000.0, isa);
  CHECK(p.config == Configuration::LD);
  const double tmax = 304000.0;  // jet law at h = 0
  CHECK_REL(p.thrust_N, 0.36 * tmax, kRound);
  CHECK_REL(p.fuel_kgps * 60.0, 0.881 * (1.0 + units::mps_to_kt(p.vtas) / 16900.0) * 0.36 * 304.0, kRound);
}

TEST_CASE("reduced_power_uses_opf_m_min_and_strict_cutoff", "[core][convention][thrust]") {
  // 3.8-1's m_min is the OPF minimum mass, not the table's low mass (788 demo cells); C_red applies
  // only for h < 0.8·h_max/act, strictly (the demo TP2M low mass sits exactly at 20,000 ft:
  // 0.8·25,000); h_max/act is 3.5-1 at the actual mass (84 cells if m_max is used).
  const auto tp = oracle::turboprop();  // m_min 13 t, m_max 23 t, h_MO 25000, h_max 22000, G_w 0.8
  const double m_low = table_masses(tp.opf, TableOptions{})[0];  // 15600 kg
  REQUIRE(m_low == 15600.0);
  // h_max/act(15600) = min(25000, 22000 + 0.8·(23000 − 15600) = 27920) = 25000 ft → cut at 20000 ft
  CHECK_REL(max_altitude_m(tp.opf, m_low, 0.0), 25000.0 * FT, kRound);
  const double c_opf = 1.0 - 0.25 * (23000.0 - 15600.0) / (23000.0 - 13000.0);  // 0.815
  const double c_lowmass = 1.0 - 0.25 * (23000.0 - 15600.0) / (23000.0 - 15600.0);  // 0.75 (wrong reading)
  const auto below = point_performance(tp, gl, Phase::Climb, 19000.0 * FT, m_low, isa);
  CHECK_REL(below.cpow_red, c_opf, kRound);
  CHECK(std::abs(below.cpow_red - c_lowmass) > 0.05);
  const auto at = point_performance(tp, gl, Phase::Climb, units::fl_to_m(200), m_low, isa);
  CHECK(at.cpow_red == 1.0);  // h = 0.8·h_max/act exactly: no reduction
  CHECK_REL(reduced_climb_power(tp.opf, gl, std::nextafter(units::fl_to_m(200), 0.0), m_low, 0.0), c_opf, kRound);
  // A306 nominal mass at FL260: h_max/act(140000) = 36069.7 ft → cut 28855.76 ft → reduced;
  // with h_max/act at m_max (31600 ft → cut 25280 ft) it would not be.
  const auto a = oracle::a306();
  const auto p = point_performance(a, gl, Phase::Climb, 26000.0 * FT, 140000.0, isa);
  CHECK_REL(p.cpow_red, 1.0 - 0.15 * (171700.0 - 140000.0) / (171700.0 - 87000.0), kRound);
  CHECK(point_performance(a, gl, Phase::Climb, 29000.0 * FT, 140000.0, isa).cpow_red == 1.0);
  // PointOptions::reduced_power = false switches it off
  PointOptions off;
  off.reduced_power = false;
  CHECK(point_performance(a, gl, Phase::Climb, 26000.0 * FT, 140000.0, isa, off).cpow_red == 1.0);
}

TEST_CASE("descent_configuration_applies_without_non_clean_data", "[core][convention][configuration]") {
  // Descent thrust and drag follow the 3.5 configuration even for models without non-clean data
  // (demo GA is in LD at FL0; 25 cells): the configuration is LD, thrust uses C_Tdes,ld, the drag
  // is the clean polar (3.6.1 last paragraph).
  const auto px = oracle::piston();  // (V_stall)_AP = (V_stall)_LD = 44 kt; descent FL0: 1.3·44 + 5 = 62.2 kt
  const auto p = point_performance(px, gl, Phase::Descent, 0.0, 1050.0, isa);
  CHECK_REL(units::mps_to_kt(p.vcas), 1.3 * 44.0 + 5.0, kRound);
  CHECK(p.config == Configuration::LD);  // 62.2 < 1.3·44 + 10 = 67.2 kt
  const double tmax = 1100.0 + 9000.0 / units::mps_to_kt(p.vtas);  // piston law at h = 0
  CHECK_REL(p.thrust_N, 0.04 * tmax, kRound);                          // C_Tdes,ld, not C_Tdes,low 0.16
  const oracle::Atm o = oracle::bada37(0.0, 0.0);
  const double cl = 2.0 * 1050.0 * 9.80665 / (o.rho * p.vtas * p.vtas * 16.0);
  CHECK_REL(p.drag_N, (0.016 + 0.042 * cl * cl) * o.rho * p.vtas * p.vtas * 16.0 / 2.0, kRound);
}

// The tie of 3.5 (b): at m_max (1,106 kg; also e.g. 735.6 kg) the computed CAS landed one or two ulps
// below V_min,AP + 10 kt and the point flew LD, with C_Tdes,ld (a quarter of the AP thrust) and a
// shallower descent; the rule now takes a speed within generic::kSpeedTieTol of a threshold as on it.
// Fails when: the tolerance is removed (LD at 735.6 and 1,106 kg); the rule takes V ≤ V_min,AP + 10 kt for LD.
TEST_CASE("descent_configuration_on_the_ap_ld_speed_tie_is_ap", "[core][convention][configuration][demo]") {
  // Demo GA (piston, (V_stall)_AP = (V_stall)_LD = 43 kt, no non-clean data): from 500 to 999 ft the
  // descent CAS is C_Vmin (V_stall)_LD √(m/m_ref) + 10 kt (4.3-6), exactly V_min,AP + 10 kt. V is
  // not below V_min,AP + 10 kt, so the configuration is AP (3.5: LD only when V < V_min,AP + 10 kt),
  // whatever the mass. The demo PTD agrees at m_ref: FL5 prints the AP thrust.
  const auto d = badatp::test::demo_dir();
  const AircraftModel ga{load_opf(d / "GA____.OPF"), load_apf(d / "GA____.APF")};
  const auto sections = badatp::test::read_demo_ptd("GA____");
  const auto& fl5 = sections.back().rows.at(1);
  REQUIRE(fl5[0] == "5");
  namespace ptd = badatp::test::ptd;
  const double t_ap = ga.opf.ctdes_app * oracle::t_max_climb(ga.opf, 500.0 * FT, std::stod(fl5[ptd::TAS]) * KT, 0.0);
  const double t_ld = ga.opf.ctdes_ld * oracle::t_max_climb(ga.opf, 500.0 * FT, std::stod(fl5[ptd::TAS]) * KT, 0.0);
  INFO("PTD GA FL5 descent thrust " << fl5[ptd::THRUST] << " N; C_Tdes,app T_max " << t_ap << ", C_Tdes,ld T_max "
                                    << t_ld);
  CHECK(std::abs(std::stod(fl5[ptd::THRUST]) - t_ap) < 1.0);  // AP (the TAS is printed to 0.01 kt)
  std::string ld_at;
  for (const double m : {613.0, 736.0, 900.0, 1055.0, 1106.0})
    for (const double h_ft : {500.0, 700.0, 999.0}) {
      const auto p = point_performance(ga, gl, Phase::Descent, h_ft * FT, m, isa);
      CHECK_REL(p.vcas, oracle::v_min_stall(ga.opf, Configuration::AP, m) + 10.0 * KT, 1e-14);  // the tie
      if (p.config != Configuration::AP) ld_at += fmt::format(" {} kg {} ft ({});", m, h_ft, to_string(p.config));
    }
  INFO("configuration other than AP at:" << ld_at);
  CHECK(ld_at.empty());
}

TEST_CASE("esf_uses_mach_law_above_crossover", "[core][convention][esf]") {
  // ESF per 3.1-6/3.1-7 with the constant-Mach law above the crossover (358 demo cells if constant
  // CAS everywhere). The manual's A306 PTD: FL290 0.78 (constant CAS), FL310 1.09 (constant Mach).
  const auto ac = oracle::a306();
  const auto p290 = point_performance(ac, gl, Phase::Climb, 29000.0 * FT, 104400.0, isa);
  const auto p310 = point_performance(ac, gl, Phase::Climb, 31000.0 * FT, 104400.0, isa);
  CHECK_FALSE(p290.constant_mach);
  CHECK(p310.constant_mach);
  CHECK(oracle::printed(p290.esf, 2) == "0.78");
  CHECK(oracle::printed(p310.esf, 2) == "1.09");
  const double kterm = 1.4 * 287.05287 * -0.0065 / (2.0 * 9.80665) * 0.79 * 0.79;
  CHECK_REL(p310.esf, 1.0 / (1.0 + kterm), kRound);
  // above the tropopause constant Mach: exactly 1 (PTD FL370: 1.00)
  CHECK(point_performance(ac, gl, Phase::Climb, 37000.0 * FT, 104400.0, isa).esf == 1.0);
}

// Fails when: gamma_rad() takes atan instead of asin: 86 gradient cells differ.
TEST_CASE("ptd_descent_gradient_is_asin", "[core][convention][demo]") {
  // The PTD's last descent column (gammaTAS [deg]) is asin(ROD/TAS) (5.2-3), not atan (86 demo
  // cells). Every descent row of the six demo PTDs: point_performance()'s gamma_rad() prints as the
  // table's gradient; the table's own column is the reference.
  badatp::test::CellCheck check;
  int atan_prints_otherwise = 0;
  for (const auto& stem : badatp::test::demo_models()) {
    const auto d = badatp::test::demo_dir();
    const AircraftModel ac{load_opf(d / (stem + ".OPF")), load_apf(d / (stem + ".APF"))};
    const auto sections = badatp::test::read_demo_ptd(stem);
    REQUIRE_FALSE(sections.back().climb);
    for (const auto& row : sections.back().rows) {
      namespace ptd = badatp::test::ptd;
      const auto p = point_performance(ac, gl, Phase::Descent, std::stod(row[ptd::FL]) * 100.0 * FT,
                                       std::stod(row[ptd::MASS]), isa);
      constexpr double deg = 180.0 / 3.14159265358979323846;
      check(fmt::format("{} descent FL{}", stem, row[ptd::FL]), "gammaTAS[deg]", p.gamma_rad() * deg, row[ptd::LAST]);
      if (!badatp::test::prints_as(std::atan(p.rocd_mps / p.vtas) * deg, row[ptd::LAST])) ++atan_prints_otherwise;
    }
  }
  check.report("descent gradient vs the demo PTDs");
  CHECK(check.compared == 135);  // the descent rows of the six PTDs
  // the column tells the readings apart: atan of the same ratio prints otherwise in this many cells
  CHECK(atan_prints_otherwise == 86);
}
