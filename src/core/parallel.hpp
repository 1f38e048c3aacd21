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

}  // namespace sphwall
