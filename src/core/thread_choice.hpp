// How many threads a run uses (`--threads auto|N`). OpenMP's barriers spin for a thread that
// the operating system has not scheduled, so a run with more threads than idle cores is several
// times slower than one that fits (docs/performance.md, "Threads on a busy machine"); `auto` therefore takes the cores that are
// idle when the run starts, measured from /proc/stat over a short interval, and at least one.
// The results do not depend on the choice: the sums are bit-identical for any thread count.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace sphwall {

// The aggregate "cpu" line of /proc/stat: jiffies idle (idle + iowait) and in all.
struct CpuTimes {
  double idle = 0.0;
  double total = 0.0;
};
std::optional<CpuTimes> parse_cpu_times(std::string_view proc_stat);

// The number of cores idle between two samples: cores × Δidle / Δtotal.
double idle_cores_between(const CpuTimes& before, const CpuTimes& after, int cores);

struct ThreadChoice {
  int threads = 1;
  bool automatic = true;
  int cores = 1;              // usable by this process (its CPU affinity)
  double idle_cores = -1.0;   // measured at the start; < 0 when not measured
  std::string reason;         // one line for the progress line and summary.json
};

// `requested` > 0: that many threads (as asked). 0: auto — round(idle cores), from 1 to `cores`;
// all of them when the idle cores could not be measured.
ThreadChoice choose_threads(int requested, int cores, double idle_cores);

// The cores this process may run on (sched_getaffinity), at least 1.
int usable_cores();

// Samples /proc/stat `interval_ms` apart: the idle cores now, or none without /proc/stat.
std::optional<double> measure_idle_cores(int cores, int interval_ms = 50);

// Runs side by side (a sweep's variants, a search's trials) on `cores`: never more threads in
// all than cores, as jobs × threads. `threads` 0 (auto): the cores shared out over the jobs.
// Asked for more, the threads per run are lowered first, then the runs at once; `note` says so
// (empty when nothing was lowered).
struct CoreShare {
  int jobs = 1;     // runs at once
  int threads = 1;  // per run
  std::string note;
};
CoreShare share_cores(int jobs, int threads, int cores);

// `--threads`: "auto" → 0, a whole number 1 … 1024 → itself; none for anything else.
std::optional<int> parse_thread_request(std::string_view text);

}  // namespace sphwall
