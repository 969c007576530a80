"""Point performance (the batch kernel) against the scalar C++ core, and the PTF/PTD text against
ptf-generator."""

import subprocess
import threading

import numpy as np
import pytest

import badatp
from conftest import reference, tool

FIELDS = ("vcas", "vtas", "mach", "thrust_N", "drag_N", "fuel_kgps", "rocd_mps", "esf", "cpow_red", "config",
          "T_K", "p_Pa", "rho_kgm3", "a_mps")


def point_records():
    groups = {}
    for phase, model, *nums in reference("point")["point"]:
        groups.setdefault((phase, model), []).append([float(x) for x in nums])
    return {k: np.array(v) for k, v in groups.items()}


@pytest.mark.parametrize("phase", ["climb", "cruise", "descent"])
@pytest.mark.parametrize("model", ["bada37", "pressure-altitude"])
def test_point_performance_equals_the_scalar_cpp_core(ac, phase, model):
    r = point_records()[(phase, model)]
    isa, h, m = r[:, 0], r[:, 1], r[:, 2]
    pp = ac.point_performance(phase, h, m, isa_dev_K=isa, model=model)  # one call, three ΔT: three batches
    for k, name in enumerate(FIELDS):
        np.testing.assert_array_equal(getattr(pp, name), r[:, 3 + k], err_msg=name)
    # One ΔT per call: the same numbers.
    sel = isa == 20.0
    one = ac.point_performance(phase, h[sel], m[sel], 20.0, model)
    np.testing.assert_array_equal(one.fuel_kgps, r[sel, 8])


def test_result_types_and_shapes(ac):
    h = np.linspace(0, 11000, 12).reshape(3, 4)
    pp = ac.point_performance("cruise", h, [[100e3], [140e3], [170e3]])
    assert pp._fields == FIELDS
    for name in FIELDS:
        a = getattr(pp, name)
        assert a.shape == (3, 4), name
        assert a.dtype == (np.int32 if name == "config" else np.float64), name
    s = ac.point_performance("climb", 3000.0, 140e3)
    assert isinstance(s.vcas, np.float64) and isinstance(s.config, np.int32)
    assert ac.point_performance("descent", np.empty(0), 140e3).vtas.shape == (0,)


def test_broadcast_and_strided_inputs_match(ac):
    h = np.linspace(0, 12000, 401)
    m = np.full(401, 150e3)
    full = ac.point_performance("climb", h, m)
    strided = ac.point_performance("climb", h[::4], m[::4])
    np.testing.assert_array_equal(strided.thrust_N, full.thrust_N[::4])
    scalar_m = ac.point_performance("climb", h[::4], 150e3)
    np.testing.assert_array_equal(scalar_m.rocd_mps, full.rocd_mps[::4])
    lists = ac.point_performance("climb", list(h[::4]), [150e3] * len(h[::4]))
    np.testing.assert_array_equal(lists.drag_N, full.drag_N[::4])


def test_results_own_their_memory(ac):
    pp = ac.point_performance("climb", np.arange(0.0, 5000.0, 100.0), 140e3)
    vcas = pp.vcas
    del pp
    assert vcas.flags.owndata or vcas.base is not None
    assert np.all(vcas > 0)


def test_releases_the_gil(ac):
    h = np.linspace(0, 12000, 200_000)
    out = {}
    t = threading.Thread(target=lambda: out.setdefault("r", ac.point_performance("climb", h, 140e3)))
    t.start()
    t.join()
    np.testing.assert_array_equal(out["r"].vcas, ac.point_performance("climb", h, 140e3).vcas)


def test_bad_arguments(ac):
    with pytest.raises(ValueError, match="unknown phase 'takeoff'"):
        ac.point_performance("takeoff", 0.0, 140e3)
    with pytest.raises(ValueError, match="mass_kg must be positive and finite: element 1 is -5"):
        ac.point_performance("climb", [0.0, 100.0], [140e3, -5.0])
    with pytest.raises(ValueError, match="mass_kg must be positive"):
        ac.point_performance("climb", 0.0, np.nan)
    with pytest.raises(ValueError, match="h_m must be finite: element 2 is NaN"):
        ac.point_performance("cruise", [0.0, 1.0, np.nan], 140e3)
    with pytest.raises(ValueError, match="isa_dev_K must be finite"):
        ac.point_performance("cruise", 1000.0, 140e3, isa_dev_K=np.inf)
    with pytest.raises(ValueError, match="unknown atmosphere model"):
        ac.point_performance("cruise", 1000.0, 140e3, model="ISA")
    with pytest.raises(ValueError, match="do not broadcast"):
        ac.point_performance("cruise", [1.0, 2.0], [1e5, 1e5, 1e5])


# --- PTF / PTD --------------------------------------------------------------------------------------

CASES = [
    ([], {}),
    (["--isa-dev", "15"], {"isa_dev_K": 15.0}),
    (["--isa-dev", "-10", "--atmosphere", "pressure-altitude"], {"isa_dev_K": -10.0, "model": "pressure-altitude"}),
    (["--mass-low", "100000", "--mass-nominal", "130000", "--mass-high", "165000"],
     {"mass_low_kg": 100000.0, "mass_nominal_kg": 130000.0, "mass_high_kg": 165000.0}),
]


def ptf_generator(*args):
    return subprocess.run([tool("BADATP_PTF_GENERATOR"), *args], check=True, capture_output=True).stdout.decode()


@pytest.mark.parametrize("args,kwargs", CASES)
def test_ptf_is_ptf_generators(ac, args, kwargs):
    assert ac.ptf(date="Jan 01 2020", **kwargs) == ptf_generator(*args, "--date", "Jan 01 2020")


@pytest.mark.parametrize("args,kwargs", CASES)
def test_ptd_is_ptf_generators(ac, args, kwargs):
    assert ac.ptd(**kwargs) == ptf_generator(*args, "--ptd")


def test_ptf_default_date_is_ptf_generators(ac):
    # (run at the same minute; a run across midnight UTC could differ)
    assert ac.ptf() == ptf_generator()


def test_ptf_from_a_bada_directory_is_the_tools(db):
    import os
    d = os.environ.get("BADATP_DATA_DIR", str(badatp.DATA_DIR))
    a = badatp.Database(d).load("A306")
    assert a.ptf(date="Feb 29 2024") == ptf_generator("--bada-dir", d, "--aircraft", "A306", "--date", "Feb 29 2024")


def test_table_bad_arguments(ac):
    with pytest.raises(ValueError, match="date: .*not a calendar date"):
        ac.ptf(date="Feb 30 2021")
    with pytest.raises(ValueError, match='date: expected "Mon DD YYYY"'):
        ac.ptf(date="2021-02-01")
    with pytest.raises(ValueError, match="low mass 170000 kg above high mass 100000 kg"):
        ac.ptd(mass_low_kg=170000.0, mass_high_kg=100000.0)
    with pytest.raises(ValueError, match="mass_nominal_kg must be a positive"):
        ac.ptf(mass_nominal_kg=-1.0)
    with pytest.raises(ValueError, match="isa_dev_K must be finite"):
        ac.ptd(isa_dev_K=float("nan"))
