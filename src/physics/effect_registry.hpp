// The one place where effects are constructed from a scene. An effect not selected here is
// never constructed and costs nothing.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/particles.hpp"
#include "physics/effect.hpp"
#include "scene/scene.hpp"

namespace sphwall {

struct ActiveEffect {
  std::unique_ptr<Effect> effect;
  std::string reason;  // "core", "listed in effects", "implied by [boundaries]", ...
};

std::vector<ActiveEffect> build_effects(const Scene& scene, const ParticleSet& particles);  // particles: for effects that size per-particle state

}  // namespace sphwall
