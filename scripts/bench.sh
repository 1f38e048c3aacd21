#!/usr/bin/env bash
# Builds (Release, benchmarks on) and runs the solver benchmark: the column collapse at 5k, 20k,
# 80k and 320k soil particles on 1 and 2 threads, each repeated 3 times (best kept), plus the
# neighbour search alone and the time per effect. Writes build/bench/results.json and prints a
# markdown table. A few minutes on 2 cores. Extra arguments go to solver_bench, e.g.
#   ./scripts/bench.sh --particles 5000,20000 --threads 2 --repeats 5
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/setup.sh"
if [ ! -f "$root/build/build.ninja" ]; then
  cmake -S "$root" -B "$root/build" -G Ninja -DCMAKE_BUILD_TYPE=Release
fi
cmake "$root/build" -DSPHWALL_BUILD_BENCHMARKS=ON > /dev/null
cmake --build "$root/build" --target solver_bench --parallel "$(nproc)"
exec "$root/build/bench/solver_bench" --out "$root/build/bench/results.json" "$@"
