"""Synthetic, noisy ADS-B from a badatp prediction, for round-trip tests of badatp.track.

    from badatp.testing.adsb import noisy_adsb
    flight = ac.predict(cruise_fl=350, distance_nm=500)
    df = noisy_adsb(flight.samples, start="2024-06-01T08:00Z", rng=np.random.default_rng(1), mode_s=0.3,
                    dirty=("ground", "repeat", "backward", "hole"))
    trk = badatp.track.observations(df, to_tas=...)

numpy and pandas only. The output is a DataFrame in the columns and units of a traffic Flight:
timestamp (datetime64[ns, UTC]), latitude, longitude [deg], altitude [ft], groundspeed [kt], track
[deg], vertical_rate [ft/min], onground [bool], with mode_s > 0 also IAS, TAS [kt] and Mach (NaN on
the rows without them), and typecode when given. DataFrame.attrs["dirty"] maps each dirty case to the
index labels of its rows (the hole to the (first, last) times [s] of the samples removed).

Noise model (each a common receiver/decoder feature):
- sampling: the samples' curves (linear interpolation of the prediction's points) are read at times
  0, then successive intervals drawn uniformly in gap_s [s] (1-10 s: the irregular spacing of one
  receiver's or an aggregator's positions); timestamps rounded to 1 ms;
- altitude: the pressure altitude rounded to altitude_step_ft (25 ft: the ADS-B Q-bit coding; the
  error is then uniform, sd step/sqrt(12)), plus optional altitude_noise_ft (Gaussian sd, default 0);
- vertical rate: the rate of climb plus Gaussian noise of sd vr_noise_fpm (default 100 ft/min: the
  barometric rate's noise), rounded to vr_step_fpm (64 ft/min: the ADS-B resolution);
- groundspeed and track: the east and north components of the ground velocity each with Gaussian
  noise of sd gs_noise_kt, rounded to 1 kt (the ADS-B velocity message), and groundspeed and track
  computed from them (so the track is noisier at low speed, as in real data);
- position: the prediction's lat_deg/lon_deg when present, else dead reckoning from `origin` with the
  groundspeed and track (track_deg when the samples have none), plus Gaussian noise of
  position_noise_m [m];
- Mode S (EHS, BDS 5,0 and 6,0): on a random fraction mode_s of the rows, IAS = CAS + N(0, 0.5 kt)
  rounded to 1 kt, Mach + N(0, 0.001) rounded to 0.004, TAS + N(0, 0.5 kt) rounded to 2 kt;
- on ground: onground is True where h_m < onground_below_m (the prediction's take-off point).
Dirty rows, on request (`dirty`, any of): "ground" (one airborne row's altitude is the string
"ground", as readsb writes it), "repeat" (a row repeated at the same timestamp), "backward" (a row
5 s earlier than the row before it, with the values of that time), "hole" (the rows of hole_s
seconds, default 20 min, from hole_at_s, default the middle of the flight, removed), "nan" (one
row's altitude NaN), "nat" (one row's timestamp missing).
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from typing import Any

import numpy as np
import pandas as pd

FT = 0.3048
KT = 1852.0 / 3600.0
FPM = FT / 60.0
R_EARTH = 6371e3  #: mean Earth radius [m] (dead reckoning)
DIRTY = ("ground", "repeat", "backward", "hole", "nan", "nat")


def _columns(samples: Any, track_deg: float) -> dict[str, np.ndarray]:
    """The sample columns used, as float arrays (ground_speed defaults to vtas, track_deg to a constant)."""
    def get(k: str) -> np.ndarray | None:
        return np.asarray(samples[k], dtype=float) if k in samples else None

    out = {k: get(k) for k in ("t_s", "h_m", "vtas", "vcas", "mach", "ground_speed", "rocd_mps", "lat_deg", "lon_deg", "track_deg")}
    for k in ("t_s", "h_m", "vtas"):
        if out[k] is None:
            raise ValueError(f"noisy_adsb: the samples have no column '{k}'")
    out["ground_speed"] = out["ground_speed"] if out["ground_speed"] is not None else out["vtas"]
    if out["rocd_mps"] is None:
        out["rocd_mps"] = np.gradient(out["h_m"], out["t_s"])
    if out["track_deg"] is None:
        out["track_deg"] = np.full_like(out["t_s"], track_deg)
    return {k: v for k, v in out.items() if v is not None}


def _dead_reckoning(c: dict[str, np.ndarray], origin: tuple[float, float]) -> tuple[np.ndarray, np.ndarray]:
    """lat, lon [deg] along the samples from origin with ground_speed [m/s] and track_deg."""
    trk = np.radians(c["track_deg"])
    dt = np.diff(c["t_s"], prepend=c["t_s"][0])
    north = np.cumsum(c["ground_speed"] * np.cos(trk) * dt)
    east = c["ground_speed"] * np.sin(trk) * dt
    lat = origin[0] + np.degrees(north / R_EARTH)
    lon = origin[1] + np.degrees(np.cumsum(east / (R_EARTH * np.cos(np.radians(lat)))))
    return lat, lon


def _read(c: dict[str, np.ndarray], t: np.ndarray) -> dict[str, np.ndarray]:
    """The sample curves at times t (linear; the track through its unwrapped angle)."""
    out = {k: np.interp(t, c["t_s"], v) for k, v in c.items() if k not in ("t_s", "track_deg")}
    out["track_deg"] = np.interp(t, c["t_s"], np.unwrap(c["track_deg"], period=360.0)) % 360.0
    return out


def _measure(v: dict[str, np.ndarray], rng: np.random.Generator, o: Mapping[str, Any]) -> dict[str, np.ndarray]:
    """The ADS-B fields of true values v (see the module docstring) with options o."""
    n = len(v["h_m"])
    alt = v["h_m"] / FT + rng.normal(0.0, o["altitude_noise_ft"], n) if o["altitude_noise_ft"] else v["h_m"] / FT
    vr = v["rocd_mps"] / FPM + rng.normal(0.0, o["vr_noise_fpm"], n)
    trk = np.radians(v["track_deg"])
    ve = np.round(v["ground_speed"] / KT * np.sin(trk) + rng.normal(0.0, o["gs_noise_kt"], n))
    vn = np.round(v["ground_speed"] / KT * np.cos(trk) + rng.normal(0.0, o["gs_noise_kt"], n))
    dn, de = (rng.normal(0.0, o["position_noise_m"], n) for _ in range(2))
    lat = v["lat_deg"] + np.degrees(dn / R_EARTH)
    lon = v["lon_deg"] + np.degrees(de / (R_EARTH * np.cos(np.radians(v["lat_deg"]))))
    out = {
        "latitude": lat, "longitude": lon,
        "altitude": np.round(alt / o["altitude_step_ft"]) * o["altitude_step_ft"],
        "groundspeed": np.hypot(ve, vn), "track": np.degrees(np.arctan2(ve, vn)) % 360.0,
        "vertical_rate": np.round(vr / o["vr_step_fpm"]) * o["vr_step_fpm"],
        "onground": v["h_m"] < o["onground_below_m"],
    }
    if o["mode_s"] > 0:
        has = rng.random(n) < o["mode_s"]
        ias = np.round(v.get("vcas", np.full(n, np.nan)) / KT + rng.normal(0.0, 0.5, n))
        mach = np.round((v.get("mach", np.full(n, np.nan)) + rng.normal(0.0, 0.001, n)) / 0.004) * 0.004
        tas = np.round((v["vtas"] / KT + rng.normal(0.0, 0.5, n)) / 2.0) * 2.0
        out.update(IAS=np.where(has, ias, np.nan), Mach=np.where(has, mach, np.nan), TAS=np.where(has, tas, np.nan))
    return out


def _times(t0: float, t1: float, gap_s: tuple[float, float], rng: np.random.Generator) -> np.ndarray:
    """Sample times from t0 to t1 [s]: successive intervals uniform in gap_s [s]."""
    n = int((t1 - t0) / max(gap_s[0], 1e-3)) + 2
    t = t0 + np.concatenate([[0.0], np.cumsum(rng.uniform(gap_s[0], gap_s[1], n))])
    return t[t <= t1]


def _pick(t: np.ndarray, h_m: np.ndarray, kinds: set[str], rng: np.random.Generator) -> dict[str, int]:
    """Distinct airborne rows (above 300 m, not among the first/last 5) for each dirty row case."""
    cases = [k for k in DIRTY if k in kinds and k != "hole"]
    ok = np.flatnonzero(h_m > 300.0)
    ok = ok[(ok > 5) & (ok < len(t) - 5)]
    if len(ok) < len(cases):
        raise ValueError(f"noisy_adsb: too few airborne rows ({len(ok)}) for the dirty cases {cases}")
    return dict(zip(cases, (int(i) for i in rng.choice(ok, len(cases), replace=False))))


def _dirty(df: pd.DataFrame, picks: dict[str, int], n: int) -> pd.DataFrame:
    """Insert the repeated and backward rows (rows n.. of df are the backward ones), apply the others;
    attrs['dirty'] maps each case to its labels."""
    key = np.arange(len(df), dtype=float)
    if "backward" in picks:
        key[n] = picks["backward"] + 0.5
    parts = [df.assign(_key=key)]
    if "repeat" in picks:
        rep = df.iloc[[picks["repeat"]]].assign(_key=picks["repeat"] + 0.25)
        parts.append(rep.assign(vertical_rate=rep["vertical_rate"] + 64.0))
    out = pd.concat(parts).sort_values("_key", kind="stable").reset_index(drop=True)
    label = {float(k): i for i, k in enumerate(out["_key"])}
    dirty: dict[str, Any] = {}
    if "repeat" in picks:
        dirty["repeat"] = [label[picks["repeat"] + 0.25]]
    if "backward" in picks:
        dirty["backward"] = [label[picks["backward"] + 0.5]]
    out["altitude"] = out["altitude"].astype(object)
    for case, col, value in (("ground", "altitude", "ground"), ("nan", "altitude", np.nan), ("nat", "timestamp", pd.NaT)):
        if case in picks:
            i = label[float(picks[case])]
            out.loc[i, col] = value
            dirty[case] = [i]
    if not ("ground" in picks):
        out["altitude"] = out["altitude"].astype(float)
    out = out.drop(columns="_key")
    out.attrs["dirty"] = dirty
    return out


def noisy_adsb(samples: Any, *, start: Any, rng: np.random.Generator, altitude_step_ft: float = 25.0,
               gap_s: tuple[float, float] = (1.0, 10.0), vr_noise_fpm: float = 100.0, vr_step_fpm: float = 64.0,
               gs_noise_kt: float = 0.5, altitude_noise_ft: float = 0.0, position_noise_m: float = 10.0,
               mode_s: float = 0.0, dirty: Iterable[str] = (), hole_at_s: float | None = None, hole_s: float = 1200.0,
               origin: tuple[float, float] = (43.63, 1.37), track_deg: float = 90.0, onground_below_m: float = 1.0,
               typecode: str | None = None) -> pd.DataFrame:
    """A traffic-style ADS-B DataFrame from a badatp prediction's samples (a DataFrame or a dict of arrays
    with t_s [s], h_m [m], vtas [m/s], and where present vcas [m/s], mach, ground_speed [m/s],
    rocd_mps [m/s], lat_deg, lon_deg, track_deg [deg]); noise model and dirty cases: module docstring.

    start: the time of t_s = 0 (anything pd.Timestamp takes; naive is UTC). rng: numpy Generator.
    gap_s [s]: range of the intervals between samples. mode_s: fraction of rows with IAS/Mach/TAS.
    dirty: any of DIRTY. hole_at_s [s] / hole_s [s]: start and length of the "hole".
    """
    kinds = set(dirty)
    if unknown := kinds - set(DIRTY):
        raise ValueError(f"noisy_adsb: unknown dirty cases {sorted(unknown)} (known: {DIRTY})")
    c = _columns(samples, track_deg)
    if "lat_deg" not in c or "lon_deg" not in c:
        c["lat_deg"], c["lon_deg"] = _dead_reckoning(c, origin)
    t = _times(float(c["t_s"][0]), float(c["t_s"][-1]), gap_s, rng)
    hole: tuple[float, float] | None = None
    if "hole" in kinds:
        h0 = 0.5 * (t[0] + t[-1]) - 0.5 * hole_s if hole_at_s is None else hole_at_s
        inside = (t >= h0) & (t < h0 + hole_s)
        hole = (float(t[inside][0]), float(t[inside][-1])) if inside.any() else (h0, h0)
        t = t[~inside]
    picks = _pick(t, np.interp(t, c["t_s"], c["h_m"]), kinds, rng)
    t_all = np.append(t, [t[picks["backward"]] - 5.0] if "backward" in picks else [])
    o = dict(altitude_step_ft=altitude_step_ft, vr_noise_fpm=vr_noise_fpm, vr_step_fpm=vr_step_fpm, gs_noise_kt=gs_noise_kt,
             altitude_noise_ft=altitude_noise_ft, position_noise_m=position_noise_m, mode_s=mode_s, onground_below_m=onground_below_m)
    meas = _measure(_read(c, t_all), rng, o)
    t0 = pd.Timestamp(start)
    t0 = t0.tz_localize("UTC") if t0.tzinfo is None else t0.tz_convert("UTC")
    stamps = (t0 + pd.to_timedelta(np.round(t_all * 1e3), unit="ms")).astype("datetime64[ns, UTC]")
    df = pd.DataFrame({"timestamp": stamps, **meas})
    if typecode is not None:
        df["typecode"] = typecode
    df = _dirty(df, picks, len(t))
    if hole is not None:
        df.attrs["dirty"]["hole"] = hole
    return df
