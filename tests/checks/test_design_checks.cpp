// The design checks of whole scenes (checks/design_checks), read from the scene alone: the
// earth-pressure verification case against Rankine, the slope-failure case's checks at 1 g and 3 g
// with their critical gravities in summary.json, and the checks that refuse.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>

#include "checks/design_checks.hpp"
#include "checks/design_checks_json.hpp"
#include "checks/earth_pressure_coefficients.hpp"
#include "contract/run_folder.hpp"
#include "model/catalogue.hpp"
#include "model/scene_loader.hpp"
#include "run/run_summary.hpp"
#include "run_command.hpp"
#include "solver/simulation.hpp"
#include "summary_file.hpp"

namespace sphwall {
namespace {

namespace key = contract::summary::design;

Scene scene_of(const std::string& relative, const std::vector<std::string>& overrides = {}) {
  const Catalogue catalogue;
  return load_scene(testing::source_dir() / relative, overrides, catalogue.parameters());
}

bool mentions(const std::vector<std::string>& messages, const std::string& text) {
  for (const auto& m : messages) {
    if (m.find(text) != std::string::npos) return true;
  }
  return false;
}

// cases/verification/wall_earth_pressure.toml: 1 m of level dry sand (φ = 30°, ρ = 1800 kg/m³)
// behind a smooth vertical wall 0.6 m wide, 1.2 m high, μ = 0.15, at 1 g. With the flow-rule
// match the run's soil has the scene's φ = 30° itself (docs/method.md §8a), so the checks are
// Rankine's at 30°.
TEST(DesignChecks, EarthPressureCaseIsRankine) {
  const Scene scene = scene_of("cases/verification/wall_earth_pressure.toml",
                               {"materials.sand.strength_match=flow_rule"});
  const DesignChecks d = design_checks(scene, scene.walls.front());
  ASSERT_TRUE(d.computed()) << d.messages.front();
  const nlohmann::json j = to_json(d);
  EXPECT_EQ(j[key::kStatus], key::status::kComputed);
  EXPECT_DOUBLE_EQ(j[key::kRetainedHeight].get<double>(), 1.0);
  EXPECT_NEAR(j[key::kKaTrialWedge].get<double>(), 1.0 / 3.0, 1e-6);  // tan²(30°)
  EXPECT_NEAR(j[key::kKaCoulomb].get<double>(), 1.0 / 3.0, 1e-12);
  EXPECT_NEAR(j[key::kSlipAngle].get<double>(), 60.0, 1e-3);  // 45° + φ/2
  EXPECT_NEAR(j[key::kActiveForceHeight].get<double>(), 1.0 / 3.0, 1e-6);
  // By hand: E_a = ½ K_a γ H² = 2943 N/m at H/3; G = 2400 × 0.72 × 9.81 = 16 951 N/m:
  // F_s = 0.15 G / E_a = 0.864, F_t = 0.3 G / (E_a / 3) = 5.18; sand: the same at every g, so
  // sliding fails from the lowest g and overturning never.
  const double e = 0.5 / 3.0 * 1800.0 * 9.81, g = 2400.0 * 0.72 * 9.81;
  EXPECT_NEAR(j[key::kActiveForce].get<double>() / e, 1.0, 1e-6);
  EXPECT_NEAR(j[key::kSlidingFactor].get<double>(), 0.15 * g / e, 1e-5);
  EXPECT_NEAR(j[key::kOverturningFactor].get<double>(), 0.3 * g / (e / 3.0), 1e-4);
  EXPECT_FALSE(j[key::kSlidingPass].get<bool>());
  EXPECT_TRUE(j[key::kMiddleThirdPass].get<bool>());
  const auto& critical = j[key::kCriticalGravity];
  EXPECT_FALSE(critical[key::critical::kSliding].contains(key::kGravity));
  EXPECT_NE(critical[key::critical::kSliding][key::critical::kNote].get<std::string>().find(
                "below 1 already"),
            std::string::npos);
  EXPECT_FALSE(critical[key::critical::kOverturning].contains(key::kGravity));
  // A 1 m level backfill has no slope that can fail: F_slope = ∞, and no g makes it fail.
  EXPECT_EQ(j[key::kSlopeFactor], "inf");
  EXPECT_FALSE(critical[key::critical::kSlope].contains(key::kGravity));
}

// The same scene with the default match (Bui's constants, ψ = 0): the run's soil has
// sin φ' = 3 tan 30°/√(9 + 12 tan²30°) = √3/√13 = 0.480384 (φ' = 28.71°), and the checks use it:
// K_a = (1 − sin φ')/(1 + sin φ') = 0.519616/1.480384 = 0.351000, the slip plane at
// 45° + φ'/2 = 59.36°, and the summary states both strengths.
TEST(DesignChecks, ChecksUseTheStrengthTheRunsSoilHas) {
  const Scene scene = scene_of("cases/verification/wall_earth_pressure.toml");
  const DesignChecks d = design_checks(scene, scene.walls.front());
  ASSERT_TRUE(d.computed()) << d.messages.front();
  const nlohmann::json j = to_json(d);
  const double sin_phi = std::sqrt(3.0 / 13.0);
  const double ka = (1.0 - sin_phi) / (1.0 + sin_phi);
  EXPECT_NEAR(ka, 0.351000, 1e-6);
  EXPECT_NEAR(j[key::kKaTrialWedge].get<double>(), ka, 1e-6);
  EXPECT_NEAR(j[key::kKaCoulomb].get<double>(), ka, 1e-12);
  EXPECT_NEAR(j[key::kSlipAngle].get<double>(), 45.0 + 0.5 * std::asin(sin_phi) * 180.0 / std::numbers::pi,
              1e-3);
  const auto& strength = j[key::kSoilStrength];
  EXPECT_EQ(strength[key::strength::kMatch], "associated");
  EXPECT_NEAR(strength[key::strength::kFrictionAngle].get<double>(), 28.7105, 1e-4);
  EXPECT_DOUBLE_EQ(strength[key::strength::kSceneFrictionAngle].get<double>(), 30.0);
  EXPECT_TRUE(strength[key::strength::kDiffersFromScene].get<bool>());
  const nlohmann::json flow = to_json(design_checks(
      scene_of("cases/verification/wall_earth_pressure.toml",
               {"materials.sand.strength_match=flow_rule"}),
      scene.walls.front()));
  EXPECT_FALSE(flow[key::kSoilStrength][key::strength::kDiffersFromScene].get<bool>());
}

// cases/slope_failure/ramp_3g.toml: a 10 m, 70° face rising 2 m behind a 4 m wall, clay c = 23.93
// kPa, φ = 35°, ρ = 1330 kg/m³; gravity 1 g to 1 s, then up to 3 g at 3 s. Its summary.json from
// the scene, without running it.
TEST(DesignChecks, SlopeFailureCaseChecksAtOneAndThreeGInTheSummary) {
  const Catalogue catalogue;
  const auto sim = make_simulation(scene_of("cases/slope_failure/ramp_3g.toml"), catalogue);
  std::vector<SeriesColumn> columns{{contract::column::kTime, "s"}};
  for (const auto& name : contract::wall_columns(0).in_order()) columns.push_back({name, "-"});
  TimeSeries series(columns);
  series.append(std::vector<double>(columns.size(), 0.0));
  RunSummary summary(sim->scene, sim->particles, sim->bodies);
  summary.add_walls(*sim->loop, series);
  const nlohmann::json& j = summary.json()[contract::summary::kDesignChecks];
  ASSERT_EQ(j[key::kStatus], key::status::kComputed) << j.dump(1);
  EXPECT_TRUE(j.contains(key::kSimulated));

  const auto& levels = j[key::kLevels];
  ASSERT_EQ(levels.size(), 2u);
  const auto& one_g = levels[0];
  const auto& three_g = levels[1];
  EXPECT_DOUBLE_EQ(one_g[key::kGravityOverG].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(three_g[key::kGravityOverG].get<double>(), 3.0);
  // The crack depth z_c = 2c'/(γ√K_a) of the run's soil (ψ = 0, Bui's constants: φ' = 32.99°,
  // c' = 22.19 kPa, docs/method.md §8a; K_a = 0.2949, γ = 13.05 kN/m³): 6.26 m at 1 g, 2.09 m
  // at 3 g (the case file's 7.0 and 2.3 m are those of the scene's φ = 35°, c = 23.93 kPa).
  EXPECT_NEAR(one_g[key::kTensionCrackDepth].get<double>(), 6.26, 0.01);
  EXPECT_NEAR(three_g[key::kTensionCrackDepth].get<double>(), 6.26 / 3.0, 0.005);
  // At 1 g no plane from the heel reaches 6.3 m below the surface: the clay stands, no thrust,
  // and both wall factors are infinite.
  EXPECT_DOUBLE_EQ(one_g[key::kActiveForce].get<double>(), 0.0);
  EXPECT_EQ(one_g[key::kSlidingFactor], "inf");
  EXPECT_TRUE(one_g[key::kSlipAngle].is_null());
  // At 3 g the wedge reaches up the face: its thrust exceeds that of the same wall under a level
  // backfill at the bench's height (the trial wedge over the level surface alone; measured
  // 180 against 124 kN/m, most of the latter the clay resting on the battered back).
  const RetainedGround ground = retained_ground(sim->scene, sim->scene.walls.front());
  WedgeProblem level = ground.wedge;
  level.surface = {level.contact_top, level.contact_top + Vec2(-50.0, 0.0)};
  const double level_thrust = active_thrust(level, 3.0 * 9.81).thrust;
  EXPECT_GT(three_g[key::kActiveForce].get<double>(), 1.2 * level_thrust);
  for (const char* factor : {key::kSlidingFactor, key::kOverturningFactor, key::kSlopeFactor}) {
    EXPECT_TRUE(three_g[factor].is_number()) << factor;
  }
  // The slope stands at 1 g and not at 3 g: its critical g lies between, reached on the ramp
  // at t = 1 s + (g_c/g − 1) s.
  EXPECT_GT(one_g[key::kSlopeFactor].get<double>(), 1.0);
  EXPECT_LT(three_g[key::kSlopeFactor].get<double>(), 1.0);
  const auto& slope = j[key::kCriticalGravity][key::critical::kSlope];
  const double g_c = slope[key::kGravityOverG].get<double>();
  EXPECT_GT(g_c, 1.0);
  EXPECT_LT(g_c, 3.0);
  ASSERT_EQ(slope[key::critical::kTimes].size(), 1u);
  EXPECT_NEAR(slope[key::critical::kTimes][0].get<double>(), 1.0 + (g_c - 1.0), 1e-9);
  // The wall's checks hold up to 3 g: their critical g, if any, lies beyond the run.
  for (const char* check : {key::critical::kSliding, key::critical::kOverturning}) {
    const auto& c = j[key::kCriticalGravity][check];
    if (c.contains(key::kGravityOverG)) {
      EXPECT_GT(c[key::kGravityOverG].get<double>(), 3.0) << check;
      EXPECT_TRUE(c[key::critical::kTimes].empty()) << check;
    }
  }
  // The design values are those at 3 g, the schedule's largest.
  EXPECT_DOUBLE_EQ(j[key::kSlidingFactor].get<double>(),
                   three_g[key::kSlidingFactor].get<double>());
  EXPECT_DOUBLE_EQ(j[key::kDesignGravity].get<double>(), 3.0 * 9.81);
  // The critical circle leaves the ground in front of the wall.
  EXPECT_EQ(j[key::kSlope][key::slope::kPosition], key::slope::kInFrontOfWall);
  std::printf(
      "ramp_3g: E_a(3 g) = %.1f kN/m (level backfill %.1f kN/m), F_s(3 g) = %.3f, F_t(3 g) = %.3f, "
      "F_slope(1 g) = "
      "%.3f, F_slope(3 g) = %.3f, slope fails at %.3f g\n",
      three_g[key::kActiveForce].get<double>() / 1e3, level_thrust / 1e3,
      three_g[key::kSlidingFactor].get<double>(), three_g[key::kOverturningFactor].get<double>(),
      one_g[key::kSlopeFactor].get<double>(), three_g[key::kSlopeFactor].get<double>(), g_c);
}

TEST(DesignChecks, AWaterTableIsRefused) {
  const Scene scene = scene_of("cases/verification/wall_earth_pressure.toml");
  const RetainedGround g = retained_ground(scene, scene.walls.front(), GroundWater{0.5});
  EXPECT_FALSE(g.usable());
  EXPECT_TRUE(mentions(g.problems, "water table"));
}

TEST(DesignChecks, AWallWithoutSoilHasNoChecksButSaysWhy) {
  const Scene scene = scene_of("tests/scenes/wall_only.toml");
  const DesignChecks d = design_checks(scene, scene.walls.front());
  EXPECT_FALSE(d.computed());
  EXPECT_TRUE(mentions(d.messages, "no soil behind the wall"));
  const nlohmann::json j = to_json(d);
  EXPECT_EQ(j[key::kStatus], key::status::kNotComputed);
  EXPECT_FALSE(j.contains(key::kSlidingFactor));
}

TEST(DesignChecks, ABackfillSteeperThanPhiIsNamedNotHidden) {
  // The earth-pressure case with its surface rising at 35° (φ = 30°) from the wall's top to
  // the back: Coulomb's closed form has no value, and the trial wedge's critical plane runs to
  // the back of the soil, which the checks say.
  const Scene planar =
      scene_of("cases/verification/wall_earth_pressure.toml",
               {"regions.backfill.polygon=[[0.0,0.0],[2.0,0.0],[2.0,1.0],[0.0,2.4004]]",
                "domain.max=[3.4,2.6]", "boundaries.back.polyline=[[0.0,2.5],[0.0,0.0]]",
                "walls.retaining.height=2.2"});
  const DesignChecks d = design_checks(planar, planar.walls.front());
  ASSERT_TRUE(d.computed());
  EXPECT_TRUE(d.ground.planar_backfill);
  EXPECT_NEAR(d.ground.backfill_slope * 180.0 / std::numbers::pi, 35.0, 0.01);
  EXPECT_FALSE(d.coulomb_ka);
  EXPECT_TRUE(mentions(d.messages, "steeper than the friction angle"));
  EXPECT_TRUE(mentions(d.messages, "does not stand by itself"));
  EXPECT_FALSE(to_json(d).contains(key::kKaCoulomb));
}

// `sphwall check --limit-equilibrium` prints, before any step, the design checks summary.json
// carries after the run (less the two blocks that need the run: the simulated outcome and the
// run's thrust along the schedule): a list with one object per wall.
TEST(DesignChecks, CheckCommandPrintsTheSummarysChecksBeforeAnyStep) {
  const auto scene = testing::source_dir() / "cases" / "verification" / "wall_earth_pressure.toml";
  const auto out = testing::scratch_dir("checks/check_limit_equilibrium");
  std::filesystem::create_directories(out);
  const auto printed = out / "checks.json";
  const auto check = testing::run_sphwall("check " + scene.string() + " --limit-equilibrium > " +
                                          printed.string());
  ASSERT_EQ(check.exit_code, 0) << check.output;
  const auto run = testing::run_sphwall("run " + scene.string() + " -o " + (out / "run").string() +
                                        " --quiet --set time.end=0.01");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  // The file holds stdout and the one line of stderr ("…: valid; …"): the list is from the
  // first '[' that opens a line to the last ']'.
  std::ifstream in(printed);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t begin = text.front() == '[' ? 0 : text.find("\n[") + 1;
  const std::size_t end = text.rfind(']');
  ASSERT_NE(end, std::string::npos) << text;
  const nlohmann::json list = nlohmann::json::parse(text.substr(begin, end + 1 - begin));
  ASSERT_TRUE(list.is_array());
  ASSERT_EQ(list.size(), 1u);
  nlohmann::json from_run = testing::read_summary(out / "run")["design_checks"];
  from_run.erase(key::kSimulated);
  from_run.erase(key::kThrustAlongRun);
  EXPECT_EQ(list[0], from_run);
}

}  // namespace
}  // namespace sphwall

namespace sphwall {
namespace {

// tests/scenes/wall_on_sand.toml: a smooth 3 m × 1.5 m concrete wall on 2 m of sand (φ' = 30°,
// c = 0, γ = 17.658 kN/m³) behind 3 m of it, nothing in front (q = 0). By hand: V = G = 3 · 1.5
// · 2400 · 9.81 = 105,948 N/m; H = ½ Ka γ H² = 26,487 N/m (Ka = 1/3, δ = 0, at 1/3 of 3 m);
// e = 0.25 m (so B' = 1.0 m); i_γ = (1 − H/V)³ = 0.421875; Annex D's N_γ(30°) = 20.09:
// R = ½ γ B'² N_γ i_γ = 74.84 kN/m and R/V = 0.706, under 1: the surface strip on sand bears
// less than the wall weighs once the thrust tilts and shifts the resultant.
TEST(BearingCheck, AWallOnSandGetsAnnexDsResistance) {
  const Scene scene = scene_of("tests/scenes/wall_on_sand.toml");
  const DesignChecks d = design_checks(scene, scene.walls.front());
  ASSERT_TRUE(d.computed());
  ASSERT_TRUE(d.ground.foundation.has_value());
  EXPECT_EQ(d.ground.foundation->material, "sand");
  EXPECT_NEAR(d.ground.foundation->overburden_depth, 0.0, 1e-12);
  ASSERT_TRUE(d.design.bearing.has_value());
  const BearingResistance& b = *d.design.bearing;
  EXPECT_NEAR(d.design.wall.base_normal, 105948.0, 0.5);
  EXPECT_NEAR(d.design.wall.base_shear, 26487.0, 0.5);
  EXPECT_NEAR(b.effective_width, 1.0, 1e-6);
  EXPECT_NEAR(b.i_gamma, 0.421875, 1e-6);
  EXPECT_NEAR(b.resistance, 0.5 * 17658.0 * 1.0 * 20.0931 * 0.421875, 5.0);
  EXPECT_NEAR(b.factor, 0.7064, 0.0005);
  // Under the at-rest thrust (K0 = 0.5: H = 39,731 N/m at 1 m, e = 0.375 m, B' = 0.75 m) less.
  EXPECT_LT(d.design.at_rest_bearing->factor, b.factor);
  // summary.json says it applies and gives the factor at each g of the schedule.
  const nlohmann::json j = to_json(d);
  EXPECT_TRUE(j[key::kBearing][key::bearing::kApplies].get<bool>());
  EXPECT_NEAR(j[key::kLevels].back()[key::kBearingFactor].get<double>(), b.factor, 1e-12);
}

// A wall on the rigid ground: the check says there is nothing to check instead of a number.
TEST(BearingCheck, AWallOnARigidGroundHasNone) {
  const Scene scene = scene_of("cases/paper/ramp_3g.toml");
  const DesignChecks d = design_checks(scene, scene.walls.front());
  EXPECT_FALSE(d.ground.foundation.has_value());
  EXPECT_FALSE(d.design.bearing.has_value());
  const nlohmann::json j = to_json(d);
  EXPECT_FALSE(j[key::kBearing][key::bearing::kApplies].get<bool>());
  EXPECT_NE(j[key::kBearing][key::bearing::kNote].get<std::string>().find("fixed boundary"),
            std::string::npos);
  EXPECT_TRUE(j[key::kLevels].back()[key::kBearingFactor].is_null());
}

}  // namespace
}  // namespace sphwall
