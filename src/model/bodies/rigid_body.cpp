#include "model/bodies/rigid_body.hpp"

#include <cmath>

namespace sphwall {

Mat2 RigidBody::rotation() const {
  const double c = std::cos(angle), s = std::sin(angle);
  Mat2 r;
  r << c, -s, s, c;
  return r;
}

Vec2 RigidBody::to_world(const Vec2& body_point) const { return position + rotation() * body_point; }

Vec2 RigidBody::velocity_at(const Vec2& p) const {
  const Vec2 r = p - position;
  return velocity + angular_velocity * Vec2(-r.y(), r.x());
}

void RigidBody::kick(double half_dt) {
  if (motion == WallMotion::Fixed) {
    velocity.setZero();
    angular_velocity = 0.0;
    return;
  }
  if (motion == WallMotion::Prescribed) return;  // its V and Ω are set from the history
  velocity += half_dt * force / mass;
  angular_velocity += half_dt * torque / inertia;
}

void RigidBody::drift(double dt) {
  position += dt * velocity;
  angle += dt * angular_velocity;
}

}  // namespace sphwall
