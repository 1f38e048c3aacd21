// A seeded perturbation of the soil's initial lattice (docs/method.md §26): each soil particle
// moves by an offset uniform in [−a, a]·dx per coordinate, drawn from std::mt19937_64 seeded
// with sph.perturbation_seed, in the order the particles are built (serial, so the same for any
// number of threads). With a = 0 (the default) the lattice is left bit for bit as it is. Runs
// that differ only by the seed measure how far round-off-sized differences grow.
#pragma once

#include <cstdint>
#include <random>

#include "core/types.hpp"
#include "model/scene.hpp"

namespace sphwall {

class LatticePerturbation {
 public:
  // From sph.position_perturbation (a, relative to dx) and sph.perturbation_seed.
  explicit LatticePerturbation(const Scene& scene);
  LatticePerturbation(double amplitude_over_dx, double dx, std::uint64_t seed);

  // `lattice_point` moved by the next offset; unchanged (and no number drawn) when a = 0.
  Vec2 operator()(const Vec2& lattice_point);

 private:
  double half_width_;  // a·dx
  std::mt19937_64 generator_;
};

}  // namespace sphwall
