#include "model/bodies/wall_soil_interaction.hpp"

#include "core/geometry.hpp"
#include "core/parallel.hpp"

namespace sphwall {

Vec2 penalty_force(double mass, double signed_distance, const Vec2& outward_normal,
                   double contact_distance, double dt) {
  if (signed_distance >= contact_distance || dt <= 0.0) return Vec2::Zero();
  return 2.0 * mass * (contact_distance - signed_distance) / (dt * dt) * outward_normal;
}

WallSoilInteraction::WallSoilInteraction(std::size_t first_dummy, std::size_t end_dummy,
                                         Face faces, Face base, double contact_distance)
    : first_(first_dummy),
      end_(end_dummy),
      faces_(faces),
      base_(base),
      contact_distance_(contact_distance) {}

WallLoad WallSoilInteraction::apply(StepContext& ctx, const RigidBody& body,
                                    const std::vector<Vec2>& outline, double reference_height) {
  ParticleSet& p = ctx.particles;
  const std::size_t n = p.soil_count();
  force_.assign(n, Vec2::Zero());
  torque_.assign(n, 0.0);
  moment_.assign(n, 0.0);
  bearing_.assign(n, Bearing{});
  const Vec2 heel = outline[0], along = outline[1] - outline[0];
  const double base_length2 = along.squaredNorm();
  auto take = [&](std::size_t i, const Vec2& at, const Vec2& on_wall) {
    force_[i] += on_wall;
    torque_[i] += cross(at - body.position, on_wall);
    moment_[i] += (at.y() - reference_height) * on_wall.x();
  };
  for_each_particle(n, [&](std::size_t i) {
    Vec2 on_soil = Vec2::Zero();
    bool near_wall = false;
    std::size_t k = ctx.neighbours.boundary.begin_index(i);
    for (const auto& e : ctx.neighbours.boundary.row(i)) {
      const Vec2 a = ctx.boundary_pair_acceleration[k++];
      if (!is_wall(e.j)) continue;
      near_wall = true;
      const Vec2 f = p.mass[i] * a;  // on soil particle i from dummy j
      on_soil += f;
      take(i, p.position[e.j], -f);
    }
    if (!near_wall) return;
    const EdgeProximity edge = nearest_edge(outline, p.position[i]);
    const Vec2 normal = edge.outward_normal;  // out of the wall, into the soil
    const double signed_distance =
        point_in_polygon(outline, p.position[i]) ? -edge.distance : edge.distance;
    // On the short step that lands on an output time the penalty takes the stable step's time
    // scale: its acceleration also drives the next, full step's first half kick, and 1/Δt² of
    // the short step would fling the particle out (a 2,300 times too large push was seen).
    Vec2 contact =
        penalty_force(p.mass[i], signed_distance, normal, contact_distance_, ctx.stable_dt);
    const double normal_load = (on_soil + contact).dot(normal);
    const Face& face = edge.edge == 0 ? base_ : faces_;
    // Bearing on the base: beyond its line, between heel and toe (a foundation's particle).
    const double along_base = (p.position[i] - heel).dot(along) / base_length2;
    const bool bears_on_base = edge.edge == 0 && signed_distance > 0.0 && along_base >= 0.0 &&
                               along_base <= 1.0;
    const bool resists_shear = face.friction > 0.0 || face.shear_capacity > 0.0;
    if (resists_shear && normal_load > 0.0 && ctx.stable_dt > 0.0) {
      // docs/method.md §13, part 3: the shear that would stop the sliding within the step,
      // from the relative velocity and every other force on the particle (a^i holds them all
      // here: the wall's Forces phase comes after them), capped by the interface's strength.
      const Vec2 relative = p.velocity[i] - body.velocity_at(edge.nearest);
      const Vec2 to_stop = relative / ctx.stable_dt + p.acceleration[i];
      const Vec2 tangential = to_stop - to_stop.dot(normal) * normal;
      const double needed = tangential.norm();
      if (needed > 0.0) {
        const double strength = face.friction * normal_load + face.shear_capacity;
        const double magnitude = std::min(strength, p.mass[i] * needed);
        contact -= magnitude * tangential / needed;
        if (bears_on_base) bearing_[i].sliding = magnitude >= strength;
      }
    }
    if (bears_on_base) {
      Bearing& b = bearing_[i];
      if (!resists_shear) b.sliding = true;  // a smooth base takes no shear: it slides
      b.position = along_base;
      b.normal_load = normal_load;
    }
    p.acceleration[i] += contact / p.mass[i];
    take(i, edge.nearest, -contact);
  });
  WallLoad load;  // summed in particle order: independent of the thread count
  for (std::size_t i = 0; i < n; ++i) {
    load.force += force_[i];
    load.torque += torque_[i];
    load.horizontal_moment += moment_[i];
    const Bearing& bearing = bearing_[i];
    if (bearing.position < 0.0) continue;
    BaseLoad& b = load.base;
    b.force += force_[i];
    b.horizontal_moment += moment_[i];
    const double pressing = std::max(0.0, bearing.normal_load);
    if (bearing.position <= 0.25) b.heel_normal += pressing;
    if (bearing.position >= 0.75) b.toe_normal += pressing;
    if (bearing.sliding) b.sliding_normal += pressing;
  }
  // The base's outward normal points into the foundation; the soil presses the wall against it.
  if (base_length2 > 0.0) {
    const Vec2 tangent = along / std::sqrt(base_length2);
    const Vec2 outward(tangent.y(), -tangent.x());
    load.base.normal = -load.base.force.dot(outward);
    load.base.shear = load.base.force.dot(tangent);
  }
  return load;
}

}  // namespace sphwall
