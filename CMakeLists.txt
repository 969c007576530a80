cmake_minimum_required(VERSION 3.20)
project(badatp VERSION 0.1.0 DESCRIPTION "BADA 3.7 aircraft trajectory predictor" LANGUAGES CXX)

# Options that only make sense when badatp is the top-level project default on only then.
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(BADATP_TOP_LEVEL ON)
else()
  set(BADATP_TOP_LEVEL OFF)
endif()
# The Python package (pyproject.toml, `pip install .`: scikit-build-core sets SKBUILD) builds the
# module of python/ only: no tools, tests, docs or C++ install rules, and position-independent code
# for the static libraries linked into the module.
if(SKBUILD)
  set(_badatp_extras OFF)
  set(_badatp_python ON)
else()
  set(_badatp_extras ${BADATP_TOP_LEVEL})
  set(_badatp_python OFF)
endif()
option(BADATP_BUILD_PYTHON "Build the Python module badatp._badatp (python/; needs nanobind)" ${_badatp_python})
if(BADATP_BUILD_PYTHON)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()
option(BADATP_BUILD_LOADER "Build the compiled BADA file loader (badatp::loader)" ON)
option(BADATP_BUILD_TOOLS "Build the command-line tools" ${_badatp_extras})
option(BADATP_BUILD_BENCHMARKS "With the tools: badatp-bench, badatp-bench-native and badatp-instructions" ON)
option(BADATP_BUILD_TESTS "Build the test suite" ${_badatp_extras})
option(BADATP_INSTALL "Generate the install target" ${_badatp_extras})
option(BADATP_WERROR "Treat compiler warnings as errors (badatp's own targets only)" OFF)
option(BADATP_FUZZ "Build the libFuzzer harnesses of tests/fuzz (clang; ASan+UBSan; use a separate build dir)" OFF)
set(BADATP_DEMO_DIR "" CACHE PATH "Existing copy of EUROCONTROL's BADA 3 demo dataset (else fetched from the pybada wheel at test time)")
set(BADATP_RELEASE_DIR "" CACHE PATH "A licensed BADA 3.x release directory to run the loader tests over")

if(BADATP_TOP_LEVEL)
  if(NOT CMAKE_CXX_STANDARD)
    set(CMAKE_CXX_STANDARD 20)
  endif()
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  set(CMAKE_CXX_EXTENSIONS OFF)
  if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
  endif()
endif()

include(GNUInstallDirs)

# Header-only core.
add_library(badatp INTERFACE)
add_library(badatp::badatp ALIAS badatp)
target_include_directories(badatp INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(badatp INTERFACE cxx_std_17)
# The Eigen-array part (badatp/arrays.hpp: the batch and the fleet): badatp::arrays. The scalar core
# (badatp::badatp) needs only C++17. Without Eigen there is no badatp::arrays (and no tools or tests).
find_package(Eigen3 3.4 NO_MODULE)
if(TARGET Eigen3::Eigen)
  add_library(badatp_arrays INTERFACE)
  add_library(badatp::arrays ALIAS badatp_arrays)
  set_target_properties(badatp_arrays PROPERTIES EXPORT_NAME arrays)
  target_link_libraries(badatp_arrays INTERFACE badatp::badatp Eigen3::Eigen)
elseif(BADATP_BUILD_TOOLS OR BADATP_BUILD_TESTS)
  message(FATAL_ERROR "Eigen 3.4 (Debian: libeigen3-dev) is needed for the tools and the tests")
endif()

# Routes on WGS84 (route.hpp, route_prediction.hpp): the core plus GeographicLib (Debian
# libgeographiclib-dev ships a pkg-config file and a find module, no CMake package config).
find_path(GeographicLib_INCLUDE_DIR GeographicLib/Geodesic.hpp)
find_library(GeographicLib_LIBRARY NAMES GeographicLib Geographic)
if(GeographicLib_INCLUDE_DIR AND GeographicLib_LIBRARY)
  add_library(badatp_route INTERFACE)
  add_library(badatp::route ALIAS badatp_route)
  set_target_properties(badatp_route PROPERTIES EXPORT_NAME route)
  target_include_directories(badatp_route SYSTEM INTERFACE "${GeographicLib_INCLUDE_DIR}")
  target_link_libraries(badatp_route INTERFACE badatp::badatp "${GeographicLib_LIBRARY}")
elseif(BADATP_BUILD_TOOLS OR BADATP_BUILD_TESTS)
  message(FATAL_ERROR "GeographicLib (Debian: libgeographiclib-dev) is needed for the tools and the tests")
endif()

set(BADATP_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
if(BADATP_WERROR)
  list(APPEND BADATP_WARNINGS -Werror)
endif()

if(BADATP_BUILD_LOADER)
  find_package(fmt 9 REQUIRED)
  find_package(nlohmann_json 3 REQUIRED)
  add_library(badatp_loader
    src/fields.cpp src/opf.cpp src/apf.cpp src/table_writer.cpp
    src/gpf.cpp src/synonym.cpp src/table_reader.cpp src/database.cpp src/writer.cpp src/flight_plan_reader.cpp)
  add_library(badatp::loader ALIAS badatp_loader)
  set_target_properties(badatp_loader PROPERTIES EXPORT_NAME loader OUTPUT_NAME badatp_loader)
  target_link_libraries(badatp_loader PUBLIC badatp::badatp PRIVATE fmt::fmt)
  # nlohmann_json (header-only, src/flight_plan_reader.cpp only) is a build-time dependency: its include
  # directories and definitions rather than a PRIVATE link, which a static library would export
  # ($<LINK_ONLY:...>) and so make every consumer of badatp::loader find nlohmann_json too.
  target_include_directories(badatp_loader SYSTEM PRIVATE
    $<TARGET_PROPERTY:nlohmann_json::nlohmann_json,INTERFACE_INCLUDE_DIRECTORIES>)
  target_compile_definitions(badatp_loader PRIVATE
    $<TARGET_PROPERTY:nlohmann_json::nlohmann_json,INTERFACE_COMPILE_DEFINITIONS>)
  target_compile_features(badatp_loader PUBLIC cxx_std_17)
  if(BADATP_TOP_LEVEL)
    target_compile_options(badatp_loader PRIVATE ${BADATP_WARNINGS})
  endif()
endif()

# GRIB weather (badatp/loader/weather_grib.hpp: GFS, ERA5 … on pressure levels into a GriddedWeather): the
# loader plus ecCodes' C library (Debian libeccodes-dev), found by path like GeographicLib rather than
# through ecCodes' CMake package config (which may pull in its Fortran targets).
if(BADATP_BUILD_LOADER)
  find_path(ECCODES_INCLUDE_DIR eccodes.h)
  find_library(ECCODES_LIBRARY eccodes)
  if(ECCODES_INCLUDE_DIR AND ECCODES_LIBRARY)
    add_library(badatp_weather STATIC src/weather_grib.cpp)
    add_library(badatp::weather ALIAS badatp_weather)
    set_target_properties(badatp_weather PROPERTIES EXPORT_NAME weather OUTPUT_NAME badatp_weather)
    target_include_directories(badatp_weather SYSTEM PRIVATE "${ECCODES_INCLUDE_DIR}")
    target_link_libraries(badatp_weather PUBLIC badatp::loader "${ECCODES_LIBRARY}" PRIVATE fmt::fmt)
    target_compile_features(badatp_weather PUBLIC cxx_std_17)
    if(BADATP_TOP_LEVEL)
      target_compile_options(badatp_weather PRIVATE ${BADATP_WARNINGS})
    endif()
  elseif(BADATP_BUILD_TOOLS OR BADATP_BUILD_TESTS)
    message(FATAL_ERROR "ecCodes (Debian: libeccodes-dev) is needed for the tools and the tests (GRIB weather)")
  else()
    message(STATUS "ecCodes not found (Debian: libeccodes-dev): no badatp::weather")
  endif()
endif()

# API reference: `cmake --build <dir> --target docs` runs Doxygen (Debian: doxygen) over include/badatp
# with docs/Doxyfile.in (every warning is an error) into <dir>/docs/html. The ctest entry
# api_reference_docs (tests/CMakeLists.txt) runs the same Doxyfile.
option(BADATP_BUILD_DOCS "Define the docs target (API reference, Doxygen) when Doxygen is found" ${_badatp_extras})
if(BADATP_BUILD_DOCS)
  find_package(Doxygen)
  if(TARGET Doxygen::doxygen)
    set(BADATP_DOCS_OUTPUT_DIR "${PROJECT_BINARY_DIR}/docs")
    set(BADATP_DOXYFILE "${BADATP_DOCS_OUTPUT_DIR}/Doxyfile")
    configure_file(docs/Doxyfile.in "${BADATP_DOXYFILE}" @ONLY)
    add_custom_target(docs
      COMMAND Doxygen::doxygen "${BADATP_DOXYFILE}"
      WORKING_DIRECTORY "${BADATP_DOCS_OUTPUT_DIR}"
      COMMENT "API reference (Doxygen ${DOXYGEN_VERSION}): ${BADATP_DOCS_OUTPUT_DIR}/html/index.html"
      VERBATIM)
  else()
    message(STATUS "Doxygen not found (Debian: doxygen): no docs target, no api_reference_docs test")
  endif()
endif()

if(BADATP_BUILD_TOOLS AND BADATP_BUILD_LOADER)
  add_subdirectory(tools)
endif()

if(BADATP_BUILD_TESTS AND BADATP_BUILD_LOADER)
  enable_testing()
  add_subdirectory(tests)
endif()

if(BADATP_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

if(BADATP_BUILD_PYTHON)
  add_subdirectory(python)
endif()

if(BADATP_INSTALL)
  include(cmake/install.cmake)
endif()
