"""Real flights from Python: Aircraft.predict_from_state, Aircraft.estimate_mass, Aircraft.fuel_along_track
and Fleet.add(state=...), checked against the predictor's own flights (whose state, mass and fuel are
known) and for their errors."""

import numpy as np
import pytest

import badatp

FT, KT, FPM = 0.3048, 1852.0 / 3600.0, 0.3048 / 60.0


@pytest.fixture(scope="module")
def ac():
    return badatp.Database().load("A306")


def _state(s, i):
    return dict(t_s=float(s["t_s"][i]), h_m=float(s["h_m"][i]), vtas_mps=float(s["vtas"][i]),
                rocd_mps=float(s["rocd_mps"][i]))


# Fails when: the binding drops the observed TAS or the vertical rate, or maps distance_nm wrongly.
def test_a_sample_fed_back_continues_the_flight(ac):
    whole = ac.predict(cruise_fl=330, distance_nm=400)
    s = whole.samples
    end_t, end_fuel = float(s["t_s"].iloc[-1]), float(s["fuel_kg"].iloc[-1])
    for frac in (0.1, 0.5, 0.9):
        i = int(np.searchsorted(s["t_s"].to_numpy(), frac * end_t))
        rest = 400.0 - float(s["dist_m"].iloc[i]) / 1852.0
        p = ac.predict_from_state(**_state(s, i), mass_kg=float(s["mass_kg"].iloc[i]), cruise_fl=330, distance_nm=rest)
        e = p.samples
        assert abs(float(e["t_s"].iloc[-1]) - end_t) < 1.0, (frac, float(e["t_s"].iloc[-1]), end_t)
        assert abs(float(s["fuel_kg"].iloc[i]) + float(e["fuel_kg"].iloc[-1]) - end_fuel) < 1.0


# Fails when: the horizon is not passed on, or the observation's time is not the samples' start.
def test_horizon_and_open_ended_flight(ac):
    p = ac.predict_from_state(4000.0, t_s=100.0, vcas_mps=150.0, rocd_mps=10.0, cruise_fl=310, horizon_s=900.0)
    t = p.samples["t_s"].to_numpy()
    assert t[0] == 100.0 and t[-1] == pytest.approx(1000.0, abs=1e-9)
    assert p.samples["h_m"].iloc[-1] == pytest.approx(310 * 100 * FT, abs=1e-6)
    with pytest.raises(ValueError, match="needs a finite horizon"):
        ac.predict_from_state(4000.0, vcas_mps=150.0, cruise_fl=310)


# A remaining distance too short for the climb to the cleared level and the descent: 'adapt' (the
# default) levels a climb off at the observed altitude and says so in the note; 'raise' gives the
# PredictionError of Aircraft.predict; too short even for the descent, it lands beyond the destination.
# Fails when: the binding drops short_distance, maps it the wrong way round, or loses the note.
def test_short_remaining_distance_levels_off_or_descends(ac):
    state = dict(vcas_mps=300 * KT, rocd_mps=2000 * FPM, cruise_fl=330)
    p = ac.predict_from_state(12000 * FT, distance_nm=70, **state)
    assert "levelled off at FL120, the observed altitude" in p.note
    assert p.samples["h_m"].max() <= 12000 * FT + 1e-6 and badatp.PHASES[p.samples["phase"].iloc[-1]] == "landed"
    assert abs(p.landing_error_m) < 0.1 * 1852.0
    with pytest.raises(badatp.PredictionError, match="distance too short"):
        ac.predict_from_state(12000 * FT, distance_nm=70, short_distance="raise", **state)
    q = ac.predict_from_state(12000 * FT, distance_nm=15, **state)
    assert "descending from the observed state at FL120" in q.note and "NM beyond the destination" in q.note
    assert q.landing_error_m > 1852.0
    with pytest.raises(ValueError, match="short_distance must be 'adapt' or 'raise', got 'ignore'"):
        ac.predict_from_state(12000 * FT, distance_nm=15, short_distance="ignore", **state)
    # The fleet takes the same state: it adapts with a warning, or raises as asked.
    fleet = badatp.Fleet()
    entry = dict(h_m=12000 * FT, vcas_mps=300 * KT, rocd_mps=2000 * FPM)
    with pytest.warns(UserWarning, match="levelled off at FL120"):
        fleet.add(ac, cruise_fl=330, distance_nm=70, state=entry)
    with pytest.raises(badatp.PredictionError, match="distance too short"):
        fleet.add(ac, cruise_fl=330, distance_nm=70, state=entry, short_distance="raise")


# Fails when: a field's check is dropped from the core, or its message loses the value or the range.
def test_bad_states_name_the_field_value_and_range(ac):
    with pytest.raises(ValueError, match=r"h_m: 45000 ft is above the ceiling h_MO = 41000 ft"):
        ac.predict_from_state(45000 * FT, vcas_mps=140.0, distance_nm=300, cruise_fl=350)
    with pytest.raises(ValueError, match=r"vcas: CAS 450 kt .* is outside \[V_stall,LD, V_MO\]"):
        ac.predict_from_state(20000 * FT, vcas_mps=450 * KT, distance_nm=300, cruise_fl=350)
    with pytest.raises(ValueError, match=r"mass_kg: 250000 kg is outside \[87000, 171700\] kg"):
        ac.predict_from_state(20000 * FT, vcas_mps=290 * KT, mass_kg=250000.0, distance_nm=300)
    with pytest.raises(ValueError, match="vtas: no airspeed"):
        ac.predict_from_state(20000 * FT, distance_nm=300)
    with pytest.raises(ValueError, match="lat_deg, lon_deg: a flight plan is joined from the observed position"):
        ac.predict_from_state(20000 * FT, vcas_mps=290 * KT, flight_plan=badatp.FLIGHT_PLANS_DIR / "a306-route.json")


# Fails when: the climb's window is passed with the wrong TAS rate, or the phase is not passed on.
def test_mass_and_fuel_of_the_predictors_own_climb(ac):
    p = ac.predict(cruise_fl=330, distance_nm=400, mass_kg=140000.0)
    s = {c: p.samples[c].to_numpy() for c in p.samples}
    dv = np.gradient(s["vtas"], s["t_s"])
    m = (s["phase"] == 0) & (s["h_m"] > 3000 * FT)
    e = ac.estimate_mass(s["t_s"][m], s["h_m"][m], s["vtas"][m], s["rocd_mps"][m], dv[m])
    assert e["bound"] == 0 and abs(e["mass_kg"] / s["mass_kg"][m].mean() - 1) < 5e-3, e
    f = ac.fuel_along_track(s["t_s"], s["h_m"], s["vtas"], s["rocd_mps"], dv, 140000.0)
    assert set(f) == {"mass_kg", "thrust_N", "drag_N", "fuel_flow_kgps", "fuel_kg", "phase", "config", "flags"}
    assert np.all(np.isfinite(f["fuel_kg"])) and f["fuel_kg"][-1] > 0.9 * s["fuel_kg"][-1]
    with pytest.raises(ValueError, match=r"vtas\[0\]: must be positive and finite"):
        ac.fuel_along_track([0, 1], [1000, 1010], [-1, 100], [10, 10], [0, 0], 140000.0)


# Fails when: Fleet.add ignores the state, or its top of descent is not the prediction's.
def test_an_airborne_aircraft_enters_the_fleet(ac):
    state = dict(h_m=20000 * FT, vcas_mps=290 * KT, rocd_mps=1500 * FPM)
    alone = ac.predict_from_state(**state, cruise_fl=330, distance_nm=300)
    fleet = badatp.Fleet()
    i = fleet.add(ac, state=state, cruise_fl=330, distance_nm=300)
    assert fleet.state(i)["h_m"] == pytest.approx(20000 * FT)
    for _ in range(20000):
        fleet.step(1.0)
        if fleet.state(i)["phase"] == 3:
            break
    assert abs(fleet.state(i)["t_s"] - float(alone.samples["t_s"].iloc[-1])) < 1.0
    with pytest.raises(ValueError, match="state: unknown key 'altitude'"):
        fleet.add(ac, state={"altitude": 3000.0}, distance_nm=300)
