// Hypo-elastic soil: σ̇ = Jaumann rotation + 2G ė + K tr(ε̇) I (docs/method.md §7).
#pragma once

#include "model/materials/material.hpp"

namespace sphwall {

class LinearElastic final : public Material {
 public:
  LinearElastic(double density, ElasticModuli moduli);
  std::string_view model() const override { return "linear_elastic"; }
  double density() const override { return density_; }
  double wave_speed() const override;
  Stress update(const Stress& stress, const Mat2& strain_rate, double spin, double dt,
                MaterialState& state) const override;

 private:
  double density_;
  ElasticModuli moduli_;
  double shear_;  // G, from moduli_ once
  double bulk_;   // K
};

// Elastic trial rate shared with the plastic models (docs/method.md §7): the Jaumann rotation
// σ·ω̇ᵀ + ω̇·σ with ω̇ = [[0, ω], [−ω, 0]] (σzz does not rotate in plane strain), plus
// 2G ė + K tr(ε̇) I with ė = ε̇ − ⅓ tr(ε̇) I; ε̇zz = 0, so ė_zz = −⅓ tr(ε̇). G is the shear
// and K the bulk modulus.
// The Jaumann terms of a rate at σ, [[2ω σxy, ω(σyy − σxx)], [·, −2ω σxy]] (docs/method.md §7),
// added to `rate`.
inline StressComponents add_jaumann_rotation(StressComponents rate, const StressComponents& sigma,
                                             double spin) {
  rate.xx += 2.0 * spin * sigma.xy;
  rate.yy -= 2.0 * spin * sigma.xy;
  rate.xy += spin * (sigma.yy - sigma.xx);
  return rate;
}

inline StressComponents scaled(const StressComponents& c, double factor) {
  return {factor * c.xx, factor * c.yy, factor * c.xy, factor * c.zz};
}

// σ + Δt σ̇, component by component.
inline StressComponents advanced(const StressComponents& sigma, const StressComponents& rate,
                                 double dt) {
  return {sigma.xx + dt * rate.xx, sigma.yy + dt * rate.yy, sigma.xy + dt * rate.xy,
          sigma.zz + dt * rate.zz};
}

inline StressComponents elastic_stress_rate(const StressComponents& sigma, const Mat2& strain_rate,
                                            double spin, double G, double K) {
  const double exx = strain_rate(0, 0), eyy = strain_rate(1, 1), exy = strain_rate(0, 1);
  const double volumetric = exx + eyy;
  const double third = volumetric / 3.0;
  return {2.0 * spin * sigma.xy + 2.0 * G * (exx - third) + K * volumetric,
          -2.0 * spin * sigma.xy + 2.0 * G * (eyy - third) + K * volumetric,
          spin * (sigma.yy - sigma.xx) + 2.0 * G * exy, 2.0 * G * (-third) + K * volumetric};
}

}  // namespace sphwall
