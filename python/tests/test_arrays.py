"""The atmosphere and airspeed functions: exact agreement with the C++ core, broadcasting, dtypes,
strided and list inputs, bad arguments."""

import numpy as np
import pytest

import badatp
from conftest import reference


def atm_records():
    rows = reference("atmosphere")["atm"]
    by_model = {}
    for model, *nums in rows:
        by_model.setdefault(model, []).append([float(x) for x in nums])
    return {m: np.array(v) for m, v in by_model.items()}


@pytest.mark.parametrize("model", ["bada37", "pressure-altitude"])
def test_atmosphere_and_conversions_equal_the_cpp_core(model):
    r = atm_records()[model]
    isa, h = r[:, 0], r[:, 1]
    air = badatp.atmosphere(h, isa, model=model)
    for got, col in zip(air, (2, 3, 4, 5)):
        np.testing.assert_array_equal(got, r[:, col])
    np.testing.assert_array_equal(badatp.cas_to_tas(150.0, h, isa, model=model), r[:, 6])
    np.testing.assert_array_equal(badatp.tas_to_cas(250.0, h, isa, model=model), r[:, 7])
    np.testing.assert_array_equal(badatp.mach_to_tas(0.8, h, isa, model=model), r[:, 8])
    np.testing.assert_array_equal(badatp.tas_to_mach(250.0, h, isa, model=model), r[:, 9])
    np.testing.assert_array_equal(badatp.crossover_altitude(155.0, 0.8, isa, model=model), r[:, 10])


def test_scalars_give_numpy_scalars():
    air = badatp.atmosphere(11000.0)
    assert isinstance(air.T_K, np.float64) and air.T_K == 216.65
    assert air._fields == ("T_K", "p_Pa", "rho_kgm3", "a_mps")
    assert isinstance(badatp.cas_to_tas(150.0, 0.0), np.float64)


def test_broadcasting_shapes_and_dtype():
    h = np.linspace(0, 12000, 7)
    isa = np.array([-10.0, 0.0, 10.0])[:, None]
    air = badatp.atmosphere(h, isa)
    assert air.T_K.shape == (3, 7) and air.T_K.dtype == np.float64
    for i in range(3):
        np.testing.assert_array_equal(air.p_Pa[i], badatp.atmosphere(h, isa[i, 0]).p_Pa)
    assert badatp.cas_to_tas(np.full((2, 3), 150.0), 1000.0).shape == (2, 3)
    assert badatp.atmosphere(np.empty(0)).T_K.shape == (0,)


def test_lists_ints_strided_and_noncontiguous_inputs():
    base = np.arange(0.0, 20000.0, 500.0)
    ref = badatp.atmosphere(base[::3]).rho_kgm3
    np.testing.assert_array_equal(badatp.atmosphere(list(base[::3])).rho_kgm3, ref)
    np.testing.assert_array_equal(badatp.atmosphere(base[::3]).rho_kgm3, ref)  # a strided view, read in place
    np.testing.assert_array_equal(badatp.atmosphere(base[::-3]).rho_kgm3, badatp.atmosphere(base[::-3].copy()).rho_kgm3)
    np.testing.assert_array_equal(badatp.atmosphere(base[::3].astype(np.int64)).rho_kgm3, ref)
    np.testing.assert_array_equal(badatp.atmosphere(base[::3].astype(np.float32)).rho_kgm3,
                                  badatp.atmosphere(base[::3].astype(np.float32).astype(np.float64)).rho_kgm3)
    m = base[:36].reshape(6, 6).T  # Fortran order: not C-contiguous
    assert not m.flags.c_contiguous
    np.testing.assert_array_equal(badatp.atmosphere(m).T_K, badatp.atmosphere(np.ascontiguousarray(m)).T_K)
    big = base[:36].reshape(6, 6)[::2, ::3]
    np.testing.assert_array_equal(badatp.atmosphere(big).a_mps, badatp.atmosphere(big.copy()).a_mps)
    assert badatp.atmosphere(big.copy()).a_mps.shape == (3, 2)
    be = base.astype(">f8")  # big-endian
    np.testing.assert_array_equal(badatp.atmosphere(be).T_K, badatp.atmosphere(base).T_K)


def test_inputs_are_not_modified():
    h = np.array([0.0, 1000.0])
    h.flags.writeable = False
    badatp.atmosphere(h, 5.0)
    assert list(h) == [0.0, 1000.0]


def test_nan_altitude_gives_nan():
    assert np.isnan(badatp.atmosphere(np.nan).T_K)


def test_bad_arguments():
    with pytest.raises(ValueError, match="unknown atmosphere model 'isa'"):
        badatp.atmosphere(0.0, model="isa")
    with pytest.raises(ValueError, match="isa_dev_K must be finite: element 1 is NaN"):
        badatp.atmosphere([0.0, 1.0], [0.0, np.nan])
    with pytest.raises(ValueError, match=r"do not broadcast: isa_dev_K has shape \(4,\) and h_m has shape \(3,\)"):
        badatp.atmosphere([0.0, 1.0, 2.0], [0.0, 1.0, 2.0, 3.0])
    with pytest.raises(TypeError, match="h_m: expected a number"):
        badatp.atmosphere("high")
