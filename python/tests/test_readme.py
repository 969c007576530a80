"""README's Python example (between the python-example markers) runs as printed."""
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
