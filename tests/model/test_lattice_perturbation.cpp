// The seeded perturbation of the soil's initial lattice (sph.position_perturbation,
// sph.perturbation_seed; docs/method.md §26): none by default, bounded by a·dx per coordinate,
// different for another seed and the same for the same seed.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "config/resolved_scene.hpp"
#include "model/catalogue.hpp"
#include "model/particle_builder.hpp"
#include "model/scene_loader.hpp"
#include "run_command.hpp"

namespace sphwall {
namespace {

// Two elastic blocks on a floor: 48 soil particles at dx = 0.05 m (one thrown, which does not
// move the lattice).
std::filesystem::path two_blocks() {
  return testing::source_dir() / "tests" / "scenes" / "two_blocks.toml";
}
constexpr double kDx = 0.05;

ParticleSet particles_with(const std::vector<std::string>& overrides) {
  const Catalogue catalogue;
  const Scene scene = load_scene(two_blocks(), overrides, catalogue.parameters());
  Bodies bodies;
  return build_particles(scene, catalogue.build_materials(scene), bodies);
}

// The lattice point ((i + ½) dx, (j + ½) dx) nearest to x, where the builder fills a polygon.
Vec2 lattice_origin(const Vec2& x) {
  const auto i = static_cast<double>(std::lround(x.x() / kDx - 0.5));
  const auto j = static_cast<double>(std::lround(x.y() / kDx - 0.5));
  return {(i + 0.5) * kDx, (j + 0.5) * kDx};
}

TEST(LatticePerturbation, NoneByDefaultBitForBit) {
  const ParticleSet plain = particles_with({});
  // An amplitude of zero draws nothing, whatever the seed.
  const ParticleSet zero =
      particles_with({"sph.position_perturbation=0.0", "sph.perturbation_seed=12345"});
  ASSERT_EQ(plain.soil_count(), 48u);  // 6 × 4 lattice points a block
  ASSERT_EQ(zero.size(), plain.size());
  for (std::size_t i = 0; i < plain.size(); ++i) {
    EXPECT_EQ(zero.position[i], plain.position[i]) << i;
    if (i < plain.soil_count())
      EXPECT_EQ(plain.position[i], lattice_origin(plain.position[i])) << i;
  }
}

TEST(LatticePerturbation, MovesEverySoilParticleByAtMostTheAmplitude) {
  const double a = 1e-9;
  const ParticleSet plain = particles_with({});
  const ParticleSet moved =
      particles_with({"sph.position_perturbation=1e-9", "sph.perturbation_seed=1"});
  ASSERT_EQ(moved.size(), plain.size());
  std::size_t coordinates_moved = 0;
  double largest = 0.0;
  for (std::size_t i = 0; i < plain.soil_count(); ++i) {
    for (int c = 0; c < 2; ++c) {
      const double offset = std::abs(moved.position[i][c] - plain.position[i][c]);
      // a·dx plus the rounding of x + offset (half an ulp of x, about 3e-17 m here).
      const double rounding =
          std::abs(plain.position[i][c]) * std::numeric_limits<double>::epsilon();
      EXPECT_LE(offset, a * kDx + rounding) << i;
      coordinates_moved += offset > 0.0;
      largest = std::max(largest, offset);
    }
    EXPECT_EQ(moved.initial_position[i], moved.position[i]) << i;
  }
  // Uniform over [−a, a]·dx: of 96 draws, all are nonzero and the largest is near a·dx (all
  // 96 below 0.9 a·dx has probability 0.9^96 ≈ 4e-5).
  EXPECT_EQ(coordinates_moved, 2 * plain.soil_count());
  EXPECT_GT(largest, 0.9 * a * kDx);
  // The dummies stay on their lattice.
  for (std::size_t i = plain.soil_count(); i < plain.size(); ++i) {
    EXPECT_EQ(moved.position[i], plain.position[i]) << i;
  }
}

TEST(LatticePerturbation, SameSeedReproducesAnotherSeedDiffers) {
  const ParticleSet first =
      particles_with({"sph.position_perturbation=1e-3", "sph.perturbation_seed=1"});
  const ParticleSet again =
      particles_with({"sph.position_perturbation=1e-3", "sph.perturbation_seed=1"});
  const ParticleSet other =
      particles_with({"sph.position_perturbation=1e-3", "sph.perturbation_seed=2"});
  std::size_t differ = 0;
  for (std::size_t i = 0; i < first.soil_count(); ++i) {
    EXPECT_EQ(again.position[i], first.position[i]) << i;
    differ += other.position[i] != first.position[i];
  }
  EXPECT_EQ(differ, first.soil_count());
}

TEST(LatticePerturbation, BothKeysStandInTheResolvedScene) {
  const Catalogue catalogue;
  const ParameterTable params = catalogue.parameters();
  const Scene scene = load_scene(two_blocks(), {"sph.perturbation_seed=7"}, params);
  const std::string resolved = format_resolved_scene(scene.resolved, params);
  EXPECT_NE(resolved.find("position_perturbation = 0.0"), std::string::npos) << resolved;
  EXPECT_NE(resolved.find("perturbation_seed = 7"), std::string::npos) << resolved;
}

}  // namespace
}  // namespace sphwall
