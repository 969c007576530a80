"""Whole flights: over a distance and on data/flight_plans/eddf-lfpg.json against the C++ core,
the options, weather fields, and errors."""

import json
import subprocess
import sys

import numpy as np
import pytest

import badatp
from conftest import reference, tool

PLAN = badatp.FLIGHT_PLANS_DIR / "eddf-lfpg.json"
TOTALS = ("toc_t", "toc_dist", "tod_t", "tod_dist", "cruise_h", "climb_t", "climb_d", "climb_f", "cruise_t", "cruise_d",
          "cruise_f", "descent_t", "descent_d", "descent_f", "landing_error", "route_distance", "route_builds",
          "route_unsettled", "n")
SAMPLE_COLS = ("t_s", "dist_m", "h_m", "vcas", "vtas", "mass_kg", "fuel_kg", "thrust_N", "fuel_flow_kgps", "phase", "config")


def flight(recs, name):
    tot = next(r for r in recs["flight"] if r[0] == name)
    rows = np.array([[float(x) for x in r[1:]] for r in recs["sample"] if r[0] == name])
    return dict(zip(TOTALS, (float(x) for x in tot[1:]))), rows


def check_equal(p, totals, rows, route=False):
    got = (p.toc.t_s, p.toc.dist_m, p.tod.t_s, p.tod.dist_m, p.cruise_h_m, *p.climb, *p.cruise, *p.descent,
           p.landing_error_m, p.route_distance_m, p.route_builds, p.route_unsettled, len(p))
    assert got == tuple(totals[k] for k in TOTALS)
    for k, col in enumerate(SAMPLE_COLS):
        np.testing.assert_array_equal(p.columns[col], rows[:, k], err_msg=col)
    if route:
        for k, col in enumerate(("lat_deg", "lon_deg", "bank_deg")):
            np.testing.assert_array_equal(p.columns[col], rows[:, len(SAMPLE_COLS) + k], err_msg=col)


def test_predict_on_a_distance_equals_the_cpp_core(ac):
    recs = reference("predict")
    check_equal(ac.predict(cruise_fl=350, distance_nm=500), *flight(recs, "fl350-500nm"))
    p = ac.predict(cruise_fl=330, distance_nm=300, mass_kg=150000, dt=2.0, isa_dev_K=10.0, wind=-15.0,
                   model="pressure-altitude")
    check_equal(p, *flight(recs, "fl330-300nm-m150t-isa10-pa-head15"))


def test_predict_on_a_flight_plan_equals_the_cpp_core(ac):
    recs = reference("plan", str(PLAN))
    p = ac.predict(flight_plan=PLAN)
    check_equal(p, *flight(recs, "plan"), route=True)
    assert p.on_route and [w["name"] for w in p.waypoints] == ["TOBAK", "KOPAG", "RESMI", "VEBEK", "BANOX"]
    assert p.holdings[0]["name"] == "BANOX" and p.holdings[0]["laps"] == 2
    # (its holding's radius settles in more than the two routes of the minimum: Route::settling())
    assert p.route_builds > 2 and not p.route_unsettled and 0 <= p.route_radius_change <= 1e-3
    # The same plan as a dict (and as a str path).
    d = json.loads(PLAN.read_text())
    np.testing.assert_array_equal(ac.predict(flight_plan=d).columns["lat_deg"], p.columns["lat_deg"])
    np.testing.assert_array_equal(ac.predict(flight_plan=str(PLAN)).columns["fuel_kg"], p.columns["fuel_kg"])


def test_samples_frame_and_totals(ac):
    p = ac.predict(cruise_fl=350, distance_nm=500)
    import pandas as pd
    assert isinstance(p.samples, pd.DataFrame) and len(p.samples) == len(p)
    assert "lat_deg" not in p.samples.columns  # a flight over a distance has no positions
    assert p.samples["phase"].dtype == np.int32 and p.columns["flags"].dtype == np.uint32
    assert badatp.PHASES[p.columns["phase"][-1]] == "landed"
    assert p.total == (p.columns["t_s"][-1], p.columns["dist_m"][-1], p.columns["fuel_kg"][-1])
    assert abs(p.total.distance_m - 500 * 1852) < 0.1 * 1852
    assert p.toc.t_s < p.tod.t_s and p.cruise_h_m == pytest.approx(350 * 100 * 0.3048)
    assert "Prediction(" in repr(p)
    r = ac.predict(flight_plan=PLAN)
    for c in ("lat_deg", "lon_deg", "track_deg", "heading_deg", "bank_deg", "next_wpt"):
        assert c in r.samples.columns


def test_samples_without_pandas(ac, monkeypatch):
    monkeypatch.setitem(sys.modules, "pandas", None)
    p = ac.predict(cruise_fl=300, distance_nm=200)
    assert isinstance(p.samples, dict) and p.samples["h_m"].dtype == np.float64


def test_options_change_the_flight(ac):
    base = ac.predict(cruise_fl=330, distance_nm=400)
    assert ac.predict(cruise_fl=330, distance_nm=400, mass_kg=165000).total.fuel_kg > base.total.fuel_kg
    assert ac.predict(cruise_fl=330, distance_nm=400, wind=30.0).total.time_s < base.total.time_s
    table = {"h_m": [0.0, 10000.0], "tailwind_mps": [0.0, 30.0]}
    assert ac.predict(cruise_fl=330, distance_nm=400, wind=table).total.time_s < base.total.time_s
    assert ac.predict(cruise_fl=330, distance_nm=400, reduced_power=False).toc.t_s < base.toc.t_s
    assert ac.predict(distance_nm=400).cruise_h_m > 0  # the highest reachable
    plan = ac.predict(flight_plan=PLAN)
    calm = ac.predict(flight_plan=PLAN, wind={"from_deg": 0.0, "speed_mps": 0.0}, cruise_fl=310, isa_dev_K=5.0)
    assert calm.cruise_h_m != plan.cruise_h_m


def test_bad_arguments(ac):
    with pytest.raises(ValueError, match="distance_nm: the ground distance"):
        ac.predict(cruise_fl=350)
    with pytest.raises(ValueError, match=r"mass_kg: -1 kg is outside \[\d+, \d+\] kg"):
        ac.predict(cruise_fl=350, distance_nm=500, mass_kg=-1.0)
    with pytest.raises(ValueError, match="mass_kg must be finite"):
        ac.predict(cruise_fl=350, distance_nm=500, mass_kg=float("nan"))
    with pytest.raises(ValueError, match=r"mass_kg: 250000 kg is outside \[87000, 171700\] kg \(m_min, m_max of A306__'s OPF\)"):
        ac.predict(cruise_fl=350, distance_nm=500, mass_kg=250000.0)
    with pytest.raises(ValueError, match="dt must be"):
        ac.predict(cruise_fl=350, distance_nm=500, dt=0.0)
    with pytest.raises(ValueError, match="isa_dev_K must be finite"):
        ac.predict(cruise_fl=350, distance_nm=500, isa_dev_K=float("inf"))
    with pytest.raises(ValueError, match="a wind from a direction needs a flight plan"):
        ac.predict(cruise_fl=350, distance_nm=500, wind={"from_deg": 270, "speed_mps": 10})
    with pytest.raises(ValueError, match="not with a flight plan"):
        ac.predict(flight_plan=PLAN, distance_nm=100)
    with pytest.raises(ValueError, match="on a flight plan give"):
        ac.predict(flight_plan=PLAN, wind=10.0)
    with pytest.raises(ValueError, match="unknown atmosphere model"):
        ac.predict(distance_nm=100, model="x")
    with pytest.raises(ValueError, match="weather: a weather field needs a flight plan"):
        ac.predict(distance_nm=100, weather="x.grib2")
    with pytest.raises(badatp.PredictionError, match="distance too short"):
        ac.predict(cruise_fl=350, distance_nm=20, short_distance="raise")
    with pytest.raises(badatp.PredictionError, match="distance too short: .*no cruise level from FL10 to FL350 fits"):
        ac.predict(cruise_fl=350, distance_nm=2)
    with pytest.raises(ValueError, match="short_distance must be 'adapt' or 'raise', got 'x'"):
        ac.predict(cruise_fl=350, distance_nm=20, short_distance="x")


# Fails when: samples='phase-ends' is not passed to the core (every sample comes back), changes a
# total or a top, or keeps other samples than the first, each phase's first and the last.
def test_phase_ends_keep_the_totals_bit_for_bit(ac):
    for kw in ({"cruise_fl": 350, "distance_nm": 500}, {"flight_plan": PLAN}):
        every = ac.predict(**kw)
        ends = ac.predict(**kw, samples="phase-ends")
        phase = every.columns["phase"]
        keep = np.flatnonzero(np.r_[True, phase[1:] != phase[:-1]] | (np.arange(len(phase)) == len(phase) - 1))
        assert len(ends) == len(keep) < 10
        for col in every.columns:
            np.testing.assert_array_equal(ends.columns[col], every.columns[col][keep], err_msg=col)
        assert (ends.total, ends.toc, ends.tod, ends.climb, ends.cruise, ends.descent, ends.note) == \
            (every.total, every.toc, every.tod, every.climb, every.cruise, every.descent, every.note)
        assert ends.landing_error_m == every.landing_error_m and ends.waypoints == every.waypoints
    with pytest.raises(ValueError, match="samples must be 'every' or 'phase-ends', got 'x'"):
        ac.predict(cruise_fl=350, distance_nm=500, samples="x")


# Fails when: the binding refuses a short leg by default, loses level_lowered, requested_cruise_h_m, the
# note or the sample flag, or maps short_distance the wrong way round.
def test_short_leg_is_flown_at_a_lower_level(ac):
    p = ac.predict(cruise_fl=350, distance_nm=20)
    assert p.level_lowered and p.requested_cruise_h_m == pytest.approx(35000 * 0.3048)
    assert p.cruise_h_m < p.requested_cruise_h_m and abs(p.landing_error_m) <= 0.1 * 1852
    assert p.note.startswith("cruise level lowered from FL350 to FL")
    assert (p.columns["flags"] & badatp.FLAG_LEVEL_LOWERED).all()
    assert "lowered from FL350" in repr(p)
    fl = round(p.cruise_h_m / 0.3048 / 100)
    same = ac.predict(cruise_fl=fl, distance_nm=20, short_distance="raise")
    assert not same.level_lowered and np.isnan(same.requested_cruise_h_m)
    assert same.total.fuel_kg == p.total.fuel_kg and not (same.columns["flags"] & badatp.FLAG_LEVEL_LOWERED).any()
    with pytest.raises(badatp.PredictionError, match="distance too short"):
        ac.predict(cruise_fl=fl + 1, distance_nm=20, short_distance="raise")


def test_flight_plan_errors(ac, tmp_path):
    d = json.loads(PLAN.read_text())
    del d["route"][2]["alt_ft_max"]
    d["route"][2]["alt_ft_min"] = 60000  # above h_MO: the aircraft cannot fly it
    f = tmp_path / "high.json"
    f.write_text(json.dumps(d, indent=1))
    with pytest.raises(badatp.FlightPlanError) as e:
        ac.predict(flight_plan=f)
    assert isinstance(e.value, ValueError)
    assert e.value.field == "/route/2/alt_ft_min" and e.value.file == str(f)
    assert "above the maximum operating altitude" in str(e.value)
    assert e.value.line == next(i + 1 for i, s in enumerate(f.read_text().splitlines()) if "alt_ft_min" in s)
    with pytest.raises(badatp.FlightPlanError) as e:
        ac.predict(flight_plan=d)
    assert e.value.field == "/route/2/alt_ft_min" and e.value.line is None
    bad = dict(d, route=[dict(d["route"][0], lat=95.0)])
    with pytest.raises(badatp.LoadError) as e:
        ac.predict(flight_plan=bad)
    assert e.value.field == "/route/0/lat"
    with pytest.raises(badatp.LoadError, match="no-such.json"):
        ac.predict(flight_plan=tmp_path / "no-such.json")


@pytest.fixture(scope="module")
def grib(tmp_path_factory):
    exe = tool("BADATP_MAKE_TEST_GRIB")
    f = tmp_path_factory.mktemp("grib") / "uniform.grib2"
    subprocess.run([exe, "uniform", str(f), "--wind-from", "270", "--wind-kt", "60"], check=True, capture_output=True)
    return f


def test_weather_field(ac, grib):
    w = badatp.read_weather(grib)
    assert w.times == ["2026-12-16T00:00Z", "2026-12-16T06:00Z"] and w.messages_used == 60
    calm = {"from_deg": 0.0, "speed_mps": 0.0}
    kt = 1852.0 / 3600.0
    in_field = ac.predict(flight_plan=PLAN, wind=calm, weather=w, weather_time="2026-12-16T01:00Z")
    uniform = ac.predict(flight_plan=PLAN, wind={"from_deg": 270.0, "speed_mps": 60 * kt})
    np.testing.assert_allclose(in_field.columns["fuel_kg"][-1], uniform.columns["fuel_kg"][-1], rtol=1e-9)
    np.testing.assert_allclose(in_field.columns["wind_east_mps"], 60 * kt, rtol=1e-9)
    by_path = ac.predict(flight_plan=PLAN, wind=calm, weather=[grib], weather_time="2026-12-16T01:00:00")
    np.testing.assert_array_equal(by_path.columns["fuel_kg"], in_field.columns["fuel_kg"])
    default_time = ac.predict(flight_plan=PLAN, wind=calm, weather=w)  # the field's first time
    np.testing.assert_array_equal(default_time.columns["t_s"][:10], in_field.columns["t_s"][:10])
    with pytest.raises(badatp.PredictionError, match="weather field does not cover"):
        ac.predict(flight_plan=PLAN, weather=w, weather_time="2026-12-16T05:50Z")
    with pytest.raises(ValueError, match="weather_time: expected an ISO 8601 UTC time"):
        ac.predict(flight_plan=PLAN, weather=w, weather_time="16/12/2026")
    with pytest.raises(ValueError, match="weather_time: given without a weather field"):
        ac.predict(flight_plan=PLAN, weather_time="2026-12-16T00:00Z")


def test_unreadable_grib(tmp_path):
    f = tmp_path / "not.grib2"
    f.write_bytes(b"not a grib file")
    with pytest.raises(badatp.LoadError) as e:
        badatp.read_weather(f)
    assert e.value.file == str(f)
