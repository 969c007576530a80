"""README's Python examples (between the python-example and ensemble-python-example markers) run as
printed."""
import contextlib
import io
import pathlib
import re

README = pathlib.Path(__file__).resolve().parents[2] / "README.md"


def test_readme_python_example_runs():
    text = README.read_text(encoding="utf-8")
    m = re.search(r"<!-- python-example-begin -->\s*```python\n(.*?)```\s*<!-- python-example-end -->", text, re.S)
    assert m, "README.md has no python-example block"
    namespace = {}
    exec(compile(m.group(1), "README.md (python example)", "exec"), namespace)
    # What the example computes is there and is what it says.
    assert namespace["pp"].rocd_mps.shape == (10_000,)
    assert namespace["air"].T_K.shape == (2, 2)
    assert len(namespace["text"].splitlines()) > 40
    assert (namespace["h_m"] > 0).all()


def test_readme_ensemble_example_runs():
    text = README.read_text(encoding="utf-8")
    m = re.search(r"<!-- ensemble-python-example-begin -->\s*```python\n(.*?)```\s*<!-- ensemble-python-example-end -->",
                  text, re.S)
    assert m, "README.md has no ensemble-python-example block"
    namespace = {}
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        exec(compile(m.group(1), "README.md (ensemble example)", "exec"), namespace)
    # The output README shows is the output.
    shown = re.search(r"<!-- ensemble-python-example-end -->\s*prints\s*```\n(.*?)```", text, re.S)
    assert shown and shown.group(1) == out.getvalue(), f"README shows\n{shown and shown.group(1)}\nthe example prints\n{out.getvalue()}"
    res = namespace["res"]
    assert len(res.summary) == 30 and (res.summary["error"] == "").all()
    p = res.percentiles
    assert list(p["id"]) == ["AF1", "LH2", "BA3"]
    assert (p["time_s_p5"] < p["time_s_p50"]).all() and (p["time_s_p50"] < p["time_s_p95"]).all()
