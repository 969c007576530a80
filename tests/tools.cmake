# Command-line tools under test (ptf-generator, ptf-diff): their output is compared cell by cell with
# EUROCONTROL's demo files, and their error paths each have a test of their own.
set(PTFGEN $<TARGET_FILE:ptf-generator>)
set(PTFDIFF $<TARGET_FILE:ptf-diff>)
set(TOOLS_OUT ${CMAKE_CURRENT_BINARY_DIR}/tools-out)
file(MAKE_DIRECTORY ${TOOLS_OUT})

# The main job: no arguments, the embedded A306 PTF on standard output.
add_test(NAME tool_ptf_generator_main_job COMMAND ${PTFGEN} --date "Apr 23 2002")
set_tests_properties(tool_ptf_generator_main_job PROPERTIES PASS_REGULAR_EXPRESSION
  "BADA PERFORMANCE FILE +Apr 23 2002.*AC/Type: A306__.*410 \\|  453    61\\.9  82\\.4 105\\.7")

# An ICAO designator resolved through SYNONYM.NEW (A320 -> J2M___), checked against the shipped file.
add_test(NAME tool_ptf_generator_demo_a320
  COMMAND ${CMAKE_COMMAND} -DPTFGEN=${PTFGEN} -DPTFDIFF=${PTFDIFF} -DDEMO=${BADATP_DEMO_PATH} -DOUT=${TOOLS_OUT}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/tools_demo.cmake)
set_tests_properties(tool_ptf_generator_demo_a320 PROPERTIES FIXTURES_REQUIRED demo_data)

# --all over the demo dataset, every PTF and PTD against EUROCONTROL's (byte for byte and by ptf-diff).
add_test(NAME tool_ptf_generator_all
  COMMAND ${CMAKE_COMMAND} -DPTFGEN=${PTFGEN} -DPTFDIFF=${PTFDIFF} -DDEMO=${BADATP_DEMO_PATH} -DOUT=${TOOLS_OUT}
          -DMODE=all -P ${CMAKE_CURRENT_SOURCE_DIR}/tools_demo.cmake)
set_tests_properties(tool_ptf_generator_all PROPERTIES FIXTURES_REQUIRED demo_data)

# Error paths: message and exit status 2, no partial output left behind.
function(badatp_tool_error name regex)
  add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=2 -DOUTFILE=${TOOLS_OUT}/${name}.out
           -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_failure.cmake ${ARGN})
  set_tests_properties(${name} PROPERTIES PASS_REGULAR_EXPRESSION "${regex}")
endfunction()
badatp_tool_error(tool_ptf_generator_unknown_option "unknown_option|The following argument was not expected|--frobnicate"
                  ${PTFGEN} --frobnicate)
badatp_tool_error(tool_ptf_generator_bad_dir "'/nonexistent/bada' is not a readable directory"
                  ${PTFGEN} --bada-dir /nonexistent/bada --aircraft A320)
badatp_tool_error(tool_ptf_generator_unknown_code "unknown aircraft code 'B744'"
                  ${PTFGEN} --aircraft B744 --out ${TOOLS_OUT}/tool_ptf_generator_unknown_code.out)
badatp_tool_error(tool_ptf_generator_bad_date "--date: expected \"Mon DD YYYY\""
                  ${PTFGEN} --date 2020-11-17)
badatp_tool_error(tool_ptf_generator_dir_without_gpf "BADA.GPF"
                  ${PTFGEN} --bada-dir ${CMAKE_CURRENT_SOURCE_DIR} --aircraft A320)
badatp_tool_error(tool_ptf_diff_missing_file "cannot open|No such file|does not exist|not found"
                  ${PTFDIFF} ${TOOLS_OUT}/nope.PTF ${TOOLS_OUT}/nope2.PTF)
add_test(NAME tool_ptf_demo_unknown_code_suggests
  COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=2 -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_failure.cmake
          ${PTFGEN} --bada-dir ${BADATP_DEMO_PATH} --aircraft J2X)
set_tests_properties(tool_ptf_demo_unknown_code_suggests PROPERTIES FIXTURES_REQUIRED demo_data
  PASS_REGULAR_EXPRESSION "J2X.*J2M|J2X.*J2H")
add_test(NAME tool_ptf_generator_help COMMAND ${PTFGEN} --help)
set_tests_properties(tool_ptf_generator_help PROPERTIES PASS_REGULAR_EXPRESSION "--bada-dir.*--isa-dev.*--date")
add_test(NAME tool_ptf_generator_version COMMAND ${PTFGEN} --version)
set_tests_properties(tool_ptf_generator_version PROPERTIES PASS_REGULAR_EXPRESSION "badatp\\) [0-9]+\\.[0-9]+\\.[0-9]+")
# Non-ISA table: the temperature line says so.
add_test(NAME tool_ptf_generator_isa_dev COMMAND ${PTFGEN} --isa-dev 10 --date "Apr 23 2002")
set_tests_properties(tool_ptf_generator_isa_dev PROPERTIES PASS_REGULAR_EXPRESSION "Temperature:  ISA\\+10")
