"""badatp.ensemble: members against Aircraft.predict(), draws that depend on (seed, id, member) only,
Dask (a real LocalCluster of worker processes) against a serial run bit for bit, a worker killed
mid-run, an interrupted command resumed, bad rows reported, the command line."""

import json
import math
import os
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import numpy as np
import pandas as pd
import pyarrow as pa
import pyarrow.dataset as ds
import pyarrow.parquet as pq
import pytest

import badatp
from badatp.ensemble import EnsembleError, Spread, TrafficError, member_normals, read_traffic, run

KT = 1852.0 / 3600.0
DEMO = os.environ.get("BADATP_DEMO_DIR")
PY = sys.executable
CLI = str(Path(sys.executable).with_name("badatp-ensemble"))


@pytest.fixture(scope="module")
def bada():
    if not DEMO or not Path(DEMO, "BZJT__.OPF").is_file():
        pytest.skip("BADATP_DEMO_DIR (the demo dataset) not set: run through ctest")
    return DEMO


@pytest.fixture(scope="module")
def db(bada):
    return badatp.Database(bada)


PLAN = {"aircraft": "J2M", "cruise_fl": 280, "mass_kg": 60000, "isa_dev_K": 4, "wind": {"from_deg": 250, "speed_kt": 30},
        "departure": {"name": "EDDF", "lat": 50.0333, "lon": 8.5706, "elevation_ft": 364},
        "destination": {"name": "LFPG", "lat": 49.0097, "lon": 2.5479, "elevation_ft": 392}, "route": []}


def small_table(n=12):
    """Short flights of five demo types, some with mass, ΔT, tailwind; two on flight plans."""
    rows = []
    types = [("J2M", 180, 250, 55000), ("TP2M", 110, 170, 18000), ("GA", 45, 60, 1000), ("BZJT", 200, 330, 6300),
             ("J2H", 260, 290, 140000)]
    for i in range(n):
        c, d, fl, m = types[i % len(types)]
        rows.append({"id": f"T{i:03d}", "aircraft": c, "cruise_fl": fl, "distance_nm": d + 7 * i,
                     "mass_kg": m if i % 3 else None, "isa_dev_K": (i % 4) * 3.0 - 4 if i % 2 else None,
                     "tailwind_kt": (-1) ** i * 15.0 if i % 5 else None})
    rows.append({"id": "P001", "aircraft": "J2M", "flight_plan": json.dumps(PLAN)})
    rows.append({"id": "P002", "aircraft": "J2M", "flight_plan": json.dumps(PLAN), "cruise_fl": 300, "mass_kg": 58000,
                 "wind_from_deg": 200, "wind_speed_kt": 45})
    return pd.DataFrame(rows, columns=["id", "aircraft", "cruise_fl", "distance_nm", "flight_plan", "mass_kg",
                                       "isa_dev_K", "tailwind_kt", "wind_from_deg", "wind_speed_kt"])


def exact_equal(a, b):
    """Two summaries equal bit for bit (NaN/<NA> where both are), with the first differing cells."""
    assert list(a.columns) == list(b.columns)
    assert len(a) == len(b), (len(a), len(b))
    for c in a.columns:
        x, y = a[c].to_numpy(), b[c].to_numpy()
        if x.dtype.kind == "f":
            same = (x.view(np.int64) == y.view(np.int64)) | (np.isnan(x) & np.isnan(y))
        else:
            same = np.array([(u is pd.NA and v is pd.NA) or (u is not pd.NA and v is not pd.NA and u == v)
                             for u, v in zip(x, y)])
        bad = np.flatnonzero(~same)
        assert len(bad) == 0, f"column {c}: {len(bad)} cells differ, first rows {[(int(i), x[i], y[i]) for i in bad[:5]]}"


def nan_none(x):
    return None if x is None or (isinstance(x, float) and math.isnan(x)) else x


def predict_row(db, row, member=None):
    """Aircraft.predict() of a traffic row with its values, or the member's (mass_kg, isa_dev_K,
    tailwind_kt or wind_from_deg and wind_speed_kt) where `member` gives them."""
    m = {} if member is None else member
    ac = db.load(row["aircraft"])
    args = dict(cruise_fl=nan_none(row.get("cruise_fl")), mass_kg=nan_none(m.get("mass_kg", row.get("mass_kg"))),
                isa_dev_K=nan_none(m.get("isa_dev_K", row.get("isa_dev_K"))))
    if isinstance(row.get("flight_plan"), str):
        frm = nan_none(m.get("wind_from_deg", row.get("wind_from_deg")))
        spd = nan_none(m.get("wind_speed_kt", row.get("wind_speed_kt")))
        wind = None if frm is None else {"from_deg": frm, "speed_mps": spd * KT}
        return ac.predict(flight_plan=json.loads(row["flight_plan"]), wind=wind, **args)
    tail = nan_none(m.get("tailwind_kt", row.get("tailwind_kt")))
    return ac.predict(distance_nm=row["distance_nm"], wind=None if tail is None else tail * KT, **args)


def test_deterministic_members_are_the_predictions(db, bada):
    t = small_table()
    res = run(t, members=1, seed=0, spread=Spread.none(), bada_dir=bada, workers=0)
    s = res.summary
    assert (s["error"] == "").all(), s[s["error"] != ""][["id", "error"]]
    for i, row in t.iterrows():
        p = predict_row(db, row.to_dict())
        r = s.iloc[i]
        assert r["id"] == row["id"] and r["member"] == 0
        got = (r["time_s"], r["fuel_kg"], r["toc_s"], r["tod_s"], r["toc_dist_nm"] * 1852, r["tod_dist_nm"] * 1852)
        want = (p.total.time_s, p.total.fuel_kg, p.toc.t_s, p.tod.t_s, p.toc.dist_m, p.tod.dist_m)
        assert got[:4] == want[:4], (row["id"], got, want)
        assert got[4:] == pytest.approx(want[4:], rel=1e-15), row["id"]  # (x / 1852 * 1852)
        assert r["cruise_fl"] == pytest.approx(p.cruise_h_m / 30.48, rel=1e-15)
        assert r["ceiling_limited"] == p.ceiling_limited
        assert r["level_lowered"] == p.level_lowered
    # The intent's options too: full climb power, expedited descent.
    full = run(t.head(3), members=1, spread=Spread.none(), bada_dir=bada, workers=0, reduced_power=False,
               expedited_descent=True).summary
    for i, row in t.head(3).iterrows():
        ac = db.load(row["aircraft"])
        p = ac.predict(cruise_fl=row["cruise_fl"], distance_nm=row["distance_nm"], mass_kg=nan_none(row["mass_kg"]),
                       isa_dev_K=nan_none(row["isa_dev_K"]),
                       wind=None if nan_none(row["tailwind_kt"]) is None else row["tailwind_kt"] * KT,
                       reduced_power=False, expedited_descent=True)
        assert (full["time_s"][i], full["fuel_kg"][i]) == (p.total.time_s, p.total.fuel_kg)
        assert full["time_s"][i] != s["time_s"][i]
    assert run(t.head(1), members=np.int64(2), seed=np.uint8(3), spread=Spread.none(), bada_dir=bada, workers=0,
               chunk=np.int32(1)).summary["member"].tolist() == [0, 1]
    with pytest.raises(ValueError, match="members must be an integer >= 1, got True"):
        run(t.head(1), members=True, workers=0)


def test_members_fly_their_drawn_inputs(db, bada):
    """A member's mass, ΔT and wind (as the summary reports them) flown by Aircraft.predict() give its
    result: exactly over a distance; on a plan to 1e-12 (the reported wind speed's kt round trip)."""
    t = small_table()
    sp = Spread(mass_sd_pct=4, isa_dev_sd_K=3, wind_sd_kt=12, wind_dir_sd_deg=10, cas_sd_kt=0, mach_sd=0)
    s = run(t, members=3, seed=11, spread=sp, bada_dir=bada, workers=0).summary
    assert (s["error"] == "").all()
    for _, r in s.iterrows():
        row = t[t["id"] == r["id"]].iloc[0].to_dict()
        if isinstance(row["flight_plan"], str):
            p = predict_row(db, row, r)
            # (measured: equal; 1e-12 allows the reported wind speed's kt round trip an ulp)
            assert r["time_s"] == pytest.approx(p.total.time_s, rel=1e-12) and r["fuel_kg"] == pytest.approx(p.total.fuel_kg, rel=1e-12)
        else:
            p = predict_row(db, row, {k: r[k] for k in ("mass_kg", "isa_dev_K", "tailwind_kt")})
            assert (r["time_s"], r["fuel_kg"]) == (p.total.time_s, p.total.fuel_kg), r["id"]


def test_spread_statistics_and_mass_clipping(bada):
    """400 members of one flight: the drawn perturbations have the asked standard deviations (within
    4 standard errors), the CAS offset shortens the flight, masses stay within the OPF's envelope."""
    n = 400
    t = pd.DataFrame([{"id": "S", "aircraft": "TP2M", "cruise_fl": 120, "distance_nm": 130, "mass_kg": 21000}])
    sp = Spread(mass_sd_kg=600, isa_dev_sd_K=2.5, wind_sd_kt=8, cas_sd_kt=6, mach_sd=0)
    s = run(t, members=n, seed=5, spread=sp, bada_dir=bada, workers=0, chunk=1).summary
    assert (s["error"] == "").all()
    se = 4 / math.sqrt(2 * n)
    assert np.std(s["isa_dev_K"]) == pytest.approx(2.5, rel=se)
    assert np.std(s["tailwind_kt"]) == pytest.approx(8, rel=se)
    assert np.std(s["cas_offset_kt"]) == pytest.approx(6, rel=se)
    assert abs(np.mean(s["cas_offset_kt"])) < 4 * 6 / math.sqrt(n)
    assert (s["mach_offset"] == 0).all()
    m_max = 21500
    assert s["mass_kg"].max() == m_max and (s["mass_kg"] == m_max).sum() > 0.1 * n  # 21000 + N(0, 600), clipped
    unclipped = s["mass_kg"][s["mass_kg"] < m_max]
    assert unclipped.min() > 21000 - 5 * 600
    # With the other inputs fixed, a faster schedule is a shorter flight.
    only_cas = run(t, members=40, seed=5, spread=Spread(mass_sd_pct=0, isa_dev_sd_K=0, wind_sd_kt=0, cas_sd_kt=6, mach_sd=0), bada_dir=bada,
                   workers=0).summary
    assert np.corrcoef(only_cas["cas_offset_kt"], only_cas["time_s"])[0, 1] < -0.9


def test_batch_columns_must_be_exact_arrays(db):
    """The C++ batch reads the caller's arrays without the GIL: a column of another dtype or layout is
    a TypeError naming it, not a converted temporary."""
    from badatp import _badatp

    n = 2
    cols = {k: np.full(n, np.nan) for k in ("cruise_fl", "distance_nm", "mass_kg", "isa_dev_K", "tailwind_kt",
                                            "wind_from_deg", "wind_speed_kt")}
    cols.update({k: np.zeros(n) for k in ("d_mass_kg", "d_mass_rel", "d_isa_K", "d_wind_u_kt", "d_wind_v_kt",
                                          "d_wind_rot_deg", "d_cas_kt", "d_mach")})
    cols.update(aircraft=np.zeros(n, np.int32), plan=np.full(n, -1, np.int32), distance_nm=np.array([300.0, 350.0]))
    r = _badatp._predict_batch([db.load("J2M")], [], cols)
    assert list(r["error"]) == ["", ""] and (r["time_s"] > 0).all()
    for key, bad in (("distance_nm", np.array([300.0, 350.0], np.float32)), ("d_mach", np.zeros(2 * n)[::2]),
                     ("aircraft", np.zeros(n, np.int64))):
        with pytest.raises(TypeError, match=f"column {key} must be a contiguous 1-D array"):
            _badatp._predict_batch([db.load("J2M")], [], {**cols, key: bad})


def test_draws_depend_on_seed_id_member_only():
    a = member_normals(7, "F1", 6)
    assert np.array_equal(a[:3], member_normals(7, "F1", 3))  # not on the number of members
    assert not np.array_equal(a, member_normals(7, "F2", 6))
    assert not np.array_equal(a, member_normals(8, "F1", 6))
    assert len({tuple(r) for r in a}) == 6


@pytest.fixture(scope="module")
def cluster2():
    from distributed import Client, LocalCluster

    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=":0") as c, Client(c) as cl:
        yield cl


@pytest.fixture(scope="module")
def cluster1():
    from distributed import Client, LocalCluster

    with LocalCluster(n_workers=1, threads_per_worker=1, processes=True, dashboard_address=":0") as c, Client(c) as cl:
        yield cl


def test_dask_equals_serial_for_workers_and_chunks(bada, cluster1, cluster2, tmp_path):
    t = small_table(20)
    args = dict(members=4, seed=3, bada_dir=bada)
    serial = run(t, workers=0, chunk=7, out=tmp_path / "serial", **args)
    for client, chunk in ((cluster2, 1), (cluster2, 3), (cluster1, 5), (cluster2, 50)):
        d = run(t, client=client, chunk=chunk, out=tmp_path / f"dask-{chunk}", **args)
        exact_equal(serial.summary, d.summary)
        exact_equal(serial.percentiles, d.percentiles)
        assert pq.read_table(tmp_path / "serial" / "summary.parquet").equals(pq.read_table(tmp_path / f"dask-{chunk}" / "summary.parquet"))
        workers = d.report["workers"]
        assert sum(w["chunks"] for w in workers.values()) == d.report["chunks"] == math.ceil(len(t) / chunk)
    assert len(run(t, client=cluster2, chunk=1, **args).report["workers"]) == 2  # both workers took chunks


# Fails when: the LocalCluster of run(workers=K) starts its workers with distributed's
# MALLOC_TRIM_THRESHOLD_=65536 alone (which turns glibc's dynamic mmap threshold off: a prediction's
# samples mapped and faulted in afresh each time, a fifth of the ensemble day's CPU time), also when an
# earlier cluster left that value in os.environ, or when it overrides malloc settings the user made.
def test_local_cluster_workers_keep_freed_memory(monkeypatch):
    import dask
    from badatp.ensemble import _run

    monkeypatch.setenv("MALLOC_TRIM_THRESHOLD_", "65536")  # as distributed's nannies leave it
    monkeypatch.delenv("MALLOC_MMAP_THRESHOLD_", raising=False)
    own = {}
    try:
        client, _ = _run._connect(None, None, 1, lambda s: None, own)
        env = client.run(lambda: {k: os.environ.get(k) for k in _run.WORKER_MALLOC_ENVIRON})
        assert list(env.values()) == [_run.WORKER_MALLOC_ENVIRON], env
    finally:
        for k in ("client", "cluster"):
            if k in own:
                own[k].close()
    assert os.environ["MALLOC_TRIM_THRESHOLD_"] == "65536" and "MALLOC_MMAP_THRESHOLD_" not in os.environ
    monkeypatch.setenv("MALLOC_TRIM_THRESHOLD_", "1000")
    assert _run._worker_malloc_environ() == {}
    monkeypatch.delenv("MALLOC_TRIM_THRESHOLD_")
    assert _run._worker_malloc_environ() == _run.WORKER_MALLOC_ENVIRON
    with dask.config.set({"distributed.nanny.pre-spawn-environ": {"MALLOC_TRIM_THRESHOLD_": "1000"}}):
        assert _run._worker_malloc_environ() == {}
    monkeypatch.setenv("MALLOC_MMAP_THRESHOLD_", "4096")
    assert _run._worker_malloc_environ() == {}


def test_worker_killed_mid_run(bada, cluster2, tmp_path):
    """SIGKILL one worker process while chunks run: Dask reruns its chunks; the result is complete and
    identical to a serial run."""
    t = small_table(60)
    args = dict(members=3, seed=9, bada_dir=bada)
    serial = run(t, workers=0, **args).summary
    cluster2.wait_for_workers(2)
    pids = cluster2.run(os.getpid)
    out = tmp_path / "killed"
    killed = {}

    def killer():
        chunks = out / "chunks"
        t0 = time.monotonic()
        while time.monotonic() - t0 < 60:
            n = len(list(chunks.glob("summary-*.parquet"))) if chunks.is_dir() else 0
            if n >= 3:
                addr, pid = sorted(pids.items())[0]
                running = cluster2.processing().get(addr, ())
                os.kill(pid, signal.SIGKILL)
                killed.update(addr=addr, after=n, running=len(running))
                return
            time.sleep(0.005)

    th = threading.Thread(target=killer)
    th.start()
    res = run(t, client=cluster2, chunk=1, out=out, **args)
    th.join()
    n_chunks = res.report["chunks"]
    assert killed, "the worker was not killed"
    assert killed["after"] < n_chunks - 5, f"killed too late to matter: after {killed['after']} of {n_chunks} chunks"
    assert killed["running"] >= 1, "the killed worker had no chunk to lose"
    assert len(res.summary) == len(t) * 3
    exact_equal(serial, res.summary)
    cluster2.wait_for_workers(2, timeout=60)
    assert set(cluster2.run(os.getpid).values()) != set(pids.values())  # the nanny started a new process


def test_a_failing_chunk_stops_the_run_resumably(cluster2, tmp_path):
    """A chunk that fails on its worker (here: a BADA directory the workers cannot read) stops the run
    with EnsembleIncomplete naming the chunk and the cause; nothing half-done is left as complete."""
    from badatp.ensemble import EnsembleIncomplete

    with pytest.raises(EnsembleIncomplete, match=r"chunk \d+ \(flights .*LoadError.*rerun to resume"):
        run(small_table(4), members=2, client=cluster2, bada_dir=tmp_path / "no-such-dir", out=tmp_path / "o", chunk=2)
    assert not (tmp_path / "o" / "summary.parquet").exists()


def cli(*args, check=True, **kw):
    p = subprocess.run([CLI, *map(str, args)], capture_output=True, text=True, **kw)
    if check and p.returncode != 0:
        raise AssertionError(f"exit {p.returncode}: {p.stderr}")
    return p


def test_interrupted_command_resumes(bada, tmp_path):
    """The command killed (SIGKILL) after some chunks: rerun, it keeps them and computes the rest; the
    result equals an uninterrupted run. Another run's options in that directory are refused."""
    table = tmp_path / "t.csv"
    small_table(40).to_csv(table, index=False)
    common = [table, "--members", 3, "--seed", 4, "--bada-dir", bada, "--workers", 0, "--chunk", 2]
    cli(*common, "--out", tmp_path / "clean")
    out = tmp_path / "cut"
    p = subprocess.Popen([CLI, *map(str, common), "--out", out], stderr=subprocess.DEVNULL)
    t0 = time.monotonic()
    while time.monotonic() - t0 < 120 and len(list((out / "chunks").glob("summary-*.parquet")) if (out / "chunks").is_dir() else []) < 4:
        time.sleep(0.005)
    p.send_signal(signal.SIGKILL)
    p.wait()
    written = len(list((out / "chunks").glob("summary-*.parquet")))
    assert 4 <= written < 20, written
    assert not (out / "summary.parquet").exists()
    (out / "chunks" / ".summary-000020.parquet.tmp-1-dead").write_bytes(b"half a file")  # as a kill mid-write leaves
    cli(*common, "--out", out)
    rep = json.loads((out / "report.json").read_text())
    assert rep["chunks_resumed"] == written and rep["chunks"] == 21  # 42 flights
    exact_equal(pd.read_parquet(tmp_path / "clean" / "summary.parquet"), pd.read_parquet(out / "summary.parquet"))
    again = cli(*common, "--out", out)  # everything there: nothing recomputed
    assert json.loads((out / "report.json").read_text())["predictions_run"] == 0, again.stderr
    # A damaged chunk file, and one of other rows, are computed again (3 members x 2 flights each).
    (out / "chunks" / "summary-000003.parquet").write_bytes(b"PAR1 damaged")
    os.replace(out / "chunks" / "summary-000005.parquet", out / "chunks" / "summary-000006.parquet")
    again = cli(*common, "--out", out)
    assert "summary-000003.parquet: unreadable" in again.stderr and "summary-000006.parquet: not the rows of flights 13 ... 14" in again.stderr
    assert json.loads((out / "report.json").read_text())["predictions_run"] == 3 * 2 * 3, again.stderr
    exact_equal(pd.read_parquet(tmp_path / "clean" / "summary.parquet"), pd.read_parquet(out / "summary.parquet"))
    bad = cli(table, "--members", 5, "--seed", 4, "--bada-dir", bada, "--workers", 0, "--chunk", 2, "--out", out, check=False)
    assert bad.returncode == 2 and "holds a run of other inputs" in bad.stderr and "members: 3 there, 5 here" in bad.stderr
    # A flight plan file changed since: refused (its text is part of the record).
    plan_table = tmp_path / "p.csv"
    (tmp_path / "plan.json").write_text(json.dumps(PLAN))
    plan_table.write_text("id,aircraft,flight_plan\nA,J2M,plan.json\n")
    cli(plan_table, "--members", 2, "--workers", 0, "--bada-dir", bada, "--out", tmp_path / "pl")
    (tmp_path / "plan.json").write_text(json.dumps({**PLAN, "cruise_fl": 300}))
    changed = cli(plan_table, "--members", 2, "--workers", 0, "--bada-dir", bada, "--out", tmp_path / "pl", check=False)
    assert changed.returncode == 2 and "the flight plans' contents differ" in changed.stderr
    # Chunks whose inputs are unknown are refused.
    (out / "run.json").unlink()
    nojson = cli(*common, "--out", out, check=False)
    assert nojson.returncode == 2 and "holds chunk files but" in nojson.stderr


def test_bad_rows_are_reported_and_the_rest_predicted(bada, tmp_path):
    rows = [
        "id,aircraft,cruise_fl,distance_nm,mass_kg,flight_plan",
        "ok1,J2M,250,200,,",
        "u1,XYZ9,250,200,,",
        "m1,J2M,250,200,500000,",
        "d1,J2M,250,-40,,",
        "n1,J2M,abc,200,,",
        "ok1,TP2M,150,100,,",
        "x1,J2M,250,,,",
        "j1,J2M,,,,\"{\"\"cruise_fl\"\": 300, \"\"departure\"\": {}}\"",
        "f1,J2M,,,,missing-plan.json",
        "b1,J2M,250,200,,plan.json",
        "ok2,GA,60,50,,",
        "r1,J2M,0,200,,",
        ",,,,,",
    ]
    (tmp_path / "plan.json").write_text(json.dumps(PLAN))
    table = tmp_path / "bad.csv"
    table.write_text("\n".join(rows) + "\n")
    p = cli(table, "--members", 2, "--bada-dir", bada, "--workers", 0, "--out", tmp_path / "o")
    s = pd.read_parquet(tmp_path / "o" / "summary.parquet")
    assert len(s) == 2 * 13  # every row, every member: none dropped
    err = s.groupby("id", sort=False)["error"].first()
    assert err["ok1"] == "" and err["ok2"] == ""
    assert "aircraft 'XYZ9'" in err["u1"]
    assert "mass_kg: 500000 kg is outside [34820, 68000] kg" in err["m1"]
    assert "distance_nm must be positive and finite, got -40" in err["d1"]
    assert f"{table}:6: column cruise_fl (field 3): expected a finite number, found 'abc'" in err["n1"]
    assert "distance_nm: the ground distance [NM] is needed without a flight plan" in err["x1"]
    assert err["j1"].startswith(f"{table}:9: flight_plan (inline):1:")  # the row, then the line and columns in the JSON
    assert "flight_plan: cannot read" in err["f1"] and "missing-plan.json" in err["f1"]
    assert "distance_nm: not with a flight plan" in err["b1"]
    assert f"{table}:13: column cruise_fl (field 3): expected a number in (0, 1000], found 0" in err["r1"]
    assert err[""] == f"{table}:14: id: empty; aircraft: empty"
    dup = s[(s["id"] == "ok1") & (s["aircraft"] == "TP2M")]
    assert (dup["error"].str.contains(f"id 'ok1' repeats the id of {table}:2")).all()
    good = s[s["error"] == ""]
    assert set(good["id"]) == {"ok1", "ok2"} and good["time_s"].notna().all()
    bad = s[s["error"] != ""]
    assert bad["time_s"].isna().all() and bad["fuel_kg"].isna().all()
    # A member that failed in the predictor keeps its inputs (to fly it again); a rejected row has none.
    assert bad.loc[bad["id"] == "d1", "mass_kg"].isna().all()
    # Fails when: a leg too short for its level is lost (it is flown lower, with the column and the note)
    # or one too short for any level stops naming the reason.
    short = run(pd.DataFrame([{"id": "S", "aircraft": "J2M", "cruise_fl": 370, "distance_nm": 120},
                              {"id": "T", "aircraft": "J2M", "cruise_fl": 370, "distance_nm": 2}]), members=2,
                bada_dir=bada, workers=0).summary
    lowered, none = short[short["id"] == "S"], short[short["id"] == "T"]
    assert (lowered["error"] == "").all() and lowered["level_lowered"].all() and lowered["time_s"].notna().all()
    assert (lowered["cruise_fl"] < 370).all() and np.allclose(lowered["requested_cruise_fl"], 370)
    assert lowered["note"].str.startswith("cruise level lowered from FL370 to FL").all()
    assert none["error"].str.contains("distance too short").all() and none["mass_kg"].notna().all()
    assert none["time_s"].isna().all() and none["level_lowered"].isna().all()
    t = pq.read_table(tmp_path / "o" / "summary.parquet")
    assert t.column("time_s").null_count == len(bad)  # nulls, not NaN, in the file
    assert not np.isnan(t.column("time_s").drop_null().to_numpy()).any()
    pct = pd.read_parquet(tmp_path / "o" / "percentiles.parquet")
    assert len(pct) == 13 and (pct.loc[pct["id"] == "u1", "failed"] == 2).all()
    assert pct.loc[pct["id"] == "u1", "time_s_p50"].isna().all() and pct.loc[pct["id"] == "ok2", "time_s_p50"].notna().all()
    ok2, row = s[s["id"] == "ok2"], pct[pct["id"] == "ok2"].iloc[0]
    for c in ("time_s", "fuel_kg"):
        for q in (5, 50, 95):
            assert row[f"{c}_p{q}"] == np.percentile(ok2[c].to_numpy(), q)
        assert row[f"{c}_mean"] == np.mean(ok2[c].to_numpy())
    assert "11 flights" in p.stderr


def test_table_errors_and_options(bada, tmp_path):
    nohead = tmp_path / "n.csv"
    nohead.write_text("name,type\nA,J2M\n")
    p = cli(nohead, "--out", tmp_path / "o", "--workers", 0, check=False)
    assert p.returncode == 2 and f"{nohead}:1: the header has no column 'id'" in p.stderr
    p = cli(tmp_path / "none.csv", "--out", tmp_path / "o", check=False)
    assert p.returncode == 2 and "no such file" in p.stderr
    p = cli(nohead, "--out", tmp_path / "o", "--members", 0, check=False)
    assert p.returncode == 2 and "--members must be >= 1" in p.stderr
    p = cli(nohead, "--out", tmp_path / "o", "--workers", 2, "--scheduler", "tcp://x:1", check=False)
    assert p.returncode == 2 and "not allowed with argument" in p.stderr
    p = cli(nohead, "--out", tmp_path / "o", "--wind-sd-kt", -1, check=False)
    assert p.returncode == 2 and "wind_sd_kt must be a finite number >= 0" in p.stderr
    p = cli(nohead, "--out", tmp_path / "o", "--dt", 0, check=False)
    assert p.returncode == 2 and "--dt must be positive and finite" in p.stderr
    afile = tmp_path / "afile"
    afile.write_text("x")
    ok = tmp_path / "ok.csv"
    ok.write_text("id,aircraft,distance_nm\nA,J2M,200\n")
    p = cli(ok, "--out", afile, "--workers", 0, "--bada-dir", bada, check=False)
    assert p.returncode == 2 and f"{afile}: cannot use as the output directory" in p.stderr
    (tmp_path / "o2").mkdir()
    (tmp_path / "o2" / "run.json").write_text("[]")
    p = cli(ok, "--out", tmp_path / "o2", "--workers", 0, "--bada-dir", bada, check=False)
    assert p.returncode == 2 and "run.json: not a record of badatp-ensemble" in p.stderr
    with pytest.raises(TrafficError, match="not a readable Parquet file"):
        bogus = tmp_path / "b.parquet"
        bogus.write_bytes(b"PAR1 not really")
        read_traffic(bogus)
    with pytest.raises(EnsembleError, match="no flights"):
        run(pd.DataFrame({"id": pd.Series([], dtype=str), "aircraft": pd.Series([], dtype=str)}), workers=0)


def test_csv_and_parquet_give_the_same_summary_and_samples(db, bada, tmp_path):
    t = small_table(6)
    t.to_csv(tmp_path / "t.csv", index=False)
    t.to_parquet(tmp_path / "t.parquet", index=False)
    a = cli(tmp_path / "t.csv", "--members", 2, "--seed", 1, "--bada-dir", bada, "--workers", 0, "--out", tmp_path / "a")
    cli(tmp_path / "t.parquet", "--members", 2, "--seed", 1, "--bada-dir", bada, "--workers", 0, "--out", tmp_path / "b")
    exact_equal(pd.read_parquet(tmp_path / "a" / "summary.parquet"), pd.read_parquet(tmp_path / "b" / "summary.parquet"))
    assert "wrote" in a.stderr
    # The samples, a Parquet dataset partitioned by flight: a member's are those of Aircraft.predict() of
    # its inputs (without the CAS/Mach offsets, which predict() has not).
    cli(tmp_path / "t.csv", "--members", 2, "--seed", 1, "--bada-dir", bada, "--workers", 0, "--out", tmp_path / "c",
        "--samples", "--cas-sd-kt", 0, "--mach-sd", 0)
    row = t[t["id"] == "T001"].iloc[0].to_dict()
    sc = pd.read_parquet(tmp_path / "c" / "summary.parquet")
    r = sc[(sc["id"] == "T001") & (sc["member"] == 1)].iloc[0]
    p = predict_row(db, row, {k: r[k] for k in ("mass_kg", "isa_dev_K", "tailwind_kt")})
    part = ds.partitioning(pa.schema([("id", pa.string())]), flavor="hive")
    got = ds.dataset(tmp_path / "c" / "samples", format="parquet", partitioning=part).to_table(
        filter=(ds.field("id") == "T001") & (ds.field("member") == 1)).to_pandas()
    assert len(got) == len(p.samples)
    for c in ("t_s", "h_m", "vtas", "mass_kg", "fuel_kg", "dist_m"):
        assert np.array_equal(got[c].to_numpy(), p.samples[c].to_numpy()), c
    assert got["lat_deg"].isna().all()  # over a distance: no position (null in the file)


def test_command_on_a_scheduler_address(bada, tmp_path):
    """`dask scheduler` and `dask worker` processes, as on a cluster, and --scheduler tcp://...: the
    same summary as a serial run."""
    dask = str(Path(sys.executable).with_name("dask"))
    sf = tmp_path / "scheduler.json"
    procs = [subprocess.Popen([dask, "scheduler", "--port", "0", "--no-dashboard", "--scheduler-file", sf],
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)]
    try:
        t0, addr = time.monotonic(), None
        while addr is None and time.monotonic() - t0 < 60:
            try:
                addr = json.loads(sf.read_text())["address"]
            except (OSError, ValueError, KeyError):  # not there or not whole yet
                time.sleep(0.05)
        assert addr, "the scheduler did not start"
        procs.append(subprocess.Popen([dask, "worker", "--scheduler-file", sf, "--nworkers", "2", "--nthreads", "1",
                                       "--no-dashboard"], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL))
        table = tmp_path / "t.csv"
        small_table(10).to_csv(table, index=False)
        common = [table, "--members", 3, "--seed", 2, "--bada-dir", bada, "--chunk", 2]
        cli(*common, "--workers", 0, "--out", tmp_path / "serial")
        p = cli(*common, "--scheduler", addr, "--out", tmp_path / "remote", timeout=300)
        assert f"scheduler {addr}" in p.stderr
        exact_equal(pd.read_parquet(tmp_path / "serial" / "summary.parquet"), pd.read_parquet(tmp_path / "remote" / "summary.parquet"))
        workers = json.loads((tmp_path / "remote" / "report.json").read_text())["workers"]
        assert "serial" not in workers and sum(w["chunks"] for w in workers.values()) == 6
    finally:
        for p in reversed(procs):
            p.terminate()
        for p in procs:
            p.wait(timeout=60)
