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
# Catch2's runner (test discovery, reporting) unoptimised: 14 s to compile instead of 33 s at -O2 -g.
# The tests' own code and Catch's assertions are compiled in the test files, at the build's flags.
target_compile_options(badatp_test_main PRIVATE $<$<NOT:$<CONFIG:Debug>>:-O0>)

# badatp_add_test(<name> SOURCES <files...> [DEMO]) — one Catch2 executable, test cases discovered by ctest.
function(badatp_add_test name)
  cmake_parse_arguments(T "DEMO" "" "SOURCES" ${ARGN})
  add_executable(${name} ${T_SOURCES} $<TARGET_OBJECTS:badatp_test_main>)
  target_link_libraries(${name} PRIVATE badatp::loader badatp::arrays Catch2::Catch2 fmt::fmt)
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
# compiler and CMAKE_CXX_FLAGS as this build; the consumer (and, added as a subdirectory, badatp with
# it) built in Debug (run_consumer.cmake's CONSUMER_CONFIG); offline.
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

# --- The checkers of the command tests, tested themselves --------------------------------------
# expect_failure.cmake and expect_output.cmake must fail (WILL_FAIL) when the command under test
# does the wrong thing in exactly one respect, and pass on the positive controls (expect_check_ok_*)
# that differ from the WILL_FAIL cases only in that respect; a checker that accepted everything, or
# rejected everything, fails one of the two groups. (No ";" in the sh scripts: add_test would split
# the argument there.)
set(EXPECT_FAILURE ${CMAKE_CURRENT_SOURCE_DIR}/expect_failure.cmake)
set(EXPECT_OUTPUT ${CMAKE_CURRENT_SOURCE_DIR}/expect_output.cmake)
set(EXPECT_CHECK_OUT ${CMAKE_CURRENT_BINARY_DIR}/expect-check)
file(MAKE_DIRECTORY ${EXPECT_CHECK_OUT})
function(badatp_expect_check name will_fail)
  add_test(NAME expect_check_${name} COMMAND ${CMAKE_COMMAND} ${ARGN})
  set_tests_properties(expect_check_${name} PROPERTIES WILL_FAIL ${will_fail} LABELS "selftest")
endfunction()
set(_err "-DEXPECT_STDERR=^tool: error: bad input")
badatp_expect_check(ok_failure OFF -DEXPECT_RC=2 ${_err} -DOUTFILE=${EXPECT_CHECK_OUT}/ok.out -P ${EXPECT_FAILURE}
                    sh -c "echo 'tool: error: bad input' >&2 && exit 2")
badatp_expect_check(failure_rejects_cmake_true ON -DEXPECT_RC=2 ${_err} -P ${EXPECT_FAILURE}
                    ${CMAKE_COMMAND} -E true)
badatp_expect_check(failure_rejects_status_0 ON -DEXPECT_RC=2 ${_err} -P ${EXPECT_FAILURE}
                    sh -c "echo 'tool: error: bad input' >&2 && exit 0")
badatp_expect_check(failure_rejects_status_1 ON -DEXPECT_RC=2 ${_err} -P ${EXPECT_FAILURE}
                    sh -c "echo 'tool: error: bad input' >&2 && exit 1")
badatp_expect_check(failure_rejects_other_message ON -DEXPECT_RC=2 ${_err} -P ${EXPECT_FAILURE}
                    sh -c "echo 'tool: error: something else' >&2 && exit 2")
badatp_expect_check(failure_rejects_message_on_stdout ON -DEXPECT_RC=2 ${_err} -P ${EXPECT_FAILURE}
                    sh -c "echo 'tool: error: bad input' && exit 2")
badatp_expect_check(failure_rejects_partial_stdout ON -DEXPECT_RC=2 ${_err} -P ${EXPECT_FAILURE}
                    sh -c "echo 'tool: error: bad input' >&2 && echo 'FL  0 |' && exit 2")
set(_file ${EXPECT_CHECK_OUT}/partial.out)
badatp_expect_check(failure_rejects_left_file ON -DEXPECT_RC=2 ${_err} -DOUTFILE=${_file}
                    -P ${EXPECT_FAILURE} sh -c "echo 'tool: error: bad input' >&2 && echo partial >\"$0\" && exit 2" ${_file})
badatp_expect_check(failure_rejects_missing_regex ON -DEXPECT_RC=2 -P ${EXPECT_FAILURE}
                    sh -c "echo 'tool: error: bad input' >&2 && exit 2")
badatp_expect_check(failure_rejects_missing_program ON -DEXPECT_RC=2 "-DEXPECT_STDERR=.*" -P ${EXPECT_FAILURE}
                    ${EXPECT_CHECK_OUT}/no-such-program)
set(_out "-DEXPECT_STDOUT=^FL240 climb: [0-9]+ kt")
badatp_expect_check(ok_output OFF ${_out} -P ${EXPECT_OUTPUT} sh -c "echo 'FL240 climb: 300 kt'")
badatp_expect_check(ok_output_last_arg OFF ${_out} -DLAST_ARG=--version -P ${EXPECT_OUTPUT}
                    sh -c "[ \"$0\" = --version ] && echo 'FL240 climb: 300 kt'")
badatp_expect_check(output_rejects_status_1 ON ${_out} -P ${EXPECT_OUTPUT}
                    sh -c "echo 'FL240 climb: 300 kt' && exit 1")
badatp_expect_check(output_rejects_other_output ON ${_out} -P ${EXPECT_OUTPUT}
                    sh -c "echo 'FL240 climb: fast'")
badatp_expect_check(output_rejects_output_on_stderr ON ${_out} -P ${EXPECT_OUTPUT}
                    sh -c "echo 'FL240 climb: 300 kt' >&2")

if(TARGET ptf-generator AND TARGET ptf-diff)
  include(tools.cmake)
endif()
badatp_add_test(test_trajectory DEMO SOURCES test_trajectory.cpp)
badatp_add_test(test_core SOURCES test_core.cpp)
badatp_add_test(test_core_envelope SOURCES test_core_envelope.cpp)
badatp_add_test(test_core_conventions DEMO SOURCES test_core_conventions.cpp)
badatp_add_test(test_core_ptd SOURCES test_core_ptd.cpp)
badatp_add_test(test_core_sweep SOURCES test_core_sweep.cpp)
badatp_add_test(test_loader DEMO SOURCES test_loader.cpp test_loader_malformed.cpp)
# Reliability: fuzz-harness regression replay (every build), envelope and flight sweeps, API edge
# cases, tool edge cases (tools.cmake).
include(fuzz/replay.cmake)
badatp_add_test(test_envelope_sweep DEMO SOURCES test_envelope_sweep.cpp)
badatp_add_test(test_batch DEMO SOURCES test_batch.cpp)
badatp_add_test(test_flight_sweep DEMO SOURCES test_flight_sweep.cpp)
badatp_add_test(test_fleet DEMO SOURCES test_fleet.cpp)
# In every Debug build (the asan preset's among them) at -Og, the two test files whose flights take
# longest there. At -O0 the fleet's Eigen kernel ran the two whole-flight comparisons in 76 s and 45 s
# under ASan+UBSan at 250 aircraft; at -Og in 5.5 s each in ctest (6.2 s run alone), for 83 s of
# compiling instead of 42 s (-O1: 154 s).
target_compile_options(test_fleet PRIVATE $<$<CONFIG:Debug>:-Og>)
target_compile_options(test_flight_sweep PRIVATE $<$<CONFIG:Debug>:-Og>)
badatp_add_test(test_api_edges SOURCES test_api_edges.cpp)
badatp_add_test(test_short_leg DEMO SOURCES test_short_leg.cpp)
target_link_libraries(test_short_leg PRIVATE badatp::route)
badatp_add_test(test_sample_output DEMO SOURCES test_sample_output.cpp)
target_link_libraries(test_sample_output PRIVATE badatp::route)
badatp_add_test(test_level_flight DEMO SOURCES test_level_flight.cpp)
target_link_libraries(test_level_flight PRIVATE badatp::route)

# The README's C++ examples, extracted from README.md at configure time, compiled and run on data/:
# the API example and the real-flights example (each between its begin/end markers), each with the
# output it must print.
file(READ ${PROJECT_SOURCE_DIR}/README.md BADATP_README)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/README.md)
function(badatp_readme_example name marker expect_var expect)
  string(REGEX MATCH "<!-- ${marker}-begin -->[^`]*```cpp\n(.*)```[^`]*<!-- ${marker}-end -->" _m "${BADATP_README}")
  if(NOT CMAKE_MATCH_1)
    message(FATAL_ERROR "README.md: no example between ${marker}-begin/end")
  endif()
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/${name}.cpp "${CMAKE_MATCH_1}")
  add_executable(${name} ${CMAKE_CURRENT_BINARY_DIR}/${name}.cpp)
  target_link_libraries(${name} PRIVATE badatp::loader)
  target_compile_options(${name} PRIVATE ${BADATP_WARNINGS})
  add_test(NAME ${name}
           COMMAND ${CMAKE_COMMAND} "-D${expect_var}=${expect}"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_output.cmake $<TARGET_FILE:${name}> ${PROJECT_SOURCE_DIR}/data)
endfunction()
badatp_readme_example(readme_example readme-example EXPECT_STDOUT "FL240 climb: TAS [0-9.]+ kt.*flight: [0-9.]+ min")
# The real-flights example prints exactly what README shows after it (its "prints" block).
string(REGEX MATCH "<!-- readme-real-flights-example-end -->[^`]*```\n([^`]*)```" _m "${BADATP_README}")
if(NOT CMAKE_MATCH_1)
  message(FATAL_ERROR "README.md: no output block after readme-real-flights-example-end")
endif()
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/readme_real_flights_example.expected "${CMAKE_MATCH_1}")
badatp_readme_example(readme_real_flights_example readme-real-flights-example EXPECT_STDOUT_FILE
                      ${CMAKE_CURRENT_BINARY_DIR}/readme_real_flights_example.expected)

badatp_add_test(test_trajectory_regression DEMO SOURCES test_trajectory_regression.cpp)

# Each equation of sections 3-5 is implemented on one line of the library (one physics for every
# width): at most one code-line citation per equation under include/, and the equations' physical
# constants (badatp::constants, generic::p_exponent) used only in their home headers of model/ (the
# ones whose equations contain them), except the uses that tools/citations-allow.txt lists, each with
# its reason, until they are fixed (an entry that no longer matches fails the test). The self-test
# checks that the checker reports a duplicate, and counts ranges and lists but not comment-only
# lines, and that it reports planted uses of constants outside their homes but not the home's own.
add_test(NAME equation_citations_once COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/tools/check-citations.py
         --allow ${PROJECT_SOURCE_DIR}/tools/citations-allow.txt ${PROJECT_SOURCE_DIR}/include)
add_test(NAME equation_citations_selftest COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/tools/check-citations.py
         --self-test)

# The API reference builds without a warning: Doxygen over include/badatp with WARN_AS_ERROR =
# FAIL_ON_WARNINGS (docs/Doxyfile.in), so an undocumented public entity, parameter or return value,
# or a documentation error, fails this test. It runs the Doxyfile of the docs target directly rather
# than `cmake --build --target docs`: no second build tool in the build tree while header_check
# runs one.
if(TARGET docs)
  add_test(NAME api_reference_docs COMMAND Doxygen::doxygen "${BADATP_DOXYFILE}"
           WORKING_DIRECTORY "${BADATP_DOCS_OUTPUT_DIR}")
  set_tests_properties(api_reference_docs PROPERTIES LABELS "docs" TIMEOUT 300)
endif()
badatp_add_test(test_flight_plan SOURCES test_flight_plan.cpp)
badatp_add_test(test_route DEMO SOURCES test_route.cpp)
target_link_libraries(test_route PRIVATE badatp::route)
badatp_add_test(test_from_state DEMO SOURCES test_from_state.cpp)
badatp_add_test(test_estimation DEMO SOURCES test_estimation.cpp)
target_link_libraries(test_estimation PRIVATE badatp::route)
target_link_libraries(test_from_state PRIVATE badatp::route)
badatp_add_test(test_weather SOURCES test_weather.cpp)
target_link_libraries(test_weather PRIVATE badatp::route)
# The GRIB weather reader (badatp::weather) over GRIB files that tests/support/grib_writer.hpp writes
# with ecCodes (into weather-tmp/ of this build directory), and badatp-make-test-grib: the synthetic
# GRIB files of the tool tests and the README example (uniform, jet stream, linear fields, broken
# files; built with the tests, not installed).
badatp_add_test(test_weather_loader SOURCES test_weather_loader.cpp)
target_link_libraries(test_weather_loader PRIVATE badatp::weather)
target_include_directories(test_weather_loader SYSTEM PRIVATE "${ECCODES_INCLUDE_DIR}")
target_compile_definitions(test_weather_loader PRIVATE BADATP_WEATHER_TMP_DIR="${CMAKE_CURRENT_BINARY_DIR}/weather-tmp")
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/weather-tmp)
find_package(CLI11 CONFIG REQUIRED)
add_executable(badatp-make-test-grib support/make_test_grib.cpp)
target_link_libraries(badatp-make-test-grib PRIVATE badatp::badatp CLI11::CLI11 fmt::fmt "${ECCODES_LIBRARY}")
target_include_directories(badatp-make-test-grib SYSTEM PRIVATE "${ECCODES_INCLUDE_DIR}")
target_compile_options(badatp-make-test-grib PRIVATE ${BADATP_WARNINGS})
add_test(NAME weather_make_test_grib
         COMMAND ${CMAKE_COMMAND} "-DEXPECT_STDOUT=uniform, 60 GRIB2 messages, 10 levels, 2 times from 2026-12-16T00:00Z"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_output.cmake $<TARGET_FILE:badatp-make-test-grib> uniform
                 ${CMAKE_CURRENT_BINARY_DIR}/weather-tmp/make-test-grib-uniform.grib2 --wind-from 270 --wind-kt 60)
# badatp-instructions (tools/instruction_counts.cpp): its flight rows in instructions_same_bits (exit
# status, output, and the hashes of two ways of the same flight equal), the fleet row here;
# tools/count-instructions.sh counts a row under callgrind (not in the sanitizer build: valgrind and
# AddressSanitizer do not run together). expect_output.cmake, not PASS_REGULAR_EXPRESSION: the exit
# status counts too.
if(TARGET badatp-instructions)
  add_test(NAME instructions_same_bits
           COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:badatp-instructions> -DBADA_DIR=${BADATP_DEMO_PATH}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/instructions_same_bits.cmake)
  add_test(NAME instructions_row_fleet
           COMMAND ${CMAKE_COMMAND} "-DEXPECT_STDOUT=^row=fleet repeat=1 units=[1-9][0-9]* hash=[0-9a-f]+\n$"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_output.cmake $<TARGET_FILE:badatp-instructions>
                   --bada-dir ${BADATP_DEMO_PATH} --row fleet --repeat 1 --fleet 120)
  set_tests_properties(instructions_same_bits instructions_row_fleet PROPERTIES FIXTURES_REQUIRED demo_data)
  find_program(BADATP_VALGRIND valgrind)
  if(BADATP_VALGRIND AND NOT CMAKE_CXX_FLAGS MATCHES "sanitize")
    add_test(NAME count_instructions_script
             COMMAND ${CMAKE_COMMAND} "-DEXPECT_STDOUT=\none-pass +[1-9][0-9]+ +1  [0-9a-f]+\n"
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_output.cmake sh ${PROJECT_SOURCE_DIR}/tools/count-instructions.sh
                     --exe $<TARGET_FILE:badatp-instructions> --bada-dir ${BADATP_DEMO_PATH} --repeat 1 one-pass)
    set_tests_properties(count_instructions_script PROPERTIES FIXTURES_REQUIRED demo_data)
  endif()
endif()

# The Python package built into a venv of this build directory and its pytest suite (python/tests.cmake;
# BADATP_TEST_PYTHON=OFF leaves them out: the sanitizer preset does, the module is not built with them).
option(BADATP_TEST_PYTHON "Build the Python package into <build>/python-venv and run its tests (PyPI needed once)" ON)
if(BADATP_TEST_PYTHON)
  include(${PROJECT_SOURCE_DIR}/python/tests.cmake)
endif()
