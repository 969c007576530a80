"""badatp.ensemble: Monte Carlo trajectory prediction of whole traffic samples, serially or on Dask.

    from badatp.ensemble import Spread, run
    res = run("day.csv", members=20, seed=1, spread=Spread(mass_sd_pct=5), out="day-ens",
              bada_dir="/path/to/BADA3", workers=2)
    res.summary        # one row per flight and member (pandas DataFrame)
    res.percentiles    # one row per flight: p5/p50/p95 of time_s and fuel_kg

Each member's random draws derive from (seed, flight id, member) alone, so the result does not
depend on the chunk size, the number of workers or the order in which they run. Each chunk of flights
is one call into the C++ predictor (the GIL released). The command line is ``badatp-ensemble``;
``python -m badatp.ensemble.synthetic`` writes a synthetic day of traffic (badatp.ensemble.synthetic).
Needs pyarrow, tqdm and (unless workers=0) dask.distributed: ``pip install badatp[ensemble]``.
"""

from __future__ import annotations

from .._extras import require as _require

_require("badatp.ensemble", "ensemble", ("pandas", "pyarrow"))  # (tqdm and dask.distributed where they are used)

from ._members import DRAWS, STREAM_VERSION, Spread, member_normals, perturbations
from ._run import SUMMARY_COLUMNS, EnsembleError, EnsembleIncomplete, EnsembleResult, predict_chunk, run
from ._traffic import COLUMNS, NUMERIC, Traffic, TrafficError, read_traffic

__all__ = [
    "COLUMNS",
    "DRAWS",
    "EnsembleError",
    "EnsembleIncomplete",
    "EnsembleResult",
    "NUMERIC",
    "STREAM_VERSION",
    "SUMMARY_COLUMNS",
    "Spread",
    "Traffic",
    "TrafficError",
    "member_normals",
    "perturbations",
    "predict_chunk",
    "read_traffic",
    "run",
]
