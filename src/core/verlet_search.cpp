#include "core/verlet_search.hpp"

#include <algorithm>
#include <cmath>

#include "core/parallel.hpp"

namespace sphwall {

VerletNeighbourSearch::VerletNeighbourSearch(const Box& domain, double support, double skin)
    : grid_(domain, support + skin), support_(support), skin_(skin) {}

bool VerletNeighbourSearch::needs_rebuild(const ParticleSet& p) const {
  if (!built_) return true;
  const std::size_t soil = p.soil_count();
  const long n = static_cast<long>(p.boundary_count());
  double d2 = 0.0;
  // A few nanoseconds a dummy: below kLightLoopSerialBelow, on the calling thread (parallel.hpp).
  const bool in_parallel = n >= static_cast<long>(kLightLoopSerialBelow);
#pragma omp parallel for schedule(static) reduction(max : d2) if (in_parallel)
  for (long b = 0; b < n; ++b) {
    d2 = std::max(d2, (p.position[soil + b] - boundary_at_rebuild_[b]).squaredNorm());
  }
  return soil_travel_ + std::max(soil_travel_, std::sqrt(d2)) > skin_;
}

VerletNeighbourSearch::State VerletNeighbourSearch::state() const {
  return {inner_.offsets,       boundary_.offsets, inner_.partners, boundary_.partners,
          boundary_at_rebuild_, soil_travel_,      built_,          rebuilds_};
}

void VerletNeighbourSearch::restore(const State& s) {
  inner_.offsets = s.inner_offsets;
  boundary_.offsets = s.boundary_offsets;
  inner_.partners = s.inner_partners;
  boundary_.partners = s.boundary_partners;
  boundary_at_rebuild_ = s.boundary_at_rebuild;
  soil_travel_ = s.soil_travel;
  built_ = s.built;
  rebuilds_ = s.rebuilds;
}

std::vector<int> VerletNeighbourSearch::rebuild(ParticleSet& p) {
  const std::size_t soil = p.soil_count();
  grid_.build(p.position);
  // The soil particles in cell order: a stable counting sort, so the order depends on the
  // positions alone (not on the thread count).
  std::vector<int> order;
  order.reserve(soil);
  for (int i : grid_.sorted()) {
    if (static_cast<std::size_t>(i) < soil) order.push_back(i);
  }
  p.permute_soil(order);
  grid_.build(p.position);
  find_candidates(p, true, inner_);
  find_candidates(p, false, boundary_);
  boundary_at_rebuild_.assign(p.position.begin() + static_cast<long>(soil), p.position.end());
  soil_travel_ = 0.0;
  built_ = true;
  ++rebuilds_;
  return order;
}

// Two passes over the cells (count, then fill) so rows are written without locks and in a
// fixed order: the candidates do not depend on the number of threads.
void VerletNeighbourSearch::find_candidates(const ParticleSet& p, bool soil_partners,
                                            CandidateRows& rows) const {
  const std::vector<Vec2>& x = p.position;
  const std::size_t soil = p.soil_count();
  const double reach = support_ + skin_;
  const double reach2 = reach * reach;
  const auto n = static_cast<long>(soil);
  auto accept = [&](long i, int j) {
    if (j == i) return false;
    if ((static_cast<std::size_t>(j) < soil) != soil_partners) return false;
    return (x[i] - x[j]).squaredNorm() < reach2;
  };
  rows.offsets.assign(soil + 1, 0);
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    std::size_t count = 0;
    grid_.for_each_candidate(x[i], [&](int j) { count += accept(i, j) ? 1 : 0; });
    rows.offsets[i + 1] = count;
  }
  for (std::size_t i = 0; i < soil; ++i) rows.offsets[i + 1] += rows.offsets[i];
  rows.partners.resize(rows.offsets[soil]);
  rows.partners.shrink_to_fit();
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    std::size_t k = rows.offsets[i];
    grid_.for_each_candidate(x[i], [&](int j) {
      if (accept(i, j)) rows.partners[k++] = j;
    });
  }
}

void VerletNeighbourSearch::refresh(const ParticleSet& p, const Kernel& kernel,
                                    NeighbourLists& out) const {
  size_rows(p, out);
  // Any split into blocks gives the same rows.
  for_each_block(p.soil_count(), 256, [&](std::size_t begin, std::size_t end) {
    refresh_block(p, kernel, out, begin, end);
  });
}

void VerletNeighbourSearch::size_rows(const ParticleSet& p, NeighbourLists& out) const {
  size_rows(inner_, out.with_kernel_values, p.soil_count(), out.inner);
  size_rows(boundary_, out.with_kernel_values, p.soil_count(), out.boundary);
}

void VerletNeighbourSearch::refresh_block(const ParticleSet& p, const Kernel& kernel,
                                          NeighbourLists& out, std::size_t begin,
                                          std::size_t end) const {
  refresh_rows(p, kernel, inner_, out.inner, begin, end);
  refresh_rows(p, kernel, boundary_, out.boundary, begin, end);
}

// Each row has room for all its candidates: filled in one pass, without counting first.
void VerletNeighbourSearch::size_rows(const CandidateRows& candidates, bool with_values,
                                      std::size_t soil, NeighbourRows& rows) {
  rows.offsets_ = candidates.offsets;
  rows.ends_.resize(soil);
  rows.entries_.resize(candidates.partners.size());
  rows.values_.resize(with_values ? rows.entries_.size() : 0);
}

void VerletNeighbourSearch::refresh_rows(const ParticleSet& p, const Kernel& kernel,
                                         const CandidateRows& candidates, NeighbourRows& rows,
                                         std::size_t begin, std::size_t end) const {
  const Vec2* x = p.position.data();
  const auto n = static_cast<long>(p.soil_count());
  const double support2 = support_ * support_;
  const bool with_values = !rows.values_.empty();
  // Raw pointers: the stores into the rows cannot alias what the loop reads, which the
  // compiler cannot tell from the vectors themselves.
  const std::size_t* candidate_offsets = candidates.offsets.data();
  const int* candidate_partners = candidates.partners.data();
  NeighbourEntry* entries = rows.entries_.data();
  double* values = rows.values_.data();
  std::size_t* ends = rows.ends_.data();
  for (long i = static_cast<long>(begin); i < static_cast<long>(end); ++i) {
    // The pairs of a row within the support are collected without a branch (the index
    // advances by the comparison), then evaluated in batches: one kernel call per batch.
    constexpr std::size_t kBatch = 64;
    int partner[kBatch];
    double r2[kBatch], r[kBatch], w[kBatch], dwdr[kBatch];  // dwdr becomes F = (dW/dr)/r
    std::size_t k = candidate_offsets[i];
    // The candidates and the entries (for writing) of the row ahead are fetched now, as the
    // pair loops do (NeighbourRows::kPrefetchAhead).
    constexpr auto kAhead = static_cast<long>(NeighbourRows::kPrefetchAhead);
    if (i + kAhead < n) {
      const std::size_t ahead = candidate_offsets[i + kAhead];
      for (std::size_t c = 0; c < 32; c += 16) __builtin_prefetch(candidate_partners + ahead + c);
      for (std::size_t c = 0; c < 32; c += 8) __builtin_prefetch(entries + ahead + c, 1);
    }
    std::size_t filled = 0;
    auto flush = [&] {
      for (std::size_t b = 0; b < filled; ++b) r[b] = std::sqrt(r2[b]);
      kernel.evaluate(r, filled, w, dwdr);
      for (std::size_t b = 0; b < filled; ++b) dwdr[b] = r[b] > 0.0 ? dwdr[b] / r[b] : 0.0;
      if (with_values) std::copy(w, w + filled, values + k);
      for (std::size_t b = 0; b < filled; ++b) {
        entries[k + b] = NeighbourEntry{partner[b], static_cast<float>(dwdr[b])};
      }
      k += filled;
      filled = 0;
    };
    const Vec2 xi = x[i];
    const std::size_t last = candidate_offsets[i + 1];
    for (std::size_t c = candidate_offsets[i]; c < last; ++c) {
      const int j = candidate_partners[c];
      const double d2 = (xi - x[j]).squaredNorm();
      partner[filled] = j;
      r2[filled] = d2;
      filled += d2 < support2 ? 1 : 0;
      if (filled == kBatch) flush();
    }
    if (filled > 0) flush();
    ends[i] = k;
  }
}

std::size_t VerletNeighbourSearch::memory_bytes() const {
  auto rows = [](const CandidateRows& c) {
    return c.offsets.capacity() * sizeof(std::size_t) + c.partners.capacity() * sizeof(int);
  };
  return grid_.memory_bytes() + rows(inner_) + rows(boundary_) +
         boundary_at_rebuild_.capacity() * sizeof(Vec2);
}

}  // namespace sphwall
