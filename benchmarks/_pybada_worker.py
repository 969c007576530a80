"""pyBADA's side of bench_python.py, run with the python of pyBADA's venv: prints one JSON object.

The scenarios are tools/bench_pybada.py's (imported from the repository's tools/), plus the
per-point loop over the same 10,000 conditions as badatp's batch call (J2M climb points: pyBADA's
calls of bench_pybada's full_point at each altitude and mass).

    _pybada_worker.py N BUDGET        everything (bench_python.py)
    _pybada_worker.py mission BUDGET  the mission only, with its totals per phase (bench_ensemble.py)"""
import json
import os
import sys
import tempfile
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tools"))
import bench_pybada as B  # noqa: E402


class MISSION:  # bench_pybada's defaults (its --help)
    cruise_fl, cruise_nm, accel_kind, speed_step, alt_step, cruise_step_nm, mission_min_samples = \
        350.0, 300.0, "BEFORE", 10.0, 1000.0, 100.0, 3


def aircraft():
    pb = B.import_pybada()
    dataset = pb.configuration.getBadaVersionPath(badaFamily="BADA3", badaVersion="DUMMY")
    return pb, pb.Bada3Aircraft(badaVersion="DUMMY", acName="J2M", filePath=dataset)


def mission_only(budget):
    """The mission alone: its time and the last timed mission's totals per phase (bench_pybada's)."""
    pb, AC = aircraft()
    mission, inputs = B.mission_scenario(pb, AC, MISSION)
    last = []

    def fn():
        last[:] = [mission.fn()]

    res = {"mission": B.measure(fn, budget, MISSION.mission_min_samples, 0.0)}
    totals, _, complete = B.mission_summary(AC, last[0], MISSION.cruise_fl * 100.0)
    res["mission_totals"] = totals
    res["mission_complete"] = complete
    res["mission_inputs"] = inputs
    res["mission_mass_kg"] = float(AC.mass["reference"])
    res["pybada"] = B.version_of("pyBADA")
    print(json.dumps(res))


def main():
    if sys.argv[1] == "mission":
        return mission_only(float(sys.argv[2]))
    n, budget = int(sys.argv[1]), float(sys.argv[2])
    pb, AC = aircraft()
    atm, const = pb.atm, pb.const
    import numpy as np
    h = np.linspace(0.0, 11000.0, n).tolist()
    m = np.linspace(float(AC.mass["minimum"]) * 1.2, float(AC.mass["maximum"]), n)[::-1].tolist()
    cas = 290 * B.KT2MS

    def loop():
        out = []
        for hi, mi in zip(h, m):
            theta, delta, sigma = atm.atmosphereProperties(hi, 0.0)
            tas = atm.cas2Tas(cas, delta, sigma)
            M = atm.tas2Mach(tas, theta)
            CL = AC.CL(sigma=sigma, mass=mi, tas=tas)
            CD = AC.CD(CL=CL, config="CR")
            D = AC.D(sigma=sigma, tas=tas, CD=CD)
            thr = AC.Thrust(h=hi, deltaTemp=0.0, rating="MCMB", v=tas, config="CR")
            esf = AC.esf(h=hi, deltaTemp=0.0, flightEvolution="constCAS", M=M)
            rocd = AC.ROCD(T=thr, D=D, v=tas, mass=mi, ESF=esf, h=hi, deltaTemp=0.0)
            ff = AC.ff(h=hi, v=tas, T=thr, config="CR", flightPhase="Climb")
            out.append((thr, D, rocd, ff))
        return out

    res = {"points": B.measure(loop, budget, 3, 0.0)}
    with tempfile.TemporaryDirectory() as tmp:
        for s in B.table_scenarios(pb, AC, tmp):
            res[s.name] = B.measure(s.fn, budget, 3, 0.0)

    mission, _ = B.mission_scenario(pb, AC, MISSION)
    res["mission"] = B.measure(mission.fn, budget, 3, 0.0)
    res["pybada"] = B.version_of("pyBADA")
    print(json.dumps(res))


if __name__ == "__main__":
    with open(os.devnull, "w") as null:
        real = sys.stdout
        sys.stdout = sys.stderr  # pyBADA's prints
        try:
            import io
            buf = io.StringIO()
            sys.stdout = buf
            main()
        finally:
            sys.stdout = real
        real.write(buf.getvalue().strip().splitlines()[-1] + "\n")
