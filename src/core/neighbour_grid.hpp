// The cell grid (cells of edge = kernel support) the Verlet search finds candidates with, and
// the per-particle neighbour lists that the effects read. Lists hold kernel gradients (and,
// when asked, values) so that every effect of a step shares one kernel evaluation per pair.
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
  double cell_size() const { return cell_size_; }
  // Particle indices ordered by cell (row-major), within a cell by index.
  const std::vector<int>& sorted() const { return sorted_; }
  std::size_t memory_bytes() const;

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

// One pair (i, j) of a row of particle i. The gradient is stored as the scalar F_ij with
// ∇_i W_ij = x_ij F_ij, F_ij = (dW/dr)/r (0 at r = 0), in single precision: 8 bytes a pair
// (16 with F in double, 32 for the gradient vector). Every pair loop of a step streams these
// entries, and beyond the cache their size sets the loops' speed. F_ij is rounded once, to a
// relative 6e-8, far below the kernel's discretisation error; F_ij and F_ji round alike (same
// r), so the pair forces stay equal and opposite. The effects, which read x_j anyway, form
// x_ij F_ij in double.
struct NeighbourEntry {
  int j;
  float grad_factor;  // F_ij = (dW/dr)(r_ij) / r_ij
  // ∇_i W_ij from x_ij = x_i − x_j.
  Vec2 grad(const Vec2& xij) const { return xij * static_cast<double>(grad_factor); }
};

// Rows: neighbours of particle i are entries_[offsets_[i] .. ends_[i]); a row may have room
// to spare up to offsets_[i+1] (the Verlet search sizes rows by its candidates so that it
// fills them in one pass).
// values_ holds W_ij for entry k at values_[k], filled only when the lists ask for kernel
// values (NeighbourLists::with_kernel_values: only the artificial stress reads W itself).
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
    return {entries_.data() + offsets_[i], entries_.data() + ends_[i]};
  }
  std::size_t begin_index(std::size_t i) const { return offsets_[i]; }
  // Loops over the rows fetch the row this many particles ahead: beyond the cache the hardware
  // prefetcher alone left them waiting on the rows (320k particles: 378 → about 320 ns a
  // particle-step).
  static constexpr std::size_t kPrefetchAhead = 32;
  // Asks for the first three cache lines of row i (24 entries, a typical row) ahead of use.
  void prefetch_row(std::size_t i) const {
    const NeighbourEntry* first = entries_.data() + offsets_[i];
    for (int line = 0; line < 3; ++line) __builtin_prefetch(first + 8 * line);
  }
  // Entries including spare room: arrays indexed like entries_ have this size.
  std::size_t total() const { return entries_.size(); }
  double value(std::size_t k) const { return values_[k]; }
  // Pairs held (entries without the spare room).
  std::size_t size_used() const {
    std::size_t n = 0;
    for (std::size_t i = 0; i < ends_.size(); ++i) n += ends_[i] - offsets_[i];
    return n;
  }
  std::size_t memory_bytes() const {
    return (offsets_.capacity() + ends_.capacity()) * sizeof(std::size_t) +
           entries_.capacity() * sizeof(NeighbourEntry) + values_.capacity() * sizeof(double);
  }

  std::vector<std::size_t> offsets_;
  std::vector<std::size_t> ends_;
  std::vector<NeighbourEntry> entries_;
  std::vector<double> values_;
};

// For every soil particle i: its soil neighbours (inner) and its dummy-boundary neighbours.
struct NeighbourLists {
  NeighbourRows inner;
  NeighbourRows boundary;
  bool with_kernel_values = false;  // also fill NeighbourRows::values_ (W_ij)
  std::size_t memory_bytes() const { return inner.memory_bytes() + boundary.memory_bytes(); }
};

}  // namespace sphwall
