#!/usr/bin/env bash
# Create (idempotently) a Python venv with pyBADA 0.1.14 from PyPI, for the peer benchmark
# tools/bench_pybada.py. Prints the venv's python path as the last line on stdout; every other
# message goes to stderr, so this works:
#
#   PY=$(tools/setup-pybada-venv.sh)            # venv at build/pybada-venv
#   PY=$(tools/setup-pybada-venv.sh /some/dir)  # venv at /some/dir
#   "$PY" tools/bench_pybada.py > pybada.json
#
# Environment:
#   PYTHON=/path/to/python3   interpreter for the venv (default: python3 on PATH)
#   PYBADA_REINSTALL=1        reinstall the packages even when the venv already looks complete
#
# Dependency pins: pyBADA 0.1.14 itself only sets lower bounds (numpy>=2.4.3, pandas>=2.3.3,
# scipy>=1.17.1, xarray>=2024.10.0, simplekml, xlsxwriter). They are pinned below anyway:
#  - so that two benchmark runs measure the same numpy/pandas code (numpy/pandas releases change
#    scalar overheads, which is most of what the point benchmarks measure);
#  - because Debian 12's own /usr/bin/python3 is 3.11.2 while pyBADA 0.1.14 declares
#    Requires-Python >=3.11.5. On such an interpreter this script installs with
#    --ignore-requires-python (pyBADA runs fine on 3.11.2), and without pins pip would then pick
#    numpy 2.5.x, which needs Python >=3.12 and fails to build. The pins are the newest versions
#    that pip resolved for Python 3.11 when this script was written.
set -euo pipefail

log() { echo "setup-pybada-venv: $*" >&2; }

repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
venv="${1:-$repo_root/build/pybada-venv}"
case "$venv" in /*) ;; *) venv="$PWD/$venv" ;; esac
python="${PYTHON:-python3}"
pybada_version="0.1.14"

constraints=(
  "numpy==2.4.6"
  "pandas==3.1.2"
  "scipy==1.17.1"
  "xarray==2026.9.0"
  "simplekml==1.3.6"
  "xlsxwriter==3.3.5"
  "python-dateutil==4.0.0"
  "packaging==26.4"
  "tzdata==2026.6"
)

vpy="$venv/bin/python"

# Already complete? (right pyBADA version importable from the venv's python)
if [ -z "${PYBADA_REINSTALL:-}" ] && [ -x "$vpy" ] &&
  "$vpy" -c "import sys, importlib.metadata as m, pyBADA.bada3, pyBADA.TCL
sys.exit(0 if m.version('pybada') == '$pybada_version' else 1)" >/dev/null 2>&1; then
  log "venv already has pybada==$pybada_version: $venv"
  echo "$vpy"
  exit 0
fi

command -v "$python" >/dev/null 2>&1 || { log "no interpreter '$python' (set PYTHON=...)"; exit 1; }
pyver="$("$python" -c 'import sys; print("%d.%d.%d" % sys.version_info[:3])')"
log "using $(command -v "$python") (Python $pyver)"

pip_extra=()
if ! "$python" -c 'import sys; sys.exit(0 if sys.version_info >= (3, 11) else 1)'; then
  log "pyBADA $pybada_version needs Python >= 3.11 (StrEnum, numpy 2.4); got $pyver"
  exit 1
fi
if ! "$python" -c 'import sys; sys.exit(0 if sys.version_info >= (3, 11, 5) else 1)'; then
  log "Python $pyver is below pyBADA's declared floor 3.11.5: installing with --ignore-requires-python"
  pip_extra+=(--ignore-requires-python)
fi

# A broken or half-made venv (no working python) is recreated; a working one is reused.
if [ -e "$venv" ] && ! { [ -x "$vpy" ] && "$vpy" -c 'import sys' >/dev/null 2>&1; }; then
  if [ -f "$venv/pyvenv.cfg" ]; then
    log "removing broken venv $venv"
    rm -rf "$venv"
  else
    log "$venv exists and is not a venv; refusing to touch it"
    exit 1
  fi
fi

if [ ! -x "$vpy" ]; then
  mkdir -p "$(dirname "$venv")"
  if ! "$python" -m venv "$venv" >&2; then
    # Debian's system python splits venv/ensurepip into python3-venv.
    rm -rf "$venv"
    if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null 2>&1; then
      log "'$python -m venv' failed: installing python3-venv with apt-get"
      apt-get update >&2
      DEBIAN_FRONTEND=noninteractive apt-get install -y python3-venv >&2
      "$python" -m venv "$venv" >&2
    else
      log "'$python -m venv' failed; install python3-venv (apt-get install -y python3-venv) and retry"
      exit 1
    fi
  fi
fi

cfile="$venv/pybada-constraints.txt"
printf '%s\n' "${constraints[@]}" >"$cfile"

log "installing pybada==$pybada_version into $venv"
"$vpy" -m pip install --disable-pip-version-check --no-input "${pip_extra[@]}" \
  -c "$cfile" "pybada==$pybada_version" >&2

"$vpy" -c "import importlib.metadata as m, pyBADA.bada3, pyBADA.TCL
print('setup-pybada-venv: ok: pybada', m.version('pybada'), 'numpy', m.version('numpy'), 'pandas', m.version('pandas'))" >&2
echo "$vpy"
