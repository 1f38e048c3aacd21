// The lattice's stability under compression in the modes the SPH gradient does not see
// (docs/method.md §2a, eq. 2a.1-2a.2). The reference values are an independent evaluation of
// eq. 2a.1 with the kernels' closed-form second derivatives (not this code's finite difference
// of dW/dr) over the same square lattice, each eigenvalue over W(0)/h². Their signs agree with
// Dehnen & Aly 2012 (MNRAS 425, 1068): the Wendland C2 kernel does not pair where the cubic
// B-spline does.
#include <gtest/gtest.h>

#include <cmath>

#include "core/kernel.hpp"
#include "core/lattice_stability.hpp"

namespace sphwall {
namespace {

struct Scaled {
  LatticeModeStiffness raw;
  double checkerboard, rows_across, rows_along;  // over W(0)/h²
};

Scaled stiffness(const char* kernel, double h_over_dx) {
  const double dx = 0.1, h = h_over_dx * dx;
  const auto k = make_kernel(kernel, h);
  const auto s = lattice_mode_stiffness(*k, dx);
  const double scale = k->value(0.0) / (h * h);
  return {s, s.checkerboard[0] / scale, s.rows[0] / scale, s.rows[1] / scale};
}

// The cubic spline at h = 1.3 dx (the paper's kernel and ratio): the checkerboard's eigenvalue
// is −0.1448, the lattice pairs under compression; at h = 1.2 dx it is +0.0792.
TEST(LatticeStability, TheCubicSplineAtTheDefaultRatioPairsUnderCompression) {
  const auto s = stiffness("cubic_spline", 1.3);
  EXPECT_NEAR(s.checkerboard, -0.1448, 0.002);
  EXPECT_NEAR(s.raw.checkerboard[1], s.raw.checkerboard[0], 1e-6 * std::abs(s.raw.checkerboard[0]));
  EXPECT_NEAR(s.rows_across, 0.7343, 0.005);
  EXPECT_FALSE(s.raw.stable_under_compression());
  EXPECT_NEAR(stiffness("cubic_spline", 1.2).checkerboard, 0.0792, 0.002);
}

// Wendland C2 at h = 1.5 dx: the checkerboard +1.516 and the rows +0.0486 and +5.458, all
// positive; at h = 1.3 dx the rows' weaker one is −0.159.
TEST(LatticeStability, TheWendlandKernelAtOnePointFiveDxHoldsBothModes) {
  const auto s = stiffness("wendland_c2", 1.5);
  EXPECT_TRUE(s.raw.stable_under_compression());
  EXPECT_NEAR(s.checkerboard, 1.516, 0.005);
  EXPECT_NEAR(s.rows_across, 0.0486, 0.002);
  EXPECT_NEAR(s.rows_along, 5.458, 0.01);
  const auto coarse = stiffness("wendland_c2", 1.3);
  EXPECT_NEAR(coarse.rows_across, -0.159, 0.003);
  EXPECT_FALSE(coarse.raw.stable_under_compression());
}

}  // namespace
}  // namespace sphwall
