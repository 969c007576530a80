"""The traffic table of an ensemble: one row per flight, read from CSV or Parquet and checked."""

from __future__ import annotations

import csv
import hashlib
import io
import math
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Iterator

import numpy as np

__all__ = ["COLUMNS", "NUMERIC", "Traffic", "TrafficError", "read_traffic"]

#: The numeric columns of a traffic table (empty or missing: not given).
NUMERIC: tuple[str, ...] = (
    "cruise_fl",  # cruise flight level [FL]; empty: the highest reachable (or the plan's)
    "distance_nm",  # ground distance [NM] of a flight without a flight_plan
    "mass_kg",  # take-off mass [kg]; empty: the plan's or the OPF's reference mass
    "isa_dev_K",  # temperature deviation from ISA [K]; empty: the plan's or 0
    "tailwind_kt",  # along-track wind [kt] of a flight over a distance (negative: headwind)
    "wind_from_deg",  # on a flight plan: the direction the wind blows from [deg true]
    "wind_speed_kt",  # on a flight plan: the wind speed [kt]
)
#: The range of each numeric column where the table fixes one (the tools' ranges: ptf-generator's ±50 K,
#: the flight plan's FL (0, 1000]); distance and mass are checked against the aircraft's model.
RANGES: dict[str, tuple[float, float, bool]] = {  # (low, high, low inclusive)
    "cruise_fl": (0.0, 1000.0, False),
    "isa_dev_K": (-50.0, 50.0, True),
    "tailwind_kt": (-300.0, 300.0, True),
    "wind_from_deg": (0.0, 360.0, True),
    "wind_speed_kt": (0.0, 300.0, True),
}
#: Every column a traffic table may have; id and aircraft are required.
COLUMNS: tuple[str, ...] = ("id", "aircraft", "flight_plan", *NUMERIC)


def _out_of_range(k: str, v: float) -> str | None:
    """Why the value v of column k is outside RANGES (None when inside or unchecked)."""
    if k not in RANGES:
        return None
    lo, hi, lo_in = RANGES[k]
    if (v >= lo if lo_in else v > lo) and v <= hi:
        return None
    return f"expected a number in {'[' if lo_in else '('}{lo:g}, {hi:g}], found {v:g}"


def _key(v: Any) -> str:
    """The text a flight's draws derive from: the id as written (an integral float as an integer, so
    that 7.0 from Parquet draws as 7 from CSV)."""
    if v is None:
        return ""
    if isinstance(v, float) and v.is_integer():
        return str(int(v))
    return str(v).strip()


class TrafficError(ValueError):
    """A traffic table that cannot be used at all (unreadable, a required column missing)."""


@dataclass
class Traffic:
    """A traffic table, read and checked. Row i is flight i; a row with a problem keeps its place and
    carries the reason in ``errors[i]`` (it is reported, not predicted)."""

    source: str
    """the file (or '<DataFrame>')"""
    ids: list[Any]
    """the ids as given (str from CSV; the column's type from Parquet)"""
    keys: list[str]
    """str(id): what the members' random draws derive from"""
    where: list[str]
    """where each row is, for messages ('traffic.csv:7', 'traffic.parquet row 7')"""
    aircraft: list[str]
    numeric: dict[str, np.ndarray]
    """float64 columns of NUMERIC (NaN: not given)"""
    plans: list[tuple[str, str] | None]
    """per row: (JSON text, name for messages) of its flight plan, or None"""
    errors: list[str]
    """per row: '' or why the row cannot be predicted"""
    sha256: str = ""
    """of the file's bytes (or of the table's content): names the input in the run's record"""
    ignored_columns: list[str] = field(default_factory=list)
    id_type: Any = None
    """the Arrow type of the ids (None: string)"""

    def __len__(self) -> int:
        return len(self.ids)

    def take(self, start: int, stop: int) -> Traffic:
        """Rows [start, stop) as a Traffic of their own."""
        return Traffic(
            self.source,
            self.ids[start:stop],
            self.keys[start:stop],
            self.where[start:stop],
            self.aircraft[start:stop],
            {k: v[start:stop].copy() for k, v in self.numeric.items()},
            self.plans[start:stop],
            self.errors[start:stop],
            self.sha256,
            [],
            self.id_type,
        )


def _plan(cell: str, where: str, base: Path, cache: dict[Path, tuple[str, str] | str]) -> tuple[str, str] | str:
    """A flight_plan cell: inline JSON ('{...}') or a path (relative to the table's directory); the
    JSON text and its name, or why it cannot be read."""
    text = cell.strip()
    if text.startswith("{"):
        return text, "flight_plan (inline)"
    path = Path(text)
    if not path.is_absolute():
        path = base / path
    if path not in cache:
        try:
            cache[path] = (path.read_text(encoding="utf-8"), str(path))
        except (OSError, UnicodeDecodeError) as e:
            cache[path] = f"flight_plan: cannot read {path}: {e.strerror if isinstance(e, OSError) else e}"
    return cache[path]


def _finish(t: Traffic, base: Path) -> Traffic:
    """The checks common to every source: ids present and unique, an aircraft, a flight plan read."""
    first: dict[str, str] = {}
    cache: dict[Path, tuple[str, str] | str] = {}
    for i, key in enumerate(t.keys):
        why = []
        if key == "":
            why.append("id: empty")
        elif key in first:
            why.append(f"id '{key}' repeats the id of {first[key]} (ids name the members' random draws)")
        else:
            first[key] = t.where[i]
        if not t.aircraft[i].strip():
            why.append("aircraft: empty")
        p = t.plans[i]
        if p is not None:
            got = _plan(p[0], t.where[i], base, cache)
            if isinstance(got, str):
                why.append(got)
                t.plans[i] = None
            else:
                t.plans[i] = got
        if why:
            t.errors[i] = "; ".join(([t.errors[i]] if t.errors[i] else []) + why)
    return t


def _csv_header(path: Path) -> tuple[bytes, Any, list[str]]:
    """A CSV file's bytes, its reader past the header line, and the header's columns (checked: id and
    aircraft present, none repeated); TrafficError otherwise."""
    try:
        raw = path.read_bytes()
    except OSError as e:
        raise TrafficError(f"{path}: cannot read: {e.strerror or e}") from None
    try:
        text = raw.decode("utf-8-sig")
    except UnicodeDecodeError as e:
        raise TrafficError(f"{path}: not UTF-8 text ({e})") from None
    rows = csv.reader(io.StringIO(text, newline=""))
    try:
        header = next(rows)
    except StopIteration:
        raise TrafficError(f"{path}:1: empty file: expected a header line with the columns id, aircraft, ...") from None
    header = [h.strip() for h in header]
    for need in ("id", "aircraft"):
        if need not in header:
            raise TrafficError(f"{path}:1: the header has no column '{need}' (columns: {', '.join(header)})")
    dup = sorted({h for h in header if header.count(h) > 1})
    if dup:
        raise TrafficError(f"{path}:1: the header repeats the column(s) {', '.join(dup)}")
    return raw, rows, header


def _csv_records(path: Path, rows: Any) -> Iterator[tuple[int, list[str]]]:
    """(first line, fields) of each record after the header; blank lines skipped (a row of empty
    fields is a row: reported, not dropped); TrafficError for malformed CSV."""
    line = 1
    while True:
        try:
            rec = next(rows)
        except StopIteration:
            return
        except csv.Error as e:
            raise TrafficError(f"{path}:{rows.line_num}: {e}") from None
        start, line = line + 1, rows.line_num
        if rec:
            yield start, rec


def _csv_number(k: str, c: str, field_no: int, why: list[str]) -> float:
    """The number of cell c of column k (NaN: empty, or not a number in range: why it is not appended)."""
    if c == "":
        return math.nan
    try:
        v = float(c)
        if not math.isfinite(v):
            raise ValueError
    except ValueError:
        why.append(f"column {k} (field {field_no}): expected a finite number, found '{c}'")
        v = math.nan
    bad = None if math.isnan(v) else _out_of_range(k, v)
    if bad:
        why.append(f"column {k} (field {field_no}): {bad}")
        v = math.nan
    return v


def _read_csv(path: Path) -> Traffic:
    raw, rows, header = _csv_header(path)
    col = {h: j for j, h in enumerate(header)}
    ignored = [h for h in header if h not in COLUMNS]
    ids, keys, where, aircraft, plans, errors = [], [], [], [], [], []
    numbers: dict[str, list[float]] = {k: [] for k in NUMERIC}
    for start, rec in _csv_records(path, rows):
        why = []
        if len(rec) != len(header):
            why.append(f"{len(rec)} fields, the header has {len(header)}")
        cell = lambda name: rec[col[name]].strip() if name in col and col[name] < len(rec) else ""  # noqa: E731
        ids.append(cell("id"))
        keys.append(cell("id"))
        where.append(f"{path}:{start}")
        aircraft.append(cell("aircraft"))
        fp = cell("flight_plan")
        plans.append((fp, "") if fp else None)
        for k in NUMERIC:
            numbers[k].append(_csv_number(k, cell(k), col[k] + 1 if k in col else 0, why))
        errors.append("; ".join(why))
    t = Traffic(str(path), ids, keys, where, aircraft, {k: np.asarray(v, dtype=np.float64) for k, v in numbers.items()},
                plans, errors, hashlib.sha256(raw).hexdigest(), ignored)
    return _finish(t, path.parent)


def _from_arrow(table: Any, source: str, base: Path, sha: str) -> Traffic:
    import pyarrow as pa
    import pyarrow.compute as pc

    names = table.column_names
    for need in ("id", "aircraft"):
        if need not in names:
            raise TrafficError(f"{source}: no column '{need}' (columns: {', '.join(names)})")
    n = table.num_rows
    ids = table.column("id").to_pylist()
    keys = [_key(v) for v in ids]
    where = [f"{source} row {i + 1}" for i in range(n)]
    aircraft = ["" if v is None else str(v).strip() for v in table.column("aircraft").to_pylist()]
    numeric = {}
    for k in NUMERIC:
        if k not in names:
            numeric[k] = np.full(n, math.nan)
            continue
        c = table.column(k)
        if not (pa.types.is_integer(c.type) or pa.types.is_floating(c.type) or pa.types.is_null(c.type)):
            raise TrafficError(f"{source}: column {k} has type {c.type}: expected numbers")
        v = pc.fill_null(c.cast(pa.float64()), math.nan).to_numpy(zero_copy_only=False).astype(np.float64)
        numeric[k] = v
    why: list[list[str]] = [[] for _ in range(n)]
    for k, v in numeric.items():
        for i in np.flatnonzero(np.isinf(v)):
            why[i].append(f"column {k}: expected a finite number, found {v[i]}")
            v[i] = math.nan
        for i in np.flatnonzero(~np.isnan(v)):
            bad = _out_of_range(k, float(v[i]))
            if bad:
                why[i].append(f"column {k}: {bad}")
                v[i] = math.nan
    errors = ["; ".join(w) for w in why]
    plans: list[tuple[str, str] | None] = [None] * n
    if "flight_plan" in names:
        for i, v in enumerate(table.column("flight_plan").to_pylist()):
            if v is not None and str(v).strip():
                plans[i] = (str(v), "")
    ignored = [c for c in names if c not in COLUMNS]
    id_type = table.column("id").type
    if pa.types.is_null(id_type):
        id_type = pa.string()
    return _finish(Traffic(source, ids, keys, where, aircraft, numeric, plans, errors, sha, ignored, id_type), base)


def _buffer(raw: bytes) -> Any:
    import pyarrow as pa

    return pa.BufferReader(raw)


def read_traffic(traffic: Any) -> Traffic:
    """Read a traffic table: a CSV file (a header line; UTF-8), a Parquet file, a pandas DataFrame or a
    pyarrow Table. Columns: id and aircraft (required), flight_plan (inline JSON or a path relative to
    the table's directory), and the numbers of NUMERIC; other columns are ignored (listed in
    ``ignored_columns``). Raises TrafficError for a table that cannot be used; a bad row is kept with its
    reason in ``errors``."""
    if isinstance(traffic, Traffic):
        return traffic
    if isinstance(traffic, (str, os.PathLike)):
        path = Path(traffic)
        if not path.is_file():
            raise TrafficError(f"{path}: no such file")
        if path.suffix.lower() in (".parquet", ".pq"):
            import pyarrow.parquet as pq

            try:
                raw = path.read_bytes()
                table = pq.read_table(_buffer(raw))
            except OSError as e:
                raise TrafficError(f"{path}: cannot read: {e.strerror or e}") from None
            except Exception as e:  # pyarrow raises ArrowInvalid, ...
                raise TrafficError(f"{path}: not a readable Parquet file: {e}") from None
            return _from_arrow(table, str(path), path.parent, hashlib.sha256(raw).hexdigest())
        return _read_csv(path)
    import pyarrow as pa

    if not isinstance(traffic, pa.Table):
        traffic = pa.Table.from_pandas(traffic, preserve_index=False)
    sink = pa.BufferOutputStream()
    with pa.ipc.new_stream(sink, traffic.schema) as w:
        w.write_table(traffic)
    return _from_arrow(traffic, "<table>", Path.cwd(), hashlib.sha256(sink.getvalue().to_pybytes()).hexdigest())
