#!/bin/bash
# The time-step study (docs/performance.md, "The time step"): one scene run to its end at each
# Courant number, one run at a time on THREADS threads (default 1), with `--set time.cfl=C`.
# One markdown row per run: C, exit code, steps, the process's wall seconds, the load average
# at its start, and the scene's validation figures from summary.json (column collapse: thick
# front, farthest particle, surface heights at x = 0.1/0.2/0.3 m, static wedge; earth pressure:
# active and at-rest thrust over Rankine's and Jaky's). Exit 3 (a health check stopped the run)
# is a row too: the step is beyond the stable limit. Courant numbers above the parameter table's
# ceiling (0.5) need a build with that range widened.
#   bench/cfl_study.sh BUILD/sphwall SCENE [C...]   (default C: 0.1 0.2 0.3 0.4 0.5)
set -uo pipefail
BIN=$1
SCENE=$2
shift 2
CFLS=${*:-0.1 0.2 0.3 0.4 0.5}
THREADS=${THREADS:-1}
OUT=$(mktemp -d)
trap 'rm -rf "$OUT"' EXIT
for c in $CFLS; do
  load=$(cut -d' ' -f1 /proc/loadavg)
  start=$(date +%s.%N)
  "$BIN" run "$SCENE" -o "$OUT/cfl_$c" --threads "$THREADS" --quiet --set time.cfl="$c" \
    >"$OUT/cfl_$c.log" 2>&1
  rc=$?
  wall=$(echo "$(date +%s.%N) - $start" | bc)
  python3 - "$OUT/cfl_$c/summary.json" "$c" "$rc" "$wall" "$load" <<'PY'
import json, sys
path, c, rc, wall, load = sys.argv[1:]
try:
    s = json.load(open(path))
except OSError:  # rejected before the run (exit 2: C above the table's ceiling)
    print(f"| {c} | {rc} | — | {float(wall):.1f} | {load} | no summary.json |")
    sys.exit(0)
v = s.get("validation", {})
row = [c, rc, str(s["steps"]), "%.1f" % float(wall), load]
if v.get("kind") == "column_collapse":
    h = "/".join("%.1f" % (x["height_m"] * 1e3) for x in v["surface_heights"])
    row += ["%.0f mm" % (v["runout_thick_m"] * 1e3), "%.4f m" % v["runout_farthest_m"], h,
            "%.1f°" % v["failure_angle_deg"]]
elif v.get("kind") == "earth_pressure":
    row += ["%.4f" % v["active_ratio"], "%.4f" % v["at_rest_ratio"]]
print("| " + " | ".join(row) + " |")
PY
done
