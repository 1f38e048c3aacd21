// 2D rigid-body state and its kick–drift integration (paper eq. 30):
//   M dV/dt = F,   I dΩ/dt = T   (T about the centre of mass),
// or held fixed, or moved at a velocity the user prescribes (prescribed_motion.hpp).
#pragma once

#include "core/types.hpp"

namespace sphwall {

enum class WallMotion { Free, Fixed, Prescribed };

struct RigidBody {
  double mass = 0.0;     // per unit thickness, kg/m
  double inertia = 0.0;  // about the centre of mass, kg·m
  Vec2 position = Vec2::Zero();  // centre of mass
  double angle = 0.0;            // counter-clockwise, rad
  Vec2 velocity = Vec2::Zero();
  double angular_velocity = 0.0;
  Vec2 force = Vec2::Zero();  // last resultant, N/m
  double torque = 0.0;        // last resultant about the centre of mass, N
  WallMotion motion = WallMotion::Free;

  Mat2 rotation() const;
  Vec2 to_world(const Vec2& body_point) const;  // body frame: origin at the centre of mass
  Vec2 velocity_at(const Vec2& world_point) const;

  void kick(double half_dt);  // V += ½Δt F/M, Ω += ½Δt T/I (only when free)
  void drift(double dt);      // X += Δt V, θ += Δt Ω
};

// z-component of a × b.
inline double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

}  // namespace sphwall
