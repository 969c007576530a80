"""badatp.Fleet: the C++ step() of each aircraft, bit for bit; the state arrays as views."""

import gc

import numpy as np
import pytest

import badatp
from conftest import reference

MASSES = (120000.0, 140000.0, 160000.0)
STATE = ("t_s", "dist_m", "h_m", "vtas", "mass_kg", "fuel_kg", "phase", "config")


def test_fleet_equals_the_cpp_step(ac):
    ref = {}
    for k, n, *nums in reference("fleet")["state"]:
        ref[(int(k), int(n))] = [float(x) for x in nums]
    fleet = badatp.Fleet()
    ids = [fleet.add(ac, cruise_fl=330, distance_nm=300, mass_kg=m) for m in MASSES]
    assert list(fleet.ids) == ids and len(fleet) == 3
    views = {name: getattr(fleet, name) for name in STATE}
    for n in range(0, 3001):
        if n % 50 == 0:
            for k in range(3):
                got = [views[name][k] for name in STATE]
                assert got == ref[(k, n)], (k, n)
        fleet.step(1.0)
    assert list(fleet.phase) == [3, 3, 3]  # landed
    assert fleet.stats["vectorised"] > fleet.stats["scalar"] > 0
    assert fleet.stats["level"] > 1000  # (the cruises at FL330: 3 × 620 s)


def test_views_update_in_place_without_copies(ac):
    fleet = badatp.Fleet(capacity=8)
    for m in MASSES:
        fleet.add(ac, cruise_fl=330, distance_nm=300, mass_kg=m)
    h, mass, phase = fleet.h_m, fleet.mass_kg, fleet.phase
    assert h.dtype == np.float64 and phase.dtype == np.int32 and fleet.flags.dtype == np.uint32
    assert h.shape == (3,) and not h.flags.owndata
    assert np.shares_memory(h, fleet.h_m) and h.ctypes.data == fleet.h_m.ctypes.data
    before = h.copy()
    fleet.step(10.0)
    assert np.all(h > before) and np.all(mass < np.array(MASSES))  # the same memory, updated by step()
    # Writes go into the fleet.
    fleet.mass_kg[0] = 130000.0
    assert fleet.state(fleet.ids[0])["mass_kg"] == 130000.0
    # The views keep the fleet alive.
    t = fleet.t_s
    del fleet, h, mass, phase
    gc.collect()
    assert list(t) == [10.0, 10.0, 10.0]


def test_add_remove_ids_and_index(ac):
    fleet = badatp.Fleet()
    a = fleet.add(ac, cruise_fl=300, distance_nm=250)
    b = fleet.add(ac, cruise_fl=310, distance_nm=260, mass_kg=150000)
    c = fleet.add(ac, cruise_fl=320, distance_nm=270, tod_nm=float("inf"))
    fleet.step(5.0)
    h_c = fleet.h_m[fleet.index(c)]
    fleet.remove(a)  # the last takes its place
    assert list(fleet.ids) == [c, b] and fleet.index(c) == 0 and a not in fleet and c in fleet
    assert fleet.h_m[0] == h_c and len(fleet.h_m) == 2
    d = fleet.add(ac, cruise_fl=300, distance_nm=250)
    assert d == a  # ids are reused
    with pytest.raises(KeyError):
        fleet.remove(99)
    with pytest.raises(KeyError):
        fleet.index(99)
    assert fleet.state(c)["tod_m"] == float("inf")
    perf = fleet.performance()
    assert perf["thrust_N"].shape == (3,) and np.all(perf["fuel_flow_kgps"] > 0)


def test_a_fleet_on_a_route(ac):
    fleet = badatp.Fleet()
    i = fleet.add(ac, flight_plan=badatp.FLIGHT_PLANS_DIR / "eddf-lfpg.json")
    p = ac.predict(flight_plan=badatp.FLIGHT_PLANS_DIR / "eddf-lfpg.json")
    assert fleet.state(i)["tod_m"] == p.tod.dist_m
    lat = fleet.lat_deg
    assert lat[0] == pytest.approx(50.0333)
    for _ in range(600):
        fleet.step(1.0)
    assert fleet.lat_deg[0] != pytest.approx(50.0333) and np.isfinite(fleet.heading_deg[0])


def test_empty_fleet_and_bad_arguments(ac):
    fleet = badatp.Fleet()
    assert fleet.h_m.shape == (0,) and len(fleet) == 0
    fleet.step(1.0)
    with pytest.raises(ValueError, match="dt must be positive"):
        fleet.step(0.0)
    with pytest.raises(ValueError, match="dt must be finite"):
        fleet.step(float("nan"))
    with pytest.raises(ValueError, match=r"mass_kg: [0-9.]+ kg is outside \[\d+, \d+\] kg \(m_min, m_max of "):
        fleet.add(ac, distance_nm=300, mass_kg=10.0)
    with pytest.raises(ValueError, match="tod_nm"):
        fleet.add(ac, distance_nm=300, tod_nm=float("nan"))
    assert len(fleet) == 0


def test_threads_step_and_add_without_deadlock(ac):
    import threading
    fleet = badatp.Fleet(capacity=64)
    fleet.add(ac, cruise_fl=300, distance_nm=200)
    t = threading.Thread(target=lambda: [fleet.step(1.0) for _ in range(300)])
    t.start()
    for _ in range(5):
        fleet.add(ac, cruise_fl=300, distance_nm=200)
        assert len(fleet.ids) == len(fleet)
    t.join(timeout=120)
    assert not t.is_alive() and len(fleet) == 6


# Fails when: Fleet.add from the field refuses a short leg by default, steps it at the requested level
# (it would not land at the destination), drops the warning, or 'raise' stops raising.
def test_fleet_flies_a_short_leg_at_the_lowered_level(ac):
    p = ac.predict(cruise_fl=350, distance_nm=20)
    assert p.level_lowered
    fleet = badatp.Fleet()
    with pytest.warns(UserWarning, match="Fleet.add: cruise level lowered from FL350 to FL"):
        fleet.add(ac, cruise_fl=350, distance_nm=20)
    top = 0.0
    for _ in range(3000):
        fleet.step(1.0)
        top = max(top, float(fleet.h_m[0]))
        if fleet.phase[0] == 3:
            break
    assert fleet.phase[0] == 3 and abs(fleet.dist_m[0] - 20 * 1852) <= 0.1 * 1852
    assert top == pytest.approx(p.cruise_h_m, abs=1.0)
    with pytest.raises(badatp.PredictionError, match="distance too short"):
        fleet.add(ac, cruise_fl=350, distance_nm=20, short_distance="raise")
