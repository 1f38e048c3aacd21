// The one parallel loop of the solver: effects supply the per-particle body, this owns threads.
// Static scheduling and per-particle writes keep results independent of the thread count.
#pragma once

#include <cstddef>

namespace sphwall {

template <class Body>
void for_each_particle(std::size_t count, Body&& body) {
  const long n = static_cast<long>(count);
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) body(static_cast<std::size_t>(i));
}

// for_each_particle for work of a few nanoseconds a particle (a gravity kick, a damping force,
// a scan of the boundary rows): below kLightLoopSerialBelow particles it runs on the calling
// thread, without the fork and barrier of a parallel loop, which cost more than the work.
// Measured on the default paper case (2,319 particles): gravity 1.2 µs a call on one thread,
// 275 µs a call on 2 threads of a loaded 2-core machine (docs/performance.md, "The user's cases"). Each
// particle's result is the same either way.
inline constexpr std::size_t kLightLoopSerialBelow = 10000;

template <class Body>
void for_each_particle_light(std::size_t count, Body&& body) {
  const long n = static_cast<long>(count);
#pragma omp parallel for schedule(static) if (count >= kLightLoopSerialBelow)
  for (long i = 0; i < n; ++i) body(static_cast<std::size_t>(i));
}

// Runs body(begin, end) on consecutive blocks of `block` particles, the blocks shared among
// the threads as for_each_particle shares particles: for a pass that does a second piece of
// work on a block while its particles are still in cache.
template <class Body>
void for_each_block(std::size_t count, std::size_t block, Body&& body) {
  const long blocks = static_cast<long>((count + block - 1) / block);
#pragma omp parallel for schedule(static)
  for (long b = 0; b < blocks; ++b) {
    const std::size_t begin = static_cast<std::size_t>(b) * block;
    body(begin, begin + block < count ? begin + block : count);
  }
}

// Runs body(i) for every particle and returns the largest value it returned (0 if none). The
// maximum does not depend on the order of evaluation, so neither on the thread count.
template <class Body>
double max_over_particles(std::size_t count, Body&& body) {
  const long n = static_cast<long>(count);
  double largest = 0.0;
#pragma omp parallel for schedule(static) reduction(max : largest)
  for (long i = 0; i < n; ++i) {
    const double v = body(static_cast<std::size_t>(i));
    largest = v > largest ? v : largest;
  }
  return largest;
}

}  // namespace sphwall
