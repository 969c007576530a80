#!/usr/bin/env python3
"""badatp from Python against pyBADA 0.1.14 in the same run, and BlueSky with PERF BADATP against
BlueSky's OpenAP model. Not a test: a table on stdout.

    build/dev/python-venv/bin/python benchmarks/bench_python.py \\
        --pybada build/pybada-venv/bin/python --bada-dir build/dev/demo-data/BADA3

The badatp venv is ctest's (python_package fixture; bluesky-simulator in it); pyBADA lives in its
own venv (tools/setup-pybada-venv.sh) and runs benchmarks/_pybada_worker.py there (tools/
bench_pybada.py's scenarios). Aircraft J2M (the demo dataset's J2M___, pyBADA's DUMMY J2M).
Times: median of repeated calls [s]; ratio = pyBADA / badatp.
"""
import argparse
import json
import os
import subprocess
import sys
from pathlib import Path

from _bench_support import cpu_note, median_time

HERE = Path(__file__).resolve().parent


BLUESKY = r"""
import os, sys, time, json
import numpy as np
import bluesky as bs
perf, n, simtime, work, bada = sys.argv[1], int(sys.argv[2]), float(sys.argv[3]), sys.argv[4], sys.argv[5]
so = sys.stdout; sys.stdout = sys.stderr
bs.init(mode="sim", detached=True, workdir=work)
if perf == "BADATP":
    import badatp.bluesky
    bs.settings.badatp_data_dir = bada
bs.stack.stack("PERF " + perf); bs.stack.process()
rng = np.random.default_rng(1)
types = np.array(["A320", "A343", "AT72"])[rng.integers(0, 3, n)]
alt = rng.uniform(2000, 9000, n); spd = np.where(types == "AT72", 110.0, 140.0)
bs.traf.cre([f"AC{i:04d}" for i in range(n)], list(types), rng.uniform(50, 54, n), rng.uniform(2, 8, n),
            rng.uniform(0, 360, n), alt, spd)
for i in range(0, n, 3):  # a third climbs, a third descends, a third stays level
    bs.stack.stack(f"ALT AC{i:04d} {alt[i] / 0.3048 + 4000:.0f}")
    if i + 1 < n: bs.stack.stack(f"ALT AC{i + 1:04d} {alt[i + 1] / 0.3048 - 4000:.0f}")
bs.stack.process()
for _ in range(20): bs.sim.step()
t0, s0 = time.perf_counter(), bs.sim.simt
while bs.sim.simt - s0 < simtime: bs.sim.step()
wall = time.perf_counter() - t0
so.write(json.dumps({"sim_s": bs.sim.simt - s0, "wall_s": wall, "n": bs.traf.ntraf,
                     "perf": type(getattr(bs.traf.perf, "_refobj", bs.traf.perf)).__name__}) + "\n")
"""


def bluesky_rate(perf, n, simtime, work, bada):
    out = subprocess.run([sys.executable, "-c", BLUESKY, perf, str(n), str(simtime), str(work), str(bada)],
                         capture_output=True, text=True, check=True)
    r = json.loads(out.stdout.strip().splitlines()[-1])
    assert r["n"] == n and r["perf"].upper() == perf, r
    return r["sim_s"] / r["wall_s"]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--pybada", default=str(HERE.parent / "build/pybada-venv/bin/python"),
                    help="python of the venv with pybada==0.1.14")
    ap.add_argument("--bada-dir", default=os.environ.get("BADATP_DEMO_DIR", str(HERE.parent / "build/dev/demo-data/BADA3")))
    ap.add_argument("--budget", type=float, default=1.0, help="seconds per badatp measurement")
    ap.add_argument("--n", type=int, default=10000, help="conditions of the point-performance call")
    ap.add_argument("--aircraft", type=int, default=1000, help="BlueSky aircraft")
    ap.add_argument("--simtime", type=float, default=30.0, help="BlueSky simulated seconds timed")
    ap.add_argument("--bluesky-workdir", default=str(HERE.parent / "build/dev/bluesky-work"))
    a = ap.parse_args()

    import numpy as np
    import badatp
    from badatp import _badatp

    print("machine:", cpu_note())
    ac = badatp.Database(a.bada_dir).load("J2M")
    o = ac.opf
    h = np.linspace(0.0, 11000.0, a.n)
    m = np.linspace(o.m_min_t * 1200.0, o.m_max_t * 1000.0, a.n)[::-1].copy()
    rows = []

    def row(name, bad, pyb, target):
        rows.append((name, bad, pyb, target))

    print(f"pyBADA ({a.pybada}) ...", file=sys.stderr, flush=True)
    pyb = json.loads(subprocess.run([a.pybada, str(HERE / "_pybada_worker.py"), str(a.n), str(a.budget)],
                                    capture_output=True, text=True, check=True).stdout.strip().splitlines()[-1])

    t_pp, t_pp_min = median_time(lambda: ac.point_performance("climb", h, m), a.budget)
    row(f"point performance, {a.n:,} climb conditions, one call", t_pp, pyb["points"]["median_s"], 300)
    row("PTF (table + text)", median_time(lambda: ac.ptf(date="Jan 01 2025"), a.budget)[0],
        pyb["ptf_create"]["median_s"], 1000)
    row("PTD (table + text)", median_time(lambda: ac.ptd(), a.budget)[0], pyb["ptd_create"]["median_s"], 1000)
    # the whole flight: FL350, 300 NM cruise, no reduced power (pyBADA's TCL mission), dt = 1 s
    dist = 600.0
    for _ in range(4):
        p = ac.predict(cruise_fl=350, distance_nm=dist, reduced_power=False)
        dist += 300.0 - p.cruise.distance_m / 1852.0
    row("J2M flight FL350, 300 NM cruise, dt = 1 s (pyBADA: TCL)",
        median_time(lambda: ac.predict(cruise_fl=350, distance_nm=dist, reduced_power=False), a.budget, 3)[0],
        pyb["mission"]["median_s"], 70)

    # the Python boundary: the same call, and the same batch timed in C++ (best of repeats both)
    reps = 30
    t_cpp = _badatp._time_batch(ac, "climb", h, m, reps)
    t_py = min(median_time(lambda: ac.point_performance("climb", h, m), 0.0, reps)[1] for _ in range(1))

    print(f"\n{'measurement':58} {'badatp':>11} {'pyBADA':>11} {'ratio':>9} {'target':>8}")
    for name, b, p, tgt in rows:
        print(f"{name:58} {b * 1e3:9.3f}ms {p * 1e3:9.1f}ms {p / b:8.0f}x {'>= %d' % tgt:>8}"
              f" {'ok' if p / b >= tgt else 'MISSED'}")
    over = t_py / t_cpp - 1.0
    print(f"\nPython boundary: point_performance({a.n:,}) from Python {t_py * 1e3:.3f} ms, the same batch in C++"
          f" {t_cpp * 1e3:.3f} ms (best of {reps}): +{over * 100:.1f} % (target <= 10 %) {'ok' if over <= 0.10 else 'MISSED'}")

    print(f"\nBlueSky 1.1.1, {a.aircraft} aircraft (A320/A343/AT72 mix; a third climbing, a third descending),"
          f" simdt 0.05 s, {a.simtime:g} simulated s:", flush=True)
    rb = bluesky_rate("BADATP", a.aircraft, a.simtime, a.bluesky_workdir, a.bada_dir)
    ro = bluesky_rate("OPENAP", a.aircraft, a.simtime, a.bluesky_workdir, a.bada_dir)
    print(f"  PERF BADATP  {rb:8.1f} simulated s per wall s")
    print(f"  PERF OPENAP  {ro:8.1f} simulated s per wall s   (BADATP / OPENAP = {rb / ro:.2f})")
    print(f"pyBADA {pyb['pybada']}, badatp {badatp.__version__}; machine after: {cpu_note()}")


if __name__ == "__main__":
    main()
