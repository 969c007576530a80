# Error path of a command-line tool. Runs the command given after "-P expect_failure.cmake" and
# fails (a non-zero exit status of this script, which is what ctest sees) unless
#   - the command's exit status is exactly EXPECT_RC (required, non-zero),
#   - its standard error matches the regular expression EXPECT_STDERR (required),
#   - it wrote nothing on standard output (no partial table), and
#   - if OUTFILE is given, no file OUTFILE exists afterwards (it is removed before the run, so a
#     file left by an earlier run cannot hide or fake the result).
# Never combine it with PASS_REGULAR_EXPRESSION: ctest would then ignore this script's exit status.
# The mechanism itself is tested (expect_check_* in tests/CMakeLists.txt).
cmake_minimum_required(VERSION 3.25)  # policies NEW: quoted "${regex}" is never re-read as a variable name
include(${CMAKE_CURRENT_LIST_DIR}/run_command.cmake)
if(NOT DEFINED EXPECT_RC OR EXPECT_RC STREQUAL "" OR EXPECT_RC STREQUAL "0")
  message(FATAL_ERROR "expect_failure.cmake: set -DEXPECT_RC=<non-zero exit status>")
endif()
if(NOT DEFINED EXPECT_STDERR OR EXPECT_STDERR STREQUAL "")
  message(FATAL_ERROR "expect_failure.cmake: set -DEXPECT_STDERR=<regular expression>")
endif()
command_after_script(cmd)
if(OUTFILE)
  file(REMOVE "${OUTFILE}")
endif()
run_and_check_status(cmd "${EXPECT_RC}")
if(NOT err MATCHES "${EXPECT_STDERR}")
  string(APPEND problems "\n  standard error does not match \"${EXPECT_STDERR}\"")
endif()
if(NOT out STREQUAL "")
  string(APPEND problems "\n  output on standard output (expected none)")
endif()
if(OUTFILE AND EXISTS "${OUTFILE}")
  string(APPEND problems "\n  partial output file left behind: ${OUTFILE}")
endif()
if(problems)
  message(FATAL_ERROR "expect_failure: ${cmd}${problems}")
endif()
