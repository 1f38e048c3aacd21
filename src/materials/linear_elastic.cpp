#include "materials/linear_elastic.hpp"

#include <cmath>

namespace sphwall {

LinearElastic::LinearElastic(double density, ElasticModuli moduli)
    : density_(density), moduli_(moduli), shear_(moduli.shear()), bulk_(moduli.bulk()) {}

double LinearElastic::wave_speed() const { return std::sqrt(moduli_.p_wave() / density_); }

Stress LinearElastic::update(const Stress& stress, const Mat2& strain_rate, double spin, double dt,
                             MaterialState&) const {
  double rate_zz = 0.0;
  const Mat2 rate = elastic_stress_rate(stress, strain_rate, spin, shear_, bulk_, rate_zz);
  Stress out;
  out.plane = stress.plane + dt * rate;
  out.zz = stress.zz + dt * rate_zz;
  return out;
}

}  // namespace sphwall
