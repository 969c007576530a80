"""traffic's sample files (xoolive/traffic's traffic/data/samples) read without traffic: FlightRadar24
flight JSON and readsb trace JSON as traffic-style DataFrames, for tests and benchmarks.

    from badatp.testing.samples import samples_dir, read_fr24, read_readsb
    root = samples_dir()                       # None where traffic's samples are not found
    df = read_fr24(root / "fr24" / "372355e5.json")

traffic's own Flight.from_fr24 downloads an aircraft database; these read the files with json and
pandas only (numpy and pandas, nothing of badatp).
"""

from __future__ import annotations

import glob
import importlib.util
import json
import os
import sys
from pathlib import Path

import numpy as np
import pandas as pd

__all__ = ["samples_dir", "read_fr24", "read_readsb"]


def samples_dir() -> Path | None:
    """The samples directory: $BADATP_TRAFFIC_SAMPLES when set, else traffic/data/samples of an installed
    traffic (this interpreter's, or a venv in /tmp/trf), else None."""
    if os.environ.get("BADATP_TRAFFIC_SAMPLES"):
        return Path(os.environ["BADATP_TRAFFIC_SAMPLES"])
    mod = sys.modules.get("traffic")
    spec = mod.__spec__ if mod is not None else importlib.util.find_spec("traffic")
    roots = [Path(spec.origin).parent] if spec is not None and spec.origin else []
    roots += [Path(p) for p in sorted(glob.glob("/tmp/trf/lib/python3*/site-packages/traffic"))]
    return next((r / "data" / "samples" for r in roots if (r / "data" / "samples" / "fr24").is_dir()), None)


def read_fr24(path: str | os.PathLike[str]) -> pd.DataFrame:
    """A FlightRadar24 flight JSON as a traffic-style DataFrame: the position records and the EMS
    records (their own times; IAS, TAS [kt], Mach, the selected altitudes), in time order; typecode
    and callsign from the file."""
    fl = json.loads(Path(path).read_text())["result"]["response"]["data"]["flight"]
    pts = fl["track"]
    pos = pd.DataFrame({
        "timestamp": [p["timestamp"] for p in pts], "latitude": [p["latitude"] for p in pts],
        "longitude": [p["longitude"] for p in pts], "altitude": [p["altitude"]["feet"] for p in pts],
        "groundspeed": [p["speed"]["kts"] for p in pts], "vertical_speed": [p["verticalSpeed"]["fpm"] for p in pts],
        "track": [p["heading"] for p in pts]})
    ems = [p["ems"] for p in pts if p.get("ems")]
    ems = pd.DataFrame({
        "timestamp": [e["ts"] for e in ems], "IAS": [e["ias"] for e in ems], "TAS": [e["tas"] for e in ems],
        "Mach": [np.nan if e["mach"] is None else e["mach"] / 1000.0 for e in ems],
        "selected_mcp": [e["mcp"] for e in ems], "selected_fms": [e["fms"] for e in ems]},
        columns=["timestamp", "IAS", "TAS", "Mach", "selected_mcp", "selected_fms"]).astype(float)
    df = pd.concat([pos, ems], ignore_index=True).sort_values("timestamp", kind="stable")
    ident = fl.get("identification") or {}
    callsign = ident.get("callsign") or (ident.get("number") or {}).get("default")
    return df.assign(timestamp=pd.to_datetime(df["timestamp"], unit="s", utc=True),
                     typecode=fl["aircraft"]["model"]["code"], callsign=callsign)


def read_readsb(path: str | os.PathLike[str]) -> pd.DataFrame:
    """A readsb trace JSON as a traffic-style DataFrame (altitude "ground" kept as the string)."""
    d = json.loads(Path(path).read_text())
    rows = d["trace"]
    det = [r[8] or {} for r in rows]
    return pd.DataFrame({
        "timestamp": pd.to_datetime([d["timestamp"] + r[0] for r in rows], unit="s", utc=True),
        "latitude": [r[1] for r in rows], "longitude": [r[2] for r in rows], "altitude": [r[3] for r in rows],
        "groundspeed": [r[4] for r in rows], "track": [r[5] for r in rows], "vertical_rate": [r[7] for r in rows],
        "ias": [r[12] if len(r) > 12 else None for r in rows], "TAS": [x.get("tas") for x in det],
        "Mach": [x.get("mach") for x in det], "selected_mcp": [x.get("nav_altitude_mcp") for x in det],
        "typecode": d.get("t"), "callsign": [x.get("flight") for x in det]})
