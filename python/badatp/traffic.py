"""badatp as the performance methods of the traffic library (xoolive/traffic >= 2.13), and the same on
plain pandas DataFrames.

    import badatp, badatp.traffic as bt
    db = badatp.Database(path)                      # or None: the package's A306
    f2 = flight.fuelflow(bt.FuelFlow(db, typecode=None, initial_mass=None))
    f3 = flight.predict(bt.Predict(db, forward="10 min", typecode=None, mass="estimate",
                                   speeds="estimate", cruise_fl=None, destination=None, flight_plan=None))

FuelFlow is traffic's EstimatorBase (``estimate(flight) -> Flight``), Predict its PredictBase
(``predict(flight) -> Flight``); both take a traffic Flight or a DataFrame with traffic's columns
(timestamp, altitude [ft], groundspeed [kt], track [deg], vertical_rate [ft/min], optional latitude,
longitude, TAS/CAS/IAS [kt], Mach, selected_mcp/selected_fms [ft], typecode) and give back the same
kind. The track is cleaned and smoothed by badatp.track (its rows on ground, without a time, repeated
or running backwards are left out: the results have the kept rows only, and the ones left out are
in ``.attrs["badatp_skipped"]`` of the result's DataFrame, badatp.track.Skipped records). The physics is badatp's C++ core: the mass
from a climb's energy rate (Aircraft.estimate_mass), the fuel along the track
(Aircraft.fuel_along_track), the prediction from the last observed state (Aircraft.predict_from_state).

Only numpy and pandas are needed; traffic (``pip install badatp[traffic]``: traffic 2.13 pins
pandas < 3) only to hand back traffic Flights.
"""

from __future__ import annotations

import warnings
from typing import Any

import numpy as np

from . import Database, geodesic_direct
from ._extras import module as _module

pd = _module("pandas", "badatp.traffic", "traffic")
from .track import FT, FPM, KT, Track, climb_windows, observations, speed_segments

__all__ = ["FuelFlow", "Predict", "model_of", "estimated_mass", "observed_speeds", "observed_tailwind"]


# ----------------------------------------------------------------------------------------------
# The aircraft, the track, the mass and the speeds.


def _frame(flight: Any) -> pd.DataFrame:
    df = flight if isinstance(flight, pd.DataFrame) else getattr(flight, "data", None)
    if not isinstance(df, pd.DataFrame):
        raise TypeError(f"badatp.traffic: expected a traffic Flight or a pandas DataFrame, got {type(flight).__name__}")
    return df


def _typecode(flight: Any, df: pd.DataFrame, given: str | None) -> str:
    """The given typecode, else the flight's typecode column, else (a traffic Flight without one) its
    typecode property: traffic 2.13's reads its aircraft database, downloaded on first use, so only
    when the data have no type (and any error of it is a missing type)."""
    if given:
        return given
    code = None
    if "typecode" in df.columns:
        known = df["typecode"].dropna()
        code = str(known.iloc[0]) if len(known) else None
    if not code and not isinstance(flight, pd.DataFrame):
        try:
            code = getattr(flight, "typecode", None)
        except Exception:  # traffic's aircraft database not reachable
            code = None
    if not code:
        raise ValueError("badatp.traffic: no aircraft type: give typecode=..., or a flight with a typecode column")
    return str(code)


def model_of(db: Database | None, flight: Any, typecode: str | None = None):
    """The badatp.Aircraft of a flight: typecode (else the flight's typecode, else its typecode column)
    resolved through the database's synonym files (A320, B738 -> J2M___ in EUROCONTROL's demo set).
    ValueError for an unknown type (with the database's closest codes)."""
    db = db if db is not None else Database()
    code = _typecode(flight, _frame(flight), typecode)
    try:
        return db.load(code)
    except Exception as e:  # badatp.LoadError: say which type and where its closest codes are
        raise ValueError(f"badatp.traffic: unknown aircraft type {code!r}: {e}") from None


def _to_tas(ac: Any, isa_dev_K: float):
    from . import cas_to_tas, mach_to_tas

    def to_tas(kind: str, value: np.ndarray, h_m: np.ndarray) -> np.ndarray:
        f = cas_to_tas if kind == "CAS" else mach_to_tas
        return np.asarray(f(value, h_m, isa_dev_K))

    return to_tas


def _track(ac: Any, flight: Any, wind: Any, isa_dev_K: float, gap_s: float) -> Track:
    trk = observations(_frame(flight), to_tas=_to_tas(ac, isa_dev_K), wind=wind, gap_s=gap_s)
    if len(trk) < 10:
        raise ValueError(f"badatp.traffic: too few usable points ({len(trk)}; at least 10 after cleaning)")
    if np.all(trk.airspeed_source == "groundspeed") and wind is None:
        warnings.warn("badatp.traffic: no airspeed in the flight and no wind: TAS = groundspeed", stacklevel=3)
    return trk


def _dv(trk: Track, w: range | np.ndarray) -> dict[str, np.ndarray]:
    """The rows w (a range, or row indices) as the arguments of estimate_mass / fuel_along_track."""
    rows = slice(w.start, w.stop) if isinstance(w, range) else w
    return {"t_s": trk.t_s[rows], "h_m": trk.h_m[rows], "vtas_mps": trk.tas_mps[rows], "rocd_mps": trk.rocd_mps[rows],
            "dv_dt_mps2": trk.dv_dt[rows]}


#: The level band of the ground-stop test [m/s]: Aircraft.fuel_along_track's (level_vs_mps, 300 ft/min).
_LEVEL_MPS = 300.0 * FPM
#: A ground stop's shortest time on the ground [s] (taxi in, taxi out) and the rate [m/s] (3,000 ft/min,
#: more than transport aircraft sustain near the ground) at which it came down to it and went up again.
_GROUND_MIN_S, _GROUND_RATE_MPS = 300.0, 3000.0 * FPM


def _ground_stops(ac: Any, trk: Track) -> np.ndarray:
    """The rows that start a segment after a ground stop (the criterion: FuelFlow's docstring): the gap
    before them is one of trk.flags["segment_start"]; the row before it coming down (not climbing, and
    descending or slower than the model's minimum clean speed C_Vmin V_stall,CR), the row after it going
    up (not descending, and climbing or that slow), and the gap at least _GROUND_MIN_S plus the time to
    come down from the one's pressure altitude to sea level and go up to the other's at _GROUND_RATE_MPS."""
    starts = np.flatnonzero(trk.flags["segment_start"])
    b = starts[starts > 0]
    a = b - 1
    v_clean = ac.globals.c_vmin * ac.opf.aero["CR"].vstall_kt * KT  # (CAS; compared with TAS >= CAS)
    slow = trk.tas_mps < v_clean
    down = (trk.rocd_mps[a] <= _LEVEL_MPS) & ((trk.rocd_mps[a] < -_LEVEL_MPS) | slow[a])
    up = (trk.rocd_mps[b] >= -_LEVEL_MPS) & ((trk.rocd_mps[b] > _LEVEL_MPS) | slow[b])
    h = np.maximum(trk.h_m[a], 0.0) + np.maximum(trk.h_m[b], 0.0)
    long = trk.t_s[b] - trk.t_s[a] >= _GROUND_MIN_S + h / _GROUND_RATE_MPS
    return b[down & up & long]


def _fuel(ac: Any, trk: Track, rows: range, initial_mass_kg: float, isa_dev_K: float) -> dict[str, np.ndarray]:
    """Aircraft.fuel_along_track over the rows, no fuel burnt across a ground stop (_ground_stops()): each
    airborne part on its own, from the mass the part before it left; fuel_kg the total burnt since the
    first row (flat across a stop)."""
    cuts = [int(i) for i in _ground_stops(ac, trk) if rows.start < i < rows.stop]
    bounds = [rows.start, *cuts, rows.stop]
    parts, m, burnt = [], float(initial_mass_kg), 0.0
    for a, b in zip(bounds[:-1], bounds[1:]):
        f = ac.fuel_along_track(**_dv(trk, range(a, b)), initial_mass_kg=m, isa_dev_K=isa_dev_K)
        f["fuel_kg"] = f["fuel_kg"] + burnt
        m, burnt = float(f["mass_kg"][-1]), float(f["fuel_kg"][-1])
        parts.append(f)
    return {k: np.concatenate([f[k] for f in parts]) for k in parts[0]}


def _fuel_at(ac: Any, trk: Track, mass_kg: np.ndarray, isa_dev_K: float) -> dict[str, np.ndarray]:
    """Aircraft.fuel_along_track at each row at its own mass (a column's, not updated): the core takes one
    initial mass and burns from it, so one point at a time (its values at that mass); fuel_kg the
    trapezoid of these flows since the first row, none across a ground stop (_ground_stops())."""
    cols = (trk.t_s, trk.h_m, trk.tas_mps, trk.rocd_mps, trk.dv_dt)
    rows = [ac.fuel_along_track(*(c[i:i + 1] for c in cols), initial_mass_kg=float(m), isa_dev_K=isa_dev_K)
            for i, m in enumerate(mass_kg)]
    out = {k: np.concatenate([r[k] for r in rows]) for k in rows[0]}
    f = out["fuel_flow_kgps"]
    step = 0.5 * np.diff(trk.t_s) * (f[1:] + f[:-1])
    step[_ground_stops(ac, trk) - 1] = 0.0
    out["fuel_kg"] = np.concatenate([[0.0], np.cumsum(step)])
    return out


def _usable(trk: Track) -> np.ndarray:
    """The rows a mass may be fitted on (badatp.track's mass_usable; all without that flag)."""
    return trk.flags.get("mass_usable", np.ones(len(trk), bool))


def _fit_window(trk: Track) -> range | None:
    """The climb window estimated_mass fits the mass on: the first with at least 20 mass_usable rows."""
    usable = _usable(trk)
    return next((w for w in climb_windows(trk) if usable[w].sum() >= 20), None)


def _mass_row(w: range | None) -> int:
    """The row the mass of estimated_mass is known at: the middle of its fit window w (None: row 0, the
    reference mass or a given one)."""
    return 0 if w is None else (w.start + w.stop) // 2


def estimated_mass(ac: Any, trk: Track, *, isa_dev_K: float = 0.0, at: int | None = None,
                   reduced_power: bool = True) -> tuple[float, str]:
    """The mass [kg] of a track at its row `at` (None: the first) and how it was found: the energy-rate
    fit of the mass_usable rows of its first climb window with at least 20 of them (Aircraft.estimate_mass;
    not fitted: a gated altitude or speed, TAS = groundspeed, a TAS extrapolated without a wind; reduced_power:
    the climb thrust with BADA's reduced climb power of 3.8) carried to `at` by the fuel burnt (none across a
    ground stop: see FuelFlow), or the reference mass m_ref with a warning when the track has no climb window."""
    w = _fit_window(trk)
    if w is None:
        warnings.warn("badatp.traffic: no climb window in the flight: the reference mass m_ref", stacklevel=3)
        return ac.opf.m_ref_t * 1000.0, "reference (no climb)"
    fit = np.arange(w.start, w.stop)[_usable(trk)[w]]
    e = ac.estimate_mass(**_dv(trk, fit), phase="climb", isa_dev_K=isa_dev_K, reduced_power=reduced_power)
    note = "estimated from the climb" + (" (on a bound of the model's range)" if e["bound"] else "")
    mid = _mass_row(w)
    at = 0 if at is None else at
    a, b = (at, mid) if at <= mid else (mid, at)
    part = range(a, b + 1)
    burnt = _fuel(ac, trk, part, e["mass_kg"], isa_dev_K)["fuel_kg"][-1]
    return float(e["mass_kg"] + burnt if at <= mid else e["mass_kg"] - burnt), note


def observed_speeds(trk: Track) -> dict[str, dict[str, float]]:
    """The speed intent of a track: the CAS of its climb's constant-CAS segment above FL100 (V2) and the
    Mach of its constant-Mach segment (M), and the same for its descent; for the speed overrides of
    Aircraft.predict_from_state (the APF's V2/M replaced where observed)."""
    out: dict[str, dict[str, float]] = {}
    for s in speed_segments(trk):
        if s.kind == "CAS" and s.h0_m < 10000 * FT and s.h1_m < 10000 * FT:
            continue  # below FL100: the 250 kt limit, not the schedule's V2
        key = "v2_kt" if s.kind == "CAS" else "mach"
        out.setdefault(s.phase, {})[key] = float(s.value)
    return out


def _initial_mass(ac: Any, trk: Track, df: pd.DataFrame, initial: Any, isa_dev_K: float,
                  reduced_power: bool) -> tuple[float | np.ndarray, str]:
    if initial is None:
        return estimated_mass(ac, trk, isa_dev_K=isa_dev_K, reduced_power=reduced_power)
    if isinstance(initial, str):
        if initial not in df.columns:
            raise ValueError(f"badatp.traffic: initial_mass={initial!r}: no such column")
        m = pd.to_numeric(df[initial], errors="coerce").to_numpy(dtype=float)[trk.position]
        if bad := np.flatnonzero(~(m > 0) | ~np.isfinite(m)).tolist():
            p = int(trk.position[bad[0]])
            raise ValueError(f"badatp.traffic: initial_mass={initial!r}: column {initial!r} has no positive mass at "
                             f"{len(bad)} kept row(s), first at position {p} (label {df.index[p]!r}): {df[initial].iat[p]}")
        return m, f"column {initial}"
    m = float(initial)
    if not np.isfinite(m) or m <= 0:
        raise ValueError(f"badatp.traffic: initial_mass must be positive, got {initial!r}")
    return (m * ac.opf.m_max_t * 1000.0 if m <= 1.0 else m), "given"


def _as_input(flight: Any, df: pd.DataFrame) -> Any:
    """The result in the kind of the input: a traffic Flight for a Flight, else the DataFrame."""
    if isinstance(flight, pd.DataFrame):
        return df
    return type(flight)(df)


# ----------------------------------------------------------------------------------------------
# Fuel flow along the observed track.


class FuelFlow:
    """Mass and fuel flow along a flight with BADA 3 (traffic's EstimatorBase).

    The columns of OpenAP's FuelflowEstimation, same names and units: mass [kg], fuelflow [kg/s], fuel
    [kg burnt since the first kept row]; and badatp's: thrust, drag [N], bada_tas [kt] (the smoothed TAS),
    bada_airspeed (its source), bada_phase (climb/level/descent), bada_config (TO IC CR AP LD), bada_flags
    (bit 0: mass outside the model's range, 1: thrust above max climb, 2: idle flow), bada_mass_note.

    initial_mass: as OpenAP's: a mass [kg] (> 1), a fraction of the model's maximum mass (<= 1), a column
    name (its mass [kg] at each row, not updated: each row's fuel flow, thrust, drag, configuration and
    flags are at that row's mass, and fuel is the trapezoid of those flows; ValueError naming the row
    when a kept row has no positive mass there), or None: estimated from the flight's first climb (the
    energy rate, Aircraft.estimate_mass), else the reference mass (with a warning).
    typecode: None: the flight's. wind: (east, north) [m/s] or a callable (lat, lon, h_m, t), for the
    groundspeed where no airspeed is observed. isa_dev_K [K]. gap_s [s]: a longer gap starts a segment.
    reduced_power: the climb thrust of the mass estimate with BADA's reduced climb power (3.8), as
    Aircraft.predict flies by default; False: the maximum climb thrust.

    Ground stops. The rows on the ground are left out (badatp.track), so a flight with a stop (a landing,
    time on the ground, a take-off) has a gap there; no fuel is burnt across it: each airborne part is
    integrated on its own from the mass the part before it left (carried over: a refuelling or a change
    of payload is not known; bada_mass_note says so on the rows on the far side of the stop from the
    mass: from the climb window it is estimated on, carried backwards when that is after the stop, or
    the first row's given or reference mass; not when the masses are a column's), and fuel, the total burnt since the first kept row, is flat across the stop. A gap is a
    ground stop when all of these hold:
    - it starts a segment (longer than gap_s);
    - the aircraft was coming down before it: its last row not climbing (smoothed rate of climb at most
      +300 ft/min, the level band of Aircraft.fuel_along_track), and either descending (below
      -300 ft/min) or slower (TAS) than the model's minimum clean speed C_Vmin V_stall,CR (the GPF's 1.3
      times the OPF's clean stall speed, a CAS at the reference mass: flown only with flaps out, on the
      runway, in the initial climb or in the approach);
    - it was going up after it: its first row not descending, and either climbing or that slow;
    - it lasts at least 5 min (taxi in and out) plus the time to come down from the last row's pressure
      altitude to sea level and to go up to the first row's at 3,000 ft/min (more than transport
      aircraft sustain near the ground): so no altitude limit, the coverage of a field may end and
      begin high (readsb's N899DN in traffic's samples: 8.4 h between a descent at 9,100 ft and a climb
      at 11,300 ft), but the higher the rows, the longer the gap.
    Any other gap (a coverage hole in cruise, in a climb or in a descent: level and fast, climbing
    before, or descending after) is flown through: its fuel is the trapezoid of the flows at its ends.
    An aircraft that descends into a coverage hole and climbs out of it (a go-around, a diversion from a
    hold) after more than that time is taken as having landed.
    """

    def __init__(self, db: Database | None = None, typecode: str | None = None, initial_mass: Any = None, *,
                 wind: Any = None, isa_dev_K: float = 0.0, gap_s: float = 60.0, reduced_power: bool = True):
        self.db, self.typecode, self.initial_mass = db, typecode, initial_mass
        self.wind, self.isa_dev_K, self.gap_s, self.reduced_power = wind, isa_dev_K, gap_s, reduced_power

    @staticmethod
    def _notes(ac: Any, trk: Track, note: str, known_at: int | None) -> np.ndarray:
        """bada_mass_note per row: the note, and on the rows on the far side of a ground stop from the row
        the mass is known at (known_at: the middle of the fit window, _mass_row(); carried backwards over
        the stop when that window is after it; None: a column's mass, carried over nothing) that it was."""
        out = np.full(len(trk), note, dtype=object)
        stops = _ground_stops(ac, trk)
        if known_at is not None and len(stops):
            leg = np.searchsorted(stops, np.arange(len(trk)), side="right")  # the stops before each row
            out[leg != leg[known_at]] = note + "; carried over a ground stop (a refuelling is not known)"
        return out

    def estimate(self, flight: Any) -> Any:
        ac = model_of(self.db, flight, self.typecode)
        df = _frame(flight)
        trk = _track(ac, flight, self.wind, self.isa_dev_K, self.gap_s)
        m0, note = _initial_mass(ac, trk, df, self.initial_mass, self.isa_dev_K, self.reduced_power)
        known_at = _mass_row(_fit_window(trk) if self.initial_mass is None else None)
        if np.ndim(m0):  # the mass of a column at every row: the fuel flow at it, the mass not updated
            f, known_at = _fuel_at(ac, trk, np.asarray(m0), self.isa_dev_K), None
        else:
            f = _fuel(ac, trk, range(0, len(trk)), float(m0), self.isa_dev_K)
        out = df.iloc[trk.position].copy()
        out = out.assign(mass=f["mass_kg"], fuelflow=f["fuel_flow_kgps"], fuel=f["fuel_kg"], thrust=f["thrust_N"],
                         drag=f["drag_N"], bada_tas=trk.tas_mps / KT, bada_airspeed=trk.airspeed_source,
                         bada_phase=np.array(["climb", "level", "descent"])[f["phase"]],
                         bada_config=np.array(["TO", "IC", "CR", "AP", "LD"])[f["config"]],
                         bada_flags=f["flags"], bada_mass_note=self._notes(ac, trk, note, known_at))
        out.attrs["badatp_skipped"] = tuple(trk.skipped)  # (Skipped records: comparable, as attrs must be)
        return _as_input(flight, out)


# ----------------------------------------------------------------------------------------------
# Prediction ahead of the last observed point.


def _last(values: np.ndarray) -> float:
    ok = np.flatnonzero(np.isfinite(values))
    return float(values[ok[-1]]) if len(ok) else float("nan")


_MEASURED = ("TAS", "CAS", "IAS", "Mach", "groundspeed+wind")


def _own_airspeed(trk: Track) -> np.ndarray:
    """The rows whose TAS is a measurement of their own (an airspeed, or a groundspeed less a given
    wind), not the smoother's between or past them, nor a groundspeed less the offset observed at the
    airspeeds (flag airspeed_extrapolated: badatp.track)."""
    none = np.zeros(len(trk), bool)
    held, far = trk.flags.get("airspeed_held", none), trk.flags.get("airspeed_extrapolated", none)
    return np.isin(trk.airspeed_source, _MEASURED) & ~held & ~far


def _last_tas(trk: Track, tailwind: float, after_s: float = 10.0) -> float:
    """The TAS [m/s] of the last row: the smoothed one, unless the last airspeed measurement of the last
    segment is more than after_s [s] older and groundspeeds came since: the smoother's TAS is then its
    extrapolation at the last acceleration (it has nothing after it), and the last groundspeeds less
    the observed tailwind are the measurement (the wind held since the last airspeed)."""
    i = len(trk) - 1
    seg = trk.segment == trk.segment[i]
    own = np.flatnonzero(_own_airspeed(trk) & seg)
    if not len(own) or trk.t_s[i] - trk.t_s[own[-1]] <= after_s:
        return float(trk.tas_mps[i])
    gs = trk.groundspeed_mps[seg & (trk.t_s >= trk.t_s[i] - after_s)]
    gs = gs[np.isfinite(gs)]
    return float(np.median(gs) - tailwind) if len(gs) else float(trk.tas_mps[i])


def _state(trk: Track, tailwind: float = 0.0) -> dict[str, float]:
    """The last kept row as the observed state of Aircraft.predict_from_state (smoothed values; the TAS
    as _last_tas)."""
    i = len(trk) - 1
    return {"h_m": float(trk.h_m[i]), "vtas_mps": _last_tas(trk, tailwind), "rocd_mps": float(trk.rocd_mps[i]),
            "lat_deg": float(trk.lat[i]), "lon_deg": float(trk.lon[i]), "track_deg": _last(trk.track_deg)}


def _cleared_fl(trk: Track, cruise_fl: float | None) -> float | None:
    """The cleared level: the argument's, else the last selected altitude of the flight, else (level
    within 300 ft/min) the altitude held; None (climbing or descending): the model's ceiling or the
    destination decide."""
    if cruise_fl is not None:
        return float(cruise_fl)
    sel = _last(trk.selected_h_m)
    if np.isfinite(sel) and sel > 0:
        return round(sel / FT / 100.0)
    if abs(trk.rocd_mps[-1]) <= 300.0 * FPM:
        return round(trk.h_m[-1] / FT / 100.0)
    return None


def _plan(state: dict[str, float], destination: Any, flight_plan: Any, fl: float | None, ac: Any) -> Any:
    """The flight plan the prediction flies: the given one, or one to the destination; None (neither):
    the open-ended prediction, the cleared level held after the top of climb."""
    if flight_plan is not None:
        return flight_plan
    if destination is None or not (np.isfinite(state["lat_deg"]) and np.isfinite(state["lon_deg"])):
        return None
    level = fl if fl else (ac.opf.h_mo_ft / 100.0 if state["rocd_mps"] > 0 else round(state["h_m"] / FT / 100.0))
    here = {"name": "HERE", "lat": state["lat_deg"], "lon": state["lon_deg"], "elevation_ft": 0.0}
    lat, lon, *elev = destination
    there = {"name": "DEST", "lat": float(lat), "lon": float(lon), "elevation_ft": float(elev[0]) if elev else 0.0}
    return {"aircraft": ac.stem, "cruise_fl": level, "departure": here, "destination": there}


def observed_tailwind(trk: Track, span_s: float = 120.0) -> float:
    """The wind along the track [m/s] at the flight's last point: the median of groundspeed - TAS over
    the rows of the last segment whose TAS is measured (an airspeed, or the groundspeed less a given
    wind), in the span_s [s] up to the last of them; 0 without any (the wind is then unknown)."""
    seg = trk.segment == trk.segment[-1]
    own = _own_airspeed(trk) & seg & np.isfinite(trk.groundspeed_mps)
    if not own.any():
        return 0.0
    air = own & (trk.t_s >= trk.t_s[np.flatnonzero(own)[-1]] - span_s)
    if not air.any():
        return 0.0
    return float(np.clip(np.median(trk.groundspeed_mps[air] - trk.tas_mps[air]), -100.0, 100.0))


def _wind(tailwind: float, state: dict[str, float], plan: Any) -> Any:
    """The observed tailwind as predict_from_state's wind: a number over a distance, on a route a wind
    blowing along the last track (None on a route without a track)."""
    if plan is None:
        return tailwind
    if not np.isfinite(state["track_deg"]) or tailwind == 0.0:
        return None
    return {"from_deg": (state["track_deg"] + (180.0 if tailwind > 0 else 0.0)) % 360.0, "speed_mps": abs(tailwind)}


def _positions(s: pd.DataFrame, state: dict[str, float]) -> pd.DataFrame:
    """The open-ended prediction's positions: dist_m along the geodesic of the last track from the last
    position (none without them)."""
    if "lat_deg" in s or not all(np.isfinite(state[k]) for k in ("lat_deg", "lon_deg", "track_deg")):
        return s
    pts = [geodesic_direct(state["lat_deg"], state["lon_deg"], state["track_deg"], float(d)) for d in s["dist_m"]]
    lat, lon, az = (np.array(c) for c in zip(*pts)) if pts else (np.array([]),) * 3
    return s.assign(lat_deg=lat, lon_deg=lon, track_deg=az % 360.0)


_PHASE = np.array(["CLIMB", "LEVEL", "DESCENT", "GROUND"])


def _result(s: pd.DataFrame, last: pd.Series, t0: pd.Timestamp, horizon_s: float) -> pd.DataFrame:
    """The prediction's samples in traffic's columns and units, its first row the flight's last one: the
    observed values where the row has them, the predictor's (smoothed) state elsewhere."""
    s = s[s["t_s"].to_numpy() <= horizon_s + 1e-6]
    has = lambda c: s[c].to_numpy() if c in s else np.full(len(s), np.nan)  # noqa: E731
    out = pd.DataFrame({
        "timestamp": t0 + pd.to_timedelta(s["t_s"].to_numpy(), unit="s"), "latitude": has("lat_deg"),
        "longitude": has("lon_deg"), "altitude": s["h_m"].to_numpy() / FT, "groundspeed": s["ground_speed"].to_numpy() / KT,
        "vertical_rate": s["rocd_mps"].to_numpy() / FPM, "track": has("track_deg"), "CAS": s["vcas"].to_numpy() / KT,
        "TAS": s["vtas"].to_numpy() / KT, "Mach": s["mach"].to_numpy(), "mass": s["mass_kg"].to_numpy(),
        "phase": _PHASE[s["phase"].to_numpy()]})
    for c in ("latitude", "longitude", "altitude", "groundspeed", "vertical_rate", "track"):
        v = pd.to_numeric(pd.Series([last.get(c)]), errors="coerce").iloc[0]
        if np.isfinite(v):
            out.loc[0, c] = v
    out.loc[0, "timestamp"] = last["timestamp"]
    for c in ("icao24", "callsign", "typecode", "flight_id"):
        if c in last.index:
            out[c] = last[c]
    return out


class Predict:
    """The flight predicted ahead of its last point with BADA 3 (traffic's PredictBase): a Flight that
    starts at the flight's last row (as traffic's StraightLinePredict) and goes `forward` on, with
    timestamp, latitude, longitude, altitude [ft], groundspeed [kt], vertical_rate [ft/min], track [deg],
    CAS, TAS [kt], Mach, mass [kg], phase (CLIMB, LEVEL, DESCENT, GROUND).

    The last observed state (smoothed by badatp.track) is flown by Aircraft.predict_from_state: it
    joins its schedule from the observed speed, climbs to the cleared level, holds it, descends.
    typecode: None: the flight's, through the database's synonyms. mass: "estimate" (the energy rate of
    the flight's first climb, carried to the last point; without a climb m_ref with a warning),
    "reference" (m_ref) or a mass [kg]. speeds: "estimate" (the CAS and Mach of the flight's
    constant-speed segments replace the APF's V2 and M) or "apf". cruise_fl: the cleared level; None: the
    flight's selected altitude (selected_mcp/selected_fms) where it has one, else the model's ceiling.
    destination (lat, lon[, elevation_ft]) or flight_plan (a JSON file or dict; joined at its next
    waypoint) enable the descent; without either the prediction is open-ended (the level held after
    the top of climb, no range limit) and its positions follow the geodesic of the last track. The
    wind of the prediction is the observed one along the track at the last point (observed_tailwind:
    groundspeed - TAS), held constant. forward: a pandas Timedelta or its text ("10 min"). wind,
    isa_dev_K, gap_s, reduced_power as FuelFlow (reduced_power also for the prediction's climb); dt [s].
    """

    def __init__(self, db: Database | None = None, forward: Any = "10 min", typecode: str | None = None,
                 mass: Any = "estimate", speeds: str = "estimate", cruise_fl: float | None = None,
                 destination: Any = None, flight_plan: Any = None, *, wind: Any = None, isa_dev_K: float = 0.0,
                 gap_s: float = 60.0, dt: float = 1.0, reduced_power: bool = True):
        if speeds not in ("estimate", "apf"):
            raise ValueError(f"badatp.traffic.Predict: speeds must be 'estimate' or 'apf', got {speeds!r}")
        self.db, self.forward, self.typecode, self.mass, self.speeds = db, pd.Timedelta(forward), typecode, mass, speeds
        self.cruise_fl, self.destination, self.flight_plan = cruise_fl, destination, flight_plan
        self.wind, self.isa_dev_K, self.gap_s, self.dt, self.reduced_power = wind, isa_dev_K, gap_s, dt, reduced_power

    def _mass(self, ac: Any, trk: Track) -> float:
        if isinstance(self.mass, str):
            if self.mass == "estimate":
                return estimated_mass(ac, trk, isa_dev_K=self.isa_dev_K, at=len(trk) - 1, reduced_power=self.reduced_power)[0]
            if self.mass == "reference":
                return ac.opf.m_ref_t * 1000.0
            raise ValueError(f"badatp.traffic.Predict: mass must be 'estimate', 'reference' or kg, got {self.mass!r}")
        return float(self.mass)

    def predict(self, flight: Any) -> Any:
        ac = model_of(self.db, flight, self.typecode)
        df = _frame(flight)
        trk = _track(ac, flight, self.wind, self.isa_dev_K, self.gap_s)
        tailwind = observed_tailwind(trk)
        state = _state(trk, tailwind)
        fl = _cleared_fl(trk, self.cruise_fl)
        plan = _plan(state, self.destination, self.flight_plan, fl, ac)
        horizon = self.forward.total_seconds()
        p = ac.predict_from_state(**state, mass_kg=self._mass(ac, trk), cruise_fl=fl, flight_plan=plan,
                                  speeds=observed_speeds(trk) if self.speeds == "estimate" else None,
                                  wind=_wind(tailwind, state, plan), isa_dev_K=self.isa_dev_K,
                                  horizon_s=horizon, dt=self.dt, reduced_power=self.reduced_power)
        last = df.iloc[trk.position[-1]]
        samples = _positions(p.samples, state) if plan is None else p.samples
        return _as_input(flight, _result(samples, last, last["timestamp"], horizon))
