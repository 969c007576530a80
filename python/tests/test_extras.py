"""A module or a console script whose extra is not installed says which module is missing and which
extra installs it (no traceback of an ImportError deep inside)."""

import subprocess
import sys

BLOCK = "import sys\nfor m in {mods!r}: sys.modules[m] = None\n"


def run(code, mods):
    return subprocess.run([sys.executable, "-c", BLOCK.format(mods=mods) + code], capture_output=True, text=True)


# Fails when: badatp-ensemble imports tqdm before checking its extra (the traceback of today's).
def test_badatp_ensemble_without_its_extra():
    r = run("from badatp.ensemble._cli import main\nsys.exit(main(['day.csv', '--out', 'x', '--workers', '0']))",
            ["tqdm"])
    assert r.returncode == 2, r.stderr
    assert "badatp-ensemble: error: badatp-ensemble needs tqdm, of badatp's extra [ensemble]: " \
           "pip install 'badatp[ensemble]'" in r.stderr
    assert "Traceback" not in r.stderr


def test_modules_without_pandas():
    for mod, extra in (("badatp.track", "pandas"), ("badatp.traffic", "traffic"), ("badatp.ensemble", "ensemble")):
        r = run(f"import {mod}", ["pandas"])
        assert r.returncode == 1
        assert f"MissingExtra: {mod} needs pandas, of badatp's extra [{extra}]: pip install 'badatp[{extra}]'" in r.stderr
