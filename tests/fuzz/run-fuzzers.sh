#!/usr/bin/env bash
# Build the libFuzzer harnesses of tests/fuzz (clang, -fsanitize=fuzzer,address,undefined,
# -fno-sanitize-recover=all; BADATP_FUZZ=ON in a build directory of their own) and run each one.
#
#   tests/fuzz/run-fuzzers.sh [HARNESS...]      default: all ten harnesses
#
# Environment:
#   FUZZ_SECONDS    seconds per harness (default 30)
#   FUZZ_BUILD_DIR  build directory (default <repo>/build-fuzz); the growing corpora live in
#                   <build>/corpus/<harness>/ and survive between runs (not committed)
#   FUZZ_JOBS       build jobs (default 2)
#   FUZZ_CXX        the clang++ to use (default clang++, else clang++-14)
#   BADATP_DEMO_DIR EUROCONTROL's demo dataset; its files are copied in as extra seeds at run time
#                   (default <repo>/build/demo-data/BADA3 or build/dev/demo-data/BADA3 when present)
#   FUZZ_EXTRA      extra libFuzzer flags, e.g. "-jobs=2 -workers=2"
#
# Prints per harness: executions, corpus size (inputs kept), crashes. Exit status 1 when a harness
# found a crash, leak, timeout or out-of-memory input (kept in <build>/artifacts/<harness>/; once
# fixed, copy it to tests/fuzz/regressions/<harness>/ so that ctest replays it in every build).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
build=${FUZZ_BUILD_DIR:-$root/build-fuzz}
secs=${FUZZ_SECONDS:-30}
jobs=${FUZZ_JOBS:-2}
all=(opf apf gpf synonym_new synonym_lst synonym_all ptf ptd database flight_plan)
if [ "$#" -gt 0 ]; then harnesses=("$@"); else harnesses=("${all[@]}"); fi

cxx=${FUZZ_CXX:-}
if [ -z "$cxx" ]; then
  for c in clang++ clang++-14; do if command -v "$c" >/dev/null 2>&1; then cxx=$c; break; fi; done
fi
if [ -z "$cxx" ]; then
  echo "run-fuzzers: clang++ not found; install it with: tools/install-deps.sh --fuzz" >&2
  exit 2
fi

demo=${BADATP_DEMO_DIR:-}
if [ -z "$demo" ]; then
  for d in "$root/build/demo-data/BADA3" "$root/build/dev/demo-data/BADA3"; do
    if [ -f "$d/BADA.GPF" ]; then demo=$d; break; fi
  done
fi

echo "run-fuzzers: building with $cxx in $build"
mkdir -p "$build"
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DBADATP_FUZZ=ON -DBADATP_BUILD_TESTS=OFF -DBADATP_BUILD_TOOLS=OFF -DBADATP_INSTALL=OFF >"$build/configure.log" 2>&1 ||
  { cat "$build/configure.log" >&2; exit 2; }
targets=()
for h in "${harnesses[@]}"; do targets+=("fuzz_$h"); done
cmake --build "$build" -j "$jobs" --target "${targets[@]}"

# pack DIR FILE... : the files in the database harness's "@@@ NAME" format, on stdout.
pack() {
  local d=$1; shift
  local f
  for f in "$@"; do
    [ -f "$d/$f" ] || continue
    printf '@@@ %s\n' "$f"
    cat "$d/$f"
    [ -z "$(tail -c 1 "$d/$f")" ] || printf '\n'
  done
}

# seeds HARNESS DIR : copy the committed seeds and (if present) the demo files into DIR.
seeds() {
  local h=$1 out=$2
  mkdir -p "$out"
  local data=$root/data
  case $h in
    opf) cp "$data"/*.OPF "$out"/ ;;
    apf) cp "$data"/*.APF "$out"/ ;;
    gpf) cp "$data"/BADA.GPF "$out"/ ;;
    synonym_new) cp "$data"/SYNONYM.NEW "$out"/ ;;
    synonym_lst|synonym_all|ptf|ptd) cp "$here/seeds/$h"/* "$out"/ ;;
    database) pack "$data" BADA.GPF SYNONYM.NEW A306__.OPF A306__.APF >"$out/data_a306" ;;
    flight_plan) cp "$data"/flight_plans/*.json "$out"/ ;;
  esac
  [ -n "$demo" ] || return 0
  case $h in
    opf) for f in "$demo"/*.OPF; do cp "$f" "$out/demo_$(basename "$f")"; done ;;
    apf) for f in "$demo"/*.APF; do cp "$f" "$out/demo_$(basename "$f")"; done ;;
    gpf) cp "$demo"/BADA.GPF "$out"/demo_BADA.GPF ;;
    synonym_new) cp "$demo"/SYNONYM.NEW "$out"/demo_SYNONYM.NEW ;;
    ptf) for f in "$demo"/*.PTF; do cp "$f" "$out/demo_$(basename "$f")"; done ;;
    ptd) for f in "$demo"/*.PTD; do cp "$f" "$out/demo_$(basename "$f")"; done ;;
    database)
      local opf stem
      for opf in "$demo"/*.OPF; do
        stem=$(basename "$opf" .OPF)
        pack "$demo" BADA.GPF SYNONYM.NEW "$stem.OPF" "$stem.APF" "$stem.PTF" "$stem.PTD" >"$out/demo_$stem"
      done ;;
  esac
}

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:symbolize=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
failed=0
summary=()
for h in "${harnesses[@]}"; do
  corpus=$build/corpus/$h
  seed=$build/seeds/$h
  art=$build/artifacts/$h
  log=$build/logs/$h.log
  rm -rf "$seed"
  mkdir -p "$corpus" "$art" "$(dirname "$log")"
  seeds "$h" "$seed"
  regress=$here/regressions/$h
  dirs=("$corpus" "$seed")
  [ -d "$regress" ] && dirs+=("$regress")
  before=$(find "$art" -type f | wc -l)
  echo "run-fuzzers: fuzz_$h for ${secs}s (seeds: $(ls "$seed" | wc -l), corpus so far: $(ls "$corpus" | wc -l))"
  # shellcheck disable=SC2086
  if "$build/tests/fuzz/fuzz_$h" -max_total_time="$secs" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
       -print_final_stats=1 -dict="$here/badatp.dict" -artifact_prefix="$art/" ${FUZZ_EXTRA:-} \
       "${dirs[@]}" >"$log" 2>&1; then rc=0; else rc=$?; fi
  execs=$(grep -a 'stat::number_of_executed_units' "$log" | tail -1 | awk '{print $2}')
  corp=$(ls "$corpus" | wc -l)
  crashes=$(( $(find "$art" -type f | wc -l) - before ))
  line=$(printf '%-12s executions %10s   corpus %6s inputs   crashes %d' "$h" "${execs:-?}" "$corp" "$crashes")
  summary+=("$line")
  echo "run-fuzzers: $line"
  if [ "$rc" -ne 0 ] || [ "$crashes" -ne 0 ]; then
    failed=1
    echo "run-fuzzers: fuzz_$h FAILED (exit $rc); log: $log; inputs: $art/" >&2
    grep -a -m 20 -E 'ERROR|contract violation|runtime error|SUMMARY|Test unit written' "$log" >&2 || true
  fi
done
echo "run-fuzzers: summary (${secs}s per harness)"
for l in "${summary[@]}"; do echo "  $l"; done
exit "$failed"
