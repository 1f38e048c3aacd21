#include "solver/simulation.hpp"

#include "core/kernel.hpp"
#include "model/initial_stress.hpp"

namespace sphwall {

ScanLimits scan_limits(const Scene& scene) {
  ScanLimits limits{scene.domain, {}, scene.max_compression, scene.max_expansion};
  for (const auto& m : scene.materials) limits.reference_density.push_back(m.density);
  return limits;
}

HealthChecks health_checks(const Scene& scene) {
  MaterialNames names;
  for (const auto& m : scene.materials) {
    names.names.push_back(m.name);
    names.youngs_modulus.push_back(m.youngs_modulus);
  }
  HealthLimits health{scene.min_dt_fraction, scene.max_penetration_over_dx * scene.dx};
  return HealthChecks(health, names, scene.cfl);
}

std::unique_ptr<Simulation> make_simulation(Scene scene, const Catalogue& catalogue,
                                            InitialState initial) {
  auto sim = std::make_unique<Simulation>();
  sim->scene = std::move(scene);
  const Scene& s = sim->scene;
  auto materials = catalogue.build_materials(s);
  sim->particles = build_particles(s, materials, sim->bodies);
  if (initial == InitialState::FromScene) apply_initial_stress(s, sim->particles);
  auto effects = catalogue.build_effects(s, sim->particles, sim->bodies);
  sim->loop = std::make_unique<TimeLoop>(sim->particles, std::move(materials), std::move(effects),
                                         make_kernel(s.kernel, s.smoothing_length()),
                                         grid_box(s, sim->particles), s.cfl, scan_limits(s),
                                         health_checks(s), s.verlet_skin_over_h);
  return sim;
}

}  // namespace sphwall
