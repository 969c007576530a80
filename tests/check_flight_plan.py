#!/usr/bin/env python3
"""Check trajectory-generator --flight-plan output.

  check_flight_plan.py route PLAN CSV JSON GEOJSON [SVG]
      the route columns exist and are finite; the first row is at the departure and the last within
      0.1 NM of the destination; next_wpt names the plan's waypoints in order; the JSON's waypoints are
      the plan's in order with increasing t_s and dist_nm; the GeoJSON is a FeatureCollection whose
      LineString has one [lon, lat, altitude m] position per CSV row (and one time per position), and
      a Point per waypoint and field at the plan's [lon, lat]; the SVG has the ground-track panel.
  check_flight_plan.py direct ROUTE_JSON DISTANCE_JSON
      a plan without waypoints in still air and the flight over its geodesic distance: the same total
      time and fuel within 0.1 %.
"""
import csv
import json
import math
import sys
import xml.etree.ElementTree as ET

ROUTE_COLUMNS = ["lat_deg", "lon_deg", "track_deg", "heading_deg", "bank_deg", "next_wpt"]


def nm_between(lat1, lon1, lat2, lon2):
    """Great-circle distance [NM] (spherical; enough for 0.1 NM at a few metres)."""
    p1, p2 = math.radians(lat1), math.radians(lat2)
    dp, dl = p2 - p1, math.radians(lon2 - lon1)
    a = math.sin(dp / 2) ** 2 + math.cos(p1) * math.cos(p2) * math.sin(dl / 2) ** 2
    return 2 * 6371008.8 * math.asin(math.sqrt(a)) / 1852.0


def check_route(plan_path, csv_path, json_path, geojson_path, svg_path=None):
    plan = json.load(open(plan_path))
    dep, dest, route = plan["departure"], plan["destination"], plan.get("route", [])
    names = [w["name"] for w in route]

    # CSV: the route columns after the distance flight's, finite; the ends at the fields.
    rows = list(csv.DictReader(open(csv_path)))
    header = list(rows[0])
    assert header[-len(ROUTE_COLUMNS):] == ROUTE_COLUMNS, header
    for r in rows:
        for k in ROUTE_COLUMNS[:-1]:
            assert math.isfinite(float(r[k])), (k, r[k])
        assert -90 <= float(r["lat_deg"]) <= 90 and -180 <= float(r["lon_deg"]) <= 360, r
    first, last = rows[0], rows[-1]
    assert first["phase"] == "climb" and last["phase"] == "landed", (first["phase"], last["phase"])
    assert float(first["lat_deg"]) == round(dep["lat"], 6) and float(first["lon_deg"]) == round(dep["lon"], 6), first
    miss = nm_between(float(last["lat_deg"]), float(last["lon_deg"]), dest["lat"], dest["lon"])
    assert miss <= 0.1, f"landed {miss:.3f} NM from the destination"
    dists = [float(r["dist_nm"]) for r in rows]
    assert all(b >= a for a, b in zip(dists, dists[1:])), "dist_nm not monotone"
    # next_wpt: the waypoints in the plan's order, then the destination ("" past it).
    seq = []
    for r in rows:
        if not seq or seq[-1] != r["next_wpt"]:
            seq.append(r["next_wpt"])
    assert [s for s in seq if s] == names + [dest["name"]], seq

    # JSON: the summary's route part, and the same samples as the CSV.
    d = json.load(open(json_path))
    assert len(d["samples"]) == len(rows), (len(d["samples"]), len(rows))
    assert list(d["samples"][0]) == header, list(d["samples"][0])
    assert abs(d["route_distance_nm"] - dists[-1]) <= 0.1, (d["route_distance_nm"], dists[-1])
    # how the turn radii settled: at least the two routes of RouteOptions::iterations, within the tolerance
    assert d["route_builds"] >= 2 and d["route_unsettled"] is False, (d["route_builds"], d["route_unsettled"])
    assert 0 <= d["route_radius_change"] <= 1e-3, d["route_radius_change"]
    wpts = d["waypoints"]
    assert [w["name"] for w in wpts] == names, [w["name"] for w in wpts]
    for key in ("t_s", "dist_nm"):
        vals = [w[key] for w in wpts]
        assert all(b > a for a, b in zip(vals, vals[1:])), (key, vals)
    for w in wpts:
        for key in ("t_s", "dist_nm", "h_ft", "cas_kt", "fuel_kg"):
            assert math.isfinite(w[key]), (w["name"], key, w[key])
        assert 0 < w["t_s"] < float(last["t_s"]), w
    holds = [w["name"] for w in route if "hold" in w]
    assert [h["name"] for h in d["holdings"]] == holds, d["holdings"]
    for h, w in zip(d["holdings"], [w for w in route if "hold" in w]):
        assert h["laps"] == w["hold"].get("laps", 1) and h["time_s"] > 0 and h["fuel_kg"] > 0 and h["distance_nm"] > 0, h
    for m in d["constraint_misses"]:
        assert m["name"] in names and m["what"] and m["why"] and m["by"] > 0, m

    # GeoJSON (RFC 7946): positions are [lon, lat, altitude].
    g = json.load(open(geojson_path))
    assert g["type"] == "FeatureCollection", g["type"]
    lines = [f for f in g["features"] if f["geometry"]["type"] == "LineString"]
    assert len(lines) == 1, len(lines)
    coords = lines[0]["geometry"]["coordinates"]
    assert len(coords) == len(rows), (len(coords), len(rows))
    assert len(lines[0]["properties"]["times_s"]) == len(coords)
    for c, r in zip(coords, rows):
        assert len(c) == 3 and c[0] == float(r["lon_deg"]) and c[1] == float(r["lat_deg"]), (c, r["lon_deg"], r["lat_deg"])
        assert abs(c[2] - float(r["h_ft"]) * 0.3048) < 0.02, (c, r["h_ft"])
    assert lines[0]["properties"]["times_s"] == [float(r["t_s"]) for r in rows]
    points = [f for f in g["features"] if f["geometry"]["type"] == "Point"]
    assert [f["properties"]["name"] for f in points] == [dep["name"]] + names + [dest["name"]], points
    for f, w in zip(points, [dep] + route + [dest]):
        assert f["geometry"]["coordinates"] == [round(w["lon"], 6), round(w["lat"], 6)], (f, w)
    for f, w in zip(points[1:-1], route):
        p = f["properties"]
        assert p["fly_over"] == w.get("fly_over", False), p
        for key in ("alt_ft", "alt_ft_min", "alt_ft_max", "cas_kt_max", "mach_max", "cruise_fl"):
            assert (key in p) == (key in w) and (key not in w or abs(p[key] - w[key]) < 1e-6), (key, p, w)
        assert ("hold" in p) == ("hold" in w), (p, w)
        assert math.isfinite(p["t_s"]) and math.isfinite(p["h_ft"]) and math.isfinite(p["cas_kt"]), p

    if svg_path:
        ns = "{http://www.w3.org/2000/svg}"
        root = ET.parse(svg_path).getroot()
        maps = [e for e in root.iter(ns + "g") if e.get("class") == "map"]
        assert len(maps) == 1, len(maps)
        track = [p for p in maps[0].iter(ns + "polyline") if p.get("class") == "track"]
        assert len(track) == 1 and len(track[0].get("points").split()) >= 100, track
        labels = [t.text for t in maps[0].iter(ns + "text") if t.get("class") == "label"]
        assert labels == [dep["name"]] + names + [dest["name"]], labels
    print(f"route ok: {len(rows)} samples, {len(wpts)} waypoints, landed {miss:.3f} NM from {dest['name']}, "
          f"{len(d['holdings'])} holdings, {len(d['constraint_misses'])} constraints missed")


def check_direct(route_path, distance_path):
    a, b = json.load(open(route_path)), json.load(open(distance_path))
    assert a["waypoints"] == [] and a["holdings"] == [], a["waypoints"]
    for key in ("t_s", "fuel_kg"):
        x, y = a["samples"][-1][key], b["samples"][-1][key]
        assert abs(x - y) <= 1e-3 * abs(y), (key, x, y)
    assert a["cruise_fl"] == b["cruise_fl"] and a["samples"][0]["mass_kg"] == b["samples"][0]["mass_kg"]
    print(f"direct ok: {a['route_distance_nm']} NM, {a['samples'][-1]['t_s']} s / {b['samples'][-1]['t_s']} s, "
          f"{a['samples'][-1]['fuel_kg']} kg / {b['samples'][-1]['fuel_kg']} kg")


if __name__ == "__main__":
    if sys.argv[1] == "route":
        check_route(*sys.argv[2:])
    elif sys.argv[1] == "direct":
        check_direct(*sys.argv[2:])
    else:
        sys.exit(f"unknown mode {sys.argv[1]!r}")
