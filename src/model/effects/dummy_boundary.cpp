#include "model/effects/dummy_boundary.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "core/parallel.hpp"
#include "core/geometry.hpp"
#include "model/component.hpp"

namespace sphwall {

Vec2 DummyBoundary::dummy_velocity(const Vec2& x_soil, const Vec2& v_soil, const Vec2& x_dummy,
                                   const Vec2& normal, double depth, const Vec2& v_wall,
                                   SlipCondition slip) const {
  // d_A: distance of the soil particle to the surface plane through B's nearest surface point.
  const double d_a = (x_soil - x_dummy).dot(normal) - depth;
  const double beta = d_a > 0.0 ? std::min(beta_max_, 1.0 + depth / d_a) : beta_max_;
  if (slip == SlipCondition::NoSlip) return (1.0 - beta) * v_soil + beta * v_wall;
  const double vn = v_soil.dot(normal);
  const double wn = v_wall.dot(normal);
  return v_soil - vn * normal + ((1.0 - beta) * vn + beta * wn) * normal;
}

void DummyBoundary::prepare(StepContext& ctx) {
  ctx.boundary_pair_velocity.resize(ctx.neighbours.boundary.total());
  if (ctx.boundary_pair_predicted_velocity) {
    ctx.boundary_pair_predicted_velocity->resize(ctx.neighbours.boundary.total());
  }
  for_each_block(ctx.particles.soil_count(), 256,
                 [&](std::size_t begin, std::size_t end) { run_block(ctx, begin, end); });
}

void DummyBoundary::run_block(StepContext& ctx, std::size_t begin, std::size_t end) {
  const ParticleSet& p = ctx.particles;
  const auto& rows = ctx.neighbours.boundary;
  const std::size_t first_dummy = p.soil_count();
  for (std::size_t i = begin; i < end; ++i) {
    std::size_t k = rows.begin_index(i);
    for (const auto& e : rows.row(i)) {
      const std::size_t b = static_cast<std::size_t>(e.j) - first_dummy;
      ctx.boundary_pair_velocity[k] =
          dummy_velocity(p.position[i], p.velocity[i], p.position[e.j], p.boundary_normal[b],
                         p.boundary_depth[b], p.boundary_velocity[b], p.boundary_slip[b]);
      // The same mirror of the soil's predicted velocity, for the Forces phase (eq. 16.1);
      // the wall's own velocity stays its half step's.
      if (ctx.boundary_pair_predicted_velocity) {
        (*ctx.boundary_pair_predicted_velocity)[k] = dummy_velocity(
            p.position[i], (*ctx.predicted_velocity)[i], p.position[e.j], p.boundary_normal[b],
            p.boundary_depth[b], p.boundary_velocity[b], p.boundary_slip[b]);
      }
      ++k;
    }
  }
}

std::optional<HealthViolation> DummyBoundary::check_health(const StepContext& ctx,
                                                           const HealthLimits& limits) const {
  const ParticleSet& p = ctx.particles;
  for (std::size_t i = 0; i < p.soil_count(); ++i) {
    if (ctx.neighbours.boundary.row(i).size() == 0) continue;  // far from every solid
    for (const auto& s : surfaces_) {
      const auto behind = behind_surface(s.polyline, p.position[i], s.thickness);
      if (!behind || behind->depth <= limits.max_penetration) continue;
      return HealthViolation{
          i, fmt::format("position ({:.4g}, {:.4g}) m lies {:.3g} m behind boundary '{}'",
                         p.position[i].x(), p.position[i].y(), behind->depth, s.name),
          "the dummy particles could not hold the soil back: lower time.cfl, or give the "
          "boundary more layers (boundaries.NAME.layers)"};
    }
  }
  return std::nullopt;
}

namespace {

void declare(Declarations& d) {
  d.real("beta_max", "-", "1.5", {1.0, 3.0},
         "cap on β = 1 + d_B/d_A of the no-slip dummy velocity (Morris 1997)");
}

std::optional<std::string> implied(const Scene& scene) {
  if (scene.boundaries.empty()) return std::nullopt;
  return "implied by [boundaries]";
}

std::vector<ActiveEffect> build(const BuildContext& ctx, const std::string& reason) {
  const Scene& scene = ctx.scene;
  std::vector<DummyBoundary::Surface> surfaces;
  for (const auto& b : scene.boundaries) {
    surfaces.push_back({b.name, b.polyline, b.layers * scene.dx});
  }
  const double beta_max = scene.section("boundary").real("beta_max");
  return one_effect(std::make_unique<DummyBoundary>(beta_max, std::move(surfaces)), reason);
}

}  // namespace

EffectComponent dummy_boundary_component() {
  return {.name = "dummy_boundary",
          .meaning = "fixed boundaries as Bui/Morris dummy particles (docs/method.md §10)",
          .listable = false, .placement = Placement::First, .table = "boundary",
          .declare = declare, .implied = implied, .build = build};
}

}  // namespace sphwall
