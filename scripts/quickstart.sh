#!/usr/bin/env bash
# First command of the README: install what is missing, build, run the default case, render it,
# write its report and print where the report is.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/build.sh"
scene="$root/cases/paper/ramp_3g.toml"
out="$root/out/default"
"$root/build/sphwall" run "$scene" -o "$out" --overwrite --report
echo "default case finished; open its report: $out/report.html"
