# trajectory-generator output checks (CSV, JSON, SVG) with the Python checkers next to this file.
# Without MODE: the default flight and --flight-plan. MODE weather-files: the synthetic GRIB files of
# the --weather tests (MAKEGRIB, badatp-make-test-grib) into WX; weather-uniform and
# weather-jetstream: flights in them.
include(${CMAKE_CURRENT_LIST_DIR}/run_command.cmake)
if(MODE STREQUAL "weather-files")
  file(MAKE_DIRECTORY ${WX})
  run(${MAKEGRIB} uniform ${WX}/uniform.grib2 --wind-from 250 --wind-kt 80 --isa-dev 15)
  run(${MAKEGRIB} uniform ${WX}/uniform_12z.grib2 --wind-from 250 --wind-kt 80 --isa-dev 15 --time 2026-12-16T12:00Z)
  run(${MAKEGRIB} uniform ${WX}/uniform_gh.grib2 --step 2 --gh)  # with geopotential height: a note
  run(${MAKEGRIB} jetstream ${WX}/jetstream.grib2)
  run(${MAKEGRIB} front ${WX}/front.grib2)
  foreach(kind missing-t reduced-gg truncated bitmap not-grib mixed-grid)
    run(${MAKEGRIB} ${kind} ${WX}/${kind}.grib2)
  endforeach()
  return()
endif()
if(MODE STREQUAL "weather-uniform")
  set(PLAN ${SRC}/../data/flight_plans/eddf-lfpg.json)
  set(DIRECT ${SRC}/data/flight_plans/direct.json)
  # (a) A uniform field (from 250° at 80 kt, ISA+15) flies as the same conditions given uniformly
  # (--wind 250/80 --isa-dev 15): the same time and fuel. The plan's own wind (270/40) would be added
  # to the field's: --wind 0/0 replaces it.
  run(${TRAJGEN} --flight-plan ${PLAN} --weather ${WX}/uniform.grib2 --wind 0/0 --format json --out ${OUT}/wx_fp.json)
  # (--weather flies the PressureAltitude atmosphere by default: the uniform flights name it.)
  run(${TRAJGEN} --flight-plan ${PLAN} --wind 250/80 --isa-dev 15 --atmosphere pressure-altitude --format json --out ${OUT}/wx_fp_uniform.json)
  run(${TRAJGEN} --flight-plan ${DIRECT} --weather ${WX}/uniform.grib2 --format json --out ${OUT}/wx_direct.json)
  run(${TRAJGEN} --flight-plan ${DIRECT} --wind 250/80 --isa-dev 15 --atmosphere pressure-altitude --format json --out ${OUT}/wx_direct_uniform.json)
  set(same ${OUT}/wx_fp.json ${OUT}/wx_fp_uniform.json ${OUT}/wx_direct.json ${OUT}/wx_direct_uniform.json)
  # (b) --wind and --isa-dev are added to the field's: 070/80 and -15 cancel it, still air at ISA.
  run(${TRAJGEN} --flight-plan ${DIRECT} --weather ${WX}/uniform.grib2 --wind 070/80 --isa-dev -15 --format json
      --out ${OUT}/wx_direct_cancelled.json)
  run(${TRAJGEN} --flight-plan ${DIRECT} --atmosphere pressure-altitude --format json --out ${OUT}/wx_direct_still.json)
  list(APPEND same ${OUT}/wx_direct_cancelled.json ${OUT}/wx_direct_still.json)
  # (c) Two files (00Z and 06Z, 12Z and 18Z) merged into one field; --weather-time in each accepted
  # form: a take-off at 12Z, the same flight as at 00Z (the field is uniform).
  set(i 0)
  foreach(t "2026-12-16T12:00Z" "2026-12-16T12:00:00Z" "2026-12-16T12:00" "2026-12-16 12:00")
    math(EXPR i "${i} + 1")
    run(${TRAJGEN} --flight-plan ${DIRECT} --weather ${WX}/uniform.grib2 --weather ${WX}/uniform_12z.grib2
        --weather-time "${t}" --format json --out ${OUT}/wx_direct_12z_${i}.json)
    list(APPEND same ${OUT}/wx_direct_12z_${i}.json ${OUT}/wx_direct.json)
  endforeach()
  # (e) The same in the Bada37 atmosphere (--atmosphere bada37).
  run(${TRAJGEN} --flight-plan ${DIRECT} --weather ${WX}/uniform.grib2 --atmosphere bada37 --format json
      --out ${OUT}/wx_direct_pa.json)
  run(${TRAJGEN} --flight-plan ${DIRECT} --wind 250/80 --isa-dev 15 --atmosphere bada37 --format json
      --out ${OUT}/wx_direct_pa_uniform.json)
  list(APPEND same ${OUT}/wx_direct_pa.json ${OUT}/wx_direct_pa_uniform.json)
  run(${PY} -c "
import json, sys
for f in sys.argv[1:]:
    w = json.load(open(f))['weather']
    assert len(w['files']) == 2 and w['messages_used'] == 120, w
    assert w['departure_time'] == '2026-12-16T12:00Z' and w['extent'].endswith('2026-12-16T18:00Z'), w
    print(f, w['departure_time'], 'in', w['extent'])
" ${OUT}/wx_direct_12z_1.json ${OUT}/wx_direct_12z_2.json ${OUT}/wx_direct_12z_3.json ${OUT}/wx_direct_12z_4.json)
  run(${PY} ${SRC}/check_csv_json.py same ${same})
  # (d) The weather columns (CSV and JSON), the JSON's "weather" object and the plot's wind and ΔT panels.
  run(${TRAJGEN} --flight-plan ${DIRECT} --weather ${WX}/uniform.grib2 --out ${OUT}/wx_direct.csv --plot ${OUT}/wx_direct.svg)
  run(${PY} ${SRC}/check_csv_json.py weather ${OUT}/wx_direct.csv ${OUT}/wx_direct.json ${OUT}/wx_direct.svg 250 80 15)
  return()
endif()
if(MODE STREQUAL "weather-jetstream")
  # A jet stream from the west (core 150 kt at 50°N, 250 hPa): along 48°N at FL340 the east-bound
  # flight is faster than in still air, the west-bound one slower.
  set(WXP ${SRC}/data/flight_plans_weather)
  run(${TRAJGEN} --flight-plan ${WXP}/east.json --weather ${WX}/jetstream.grib2 --format json --out ${OUT}/wx_jet_east.json)
  run(${TRAJGEN} --flight-plan ${WXP}/west.json --weather ${WX}/jetstream.grib2 --format json --out ${OUT}/wx_jet_west.json)
  run(${TRAJGEN} --flight-plan ${WXP}/east.json --format json --out ${OUT}/wx_jet_still.json)
  run(${PY} ${SRC}/check_csv_json.py faster ${OUT}/wx_jet_east.json ${OUT}/wx_jet_still.json ${OUT}/wx_jet_west.json)
  # README's example: data/flight_plans/lppt-epwa.json north-east through the front (a tailwind
  # most of the way): faster than in still air.
  set(EX ${SRC}/../data/flight_plans/lppt-epwa.json)
  run(${TRAJGEN} --flight-plan ${EX} --weather ${WX}/front.grib2 --weather-time 2026-12-16T01:00Z
      --atmosphere pressure-altitude --format json --out ${OUT}/wx_readme.json --plot ${OUT}/wx_readme.svg)
  run(${TRAJGEN} --flight-plan ${EX} --atmosphere pressure-altitude --format json --out ${OUT}/wx_readme_still.json)
  run(${PY} ${SRC}/check_csv_json.py faster ${OUT}/wx_readme.json ${OUT}/wx_readme_still.json)
  return()
endif()
run(${TRAJGEN} --out ${OUT}/a306.csv --plot ${OUT}/a306.svg)
run(${PY} ${SRC}/check_csv_json.py csv ${OUT}/a306.csv 500)
run(${PY} ${SRC}/check_svg.py ${OUT}/a306.svg A306__)
run(${TRAJGEN} --format json --wind 30 --out ${OUT}/a306.json)
run(${PY} ${SRC}/check_csv_json.py json ${OUT}/a306.json)
# --samples phase-ends: the first sample, each phase's first and the last of the --samples every flight,
# field by field, and its totals (as JSON and as CSV); also on a flight plan.
run(${TRAJGEN} --format json --wind 30 --samples phase-ends --out ${OUT}/a306_ends.json)
run(${TRAJGEN} --wind 30 --out ${OUT}/a306_wind.csv)
run(${TRAJGEN} --wind 30 --samples phase-ends --out ${OUT}/a306_ends.csv)
run(${PY} ${SRC}/check_csv_json.py ends ${OUT}/a306.json ${OUT}/a306_ends.json ${OUT}/a306_wind.csv ${OUT}/a306_ends.csv)
run(${TRAJGEN} --flight-plan ${SRC}/../data/flight_plans/a306-route.json --format json --out ${OUT}/a306_route.json)
run(${TRAJGEN} --flight-plan ${SRC}/../data/flight_plans/a306-route.json --format json --samples phase-ends
    --out ${OUT}/a306_route_ends.json)
run(${PY} ${SRC}/check_csv_json.py ends ${OUT}/a306_route.json ${OUT}/a306_route_ends.json)
# One column schema of CSV and JSON: a ceiling-limited flight as CSV and JSON; the JSON parses,
# its note is a JSON string, and its samples hold the CSV's columns, in order, with the same values.
run(${TRAJGEN} --cruise-fl 450 --out ${OUT}/a306_ceiling.csv)
run(${TRAJGEN} --cruise-fl 450 --format json --out ${OUT}/a306_ceiling.json)
run(${PY} -c "
import csv, json, sys
rows = list(csv.DictReader(open(sys.argv[1])))
d = json.load(open(sys.argv[2]))
assert d['ceiling_limited'] is True and 'levelled off' in d['note'], d['note']
assert len(rows) == len(d['samples'])
for r, s in zip(rows, d['samples']):
    assert list(r) == list(s), (list(r), list(s))
    for k, v in s.items():
        assert (r[k] == v) if isinstance(v, str) else (float(r[k]) == v), (k, r[k], v)
print('CSV and JSON agree:', len(rows), 'samples,', len(rows[0]), 'columns')
" ${OUT}/a306_ceiling.csv ${OUT}/a306_ceiling.json)

# --- --flight-plan -------------------------------------------------------------------------------
# (a) data/flight_plans/eddf-lfpg.json (fly-over, speed limit, step climb, holding, wind) as CSV, JSON
# and GeoJSON, with the plot: tests/check_flight_plan.py route (route columns, ends at the fields,
# waypoints in order, GeoJSON positions [lon, lat, alt] one per CSV row, the ground-track panel).
set(PLAN ${SRC}/../data/flight_plans/eddf-lfpg.json)
run(${TRAJGEN} --flight-plan ${PLAN} --out ${OUT}/fp.csv --plot ${OUT}/fp.svg)
run(${TRAJGEN} --flight-plan ${PLAN} --format json --out ${OUT}/fp.json)
run(${TRAJGEN} --flight-plan ${PLAN} --format geojson --out ${OUT}/fp.geojson)
run(${PY} ${SRC}/check_flight_plan.py route ${PLAN} ${OUT}/fp.csv ${OUT}/fp.json ${OUT}/fp.geojson ${OUT}/fp.svg)
run(${PY} ${SRC}/check_svg.py ${OUT}/fp.svg A306__)
# --wind DDD/SS overrides the plan's wind: a different flight, still complete.
run(${TRAJGEN} --flight-plan ${PLAN} --wind 090/60 --format json --out ${OUT}/fp_east.json)
run(${PY} -c "
import json, sys
a, b = (json.load(open(f)) for f in sys.argv[1:3])
assert b['samples'][-1]['phase'] == 'landed' and abs(b['landing_error_m']) <= 185.2
assert b['samples'][-1]['t_s'] != a['samples'][-1]['t_s'], 'the --wind override changed nothing'
print('--wind 090/60:', b['samples'][-1]['t_s'], 's against', a['samples'][-1]['t_s'], 's with the plan wind')
" ${OUT}/fp.json ${OUT}/fp_east.json)

# (b) A plan without waypoints in still air (tests/data/flight_plans/direct.json, fields at 0 ft) and
# the distance flight over its geodesic distance (the JSON's route_distance_nm), same aircraft, mass
# and cruise level: the same time and fuel within 0.1 %.
run(${TRAJGEN} --flight-plan ${SRC}/data/flight_plans/direct.json --format json --out ${OUT}/fp_direct.json)
file(READ ${OUT}/fp_direct.json direct_json)
string(JSON direct_nm GET "${direct_json}" route_distance_nm)
string(JSON direct_mass GET "${direct_json}" samples 0 mass_kg)
string(JSON direct_fl GET "${direct_json}" cruise_fl)
run(${TRAJGEN} --distance-nm ${direct_nm} --mass ${direct_mass} --cruise-fl ${direct_fl} --format json
    --out ${OUT}/fp_direct_distance.json)
run(${PY} ${SRC}/check_flight_plan.py direct ${OUT}/fp_direct.json ${OUT}/fp_direct_distance.json)

# (c) Bad flight plans (tests/data/flight_plans_bad) and option errors: exit status 2, nothing on
# standard output, no output file, and a message naming the file, line and field
# (expect_failure.cmake).
function(plan_error regex)
  run(${CMAKE_COMMAND} -DEXPECT_RC=2 "-DEXPECT_STDERR=${regex}" -DOUTFILE=${OUT}/fp_bad.out
      -P ${SRC}/expect_failure.cmake ${TRAJGEN} ${ARGN} --out ${OUT}/fp_bad.out)
endfunction()
set(BAD ${SRC}/data/flight_plans_bad)
plan_error("^trajectory-generator: error: [^\n]*missing_lat\\.json:8:[0-9-]+: field '/route/1/lat': [^\n]*missing"
           --flight-plan ${BAD}/missing_lat.json)
plan_error("latitude_91\\.json:8:[0-9-]+: field '/route/1/lat': [^\n]*91" --flight-plan ${BAD}/latitude_91.json)
plan_error("equal_waypoints\\.json:9:[0-9-]+: field '/route/2': [^\n]*zero length"
           --flight-plan ${BAD}/equal_waypoints.json)
# Valid JSON, but no A306 can fly it: the FlightPlanError of check_flight_plan(), placed by the reader.
plan_error("altitude_unreachable\\.json:9:[0-9]+: field '/route/1/alt_ft_min': waypoint KOPAG: 60000 ft is above the maximum operating altitude 41000 ft"
           --flight-plan ${BAD}/altitude_unreachable.json)
plan_error("hold_at_destination\\.json:9:[0-9-]+: field '/route/1/hold': [^\n]*destination"
           --flight-plan ${BAD}/hold_at_destination.json)
plan_error("syntax_error\\.json:8:[0-9-]+: [^\n]*JSON" --flight-plan ${BAD}/syntax_error.json)
plan_error("--wind: with --flight-plan give the wind as DDD/SS" --flight-plan ${PLAN} --wind 30)
plan_error("--wind: '270/40' .DDD/SS, a wind from a direction. needs --flight-plan" --wind 270/40)
plan_error("--format geojson needs --flight-plan" --format geojson)
plan_error("--flight-plan excludes --distance-nm" --flight-plan ${PLAN} --distance-nm 300)
