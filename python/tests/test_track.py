"""badatp.track (observations of recorded ADS-B tracks) and badatp.testing.adsb (synthetic ADS-B), on
synthetic flights with a known truth, and on traffic's sample files when they are on this machine.

numpy and pandas only: the modules are loaded from the source tree when the installed badatp has
none (they import nothing of badatp), so this file also runs where badatp is not installed (the
traffic venv: pandas 2.x). The atmosphere of to_tas is a small ISA, here only.
"""

from __future__ import annotations

import importlib
import importlib.util
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest


def _load(name: str, rel: str):
    """badatp.<name> if the installed package has it, else the source file python/badatp/<rel>."""
    try:
        return importlib.import_module(f"badatp.{name}")
    except ImportError:
        path = Path(__file__).resolve().parents[1] / "badatp" / rel
        spec = importlib.util.spec_from_file_location(f"_src_badatp_{name.replace('.', '_')}", path)
        mod = importlib.util.module_from_spec(spec)
        sys.modules[spec.name] = mod
        spec.loader.exec_module(mod)
        return mod


track = _load("track", "track.py")
adsb = _load("testing.adsb", "testing/adsb.py")
samples = _load("testing.samples", "testing/samples.py")
FT, KT, FPM = track.FT, track.KT, track.FPM
START = pd.Timestamp("2024-06-01T08:00:00Z")
ALWAYS = ("t_s", "h_m", "rocd_mps", "tas_mps", "dv_dt", "rocd_sd_mps", "tas_sd_mps", "dv_dt_sd")

# ----------------------------------------------------------------------------------------------
# A small ISA (troposphere and lower stratosphere) for to_tas, and a synthetic flight.

G0, R_AIR, GAMMA, P0, RHO0, T0 = 9.80665, 287.05287, 1.4, 101325.0, 1.225, 288.15


def isa(h_m):
    """(T [K], p [Pa]) of ISA at pressure altitude h_m [m] (below 20 km)."""
    h = np.asarray(h_m, dtype=float)
    t = np.where(h < 11000.0, T0 - 0.0065 * h, 216.65)
    p11 = P0 * (216.65 / T0) ** (G0 / (0.0065 * R_AIR))
    p = np.where(h < 11000.0, P0 * (t / T0) ** (G0 / (0.0065 * R_AIR)),
                 p11 * np.exp(-G0 / (R_AIR * 216.65) * (h - 11000.0)))
    return t, p


def cas_to_tas(vcas, h_m):
    t, p = isa(h_m)
    mu = (GAMMA - 1.0) / GAMMA
    qc = P0 * ((1.0 + mu / 2.0 * RHO0 / P0 * np.square(vcas)) ** (1.0 / mu) - 1.0)
    return np.sqrt(2.0 / mu * p / (p / (R_AIR * t)) * ((1.0 + qc / p) ** mu - 1.0))


def to_tas(kind, value, h_m):
    """The test's to_tas(kind, value, h_m): ISA, kind "CAS" [m/s] or "Mach"."""
    if kind == "CAS":
        return cas_to_tas(np.asarray(value, dtype=float), h_m)
    assert kind == "Mach", kind
    return np.asarray(value, dtype=float) * np.sqrt(GAMMA * R_AIR * isa(h_m)[0])


def tas_to_cas(vtas, h_m):
    """Inverse of cas_to_tas, by bisection (test only)."""
    lo, hi = np.zeros_like(vtas), 1.2 * np.asarray(vtas) + 10.0
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        up = cas_to_tas(mid, h_m) < vtas
        lo, hi = np.where(up, mid, lo), np.where(up, hi, mid)
    return 0.5 * (lo + hi)


#: The profile's phases: (name, speed law, its value(s), commanded rocd [ft/min], end condition).
#: speed law: "cas" [kt], "mach", "ramp" (CAS from, to [kt] at rate [kt/s]); ends at an altitude [ft]
#: ("alt"), at the crossover with the next Mach ("xover"), or after a time [s] ("time").
PROFILE = (
    ("climb250", "cas", 250.0, 2500.0, ("alt", 10000.0)),
    ("accel", "ramp", (250.0, 300.0, 1.0), 1000.0, ("ramp", None)),
    ("climb300", "cas", 300.0, 2000.0, ("xover", 0.78)),
    ("climbM", "mach", 0.78, 1500.0, ("alt", 35000.0)),
    ("cruise", "mach", 0.78, 0.0, ("time", 1800.0)),
    ("descM", "mach", 0.78, -2000.0, ("xover_cas", 290.0)),
    ("desc290", "cas", 290.0, -2500.0, ("alt", 11000.0)),
    ("decel", "ramp", (290.0, 250.0, -0.5), -1000.0, ("ramp", None)),
    ("desc250", "cas", 250.0, -1500.0, ("alt", 3000.0)),
)


def _commanded_tas(law, value, h_m, t_in):
    if law == "cas":
        return float(cas_to_tas(value * KT, h_m))
    if law == "mach":
        return float(to_tas("Mach", value, h_m))
    v0, v1, rate = value
    cas = v0 + rate * t_in
    cas = min(cas, v1) if rate > 0 else max(cas, v1)
    return float(cas_to_tas(cas * KT, h_m))


def _phase_done(end, law, value, h_m, tas, t_in):
    kind, x = end
    if kind == "time":
        return t_in >= x
    if kind == "ramp":  # the ramp's time and 15 s for the lag
        return t_in >= abs(value[1] - value[0]) / abs(value[2]) + 15.0
    if kind == "xover":
        return float(to_tas("Mach", x, h_m)) <= tas
    return float(cas_to_tas(x * KT, h_m)) <= tas  # xover_cas (descending at Mach)


def synthetic_flight(wind=(0.0, 0.0), track_deg=60.0, h0_ft=1500.0, lag_s=8.0):
    """1-s samples of PROFILE (columns of a badatp prediction) and the phase of each sample.

    The commanded rocd and TAS (from the phase's speed law) are followed with first-order lags of
    lag_s and 4 s: rates change smoothly, constant-CAS and constant-Mach phases stay within 0.5 kt /
    0.002 of their values after a few seconds. ground_speed is |TAS + wind| (track_deg the ground track).
    """
    h, rocd, t = h0_ft * FT, 2500.0 * FPM, 0.0
    tas = float(cas_to_tas(250.0 * KT, h))
    rows, names = [], []
    for name, law, value, rocd_cmd, end in PROFILE:
        t_in = 0.0
        while True:
            target = _commanded_tas(law, value, h, t_in)
            tas += (target - tas) / 4.0
            rocd += (rocd_cmd * FPM - rocd) / lag_s
            h += rocd
            t, t_in = t + 1.0, t_in + 1.0
            rows.append((t, h, tas, rocd))
            names.append(name)
            kind, x = end
            if (kind == "alt" and ((rocd_cmd > 0 and h >= x * FT) or (rocd_cmd < 0 and h <= x * FT))) or (
                    kind != "alt" and _phase_done(end, law, value, h, tas, t_in)):
                break
    a = np.array(rows)
    t, h, tas, rocd = a.T
    trk = np.radians(track_deg)
    # the air vector along the heading that keeps the ground track (wind triangle)
    cross = -wind[0] * np.cos(trk) + wind[1] * np.sin(trk)
    along = wind[0] * np.sin(trk) + wind[1] * np.cos(trk)
    gs = np.sqrt(np.maximum(tas**2 - cross**2, 0.0)) + along
    samples = {
        "t_s": t - t[0], "h_m": h, "vtas": tas, "vcas": tas_to_cas(tas, h),
        "mach": tas / np.sqrt(GAMMA * R_AIR * isa(h)[0]), "ground_speed": gs, "rocd_mps": rocd,
        "track_deg": np.full_like(t, track_deg),
    }
    return samples, np.array(names)


@pytest.fixture(scope="module")
def flight():
    return synthetic_flight()


def truth_at(samples, trk, name):
    """The samples' column `name` at the Track's rows (times from the timestamps)."""
    t = (pd.to_datetime(trk.timestamp, utc=True) - START).total_seconds().to_numpy()
    if name == "dv_dt":
        return np.interp(t, samples["t_s"], np.gradient(samples["vtas"], samples["t_s"]))
    return np.interp(t, samples["t_s"], samples[name])


def rms(x):
    return float(np.sqrt(np.mean(np.square(x))))


def check_defined(trk):
    """The arrays documented as always defined have no NaN; t_s strictly increases from 0."""
    for name in ALWAYS:
        a = getattr(trk, name)
        assert len(a) == len(trk) and np.all(np.isfinite(a)), name
    assert trk.t_s[0] == 0.0 and np.all(np.diff(trk.t_s) > 0)
    assert isinstance(trk.timestamp, pd.DatetimeIndex) and str(trk.timestamp.dtype) == "datetime64[ns, UTC]"
    assert set(trk.airspeed_source) <= set(track.SOURCES)
    for k, v in trk.flags.items():
        assert v.dtype == bool and len(v) == len(trk), k


def skipped_of(trk, label):
    return [s for s in trk.skipped if s.label == label]


# ----------------------------------------------------------------------------------------------
# The synthetic ADS-B itself.


def test_noisy_adsb_noise_model(flight):
    samples, _ = flight
    df = adsb.noisy_adsb(samples, start="2024-06-01 08:00", rng=np.random.default_rng(0), mode_s=0.5, typecode="A320")
    assert list(df.columns) == ["timestamp", "latitude", "longitude", "altitude", "groundspeed", "track",
                                "vertical_rate", "onground", "IAS", "Mach", "TAS", "typecode"]
    assert str(df.timestamp.dtype) == "datetime64[ns, UTC]" and df.timestamp.iloc[0] == START
    dt = df.timestamp.diff().dt.total_seconds().to_numpy()[1:]
    assert dt.min() >= 0.999 and dt.max() <= 10.001 and 4.0 < dt.mean() < 7.0
    assert np.all(df.altitude % 25 == 0) and np.all(df.vertical_rate % 64 == 0)
    assert np.all(df.TAS.dropna() % 2 == 0) and np.all(df.IAS.dropna() % 1 == 0)
    assert 0.4 < df.IAS.notna().mean() < 0.6 and not df.onground.any()
    t = (df.timestamp - START).dt.total_seconds().to_numpy()
    vr_err = df.vertical_rate.to_numpy() - np.interp(t, samples["t_s"], samples["rocd_mps"]) / FPM
    assert 90.0 < np.std(vr_err) < 115.0  # 100 ft/min and the 64 ft/min steps (18 ft/min)
    alt_err = df.altitude.to_numpy() * FT - np.interp(t, samples["t_s"], samples["h_m"])
    assert np.abs(alt_err).max() <= 12.5 * FT + 0.01  # half a step (+ the 1 ms rounding of the times)
    with pytest.raises(ValueError, match="unknown dirty cases"):
        adsb.noisy_adsb(samples, start=START, rng=np.random.default_rng(0), dirty=("mud",))
    with pytest.raises(ValueError, match="no column 'h_m'"):
        adsb.noisy_adsb({"t_s": [0.0, 1.0], "vtas": [100.0, 100.0]}, start=START, rng=np.random.default_rng(0))


# ----------------------------------------------------------------------------------------------
# Dirty data.


@pytest.mark.parametrize("case,column,words", [
    ("ground", "altitude", "on ground (altitude 'ground')"),
    ("repeat", "timestamp", "repeated timestamp: merged"),
    ("backward", "timestamp", "backward timestamp"),
    ("nan", "altitude", "altitude missing"),
    ("nat", "timestamp", "timestamp missing"),
])
def test_dirty_row_is_skipped_with_its_reason(flight, case, column, words):
    samples, _ = flight
    df = adsb.noisy_adsb(samples, start=START, rng=np.random.default_rng(7), dirty=(case,))
    (label,) = df.attrs["dirty"][case]
    trk = track.observations(df)
    check_defined(trk)
    (s,) = skipped_of(trk, label)
    assert s.column == column and words in s.reason and s.position == label
    assert label not in set(trk.row)
    assert len(trk.skipped) == 1 and len(trk) == len(df) - 1


def test_repeated_row_merged_into_its_twin(flight):
    samples, _ = flight
    df = adsb.noisy_adsb(samples, start=START, rng=np.random.default_rng(3), dirty=("repeat",))
    (label,) = df.attrs["dirty"]["repeat"]
    trk = track.observations(df)
    i = np.flatnonzero(trk.row == label - 1)[0]
    assert trk.flags["merged"][i] and trk.flags["merged"].sum() == 1


def test_hole_starts_a_segment_and_nothing_is_smoothed_across(flight):
    samples, _ = flight
    df = adsb.noisy_adsb(samples, start=START, rng=np.random.default_rng(5), mode_s=0.5, dirty=("hole",))
    t0, t1 = df.attrs["dirty"]["hole"]
    trk = track.observations(df, to_tas=to_tas)
    check_defined(trk)
    assert trk.segment.max() == 1 and trk.flags["segment_start"].sum() == 2
    assert any("gap of" in n and "new segment" in n for n in trk.notes)
    first = np.flatnonzero(trk.segment == 1)[0]
    assert trk.t_s[first] - trk.t_s[first - 1] > 1150.0
    # the second segment alone gives the same values: no state crossed the hole
    after = df[df.timestamp > START + pd.Timedelta(seconds=t1)]
    alone = track.observations(after, to_tas=to_tas)
    part = trk.segment == 1
    for name in ("h_m", "rocd_mps", "tas_mps", "dv_dt", "rocd_sd_mps"):
        np.testing.assert_allclose(getattr(trk, name)[part], getattr(alone, name), rtol=0, atol=1e-9, err_msg=name)


def test_all_dirty_cases_at_once(flight):
    samples, _ = flight
    df = adsb.noisy_adsb(samples, start=START, rng=np.random.default_rng(11), mode_s=0.3, dirty=adsb.DIRTY)
    trk = track.observations(df, to_tas=to_tas)
    check_defined(trk)
    for case in ("ground", "repeat", "backward", "nan", "nat"):
        assert skipped_of(trk, df.attrs["dirty"][case][0]), case
    assert trk.segment.max() == 1
    assert len(trk) + len(trk.skipped) == len(df)


def test_on_ground_rows_never_kept():
    """onground / on_ground flags, taxi speeds and 'ground' altitudes: skipped; mass_usable never on them."""
    t = np.arange(0.0, 400.0, 4.0)
    ground = t < 100.0
    df = pd.DataFrame({
        "timestamp": START + pd.to_timedelta(t, unit="s"),
        "altitude": np.where(ground, 0.0, 25.0 * np.round((t - 100.0) * 30.0 / 25.0)),
        "groundspeed": np.where(t < 60.0, 15.0, 160.0), "track": 270.0,
        "vertical_rate": np.where(ground, 0.0, 1800.0), "on_ground": ground & (t >= 60.0),  # taxiing: not flagged
    })
    trk = track.observations(df)
    check_defined(trk)
    assert not np.any(df.on_ground.to_numpy()[trk.position]) and trk.position[0] == 25  # t = 100 s
    reasons = {s.label: s.reason for s in trk.skipped}
    assert set(reasons) == set(np.flatnonzero(ground))
    assert all(r.startswith("on ground") for r in reasons.values())
    assert "groundspeed 15 kt < 50 kt" in reasons[0] and reasons[20] == "on ground (on-ground flag)"


def test_non_numeric_and_out_of_range_altitudes():
    t = np.arange(0.0, 200.0, 5.0)
    alt = (10000.0 + 25.0 * np.round(t * 40.0 / 25.0)).astype(object)
    alt[3], alt[7], alt[9] = "N/A", "ground", 99999.0
    df = pd.DataFrame({"timestamp": START + pd.to_timedelta(t, unit="s"), "altitude": alt,
                       "groundspeed": 280.0, "track": 10.0, "vertical_rate": 2400.0}, index=100 + np.arange(len(t)))
    trk = track.observations(df)
    check_defined(trk)
    reasons = {(s.label, s.column): s.reason for s in trk.skipped}
    assert reasons == {(103, "altitude"): "altitude not a number: 'N/A'", (107, "altitude"): "on ground (altitude 'ground')",
                       (109, "altitude"): "altitude out of range: 99999 ft"}
    assert trk.row[0] == 100 and trk.position[0] == 0


def test_timestamps_epoch_seconds_naive_and_strings():
    t = np.arange(0.0, 300.0, 6.0)
    base = dict(altitude=20000.0 + 25.0 * np.round(t * 20.0 / 25.0), groundspeed=300.0, track=0.0, vertical_rate=1200.0)
    ref = track.observations(pd.DataFrame({"timestamp": START + pd.to_timedelta(t, unit="s"), **base}))
    for ts in (START.timestamp() + t, (START + pd.to_timedelta(t, unit="s")).tz_localize(None),
               [str(x) for x in START + pd.to_timedelta(t, unit="s")]):
        trk = track.observations(pd.DataFrame({"timestamp": ts, **base}))
        np.testing.assert_array_equal(trk.timestamp, ref.timestamp)
        np.testing.assert_allclose(trk.h_m, ref.h_m, rtol=0, atol=1e-9)


def test_isolated_rows_between_gaps_are_skipped():
    t = np.concatenate([np.arange(0.0, 120.0, 5.0), [400.0, 404.0], np.arange(700.0, 900.0, 5.0)])
    df = pd.DataFrame({"timestamp": START + pd.to_timedelta(t, unit="s"), "altitude": 30000.0, "groundspeed": 420.0,
                       "track": 90.0, "vertical_rate": 0.0})
    trk = track.observations(df)
    check_defined(trk)
    assert [s.position for s in trk.skipped] == [24, 25]
    assert all("segment of 2 rows between gaps > 60 s" in s.reason for s in trk.skipped)
    assert trk.segment.max() == 1


# ----------------------------------------------------------------------------------------------
# Errors name the column and the row.


def _small(n=30, **cols):
    t = np.arange(n) * 5.0
    base = {"timestamp": START + pd.to_timedelta(t, unit="s"), "altitude": 10000.0 + 25.0 * np.round(t * 20 / 25.0),
            "groundspeed": 250.0, "track": 45.0, "vertical_rate": 1200.0}
    base.update(cols)
    return pd.DataFrame(base)


@pytest.mark.parametrize("column", ["timestamp", "altitude", "groundspeed", "track", "vertical_rate"])
def test_missing_required_column(column):
    with pytest.raises(ValueError, match=f"required column '{column}' is missing"):
        track.observations(_small().drop(columns=[column]))


def test_nothing_usable_names_column_and_row():
    with pytest.raises(ValueError, match=r"column 'altitude', first at position 0 \(label 0\): on ground \(altitude 'ground'\)"):
        track.observations(_small(altitude="ground"))
    with pytest.raises(ValueError, match=r"column 'timestamp', first at position 0 .*timestamp missing"):
        track.observations(_small(timestamp=pd.NaT))
    with pytest.raises(ValueError, match=r"column 'groundspeed', first at position 0 .*groundspeed missing"):
        track.observations(_small(groundspeed=np.nan))
    with pytest.raises(ValueError, match="the data has no row"):
        track.observations(_small().iloc[:0])
    with pytest.raises(ValueError, match=r"column 'None', first at position 0 .*segment of 2 rows"):
        track.observations(_small(n=2))


def test_bad_wind_and_bad_input():
    with pytest.raises(ValueError, match="wind must be"):
        track.observations(_small(), wind=(1.0, 2.0, 3.0))

    def broken(lat, lon, h, t):
        raise KeyError("no wind here")

    with pytest.raises(ValueError, match=r"wind\(lat, lon, h_m, t\) failed at position 0 \(label 0\)"):
        track.observations(_small(), wind=broken)
    with pytest.raises(TypeError, match="DataFrame"):
        track.observations([1, 2, 3])


def test_aliases_and_flight_like_objects():
    """fr24's vertical_speed, readsb's lower-case ias/mach, a traffic-Flight-like .data."""
    df = _small().rename(columns={"vertical_rate": "vertical_speed"}).assign(ias=250.0, mach=0.5, typecode="B738")

    class FlightLike:
        data = df

    trk = track.observations(FlightLike(), to_tas=to_tas)
    assert trk.typecode == "B738" and set(trk.airspeed_source) == {"IAS"}
    np.testing.assert_allclose(trk.cas_mps, 250.0 * KT)
    np.testing.assert_allclose(trk.mach, 0.5)
    np.testing.assert_allclose(trk.vertical_rate_mps, 1200.0 * FPM)


# ----------------------------------------------------------------------------------------------
# The smoother's accuracy (truth: the synthetic flight; ADS-B with 25 ft altitudes, vertical rates with
# noise sd 100 ft/min in 64 ft/min steps, 1-10 s samples).


def test_constant_climb_rates_within_tolerance():
    """A climb at 2,000 ft/min and dTAS/dt = 0.3 m/s^2 (TAS from Mode S), 10 min, 5 seeds: smoothed
    rates within 25 ft/min and 0.015 m/s^2 RMS, and 75 ft/min / 0.04 m/s^2 at worst 30 s away from
    the ends (at the ends the smoother has one side only). Measured (means): 20 ft/min and 0.011
    m/s^2 RMS, 53 ft/min and 0.026 m/s^2 at worst."""
    t = np.arange(0.0, 600.0)
    samples = {"t_s": t, "h_m": 2000.0 + 2000.0 * FPM * t, "vtas": 120.0 + 0.3 * t, "rocd_mps": np.full_like(t, 2000.0 * FPM)}
    got = []
    for seed in range(5):
        df = adsb.noisy_adsb(samples, start=START, rng=np.random.default_rng(seed), mode_s=1.0)
        trk = track.observations(df)
        inner = (trk.t_s > 30.0) & (trk.t_s < trk.t_s[-1] - 30.0)
        e_r, e_v = (trk.rocd_mps - 2000.0 * FPM) / FPM, trk.dv_dt - 0.3
        got.append((rms(e_r), rms(e_v), np.abs(e_r[inner]).max(), np.abs(e_v[inner]).max()))
        assert got[-1][0] < 25.0 and got[-1][1] < 0.015, got[-1]
        assert got[-1][2] < 75.0 and got[-1][3] < 0.04, got[-1]
        assert rms(trk.h_m - truth_at(samples, trk, "h_m")) < 2.5
    print("rocd, dv RMS; rocd, dv max inside:", np.round(np.mean(got, axis=0), 4))


def _errors(samples, names, trk, phases, steady_s=0.0):
    """RMS errors (rocd [ft/min], dTAS/dt [m/s^2], h [m], TAS [m/s]) over the rows in `phases` farther
    than steady_s [s] from a change of phase."""
    t = (pd.to_datetime(trk.timestamp, utc=True) - START).total_seconds().to_numpy()
    phase = names[np.clip(np.searchsorted(samples["t_s"], t), 0, len(names) - 1)]
    changes = samples["t_s"][1:][names[1:] != names[:-1]]
    far = np.min(np.abs(t[:, None] - changes[None, :]), axis=1) > steady_s
    sel = np.isin(phase, phases) & far
    e_r = (trk.rocd_mps - truth_at(samples, trk, "rocd_mps"))[sel] / FPM
    e_v = (trk.dv_dt - truth_at(samples, trk, "dv_dt"))[sel]
    e_h = (trk.h_m - truth_at(samples, trk, "h_m"))[sel]
    e_tas = (trk.tas_mps - truth_at(samples, trk, "vtas"))[sel]
    return rms(e_r), rms(e_v), rms(e_h), rms(e_tas)


CLIMB = ("climb250", "accel", "climb300", "climbM")
DESCENT = ("descM", "desc290", "decel", "desc250")
#: RMS tolerances (rocd [ft/min], dTAS/dt [m/s^2], h [m], TAS [m/s]): over whole climbs or descents
#: (level-offs, accelerations and crossovers included) and 60 s away from any change of phase.
#: Measured (5 seeds, means): see the test's docstring.
TOL_ALL = (55.0, 0.04, 2.5, 1.0)
TOL_STEADY = (30.0, 0.015, 2.0, 1.0)


@pytest.mark.parametrize("phases", [CLIMB, DESCENT], ids=["climb", "descent"])
@pytest.mark.parametrize("mode_s", [1.0, 0.0], ids=["modeS", "groundspeed"])
def test_smoother_accuracy_on_climbs_and_descents(flight, phases, mode_s):
    """RMS errors over the climb or the descent of the synthetic flight (5 seeds) within TOL_ALL, and
    within TOL_STEADY 60 s away from changes of phase. Measured (mean of 5 seeds, whole / steady):
    rocd 36-40 / 19-20 ft/min, dTAS/dt 0.016-0.031 / 0.010-0.011 m/s^2, h 1.3-1.5 m,
    TAS 0.14-0.24 m/s (from Mode S TAS, or from the groundspeed: no wind here)."""
    samples, names = flight
    got = []
    for seed in range(5):
        df = adsb.noisy_adsb(samples, start=START, rng=np.random.default_rng(100 + seed), mode_s=mode_s)
        trk = track.observations(df, to_tas=to_tas)
        check_defined(trk)
        whole, steady = _errors(samples, names, trk, phases), _errors(samples, names, trk, phases, 60.0)
        got.append(whole + steady)
        assert all(e < tol for e, tol in zip(whole, TOL_ALL)), (seed, whole)
        assert all(e < tol for e, tol in zip(steady, TOL_STEADY)), (seed, steady)
    print("whole rocd, dv, h, tas; steady rocd, dv, h, tas:", np.round(np.mean(got, axis=0), 4))


def test_smoother_sd_is_honest(flight):
    """The smoothed sd's describe the errors: about 95% of the rows within 2 sd (rocd, in steady phases)."""
    samples, names = flight
    df = adsb.noisy_adsb(samples, start=START, rng=np.random.default_rng(2), mode_s=1.0)
    trk = track.observations(df, to_tas=to_tas, vr_sd_fpm=100.0)
    e = np.abs(trk.rocd_mps - truth_at(samples, trk, "rocd_mps")) / trk.rocd_sd_mps
    assert 0.85 < np.mean(e < 2.0) <= 1.0


def test_outliers_gated(flight):
    """Altitude spikes of 1,000 ft on single rows are left out (flagged) and do not move the rate."""
    samples, _ = flight
    df = adsb.noisy_adsb(samples, start=START, rng=np.random.default_rng(4), mode_s=1.0)
    clean = track.observations(df, to_tas=to_tas)
    spikes = np.arange(50, len(df) - 50, 97)
    df.loc[spikes, "altitude"] = df.loc[spikes, "altitude"] + 1000.0
    trk = track.observations(df, to_tas=to_tas)
    assert set(np.flatnonzero(trk.flags["h_outlier"])) == set(spikes)
    assert not trk.flags["mass_usable"][spikes].any()
    assert rms(trk.rocd_mps - clean.rocd_mps) / FPM < 5.0


# ----------------------------------------------------------------------------------------------
# Climb and descent windows, constant-speed segments.


def _phase_span(samples, names, phase, lo_ft=None, hi_ft=None):
    """(t0, t1) [s] of a phase of the synthetic flight, optionally within altitudes [ft]."""
    sel = names == phase
    if lo_ft is not None:
        sel &= samples["h_m"] >= lo_ft * FT
    if hi_ft is not None:
        sel &= samples["h_m"] <= hi_ft * FT
    t = samples["t_s"][sel]
    return t[0], t[-1]


def _abs_t(trk, i):
    return (pd.Timestamp(trk.timestamp[i]).tz_convert("UTC") - START).total_seconds()


@pytest.fixture(scope="module")
def observed(flight):
    samples, _ = flight
    df = adsb.noisy_adsb(samples, start=START, rng=np.random.default_rng(21), mode_s=1.0)
    return track.observations(df, to_tas=to_tas)


def test_climb_and_descent_windows(flight, observed):
    """One climb window (from 1,000 ft above the first altitude to the level-off at FL350) and one
    descent window (from the top of descent to 1,000 ft above the last altitude), within 20 s."""
    samples, names = flight
    trk = observed
    (climb,), (descent,) = track.climb_windows(trk), track.descent_windows(trk)
    truth = samples["t_s"][(samples["rocd_mps"] > 500 * FPM) & (samples["h_m"] > 2500 * FT)]
    assert abs(_abs_t(trk, climb.start) - truth[0]) < 20 and abs(_abs_t(trk, climb.stop - 1) - truth[-1]) < 20
    truth = samples["t_s"][(samples["rocd_mps"] < -500 * FPM) & (samples["h_m"] > 4000 * FT)]
    assert abs(_abs_t(trk, descent.start) - truth[0]) < 20 and abs(_abs_t(trk, descent.stop - 1) - truth[-1]) < 20
    assert np.all(trk.h_m[climb.start:climb.stop] > 2400 * FT) and np.all(trk.h_m[descent.start:descent.stop] > 3900 * FT)
    # longer minimum durations or higher rates select less
    assert track.climb_windows(trk, min_rocd_fpm=3000.0) == []
    assert track.descent_windows(trk, min_duration_s=4000.0) == []


#: The constant-speed phases of PROFILE: (phase, kind, value, altitudes [ft] the window keeps).
EXPECTED_SEGMENTS = [
    ("climb250", "CAS", 250.0, "climb", (2500.0, None)),
    ("climb300", "CAS", 300.0, "climb", (None, None)),
    ("climbM", "Mach", 0.78, "climb", (None, None)),
    ("descM", "Mach", 0.78, "descent", (None, None)),
    ("desc290", "CAS", 290.0, "descent", (None, None)),
    ("desc250", "CAS", 250.0, "descent", (4000.0, None)),
]


def _check_segments(segs, samples, names, trk, value_tol, time_tol):
    assert [(s.kind, s.phase) for s in segs] == [(e[1], e[3]) for e in EXPECTED_SEGMENTS], segs
    for s, (phase, kind, value, _, (lo, hi)) in zip(segs, EXPECTED_SEGMENTS):
        t0, t1 = _phase_span(samples, names, phase, lo, hi)
        assert abs(s.value - value) < value_tol[kind], (s, value)
        assert abs(_abs_t(trk, s.start) - t0) < time_tol and abs(_abs_t(trk, s.stop - 1) - t1) < time_tol, (s, t0, t1)
        assert s.t0_s == trk.t_s[s.start] and s.t1_s == trk.t_s[s.stop - 1] and s.h0_m == trk.h_m[s.start]


def test_speed_segments_from_smoothed_speeds(flight, observed):
    """The six constant-speed phases of the profile, in order, values within 1 kt / 0.003 and times
    within 40 s (measured: within 0.5 kt / 0.001 and ~10-30 s: the crossovers are gradual)."""
    samples, names = flight
    segs = track.speed_segments(observed)
    _check_segments(segs, samples, names, observed, {"CAS": 1.0, "Mach": 0.003}, 40.0)


def test_speed_segments_from_observed_ias_and_mach(flight):
    """Without to_tas, the observed (Mode S) IAS and Mach give the same segments (values within 1.5 kt
    / 0.004, times within 60 s); TAS is then from the TAS field only."""
    samples, names = flight
    df = adsb.noisy_adsb(samples, start=START, rng=np.random.default_rng(22), mode_s=1.0)
    trk = track.observations(df)
    assert np.isnan(trk.cas_smooth_mps).all() and set(trk.airspeed_source) == {"TAS"}
    segs = track.speed_segments(trk)
    _check_segments(segs, samples, names, trk, {"CAS": 1.5, "Mach": 0.004}, 60.0)


def test_speed_segments_tolerances(observed):
    """Tighter tolerances or longer durations: fewer segments, never others."""
    tight = track.speed_segments(observed, cas_tol_kt=0.2, mach_tol=0.0005)
    assert len(tight) <= 6 and all(s.stop - s.start <= 1000 for s in tight)
    assert len(track.speed_segments(observed, min_duration_s=400.0)) == 2  # climb300 (548 s) and desc290 (477 s)


# ----------------------------------------------------------------------------------------------
# Airspeed sources and wind.


WIND = (-20.0, -15.0)  # east, north [m/s]: 25 m/s from the north-east, a headwind on the track of 60 deg


@pytest.fixture(scope="module")
def windy():
    samples, names = synthetic_flight(wind=WIND)
    return samples, names, adsb.noisy_adsb(samples, start=START, rng=np.random.default_rng(31))


def test_groundspeed_and_wind_give_tas(windy):
    samples, _, df = windy
    trk = track.observations(df, wind=WIND)
    check_defined(trk)
    assert set(trk.airspeed_source) == {"groundspeed+wind"} and trk.flags["mass_usable"].all()
    assert rms(trk.tas_mps - truth_at(samples, trk, "vtas")) < 1.0
    np.testing.assert_array_equal(trk.wind_east_mps, WIND[0])
    seen = []

    def field(lat, lon, h_m, t):
        seen.append((lat, lon, h_m, t))
        return WIND

    same = track.observations(df, wind=field)
    np.testing.assert_allclose(same.tas_mps, trk.tas_mps, rtol=0, atol=1e-12)
    lat, lon, h, t = seen[0]
    assert isinstance(t, pd.Timestamp) and str(t.tz) == "UTC" and abs(lat - 43.63) < 0.01 and h > 0


def test_without_wind_tas_is_groundspeed_and_says_so(windy):
    samples, _, df = windy
    trk = track.observations(df)
    assert set(trk.airspeed_source) == {"groundspeed"} and not trk.flags["mass_usable"].any()
    assert "TAS = groundspeed" in trk.airspeed_note
    assert rms(trk.tas_mps - truth_at(samples, trk, "ground_speed")) < 1.0
    assert rms(trk.tas_mps - truth_at(samples, trk, "vtas")) > 10.0  # the wind, as documented


def test_airspeed_runs_do_not_smooth_the_wind_into_dv_dt(windy):
    """Mode S on the first half only, no wind given: the TAS run then the groundspeed run are smoothed
    apart, so the 20+ m/s jump between them is not an acceleration."""
    samples, names, _ = windy
    df = adsb.noisy_adsb(samples, start=START, rng=np.random.default_rng(32), mode_s=1.0)
    half = len(df) // 2
    df.loc[half:, ["TAS", "IAS", "Mach"]] = np.nan
    trk = track.observations(df, to_tas=to_tas)
    src = trk.airspeed_source
    assert set(src[: half - 20]) == {"TAS"} and set(src[half + 20:]) == {"groundspeed"}
    jump = np.flatnonzero(src[1:] != src[:-1])
    assert len(jump) == 1
    assert np.abs(trk.dv_dt - truth_at(samples, trk, "dv_dt")).max() < 0.25  # the accelerations' transients


def test_airspeed_priority_and_conversion():
    """TAS, then CAS, then IAS, then Mach; CAS/IAS/Mach need to_tas; rows between measurements are held,
    and after the last one for extrapolate_s (10 s)."""
    t = np.arange(0.0, 300.0, 5.0)
    n = len(t)
    h_ft = 30000.0
    tas_kt = float(to_tas("Mach", 0.7, h_ft * FT)) / KT
    cas_kt = float(tas_to_cas(np.array(tas_kt * KT), h_ft * FT)) / KT
    cols = {"TAS": np.full(n, np.nan), "CAS": np.full(n, np.nan), "IAS": np.full(n, np.nan), "Mach": np.full(n, np.nan)}
    cols["TAS"][0:15], cols["CAS"][10:30], cols["IAS"][25:45], cols["Mach"][40:55] = tas_kt, cas_kt, cas_kt, 0.7
    df = _small(n=n, altitude=h_ft, vertical_rate=0.0, groundspeed=380.0, **cols)
    trk = track.observations(df, to_tas=to_tas)
    assert list(trk.airspeed_source[[0, 14, 15, 29, 30, 44, 45, 54, 58]]) == [
        "TAS", "TAS", "CAS", "CAS", "IAS", "IAS", "Mach", "Mach", "Mach"]
    # 5 and 10 s after the last Mach: held; 15-25 s after (> extrapolate_s): the groundspeed less its
    # offset from the Machs, not mass_usable (without a wind its rate is the groundspeed's)
    assert trk.flags["airspeed_held"][55:57].all() and not trk.flags["airspeed_held"][:55].any()
    far = trk.flags["airspeed_extrapolated"]
    assert far[57:].all() and not far[:57].any() and not trk.flags["airspeed_held"][57:].any()
    assert trk.flags["mass_usable"][:57].all() and not trk.flags["mass_usable"][57:].any()
    np.testing.assert_allclose(trk.tas_mps, tas_kt * KT, rtol=0, atol=0.01)
    np.testing.assert_allclose(trk.cas_smooth_mps, cas_kt * KT, rtol=0, atol=0.01)
    np.testing.assert_allclose(trk.mach_smooth, 0.7, rtol=0, atol=1e-4)
    plain = track.observations(df)  # no to_tas: TAS where observed, groundspeed far from it
    assert set(plain.airspeed_source[:15]) == {"TAS"} and "not converted (no to_tas)" in plain.airspeed_note


# ----------------------------------------------------------------------------------------------
# traffic's sample files (FlightRadar24 with EMS/Mode S fields, readsb with "ground" altitudes), read
# with json and pandas (badatp.testing.samples): skipped where traffic's samples are not on this machine.


SAMPLES = samples.samples_dir()
needs_samples = pytest.mark.skipif(SAMPLES is None, reason="traffic's sample files not found (no traffic installed)")
read_fr24, read_readsb = samples.read_fr24, samples.read_readsb


def _reasons(trk):
    return pd.Series([s.reason.split(":")[0].split(" (")[0] for s in trk.skipped]).value_counts().to_dict()


@needs_samples
def test_fr24_thy9bp_full_flight_with_mode_s():
    """THY9BP (B738, LTFM-ENGM): taxi rows out, EMS records merged with the positions of the same
    second, TAS mostly from Mode S, one climb to FL367 and one descent, 250 and ~300 kt CAS climbs."""
    df = read_fr24(SAMPLES / "fr24" / "372355e5.json")
    trk = track.observations(df, to_tas=to_tas)
    check_defined(trk)
    assert trk.typecode == "B738"
    reasons = _reasons(trk)
    assert reasons["repeated timestamp"] > 300 and reasons["on ground"] > 50
    assert np.all(trk.groundspeed_mps[np.isfinite(trk.groundspeed_mps)] >= 50 * KT)
    assert np.mean(np.isin(trk.airspeed_source, ["TAS", "IAS", "Mach"])) > 0.9
    (climb,), (descent,) = track.climb_windows(trk), track.descent_windows(trk)
    assert trk.h_m[climb.start] < 3000 * FT and trk.h_m[climb.stop - 1] > 35000 * FT
    assert trk.h_m[descent.start] > 35000 * FT and trk.h_m[descent.stop - 1] < 3000 * FT
    # smoothed CAS / Mach (from the smoothed TAS) against the reported IAS / Mach: a few glitches apart
    obs, obs_m = np.isfinite(trk.cas_mps), np.isfinite(trk.mach)
    assert np.median(np.abs(trk.cas_smooth_mps - trk.cas_mps)[obs]) / KT < 3.0
    assert np.nanmedian(np.abs(trk.mach_smooth - trk.mach)[obs_m]) < 0.005  # (NaN where TAS = groundspeed)
    assert rms((trk.rocd_mps - trk.vertical_rate_mps)[np.isfinite(trk.vertical_rate_mps)]) / FPM < 150.0
    segs = [s for s in track.speed_segments(trk) if s.phase == "climb" and s.kind == "CAS"]
    assert any(abs(s.value - 250.0) < 5.0 and s.h1_m < 11000 * FT for s in segs), segs
    assert any(abs(s.value - 302.0) < 5.0 and s.h0_m > 10000 * FT for s in segs), segs


@needs_samples
def test_fr24_spar19_sparse_positions():
    """SPAR19 (B737): positions thinned to ~60-70 s in cruise: with the default 60 s gap, many segments and
    isolated rows skipped; with gap_s=120, a few segments; both clean."""
    df = read_fr24(SAMPLES / "fr24" / "2ce4f83f.json")
    many = track.observations(df, to_tas=to_tas)
    few = track.observations(df, to_tas=to_tas, gap_s=120.0)
    check_defined(many)
    check_defined(few)
    assert many.segment.max() > 20 and few.segment.max() < 6
    assert any(r.startswith("segment of 1 rows") for r in _reasons(many))
    assert len(track.climb_windows(few)) >= 1 and len(track.descent_windows(few)) >= 1


@needs_samples
def test_readsb_ground_strings_and_legs():
    """readsb trace of N899DN (B739), several legs: the 394 "ground" altitudes are skipped as on ground,
    the legs are segments, TAS = groundspeed (Mode S on a few rows only) and says so."""
    df = read_readsb(SAMPLES / "readsb" / "trace_full_ac671b.json")
    ground = df.index[df["altitude"].astype(str) == "ground"]
    trk = track.observations(df, to_tas=to_tas)
    check_defined(trk)
    skipped = {s.label: s for s in trk.skipped}
    assert len(ground) == 394 and all(skipped[i].reason == "on ground (altitude 'ground')" for i in ground)
    assert trk.segment.max() >= 3 and "TAS = groundspeed" in trk.airspeed_note
    assert len(track.climb_windows(trk)) >= 3 and len(track.descent_windows(trk)) >= 3
    assert np.isnan(trk.cas_smooth_mps[trk.airspeed_source == "groundspeed"]).all()


# ----------------------------------------------------------------------------------------------
# Round trip through a badatp prediction (the compiled module: skipped without it).


def _badatp_core():
    try:
        import badatp
    except ImportError:
        return None
    return badatp if hasattr(badatp, "Database") and hasattr(badatp, "cas_to_tas") else None


@pytest.mark.skipif(_badatp_core() is None, reason="badatp's compiled module is not installed")
def test_round_trip_through_a_badatp_prediction():
    """A306, FL350, 800 NM, as noisy ADS-B with all the dirty cases and Mode S on 30% of the rows, then
    observations with badatp's atmosphere: the dirty rows skipped, rates and TAS close to the
    prediction's, and its 300 kt / M0.79 climb and 280 kt descent found."""
    badatp = _badatp_core()
    pred = badatp.Database().load("A306").predict(cruise_fl=350, distance_nm=800)
    s = pred.samples
    df = adsb.noisy_adsb(s, start=START, rng=np.random.default_rng(3), mode_s=0.3, dirty=adsb.DIRTY, typecode="A306")

    def core_tas(kind, value, h_m):
        return badatp.cas_to_tas(value, h_m) if kind == "CAS" else badatp.mach_to_tas(value, h_m)

    trk = track.observations(df, to_tas=core_tas)
    check_defined(trk)
    for case in ("ground", "repeat", "backward", "nan", "nat"):
        assert skipped_of(trk, df.attrs["dirty"][case][0]), case
    assert skipped_of(trk, 0)[0].reason == "on ground (on-ground flag)"  # the take-off point
    assert trk.typecode == "A306" and trk.segment.max() == 1
    e_r = (trk.rocd_mps - truth_at(s, trk, "rocd_mps")) / FPM
    assert rms(e_r) < 120.0  # BADA's steps of rate (acceleration legs, flaps) are sharp
    assert np.median(np.abs(trk.tas_mps - truth_at(s, trk, "vtas"))) < 0.5
    segs = [(g.phase, g.kind, round(g.value, 2)) for g in track.speed_segments(trk) if g.t1_s - g.t0_s > 150]
    assert ("climb", "CAS", 300.0) in [(p, k, round(v)) for p, k, v in segs if k == "CAS"], segs
    assert any(p == "climb" and k == "Mach" and abs(v - 0.79) < 0.003 for p, k, v in segs), segs
    assert any(p == "descent" and k == "CAS" and abs(v - 280.0) < 1.0 for p, k, v in segs), segs


def test_unconvertible_airspeeds():
    """CAS/Mach without to_tas do not count as a speed; a to_tas giving NaN falls back on the
    groundspeed; with no groundspeed either, a ValueError names the column and the rows."""
    df = _small(CAS=250.0, Mach=0.5)
    df.loc[5:8, "groundspeed"] = np.nan
    trk = track.observations(df)
    assert [s.position for s in trk.skipped] == [5, 6, 7, 8] and all("no speed" in s.reason for s in trk.skipped)
    nan_tas = track.observations(df.assign(groundspeed=250.0), to_tas=lambda kind, v, h: np.full_like(v, np.nan))
    assert set(nan_tas.airspeed_source) == {"groundspeed"}
    check_defined(nan_tas)
    with pytest.raises(ValueError, match=r"column 'groundspeed', first at position 0 \(label 0\): no speed left in "
                                         r"its segment \(positions 0 to 29, 30 rows\): groundspeed missing, its airspeed"):
        track.observations(df.assign(groundspeed=np.nan), to_tas=lambda kind, v, h: np.full_like(v, np.nan))


# Fails when: a run of groundspeed rows whose groundspeeds are all gross errors (_hampel) is smoothed
# on its own (before: ValueError "no airspeed (to_tas gave NaN) and column 'groundspeed' missing from
# position 0 to 0", raised on TP2M__'s synthetic 300 NM flight, see test_traffic.py), or is dropped.
def test_groundspeed_run_with_only_gross_errors_joins_its_airspeed_neighbours():
    """Row 0 is 65 s (> hold_s) before the first TAS, a one-row groundspeed run, and its 100 kt among
    250 kt is a gross error: nothing of its own is left to smooth, it is held from the TAS rows (source
    TAS, flag airspeed_held), not skipped and not an error."""
    df = _small(n=40)
    df.loc[0, "groundspeed"] = 100.0
    df["TAS"] = np.where(np.arange(40) >= 13, 260.0, np.nan)
    trk = track.observations(df)
    check_defined(trk)
    assert trk.position[0] == 0 and trk.skipped == []
    assert trk.airspeed_source[0] == "TAS" and trk.flags["airspeed_held"][0]
    assert set(trk.airspeed_source) == {"TAS"}
    np.testing.assert_allclose(trk.tas_mps, 260.0 * KT, atol=0.05)


# Fails when: a segment without any speed measurement left raises for the whole flight (the other
# segment has speeds), or is kept (its TAS would be a NaN or a made-up value).
def test_segment_without_any_speed_is_skipped_with_its_reason():
    """Two segments (a 100 s gap): the second has only a Mach, which to_tas cannot convert (NaN), and
    no groundspeed: its rows are skipped, named in Track.skipped, and the first segment is kept."""
    df = pd.concat([_small(n=30), _small(n=20)], ignore_index=True)
    df.loc[30:, "timestamp"] = df.loc[30:, "timestamp"] + pd.Timedelta(seconds=245.0)
    df.loc[30:, "groundspeed"] = np.nan
    df["Mach"] = np.where(df.index >= 30, 0.6, np.nan)
    trk = track.observations(df, to_tas=lambda kind, v, h: np.full_like(v, np.nan))
    check_defined(trk)
    assert list(trk.position) == list(range(30)) and set(trk.segment) == {0}
    assert [s.position for s in trk.skipped] == list(range(30, 50))
    assert all(s.column == "groundspeed" and s.reason.startswith("no speed left in its segment (positions 30 to 49, "
               "20 rows): groundspeed missing, its airspeed") for s in trk.skipped)


def test_no_vertical_rate_values():
    """A vertical_rate column with no value: the altitude alone gives the rate (flagged)."""
    trk = track.observations(_small(n=60, vertical_rate=np.nan))
    check_defined(trk)
    assert trk.flags["no_vertical_rate"].all()
    assert rms(trk.rocd_mps[10:-10] / FPM - 1200.0) < 60.0


def test_traffic_flights_directly():
    """traffic's own Flight objects (where traffic is importable): the same observations as from the files."""
    pytest.importorskip("traffic")
    from traffic.data.samples import fr24, landing_denver

    flight = fr24.flight("372355e5")
    trk = track.observations(flight, to_tas=to_tas)
    check_defined(trk)
    mine = track.observations(read_fr24(SAMPLES / "fr24" / "372355e5.json"), to_tas=to_tas)
    np.testing.assert_array_equal(trk.timestamp, mine.timestamp)
    np.testing.assert_allclose(trk.tas_mps, mine.tas_mps, rtol=0, atol=1e-9)
    denver = track.observations(landing_denver, to_tas=to_tas)
    check_defined(denver)
    assert sum(s.reason == "on ground (altitude 'ground')" for s in denver.skipped) == 394


# Fails when: the range gates of AIRSPEED_RANGE or the Hampel identifier of the groundspeeds are
# removed (the smoothed TAS follows the glitches down to ~30 m/s).
def test_gross_errors_of_the_speed_fields_are_left_out():
    """FlightRadar24's cruise of THY9BP carries a Mach of 0.100 in about every other EMS record and
    groundspeeds of 50 kt at FL380: a cruise at M0.78 with such records keeps its TAS."""
    rng = np.random.default_rng(7)
    t = np.cumsum(rng.uniform(5.0, 20.0, 200))
    h_ft = np.full(len(t), 38000.0)
    tas_true = float(to_tas("Mach", np.array([0.78]), np.array([38000 * FT]))[0])
    mach = np.where(rng.random(len(t)) < 0.45, 0.100, 0.78)
    gs = np.where(rng.random(len(t)) < 0.3, 50.0, tas_true / KT - 10.0)
    df = pd.DataFrame({"timestamp": pd.to_datetime(1.7e9 + t, unit="s", utc=True), "altitude": h_ft,
                       "groundspeed": gs, "track": 90.0, "vertical_rate": 0.0, "Mach": mach})
    trk = track.observations(df, to_tas=to_tas)
    check_defined(trk)
    assert np.max(np.abs(trk.tas_mps - tas_true)) < 1.0
    assert np.all(trk.airspeed_source == "Mach")


def _take_off(n=60, seed=3):
    """A take-off's acceleration at the start of a track: TAS 125 kt accelerating to 175 kt in 60 s
    (0.43 m/s^2), then steady; groundspeeds 10 kt more (a tailwind on the track of 45 deg) with noise
    0.5 kt, rounded to 1 kt. (DataFrame, true TAS [kt], the wind (east, north) [m/s])."""
    t = np.arange(n) * 5.0
    tas_kt = np.minimum(125.0 + 50.0 * t / 60.0, 175.0)
    gs = np.round(tas_kt + 10.0 + np.random.default_rng(seed).normal(0.0, 0.5, n))
    wind = (10.0 * KT * np.sin(np.radians(45.0)), 10.0 * KT * np.cos(np.radians(45.0)))
    return _small(n=n, groundspeed=gs), tas_kt, wind


# Fails when: _hampel() compares each speed with the median of its window only (main until this test:
# at the start of a track the window is one-sided, its median the steady speed after the acceleration,
# and the take-off's first 8 groundspeeds, 125-155 kt against 185, were gross errors, the TAS held
# backward over them); or when the trend lets gross errors through.
def test_take_off_groundspeeds_are_not_gross_errors():
    """The take-off's groundspeeds are all kept (no row held: each has its measurement), TAS within
    1 m/s RMS of the truth; gross errors of 55 kt in the acceleration (one at the second row) and in the
    steady part are still left out."""
    df, tas_kt, wind = _take_off()
    trk = track.observations(df, wind=wind)
    check_defined(trk)
    assert not trk.flags["airspeed_held"].any() and set(trk.airspeed_source) == {"groundspeed+wind"}
    assert rms(trk.tas_mps - tas_kt * KT) < 1.0
    bad = [1, 4, 5, 30, 31, 45]
    df.loc[bad, "groundspeed"] = 55.0
    dirty = track.observations(df, wind=wind)
    check_defined(dirty)
    assert list(np.flatnonzero(dirty.flags["airspeed_held"])) == bad
    assert rms(dirty.tas_mps - tas_kt * KT) < 1.0


# Fails when: the rows before the first airspeed (within hold_s of it) have their TAS held backward
# from it however far (main until this test: 175 kt over the whole acceleration from 125 kt, and those
# rows mass_usable), or when held rows far from their measurement stay mass_usable.
def test_take_off_before_the_first_airspeed_follows_the_groundspeed():
    """TAS from 70 s on only: rows 0-1 (> hold_s before it) are groundspeed rows; rows 2-11 (10-60 s
    before it, > extrapolate_s) are measured by their groundspeed less its offset from the TAS rows
    (the 10 kt tailwind held, not the airspeed: flag airspeed_extrapolated), not mass_usable without a
    wind (their rate is the groundspeed's), mass_usable with one; rows 12-13 (<= 10 s) are held. Where such
    a row has no groundspeed left (gross errors), it is held and not mass_usable."""
    df, tas_kt, wind = _take_off()
    df["TAS"] = np.where(np.arange(len(df)) >= 14, tas_kt, np.nan)
    trk = track.observations(df)
    check_defined(trk)
    f = trk.flags
    assert list(trk.airspeed_source[:3]) == ["groundspeed", "groundspeed", "TAS"] and set(trk.airspeed_source[2:]) == {"TAS"}
    assert list(np.flatnonzero(f["airspeed_extrapolated"])) == list(range(2, 12))
    assert list(np.flatnonzero(f["airspeed_held"])) == [12, 13]
    assert not f["mass_usable"][:12].any() and f["mass_usable"][12:].all()
    assert f["airspeed_from_groundspeed"][:12].all() and not f["airspeed_from_groundspeed"][12:].any()
    assert np.abs(trk.tas_mps[2:] - tas_kt[2:] * KT).max() < 1.5  # (held backward: up to 23 m/s)
    assert np.mean(trk.dv_dt[2:10]) > 0.3  # 0.43 m/s^2 (held: 0)
    windy = track.observations(df, wind=wind)
    assert windy.airspeed_source[0] == "groundspeed+wind" and windy.flags["mass_usable"].all()
    assert np.abs(windy.tas_mps[2:] - tas_kt[2:] * KT).max() < 2.5  # (sd 1.5 m/s: the corner at 60 s rounder)
    df.loc[5:7, "groundspeed"] = 55.0  # gross errors
    gaps = track.observations(df)
    assert list(np.flatnonzero(gaps.flags["airspeed_held"])) == [5, 6, 7, 12, 13]
    assert not gaps.flags["mass_usable"][:12].any() and gaps.flags["airspeed_extrapolated"][5:8].all()


# Fails when: the trend of _on_trend() lets FlightRadar24's groundspeeds of 50 kt through where they are
# the only speed.
def test_gross_groundspeeds_left_out_without_airspeed():
    """A cruise as THY9BP's in test_gross_errors_of_the_speed_fields_are_left_out, groundspeeds only, 20 %
    of them 50 kt: all left out (held), the TAS (= groundspeed) kept. (With 30 %, some windows of
    ±HAMPEL_HALF_S hold as many errors as good values, where no median tells them apart: main's
    identifier then misses some, and the trend lets no more through.)"""
    rng = np.random.default_rng(7)
    t = np.cumsum(rng.uniform(5.0, 20.0, 200))
    gs_true = 440.0
    gs = np.where(rng.random(len(t)) < 0.2, 50.0, gs_true)
    df = pd.DataFrame({"timestamp": pd.to_datetime(1.7e9 + t, unit="s", utc=True), "altitude": 38000.0,
                       "groundspeed": gs, "track": 90.0, "vertical_rate": 0.0})
    trk = track.observations(df)
    check_defined(trk)
    np.testing.assert_array_equal(trk.flags["airspeed_held"], gs == 50.0)
    assert np.max(np.abs(trk.tas_mps - gs_true * KT)) < 1.0


# Fails when: the offset of the groundspeeds from the airspeeds is taken from groundspeeds that are
# mostly gross errors (FlightRadar24's THY9BP: 50 kt at FL380 on most rows of a stretch of its cruise,
# which no median finds), and so puts TAS of 300-430 m/s after its last Mach.
def test_no_offset_from_disagreeing_groundspeeds():
    """A cruise at M0.78 with the Mach until 600 s and groundspeeds of 50 kt on 60 % of the rows: after
    the last Mach the rows (> extrapolate_s) are extrapolated but the groundspeeds at the Machs disagree,
    so there is no offset: their TAS is held, and they are not mass_usable."""
    rng = np.random.default_rng(11)
    t = np.arange(0.0, 800.0, 5.0)
    tas_true = float(to_tas("Mach", np.array([0.78]), np.array([38000 * FT]))[0])
    gs = np.where(rng.random(len(t)) < 0.6, 50.0, np.round(tas_true / KT - 10.0))
    df = pd.DataFrame({"timestamp": pd.to_datetime(1.7e9 + t, unit="s", utc=True), "altitude": 38000.0,
                       "groundspeed": gs, "track": 90.0, "vertical_rate": 0.0, "Mach": np.where(t <= 600.0, 0.78, np.nan)})
    trk = track.observations(df, to_tas=to_tas)
    check_defined(trk)
    run = (trk.t_s > 610.0) & (trk.airspeed_source == "Mach")
    assert run.sum() >= 10 and trk.flags["airspeed_extrapolated"][run].all() and trk.flags["airspeed_held"][run].all()
    assert not trk.flags["mass_usable"][run].any() and np.abs(trk.tas_mps[run] - tas_true).max() < 0.5


# Fails when: a groundspeed run with no measurement left between two airspeed runs is joined to them
# (_join_empty_runs) and its rows, interpolated by the smoother over 300 s, stay mass_usable (flagged
# airspeed_held but not airspeed_extrapolated: before, every row of the cruise was mass_usable).
def test_tas_held_farther_than_hold_s_from_an_airspeed_is_not_mass_usable():
    """A cruise with a TAS every 5 s, but from 100 to 400 s no groundspeed and a TAS out of AIRSPEED_RANGE
    (kept rows with no speed measurement): their TAS is held between the airspeeds at 100 and 400 s, and
    those farther than hold_s (60 s) from both are not mass_usable; the held rows within hold_s are."""
    df = _small(n=101, TAS=260.0)
    mid = (df.index > 20) & (df.index < 80)
    df.loc[mid, "groundspeed"], df.loc[mid, "TAS"] = np.nan, 900.0
    trk = track.observations(df)
    check_defined(trk)
    f = trk.flags
    assert trk.skipped == [] and set(trk.airspeed_source) == {"TAS"}
    np.testing.assert_array_equal(f["airspeed_held"], mid)
    assert not f["airspeed_extrapolated"].any()
    far = (trk.t_s > 160.0) & (trk.t_s < 340.0)
    np.testing.assert_array_equal(f["mass_usable"], ~far)
