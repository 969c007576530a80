"""The type stubs (python/badatp/*.pyi) name what the module has."""

import ast
import importlib.resources

import badatp
import badatp._badatp as core


def names(tree, kind):
    return {n.name for n in tree.body if isinstance(n, kind)}


def test_stubs_match_the_module():
    text = importlib.resources.files("badatp").joinpath("_badatp.pyi").read_text()
    tree = ast.parse(text)
    public = {n for n in dir(core) if not n.startswith("_")}
    stub_names = names(tree, ast.ClassDef) | names(tree, ast.FunctionDef)
    stub_names |= {t.id for n in tree.body if isinstance(n, (ast.Assign, ast.AnnAssign))
                   for t in ([n.target] if isinstance(n, ast.AnnAssign) else n.targets) if isinstance(t, ast.Name)}
    assert public - stub_names == set(), "in the module, not in the stub"
    assert {n for n in stub_names if not n.startswith("_")} - public == set(), "in the stub, not in the module"
    for cls in tree.body:
        if isinstance(cls, ast.ClassDef) and not issubclass(getattr(core, cls.name), BaseException):
            members = {n.name for n in cls.body if isinstance(n, ast.FunctionDef)} | {
                n.target.id for n in cls.body if isinstance(n, ast.AnnAssign)}
            real = {n for n in dir(getattr(core, cls.name)) if not n.startswith("_")}
            assert real - members == set(), cls.name
            assert {m for m in members if not m.startswith("_")} - real == set(), cls.name
    assert importlib.resources.files("badatp").joinpath("py.typed").is_file()


def test_docstrings_with_units():
    for f in (badatp.atmosphere, badatp.cas_to_tas, badatp.Aircraft.point_performance, badatp.Aircraft.predict,
              badatp.Fleet.add, badatp.Aircraft.ptf):
        assert f.__doc__ and "[" in f.__doc__, f
    assert badatp.Air.T_K.__doc__ == "temperature [K]"
    assert "[kg/s]" in badatp.PointPerformance.fuel_kgps.__doc__
    assert "[t]" in badatp.OPF.m_ref_t.__doc__
