// The order in Δt of the step (docs/method.md §16): the kick–drift–kick leapfrog is second order
// (Hairer, Lubich & Wanner, Geometric Numerical Integration, 2006, §I.1.4) for forces of the
// positions alone; a velocity-dependent force taken at the half step's velocity makes it first
// order, and the predicted velocity of eq. 16.1 makes it second order again.
// The case: the column collapse of cases/validation at dx = 8 mm, its soil given a cohesion that
// keeps it elastic (so no return mapping enters), with its artificial viscosity, to t = 0.15 s.
// The error of a Courant number C is the RMS distance of every soil particle (by its soil_id)
// from where the run at C/2 puts it; the observed order is log2 of the ratio of two such errors.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "model/catalogue.hpp"
#include "model/scene_loader.hpp"
#include "run_command.hpp"
#include "solver/simulation.hpp"

namespace sphwall {
namespace {

constexpr double kEndTime = 0.15;

// The soil's positions at kEndTime, indexed by soil_id.
std::vector<Vec2> positions_at_end(double cfl, const std::string& viscosity_velocity) {
  const Catalogue catalogue;
  const std::vector<std::string> overrides = {
      "sph.dx=0.008", "materials.bars.cohesion=1e6", "time.cfl=" + std::to_string(cfl),
      "artificial_viscosity.velocity=\"" + viscosity_velocity + "\""};
  auto sim = make_simulation(load_scene(testing::source_dir() / "cases" / "validation" /
                                            "column_collapse.toml",
                                        overrides, catalogue.parameters()),
                             catalogue);
  sim->loop->initialise();
  while (sim->loop->time() < kEndTime) sim->loop->step(kEndTime - sim->loop->time());
  const ParticleSet& p = sim->particles;
  std::vector<Vec2> out(p.soil_count());
  for (std::size_t i = 0; i < p.soil_count(); ++i) out[p.soil_id[i]] = p.position[i];
  return out;
}

double rms_distance(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  double sum = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) sum += (a[i] - b[i]).squaredNorm();
  return std::sqrt(sum / static_cast<double>(a.size()));
}

// The observed order over C = 0.2, 0.1, 0.05 (errors against 0.1 and 0.05).
double observed_order(const std::string& viscosity_velocity) {
  const auto coarse = positions_at_end(0.2, viscosity_velocity);
  const auto middle = positions_at_end(0.1, viscosity_velocity);
  const auto fine = positions_at_end(0.05, viscosity_velocity);
  return std::log2(rms_distance(coarse, middle) / rms_distance(middle, fine));
}

TEST(TimeStepOrder, ThePredictedVelocityMakesTheViscousStepSecondOrder) {
  // Measured: 1.96 with the predicted velocity, 1.23 with the half step's (docs/performance.md, "The time
  // step"); the leapfrog's order is 2, a lagged force's 1.
  EXPECT_GT(observed_order("predicted"), 1.8);
  EXPECT_LT(observed_order("half_step"), 1.5);
}

}  // namespace
}  // namespace sphwall
