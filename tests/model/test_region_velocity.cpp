// The initial velocity of a soil region (regions.NAME.velocity): each particle of the region
// starts with it, a region that gives none starts at rest, and the resolved scene lists both.
#include <gtest/gtest.h>

#include <algorithm>

#include "config/resolved_scene.hpp"
#include "model/catalogue.hpp"
#include "model/scene_loader.hpp"
#include "run_command.hpp"
#include "solver/simulation.hpp"

namespace sphwall {
namespace {

// Two blocks of elastic soil side by side on a floor; only the left one is thrown.
std::filesystem::path two_blocks() {
  return testing::source_dir() / "tests" / "scenes" / "two_blocks.toml";
}

TEST(RegionVelocity, EveryParticleOfTheRegionStartsWithIt) {
  const Catalogue catalogue;
  const ParameterTable params = catalogue.parameters();
  auto sim = make_simulation(load_scene(two_blocks(), {}, params), catalogue);
  // The state at t = 0: forces computed, no step taken.
  sim->loop->initialise();
  const auto& names = sim->bodies.names;  // body_id → name (the scene's tables in key order)
  const auto thrown_id = std::find(names.begin(), names.end(), "thrown") - names.begin();
  ASSERT_LT(thrown_id, 2);  // one of the two regions, whose bodies come first
  const ParticleSet& p = sim->particles;
  std::size_t thrown = 0, resting = 0;
  for (std::size_t i = 0; i < p.soil_count(); ++i) {
    if (p.body_id[i] == thrown_id) {
      EXPECT_EQ(p.velocity[i], Vec2(1.5, -0.5)) << "particle " << i;
      ++thrown;
    } else {
      EXPECT_EQ(p.velocity[i], Vec2::Zero()) << "particle " << i;
      ++resting;
    }
  }
  // 6 × 4 lattice points each (0.3 m × 0.2 m at dx = 0.05 m).
  EXPECT_EQ(thrown, 24u);
  EXPECT_EQ(resting, 24u);
  // The dummies of the floor stay at rest.
  for (std::size_t i = p.soil_count(); i < p.size(); ++i) EXPECT_EQ(p.velocity[i], Vec2::Zero());

  // scene.resolved.toml (and `sphwall check`) shows the value given and the default filled in.
  const std::string resolved = format_resolved_scene(sim->scene.resolved, params);
  EXPECT_NE(resolved.find("velocity = [1.5, -0.5]  # [m/s] initial velocity"), std::string::npos)
      << resolved;
  EXPECT_NE(resolved.find("velocity = [0.0, 0.0]  # [m/s] initial velocity"), std::string::npos)
      << resolved;
}

TEST(RegionVelocity, NonFiniteValueIsRefusedAtItsPlace) {
  const ParameterTable params = Catalogue().parameters();
  try {
    load_scene(two_blocks(), {"regions.resting.velocity=[nan, 0.0]"}, params);
    FAIL() << "expected a SceneError";
  } catch (const SceneError& e) {
    ASSERT_EQ(e.diagnostics().size(), 1u) << e.what();
    EXPECT_NE(std::string(e.what()).find("initial velocity of region 'resting' must be finite"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace sphwall
