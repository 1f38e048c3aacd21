#include "model/bodies/prescribed_motion.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/piecewise_linear.hpp"

namespace sphwall {

Vec2 PrescribedMotion::pivot_velocity(double t) const {
  return {piecewise_linear(velocity_x, t), piecewise_linear(velocity_y, t)};
}

double PrescribedMotion::angular_velocity(double t) const {
  return -piecewise_linear(rotation_rate, t) * std::numbers::pi / 180.0;
}

void PrescribedMotion::move(double t, RigidBody& body) const {
  const double omega = angular_velocity(t);
  const Vec2 arm = -(body.rotation() * pivot_in_body);  // x_c − x_p
  body.velocity = pivot_velocity(t) + omega * Vec2(-arm.y(), arm.x());
  body.angular_velocity = omega;
}

PrescribedMotion prescribed_motion_of(const WallSpec& wall, const std::vector<Vec2>& polygon,
                                      const Vec2& centre) {
  const Vec2 pivot = wall.pivot == "heel" ? polygon[0] : wall.pivot == "toe" ? polygon[1] : centre;
  return {wall.velocity_x, wall.velocity_y, wall.rotation_rate, pivot - centre};
}

std::optional<Exit> first_exit(std::vector<Vec2> outline, Vec2 pivot,
                               const PrescribedMotion& motion, const Vec2& lo, const Vec2& hi,
                               double start, double end) {
  constexpr int kSteps = 4000;
  const double dt = std::max(end - start, 0.0) / kSteps;
  auto outside = [&](const Vec2& x) {
    return x.x() < lo.x() || x.y() < lo.y() || x.x() > hi.x() || x.y() > hi.y();
  };
  for (int step = 0; step <= kSteps; ++step) {
    const double t = start + step * dt;
    for (const Vec2& x : outline) {
      if (outside(x)) return Exit{t, x};
    }
    if (step == kSteps) break;
    const double mid = t + 0.5 * dt;
    const Vec2 v = motion.pivot_velocity(mid);
    const double omega = motion.angular_velocity(mid);
    const double c = std::cos(omega * dt), s = std::sin(omega * dt);
    for (Vec2& x : outline) {
      const Vec2 r = x - pivot;
      x = pivot + Vec2(c * r.x() - s * r.y(), s * r.x() + c * r.y()) + dt * v;
    }
    pivot += dt * v;
  }
  return std::nullopt;
}

}  // namespace sphwall
