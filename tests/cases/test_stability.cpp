// Stability suite (label "stability"): coarse, short versions of the hard cases, each run with
// every health check on (solver/health_checks.hpp: a failed check ends the run with exit
// 3 and status "numerical_failure") and checked against a physical bound.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "contract/run_folder.hpp"
#include "run/checkpoint_file.hpp"
#include "run_command.hpp"
#include "run_folder_compare.hpp"
#include "summary_file.hpp"

namespace sphwall {
namespace {

namespace keys = contract::summary;
using testing::has_effect;
using testing::has_term;
using testing::read_summary;

nlohmann::json run_healthy(const std::string& scene, const std::string& name,
                           const std::string& sets) {
  // Exit 3 would name the failed health check.
  auto s =
      testing::run_to_summary(testing::source_dir() / "cases" / scene, "stability/" + name, sets);
  EXPECT_EQ(s[keys::kStatus], keys::status::kCompleted);
  return s;
}

// Rigid-body equilibrium of a wall at rest: the base carries the weight M g(t) plus the
// soil's downward load, and the friction the soil's horizontal thrust, below μ N.
void expect_wall_in_equilibrium(const nlohmann::json& wall, double g, double mu) {
  const double weight = wall[keys::wall::kMass].get<double>() * g;
  const double normal = wall[keys::wall::kFinalBaseNormal];
  const double friction = wall[keys::wall::kFinalBaseFriction];
  const double thrust_x = wall[keys::wall::kFinalThrustX];
  EXPECT_NEAR(normal, weight - wall[keys::wall::kFinalThrustY].get<double>(), 0.01 * normal);
  EXPECT_NEAR(friction, -thrust_x, 0.02 * std::abs(thrust_x) + 0.001 * normal);
  EXPECT_LE(std::abs(friction), mu * normal * 1.001);
  EXPECT_LT(std::abs(wall[keys::wall::kFinalVelocityX].get<double>()), 1e-3);
}

// The potential energy the soil has given up from its initial to its final state, counted at
// the largest g of the schedule: g_max Σ m_i (y_i0 − y_i) over the soil particles of the run's
// last checkpoint (written at its end).
double potential_energy_released(const std::filesystem::path& out, double g_max) {
  const CheckpointData c = read_checkpoint(out / "checkpoint.h5");
  const auto soil = static_cast<std::size_t>(c.array("particles/counts", 2)[0]);
  const auto& x = c.array("particles/position");
  const auto& x0 = c.array("particles/initial_position");
  const auto& m = c.array("particles/mass");
  double released = 0.0;
  for (std::size_t i = 0; i < soil; ++i) released += m[i] * g_max * (x0[2 * i + 1] - x[2 * i + 1]);
  return released;
}

// The default case, the cohesive (c = 23.9 kPa) 14 m slope behind the μ = 0.3 wall, gravity
// ramped 1 g → 3 g, at dx = 0.5 m (580 soil particles). Cohesion brings in the artificial
// stress. Bounds: the failed slope comes to rest (kinetic energy below 0.1 % of its peak); the
// wall ends in equilibrium on its base; and energy is not created: the kinetic energy can at
// no time exceed the potential energy the soil has given up until then, at most what it has
// given up by the end (the slide ends at rest, lower than it started; gravity's work counted
// at 3 g bounds it while g ramps up; the elastic energy of the initial K0 state, 1.6e4 J/m,
// is under 1 % of it). Measured: peak 1.74e5 J/m against 4.41e6 J/m released (3.9 %); the
// bound this replaces, the whole soil falling 14 m at 3 g (7.9e7 J/m), was 455 times the peak.
TEST(Stability, CohesiveSlopeUnderTheThreeGRamp) {
  const auto s = run_healthy("slope_failure/ramp_3g.toml", "ramp_3g", "--set sph.dx=0.5");
  EXPECT_TRUE(has_term(s, "artificial_stress"));
  const double peak = s["health"]["peak_kinetic_energy"];
  const double released = potential_energy_released(
      std::filesystem::path(SPHWALL_TEST_OUTPUT_DIR) / "stability" / "ramp_3g", 3.0 * 9.81);
  EXPECT_LT(peak, released);
  EXPECT_GT(peak, 0.0);
  EXPECT_GT(s[keys::kHealth][keys::health::kMinPairDistanceOverDx].get<double>(), 0.1);
  expect_wall_in_equilibrium(s[keys::kWall], 3.0 * 9.81, 0.3);
}

// Dilatancy to a critical state (docs/method.md §8b) on the hard case it exists for: the column
// collapse with ψ = 15° (its sand has φ = 21.9°) at dx = 4 mm, 1,250 particles. Without a
// cut-off the sheared sand dilates without bound (measured: ε_v^p up to 1.02, ρ down to 27 % of
// ρ0) until a particle leaves the domain (exit 3 at t = 0.46 s). With e_0 = 0.6, e_max = 0.7,
// ε_v,max = ln(1.7/1.6) = 0.06062 (eq. 8b.1): the run completes, the most sheared particles
// reach the limit and none passes it, to round-off. The density is not bounded by the cut-off
// alone: where the collapsing front spreads the soil separates at the tension apex (§8), and
// the continuity equation thins it without plastic dilation (measured: ρ ≥ 0.57 ρ0, the bound
// of dilation 0.94 ρ0; docs/validation.md, "Dilatancy to a critical state").
TEST(Stability, DilatancyCutoffBoundsTheDilationOfACollapsingColumn) {
  const std::string sets =
      "--set sph.dx=0.004 --set materials.bars.dilatancy_angle=15.0 "
      "--set materials.bars.initial_void_ratio=0.6 --set materials.bars.maximum_void_ratio=0.7";
  run_healthy("validation/column_collapse.toml", "dilatant_column", sets);
  const CheckpointData c = read_checkpoint(std::filesystem::path(SPHWALL_TEST_OUTPUT_DIR) /
                                           "stability" / "dilatant_column" / "checkpoint.h5");
  const auto soil = static_cast<std::size_t>(c.array("particles/counts", 2)[0]);
  const auto& state = c.array("particles/material_state", 2 * soil);  // (ε_p, ε_v^p) each
  const auto& density = c.array("particles/density");
  const double limit = std::log(1.7 / 1.6);
  double largest = 0.0, loosest = 1e30;
  for (std::size_t i = 0; i < soil; ++i) {
    largest = std::max(largest, state[2 * i + 1]);
    loosest = std::min(loosest, density[i]);
  }
  EXPECT_LE(largest, limit * (1.0 + 1e-12));
  EXPECT_GE(largest, limit * (1.0 - 1e-12));  // reached: the band shears past it
  EXPECT_GT(loosest, 0.5 * 2040.0);
}

// μ = 0.1: the 3 g slope pushes the wall metres along its base (design checks say it must
// slide: F_s < 1) without overturning, and it comes to rest in equilibrium. Run to 9 s, not
// the case's 6.5 s: at this dx and C = 0.2 the slope slips once more after the wall stopped
// (5.8 s; the soil's kinetic energy 1.7 kJ/m at 6.5 s, the wall at 0.03 m/s), and is at rest
// by 9 s (friction = thrust within 0.4 %); at C = 0.1 and 0.4 it is at rest by 6.5 s.
TEST(Stability, LowFrictionWallSlidesAndComesToRest) {
  const auto s = run_healthy("slope_failure/ramp_3g_mu010.toml", "ramp_3g_mu010",
                             "--set sph.dx=0.5 --set time.end=9.0");
  const auto& wall = s[keys::kWall];
  EXPECT_GT(wall[keys::wall::kFinalDisplacementX].get<double>(), 1.0);
  EXPECT_LT(std::abs(wall[keys::wall::kMaxAbsTilt].get<double>()), 5.0);
  const auto& simulated = s[keys::kDesignChecks][keys::design::kSimulated];
  EXPECT_TRUE(simulated[keys::design::simulated::kSlid].get<bool>());
  expect_wall_in_equilibrium(wall, 3.0 * 9.81, 0.1);
}

// A tall column, a = H0/L0 = 0.2/0.05 = 4, at dx = 5 mm (400 particles). Lube et al. (2005)
// give (L∞ − L0)/L0 ≈ 1.9 a^(2/3) = 4.79 for a > 1.8 (sand, φ ≈ 30°); the φ = 21.9° continuum
// may run further (as at a = 0.5), so the bound is 0.7 to 1.5 times that. It must come to rest
// and end far lower than it started.
TEST(Stability, TallColumnCollapse) {
  const auto s = run_healthy(
      "validation/column_collapse.toml", "tall_column",
      "--set sph.dx=0.005 --set regions.column.polygon=[[0.0,0.0],[0.05,0.0],[0.05,0.2],[0.0,0.2]]"
      " --set boundaries.tank.polyline=[[0.0,0.3],[0.0,0.0],[0.6,0.0]]"
      " --set domain.max=[0.62,0.32] --set time.end=0.7");
  const auto& v = s[keys::kValidation];
  EXPECT_DOUBLE_EQ(v["aspect_ratio"].get<double>(), 4.0);
  const double lube = 1.9 * std::pow(4.0, 2.0 / 3.0);
  EXPECT_GT(v[keys::validation::kNormalisedRunoutThick].get<double>(), 0.7 * lube);
  EXPECT_LT(v[keys::validation::kNormalisedRunoutThick].get<double>(), 1.5 * lube);
  EXPECT_LT(v["final_height_m"].get<double>(), 0.5 * 0.2);
  EXPECT_LT(v["kinetic_energy_final_over_peak"].get<double>(), 1e-3);
}

// An elastic column started in its geostatic state (σyy = −ρ g (H − y), K0 = ν/(1 − ν)) and
// held for 10 s with no damping but the artificial viscosity: it must not creep. No particle
// may move by more than 0.1 dx; the kinetic energy (every 0.01 s) never exceeds 1 % of the
// column's elastic strain energy ρ² g² H³ / (6 M) (per unit thickness, width 1 m; measured
// 0.8 %, the lattice's first adjustment next to the walls), and its ringing decays: the
// largest value of the last second is below that of the second second (measured 0.021 vs 0.033).
TEST(Stability, GeostaticColumnDoesNotCreepInTenSeconds) {
  const double dx = 0.1;
  const auto s =
      run_healthy("verification/geostatic_column.toml", "geostatic_10s",
                  "--set sph.dx=0.1 --set initial_stress.method=k0"
                  " --set effects=[\\\"gravity\\\",\\\"artificial_viscosity\\\"] --set time.end=10"
                  " --set time.output_interval=1.0 --set time.series_interval=0.01");
  EXPECT_DOUBLE_EQ(s[keys::kSimulatedTime].get<double>(), 10.0);
  EXPECT_LT(s[keys::kHealth][keys::health::kFinalMaxDisplacement].get<double>(), 0.1 * dx);
  const double e = 5.0e6, nu = 0.3, rho = 2000.0, g = 9.81, h = 1.0;
  const double m = e * (1 - nu) / ((1 + nu) * (1 - 2 * nu));
  const double strain_energy = rho * rho * g * g * h * h * h / (6.0 * m);
  const auto ke = testing::series_dataset(std::filesystem::path(SPHWALL_TEST_OUTPUT_DIR) /
                                              "stability" / "geostatic_10s" / contract::kSeriesHdf5,
                                          contract::column::kKineticEnergy);
  ASSERT_GT(ke.size(), 1000u);  // rows every 0.01 s
  EXPECT_LT(*std::max_element(ke.begin(), ke.end()), 1e-2 * strain_energy);
  const double second = *std::max_element(ke.begin() + 100, ke.begin() + 200);
  const double last = *std::max_element(ke.end() - 100, ke.end());
  EXPECT_LT(last, second);
}

// The largest Courant number the parameter table allows (time.cfl ≤ 1, 1.87 times below the
// leapfrog's linear limit: docs/performance.md, "The time step") on the column collapse at dx = 8 mm: the
// run stays healthy, comes to rest and deposits as at C = 0.2.
TEST(Stability, LargestAllowedCflNumber) {
  const std::string sets = "--set sph.dx=0.008";
  const auto s =
      run_healthy("validation/column_collapse.toml", "cfl_max", sets + " --set time.cfl=1.0");
  const auto ref =
      run_healthy("validation/column_collapse.toml", "cfl_ref", sets + " --set time.cfl=0.2");
  EXPECT_LT(s[keys::kSteps].get<double>(), 0.22 * ref[keys::kSteps].get<double>());
  const auto& v = s[keys::kValidation];
  const auto& r = ref[keys::kValidation];
  EXPECT_LT(v["kinetic_energy_final_over_peak"].get<double>(), 1e-3);
  EXPECT_NEAR(v[keys::validation::kNormalisedRunoutThick].get<double>(),
              r[keys::validation::kNormalisedRunoutThick].get<double>(), 0.15);
  EXPECT_NEAR(v["final_height_m"].get<double>(), r["final_height_m"].get<double>(), 2 * 0.008);
}

}  // namespace
}  // namespace sphwall
