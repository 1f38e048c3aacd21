// The elastic ground's at-rest thrust (checks/elastic_ground, docs/method.md §22b): the mesh
// covers its polygons exactly, and a level layer behind a smooth vertical wall on a rigid base
// between smooth sides is in uniaxial strain, so the wall carries Jaky's elastic counterpart
// K = ν/(1 − ν) exactly: E_h = ½ ν/(1 − ν) γ H² at H/3 above the heel.
#include <gtest/gtest.h>

#include <cmath>

#include "checks/elastic_ground.hpp"
#include "checks/polygon_mesh.hpp"
#include "core/geometry.hpp"
#include "model/catalogue.hpp"
#include "model/scene_loader.hpp"
#include "run_command.hpp"

namespace sphwall {
namespace {

// The polygon's area, either orientation.
double area_of(const std::vector<Vec2>& p) { return std::abs(polygon_area(p)); }

Scene scene_of(const std::string& relative) {
  const Catalogue catalogue;
  return load_scene(testing::source_dir() / relative, {}, catalogue.parameters());
}

// The paper's backfill (cases/paper/ramp_3g.toml): a non-convex hexagon.
const std::vector<Vec2> kPaperBackfill = {{0.0, 0.0}, {7.4, 0.0}, {8.4, 8.0},
                                          {7.4, 8.0}, {6.0, 10.0}, {0.0, 10.0}};

TEST(PolygonMesh, TheTrianglesCoverThePolygonExactlyAndConform) {
  double ears = 0.0;
  for (const auto& [a, b, c] : ear_clip(kPaperBackfill)) {
    ears += 0.5 * ((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
  }
  EXPECT_NEAR(ears, area_of(kPaperBackfill), 1e-12 * area_of(kPaperBackfill));
  const TriangleMesh mesh = mesh_polygons({kPaperBackfill}, 8);
  double area = 0.0;
  for (const auto& t : mesh.triangles) {
    const Vec2 &a = mesh.nodes[t[0]], &b = mesh.nodes[t[1]], &c = mesh.nodes[t[2]];
    const double at = 0.5 * ((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
    EXPECT_GT(at, 0.0);
    area += at;
  }
  EXPECT_NEAR(area, area_of(kPaperBackfill), 1e-9 * area);
  // Conforming and simply connected: Euler's V − E + F = 1 for a disc of triangles, E from the
  // faces and the boundary's edges (3F + boundary = 2E); the boundary has 8 edges a side.
  const std::size_t boundary = 8 * kPaperBackfill.size();
  const std::size_t edges = (3 * mesh.triangles.size() + boundary) / 2;
  EXPECT_EQ(static_cast<long>(mesh.nodes.size()) - static_cast<long>(edges) +
                static_cast<long>(mesh.triangles.size()),
            1);
}

// cases/verification/wall_earth_pressure.toml: 1 m of sand (ρ 1800 kg/m³, ν 0.3) behind a
// smooth vertical wall, a free-slip back and a no-slip base: uniaxial strain.
TEST(ElasticGround, ALevelLayerBehindASmoothWallCarriesNuOverOneMinusNu) {
  const Scene scene = scene_of("cases/verification/wall_earth_pressure.toml");
  const double g = 9.81, k = 0.3 / 0.7;
  const double expected = 0.5 * k * 1800.0 * g * 1.0 * 1.0;  // 3,784 N/m
  const ElasticWallThrust t =
      elastic_at_rest_thrust(scene, scene.walls.front(), g, 20, WallContact::Smooth);
  ASSERT_TRUE(t.computed) << t.why_not;
  EXPECT_NEAR(t.horizontal, expected, 0.005 * expected);
  EXPECT_NEAR(t.application_height, 1.0 / 3.0, 0.01);
  EXPECT_NEAR(t.vertical, 0.0, 1e-6 * expected);
  // Linear in g.
  const ElasticWallThrust t3 =
      elastic_at_rest_thrust(scene, scene.walls.front(), 3.0 * g, 20, WallContact::Smooth);
  EXPECT_NEAR(t3.horizontal, 3.0 * t.horizontal, 1e-9 * t3.horizontal);
}

// A frictional wall (Coulomb at the wall's tan δ) is the frictionless one at tan δ = 0 and the
// bonded one when tan δ is past any shear the soil puts on it; between, its thrust lies
// between theirs. On the level layer at tan δ = 0: ν/(1 − ν) exactly, as smooth.
TEST(ElasticGround, AFrictionalWallLiesBetweenTheFrictionlessAndTheBondedOnes) {
  const Scene level = scene_of("cases/verification/wall_earth_pressure.toml");
  const double g = 9.81;
  WallSpec wall = level.walls.front();
  wall.soil_friction = 0.0;
  const auto frictionless = elastic_at_rest_thrust(level, wall, g, 20, WallContact::Frictional);
  ASSERT_TRUE(frictionless.computed) << frictionless.why_not;
  EXPECT_NEAR(frictionless.horizontal, 0.5 * 0.3 / 0.7 * 1800.0 * g, 0.005 * 3784.0);
  wall.soil_friction = 100.0;
  const auto bonded = elastic_at_rest_thrust(level, wall, g, 20, WallContact::Frictional);
  const auto rough = elastic_at_rest_thrust(level, wall, g, 20, WallContact::Rough);
  EXPECT_NEAR(bonded.horizontal, rough.horizontal, 1e-4 * std::abs(rough.horizontal));
  EXPECT_NEAR(bonded.vertical, rough.vertical, 1e-4 * std::abs(rough.vertical));

  // The paper's battered wall under its slope at tan δ = 0.3 (cases/paper/ramp_3g.toml).
  const Scene paper = scene_of("cases/paper/ramp_3g.toml");
  const WallSpec& paper_wall = paper.walls.front();
  const int n = divisions_for(paper, 0.4);
  const auto p_rough = elastic_at_rest_thrust(paper, paper_wall, g, n, WallContact::Rough);
  const auto p_smooth = elastic_at_rest_thrust(paper, paper_wall, g, n, WallContact::Smooth);
  const auto p_frictional =
      elastic_at_rest_thrust(paper, paper_wall, g, n, WallContact::Frictional);
  EXPECT_GT(p_frictional.horizontal, p_rough.horizontal);
  EXPECT_LT(p_frictional.horizontal, p_smooth.horizontal);
  EXPECT_GT(p_frictional.contact_passes, 1);
  EXPECT_LT(p_frictional.contact_passes, 40);
}

}  // namespace
}  // namespace sphwall
