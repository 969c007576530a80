"""badatp.traffic (FuelFlow, Predict) on badatp's own flights turned into noisy ADS-B, on dirty and
degenerate tracks, and on traffic's Flights and sample files where traffic is installed.

The round trip (the acceptance of badatp.traffic): a prediction of the demo dataset (EUROCONTROL's
DUMMY models J2M___, J2H___, J4H___, TP2M__, BZJT__, at a low, mid and high take-off mass) flown with
full climb power (reduced_power=False), as noisy ADS-B (badatp.testing.adsb: 25 ft steps, 1-10 s
gaps, vertical-rate noise, Mode S on 30 % of the rows, dirty rows); FuelFlow estimates the mass from
the climb with the same climb thrust, then the fuel along the track. BADA's reduced climb power (3.8)
is measured apart (test_fuel_round_trip_reduced_power_measured): its climb fuel is the maximum climb
thrust's while its rate of climb is the reduced power's, and the energy equation of the fuel along the
track gives the thrust of that reduced rate: a smaller flow, by construction of BADA, not a tolerance.

The demo dataset: $BADATP_DEMO_DIR (set by ctest), else the dev build's demo-data; skipped without it.
"""

from __future__ import annotations

import os
import warnings
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

import badatp
import badatp.track
import badatp.traffic as bt
from badatp.testing.adsb import noisy_adsb
from badatp.testing.samples import read_fr24, read_readsb, samples_dir

FT, KT, FPM = 0.3048, 1852.0 / 3600.0, 0.3048 / 60.0
START = pd.Timestamp("2024-06-01T08:00:00Z")
#: model, distance [NM], cruise level (None: the highest reachable) of the round-trip flights
MODELS = (("J2M___", 400.0, None), ("J2H___", 500.0, None), ("J4H___", 600.0, None), ("TP2M__", 250.0, None),
          ("BZJT__", 220.0, 350.0))
STEMS = [m[0] for m in MODELS]
#: the take-off masses: m_min + f (m_max - m_min)
MASSES = {"low": 0.15, "mid": 0.5, "high": 0.9}
SAMPLES = samples_dir()


def _demo_dir() -> Path | None:
    here = Path(__file__).resolve().parents[2]
    for d in (os.environ.get("BADATP_DEMO_DIR"), here / "build" / "dev" / "demo-data" / "BADA3",
              "/work/main/build/dev/demo-data/BADA3"):
        if d and (Path(d) / "SYNONYM.NEW").is_file():
            return Path(d)
    return None


DEMO = _demo_dir()
needs_demo = pytest.mark.skipif(DEMO is None, reason="EUROCONTROL's demo dataset not found (BADATP_DEMO_DIR)")
needs_samples = pytest.mark.skipif(SAMPLES is None, reason="traffic's sample files not found")


@pytest.fixture(scope="module")
def demo():
    if DEMO is None:
        pytest.skip("EUROCONTROL's demo dataset not found (BADATP_DEMO_DIR)")
    return badatp.Database(str(DEMO))


_flights: dict = {}


def fly(db, stem: str, mass: str, *, reduced_power: bool = False, seed: int = 1, dirty=("ground", "repeat", "backward", "nan")):
    """(prediction, its noisy ADS-B DataFrame, the take-off mass [kg]) of a model, cached."""
    key = (stem, mass, reduced_power, seed, tuple(dirty))
    if key not in _flights:
        ac = db.load(stem)
        o = ac.opf
        m0 = (o.m_min_t + MASSES[mass] * (o.m_max_t - o.m_min_t)) * 1000.0
        _, dist, fl = next(m for m in MODELS if m[0] == stem)
        p = ac.predict(distance_nm=dist, cruise_fl=fl, mass_kg=m0, reduced_power=reduced_power)
        df = noisy_adsb(p.samples, start=START, rng=np.random.default_rng(seed), mode_s=0.3, dirty=dirty, typecode=stem)
        _flights[key] = (p, df, m0)
    return _flights[key]


def seconds(ts) -> np.ndarray:
    return (pd.to_datetime(pd.Series(ts), utc=True) - START).dt.total_seconds().to_numpy()


def truth(p, t_s: np.ndarray, column: str) -> np.ndarray:
    s = p.samples
    return np.interp(t_s, s["t_s"].to_numpy(), s[column].to_numpy())


def fuel_errors(p, out: pd.DataFrame) -> tuple[float, float, float, float]:
    """(estimated mass at the first kept row, its truth, fuel estimated from there to the last kept
    row, the prediction's over the same time) [kg]."""
    t = seconds(out["timestamp"])
    m_true = truth(p, t[[0, -1]], "mass_kg")
    return float(out["mass"].iloc[0]), float(m_true[0]), float(out["fuel"].iloc[-1]), float(m_true[0] - m_true[1])


def check_columns(out: pd.DataFrame) -> None:
    for c in ("mass", "fuelflow", "fuel", "thrust", "drag"):
        assert np.all(np.isfinite(out[c].to_numpy(dtype=float))), c
    assert np.all(np.diff(out["fuel"].to_numpy()) >= -1e-9) and np.all(out["fuelflow"] > 0)


# ----------------------------------------------------------------------------------------------
# Round trips: FuelFlow's mass and fuel, Predict's altitude.


@needs_demo
@pytest.mark.parametrize("mass", MASSES)
@pytest.mark.parametrize("stem", STEMS)
def test_fuel_round_trip(demo, stem, mass):
    """The take-off mass (at the first airborne row, seconds after lift-off) within 3 % and the fuel
    within 2 % of the prediction's, the dirty rows (a "ground" altitude, a repeated and a backward row)
    left out, a NaN altitude harmless."""
    p, df, m0 = fly(demo, stem, mass)
    out = bt.FuelFlow(demo, initial_mass=None, reduced_power=False).estimate(df)
    check_columns(out)
    assert out["bada_mass_note"].iloc[0].startswith("estimated from the climb")
    m_est, m_true, f_est, f_true = fuel_errors(p, out)
    msg = (f"{stem} {mass}: mass {m_est:.0f} kg vs {m_true:.0f} ({100 * (m_est / m_true - 1):+.2f} %), "
           f"fuel {f_est:.0f} kg vs {f_true:.0f} ({100 * (f_est / f_true - 1):+.2f} %)")
    print(msg)
    assert abs(m_est / m_true - 1.0) < 0.03, msg
    assert abs(f_est / f_true - 1.0) < 0.02, msg
    for case in ("ground", "repeat", "backward"):  # (the NaN altitude's row keeps its airspeed)
        assert df.attrs["dirty"][case][0] not in out.index, case


@needs_demo
@pytest.mark.parametrize("stem", STEMS)
def test_fuel_round_trip_reduced_power_measured(demo, stem):
    """BADA's default flight (reduced climb power, 3.8) estimated with the same reduced power: measured
    and printed, not held to a tolerance (see the module docstring); only defined and in range."""
    p, df, _ = fly(demo, stem, "mid", reduced_power=True)
    out = bt.FuelFlow(demo, initial_mass=None).estimate(df)
    check_columns(out)
    m_est, m_true, f_est, f_true = fuel_errors(p, out)
    o = demo.load(stem).opf
    print(f"reduced power {stem}: mass {100 * (m_est / m_true - 1):+.2f} %, fuel {f_est:.0f} kg vs {f_true:.0f} "
          f"({100 * (f_est / f_true - 1):+.2f} %)")
    assert o.m_min_t * 1000.0 <= m_est <= o.m_max_t * 1000.0


def cut(p, df: pd.DataFrame, h_ft: float) -> pd.DataFrame:
    """The ADS-B rows up to the prediction's first passage of h_ft in its climb."""
    s = p.samples
    climb = s["t_s"].to_numpy() <= p.toc.t_s
    t = float(np.interp(h_ft * FT, s["h_m"].to_numpy()[climb], s["t_s"].to_numpy()[climb]))
    return df[df["timestamp"] <= START + pd.Timedelta(seconds=t)]


@needs_demo
@pytest.mark.parametrize("mass", MASSES)
@pytest.mark.parametrize("stem", STEMS)
def test_predict_round_trip(demo, stem, mass):
    """From cuts of the noisy climb at 0.5 and 0.75 of the cruise altitude, 10 min ahead with the mass
    and speeds estimated and the flight's cruise level: altitude RMS < 300 ft against the original
    prediction, the position within 2 NM after 10 min. Measured over seeds 1-5 (75 cuts each): at 0.5
    median 33 ft, worst 277 ft; at 0.75 median 24 ft, worst 110 ft. Earlier cuts have a shorter climb
    window for the mass (with the acceleration at FL100 in it): at 15,000 ft median 41 ft but up to
    360 ft (mass 2-5 % off), at 10,000 ft some have fewer than 20 usable rows and fly m_ref (up to
    6,000 ft off at a low mass): not held to the bound. With the true mass the error is ~1 ft."""
    p, df, _ = fly(demo, stem, mass, dirty=())
    fl = round(p.cruise_h_m / FT / 100.0)
    for h_ft in (0.5 * fl * 100.0, 0.75 * fl * 100.0):
        part = cut(p, df, h_ft)
        r = bt.Predict(demo, forward="10 min", cruise_fl=fl, reduced_power=False).predict(part)
        t = seconds(r["timestamp"])
        assert t[-1] - t[0] == pytest.approx(600.0) and r["timestamp"].iloc[0] == part["timestamp"].iloc[-1]
        e = r["altitude"].to_numpy() - truth(p, t, "h_m") / FT
        rms = float(np.sqrt(np.mean(e**2)))
        nm = horizontal_nm(r, df, t)
        msg = (f"{stem} {mass} cut {h_ft:.0f} ft: altitude RMS {rms:.0f} ft, max {np.max(np.abs(e)):.0f} ft; "
               f"position after 10 min {nm[-1]:.2f} NM off")
        print(msg)
        assert rms < 300.0, msg
        assert nm[-1] < 2.0, msg
        assert np.all(np.isfinite(r[["latitude", "longitude", "altitude", "mass"]].to_numpy(dtype=float)))


def horizontal_nm(r: pd.DataFrame, df: pd.DataFrame, t: np.ndarray) -> np.ndarray:
    """Distance [NM] of the predicted positions from the ADS-B's (interpolated at the same times)."""
    td = seconds(df["timestamp"])
    lat, lon = (np.interp(t, td, df[c].to_numpy(dtype=float)) for c in ("latitude", "longitude"))
    dn = np.radians(r["latitude"].to_numpy() - lat) * 6371e3
    de = np.radians(r["longitude"].to_numpy() - lon) * 6371e3 * np.cos(np.radians(lat))
    return np.hypot(dn, de) / 1852.0


# Fails when: a run of groundspeed rows with nothing left to smooth raises (until 7109f72: "no airspeed
# (to_tas gave NaN) and column 'groundspeed' missing from position 1 to 1": the first airborne row, more
# than hold_s before the first Mode S reply, a one-row groundspeed run whose 125 kt was a gross error to
# _hampel() among the 175-180 kt of the next two minutes); when _hampel() takes the take-off's first
# groundspeeds for gross errors again (until cf54f79: the first 4, t = 0-25 s); or when the TAS is held
# backward from the first reply across the take-off's acceleration (until this test: 88-90 m/s on rows
# 2-12 against a true 67-88 m/s, dTAS/dt 0.04 m/s^2, and those rows mass_usable).
@needs_demo
def test_tp2m_300nm_take_off_before_mode_s(demo):
    """TP2M__ over 300 NM, mid mass, seed 1, clean: the first Mode S reply 68 s after the first airborne
    row. The take-off's groundspeeds are kept (none a gross error); the first row (> hold_s before the
    reply) is a groundspeed row; the rows more than extrapolate_s (10 s) before it are measured by their
    groundspeed less its offset from the first replies (airspeed_extrapolated, not held), so their TAS
    follows the acceleration, and they are not mass_usable (no wind given); the round trip holds."""
    ac = demo.load("TP2M__")
    o = ac.opf
    p = ac.predict(distance_nm=300.0, mass_kg=(o.m_min_t + MASSES["mid"] * (o.m_max_t - o.m_min_t)) * 1000.0,
                   reduced_power=False)
    df = noisy_adsb(p.samples, start=START, rng=np.random.default_rng(1), mode_s=0.3, typecode="TP2M__")
    trk = badatp.track.observations(df, to_tas=to_tas)
    assert trk.position[0] == 1 and [s.position for s in trk.skipped] == [0]  # row 0: on ground
    t = seconds(trk.timestamp)
    first = int(np.flatnonzero(np.isfinite(df["TAS"].to_numpy()[trk.position]))[0])
    before = np.arange(first)[t[:first] < t[first] - 10.0]
    assert len(before) >= 8 and trk.airspeed_source[0] == "groundspeed" and set(trk.airspeed_source[1:first]) == {"TAS"}
    assert not trk.flags["airspeed_held"][before].any() and trk.flags["airspeed_extrapolated"][before[1:]].all()
    assert not trk.flags["mass_usable"][before].any()
    assert np.abs(trk.tas_mps[:first] - truth(p, t[:first], "vtas")).max() < 2.5  # (held: up to 22 m/s)
    assert np.mean(trk.dv_dt[before[1:]]) > 0.3  # the take-off's acceleration (held: 0.04 m/s^2)
    out = bt.FuelFlow(demo, reduced_power=False).estimate(df)
    check_columns(out)
    m_est, m_true, f_est, f_true = fuel_errors(p, out)
    print(f"TP2M__ 300 NM: mass {100 * (m_est / m_true - 1):+.2f} %, fuel {100 * (f_est / f_true - 1):+.2f} %")
    assert abs(m_est / m_true - 1.0) < 0.03 and abs(f_est / f_true - 1.0) < 0.02  # the round trip's


# ----------------------------------------------------------------------------------------------
# Ground stops and coverage holes.

STOP_S = 45 * 60.0  #: the ground stop of the two-leg flight [s]


def to_tas(kind: str, value, h_m):
    """badatp.track's to_tas with badatp's ISA."""
    return np.asarray((badatp.cas_to_tas if kind == "CAS" else badatp.mach_to_tas)(value, h_m, 0.0))


def two_legs(db) -> tuple[pd.DataFrame, pd.DataFrame, pd.DataFrame, float]:
    """J2M___'s round-trip flight (400 NM, mid mass), STOP_S on the ground, and a second flight (250 NM)
    from its landing mass and position, the rows on the ground left out of the frames (no ADS-B there
    at all): (the first leg, the second, both joined, the prediction's fuel of both legs [kg])."""
    p1, df1, m0 = fly(db, "J2M___", "mid", dirty=())
    s1 = p1.samples
    p2 = db.load("J2M___").predict(distance_nm=250.0, mass_kg=float(s1["mass_kg"].iloc[-1]), reduced_power=False)
    takeoff = START + pd.Timedelta(seconds=float(s1["t_s"].iloc[-1]) + STOP_S)
    df2 = noisy_adsb(p2.samples, start=takeoff, rng=np.random.default_rng(2), mode_s=0.3, typecode="J2M___",
                     origin=(float(df1["latitude"].iloc[-1]), float(df1["longitude"].iloc[-1])))
    df1, df2 = df1[~df1["onground"]], df2[~df2["onground"]].reset_index(drop=True)
    both = pd.concat([df1, df2], ignore_index=True)
    return df1, df2, both, m0 - float(p2.samples["mass_kg"].iloc[-1])


@needs_demo
def test_no_fuel_across_a_ground_stop(demo):
    """Two flights joined by 45 min on the ground, no row there: the fuel is flat across the stop, each leg
    is its own estimate (the first from its climb, the second from the mass the first left), to floating
    precision, and the mass at the last row (estimated_mass, Predict's) burns nothing on the ground.
    Breaks when fuel_along_track runs over the whole track (45 min of flight fuel at the stop: see the
    printed jump of fuel_along_track through it), when the mass is not carried over the stop, or when the
    stop is not recognised (the last kept row of the first leg: 4 ft, -760 ft/min, 133 kt; the first of
    the second: 180 ft, +3,160 ft/min, 156 kt)."""
    df1, df2, both, f_true = two_legs(demo)
    ff = bt.FuelFlow(demo, reduced_power=False)
    out, leg1 = ff.estimate(both), ff.estimate(df1)
    leg2 = bt.FuelFlow(demo, initial_mass=float(leg1["mass"].iloc[-1]), reduced_power=False).estimate(df2)
    n1 = len(leg1)
    assert len(out) == n1 + len(leg2)
    fuel = out["fuel"].to_numpy()
    ac = demo.load("J2M___")
    trk = badatp.track.observations(both, to_tas=to_tas)
    through = ac.fuel_along_track(trk.t_s, trk.h_m, trk.tas_mps, trk.rocd_mps, trk.dv_dt,
                                  initial_mass_kg=float(out["mass"].iloc[0]))["fuel_kg"]
    print(f"fuel at the stop: {fuel[n1 - 1]:.1f} -> {fuel[n1]:.1f} kg (through it: {through[n1 - 1]:.1f} -> "
          f"{through[n1]:.1f} kg); total {fuel[-1]:.0f} kg, through it {through[-1]:.0f} kg, "
          f"the prediction's {f_true:.0f} kg")
    assert fuel[n1] == fuel[n1 - 1]
    np.testing.assert_allclose(fuel[:n1], leg1["fuel"].to_numpy(), rtol=1e-9, atol=1e-6)
    np.testing.assert_allclose(fuel[n1:], leg1["fuel"].iloc[-1] + leg2["fuel"].to_numpy(), rtol=1e-9, atol=1e-6)
    for c in ("mass", "fuelflow"):
        np.testing.assert_allclose(out[c].to_numpy(), np.concatenate([leg1[c], leg2[c]]), rtol=1e-9)
    assert out["bada_mass_note"].iloc[n1].endswith("carried over a ground stop (a refuelling is not known)")
    assert not out["bada_mass_note"].iloc[n1 - 1].endswith("(a refuelling is not known)")
    assert abs(fuel[-1] / f_true - 1.0) < 0.03
    m = [bt.estimated_mass(ac, trk, at=i, reduced_power=False)[0] for i in (n1 - 1, n1, len(trk) - 1)]
    assert m[0] == m[1] and m[2] == pytest.approx(out["mass"].iloc[-1], rel=1e-3)
    r = bt.Predict(demo, forward="1 min", reduced_power=False).predict(both)
    assert r["mass"].iloc[0] == pytest.approx(m[2], rel=1e-6)


# Fails when: the note marks the rows after the first ground stop whatever side the mass came from
# (before: the second leg, whose climb the mass is fitted on, "carried over a ground stop", and the first
# leg, to which estimated_mass(at=0) carries that mass backwards over the stop, not).
@needs_demo
def test_mass_carried_back_over_a_ground_stop_notes_the_rows_before_it(demo):
    """The two-leg flight with the first leg's climb cut away (its rows from 2 min after its top of climb):
    the mass is fitted on the second leg's climb, so the first leg's rows carry the note and the second's
    do not; with a given initial mass (known at the first row) it is the other way round."""
    df1, df2, _, _ = two_legs(demo)
    p1 = fly(demo, "J2M___", "mid", dirty=())[0]
    both = pd.concat([df1[seconds(df1["timestamp"]) > p1.toc.t_s + 120.0], df2], ignore_index=True)
    carried = "; carried over a ground stop (a refuelling is not known)"
    out = bt.FuelFlow(demo, reduced_power=False).estimate(both)
    stop = int(np.argmax(np.diff(seconds(out["timestamp"])))) + 1  # the first row after the ground stop
    note = out["bada_mass_note"].str.endswith(carried).to_numpy()
    assert out["bada_mass_note"].iloc[-1].startswith("estimated from the climb")
    assert note[:stop].all() and not note[stop:].any()
    given = bt.FuelFlow(demo, initial_mass=float(out["mass"].iloc[0]), reduced_power=False).estimate(both)
    note = given["bada_mass_note"].str.endswith(carried).to_numpy()
    assert not note[:stop].any() and note[stop:].all()


@needs_demo
def test_fuel_through_a_coverage_hole_in_cruise(demo):
    """A 5-min hole in the cruise is flown through: the fuel across it is the cruise flow times its
    duration (the trapezoid of the flows at its ends), and the total within 0.5 % of the same flight's
    without the hole. Breaks when a gap in the air is taken as a ground stop (no fuel across it)."""
    p, _, _ = fly(demo, "J2M___", "mid", dirty=())
    hole = 0.5 * (p.toc.t_s + p.tod.t_s)
    df = noisy_adsb(p.samples, start=START, rng=np.random.default_rng(1), mode_s=0.3, typecode="J2M___",
                    dirty=("hole",), hole_at_s=hole, hole_s=300.0)
    out = bt.FuelFlow(demo, reduced_power=False).estimate(df)
    full = bt.FuelFlow(demo, reduced_power=False).estimate(fly(demo, "J2M___", "mid", dirty=())[1])
    t = seconds(out["timestamp"])
    i = int(np.flatnonzero(np.diff(t) > 60.0)[0]) + 1  # the first row after the hole
    dt, burnt = t[i] - t[i - 1], out["fuel"].iloc[i] - out["fuel"].iloc[i - 1]
    cruise = float(np.median(out["fuelflow"].to_numpy()[(t > p.toc.t_s + 120.0) & (t < p.tod.t_s - 120.0)]))
    print(f"cruise hole of {dt:.0f} s: {burnt:.1f} kg burnt across it, cruise flow {cruise:.4f} kg/s x {dt:.0f} s = "
          f"{cruise * dt:.1f} kg; total {out['fuel'].iloc[-1]:.0f} kg, without the hole {full['fuel'].iloc[-1]:.0f} kg")
    assert dt > 290.0 and burnt == pytest.approx(cruise * dt, rel=0.02)
    assert out["fuel"].iloc[-1] == pytest.approx(full["fuel"].iloc[-1], rel=0.005)
    assert set(out["bada_mass_note"]) == {out["bada_mass_note"].iloc[0]}


# ----------------------------------------------------------------------------------------------
# Errors and fallbacks.


# Fails when: a mass column's fuel flow is that of the column's first value less the fuel burnt (as
# until dd36bac: the heavy rows' flows are then their light neighbours'), when the mass reported is not
# the column's, or when the fuel is burnt across a ground stop.
@needs_demo
def test_initial_mass_column_gives_each_rows_flow_at_its_mass(demo):
    """initial_mass a column name: the fuel flow at each row at that row's mass, not updated. The column:
    the estimated take-off mass on even rows, 1.3 times it on odd rows; the even rows' flows are those of
    a column constant at the estimate, the odd rows' higher wherever the thrust matters (climb and level,
    not the idle flow), the fuel the trapezoid of the flows; on the two-leg flight, none across the stop."""
    _, df, _ = fly(demo, "J2M___", "mid", dirty=())
    m0 = float(bt.FuelFlow(demo, reduced_power=False).estimate(df)["mass"].iloc[0])
    heavy = np.arange(len(df)) % 2 == 1
    df = df.assign(m_col=np.where(heavy, 1.3 * m0, m0), m_flat=m0)
    out = bt.FuelFlow(demo, initial_mass="m_col").estimate(df)
    flat = bt.FuelFlow(demo, initial_mass="m_flat").estimate(df)
    np.testing.assert_array_equal(out["mass"].to_numpy(), out["m_col"].to_numpy())
    assert (out["bada_mass_note"] == "column m_col").all()
    odd = heavy[df.index.get_indexer(out.index)]
    f, g = out["fuelflow"].to_numpy(), flat["fuelflow"].to_numpy()
    np.testing.assert_allclose(f[~odd], g[~odd], rtol=1e-12)
    thrust = odd & out["bada_phase"].isin(["climb", "level"]).to_numpy() & (out["bada_flags"].to_numpy() & 4 == 0)
    print(f"heavy rows: flow {np.median(f[thrust] / g[thrust]):.3f} times the light one's (median of {thrust.sum()})")
    assert thrust.sum() > 100 and np.all(f[thrust] > 1.02 * g[thrust])
    t = seconds(out["timestamp"])
    np.testing.assert_allclose(out["fuel"].to_numpy(), np.concatenate([[0.0], np.cumsum(0.5 * np.diff(t) * (f[1:] + f[:-1]))]),
                               rtol=1e-9)
    both = two_legs(demo)[2]
    legs = bt.FuelFlow(demo, initial_mass="m").estimate(both.assign(m=m0))
    t = seconds(legs["timestamp"])
    stop = int(np.argmax(np.diff(t))) + 1  # the first row after the ground stop
    assert t[stop] - t[stop - 1] > STOP_S and legs["fuel"].iloc[stop] == legs["fuel"].iloc[stop - 1]
    with pytest.raises(ValueError, match=r"initial_mass='m': column 'm' has no positive mass at 1 kept row\(s\), first at "
                                         r"position 7 \(label 7\): nan"):
        bt.FuelFlow(demo, initial_mass="m").estimate(both.assign(m=np.where(np.arange(len(both)) == 7, np.nan, m0)))
    with pytest.raises(ValueError, match=r"initial_mass='none': no such column"):
        bt.FuelFlow(demo, initial_mass="none").estimate(both)


@needs_demo
def test_unknown_type_names_it(demo):
    _, df, _ = fly(demo, "J2M___", "mid")
    for method in (bt.FuelFlow(demo), bt.Predict(demo)):
        with pytest.raises(ValueError, match=r"unknown aircraft type 'ZZZZ'"):
            method.estimate(df.assign(typecode="ZZZZ")) if isinstance(method, bt.FuelFlow) else method.predict(
                df.assign(typecode="ZZZZ"))
    with pytest.raises(ValueError, match=r"no aircraft type"):
        bt.FuelFlow(demo).estimate(df.drop(columns="typecode"))
    assert bt.FuelFlow(demo, typecode="B738").estimate(df.drop(columns="typecode"))["mass"].notna().all()


@needs_demo
def test_too_few_points(demo):
    _, df, _ = fly(demo, "J2M___", "mid")
    few = df.iloc[100:106]
    for call in (bt.FuelFlow(demo).estimate, bt.Predict(demo).predict):
        with pytest.raises(ValueError, match=r"too few usable points \(\d+; at least 10"):
            call(few)


@needs_demo
def test_no_airspeed_no_wind_warns(demo):
    """Mode S off: TAS = groundspeed, with a warning; a given wind silences it (TAS = groundspeed - wind)."""
    p, _, _ = fly(demo, "J2M___", "mid")
    df = noisy_adsb(p.samples, start=START, rng=np.random.default_rng(5), typecode="J2M___")
    with pytest.warns(UserWarning, match="no airspeed in the flight and no wind"):
        out = bt.FuelFlow(demo, reduced_power=False).estimate(df)
    check_columns(out)
    assert set(out["bada_airspeed"]) == {"groundspeed"}
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        windy = bt.FuelFlow(demo, wind=(0.0, 0.0), reduced_power=False).estimate(df)
    assert set(windy["bada_airspeed"]) == {"groundspeed+wind"}


# Fails when: the energy-rate fit takes every row of its climb window (main until this test: the flag
# mass_usable only counted the window's rows, so a held TAS or a groundspeed row entered the fit).
@needs_demo
def test_mass_fit_takes_only_the_mass_usable_rows(demo):
    """A third of the climb window's rows given a TAS rate 0.5 m/s^2 off and flagged not mass_usable: the
    mass at the middle of the window is the fit of the other rows."""
    _, df, _ = fly(demo, "J2M___", "mid", dirty=())
    ac = demo.load("J2M___")
    trk = badatp.track.observations(df, to_tas=to_tas)
    w = badatp.track.climb_windows(trk)[0]
    bad = np.arange(w.start, w.stop)[::3]
    trk.dv_dt[bad] += 0.5
    trk.flags["mass_usable"][bad] = False
    rows = np.arange(w.start, w.stop)[trk.flags["mass_usable"][w.start:w.stop]]
    fit = ac.estimate_mass(trk.t_s[rows], trk.h_m[rows], trk.tas_mps[rows], trk.rocd_mps[rows], trk.dv_dt[rows],
                           phase="climb", reduced_power=False)["mass_kg"]
    m, note = bt.estimated_mass(ac, trk, at=(w.start + w.stop) // 2, reduced_power=False)
    assert note.startswith("estimated from the climb") and m == pytest.approx(fit, rel=1e-12)


@needs_demo
def test_no_climb_window_falls_back_on_m_ref(demo):
    """A cruise-only piece: FuelFlow and Predict(mass="estimate") fly m_ref, with a warning, no exception."""
    p, df, _ = fly(demo, "J2M___", "low", dirty=())
    t = seconds(df["timestamp"])
    cruise = df[(t > p.toc.t_s + 120.0) & (t < p.tod.t_s - 120.0)]
    m_ref = demo.load("J2M___").opf.m_ref_t * 1000.0
    with pytest.warns(UserWarning, match="no climb window"):
        out = bt.FuelFlow(demo).estimate(cruise)
    assert out["mass"].iloc[0] == pytest.approx(m_ref) and out["bada_mass_note"].iloc[0] == "reference (no climb)"
    check_columns(out)
    with pytest.warns(UserWarning, match="no climb window"):
        r = bt.Predict(demo, forward="5 min").predict(cruise)
    assert r["mass"].iloc[0] == pytest.approx(m_ref, rel=1e-3) and np.isfinite(r["altitude"]).all()
    assert abs(r["altitude"].iloc[-1] - r["altitude"].iloc[0]) < 100.0  # the level held


@needs_demo
@pytest.mark.parametrize("stem", STEMS)
def test_dirty_rows_never_crash_nor_nan(demo, stem):
    """Every dirty case at once ("ground" strings, repeated, backward and NaT timestamps, a NaN altitude,
    a 20-min hole in the cruise): FuelFlow and Predict (from before and after the hole) give finite
    mass, fuelflow and fuel; the dirty rows are in attrs["badatp_skipped"]."""
    p, df, m0 = fly(demo, stem, "mid", dirty=("ground", "repeat", "backward", "hole", "nan", "nat"), seed=3)
    out = bt.FuelFlow(demo, reduced_power=False).estimate(df)
    check_columns(out)
    skipped = {s.label for s in out.attrs["badatp_skipped"]}
    for case in ("ground", "repeat", "backward", "nat"):
        assert df.attrs["dirty"][case][0] in skipped, case
    m_est, m_true, f_est, f_true = fuel_errors(p, out)
    print(f"{stem} with a 20-min hole: mass {100 * (m_est / m_true - 1):+.2f} %, fuel {100 * (f_est / f_true - 1):+.2f} %")
    h0, h1 = df.attrs["dirty"]["hole"]
    for until in (h0 - 30.0, h1 + 300.0):
        r = bt.Predict(demo, forward="10 min", reduced_power=False).predict(df[seconds(df["timestamp"]) <= until])
        assert np.isfinite(r[["altitude", "mass", "latitude", "longitude"]].to_numpy(dtype=float)).all()


@needs_demo
def test_bad_arguments(demo):
    with pytest.raises(ValueError, match="speeds must be"):
        bt.Predict(demo, speeds="fast")
    with pytest.raises(TypeError, match="expected a traffic Flight or a pandas DataFrame"):
        bt.FuelFlow(demo, typecode="B738").estimate([1, 2, 3])


# ----------------------------------------------------------------------------------------------
# traffic's Flights and sample files.


def _traffic():
    try:
        import traffic.core
    except ImportError:
        return None
    return traffic.core


@needs_demo
def test_on_traffic_flights(demo):
    """A traffic Flight in, a traffic Flight out, the same numbers as from its DataFrame; through
    Flight.fuelflow and Flight.predict (traffic's own entry points)."""
    core = _traffic()
    if core is None:
        pytest.skip("traffic is not importable")
    _, df, _ = fly(demo, "J2H___", "mid", dirty=())
    flight = core.Flight(df.assign(icao24="abcdef", callsign="TEST1"))
    out = flight.fuelflow(bt.FuelFlow(demo, reduced_power=False))
    assert isinstance(out, core.Flight)
    ref = bt.FuelFlow(demo, reduced_power=False).estimate(df)
    np.testing.assert_allclose(out.data["fuel"].to_numpy(), ref["fuel"].to_numpy())
    r = flight.before(START + pd.Timedelta(minutes=8)).predict(bt.Predict(demo, forward="10 min"))
    assert isinstance(r, core.Flight) and r.callsign == "TEST1"
    assert r.duration == pd.Timedelta(minutes=10)


@needs_demo
@needs_samples
def test_traffic_samples_fr24_and_readsb(demo):
    """THY9BP (B738 -> J2M___), SPAR19 (B737 -> J2M___) and N899DN (readsb, B739, several legs with
    "ground" altitudes): FuelFlow and Predict run, finite. (THY9BP's climb fits J2M___'s m_max: the
    estimate is on the bound, and its first row above it by the fuel burnt up to the window.)"""
    cases = ((read_fr24, "fr24/372355e5.json"), (read_fr24, "fr24/2ce4f83f.json"), (read_readsb, "readsb/trace_full_ac671b.json"))
    o = demo.load("J2M___").opf
    for read, name in cases:
        df = read(SAMPLES / name)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # (readsb: TAS = groundspeed)
            out = bt.FuelFlow(demo, gap_s=120.0).estimate(df)
            r = bt.Predict(demo, forward="10 min").predict(df.iloc[: len(df) // 4])
        check_columns(out)
        assert o.m_min_t * 1000.0 <= out["mass"].iloc[0] <= o.m_max_t * 1000.0 + out["fuel"].iloc[-1], name
        assert np.isfinite(r[["altitude", "mass"]].to_numpy(dtype=float)).all(), name
        print(f"{name}: {out['bada_mass_note'].iloc[0]}, take-off mass {out['mass'].iloc[0]:.0f} kg, fuel {out['fuel'].iloc[-1]:.0f} kg")
    core = _traffic()
    if core is not None:
        from traffic.data.samples import fr24

        f = fr24.flight("372355e5").fuelflow(bt.FuelFlow(demo, typecode="B738"))  # (Flight.typecode downloads)
        assert isinstance(f, core.Flight) and np.isfinite(f.data["fuel"]).all()
