#!/usr/bin/env python3
"""Check a trajectory-generator SVG: well-formed XML, two panels, the four series with real data."""
import sys
import xml.etree.ElementTree as ET

NS = "{http://www.w3.org/2000/svg}"
root = ET.parse(sys.argv[1]).getroot()  # raises on malformed XML
assert root.tag == NS + "svg", root.tag
title = root.find(NS + "title").text
assert sys.argv[2] in title, title
panels = [g for g in root.iter(NS + "g") if g.get("class") == "panel"]
assert len(panels) == 2, len(panels)
series = {p.get("data-name"): p.get("points").split() for p in root.iter(NS + "polyline")}
for name in ("altitude [ft]", "CAS [kt]", "TAS [kt]", "ground speed [kt]"):
    assert name in series, (name, list(series))
    assert len(series[name]) >= 100, (name, len(series[name]))
    xs = [float(p.split(",")[0]) for p in series[name]]
    assert all(b >= a for a, b in zip(xs, xs[1:])), name + ": x not monotone"
print(f"SVG ok: {title!r}, {len(series)} series, {sum(len(v) for v in series.values())} points")
