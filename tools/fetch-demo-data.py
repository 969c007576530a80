#!/usr/bin/env python3
"""Fetch EUROCONTROL's BADA 3 demo dataset from the pybada==0.1.14 wheel on PyPI.

Usage: fetch-demo-data.py DEST_DIR

Downloads the wheel with `python3 -m pip download --no-deps pybada==0.1.14` (cached next to
DEST_DIR) and extracts pyBADA/aircraft/BADA3/DUMMY/* into DEST_DIR. Does nothing when DEST_DIR
already holds the dataset. The files are EUROCONTROL's: never commit them.
"""
import pathlib
import subprocess
import sys
import zipfile

WHEEL_SPEC = "pybada==0.1.14"
PREFIX = "pyBADA/aircraft/BADA3/DUMMY/"
EXPECTED = ["BADA.GPF", "SYNONYM.NEW"] + [
    f"{m}.{ext}" for m in ("GA____", "TP2M__", "J2H___", "J2M___", "J4H___", "BZJT__")
    for ext in ("OPF", "APF", "PTF", "PTD")
]


def main() -> int:
    if len(sys.argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    dest = pathlib.Path(sys.argv[1]).resolve()
    if all((dest / f).is_file() for f in EXPECTED):
        print(f"demo dataset present in {dest}")
        return 0
    cache = dest.parent / "pybada-wheel"
    cache.mkdir(parents=True, exist_ok=True)
    wheels = sorted(cache.glob("pybada-0.1.14-*.whl"))
    if not wheels:
        cmd = [sys.executable, "-m", "pip", "download", "--no-deps", "--quiet", WHEEL_SPEC, "-d", str(cache)]
        r = subprocess.run(cmd)
        if r.returncode != 0:
            print(f"error: '{' '.join(cmd)}' failed with status {r.returncode}", file=sys.stderr)
            return 1
        wheels = sorted(cache.glob("pybada-0.1.14-*.whl"))
    if not wheels:
        print(f"error: no pybada 0.1.14 wheel in {cache}", file=sys.stderr)
        return 1
    dest.mkdir(parents=True, exist_ok=True)
    with zipfile.ZipFile(wheels[0]) as z:
        for name in z.namelist():
            if name.startswith(PREFIX) and not name.endswith("/"):
                (dest / name[len(PREFIX):]).write_bytes(z.read(name))
    missing = [f for f in EXPECTED if not (dest / f).is_file()]
    if missing:
        print(f"error: the wheel lacks {missing}", file=sys.stderr)
        return 1
    print(f"demo dataset extracted to {dest}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
