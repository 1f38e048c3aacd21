#!/bin/bash
# The column collapse (cases/validation/column_collapse.toml, 5,000 soil particles) to
# t = END s, on a quiet machine and with a competing CPU-bound process pinned to core 0, for
# --threads 1, 2 and auto, interleaved, REPS times each: the step loop's seconds
# (summary.json loop_seconds) per run, one line each. docs/performance.md, "Threads on a busy machine", quotes its figures.
#   bench/busy_machine.sh BUILD/sphwall [END=0.03] [REPS=2]
set -euo pipefail
SPHWALL=$1
END=${2:-0.03}
REPS=${3:-2}
SCENE="$(dirname "$0")/../cases/validation/column_collapse.toml"
OUT=$(mktemp -d)
trap 'rm -rf "$OUT"; [ -n "${BUSY:-}" ] && kill "$BUSY" 2>/dev/null || true' EXIT
loop_seconds() {
  python3 -c "import json,sys; s=json.load(open(sys.argv[1])); print(s['loop_seconds'], s['threads'])" "$1/summary.json"
}
for rep in $(seq "$REPS"); do
  for condition in quiet busy; do
    BUSY=
    if [ "$condition" = busy ]; then
      taskset -c 0 sh -c 'while :; do :; done' &
      BUSY=$!
      sleep 0.5
    fi
    for threads in 1 2 auto; do
      "$SPHWALL" run "$SCENE" -o "$OUT/run" --overwrite --quiet --threads "$threads" \
        --set time.end="$END" --set time.output_interval="$END" --set output.vtu=false
      read -r seconds used < <(loop_seconds "$OUT/run")
      echo "rep $rep  $condition  --threads $threads  ($used used)  loop ${seconds} s"
    done
    if [ -n "$BUSY" ]; then kill "$BUSY"; wait "$BUSY" 2>/dev/null || true; BUSY=; fi
  done
done
