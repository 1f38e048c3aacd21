// Only the effects a scene calls for are built and run, and the timers of summary.json count
// every phase of the step loop. Both read summary.json of short runs of
// tests/scenes/backfill_*.toml.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "contract/run_folder.hpp"
#include "run_command.hpp"
#include "run_folder_compare.hpp"
#include "summary_file.hpp"

namespace sphwall {
namespace {

namespace keys = contract::summary;
using testing::has_effect;
using testing::has_term;
using testing::read_summary;
using testing::run_sphwall;

nlohmann::json run_scene(const std::string& scene, const std::string& name,
                         const std::string& sets = "") {
  return testing::run_to_summary(testing::source_dir() / "tests" / "scenes" / scene, name, sets);
}

std::size_t calls_of(const nlohmann::json& summary, const std::string& name) {
  for (const auto& e : summary[keys::kEffects]) {
    if (e[keys::effect::kName] == name) return e[keys::effect::kCalls].get<std::size_t>();
  }
  return 0;
}

// A Forces-phase effect runs once for the initial accelerations and once a step; the rigid wall
// also takes part in both kicks and the drift of every step (time_loop.hpp).
void expect_called_every_step(const nlohmann::json& s, const std::string& name,
                              std::size_t calls_per_step, std::size_t initial_calls) {
  const auto steps = s[keys::kSteps].get<std::size_t>();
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
  EXPECT_FALSE(without.contains(keys::kWall));
  // The rest is the same in both. The pair sums run as one pass a phase (pair_pass.hpp), the
  // stress update inside the rates pass.
  expect_called_every_step(with_wall, "continuity+strain_rate+stress_update", 1, 0);
  expect_called_every_step(without, "continuity+strain_rate+stress_update", 1, 0);
  for (const auto* name : {"stress_divergence+artificial_viscosity", "gravity"}) {
    expect_called_every_step(with_wall, name, 1, 1);
    expect_called_every_step(without, name, 1, 1);
  }
}

bool any_effect_mentions(const nlohmann::json& summary, const std::string& part) {
  for (const auto& e : summary[keys::kEffects]) {
    if (e[keys::effect::kName].get<std::string>().find(part) != std::string::npos) return true;
  }
  return false;
}

TEST(EffectsByScene, ArtificialViscosityOnlyWhenListed) {
  const auto without =
      run_scene("backfill_no_wall.toml", "effects_no_viscosity", R"(--set 'effects=["gravity"]')");
  expect_called_every_step(without, "stress_divergence", 1, 1);
  EXPECT_FALSE(any_effect_mentions(without, "artificial_viscosity"));
  const auto with = run_scene("backfill_no_wall.toml", "effects_viscosity");
  expect_called_every_step(with, "stress_divergence+artificial_viscosity", 1, 1);
  EXPECT_FALSE(has_effect(with, "stress_divergence"));  // not a second, separate pass
}

// Why the scene calls for the effect `name`, as summary.json says.
std::string effect_reason(const nlohmann::json& summary, const std::string& name) {
  for (const auto& e : summary[keys::kEffects]) {
    if (e[keys::effect::kName] == name) return e[keys::effect::kReason].get<std::string>();
  }
  return "";
}

TEST(EffectsByScene, ArtificialStressOnlyWithCohesionOrWhenListed) {
  const auto dry = run_scene("backfill_no_wall.toml", "effects_dry");
  EXPECT_FALSE(has_term(dry, "artificial_stress"));
  // A term of the forces pass (soil_pair_passes.cpp), not a pass of its own.
  const auto cohesive = run_scene("backfill_no_wall.toml", "effects_cohesive", kCohesive);
  expect_called_every_step(cohesive, "stress_divergence+artificial_viscosity+artificial_stress", 1,
                           1);
  EXPECT_FALSE(has_effect(cohesive, "artificial_stress"));
  const auto not_implied =
      run_scene("backfill_wall.toml", "effects_cohesive_not_implied",
                std::string(kCohesive) + " --set artificial_stress.implied_by_cohesion=false");
  EXPECT_FALSE(has_term(not_implied, "artificial_stress"));
  expect_called_every_step(not_implied, "rigid_wall", 4, 1);
  const auto listed =
      run_scene("backfill_no_wall.toml", "effects_listed",
                R"(--set 'effects=["gravity","artificial_viscosity","artificial_stress"]')");
  expect_called_every_step(listed, "stress_divergence+artificial_viscosity+artificial_stress", 1,
                           1);
  // Unfused, it is a pass and a timer of its own.
  const auto unfused = run_scene("backfill_no_wall.toml", "effects_cohesive_unfused",
                                 std::string(kCohesive) + " --set sph.fused_pair_passes=false");
  expect_called_every_step(unfused, "artificial_stress", 1, 1);
  EXPECT_EQ(effect_reason(unfused, "artificial_stress"), "implied by cohesion > 0");
}

// A strength-reduction trial asks whether the soil stands, which the artificial stress at
// ε = 0.5 biases (docs/method.md §6: the vertical cut's factor fell from 1.459 to 1.307, and at
// F = 1 it crept 17 mm): a trial takes ε from epsilon_in_fos_trial (0.2), and says so.
TEST(EffectsByScene, ArtificialStressInAStrengthReductionTrialTakesItsOwnEpsilon) {
  const std::string trial =
      std::string(kCohesive) + " --set 'fos.monitor=[[2.0, 1.0]]' --set fos.window=0.01";
  const auto implied = run_scene("backfill_no_wall.toml", "effects_cohesive_fos", trial);
  EXPECT_TRUE(has_effect(implied, "strength_reduction"));
  expect_called_every_step(implied, "stress_divergence+artificial_viscosity+artificial_stress", 1,
                           1);
  EXPECT_EQ(effect_reason(implied, "stress_divergence+artificial_viscosity+artificial_stress"),
            "core; artificial_viscosity listed in effects; artificial_stress implied by cohesion "
            "> 0; ε = 0.2, a strength-reduction trial's");
  const auto chosen = run_scene("backfill_no_wall.toml", "effects_cohesive_fos_epsilon",
                                trial + " --set artificial_stress.epsilon_in_fos_trial=0.5");
  EXPECT_EQ(effect_reason(chosen, "stress_divergence+artificial_viscosity+artificial_stress"),
            "core; artificial_viscosity listed in effects; artificial_stress implied by cohesion "
            "> 0; ε = 0.5, a strength-reduction trial's");
  const auto run = run_scene("backfill_no_wall.toml", "effects_cohesive_run", kCohesive);
  EXPECT_EQ(effect_reason(run, "stress_divergence+artificial_viscosity+artificial_stress"),
            "core; artificial_viscosity listed in effects; artificial_stress implied by cohesion "
            "> 0");
}

// With sph.fused_pair_passes = false each pair sum, and the stress update, is a pass and a
// timer of its own. The results are those of the fused passes up to the order in which the
// accelerations are added: the kinetic energy agrees to round-off until, late in the run, a
// threshold of the contact or plasticity model is crossed a step apart in the two runs (here
// near t = 0.018 s), after which the two differ at the 1e-6 level. So: 1e-9 over the first 0.015 s,
// 1e-4 over the whole run (a missing or wrong pair term changes the kinetic energy by far more).
TEST(EffectsByScene, UnfusedPassesTimeEachEffectAndAgreeWithTheFusedOnes) {
  const auto fused_dir = testing::scratch_dir("effects_fused");
  const auto unfused_dir = testing::scratch_dir("effects_unfused");
  const auto file = testing::source_dir() / "tests" / "scenes" / "backfill_wall.toml";
  ASSERT_EQ(
      run_sphwall("run " + file.string() + " -o " + fused_dir.string() + " --quiet").exit_code,
      contract::kOk);
  ASSERT_EQ(run_sphwall("run " + file.string() + " -o " + unfused_dir.string() +
                        " --quiet --set sph.fused_pair_passes=false")
                .exit_code,
            contract::kOk);
  const auto unfused = read_summary(unfused_dir);
  for (const auto* name : {"continuity", "strain_rate"}) {
    expect_called_every_step(unfused, name, 1, 0);
  }
  for (const auto* name : {"stress_divergence", "artificial_viscosity"}) {
    expect_called_every_step(unfused, name, 1, 1);
  }
  expect_called_every_step(unfused, "stress_update", 1, 0);  // not in the rates pass either
  EXPECT_FALSE(any_effect_mentions(unfused, "+"));
  EXPECT_FALSE(has_effect(read_summary(fused_dir), "stress_update"));
  namespace column = contract::column;
  const auto t = testing::series_dataset(fused_dir / contract::kSeriesHdf5, column::kTime);
  const auto a = testing::series_dataset(fused_dir / contract::kSeriesHdf5, column::kKineticEnergy);
  const auto b =
      testing::series_dataset(unfused_dir / contract::kSeriesHdf5, column::kKineticEnergy);
  ASSERT_EQ(a.size(), b.size());
  ASSERT_EQ(t.size(), a.size());
  ASSERT_GT(a.size(), 10u);
  const double scale = *std::max_element(a.begin(), a.end());
  double early = 0.0, whole = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    const double d = std::abs(a[k] - b[k]);
    if (t[k] <= 0.015) early = std::max(early, d);
    whole = std::max(whole, d);
  }
  EXPECT_LE(early, 1e-9 * scale);
  EXPECT_LE(whole, 1e-4 * scale);
  EXPECT_EQ(read_summary(fused_dir)[keys::kSteps], unfused[keys::kSteps]);
}

// The timers of summary.json, without reading a clock: for the cohesive backfill against the
// wall, the set of timers is the effects the scene calls for, in the solver's order
// (model/catalogue.def, placements First, listed, Bodies, Last), then the loop's own phases and
// the run's output; each counts the calls the step of time_loop.hpp makes (n steps, plus
// initialise's neighbour search, Prepare and Forces phases and scan); the shares of the timed
// seconds sum to 1, and the timed seconds lie within the loop's (the timers never overlap).
TEST(TimersAccountForTheLoop, EveryPhaseTimedWithTheCallsOfItsSteps) {
  const auto s = run_scene("backfill_wall.toml", "timers_account", kCohesive);
  const auto n = s["steps"].get<std::size_t>();
  ASSERT_GT(n, 10u);
  const std::vector<std::pair<std::string, std::size_t>> expected = {
      {"dummy_boundary", n + 1},                    // Prepare, each step and initialise
      {"continuity+strain_rate+stress_update", n},  // Rates, each step
      // Forces, each step and initialise; before the wall, which takes back its dummies' share
      {"stress_divergence+artificial_viscosity+artificial_stress", n + 1},
      {"gravity", n + 1},
      {"rigid_wall", 4 * n + 1},           // Kick, Drift, Forces, Kick; Forces at initialise
      {"fixed_boundary_load", 3 * n + 1},  // Kick, Forces, Kick; Forces at initialise
      {"neighbour_search", n + 1},
      // the first half kick and drift, the velocities predicted for the viscosity (eq. 16.1),
      // the scan after the last
      {"integration", 3 * n + 1},
      {"health_checks", n},
      {"output", n + 2},  // the first frame, after every step, the last checkpoint
  };
  const auto& effects = s["effects"];
  ASSERT_EQ(effects.size(), expected.size()) << effects.dump(1);
  double timed = 0.0;
  for (std::size_t k = 0; k < expected.size(); ++k) {
    EXPECT_EQ(effects[k]["name"], expected[k].first) << k;
    EXPECT_EQ(effects[k]["calls"].get<std::size_t>(), expected[k].second) << expected[k].first;
    EXPECT_GE(effects[k]["seconds"].get<double>(), 0.0) << expected[k].first;
    timed += effects[k]["seconds"].get<double>();
  }
  const double timed_seconds = s["timed_seconds"];
  ASSERT_GT(timed_seconds, 0.0);
  double shares = 0.0;
  for (const auto& e : effects) shares += e["seconds"].get<double>() / timed_seconds;
  EXPECT_NEAR(shares, 1.0, 1e-12);
  EXPECT_NEAR(timed, timed_seconds, 1e-12 * timed_seconds);
  EXPECT_LE(timed_seconds, s["loop_seconds"].get<double>() * (1.0 + 1e-9));
  EXPECT_GT(s["frames"].get<int>(), 1);  // the output timer had frames to see
}

}  // namespace
}  // namespace sphwall
