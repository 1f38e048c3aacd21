// Hypo-elastic soil: σ̇ = Jaumann rotation + 2G ė + K tr(ε̇) I (physics.md §4 without λ̇).
#pragma once

#include "materials/material.hpp"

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

// Elastic trial rate shared with the plastic models: 2G ė + K tr(ε̇) I plus rotation, with
// shear modulus G and bulk modulus K; returns the in-plane rate and writes the out-of-plane one
// (ε̇zz = 0 in plane strain). Inline: it runs once per particle and step.
inline Mat2 elastic_stress_rate(const Stress& stress, const Mat2& strain_rate, double spin,
                                double G, double K, double& rate_zz) {
  const double volumetric = strain_rate.trace();  // ε̇zz = 0
  // Deviatoric strain rate ė = ε̇ − ⅓ tr(ε̇) I, its zz entry is −⅓ tr(ε̇).
  const Mat2 deviatoric = strain_rate - (volumetric / 3.0) * Mat2::Identity();
  rate_zz = 2.0 * G * (-volumetric / 3.0) + K * volumetric;
  return jaumann_rotation(stress.plane, spin) + 2.0 * G * deviatoric +
         K * volumetric * Mat2::Identity();
}

}  // namespace sphwall
