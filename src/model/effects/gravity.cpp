#include "model/effects/gravity.hpp"

#include <algorithm>

#include "core/parallel.hpp"
#include "core/piecewise_linear.hpp"
#include "model/component.hpp"

namespace sphwall {

double GravitySchedule::at(double t) const {
  if (factors.empty()) return acceleration;
  return acceleration * piecewise_linear(factors, t);
}

double GravitySchedule::peak() const {
  double f = 0.0;
  for (const auto& [t, factor] : factors) f = std::max(f, factor);
  return f * acceleration;
}

GravitySchedule gravity_schedule(const Scene& scene) {
  const Section s = scene.section("gravity");
  return {s.real("acceleration"), s.pairs("schedule")};
}

void Gravity::forces(StepContext& ctx) {
  const double g = schedule_.at(ctx.time);
  ParticleSet& p = ctx.particles;
  for_each_particle_light(p.soil_count(), [&](std::size_t i) { p.acceleration[i].y() -= g; });
}

namespace {

void declare(Declarations& d) {
  d.real("acceleration", "m/s^2", "9.81", {0.0, 1000.0}, "1 g: gravitational acceleration");
  auto& s = d.add("schedule", ParamType::Schedule, "s, -", "[[0.0, 1.0]]",
                  "piecewise-linear g(t)/g as [time, multiple of g] pairs");
  s.min_items = 1;
  s.min = 0.0;
  s.max = 1000.0;
}

std::vector<ActiveEffect> build(const BuildContext& ctx, const std::string& reason) {
  return one_effect(std::make_unique<Gravity>(gravity_schedule(ctx.scene)), reason);
}

}  // namespace

EffectComponent gravity_component() {
  return {.name = "gravity",
          .meaning = "body force g(t) from [gravity] (docs/method.md §14)",
          .table = "gravity",
          .declare = declare,
          .build = build};
}

}  // namespace sphwall
