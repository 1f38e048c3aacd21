#!/usr/bin/env bash
# First command of the README: install what is missing, build, run the default case as a study
# (four resolutions, one at a time, each on the cores idle at its start, then three seeds at
# dx 0.1 m whose lattices differ by up to 1e-3 dx for the spread over seeds: docs/validation.md,
# "Spread from round-off and from the lattice"), with the finished run at dx 0.025 m counted
# in the refinement (cases/paper/reference_runs/: 390,000 steps, too long to repeat here),
# render it, write its reports and print where the finest run's report is.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/build.sh"
scene="$root/cases/paper/ramp_3g.toml"
out="$root/out/default"
"$root/build/sphwall" study "$scene" --refine 0.4,0.2,0.1,0.05 --ensemble 3 --ensemble-dx 0.1 \
  --perturbation 1e-3 --reference-run "$root/cases/paper/reference_runs/ramp_3g_dx_0.025" \
  -o "$out"
"$root/build/sphwall" report "$out"
echo "default case finished; open its report: $out/runs/baseline/dx_0.05/report.html" \
  "(the study's: $out/report.html)"
