/// @file
/// @brief The Eigen-array part of the core: the batch point kernel and the fleet.
///
/// Both are the generic model (badatp.hpp) evaluated on blocks of conditions or aircraft. Needs
/// Eigen 3.4 (CMake target badatp::arrays).
#pragma once

#include "badatp/badatp.hpp"
#include "badatp/arrays/numeric_eigen.hpp"
#include "badatp/arrays/batch.hpp"
#include "badatp/arrays/fleet.hpp"
