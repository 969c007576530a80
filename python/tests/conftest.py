"""Fixtures of the badatp package tests: the A306 of the package, the C++ reference records
(badatp-py-reference, path in BADATP_PY_REFERENCE, set by ctest) and the tools' paths."""

import os
import shutil
import subprocess
from collections import defaultdict

import pytest

import badatp


@pytest.fixture(scope="session")
def db():
    return badatp.Database()


@pytest.fixture(scope="session")
def ac(db):
    return db.load("A306")


def tool(var):
    """The path of a C++ executable of the build (ctest sets the variable), else skip."""
    path = os.environ.get(var)
    if not path or not shutil.which(path):
        pytest.skip(f"{var} not set (run through ctest)")
    return path


def data_dir():
    return os.environ.get("BADATP_DATA_DIR") or str(badatp.DATA_DIR)


_records_cache = {}


def reference(kind, *args):
    """Records of badatp-py-reference: {tag: [[token, ...], ...]} (numbers as float)."""
    key = (kind,) + args
    if key not in _records_cache:
        exe = tool("BADATP_PY_REFERENCE")
        out = subprocess.run([exe, data_dir(), kind, *args], check=True, capture_output=True, text=True).stdout
        recs = defaultdict(list)
        for line in out.splitlines():
            tag, *rest = line.split()
            recs[tag].append(rest)
        _records_cache[key] = recs
    return _records_cache[key]
