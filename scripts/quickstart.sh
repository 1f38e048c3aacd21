#!/usr/bin/env bash
# First command of the README: install what is missing, build, run the default case as a study
# (four resolutions, then three seeded reruns at the finest for the spread from round-off),
# render it, write its reports and print where the finest run's report is.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/build.sh"
scene="$root/cases/paper/ramp_3g.toml"
out="$root/out/default"
"$root/build/sphwall" study "$scene" --refine 0.4,0.2,0.1,0.05 --ensemble 3 --jobs 2 -o "$out"
"$root/build/sphwall" report "$out"
echo "default case finished; open its report: $out/runs/baseline/dx_0.05/report.html"
