// What one parallel region of the step loop costs on its own: the fork, the static share and
// the closing barrier of `#pragma omp parallel for` over the soil particles, with work of a
// nanosecond a particle (a scaled copy), against the same loop on the calling thread. The
// step loop has about ten such regions (docs/method.md §16); their cost beside a step's
// hundreds of microseconds is what this measures. Run on 2 threads:
//   OMP_NUM_THREADS=2 ./build/bench/parallel_region_bench
#include <benchmark/benchmark.h>

#include <vector>

#include "core/parallel.hpp"

namespace {

void ParallelRegion(benchmark::State& state) {
  std::vector<double> a(static_cast<std::size_t>(state.range(0)), 1.0);
  for (auto _ : state) {
    sphwall::for_each_particle(a.size(), [&](std::size_t i) { a[i] *= 1.0000001; });
    benchmark::DoNotOptimize(a.data());
  }
}

void CallingThread(benchmark::State& state) {
  std::vector<double> a(static_cast<std::size_t>(state.range(0)), 1.0);
  for (auto _ : state) {
    for (std::size_t i = 0; i < a.size(); ++i) a[i] *= 1.0000001;
    benchmark::DoNotOptimize(a.data());
  }
}

BENCHMARK(ParallelRegion)->Arg(2000)->Arg(5000)->Arg(15000)->UseRealTime();
BENCHMARK(CallingThread)->Arg(2000)->Arg(5000)->Arg(15000)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
