// The cell-linked list finds exactly the pairs a brute-force search finds.
#include <gtest/gtest.h>

#include <random>
#include <set>

#include "core/kernel.hpp"
#include "core/neighbour_grid.hpp"

namespace sphwall {
namespace {

TEST(NeighbourSearch, MatchesBruteForceOnRandomParticles) {
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> ux(-0.3, 0.7), uy(0.1, 0.5);
  const std::size_t n = 2000, soil = 1500;
  std::vector<Vec2> x(n);
  for (auto& p : x) p = Vec2(ux(rng), uy(rng));
  CubicSplineKernel kernel(0.013);
  CellGrid grid(Box{{-0.3, 0.1}, {0.7, 0.5}}, kernel.support_radius());
  grid.build(x);
  NeighbourLists lists;
  lists.with_kernel_values = true;
  build_neighbour_lists(x, soil, grid, kernel, lists);

  const double r2 = kernel.support_radius() * kernel.support_radius();
  std::size_t pairs = 0;
  for (std::size_t i = 0; i < soil; ++i) {
    std::set<int> inner, boundary;
    for (std::size_t j = 0; j < n; ++j) {
      if (j == i || (x[i] - x[j]).squaredNorm() >= r2) continue;
      (j < soil ? inner : boundary).insert(static_cast<int>(j));
    }
    std::set<int> found_inner, found_boundary;
    std::size_t k = lists.inner.begin_index(i);
    for (const auto& e : lists.inner.row(i)) {
      found_inner.insert(e.j);
      const Vec2 xij = x[i] - x[e.j];
      EXPECT_DOUBLE_EQ(lists.inner.value(k++), kernel.value(xij.norm()));
      EXPECT_NEAR((e.grad(xij) - xij / xij.norm() * kernel.derivative(xij.norm())).norm(), 0.0,
                  1e-9);
    }
    for (const auto& e : lists.boundary.row(i)) found_boundary.insert(e.j);
    EXPECT_EQ(found_inner, inner) << "particle " << i;
    EXPECT_EQ(found_boundary, boundary) << "particle " << i;
    EXPECT_EQ(lists.inner.row(i).size(), inner.size()) << "duplicates for particle " << i;
    pairs += inner.size();
  }
  EXPECT_GT(pairs, soil);  // the test means something: particles do have neighbours
}

TEST(NeighbourSearch, ParticlesOutsideTheGridStillFindNeighbours) {
  std::vector<Vec2> x{{0.0, 0.0}, {0.01, 0.0}, {-5.0, 0.0}, {-5.01, 0.0}};
  CubicSplineKernel kernel(0.01);
  CellGrid grid(Box{{0.0, 0.0}, {1.0, 1.0}}, kernel.support_radius());
  grid.build(x);
  NeighbourLists lists;
  build_neighbour_lists(x, 4, grid, kernel, lists);
  EXPECT_EQ(lists.inner.row(2).size(), 1u);
  EXPECT_EQ(lists.inner.row(2).begin()->j, 3);
}

}  // namespace
}  // namespace sphwall
