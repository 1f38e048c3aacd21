#include "app/run_checkpoint.hpp"

#include <fmt/format.h>

#include "io/particle_state.hpp"

namespace sphwall {

namespace {

std::string effect_prefix(std::size_t k, const Effect& e) {
  return fmt::format("effects/{:02}_{}/", k, e.name());
}

std::string effect_names(const TimeLoop& loop) {
  std::string names;
  for (const auto& e : loop.effects()) names += std::string(e.effect->name()) + '\n';
  return names;
}

}  // namespace

void write_run_checkpoint(const std::filesystem::path& path, const std::string& resolved_scene,
                          const std::string& scene_source, const ParticleSet& particles,
                          const TimeLoop& loop, const RunOutput& output) {
  CheckpointData data;
  data.texts["scene/resolved"] = resolved_scene;
  data.texts["scene/source"] = scene_source;
  data.texts["effects"] = effect_names(loop);
  const TimeLoop::State s = loop.state();
  data.arrays["loop/state"] = {s.time, static_cast<double>(s.steps), s.last_dt, s.reference_dt};
  save_particles(particles, data);
  for (std::size_t k = 0; k < loop.effects().size(); ++k) {
    const Effect& e = *loop.effects()[k].effect;
    EffectState state;
    e.save_state(state);
    for (auto& [key, values] : state.arrays) data.arrays[effect_prefix(k, e) + key] = values;
  }
  output.save_state(data);
  write_checkpoint(path, data);
}

void restore_run_checkpoint(const CheckpointData& data, const std::string& resolved_scene,
                            ParticleSet& particles, TimeLoop& loop, RunOutput& output) {
  if (data.text("scene/resolved") != resolved_scene) {
    throw CheckpointError(
        "was written for another scene than scene.resolved.toml beside it; "
        "restore the folder's scene.resolved.toml or start a new run");
  }
  if (data.text("effects") != effect_names(loop)) {
    throw CheckpointError("holds other effects than the scene builds");
  }
  restore_particles(data, particles);
  for (std::size_t k = 0; k < loop.effects().size(); ++k) {
    Effect& e = *loop.effects()[k].effect;
    const std::string prefix = effect_prefix(k, e);
    EffectState state;
    for (auto it = data.arrays.lower_bound(prefix);
         it != data.arrays.end() && it->first.compare(0, prefix.size(), prefix) == 0; ++it) {
      state.arrays[it->first.substr(prefix.size())] = it->second;
    }
    try {
      e.restore_state(state);
    } catch (const std::runtime_error& err) {
      throw CheckpointError(fmt::format("effect '{}': {}", e.name(), err.what()));
    }
  }
  output.restore_state(data);
  const auto& s = data.array("loop/state", 4);
  loop.resume({s[0], static_cast<std::size_t>(s[1]), s[2], s[3]});
}

}  // namespace sphwall
