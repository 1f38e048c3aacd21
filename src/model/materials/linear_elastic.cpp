#include "model/materials/linear_elastic.hpp"

#include "model/component.hpp"

#include <cmath>

namespace sphwall {

LinearElastic::LinearElastic(double density, ElasticModuli moduli)
    : density_(density), moduli_(moduli), shear_(moduli.shear()), bulk_(moduli.bulk()) {}

double LinearElastic::wave_speed() const { return std::sqrt(moduli_.p_wave() / density_); }

Stress LinearElastic::update(const Stress& stress, const Mat2& strain_rate, double spin, double dt,
                             MaterialState&) const {
  const StressComponents sigma = components(stress);
  StressComponents rate = elastic_stress_rate(sigma, strain_rate, spin, shear_, bulk_);
  if (stress_integration() == StressIntegration::Midpoint ||
      stress_integration() == StressIntegration::MidpointReturn) {
    // eq. 7a.1: the rate again at σ + ½Δt σ̇; only the Jaumann terms depend on σ, linearly
    // (with no return, the midpoint return is this midpoint rule).
    rate = add_jaumann_rotation(rate, scaled(rate, 0.5 * dt), spin);
  }
  return to_stress(advanced(sigma, rate, dt));
}

MaterialComponent linear_elastic_material() {
  return {
      .model = "linear_elastic",
      .meaning = "hypo-elastic soil with the Jaumann stress rate (docs/method.md §7)",
      .build = [](const MaterialSpec& spec) -> std::unique_ptr<Material> {
        return std::make_unique<LinearElastic>(
            spec.density, ElasticModuli{spec.youngs_modulus, spec.poisson_ratio});
      },
  };
}

}  // namespace sphwall
