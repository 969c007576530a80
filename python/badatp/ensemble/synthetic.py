"""A synthetic day of traffic over the six models of EUROCONTROL's BADA 3 demo dataset (for examples
and benchmarks; not a statistical model of real traffic).

    python -m badatp.ensemble.synthetic --flights 30000 --seed 2026 day.parquet

Flights over a distance with a tailwind, and a share of direct flights between European airports on
inline flight plans with a wind from a direction. Types, distances, levels and masses are drawn per
type from the ranges below; levels rise with distance; some flights ask for more than the model's
ceiling at their mass (the summary's ceiling_limited).
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import Any

import numpy as np

__all__ = ["AIRPORTS", "TYPES", "synthetic_day"]

#: Per demo model: share of the day, distance median [NM], its log-sd, distance range [NM], level range
#: [FL], the OPF mass range [kg] (m_min, m_max of the demo OPFs), and whether it flies flight plans.
TYPES: dict[str, dict[str, Any]] = {
    "J2M": dict(share=0.45, median=450, sigma=0.5, dist=(120, 1600), fl=(200, 370), mass=(34820, 68000), plans=True),
    "J2H": dict(share=0.12, median=1200, sigma=0.5, dist=(400, 4500), fl=(250, 390), mass=(87000, 171700), plans=True),
    "J4H": dict(share=0.05, median=3000, sigma=0.4, dist=(1200, 6500), fl=(290, 390), mass=(180440, 396800), plans=False),
    "TP2M": dict(share=0.18, median=200, sigma=0.45, dist=(60, 450), fl=(100, 250), mass=(12300, 21500), plans=False),
    "BZJT": dict(share=0.10, median=450, sigma=0.5, dist=(100, 1400), fl=(250, 430), mass=(4400, 7212), plans=False),
    "GA": dict(share=0.10, median=90, sigma=0.5, dist=(25, 300), fl=(40, 110), mass=(613, 1106), plans=False),
}
#: Airports of the flight-plan flights: ICAO, latitude, longitude [deg], elevation [ft].
AIRPORTS: tuple[tuple[str, float, float, float], ...] = (
    ("EDDF", 50.0333, 8.5706, 364), ("LFPG", 49.0097, 2.5479, 392), ("EGLL", 51.4706, -0.4619, 83),
    ("EHAM", 52.3086, 4.7639, -11), ("LEMD", 40.4936, -3.5668, 1998), ("LIRF", 41.8003, 12.2389, 13),
    ("LOWW", 48.1103, 16.5697, 600), ("LSZH", 47.4647, 8.5492, 1416), ("EKCH", 55.6179, 12.6560, 17),
    ("ESSA", 59.6519, 17.9186, 137), ("EPWA", 52.1657, 20.9671, 362), ("LPPT", 38.7813, -9.1359, 374),
    ("EIDW", 53.4213, -6.2701, 242), ("LGAV", 37.9364, 23.9445, 308), ("EDDM", 48.3538, 11.7861, 1487),
    ("LEBL", 41.2971, 2.0785, 12),
)


def synthetic_day(flights: int = 30000, seed: int = 2026, plan_share: float = 0.08) -> Any:
    """A pandas DataFrame of `flights` rows in the traffic table's columns (ids F000001 ...): drawn
    from numpy's PCG64 seeded by `seed` (the same day for the same arguments). plan_share: the share of
    J2M and J2H flights on an inline flight plan between two of AIRPORTS."""
    import pandas as pd

    if flights < 1:
        raise ValueError("flights must be >= 1")
    g = np.random.Generator(np.random.PCG64(seed))
    codes = list(TYPES)
    share = np.array([TYPES[c]["share"] for c in codes])
    kind = g.choice(len(codes), size=flights, p=share / share.sum())
    u = g.random((flights, 6))
    z = g.standard_normal((flights, 3))
    rows = []
    day_isa = 5.0
    for i in range(flights):
        c = codes[kind[i]]
        t = TYPES[c]
        lo, hi = t["dist"]
        d = float(np.clip(t["median"] * np.exp(t["sigma"] * z[i, 0]), lo, hi))
        frac = (d - lo) / (hi - lo)
        fl_lo, fl_hi = t["fl"]
        fl = float(np.round((fl_lo + (fl_hi - fl_lo) * min(1.0, 0.3 + 0.9 * frac) * (0.85 + 0.15 * u[i, 0])) / 10) * 10)
        m_lo, m_hi = t["mass"]
        mass = float(np.round(m_lo + (m_hi - m_lo) * np.clip(0.35 + 0.55 * frac + 0.08 * z[i, 1], 0.2, 0.97), -1 if m_hi > 5000 else 0))
        row = {"id": f"F{i + 1:06d}", "aircraft": c, "cruise_fl": fl, "mass_kg": mass,
               "isa_dev_K": round(day_isa + 3.0 * z[i, 2], 1)}
        if t["plans"] and u[i, 1] < plan_share:
            a, b = g.choice(len(AIRPORTS), size=2, replace=False)
            dep, dst = AIRPORTS[a], AIRPORTS[b]
            plan = {"aircraft": c, "cruise_fl": fl,
                    "departure": {"name": dep[0], "lat": dep[1], "lon": dep[2], "elevation_ft": dep[3]},
                    "destination": {"name": dst[0], "lat": dst[1], "lon": dst[2], "elevation_ft": dst[3]}, "route": []}
            row.update(flight_plan=json.dumps(plan, separators=(",", ":")), cruise_fl=None,
                       wind_from_deg=round(360.0 * u[i, 2], 0) % 360, wind_speed_kt=round(60.0 * u[i, 3], 0))
        else:
            row.update(distance_nm=round(d, 1), tailwind_kt=round(50.0 * (u[i, 4] - 0.5), 0))
        rows.append(row)
    cols = ["id", "aircraft", "cruise_fl", "distance_nm", "flight_plan", "mass_kg", "isa_dev_K", "tailwind_kt",
            "wind_from_deg", "wind_speed_kt"]
    return pd.DataFrame(rows, columns=cols)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m badatp.ensemble.synthetic", description=__doc__.split("\n\n")[0])
    ap.add_argument("out", help="the table to write: .parquet or .csv")
    ap.add_argument("--flights", type=int, default=30000, help="number of flights (default 30000)")
    ap.add_argument("--seed", type=int, default=2026, help="seed of the day (default 2026)")
    ap.add_argument("--plan-share", type=float, default=0.08, help="share of J2M/J2H flights on flight plans (0.08)")
    a = ap.parse_args(argv)
    if a.flights < 1 or not 0 <= a.plan_share <= 1:
        ap.error("--flights must be >= 1 and --plan-share within 0 ... 1")
    df = synthetic_day(a.flights, a.seed, a.plan_share)
    out = Path(a.out)
    if out.suffix.lower() == ".csv":
        df.to_csv(out, index=False)
    else:
        df.to_parquet(out, index=False)
    print(f"{out}: {len(df)} flights ({', '.join(f'{c} {n}' for c, n in df['aircraft'].value_counts().items())}); "
          f"{df['flight_plan'].notna().sum()} on flight plans", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
