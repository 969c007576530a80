#!/usr/bin/env python3
"""Reference figures of tests/test_trajectory_regression.cpp: pyBADA's TCL missions (J2M, TP2M).

Run it with the python of the pyBADA venv (tools/setup-pybada-venv.sh) and compare with the
committed file:

    PY=$(tools/setup-pybada-venv.sh)
    "$PY" tests/reference/pybada_regression.py > tests/reference/pybada_regression.csv
    git diff tests/reference/pybada_regression.csv

Each mission is flown with pyBADA's trajectory computation layer (TCL) on the aircraft of
pyBADA's bundled BADA3 "DUMMY" data set (the demo dataset that the ctest fixture fetch_demo_data
extracts from the same pyBADA wheel), ISA, no wind, from the reference mass:

  climb     TCL.apcClimbCalculation, CASMACH on the BADA speed schedule, 0 ft -> cruise FL,
            1,000 ft steps, accelerations BEFORE the altitude thresholds in 10 kt steps, the BADA
            take-off procedure, no reduced climb power
  cruise_speed_change
            (only if the climb ends at another Mach than the cruise Mach) a level
            TCL.apcLevelCalculation ACCELERATION to the cruise Mach in 0.01 steps
  cruise    TCL.apcLevelCalculation CONSTANTSPEED at the cruise Mach of the schedule, the given
            distance integrated in 100 NM steps, no step climb
  descent   TCL.apcDescentCalculation, CASMACH on the BADA speed schedule, cruise FL -> 0 ft,
            1,000 ft steps, decelerations BEFORE the thresholds in 10 kt steps

These are the settings of tools/bench_pybada.py's mission. One CSV row per segment: its time,
ground distance and fuel, the altitudes and masses at its ends. Only pyBADA's public API is called.
"""

import contextlib
import importlib.metadata
import os
import platform
import sys

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

# (aircraft code, cruise flight level, cruise distance [NM]) of the test cases
MISSIONS = [("J2M", 350, 300.0), ("TP2M", 200, 200.0)]
ALT_STEP_FT = 1000.0
SPEED_STEP_KT = 10.0
CRUISE_STEP_NM = 100.0


def fly(AC, cruise_fl, cruise_nm):
    from pyBADA import TCL, myTypes

    meteo = myTypes.Meteo(wS=0.0, deltaTemp=0.0)
    before = myTypes.AccelerationLevelKind.BEFORE
    cruise_hp = cruise_fl * 100.0
    mach_cr = float(AC.flightEnvelope.getSpeedSchedule(phase="Cruise")[2])
    segments = []
    climb = TCL.apcClimbCalculation(
        climbType=myTypes.ClimbType.CASMACH,
        AC=AC,
        pressureAltitude=myTypes.PressureAltitude(
            initPressureAltitude=0.0, finalPressureAltitude=cruise_hp, stepPressureAltitude=ALT_STEP_FT
        ),
        speed=myTypes.Speed(accelerationLevelKind=before, stepSpeed=SPEED_STEP_KT),
        mass=float(AC.mass["reference"]),
        meteo=meteo,
        CASMACHProfileConfiguration=myTypes.ClimbCASMACHProfileConfiguration(),
    )
    segments.append(("climb", climb))
    hp, m, mach = climb.getFinalValue(AC, ["Hp", "mass", "M"])
    if abs(mach - mach_cr) > 1e-6:
        acc = TCL.apcLevelCalculation(
            cruiseType=myTypes.CruiseType.ACCELERATION,
            AC=AC,
            calculationType=myTypes.CalculationType.INTEGRATED,
            pressureAltitude=myTypes.PressureAltitude(initPressureAltitude=hp),
            speed=myTypes.Speed(speedType=myTypes.SpeedType.M, initSpeed=mach, finalSpeed=mach_cr, stepSpeed=0.01),
            mass=m,
            meteo=meteo,
        )
        segments.append(("cruise_speed_change", acc))
        hp, m = acc.getFinalValue(AC, ["Hp", "mass"])
    cruise = TCL.apcLevelCalculation(
        cruiseType=myTypes.CruiseType.CONSTANTSPEED,
        AC=AC,
        calculationType=myTypes.CalculationType.INTEGRATED,
        pressureAltitude=myTypes.PressureAltitude(
            initPressureAltitude=hp, finalPressureAltitude=hp, stepPressureAltitude=ALT_STEP_FT
        ),
        speed=myTypes.Speed(speedType=myTypes.SpeedType.M, initSpeed=mach_cr),
        mass=m,
        meteo=meteo,
        integrationType=myTypes.IntegrationType.DISTANCE,
        cruiseLength=cruise_nm,
        stepSize=CRUISE_STEP_NM,
        stepClimb=False,
    )
    segments.append(("cruise", cruise))
    hp, m = cruise.getFinalValue(AC, ["Hp", "mass"])
    descent = TCL.apcDescentCalculation(
        descentType=myTypes.DescentType.CASMACH,
        AC=AC,
        pressureAltitude=myTypes.PressureAltitude(
            initPressureAltitude=hp, finalPressureAltitude=0.0, stepPressureAltitude=ALT_STEP_FT
        ),
        speed=myTypes.Speed(accelerationLevelKind=before, stepSpeed=SPEED_STEP_KT),
        mass=m,
        meteo=meteo,
        CASMACHProfileConfiguration=myTypes.DescentCASMACHProfileConfiguration(),
    )
    segments.append(("descent", descent))

    rows = []
    for name, traj in segments:
        df = traj.getFT(AC)
        first, last = df.iloc[0], df.iloc[-1]
        rows.append(
            {
                "segment": name,
                "time_s": float(last["time"] - first["time"]),
                "dist_nm": float(last["dist"] - first["dist"]),
                "fuel_kg": float(last["FUELCONSUMED"] - first["FUELCONSUMED"]),
                "hp_start_ft": float(first["Hp"]),
                "hp_end_ft": float(last["Hp"]),
                "mass_start_kg": float(first["mass"]),
                "mass_end_kg": float(last["mass"]),
            }
        )
    return rows


def main():
    from pyBADA import configuration
    from pyBADA.bada3 import Bada3Aircraft

    dataset = configuration.getBadaVersionPath(badaFamily="BADA3", badaVersion="DUMMY")
    results = []
    with contextlib.redirect_stdout(sys.stderr):  # pyBADA prints progress on stdout
        for code, fl, nm in MISSIONS:
            AC = Bada3Aircraft(badaVersion="DUMMY", acName=code, filePath=dataset)
            if not getattr(AC, "ACModelAvailable", False):
                raise SystemExit(f"pybada_regression: aircraft {code!r} not found in {dataset}")
            for row in fly(AC, fl, nm):
                results.append((code, fl, nm, row))

    v = importlib.metadata.version
    out = sys.stdout
    out.write("# pyBADA TCL missions: the reference figures of tests/test_trajectory_regression.cpp.\n")
    out.write("# Written by tests/reference/pybada_regression.py (settings in its docstring; README.md).\n")
    out.write(
        f"# pybada {v('pybada')}, numpy {v('numpy')}, pandas {v('pandas')}, scipy {v('scipy')},"
        f" Python {platform.python_version()}; dataset pyBADA BADA3 DUMMY (the demo dataset)\n"
    )
    cols = ["time_s", "dist_nm", "fuel_kg", "hp_start_ft", "hp_end_ft", "mass_start_kg", "mass_end_kg"]
    out.write(",".join(["aircraft", "cruise_fl", "cruise_nm", "segment"] + cols) + "\n")
    fmt = {"time_s": "{:.4f}", "dist_nm": "{:.5f}", "fuel_kg": "{:.4f}", "hp_start_ft": "{:.1f}",
           "hp_end_ft": "{:.1f}", "mass_start_kg": "{:.4f}", "mass_end_kg": "{:.4f}"}
    for code, fl, nm, row in results:
        cells = [code, f"{fl:d}", f"{nm:g}", row["segment"]] + [fmt[c].format(row[c]) for c in cols]
        out.write(",".join(cells) + "\n")


if __name__ == "__main__":
    main()
