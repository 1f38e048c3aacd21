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
};

// Elastic trial rate shared with the plastic models: 2G ė + K tr(ε̇) I plus rotation; returns
// the in-plane rate and writes the out-of-plane one (ε̇zz = 0 in plane strain).
Mat2 elastic_stress_rate(const Stress& stress, const Mat2& strain_rate, double spin,
                         const ElasticModuli& moduli, double& rate_zz);

}  // namespace sphwall
