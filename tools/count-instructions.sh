#!/bin/sh
# Machine instructions per unit of badatp-bench's work (a flight, or an aircraft-step of the fleet),
# counted by valgrind's callgrind in badatp-instructions (tools/instruction_counts.cpp): a measure
# that does not drift on a shared machine, for deciding between two versions of a change.
#   tools/count-instructions.sh [--exe build/release/tools/badatp-instructions]
#                               [--bada-dir build/dev/demo-data/BADA3] [--repeat 2] [--fleet 10000] [--dt 1] [ROW...]
# ROW: mission one-pass route-built route-flown no-route fleet (default: these six), mission-ends,
# fleet-fast, weather-uniform weather-flat weather-field. Needs valgrind (Debian: valgrind). Prints one line per row:
# instructions per unit, units, and the hash of the numbers the work produced (two versions with
# the same hash gave the same bits). --dt: the time step of the rows mission, one-pass and mission-ends [s].
set -eu
exe=build/release/tools/badatp-instructions
dir=build/dev/demo-data/BADA3
repeat=2
fleet=10000
dt=1
while [ $# -gt 0 ]; do
  case "$1" in
    --exe) exe=$2; shift 2 ;;
    --bada-dir) dir=$2; shift 2 ;;
    --repeat) repeat=$2; shift 2 ;;
    --fleet) fleet=$2; shift 2 ;;
    --dt) dt=$2; shift 2 ;;
    -h|--help) sed -n '2,11p' "$0"; exit 0 ;;
    -*) echo "count-instructions.sh: unknown option $1" >&2; exit 2 ;;
    *) break ;;
  esac
done
[ $# -gt 0 ] || set -- mission one-pass route-built route-flown no-route fleet
command -v valgrind >/dev/null || { echo "count-instructions.sh: valgrind not found (Debian: apt-get install valgrind)" >&2; exit 2; }
[ -x "$exe" ] || { echo "count-instructions.sh: $exe: not built (cmake --build --preset release --target badatp-instructions)" >&2; exit 2; }
printf '%-12s %16s %12s  %s\n' row instructions/unit units hash
for row in "$@"; do
  log=$(mktemp)
  out=$(valgrind --tool=callgrind --callgrind-out-file=/dev/null --collect-atstart=no --toggle-collect=badatp_counted \
        "$exe" --bada-dir "$dir" --row "$row" --repeat "$repeat" --fleet "$fleet" --dt "$dt" 2>"$log") || { cat "$log" >&2; rm -f "$log"; exit 1; }
  collected=$(sed -n 's/.*Collected : \([0-9]*\).*/\1/p' "$log")
  rm -f "$log"
  units=$(echo "$out" | sed -n 's/.*units=\([0-9]*\).*/\1/p')
  hash=$(echo "$out" | sed -n 's/.*hash=\([0-9a-f]*\).*/\1/p')
  [ -n "$collected" ] && [ -n "$units" ] && [ "$units" -gt 0 ] || { echo "count-instructions.sh: $row: no count ($out)" >&2; exit 1; }
  printf '%-12s %16.0f %12s  %s\n' "$row" "$(awk -v c="$collected" -v u="$units" 'BEGIN { print c / u }')" "$units" "$hash"
done
