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

}  // namespace sphwall
