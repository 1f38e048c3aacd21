#include "model/catalogue.hpp"

#include <stdexcept>
#include <string>

#include "model/scene_parameters.hpp"

namespace sphwall {

// Each component's description, defined in its own unit.
#define SPHWALL_EFFECT(name) EffectComponent name##_component();
#define SPHWALL_MATERIAL(name) MaterialComponent name##_material();
#include "model/catalogue.def"
#undef SPHWALL_EFFECT
#undef SPHWALL_MATERIAL

Catalogue::Catalogue() {
#define SPHWALL_EFFECT(name) effects_.push_back(name##_component());
#define SPHWALL_MATERIAL(name) materials_.push_back(name##_material());
#include "model/catalogue.def"
#undef SPHWALL_EFFECT
#undef SPHWALL_MATERIAL
}

const EffectComponent* Catalogue::effect(std::string_view name) const {
  for (const auto& c : effects_) {
    if (c.name == name) return &c;
  }
  return nullptr;
}

const MaterialComponent* Catalogue::material(std::string_view model) const {
  for (const auto& c : materials_) {
    if (c.model == model) return &c;
  }
  return nullptr;
}

ParameterTable Catalogue::parameters() const {
  std::vector<std::string> listable, models;
  for (const auto& c : effects_) {
    if (c.listable) listable.emplace_back(c.name);
  }
  for (const auto& c : materials_) models.emplace_back(c.model);
  std::vector<ParamSpec> specs = scene_parameters(listable, models);
  // Each key carries the name of the component that declared it (the key reference).
  const auto declared_by = [&](std::size_t from, const std::string& name) {
    for (std::size_t k = from; k < specs.size(); ++k) specs[k].component = name;
  };
  declared_by(0, "scene");
  for (const auto& c : effects_) {
    const std::size_t from = specs.size();
    Declarations table(specs, std::string(c.table));
    if (c.declare) c.declare(table);
    declared_by(from, std::string(c.name));
  }
  for (const auto& c : materials_) {
    const std::size_t from = specs.size();
    Declarations material(specs, "materials.*");
    if (c.declare) c.declare(material);
    declared_by(from, "material " + std::string(c.model));
  }
  return ParameterTable(std::move(specs));
}

std::vector<ActiveEffect> Catalogue::build_effects(const Scene& scene, const ParticleSet& particles,
                                                   const Bodies& bodies) const {
  std::vector<ActiveEffect> out;
  auto add = [&](const EffectComponent& c, const std::string& reason) {
    const BuildContext ctx{scene, particles, bodies, out};
    for (auto& e : c.build(ctx, reason)) out.push_back(std::move(e));
  };
  auto add_implied = [&](Placement placement) {
    for (const auto& c : effects_) {
      if (c.placement != placement || !c.implied) continue;
      if (c.listable && scene.has_effect(std::string(c.name))) continue;  // built where listed
      if (const auto reason = c.implied(scene)) add(c, *reason);
    }
  };
  add_implied(Placement::First);
  for (const auto& name : scene.effects) {
    const EffectComponent* c = effect(name);
    if (!c || !c->listable) throw std::invalid_argument("no effect named '" + name + "'");
    add(*c, "listed in effects");
  }
  add_implied(Placement::Bodies);
  add_implied(Placement::Last);
  return out;
}

std::vector<std::unique_ptr<Material>> Catalogue::build_materials(const Scene& scene) const {
  std::vector<std::unique_ptr<Material>> out;
  for (const auto& spec : scene.materials) {
    const MaterialComponent* c = material(spec.model);
    if (!c) throw std::invalid_argument("no material model named '" + spec.model + "'");
    out.push_back(c->build(spec));
    out.back()->set_stress_integration(scene.stress_integration);
  }
  return out;
}

}  // namespace sphwall
