#include "materials/linear_elastic.hpp"

#include <cmath>

namespace sphwall {

Mat2 jaumann_rotation(const Mat2& sigma, double spin) {
  Mat2 omega;
  omega << 0.0, spin, -spin, 0.0;
  return sigma * omega.transpose() + omega * sigma;
}

Mat2 elastic_stress_rate(const Stress& stress, const Mat2& strain_rate, double spin,
                         const ElasticModuli& moduli, double& rate_zz) {
  const double G = moduli.shear();
  const double K = moduli.bulk();
  const double volumetric = strain_rate.trace();  // ε̇zz = 0
  // Deviatoric strain rate ė = ε̇ − ⅓ tr(ε̇) I, its zz entry is −⅓ tr(ε̇).
  const Mat2 deviatoric = strain_rate - (volumetric / 3.0) * Mat2::Identity();
  rate_zz = 2.0 * G * (-volumetric / 3.0) + K * volumetric;
  return jaumann_rotation(stress.plane, spin) + 2.0 * G * deviatoric +
         K * volumetric * Mat2::Identity();
}

LinearElastic::LinearElastic(double density, ElasticModuli moduli)
    : density_(density), moduli_(moduli) {}

double LinearElastic::wave_speed() const { return std::sqrt(moduli_.p_wave() / density_); }

Stress LinearElastic::update(const Stress& stress, const Mat2& strain_rate, double spin, double dt,
                             MaterialState&) const {
  double rate_zz = 0.0;
  const Mat2 rate = elastic_stress_rate(stress, strain_rate, spin, moduli_, rate_zz);
  Stress out;
  out.plane = stress.plane + dt * rate;
  out.zz = stress.zz + dt * rate_zz;
  return out;
}

}  // namespace sphwall
