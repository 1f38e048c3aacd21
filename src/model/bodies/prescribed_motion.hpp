// A rigid body moved by the user (docs/method.md §11a): the velocity of a point of the body (its
// pivot) and the body's rotation rate as piecewise-linear histories of time. The body's centre
// of mass then moves at
//   V = v_p(t) + Ω(t) × (x_c − x_p)                                               (eq. 11a.1)
// with x_p the pivot, carried with the body. The soil's load on it is its reaction.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/types.hpp"
#include "model/bodies/rigid_body.hpp"
#include "model/bodies/wall_spec.hpp"

namespace sphwall {

using History = std::vector<std::pair<double, double>>;

struct PrescribedMotion {
  History velocity_x;     // of the pivot, m/s
  History velocity_y;
  History rotation_rate;  // deg/s, positive leaning forward (clockwise), as the wall's tilt
  Vec2 pivot_in_body = Vec2::Zero();  // the pivot relative to the centre of mass, body frame

  Vec2 pivot_velocity(double t) const;
  double angular_velocity(double t) const;  // Ω, rad/s, counter-clockwise
  // Sets the body's V and Ω at time t (eq. 11a.1).
  void move(double t, RigidBody& body) const;
};

// The wall's prescribed motion as its table gives it, its pivot in the frame of `polygon` (the
// wall's heel, toe, front top, back top) whose centre of mass is `centre`: the heel, the toe or
// the centre itself.
PrescribedMotion prescribed_motion_of(const WallSpec& wall, const std::vector<Vec2>& polygon,
                                      const Vec2& centre);

// Where the outline first leaves the box [lo, hi] when its points move rigidly with the pivot
// `pivot` under `motion` from t = start to `end` (4000 midpoint steps): the time and the
// point, or nothing.
struct Exit {
  double time;
  Vec2 point;
};
std::optional<Exit> first_exit(std::vector<Vec2> outline, Vec2 pivot,
                               const PrescribedMotion& motion, const Vec2& lo, const Vec2& hi,
                               double start, double end);

}  // namespace sphwall
