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
