find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)  # trajectory-generator's JSON output, badatp-bench's pyBADA report
find_package(Threads REQUIRED)

# Embed data/ (the manual's A306 example) into the tools.
set(BADATP_EMBEDDED_ENTRIES "")
foreach(f A306__.OPF A306__.APF BADA.GPF SYNONYM.NEW)
  set(path "${PROJECT_SOURCE_DIR}/data/${f}")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${path}")
  file(READ "${path}" content)
  string(APPEND BADATP_EMBEDDED_ENTRIES "      {\"${f}\", R\"badatp_data(${content})badatp_data\"},\n")
endforeach()
configure_file(embedded_data.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/embedded_data.cpp @ONLY)

add_library(badatp_tool_support STATIC ${CMAKE_CURRENT_BINARY_DIR}/embedded_data.cpp tool_support.cpp svg_plot.cpp)
target_include_directories(badatp_tool_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(badatp_tool_support PUBLIC badatp::loader CLI11::CLI11 PRIVATE fmt::fmt)
target_compile_features(badatp_tool_support PRIVATE cxx_std_20)  # std::chrono calendar (check of --date)
target_compile_options(badatp_tool_support PRIVATE ${BADATP_WARNINGS})

add_executable(ptf-generator ptf_generator.cpp)
target_link_libraries(ptf-generator PRIVATE badatp_tool_support badatp::loader fmt::fmt CLI11::CLI11 Threads::Threads)
target_compile_options(ptf-generator PRIVATE ${BADATP_WARNINGS})


if(BADATP_INSTALL)
  install(TARGETS ptf-generator RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

add_executable(ptf-diff ptf_diff.cpp)
target_link_libraries(ptf-diff PRIVATE badatp_tool_support badatp::loader fmt::fmt CLI11::CLI11)
target_compile_options(ptf-diff PRIVATE ${BADATP_WARNINGS})
if(BADATP_INSTALL)
  install(TARGETS ptf-diff RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

add_executable(trajectory-generator trajectory_generator.cpp)
# badatp::route: the flight-plan routes (--flight-plan; GeographicLib); badatp::weather: the GRIB
# weather fields (--weather; ecCodes).
target_link_libraries(trajectory-generator PRIVATE badatp_tool_support badatp::loader badatp::route badatp::weather fmt::fmt CLI11::CLI11
                      nlohmann_json::nlohmann_json)
target_compile_options(trajectory-generator PRIVATE ${BADATP_WARNINGS})
if(BADATP_INSTALL)
  install(TARGETS trajectory-generator RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

# The benchmarks (BADATP_BUILD_BENCHMARKS; the sanitizer preset leaves them out: they are run on
# demand, in release builds; only the instructions_* tests run badatp-instructions).
if(BADATP_BUILD_BENCHMARKS)
  # No debug information in them, even in RelWithDebInfo (the dev and CI build): -g doubles their
  # compile time (benchmark.cpp 66 -> 128 s), and they are measured in the release build, which has
  # none either. (A profile that wants source lines: the release preset with
  # -DCMAKE_CXX_FLAGS_RELEASE='-O3 -g -DNDEBUG'.)
  set(BADATP_BENCH_NO_DEBUG_INFO $<$<CONFIG:RelWithDebInfo>:-g0>)
  # The benchmark (not a test): badatp against pyBADA in one run; see README "Speed".
  add_executable(badatp-bench benchmark.cpp)
  target_link_libraries(badatp-bench PRIVATE badatp_tool_support badatp::loader badatp::arrays badatp::route fmt::fmt CLI11::CLI11 Threads::Threads
                        nlohmann_json::nlohmann_json)
  target_compile_definitions(badatp-bench PRIVATE BADATP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

  # The batch and fleet rows again, compiled for this machine's vector width (-march=native), in an
  # executable of their own (mixing -march levels in one binary would break the one-definition rule
  # of the inline core); badatp-bench runs it and prints its figures.
  include(CheckCXXCompilerFlag)
  check_cxx_compiler_flag(-march=native BADATP_HAS_MARCH_NATIVE)
  if(BADATP_HAS_MARCH_NATIVE)
    add_executable(badatp-bench-native bench_native.cpp)
    target_link_libraries(badatp-bench-native PRIVATE badatp_tool_support badatp::loader badatp::arrays badatp::route fmt::fmt CLI11::CLI11)
    # (-Wno-maybe-uninitialized: GCC 12 warns inside its own AVX-512 intrinsics that Eigen uses)
    target_compile_options(badatp-bench-native PRIVATE ${BADATP_WARNINGS} ${BADATP_BENCH_NO_DEBUG_INFO} -march=native
                           -Wno-maybe-uninitialized)
  endif()
  target_compile_options(badatp-bench PRIVATE ${BADATP_WARNINGS} ${BADATP_BENCH_NO_DEBUG_INFO})

  # badatp-bench's flights and fleet step a fixed number of times, for counting their instructions
  # under callgrind (tools/count-instructions.sh; README "Speed"): not a benchmark of time.
  add_executable(badatp-instructions instruction_counts.cpp)
  target_link_libraries(badatp-instructions PRIVATE badatp_tool_support badatp::loader badatp::arrays badatp::route fmt::fmt CLI11::CLI11)
  target_compile_definitions(badatp-instructions PRIVATE BADATP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_compile_options(badatp-instructions PRIVATE ${BADATP_WARNINGS} ${BADATP_BENCH_NO_DEBUG_INFO})
endif()
