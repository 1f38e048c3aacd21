#include "model/effects/fixed_boundary_load.hpp"

#include "contract/run_folder.hpp"
#include "core/parallel.hpp"
#include "model/component.hpp"

namespace sphwall {

void FixedBoundaryLoad::kick(StepContext&, double half_dt) { impulse_ += half_dt * force_; }

void FixedBoundaryLoad::forces(StepContext& ctx) {
  const ParticleSet& p = ctx.particles;
  const std::size_t n = p.soil_count();
  per_particle_.assign(n, Vec2::Zero());
  for_each_particle_light(n, [&](std::size_t i) {
    Vec2 on_soil = Vec2::Zero();
    std::size_t k = ctx.neighbours.boundary.begin_index(i);
    for (const auto& e : ctx.neighbours.boundary.row(i)) {
      const Vec2& a = ctx.boundary_pair_acceleration[k++];
      if (fixed(static_cast<std::size_t>(e.j))) on_soil += a;
    }
    per_particle_[i] = -p.mass[i] * on_soil;
  });
  force_ = Vec2::Zero();  // summed in particle order: independent of the thread count
  for (std::size_t i = 0; i < n; ++i) force_ += per_particle_[i];
  for (const RigidWall* w : walls_) force_ -= w->force_from_fixed_boundaries();
}

std::vector<SeriesColumn> FixedBoundaryLoad::series_columns() const {
  namespace c = contract::column;
  return {{c::kBoundaryForceX, "N/m"},
          {c::kBoundaryForceY, "N/m"},
          {c::kBoundaryImpulseX, "N*s/m"},
          {c::kBoundaryImpulseY, "N*s/m"}};
}

void FixedBoundaryLoad::append_series(std::vector<double>& row) const {
  for (double v : {force_.x(), force_.y(), impulse_.x(), impulse_.y()}) row.push_back(v);
}

void FixedBoundaryLoad::save_state(EffectState& out) const {
  out.arrays["load"] = {force_.x(), force_.y(), impulse_.x(), impulse_.y()};
}

void FixedBoundaryLoad::restore_state(const EffectState& in) {
  const auto& s = in.get("load", 4);
  force_ = {s[0], s[1]};
  impulse_ = {s[2], s[3]};
}

namespace {

std::optional<std::string> implied(const Scene& scene) {
  if (scene.boundaries.empty()) return std::nullopt;
  return "implied by [boundaries]";
}

std::vector<ActiveEffect> build(const BuildContext& ctx, const std::string& reason) {
  std::vector<const RigidWall*> walls;
  for (const auto& a : ctx.built) {
    if (const auto* w = dynamic_cast<const RigidWall*>(a.effect.get())) walls.push_back(w);
  }
  return one_effect(std::make_unique<FixedBoundaryLoad>(ctx.bodies.wall_dummies, walls), reason);
}

}  // namespace

EffectComponent fixed_boundary_load_component() {
  return {.name = "fixed_boundary_load",
          .meaning =
              "the force and impulse the fixed boundaries take from the soil and the "
              "walls (docs/method.md §13)",
          .listable = false,
          .placement = Placement::Bodies,
          .table = "",
          .implied = implied,
          .build = build};
}

}  // namespace sphwall
