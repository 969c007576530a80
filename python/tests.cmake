# The Python package (python/, pyproject.toml): built from this tree into <build>/python-venv by the
# fixture python_package and tested by pytest (python/tests), one ctest entry per test file, against
# the C++ results of badatp-py-reference and the output of ptf-generator. Included from
# tests/CMakeLists.txt (needs the tools and Python3_EXECUTABLE).
set(BADATP_PY_VENV "${CMAKE_BINARY_DIR}/python-venv")

add_executable(badatp-py-reference "${PROJECT_SOURCE_DIR}/python/tests/reference.cpp")
target_link_libraries(badatp-py-reference PRIVATE badatp::loader badatp::route)
target_compile_options(badatp-py-reference PRIVATE ${BADATP_WARNINGS})

add_test(NAME python_package
         COMMAND "${CMAKE_COMMAND}"
                 "-DPYTHON=${Python3_EXECUTABLE}"
                 "-DVENV=${BADATP_PY_VENV}"
                 "-DSOURCE_DIR=${PROJECT_SOURCE_DIR}"
                 "-DBUILD_DIR=${CMAKE_BINARY_DIR}/python-build"
                 "-DPIP_CACHE=${CMAKE_BINARY_DIR}/pip-cache"
                 "-DREQUIREMENTS=${PROJECT_SOURCE_DIR}/python/tests/requirements.txt"
                 "-DWHEEL_DIR=${CMAKE_BINARY_DIR}/python-wheel"
                 -P "${PROJECT_SOURCE_DIR}/python/tests/build_package.cmake")
# PROCESSORS 2: the build takes both cores, nothing else runs beside it.
set_tests_properties(python_package PROPERTIES FIXTURES_SETUP python_package TIMEOUT 1800 PROCESSORS 2 LABELS "python")

set(_badatp_py_env
    "BADATP_PY_REFERENCE=$<TARGET_FILE:badatp-py-reference>"
    "BADATP_DATA_DIR=${PROJECT_SOURCE_DIR}/data"
    "PYTHONDONTWRITEBYTECODE=1")
if(TARGET ptf-generator)
  list(APPEND _badatp_py_env "BADATP_PTF_GENERATOR=$<TARGET_FILE:ptf-generator>")
endif()
if(TARGET badatp-make-test-grib)
  list(APPEND _badatp_py_env "BADATP_MAKE_TEST_GRIB=$<TARGET_FILE:badatp-make-test-grib>")
endif()
# test_bluesky: BlueSky headless with PERF BADATP over three types of the demo dataset (its navdata
# cache in <build>/bluesky-work). test_ensemble: badatp.ensemble over the demo dataset, on LocalClusters
# of one and two worker processes. test_traffic: badatp.traffic's round trips over five demo models
# (its traffic-Flight cases skip where traffic is not installed).
list(APPEND _badatp_py_env "BADATP_DEMO_DIR=${BADATP_DEMO_PATH}" "BADATP_BLUESKY_WORKDIR=${CMAKE_BINARY_DIR}/bluesky-work")
foreach(t test_data test_arrays test_performance test_predict test_fleet test_stubs test_readme test_bluesky test_ensemble
          test_real_flights test_track test_extras test_traffic)
  add_test(NAME python:${t}
           COMMAND "${BADATP_PY_VENV}/bin/python" -m pytest -q -p no:cacheprovider
                   "${PROJECT_SOURCE_DIR}/python/tests/${t}.py"
           WORKING_DIRECTORY "${CMAKE_BINARY_DIR}")
  set(_fixtures python_package)
  if(t STREQUAL "test_bluesky" OR t STREQUAL "test_ensemble" OR t STREQUAL "test_traffic")
    list(APPEND _fixtures demo_data)
  endif()
  set_tests_properties(python:${t} PROPERTIES FIXTURES_REQUIRED "${_fixtures}" ENVIRONMENT "${_badatp_py_env}"
                       LABELS "python" TIMEOUT 600)
endforeach()
# Two worker processes: ctest counts both cores.
set_tests_properties(python:test_ensemble PROPERTIES PROCESSORS 2)
unset(_fixtures)
unset(_badatp_py_env)

# No function over 60 lines in the library, the tools and the Python package: lizard (pinned in
# python/tests/requirements.txt, installed into the venv by python_package) with -w prints one
# warning per function over the limit (cyclomatic complexity left unchecked: -C 1000); any output
# fails the test.
add_test(NAME function_length
         COMMAND "${BADATP_PY_VENV}/bin/lizard" -L 60 -C 1000 -w include src tools python/src python/badatp
         WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
set_tests_properties(function_length PROPERTIES FIXTURES_REQUIRED python_package FAIL_REGULAR_EXPRESSION "[^ \t\r\n]"
                     LABELS "lint" TIMEOUT 300)

# badatp.traffic against traffic 2.13 itself (it pins pandas < 3: a venv of its own, <build>/traffic-venv,
# with the wheel of python_package): its tests and those of badatp.track on traffic's sample flights.
set(BADATP_TRAFFIC_VENV "${CMAKE_BINARY_DIR}/traffic-venv")
add_test(NAME python_traffic
         COMMAND "${CMAKE_COMMAND}"
                 "-DPYTHON=${Python3_EXECUTABLE}"
                 "-DVENV=${BADATP_TRAFFIC_VENV}"
                 "-DWHEEL_DIR=${CMAKE_BINARY_DIR}/python-wheel"
                 "-DPIP_CACHE=${CMAKE_BINARY_DIR}/pip-cache"
                 "-DREQUIREMENTS=${PROJECT_SOURCE_DIR}/python/tests/requirements-traffic.txt"
                 -P "${PROJECT_SOURCE_DIR}/python/tests/traffic_venv.cmake")
set_tests_properties(python_traffic PROPERTIES FIXTURES_SETUP python_traffic FIXTURES_REQUIRED python_package
                     TIMEOUT 1200 LABELS "python")
foreach(t test_traffic test_track)
  add_test(NAME python-traffic:${t}
           COMMAND "${BADATP_TRAFFIC_VENV}/bin/python" -m pytest -q -p no:cacheprovider
                   "${PROJECT_SOURCE_DIR}/python/tests/${t}.py"
           WORKING_DIRECTORY "${CMAKE_BINARY_DIR}")
  set_tests_properties(python-traffic:${t} PROPERTIES FIXTURES_REQUIRED "python_traffic;demo_data"
                       ENVIRONMENT "BADATP_DATA_DIR=${PROJECT_SOURCE_DIR}/data;BADATP_DEMO_DIR=${BADATP_DEMO_PATH};PYTHONDONTWRITEBYTECODE=1"
                       LABELS "python" TIMEOUT 600)
endforeach()
