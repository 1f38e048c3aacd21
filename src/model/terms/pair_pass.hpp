// The pair sums of one phase in a single loop over the neighbour rows. Each pair sum (a term:
// continuity, strain rate, stress divergence, artificial viscosity, artificial stress) keeps its
// formula in its own file and supplies, per soil particle i, a row accumulator with
//   inner(j, k, x_ij, ∇W_ij)     for a soil partner j (entry k of the inner rows),
//   boundary(j, k, x_ij, ∇W_ij)  for a dummy partner j (entry k of the boundary rows); a
//                                 Forces term returns its share of a_i from that dummy, which
//                                 the pass records (StepContext::boundary_pair_acceleration)
//                                 for the body that owns the dummy,
//   finish()                      to set particle i's rate or acceleration to the sum or add
//                                 the sum to it (the term's kWrites; effect.hpp, Write),
// and, for what it computes once per particle before the loop (σ/ρ², m/ρ, R), those it needs of
//   begin_prepare(ctx)                     once, serially (sizes, tables),
//   prepare_particles(ctx, begin, end)     on the soil particles [begin, end), from any thread,
//   end_prepare(ctx)                       once, serially, after every particle.
// A forces pass's preparation reads only each particle's own state, so the solver may run it in
// its rates pipeline, block by block right after the block's stress update, while σ and ρ are
// in cache (Capabilities::prepares_after_stress_update); otherwise the pass runs it itself.
// A term that reads W_ij (NeighbourRows::value at entry k) says so with
// kReadsKernelValues = true.
// The pass forms x_ij and ∇W_ij once a pair for all its terms and streams the neighbour rows
// once: beyond the cache, each extra pass over the rows costs about as much as its arithmetic.
// The terms are fixed at compile time (inlined into the loop); which passes a scene gets is
// decided in soil_pair_passes.cpp. A pass is one effect: its timer is the sum of its terms.
// A rates pass built to run the solver's stress update (StepContext::after_rates) calls it on
// each block of 64 particles right after the block's sums, while its rates are in the
// first-level cache.
#pragma once

#include <algorithm>
#include <string>
#include <type_traits>
#include <utility>

#include "core/parallel.hpp"
#include "model/effect.hpp"

namespace sphwall {

// The absent second term of a one-term pass: every call is empty and optimised away.
struct NoPairTerm {
  static constexpr std::string_view kName = "";
  static constexpr Write kWrites = Write::Adds;
  struct Row {
    void inner(int, std::size_t, const Vec2&, const Vec2&) {}
    void boundary(int, std::size_t, const Vec2&, const Vec2&) {}
    void finish() {}
  };
  Row row(StepContext&, std::size_t) const { return {}; }
};

// A row's share of a_i from dummy entry k: what its boundary() returns, or nothing (zero) for a
// term that adds no acceleration.
template <class Row>
inline constexpr bool kRowReacts = !std::is_void_v<decltype(std::declval<Row&>().boundary(
    0, std::size_t{}, std::declval<const Vec2&>(), std::declval<const Vec2&>()))>;

// Whether a term reads the kernel values W_ij (then the rows must hold them).
template <class Term>
constexpr bool reads_kernel_values() {
  if constexpr (requires { Term::kReadsKernelValues; }) {
    return Term::kReadsKernelValues;
  } else {
    return false;
  }
}

// Whether a term's rows read the predicted velocities (StepContext::predicted_velocity).
template <class Term>
bool reads_predicted_velocity(const Term& term) {
  if constexpr (requires { term.reads_predicted_velocity(); }) {
    return term.reads_predicted_velocity();
  } else {
    return false;
  }
}

template <class Term>
void begin_prepare(Term& term, StepContext& ctx) {
  if constexpr (requires { term.begin_prepare(ctx); }) term.begin_prepare(ctx);
}
template <class Term>
void prepare_particles(Term& term, StepContext& ctx, std::size_t begin, std::size_t end) {
  if constexpr (requires { term.prepare_particles(ctx, begin, end); }) {
    term.prepare_particles(ctx, begin, end);
  }
}
template <class Term>
void end_prepare(Term& term, StepContext& ctx) {
  if constexpr (requires { term.end_prepare(ctx); }) term.end_prepare(ctx);
}
template <class Term>
constexpr bool prepares_particles() {
  return requires(Term& t, StepContext& ctx) { t.prepare_particles(ctx, 0, 0); };
}

template <class Row>
Vec2 boundary_share(Row& row, int j, std::size_t k, const Vec2& xij, const Vec2& grad) {
  if constexpr (kRowReacts<Row>) {
    return row.boundary(j, k, xij, grad);
  } else {
    row.boundary(j, k, xij, grad);
    return Vec2::Zero();
  }
}

// One, two or three terms. The rows are plain local variables of the loop body, so that their
// sums stay in registers (held in a tuple, the compiler kept some in memory, a store and a load
// every pair).
template <class First, class Second = NoPairTerm, class Third = NoPairTerm>
class PairPass final : public Effect {
 public:
  // `runs_stress_update`: a Rates pass that calls StepContext::after_rates on its blocks.
  PairPass(Phase phase, bool runs_stress_update, First first, Second second = {}, Third third = {})
      : phase_(phase),
        runs_stress_update_(phase == Phase::Rates && runs_stress_update),
        first_(std::move(first)),
        second_(std::move(second)),
        third_(std::move(third)),
        name_(joined_name()) {}
  std::string_view name() const override { return name_; }
  // A term that sets its field never follows one that adds to a field.
  static_assert(First::kWrites == Write::Sets || Second::kWrites == Write::Adds);
  static_assert(Third::kWrites == Write::Adds);
  Capabilities capabilities() const override {
    return {.phases = {phase_},
            .writes = First::kWrites,
            .reads_kernel_values = reads_kernel_values<First>() || reads_kernel_values<Second>() ||
                                   reads_kernel_values<Third>(),
            .runs_in_blocks = phase_ == Phase::Rates,
            .runs_stress_update = runs_stress_update_,
            .prepares_after_stress_update = phase_ == Phase::Forces && kPreparesParticles,
            .writes_dummy_pair_forces = kReacts,
            .reads_predicted_velocity = reads_predicted_velocity(first_) ||
                                        reads_predicted_velocity(second_) ||
                                        reads_predicted_velocity(third_)};
  }
  // The terms, as built (for tests and measurement).
  const First& first() const { return first_; }
  const Second& second() const { return second_; }
  const Third& third() const { return third_; }
  void rates(StepContext& ctx) override { run(ctx); }
  void forces(StepContext& ctx) override { run(ctx); }
  void begin_blocks(StepContext& ctx) override { prepare_terms(ctx); }
  void begin_preparation_blocks(StepContext& ctx) override {
    begin_terms(ctx);
    prepared_in_blocks_ = true;
  }
  void prepare_block(StepContext& ctx, std::size_t begin, std::size_t end) override {
    prepare_particles(first_, ctx, begin, end);
    prepare_particles(second_, ctx, begin, end);
    prepare_particles(third_, ctx, begin, end);
  }
  void run_block(StepContext& ctx, std::size_t begin, std::size_t end) override {
    const ParticleUpdate* after_rates = runs_stress_update_ ? ctx.after_rates : nullptr;
    for (std::size_t sub = begin; sub < end; sub += kUpdateBlock) {
      const std::size_t sub_end = std::min(end, sub + kUpdateBlock);
      for (std::size_t i = sub; i < sub_end; ++i) sum_row(ctx, i);
      // In a loop of its own: the update's dependency chains (divisions, square roots) of
      // consecutive particles overlap, as they would not between two particles' pair sums.
      if (after_rates) (*after_rates)(sub, sub_end);
    }
  }

 private:
  // Particles a block of the update after the rates: it finds them in the first-level cache.
  static constexpr std::size_t kUpdateBlock = 64;

  static constexpr bool kPreparesParticles =
      prepares_particles<First>() || prepares_particles<Second>() || prepares_particles<Third>();

  void begin_terms(StepContext& ctx) {
    begin_prepare(first_, ctx);
    begin_prepare(second_, ctx);
    begin_prepare(third_, ctx);
  }
  // Every term's preparation, its particles in one parallel loop.
  void prepare_terms(StepContext& ctx) {
    begin_terms(ctx);
    if constexpr (kPreparesParticles) {
      for_each_block(ctx.particles.soil_count(), kUpdateBlock,
                     [&](std::size_t begin, std::size_t end) { prepare_block(ctx, begin, end); });
    }
    finish_preparation(ctx);
  }
  void finish_preparation(StepContext& ctx) {
    end_prepare(first_, ctx);
    end_prepare(second_, ctx);
    end_prepare(third_, ctx);
  }

  void run(StepContext& ctx) {
    // Prepared in the solver's rates pipeline (begin_preparation_blocks, prepare_block), or now.
    if (prepared_in_blocks_) {
      finish_preparation(ctx);
      prepared_in_blocks_ = false;
    } else {
      prepare_terms(ctx);
    }
    for_each_block(ctx.particles.soil_count(), kUpdateBlock,
                   [&](std::size_t begin, std::size_t end) { run_block(ctx, begin, end); });
  }

  // The terms' sums over particle i's rows.
  using FirstRow = decltype(std::declval<const First&>().row(std::declval<StepContext&>(), 0));
  using SecondRow = decltype(std::declval<const Second&>().row(std::declval<StepContext&>(), 0));
  using ThirdRow = decltype(std::declval<const Third&>().row(std::declval<StepContext&>(), 0));
  // Whether the pass adds accelerations from dummies, which their owners take back.
  static constexpr bool kReacts =
      kRowReacts<FirstRow> || kRowReacts<SecondRow> || kRowReacts<ThirdRow>;

  static std::string joined_name() {
    std::string name(First::kName);
    for (std::string_view more : {Second::kName, Third::kName}) {
      if (!more.empty()) name += "+" + std::string(more);
    }
    return name;
  }

  // A later term's share of a_i from dummy entry k, added to what the pass records.
  template <class Row>
  static void add_share(Row& row, Vec2& recorded, int j, std::size_t k, const Vec2& xij,
                        const Vec2& grad) {
    if constexpr (kRowReacts<Row>)
      recorded += boundary_share(row, j, k, xij, grad);
    else
      row.boundary(j, k, xij, grad);
  }

  void sum_row(StepContext& ctx, std::size_t i) {
    const ParticleSet& p = ctx.particles;
    const NeighbourRows& inner = ctx.neighbours.inner;
    const NeighbourRows& boundary = ctx.neighbours.boundary;
    if (i + NeighbourRows::kPrefetchAhead < p.soil_count())
      inner.prefetch_row(i + NeighbourRows::kPrefetchAhead);
    auto a = first_.row(ctx, i);
    auto b = second_.row(ctx, i);
    auto c = third_.row(ctx, i);
    const Vec2 xi = p.position[i];
    std::size_t entry = inner.begin_index(i);
    for (const auto& e : inner.row(i)) {
      const Vec2 xij = xi - p.position[e.j];
      const Vec2 grad = e.grad(xij);
      a.inner(e.j, entry, xij, grad);
      b.inner(e.j, entry, xij, grad);
      c.inner(e.j, entry, xij, grad);
      ++entry;
    }
    std::size_t k = boundary.begin_index(i);
    for (const auto& e : boundary.row(i)) {
      const Vec2 xij = xi - p.position[e.j];
      const Vec2 grad = e.grad(xij);
      if constexpr (kReacts) {
        // Each term's share recorded as the term writes its field (set or added), so that a
        // term's arithmetic is the same whether it shares a pass or has its own (the compiler
        // fuses a product into a multiply–add only when every use of it is an addition).
        Vec2& recorded = ctx.boundary_pair_acceleration[k];
        if constexpr (First::kWrites == Write::Sets) {
          recorded = boundary_share(a, e.j, k, xij, grad);
        } else {
          recorded += boundary_share(a, e.j, k, xij, grad);
        }
        add_share(b, recorded, e.j, k, xij, grad);
        add_share(c, recorded, e.j, k, xij, grad);
      } else {
        a.boundary(e.j, k, xij, grad);
        b.boundary(e.j, k, xij, grad);
        c.boundary(e.j, k, xij, grad);
      }
      ++k;
    }
    a.finish();
    b.finish();
    c.finish();
  }

  Phase phase_;
  bool runs_stress_update_;
  First first_;
  Second second_;
  Third third_;
  std::string name_;
  bool prepared_in_blocks_ = false;  // begin_preparation_blocks ran, finish_preparation not yet
};

}  // namespace sphwall
