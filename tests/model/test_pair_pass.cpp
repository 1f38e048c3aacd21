// The pair pass (src/model/terms/pair_pass.hpp) and the pair sums it runs (docs/method.md §3–5).
// - Fusion: a PairPass of two terms gives bit for bit what the two terms give as separate
//   passes in the same order (each term keeps its own sums; the first sets, the second adds),
//   on the backfill against the wall (tests/scenes/backfill_wall.toml: dummy boundaries, the
//   wall's band) with scrambled velocities and stresses so that every term has work to do.
// - Consistency, on a block of the dx lattice (tests/scenes/lattice_block.toml): the SPH sums
//   of a uniform field vanish where the kernel's support is full and symmetric. Uniform stress
//   at rest: Σ_j m_j (σ/ρ² + σ/ρ²)·∇W_ij = 2 (m σ/ρ²)·Σ_j ∇W_ij = 0 (∇W is odd); a rigid
//   translation: v_i − v_j = 0; a rigid rotation: v_i − v_j ⟂ x_ij, so dρ/dt = 0 at every
//   particle, ε̇ = 0 inside and the spin is the continuum's ½(∂v_x/∂y − ∂v_y/∂x) = −Ω.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "model/catalogue.hpp"
#include "model/scene_loader.hpp"
#include "model/terms/artificial_viscosity.hpp"
#include "model/terms/continuity.hpp"
#include "model/terms/pair_pass.hpp"
#include "model/terms/soil_pair_passes.hpp"
#include "model/terms/strain_rate.hpp"
#include "model/terms/stress_divergence.hpp"
#include "run_command.hpp"
#include "solver/simulation.hpp"

namespace sphwall {
namespace {

std::unique_ptr<Simulation> simulation(const std::string& scene) {
  const Catalogue catalogue;
  auto sim = make_simulation(
      load_scene(testing::source_dir() / "tests" / "scenes" / scene, {}, catalogue.parameters()),
      catalogue);
  sim->loop->initialise();
  return sim;
}

// A step context on the simulation's neighbour rows, the dummies' pair velocities filled by its
// Prepare phase, and the velocities predicted as the solver does (eq. 16.1).
struct Context {
  std::vector<Vec2> pair_velocity, pair_acceleration, predicted, pair_predicted;
  StepContext ctx;
  explicit Context(Simulation& sim)
      : pair_velocity(sim.loop->neighbours().boundary.total(), Vec2::Zero()),
        pair_acceleration(pair_velocity.size(), Vec2::Zero()),
        pair_predicted(pair_velocity.size(), Vec2::Zero()),
        ctx{sim.particles,     sim.loop->neighbours(), sim.loop->kernel(), pair_velocity,
            pair_acceleration, sim.loop->time(),       sim.loop->last_dt()} {
    const ParticleSet& p = sim.particles;
    for (std::size_t i = 0; i < p.soil_count(); ++i) {
      predicted.push_back(p.velocity[i] + 0.5 * ctx.dt * p.acceleration[i]);
    }
    ctx.predicted_velocity = &predicted;
    ctx.boundary_pair_predicted_velocity = &pair_predicted;
    for (auto& e : sim.loop->effects()) {
      if (e.effect->capabilities().uses(Phase::Prepare)) e.effect->prepare(ctx);
    }
  }
};

TEST(PairPass, TwoTermsInOnePassAreBitForBitTwoPasses) {
  auto sim = simulation("backfill_wall.toml");
  for (int n = 0; n < 20; ++n) sim->loop->step(1.0);
  ParticleSet& p = sim->particles;
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (std::size_t i = 0; i < p.soil_count(); ++i) {
    p.velocity[i] += 0.5 * Vec2(unit(random), unit(random));  // m/s: many approaching pairs
    Mat2 ds;
    ds << unit(random), unit(random), 0.0, unit(random);
    ds(1, 0) = ds(0, 1);
    p.stress[i].plane += 5e3 * ds;  // Pa
  }
  Context c(*sim);
  const std::size_t n = p.soil_count();
  ASSERT_GT(n, 100u);
  ASSERT_GT(c.ctx.neighbours.boundary.total(), 0u);

  const ArtificialViscosity viscosity = artificial_viscosity(sim->scene);
  PairPass<StressDivergence, ArtificialViscosity>(Phase::Forces, false, {}, viscosity)
      .forces(c.ctx);
  const std::vector<Vec2> fused(p.acceleration.begin(), p.acceleration.begin() + n);
  PairPass<StressDivergence>(Phase::Forces, false, {}).forces(c.ctx);
  const std::vector<Vec2> stress_only(p.acceleration.begin(), p.acceleration.begin() + n);
  PairPass<ArtificialViscosity>(Phase::Forces, false, viscosity).forces(c.ctx);
  std::size_t differing = 0, viscous = 0;
  for (std::size_t i = 0; i < n; ++i) {
    differing += fused[i] == p.acceleration[i] ? 0 : 1;
    viscous += stress_only[i] == p.acceleration[i] ? 0 : 1;
  }
  EXPECT_EQ(differing, 0u);
  EXPECT_GT(viscous, n / 2);  // the viscosity took part

  PairPass<Continuity, StrainRate>(Phase::Rates, false, {}, {}).rates(c.ctx);
  const std::vector<double> rho_rate(p.density_rate.begin(), p.density_rate.begin() + n);
  const std::vector<Mat2> strain(p.strain_rate.begin(), p.strain_rate.begin() + n);
  const std::vector<double> spin(p.spin.begin(), p.spin.begin() + n);
  for (std::size_t i = 0; i < n; ++i) {  // so that the separate passes must set them again
    p.density_rate[i] = p.spin[i] = std::nan("");
    p.strain_rate[i].setConstant(std::nan(""));
  }
  PairPass<Continuity>(Phase::Rates, false, {}).rates(c.ctx);
  PairPass<StrainRate>(Phase::Rates, false, {}).rates(c.ctx);
  differing = 0;
  std::size_t nonzero = 0;
  for (std::size_t i = 0; i < n; ++i) {
    differing +=
        rho_rate[i] == p.density_rate[i] && strain[i] == p.strain_rate[i] && spin[i] == p.spin[i]
            ? 0
            : 1;
    nonzero += rho_rate[i] != 0.0 && spin[i] != 0.0 ? 1 : 0;
  }
  EXPECT_EQ(differing, 0u);
  EXPECT_EQ(nonzero, n);
}

// Particles whose whole support (2h) lies inside the block.
bool interior(const Vec2& x, double support) {
  return x.x() > support && x.x() < 1.0 - support && x.y() > support && x.y() < 1.0 - support;
}

TEST(PairPass, UniformStressAtRestExertsNoForceInside) {
  auto sim = simulation("lattice_block.toml");
  ParticleSet& p = sim->particles;
  Mat2 sigma;
  sigma << -1.0e4, 5.0e3, 5.0e3, -3.0e4;  // Pa
  for (std::size_t i = 0; i < p.soil_count(); ++i) p.stress[i].plane = sigma;
  Context c(*sim);
  PairPass<StressDivergence>(Phase::Forces, false, {}).forces(c.ctx);
  const double h = sim->loop->kernel().smoothing_length();
  const double rho = p.density[0];
  // Each pair's term is of order 2 |σ|/(ρ h) · (m/ρ)|∇W| h; the sum of ~20 of them cancels to
  // round-off (measured 7e-13 m/s² against a scale of 500 m/s²; 280 m/s² at the edges).
  const double scale = 2.0 * sigma.norm() / (rho * h);
  std::size_t inside = 0;
  double edge = 0.0;
  for (std::size_t i = 0; i < p.soil_count(); ++i) {
    if (interior(p.position[i], 2.0 * h)) {
      EXPECT_LT(p.acceleration[i].norm(), 1e-12 * scale) << i;
      ++inside;
    } else {
      edge = std::max(edge, p.acceleration[i].norm());
    }
  }
  EXPECT_GT(inside, 150u);
  EXPECT_GT(edge, 0.1 * scale);  // truncated supports at the edges do not cancel
}

TEST(PairPass, RigidMotionHasNoDensityRateNorStrainRate) {
  auto sim = simulation("lattice_block.toml");
  ParticleSet& p = sim->particles;
  const double h = sim->loop->kernel().smoothing_length();
  const std::size_t n = p.soil_count();
  PairPass<Continuity, StrainRate> rates(Phase::Rates, false, {}, {});

  for (std::size_t i = 0; i < n; ++i) p.velocity[i] = Vec2(0.3, -0.7);
  {
    Context c(*sim);
    rates.rates(c.ctx);
  }
  for (std::size_t i = 0; i < n; ++i) {
    EXPECT_EQ(p.density_rate[i], 0.0) << i;
    EXPECT_EQ(p.strain_rate[i], Mat2::Zero()) << i;
    EXPECT_EQ(p.spin[i], 0.0) << i;
  }

  const double omega = 2.0;  // rad/s, counter-clockwise about the block's centre
  const Vec2 centre(0.5, 0.5);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 r = p.position[i] - centre;
    p.velocity[i] = omega * Vec2(-r.y(), r.x());
  }
  {
    Context c(*sim);
    rates.rates(c.ctx);
  }
  // |dρ/dt| of a strain rate of order Ω; measured: |dρ/dt| ≤ 7e-13 of 4000 kg/m³/s, |ε̇| ≤ 3e-15
  // of Ω = 2 /s inside.
  const double scale = omega * p.density[0];
  // On the lattice the spin is −Ω A_xx with A_xx = −Σ_j dx² (Δx_j)² W'(r_j)/r_j, the SPH
  // gradient of x: 1 in the continuum limit, here summed from the cubic spline of docs/method.md
  // §2 (Monaghan & Lattanzio 1985) over the lattice offsets inside the support (1.0105). The
  // rows hold W'/r in single precision (core/neighbour_grid.hpp): agreement to 1e-6, measured
  // 2e-8.
  const double dx = sim->scene.dx;
  double a_xx = 0.0;
  for (int a = -3; a <= 3; ++a) {
    for (int b = -3; b <= 3; ++b) {
      const double r = dx * std::hypot(a, b), q = r / h;
      if (r == 0.0 || q >= 2.0) continue;
      const double alpha = 15.0 / (7.0 * std::numbers::pi * h * h);
      const double dw_dq =
          q < 1.0 ? alpha * (-2.0 * q + 1.5 * q * q) : -0.5 * alpha * (2 - q) * (2 - q);
      a_xx -= dx * dx * (a * dx) * (a * dx) * dw_dq / h / r;
    }
  }
  EXPECT_NEAR(a_xx, 1.0, 0.02);
  std::size_t inside = 0;
  for (std::size_t i = 0; i < n; ++i) {
    EXPECT_LT(std::abs(p.density_rate[i]), 1e-12 * scale) << i;
    if (!interior(p.position[i], 2.0 * h)) continue;
    ++inside;
    EXPECT_LT(p.strain_rate[i].norm(), 1e-12 * omega) << i;
    EXPECT_NEAR(p.spin[i] / -omega, a_xx, 1e-6) << i;
  }
  EXPECT_GT(inside, 150u);
}

// The reason of each term of a fused pass, read back from the pass's reason as
// soil_pair_passes.cpp writes it (the artificial stress's own contains "; ").
TEST(TermReason, EachTermOfAFusedPassGetsItsOwnPart) {
  const std::string name = "stress_divergence+artificial_viscosity+artificial_stress";
  const std::string reason =
      "core; artificial_viscosity listed in effects; artificial_stress implied by cohesion > 0; "
      "ε = 0.2, a strength-reduction trial's";
  EXPECT_EQ(term_reason(name, reason, "stress_divergence"), "core");
  EXPECT_EQ(term_reason(name, reason, "artificial_viscosity"), "listed in effects");
  EXPECT_EQ(term_reason(name, reason, "artificial_stress"),
            "implied by cohesion > 0; ε = 0.2, a strength-reduction trial's");
  EXPECT_EQ(term_reason(name, reason, "gravity"), std::nullopt);
  EXPECT_EQ(term_reason("artificial_stress", "listed in effects", "artificial_stress"),
            "listed in effects");
  EXPECT_EQ(term_reason("stress_divergence+artificial_stress",
                        "core; artificial_stress listed in effects", "artificial_stress"),
            "listed in effects");
}

}  // namespace
}  // namespace sphwall
