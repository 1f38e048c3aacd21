#!/bin/bash
# The user's cases, two builds interleaved (old, new, old, new, ...), REPS rounds: the column
# collapse, the slope-failure case, the wall earth-pressure case, a strength-reduction trial of
# the vertical cut and the default paper case at dx 0.1 and 0.05 m, each with `sphwall run` to a
# shortened end time (below; ALL=1: to the scene's own end), on THREADS threads (default 1: a
# shared machine). One markdown row per run: the process's wall seconds (time to solution,
# setup and output included), the step loop's seconds, steps and particle-steps/s
# (summary.json), the share of the step loop of the stress divergence, viscosity and artificial
# stress together (the forces pass and, in builds before the term joined it, the artificial
# stress's own pass: effects[].seconds / loop_seconds), peak RSS, and a result to compare the
# builds by (the wall's final displacement where there is a wall, else
# health.final_max_displacement_m). docs/performance.md quotes its figures. ONLY=WORD runs the
# rows whose label contains WORD; END=S runs every case to S seconds. OLD_CASES=DIR runs the old
# build on the scenes of its own tree (e.g. its own time.cfl), so that each build runs its cases
# as it ships them; by default both run this tree's.
#   bench/user_cases.sh OLD/sphwall NEW/sphwall [REPS=2] [THREADS=1]
set -euo pipefail
OLD=$1
NEW=$2
REPS=${3:-2}
THREADS=${4:-1}
CASES="$(cd "$(dirname "$0")/../cases" && pwd)"
OLD_CASES=${OLD_CASES:-$CASES}
OUT=$(mktemp -d)
trap 'rm -rf "$OUT"' EXIT
# scene : simulated end time of the benchmark run (s) [: one more key=value for both builds]
RUNS=(
  "validation/column_collapse.toml:0.05"
  "slope_failure/ramp_3g.toml:1.0"
  "verification/wall_earth_pressure.toml:0.8"
  "fos/vertical_cut.toml:3.5"
  "paper/ramp_3g.toml:6.0:sph.dx=0.1"
  "paper/ramp_3g.toml:6.0:sph.dx=0.05"
)
echo "load average at the start: $(cut -d' ' -f1-3 /proc/loadavg); $(nproc) cores; threads $THREADS"
echo
echo "| case | t_end s | build | round | wall s | loop s | steps | particle-steps/s | forces pass and artificial stress % | peak RSS MB | final displacement m |"
echo "|---|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|"
for rep in $(seq "$REPS"); do
  for run in "${RUNS[@]}"; do
    IFS=: read -r scene end extra <<<"$run"
    end=${END:-$end}
    label=$scene${extra:+ $extra}
    [[ "$label" == *"${ONLY:-}"* ]] || continue
    for build in old new; do
      exe=$OLD
      cases=$OLD_CASES
      [ "$build" = new ] && exe=$NEW && cases=$CASES
      sets=(--set time.end="$end")
      [ "${ALL:-0}" = 1 ] && sets=()
      [ -n "$extra" ] && sets+=(--set "$extra")
      /usr/bin/time -f "%e %M" -o "$OUT/time" "$exe" run "$cases/$scene" -o "$OUT/run" \
        --overwrite --quiet --threads "$THREADS" "${sets[@]}"
      read -r wall rss_kb <"$OUT/time"
      python3 - "$OUT/run/summary.json" "$label" "$build" "$rep" "$wall" "$rss_kb" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
scene, build, rep, wall, rss = sys.argv[2:7]
loop = s["loop_seconds"]
share = sum(e["seconds"] for e in s["effects"]
            if e["name"] == "artificial_stress" or e["name"].startswith("stress_divergence")) / loop
wall_moved = (s.get("wall") or {}).get("final_displacement_x_m")
result = wall_moved if wall_moved is not None else s["health"]["final_max_displacement_m"]
print(f"| {scene} | {s['simulated_time']:g} | {build} | {rep} | {float(wall):.2f} | {loop:.2f} | "
      f"{s['steps']} | {s['particle_steps_per_second'] / 1e6:.2f} M | {100 * share:.1f} | "
      f"{int(rss) / 1024:.0f} | {result:.6g} |")
PY
    done
  done
done
