// summary.json of a run (design.md's output contract): status, version, particles, steps,
// timings, particle-steps per second, active effects with their time, validation figures.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "core/thread_choice.hpp"

#include "checks/design_checks.hpp"
#include "contract/run_folder.hpp"
#include "core/particles.hpp"
#include "solver/time_loop.hpp"
#include "core/time_series.hpp"
#include "model/particle_builder.hpp"
#include "model/scene.hpp"
#include "run/health_record.hpp"

namespace sphwall {

class RunSummary {
 public:
  RunSummary(const Scene& scene, const ParticleSet& particles, const Bodies& bodies);
  void set_failure(const std::string& message);
  void set_interrupted(int signal);
  void set_resumed(std::size_t step, double time);
  // loop_seconds: the step loop as the run timed it; run_timers: the run's own work inside it.
  // How many threads the run used and why (core/thread_choice.hpp).
  void set_thread_choice(const ThreadChoice& choice);
  void set_timing(const TimeLoop& loop, const std::vector<PhaseTimer>& run_timers,
                  double loop_seconds, double wall_seconds, int threads);
  void set_frames(std::size_t frames);
  void set_health(const HealthRecord& health) {
    json_[contract::summary::kHealth] = health.to_json();
  }
  void add_validation(const TimeLoop& loop, const TimeSeries& series);
  void add_walls(const TimeLoop& loop, const TimeSeries& series);
  // The load stages and their damping (run/load_stages.hpp).
  void add_stages(const TimeLoop& loop, const TimeSeries& series);
  // When the run showed the wall sliding and tilting and the slope failing, and at what g
  // (run/simulated_onsets.hpp).
  void add_onsets(const TimeSeries& series);
  // A strength-reduction trial's outcome (run/strength_reduction_outcome.hpp), for a scene
  // with a [fos] table.
  void add_strength_reduction(const TimeLoop& loop, const TimeSeries& series);
  const nlohmann::json& json() const { return json_; }

 private:
  // The seismic checks of a [shaking] scene beside the run (summary::seismic), from add_walls.
  void add_seismic(const DesignChecks& checks, const TimeSeries& series, std::size_t wall);

  const Scene& scene_;
  const ParticleSet& particles_;
  nlohmann::json json_;
};

}  // namespace sphwall
