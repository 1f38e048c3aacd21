// Cell-linked-list neighbour search (cells of edge = kernel support) and the per-particle
// neighbour lists that the effects read. Lists hold kernel values and gradients so that every
// effect of a step shares one kernel evaluation per pair.
#pragma once

#include <cstdint>
#include <vector>

#include "core/kernel.hpp"
#include "core/types.hpp"

namespace sphwall {

struct Box {
  Vec2 min;
  Vec2 max;
};

// Particles binned into square cells; rebuilt from positions with a counting sort.
class CellGrid {
 public:
  CellGrid(const Box& domain, double cell_size);

  void build(const std::vector<Vec2>& positions);

  // Calls f(j) for every particle j in the 3×3 cells around x.
  template <class F>
  void for_each_candidate(const Vec2& x, F&& f) const {
    const int cx = cell_x(x.x());
    const int cy = cell_y(x.y());
    for (int dy = -1; dy <= 1; ++dy) {
      const int y = cy + dy;
      if (y < 0 || y >= ny_) continue;
      for (int dx = -1; dx <= 1; ++dx) {
        const int xx = cx + dx;
        if (xx < 0 || xx >= nx_) continue;
        const int c = y * nx_ + xx;
        for (int k = cell_start_[c]; k < cell_start_[c + 1]; ++k) f(sorted_[k]);
      }
    }
  }

  int cell_count() const { return nx_ * ny_; }

 private:
  int cell_x(double x) const;
  int cell_y(double y) const;

  Box domain_;
  double cell_size_;
  int nx_;
  int ny_;
  std::vector<int> cell_start_;  // CSR offsets, size cell_count() + 1
  std::vector<int> sorted_;      // particle indices ordered by cell
  std::vector<int> cell_of_;
};

struct NeighbourEntry {
  int j;
  double w;   // W(r_ij, h)
  Vec2 grad;  // ∇_i W_ij
};

// Compressed rows: neighbours of particle i are entries_[offsets_[i] .. offsets_[i+1]).
class NeighbourRows {
 public:
  struct Span {
    const NeighbourEntry* first;
    const NeighbourEntry* last;
    const NeighbourEntry* begin() const { return first; }
    const NeighbourEntry* end() const { return last; }
    std::size_t size() const { return static_cast<std::size_t>(last - first); }
  };
  Span row(std::size_t i) const {
    return {entries_.data() + offsets_[i], entries_.data() + offsets_[i + 1]};
  }
  std::size_t begin_index(std::size_t i) const { return offsets_[i]; }
  std::size_t total() const { return entries_.size(); }

  std::vector<std::size_t> offsets_;
  std::vector<NeighbourEntry> entries_;
};

// For every soil particle i: its soil neighbours (inner) and its dummy-boundary neighbours.
struct NeighbourLists {
  NeighbourRows inner;
  NeighbourRows boundary;
};

// Builds both lists for particles [0, soil_count) against all particles within the support.
void build_neighbour_lists(const std::vector<Vec2>& positions, std::size_t soil_count,
                           const CellGrid& grid, const Kernel& kernel, NeighbourLists& out);

}  // namespace sphwall
