# Successful run of a command. Runs the command given after "-P expect_output.cmake" (with LAST_ARG
# appended if given: an argument such as --help or --version that cmake -P would otherwise take for
# itself) and fails (non-zero exit status of this script) unless
#   - the command's exit status is exactly EXPECT_RC (default 0),
#   - its standard output matches the regular expression EXPECT_STDOUT, if given, and
#   - its standard output is exactly the content of the file EXPECT_STDOUT_FILE, if given, and
#   - its standard error matches EXPECT_STDERR, if given (at least one of the three is required).
# Use it instead of PASS_REGULAR_EXPRESSION, with which ctest ignores the exit status.
# The mechanism itself is tested (expect_check_* in tests/CMakeLists.txt).
cmake_minimum_required(VERSION 3.25)  # policies NEW: quoted "${regex}" is never re-read as a variable name
include(${CMAKE_CURRENT_LIST_DIR}/run_command.cmake)
if(NOT DEFINED EXPECT_RC OR EXPECT_RC STREQUAL "")
  set(EXPECT_RC 0)
endif()
if("${EXPECT_STDOUT}" STREQUAL "" AND "${EXPECT_STDERR}" STREQUAL "" AND "${EXPECT_STDOUT_FILE}" STREQUAL "")
  message(FATAL_ERROR "expect_output.cmake: set -DEXPECT_STDOUT=<regex>, -DEXPECT_STDOUT_FILE=<file> and/or "
                      "-DEXPECT_STDERR=<regex>")
endif()
command_after_script(cmd)
if(DEFINED LAST_ARG)
  list(APPEND cmd "${LAST_ARG}")
endif()
run_and_check_status(cmd "${EXPECT_RC}")
if(NOT "${EXPECT_STDOUT}" STREQUAL "" AND NOT out MATCHES "${EXPECT_STDOUT}")
  string(APPEND problems "\n  standard output does not match \"${EXPECT_STDOUT}\"")
endif()
if(NOT "${EXPECT_STDOUT_FILE}" STREQUAL "")
  file(READ "${EXPECT_STDOUT_FILE}" expected)
  if(NOT out STREQUAL expected)
    string(APPEND problems "\n  standard output is not the content of ${EXPECT_STDOUT_FILE}:\n${expected}")
  endif()
endif()
if(NOT "${EXPECT_STDERR}" STREQUAL "" AND NOT err MATCHES "${EXPECT_STDERR}")
  string(APPEND problems "\n  standard error does not match \"${EXPECT_STDERR}\"")
endif()
if(problems)
  message(FATAL_ERROR "expect_output: ${cmd}${problems}")
endif()
