#include "core/neighbour_grid.hpp"

#include <algorithm>
#include <cmath>

namespace sphwall {

CellGrid::CellGrid(const Box& domain, double cell_size) : domain_(domain), cell_size_(cell_size) {
  nx_ = std::max(1, static_cast<int>(std::ceil((domain.max.x() - domain.min.x()) / cell_size)));
  ny_ = std::max(1, static_cast<int>(std::ceil((domain.max.y() - domain.min.y()) / cell_size)));
  cell_start_.assign(static_cast<std::size_t>(nx_) * ny_ + 1, 0);
}

int CellGrid::cell_x(double x) const {
  return std::clamp(static_cast<int>(std::floor((x - domain_.min.x()) / cell_size_)), 0, nx_ - 1);
}

int CellGrid::cell_y(double y) const {
  return std::clamp(static_cast<int>(std::floor((y - domain_.min.y()) / cell_size_)), 0, ny_ - 1);
}

void CellGrid::build(const std::vector<Vec2>& positions) {
  const std::size_t n = positions.size();
  cell_of_.resize(n);
  std::fill(cell_start_.begin(), cell_start_.end(), 0);
  for (std::size_t i = 0; i < n; ++i) {
    const int c = cell_y(positions[i].y()) * nx_ + cell_x(positions[i].x());
    cell_of_[i] = c;
    ++cell_start_[c + 1];
  }
  for (std::size_t c = 0; c + 1 < cell_start_.size(); ++c) cell_start_[c + 1] += cell_start_[c];
  sorted_.resize(n);
  std::vector<int> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i) sorted_[fill[cell_of_[i]]++] = static_cast<int>(i);
}

std::size_t CellGrid::memory_bytes() const {
  return (cell_start_.capacity() + sorted_.capacity() + cell_of_.capacity()) * sizeof(int);
}

namespace {

// Two passes over the candidates (count, then fill) so rows are written without locks and in
// a fixed order: the lists do not depend on the number of threads.
void build_rows(const std::vector<Vec2>& x, std::size_t soil_count, const CellGrid& grid,
                const Kernel& kernel, bool want_soil, bool with_values, NeighbourRows& rows) {
  const double support2 = kernel.support_radius() * kernel.support_radius();
  const auto n = static_cast<long>(soil_count);
  rows.offsets_.assign(soil_count + 1, 0);
  auto accept = [&](long i, int j) {
    if (j == i) return false;
    if ((static_cast<std::size_t>(j) < soil_count) != want_soil) return false;
    return (x[i] - x[j]).squaredNorm() < support2;
  };
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    std::size_t count = 0;
    grid.for_each_candidate(x[i], [&](int j) { count += accept(i, j) ? 1 : 0; });
    rows.offsets_[i + 1] = count;
  }
  for (std::size_t i = 0; i < soil_count; ++i) rows.offsets_[i + 1] += rows.offsets_[i];
  rows.ends_.assign(rows.offsets_.begin() + 1, rows.offsets_.end());
  rows.entries_.resize(rows.offsets_[soil_count]);
  rows.values_.resize(with_values ? rows.entries_.size() : 0);
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    std::size_t k = rows.offsets_[i];
    grid.for_each_candidate(x[i], [&](int j) {
      if (!accept(i, j)) return;
      const Vec2 xij = x[i] - x[j];
      const double r = xij.norm();
      if (with_values) rows.values_[k] = kernel.value(r);
      rows.entries_[k++] = NeighbourEntry{j, r > 0.0 ? kernel.derivative(r) / r : 0.0};
    });
  }
}

}  // namespace

void build_neighbour_lists(const std::vector<Vec2>& positions, std::size_t soil_count,
                           const CellGrid& grid, const Kernel& kernel, NeighbourLists& out) {
  build_rows(positions, soil_count, grid, kernel, true, out.with_kernel_values, out.inner);
  build_rows(positions, soil_count, grid, kernel, false, out.with_kernel_values, out.boundary);
}

}  // namespace sphwall
