/// @file
/// @brief The Eigen-array part of the core: the batch point kernel and the fleet.
///
/// Both are the generic model (badatp.hpp) evaluated on blocks of conditions or aircraft. Needs
/// Eigen 3.4 (CMake target badatp::arrays).
#pragma once

#include "badatp/badatp.hpp"
#include "badatp/numeric_eigen.hpp"
#include "badatp/batch.hpp"
#include "badatp/fleet.hpp"
