#!/bin/bash
# The user's cases, two builds interleaved (old, new, old, new, ...), REPS rounds: the column
# collapse, the slope-failure case, the wall earth-pressure case and a strength-reduction trial
# of the vertical cut, each with `sphwall run` to a shortened end time (below; ALL=1: to the
# scene's own end), on THREADS threads (default 1: a shared machine). One markdown row per run:
# the process's wall seconds (time to solution, setup and output included), the step loop's
# seconds and particle-steps/s (summary.json), the share of the step loop of the stress
# divergence, viscosity and artificial stress together (the forces pass and, in builds before the
# term joined it, the artificial stress's own pass: effects[].seconds / loop_seconds), peak RSS, and a result to compare the builds by
# (health.final_max_displacement_m). README "Performance" quotes its figures. ONLY=WORD runs the
# cases whose scene path contains WORD; END=S runs every case to S seconds.
#   bench/user_cases.sh OLD/sphwall NEW/sphwall [REPS=2] [THREADS=1]
set -euo pipefail
OLD=$1
NEW=$2
REPS=${3:-2}
THREADS=${4:-1}
CASES="$(cd "$(dirname "$0")/../cases" && pwd)"
OUT=$(mktemp -d)
trap 'rm -rf "$OUT"' EXIT
# scene : simulated end time of the benchmark run (s)
RUNS=(
  "validation/column_collapse.toml:0.05"
  "slope_failure/ramp_3g.toml:1.0"
  "verification/wall_earth_pressure.toml:0.8"
  "fos/vertical_cut.toml:3.5"
)
echo "load average at the start: $(cut -d' ' -f1-3 /proc/loadavg); $(nproc) cores; threads $THREADS"
echo
echo "| case | t_end s | build | round | wall s | loop s | particle-steps/s | forces pass and artificial stress % | peak RSS MB | final max displacement m |"
echo "|---|---:|---|---:|---:|---:|---:|---:|---:|---:|"
for rep in $(seq "$REPS"); do
  for run in "${RUNS[@]}"; do
    scene=${run%%:*}
    end=${END:-${run##*:}}
    [[ "$scene" == *"${ONLY:-}"* ]] || continue
    for build in old new; do
      exe=$OLD
      [ "$build" = new ] && exe=$NEW
      set_end=(--set time.end="$end")
      [ "${ALL:-0}" = 1 ] && set_end=()
      /usr/bin/time -f "%e %M" -o "$OUT/time" "$exe" run "$CASES/$scene" -o "$OUT/run" \
        --overwrite --quiet --threads "$THREADS" "${set_end[@]}"
      read -r wall rss_kb <"$OUT/time"
      python3 - "$OUT/run/summary.json" "$scene" "$build" "$rep" "$wall" "$rss_kb" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
scene, build, rep, wall, rss = sys.argv[2:7]
loop = s["loop_seconds"]
share = sum(e["seconds"] for e in s["effects"]
            if e["name"] == "artificial_stress" or e["name"].startswith("stress_divergence")) / loop
print(f"| {scene} | {s['simulated_time']:g} | {build} | {rep} | {float(wall):.2f} | {loop:.2f} | "
      f"{s['particle_steps_per_second'] / 1e6:.2f} M | {100 * share:.1f} | "
      f"{int(rss) / 1024:.0f} | {s['health']['final_max_displacement_m']:.6g} |")
PY
    done
  done
done
