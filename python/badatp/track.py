"""Observed ADS-B tracks as clean, smoothed observations for badatp's estimation and prediction.

    from badatp.track import observations, climb_windows, descent_windows, speed_segments
    trk = observations(flight, to_tas=my_to_tas, wind=(5.0, -3.0))   # a traffic Flight or a DataFrame
    trk.h_m, trk.rocd_mps, trk.tas_mps, trk.dv_dt, trk.airspeed_source, trk.skipped
    climb_windows(trk)       # [range(i0, i1), ...] of sustained climb
    speed_segments(trk)      # the constant-CAS and constant-Mach parts of the climbs and descents

numpy and pandas only: no dependency on `traffic` (xoolive/traffic), whose column names and units it
reads: timestamp, altitude [ft, barometric: pressure altitude, ADS-B always references 1013.25 hPa],
groundspeed [kt], track [deg], vertical_rate [ft/min] (FlightRadar24's `vertical_speed` too),
optional latitude, longitude [deg], TAS, CAS, IAS [kt], Mach, onground / on_ground,
selected_mcp / selected_fms [ft], typecode. Lower-case tas, cas, ias, mach (readsb) are read too.
Outputs are SI (m, m/s, m/s^2, s) with the unit in each name.

Airspeed. Each row's measurement of the true airspeed comes from the first of TAS, CAS, IAS (taken as
CAS: the position error is neglected), Mach that it has; CAS and Mach need the atmosphere, given as
`to_tas(kind, value, h_m) -> tas_mps` with kind "CAS" (value in m/s) or "Mach" (value: the Mach
number), vectorised over NumPy arrays (badatp's model provides it; without it CAS/IAS/Mach are kept
as observations but not converted). A row with no airspeed within `hold_s` of it (same segment) is
measured by its groundspeed instead: minus the wind (a constant (east, north) vector [m/s] or a
callable (lat, lon, h_m, t) -> (east, north) called per row) when a wind is given ("groundspeed+wind"),
else the groundspeed itself ("groundspeed", and `airspeed_note` says that TAS = groundspeed there).
Airspeed and groundspeed rows are smoothed as separate runs, so that a wind never shows up as an
acceleration. Where a row has no measurement of its own, its TAS is the smoother's (flag
"airspeed_held") and its source is that of the run; a run of groundspeed rows with none left (missing
or gross errors) is smoothed with the airspeed rows of its segment, whose source it takes; a held row
farther than hold_s from every airspeed of its segment (such a run, interpolated between the airspeeds
on both sides over any length of time, or held past an end) is not "mass_usable".
Between two airspeeds of a run the smoother interpolates; before its first or after its last one it can
only extrapolate at the last acceleration it saw (before the first Mode S reply of a take-off that held
a TAS up to 22 m/s off and a rate of 0.04 instead of 0.4 m/s^2). So a row of an airspeed run more than
`extrapolate_s` (10 s) before its first or after its last airspeed (flag "airspeed_extrapolated") is
measured by its groundspeed (less the given wind) less the offset of that groundspeed measurement from
the airspeeds at that end of the run (their median difference over the run's rows within hold_s of
that airspeed): what is held there is the wind along the track, which changes little in a minute, not
the airspeed, which an acceleration changes by tens of m/s (a turn changes that wind, by up to twice its
speed in a reversal: hold_s bounds both). The row keeps the source of its run and is flagged
"airspeed_from_groundspeed". Without a given wind its rate is the groundspeed's, which carries the wind's
change with height: it is not "mass_usable", as no "groundspeed" row is (with a wind it is). Where it has
no such measurement its TAS is held, and it is not mass_usable either: no groundspeed (missing or a
gross error), no offset (the differences disagree, by more than 10 m/s in 5 scaled MADs, or exceed
MAX_OFFSET_MPS: groundspeeds that are mostly gross errors, as FlightRadar24's 50 kt at FL380 on some
stretches), or a result out of AIRSPEED_RANGE or more than MAX_OFFSET_MPS from the airspeed at the end. Gross errors
of the speed fields are left out before: values out of AIRSPEED_RANGE, and those of Hampel's identifier
(_hampel: farther than 5 scaled MADs and 10 m/s from the median of the speeds within ±120 s), unless it
is within 10 m/s of the least-squares line through its 6 nearest kept neighbours and that line fits them
(5 scaled MADs of their residuals within 10 m/s): a trend; at the start of a track the window is
one-sided, and its median is the speed after the take-off's acceleration.

Smoothing, and why. ADS-B altitude is quantised to 25 ft (a uniform error: sd 25/sqrt(12) ft =
2.2 m), its barometric vertical rate comes in 64 ft/min steps with a noise of the order of
100-200 ft/min, the samples of a receiver or aggregator arrive every 1 to 10 s (irregularly), and
coverage has holes. A finite difference of the altitude (7.6 m over 5 s: 300 ft/min of noise per
quantum) or a moving average over a fixed number of samples (its span in time varies with the
sampling) is not usable for a rate of climb at that accuracy. We use a Rauch-Tung-Striebel smoother
(a Kalman filter forward, the RTS recursion backward) on the state [h, dh/dt] with a white-noise
acceleration model (continuous, so that any time step is exact: F = [[1, dt], [0, 1]],
Q = q [[dt^3/3, dt^2/2], [dt^2/2, dt]]), with two measurements: the altitude (sd from the quantum)
and the reported vertical rate (a second, independent measurement of dh/dt, sd `vr_sd_fpm`).
The same model on [V, dV/dt] with the airspeed measurements (sd per source) gives TAS and dV/dt.
This is the optimal linear smoother for that model, it takes irregular steps and missing
measurements as they come, it uses the data on both sides of each point (no lag, unlike a filter),
its spectral densities q are physical (vertical and longitudinal accelerations of transport
aircraft) and give smoothed sd's per row (rocd_sd_mps, dv_dt_sd). It runs per segment: a gap
longer than `gap_s` starts a new segment, and no state crosses it. Gross errors are left out: a
measurement farther from the smoothed curve than `gate` sd's of its noise and than a floor (50 m of
altitude, 5 m/s of vertical rate or of airspeed: a manoeuvre the smoother follows stays within
these) is flagged (the worst of each cluster of neighbours at a time) and the smoother run again without
it (at most 5 times). The residual from the
smoothed curve, which has the data of both sides, tells an isolated glitch from a level-off, which
the innovation of a forward filter cannot. Measured on synthetic climbs and
descents (python/tests/test_track.py): see the tolerances there and the note at `observations`.

Dirty data. Rows are skipped, each with its position, index label, column and reason (Track.skipped):
a missing or unparsable timestamp; an "on ground" flag, an altitude "ground", or a groundspeed below
`min_airborne_gs_kt` (taxiing; so no mass is ever estimated from the ground); a non-numeric or
out-of-range altitude, unless the row carries an airspeed (it then measures only V); no speed at all;
a timestamp not after the last kept row (backward, or repeated not next to its twin); rows next to one
another with the same timestamp are merged first (the first non-missing value of each column, as
FlightRadar24's position and EMS records of one second; the merged rows are listed as skipped);
segments of fewer than `min_segment_rows` rows or with fewer than 2 altitudes; segments with no speed
measurement left in any row (column 'groundspeed': the groundspeeds missing or gross errors, the
airspeeds missing, out of AIRSPEED_RANGE, NaN from to_tas or gross errors). A missing required column (timestamp, altitude,
groundspeed, track, vertical_rate), or no usable row, raises ValueError naming the column and the row
(the most frequent column at fault, and its first row).
"""

from __future__ import annotations

from collections.abc import Callable, Hashable
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ._extras import module as _module

pd = _module("pandas", "badatp.track", "pandas")

FT = 0.3048  #: metres per foot
KT = 1852.0 / 3600.0  #: m/s per knot
FPM = FT / 60.0  #: m/s per ft/min

#: Per-source measurement sd of the true airspeed [m/s]: the resolution of the field (BDS 5,0 TAS
#: 2 kt, BDS 6,0 IAS 1 kt and Mach 0.004, ADS-B velocity 1 kt) and its noise; with a wind, the
#: groundspeed also carries the error of the wind model.
SOURCE_SD_MPS: dict[str, float] = {
    "TAS": 0.8, "CAS": 0.8, "IAS": 0.8, "Mach": 0.8, "groundspeed+wind": 1.5, "groundspeed": 0.5,
}
SOURCES: tuple[str, ...] = tuple(SOURCE_SD_MPS)

_REQUIRED = ("timestamp", "altitude", "groundspeed", "track", "vertical_rate")
_ALIASES: dict[str, tuple[str, ...]] = {
    "timestamp": ("timestamp",), "altitude": ("altitude",), "groundspeed": ("groundspeed",),
    "track": ("track",), "vertical_rate": ("vertical_rate", "vertical_speed"),
    "latitude": ("latitude",), "longitude": ("longitude",), "TAS": ("TAS", "tas"),
    "CAS": ("CAS", "cas"), "IAS": ("IAS", "ias"), "Mach": ("Mach", "mach"),
    "onground": ("onground", "on_ground"), "selected": ("selected_mcp", "selected_fms", "mcp", "fms"),
    "typecode": ("typecode",),
}
_AIRSPEEDS = ("TAS", "CAS", "IAS", "Mach")

ToTas = Callable[[str, np.ndarray, np.ndarray], np.ndarray]


@dataclass(frozen=True)
class Skipped:
    """A row left out: its position in the input (0-based), its index label, the column at fault
    (None for a whole-row reason) and why."""

    position: int
    label: Hashable
    column: str | None
    reason: str


@dataclass
class Track:
    """Aligned arrays of the kept rows (one per row, time order), SI units.

    timestamp: a pandas DatetimeIndex, dtype datetime64[ns, UTC] (numpy has no time zones).
    Always defined (never NaN): t_s [s since the first kept row, strictly increasing], h_m [smoothed
    pressure altitude, m], rocd_mps [smoothed dh/dt, m/s], tas_mps [smoothed true airspeed, m/s],
    dv_dt [smoothed dTAS/dt, m/s^2], their sd's rocd_sd_mps, tas_sd_mps, dv_dt_sd, segment [int].
    NaN where not observed: cas_mps, mach (observed CAS/IAS and Mach), cas_smooth_mps, mach_smooth
    (of the smoothed TAS at the smoothed altitude; need to_tas; NaN where TAS = groundspeed), groundspeed_mps, track_deg, lat, lon,
    h_obs_m, vertical_rate_mps (as reported), selected_h_m, wind_east_mps, wind_north_mps.
    airspeed_source: per row, one of SOURCES. flags: name -> bool array (see observations).
    row / position: the index label / input position of each kept row.
    """

    t_s: np.ndarray
    timestamp: pd.DatetimeIndex
    segment: np.ndarray
    h_m: np.ndarray
    rocd_mps: np.ndarray
    rocd_sd_mps: np.ndarray
    tas_mps: np.ndarray
    tas_sd_mps: np.ndarray
    dv_dt: np.ndarray
    dv_dt_sd: np.ndarray
    airspeed_source: np.ndarray
    cas_mps: np.ndarray
    mach: np.ndarray
    cas_smooth_mps: np.ndarray
    mach_smooth: np.ndarray
    groundspeed_mps: np.ndarray
    track_deg: np.ndarray
    lat: np.ndarray
    lon: np.ndarray
    h_obs_m: np.ndarray
    vertical_rate_mps: np.ndarray
    selected_h_m: np.ndarray
    wind_east_mps: np.ndarray
    wind_north_mps: np.ndarray
    row: np.ndarray
    position: np.ndarray
    flags: dict[str, np.ndarray] = field(default_factory=dict)
    skipped: list[Skipped] = field(default_factory=list)
    airspeed_note: str = ""
    notes: list[str] = field(default_factory=list)
    typecode: str | None = None

    def __len__(self) -> int:
        return len(self.t_s)

    def to_frame(self) -> pd.DataFrame:
        """The per-row arrays and flags as a DataFrame (one row per kept row)."""
        skip = {"flags", "skipped", "airspeed_note", "notes", "typecode"}
        cols = {k: v for k, v in self.__dict__.items() if k not in skip}
        cols.update({f"flag_{k}": v for k, v in self.flags.items()})
        return pd.DataFrame(cols)

    def skipped_frame(self) -> pd.DataFrame:
        """Track.skipped as a DataFrame: position, label, column, reason."""
        return pd.DataFrame([s.__dict__ for s in self.skipped], columns=["position", "label", "column", "reason"])


# ----------------------------------------------------------------------------------------------
# Reading: columns, parsing, merging repeated timestamps, row checks.


def _frame(data: Any) -> pd.DataFrame:
    """The DataFrame of `data` (itself, or its .data, as a traffic Flight)."""
    df = data if isinstance(data, pd.DataFrame) else getattr(data, "data", None)
    if not isinstance(df, pd.DataFrame):
        raise TypeError(f"observations: expected a pandas DataFrame or an object with .data being one, got {type(data).__name__}")
    return df


def _find(df: pd.DataFrame, key: str) -> str | None:
    """The column of `df` for the canonical name `key` (its first alias present), or None."""
    return next((c for c in _ALIASES[key] if c in df.columns), None)


def _timestamps_ns(col: pd.Series) -> np.ndarray:
    """Nanoseconds since the epoch, UTC (naive times are UTC, numbers are epoch seconds); NaT where
    missing or unparsable (as the int64 minimum)."""
    if pd.api.types.is_numeric_dtype(col) and not pd.api.types.is_bool_dtype(col):
        ts = pd.to_datetime(col, unit="s", utc=True, errors="coerce")
    elif isinstance(col.dtype, pd.DatetimeTZDtype) or pd.api.types.is_datetime64_dtype(col):
        ts = pd.to_datetime(col, utc=True)
    else:
        ts = pd.to_datetime(col, utc=True, errors="coerce", format="mixed")
    ns = pd.Series(ts, index=col.index).astype("datetime64[ns, UTC]")
    return ns.to_numpy(dtype="datetime64[ns]").astype(np.int64)


def _truthy(col: pd.Series) -> np.ndarray:
    """An on-ground column as bools (True, 1, "true", "yes"; missing is False)."""

    def one(x: Any) -> bool:
        if isinstance(x, str):
            return x.strip().lower() in ("true", "t", "1", "yes", "y")
        return False if pd.isna(x) else bool(x)

    return np.array([one(x) for x in col], dtype=bool)


def _standard(df: pd.DataFrame) -> tuple[pd.DataFrame, dict[str, str]]:
    """The input in canonical columns (raw values; numbers as float) with `pos`, and the names used."""
    names: dict[str, str] = {}
    for key in _REQUIRED:
        col = _find(df, key)
        if col is None:
            raise ValueError(f"observations: required column '{key}' is missing (columns: {list(df.columns)})")
        names[key] = col
    for key in _ALIASES:
        if key not in names and (col := _find(df, key)) is not None:
            names[key] = col
    out = pd.DataFrame({"pos": np.arange(len(df))})
    out["ts"] = _timestamps_ns(df[names["timestamp"]]) if len(df) else np.zeros(0, np.int64)
    out["alt_raw"] = df[names["altitude"]].to_numpy(dtype=object)
    for key in ("groundspeed", "track", "vertical_rate", "latitude", "longitude", *_AIRSPEEDS, "selected"):
        if key in names:
            out[key] = pd.to_numeric(df[names[key]], errors="coerce").to_numpy(dtype=float)
        else:
            out[key] = np.nan
    out["onground"] = _truthy(df[names["onground"]]) if "onground" in names else False
    return out, names


def _merge_repeats(std: pd.DataFrame, labels: pd.Index, skipped: list[Skipped]) -> pd.DataFrame:
    """Drop rows without a timestamp; merge runs of rows with the same timestamp (first non-missing
    value per column; on ground if any is); `n_merged` counts the rows of each."""
    nat = std["ts"].to_numpy() == np.iinfo(np.int64).min
    for p in std["pos"].to_numpy()[nat]:
        skipped.append(Skipped(int(p), labels[p], "timestamp", "timestamp missing or not a time"))
    std = std[~nat]
    key = (std["ts"] != std["ts"].shift()).cumsum().to_numpy()
    grouped = std.groupby(key, sort=False)
    merged = grouped.first()
    merged["onground"] = grouped["onground"].any().to_numpy()
    merged["pos"] = grouped["pos"].first().to_numpy()
    merged["n_merged"] = grouped.size().to_numpy()
    firsts = dict(zip(merged.index, merged["pos"]))
    for k, p in zip(key, std["pos"].to_numpy()):
        if firsts[k] != p:
            skipped.append(Skipped(int(p), labels[p], "timestamp",
                                   f"repeated timestamp: merged into the row at position {firsts[k]} (label {labels[firsts[k]]!r})"))
    return merged.reset_index(drop=True)


def _row_reason(r: Any, has_air: bool, min_gs_kt: float | None, alt_ft: float) -> tuple[str | None, str] | None:
    """Why a merged row is not usable: (column, reason), or None when it is."""
    raw = r.alt_raw
    if isinstance(raw, str) and raw.strip().lower() == "ground":
        return "altitude", "on ground (altitude 'ground')"
    if r.onground:
        return "onground", "on ground (on-ground flag)"
    gs = r.groundspeed
    if min_gs_kt is not None and np.isfinite(gs) and gs < min_gs_kt:
        return "groundspeed", f"on ground (groundspeed {gs:g} kt < {min_gs_kt:g} kt)"
    if not has_air and not np.isfinite(gs):
        return "groundspeed", "no speed: groundspeed missing and no airspeed"
    if not np.isfinite(alt_ft) and not has_air:
        what = "missing" if raw is None or (not isinstance(raw, str) and pd.isna(raw)) else f"not a number: {raw!r}"
        return "altitude", f"altitude {what}"
    if np.isfinite(alt_ft) and not -2000.0 <= alt_ft <= 65000.0 and not has_air:
        return "altitude", f"altitude out of range: {alt_ft:g} ft"
    return None


def _check_rows(m: pd.DataFrame, labels: pd.Index, min_gs_kt: float | None, convert: bool,
                skipped: list[Skipped]) -> pd.DataFrame:
    """The merged rows that are usable and later than every earlier kept row, with `alt_ft`; an airspeed
    counts if positive, and for CAS/IAS/Mach only if they can be converted (`convert`: a to_tas)."""
    alt = pd.to_numeric(pd.Series(m["alt_raw"], dtype=object), errors="coerce").to_numpy(dtype=float, copy=True)
    alt[~((alt >= -2000.0) & (alt <= 65000.0))] = np.nan
    kinds = list(_AIRSPEEDS) if convert else ["TAS"]
    has_air = (m[kinds].to_numpy(dtype=float) > 0).any(axis=1)
    keep = np.zeros(len(m), dtype=bool)
    last = np.iinfo(np.int64).min
    for i, r in enumerate(m.itertuples(index=False)):
        why = _row_reason(r, bool(has_air[i]), min_gs_kt, float(pd.to_numeric(r.alt_raw, errors="coerce")))
        if why is None and r.ts <= last:
            why = ("timestamp", "repeated timestamp" if r.ts == last else "backward timestamp (earlier than the last kept row)")
        if why is not None:
            skipped.append(Skipped(int(r.pos), labels[r.pos], why[0], why[1]))
            continue
        keep[i] = True
        last = r.ts
    out = m[keep].copy()
    out["alt_ft"] = alt[keep]
    return out.reset_index(drop=True)


def _segments(m: pd.DataFrame, gap_s: float, min_rows: int, labels: pd.Index,
              skipped: list[Skipped], notes: list[str]) -> pd.DataFrame:
    """Segment ids (a gap > gap_s starts one); segments too short or without altitude are skipped."""
    t = (m["ts"].to_numpy() - m["ts"].to_numpy()[0]) / 1e9 if len(m) else np.zeros(0)
    dt = np.diff(t)
    seg = np.concatenate([[0], np.cumsum(dt > gap_s)]).astype(int) if len(m) else np.zeros(0, int)
    for i in np.flatnonzero(dt > gap_s):
        notes.append(f"gap of {dt[i]:.0f} s before position {int(m['pos'].iat[i + 1])}: a new segment")
    keep = np.ones(len(m), dtype=bool)
    for s in np.unique(seg):
        idx = np.flatnonzero(seg == s)
        n_alt = int(np.isfinite(m["alt_ft"].to_numpy()[idx]).sum())
        if len(idx) >= min_rows and n_alt >= 2:
            continue
        why = f"segment of {len(idx)} rows" if len(idx) < min_rows else f"segment with {n_alt} altitude(s)"
        for p in m["pos"].to_numpy()[idx]:
            skipped.append(Skipped(int(p), labels[p], None, f"{why} between gaps > {gap_s:g} s (minimum {min_rows} rows, 2 altitudes)"))
        keep[idx] = False
    out = m[keep].copy()
    out["segment"] = np.unique(seg[keep], return_inverse=True)[1] if keep.any() else np.zeros(0, int)
    return out.reset_index(drop=True)


# ----------------------------------------------------------------------------------------------
# The smoother.


def _forward(t: np.ndarray, zp: np.ndarray, rp: np.ndarray, zr: np.ndarray, rr: float, q: float,
             rate_var0: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Kalman filter on [p, dp/dt] (white acceleration, density q), measurements p (zp, variance rp) and
    dp/dt (zr, variance rr), NaN = none; prior: the first p (its variance, + 1e4 when it is not on the
    first row), the first dp/dt measured or 0 with variance rate_var0. Returns the filtered states
    xf (n,2), covariances Pf (n,3: P00, P01, P11) and predicted covariances Pp (n,3)."""
    n = len(t)
    xf, pf, pp = np.zeros((n, 2)), np.zeros((n, 3)), np.zeros((n, 3))
    fin = np.flatnonzero(np.isfinite(zp))
    fin_r = np.flatnonzero(np.isfinite(zr))
    x0, x1 = float(zp[fin[0]]), float(zr[fin_r[0]]) if len(fin_r) else 0.0
    a, b, c = float(rp[fin[0]]) + (1e4 if fin[0] > 0 else 0.0), 0.0, rate_var0
    for k in range(n):
        if k:
            dt = t[k] - t[k - 1]
            x0 += dt * x1
            a, b, c = a + 2 * dt * b + dt * dt * c + q * dt**3 / 3, b + dt * c + q * dt * dt / 2, c + q * dt
        pp[k] = a, b, c
        for j, (z, r) in enumerate(((zp[k], rp[k]), (zr[k], rr))):
            if not np.isfinite(z):
                continue
            hp = (a, b) if j == 0 else (b, c)  # H P for H = [1, 0] or [0, 1]
            s, y = hp[j] + r, z - (x0 if j == 0 else x1)
            k0, k1 = hp[0] / s, hp[1] / s
            x0, x1 = x0 + k0 * y, x1 + k1 * y
            a, b, c = a - k0 * hp[0], b - k0 * hp[1], c - k1 * hp[1]
        xf[k], pf[k] = (x0, x1), (a, b, c)
    return xf, pf, pp


def _rts_once(t: np.ndarray, zp: np.ndarray, rp: np.ndarray, zr: np.ndarray, rr: float, q: float,
              rate_var0: float) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """RTS smoother of _forward's model: p, dp/dt, sd of p, sd of dp/dt."""
    xf, pf, pp = _forward(t, zp, rp, zr, rr, q, rate_var0)
    xs, ps = xf.copy(), pf.copy()
    for k in range(len(t) - 2, -1, -1):
        dt = t[k + 1] - t[k]
        a, b, c = pf[k]
        fa, fb = a + dt * b, b  # Pf F^T, first row
        fa2, fb2 = b + dt * c, c  # and second row
        pa, pb, pc = pp[k + 1]
        det = pa * pc - pb * pb
        ia, ib, ic = pc / det, -pb / det, pa / det
        g = np.array([[fa * ia + fb * ib, fa * ib + fb * ic], [fa2 * ia + fb2 * ib, fa2 * ib + fb2 * ic]])
        xp = np.array([xf[k, 0] + dt * xf[k, 1], xf[k, 1]])
        xs[k] = xf[k] + g @ (xs[k + 1] - xp)
        d = np.array([[ps[k + 1, 0] - pa, ps[k + 1, 1] - pb], [ps[k + 1, 1] - pb, ps[k + 1, 2] - pc]])
        m = g @ d @ g.T
        ps[k] = a + m[0, 0], b + m[0, 1], c + m[1, 1]
    return xs[:, 0], xs[:, 1], np.sqrt(np.maximum(ps[:, 0], 0.0)), np.sqrt(np.maximum(ps[:, 2], 0.0))


def _peaks(x: np.ndarray) -> np.ndarray:
    """Where x is at least its neighbours (NaN: -inf): a glitch pulls the smoothed curve towards it, so
    its neighbours' residuals grow too; only the worst of each cluster goes at each pass."""
    y = np.where(np.isfinite(x), x, -np.inf)
    prev, nxt = np.concatenate([[-np.inf], y[:-1]]), np.concatenate([y[1:], [-np.inf]])
    return (y >= prev) & (y >= nxt)


def _rts(t: np.ndarray, zp: np.ndarray, rp: np.ndarray, zr: np.ndarray | None, rr: float, q: float, rate_var0: float,
         gate: float, floors: tuple[float, float]) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """The RTS smoother, robust: a measurement whose residual from the smoothed value exceeds both gate
    sd's of its noise and floors (p, dp/dt), and is the worst of its neighbours, is left out and the
    smoother run again (at most 5 times).
    Returns p, dp/dt, their sd's, and the masks of the measurements left out (p, dp/dt)."""
    zp, zr = zp.copy(), np.full(len(t), np.nan) if zr is None else zr.copy()
    out_p, out_r = np.zeros(len(t), bool), np.zeros(len(t), bool)
    res = _rts_once(t, zp, rp, zr, rr, q, rate_var0)
    for _ in range(5):
        ep, er = np.abs(zp - res[0]), np.abs(zr - res[1])
        with np.errstate(invalid="ignore"):
            new_p = (ep > np.maximum(gate * np.sqrt(rp), floors[0])) & _peaks(ep)
            new_r = (er > max(gate * np.sqrt(rr), floors[1])) & _peaks(er)
        if np.count_nonzero(np.isfinite(zp) & ~new_p) < 2 or not (new_p.any() or new_r.any()):
            break
        zp[new_p], zr[new_r] = np.nan, np.nan
        out_p |= new_p
        out_r |= new_r
        res = _rts_once(t, zp, rp, zr, rr, q, rate_var0)
    return (*res, out_p, out_r)


def _smooth_h(t: np.ndarray, seg: np.ndarray, alt_ft: np.ndarray, vr_fpm: np.ndarray, step_ft: float,
              vr_sd_fpm: float, q_h: float, gate: float) -> dict[str, np.ndarray]:
    """Per segment: smoothed h [m], dh/dt [m/s] and their sd's, the gated altitudes and vertical rates."""
    n = len(t)
    out = {k: np.zeros(n) for k in ("h", "rocd", "h_sd", "rocd_sd")}
    out.update(h_out=np.zeros(n, bool), vr_out=np.zeros(n, bool))
    zr = vr_fpm * FPM
    zr[~(np.abs(vr_fpm) <= 10000.0)] = np.nan
    rp = np.full(n, (step_ft * FT) ** 2 / 12.0 + 0.25)  # + (0.5 m)^2: the altimetry's own noise
    for s in np.unique(seg):
        i = np.flatnonzero(seg == s)
        res = _rts(t[i], alt_ft[i] * FT, rp[i], zr[i], (vr_sd_fpm * FPM) ** 2, q_h, 20.0**2, gate, (50.0, 5.0))
        for k, v in zip(("h", "rocd", "h_sd", "rocd_sd", "h_out", "vr_out"), res):
            out[k][i] = v
    return out


def _wind(m: pd.DataFrame, wind: Any, h_m: np.ndarray, labels: pd.Index) -> tuple[np.ndarray, np.ndarray]:
    """The wind (east, north) [m/s] at each row: NaN without wind; a callable is called per row with
    (lat [deg], lon [deg], h_m [m], t [pd.Timestamp, UTC])."""
    n = len(m)
    if wind is None:
        return np.full(n, np.nan), np.full(n, np.nan)
    if not callable(wind):
        w = np.asarray(wind, dtype=float)
        if w.shape != (2,) or not np.all(np.isfinite(w)):
            raise ValueError(f"observations: wind must be (east, north) in m/s or a callable, got {wind!r}")
        return np.full(n, w[0]), np.full(n, w[1])
    we, wn = np.empty(n), np.empty(n)
    ts = pd.to_datetime(m["ts"].to_numpy(), utc=True)
    for i in range(n):
        try:
            e, no = wind(float(m["latitude"].iat[i]), float(m["longitude"].iat[i]), float(h_m[i]), ts[i])
            we[i], wn[i] = float(e), float(no)
        except Exception as exc:  # a user's callable: report the row, whatever it raised
            p = int(m["pos"].iat[i])
            raise ValueError(f"observations: wind(lat, lon, h_m, t) failed at position {p} (label {labels[p]!r}), "
                             f"column 'latitude'/'longitude': {exc}") from exc
    return we, wn


#: The values an airborne transport aircraft's airspeed fields can hold (TAS and CAS/IAS [kt], Mach):
#: outside them a value is a gross error of the field (FlightRadar24's EMS records carry a Mach of
#: 0.100 at FL380 among 0.79s, and a TAS in the IAS field) and is left out.
AIRSPEED_RANGE: dict[str, tuple[float, float]] = {"TAS": (60.0, 650.0), "CAS": (60.0, 450.0), "IAS": (60.0, 450.0),
                                                  "Mach": (0.2, 1.0)}


#: The Hampel identifier of the speeds: a value farther than HAMPEL_K scaled MADs (and HAMPEL_FLOOR_MPS)
#: from the median of the values within ±HAMPEL_HALF_S of it is a gross error, unless within the floor of
#: the straight line through the HAMPEL_TREND_N nearest values of that window the median keeps (_on_trend).
HAMPEL_HALF_S, HAMPEL_K, HAMPEL_FLOOR_MPS, HAMPEL_TREND_N = 120.0, 5.0, 10.0, 6


def _hampel(t: np.ndarray, x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The running median of x (finite values within ±HAMPEL_HALF_S in time; NaN where none) and the mask
    of its gross errors (Hampel's identifier: |x − median| > max(HAMPEL_K · 1.4826 · MAD, the floor), less
    the values on the local trend, _on_trend()). Robust to runs of errors as long as they are under half
    of a window (FlightRadar24's EMS records carry Mach 0.100 and groundspeeds of 50 kt at FL380 among the
    good values)."""
    ok = np.flatnonzero(np.isfinite(x))
    med, bad = np.full(len(x), np.nan), np.zeros(len(x), bool)
    if not len(ok):
        return med, bad
    lo = np.searchsorted(t[ok], t - HAMPEL_HALF_S, "left")
    hi = np.searchsorted(t[ok], t + HAMPEL_HALF_S, "right")
    for i in range(len(x)):
        w = x[ok[lo[i]:hi[i]]]
        if not len(w):
            continue
        med[i] = np.median(w)
        mad = 1.4826 * np.median(np.abs(w - med[i]))
        bad[i] = bool(abs(x[i] - med[i]) > max(HAMPEL_K * mad, HAMPEL_FLOOR_MPS))
    return med, _on_trend(t, x, bad)


def _on_trend(t: np.ndarray, x: np.ndarray, bad: np.ndarray) -> np.ndarray:
    """`bad` less the values within HAMPEL_FLOOR_MPS of the least-squares line through the HAMPEL_TREND_N
    values nearest in time (within ±HAMPEL_HALF_S, at least 3) that are not in `bad`, where that line fits
    them (HAMPEL_K scaled MADs of their residuals within HAMPEL_FLOOR_MPS). Where the window is one-sided
    (the start or end of a track, a coverage hole), its median is that of the values after (before) the
    row, and an acceleration's first values (the take-off's, before its speed levels off) are far from
    it; the line through their kept neighbours extrapolates the trend. A gross error is far from the line
    of good values: the line is fitted to the values the median keeps only, so the errors it found cannot
    pull it, and where errors it missed are among them (a window with as many errors as good values) the
    line does not fit them and keeps nothing."""
    good = np.flatnonzero(np.isfinite(x) & ~bad)
    out = bad.copy()
    for i in np.flatnonzero(bad):
        near = good[np.abs(t[good] - t[i]) <= HAMPEL_HALF_S]
        near = near[np.argsort(np.abs(t[near] - t[i]), kind="stable")[:HAMPEL_TREND_N]]
        if len(near) < 3:
            continue
        dt, y = t[near] - t[i], x[near]
        slope = np.sum((dt - dt.mean()) * (y - y.mean())) / np.sum((dt - dt.mean()) ** 2)
        at_i = y.mean() - slope * dt.mean()  # the line at t[i]
        scatter = HAMPEL_K * 1.4826 * np.median(np.abs(y - (at_i + slope * dt)))
        out[i] = not (scatter <= HAMPEL_FLOOR_MPS and abs(x[i] - at_i) <= HAMPEL_FLOOR_MPS)
    return out


def _air_meas(m: pd.DataFrame, to_tas: ToTas | None, h_m: np.ndarray, t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Each row's true-airspeed measurement [m/s] from TAS, CAS, IAS, Mach (the first present within its
    AIRSPEED_RANGE; CAS, IAS and Mach only with to_tas), the gross errors among them left out (_hampel()),
    and its kind ("" where none)."""
    n = len(m)
    z, kind = np.full(n, np.nan), np.full(n, "", dtype=object)
    for k in _AIRSPEEDS:
        v = m[k].to_numpy(dtype=float)
        lo, hi = AIRSPEED_RANGE[k]
        todo = np.isfinite(v) & ~np.isfinite(z) & (v >= lo) & (v <= hi)
        if not todo.any() or (k != "TAS" and to_tas is None):
            continue
        if k == "TAS":
            tas = v[todo] * KT
        else:
            value = v[todo] if k == "Mach" else v[todo] * KT
            tas = np.asarray(to_tas("Mach" if k == "Mach" else "CAS", value, h_m[todo]), dtype=float)  # type: ignore[misc]
        z[todo], kind[todo] = tas, k
    z[_hampel(t, z)[1]] = np.nan  # gross errors among the airspeeds themselves
    kind[~np.isfinite(z)] = ""
    return z, kind


def _ground_meas(m: pd.DataFrame, we: np.ndarray, wn: np.ndarray, t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Each row's groundspeed-based TAS measurement [m/s] (the air vector = ground vector - wind where a
    wind and the track are known; its gross errors left out, _hampel()) and its kind."""
    gs = m["groundspeed"].to_numpy(dtype=float) * KT
    gs[_hampel(t, gs)[1]] = np.nan
    trk = np.radians(m["track"].to_numpy(dtype=float))
    with_wind = np.isfinite(we) & np.isfinite(trk)
    ve, vn = gs * np.sin(trk) - we, gs * np.cos(trk) - wn
    z = np.where(with_wind, np.hypot(ve, vn), gs)
    kind = np.where(with_wind, "groundspeed+wind", "groundspeed").astype(object)
    return z, kind


def _air_class(t: np.ndarray, seg: np.ndarray, has_air: np.ndarray, hold_s: float) -> tuple[np.ndarray, np.ndarray]:
    """Rows within hold_s of an airspeed measurement of their segment (measured by airspeeds), and the
    index of that nearest measurement (-1 for the others)."""
    air, near = np.zeros(len(t), bool), np.full(len(t), -1)
    for s in np.unique(seg):
        i = np.flatnonzero(seg == s)
        a = i[has_air[i]]
        if not len(a):
            continue
        j = np.clip(np.searchsorted(t[a], t[i]), 1, max(len(a) - 1, 1))
        lo, hi = a[np.maximum(j - 1, 0)], a[np.minimum(j, len(a) - 1)]
        best = np.where(np.abs(t[lo] - t[i]) <= np.abs(t[hi] - t[i]), lo, hi)
        ok = np.abs(t[best] - t[i]) <= hold_s
        air[i], near[i] = ok, np.where(ok, best, -1)
    return air, near


def _speedless(m: pd.DataFrame, z_air: np.ndarray, z_ground: np.ndarray, labels: pd.Index,
               skipped: list[Skipped]) -> np.ndarray:
    """The rows of the segments with no speed measurement left (no airspeed nor groundspeed in any row:
    missing, out of AIRSPEED_RANGE, NaN from to_tas, or gross errors), each listed in `skipped` (column
    'groundspeed') with why its own speeds do not count: nothing can be smoothed there."""
    seg = m["segment"].to_numpy()
    has = np.isfinite(z_air) | np.isfinite(z_ground)
    dead = ~np.isin(seg, np.unique(seg[has]))
    gs = m["groundspeed"].to_numpy(dtype=float)
    air = m[list(_AIRSPEEDS)].notna().to_numpy().any(axis=1)
    for i in np.flatnonzero(dead):
        p, s = int(m["pos"].iat[i]), m["pos"].to_numpy()[seg == seg[i]]
        g = "groundspeed missing" if not np.isfinite(gs[i]) else f"groundspeed {gs[i]:g} kt a gross error (_hampel)"
        a = "its airspeed out of range, a gross error or NaN from to_tas" if air[i] else "no airspeed"
        skipped.append(Skipped(p, labels[p], "groundspeed", f"no speed left in its segment (positions {s[0]} to "
                                                           f"{s[-1]}, {len(s)} rows): {g}, {a}"))
    return dead


def _join_empty_runs(seg: np.ndarray, is_air: np.ndarray, z_ground: np.ndarray) -> np.ndarray:
    """is_air with each run of groundspeed rows that has no measurement left (its groundspeeds missing or
    gross errors: a take-off's acceleration before the first Mode S reply can look like one) joined to the
    airspeed rows of its segment, which has some (_speedless): the smoother holds the TAS there."""
    out = is_air.copy()
    for i in np.split(np.arange(len(seg)), np.flatnonzero((np.diff(seg) != 0) | (np.diff(is_air) != 0)) + 1):
        if len(i) and not is_air[i[0]] and not np.isfinite(z_ground[i]).any():
            out[i] = True
    return out


def _runs(seg: np.ndarray, is_air: np.ndarray) -> list[np.ndarray]:
    """The runs of rows of one class (airspeed / groundspeed) within a segment, as index arrays."""
    return np.split(np.arange(len(seg)), np.flatnonzero((np.diff(seg) != 0) | (np.diff(is_air) != 0)) + 1)


#: The largest difference [m/s] between a groundspeed measurement and the airspeeds at the end of their
#: run taken as real: a wind along the track (the strongest jet streams) or the change of the TAS over
#: hold_s (1.7 m/s^2 for a minute, more than transport aircraft sustain airborne). Beyond, the groundspeed
#: is a gross error (FlightRadar24's 50 kt at FL380, where they outnumber the good values and no median
#: finds them).
MAX_OFFSET_MPS = 100.0


def _offset(z_ground: np.ndarray, z_air: np.ndarray) -> float:
    """The offset of the groundspeed measurements from the airspeeds of the same rows: their median
    difference, where they agree (HAMPEL_K scaled MADs within HAMPEL_FLOOR_MPS) and it is at most
    MAX_OFFSET_MPS; else (or without any row) NaN."""
    d = z_ground - z_air
    if not len(d):
        return float("nan")
    med = float(np.median(d))
    agree = HAMPEL_K * 1.4826 * np.median(np.abs(d - med)) <= HAMPEL_FLOOR_MPS
    return med if agree and abs(med) <= MAX_OFFSET_MPS else float("nan")


def _extrapolated(t: np.ndarray, runs: list[np.ndarray], is_air: np.ndarray, z_air: np.ndarray, z_ground: np.ndarray,
                  extrapolate_s: float, hold_s: float) -> tuple[np.ndarray, np.ndarray]:
    """The rows of the airspeed runs before their first or after their last airspeed measurement by more
    than extrapolate_s, and their measurement: the groundspeed's less its offset (_offset() over the run's
    rows within hold_s of that first (last) airspeed), NaN where there is none, where it is out of
    AIRSPEED_RANGE["TAS"] or more than MAX_OFFSET_MPS from that airspeed."""
    far, z = np.zeros(len(t), bool), np.full(len(t), np.nan)
    lo, hi = (v * KT for v in AIRSPEED_RANGE["TAS"])
    for i in runs:
        if not len(i) or not is_air[i[0]]:
            continue
        m = i[np.isfinite(z_air[i])]
        for end, side in ((m[0], t[i] < t[m[0]] - extrapolate_s), (m[-1], t[i] > t[m[-1]] + extrapolate_s)):
            if side.any():
                both = m[(np.abs(t[m] - t[end]) <= hold_s) & np.isfinite(z_ground[m])]
                v = z_ground[i[side]] - _offset(z_ground[both], z_air[both])
                with np.errstate(invalid="ignore"):
                    ok = (v >= lo) & (v <= hi) & (np.abs(v - z_air[end]) <= MAX_OFFSET_MPS)
                far[i[side]] = True
                z[i[side]] = np.where(ok, v, np.nan)
    return far, z


def _smooth_v(t: np.ndarray, seg: np.ndarray, air: tuple[np.ndarray, np.ndarray], ground: tuple[np.ndarray, np.ndarray],
              holds: tuple[float, float], sd: dict[str, float], q_v: float, gate: float) -> dict[str, np.ndarray]:
    """TAS [m/s], dTAS/dt [m/s^2] and sd's, smoothed per run of one class (airspeed / groundspeed) within a
    segment; the source and the held (no own measurement), extrapolated (_extrapolated: measured by the
    groundspeed less its offset where it has one, `offset`) and gated rows, and the held rows of airspeed
    runs farther than hold_s from any airspeed (`held_far`). holds: (hold_s, extrapolate_s).
    Every segment has a measurement (_speedless); a groundspeed run with none is smoothed with its
    airspeed neighbours (_join_empty_runs)."""
    z_air, k_air = air
    near = _air_class(t, seg, np.isfinite(z_air), np.inf)[1]  # the nearest airspeed of the segment
    near_air = (near >= 0) & (np.abs(t[np.maximum(near, 0)] - t) <= holds[0])
    is_air = _join_empty_runs(seg, near_air, ground[0])
    runs = _runs(seg, is_air)
    far, z_far = _extrapolated(t, runs, is_air, z_air, ground[0], holds[1], holds[0])
    by_ground = ~is_air | np.isfinite(z_far)
    z = np.where(~is_air, ground[0], np.where(by_ground, z_far, z_air))
    src = np.where(is_air, k_air[np.maximum(near, 0)], ground[1]).astype(object)
    r = np.array([sd[k] ** 2 for k in np.where(by_ground, ground[1], src)])
    n = len(t)
    out = {k: np.zeros(n) for k in ("v", "dv", "v_sd", "dv_sd")}
    out.update(v_out=np.zeros(n, bool), held=~np.isfinite(z), source=src, far=far, offset=is_air & by_ground,
               ground_kind=ground[1], held_far=~np.isfinite(z) & is_air & ~near_air)
    for i in runs:
        res = _rts(t[i], z[i], r[i], None, 1.0, q_v, 1.0, gate, (5.0, np.inf))
        for k, v in zip(("v", "dv", "v_sd", "dv_sd", "v_out"), res[:5]):
            out[k][i] = v
    return out


def _invert(to_tas: ToTas, kind: str, tas: np.ndarray, h_m: np.ndarray, hi: np.ndarray) -> np.ndarray:
    """The CAS [m/s] or Mach giving `tas` at h_m through to_tas, by bisection on [0, hi] (to_tas increases
    with its value)."""
    lo, hi = np.zeros_like(tas), hi.astype(float).copy()
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        up = np.asarray(to_tas(kind, mid, h_m), dtype=float) < tas
        lo, hi = np.where(up, mid, lo), np.where(up, hi, mid)
    return 0.5 * (lo + hi)


def _nothing_left(skipped: list[Skipped], n: int) -> ValueError:
    """The error when no usable row remains: the most common column at fault and its first row."""
    if not skipped:
        return ValueError("observations: the data has no row (column 'timestamp' is empty)")
    cols = pd.Series([s.column or "(row)" for s in skipped]).value_counts()
    first = next(s for s in skipped if (s.column or "(row)") == cols.index[0])
    return ValueError(f"observations: no usable row out of {n}: {len(skipped)} skipped, most for column "
                      f"'{first.column}', first at position {first.position} (label {first.label!r}): {first.reason}")


def _airspeed_note(src: np.ndarray, to_tas: ToTas | None, m: pd.DataFrame, offset: np.ndarray) -> str:
    """What the TAS was made of, in a sentence."""
    n = len(src)
    parts = [f"{k} {np.count_nonzero(src == k) / n:.0%}" for k in SOURCES if np.any(src == k)]
    note = "TAS from: " + ", ".join(parts)
    if offset.any():
        note += (f" ({np.count_nonzero(offset) / n:.0%} of the rows the groundspeed less its offset from the "
                 "airspeeds, more than extrapolate_s before or after them)")
    if np.any(src == "groundspeed"):
        note += "; without wind and without airspeed, TAS = groundspeed on the 'groundspeed' rows"
    if to_tas is None and m[["CAS", "IAS", "Mach"]].notna().any().any():
        note += "; CAS/IAS/Mach observed but not converted (no to_tas)"
    return note


def _flags(m: pd.DataFrame, hs: dict[str, np.ndarray], vs: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
    """The per-row flags of a Track (see observations)."""
    seg = m["segment"].to_numpy()
    f = {
        "segment_start": np.concatenate([[True], np.diff(seg) != 0]) if len(seg) else np.zeros(0, bool),
        "merged": m["n_merged"].to_numpy() > 1,
        "no_altitude": ~np.isfinite(m["alt_ft"].to_numpy()),
        "no_vertical_rate": ~np.isfinite(m["vertical_rate"].to_numpy()),
        "h_outlier": hs["h_out"], "vr_outlier": hs["vr_out"], "v_outlier": vs["v_out"],
        "airspeed_held": vs["held"], "airspeed_extrapolated": vs["far"],
        "airspeed_from_groundspeed": np.isin(vs["source"], ["groundspeed", "groundspeed+wind"]) | vs["offset"],
    }
    with_wind = vs["offset"] & (vs["ground_kind"] == "groundspeed+wind")
    f["mass_usable"] = ~(f["h_outlier"] | f["v_outlier"] | (vs["source"] == "groundspeed") | (vs["far"] & ~with_wind)
                        | vs["held_far"])
    return f


def _build(m: pd.DataFrame, t: np.ndarray, hs: dict[str, np.ndarray], vs: dict[str, np.ndarray],
           wind: tuple[np.ndarray, np.ndarray], to_tas: ToTas | None, labels: pd.Index) -> Track:
    """The Track of the kept rows `m` and their smoothed values."""
    h, tas = hs["h"], vs["v"]
    cas_s, mach_s = np.full(len(t), np.nan), np.full(len(t), np.nan)
    if to_tas is not None:
        cas_s = _invert(to_tas, "CAS", tas, h, 1.2 * tas + 10.0)
        mach_s = _invert(to_tas, "Mach", tas, h, tas / 200.0 + 0.01)
        cas_s[vs["source"] == "groundspeed"] = mach_s[vs["source"] == "groundspeed"] = np.nan  # not airspeeds
    cas_obs = np.where(np.isfinite(m["CAS"]), m["CAS"], m["IAS"]) * KT
    pos = m["pos"].to_numpy()
    return Track(
        t_s=t, timestamp=pd.DatetimeIndex(pd.to_datetime(m["ts"].to_numpy(), utc=True)).as_unit("ns"),
        segment=m["segment"].to_numpy(dtype=int), h_m=h, rocd_mps=hs["rocd"], rocd_sd_mps=hs["rocd_sd"],
        tas_mps=tas, tas_sd_mps=vs["v_sd"], dv_dt=vs["dv"], dv_dt_sd=vs["dv_sd"],
        airspeed_source=vs["source"].astype(str), cas_mps=cas_obs, mach=m["Mach"].to_numpy(dtype=float),
        cas_smooth_mps=cas_s, mach_smooth=mach_s, groundspeed_mps=m["groundspeed"].to_numpy() * KT,
        track_deg=m["track"].to_numpy(dtype=float), lat=m["latitude"].to_numpy(dtype=float),
        lon=m["longitude"].to_numpy(dtype=float), h_obs_m=m["alt_ft"].to_numpy() * FT,
        vertical_rate_mps=m["vertical_rate"].to_numpy() * FPM, selected_h_m=m["selected"].to_numpy() * FT,
        wind_east_mps=wind[0], wind_north_mps=wind[1], row=np.asarray(labels[pos], dtype=object), position=pos,
        flags=_flags(m, hs, vs),
    )


def _smoothed(m: pd.DataFrame, labels: pd.Index, skipped: list[Skipped], n_input: int, to_tas: ToTas | None,
              wind: Any, h_args: tuple[float, float, float, float],
              v_args: tuple[tuple[float, float], dict[str, float], float, float]
              ) -> tuple[pd.DataFrame, np.ndarray, dict[str, np.ndarray], tuple[np.ndarray, np.ndarray], dict[str, np.ndarray]]:
    """The kept rows, their times [s], smoothed altitude (_smooth_h), wind and TAS (_smooth_v). A segment
    with no speed measurement left (_speedless) is skipped and the rest smoothed again (the first kept row
    and the gross errors of the speeds can change); ValueError (_nothing_left) when no row remains."""
    while True:
        if not len(m):
            raise _nothing_left(skipped, n_input)
        ts = m["ts"].to_numpy()
        t = (ts - ts[0]) / 1e9
        seg = m["segment"].to_numpy()
        hs = _smooth_h(t, seg, m["alt_ft"].to_numpy(), m["vertical_rate"].to_numpy(), *h_args)
        w = _wind(m, wind, hs["h"], labels)
        air, ground = _air_meas(m, to_tas, hs["h"], t), _ground_meas(m, *w, t)
        dead = _speedless(m, air[0], ground[0], labels, skipped)
        if not dead.any():
            return m, t, hs, w, _smooth_v(t, seg, air, ground, *v_args)
        m = m[~dead].reset_index(drop=True)
        m["segment"] = np.unique(m["segment"].to_numpy(), return_inverse=True)[1]


def observations(data: Any, *, to_tas: ToTas | None = None, wind: Any = None, gap_s: float = 60.0,
                 hold_s: float = 60.0, extrapolate_s: float = 10.0, min_segment_rows: int = 3, min_airborne_gs_kt: float | None = 50.0,
                 altitude_step_ft: float = 25.0, vr_sd_fpm: float = 150.0, q_h: float = 0.02,
                 q_v: float = 0.0005, gate: float = 6.0, source_sd_mps: dict[str, float] | None = None) -> Track:
    """Clean, smoothed observations of a recorded track (see the module docstring for the method).

    data: a DataFrame in traffic's columns and units, or an object whose .data is one (a traffic Flight).
    to_tas(kind, value, h_m) -> tas_mps: kind "CAS" (value [m/s]) or "Mach"; vectorised.
    wind: None, (east, north) [m/s], or a callable (lat [deg], lon [deg], h_m [m], t [pd.Timestamp])
    -> (east, north) [m/s], used where the groundspeed measures the airspeed (and output per row).
    gap_s [s]: a longer gap starts a new segment. hold_s [s]: rows within this of an airspeed
    measurement are measured by airspeeds. extrapolate_s [s]: those before the first or after the last
    airspeed of their run by more are measured by their groundspeed less its offset from the airspeeds
    there, not held (see the module docstring). min_segment_rows: shorter segments are skipped.
    min_airborne_gs_kt [kt]: below, a row is on ground (None: only the flags/"ground" say so).
    altitude_step_ft [ft]: the quantum of the altitudes (25; 100 for Gillham-coded transponders).
    vr_sd_fpm [ft/min]: sd of the reported vertical rate. q_h [m^2/s^3], q_v [m^2/s^3]: densities of
    the white vertical / longitudinal accelerations (0.02: an sd of the change of the vertical rate
    of 0.14 m/s over 1 s, 1.4 m/s (280 ft/min) over 100 s; 0.0005 for the TAS: 0.22 m/s over 100 s). gate: measurement-noise sd's
    (and the floors) beyond which a measurement is left out. source_sd_mps: overrides of SOURCE_SD_MPS.

    Flags (bool per row): segment_start, merged (from rows of one timestamp), no_altitude (kept for its
    airspeed), no_vertical_rate, h_outlier / vr_outlier / v_outlier (gated out), airspeed_held (no
    measurement of its own), airspeed_extrapolated (more than extrapolate_s before the first or after the
    last airspeed of its run), airspeed_from_groundspeed, mass_usable (no outlier, TAS from an airspeed or
    from groundspeed and wind, not extrapolated unless from groundspeed and wind, and not held farther
    than hold_s from every airspeed: on-ground rows are never kept).
    Measured accuracy (python/tests/test_track.py: 25 ft altitudes, vertical rates with noise sd
    100 ft/min in 64 ft/min steps, 1-10 s samples, TAS from Mode S or from the groundspeed): RMS
    errors of rocd 36-40 ft/min over whole climbs and descents (level-offs, accelerations and
    crossovers included), 19-20 ft/min 60 s away from changes; of dTAS/dt 0.016-0.031 m/s^2 and
    0.010-0.011 m/s^2; of h 1.3-1.5 m; of TAS 0.14-0.24 m/s.
    Raises ValueError naming the column (and the row) when a required column is absent or no row is usable.
    """
    df = _frame(data)
    labels = df.index
    sd = {**SOURCE_SD_MPS, **(source_sd_mps or {})}
    skipped: list[Skipped] = []
    notes: list[str] = []
    std, names = _standard(df)
    m = _merge_repeats(std, labels, skipped)
    m = _check_rows(m, labels, min_airborne_gs_kt, to_tas is not None, skipped)
    m = _segments(m, gap_s, min_segment_rows, labels, skipped, notes) if len(m) else m
    m, t, hs, w, vs = _smoothed(m, labels, skipped, len(df), to_tas, wind, (altitude_step_ft, vr_sd_fpm, q_h, gate),
                                ((hold_s, extrapolate_s), sd, q_v, gate))
    trk = _build(m, t, hs, vs, w, to_tas, labels)
    trk.skipped = sorted(skipped, key=lambda s: s.position)
    trk.notes = notes
    trk.airspeed_note = _airspeed_note(vs["source"], to_tas, m, vs["offset"])
    if "typecode" in names:
        tc = df[names["typecode"]].dropna()
        trk.typecode = str(tc.iloc[0]) if len(tc) else None
    return trk


# ----------------------------------------------------------------------------------------------
# Climb and descent windows, constant-speed segments.


@dataclass(frozen=True)
class SpeedSegment:
    """A constant-CAS or constant-Mach part of a climb or descent: kind "CAS" or "Mach", phase "climb" or
    "descent", value (mean CAS [kt] or Mach [-]), rows range(start, stop) of the Track, t0_s, t1_s [s]
    (Track.t_s at its first and last row), h0_m, h1_m [m] (smoothed altitudes there)."""

    kind: str
    phase: str
    value: float
    start: int
    stop: int
    t0_s: float
    t1_s: float
    h0_m: float
    h1_m: float


def _ends_mask(track: Track, margin_ft: float) -> np.ndarray:
    """Rows of each segment before its altitude first moves margin_ft from its first value, and after it
    last is margin_ft from its last value (the initial and final 1,000 ft, by default)."""
    out = np.zeros(len(track), dtype=bool)
    for s in np.unique(track.segment):
        i = np.flatnonzero(track.segment == s)
        h = track.h_m[i]
        far0 = np.flatnonzero(np.abs(h - h[0]) >= margin_ft * FT)
        far1 = np.flatnonzero(np.abs(h - h[-1]) >= margin_ft * FT)
        out[i[: far0[0] if len(far0) else len(i)]] = True
        out[i[(far1[-1] + 1 if len(far1) else 0):]] = True
    return out


def _windows(track: Track, sign: float, min_rate_fpm: float, min_duration_s: float, margin_ft: float) -> list[range]:
    """Runs of rows (one segment, not at its ends) with sign * rocd > min_rate_fpm lasting min_duration_s."""
    ok = (sign * track.rocd_mps > min_rate_fpm * FPM) & ~_ends_mask(track, margin_ft)
    brk = np.flatnonzero((np.diff(ok.astype(int)) != 0) | (np.diff(track.segment) != 0)) + 1
    out = []
    for i in np.split(np.arange(len(track)), brk):
        if len(i) and ok[i[0]] and track.t_s[i[-1]] - track.t_s[i[0]] >= min_duration_s:
            out.append(range(int(i[0]), int(i[-1]) + 1))
    return out


def climb_windows(track: Track, *, min_rocd_fpm: float = 500.0, min_duration_s: float = 60.0,
                  margin_ft: float = 1000.0) -> list[range]:
    """Index ranges of Track rows of sustained climb: smoothed rocd > min_rocd_fpm [ft/min] for at least
    min_duration_s [s], within one segment, leaving out the initial and final margin_ft [ft] of each
    segment (on-ground rows are never in a Track)."""
    return _windows(track, 1.0, min_rocd_fpm, min_duration_s, margin_ft)


def descent_windows(track: Track, *, min_rocd_fpm: float = 500.0, min_duration_s: float = 60.0,
                    margin_ft: float = 1000.0) -> list[range]:
    """Index ranges of sustained descent: smoothed rocd < -min_rocd_fpm [ft/min] (else as climb_windows)."""
    return _windows(track, -1.0, min_rocd_fpm, min_duration_s, margin_ft)


def _local_slope(t: np.ndarray, y: np.ndarray, half_s: float) -> np.ndarray:
    """Least-squares slope dy/dt at each t over the finite y within +-half_s [s] (NaN if < 3 points)."""
    ok = np.isfinite(y)
    tt, yy = t[ok] - t[0] if len(t) else t, y[ok]
    lo, hi = np.searchsorted(tt, t - t[0] - half_s, "left"), np.searchsorted(tt, t - t[0] + half_s, "right")
    sums = [np.concatenate([[0.0], np.cumsum(v)]) for v in (np.ones_like(tt), tt, yy, tt * tt, tt * yy)]
    n, st, sy, stt, sty = (c[hi] - c[lo] for c in sums)
    with np.errstate(invalid="ignore", divide="ignore"):
        slope = (n * sty - st * sy) / (n * stt - st * st)
    return np.where(n >= 3, slope, np.nan)


def _constant_runs(t: np.ndarray, v: np.ndarray, tol: float, min_duration_s: float) -> list[tuple[int, int]]:
    """Greedy (start, stop) runs where the finite v stay within +-tol of their mid-range, lasting
    min_duration_s [s]."""
    out, i, n = [], 0, len(v)
    while i < n:
        if not np.isfinite(v[i]):
            i += 1
            continue
        lo = hi = v[i]
        j = i
        while j + 1 < n and (not np.isfinite(v[j + 1]) or max(hi, v[j + 1]) - min(lo, v[j + 1]) <= 2 * tol):
            j += 1
            if np.isfinite(v[j]):
                lo, hi = min(lo, v[j]), max(hi, v[j])
        if t[j] - t[i] >= min_duration_s:
            out.append((i, j + 1))
            i = j + 1
        else:
            i += 1
    return out


def _window_segments(track: Track, phase: str, w: range, cas_mps: np.ndarray, mach: np.ndarray,
                     tols: tuple[float, float], min_duration_s: float, slope_half_s: float) -> list[SpeedSegment]:
    """The constant-speed segments of one window: rows labelled CAS or Mach by their relative local
    slopes, then greedy constant runs within each run of one label."""
    i = np.arange(w.start, w.stop)
    t, c, m = track.t_s[i], cas_mps[i] / KT, mach[i]
    rc = np.abs(_local_slope(t, c, slope_half_s)) / tols[0]
    rm = np.abs(_local_slope(t, m, slope_half_s)) / tols[1]
    is_cas = np.where(np.isfinite(rc), rc, np.inf) <= np.where(np.isfinite(rm), rm, np.inf)
    out = []
    for run in np.split(np.arange(len(i)), np.flatnonzero(np.diff(is_cas.astype(int)) != 0) + 1):
        kind, v, tol = ("CAS", c[run], tols[0]) if is_cas[run[0]] else ("Mach", m[run], tols[1])
        for a, b in _constant_runs(t[run], v, tol, min_duration_s):
            j0, j1 = int(i[run[a]]), int(i[run[b - 1]])
            out.append(SpeedSegment(kind, phase, float(np.nanmean(v[a:b])), j0, j1 + 1, float(track.t_s[j0]),
                                    float(track.t_s[j1]), float(track.h_m[j0]), float(track.h_m[j1])))
    return out


def speed_segments(track: Track, *, cas_tol_kt: float = 3.0, mach_tol: float = 0.005, min_duration_s: float = 90.0,
                   slope_half_s: float = 30.0, **window_args: float) -> list[SpeedSegment]:
    """The constant-CAS and constant-Mach segments of the climb and descent windows (window_args go to
    climb_windows / descent_windows): CAS within +-cas_tol_kt [kt] below the crossover, Mach within
    +-mach_tol above it, each for at least min_duration_s [s]. CAS and Mach are those of the smoothed TAS
    (Track.cas_smooth_mps, mach_smooth: observations given to_tas; not where TAS = groundspeed), else
    the observed ones (Mode S IAS/CAS and Mach). Each row
    of a window belongs to the speed that changes least there (its local slope over +-slope_half_s [s]
    relative to its tolerance): the crossover is where that switches. Segments in time order."""
    cas = np.where(np.isfinite(track.cas_smooth_mps), track.cas_smooth_mps, track.cas_mps)
    mach = np.where(np.isfinite(track.mach_smooth), track.mach_smooth, track.mach)
    phases = [("climb", w) for w in climb_windows(track, **window_args)]
    phases += [("descent", w) for w in descent_windows(track, **window_args)]
    out = []
    for phase, w in phases:
        out += _window_segments(track, phase, w, cas, mach, (cas_tol_kt, mach_tol), min_duration_s, slope_half_s)
    return sorted(out, key=lambda s: s.start)
