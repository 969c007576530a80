# Included from tests/CMakeLists.txt in every build: each fuzz harness compiled WITHOUT libFuzzer
# (replay_main.cpp supplies main) and run by ctest over its committed seeds and the crash inputs
# kept in tests/fuzz/regressions/<harness>/.
include(${CMAKE_CURRENT_LIST_DIR}/harnesses.cmake)
foreach(h IN LISTS BADATP_FUZZ_HARNESSES)
  add_executable(fuzz_replay_${h} ${CMAKE_CURRENT_LIST_DIR}/fuzz_${h}.cpp ${CMAKE_CURRENT_LIST_DIR}/replay_main.cpp)
  target_link_libraries(fuzz_replay_${h} PRIVATE badatp::loader badatp::route)
  target_compile_options(fuzz_replay_${h} PRIVATE ${BADATP_WARNINGS})
  # Exit status 0 and at least one input replayed (tests/expect_output.cmake: with
  # PASS_REGULAR_EXPRESSION ctest would ignore the exit status).
  add_test(NAME fuzz_regressions_${h}
           COMMAND ${CMAKE_COMMAND} "-DEXPECT_STDOUT=replayed [1-9][0-9]* input\\(s\\) without a contract violation"
                   -P ${CMAKE_CURRENT_LIST_DIR}/../expect_output.cmake
                   $<TARGET_FILE:fuzz_replay_${h}> ${BADATP_FUZZ_SEEDS_${h}} ${CMAKE_CURRENT_LIST_DIR}/regressions/${h})
  set_tests_properties(fuzz_regressions_${h} PROPERTIES LABELS "fuzz" TIMEOUT 300)
endforeach()
