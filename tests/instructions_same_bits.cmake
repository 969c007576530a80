# badatp-instructions' rows that do the same flight by two ways print the same hash of every number
# they produce: `mission` (top of descent solved) and `one-pass` (given), `route-built` (the route
# built, then flown) and `route-flown` (flown on the route built beforehand); a different flight
# (`no-route`) prints another, so the hash is one of the work, not a constant.
# Fails when: the two ways of a flight give different bits, or the hash ignores the numbers.
# -DEXE=badatp-instructions -DBADA_DIR=<demo dir>
function(row_hash row out)
  execute_process(COMMAND ${EXE} --bada-dir ${BADA_DIR} --row ${row} --repeat 1 --fleet 120
                  OUTPUT_VARIABLE o ERROR_VARIABLE e RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0 OR NOT o MATCHES "row=${row} repeat=1 units=[0-9]+ hash=([0-9a-f]+)")
    message(FATAL_ERROR "badatp-instructions --row ${row}: exit ${rc}, expected 'row=${row} repeat=1 units=N hash=H'\n${o}${e}")
  endif()
  set(${out} ${CMAKE_MATCH_1} PARENT_SCOPE)
endfunction()
row_hash(mission a)
row_hash(one-pass b)
row_hash(route-built c)
row_hash(route-flown d)
row_hash(no-route x)
if(NOT a STREQUAL b)
  message(FATAL_ERROR "mission hash ${a} != one-pass hash ${b}")
endif()
if(NOT c STREQUAL d)
  message(FATAL_ERROR "route-built hash ${c} != route-flown hash ${d}")
endif()
if(x STREQUAL a OR x STREQUAL c)
  message(FATAL_ERROR "no-route hash ${x} equals another flight's (mission ${a}, route ${c})")
endif()
message(STATUS "mission = one-pass ${a}; route-built = route-flown ${c}; no-route ${x}")
