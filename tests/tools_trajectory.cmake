# trajectory-generator output checks (CSV, JSON, SVG) with the Python checkers next to this file.
include(${CMAKE_CURRENT_LIST_DIR}/run_command.cmake)
run(${TRAJGEN} --out ${OUT}/a306.csv --plot ${OUT}/a306.svg)
run(${PY} ${SRC}/check_csv_json.py csv ${OUT}/a306.csv 500)
run(${PY} ${SRC}/check_svg.py ${OUT}/a306.svg A306__)
run(${TRAJGEN} --format json --wind 30 --out ${OUT}/a306.json)
run(${PY} ${SRC}/check_csv_json.py json ${OUT}/a306.json)
