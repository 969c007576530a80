#!/usr/bin/env python3
"""badatp.ensemble's throughput, serially and on Dask LocalClusters of 1 ... K worker processes, and one
flight of an ensemble against pyBADA 0.1.14's mission in the same run. Not a test: tables on stdout.

    build/dev/python-venv/bin/python benchmarks/bench_ensemble.py \\
        --pybada build/pybada-venv/bin/python --bada-dir build/dev/demo-data/BADA3

Traffic: the first --flights flights of synthetic_day(30000, 2026) (badatp.ensemble.synthetic), run with
--members members each (the default Spread), seed 1, --chunk flights per task, nothing written, no
progress bar. Serial: run(workers=0) in this process. Dask: run(client=...) on a LocalCluster(n_workers=K,
threads_per_worker=1, processes=True), K = 1 ... --workers-max, started (its start-up timed apart) and
warmed before timing. Warm: every process that predicts has imported badatp and loaded the BADA data
and the table's aircraft (one member of the first flight of each type, predict_chunk; client.run on
the workers). Each run --repeat times: the best and the median wall time; flights/s and predictions/s
(predictions = flights x members) from the best. Scaling efficiency = rate(K) / (K x rate(serial)),
and rate(K) / (K x rate(1 worker)).

Per flight: pyBADA's mission (tools/bench_pybada.py's mission_scenario: J2M at its reference mass, TCL
climb to FL350, 300 NM cruise at constant Mach, TCL descent; run by benchmarks/_pybada_worker.py in
pyBADA's venv) against the same flight in an ensemble: a table of --rows copies of J2M at FL350, the
reference mass, over the distance that gives a 300 NM cruise (found as bench_python.py finds it), run
serially with members=1, Spread.none() and reduced_power=False (as pyBADA's mission and bench_python.py's
flight). Time per prediction = run()'s wall time / rows (median of repeated runs, --budget s); ratio =
pyBADA / badatp.
"""
import argparse
import json
import logging
import os
import statistics
import subprocess
import sys
import time
from pathlib import Path

from _bench_support import cpu_note, median_time

HERE = Path(__file__).resolve().parent
NM = 1852.0


def warm(table, bada_dir):
    """What a process's first chunk does once: import badatp.ensemble, load the BADA data and the
    table's aircraft (one member of the first flight of each type). Returns the process id."""
    from badatp.ensemble import Spread, predict_chunk, read_traffic

    predict_chunk(read_traffic(table.drop_duplicates("aircraft")), 1, 0, Spread.none(), bada_dir=bada_dir)
    return os.getpid()


def timed(fn, repeat):
    """fn() `repeat` times: (best, median) wall time [s] and the last result."""
    times, last = [], None
    for _ in range(repeat):
        t0 = time.perf_counter()
        last = fn()
        times.append(time.perf_counter() - t0)
    return min(times), statistics.median(times), last


def pybada_mission(python, budget):
    """pyBADA's mission in its venv (_pybada_worker.py mission): the worker's JSON, or why not."""
    try:
        out = subprocess.run([python, str(HERE / "_pybada_worker.py"), "mission", str(budget)],
                             capture_output=True, text=True, check=True)
        return json.loads(out.stdout.strip().splitlines()[-1])
    except (OSError, subprocess.CalledProcessError, ValueError, IndexError) as e:
        tail = getattr(e, "stderr", "") or ""
        return f"{type(e).__name__}: {e}" + (f"\n{tail.strip()[-2000:]}" if tail.strip() else "")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--pybada", default=str(HERE.parent / "build/pybada-venv/bin/python"),
                    help="python of the venv with pybada==0.1.14 ('none': no pyBADA)")
    ap.add_argument("--bada-dir", default=os.environ.get("BADATP_DEMO_DIR", str(HERE.parent / "build/dev/demo-data/BADA3")))
    ap.add_argument("--flights", type=int, default=200, help="flights: the first of synthetic_day(30000, 2026) (200)")
    ap.add_argument("--members", type=int, default=5, help="members per flight (5)")
    ap.add_argument("--chunk", type=int, default=25, help="flights per task, run()'s chunk (25)")
    ap.add_argument("--workers-max", type=int, default=2, help="LocalClusters of 1 ... this many workers (2; 0: no Dask)")
    ap.add_argument("--repeat", type=int, default=1, help="timed runs of each ensemble (1)")
    ap.add_argument("--rows", type=int, default=50, help="rows of the table of the pyBADA mission's flight (50)")
    ap.add_argument("--budget", type=float, default=1.0, help="seconds per per-flight measurement, each side (1)")
    a = ap.parse_args()
    if not 1 <= a.flights <= 30000 or a.members < 1 or a.chunk < 1 or a.workers_max < 0 or a.repeat < 1 or a.rows < 1:
        ap.error("--flights must be within 1 ... 30000, --members, --chunk, --repeat and --rows >= 1, --workers-max >= 0")

    import pandas as pd
    import pyarrow

    import badatp
    from badatp.ensemble import Spread, run
    from badatp.ensemble.synthetic import synthetic_day

    print("machine:", cpu_note(), flush=True)
    bada = str(Path(a.bada_dir).resolve())  # as run() names it: warm() fills the same caches
    traffic = synthetic_day(30000, 2026).head(a.flights).reset_index(drop=True)
    n_pred = a.flights * a.members
    types = ", ".join(f"{c} {n}" for c, n in traffic["aircraft"].value_counts().items())
    print(f"traffic: the first {a.flights} flights of synthetic_day(30000, 2026) ({types}; "
          f"{int(traffic['flight_plan'].notna().sum())} on flight plans), {a.members} members: {n_pred} predictions, "
          f"chunk {a.chunk} ({-(-a.flights // a.chunk)} chunks), seed 1, the default Spread")
    common = dict(members=a.members, seed=1, bada_dir=bada, chunk=a.chunk, progress=False)

    # ---- 1. serial
    print("serial ...", file=sys.stderr, flush=True)
    rows, notes = [], []
    t0 = time.perf_counter()
    warm(traffic, bada)
    notes.append(f"serial: warm-up in this process (imports, BADA data, {traffic['aircraft'].nunique()} aircraft) "
                 f"{time.perf_counter() - t0:.2f} s")
    best, med, res = timed(lambda: run(traffic, workers=0, **common), a.repeat)
    rows.append(("serial (workers=0)", best, med, res.report))

    # ---- 2. Dask
    if a.workers_max >= 1:
        import dask
        import distributed
        from distributed import Client, LocalCluster

        for k in range(1, a.workers_max + 1):
            print(f"LocalCluster of {k} ...", file=sys.stderr, flush=True)
            t0 = time.perf_counter()
            cluster = LocalCluster(n_workers=k, threads_per_worker=1, processes=True, dashboard_address=":0",
                                   silence_logs=logging.ERROR)
            client = Client(cluster)
            try:
                client.wait_for_workers(k)
                t_up = time.perf_counter() - t0
                t0 = time.perf_counter()
                pids = client.run(warm, traffic, bada)
                t_warm = time.perf_counter() - t0
                notes.append(f"LocalCluster(n_workers={k}): start-up {t_up:.2f} s (until {k} worker(s) up), "
                             f"warm-up of its {len(pids)} worker(s) (client.run) {t_warm:.2f} s")
                best, med, res = timed(lambda: run(traffic, client=client, **common), a.repeat)
                rows.append((f"LocalCluster, {k} worker{'s' if k > 1 else ''}", best, med, res.report))
            finally:
                client.close()
                cluster.close()

    print(f"\n{'ensemble run':28} {'wall best':>10} {'median':>9} {'flights/s':>10} {'pred./s':>9} "
          f"{'eff/serial':>10} {'eff/1 wkr':>9}  chunks per worker (busy s)")
    rate_serial = a.flights / rows[0][1]
    rate_one = a.flights / rows[1][1] if len(rows) > 1 else None
    for i, (name, best, med, rep) in enumerate(rows):
        k = i  # rows[0] is serial, rows[k] the k-worker cluster
        rate = a.flights / best
        eff_s = f"{rate / (k * rate_serial) * 100:9.0f}%" if k else f"{'-':>10}"
        eff_1 = f"{rate / (k * rate_one) * 100:8.0f}%" if k else f"{'-':>9}"
        per = " ".join(f"{w['chunks']} ({w['busy_s']:.2f})" for w in rep["workers"].values())
        print(f"{name:28} {best:8.3f} s {med:7.3f} s {rate:10.1f} {n_pred / best:9.1f} {eff_s} {eff_1}  {per}")
        if rep["failed_rows"]:
            notes.append(f"{name}: {rep['failed_rows']} of {n_pred} rows failed (their time counts)")
    print(f"(best and median of {a.repeat} run(s); flights/s, predictions/s and efficiencies from the best)")
    for n in notes:
        print("  " + n)

    # ---- 3. one flight against pyBADA's mission
    print("the mission's flight ...", file=sys.stderr, flush=True)
    ac = badatp.Database(bada).load("J2M")
    m_ref = ac.opf.m_ref_t * 1000.0
    dist = 600.0
    for _ in range(4):  # as bench_python.py: a 300 NM cruise, full climb power
        p = ac.predict(cruise_fl=350, distance_nm=dist, mass_kg=m_ref, reduced_power=False)
        dist += 300.0 - p.cruise.distance_m / NM
    table = pd.DataFrame({"id": [f"M{i + 1:05d}" for i in range(a.rows)], "aircraft": "J2M", "cruise_fl": 350.0,
                          "distance_nm": dist, "mass_kg": m_ref})
    last = {}

    def ensemble():
        last["r"] = run(table, members=1, seed=1, spread=Spread.none(), bada_dir=bada, workers=0, chunk=a.chunk,
                        reduced_power=False, progress=False)

    t_run, _ = median_time(ensemble, a.budget, 3)
    r = last["r"]
    t_chunks = sum(w["busy_s"] for w in r.report["workers"].values())
    t_one, _ = median_time(lambda: ac.predict(cruise_fl=350, distance_nm=dist, mass_kg=m_ref, reduced_power=False),
                           a.budget, 3)
    s = r.summary

    pyb = None
    if a.pybada.lower() != "none":
        print(f"pyBADA ({a.pybada}) ...", file=sys.stderr, flush=True)
        pyb = pybada_mission(a.pybada, a.budget)
    t_pyb = pyb["mission"]["median_s"] if isinstance(pyb, dict) else None

    def ratio(t):
        return f"{t_pyb / t:8.0f}x" if t_pyb else f"{'-':>9}"

    pyb_ms = f"{t_pyb * 1e3:9.1f}ms" if t_pyb else f"{'-':>11}"
    print(f"\nJ2M, FL350, 300 NM cruise, ISA, no wind, dt = 1 s: {a.rows} rows of {dist:.1f} NM, run(members=1, "
          f"spread=Spread.none(), workers=0, chunk={a.chunk}, reduced_power=False)")
    print(f"{'per prediction':58} {'badatp':>11} {'pyBADA':>11} {'ratio':>9}")
    print(f"{'run(): wall time / rows (median of runs)':58} {t_run / a.rows * 1e3:9.3f}ms {pyb_ms} {ratio(t_run / a.rows)}")
    print(f"{'  of it in predict_chunk (C++ call, Arrow table), last run':58} {t_chunks / a.rows * 1e3:9.3f}ms")
    print(f"{'the same flight, one Aircraft.predict() (all samples)':58} {t_one * 1e3:9.3f}ms {pyb_ms} {ratio(t_one)}")
    failed = int((s["error"] != "").sum())
    cruise_nm = float(s["tod_dist_nm"].iloc[0] - s["toc_dist_nm"].iloc[0])
    print(f"badatp's flight: {s['time_s'].iloc[0]:.0f} s, {s['fuel_kg'].iloc[0]:.1f} kg, cruise {cruise_nm:.1f} NM "
          f"(TOC to TOD), take-off mass {m_ref:.0f} kg; rows failed {failed}, distinct times "
          f"{s['time_s'].nunique()} (full climb power)")
    if isinstance(pyb, dict):
        tot = pyb["mission_totals"]
        cruise = tot["cruise"]["dist_nm"] + tot.get("cruise_speed_change", {}).get("dist_nm", 0.0)
        print(f"pyBADA's mission: {tot['total']['time_s']:.0f} s, {tot['total']['fuel_kg']:.1f} kg, cruise {cruise:.1f} NM, "
              f"take-off mass {pyb['mission_mass_kg']:.0f} kg; complete {pyb['mission_complete']}; median of "
              f"{pyb['mission']['samples']} missions (no reduced power)")
    elif pyb is not None:
        print(f"pyBADA: not measured: {pyb}")
    else:
        print("pyBADA: skipped (--pybada none)")

    # ---- 4. versions and the machine
    vers = f"badatp {badatp.__version__}, pyarrow {pyarrow.__version__}, pandas {pd.__version__}"
    if a.workers_max >= 1:
        vers += f", dask {dask.__version__}, distributed {distributed.__version__}"
    else:
        import importlib.metadata as md

        for d in ("dask", "distributed"):
            try:
                vers += f", {d} {md.version(d)}"
            except md.PackageNotFoundError:
                vers += f", {d} not installed"
    if isinstance(pyb, dict):
        vers += f"; pyBADA {pyb['pybada']}"
    print(f"\nversions: {vers}")
    print(f"machine after: {cpu_note()}")


if __name__ == "__main__":
    main()
