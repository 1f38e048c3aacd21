// Quasi-static stages (docs/method.md §15a): Cundall's local damping takes a share of the
// unbalanced force, never of the speed, so
//   - a block sliding down an incline with μ = tan θ keeps its speed (M dv/dt = 0; a viscous
//     −ζv would slow it);
//   - the geostatic column settles to the elastic solution, σ_xx/σ_yy = ν/(1 − ν), with the
//     unbalanced-force ratio below its target at the stage's end;
//   - gravity doubled in one step and held reaches the state a slow ramp reaches: the top's
//     elastic settlement ρ g H²/(2M) at 2 g;
//   - advanced in equilibrium (eq. 15a.3), a load doubled within 20 ms rises through balanced
//     states, and ends where the schedule's rate ends it;
//   - a wall sliding steadily, balanced, holds the load by its speed (eq. 15a.5), not by R;
//   - mass scaling leaves an equilibrium where it was.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "contract/run_folder.hpp"
#include "run_command.hpp"
#include "summary_file.hpp"

namespace sphwall {
namespace {

namespace fs = std::filesystem;
namespace keys = contract::summary;

const fs::path kIncline = testing::source_dir() / "tests" / "scenes" / "block_incline.toml";
const fs::path kColumn =
    testing::source_dir() / "cases" / "verification" / "geostatic_column.toml";
const double kTheta = std::atan(0.3);  // the incline's slope, 0.3

double speed_along_incline(const nlohmann::json& summary) {
  return summary[keys::kWall][keys::wall::kFinalVelocityX].get<double>() / std::cos(kTheta);
}

TEST(LocalDamping, LeavesABlockSlidingAtConstantSpeedOnAnInclineAtItsFrictionAngle) {
  const auto undamped = testing::run_to_summary(kIncline, "incline_undamped");
  const auto damped =
      testing::run_to_summary(kIncline, "incline_damped", "--set local_damping.until=1.0");
  ASSERT_TRUE(testing::has_effect(damped, "local_damping"));
  ASSERT_FALSE(testing::has_effect(undamped, "local_damping"));
  // Launched at 0.5 m/s along the incline, 1 s of sliding: 0.5 m/s at the end and 0.5 m
  // travelled, within 1 %, with the damping as without it.
  EXPECT_NEAR(speed_along_incline(undamped), 0.5, 0.005);
  EXPECT_NEAR(speed_along_incline(damped), 0.5, 0.005);
  EXPECT_NEAR(speed_along_incline(damped), speed_along_incline(undamped), 1e-3);
  const double travelled =
      damped[keys::kWall][keys::wall::kFinalDisplacementX].get<double>() / std::cos(kTheta);
  EXPECT_NEAR(travelled, 0.5, 0.005);
}

// The scene's own acceptance (tests/checks/test_geostatic_column.cpp), with the viscous
// settling replaced by a quasi-static stage over the whole run.
constexpr char kLocalInsteadOfViscous[] =
    "--set 'effects=[\"gravity\",\"artificial_viscosity\"]' --set local_damping.until=1.0e9";

TEST(LocalDamping, SettlesTheGeostaticColumnToTheElasticSolution) {
  const auto s = testing::run_to_summary(kColumn, "geostatic_local_damping",
                                         kLocalInsteadOfViscous);
  ASSERT_FALSE(testing::has_effect(s, "velocity_damping"));
  const auto& v = s[keys::kValidation];
  EXPECT_LT(v[keys::validation::kSigmaYyMaxRelativeError].get<double>(), 0.03);
  EXPECT_LT(v[keys::validation::kLateralRatioRelativeError].get<double>(), 0.05);
  const auto& stages = s[keys::kStages];
  ASSERT_EQ(stages.size(), 1u);
  const auto& stage = stages[0];
  EXPECT_EQ(stage[keys::stage::kKind], keys::stage::kind::kQuasiStatic);
  EXPECT_EQ(stage[keys::stage::kDamping][keys::stage::damping::kKind],
            keys::stage::damping::kLocal);
  // Itasca's ratio.target is 1e-4 for its own measure; ours is a mean over the particles
  // (eq. 15a.2), held to the scene's target 1e-3 and measured 1.8e-5 at the end of 0.6 s.
  EXPECT_LT(stage[keys::stage::kEndRatio].get<double>(), 1e-4);
  EXPECT_TRUE(stage[keys::stage::kBelowTarget].get<bool>());
}

// Elastic settlement of the top at 2 g: ∫ ρ g (H − y)/M dy = ρ g H²/(2M),
// M = E(1 − ν)/((1 + ν)(1 − 2ν)), the column's E = 5 MPa, ν = 0.3, ρ = 2000 kg/m³, H = 1 m.
TEST(LocalDamping, AStagedLoadReachesTheStateOfASlowRamp) {
  const double M = 5.0e6 * 0.7 / (1.3 * 0.4);
  const double settlement_2g = 2000.0 * 2.0 * 9.81 * 1.0 / (2.0 * M);
  const std::string common = std::string(kLocalInsteadOfViscous) + " --set time.end=1.2";
  // Settled at 1 g, then 2 g within 1 ms at 0.3 s and held (a staged load) ...
  const auto staged =
      testing::run_to_summary(kColumn, "geostatic_staged",
                              common + " --set gravity.schedule=[[0.0,1.0],[0.3,1.0],[0.301,2.0]]");
  // ... against 1 g to 2 g over 0.6 s, 13 of the column's first periods (≈ 0.046 s).
  const auto ramped =
      testing::run_to_summary(kColumn, "geostatic_ramped",
                              common + " --set gravity.schedule=[[0.0,1.0],[0.3,1.0],[0.9,2.0]]");
  // The ramp is held to the scene's acceptance (3 % at every interior particle); the step's
  // shock leaves a particle-scale residue there (measured 4.1 % at the worst particle, 1.4 % in
  // L2, against 2.5 % and 0.8 % for the ramp), so the staged load is held to it in L2.
  EXPECT_LT(ramped[keys::kValidation][keys::validation::kSigmaYyMaxRelativeError].get<double>(),
            0.03);
  for (const auto* s : {&staged, &ramped}) {
    const auto& v = (*s)[keys::kValidation];
    EXPECT_LT(v[keys::validation::kSigmaYyL2RelativeError].get<double>(), 0.03);
    EXPECT_LT(v[keys::validation::kLateralRatioRelativeError].get<double>(), 0.05);
    EXPECT_NEAR(v["top_settlement_m"].get<double>(), settlement_2g, 0.05 * settlement_2g);
  }
  EXPECT_NEAR(staged[keys::kValidation]["top_settlement_m"].get<double>(),
              ramped[keys::kValidation]["top_settlement_m"].get<double>(), 0.01 * settlement_2g);
}

// The largest value of series.csv's column `name` over t in (from, to].
double largest_over(const fs::path& out, const std::string& name, double from, double to) {
  std::ifstream in(out / contract::kSeriesCsv);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  for (std::stringstream h(line); std::getline(h, line, ',');) {
    header.push_back(line.substr(0, line.find('[')));
  }
  const auto column = static_cast<std::size_t>(std::find(header.begin(), header.end(), name) -
                                               header.begin());
  EXPECT_LT(column, header.size()) << name;
  double largest = -1.0;
  while (std::getline(in, line)) {
    std::vector<double> row;
    for (std::stringstream r(line); std::getline(r, line, ',');) row.push_back(std::stod(line));
    if (row[0] > from && row[0] <= to && column < row.size()) largest = std::max(largest, row[column]);
  }
  return largest;
}

// 1 g to 2 g over 20 ms (0.43 of the column's first period) on the Wendland kernel, which holds
// the compressed lattice over the long holds (docs/method.md §2a), series every 1 ms.
TEST(LocalDamping, ALoadAdvancedInEquilibriumRisesThroughBalancedStates) {
  const std::string common =
      std::string(kLocalInsteadOfViscous) +
      " --set time.end=0.6 --set time.series_interval=0.001 --set sph.kernel=wendland_c2"
      " --set sph.h_over_dx=1.5 --set gravity.schedule=[[0.0,1.0],[0.3,1.0],[0.32,2.0]]";
  const auto fast = testing::scratch_dir("geostatic_fast_schedule");
  const auto held = testing::scratch_dir("geostatic_fast_equilibrium");
  for (const auto& [out, advance] : {std::pair{fast, "schedule"}, std::pair{held, "equilibrium"}}) {
    const auto r = testing::run_sphwall("run " + kColumn.string() + " -o " + out.string() +
                                        " --quiet " + common +
                                        " --set local_damping.advance=" + advance);
    ASSERT_EQ(r.exit_code, contract::kOk) << r.output;
  }
  // At the schedule's rate the ramp's rows are far from balance (measured R up to 0.37). Held,
  // each step that advances adds at most its own increment of load, ġΔt/g ≈ 0.005 at this Δt
  // (about 1e-4 s), to a state balanced to the target 1e-3: measured 0.0066 at most.
  const double r_fast = largest_over(fast, contract::column::kUnbalancedForceRatio, 0.3, 0.32);
  const double r_held = largest_over(held, contract::column::kUnbalancedForceRatio, 0.3, 0.32);
  EXPECT_GT(r_fast, 0.1);
  EXPECT_LT(r_held, 1e-3 + 0.01);
  EXPECT_GT(largest_over(held, contract::column::kHeldTime, 0.3, 0.32), 0.0);
  // Both end at the elastic settlement of 2 g (within the scene's 5 %), and at the same state.
  const double M = 5.0e6 * 0.7 / (1.3 * 0.4);
  const double settlement_2g = 2000.0 * 2.0 * 9.81 * 1.0 / (2.0 * M);
  const auto s_fast = testing::read_summary(fast), s_held = testing::read_summary(held);
  const double top_fast = s_fast[keys::kValidation]["top_settlement_m"].get<double>();
  const double top_held = s_held[keys::kValidation]["top_settlement_m"].get<double>();
  EXPECT_NEAR(top_held, settlement_2g, 0.05 * settlement_2g);
  EXPECT_NEAR(top_held, top_fast, 0.01 * settlement_2g);
  // summary.json says how the stage advanced and what its holds took.
  const auto& ramp = s_held[keys::kStages][1];
  EXPECT_EQ(ramp[keys::stage::kAdvance], keys::stage::advance::kEquilibrium);
  EXPECT_GT(ramp[keys::stage::kHeldTime].get<double>(), 0.0);
  EXPECT_EQ(ramp[keys::stage::kHoldsLetGo].get<int>(), 0);
  EXPECT_EQ(s_fast[keys::kStages][1][keys::stage::kAdvance], keys::stage::advance::kSchedule);
  // And the report's load stages say it, with the held time of each piece.
  const auto report = testing::run_sphwall("report " + held.string());
  ASSERT_EQ(report.exit_code, contract::kOk) << report.output;
  std::ifstream page(held / contract::kReport);
  const std::string html((std::istreambuf_iterator<char>(page)), std::istreambuf_iterator<char>());
  EXPECT_NE(html.find("in equilibrium: held while R &gt; 0.001 (eq. 15a.3)"), std::string::npos);
  EXPECT_NE(html.find("step time its holds took"), std::string::npos);
}

// A state that cannot balance: the block on the incline with μ = 0.1 < tan θ = 0.3 accelerates
// (its unbalanced force (sin θ − μ cos θ) M g, R ≈ 0.19). Advanced in equilibrium, its first
// hold lasts hold_limit (0.05 s of step time) and is let go; the load then follows the schedule
// until R is back within the target, which it never is, so no other hold begins and the run
// reaches its end.
TEST(LocalDamping, AStateThatCannotBalanceIsLetGoOnceAndTheRunGoesOn) {
  const auto s = testing::run_to_summary(
      kIncline, "incline_unbalanced",
      "--set local_damping.until=1.0 --set local_damping.advance=equilibrium"
      " --set local_damping.hold_limit=0.05 --set walls.block.base_friction=0.1");
  const auto& stage = s[keys::kStages][0];
  EXPECT_EQ(stage[keys::stage::kHoldsLetGo].get<int>(), 1);
  EXPECT_NEAR(stage[keys::stage::kHeldTime].get<double>(), 0.05, 1e-4);
  EXPECT_GT(stage[keys::stage::kEndRatio].get<double>(), 0.1);
  EXPECT_NEAR(stage[keys::stage::kEndTime].get<double>(), 1.0, 1e-9);
}

// A state whose forces balance on average and which still moves: the block sliding down the
// incline at μ = tan θ keeps its 0.5 m/s (M dv/dt = 0). Its base contact's springs keep R
// between 0.2 and 0.45 (measured), so the ratio's criterion is set out of the way (target 1):
// by R alone (eq. 15a.3) its load is never held. With a wall speed target of 0.1 m/s
// (eq. 15a.5) the first hold begins at once; as nothing slows the block it lasts hold_limit
// (0.05 s of step time) and is let go, as a state that cannot balance is.
TEST(LocalDamping, AWallSlidingSteadilyIsHeldByItsSpeedNotByTheRatio) {
  const std::string stage =
      "--set local_damping.until=1.0 --set local_damping.advance=equilibrium"
      " --set local_damping.hold_limit=0.05 --set local_damping.ratio_target=1.0";
  const auto by_ratio = testing::run_to_summary(kIncline, "incline_balanced_by_ratio", stage);
  const auto by_speed = testing::run_to_summary(
      kIncline, "incline_balanced_by_speed", stage + " --set local_damping.wall_speed_target=0.1");
  const auto& ratio_stage = by_ratio[keys::kStages][0];
  const auto& speed_stage = by_speed[keys::kStages][0];
  EXPECT_LT(ratio_stage[keys::stage::kEndRatio].get<double>(), 1.0);
  EXPECT_EQ(ratio_stage[keys::stage::kHeldTime].get<double>(), 0.0);
  EXPECT_FALSE(ratio_stage.contains(keys::stage::kWallSpeedTarget));
  EXPECT_EQ(speed_stage[keys::stage::kWallSpeedTarget].get<double>(), 0.1);
  EXPECT_EQ(speed_stage[keys::stage::kHoldsLetGo].get<int>(), 1);
  EXPECT_NEAR(speed_stage[keys::stage::kHeldTime].get<double>(), 0.05, 1e-4);
  // Held or not, the block keeps its speed: the hold stands the clock still, not the block.
  EXPECT_NEAR(speed_along_incline(by_speed), 0.5, 0.005);
}

// Mass scaling (eq. 15a.4): a rigid block released onto an elastic layer
// (tests/scenes/block_on_elastic_layer.toml) settles to the equilibrium q D / M, which no inertia
// changes; with β = 4 every period, and the stable step with it, is √β = 2 times longer, so
// over twice the simulated time the stage takes the same number of steps. Measured: 3.72920 /
// 3.72918 mm in 3,061 steps each, R 3.1e-7 / 1.3e-7 at the end.
TEST(LocalDamping, MassScalingLeavesTheEquilibriumWhereItWasAndLengthensTheStepByRootBeta) {
  const fs::path layer = testing::source_dir() / "tests" / "scenes" / "block_on_elastic_layer.toml";
  const auto plain = testing::run_to_summary(layer, "layer_unscaled", "");
  const auto scaled = testing::run_to_summary(
      layer, "layer_mass_scaled",
      "--set local_damping.mass_scale=4 --set time.end=3.0 --set local_damping.until=3.0");
  const double s1 = plain[keys::kWall][keys::wall::kFinalDisplacementY].get<double>();
  const double s4 = scaled[keys::kWall][keys::wall::kFinalDisplacementY].get<double>();
  EXPECT_NEAR(s4, s1, 1e-3 * std::abs(s1));
  const double steps1 = plain[keys::kSteps].get<double>();
  const double steps4 = scaled[keys::kSteps].get<double>();
  EXPECT_NEAR(steps4, steps1, 0.05 * steps1);
  const auto& stage = scaled[keys::kStages].back();
  EXPECT_EQ(stage[keys::stage::kMassScale].get<double>(), 4.0);
  EXPECT_LT(stage[keys::stage::kEndRatio].get<double>(), 1e-3);
}

}  // namespace
}  // namespace sphwall
