"""badatp-ensemble: the command line of badatp.ensemble.run()."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from ._members import Spread

_EPILOG = """\
traffic table columns: id, aircraft (required); cruise_fl; distance_nm or flight_plan (inline JSON
or a path relative to the table); mass_kg, isa_dev_K; tailwind_kt (over a distance) or wind_from_deg
and wind_speed_kt (on a flight plan). Empty cells: not given.

members: each member's draws derive from (seed, flight id, member): the result does not depend on
--chunk, --workers or --scheduler. --no-spread (all spreads 0) with --members 1 is the deterministic
prediction. Exit status: 0 done (failed flights are in the summary with their reason), 1 the run
failed (rerun the same command to resume), 2 bad options or an unusable traffic table or database.
"""


def _parser() -> argparse.ArgumentParser:
    d = Spread()
    ap = argparse.ArgumentParser(
        prog="badatp-ensemble",
        description="Monte Carlo trajectory prediction of a traffic table: every flight predicted N times with "
        "perturbed mass, temperature, wind and speeds, on Dask (a LocalCluster, or a scheduler) or serially; "
        "Parquet out: DIR/summary.parquet (flight x member) and DIR/percentiles.parquet (per flight).",
        epilog=_EPILOG, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("traffic", help="traffic table: .csv or .parquet")
    ap.add_argument("--members", type=int, default=1, metavar="N", help="members per flight (default 1)")
    ap.add_argument("--seed", type=int, default=0, metavar="S", help="seed of the draws, >= 0 (default 0)")
    ap.add_argument("--out", required=True, metavar="DIR", help="output directory (a rerun with the same inputs resumes)")
    ap.add_argument("--bada-dir", metavar="DIR", help="BADA 3 directory (default: the packaged A306 example); "
                    "on a cluster it must be readable by the workers at the same path")
    ex = ap.add_mutually_exclusive_group()
    ex.add_argument("--workers", type=int, metavar="K", help="LocalCluster of K worker processes (default: one per "
                    "core); 0: serially in this process, without Dask")
    ex.add_argument("--scheduler", metavar="ADDR", help="a running Dask scheduler, e.g. tcp://host:8786")
    ap.add_argument("--chunk", type=int, default=25, metavar="FLIGHTS", help="flights per task, one C++ call each (default 25)")
    ap.add_argument("--samples", action="store_true", help="also write every member's samples, DIR/samples/id=<id>/ "
                    "(about 0.35 MB per flight hour and member)")
    ap.add_argument("--dt", type=float, default=1.0, metavar="S", help="time step [s] (default 1)")
    ap.add_argument("--atmosphere", choices=("bada37", "pressure-altitude"), default="bada37",
                    help="atmosphere model with a temperature deviation (default bada37)")
    ap.add_argument("--no-reduced-power", action="store_true", help="full climb power (default: reduced climb power, 3.8)")
    ap.add_argument("--expedited-descent", action="store_true", help="descent drag x C_des,exp (5.4)")
    sp = ap.add_argument_group("spreads (standard deviations of normal perturbations; 0: none)")
    m = sp.add_mutually_exclusive_group()
    m.add_argument("--mass-sd-pct", type=float, default=d.mass_sd_pct, metavar="P",
                   help=f"take-off mass, %% of the flight's mass, clipped to the OPF's [m_min, m_max] (default {d.mass_sd_pct:g})")
    m.add_argument("--mass-sd-kg", type=float, metavar="KG", help="take-off mass [kg], instead of --mass-sd-pct")
    sp.add_argument("--isa-dev-sd-K", type=float, default=d.isa_dev_sd_K, metavar="K",
                    help=f"temperature deviation [K] (default {d.isa_dev_sd_K:g})")
    sp.add_argument("--wind-sd-kt", type=float, default=d.wind_sd_kt, metavar="KT",
                    help=f"each component of a wind error vector [kt]: east/north on a flight plan, along track over a "
                    f"distance (default {d.wind_sd_kt:g})")
    sp.add_argument("--wind-dir-sd-deg", type=float, default=d.wind_dir_sd_deg, metavar="DEG",
                    help=f"turn of a flight plan's wind [deg] (default {d.wind_dir_sd_deg:g})")
    sp.add_argument("--cas-sd-kt", type=float, default=d.cas_sd_kt, metavar="KT",
                    help=f"offset of the schedule's CAS V1/V2, all phases [kt] (default {d.cas_sd_kt:g})")
    sp.add_argument("--mach-sd", type=float, default=d.mach_sd, metavar="M",
                    help=f"offset of the schedule's Mach, all phases (default {d.mach_sd:g})")
    sp.add_argument("--no-spread", action="store_true", help="all spreads 0: every member is the deterministic prediction")
    ap.add_argument("--progress", action=argparse.BooleanOptionalAction, default=None,
                    help="progress bar on stderr (default: when stderr is a terminal)")
    ap.add_argument("--quiet", action="store_true", help="no report on stderr")
    return ap


def _checked_spread(ap: argparse.ArgumentParser, a: argparse.Namespace) -> Spread:
    """The arguments' ranges checked (argparse's error: exit 2), and the spread they give."""
    if a.members < 1:
        ap.error("--members must be >= 1")
    if a.seed < 0:
        ap.error("--seed must be >= 0")
    if a.chunk < 1:
        ap.error("--chunk must be >= 1")
    if a.workers is not None and a.workers < 0:
        ap.error("--workers must be >= 0")
    if not (a.dt > 0 and a.dt < float("inf")):
        ap.error(f"--dt must be positive and finite, got {a.dt}")
    try:
        return Spread.none() if a.no_spread else Spread(a.mass_sd_pct, a.mass_sd_kg, a.isa_dev_sd_K, a.wind_sd_kt,
                                                         a.wind_dir_sd_deg, a.cas_sd_kt, a.mach_sd)
    except ValueError as e:
        ap.error(str(e))


def main(argv: list[str] | None = None) -> int:
    ap = _parser()
    a = ap.parse_args(argv)
    from .._extras import MissingExtra, require

    try:  # (dask's distributed only with workers: workers=0 runs serially)
        require("badatp-ensemble", "ensemble", ("pandas", "pyarrow", "tqdm") + (("distributed",) if a.workers != 0 else ()))
    except MissingExtra as e:
        print(f"badatp-ensemble: error: {e}", file=sys.stderr)
        return 2
    spread = _checked_spread(ap, a)
    say = (lambda s: None) if a.quiet else (lambda s: print(f"badatp-ensemble: {s}", file=sys.stderr))
    from .._badatp import LoadError
    from ._run import EnsembleError, EnsembleIncomplete, run
    from ._traffic import TrafficError

    try:
        res = run(a.traffic, a.members, a.seed, spread, a.out, bada_dir=a.bada_dir, scheduler=a.scheduler,
                  workers=a.workers, chunk=a.chunk, samples=a.samples, dt=a.dt, model=a.atmosphere,
                  reduced_power=not a.no_reduced_power, expedited_descent=a.expedited_descent,
                  progress=a.progress, log=say)
    except (TrafficError, LoadError, ValueError) as e:
        print(f"badatp-ensemble: {e}", file=sys.stderr)
        return 2
    except EnsembleIncomplete as e:
        print(f"badatp-ensemble: {e}", file=sys.stderr)
        return 1
    except EnsembleError as e:
        print(f"badatp-ensemble: {e}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print(f"badatp-ensemble: interrupted; the chunks written in {a.out} are kept (rerun to resume)", file=sys.stderr)
        return 1
    r = res.report
    failed_flights = int((res.percentiles["failed"] > 0).sum())
    say(f"{r['flights']} flights x {r['members']} members in {r['wall_s']:.1f} s ({r['mode']}; {r['chunks']} chunks, "
        f"{r['chunks_resumed']} resumed; {r['predictions_per_s']:.0f} predictions/s)")
    for w, u in r["workers"].items():
        say(f"  {w}: {u['chunks']} chunks, busy {u['busy_s']:.1f} s")
    say(f"{r['failed_rows']} of {r['flights'] * r['members']} rows failed ({failed_flights} flights; reasons in the error "
        f"column); wrote {Path(a.out) / 'summary.parquet'}, {Path(a.out) / 'percentiles.parquet'}")
    if r["failed_rows"] and not a.quiet:
        s = res.summary
        bad = s[s["error"] != ""].drop_duplicates("id").head(5)
        for _, row in bad.iterrows():
            say(f"  {row['id']}: {row['error']}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
