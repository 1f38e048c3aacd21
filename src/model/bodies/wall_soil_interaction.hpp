// Forces between the soil and a rigid wall (docs/method.md §13, paper §2.4).
// - Pair terms: the wall's band of dummy particles is a moving boundary; the soil feels it
//   through the pair terms of the forces pass (stress, viscosity, artificial stress), each
//   written once for soil and dummy partners alike. The pass records each dummy's share of a_i
//   (StepContext::boundary_pair_acceleration); the wall takes −m_i times it, at the dummy.
// - Penalty: with d the signed distance of a soil particle from the wall's surface (negative
//   inside), a particle closer than d0 is pushed out along the surface normal,
//   f_n = 2 m_i (d0 − d) / Δt² (χ = 0): it grows with depth and always points out of the wall.
// - Friction: Coulomb, |f_τ| ≤ μ_s f_n with f_n the soil's normal load on that particle (pair
//   terms and penalty), only where that load presses the particle onto the wall; opposing the
//   tangential velocity relative to the wall and never reversing it in one step. μ_s and the
//   adhesion are the back's on every face but the base (the outline's first edge, heel to
//   toe), which takes the base's own: a wall on a soil foundation (docs/method.md §13).
// The wall receives −(all of these): equal and opposite, summed in particle order.
#pragma once

#include <vector>

#include "model/bodies/rigid_body.hpp"
#include "model/effect.hpp"

namespace sphwall {

// The share of the soil's load that a soil foundation puts on the wall's base: the loads of the
// particles below the base's line (outside the wall across its first edge, heel to toe, and
// between the two), which only a wall standing on soil has (docs/method.md §13).
struct BaseLoad {
  Vec2 force = Vec2::Zero();      // on the wall, N/m
  double normal = 0.0;            // its part along the base's inward normal (pressing), N/m
  double shear = 0.0;             // its part along the base from heel to toe, N/m
  double heel_normal = 0.0;       // the normal load of the base's quarter at the heel, N/m
  double toe_normal = 0.0;        // and of its quarter at the toe, N/m
  double sliding_normal = 0.0;    // the normal load of particles whose shear is at its bound
  double horizontal_moment = 0.0;  // its share of WallLoad::horizontal_moment
};

struct WallLoad {
  Vec2 force = Vec2::Zero();  // on the wall, N/m
  double torque = 0.0;        // about the wall's centre of mass, N
  // Σ (y − y_ref) F_x of the load's horizontal parts: its point of action is y_ref + this/F_x.
  double horizontal_moment = 0.0;
  BaseLoad base;              // the part of all this that the foundation puts on the base
};

// The penalty push on a soil particle of mass `mass` at signed distance `signed_distance` (m,
// negative inside the wall) from the surface whose outward normal is `outward_normal`:
// 2 m (d0 − d) / Δt² along the normal when d < d0, else zero (paper §2.4, signed).
Vec2 penalty_force(double mass, double signed_distance, const Vec2& outward_normal,
                   double contact_distance, double dt);

class WallSoilInteraction {
 public:
  // The shear on a pressing particle is at most soil_friction × its normal load +
  // shear_capacity (the adhesion c_w times the particle's share dx of the back).
  struct Face {
    double friction = 0.0;        // μ_s (tan δ on the back, μ on the base)
    double shear_capacity = 0.0;  // adhesion × dx, N/m
  };
  WallSoilInteraction(std::size_t first_dummy, std::size_t end_dummy, Face faces, Face base,
                      double contact_distance);

  // Adds penalty and friction accelerations to the soil; returns the soil's load on the wall:
  // the pair forces its dummies gave the soil taken back, and the penalty and friction.
  WallLoad apply(StepContext& ctx, const RigidBody& body, const std::vector<Vec2>& outline,
                 double reference_height);

 private:
  bool is_wall(int j) const {
    return static_cast<std::size_t>(j) >= first_ && static_cast<std::size_t>(j) < end_;
  }
  std::size_t first_, end_;
  Face faces_, base_;
  double contact_distance_;
  std::vector<Vec2> force_;  // per soil particle, on the wall
  std::vector<double> torque_, moment_;
  // Per soil particle, how it bears on the base: where along it (0 heel, 1 toe; −1 when it
  // does not), its normal load on the wall there, and whether its shear is at the bound.
  struct Bearing {
    double position = -1.0;
    double normal_load = 0.0;
    bool sliding = false;
  };
  std::vector<Bearing> bearing_;
};

}  // namespace sphwall
