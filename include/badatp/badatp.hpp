// badatp — umbrella header of the header-only BADA 3.7 core (C++17, no dependencies). The batch
// and the fleet, which need Eigen, are in badatp/arrays.hpp.
#pragma once

#include "badatp/version.hpp"
#include "badatp/units.hpp"
#include "badatp/phase.hpp"
#include "badatp/numeric.hpp"
#include "badatp/atmosphere.hpp"
#include "badatp/airspeed.hpp"
#include "badatp/energy_share.hpp"
#include "badatp/model.hpp"
#include "badatp/envelope.hpp"
#include "badatp/configuration.hpp"
#include "badatp/aerodynamics.hpp"
#include "badatp/thrust.hpp"
#include "badatp/fuel.hpp"
#include "badatp/coefficients.hpp"
#include "badatp/speed_schedule.hpp"
#include "badatp/point.hpp"
#include "badatp/performance_table.hpp"
#include "badatp/flight.hpp"
#include "badatp/trajectory.hpp"
