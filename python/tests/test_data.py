"""Database, Aircraft and the OPF/APF/GPF values; load errors."""

import os

import pytest

import badatp


def test_embedded_database(db):
    assert os.path.samefile(db.path, badatp.DATA_DIR)
    assert db.models() == ["A306__"]
    assert db.codes() == ["A306", "A306__"]
    assert "a306" in db and "B738" not in db


def test_database_from_a_directory():
    d = badatp.Database(os.environ.get("BADATP_DATA_DIR", badatp.DATA_DIR))
    assert d.load("A306__").stem == "A306__"


def test_aircraft_values(ac, db):
    assert ac.stem == "A306__" and ac.code == "A306" and ac.engine == "jet"
    assert ac.resolved_by  # e.g. "ICAO designator in SYNONYM.NEW"
    o = ac.opf
    assert o.actype == "A306__" and o.n_engines == 2 and o.wake == "H"
    assert (o.m_ref_t, o.m_min_t, o.m_max_t) == (140.0, 87.0, 171.7)
    assert o.s_m2 == 260.0
    assert len(o.ctc) == 5 and o.ctc[0] == 304000.0
    assert [c.phase for c in o.config] == ["CR", "IC", "TO", "AP", "LD"]
    assert o.aero["CR"].name.lower() == "clean" and o.aero["LD"].vstall_kt > 0
    a = ac.apf
    assert [s.mass_class for s in a.speeds] == ["LO", "AV", "HI"]
    assert a.nominal.mass_class == "AV" and a.nominal.v_cl2_kt == 300.0
    g = db.globals
    assert g.c_tcr == 0.95 and g.c_des_exp == 1.6 and len(g.v_dcl_kt) == 8
    assert ac.globals.c_vmin == g.c_vmin


def test_values_are_read_only(ac):
    with pytest.raises(AttributeError):
        ac.opf.m_ref_t = 1.0
    with pytest.raises(AttributeError):
        ac.globals.c_tcr = 1.0


def test_values_outlive_their_aircraft(db):
    opf = db.load("A306").opf  # the Aircraft itself is gone: opf keeps it alive
    assert opf.m_ref_t == 140.0


def test_unknown_code_is_a_load_error_with_suggestions(db):
    with pytest.raises(badatp.LoadError) as e:
        db.load("A3O6")
    assert "unknown aircraft code 'A3O6'" in str(e.value)
    assert e.value.suggestions[0] == "A306"
    assert e.value.field == "aircraft code"
    assert e.value.line is None and e.value.columns is None


def test_malformed_opf_names_file_line_columns(tmp_path):
    for f in ("A306__.APF", "BADA.GPF", "SYNONYM.NEW"):
        (tmp_path / f).write_bytes((badatp.DATA_DIR / f).read_bytes())
    lines = (badatp.DATA_DIR / "A306__.OPF").read_text().splitlines(keepends=True)
    i = next(k for k, s in enumerate(lines) if s.startswith("CD") and "e+0" in s.lower())
    lines[i] = lines[i][:7] + "xxxxxxxxxx" + lines[i][17:]
    (tmp_path / "A306__.OPF").write_text("".join(lines))
    with pytest.raises(badatp.LoadError) as e:
        badatp.Database(tmp_path).load("A306")
    err = e.value
    assert err.file.endswith("A306__.OPF") and err.line == i + 1
    begin, end = err.columns
    assert 1 <= begin <= 8 <= end and err.field
    assert f":{i + 1}:" in str(err)


def test_missing_directory():
    with pytest.raises(badatp.LoadError, match="no-such-dir"):
        badatp.Database("/no-such-dir")
