"""Result types of badatp (made by the C++ module; nothing here computes a number)."""

from __future__ import annotations

from typing import Any, NamedTuple

import numpy as np

__all__ = ["Air", "PointPerformance", "PhaseTotals", "Point", "Prediction"]


class Air(NamedTuple):
    """The air at a condition (arrays of the broadcast shape, or NumPy scalars)."""

    T_K: Any
    """temperature [K]"""
    p_Pa: Any
    """pressure [Pa]"""
    rho_kgm3: Any
    """density [kg/m^3]"""
    a_mps: Any
    """speed of sound [m/s]"""


class PointPerformance(NamedTuple):
    """Point performance of Aircraft.point_performance() (arrays of the broadcast shape)."""

    vcas: Any
    """calibrated airspeed of the schedule [m/s]"""
    vtas: Any
    """true airspeed [m/s]"""
    mach: Any
    """Mach number [-]"""
    thrust_N: Any
    """thrust [N]: max climb (climb), = drag (cruise), descent thrust (descent)"""
    drag_N: Any
    """drag [N]"""
    fuel_kgps: Any
    """fuel flow [kg/s]"""
    rocd_mps: Any
    """rate of climb (> 0) or descent (< 0) [m/s]"""
    esf: Any
    """energy share factor [-]"""
    cpow_red: Any
    """reduced climb power coefficient [-] (1 outside climb)"""
    config: Any
    """configuration, int32: TO 0, IC 1, CR 2, AP 3, LD 4 (badatp.CONFIGURATIONS)"""
    T_K: Any
    """temperature [K]"""
    p_Pa: Any
    """pressure [Pa]"""
    rho_kgm3: Any
    """density [kg/m^3]"""
    a_mps: Any
    """speed of sound [m/s]"""


class PhaseTotals(NamedTuple):
    """Totals of one phase of a prediction."""

    time_s: float
    """duration [s]"""
    distance_m: float
    """ground distance [m]"""
    fuel_kg: float
    """fuel burnt [kg]"""


class Point(NamedTuple):
    """A point of a profile: the top of climb or of descent."""

    t_s: float
    """time since take-off [s]"""
    dist_m: float
    """ground distance from the departure [m]"""


def _document_fields(cls: type) -> None:
    """Give each field of a NamedTuple the docstring written under it in the class body."""
    import ast
    import inspect

    try:
        body = ast.parse(inspect.getsource(cls)).body[0].body  # type: ignore[attr-defined]
    except (OSError, TypeError):
        return
    for a, b in zip(body, body[1:]):
        if isinstance(a, ast.AnnAssign) and isinstance(b, ast.Expr) and isinstance(b.value, ast.Constant):
            getattr(cls, a.target.id).__doc__ = b.value.value  # type: ignore[union-attr]


for _cls in (Air, PointPerformance, PhaseTotals, Point):
    _document_fields(_cls)


def _frame(columns: dict[str, np.ndarray]) -> Any:
    try:
        import pandas as pd
    except ImportError:
        return columns
    return pd.DataFrame(columns, copy=False)


class Prediction:
    """A predicted flight (Aircraft.predict()).

    samples: a pandas DataFrame (a dict of NumPy arrays when pandas is not installed), one row per
    recorded point, SI units: t_s [s], dist_m [m], h_m [m], vcas, vtas [m/s], mach, ground_speed [m/s],
    rocd_mps [m/s], gamma_rad [rad], mass_kg [kg], fuel_flow_kgps [kg/s], fuel_kg (used) [kg], thrust_N,
    drag_N [N], esf [-], isa_dev_K [K], phase (int32: badatp.PHASES), config (int32:
    badatp.CONFIGURATIONS), flags (uint32 SampleFlag bits); on a route also lat_deg, lon_deg, track_deg,
    heading_deg, bank_deg [deg], wind_east_mps, wind_north_mps [m/s], next_wpt (waypoint index).
    columns: the same as a dict of NumPy arrays, always.
    toc, tod: Point(t_s, dist_m) of the top of climb and of descent; climb, cruise, descent:
    PhaseTotals(time_s, distance_m, fuel_kg); total: the landing's (the last sample's time, distance, fuel). cruise_h_m [m], ceiling_limited, note,
    landing_error_m [m]; level_lowered: the distance is too short for the requested level, the flight cruises at
    the highest flight level that fits (short_distance='adapt'; every sample has FLAG_LEVEL_LOWERED), and
    requested_cruise_h_m [m] the level asked for (NaN when not lowered); on a route: route_distance_m [m],
    route_builds (routes built until the turn radii settled), route_radius_change (the last rebuilding's
    largest relative change of a radius; NaN when one route was built), route_unsettled (still above
    the tolerance after the most routes allowed: the note says so), waypoints, holdings, misses (lists of dicts).
    """

    def __init__(self, core: dict[str, Any]):
        self.columns: dict[str, np.ndarray] = core["samples"]
        self.samples: Any = _frame(self.columns)
        self.toc = Point(core["toc_t_s"], core["toc_dist_m"])
        self.tod = Point(core["tod_t_s"], core["tod_dist_m"])
        self.climb = PhaseTotals(**core["climb"])
        self.cruise = PhaseTotals(**core["cruise"])
        self.descent = PhaseTotals(**core["descent"])
        c = self.columns
        self.total = PhaseTotals(float(c["t_s"][-1]), float(c["dist_m"][-1]), float(c["fuel_kg"][-1]))
        self.cruise_h_m: float = core["cruise_h_m"]
        self.ceiling_limited: bool = core["ceiling_limited"]
        self.level_lowered: bool = core["level_lowered"]
        self.requested_cruise_h_m: float = core["requested_cruise_h_m"]
        self.note: str = core["note"]
        self.landing_error_m: float = core["landing_error_m"]
        self.on_route: bool = core["on_route"]
        self.route_distance_m: float = core["route_distance_m"]
        self.route_builds: int = core["route_builds"]
        self.route_radius_change: float = core["route_radius_change"]
        self.route_unsettled: bool = core["route_unsettled"]
        self.waypoints: list[dict[str, Any]] = core["waypoints"]
        self.holdings: list[dict[str, Any]] = core["holdings"]
        self.misses: list[dict[str, Any]] = core["misses"]

    def __len__(self) -> int:
        return len(self.columns["t_s"])

    def __repr__(self) -> str:
        t = self.total
        return (
            f"Prediction({len(self)} samples, {t.time_s / 60:.1f} min, {t.distance_m / 1852:.1f} NM, "
            f"{t.fuel_kg:.1f} kg, cruise FL{self.cruise_h_m / 0.3048 / 100:.0f}"
            f"{' (ceiling)' if self.ceiling_limited else ''}"
            f"{f' (lowered from FL{self.requested_cruise_h_m / 0.3048 / 100:.0f})' if self.level_lowered else ''})"
        )
