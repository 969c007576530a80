#!/usr/bin/env bash
# Install badatp's build and test dependencies from Debian 12 packages. Idempotent: apt is not
# touched when every package is already installed. Runs as root (CI) or via sudo.
#
#   tools/install-deps.sh            install what is missing
#   tools/install-deps.sh --check    only report; exit 1 when something is missing
#   tools/install-deps.sh --fuzz     also the optional fuzz group (clang, libFuzzer runtime) used
#                                    only by tests/fuzz/run-fuzzers.sh; combine: --fuzz --check
set -euo pipefail

PACKAGES=(cmake ninja-build g++ libeigen3-dev catch2 libfmt-dev libcli11-dev nlohmann-json3-dev libgeographiclib-dev libeccodes-dev python3 python3-pip python3-venv python3-dev
          doxygen valgrind)
# Optional group for the fuzz stage (Debian 12: clang 14; libFuzzer and the sanitizer runtimes).
FUZZ_PACKAGES=(clang libclang-rt-14-dev)

check_only=0
for arg in "$@"; do
  case "$arg" in
    --check) check_only=1 ;;
    --fuzz) PACKAGES+=("${FUZZ_PACKAGES[@]}") ;;
    -h|--help) sed -n '2,8p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "install-deps.sh: unknown argument '$arg'" >&2; exit 2 ;;
  esac
done

log() { echo "install-deps: $*"; }

if ! command -v dpkg-query >/dev/null 2>&1; then
  log "dpkg-query not found: not a Debian system; checking the tools only"
  rc=0
  for tool in cmake ninja g++ python3; do
    if command -v "$tool" >/dev/null 2>&1; then log "found $tool: $(command -v "$tool")"; else log "MISSING $tool"; rc=1; fi
  done
  exit "$rc"
fi

missing=()
for pkg in "${PACKAGES[@]}"; do
  if dpkg-query -W -f='${db:Status-Status}' "$pkg" 2>/dev/null | grep -qx installed; then
    log "ok       $pkg $(dpkg-query -W -f='${Version}' "$pkg" 2>/dev/null)"
  else
    log "missing  $pkg"
    missing+=("$pkg")
  fi
done

if [ "${#missing[@]}" -eq 0 ]; then
  log "all ${#PACKAGES[@]} packages present; nothing to do"
  exit 0
fi
if [ "$check_only" -eq 1 ]; then
  log "${#missing[@]} package(s) missing: ${missing[*]}"
  exit 1
fi

SUDO=()
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null 2>&1; then
    SUDO=(sudo)
  else
    log "error: not root and no sudo; install as root: apt-get install ${missing[*]}" >&2
    exit 1
  fi
fi

export DEBIAN_FRONTEND=noninteractive
log "running: ${SUDO[*]:+${SUDO[*]} }apt-get update"
"${SUDO[@]}" apt-get update -q
log "running: ${SUDO[*]:+${SUDO[*]} }apt-get install -y --no-install-recommends ${missing[*]}"
"${SUDO[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
log "installed: ${missing[*]}"
