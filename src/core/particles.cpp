#include "core/particles.hpp"

#include <algorithm>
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
  soil_id.push_back(static_cast<int>(soil_count_));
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

namespace {

template <class T>
void permute_prefix(std::vector<T>& values, const std::vector<int>& order) {
  std::vector<T> moved(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) moved[k] = values[order[k]];
  std::copy(moved.begin(), moved.end(), values.begin());
}

template <class T>
std::size_t bytes_of(const std::vector<T>& values) {
  return values.capacity() * sizeof(T);
}

}  // namespace

void ParticleSet::permute_soil(const std::vector<int>& order) {
  if (order.size() != soil_count_) throw std::logic_error("permutation of the wrong size");
  // Shared arrays: only their soil prefix moves.
  permute_prefix(position, order);
  permute_prefix(velocity, order);
  permute_prefix(initial_position, order);
  permute_prefix(mass, order);
  permute_prefix(density, order);
  permute_prefix(body_id, order);
  // Soil arrays.
  permute_prefix(soil_id, order);
  permute_prefix(acceleration, order);
  permute_prefix(density_rate, order);
  permute_prefix(stress, order);
  permute_prefix(strain_rate, order);
  permute_prefix(spin, order);
  permute_prefix(material_id, order);
  permute_prefix(sound_speed, order);
  permute_prefix(material_state, order);
}

std::vector<std::size_t> ParticleSet::slots_by_id() const {
  std::vector<std::size_t> slot(size());
  for (std::size_t i = 0; i < soil_count_; ++i) slot[static_cast<std::size_t>(soil_id[i])] = i;
  for (std::size_t i = soil_count_; i < size(); ++i) slot[i] = i;
  return slot;
}

template <class Self, class F>
void ParticleSet::visit_arrays(Self& self, F&& f) {
  f(self.position), f(self.velocity), f(self.initial_position), f(self.mass), f(self.density);
  f(self.body_id), f(self.soil_id), f(self.acceleration), f(self.density_rate), f(self.stress);
  f(self.strain_rate), f(self.spin), f(self.material_id), f(self.sound_speed);
  f(self.material_state), f(self.boundary_normal), f(self.boundary_depth);
  f(self.boundary_velocity), f(self.boundary_slip), f(self.boundary_reflection);
}

void ParticleSet::shrink_to_fit() {
  visit_arrays(*this, [](auto& values) { values.shrink_to_fit(); });
}

std::size_t ParticleSet::memory_bytes() const {
  std::size_t bytes = 0;
  visit_arrays(*this, [&](const auto& values) { bytes += bytes_of(values); });
  return bytes;
}

}  // namespace sphwall
