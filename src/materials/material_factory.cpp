#include <stdexcept>

#include "materials/linear_elastic.hpp"
#include "materials/material.hpp"
#include "scene/scene.hpp"

namespace sphwall {

std::unique_ptr<Material> make_material(const MaterialSpec& spec) {
  const ElasticModuli moduli{spec.youngs_modulus, spec.poisson_ratio};
  if (spec.model == "linear_elastic") return std::make_unique<LinearElastic>(spec.density, moduli);
  throw std::invalid_argument("unknown material model '" + spec.model + "'");
}

}  // namespace sphwall
