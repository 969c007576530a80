/// @file
/// @brief Umbrella header of the header-only BADA 3.7 core (C++17, no dependencies).
///
/// The batch and the fleet, which need Eigen, are in badatp/arrays.hpp.
#pragma once

/// @mainpage badatp API reference
///
/// badatp is a header-only C++17 implementation of the BADA 3.7 aircraft performance model (total
/// energy model, atmosphere, thrust, drag, fuel, flight envelope, airline procedures) and a
/// trajectory predictor on it. Section and equation numbers ("3.7.1", "eq. 3.7-1") refer to the
/// BADA 3.7 User Manual (EEC Technical/Scientific Report No. 2009-003).
///
/// - badatp/badatp.hpp: the scalar core (namespace badatp): atmosphere and speeds, point
///   performance, performance tables, step() and predict().
/// - badatp/arrays.hpp: the batch (point_performance_batch()) and the fleet (BasicFleet) on Eigen
///   arrays.
/// - badatp/loader.hpp: the compiled loader of BADA files (OPF, APF, BADA.GPF, synonym files,
///   PTF/PTD) and their writers; every failure is a badatp::LoadError.
/// - namespace badatp::generic: each formula once, over the number type (double or an Eigen
///   array) and the numeric policy (num::Exact, num::Fast); badatp::num: that numeric layer.
///
/// Units are SI (m, s, kg, N, K, Pa, rad) unless the name says otherwise (`_ft`, `_kt`, `_t`,
/// `_deg`, ...); CAS, TAS and Mach are `vcas`, `vtas`, `mach`. The scalar model functions are
/// noexcept and follow IEEE arithmetic outside their domain (NaN in, NaN out). predict(), step() and
/// BasicFleet::step() throw std::invalid_argument for input outside its domain (check_flight()),
/// and predict() throws PredictionError when no complete profile exists.

#include "badatp/version.hpp"
#include "badatp/model/units.hpp"
#include "badatp/model/phase.hpp"
#include "badatp/model/numeric.hpp"
#include "badatp/model/atmosphere.hpp"
#include "badatp/model/airspeed.hpp"
#include "badatp/model/energy_share.hpp"
#include "badatp/model/aircraft.hpp"
#include "badatp/model/envelope.hpp"
#include "badatp/model/configuration.hpp"
#include "badatp/model/aerodynamics.hpp"
#include "badatp/model/thrust.hpp"
#include "badatp/model/fuel.hpp"
#include "badatp/model/coefficients.hpp"
#include "badatp/model/speed_schedule.hpp"
#include "badatp/model/point.hpp"
#include "badatp/model/performance_table.hpp"
#include "badatp/air/wind.hpp"
#include "badatp/flight/inputs.hpp"
#include "badatp/flight/state.hpp"
#include "badatp/flight/outputs.hpp"
#include "badatp/flight/setup.hpp"
#include "badatp/flight/trajectory.hpp"
#include "badatp/flight/from_state.hpp"
