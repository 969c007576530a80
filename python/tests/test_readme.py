"""README's Python examples (between the python-example and ensemble-python-example markers) run as
printed, and what they compute is checked against references that are not badatp: the manual's A306
listings (OPF/APF of 6.4/6.5, the PTF table of 6.6 in tests/reference/manual_a306_ptf.txt), the
manual's atmosphere numbers (3.2) and its equations (bada_oracle)."""
import contextlib
import io
import pathlib
import re

import numpy as np
import pytest

import bada_oracle as O

ROOT = pathlib.Path(__file__).resolve().parents[2]
README = ROOT / "README.md"


@pytest.fixture(scope="module")
def example():
    """The python example's namespace and what it printed."""
    namespace, printed, _ = _readme_block("python-example", "python example")
    return namespace, printed


def test_readme_python_example_runs(example):
    ns, printed = example
    assert ns["pp"].rocd_mps.shape == (10_000,)
    assert ns["air"].T_K.shape == (2, 2)
    # The OPF/APF values it prints are the manual's A306 listing (6.4: m_ref .14000E+03 t, S .26000E+03
    # m^2; 6.5: V_cl2 300 kt).
    assert printed.split() == ["140.0", "260.0", "300.0"]


# Fails when: the climb drops C_pow,red; the ESF's k_T term takes M for M²; the thrust's ΔT correction
# is not applied (the example flies ISA+10); the jet climb's 4.1-1 increment is 15 kt.
def test_readme_point_performance_is_the_manuals_climb(example):
    """pp: the A306 climb at 140 t, ISA+10, 0 to 12,000 m, against the manual: the 4.1 jet schedule
    (V_stall,TO = 117 kt, V_cl1 250, V_cl2 300, M0.79 above the 3.2-18 crossover at ΔT 10), TAS
    (3.2-12/17), configuration (3.5), max climb thrust with the ΔT correction (3.7), clean drag (3.6),
    nominal fuel flow (3.9), C_pow,red (3.8), ESF (3.1) and ROCD (3.8-2)."""
    ns, _ = example
    ac, pp, h = ns["ac"], ns["pp"], ns["h"]
    o, m, dT = ac.opf, 140e3, 10.0
    _, p, rho, a = O.atmosphere(h, dT)
    assert (h < 11000.0 + 1000.0 * dT / 6.5).all()  # below the tropopause (3.2-1) throughout
    x_ft = O.crossover_ft(ac.apf.nominal.v_cl2_kt, ac.apf.nominal.m_cl, dT)
    cas_kt = O.jet_climb_cas_kt(o, ac.apf.nominal, h, m, x_ft)
    mach_law = np.isnan(cas_kt)
    assert 0 < mach_law.sum() < len(h)  # the example crosses over
    vtas = np.where(mach_law, ac.apf.nominal.m_cl * a, O.cas2tas(np.nan_to_num(cas_kt) * O.KT, p, rho))
    np.testing.assert_allclose(pp.vcas[~mach_law], cas_kt[~mach_law] * O.KT, rtol=1e-13)
    np.testing.assert_allclose(pp.vtas, vtas, rtol=1e-12)
    np.testing.assert_array_equal(pp.config, O.climb_config(h))
    tmax = O.t_max_climb(o, h, vtas, dT)
    d = O.drag(o, O.CR, m, rho, vtas)
    e = O.esf(vtas / a, mach_law, False)
    cpow = O.c_pow_red(o, h, m, dT)
    np.testing.assert_allclose(pp.thrust_N, tmax, rtol=1e-12)
    np.testing.assert_allclose(pp.drag_N, d, rtol=1e-12)
    np.testing.assert_allclose(pp.fuel_kgps, O.f_nom(o, tmax, vtas), rtol=1e-12)
    np.testing.assert_allclose(pp.esf, e, rtol=1e-12)
    np.testing.assert_allclose(pp.cpow_red, cpow, rtol=1e-12)
    np.testing.assert_allclose(pp.rocd_mps, O.rocd(tmax, d, vtas, m, e, cpow), rtol=0,
                               atol=1e-12 * np.max(tmax * vtas / (m * O.G)))


# Fails when: the tropopause ignores ΔT (3.2-1: air.T_K at 11,000 m, ISA+15).
def test_readme_air_and_speed_are_the_manuals(example):
    """air: 3.2's numbers (T0 288.15 K, T_trop 216.65 K at 11,000 m, the tropopause at 11000 +
    1000 ΔT/6.5 m, P0 101325 Pa); vtas: 3.2-12 at ISA 3,000 m."""
    ns, _ = example
    air = ns["air"]
    np.testing.assert_allclose(air.T_K, [[288.15, 216.65], [303.15, 303.15 - 71.5]], rtol=0, atol=1e-9)
    np.testing.assert_allclose(air.p_Pa[:, 0], [101325.0, 101325.0], rtol=0, atol=1e-9)
    assert f"{air.rho_kgm3[0, 0]:.3f}" == "1.225"  # 3.2-8
    _, p, rho, _ = O.atmosphere(3000.0)
    np.testing.assert_allclose(ns["vtas"], O.cas2tas(150.0, p, rho), rtol=1e-13)


# Fails when: cruise fuel drops C_fcr (3.9-5).
def test_readme_prediction_cruise_is_the_manuals(example):
    """f: the FL350 cruise of the prediction flies M0.79 (APF M_cr) with thrust = drag of the clean
    polar at the sample's mass (3.6, 3.7.2) and the cruise fuel flow (3.9-5); the constant-speed climb
    samples max climb thrust, clean drag and nominal fuel flow (3.7.1, 3.9-3)."""
    ns, _ = example
    ac, f = ns["ac"], ns["f"]
    o = ac.opf
    s = f.samples
    cr = s[(s["phase"] == 1) & (np.abs(s["h_m"] - 350 * 100 * O.FT) < 1e-3)]
    assert len(cr) > 1000
    _, p, rho, a = O.atmosphere(cr["h_m"].to_numpy())
    v, m = cr["vtas"].to_numpy(), cr["mass_kg"].to_numpy()
    np.testing.assert_allclose(v, ac.apf.nominal.m_cr * a, rtol=1e-9)
    d = O.drag(o, O.CR, m, rho, v)
    np.testing.assert_allclose(cr["drag_N"], d, rtol=1e-12)
    np.testing.assert_allclose(cr["thrust_N"], d, rtol=1e-12)
    np.testing.assert_allclose(cr["fuel_flow_kgps"], O.f_cr(o, d, v), rtol=1e-12)
    cl = s[(s["phase"] == 0) & (s["esf"] != 0.3) & (s["esf"] != 1.7)]  # climbing at constant CAS/Mach
    assert len(cl) > 500
    _, p, rho, _ = O.atmosphere(cl["h_m"].to_numpy())
    v, m, h = cl["vtas"].to_numpy(), cl["mass_kg"].to_numpy(), cl["h_m"].to_numpy()
    tmax = O.t_max_climb(o, h, v)
    np.testing.assert_allclose(cl["thrust_N"], tmax, rtol=1e-12)
    np.testing.assert_allclose(cl["drag_N"], O.drag(o, O.CR, m, rho, v), rtol=1e-12)
    np.testing.assert_allclose(cl["fuel_flow_kgps"], O.f_nom(o, tmax, v), rtol=1e-12)


# Cells of the manual's 2002 table known to differ, with their reason: the 2002 generator put a band
# boundary altitude in the band below (tests/test_manual_a306.cpp, documented()) and used the
# high-altitude descent thrust at exactly h_des (FL80).
KNOWN_2002 = {(140, "cruise TAS"), (100, "climb TAS"), (100, "climb fuel"), (60, "descent TAS"), (100, "descent TAS"),
              (60, "descent ROD"), (80, "descent ROD"), (100, "descent ROD")}


# Fails when: descent drag is clean in AP/LD (ROD FL0-20); the ESF's k_T term takes M for M²; the jet
# climb's 4.1-1 increment is 15 kt (climb TAS FL0-10).
def test_readme_ptf_text_is_the_manuals_table(example):
    """text (the A306 PTF) against the manual's own table (6.6): TAS columns, climb and descent fuel as
    printed; descent ROD as printed to 10 fpm (the 2002 generator's rounding); except the cells
    KNOWN_2002. Climb ROCD and cruise fuel are not compared (the 2002 generator's g = 9.81 and capped
    cruise thrust; see test_manual_a306)."""
    ns, _ = example
    rows = {fl: (c, cl, d) for fl, c, cl, d in O.ptf_rows(ns["text"])}
    manual = {}
    for line in (ROOT / "tests/reference/manual_a306_ptf.txt").read_text().splitlines():
        if line.strip() and not line.startswith("#"):
            t = line.split()
            manual[int(t[0])] = t[1:]
    assert sorted(rows) == sorted(manual)
    cells, differing = 0, []
    for fl, m in manual.items():
        c, cl, d = rows[fl]
        ours = {"cruise TAS": c[0] if c else "-", "climb TAS": cl[0], "climb fuel": cl[4], "descent TAS": d[0],
                "descent fuel": d[2], "descent ROD": str(int(round(int(d[1]) / 10.0)) * 10)}
        theirs = {"cruise TAS": m[0], "climb TAS": m[4], "climb fuel": m[8], "descent TAS": m[9], "descent fuel": m[11],
                  "descent ROD": m[10]}
        for k in ours:
            cells += 1
            if (ours[k] != theirs[k]) != ((fl, k) in KNOWN_2002):
                differing.append(f"FL{fl} {k}: README's PTF {ours[k]}, manual {theirs[k]}"
                                 f"{' (expected to differ)' if (fl, k) in KNOWN_2002 else ''}")
    assert cells == 6 * len(manual) and not differing, "\n".join(differing)


# Fails when: the flights ignore the mass they are given (all three fly m_ref).
def test_readme_fleet_lighter_climbs_higher(example):
    """fleet: after 600 s the 120 t aircraft is higher than the 140 t, which is higher than the 160 t
    (3.1-4: ROCD falls with mass at the same thrust), and all have left the ground."""
    ns, _ = example
    h = np.asarray(ns["h_m"])
    assert h.shape == (3,) and (h > 0).all() and h[0] > h[1] > h[2], h


def _readme_block(name, what):
    """Run README's Python block between <!-- NAME-begin --> and <!-- NAME-end -->: its namespace, what
    it printed, and the output README shows under it ("prints")."""
    text = README.read_text(encoding="utf-8")
    m = re.search(rf"<!-- {name}-begin -->\s*```python\n(.*?)```\s*<!-- {name}-end -->", text, re.S)
    assert m, f"README.md has no {name} block"
    namespace = {}
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        exec(compile(m.group(1), f"README.md ({what})", "exec"), namespace)
    shown = re.search(rf"<!-- {name}-end -->\s*prints\s*```\n(.*?)```", text, re.S)
    return namespace, out.getvalue(), shown and shown.group(1)


def test_readme_ensemble_example_runs():
    namespace, printed, shown = _readme_block("ensemble-python-example", "ensemble example")
    # The output README shows is the output.
    assert shown == printed, f"README shows\n{shown}\nthe example prints\n{printed}"
    res = namespace["res"]
    assert len(res.summary) == 30 and (res.summary["error"] == "").all()
    p = res.percentiles
    assert list(p["id"]) == ["AF1", "LH2", "BA3"]
    assert (p["time_s_p5"] < p["time_s_p50"]).all() and (p["time_s_p50"] < p["time_s_p95"]).all()
    # physics: the longer flight takes longer and burns more (800 NM > 450 NM > 300 NM)
    t, fuel = p.set_index("id")["time_s_p50"], p.set_index("id")["fuel_kg_p50"]
    assert t["LH2"] > t["AF1"] > t["BA3"] and fuel["LH2"] > fuel["AF1"] > fuel["BA3"]


def _real_flights_example():
    return _readme_block("real-flights-python-example", "real flights example")


# Fails when: the state's phase is taken as cruise (no climb to FL330), the observed CAS is replaced by
# the schedule's (a jump in speed at the start), the mass estimate drops reduced power or the TAS rate
# (a mass several % off), FuelFlow integrates the wrong flow (fuel > 2 % off), or Predict starts from
# an older state than the last observation.
def test_readme_real_flights_example():
    pytest.importorskip("pandas")
    ns, printed, shown = _real_flights_example()
    assert shown == printed, f"README shows\n{shown}\nthe example prints\n{printed}"
    ft, kt = 0.3048, 1852 / 3600
    s = ns["p"].samples
    # The prediction starts at the observation (its clock, altitude, CAS) and climbs to the cleared level.
    assert s.t_s.iloc[0] == 43200.0 and abs(s.h_m.iloc[0] - 18000 * ft) < 1e-9
    assert abs(s.vcas.iloc[0] - 290 * kt) < 1e-9
    assert s.t_s.iloc[-1] == pytest.approx(43200.0 + 1200.0)
    assert abs(s.h_m.iloc[-1] - 33000 * ft) < 1e-6 and (np.diff(s.h_m) >= -1e-9).all()
    # The ADS-B round trip against the flight it was made from (150 t).
    truth, fuel, ahead = ns["truth"].samples, ns["fuel"], ns["ahead"]
    assert abs(fuel.mass.iloc[0] / 150e3 - 1) < 0.01
    t_last = (fuel.timestamp.iloc[-1] - ns["t0"]).total_seconds()
    assert abs(fuel.fuel.iloc[-1] / np.interp(t_last, truth.t_s, truth.fuel_kg) - 1) < 0.02
    t_end = (ahead.timestamp.iloc[-1] - ns["t0"]).total_seconds()
    assert abs(ahead.altitude.iloc[-1] - ns["at"](t_end)) < 300.0
