"""badatp.bluesky: BlueSky (bluesky-simulator 1.1.1) headless with PERF BADATP, three types of
EUROCONTROL's demo dataset (BADATP_DEMO_DIR, set by ctest) created by stack commands, climbing,
flying level and descending. BlueSky's perf arrays are checked against references that are not
badatp: the manual's equations at every recorded state (bada_oracle) and EUROCONTROL's demo PTD/PTF
cells at their conditions, to the printed digits."""

import os
from pathlib import Path

import numpy as np
import pytest

bs = pytest.importorskip("bluesky")

import badatp  # noqa: E402
import bada_oracle as O  # noqa: E402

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


def manual_state_performance(models, model, h, tas, vs, m, mach_hold=None):
    """What the manual gives at BlueSky's states (bada_oracle: 3.1-3.9, 5), as evaluate() is documented:
    climb (vs > 0.5 m/s) max climb thrust, clean drag, nominal fuel; level T = D of the configuration's
    polar capped at C_Tcr T_max, cruise fuel; descent thrust, drag and fuel of the configuration; the
    climb rule climbing, the descent rule otherwise; vsmax/vsmin the ROCD at max climb/descent thrust."""
    n = len(h)
    out = {k: np.full(n, np.nan) for k in ("thrust", "drag", "fuelflow", "esf", "vmin", "vmax", "vsmin", "vsmax",
                                           "hmax", "phase", "config", "tie")}
    for i, ac in enumerate(models):
        j = np.asarray(model) == i
        o, hj, vj, mj = ac.opf, h[j], tas[j], m[j]
        _, p, rho, a = O.atmosphere(hj)
        cas, mach, above = O.tas2cas(vj, p, rho), vj / a, hj >= 11000.0
        e = O.esf(mach, above if mach_hold is None else mach_hold[j], above)
        phase = np.where(vs[j] > 0.5, 0, np.where(vs[j] < -0.5, 2, 1))
        cfg_des = O.descent_config(o, hj, cas, mj)
        cfg = np.where(phase == 0, O.climb_config(hj), cfg_des)
        tmax = O.t_max_climb(o, hj, vj)
        d_clean, d_cfg = O.drag(o, O.CR, mj, rho, vj), O.drag(o, cfg_des, mj, rho, vj)
        t_des = O.descent_thrust(o, hj, cfg_des, tmax)
        t_level = np.minimum(d_cfg, O.C_TCR * tmax)
        out["thrust"][j] = np.select([phase == 0, phase == 1], [tmax, t_level], t_des)
        out["drag"][j] = np.where(phase == 0, d_clean, d_cfg)
        out["fuelflow"][j] = np.select([phase == 0, phase == 1], [O.f_nom(o, tmax, vj), O.f_cr(o, t_level, vj)],
                                       O.f_descent(o, cfg_des, hj, t_des, vj))
        out["esf"][j] = e
        out["vsmax"][j] = O.rocd(tmax, d_clean, vj, mj, e, O.c_pow_red(o, hj, mj))
        out["vsmin"][j] = O.rocd(t_des, d_cfg, vj, mj, e)
        out["vmin"][j] = O.v_min_stall(o, cfg, mj)
        out["vmax"][j] = np.minimum(o.vmo_kt * O.KT, O.tas2cas(o.mmo * a, p, rho))
        out["hmax"][j] = O.h_max_act_m(o, mj)
        out["phase"][j], out["config"][j] = phase, cfg
        out["tie"][j] = O.descent_speed_tie(o, hj, cas, mj)
        out.setdefault("terms", np.full(n, np.nan))[j] = tmax * vj / (mj * O.G)  # the size of the ROCD's terms
    return out


# Fails when: vsmax omits C_pow,red; descent drag takes the clean polar in AP/LD (KL3 descending into LD).
# Fails when: the ESF's k_T term takes M for M²; the climb drops C_pow,red; cruise fuel drops C_fcr.
# Fails when: vmax is V_MO alone; approach/landing fuel is the nominal flow alone (not max with idle).
def test_perf_arrays_follow_the_manual_at_every_recorded_state(sim):
    """Every performance update of the 900 s flight (three types, climb/level/descent, TO to LD): the
    arrays BlueSky holds against the manual's equations at the state BlueSky flew (bada_oracle)."""
    bb, perf, log = sim
    assert len(log) > 500
    assert perf.models and [m.stem for m in perf.models] == ["J2M___", "J4H___", "TP2M__"]
    compared, ties = 0, 0
    for s in log:
        r = manual_state_performance(perf.models, s["model"], s["alt"], s["tas"], s["vs"], s["mass"])
        ok = r["tie"] == 0  # an exact speed tie: test_descent_configuration_on_the_speed_tie_is_the_ptds
        ties += int((~ok).sum())
        at = f"t={s['simt']:.1f} s, alt {np.round(s['alt'], 1)} m, tas {np.round(s['tas'], 3)} m/s"
        np.testing.assert_array_equal(s["phase"], r["phase"], err_msg=f"phase at {at}")
        np.testing.assert_array_equal(s["config"][ok], r["config"][ok], err_msg=f"configuration at {at}")
        for k in ("thrust", "drag", "fuelflow", "esf", "vmin", "vmax", "hmax"):
            np.testing.assert_allclose(s[k][ok], r[k][ok], rtol=1e-12, atol=0, err_msg=f"{k} at {at}")
        for k in ("vsmax", "vsmin"):  # a difference of terms T V/(m g): relative to those
            np.testing.assert_allclose(s[k][ok], r[k][ok], rtol=0, atol=1e-12 * np.max(r["terms"]),
                                       err_msg=f"{k} at {at}")
        compared += int(ok.sum())
    assert compared > 1500 and ties == 0


def _demo_models():
    db = badatp.Database(DEMO)
    return [db.load(stem) for stem in O.DEMO_MODELS]


# Fails when: vsmax omits C_pow,red; the ESF's k_T term takes M for M²; descent drag is clean in AP/LD.
# Fails when: level flight is not capped at C_Tcr T_max (3.7-8); cruise fuel drops C_fcr; the jet
# climb's 4.1-1 increment is 15 kt (TAS input cells); approach/landing fuel is the nominal flow alone.
def test_state_performance_at_the_ptd_conditions_prints_the_ptd(sim):
    """evaluate() at the states of EUROCONTROL's demo PTD rows (the six models, climbs at three masses,
    descent; the schedule's TAS, checked against the printed TAS; constant Mach above the crossover of
    3.2-18..20) gives the PTD's thrust, drag, fuel flow and ESF, vsmax its ROC and vsmin its ROD, to the
    printed digits; level flight at the PTF's cruise conditions its cruise fuel flow (where the
    configuration is clean and the drag below the max cruise thrust, which the PTF does not cap;
    elsewhere the manual's capped thrust, 3.7-8, and polar)."""
    bb, _, _ = sim
    models = _demo_models()
    cells = O.Cells()
    skipped, ties = 0, []
    for i, ac in enumerate(models):
        nom = ac.apf.nominal
        for title, climb, rows in O.read_ptd(ac.stem):
            fl = np.array([float(r[O.PTD_FL]) for r in rows])
            h, m = fl * 100.0 * O.FT, np.array([float(r[O.PTD_MASS]) for r in rows])
            pp = ac.point_performance("climb" if climb else "descent", h, m)
            x_ft = O.crossover_ft(nom.v_cl2_kt, nom.m_cl) if climb else O.crossover_ft(nom.v_des2_kt, nom.m_des)
            r = bb.evaluate(models, np.full(len(h), i), h, pp.vtas, 5.0 if climb else -5.0, m,
                            mach_hold=h / O.FT >= x_ft)
            fpm = r["vsmax_mps"] * O.FPM_TABLES if climb else -r["vsmin_mps"] * O.FPM_TABLES
            _, p, rho, _ = O.atmosphere(h)
            tie = O.descent_speed_tie(ac.opf, h, O.tas2cas(pp.vtas, p, rho), m) & (not climb)
            for k, row in enumerate(rows):
                where = f"{ac.stem} {title} FL{row[O.PTD_FL]}"
                cells(where, "TAS (input)", pp.vtas[k] / O.KT, row[O.PTD_TAS])
                if tie[k]:  # test_descent_configuration_on_the_speed_tie_is_the_ptds
                    ties.append(where)
                    continue
                cells(where, "Thrust", r["thrust_N"][k], row[O.PTD_THRUST])
                cells(where, "Drag", r["drag_N"][k], row[O.PTD_DRAG])
                cells(where, "Fuel[kgm]", r["fuel_kgps"][k] * 60.0, row[O.PTD_FUEL])
                cells(where, "ESF", r["esf"][k], row[O.PTD_ESF])
                cells(where, "vsmax (ROC)" if climb else "-vsmin (ROD)", fpm[k], row[O.PTD_ROCD])
        # level flight at the PTF's cruise rows and masses (the PTD's low, nominal, high)
        masses = [float(rows[0][O.PTD_MASS]) for _, c, rows in O.read_ptd(ac.stem) if c]
        for fl, cruise, _, _ in O.read_ptf(ac.stem):
            if not cruise:
                continue
            h = np.full(3, fl * 100.0 * O.FT)
            m = np.array(masses)
            pp = ac.point_performance("cruise", h, m)
            r = bb.evaluate(models, np.full(3, i), h, pp.vtas, 0.0, m)
            _, p, rho, _ = O.atmosphere(h)
            cfg = O.descent_config(ac.opf, h, O.tas2cas(pp.vtas, p, rho), m)  # the level rule (descent's)
            d, tmax = O.drag(ac.opf, cfg, m, rho, pp.vtas), O.t_max_climb(ac.opf, h, pp.vtas)
            cells(f"{ac.stem} PTF FL{fl}", "cruise TAS (input)", pp.vtas[1] / O.KT, cruise[0])
            for k in range(3):
                where = f"{ac.stem} PTF FL{fl} mass {m[k]:.0f}"
                if cfg[k] == O.CR and d[k] <= O.C_TCR * tmax[k]:
                    cells(where, "level fuel", r["fuel_kgps"][k] * 60.0, cruise[1 + k])
                else:  # the PTF is not the reference here: 3.7-8 caps the thrust, or the polar is AP's
                    skipped += 1
                    t = min(d[k], O.C_TCR * tmax[k])
                    np.testing.assert_allclose([r["thrust_N"][k], r["drag_N"][k], r["fuel_kgps"][k]],
                                               [t, d[k], O.f_cr(ac.opf, t, pp.vtas[k])], rtol=1e-12, err_msg=where)
    print(f"BlueSky state performance vs the demo PTD/PTF: {cells.compared} cells, {skipped} cruise cells against the "
          f"manual instead (approach configuration or drag above the max cruise thrust), rows on a speed tie: {ties}")
    assert skipped > 0
    assert ties == ["GA____ Medium mass DESCENTS FL5"]
    cells.check("evaluate() vs the demo PTD/PTF", at_least=3600)


# GA FL5 descent at m_ref, where the schedule's CAS 1.3 (V_stall)_LD + 10 kt is exactly V_min,AP + 10 kt
# ((V_stall)_AP = (V_stall)_LD): 3.5 and the PTD say AP (thrust 197 N, ROD 242 fpm); evaluate()
# recomputes the CAS from the TAS, which lands one ulp below the threshold, and flew LD (48 N, 338 fpm)
# until the rule took a speed within a relative 1e-9 of the threshold as on it.
# Fails when: the tie tolerance of descent_configuration() is removed.
def test_descent_configuration_on_the_speed_tie_is_the_ptds(sim):
    bb, _, _ = sim
    models = _demo_models()
    i = O.DEMO_MODELS.index("GA____")
    ga = models[i]
    row = next(r for r in O.read_ptd("GA____")[3][2] if r[O.PTD_FL] == "5")
    h, m = np.array([500.0 * O.FT]), np.array([float(row[O.PTD_MASS])])
    pp = ga.point_performance("descent", h, m)
    r = bb.evaluate(models, np.array([i]), h, pp.vtas, -5.0, m)
    cells = O.Cells()
    cells("GA FL5 descent", "configuration (3 = AP)", float(r["config"][0]), "3")
    cells("GA FL5 descent", "Thrust", r["thrust_N"][0], row[O.PTD_THRUST])
    cells("GA FL5 descent", "-vsmin (ROD)", -r["vsmin_mps"][0] * O.FPM_TABLES, row[O.PTD_ROCD])
    cells.check("evaluate() on the AP/LD speed tie")


# Fails when: vmax is V_MO alone (not the lower of V_MO and the CAS of M_MO).
def test_limits_from_the_envelope(sim):
    bb, perf, log = sim
    s = log[-1]
    for i, ac in enumerate(perf.models):
        j = s["model"] == i
        o = ac.opf
        _, p, rho, a = O.atmosphere(s["alt"][j])
        mmo_cas = O.tas2cas(o.mmo * a, p, rho)  # 3.2-13 at M_MO
        np.testing.assert_allclose(s["vmax"][j], np.minimum(o.vmo_kt * O.KT, mmo_cas), rtol=1e-12)
        assert (s["axmax"][j] == 2.0 * O.FT).all()  # 5.2: 2 ft/s^2
        np.testing.assert_allclose(s["hmax"][j], O.h_max_act_m(o, s["mass"][j]), rtol=1e-12)  # 3.5-1
    # the J4H at three altitudes: V_MO low down, the CAS of M_MO high up (3.5 (a))
    h = np.array([3000.0, 9000.0, 12000.0])
    r = bb.evaluate(perf.models, np.full(3, 1), h, np.full(3, 200.0), np.zeros(3), np.full(3, 2e5))
    _, p, rho, a = O.atmosphere(h)
    o = perf.models[1].opf
    np.testing.assert_allclose(r["vmax_cas_mps"], np.minimum(o.vmo_kt * O.KT, O.tas2cas(o.mmo * a, p, rho)), rtol=1e-12)
    assert r["vmax_cas_mps"][2] < o.vmo_kt * O.KT  # the Mach limit binds high up
    # the allowed speeds and vertical speeds lie within the envelope
    v, vs, h = perf.limits(np.full(3, 10.0), np.full(3, 100.0), np.full(3, 2e4), np.zeros(3))
    _, p, rho, _ = O.atmosphere(bs.traf.alt)
    np.testing.assert_allclose(O.tas2cas(v, p, rho), perf.vmin, rtol=1e-12)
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
