/// @file
/// @brief The table engine behind the PTF (6.6) and PTD (6.7): point performance over EUROCONTROL's
/// flight-level grid at three masses, no integration (6.6 note j).
#pragma once

#include <array>
#include <cmath>
#include <vector>

#include "badatp/model/point.hpp"

namespace badatp {

/// Mass levels [kg] and conditions of a performance table.
struct TableOptions {
  double mass_low_kg = 0;      ///< ≤ 0: 1.2·m_min rounded to whole kg (6.6; test "low_mass_is_rounded_to_kg")
  double mass_nominal_kg = 0;  ///< ≤ 0: m_ref
  double mass_high_kg = 0;     ///< ≤ 0: m_max
  Environment env{};           ///< ΔT_ISA [K] and atmosphere model of the table
};

/// One flight level of the table.
struct TableRow {
  int fl = 0;                                ///< flight level [100 ft]
  bool has_cruise = false;                   ///< cruise only from FL30 (6.6 note a)
  std::array<PointPerformance, 3> cruise{};  ///< low, nominal, high mass
  std::array<PointPerformance, 3> climb{};   ///< low, nominal, high mass
  PointPerformance descent{};                ///< nominal mass
};

/// A complete performance table.
struct PerformanceTable {
  std::array<double, 3> mass_kg{};  ///< low, nominal, high [kg]
  Environment env{};                ///< ΔT_ISA [K] and atmosphere model
  std::vector<TableRow> rows;       ///< one per flight level of table_flight_levels(), increasing
};

/// The masses [kg] of a table: low, nominal, high.
/// @param opf the model (m_min, m_ref, m_max [t])
/// @param o the requested masses [kg] (≤ 0: the defaults of TableOptions)
/// @return low, nominal and high mass [kg]
inline std::array<double, 3> table_masses(const Opf& opf, const TableOptions& o) noexcept {
  const double low = o.mass_low_kg > 0 ? o.mass_low_kg : std::round(1.2 * opf.m_min_t * units::tonne);
  const double nom = o.mass_nominal_kg > 0 ? o.mass_nominal_kg : opf.m_ref_t * units::tonne;
  const double high = o.mass_high_kg > 0 ? o.mass_high_kg : opf.m_max_t * units::tonne;
  return {low, nom, high};
}

/// EUROCONTROL's flight-level grid (as in the demo PTF files): 0, 5, 10, 15, 20, 30, 40, then every
/// 20 FL from 60 to 280, 290, then every 20 FL below h_MO, then h_MO itself.
/// @param opf the model (h_MO [ft], > 0)
/// @return the flight levels [100 ft], increasing, the last one h_MO rounded down
inline std::vector<int> table_flight_levels(const Opf& opf) {
  std::vector<int> fls{0, 5, 10, 15, 20, 30, 40};
  const int fl_max = static_cast<int>(std::floor(opf.h_mo_ft / 100.0 + 1e-9));
  std::vector<int> out;
  for (int fl : fls)
    if (fl <= fl_max) out.push_back(fl);
  for (int fl = 60; fl <= 280 && fl <= fl_max; fl += 20) out.push_back(fl);
  for (int fl = 290; fl < fl_max; fl += 20) out.push_back(fl);
  if (out.back() != fl_max) out.push_back(fl_max);
  return out;
}

/// Point performance over the grid: climb at three masses with reduced power, cruise at three masses
/// from FL30, descent at nominal mass.
/// @param ac the aircraft model
/// @param gl the global parameters
/// @param o the masses [kg] and the environment
/// @return the table, one row per flight level of table_flight_levels()
inline PerformanceTable performance_table(const AircraftModel& ac, const Globals& gl, const TableOptions& o = {}) {
  PerformanceTable t;
  t.mass_kg = table_masses(ac.opf, o);
  t.env = o.env;
  // Once per table, not per point: the coefficients, the crossovers and the three schedules.
  const PreparedPoint pt(ac, gl, o.env);
  const auto fls = table_flight_levels(ac.opf);
  t.rows.reserve(fls.size());
  for (int fl : fls) {
    TableRow row;
    row.fl = fl;
    const double h = units::fl_to_m(fl);
    row.has_cruise = fl >= 30;
    for (std::size_t i = 0; i < 3; ++i) {
      const double m = t.mass_kg[i];
      row.climb[i] = pt.at(Phase::Climb, h, m);
      if (row.has_cruise) row.cruise[i] = pt.at(Phase::Cruise, h, m);
    }
    const double m = t.mass_kg[1];
    row.descent = pt.at(Phase::Descent, h, m);
    t.rows.push_back(row);
  }
  return t;
}

}  // namespace badatp
