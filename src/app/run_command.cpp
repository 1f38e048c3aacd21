#include "app/run_command.hpp"

#include <fmt/format.h>
#include <omp.h>

#include <chrono>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "app/output_folder.hpp"
#include "app/progress.hpp"
#include "app/run_summary.hpp"
#include "integrators/numerical_failure.hpp"
#include "integrators/time_loop.hpp"
#include "io/atomic_file.hpp"
#include "io/resolved_scene.hpp"
#include "io/time_series.hpp"
#include "io/vtu_writer.hpp"
#include "scene/initial_stress.hpp"
#include "scene/particle_builder.hpp"
#include "scene/scene_loader.hpp"
#include "validation/health.hpp"

namespace sphwall {

namespace {

void print_diagnostics(const SceneError& e) {
  for (const auto& d : e.diagnostics()) fmt::print(stderr, "{}\n", d.format());
}

TimeSeries make_series(const TimeLoop& loop) {
  std::vector<SeriesColumn> columns{{"t", "s"},
                                    {"step", "-"},
                                    {"dt", "s"},
                                    {"gravity", "m/s^2"},
                                    {"kinetic_energy", "J/m"},
                                    {"max_speed", "m/s"}};
  for (const auto& e : loop.effects()) {
    for (auto& c : e.effect->series_columns()) columns.push_back(std::move(c));
  }
  return TimeSeries(std::move(columns));
}

// Writes frames and series of one run into its output folder.
class RunOutput {
 public:
  RunOutput(const std::filesystem::path& dir, const Scene& scene, const TimeLoop& loop)
      : dir_(dir), scene_(scene), pvd_(dir / "particles.pvd"), series_(make_series(loop)) {}

  void frame(const ParticleSet& p, const TimeLoop& loop) {
    const double t = loop.time();
    health_.observe(t, min_pair_distance_over_dx(p, loop.neighbours(), scene_.dx),
                    loop.last_scan().kinetic_energy, max_displacement(p));
    if (!scene_.write_vtu) return;
    const std::string name = fmt::format("vtu/particles_{:06}.vtu", frames_++);
    write_vtu(dir_ / name, p, t);
    pvd_.add(t, name);
  }
  void record(const TimeLoop& loop) {
    const auto& s = loop.last_scan();
    std::vector<double> row{loop.time(), static_cast<double>(loop.steps()), loop.last_dt(),
                            scene_.has_effect("gravity") ? scene_.gravity.at(loop.time()) : 0.0,
                            s.kinetic_energy, s.max_speed};
    for (const auto& e : loop.effects()) e.effect->append_series(row);
    series_.append(std::move(row));
  }
  void flush_series() const {
    series_.write_csv(dir_ / "series.csv");
    series_.write_hdf5(dir_ / "series.h5");
  }
  std::size_t frames() const { return frames_; }
  const HealthRecord& health() const { return health_; }
  const TimeSeries& series() const { return series_; }

 private:
  std::filesystem::path dir_;
  const Scene& scene_;
  PvdCollection pvd_;
  TimeSeries series_;
  HealthRecord health_;
  std::size_t frames_ = 0;
};

}  // namespace

int check_command(const std::filesystem::path& scene_file,
                  const std::vector<std::string>& overrides) {
  const ParameterTable params;
  try {
    Scene scene = load_scene(scene_file, overrides, params);
    auto materials = build_materials(scene);
    Bodies bodies;
    const ParticleSet particles = build_particles(scene, materials, bodies);
    fmt::print("{}", format_resolved_scene(scene.resolved, params));
    fmt::print(stderr, "{}: valid; {} soil and {} boundary particles\n", scene_file.string(),
               particles.soil_count(), particles.boundary_count());
    return kOk;
  } catch (const SceneError& e) {
    print_diagnostics(e);
    return kBadInput;
  }
}

int run_command(const RunOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  const ParameterTable params;
  Scene scene;
  std::vector<std::unique_ptr<Material>> materials;
  ParticleSet particles;
  Bodies bodies;
  try {
    scene = load_scene(options.scene, options.overrides, params);
    materials = build_materials(scene);
    particles = build_particles(scene, materials, bodies);
    apply_initial_stress(scene, particles);
    prepare_output_folder(options.output, options.overwrite);
  } catch (const SceneError& e) {
    print_diagnostics(e);
    return kBadInput;
  }
  if (options.threads > 0) omp_set_num_threads(options.threads);

  write_resolved_scene(options.output / "scene.resolved.toml", scene.resolved, params);
  const Box box = grid_box(scene, particles);
  TimeLoop loop(particles, std::move(materials), build_effects(scene, particles, bodies),
                make_kernel(scene.kernel, scene.smoothing_length()), box, scene.cfl);
  RunOutput output(options.output, scene, loop);
  RunSummary summary(scene, particles, bodies);
  Progress progress(scene.end_time, stderr);

  // The loop's own work is timed by the loop's timers; what the run does between steps
  // (frames, series, progress line) by this one, so that the timers account for the loop.
  PhaseTimer output_timer{"output", "frames, time series and progress line"};
  const auto loop_start = std::chrono::steady_clock::now();
  int code = kOk;
  try {
    loop.initialise();
    {
      ScopedTimer timer(output_timer);
      output.frame(particles, loop);
      output.record(loop);
    }
    double next_frame = scene.output_interval;
    double next_row = scene.series_interval;
    const double tiny = 1e-12 * scene.end_time;
    while (loop.time() < scene.end_time - tiny) {
      loop.step(std::min(next_frame, scene.end_time) - loop.time());
      ScopedTimer timer(output_timer);
      if (loop.time() >= next_row - tiny) {
        output.record(loop);
        next_row += scene.series_interval;
      }
      if (loop.time() >= next_frame - tiny || loop.time() >= scene.end_time - tiny) {
        output.frame(particles, loop);
        output.flush_series();
        next_frame += scene.output_interval;
      }
      if (!options.quiet) progress.update(loop.steps(), loop.time());
    }
    ScopedTimer timer(output_timer);
    if (!options.quiet) progress.finish(loop.steps(), loop.time());
  } catch (const NumericalFailure& e) {
    fmt::print(stderr, "\nerror: {}\n", e.what());
    summary.set_failure(e.what());
    code = kNumericalFailure;
  }
  const auto now = std::chrono::steady_clock::now();
  summary.set_timing(loop, {output_timer}, std::chrono::duration<double>(now - loop_start).count(),
                     std::chrono::duration<double>(now - wall_start).count(), omp_get_max_threads());
  summary.set_frames(output.frames());
  summary.set_health(output.health());
  summary.add_validation(loop, output.series());
  summary.add_walls(loop, output.series());
  output.flush_series();
  write_text_atomically(options.output / "summary.json", summary.json().dump(2) + "\n");
  if (!options.quiet) {
    fmt::print("output: {}\n", std::filesystem::absolute(options.output).lexically_normal().string());
  }
  return code;
}

}  // namespace sphwall
