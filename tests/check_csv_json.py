#!/usr/bin/env python3
"""Check trajectory-generator CSV and JSON output: columns, finite numbers, a complete flight."""
import csv
import json
import math
import sys

kind, path = sys.argv[1], sys.argv[2]
if kind == "csv":
    rows = list(csv.DictReader(open(path)))
    assert rows[0]["phase"] == "climb" and rows[-1]["phase"] == "landed", (rows[0]["phase"], rows[-1]["phase"])
    for r in rows:
        for k, v in r.items():
            if k not in ("config", "phase", "flags"):
                assert math.isfinite(float(v)), (k, v)
    assert abs(float(rows[-1]["dist_nm"]) - float(sys.argv[3])) <= 0.1, rows[-1]["dist_nm"]
    print(f"CSV ok: {len(rows)} samples, landed at {rows[-1]['dist_nm']} NM")
else:
    d = json.load(open(path))
    assert d["samples"][-1]["phase"] == "landed"
    assert abs(d["landing_error_m"]) <= 185.2
    print(f"JSON ok: {len(d['samples'])} samples, cruise FL{d['cruise_fl']}")
