# Command-line tools under test (ptf-generator, ptf-diff): their output is compared cell by cell with
# EUROCONTROL's demo files, and their error paths each have a test of their own.
set(PTFGEN $<TARGET_FILE:ptf-generator>)
set(PTFDIFF $<TARGET_FILE:ptf-diff>)
set(TOOLS_OUT ${CMAKE_CURRENT_BINARY_DIR}/tools-out)
file(MAKE_DIRECTORY ${TOOLS_OUT})

# badatp_tool_output(<name> <stdout regex> <command...>): exit status 0 and standard output matching
# the regex (tests/expect_output.cmake; PASS_REGULAR_EXPRESSION would ignore the exit status).
function(badatp_tool_output name regex)
  add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} "-DEXPECT_STDOUT=${regex}"
           -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_output.cmake ${ARGN})
endfunction()

# The main job: no arguments, the embedded A306 PTF on standard output.
badatp_tool_output(tool_ptf_generator_main_job
  "BADA PERFORMANCE FILE +Apr 23 2002.*AC/Type: A306__.*410 \\|  453    61\\.9  82\\.4 105\\.7"
  ${PTFGEN} --date "Apr 23 2002")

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

# Error paths (tests/expect_failure.cmake): exit status exactly 2, the message on standard error,
# nothing on standard output and no file <name>.out (the --out of the commands that have one) left
# behind. The regex is matched in the script: PASS_REGULAR_EXPRESSION would make ctest ignore the
# exit status.
function(badatp_tool_error name regex)
  add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=2 "-DEXPECT_STDERR=${regex}"
           -DOUTFILE=${TOOLS_OUT}/${name}.out -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_failure.cmake ${ARGN})
endfunction()
badatp_tool_error(tool_ptf_generator_unknown_option "The following argument was not expected: --frobnicate"
                  ${PTFGEN} --frobnicate)
badatp_tool_error(tool_ptf_generator_bad_dir "'/nonexistent/bada' is not a readable directory"
                  ${PTFGEN} --bada-dir /nonexistent/bada --aircraft A320)
badatp_tool_error(tool_ptf_generator_unknown_code "unknown aircraft code 'B744'"
                  ${PTFGEN} --aircraft B744 --out ${TOOLS_OUT}/tool_ptf_generator_unknown_code.out)
badatp_tool_error(tool_ptf_generator_bad_date "--date: expected \"Mon DD YYYY\""
                  ${PTFGEN} --date 2020-11-17)
badatp_tool_error(tool_ptf_generator_dir_without_gpf "directory has no BADA\\.GPF"
                  ${PTFGEN} --bada-dir ${CMAKE_CURRENT_SOURCE_DIR} --aircraft A320)
badatp_tool_error(tool_ptf_diff_missing_file "nope\\.PTF: cannot open file for reading"
                  ${PTFDIFF} ${TOOLS_OUT}/nope.PTF ${TOOLS_OUT}/nope2.PTF)
# (the "." stands for the ";" after the code: a ";" would split the argument in add_test)
badatp_tool_error(tool_ptf_demo_unknown_code_suggests "unknown aircraft code 'J2X'. closest known codes: J2H, J2M, J4H"
                  ${PTFGEN} --bada-dir ${BADATP_DEMO_PATH} --aircraft J2X)
set_tests_properties(tool_ptf_demo_unknown_code_suggests PROPERTIES FIXTURES_REQUIRED demo_data)
# --help and --version go through LAST_ARG: cmake -P would take them for itself.
add_test(NAME tool_ptf_generator_help
  COMMAND ${CMAKE_COMMAND} "-DEXPECT_STDOUT=--bada-dir.*--isa-dev.*--date" -DLAST_ARG=--help
          -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_output.cmake ${PTFGEN})
add_test(NAME tool_ptf_generator_version
  COMMAND ${CMAKE_COMMAND} "-DEXPECT_STDOUT=badatp\\) [0-9]+\\.[0-9]+\\.[0-9]+" -DLAST_ARG=--version
          -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_output.cmake ${PTFGEN})
# Non-ISA table: the temperature line says so.
badatp_tool_output(tool_ptf_generator_isa_dev "Temperature:  ISA\\+10" ${PTFGEN} --isa-dev 10 --date "Apr 23 2002")

# --- Tool edge cases: missing files, unreadable directory, unknown aircraft, full disk (each must ---
# --- fail with a message and its documented exit status, and leave no output behind).           ---
# Each runs a small sh script; exit status 77 means "skipped" (SKIP_RETURN_CODE).
set(EDGE ${TOOLS_OUT}/edge)
set(DATA ${PROJECT_SOURCE_DIR}/data)
function(badatp_tool_edge name script)
  add_test(NAME ${name} COMMAND sh -c "${script}" sh ${ARGN})
  set_tests_properties(${name} PROPERTIES SKIP_RETURN_CODE 77 LABELS "tools;edge")
endfunction()
# A directory with BADA.GPF and an OPF but no APF: load error (status 1) naming the missing APF.
badatp_tool_edge(tool_ptf_generator_missing_apf [=[
  d=$1/missing_apf; rm -rf "$d"; mkdir -p "$d" && cp "$2/BADA.GPF" "$2/A306__.OPF" "$d"/ || exit 1
  out=$("$3" --bada-dir "$d" --aircraft A306__ --out "$d/A306__.PTF" 2>&1); rc=$?; echo "$out"
  [ "$rc" -eq 1 ] && echo "$out" | grep -q "no APF" && [ ! -e "$d/A306__.PTF" ]]=] ${EDGE} ${DATA} ${PTFGEN})
# A truncated OPF: the loader's message with file and line, status 1, no output file.
badatp_tool_edge(tool_ptf_generator_truncated_opf [=[
  d=$1/truncated_opf; rm -rf "$d"; mkdir -p "$d" && cp "$2/BADA.GPF" "$2/A306__.APF" "$d"/ && head -c 1000 "$2/A306__.OPF" >"$d/A306__.OPF" || exit 1
  out=$("$3" --bada-dir "$d" --aircraft A306__ --out "$d/A306__.PTF" 2>&1); rc=$?; echo "$out"
  [ "$rc" -eq 1 ] && echo "$out" | grep -q "A306__.OPF:[0-9]" && [ ! -e "$d/A306__.PTF" ]]=] ${EDGE} ${DATA} ${PTFGEN})
# ptf-diff with one existing and one missing file.
badatp_tool_error(tool_ptf_diff_second_file_missing "nope\\.PTF"
                  ${PTFDIFF} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/seeds/ptf/A306__.PTF ${TOOLS_OUT}/nope.PTF)
# An unknown code in a real directory: status 2 and the closest known codes.
badatp_tool_error(tool_ptf_generator_unknown_code_in_dir "unknown aircraft code 'B744'.*closest known codes"
                  ${PTFGEN} --bada-dir ${DATA} --aircraft B744 --out ${TOOLS_OUT}/tool_ptf_generator_unknown_code_in_dir.out)
# A directory without read permission. Root reads it anyway, so as root the tool runs as 'nobody'
# through setpriv; skipped (77) when that is not possible (no setpriv, or the binary is not
# reachable for nobody).
badatp_tool_edge(tool_ptf_generator_unreadable_dir [=[
  d=$1/unreadable; chmod -R u+rwx "$d" 2>/dev/null; rm -rf "$d"; mkdir -p "$d" && cp "$2/BADA.GPF" "$2/A306__.OPF" "$2/A306__.APF" "$d"/ || exit 1
  chmod 711 "$1"; chmod 000 "$d"; run=""
  if [ "$(id -u)" -eq 0 ]; then
    command -v setpriv >/dev/null 2>&1 || { chmod 700 "$d"; echo "skipped: root and no setpriv"; exit 77; }
    run="setpriv --reuid=65534 --regid=65534 --clear-groups"
    $run test -x "$3" || { chmod 700 "$d"; echo "skipped: $3 not executable for nobody"; exit 77; }
  fi
  out=$($run "$3" --bada-dir "$d" --aircraft A306 2>&1); rc=$?; chmod 700 "$d"; echo "$out"
  [ "$rc" -eq 2 ] && echo "$out" | grep -q -E "not a readable directory|cannot list directory|ermission denied"]=] ${EDGE} ${DATA} ${PTFGEN})
# Disk full on a device (/dev/full semantics): a message, status 1, and the device left a device.
# As root a private copy of /dev/full (mknod c 1 7) is used: the real /dev/full must never be put
# at risk by a tool that would rename a temporary file over it.
badatp_tool_edge(tool_ptf_generator_out_dev_full [=[
  mkdir -p "$1" || exit 1; f=/dev/full
  if [ "$(id -u)" -eq 0 ]; then f=$1/full; rm -f "$f"; mknod "$f" c 1 7 || { echo "skipped: mknod failed"; exit 77; }; fi
  [ -c "$f" ] || { echo "skipped: no $f"; exit 77; }
  out=$("$2" --date "Apr 23 2002" --out "$f" 2>&1); rc=$?; echo "$out"
  ok=0; [ "$rc" -eq 1 ] && echo "$out" | grep -q "write failed" && [ -c "$f" ] && ok=1
  ls -a "$(dirname "$f")" | grep -q "^\.full\.tmp" && { echo "temporary file left behind"; ok=0; }
  [ "$f" = /dev/full ] || rm -f "$f"; [ "$ok" -eq 1 ]]=] ${EDGE} ${PTFGEN})
# Disk full on a regular file, simulated with RLIMIT_FSIZE (ulimit -f; SIGXFSZ ignored so that the
# write fails with EFBIG): a message, status 1, neither the file nor a temporary file left behind.
badatp_tool_edge(tool_ptf_generator_out_file_too_large [=[
  d=$1/fsize; rm -rf "$d"; mkdir -p "$d" || exit 1
  out=$(trap '' XFSZ; ulimit -f 2 && "$2" --date "Apr 23 2002" --out "$d/A306__.PTF" 2>&1); rc=$?; echo "$out"
  left=$(ls -A "$d"); [ -z "$left" ] || echo "left behind: $left"
  [ "$rc" -eq 1 ] && echo "$out" | grep -q "write failed" && [ -z "$left" ]]=] ${EDGE} ${PTFGEN})

# trajectory-generator: the default flight (embedded A306, FL350, 500 NM) as CSV and JSON, the SVG
# profile checked for well-formedness and content, the summary on standard error, and its errors.
if(TARGET trajectory-generator)
  set(TRAJGEN $<TARGET_FILE:trajectory-generator>)
  add_test(NAME tool_trajectory_csv_svg
    COMMAND ${CMAKE_COMMAND} -DTRAJGEN=${TRAJGEN} -DOUT=${TOOLS_OUT} -DPY=${Python3_EXECUTABLE}
            -DSRC=${CMAKE_CURRENT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/tools_trajectory.cmake)
  add_test(NAME tool_trajectory_summary
    COMMAND ${CMAKE_COMMAND}
            "-DEXPECT_STDERR=top of climb.*top of descent.*climb.*cruise.*descent.*total +[0-9.]+ min +500\\.0 NM"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_output.cmake ${TRAJGEN} --out ${TOOLS_OUT}/summary.csv)
  badatp_tool_error(tool_trajectory_mass_out_of_range "--mass: 1000 kg is outside \\[[0-9]+, [0-9]+\\] kg .m_min, m_max of A306__'s OPF."
                    ${TRAJGEN} --mass 1000 --out ${TOOLS_OUT}/tool_trajectory_mass_out_of_range.out)
  badatp_tool_error(tool_trajectory_bad_wind "--wind: '/nonexistent/wind' is neither a number"
                    ${TRAJGEN} --wind /nonexistent/wind)
  # Not an error of the arguments but no flight: exit status 1 (--short-distance raise; and a leg too
  # short for any level).
  add_test(NAME tool_trajectory_distance_too_short
    COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=1 "-DEXPECT_STDERR=distance too short: the climb to FL350 and the descent need"
            -DOUTFILE=${TOOLS_OUT}/short.csv -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_failure.cmake
            ${TRAJGEN} --distance-nm 20 --short-distance raise --out ${TOOLS_OUT}/short.csv)
  add_test(NAME tool_trajectory_distance_too_short_for_any_level
    COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=1 "-DEXPECT_STDERR=distance too short: .*no cruise level from FL10 to FL350 fits"
            -DOUTFILE=${TOOLS_OUT}/short_any.csv -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_failure.cmake
            ${TRAJGEN} --distance-nm 2 --out ${TOOLS_OUT}/short_any.csv)
  # Fails when: the tool refuses a short leg by default, or its summary and JSON lose the lowered level.
  add_test(NAME tool_trajectory_short_leg_lowered
    COMMAND ${CMAKE_COMMAND} "-DEXPECT_STDERR=cruise FL[0-9]+ \\(lowered from FL350: distance too short\\)"
            "-DEXPECT_STDOUT=\"level_lowered\": *true.*\"requested_cruise_fl\": *350\\.0.*level_lowered"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_output.cmake ${TRAJGEN} --distance-nm 20 --format json)

  # --- --weather: flights on a flight plan through GRIB weather fields: synthetic files of ---
  # --- badatp-make-test-grib (tests/support), written into the build tree by a fixture.   ---
  set(WX ${TOOLS_OUT}/weather)
  set(WXP ${CMAKE_CURRENT_SOURCE_DIR}/data/flight_plans_weather)
  set(DIRECT ${CMAKE_CURRENT_SOURCE_DIR}/data/flight_plans/direct.json)
  add_test(NAME tool_trajectory_weather_grib_files
    COMMAND ${CMAKE_COMMAND} -DMODE=weather-files -DMAKEGRIB=$<TARGET_FILE:badatp-make-test-grib> -DWX=${WX}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/tools_trajectory.cmake)
  set_tests_properties(tool_trajectory_weather_grib_files PROPERTIES FIXTURES_SETUP trajectory_weather)
  set(_wx_tests "")
  foreach(mode uniform jetstream)
    add_test(NAME tool_trajectory_weather_${mode}
      COMMAND ${CMAKE_COMMAND} -DMODE=weather-${mode} -DTRAJGEN=${TRAJGEN} -DWX=${WX} -DOUT=${TOOLS_OUT}
              -DPY=${Python3_EXECUTABLE} -DSRC=${CMAKE_CURRENT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/tools_trajectory.cmake)
    list(APPEND _wx_tests tool_trajectory_weather_${mode})
  endforeach()
  # The summary on standard error names the field (files, extent, messages used and skipped, take-off)
  # and prints the reader's notes.
  add_test(NAME tool_trajectory_weather_summary
    COMMAND ${CMAKE_COMMAND}
            "-DEXPECT_STDERR=  weather  .*uniform_gh\\.grib2: lat 30 .* 70°, lon -20 .*2026-12-16T06:00Z. 60 messages used, 20 skipped. take-off 2026-12-16T00:00Z.  weather note: gh .geopotential height. ignored"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_output.cmake
            ${TRAJGEN} --flight-plan ${DIRECT} --weather ${WX}/uniform_gh.grib2 --out ${TOOLS_OUT}/wx_summary.csv)
  list(APPEND _wx_tests tool_trajectory_weather_summary)
  # Errors, each exit status 2, nothing on standard output, no output file: a GRIB file the reader
  # rejects (the file and, where there is one, the message named), a flight out of the field, the
  # options.
  function(badatp_weather_error name regex)
    badatp_tool_error(tool_trajectory_weather_${name} "^trajectory-generator: error: ${regex}"
                      ${TRAJGEN} ${ARGN} --out ${TOOLS_OUT}/tool_trajectory_weather_${name}.out)
    set_tests_properties(tool_trajectory_weather_${name} PROPERTIES FIXTURES_REQUIRED trajectory_weather)
  endfunction()
  set(_plan --flight-plan ${DIRECT})
  badatp_weather_error(missing_t ".*/missing-t\\.grib2: no temperature 't' on pressure levels"
                       ${_plan} --weather ${WX}/missing-t.grib2)
  badatp_weather_error(reduced_gg ".*/reduced-gg\\.grib2: message 3: grid 'reduced_gg' is not a regular latitude/longitude grid"
                       ${_plan} --weather ${WX}/reduced-gg.grib2)
  badatp_weather_error(truncated ".*/truncated\\.grib2: message [0-9]+: truncated"
                       ${_plan} --weather ${WX}/truncated.grib2)
  badatp_weather_error(bitmap ".*/bitmap\\.grib2: message [0-9]+: t at .*missing values .bitmap."
                       ${_plan} --weather ${WX}/bitmap.grib2)
  badatp_weather_error(not_grib ".*/not-grib\\.grib2: message 1: not a GRIB file"
                       ${_plan} --weather ${WX}/not-grib.grib2)
  badatp_weather_error(mixed_grid ".*/mixed-grid\\.grib2: message 3: t at .*differs from that of the first u/v/t message"
                       ${_plan} --weather ${WX}/mixed-grid.grib2)
  # A broken file after a good one (other times): still named. The same file twice: a duplicate message.
  badatp_weather_error(second_file_broken ".*/truncated\\.grib2: message [0-9]+: truncated"
                       ${_plan} --weather ${WX}/uniform_12z.grib2 --weather ${WX}/truncated.grib2)
  badatp_weather_error(same_file_twice ".*/uniform\\.grib2: message 1: u at [0-9]+ hPa at 2026-12-16T00:00Z is given twice"
                       ${_plan} --weather ${WX}/uniform.grib2 --weather ${WX}/uniform.grib2)
  badatp_weather_error(missing_file ".*/nope\\.grib2: cannot open"
                       ${_plan} --weather ${WX}/nope.grib2)
  # A plan to 75°N leaves the field (30 … 70°N) on the way: where, when, and what the field covers.
  badatp_weather_error(leaves_field
                       ".*north_75\\.json: the weather field does not cover the flight at t = [0-9.]+ s .2026-12-16T[0-9:]+Z., 70\\.[0-9]+°N .*: the field covers lat 30 "
                       --flight-plan ${WXP}/north_75.json --weather ${WX}/uniform.grib2)
  # A take-off at 05:30Z in a field that ends at 06:00Z: the flight outlives the field.
  badatp_weather_error(outlives_field ".*direct\\.json: the weather field does not cover the flight at t = [0-9.]+ s .2026-12-16T06:"
                       ${_plan} --weather ${WX}/uniform.grib2 --weather-time 2026-12-16T05:30Z)
  badatp_weather_error(needs_flight_plan "--weather needs --flight-plan: the field is read at the flight's position"
                       --weather ${WX}/uniform.grib2)
  badatp_weather_error(bad_time "--weather-time: expected a UTC date and time such as 2026-12-16T06:00Z.*got '16/12/2026 06:00'"
                       ${_plan} --weather ${WX}/uniform.grib2 --weather-time "16/12/2026 06:00")
  badatp_weather_error(bad_time_calendar "--weather-time: expected a UTC date and time.*got '2026-02-30T06:00Z'"
                       ${_plan} --weather ${WX}/uniform.grib2 --weather-time 2026-02-30T06:00Z)
  badatp_weather_error(time_outside_field
                       "--weather-time: 2026-12-17T00:00Z is outside the times of the weather field, 2026-12-16T00:00Z … 2026-12-16T06:00Z"
                       ${_plan} --weather ${WX}/uniform.grib2 --weather-time 2026-12-17T00:00Z)
  badatp_weather_error(bad_atmosphere "--atmosphere: foo not in" ${_plan} --atmosphere foo)
  badatp_weather_error(time_needs_weather "--weather-time needs --weather" ${_plan} --weather-time 2026-12-16T06:00Z)
  set_tests_properties(${_wx_tests} PROPERTIES FIXTURES_REQUIRED trajectory_weather)
endif()

# --- Option values: every numeric option finite, --date a calendar date; each ---
# --- error exits 2 with a message naming the option (tools::run_tool).                          ---
badatp_tool_error(tool_ptf_generator_date_feb_31 "--date: .Feb 31 2020. is not a calendar date"
                  ${PTFGEN} --date "Feb 31 2020" --out ${TOOLS_OUT}/tool_ptf_generator_date_feb_31.out)
badatp_tool_error(tool_ptf_generator_date_feb_29_2021 "--date: .Feb 29 2021. is not a calendar date"
                  ${PTFGEN} --date "Feb 29 2021")
badatp_tool_output(tool_ptf_generator_date_feb_29_2020 "BADA PERFORMANCE FILE +Feb 29 2020"
                   ${PTFGEN} --date "Feb 29 2020")
badatp_tool_error(tool_ptf_generator_isa_dev_nan "--isa-dev: expected a number in \\[-50, 50\\], got 'nan'"
                  ${PTFGEN} --isa-dev nan)
badatp_tool_error(tool_ptf_generator_mass_low_inf "--mass-low: expected a positive number, got 'inf'"
                  ${PTFGEN} --mass-low inf)
badatp_tool_error(tool_ptf_diff_default_tol_nan "--default-tol: expected a number >= 0, got 'nan'"
                  ${PTFDIFF} --default-tol nan ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/seeds/ptf/A306__.PTF
                  ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/seeds/ptf/A306__.PTF)
if(TARGET trajectory-generator)
  badatp_tool_error(tool_trajectory_cruise_fl_nan "--cruise-fl: expected a finite number, got 'nan'"
                    ${TRAJGEN} --cruise-fl nan --out ${TOOLS_OUT}/tool_trajectory_cruise_fl_nan.out)
  badatp_tool_error(tool_trajectory_cruise_fl_inf "--cruise-fl: expected a finite number, got 'inf'"
                    ${TRAJGEN} --cruise-fl inf --out ${TOOLS_OUT}/tool_trajectory_cruise_fl_inf.out)
  badatp_tool_error(tool_trajectory_mass_nan "--mass: expected a positive number, got 'nan'"
                    ${TRAJGEN} --mass nan --out ${TOOLS_OUT}/tool_trajectory_mass_nan.out)
  badatp_tool_error(tool_trajectory_dt_nan "--dt: expected a number in \\[0.01, 60\\], got 'nan'"
                    ${TRAJGEN} --dt nan --out ${TOOLS_OUT}/tool_trajectory_dt_nan.out)
endif()
