"""Running an ensemble: chunks of flights, each one call into the C++ predictor, serially or on Dask,
written atomically as they complete (a rerun resumes), then the summary and the percentiles."""

from __future__ import annotations

import contextlib
import functools
import json
import logging
import os
import sys
import time
import urllib.parse
import uuid
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable

import numpy as np

from .. import _badatp
from .._badatp import Database, LoadError
from ._members import Spread, member_normals, perturbations
from ._traffic import Traffic, read_traffic

__all__ = ["EnsembleError", "EnsembleIncomplete", "EnsembleResult", "predict_chunk", "run"]

#: The layout of an output directory (run.json's "format").
FORMAT = 1
_NM = 1852.0

#: The summary's columns: (name, Arrow type name, meaning). The first four identify the row.
SUMMARY_COLUMNS: tuple[tuple[str, str, str], ...] = (
    ("id", "", "the flight's id (the traffic table's type)"),
    ("member", "int32", "member 0 ... N-1"),
    ("aircraft", "string", "the aircraft code as given"),
    ("model", "string", "the BADA model flown (file stem), null when the code is unknown"),
    ("error", "string", "'' when predicted, else why not"),
    ("time_s", "float64", "time from take-off to landing [s]"),
    ("fuel_kg", "float64", "fuel burnt [kg]"),
    ("toc_s", "float64", "time of the top of climb [s]"),
    ("toc_dist_nm", "float64", "distance of the top of climb [NM]"),
    ("tod_s", "float64", "time of the top of descent [s]"),
    ("tod_dist_nm", "float64", "distance of the top of descent [NM]"),
    ("distance_nm", "float64", "ground distance flown [NM]"),
    ("cruise_fl", "float64", "flight level of the cruise [FL] (below the request: ceiling_limited, level_lowered)"),
    ("ceiling_limited", "bool", "the climb levelled off below the requested level"),
    ("level_lowered", "bool", "the distance is too short for the requested level: cruise_fl is the highest that fits"),
    ("requested_cruise_fl", "float64", "the requested flight level [FL] when level_lowered (else null)"),
    ("constraints_missed", "int32", "flight plan constraints not met"),
    ("holdings", "int32", "holdings flown"),
    ("landing_error_m", "float64", "landing point minus destination [m]"),
    ("climb_time_s", "float64", "climb time [s]"),
    ("climb_fuel_kg", "float64", "climb fuel [kg]"),
    ("cruise_time_s", "float64", "cruise time [s]"),
    ("cruise_fuel_kg", "float64", "cruise fuel [kg]"),
    ("descent_time_s", "float64", "descent time [s]"),
    ("descent_fuel_kg", "float64", "descent fuel [kg]"),
    ("mass_kg", "float64", "the member's take-off mass [kg]"),
    ("isa_dev_K", "float64", "the member's temperature deviation [K]"),
    ("tailwind_kt", "float64", "the member's tailwind over a distance [kt] (null on a flight plan)"),
    ("wind_from_deg", "float64", "the member's wind direction on a flight plan [deg] (null over a distance)"),
    ("wind_speed_kt", "float64", "the member's wind speed on a flight plan [kt] (null over a distance)"),
    ("cas_offset_kt", "float64", "the member's offset of the schedule's CAS [kt]"),
    ("mach_offset", "float64", "the member's offset of the schedule's Mach [-]"),
    ("note", "string", "the predictor's remarks (ceiling, capped thrust, level lowered)"),
)
_M_TO_NM = {"toc_dist_nm": "toc_dist_m", "tod_dist_nm": "tod_dist_m", "distance_nm": "distance_m"}


class EnsembleError(RuntimeError):
    """An ensemble that cannot run (an output directory of another run, no flights)."""


class EnsembleIncomplete(EnsembleError):
    """A run that stopped before it was written whole (a chunk's task raised, or died with more workers
    than Dask's allowed-failures, or a write failed); the chunks written are kept: the same run again
    resumes from them."""


@dataclass
class EnsembleResult:
    """What run() returns: the tables (pandas DataFrames) and how the run went."""

    summary: Any
    """one row per flight and member (SUMMARY_COLUMNS)"""
    percentiles: Any
    """one row per flight: members, failed, p5/p50/p95 of time_s and fuel_kg"""
    report: dict = field(default_factory=dict)
    """wall time, predictions per second, chunks per worker, chunks resumed"""
    out: Path | None = None


@functools.lru_cache(maxsize=8)
def _database(bada_dir: str | None) -> Database:
    return Database(bada_dir) if bada_dir else Database()


def _aircraft(db: Database, code: str, cache: dict) -> Any:
    """The loaded aircraft, or the LoadError's message."""
    if code not in cache:
        try:
            cache[code] = db.load(code)
        except LoadError as e:
            cache[code] = f"aircraft '{code}': {e}"
    return cache[code]


_AIRCRAFT_CACHE: dict = {}


def _chunk_aircraft(chunk: Traffic, bada_dir: str | None) -> tuple[list[str], list[str | None], list[Any], np.ndarray]:
    """The aircraft of a chunk's flights: the rows' errors with those of unknown codes added, each
    flight's model (file stem), the models loaded (once each) and each flight's index into them (-1:
    none)."""
    db = _database(bada_dir)
    cache = _AIRCRAFT_CACHE.setdefault(bada_dir, {})
    n_f = len(chunk)
    errors = list(chunk.errors)
    model_names: list[str | None] = [None] * n_f
    ac_list: list[Any] = []
    ac_index: dict[str, int] = {}
    flight_ac = np.full(n_f, -1, dtype=np.int32)
    for i in range(n_f):
        if errors[i]:
            continue
        a = _aircraft(db, chunk.aircraft[i], cache)
        if isinstance(a, str):
            errors[i] = a
            continue
        model_names[i] = a.stem
        if a.stem not in ac_index:
            ac_index[a.stem] = len(ac_list)
            ac_list.append(a)
        flight_ac[i] = ac_index[a.stem]
    return errors, model_names, ac_list, flight_ac


def _chunk_plans(chunk: Traffic, flights: np.ndarray) -> tuple[list[tuple[str, str]], np.ndarray]:
    """The plans of the chunk's flights, once each, and each flight's index into them (-1: none)."""
    plan_texts: list[tuple[str, str]] = []
    flight_plan = np.full(len(chunk), -1, dtype=np.int32)
    for i in flights:
        if chunk.plans[i] is not None:
            flight_plan[i] = len(plan_texts)
            plan_texts.append(chunk.plans[i])
    return plan_texts, flight_plan


def _prediction_columns(chunk: Traffic, members: int, seed: int, spread: Spread, flights: np.ndarray,
                        flight_ac: np.ndarray, flight_plan: np.ndarray) -> tuple[np.ndarray, dict[str, np.ndarray]]:
    """One prediction per (flight, member) of the flights without a row error: the flight of each
    and the columns of _predict_batch (the member's perturbed inputs)."""
    rep = np.repeat(flights, members)
    z = np.concatenate([member_normals(seed, chunk.keys[i], members) for i in flights]) if len(flights) else np.zeros((0, 7))
    cols: dict[str, np.ndarray] = {
        "aircraft": np.ascontiguousarray(flight_ac[rep]),
        "plan": np.ascontiguousarray(flight_plan[rep]),
    }
    for k, v in chunk.numeric.items():
        cols[k] = np.ascontiguousarray(v[rep], dtype=np.float64)
    for k, v in perturbations(spread, z).items():
        cols[k] = np.ascontiguousarray(v, dtype=np.float64)
    return rep, cols


def _summary_column(name: str, typ: str, n: int, pos: np.ndarray, r: dict | None, notes: np.ndarray,
                    failed: np.ndarray) -> Any:
    """A result column of the summary (SUMMARY_COLUMNS[5:]): the predictions at pos, null elsewhere."""
    import pyarrow as pa

    if name == "note":
        return pa.array(notes, pa.string())
    src = _M_TO_NM.get(name, name)
    if typ == "float64":
        v = np.full(n, np.nan)
        if r is not None:
            v[pos] = r[src] / _NM if name in _M_TO_NM else r[src]
        return pa.array(v, pa.float64(), mask=np.isnan(v))
    dtype = bool if typ == "bool" else np.int32
    v = np.zeros(n, dtype=dtype)
    if r is not None:
        v[pos] = r[src].astype(dtype)
    return pa.array(v, mask=failed)


def _chunk_summary(chunk: Traffic, members: int, flights: np.ndarray, errors: list[str],
                   model_names: list[str | None], r: dict | None) -> Any:
    """The summary: every flight's members, predicted or with the row's error."""
    import pyarrow as pa

    n_f = len(chunk)
    n = n_f * members
    pos = (np.repeat(flights * members, members) + np.tile(np.arange(members), len(flights))).astype(np.int64)
    out_err = np.repeat(np.array(errors, dtype=object), members)
    notes = np.full(n, "", dtype=object)
    if r is not None:
        out_err[pos] = np.array(r["error"], dtype=object)
        notes[pos] = np.array(r["note"], dtype=object)
    failed = out_err != ""
    where = np.repeat(np.array(chunk.where, dtype=object), members)
    out_err[failed] = where[failed] + ": " + out_err[failed]  # each error names its row
    arrays: dict[str, Any] = {}
    ids = [chunk.ids[i] for i in range(n_f) for _ in range(members)]
    arrays["id"] = pa.array(ids, chunk.id_type or pa.string())
    arrays["member"] = pa.array(np.tile(np.arange(members, dtype=np.int32), n_f))
    arrays["aircraft"] = pa.array(np.repeat(np.array(chunk.aircraft, dtype=object), members), pa.string())
    arrays["model"] = pa.array(np.repeat(np.array(model_names, dtype=object), members), pa.string())
    arrays["error"] = pa.array(out_err, pa.string())
    for name, typ, _ in SUMMARY_COLUMNS[5:]:
        arrays[name] = _summary_column(name, typ, n, pos, r, notes, failed)
    return pa.table(arrays)


def _chunk_samples(chunk: Traffic, members: int, flights: np.ndarray, r: dict | None, predictions: int) -> dict:
    """{flight key: pyarrow.Table of its members' samples} ({} when nothing was predicted)."""
    import pyarrow as pa

    out_samples: dict = {}
    if r is None:
        return out_samples
    s = r["samples"]
    which = s.pop("prediction")
    order = np.argsort(which, kind="stable")
    bounds = np.searchsorted(which[order], np.arange(predictions + 1))
    for j, i in enumerate(flights):
        lo, hi = bounds[j * members], bounds[(j + 1) * members]
        idx = order[lo:hi]
        member = (which[idx] - j * members).astype(np.int32)
        cols_s = {"member": pa.array(member)}  # the id is the partition's (samples/id=<id>/)
        for k, v in s.items():
            v = v[idx]
            cols_s[k] = pa.array(v, mask=np.isnan(v)) if v.dtype.kind == "f" else pa.array(v)
        out_samples[chunk.keys[i]] = pa.table(cols_s)
    return out_samples


def _chunk_stats(t0: float, flights: int, predictions: int) -> dict:
    """The time a chunk took, its size, and where it ran (the Dask worker, or 'serial')."""
    stats = {"seconds": time.perf_counter() - t0, "flights": flights, "predictions": predictions, "pid": os.getpid()}
    try:
        from distributed import get_worker

        stats["worker"] = get_worker().address
    except (ImportError, ValueError):
        stats["worker"] = "serial"
    return stats


def predict_chunk(chunk: Traffic, members: int, seed: int, spread: Spread, *, bada_dir: str | None = None,
                  dt: float = 1.0, model: str = "bada37", samples: bool = False, reduced_power: bool = True,
                  expedited_descent: bool = False) -> dict:
    """Predict every member of every flight of a chunk in one call into the C++ predictor. Returns
    {'summary': pyarrow.Table (rows in flight, member order), 'samples': {flight key: pyarrow.Table} or
    None, 'stats': {...}}. The result depends only on the rows and the arguments."""
    import pyarrow  # noqa: F401  (the tables: fails here, before the predictions, without it)

    t0 = time.perf_counter()
    errors, model_names, ac_list, flight_ac = _chunk_aircraft(chunk, bada_dir)
    flights = np.flatnonzero(np.array([not e for e in errors], dtype=bool))
    plan_texts, flight_plan = _chunk_plans(chunk, flights)
    rep, cols = _prediction_columns(chunk, members, seed, spread, flights, flight_ac, flight_plan)
    r = (_badatp._predict_batch(ac_list, plan_texts, cols, dt=dt, model=model, reduced_power=reduced_power,
                                expedited_descent=expedited_descent, samples=samples) if len(rep) else None)
    summary = _chunk_summary(chunk, members, flights, errors, model_names, r)
    out_samples = _chunk_samples(chunk, members, flights, r, len(rep)) if samples else None
    return {"summary": summary, "samples": out_samples, "stats": _chunk_stats(t0, len(chunk), int(len(rep)))}


def _integer(x: Any, name: str, least: int) -> int:
    """An integer argument (Python or NumPy; not a bool) of at least `least`."""
    import operator

    try:
        if isinstance(x, (bool, np.bool_)):
            raise TypeError
        v = operator.index(x)
    except TypeError:
        raise ValueError(f"{name} must be an integer >= {least}, got {x!r}") from None
    if v < least:
        raise ValueError(f"{name} must be an integer >= {least}, got {x!r}")
    return v


def _cores() -> int:
    """The cores this process may run on (its affinity where the system has one, as in a container)."""
    try:
        return len(os.sched_getaffinity(0)) or 1
    except AttributeError:  # macOS, Windows
        return os.cpu_count() or 1


def _chunk_task(chunk: Traffic, members: int, seed: int, spread: Spread, options: dict) -> dict:
    return predict_chunk(chunk, members, seed, spread, **options)


def _atomic_write(path: Path, write: Callable[[Path], None]) -> None:
    """write(tmp), flushed to disk, then renamed onto path (the directory flushed too): a reader sees
    the old file or the whole new one, after a kill or a power loss."""
    tmp = path.with_name(f".{path.name}.tmp-{os.getpid()}-{uuid.uuid4().hex[:8]}")
    try:
        write(tmp)
        fd = os.open(tmp, os.O_RDONLY)
        try:
            os.fsync(fd)
        finally:
            os.close(fd)
        os.replace(tmp, path)
        fd = os.open(path.parent, os.O_RDONLY)
        try:
            os.fsync(fd)
        finally:
            os.close(fd)
    finally:
        if tmp.exists():
            tmp.unlink()


def _write_table(table: Any, path: Path) -> None:
    import pyarrow.parquet as pq

    _atomic_write(path, lambda tmp: pq.write_table(table, tmp))


def _chunk_path(out: Path, k: int) -> Path:
    return out / "chunks" / f"summary-{k:06d}.parquet"


def _sample_path(out: Path, key: str) -> Path:
    return out / "samples" / f"id={urllib.parse.quote(key, safe='')}" / "part-0.parquet"


def _digest_dir(d: str | None) -> str:
    """SHA-256 over the names and contents of a BADA directory's files (None: the packaged data)."""
    import hashlib

    from .. import DATA_DIR

    h = hashlib.sha256()
    root = Path(d) if d is not None else DATA_DIR
    try:
        for f in sorted(p for p in root.iterdir() if p.is_file()):
            h.update(f.name.encode() + b"\0")
            h.update(f.read_bytes())
    except OSError:
        return "unreadable here"  # a cluster's directory may exist on its workers only
    return h.hexdigest()


def _record(traffic: Traffic, members: int, seed: int, spread: Spread, chunk: int, options: dict) -> dict:
    """What a run's results depend on (run.json): a rerun resumes only when all of it is equal."""
    import hashlib

    from .. import __version__
    from ._members import STREAM_VERSION

    plans = hashlib.sha256()
    for p in traffic.plans:
        plans.update(b"-" if p is None else p[0].encode("utf-8") + b"\0")
    return {
        "format": FORMAT,
        "badatp": __version__,
        "numpy": np.__version__,  # the draws (NumPy's PCG64 and normal sampler)
        "stream": STREAM_VERSION,
        "traffic": {"source": traffic.source, "sha256": traffic.sha256, "flights": len(traffic),
                    "flight_plans_sha256": plans.hexdigest()},
        "members": members,
        "seed": seed,
        "spread": spread.as_dict(),
        "chunk": chunk,
        "dt": options["dt"],
        "model": options["model"],
        "samples": options["samples"],
        "reduced_power": options["reduced_power"],
        "expedited_descent": options["expedited_descent"],
        "bada_dir": options["bada_dir"],
        "bada_sha256": _digest_dir(options["bada_dir"]),
    }


def _differences(a: dict, b: Any) -> list[str]:
    """What differs between this run's record a and the record b found in the directory."""
    if not isinstance(b, dict):
        return ["run.json: not a record of badatp-ensemble"]
    d = []
    for k in a:
        if k == "traffic":
            continue
        if a[k] != b.get(k):
            d.append(f"{k}: {b.get(k)!r} there, {a[k]!r} here")
    ta, tb = a["traffic"], b.get("traffic") if isinstance(b.get("traffic"), dict) else {}
    if ta["sha256"] != tb.get("sha256"):
        d.insert(0, f"traffic: {tb.get('source')} (sha256 {str(tb.get('sha256'))[:12]}) there, "
                    f"{ta['source']} (sha256 {ta['sha256'][:12]}) here")
    elif ta["flight_plans_sha256"] != tb.get("flight_plans_sha256"):
        d.insert(0, "traffic: the flight plans' contents differ")
    return d


def _chunk_matches(table: Any, part: Traffic, members: int) -> bool:
    """A chunk file holds the rows of these flights and members (in order)."""
    from ._traffic import _key

    if table.num_rows != len(part) * members or "id" not in table.column_names:
        return False
    ids = table.column("id").to_pylist()[::members]
    return [_key(v) for v in ids] == part.keys


def _percentiles(summary: Any, members: int) -> Any:
    """One row per flight (summary rows are in flight, member order, members rows each)."""
    import pyarrow as pa

    n_f = summary.num_rows // members
    firsts = pa.array(np.arange(n_f, dtype=np.int64) * members)
    err = np.array(summary.column("error").to_pylist(), dtype=object).reshape(n_f, members)
    cols: dict[str, Any] = {
        "id": summary.column("id").take(firsts),
        "aircraft": summary.column("aircraft").take(firsts),
        "members": pa.array(np.full(n_f, members, dtype=np.int32)),
        "failed": pa.array((err != "").sum(axis=1).astype(np.int32)),
    }
    for name in ("time_s", "fuel_kg"):
        v = summary.column(name).to_numpy(zero_copy_only=False).astype(np.float64).reshape(n_f, members)
        rows = ~np.isnan(v).all(axis=1)  # flights with a predicted member (the others: null)
        # Linear interpolation between order statistics (NumPy's default) over the predicted members.
        for stat, f in (("p5", lambda x: np.nanpercentile(x, 5, axis=1)), ("p50", lambda x: np.nanpercentile(x, 50, axis=1)),
                        ("p95", lambda x: np.nanpercentile(x, 95, axis=1)), ("mean", lambda x: np.nanmean(x, axis=1))):
            p = np.full(n_f, np.nan)
            p[rows] = f(v[rows])
            cols[f"{name}_{stat}"] = pa.array(p, mask=~rows)
    first = [next((e for e in row if e), "") for row in err]
    cols["error"] = pa.array(first, pa.string())
    return pa.table(cols)


def _progress(total: int, enabled: bool | None):
    from tqdm import tqdm

    return tqdm(total=total, unit="flight", desc="badatp-ensemble", disable=(None if enabled is None else not enabled),
                file=sys.stderr, smoothing=0.1)


def _check_arguments(members: Any, seed: Any, chunk: Any, workers: Any, dt: float,
                     model: str) -> tuple[int, int, int, int | None]:
    """run()'s numbers checked (ValueError naming the argument): members, seed, chunk, workers."""
    members = _integer(members, "members", 1)
    seed = _integer(seed, "seed", 0)
    chunk = _integer(chunk, "chunk", 1)
    workers = None if workers is None else _integer(workers, "workers", 0)
    if not (dt > 0 and np.isfinite(dt)):
        raise ValueError(f"dt must be positive and finite, got {dt!r}")
    if model not in ("bada37", "pressure-altitude"):
        raise ValueError(f"model must be 'bada37' or 'pressure-altitude', got {model!r}")
    return members, seed, chunk, workers


def _open_traffic(traffic: Any, say: Callable[[str], None]) -> Traffic:
    """The traffic table read; EnsembleError when it has no flights."""
    tr = read_traffic(traffic)
    if len(tr) == 0:
        raise EnsembleError(f"{tr.source}: no flights")
    if tr.ignored_columns:
        say(f"{tr.source}: ignored columns {', '.join(tr.ignored_columns)}")
    return tr


def _options(bada_dir: str | os.PathLike | None, remote: bool, dt: float, model: str, samples: bool,
             reduced_power: bool, expedited_descent: bool) -> dict:
    """The keyword arguments of predict_chunk, the database opened once here: a bad one fails here, not
    in every task (unless remote, a client or a scheduler given, and the directory is not here: it may
    exist on the cluster's workers only)."""
    bada = str(Path(bada_dir).resolve()) if bada_dir is not None else None
    if bada is None or Path(bada).exists() or not remote:
        _database(bada)
    return {"bada_dir": bada, "dt": float(dt), "model": model, "samples": bool(samples),
            "reduced_power": bool(reduced_power), "expedited_descent": bool(expedited_descent)}


@dataclass
class _Run:
    """A run's inputs, its chunks (flights [start, stop) each) and what it has so far: the chunks'
    summaries by index (resumed or computed), the seconds of each worker's chunks, the predictions run."""

    traffic: Traffic
    members: int
    seed: int
    spread: Spread
    options: dict
    bounds: list[tuple[int, int]]
    outdir: Path | None
    say: Callable[[str], None]
    done: dict[int, Any] = field(default_factory=dict)
    per_worker: dict[str, list[float]] = field(default_factory=dict)
    predictions: int = 0

    @property
    def n_chunks(self) -> int:
        return len(self.bounds)

    def part(self, k: int) -> Traffic:
        return self.traffic.take(*self.bounds[k])

    def flights(self, k: int) -> int:
        return self.bounds[k][1] - self.bounds[k][0]

    def take(self, k: int, res: dict) -> None:
        """A chunk's result: written (with an output directory), then counted."""
        if self.outdir is not None:
            try:
                _write_chunk(self.outdir, k, res)
            except OSError as e:
                raise EnsembleIncomplete(f"chunk {k}: cannot write into {self.outdir}: {e.strerror or e}; "
                                         f"{len(self.done)} of {self.n_chunks} chunks are complete (rerun to resume)"
                                         ) from None
        self.done[k] = res["summary"]
        st = res["stats"]
        self.per_worker.setdefault(st["worker"], []).append(st["seconds"])
        self.predictions += st["predictions"]


def _plan_chunks(n: int, chunk: int) -> list[tuple[int, int]]:
    """The flights [start, stop) of each chunk of `chunk` flights."""
    n_chunks = (n + chunk - 1) // chunk
    return [(k * chunk, min(n, (k + 1) * chunk)) for k in range(n_chunks)]


def _write_chunk(out: Path, k: int, res: dict) -> None:
    """A chunk's samples, then its summary (last: the chunk is complete)."""
    if res["samples"] is not None:
        for key, t in res["samples"].items():
            p = _sample_path(out, key)
            p.parent.mkdir(parents=True, exist_ok=True)
            _write_table(t, p)
    _write_table(res["summary"], _chunk_path(out, k))


def _read_record(rj: Path, chunks_dir: Path) -> Any:
    """The record run.json of an output directory (None: none yet); EnsembleError for a damaged one,
    or chunk files without one."""
    if rj.exists():
        try:
            return json.loads(rj.read_text())
        except (ValueError, UnicodeDecodeError) as e:
            raise EnsembleError(f"{rj}: not a record of badatp-ensemble ({e}): choose another output directory "
                                "or delete it") from None
    if any(chunks_dir.glob("summary-*.parquet")):
        raise EnsembleError(f"{chunks_dir} holds chunk files but {rj} is missing: their inputs are unknown; "
                            "choose another output directory or delete it")
    return None


def _open_record(r: _Run, chunk: int) -> None:
    """The output directory made ready: its run.json written, or checked to be this run's; the files of
    killed runs removed. EnsembleError when the directory cannot be used."""
    outdir = r.outdir
    rec = _record(r.traffic, r.members, r.seed, r.spread, chunk, r.options)
    chunks_dir = outdir / "chunks"
    rj = outdir / "run.json"
    try:
        chunks_dir.mkdir(parents=True, exist_ok=True)
        old = _read_record(rj, chunks_dir)
        if old is not None:
            diff = _differences(rec, old)
            if diff:
                raise EnsembleError(f"{outdir} holds a run of other inputs ({'; '.join(diff)}): choose another output "
                                    "directory or delete it")
        else:
            _atomic_write(rj, lambda tmp: tmp.write_text(json.dumps(rec, indent=2) + "\n"))
        for stale in chunks_dir.glob(".summary-*.parquet.tmp-*"):  # left by a killed run
            stale.unlink()
    except OSError as e:
        raise EnsembleError(f"{outdir}: cannot use as the output directory: {e.strerror or e}") from None


def _resume(r: _Run) -> None:
    """The chunk files of an earlier run of the same inputs taken as done (a damaged one, or one of
    other rows, is computed again)."""
    import pyarrow.parquet as pq

    for k in range(r.n_chunks):
        p = _chunk_path(r.outdir, k)
        if p.exists():
            try:
                t = pq.read_table(p)
            except Exception as e:  # a damaged file (written whole, then damaged): computed again
                r.say(f"{p}: unreadable ({e}); computing the chunk again")
                continue
            if _chunk_matches(t, r.part(k), r.members):
                r.done[k] = t
            else:
                r.say(f"{p}: not the rows of flights {r.bounds[k][0] + 1} ... {r.bounds[k][1]}; computing the chunk again")
    if r.done:
        r.say(f"{r.outdir}: resuming, {len(r.done)} of {r.n_chunks} chunks already written")


#: glibc malloc settings of the LocalCluster's workers: freed memory is kept for the next prediction.
WORKER_MALLOC_ENVIRON = {"MALLOC_MMAP_THRESHOLD_": str(32 << 20), "MALLOC_TRIM_THRESHOLD_": str(64 << 20)}


def _worker_malloc_environ() -> dict[str, str]:
    """The malloc variables for the LocalCluster's workers: WORKER_MALLOC_ENVIRON where they would get
    distributed's own MALLOC_TRIM_THRESHOLD_ (65536, from its configuration or left in os.environ by
    an earlier cluster) and no MALLOC_MMAP_THRESHOLD_; none where the user set either (configuration
    or environment). That trim threshold, set explicitly, also turns off glibc's dynamic mmap
    threshold: every block of 128 KiB or more (a prediction's samples) was then mapped afresh and
    unmapped when freed, some 520 page faults per prediction and a fifth of a day's CPU time in the
    kernel (README "Worked example")."""
    import dask
    import distributed  # noqa: F401 (its configuration's defaults)

    cfg = dask.config.get("distributed.nanny.pre-spawn-environ", default={}) or {}

    def effective(k: str) -> str | None:  # distributed gives os.environ precedence over its configuration
        return os.environ.get(k, None if cfg.get(k) is None else str(cfg[k]))

    if effective("MALLOC_TRIM_THRESHOLD_") in (None, "65536") and effective("MALLOC_MMAP_THRESHOLD_") is None:
        return dict(WORKER_MALLOC_ENVIRON)
    return {}


@contextlib.contextmanager
def _worker_environ(extra: dict[str, str]):
    """distributed's pre-spawn environment with `extra`, in its configuration (kept by each nanny for
    a restarted worker) and in os.environ (which distributed reads first), restored afterwards."""
    import dask

    before = {k: os.environ.get(k) for k in extra}
    cfg = dict(dask.config.get("distributed.nanny.pre-spawn-environ", default={}) or {})
    os.environ.update(extra)
    try:
        with dask.config.set({"distributed.nanny.pre-spawn-environ": {**cfg, **extra}}):
            yield
    finally:
        for k, v in before.items():
            if v is None:
                os.environ.pop(k, None)
            else:
                os.environ[k] = v


def _connect(client: Any, scheduler: str | None, workers: int | None, say: Callable[[str], None],
             own: dict) -> tuple[Any, str]:
    """The Dask client to run on and the run's mode: `client`, else one of `scheduler`, else one of a
    LocalCluster of `workers` processes; what it opens goes into own ('client', 'cluster') as it is
    opened, for the caller to close."""
    from distributed import Client, LocalCluster

    if client is not None:
        return client, f"client {client.scheduler.address if client.scheduler else ''}".strip()
    if scheduler is not None:
        own["client"] = Client(scheduler)
        return own["client"], f"scheduler {scheduler}"
    nw = workers or _cores()
    # One single-threaded process per worker (the C++ call holds a core); the dashboard (with bokeh
    # installed) on a free port; glibc's malloc as _worker_malloc_environ() says.
    with _worker_environ(_worker_malloc_environ()):
        own["cluster"] = LocalCluster(n_workers=nw, threads_per_worker=1, processes=True, dashboard_address=":0",
                                      silence_logs=logging.ERROR)
    own["client"] = client = Client(own["cluster"])
    mode = f"LocalCluster of {nw} worker processes"
    say(f"{mode}, dashboard {client.dashboard_link}")
    return client, mode


def _on_dask(r: _Run, todo: list[int], bar: Any, client: Any) -> None:
    """The chunks `todo` as Dask tasks, taken as they complete; EnsembleIncomplete (the other tasks
    cancelled) when one fails or cannot be written."""
    from distributed import as_completed

    token = uuid.uuid4().hex[:8]
    futures = {}
    for k in todo:
        f = client.submit(_chunk_task, r.part(k), r.members, r.seed, r.spread, r.options,
                          key=f"badatp-chunk-{token}-{k:06d}", pure=False)
        futures[f] = k
    for f in as_completed(list(futures)):
        k = futures[f]
        try:
            res = f.result()
        except Exception as e:
            for g in futures:
                g.cancel()
            raise EnsembleIncomplete(f"chunk {k} (flights {r.bounds[k][0] + 1} ... {r.bounds[k][1]}) failed: "
                                     f"{type(e).__name__}: {e}; {len(r.done)} of {r.n_chunks} chunks are complete"
                                     + (f" in {r.outdir} (rerun to resume)" if r.outdir is not None else "")) from e
        try:
            r.take(k, res)
        except EnsembleIncomplete:
            for g in futures:
                g.cancel()
            raise
        f.release()
        bar.update(r.flights(k))


def _execute(r: _Run, todo: list[int], bar: Any, client: Any, scheduler: str | None, workers: int | None) -> str:
    """The chunks `todo` computed, on Dask or (workers=0, or nothing to do) in this process; the bar
    and what was opened closed. Returns the mode for the report."""
    own: dict = {}
    mode = "serial"
    try:
        if todo and (client is not None or scheduler is not None or workers != 0):
            client, mode = _connect(client, scheduler, workers, r.say, own)
            _on_dask(r, todo, bar, client)
        else:
            for k in todo:
                r.take(k, predict_chunk(r.part(k), r.members, r.seed, r.spread, **r.options))
                bar.update(r.flights(k))
    finally:
        bar.close()
        if own.get("client") is not None:
            own["client"].close()
        if own.get("cluster") is not None:
            own["cluster"].close()
    return mode


def _write_outputs(r: _Run) -> tuple[Any, Any]:
    """The summary and the percentiles, written into the output directory."""
    import pyarrow as pa

    summary = pa.concat_tables([r.done[k] for k in range(r.n_chunks)])
    pct = _percentiles(summary, r.members)
    if r.outdir is not None:
        try:
            _write_table(summary, r.outdir / "summary.parquet")
            _write_table(pct, r.outdir / "percentiles.parquet")
        except OSError as e:
            raise EnsembleIncomplete(f"{r.outdir}: cannot write the summary: {e.strerror or e}; all {r.n_chunks} "
                                     "chunks are complete (rerun to write it)") from None
    return summary, pct


def _report(r: _Run, summary: Any, mode: str, computed: int, t_start: float) -> dict:
    """How the run went (EnsembleResult.report), written as report.json into the output directory."""
    import pyarrow.compute as pc

    wall = time.perf_counter() - t_start
    failed = int(pc.sum(pc.not_equal(summary.column("error"), "")).as_py() or 0)
    report = {
        "mode": mode,
        "flights": len(r.traffic),
        "members": r.members,
        "chunks": r.n_chunks,
        "chunks_resumed": r.n_chunks - computed,
        "predictions_run": r.predictions,
        "failed_rows": failed,
        "wall_s": wall,
        "predictions_per_s": r.predictions / wall if wall > 0 else 0.0,
        "workers": {w: {"chunks": len(s), "busy_s": sum(s)} for w, s in sorted(r.per_worker.items())},
    }
    if r.outdir is not None:
        _atomic_write(r.outdir / "report.json", lambda tmp: tmp.write_text(json.dumps(report, indent=2) + "\n"))
    return report


def run(traffic: Any, members: int = 1, seed: int = 0, spread: Spread | None = None, out: str | os.PathLike | None = None, *,
        bada_dir: str | os.PathLike | None = None, client: Any = None, scheduler: str | None = None,
        workers: int | None = None, chunk: int = 25, samples: bool = False, dt: float = 1.0, model: str = "bada37",
        reduced_power: bool = True, expedited_descent: bool = False, progress: bool | None = None,
        log: Callable[[str], None] | None = None) -> EnsembleResult:
    """Predict every flight of a traffic table `members` times with perturbed inputs.

    traffic: a CSV or Parquet file, a pandas DataFrame or a pyarrow Table (read_traffic()). spread:
    the perturbations' standard deviations (None: Spread(); Spread.none(): deterministic). out: a
    directory for summary.parquet, percentiles.parquet, chunks/ (one file per completed chunk: a rerun
    with the same inputs resumes from them), samples/ (with samples=True) and run.json; None: nothing
    written. Execution: client (a dask.distributed Client), else scheduler ('tcp://host:8786'), else a
    LocalCluster of `workers` processes (None: one per core), or workers=0: this process, no Dask.
    chunk: flights per task (one C++ call). dt, model, reduced_power, expedited_descent: as
    Aircraft.predict(). progress: a bar on stderr (None: when stderr is a terminal).
    """
    members, seed, chunk, workers = _check_arguments(members, seed, chunk, workers, dt, model)
    spread = Spread() if spread is None else spread
    say = log or (lambda s: None)
    t_start = time.perf_counter()
    tr = _open_traffic(traffic, say)
    options = _options(bada_dir, client is not None or scheduler is not None, dt, model, samples, reduced_power,
                       expedited_descent)
    r = _Run(tr, members, seed, spread, options, _plan_chunks(len(tr), chunk), Path(out) if out is not None else None,
             say)
    if r.outdir is not None:
        _open_record(r, chunk)
        _resume(r)
    todo = [k for k in range(r.n_chunks) if k not in r.done]
    bar = _progress(len(tr), progress)
    bar.update(sum(r.flights(k) for k in r.done))
    mode = _execute(r, todo, bar, client, scheduler, workers)
    summary, pct = _write_outputs(r)
    report = _report(r, summary, mode, len(todo), t_start)
    return EnsembleResult(_frame(summary), _frame(pct), report, r.outdir)


def _frame(table: Any) -> Any:
    """A pandas DataFrame with nullable integer and boolean columns (a failed row's are <NA>)."""
    import pandas as pd
    import pyarrow as pa

    types = {pa.int32(): pd.Int32Dtype(), pa.bool_(): pd.BooleanDtype()}
    return table.to_pandas(types_mapper=types.get)
