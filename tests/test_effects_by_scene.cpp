// Only the effects a scene calls for are built and run, and the timers of summary.json account
// for the whole step loop. Both read summary.json of short runs of tests/scenes/backfill_*.toml.
#include <gtest/gtest.h>

#include "run_command.hpp"
#include "summary_file.hpp"

namespace sphwall {
namespace {

using testing::has_effect;
using testing::read_summary;
using testing::run_sphwall;

nlohmann::json run_scene(const std::string& scene, const std::string& name,
                         const std::string& sets = "") {
  const auto file = testing::source_dir() / "tests" / "scenes" / scene;
  const auto out = testing::scratch_dir(name);
  const auto result =
      run_sphwall("run " + file.string() + " -o " + out.string() + " --quiet " + sets);
  EXPECT_EQ(result.exit_code, 0) << result.output;
  return read_summary(out);
}

std::size_t calls_of(const nlohmann::json& summary, const std::string& name) {
  for (const auto& e : summary["effects"]) {
    if (e["name"] == name) return e["calls"].get<std::size_t>();
  }
  return 0;
}

// A Forces-phase effect runs once for the initial accelerations and once a step; the rigid wall
// also takes part in both kicks and the drift of every step (time_loop.hpp).
void expect_called_every_step(const nlohmann::json& s, const std::string& name,
                              std::size_t calls_per_step, std::size_t initial_calls) {
  const auto steps = s["steps"].get<std::size_t>();
  ASSERT_GT(steps, 10u);
  ASSERT_TRUE(has_effect(s, name)) << name << " is missing";
  EXPECT_EQ(calls_of(s, name), calls_per_step * steps + initial_calls) << name;
}

constexpr const char* kCohesive = "--set materials.sand.cohesion=5e3";

TEST(EffectsByScene, WallRunsOnlyWhenTheSceneHasOne) {
  const auto with_wall = run_scene("backfill_wall.toml", "effects_with_wall");
  expect_called_every_step(with_wall, "rigid_wall", 4, 1);
  const auto without = run_scene("backfill_no_wall.toml", "effects_without_wall");
  EXPECT_FALSE(has_effect(without, "rigid_wall"));
  EXPECT_FALSE(without.contains("wall"));
  // The rest is the same in both.
  for (const auto* name : {"continuity", "strain_rate"}) {
    expect_called_every_step(with_wall, name, 1, 0);
    expect_called_every_step(without, name, 1, 0);
  }
  for (const auto* name : {"stress_divergence", "gravity", "artificial_viscosity"}) {
    expect_called_every_step(with_wall, name, 1, 1);
    expect_called_every_step(without, name, 1, 1);
  }
}

TEST(EffectsByScene, ArtificialStressOnlyWithCohesionOrWhenListed) {
  const auto dry = run_scene("backfill_no_wall.toml", "effects_dry");
  EXPECT_FALSE(has_effect(dry, "artificial_stress"));
  const auto cohesive = run_scene("backfill_no_wall.toml", "effects_cohesive", kCohesive);
  expect_called_every_step(cohesive, "artificial_stress", 1, 1);
  const auto not_implied =
      run_scene("backfill_wall.toml", "effects_cohesive_not_implied",
                std::string(kCohesive) + " --set artificial_stress.implied_by_cohesion=false");
  EXPECT_FALSE(has_effect(not_implied, "artificial_stress"));
  expect_called_every_step(not_implied, "rigid_wall", 4, 1);
  const auto listed = run_scene(
      "backfill_no_wall.toml", "effects_listed",
      R"(--set 'effects=["gravity","artificial_viscosity","artificial_stress"]')");
  expect_called_every_step(listed, "artificial_stress", 1, 1);
}

// The per-effect timers (with the run's own output timer) add up to the step loop's time: the
// loop does no work that no timer sees. Not a timing test: it compares two sums of one run.
TEST(TimersAccountForTheLoop, TimedSecondsWithinFivePercentOfLoopSeconds) {
  const auto s = run_scene("backfill_wall.toml", "timers_account", kCohesive);
  const double timed = s["timed_seconds"];
  const double loop = s["loop_seconds"];
  ASSERT_GT(loop, 0.0);
  EXPECT_GE(timed / loop, 0.95);
  EXPECT_LE(timed / loop, 1.0 + 1e-6);  // the timers never overlap
  EXPECT_GT(s["frames"].get<int>(), 1);  // the output timer had frames to see
}

}  // namespace
}  // namespace sphwall
