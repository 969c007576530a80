#!/usr/bin/env python3
"""Peer benchmark: time pyBADA 0.1.14 (EUROCONTROL's Python BADA) on the work that badatp does.

Run it with the python of the venv made by tools/setup-pybada-venv.sh:

    PY=$(tools/setup-pybada-venv.sh)
    "$PY" tools/bench_pybada.py > pybada.json

Prints ONE JSON object on stdout; progress and anything pyBADA itself prints go to stderr.
Only pyBADA's public API is called; nothing of pyBADA is copied here.

Three parts: the harness (measure(): the timing method, the same as tools/benchmark.cpp's, which
passes its budget and sample counts on the command line), the scenarios (what is computed, one
callable each) and the report (the JSON object; badatp-bench reads benchmarks.<name>.median_s).

Measurements (all for aircraft J2M of pyBADA's bundled BADA3 "DUMMY" data set, ISA, no wind;
every time is seconds per call, the median and the min over samples):

  aircraft_load     Bada3Aircraft(badaVersion="DUMMY", acName="J2M", filePath=<dataset>):
                    parse OPF/APF/GPF(/SYNONYM) of one aircraft.
  atmosphere        atmosphere.atmosphereProperties(h, dT) -> theta, delta, sigma, then
                    T = theta*T0, p = delta*p0, rho = sigma*rho0, a = atmosphere.aSound(theta).
  atmosphere_cas2tas  the above + atmosphere.cas2Tas(cas, delta, sigma).
  full_point        the above + tas2Mach, BADA3.CL, BADA3.CD, BADA3.D, BADA3.Thrust(MCMB),
                    Airplane.esf(constCAS), BADA3.ROCD, BADA3.ff(Climb): one climb point.
  ptf_create        PTF(AC).create(deltaTemp=0, saveToPath=tmp) (compute + write the .PTF).
  ptd_create        PTD(AC).create(deltaTemp=0, saveToPath=tmp) (compute + write the .PTD).
  mission           TCL climb (CASMACH, 0 -> FL350) + TCL cruise (constant Mach, 300 NM)
                    + TCL descent (CASMACH, FL350 -> 0), integrated.
  lookahead_*       from an airborne state for 10 min (--lookahead-s), as badatp-bench's group 8:
                    climb from FL150 at CAS V_cl2 (trajectorySegments.constantSpeedRating to the
                    crossover, 1,000 ft steps, then constantSpeedRating_time at M_cl, 1 s steps);
                    cruise at FL350 at M_cr (constantSpeedLevel over the time, 1 s and 100 s steps);
                    descent from FL350 at M_des (constantSpeedRating to the crossover, then
                    constantSpeedRating_time at V_des2, 1 s steps). Reference mass, no reduced power.

Inputs of the point benchmarks are Python floats in SI units (converted outside the timed call).
"""

import os

# Scalar work only: keep BLAS/OpenMP from spinning threads on the shared 2-core machine.
for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import argparse  # noqa: E402
import contextlib  # noqa: E402
import gc  # noqa: E402
import importlib.metadata  # noqa: E402
import json  # noqa: E402
import math  # noqa: E402
import platform  # noqa: E402
import statistics  # noqa: E402
import sys  # noqa: E402
import tempfile  # noqa: E402
import time  # noqa: E402
import warnings  # noqa: E402
from typing import Callable, NamedTuple, Optional  # noqa: E402

FT2M = 0.3048
KT2MS = 1852.0 / 3600.0


def log(msg):
    print(f"bench_pybada: {msg}", file=sys.stderr, flush=True)


# ====================================================================== harness


def measure(fn, budget_s, min_samples, sample_target_s, max_samples=100000):
    """Time fn() as tools/benchmark.cpp times badatp: the median per call of repeated samples.

    One warm-up call; `number` calls per sample, calibrated on >= 20 ms of calls so that a sample
    lasts >= sample_target_s; samples until budget_s has passed and at least min_samples were taken.
    """
    gc.collect()
    t0 = time.perf_counter()
    fn()
    warm = time.perf_counter() - t0

    number = 1
    if warm < sample_target_s:
        k = 1
        while True:  # calibrate on >= 20 ms of calls, not on the (cold) warm-up call
            t0 = time.perf_counter()
            for _ in range(k):
                fn()
            dt = time.perf_counter() - t0
            if dt >= 0.02:
                break
            k *= 2
        number = max(1, math.ceil(sample_target_s / (dt / k)))

    times = []
    gc.collect()
    wall0 = time.perf_counter()
    while True:
        t0 = time.perf_counter()
        for _ in range(number):
            fn()
        t1 = time.perf_counter()
        times.append((t1 - t0) / number)
        if len(times) >= max_samples or (len(times) >= min_samples and t1 - wall0 >= budget_s):
            break
    return {
        "median_s": statistics.median(times),
        "min_s": min(times),
        "max_s": max(times),
        "samples": len(times),
        "calls_per_sample": number,
        "n": len(times) * number,
        "total_s": time.perf_counter() - wall0,
        "first_call_s": warm,
    }


# ====================================================================== scenarios


class Scenario(NamedTuple):
    """One measurement: its name in the report, what it covers, the timed callable."""

    name: str
    covers: str
    fn: Callable[[], object]
    min_samples: Optional[int] = None  # default: --min-samples


def import_pybada():
    import numpy as np
    import pandas as pd

    import pyBADA
    from pyBADA import TCL, configuration, myTypes, trajectorySegments
    from pyBADA import conversions as conv
    from pyBADA import atmosphere as atm
    from pyBADA import constants as const
    from pyBADA.bada3 import PTD, PTF, Bada3Aircraft

    return argparse.Namespace(np=np, pd=pd, pyBADA=pyBADA, TCL=TCL, configuration=configuration,
                              myTypes=myTypes, atm=atm, const=const, PTD=PTD, PTF=PTF,
                              Bada3Aircraft=Bada3Aircraft, ts=trajectorySegments, conv=conv)


def aircraft_loader(pb, dataset, name):
    return lambda: pb.Bada3Aircraft(badaVersion="DUMMY", acName=name, filePath=dataset)


def _atmosphere_fn(atm, const, h, dT):
    """The atmosphere at (h, dT) as the scenario 'atmosphere' computes it."""
    def atmosphere_point():
        theta, delta, sigma = atm.atmosphereProperties(h, dT)
        T = theta * const.temp_0
        p = delta * const.p_0
        rho = sigma * const.rho_0
        a = atm.aSound(theta)
        return T, p, rho, a

    return atmosphere_point


def _cas2tas_fn(atm, const, h, dT, cas):
    """The atmosphere and the TAS of `cas` at (h, dT): the scenario 'atmosphere_cas2tas'."""
    def atmosphere_cas2tas_point():
        theta, delta, sigma = atm.atmosphereProperties(h, dT)
        T = theta * const.temp_0
        p = delta * const.p_0
        rho = sigma * const.rho_0
        a = atm.aSound(theta)
        tas = atm.cas2Tas(cas, delta, sigma)
        return T, p, rho, a, tas

    return atmosphere_cas2tas_point


def _full_point_fn(atm, const, AC, h, dT, cas, mass, config):
    """One climb point of AC at (h, dT, cas, mass): the scenario 'full_point'."""
    def full_point():
        theta, delta, sigma = atm.atmosphereProperties(h, dT)
        T = theta * const.temp_0
        p = delta * const.p_0
        rho = sigma * const.rho_0
        a = atm.aSound(theta)
        tas = atm.cas2Tas(cas, delta, sigma)
        M = atm.tas2Mach(tas, theta)
        CL = AC.CL(sigma=sigma, mass=mass, tas=tas)
        CD = AC.CD(CL=CL, config=config)
        D = AC.D(sigma=sigma, tas=tas, CD=CD)
        thr = AC.Thrust(h=h, deltaTemp=dT, rating="MCMB", v=tas, config=config)
        esf = AC.esf(h=h, deltaTemp=dT, flightEvolution="constCAS", M=M)
        rocd = AC.ROCD(T=thr, D=D, v=tas, mass=mass, ESF=esf, h=h, deltaTemp=dT)
        ff = AC.ff(h=h, v=tas, T=thr, config=config, flightPhase="Climb")
        return T, p, rho, a, tas, M, CL, CD, D, thr, esf, rocd, ff

    return full_point


def _point_report(full_values, Hp_ft, cas_kt, mass, dT, config):
    """The report's "point" entry: the inputs and the values of one full point."""
    names = ["T_K", "p_Pa", "rho_kgm3", "a_ms", "TAS_ms", "M", "CL", "CD", "drag_N",
             "thrust_N", "ESF", "ROCD_ms", "fuel_flow_kgs"]
    values = {k: float(v) for k, v in zip(names, full_values)}
    values["TAS_kt"] = values["TAS_ms"] / KT2MS
    values["ROCD_fpm"] = values["ROCD_ms"] / FT2M * 60.0
    values["fuel_flow_kgmin"] = values["fuel_flow_kgs"] * 60.0
    return {
        "inputs": {"Hp_ft": Hp_ft, "CAS_kt": cas_kt, "mass_kg": mass, "deltaTemp_K": dT,
                   "config": config, "rating": "MCMB", "flightEvolution": "constCAS",
                   "flightPhase": "Climb"},
        "values": values,
    }


def point_scenarios(pb, AC):
    """The atmosphere, + CAS->TAS, and the full climb point of J2M at FL200, CAS 290 kt, m_ref, ISA.

    Returns the scenarios and the report's "point" entry (inputs and the values computed)."""
    atm, const = pb.atm, pb.const
    Hp_ft, cas_kt, dT, config = 20000.0, 290.0, 0.0, "CR"
    mass = float(AC.mass["reference"])
    h = Hp_ft * FT2M
    cas = cas_kt * KT2MS
    full_point = _full_point_fn(atm, const, AC, h, dT, cas, mass, config)
    point = _point_report(full_point(), Hp_ft, cas_kt, mass, dT, config)
    scenarios = [
        Scenario("atmosphere",
                 "atmosphereProperties(h, dT) -> theta, delta, sigma; T=theta*T0, p=delta*p0,"
                 " rho=sigma*rho0; aSound(theta). Scalar Python floats, h = FL200 in m, ISA.",
                 _atmosphere_fn(atm, const, h, dT)),
        Scenario("atmosphere_cas2tas",
                 "atmosphere (as above) + cas2Tas(cas, delta, sigma); CAS 290 kt at FL200, ISA.",
                 _cas2tas_fn(atm, const, h, dT, cas)),
        Scenario("full_point",
                 "atmosphere + cas2Tas + tas2Mach + AC.CL + AC.CD('CR') + AC.D + AC.Thrust('MCMB')"
                 " + AC.esf(constCAS) + AC.ROCD + AC.ff(flightPhase='Climb'); J2M, FL200, CAS 290 kt,"
                 " reference mass, ISA.",
                 full_point),
    ]
    return scenarios, point


def table_scenarios(pb, AC, out_dir):
    """PTF and PTD of the aircraft, computed and written into out_dir."""
    # pyBADA builds the output name as saveToPath + name, so the directory needs its separator.
    out_dir = out_dir + os.sep
    ptf, ptd = pb.PTF(AC), pb.PTD(AC)
    return [
        Scenario("ptf_create",
                 "PTF(AC).create(deltaTemp=0.0, saveToPath=tmpdir): BADA3 PTF table (cruise, climb,"
                 " descent x 3 masses x PTF altitude list up to hmo) computed and written to disk."
                 " PTF(AC) construction is outside the timed call.",
                 lambda: ptf.create(deltaTemp=0.0, saveToPath=out_dir)),
        Scenario("ptd_create",
                 "PTD(AC).create(deltaTemp=0.0, saveToPath=tmpdir): BADA3 PTD (climb x 3 masses,"
                 " descent at reference mass) computed and written to disk. PTD(AC) construction is"
                 " outside the timed call.",
                 lambda: ptd.create(deltaTemp=0.0, saveToPath=out_dir)),
    ]


def _mission_inputs(args, cruise_hp, Mcr):
    """The report's description of the mission's three phases."""
    return {
        "climb": f"TCL.apcClimbCalculation(CASMACH, BADA speed schedule, 0 -> {cruise_hp:.0f} ft,"
        f" step {args.alt_step:.0f} ft, accelerationLevelKind={args.accel_kind},"
        f" stepSpeed={args.speed_step:g} kt, BADA take-off procedure, no reduced power)",
        "cruise": f"TCL.apcLevelCalculation(CONSTANTSPEED, M={Mcr:g}, {args.cruise_nm:g} NM,"
        f" integration step {args.cruise_step_nm:g} NM, no step climb)",
        "descent": f"TCL.apcDescentCalculation(CASMACH, BADA speed schedule, {cruise_hp:.0f} -> 0 ft,"
        f" step {args.alt_step:.0f} ft, accelerationLevelKind={args.accel_kind},"
        f" stepSpeed={args.speed_step:g} kt)",
    }


def _mission_fn(TCL, myTypes, AC, args, mass, cruise_hp, accel_kind, meteo, Mcr):
    """The mission: its callable returns the phases as (name, FlightTrajectory)."""
    def altitudes(initial, final):
        return myTypes.PressureAltitude(initPressureAltitude=initial, finalPressureAltitude=final,
                                        stepPressureAltitude=args.alt_step)

    def mission():
        climb = TCL.apcClimbCalculation(
            climbType=myTypes.ClimbType.CASMACH, AC=AC, pressureAltitude=altitudes(0.0, cruise_hp),
            speed=myTypes.Speed(accelerationLevelKind=accel_kind, stepSpeed=args.speed_step),
            mass=mass, meteo=meteo,
            CASMACHProfileConfiguration=myTypes.ClimbCASMACHProfileConfiguration(),
        )
        phases = [("climb", climb)]
        hp, m, mach = climb.getFinalValue(AC, ["Hp", "mass", "M"])
        if abs(mach - Mcr) > 1e-6:
            # climb Mach differs from the cruise Mach: level acceleration/deceleration first
            acc = TCL.apcLevelCalculation(
                cruiseType=myTypes.CruiseType.ACCELERATION, AC=AC,
                calculationType=myTypes.CalculationType.INTEGRATED,
                pressureAltitude=myTypes.PressureAltitude(initPressureAltitude=hp),
                speed=myTypes.Speed(speedType=myTypes.SpeedType.M, initSpeed=mach,
                                    finalSpeed=Mcr, stepSpeed=0.01),
                mass=m, meteo=meteo,
            )
            phases.append(("cruise_speed_change", acc))
            hp, m = acc.getFinalValue(AC, ["Hp", "mass"])
        cruise = TCL.apcLevelCalculation(
            cruiseType=myTypes.CruiseType.CONSTANTSPEED, AC=AC,
            calculationType=myTypes.CalculationType.INTEGRATED, pressureAltitude=altitudes(hp, hp),
            speed=myTypes.Speed(speedType=myTypes.SpeedType.M, initSpeed=Mcr),
            mass=m, meteo=meteo, integrationType=myTypes.IntegrationType.DISTANCE,
            cruiseLength=args.cruise_nm, stepSize=args.cruise_step_nm, stepClimb=False,
        )
        phases.append(("cruise", cruise))
        hp, m = cruise.getFinalValue(AC, ["Hp", "mass"])
        descent = TCL.apcDescentCalculation(
            descentType=myTypes.DescentType.CASMACH, AC=AC, pressureAltitude=altitudes(hp, 0.0),
            speed=myTypes.Speed(accelerationLevelKind=accel_kind, stepSpeed=args.speed_step),
            mass=m, meteo=meteo,
            CASMACHProfileConfiguration=myTypes.DescentCASMACHProfileConfiguration(),
        )
        phases.append(("descent", descent))
        return phases

    return mission


def mission_scenario(pb, AC, args):
    """TCL climb to the cruise level, cruise at constant Mach, descent to 0 ft (BADA schedules).

    Returns the scenario (its callable returns the phases as (name, FlightTrajectory)) and the
    report's description of its inputs."""
    TCL, myTypes = pb.TCL, pb.myTypes
    mass = float(AC.mass["reference"])
    cruise_hp = args.cruise_fl * 100.0
    accel_kind = myTypes.AccelerationLevelKind[args.accel_kind]
    meteo = myTypes.Meteo(wS=0.0, deltaTemp=0.0)
    Mcr = float(AC.flightEnvelope.getSpeedSchedule(phase="Cruise")[2])
    inputs = {"initial_mass_kg": mass, **_mission_inputs(args, cruise_hp, Mcr)}
    mission = _mission_fn(TCL, myTypes, AC, args, mass, cruise_hp, accel_kind, meteo, Mcr)
    covers = ("one complete mission: " + "; ".join(inputs[k] for k in ("climb", "cruise", "descent"))
              + "; FlightTrajectory results (pandas DataFrames) included, no file output.")
    return Scenario("mission", covers, mission, args.mission_min_samples), inputs


def _to_crossover_then_time(pb, AC, phase, first, second, hp_init, mass, horizon_s):
    """A climb or descent at (speedType, v) `first` from hp_init [ft] to the crossover altitude of
    the two speeds (constantSpeedRating, its default 1,000 ft steps), then at `second` for the rest
    of horizon_s (constantSpeedRating_time, 1 s steps): its callable returns the two DataFrames."""
    ts, conv = pb.ts, pb.conv
    speeds = {first[0]: first[1], second[0]: second[1]}
    hx_ft = float(conv.m2ft(pb.atm.crossOver(conv.kt2ms(speeds["CAS"]), speeds["M"])))

    def flight():
        # (constantSpeedRating takes no phase: it climbs or descends as Hp_final is above or below.)
        to_x = ts.constantSpeedRating(AC=AC, speedType=first[0], v=first[1], Hp_init=hp_init, Hp_final=hx_ft,
                                      m_init=mass, deltaTemp=0.0, reducedPower=False)
        rest = ts.constantSpeedRating_time(AC=AC, length=horizon_s - float(to_x["time"].iloc[-1]),
                                           speedType=second[0], v=second[1], Hp_init=float(to_x["Hp"].iloc[-1]),
                                           phase=phase, m_init=float(to_x["mass"].iloc[-1]), deltaTemp=0.0,
                                           reducedPower=False, step_length=1)
        return [to_x, rest]

    return flight


def _level_for_time(pb, AC, mach, hp, mass, horizon_s, step_s):
    """A level flight at Mach `mach` at hp [ft] for horizon_s (constantSpeedLevel, step_s steps)."""
    def flight():
        return [pb.ts.constantSpeedLevel(AC=AC, lengthType="TIME", length=horizon_s, speedType="M", v=mach,
                                         Hp_init=hp, m_init=mass, deltaTemp=0.0, step_length=step_s)]

    return flight


def lookahead_scenarios(pb, AC, args):
    """J2M from an airborne state for args.lookahead_s at its schedule's speed, the reference mass,
    ISA (badatp-bench's group 8): climbing through FL150, level at FL350, descending from FL350."""
    mass = float(AC.mass["reference"])
    kt = pb.conv.ms2kt
    _, v_cl2, m_cl = AC.flightEnvelope.getSpeedSchedule(phase="Climb")
    m_cr = float(AC.flightEnvelope.getSpeedSchedule(phase="Cruise")[2])
    _, v_des2, m_des = AC.flightEnvelope.getSpeedSchedule(phase="Descent")
    h, n = args.lookahead_s, args.mission_min_samples
    climb = (("CAS", float(kt(v_cl2))), ("M", float(m_cl)))
    descent = (("M", float(m_des)), ("CAS", float(kt(v_des2))))
    return [
        Scenario("lookahead_climb",
                 f"climb from FL150 at CAS {climb[0][1]:g} kt (constantSpeedRating to the crossover,"
                 f" 1,000 ft steps), then constantSpeedRating_time at M {climb[1][1]:g} (1 s steps) to {h:g} s",
                 _to_crossover_then_time(pb, AC, "Climb", *climb, 15000.0, mass, h), n),
        Scenario("lookahead_cruise", f"constantSpeedLevel(TIME, {h:g} s, M {m_cr:g}) at FL350, 1 s steps",
                 _level_for_time(pb, AC, m_cr, 35000.0, mass, h, 1.0), n),
        Scenario("lookahead_cruise_100s", f"constantSpeedLevel(TIME, {h:g} s, M {m_cr:g}) at FL350,"
                 " 100 s steps (its default)", _level_for_time(pb, AC, m_cr, 35000.0, mass, h, 100.0), n),
        Scenario("lookahead_descent",
                 f"descent from FL350 at M {descent[0][1]:g} (constantSpeedRating to the crossover, 1,000 ft"
                 f" steps), then constantSpeedRating_time at CAS {descent[1][1]:g} kt (1 s steps) to {h:g} s",
                 _to_crossover_then_time(pb, AC, "Descent", *descent, 35000.0, mass, h), n),
    ]


def lookahead_notes(summaries):
    """Notes when a look-ahead's horizon (--lookahead-s) reaches where pyBADA's segments no longer
    fly what badatp-bench's group 8 predicts: the climb past FL350 (badatp levels off at the cleared
    level; constantSpeedRating_time climbs on) or the descent below FL100 (badatp slows to its
    schedule's CAS there; constantSpeedRating_time keeps V_des2)."""
    notes = []
    if summaries.get("lookahead_climb", {}).get("Hp_end_ft", 0.0) > 35000.0:
        notes.append("lookahead_climb climbed past FL350, where badatp levels off: not the same flight")
    if summaries.get("lookahead_descent", {}).get("Hp_end_ft", 1e9) < 10000.0:
        notes.append("lookahead_descent went below FL100, where badatp slows down: not the same flight")
    return notes


def lookahead_summary(segments):
    """The end of a look-ahead's segments (DataFrames, each counted from 0): its time, altitude,
    distance, fuel and mass, and the rows."""
    last = segments[-1]
    return {
        "time_s": sum(float(df["time"].iloc[-1]) for df in segments),
        "Hp_end_ft": float(last["Hp"].iloc[-1]),
        "dist_nm": sum(float(df["dist"].iloc[-1]) for df in segments),
        "fuel_kg": sum(float(df["FUELCONSUMED"].iloc[-1]) for df in segments),
        "mass_end_kg": float(last["mass"].iloc[-1]),
        "rows": sum(len(df) for df in segments),
    }


# ====================================================================== report


def cpu_model():
    try:
        with open("/proc/cpuinfo", encoding="utf-8") as f:
            for line in f:
                if line.lower().startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


def version_of(dist):
    try:
        return importlib.metadata.version(dist)
    except importlib.metadata.PackageNotFoundError:
        return None


def report_header(pb, AC, dataset, args):
    return {
        "tool": "bench_pybada",
        "schema": 1,
        "units": "seconds per call (median_s, min_s, max_s); n = total timed calls",
        "versions": {
            "python": platform.python_version(),
            "pybada": version_of("pybada"),
            "numpy": pb.np.__version__,
            "pandas": pb.pd.__version__,
            "scipy": version_of("scipy"),
            "xarray": version_of("xarray"),
        },
        "machine": {
            "cpu_model": cpu_model(),
            "logical_cpus": os.cpu_count(),
            "platform": platform.platform(),
            "loadavg_1_5_15_start": list(os.getloadavg()),
        },
        "config": {
            "aircraft": args.aircraft,
            "aircraft_file_name": AC.acName,
            "dataset": dataset,
            "pybada_package": os.path.dirname(pb.pyBADA.__file__),
            "budget_s": args.budget,
            "min_samples": args.min_samples,
            "sample_target_s": args.sample_target,
            "deltaTemp_K": 0.0,
            "wind_kt": 0.0,
        },
        "benchmarks": {},
    }


def mission_summary(AC, phases, cruise_hp):
    """Totals per phase and the TOC/TOD events of one mission's FlightTrajectory results."""
    totals, events = {}, {}
    t_acc = d_acc = f_acc = 0.0
    rows = 0
    for name, traj in phases:
        df = traj.getFT(AC)
        rows += len(df)
        t = float(df["time"].iloc[-1] - df["time"].iloc[0])
        d = float(df["dist"].iloc[-1] - df["dist"].iloc[0])
        f = float(df["FUELCONSUMED"].iloc[-1] - df["FUELCONSUMED"].iloc[0])
        totals[name] = {
            "time_s": t,
            "dist_nm": d,
            "fuel_kg": f,
            "rows": len(df),
            "Hp_start_ft": float(df["Hp"].iloc[0]),
            "Hp_end_ft": float(df["Hp"].iloc[-1]),
            "mass_end_kg": float(df["mass"].iloc[-1]),
        }
        if name == "descent":
            events["TOD"] = {"time_s": t_acc, "dist_nm": d_acc, "fuel_kg": f_acc,
                             "Hp_ft": float(df["Hp"].iloc[0]), "mass_kg": float(df["mass"].iloc[0])}
        t_acc += t
        d_acc += d
        f_acc += f
        if name == "climb":
            events["TOC"] = {"time_s": t_acc, "dist_nm": d_acc, "fuel_kg": f_acc,
                             "Hp_ft": float(df["Hp"].iloc[-1]), "mass_kg": float(df["mass"].iloc[-1]),
                             "M": float(df["M"].iloc[-1])}
    last = phases[-1][1].getFT(AC)
    totals["total"] = {"time_s": t_acc, "dist_nm": d_acc, "fuel_kg": f_acc, "rows": rows,
                       "mass_end_kg": float(last["mass"].iloc[-1])}
    complete = totals["descent"]["Hp_end_ft"] <= 1.0 and totals["climb"]["Hp_end_ft"] >= cruise_hp - 1.0
    return totals, events, complete


NOTES = [
    "pyBADA PTF/PTD create(saveToPath=...) concatenates path and file name without a"
    " separator, so the benchmark passes the temp dir with a trailing '/'.",
    "pyBADA 0.1.14's TCL needs values that its dataclasses default to None: with"
    " Speed.accelerationLevelKind=None the CAS/Mach climb never follows the speed schedule"
    " and stops at 1000 ft (out of the speed envelope); with stepSpeed=None it raises"
    " TypeError (unary - on None); apcLevelCalculation with stepSize=None raises TypeError"
    " (None is passed on over the 100 NM segment default). The benchmark sets them all.",
]


def load_aircraft(pb, args):
    """The dataset's directory, the aircraft's loader and the aircraft (SystemExit when missing)."""
    dataset = os.path.abspath(args.dataset or pb.configuration.getBadaVersionPath(
        badaFamily="BADA3", badaVersion="DUMMY"))
    load = aircraft_loader(pb, dataset, args.aircraft)
    try:
        AC = load()
    except Exception as e:  # pyBADA raises OSError when the OPF/APF (or XML) files are missing
        raise SystemExit(f"bench_pybada: cannot load {args.aircraft!r} from {dataset}: {e}")
    if not getattr(AC, "ACModelAvailable", False):
        raise SystemExit(f"bench_pybada: aircraft {args.aircraft!r} not found in {dataset}")
    return dataset, load, AC


def busy_note(report):
    """A note when the machine was busy during the run (None when it was not)."""
    load_avg = max(report["machine"]["loadavg_1_5_15_start"][0], report["machine"]["loadavg_1_5_15_end"][0])
    if load_avg > 0.5 * (os.cpu_count() or 1):
        return (f"the machine was busy (1-min load average up to {load_avg:.2f} on {os.cpu_count()}"
                " logical CPUs): medians are inflated by other processes; min_s is the least disturbed"
                " figure")
    return None


def run(args):
    """Every wanted scenario measured; the report without the warnings."""
    pb = import_pybada()
    all_names = ["aircraft_load", "atmosphere", "atmosphere_cas2tas", "full_point",
                 "ptf_create", "ptd_create", "mission", "lookahead_climb", "lookahead_cruise",
                 "lookahead_cruise_100s", "lookahead_descent"]
    only = set(args.only.split(",")) if args.only else set(all_names)
    if not only <= set(all_names):
        raise SystemExit(f"bench_pybada: unknown --only names {sorted(only - set(all_names))};"
                         f" choose from {all_names}")
    dataset, load, AC = load_aircraft(pb, args)

    report = report_header(pb, AC, dataset, args)
    notes = []
    points, report["point"] = point_scenarios(pb, AC)
    mission, mission_inputs = mission_scenario(pb, AC, args)
    if "mission" in only:
        cruise_hp = args.cruise_fl * 100.0
        totals, events, complete = mission_summary(AC, mission.fn(), cruise_hp)
        report["mission"] = {"inputs": mission_inputs, "totals": totals, "events": events}
        if not complete:
            notes.append("mission did not reach its target altitudes: see mission.totals")
    lookaheads = lookahead_scenarios(pb, AC, args)
    report["lookahead"] = {sc.name: lookahead_summary(sc.fn()) for sc in lookaheads if sc.name in only}
    notes += lookahead_notes(report["lookahead"])

    with tempfile.TemporaryDirectory(prefix="bench_pybada_") as tmp:
        loading = Scenario("aircraft_load",
                           "Bada3Aircraft(badaVersion, acName, filePath): parse OPF+APF (+GPF, SYNONYM)"
                           " of one aircraft into the pyBADA model object", load)
        for sc in [loading, *points, *table_scenarios(pb, AC, tmp), mission, *lookaheads]:
            if sc.name not in only:
                continue
            log(f"measuring {sc.name} ...")
            r = measure(sc.fn, args.budget, sc.min_samples or args.min_samples, args.sample_target)
            r["covers"] = sc.covers
            report["benchmarks"][sc.name] = r
            log(f"  {sc.name}: median {r['median_s'] * 1e6:.2f} us/call (n={r['n']})")
        report["ptf_ptd_files"] = {f: os.path.getsize(os.path.join(tmp, f)) for f in sorted(os.listdir(tmp))}

    notes += NOTES
    report["machine"]["loadavg_1_5_15_end"] = list(os.getloadavg())
    if (busy := busy_note(report)) is not None:
        notes.append(busy)
    report["notes"] = notes
    return report


def parse_args():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--aircraft", default="J2M", help="BADA3 aircraft code (default J2M)")
    ap.add_argument("--dataset", default=None,
                    help="BADA3 data directory (default: pyBADA/aircraft/BADA3/DUMMY of the installed pyBADA)")
    # The harness's parameters: badatp-bench passes its own, so that both sides are timed alike.
    ap.add_argument("--budget", type=float, default=1.0, help="seconds per measurement")
    ap.add_argument("--min-samples", type=int, default=5, help="min samples per measurement")
    ap.add_argument("--mission-min-samples", type=int, default=3,
                    help="min samples for the mission (one mission takes ~1 s here)")
    ap.add_argument("--sample-target", type=float, default=0.005,
                    help="least duration of one sample [s]: calls per sample are calibrated to it")
    ap.add_argument("--cruise-fl", type=float, default=350.0, help="cruise flight level")
    ap.add_argument("--cruise-nm", type=float, default=300.0, help="cruise distance [NM]")
    ap.add_argument("--accel-kind", default="BEFORE", choices=["AT", "BEFORE", "AFTER"],
                    help="where the TCL CAS/Mach climb/descent changes speed relative to the altitude"
                    " thresholds (pyBADA's BADAClimb/BADADescent examples use BEFORE)")
    ap.add_argument("--speed-step", type=float, default=10.0,
                    help="CAS step [kt] of TCL acceleration/deceleration segments (pyBADA's examples: 10)")
    ap.add_argument("--alt-step", type=float, default=1000.0, help="TCL altitude step [ft]")
    ap.add_argument("--cruise-step-nm", type=float, default=100.0,
                    help="TCL cruise integration step [NM] (the segment's own default is 100)")
    ap.add_argument("--lookahead-s", type=float, default=600.0,
                    help="how far ahead the look-aheads from an airborne state fly [s]")
    ap.add_argument("--only", default=None, help="comma list of measurements to run (default: all)")
    return ap.parse_args()


def main():
    args = parse_args()
    real_stdout = sys.stdout
    with contextlib.redirect_stdout(sys.stderr), warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        # pyBADA's PTF/PTD writers re-open their output file without closing it.
        warnings.filterwarnings("ignore", category=ResourceWarning)
        report = run(args)
    seen = []
    for w in caught:
        msg = f"{w.category.__name__}: {w.message} ({os.path.basename(w.filename)}:{w.lineno})"
        if msg not in seen:
            seen.append(msg)
    report["pybada_warnings"] = seen
    json.dump(report, real_stdout, indent=2)
    real_stdout.write("\n")


if __name__ == "__main__":
    main()
