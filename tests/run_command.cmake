# Helpers for the cmake -P scripts of the tool tests.

# run(cmd...): run a command in a cmake -P script, fail with its output unless it exits 0.
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "command failed (${rc}): ${ARGN}\n${out}${err}")
  endif()
  message("${out}")
endfunction()

# command_after_script(<var>): the arguments that follow "-P <script>" on the cmake command line,
# i.e. the command under test. (cmake 3.25 still takes --help and --version there for itself, which
# is why expect_output.cmake has LAST_ARG.)
function(command_after_script var)
  set(cmd "")
  set(state 0)  # 0: before -P, 1: next is the script, 2: the command
  math(EXPR last "${CMAKE_ARGC} - 1")
  foreach(i RANGE 0 ${last})
    if(state EQUAL 2)
      list(APPEND cmd "${CMAKE_ARGV${i}}")
    elseif(state EQUAL 1)
      set(state 2)
    elseif(CMAKE_ARGV${i} STREQUAL "-P")
      set(state 1)
    endif()
  endforeach()
  if(NOT cmd)
    message(FATAL_ERROR "no command after -P <script>")
  endif()
  set(${var} "${cmd}" PARENT_SCOPE)
endfunction()

# run_and_check_status(<cmd-list-var> <expected-rc>): run the command, show its exit status and
# both streams, and set in the caller `out`, `err` and `problems` (the exit-status mismatch, if any:
# the caller adds its own checks and fails with the list).
macro(run_and_check_status cmd_var expected_rc)
  execute_process(COMMAND ${${cmd_var}} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message("exit status: ${rc}\n--- standard output ---\n${out}--- standard error ---\n${err}---")
  set(problems "")
  if(NOT rc STREQUAL "${expected_rc}")
    string(APPEND problems "\n  exit status ${rc}, expected ${expected_rc}")
  endif()
endmacro()
