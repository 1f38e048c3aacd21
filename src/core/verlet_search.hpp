// Verlet neighbour search (Verlet 1967; the "skin" of molecular dynamics codes). Candidate
// pairs closer than the kernel support 2h plus a skin s are found from a cell grid only when a
// particle may have moved far enough to bring a new pair into the support; every step the
// candidates are filtered to the support and their W and ∇W written to the neighbour lists.
//
// Rebuild rule: since the last rebuild every soil particle moved at most D_s (bounded by
// Σ Δt max|v|, which the time loop reports) and every boundary particle at most D_b (measured
// against its position at the rebuild). A pair closer than 2h now was closer than
// 2h + D_i + D_j when built, so no pair is missed while D_s + max(D_s, D_b) ≤ s.
//
// At each rebuild the soil particles are first reordered by cell (row-major), so that the
// particles of a cell, and hence the partners of a neighbour row, lie close together in memory.
#pragma once

#include <cstddef>
#include <vector>

#include "core/kernel.hpp"
#include "core/neighbour_grid.hpp"
#include "core/particles.hpp"

namespace sphwall {

// The default skin s = 0.3 h (scene key sph.verlet_skin): candidates reach 2.3 h, 1.32× the
// pairs of the support, and a rebuild is needed only after particles moved 0.15 h (a few
// hundred steps of quiet soil, some tens in a fast collapse). docs/performance.md measures
// other skins against the rows' refresh.
constexpr double kDefaultVerletSkinOverH = 0.3;

class VerletNeighbourSearch {
 public:
  VerletNeighbourSearch(const Box& domain, double support, double skin);

  // Whether the candidates may miss a pair (always before the first rebuild).
  bool needs_rebuild(const ParticleSet& p) const;
  // Sorts the soil particles by cell and finds the candidates; returns the permutation that
  // was applied to the particles (slot k now holds the particle that was at order[k]).
  std::vector<int> rebuild(ParticleSet& p);
  // A soil particle moved at most `distance` in this step.
  void add_soil_travel(double distance) { soil_travel_ += distance; }
  // Neighbour lists (pairs within the support, with W and ∇W) from the candidates.
  void refresh(const ParticleSet& p, const Kernel& kernel, NeighbourLists& out) const;
  // The same in two parts, for a step that refreshes block by block: size_rows once, then
  // refresh_block for every block [begin, end) of soil particles (any order, any thread).
  void size_rows(const ParticleSet& p, NeighbourLists& out) const;
  void refresh_block(const ParticleSet& p, const Kernel& kernel, NeighbourLists& out,
                     std::size_t begin, std::size_t end) const;

  // Everything the search carries from one rebuild to the next, for checkpoints: a run resumed
  // with it refreshes the same candidates in the same order as one never interrupted.
  struct State {
    std::vector<std::size_t> inner_offsets, boundary_offsets;
    std::vector<int> inner_partners, boundary_partners;
    std::vector<Vec2> boundary_at_rebuild;
    double soil_travel = 0.0;
    bool built = false;
    std::size_t rebuilds = 0;
  };
  State state() const;
  void restore(const State& state);

  double skin() const { return skin_; }
  std::size_t rebuilds() const { return rebuilds_; }
  std::size_t memory_bytes() const;

 private:
  // Candidate partner indices in compressed rows, one row per soil particle.
  struct CandidateRows {
    std::vector<std::size_t> offsets;
    std::vector<int> partners;
  };
  void find_candidates(const ParticleSet& p, bool soil_partners, CandidateRows& rows) const;
  static void size_rows(const CandidateRows& candidates, bool with_values, std::size_t soil,
                        NeighbourRows& rows);
  void refresh_rows(const ParticleSet& p, const Kernel& kernel, const CandidateRows& candidates,
                    NeighbourRows& rows, std::size_t begin, std::size_t end) const;

  CellGrid grid_;
  double support_;
  double skin_;
  CandidateRows inner_, boundary_;
  std::vector<Vec2> boundary_at_rebuild_;
  double soil_travel_ = 0.0;
  bool built_ = false;
  std::size_t rebuilds_ = 0;
};

}  // namespace sphwall
