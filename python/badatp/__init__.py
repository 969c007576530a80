"""badatp: BADA 3.7 aircraft performance and trajectory prediction, vectorised over NumPy arrays.

Every number comes from badatp's C++ core (the same headers as the C++ library and its tools); this
package converts arrays and results. SI units inside (m, m/s, kg, K, N, s), the unit in each name
where it is not SI or not obvious (cruise_fl, distance_nm, m_ref_t, ...).

    import badatp
    db = badatp.Database()               # the manual's A306 example; or Database("/path/to/BADA3")
    ac = db.load("A306")
    pp = ac.point_performance("climb", h_m=[0, 3000, 9000], mass_kg=140e3)
    air = badatp.atmosphere(11000.0, isa_dev_K=10)
    flight = ac.predict(cruise_fl=350, distance_nm=500)
    flight.samples                       # a pandas DataFrame (dict of arrays without pandas)
    text = ac.ptf(date="Jan 01 2025")    # the PTF, byte for byte ptf-generator's

Errors: LoadError (files, unknown codes), FlightPlanError (a ValueError), PredictionError, and
ValueError/TypeError for bad arguments.
"""

from __future__ import annotations

from pathlib import Path

from ._badatp import (
    APF,
    AeroConfig,
    Aircraft,
    ApfCompany,
    ApfSpeeds,
    Database,
    Fleet,
    FlightPlanError,
    Globals,
    LoadError,
    OPF,
    PredictionError,
    Weather,
    __version__,
    atmosphere,
    cas_to_tas,
    crossover_altitude,
    geodesic_direct,
    mach_to_tas,
    read_weather,
    tas_to_cas,
    tas_to_mach,
)
from ._results import Air, PhaseTotals, Point, PointPerformance, Prediction

#: The directory of the manual's A306 example carried by the package (Database() opens it).
DATA_DIR: Path = Path(__file__).resolve().parent / "data"
#: Example flight plans (the JSON layout of Aircraft.predict(flight_plan=...)).
FLIGHT_PLANS_DIR: Path = DATA_DIR / "flight_plans"
#: Names of the phase codes of the samples and the fleet (index = code).
PHASES: tuple[str, ...] = ("climb", "cruise", "descent", "landed")
#: Names of the configuration codes (index = code).
CONFIGURATIONS: tuple[str, ...] = ("TO", "IC", "CR", "AP", "LD")
#: The sample flag (bit of the samples' flags) of a flight cruising below its requested level because the
#: distance is too short for the climb to it and the descent (kFlagLevelLoweredForDistance of the core).
FLAG_LEVEL_LOWERED: int = 1 << 11

__all__ = [
    "APF",
    "AeroConfig",
    "Air",
    "Aircraft",
    "ApfCompany",
    "ApfSpeeds",
    "CONFIGURATIONS",
    "DATA_DIR",
    "FLAG_LEVEL_LOWERED",
    "Database",
    "FLIGHT_PLANS_DIR",
    "Fleet",
    "FlightPlanError",
    "Globals",
    "LoadError",
    "OPF",
    "PHASES",
    "PhaseTotals",
    "Point",
    "PointPerformance",
    "Prediction",
    "PredictionError",
    "Weather",
    "__version__",
    "atmosphere",
    "cas_to_tas",
    "crossover_altitude",
    "geodesic_direct",
    "mach_to_tas",
    "read_weather",
    "tas_to_cas",
    "tas_to_mach",
]
