// Turns a validated Scene into particles: soil regions filled on the lattice, dummy layers
// behind each boundary. Geometry mistakes found here (empty or overlapping bodies) are scene
// errors with the location of the offending polygon.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "config/parameters.hpp"
#include "core/particles.hpp"
#include "model/materials/material.hpp"
#include "model/scene.hpp"

namespace sphwall {

struct Bodies {
  std::vector<std::string> names;  // body_id → region, boundary or wall name
  std::vector<std::pair<std::size_t, std::size_t>> wall_dummies;  // particle range per wall
};

// Density (kg/m³, that of water) given to the dummy particles of a scene without materials,
// which has no soil: only written to the output, as no sum reads a dummy's own density.
inline constexpr double kDummyDensityWithoutSoil = 1000.0;

// The keys of the particle building, below [sph]: the seeded perturbation of the soil's
// lattice (model/lattice_perturbation.hpp, docs/method.md §26).
void declare_particle_builder_parameters(std::vector<ParamSpec>& out);

// Throws SceneError on geometry mistakes. Soil particles stand on the dx lattice, each moved by
// the scene's lattice perturbation (none by default).
ParticleSet build_particles(const Scene& scene,
                            const std::vector<std::unique_ptr<Material>>& materials,
                            Bodies& bodies);

// The domain grown to hold every particle (dummy layers may reach past the domain).
Box grid_box(const Scene& scene, const ParticleSet& particles);

}  // namespace sphwall
