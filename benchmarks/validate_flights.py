"""Validation of badatp.traffic on recorded flights (traffic's sample files) and on synthetic noisy
flights from badatp's own predictions.

    build/dev/traffic-venv/bin/python benchmarks/validate_flights.py --bada build/dev/demo-data/BADA3 --out build/dev/validate [--quick]

For each flight whose type the database resolves: cuts every 60 s (--quick: 180 s) through the climb
and the descent; from each cut, predictions 2, 5, 10 and 20 min ahead by
- badatp: Predict(mass="estimate", speeds="estimate"); in the climb cruise_fl = the flight's own
  cruise level (the highest level held 5 min: what a filed RFL would give), in the descent
  cruise_fl=None: the selected altitude as the cleared level (else the altitude held);
- badatp sel.alt (climb only): cruise_fl=None (the ADS-B selected altitude, which steps with ATC's
  clearances);
- badatp dest. (descent only): towards the destination (the last observed position), direct;
- badatp ref/APF: mass="reference", speeds="apf", the same intent as badatp;
- straight line: traffic's StraightLinePredict (the mean groundspeed and vertical rate of the last 20 s);
and the errors against the observed track at the same time (altitude interpolated in the recorded
altitudes, horizons beyond the track or in a coverage gap skipped; horizontal where positions exist).
Also: the time to FL100/200/300 from take-off predicted from the cut at 1,500 ft above the first
airborne altitude, and the fuel along the track: badatp's FuelFlow against traffic's OpenAP
FuelflowEstimation (on the same cleaned rows: badatp's smoothed altitude, TAS and vertical rate), with
the recorded mass and fuel flow where the file has them (traffic's performance/fuelflow_a320 sample).
Writes results.md and altitude_thy9bp.png to --out and prints the tables.

The demo dataset's models are EUROCONTROL's DUMMY types (B738, B737, A320 -> J2M___, A343 -> J4H___):
a recorded flight is compared with a model that is not its aircraft. Nothing is fitted to the
recordings except what the estimation fits (the mass and the speeds of the flight).
"""

from __future__ import annotations

import argparse
import os
import sys
import time
import warnings
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

import badatp
import badatp.traffic as bt
from badatp.testing.adsb import noisy_adsb
from badatp.testing.samples import read_fr24, read_readsb, samples_dir
from badatp.track import FPM, FT, KT, climb_windows, descent_windows

HORIZONS_MIN = (2, 5, 10, 20)
LEVELS_FL = (100, 200, 300)
LEVEL_METHODS = ("badatp", "badatp ref/APF", "straight line")
METHODS = ("badatp", "badatp sel.alt", "badatp dest.", "badatp ref/APF", "straight line")


@dataclass
class Flight:
    """A flight to validate: its name, ADS-B DataFrame (traffic's columns), options of badatp.traffic,
    and the recorded mass/fuel flow columns where the file has them."""

    name: str
    df: pd.DataFrame
    gap_s: float = 60.0
    note: str = ""
    truth: dict[str, str] = field(default_factory=dict)


# ----------------------------------------------------------------------------------------------
# The flights.


def _fdr_a320(root: Path) -> Flight | None:
    """traffic's performance/fuelflow_a320 (a flight data recorder's A320 flight, 1 Hz: CAS, weight
    [kg], fuelflow [kg/h]); no vertical rate (the altitude gives it), no position."""
    path = root / "performance" / "fuelflow_a320.json.gz"
    if not path.is_file():
        return None
    df = pd.read_json(path).sort_values("timestamp").reset_index(drop=True)
    df = df.assign(timestamp=pd.to_datetime(df["timestamp"], utc=True), vertical_rate=np.nan, typecode="A320",
                   callsign="A320FDR", icao24="fdr000")
    return Flight("A320 FDR", df, note="recorded weight and fuel flow", truth={"mass": "weight", "fuelflow_kgph": "fuelflow"})


def _readsb_leg(root: Path) -> Flight | None:
    """The second leg of readsb's N899DN (B739) trace: the rows between its ground stops."""
    df = read_readsb(root / "readsb" / "trace_full_ac671b.json")
    t0, t1 = pd.Timestamp("2025-02-04T22:00Z"), pd.Timestamp("2025-02-05T01:30Z")
    leg = df[(df["timestamp"] >= t0) & (df["timestamp"] <= t1)].reset_index(drop=True)
    return Flight("N899DN leg", leg.assign(icao24="ac671b"), note="readsb, TAS = groundspeed") if len(leg) > 100 else None


def recorded_flights(quick: bool) -> list[Flight]:
    root = samples_dir()
    if root is None:
        print("traffic's samples not found: recorded flights skipped", file=sys.stderr)
        return []
    out = [Flight("THY9BP", read_fr24(root / "fr24" / "372355e5.json").assign(icao24="4bb1c5"))]
    if quick:
        return out
    for key, gap in (("2ce4f83f", 120.0), ("34a8254b", 60.0), ("3376ab31", 60.0)):
        df = read_fr24(root / "fr24" / f"{key}.json")
        out.append(Flight(str(df["callsign"].iloc[0]), df.assign(icao24=key[:6]), gap_s=gap))
    out += [f for f in (_readsb_leg(root), _fdr_a320(root)) if f is not None]
    return out


def synthetic_flights(db: Any, quick: bool) -> list[Flight]:
    """badatp's own predictions (BADA's default reduced climb power) as noisy ADS-B, Mode S on 30 %."""
    out = []
    for stem, dist, frac in (("J2M___", 500.0, 0.6), ("J2H___", 700.0, 0.4))[: 1 if quick else 2]:
        ac = db.load(stem)
        m0 = (ac.opf.m_min_t + frac * (ac.opf.m_max_t - ac.opf.m_min_t)) * 1000.0
        p = ac.predict(distance_nm=dist, mass_kg=m0)
        df = noisy_adsb(p.samples, start="2024-06-01T08:00Z", rng=np.random.default_rng(11), mode_s=0.3,
                        typecode=stem, dirty=("ground", "repeat", "backward"))
        s = p.samples
        df["true_mass"] = np.interp(seconds_of(df["timestamp"], df["timestamp"].iloc[0]), s["t_s"], s["mass_kg"])
        out.append(Flight(f"synthetic {stem}", df.assign(icao24="000001", callsign="SYN" + stem[:3]),
                          note=f"badatp {stem} {m0:.0f} kg", truth={"mass": "true_mass"}))
    return out


def seconds_of(ts: Any, t0: pd.Timestamp) -> np.ndarray:
    return (pd.to_datetime(pd.Series(ts), utc=True) - t0).dt.total_seconds().to_numpy()


# ----------------------------------------------------------------------------------------------
# The observed track: the reference of the errors, the cuts, the flight's own intent.


@dataclass
class Observed:
    """The cleaned full track: times [s since its first row], raw altitudes [ft], positions, segments."""

    t0: pd.Timestamp
    t: np.ndarray
    alt_ft: np.ndarray
    lat: np.ndarray
    lon: np.ndarray
    seg: np.ndarray
    trk: Any

    def at(self, t: float, which: str = "alt_ft") -> float:
        """The observed value at time t [s] (linear between the two rows around it, within one segment
        and at most 120 s apart), else NaN."""
        v = getattr(self, which)
        ok = np.isfinite(v)
        tt, vv, ss = self.t[ok], v[ok], self.seg[ok]
        j = int(np.searchsorted(tt, t))
        if j == 0 or j >= len(tt) or ss[j] != ss[j - 1] or tt[j] - tt[j - 1] > 120.0:
            return float("nan")
        return float(np.interp(t, tt[j - 1:j + 1], vv[j - 1:j + 1]))


def observed(ac: Any, f: Flight) -> Observed:
    trk = bt._track(ac, f.df, None, 0.0, f.gap_s)
    t0 = trk.timestamp[0]
    return Observed(t0, trk.t_s, trk.h_obs_m / FT, trk.lat, trk.lon, trk.segment, trk)


def cruise_level(o: Observed, hold_s: float = 300.0) -> float | None:
    """The flight's own cruise level [FL]: the highest altitude held (|rate| < 300 ft/min) for hold_s."""
    level = np.abs(o.trk.rocd_mps) < 300.0 * FPM
    best = None
    for run in np.split(np.arange(len(level)), np.flatnonzero(np.diff(level.astype(int)) != 0) + 1):
        if level[run[0]] and o.t[run[-1]] - o.t[run[0]] >= hold_s:
            fl = round(float(np.median(o.trk.h_m[run])) / FT / 100.0)
            best = fl if best is None else max(best, fl)
    return best


def destination(o: Observed) -> tuple[float, float, float] | None:
    """The last observed position, at the lowest altitude of the last segment (>= 0 ft)."""
    ok = np.flatnonzero(np.isfinite(o.lat) & np.isfinite(o.lon))
    if not len(ok):
        return None
    last = o.seg == o.seg[-1]
    return float(o.lat[ok[-1]]), float(o.lon[ok[-1]]), max(0.0, float(np.nanmin(o.alt_ft[last])))


def cuts(o: Observed, step_s: float) -> list[tuple[str, float]]:
    """(phase, time [s]) of the cuts: every step_s through the first climb window and the last descent
    window (from 2 min after their start: a state with some history)."""
    out = []
    for phase, windows in (("climb", climb_windows(o.trk)[:1]), ("descent", descent_windows(o.trk)[-1:])):
        for w in windows:
            t_a, t_b = o.t[w.start] + 120.0, o.t[w.stop - 1]
            out += [(phase, float(t)) for t in np.arange(t_a, t_b, step_s)]
    return out


# ----------------------------------------------------------------------------------------------
# The predictions from a cut.


def _straight_input(o: Observed, t_cut: float) -> pd.DataFrame:
    """The cut's cleaned rows with their raw observations (causal: no smoothing across the cut) for
    traffic's StraightLinePredict; a missing vertical rate from the altitudes."""
    k = o.t <= t_cut
    trk = o.trk
    vr = trk.vertical_rate_mps[k] / FPM
    alt = trk.h_obs_m[k] / FT
    ok = np.isfinite(alt)
    if np.isnan(vr).any() and ok.sum() > 2:
        vr = np.where(np.isnan(vr), np.gradient(np.interp(o.t[k], o.t[k][ok], alt[ok]), o.t[k]) * 60.0, vr)
    return pd.DataFrame({"timestamp": trk.timestamp[k], "latitude": trk.lat[k], "longitude": trk.lon[k],
                         "altitude": np.interp(o.t[k], o.t[k][ok], alt[ok]), "groundspeed": trk.groundspeed_mps[k] / KT,
                         "track": pd.Series(trk.track_deg[k]).ffill().bfill().to_numpy(), "vertical_rate": vr,
                         "icao24": "abcdef", "callsign": "CUT"})


def straight_line(o: Observed, t_cut: float, horizons_s: list[float]) -> pd.DataFrame | None:
    """traffic's StraightLinePredict at each horizon: (t [s], altitude [ft], latitude, longitude)."""
    try:
        from traffic.algorithms.prediction.straightline import StraightLinePredict
        from traffic.core import Flight as TFlight
    except ImportError:
        return None
    df = _straight_input(o, t_cut)
    flight = TFlight(df)
    rows = [(float(seconds_of(df["timestamp"].iloc[-1:], o.t0)[0]), float(df["altitude"].iloc[-1]),
             float(df["latitude"].iloc[-1]), float(df["longitude"].iloc[-1]))]
    for h in horizons_s:
        r = StraightLinePredict(forward=pd.Timedelta(seconds=h)).predict(flight).data.iloc[-1]
        rows.append((t_cut + h, float(r["altitude"]), float(r["latitude"]), float(r["longitude"])))
    return pd.DataFrame(rows, columns=["t", "altitude", "latitude", "longitude"])


def badatp_methods(db: Any, phase: str, fl: float | None, dest: Any, forward_s: float) -> dict[str, Any]:
    """The badatp Predicts of a cut's phase (see the module docstring)."""
    fwd = pd.Timedelta(seconds=forward_s)
    if phase == "climb":
        return {"badatp": bt.Predict(db, fwd, cruise_fl=fl),
                "badatp sel.alt": bt.Predict(db, fwd, cruise_fl=None),
                "badatp ref/APF": bt.Predict(db, fwd, mass="reference", speeds="apf", cruise_fl=fl)}
    return {"badatp": bt.Predict(db, fwd), "badatp dest.": bt.Predict(db, fwd, destination=dest),
            "badatp ref/APF": bt.Predict(db, fwd, mass="reference", speeds="apf")}


def predictions(db: Any, f: Flight, o: Observed, phase: str, t_cut: float, ctx: dict[str, Any],
                forward_s: float, horizons_s: list[float]) -> dict[str, pd.DataFrame]:
    """method -> (t [s since o.t0], altitude [ft], latitude, longitude) of the predictions from t_cut."""
    part = f.df[pd.to_datetime(f.df["timestamp"], utc=True) <= o.t0 + pd.Timedelta(seconds=t_cut)]
    out: dict[str, pd.DataFrame] = {}
    for name, method in badatp_methods(db, phase, ctx["fl"], ctx["dest"], forward_s).items():
        method.gap_s = f.gap_s
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                r = method.predict(part)
        except Exception as e:  # noqa: BLE001 (reported, the cut skipped for that method)
            ctx["errors"].append(f"{f.name} {phase} cut {t_cut:.0f} s {name}: {type(e).__name__}: {e}")
            continue
        out[name] = pd.DataFrame({"t": seconds_of(r["timestamp"], o.t0), "altitude": r["altitude"].to_numpy(),
                                  "latitude": r["latitude"].to_numpy(), "longitude": r["longitude"].to_numpy()})
    s = straight_line(o, t_cut, horizons_s)
    if s is not None:
        out["straight line"] = s
    return out


# ----------------------------------------------------------------------------------------------
# Errors, time to the flight levels, fuel.


def _nm(lat0: float, lon0: float, lat1: float, lon1: float) -> float:
    dn = np.radians(lat1 - lat0) * 6371e3
    de = np.radians(lon1 - lon0) * 6371e3 * np.cos(np.radians(0.5 * (lat0 + lat1)))
    return float(np.hypot(dn, de) / 1852.0)


def cut_errors(o: Observed, preds: dict[str, pd.DataFrame], t_cut: float) -> list[tuple[str, int, float, float]]:
    """(method, horizon [min], altitude error [ft], horizontal error [NM] or NaN) at each horizon inside
    the observed track, from the prediction's start (the cut's last row)."""
    rows = []
    for name, p in preds.items():
        for h in HORIZONS_MIN:
            t = float(p["t"].iloc[0]) + 60.0 * h
            alt = o.at(t)
            if not np.isfinite(alt) or t > p["t"].iloc[-1] + 1.0:
                continue
            a = float(np.interp(t, p["t"], p["altitude"]))
            lat, lon = o.at(t, "lat"), o.at(t, "lon")
            plat, plon = (float(np.interp(t, p["t"], p[c])) for c in ("latitude", "longitude"))
            rows.append((name, h, a - alt, _nm(plat, plon, lat, lon)))
    return rows


def time_to_levels(db: Any, f: Flight, o: Observed, ctx: dict[str, Any]) -> list[dict[str, Any]]:
    """Predicted and observed time [min] from take-off (the first airborne row) to FL100/200/300, from
    the cut at 1,500 ft above the first airborne altitude (40 min ahead)."""
    w = climb_windows(o.trk)[:1]
    if not w:
        return []
    h = o.trk.h_m
    above = np.flatnonzero((h >= h[0] + 1500.0 * FT) & (np.arange(len(h)) >= 12))
    if not len(above):
        return []
    t_cut = float(o.t[above[0]])
    preds = predictions(db, f, o, "climb", t_cut, ctx, 2400.0, [2400.0])
    preds = {k: v for k, v in preds.items() if k in LEVEL_METHODS}
    out = []
    for fl in LEVELS_FL:
        obs = o.t[np.flatnonzero(h >= fl * 100.0 * FT)]
        row = {"flight": f.name, "FL": fl, "cut_ft": round(h[above[0]] / FT), "observed": obs[0] / 60.0 if len(obs) else np.nan}
        for name, p in preds.items():
            hit = np.flatnonzero(p["altitude"].to_numpy() >= fl * 100.0)
            row[name] = float(np.interp(fl * 100.0, p["altitude"].to_numpy()[hit[0] - 1:hit[0] + 1],
                                        p["t"].to_numpy()[hit[0] - 1:hit[0] + 1])) / 60.0 if len(hit) and hit[0] > 0 else np.nan
        out.append(row)
    return out


def _openap(out: pd.DataFrame, typecode: str) -> tuple[float, float]:
    """traffic's OpenAP FuelflowEstimation (its default initial mass) on badatp's cleaned rows: (initial
    mass, total fuel) [kg]."""
    from traffic.algorithms.performance.openap import FuelflowEstimation
    from traffic.core import Flight as TFlight

    tr = TFlight(pd.DataFrame({"timestamp": out["timestamp"].to_numpy(), "altitude": out["bada_alt_ft"].to_numpy(),
                               "TAS": out["bada_tas"].to_numpy(), "vertical_rate": out["bada_vr_fpm"].to_numpy(),
                               "groundspeed": out["bada_tas"].to_numpy(), "typecode": typecode, "icao24": "abcdef",
                               "callsign": "X"}))
    r = FuelflowEstimation(typecode=typecode).estimate(tr).data  # (Flight.typecode would download a database)
    return float(r["mass"].iloc[0]), float(r["fuel"].iloc[-1])


def fuel_row(db: Any, f: Flight, o: Observed) -> dict[str, Any]:
    """badatp's FuelFlow (mass from the climb) against OpenAP's, and the recording's truth where it has one."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        out = bt.FuelFlow(db, initial_mass=None, gap_s=f.gap_s).estimate(f.df)
    out = out.assign(bada_alt_ft=o.trk.h_m / FT, bada_vr_fpm=o.trk.rocd_mps / FPM)
    row = {"flight": f.name, "badatp mass": out["mass"].iloc[0], "badatp fuel": out["fuel"].iloc[-1],
           "note": out["bada_mass_note"].iloc[0]}
    code = str(f.df["typecode"].dropna().iloc[0])
    try:
        row["OpenAP mass"], row["OpenAP fuel"] = _openap(out, code) if not code.endswith("_") else (np.nan, np.nan)
    except Exception as e:  # noqa: BLE001 (traffic or the type not available: reported)
        row["OpenAP mass"], row["OpenAP fuel"], row["note"] = np.nan, np.nan, row["note"] + f"; OpenAP: {e}"
    if "mass" in f.truth:
        m = f.df.loc[out.index, f.truth["mass"]].to_numpy(dtype=float)
        row["true mass"], row["true fuel"] = m[0], m[0] - m[-1]
    return row


# ----------------------------------------------------------------------------------------------
# Tables, plot, main.


def _fmt(x: Any, nd: int = 0) -> str:
    if isinstance(x, str):
        return x
    return "n/a" if x is None or not np.isfinite(x) else f"{x:.{nd}f}"


def _md(header: list[str], rows: list[list[Any]]) -> str:
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    return "\n".join(lines + ["| " + " | ".join(str(c) for c in r) + " |" for r in rows])


def error_table(errs: pd.DataFrame, group: str) -> str:
    """Per (group, phase, method, horizon): n, altitude mean/RMSE/p95 [ft], horizontal RMSE/p95 [NM]."""
    rows = []
    for key, g in errs.groupby([group, "phase", "method", "h_min"], sort=True):
        a, d = g["alt_ft"].to_numpy(), g["nm"].to_numpy()
        d = d[np.isfinite(d)]
        rows.append([*key, len(a), _fmt(a.mean()), _fmt(np.sqrt(np.mean(a**2))), _fmt(np.percentile(np.abs(a), 95)),
                     _fmt(np.sqrt(np.mean(d**2)) if len(d) else np.nan, 1), _fmt(np.percentile(d, 95) if len(d) else np.nan, 1)])
    return _md([group, "phase", "method", "horizon [min]", "n", "alt mean [ft]", "alt RMSE [ft]", "alt p95 [ft]",
                "horiz RMSE [NM]", "horiz p95 [NM]"], rows)


def targets(errs: pd.DataFrame) -> str:
    """The climb RMSE 10 min ahead of badatp against the straight line's and the reference's, per flight."""
    rows = []
    for name, g in errs[(errs["phase"] == "climb") & (errs["h_min"] == 10)].groupby("flight"):
        r = {m: float(np.sqrt(np.mean(x["alt_ft"] ** 2))) for m, x in g.groupby("method")}
        b = r.get("badatp", np.nan)
        rows.append([name, _fmt(b), _fmt(100 * b / r.get("straight line", np.nan)), _fmt(100 * b / r.get("badatp ref/APF", np.nan))])
    return _md(["flight", "badatp climb RMSE 10 min [ft]", "% of straight line's (target <= 50)",
                "% of ref/APF's (target <= 75)"], rows)


def plot(db: Any, f: Flight, o: Observed, ctx: dict[str, Any], path: Path) -> None:
    """Observed altitude of a flight and the 20-min predictions from a few of its cuts."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(11, 5.5))
    ax.plot(o.t / 60.0, o.alt_ft, ".", ms=2, color="k", label="observed (ADS-B)")
    styles = {"badatp": ("tab:blue", "-"), "badatp ref/APF": ("tab:orange", "--"), "straight line": ("tab:gray", ":")}
    all_cuts = cuts(o, 60.0)
    picks = [c for c in all_cuts if c[0] == "climb"][::6][:4] + [c for c in all_cuts if c[0] == "descent"][::8][:3]
    for k, (phase, t_cut) in enumerate(picks):
        preds = predictions(db, f, o, phase, t_cut, ctx, 1200.0, [60.0 * h for h in HORIZONS_MIN])
        for name, (color, ls) in styles.items():
            if name in preds:
                p = preds[name]
                ax.plot(p["t"] / 60.0, p["altitude"], ls, color=color, lw=1.4, label=name if k == 0 else None)
        ax.axvline(t_cut / 60.0, color="0.85", lw=0.8)
    ax.set(xlabel=f"minutes since {o.t0:%Y-%m-%d %H:%M} UTC", ylabel="altitude [ft]",
           title=f"{f.name}: observed altitude and 20-min predictions from {len(picks)} cuts ({ctx['model']})")
    ax.set_ylim(-1000.0, 1.15 * float(np.nanmax(o.alt_ft)))  # (the straight line runs far out of it)
    ax.legend(loc="lower center")
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def validate(db: Any, f: Flight, step_s: float) -> dict[str, Any]:
    """All the measurements of one flight."""
    ac = bt.model_of(db, f.df)
    o = observed(ac, f)
    ctx = {"fl": cruise_level(o), "dest": destination(o), "errors": [], "model": ac.stem}
    errs = []
    for phase, t_cut in cuts(o, step_s):
        preds = predictions(db, f, o, phase, t_cut, ctx, 1200.0, [60.0 * h for h in HORIZONS_MIN])
        errs += [(f.name, phase, m, h, a, d) for m, h, a, d in cut_errors(o, preds, t_cut)]
    return {"o": o, "ctx": ctx, "errs": errs, "levels": time_to_levels(db, f, o, ctx), "fuel": fuel_row(db, f, o)}


def report(results: dict[str, dict[str, Any]], skipped: list[str], elapsed: float) -> str:
    errs = pd.DataFrame([e for r in results.values() for e in r["errs"]],
                        columns=["flight", "phase", "method", "h_min", "alt_ft", "nm"])
    flights = [[n, r["ctx"]["model"], _fmt(r["ctx"]["fl"]), len(r["errs"]), r["fuel"]["note"]] for n, r in results.items()]
    levels = [[x["flight"], x["FL"], x["cut_ft"], _fmt(x["observed"], 1)] + [_fmt(x.get(m, np.nan), 1) for m in LEVEL_METHODS]
              for r in results.values() for x in r["levels"]]
    fuel = [[x["flight"]] + [_fmt(x.get(k, np.nan)) for k in ("badatp mass", "OpenAP mass", "true mass", "badatp fuel", "OpenAP fuel", "true fuel")]
            for x in (r["fuel"] for r in results.values())]
    parts = [
        "# badatp.traffic against recorded and synthetic flights", "",
        f"benchmarks/validate_flights.py, {elapsed:.0f} s. Models: EUROCONTROL's demo dataset (DUMMY types: "
        "a B738 flown as J2M___ is not a B738). Skipped: " + ("; ".join(skipped) or "none") + ".", "",
        "## Flights", "", _md(["flight", "model", "cruise level [FL]", "errors measured", "mass"], flights), "",
        "## Targets (climb, 10 min ahead)", "", targets(errs), "",
        "## Prediction errors (predicted - observed)", "", error_table(errs, "flight"), "",
        "## Time to the flight levels from take-off [min] (cut at ~1,500 ft above the first airborne altitude)", "",
        _md(["flight", "FL", "cut [ft]", "observed"] + list(LEVEL_METHODS), levels), "",
        "## Fuel along the track [kg] (OpenAP: its default initial mass, on badatp's cleaned rows)", "",
        _md(["flight", "badatp mass", "OpenAP mass", "true mass", "badatp fuel", "OpenAP fuel", "true fuel"], fuel), ""]
    errors = [e for r in results.values() for e in r["ctx"]["errors"]]
    if errors:
        parts += ["## Predictions that failed", ""] + [f"- {e}" for e in errors[:30]] + [""]
    return "\n".join(parts)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--bada", default=os.environ.get("BADATP_DEMO_DIR"), help="BADA 3 directory (default $BADATP_DEMO_DIR)")
    ap.add_argument("--out", default="validate-out", help="directory of results.md and the plot")
    ap.add_argument("--quick", action="store_true", help="THY9BP and one synthetic flight, a cut every 180 s")
    a = ap.parse_args(argv)
    if not a.bada:
        ap.error("--bada DIR or $BADATP_DEMO_DIR is needed")
    start = time.time()
    db = badatp.Database(a.bada)
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    results, skipped = {}, []
    for f in recorded_flights(a.quick) + synthetic_flights(db, a.quick):
        try:
            results[f.name] = validate(db, f, 180.0 if a.quick else 60.0)
        except ValueError as e:
            skipped.append(f"{f.name} ({e})")
        print(f"{f.name}: {time.time() - start:.0f} s", file=sys.stderr)
    if "THY9BP" in results:
        r = results["THY9BP"]
        plot(db, next(f for f in recorded_flights(True) if f.name == "THY9BP"), r["o"], r["ctx"], out / "altitude_thy9bp.png")
    text = report(results, skipped, time.time() - start)
    (out / "results.md").write_text(text)
    print(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
