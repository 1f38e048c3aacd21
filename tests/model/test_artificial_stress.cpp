// The artificial stress (src/model/terms/artificial_stress.*, docs/method.md §6) against
// Gray, Monaghan & Swift 2001 (their eqs. for R in the principal frame): R'_a = −ε σ'_a/ρ² for a
// tensile principal stress σ'_a > 0, 0 for a compressive one, rotated back to x–y. Built as the
// catalogue builds it, listed on the lattice block (tests/scenes/lattice_block.toml) with
// ε = 0.4 (not the default, so that the scene's value is seen to be used), with the pair passes
// unfused so that the term is a pass of its own; the last test holds the fused forces pass to
// the two passes one after the other.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "model/catalogue.hpp"
#include "model/scene_loader.hpp"
#include "model/terms/artificial_stress.hpp"
#include "model/terms/pair_pass.hpp"
#include "model/terms/stress_divergence.hpp"
#include "run_command.hpp"
#include "solver/simulation.hpp"

namespace sphwall {
namespace {

constexpr double kEpsilon = 0.4;
constexpr double kRho = 1800.0;

std::unique_ptr<Simulation> block() {
  const Catalogue catalogue;
  auto sim =
      make_simulation(load_scene(testing::source_dir() / "tests" / "scenes" / "lattice_block.toml",
                                 {"effects=[\"artificial_stress\"]",
                                  "artificial_stress.epsilon=0.4", "sph.fused_pair_passes=false"},
                                 catalogue.parameters()),
                      catalogue);
  sim->loop->initialise();
  return sim;
}

using ArtificialStressPass = PairPass<ArtificialStress>;

ArtificialStressPass& artificial_stress_pass(Simulation& sim) {
  for (auto& e : sim.loop->effects()) {
    if (auto* a = dynamic_cast<ArtificialStressPass*>(e.effect.get())) return *a;
  }
  throw std::runtime_error("no artificial stress pass");
}

const ArtificialStress& artificial_stress_of(Simulation& sim) {
  return artificial_stress_pass(sim).first();
}

Mat2 rotation(double angle) {
  Mat2 q;
  q << std::cos(angle), -std::sin(angle), std::sin(angle), std::cos(angle);
  return q;
}

// The stress with principal values s1 along the direction at `angle` and s2 across it.
Mat2 principal(double s1, double s2, double angle) {
  const Mat2 q = rotation(angle);
  return q * Vec2(s1, s2).asDiagonal() * q.transpose();
}

double deg(double d) { return d * std::numbers::pi / 180.0; }

TEST(ArtificialStress, OneTensilePrincipalValue) {
  auto sim = block();
  const ArtificialStress& as = artificial_stress_of(*sim);
  const double s1 = 2.0e4, s2 = -5.0e4;  // Pa: tension along the first axis only
  for (const double a : {0.0, 30.0, 45.0, 90.0, 120.0, -60.0, 170.0}) {
    const Mat2 r = as.artificial_stress(principal(s1, s2, deg(a)), kRho);
    const Mat2 expected = principal(-kEpsilon * s1 / (kRho * kRho), 0.0, deg(a));
    EXPECT_LT((r - expected).norm(), 1e-12 * kEpsilon * s1 / (kRho * kRho)) << a << "°";
  }
}

TEST(ArtificialStress, BothTensileIsMinusEpsilonSigmaOverRhoSquared) {
  auto sim = block();
  const ArtificialStress& as = artificial_stress_of(*sim);
  const Mat2 sigma = principal(3.0e4, 1.0e4, deg(25.0));
  const Mat2 r = as.artificial_stress(sigma, kRho);
  EXPECT_LT((r + kEpsilon * sigma / (kRho * kRho)).norm(), 1e-12 * kEpsilon * 3e4 / (kRho * kRho));
}

TEST(ArtificialStress, ZeroForCompressiveStates) {
  auto sim = block();
  const ArtificialStress& as = artificial_stress_of(*sim);
  for (const double a : {0.0, 37.0, 90.0, 145.0}) {
    EXPECT_EQ(as.artificial_stress(principal(-1.0e3, -8.0e4, deg(a)), kRho), Mat2::Zero()) << a;
  }
  EXPECT_EQ(as.artificial_stress(principal(-2.0e4, -2.0e4, 0.0), kRho), Mat2::Zero());
  EXPECT_EQ(as.artificial_stress(Mat2::Zero(), kRho), Mat2::Zero());
}

// R is a tensor function of σ: R(Q σ Qᵀ) = Q R(σ) Qᵀ for any rotation Q of the frame.
TEST(ArtificialStress, InvariantUnderRotationOfTheFrame) {
  auto sim = block();
  const ArtificialStress& as = artificial_stress_of(*sim);
  Mat2 samples[3];
  samples[0] << 1.2e4, 3.0e3, 3.0e3, -4.0e4;   // one tensile principal value
  samples[1] << 2.0e4, -6.0e3, -6.0e3, 9.0e3;  // two
  samples[2] << -5.0e3, 1.5e4, 1.5e4, -2.0e4;  // one, with both normal components compressive
  for (const Mat2& sigma : samples) {
    const Mat2 r = as.artificial_stress(sigma, kRho);
    const double scale = kEpsilon * sigma.norm() / (kRho * kRho);
    EXPECT_GT(r.norm(), 0.01 * scale);
    for (const double a : {10.0, 45.0, 90.0, 200.0, -75.0}) {
      const Mat2 q = rotation(deg(a));
      const Mat2 rotated = as.artificial_stress(q * sigma * q.transpose(), kRho);
      EXPECT_LT((rotated - q * r * q.transpose()).norm(), 1e-12 * scale) << a << "°";
    }
  }
}

// In the pair sums: under a uniform compressive stress the term adds nothing anywhere; under a
// uniform tension it adds nothing where the support is full (R_i + R_j uniform, Σ f ∇W = 0 by
// symmetry) and, at the edges, pushes against the pull of the tension (the repulsion that
// counters the tensile instability, Gray et al. 2001).
TEST(ArtificialStress, InThePairSums) {
  auto sim = block();
  ParticleSet& p = sim->particles;
  const std::size_t n = p.soil_count();
  const double h = sim->loop->kernel().smoothing_length();
  std::vector<Vec2> pair_velocity(sim->loop->neighbours().boundary.total(), Vec2::Zero());
  std::vector<Vec2> pair_acceleration(pair_velocity.size(), Vec2::Zero());
  StepContext ctx{
      p, sim->loop->neighbours(), sim->loop->kernel(), pair_velocity, pair_acceleration, 0.0, 0.0};
  ArtificialStressPass& as = artificial_stress_pass(*sim);

  for (std::size_t i = 0; i < n; ++i) {
    p.stress[i].plane = principal(-1.0e4, -3.0e4, deg(20.0));
    p.acceleration[i].setZero();
  }
  as.forces(ctx);
  for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(p.acceleration[i], Vec2::Zero()) << i;

  const double tension = 1.0e4;
  for (std::size_t i = 0; i < n; ++i) p.stress[i].plane = tension * Mat2::Identity();
  PairPass<StressDivergence>(Phase::Forces, false, {}).forces(ctx);
  const std::vector<Vec2> pull(p.acceleration.begin(), p.acceleration.begin() + n);
  for (std::size_t i = 0; i < n; ++i) p.acceleration[i].setZero();
  as.forces(ctx);
  const double scale = 2.0 * kEpsilon * tension / (p.density[0] * h);
  std::size_t pushed = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& x = p.position[i];
    const double support = 2.0 * h;
    if (x.x() > support && x.x() < 1.0 - support && x.y() > support && x.y() < 1.0 - support) {
      EXPECT_LT(p.acceleration[i].norm(), 1e-12 * scale) << i;
    } else if (pull[i].norm() > 0.1 * scale) {
      EXPECT_LT(p.acceleration[i].dot(pull[i]), 0.0) << i;
      ++pushed;
    }
  }
  EXPECT_GT(pushed, 50u);
}

// The shortcuts of forces() (no R for clearly compressive particles, no term for a pair with
// R_i = R_j = 0) change no bit of the sums: on the tiny block on its floor, under a stress that
// turns from compression to tension across the block and rotates along it, its accelerations
// and the dummies' shares equal those of the sum over every pair exactly (at n = 1.5, where
// f^n is std::pow's in both; kernel_power_table.hpp).
// The tiny block on its floor with the artificial stress listed, under a stress that turns from
// compression to tension across the block and rotates along it.
struct MixedStressBlock {
  explicit MixedStressBlock(const std::string& exponent, bool fused = false) {
    const Catalogue catalogue;
    sim = make_simulation(
        load_scene(testing::source_dir() / "tests" / "scenes" / "tiny_block.toml",
                   {"effects=[\"artificial_stress\"]", "artificial_stress.exponent=" + exponent,
                    std::string("sph.fused_pair_passes=") + (fused ? "true" : "false")},
                   catalogue.parameters()),
        catalogue);
    sim->loop->initialise();
    ParticleSet& p = sim->particles;
    for (std::size_t i = 0; i < p.soil_count(); ++i) {
      const Vec2& x = p.position[i];
      p.stress[i].plane =
          principal(-3.0e4 + 5.0e4 * x.x() / 0.2, -1.0e4 + 2.0e4 * x.y() / 0.1, deg(300.0 * x.x()));
    }
  }
  // The accelerations and dummy shares of one call of `sum` (forces or the reference).
  template <class Sum>
  std::pair<std::vector<Vec2>, std::vector<Vec2>> run(Sum sum) {
    ParticleSet& p = sim->particles;
    std::vector<Vec2> pair_velocity(sim->loop->neighbours().boundary.total(), Vec2::Zero());
    std::vector<Vec2> shares(pair_velocity.size(), Vec2::Zero());
    StepContext ctx{p,  sim->loop->neighbours(), sim->loop->kernel(), pair_velocity, shares, 0.0,
                    0.0};
    for (std::size_t i = 0; i < p.soil_count(); ++i) p.acceleration[i].setZero();
    sum(*sim, ctx);
    return {std::vector<Vec2>(p.acceleration.begin(), p.acceleration.begin() + p.soil_count()),
            shares};
  }
  std::unique_ptr<Simulation> sim;
};

void fast(Simulation& sim, StepContext& ctx) { artificial_stress_pass(sim).forces(ctx); }
// The reference: R for every particle, every pair, std::pow (ArtificialStress::over_every_pair).
void every_pair(Simulation& sim, StepContext& ctx) {
  PairPass<ArtificialStress>(Phase::Forces, false, artificial_stress_of(sim).over_every_pair())
      .forces(ctx);
}

TEST(ArtificialStress, SkippingZeroPairsChangesNoBit) {
  MixedStressBlock block("1.5");
  const std::size_t n = block.sim->particles.soil_count();
  const auto [expected, expected_shares] = block.run(every_pair);
  const auto [a, shares] = block.run(fast);
  ASSERT_GT(shares.size(), 0u);
  const ArtificialStress& as = artificial_stress_of(*block.sim);
  EXPECT_GT(as.tensile_count(), n / 5);  // a mix: the shortcuts and the full sums both taken
  EXPECT_LT(as.tensile_count(), 4 * n / 5);
  std::size_t moved = 0;
  for (std::size_t i = 0; i < n; ++i) {
    EXPECT_EQ(a[i], expected[i]) << i;
    moved += expected[i] != Vec2::Zero();
  }
  EXPECT_GT(moved, n / 5);
  for (std::size_t k = 0; k < shares.size(); ++k) EXPECT_EQ(shares[k], expected_shares[k]) << k;
}

// With the table (default n = 2.55) each f^n is within 1e-14 A of std::pow's, A = (W(0)/W(Δd))^n
// the largest (kernel_power_table.hpp; its rounding, ≤ 1e-15 f^n, is below that), so
//   |a_i − a_i,ref| ≤ 1e-14 A Σ_j m ‖R_i + R_j‖ ‖∇W_ij‖   (soil and dummy partners),
// taken twice over for the rounding of the products; the dummies' shares likewise.
TEST(ArtificialStress, TabledPowerAgreesWithStdPowToRoundOff) {
  MixedStressBlock block("2.55");
  const auto [expected, expected_shares] = block.run(every_pair);
  const auto [a, shares] = block.run(fast);
  const ParticleSet& p = block.sim->particles;
  const auto& lists = block.sim->loop->neighbours();
  const auto& kernel = block.sim->loop->kernel();
  const double dx = 0.02;
  const double largest = std::pow(kernel.value(0.0) / kernel.value(dx), 2.55);
  std::size_t differing = 0;
  for (std::size_t i = 0; i < p.soil_count(); ++i) {
    const ArtificialStress& as = artificial_stress_of(*block.sim);
    const Mat2 ri = as.artificial_stress(p.stress[i].plane, p.density[i]);
    double scale = 0.0;
    for (const auto& e : lists.inner.row(i)) {
      const Mat2 rj = as.artificial_stress(p.stress[e.j].plane, p.density[e.j]);
      scale += p.mass[e.j] * (ri + rj).norm() * e.grad(p.position[i] - p.position[e.j]).norm();
    }
    // A dummy's R is R_i reflected: ‖R_i + R_B‖ ≤ 2 ‖R_i‖.
    std::size_t k = lists.boundary.begin_index(i);
    for (const auto& e : lists.boundary.row(i)) {
      const double share_scale =
          p.mass[i] * 2.0 * ri.norm() * e.grad(p.position[i] - p.position[e.j]).norm();
      EXPECT_LE((shares[k] - expected_shares[k]).norm(), 2e-14 * largest * share_scale) << k;
      scale += share_scale;
      ++k;
    }
    EXPECT_LE((a[i] - expected[i]).norm(), 2e-14 * largest * scale) << i;
    differing += a[i] != expected[i];
  }
  EXPECT_GT(differing, 0u);  // the table is in use (else this test says nothing)
}

// Fused into the forces pass (the default), the term gives the accelerations and dummy shares of
// the stress-divergence pass followed by its own pass, up to the order of the additions: within
// 1e-13 of the sum of the pairs' magnitudes, Σ_j m (‖S_i + S_j‖ + A ‖R_i + R_j‖) ‖∇W_ij‖ with
// S = σ/ρ² and A the largest f^n (a few tens of terms, each rounded at 1.1e-16).
TEST(ArtificialStress, FusedIntoTheForcesPassAsTheTwoPassesInTurn) {
  using Fused = PairPass<StressDivergence, ArtificialStress>;
  MixedStressBlock fused_block("2.55", true);
  MixedStressBlock separate_block("2.55", false);
  Fused* fused = nullptr;
  for (auto& e : fused_block.sim->loop->effects()) {
    if (auto* f = dynamic_cast<Fused*>(e.effect.get())) fused = f;
  }
  ASSERT_NE(fused, nullptr);
  EXPECT_EQ(fused->name(), "stress_divergence+artificial_stress");
  EXPECT_TRUE(fused->capabilities().reads_kernel_values);
  const auto [a, shares] =
      fused_block.run([&](Simulation&, StepContext& ctx) { fused->forces(ctx); });
  const auto [expected, expected_shares] =
      separate_block.run([](Simulation& sim, StepContext& ctx) {
        PairPass<StressDivergence>(Phase::Forces, false, {}).forces(ctx);
        artificial_stress_pass(sim).forces(ctx);
      });
  const ParticleSet& p = separate_block.sim->particles;
  const auto& lists = separate_block.sim->loop->neighbours();
  const auto& kernel = separate_block.sim->loop->kernel();
  const double largest = std::pow(kernel.value(0.0) / kernel.value(0.02), 2.55);
  const ArtificialStress& as = artificial_stress_of(*separate_block.sim);
  ASSERT_GT(as.tensile_count(), 0u);
  auto s_of = [&](std::size_t i) {
    return Mat2(p.stress[i].plane / (p.density[i] * p.density[i]));
  };
  double artificial_part = 0.0;
  for (std::size_t i = 0; i < p.soil_count(); ++i) {
    const Mat2 ri = as.artificial_stress(p.stress[i].plane, p.density[i]);
    double scale = 0.0;
    for (const auto& e : lists.inner.row(i)) {
      const Mat2 rj = as.artificial_stress(p.stress[e.j].plane, p.density[e.j]);
      scale += p.mass[e.j] * ((s_of(i) + s_of(e.j)).norm() + largest * (ri + rj).norm()) *
               e.grad(p.position[i] - p.position[e.j]).norm();
    }
    std::size_t k = lists.boundary.begin_index(i);
    for (const auto& e : lists.boundary.row(i)) {
      // A dummy's S and R are the particle's reflected: ‖X_i + X_B‖ ≤ 2 ‖X_i‖.
      const double share_scale = p.mass[i] * 2.0 * (s_of(i).norm() + largest * ri.norm()) *
                                 e.grad(p.position[i] - p.position[e.j]).norm();
      EXPECT_LE((shares[k] - expected_shares[k]).norm(), 1e-13 * share_scale) << k;
      scale += share_scale;
      ++k;
    }
    EXPECT_LE((a[i] - expected[i]).norm(), 1e-13 * scale) << i;
    artificial_part = std::max(artificial_part, largest * ri.norm());
  }
  EXPECT_GT(artificial_part, 0.0);  // the term added something (else this says nothing)
}

}  // namespace
}  // namespace sphwall
