# trajectory-generator output checks (CSV, JSON, SVG) with the Python checkers next to this file.
include(${CMAKE_CURRENT_LIST_DIR}/run_command.cmake)
run(${TRAJGEN} --out ${OUT}/a306.csv --plot ${OUT}/a306.svg)
run(${PY} ${SRC}/check_csv_json.py csv ${OUT}/a306.csv 500)
run(${PY} ${SRC}/check_svg.py ${OUT}/a306.svg A306__)
run(${TRAJGEN} --format json --wind 30 --out ${OUT}/a306.json)
run(${PY} ${SRC}/check_csv_json.py json ${OUT}/a306.json)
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
