#!/usr/bin/env python3
"""Check trajectory-generator CSV and JSON output: columns, finite numbers, a complete flight.

  check_csv_json.py csv CSV DISTANCE_NM       a complete flight over DISTANCE_NM
  check_csv_json.py json JSON                 a complete flight
  check_csv_json.py same JSON_A JSON_B [JSON_C JSON_D ...]
      each pair the same flight: total time and fuel and the time, distance and fuel of each phase
      within 1e-6 relative
  check_csv_json.py weather CSV JSON SVG FROM_DEG KT ISA_DEV_K
      a flight in a uniform weather field (--weather): the weather columns after the route columns in
      CSV and JSON, the field's wind and ΔT at every sample, JSON's "weather" object, and the plot's
      wind and ΔT panels
  check_csv_json.py ends JSON_EVERY JSON_ENDS [CSV_EVERY CSV_ENDS]
      --samples phase-ends: its samples are the --samples every flight's first, those whose phase
      differs from the one before and the last, every field equal; every other field of the JSON
      equal; the same for the CSV pair when given
  check_csv_json.py faster JSON_EAST JSON_STILL [JSON_WEST]
      a jet stream from the west: the east-bound flight is faster than in still air, the west-bound
      slower, and both met the jet (a westerly wind above 100 kt somewhere)
"""
import csv
import json
import math
import sys
import xml.etree.ElementTree as ET

WEATHER_COLUMNS = ["isa_dev_K", "wind_east_kt", "wind_north_kt"]


def totals(d):
    """Total time and fuel and each phase's time, distance and fuel of a JSON summary."""
    t = {"time_s": d["samples"][-1]["t_s"], "fuel_kg": d["samples"][-1]["fuel_kg"]}
    for phase in ("climb", "cruise", "descent"):
        for k, v in d[phase].items():
            t[phase + "." + k] = v
    return t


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
elif kind == "json":
    d = json.load(open(path))
    assert d["samples"][-1]["phase"] == "landed"
    assert abs(d["landing_error_m"]) <= 185.2
    print(f"JSON ok: {len(d['samples'])} samples, cruise FL{d['cruise_fl']}")
elif kind == "same":
    files = sys.argv[2:]
    assert files and len(files) % 2 == 0, "same: give pairs of JSON files"
    # Equal to the printed digits: at most one unit of the last digit the JSON prints (times 3
    # decimals, distances and fuel 4; a value on a rounding boundary may print either way).
    def unit(k):
        return 1e-3 if k.endswith("time_s") else 1e-4
    for fa, fb in zip(files[::2], files[1::2]):
        a, b = json.load(open(fa)), json.load(open(fb))
        for d in (a, b):
            assert d["samples"][-1]["phase"] == "landed" and abs(d["landing_error_m"]) <= 185.2
        ta, tb = totals(a), totals(b)
        for k in ta:
            assert abs(ta[k] - tb[k]) <= unit(k) * 1.000001, (fa, fb, k, ta[k], tb[k])
        print(f"same flight to the printed digits: {fa}: {ta['time_s']} s, {ta['fuel_kg']} kg; {fb}: {tb['time_s']} s, {tb['fuel_kg']} kg")
elif kind == "weather":
    csv_path, json_path, svg_path = sys.argv[2:5]
    from_deg, kt, isa_dev = (float(x) for x in sys.argv[5:8])
    east, north = -kt * math.sin(math.radians(from_deg)), -kt * math.cos(math.radians(from_deg))
    rows = list(csv.DictReader(open(csv_path)))
    d = json.load(open(json_path))
    assert list(rows[0])[-4:] == ["next_wpt"] + WEATHER_COLUMNS, list(rows[0])
    assert list(d["samples"][0]) == list(rows[0]), (list(d["samples"][0]), list(rows[0]))
    assert rows[-1]["phase"] == "landed" and len(rows) == len(d["samples"])
    for r, s in zip(rows, d["samples"]):
        for k, want, tol in (("isa_dev_K", isa_dev, 1e-3), ("wind_east_kt", east, 2e-3), ("wind_north_kt", north, 2e-3)):
            assert abs(float(r[k]) - want) <= tol and float(r[k]) == s[k], (k, r[k], s[k], want)
    w = d["weather"]
    assert list(w) == ["files", "extent", "departure_time", "messages_used", "messages_skipped", "notes"], list(w)
    assert len(w["files"]) >= 1 and w["extent"].startswith("lat ") and w["departure_time"] == "2026-12-16T00:00Z", w
    assert w["messages_used"] > 0, w
    NS = "{http://www.w3.org/2000/svg}"
    root = ET.parse(svg_path).getroot()
    panels = [g for g in root.iter(NS + "g") if g.get("class") == "panel"]
    assert len(panels) == 4, len(panels)
    series = {p.get("data-name"): p.get("points").split() for p in root.iter(NS + "polyline")}
    for name in ("tailwind [kt]", "wind speed [kt]", "ISA deviation [K]"):
        assert len(series.get(name, [])) >= 100, (name, list(series))
    print(f"weather ok: {len(rows)} samples, wind {east:.3f}/{north:.3f} kt (east/north), ISA{isa_dev:+g}, {w['extent']}")
elif kind == "ends":
    def thinned(samples):
        return [x for i, x in enumerate(samples)
                if i == 0 or i + 1 == len(samples) or x["phase"] != samples[i - 1]["phase"]]
    every, ends = json.load(open(sys.argv[2])), json.load(open(sys.argv[3]))
    want = thinned(every["samples"])
    assert 3 <= len(want) < len(every["samples"]), (len(want), len(every["samples"]))
    assert ends["samples"] == want, [(i, a, b) for i, (a, b) in enumerate(zip(ends["samples"], want)) if a != b][:2]
    rest = {k: v for k, v in every.items() if k != "samples"}
    assert {k: v for k, v in ends.items() if k != "samples"} == rest, [k for k in rest if ends.get(k) != rest[k]]
    if len(sys.argv) > 4:
        ce, cn = list(csv.DictReader(open(sys.argv[4]))), list(csv.DictReader(open(sys.argv[5])))
        assert cn == thinned(ce), (len(cn), len(thinned(ce)))
    print(f"phase ends: {len(ends['samples'])} of {len(every['samples'])} samples, the same fields and totals")
elif kind == "faster":
    flights = [json.load(open(f)) for f in sys.argv[2:5]]
    east, still = flights[0], flights[1]
    t = [d["samples"][-1]["t_s"] for d in flights]
    assert all(a < b for a, b in zip(t, t[1:])), t
    assert "isa_dev_K" not in still["samples"][0] and "weather" not in still
    for d in [east] + flights[2:]:
        assert d["samples"][-1]["phase"] == "landed" and abs(d["landing_error_m"]) <= 185.2
        assert max(s["wind_east_kt"] for s in d["samples"]) > 100, "the flight did not meet the jet"
    print("east-bound {} s < still air {} s".format(t[0], t[1]) + (" < west-bound {} s".format(t[2]) if len(t) > 2 else ""))
else:
    sys.exit(f"check_csv_json.py: unknown kind '{kind}'")
