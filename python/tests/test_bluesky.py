"""badatp.bluesky: BlueSky (bluesky-simulator 1.1.1) headless with PERF BADATP, three types of
EUROCONTROL's demo dataset (BADATP_DEMO_DIR, set by ctest) created by stack commands, climbing,
flying level and descending; BlueSky's perf arrays checked against badatp called directly."""

import os
from pathlib import Path

import numpy as np
import pytest

bs = pytest.importorskip("bluesky")

import badatp  # noqa: E402

DEMO = os.environ.get("BADATP_DEMO_DIR", "")
pytestmark = pytest.mark.skipif(not (DEMO and Path(DEMO, "J2M___.OPF").is_file()),
                                reason="BADATP_DEMO_DIR (the demo dataset) not set")

FIELDS = {"thrust": "thrust_N", "drag": "drag_N", "fuelflow": "fuel_kgps", "phase": "phase", "config": "config",
          "vmin": "vmin_cas_mps", "vmax": "vmax_cas_mps", "vsmin": "vsmin_mps", "vsmax": "vsmax_mps",
          "hmax": "hmax_m", "axmax": "axmax_mps2", "esf": "esf"}


@pytest.fixture(scope="module")
def sim():
    """BlueSky with PERF BADATP, run for 900 simulated seconds; every performance update recorded."""
    work = Path(os.environ.get("BADATP_BLUESKY_WORKDIR", Path.cwd() / "bluesky-work"))
    work.mkdir(parents=True, exist_ok=True)
    bs.init(mode="sim", detached=True, workdir=str(work))
    import badatp.bluesky as bb

    bs.settings.badatp_data_dir = DEMO
    bs.stack.stack("PERF BADATP")
    bs.stack.process()
    perf = bb.BADATP.implinstance()
    assert perf is not None and type(bs.traf.perf._refobj if hasattr(bs.traf.perf, "_refobj") else perf) is bb.BADATP
    log = []
    evaluate = perf._evaluate

    def recording(sl=slice(None)):
        state = dict(simt=bs.sim.simt, alt=bs.traf.alt.copy(), tas=bs.traf.tas.copy(), vs=bs.traf.vs.copy(),
                     mass=perf.mass.copy(), model=perf.model.copy(), ff_before=perf.fuelflow.copy())
        r = evaluate(sl)
        if sl == slice(None):
            state.update({k: getattr(perf, k).copy() for k in FIELDS})
            log.append(state)
        return r

    perf._evaluate = recording
    # KL1 A320 (J2M___) climbs FL100 -> FL140, flies level, descends to FL110; KL2 A343 (J4H___)
    # descends FL300 -> FL250, flies level; KL3 AT72 (TP2M__) climbs from 300 ft (TO, IC, CR) and
    # later descends slowly into approach and landing configuration.
    for cmd in ("DT 0.5", "CRE KL1 A320 52 4 90 FL100 250", "CRE KL2 A343 52.5 4 90 FL300 280",
                "CRE KL3 AT72 51.5 4 90 300 140", "ALT KL1 FL140", "ALT KL2 FL250", "ALT KL3 4000"):
        bs.stack.stack(cmd)
    bs.stack.process()
    snaps = {}

    def run_until(t):
        while bs.sim.simt < t:
            bs.sim.step()

    run_until(400)
    snaps[400] = len(log)
    for cmd in ("ALT KL1 FL110", "SPD KL3 100", "ALT KL3 1000"):
        bs.stack.stack(cmd)
    bs.stack.process()
    run_until(900)
    return bb, perf, log


def test_perf_arrays_equal_badatp_called_directly(sim):
    bb, perf, log = sim
    assert len(log) > 500
    assert perf.models and [m.stem for m in perf.models] == ["J2M___", "J4H___", "TP2M__"]
    for s in log[:: max(1, len(log) // 12)] + [log[-1]]:
        r = bb.evaluate(perf.models, s["model"], s["alt"], s["tas"], s["vs"], s["mass"])
        for k, rk in FIELDS.items():
            np.testing.assert_array_equal(s[k], r[rk], err_msg=f"{k} at t={s['simt']}")


def test_thrust_drag_fuel_at_the_schedule_equal_point_performance(sim):
    """At the speed of the airline schedule (the states of point_performance) the model gives the
    batch kernel's thrust, drag and fuel flow: climb, level (cruise) and clean descent."""
    bb, perf, _ = sim
    h = np.array([2500.0, 4000.0, 6000.0])  # above H_max,AP: the level rule gives CR, as the PTF cruise
    for i, ac in enumerate(perf.models):
        m = np.full(3, ac.opf.m_ref_t * 1000.0)
        for phase, vs, code in (("climb", 5.0, 0), ("cruise", 0.0, 1), ("descent", -5.0, 2)):
            pp = ac.point_performance(phase, h, m)
            r = bb.evaluate(perf.models, np.full(3, i), h, pp.vtas, vs, m)
            assert (r["phase"] == code).all()
            assert (r["config"] == pp.config).all(), (ac.stem, phase)
            for a, b in (("thrust_N", pp.thrust_N), ("drag_N", pp.drag_N), ("fuel_kgps", pp.fuel_kgps)):
                np.testing.assert_allclose(r[a], b, rtol=1e-12, atol=0, err_msg=f"{ac.stem} {phase} {a}")
            if phase == "climb":  # the total-energy ROCD with the schedule's ESF
                np.testing.assert_allclose(r["vsmax_mps"] / r["esf"] * pp.esf, pp.rocd_mps, rtol=1e-12)
            if phase == "descent":
                np.testing.assert_allclose(r["vsmin_mps"] / r["esf"] * pp.esf, pp.rocd_mps, rtol=1e-12)


def test_limits_from_the_envelope(sim):
    bb, perf, log = sim
    s = log[-1]
    for i, ac in enumerate(perf.models):
        j = s["model"] == i
        o = ac.opf
        mmo_cas = badatp.tas_to_cas(badatp.mach_to_tas(o.mmo, s["alt"][j]), s["alt"][j])
        np.testing.assert_allclose(s["vmax"][j], np.minimum(o.vmo_kt * 1852 / 3600, mmo_cas), rtol=1e-12)
        assert (s["axmax"][j] == 2.0 * 0.3048).all()
        assert (s["hmax"][j] <= o.h_mo_ft * 0.3048 + 1e-9).all()
    # the allowed speeds and vertical speeds lie within the envelope
    v, vs, h = perf.limits(np.full(3, 10.0), np.full(3, 100.0), np.full(3, 2e4), np.zeros(3))
    cas = badatp.tas_to_cas(v, bs.traf.alt)
    np.testing.assert_allclose(cas, perf.vmin, rtol=1e-12)
    np.testing.assert_allclose(vs, np.maximum(perf.vsmax, 0), rtol=0)
    np.testing.assert_array_equal(h, np.minimum(2e4, perf.hmax))


def test_mass_decreases_by_the_integrated_fuel_flow(sim):
    bb, perf, log = sim
    m0 = np.array([perf.models[i].opf.m_ref_t * 1000.0 for i in log[0]["model"]])
    # the first update burns the fuel flow of the creation over one performance_dt
    burnt = log[0]["ff_before"] * bs.settings.performance_dt
    np.testing.assert_allclose(log[0]["mass"], m0 - burnt, rtol=1e-12)
    for a, b in zip(log, log[1:]):
        burnt += b["ff_before"] * (b["simt"] - a["simt"])
        np.testing.assert_allclose(b["mass"], m0 - burnt, rtol=1e-9)
    assert (perf.mass < m0).all() and (perf.fuelburnt > 0).all()
    np.testing.assert_allclose(perf.fuelburnt, m0 - perf.mass, rtol=1e-9)


def test_phases_and_configurations(sim):
    bb, perf, log = sim
    log = log[1:]  # the first update: the aircraft as created (vs = 0), before the ALT commands act
    ph = np.array([s["phase"] for s in log])
    cf = np.array([s["config"] for s in log])
    # KL1: climb, level, descent; KL2: descent then level
    seq = lambda a: [int(x) for i, x in enumerate(a) if i == 0 or x != a[i - 1]]  # noqa: E731
    assert seq(ph[:, 0]) == [0, 1, 2, 1], seq(ph[:, 0])
    assert seq(ph[:, 1]) == [2, 1], seq(ph[:, 1])
    assert (cf[:, 0] == 2).all() and (cf[:, 1] == 2).all()
    # KL3 (turboprop): take-off, initial climb, clean; then approach and landing configuration
    c3 = seq(cf[:, 2])
    assert c3[:3] == [0, 1, 2], c3
    assert 3 in c3 and c3[-1] == 4, c3
    # level flight: thrust = drag (below max cruise thrust)
    lv = ph == 1
    t = np.array([s["thrust"] for s in log])
    d = np.array([s["drag"] for s in log])
    assert (t[lv] == d[lv]).mean() > 0.9
