#include "core/particles.hpp"

#include <stdexcept>

namespace sphwall {

void ParticleSet::add_soil(const Vec2& x, double m, double rho, int body, int material, double c) {
  if (boundary_count() != 0) {
    throw std::logic_error("soil particles must be added before boundary particles");
  }
  position.push_back(x);
  velocity.push_back(Vec2::Zero());
  initial_position.push_back(x);
  mass.push_back(m);
  density.push_back(rho);
  body_id.push_back(body);
  acceleration.push_back(Vec2::Zero());
  density_rate.push_back(0.0);
  stress.push_back(Stress{});
  strain_rate.push_back(Mat2::Zero());
  spin.push_back(0.0);
  material_id.push_back(material);
  sound_speed.push_back(c);
  material_state.push_back(MaterialState{});
  ++soil_count_;
}

void ParticleSet::add_boundary(const Vec2& x, double m, double rho, int body, const Vec2& normal,
                               double depth, const Mat2& reflection, SlipCondition slip) {
  position.push_back(x);
  velocity.push_back(Vec2::Zero());
  initial_position.push_back(x);
  mass.push_back(m);
  density.push_back(rho);
  body_id.push_back(body);
  boundary_normal.push_back(normal);
  boundary_depth.push_back(depth);
  boundary_velocity.push_back(Vec2::Zero());
  boundary_slip.push_back(slip);
  boundary_reflection.push_back(reflection);
}

}  // namespace sphwall
