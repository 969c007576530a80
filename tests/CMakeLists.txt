find_package(Catch2 2.13 REQUIRED)
include(Catch)
find_package(Python3 REQUIRED COMPONENTS Interpreter)

# EUROCONTROL's demo dataset: an existing copy (BADATP_DEMO_DIR) or fetched from the pybada wheel
# into the build tree by a ctest fixture (cached; never committed).
if(BADATP_DEMO_DIR)
  set(BADATP_DEMO_PATH "${BADATP_DEMO_DIR}")
else()
  set(BADATP_DEMO_PATH "${PROJECT_BINARY_DIR}/demo-data/BADA3")
endif()
add_test(NAME fetch_demo_data
         COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/tools/fetch-demo-data.py ${BADATP_DEMO_PATH})
set_tests_properties(fetch_demo_data PROPERTIES FIXTURES_SETUP demo_data TIMEOUT 300)

add_library(badatp_test_main OBJECT test_main.cpp)
target_link_libraries(badatp_test_main PUBLIC Catch2::Catch2)

# badatp_add_test(<name> SOURCES <files...> [DEMO]) — one Catch2 executable, test cases discovered by ctest.
function(badatp_add_test name)
  cmake_parse_arguments(T "DEMO" "" "SOURCES" ${ARGN})
  add_executable(${name} ${T_SOURCES} $<TARGET_OBJECTS:badatp_test_main>)
  target_link_libraries(${name} PRIVATE badatp::loader Catch2::Catch2 fmt::fmt)
  target_compile_options(${name} PRIVATE ${BADATP_WARNINGS})
  target_compile_definitions(${name} PRIVATE
    BADATP_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
    BADATP_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
    BADATP_RELEASE_DIR="${BADATP_RELEASE_DIR}")
  set(props ENVIRONMENT "BADATP_DEMO_DIR=${BADATP_DEMO_PATH}")
  if(T_DEMO)
    list(APPEND props FIXTURES_REQUIRED demo_data)
  endif()
  catch_discover_tests(${name} TEST_PREFIX "${name}:" PROPERTIES ${props})
endfunction()

badatp_add_test(test_tables DEMO SOURCES test_tables.cpp)
badatp_add_test(test_manual_a306 SOURCES test_manual_a306.cpp)

# --- Packaging checks --------------------------------------------------------------------------
# Every public header compiles alone as strict C++17 (part of the build; re-run as a ctest entry).
add_subdirectory(header_check)

# tests/consumer built against badatp as a downstream project would use it: installed prefix
# (find_package + CMAKE_PREFIX_PATH), build tree (badatp_DIR) and add_subdirectory. Same generator,
# compiler and flags as this build; offline.
function(badatp_add_consumer_test mode)
  add_test(NAME consumer_${mode}
           COMMAND "${CMAKE_COMMAND}"
                   "-DMODE=${mode}"
                   "-DBADATP_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
                   "-DBADATP_BINARY_DIR=${PROJECT_BINARY_DIR}"
                   "-DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer-${mode}"
                   "-DCONFIG=$<CONFIG>"
                   "-DGENERATOR=${CMAKE_GENERATOR}"
                   "-DCXX_COMPILER=${CMAKE_CXX_COMPILER}"
                   "-DCXX_FLAGS=${CMAKE_CXX_FLAGS}"
                   "-DLINKER_FLAGS=${CMAKE_EXE_LINKER_FLAGS}"
                   ${ARGN}
                   -P "${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer.cmake")
  set_tests_properties(consumer_${mode} PROPERTIES LABELS "packaging" TIMEOUT 600)
endfunction()
if(BADATP_INSTALL)
  badatp_add_consumer_test(install)
  badatp_add_consumer_test(build-tree)
endif()
# Compiles the loader again from source: give it both cores rather than sharing them.
badatp_add_consumer_test(subdirectory -DJOBS=2)
set_tests_properties(consumer_subdirectory PROPERTIES PROCESSORS 2)
if(TARGET ptf-generator AND TARGET ptf-diff)
  include(tools.cmake)
endif()
badatp_add_test(test_trajectory DEMO SOURCES test_trajectory.cpp)
badatp_add_test(test_core SOURCES test_core.cpp)
badatp_add_test(test_core_envelope SOURCES test_core_envelope.cpp)
badatp_add_test(test_core_conventions SOURCES test_core_conventions.cpp)
badatp_add_test(test_core_ptd SOURCES test_core_ptd.cpp)
badatp_add_test(test_core_sweep SOURCES test_core_sweep.cpp)
badatp_add_test(test_loader DEMO SOURCES test_loader.cpp test_loader_malformed.cpp)
# Reliability (issue 7): fuzz-harness regression replay (every build), envelope and flight sweeps,
# API edge cases, tool edge cases (tools.cmake).
include(fuzz/replay.cmake)
badatp_add_test(test_envelope_sweep DEMO SOURCES test_envelope_sweep.cpp)
badatp_add_test(test_batch DEMO SOURCES test_batch.cpp)
badatp_add_test(test_flight_sweep DEMO SOURCES test_flight_sweep.cpp)
badatp_add_test(test_fleet DEMO SOURCES test_fleet.cpp)
badatp_add_test(test_api_edges SOURCES test_api_edges.cpp)

# The README's API example, extracted from README.md at configure time, compiled and run on data/.
file(READ ${PROJECT_SOURCE_DIR}/README.md BADATP_README)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/README.md)
string(REGEX MATCH "<!-- readme-example-begin -->[^`]*```cpp\n(.*)```[^`]*<!-- readme-example-end -->" _m "${BADATP_README}")
if(NOT CMAKE_MATCH_1)
  message(FATAL_ERROR "README.md: no example between readme-example-begin/end")
endif()
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/readme_example.cpp "${CMAKE_MATCH_1}")
add_executable(readme_example ${CMAKE_CURRENT_BINARY_DIR}/readme_example.cpp)
target_link_libraries(readme_example PRIVATE badatp::loader)
target_compile_options(readme_example PRIVATE ${BADATP_WARNINGS})
add_test(NAME readme_example COMMAND readme_example ${PROJECT_SOURCE_DIR}/data)
set_tests_properties(readme_example PROPERTIES PASS_REGULAR_EXPRESSION "FL240 climb: TAS [0-9.]+ kt.*flight: [0-9.]+ min")
badatp_add_test(test_trajectory_regression DEMO SOURCES test_trajectory_regression.cpp)
