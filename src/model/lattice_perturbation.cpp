#include "model/lattice_perturbation.hpp"

namespace sphwall {

namespace {

// A uniform number in [−1, 1) from the top 53 bits of one draw: written out rather than
// std::uniform_real_distribution, whose sequence the standard leaves to each library.
double symmetric_unit(std::mt19937_64& generator) {
  const double unit = static_cast<double>(generator() >> 11) * 0x1.0p-53;  // [0, 1)
  return 2.0 * unit - 1.0;
}

}  // namespace

LatticePerturbation::LatticePerturbation(const Scene& scene)
    : LatticePerturbation(
          scene.section("sph").real("position_perturbation"), scene.dx,
          static_cast<std::uint64_t>(scene.section("sph").integer("perturbation_seed"))) {}

LatticePerturbation::LatticePerturbation(double amplitude_over_dx, double dx, std::uint64_t seed)
    : half_width_(amplitude_over_dx * dx), generator_(seed) {}

Vec2 LatticePerturbation::operator()(const Vec2& x) {
  if (half_width_ == 0.0) return x;
  const double dx = half_width_ * symmetric_unit(generator_);
  const double dy = half_width_ * symmetric_unit(generator_);
  return {x.x() + dx, x.y() + dy};
}

}  // namespace sphwall
