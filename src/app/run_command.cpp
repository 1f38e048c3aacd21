#include "app/run_command.hpp"

#include <fmt/format.h>
#include <omp.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "app/check_text.hpp"
#include "app/progress.hpp"
#include "app/stop_signal.hpp"
#include "checks/design_checks.hpp"
#include "model/effects/ground_shaking.hpp"
#include "run/seismic_summary.hpp"
#include "checks/design_checks_json.hpp"
#include "config/resolved_scene.hpp"
#include "core/atomic_file.hpp"
#include "core/thread_choice.hpp"
#include "model/catalogue.hpp"
#include "model/scene_loader.hpp"
#include "run/output_folder.hpp"
#include "run/run_checkpoint.hpp"
#include "run/run_output.hpp"
#include "run/run_summary.hpp"
#include "solver/numerical_failure.hpp"
#include "solver/simulation.hpp"
#include "solver/time_loop.hpp"

namespace sphwall {

namespace fs = std::filesystem;

namespace {

void print_diagnostics(const SceneError& e) {
  for (const auto& d : e.diagnostics()) fmt::print(stderr, "{}\n", d.format());
}

// Everything a run is built from, before the first step.
struct RunSetup {
  std::unique_ptr<Simulation> sim;
  std::string resolved_text;  // scene.resolved.toml
  std::string scene_source;   // the scene file the run started from
};

void build(RunSetup& s, Scene scene, const Catalogue& catalogue, const ParameterTable& params,
           InitialState initial) {
  s.resolved_text = format_resolved_scene(scene.resolved, params);
  s.sim = make_simulation(std::move(scene), catalogue, initial);
}

// Leftovers of a run killed while writing (each file is written as NAME.tmp-PID and renamed).
void remove_temporary_files(const fs::path& dir) {
  std::error_code ec;
  for (const fs::path& d : {dir, dir / contract::kVtuFolder}) {
    for (const auto& e : fs::directory_iterator(d, ec)) {
      if (e.path().filename().string().find(contract::kTemporaryMarker) != std::string::npos) {
        fs::remove(e.path(), ec);
      }
    }
  }
}

// The steps from where `loop` stands to the end (or a failure or a stop signal).
// `output_timer` times what the run does between steps (frames, series, checkpoints, progress
// line), so that it and the loop's own timers account for the loop.
int simulate(RunSetup& s, TimeLoop& loop, RunOutput& output, const RunOptions& options,
             RunSummary& summary, const fs::path& out, PhaseTimer& output_timer) {
  const Scene& scene = s.sim->scene;
  const fs::path checkpoint = out / contract::kCheckpoint;
  auto write_checkpoint_now = [&] {
    write_run_checkpoint(checkpoint, s.resolved_text, s.scene_source, s.sim->particles, loop,
                         output);
  };
  Progress progress(scene.end_time, stderr);
  const double tiny = 1e-12 * scene.end_time;
  bool saved = false;  // a checkpoint of the current state is on disk
  try {
    while (loop.time() < scene.end_time - tiny) {
      if (const int signal = stop_requested()) {
        ScopedTimer timer(output_timer);
        write_checkpoint_now();
        fmt::print(stderr,
                   "\nstopped by signal {} at step {}, t = {:.6g} s; checkpoint written: "
                   "continue with `sphwall run --resume {}`\n",
                   signal, loop.steps(), loop.time(), out.string());
        summary.set_interrupted(signal);
        return contract::signal_exit_code(signal);
      }
      loop.step(std::min(output.next_frame(), scene.end_time) - loop.time());
      ScopedTimer timer(output_timer);
      saved = output.after_step(s.sim->particles, loop);
      if (saved) write_checkpoint_now();
      if (!options.quiet) progress.update(loop.steps(), loop.time());
    }
    ScopedTimer timer(output_timer);
    if (!saved) write_checkpoint_now();
    if (!options.quiet) progress.finish(loop.steps(), loop.time());
  } catch (const NumericalFailure& e) {
    fmt::print(stderr, "\nerror: {}\n", e.what());
    summary.set_failure(e.what());
    return kNumericalFailure;
  }
  return kOk;
}

int finish(TimeLoop& loop, RunOutput& output, RunSummary& summary, int code,
           const RunOptions& options, const fs::path& out,
           std::chrono::steady_clock::time_point wall_start,
           std::chrono::steady_clock::time_point loop_start, const PhaseTimer& output_timer) {
  const auto now = std::chrono::steady_clock::now();
  summary.set_timing(loop, {output_timer}, std::chrono::duration<double>(now - loop_start).count(),
                     std::chrono::duration<double>(now - wall_start).count(),
                     omp_get_max_threads());
  summary.set_frames(output.frames());
  summary.set_health(output.health());
  summary.add_validation(loop, output.series());
  summary.add_walls(loop, output.series());
  summary.add_stages(loop, output.series());
  summary.add_onsets(output.series());
  summary.add_strength_reduction(loop, output.series());
  output.flush_series();
  write_text_atomically(out / contract::kSummary, summary.json().dump(2) + "\n");
  if (!options.quiet) {
    fmt::print("output: {}\n", fs::absolute(out).lexically_normal().string());
  }
  return code;
}

// The threads of the run (`--threads auto|N`, core/thread_choice.hpp), set for OpenMP and
// named on the progress line.
// OMP_NUM_THREADS, when set, is the user's request as OpenMP defines it: auto takes it.
ThreadChoice set_threads(const RunOptions& options) {
  const int cores = usable_cores();
  const char* environment = std::getenv("OMP_NUM_THREADS");
  const std::optional<int> from_environment =
      environment != nullptr ? parse_thread_request(environment) : std::nullopt;
  const int requested = options.threads > 0 ? options.threads : from_environment.value_or(0);
  const double idle = requested > 0 ? -1.0 : measure_idle_cores(cores).value_or(-1.0);
  ThreadChoice choice = choose_threads(requested, cores, idle);
  if (options.threads == 0 && requested > 0) {
    choice.reason = fmt::format("{} thread{} from OMP_NUM_THREADS ({} core{})", requested,
                                requested == 1 ? "" : "s", cores, cores == 1 ? "" : "s");
  }
  omp_set_num_threads(choice.threads);
  if (!options.quiet) fmt::print(stderr, "threads: {}\n", choice.reason);
  return choice;
}

std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

int fresh_run(const RunOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  const Catalogue catalogue;
  const ParameterTable params = catalogue.parameters();
  RunSetup s;
  try {
    build(s, load_scene(options.scene, options.overrides, params), catalogue, params,
          InitialState::FromScene);
    prepare_output_folder(options.output, options.overwrite);
  } catch (const SceneError& e) {
    print_diagnostics(e);
    return kBadInput;
  }
  s.scene_source = s.sim->scene.source.string();
  const ThreadChoice threads = set_threads(options);
  install_stop_handlers();
  write_text_atomically(options.output / contract::kResolvedScene, s.resolved_text);
  TimeLoop* const loop = s.sim->loop.get();
  RunOutput output(options.output, s.sim->scene, *loop);
  RunSummary summary(s.sim->scene, s.sim->particles, s.sim->bodies);
  summary.set_thread_choice(threads);
  PhaseTimer output_timer{"output", "frames, time series, checkpoints and progress line"};
  const auto loop_start = std::chrono::steady_clock::now();
  int code = kOk;
  try {
    loop->initialise();
    {
      ScopedTimer timer(output_timer);
      output.frame(s.sim->particles, *loop);
      output.record(*loop);
      // A checkpoint from the start, so that one is kept whenever the run fails or is killed.
      write_run_checkpoint(options.output / contract::kCheckpoint, s.resolved_text, s.scene_source,
                           s.sim->particles, *loop, output);
    }
    code = simulate(s, *loop, output, options, summary, options.output, output_timer);
  } catch (const NumericalFailure& e) {
    fmt::print(stderr, "\nerror: {}\n", e.what());
    summary.set_failure(e.what());
    code = kNumericalFailure;
  }
  return finish(*loop, output, summary, code, options, options.output, wall_start, loop_start,
                output_timer);
}

int resume_run(const RunOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  const fs::path out = options.resume;
  const fs::path resolved = out / contract::kResolvedScene;
  const fs::path checkpoint = out / contract::kCheckpoint;
  auto refuse = [](const fs::path& file, const std::string& message) {
    fmt::print(stderr, "{}:1:1: error: {}\n", file.string(), message);
    return kBadInput;
  };
  if (!options.output.empty() && options.output != out) {
    return refuse(out, "--resume continues the run in that folder; give no other -o with it");
  }
  if (options.scene.empty() && !options.overrides.empty()) {
    return refuse(out, "--set cannot change a run being resumed; give no --set with --resume");
  }
  std::error_code ec;
  if (!fs::is_directory(out, ec)) {
    return refuse(out, "is not a run folder; name the -o folder of an earlier run");
  }
  if (!fs::is_regular_file(resolved, ec)) {
    return refuse(resolved, "missing: the folder holds no run to resume");
  }
  if (!fs::is_regular_file(checkpoint, ec)) {
    return refuse(checkpoint,
                  "missing: the run wrote no checkpoint yet; start it again "
                  "(sphwall run SCENE -o OUT --overwrite)");
  }
  const Catalogue catalogue;
  const ParameterTable params = catalogue.parameters();
  RunSetup s;
  try {
    Scene scene = load_scene(resolved, {}, params);
    // A scene file given with --resume must be the one the run was started from.
    if (!options.scene.empty() &&
        format_resolved_scene(load_scene(options.scene, options.overrides, params).resolved,
                              params) != format_resolved_scene(scene.resolved, params)) {
      return refuse(options.scene, "differs from the scene of the run being resumed (" +
                                       resolved.string() +
                                       "); resume without a scene file, or "
                                       "start a new run in another folder");
    }
    build(s, std::move(scene), catalogue, params, InitialState::FromCheckpoint);
  } catch (const SceneError& e) {
    print_diagnostics(e);
    return kBadInput;
  }
  const ThreadChoice threads = set_threads(options);
  TimeLoop* const loop = s.sim->loop.get();
  RunOutput output(out, s.sim->scene, *loop);
  try {
    const CheckpointData data = read_checkpoint(checkpoint);
    s.scene_source = data.text("scene/source");
    if (read_text(resolved) != s.resolved_text) {
      throw CheckpointError(
          "scene.resolved.toml beside it was edited; restore it or start a "
          "new run");
    }
    restore_run_checkpoint(data, s.resolved_text, s.sim->particles, *loop, output);
  } catch (const CheckpointError& e) {
    return refuse(checkpoint, std::string("cannot resume: the checkpoint ") + e.what());
  }
  remove_temporary_files(out);
  s.sim->scene.source = s.scene_source;
  install_stop_handlers();
  if (!options.quiet) {
    fmt::print(stderr, "resuming at step {}, t = {:.6g} s\n", loop->steps(), loop->time());
  }
  RunSummary summary(s.sim->scene, s.sim->particles, s.sim->bodies);
  summary.set_thread_choice(threads);
  summary.set_resumed(loop->steps(), loop->time());
  PhaseTimer output_timer{"output", "frames, time series, checkpoints and progress line"};
  const auto loop_start = std::chrono::steady_clock::now();
  const int code = simulate(s, *loop, output, options, summary, out, output_timer);
  return finish(*loop, output, summary, code, options, out, wall_start, loop_start, output_timer);
}

}  // namespace

int check_command(const std::filesystem::path& scene_file,
                  const std::vector<std::string>& overrides, bool limit_equilibrium,
                  bool as_text) {
  const Catalogue catalogue;
  const ParameterTable params = catalogue.parameters();
  try {
    const auto sim = make_simulation(load_scene(scene_file, overrides, params), catalogue);
    const ParticleSet& particles = sim->particles;
    if (limit_equilibrium) {
      // The design checks of the scene as built, before any step (docs/method.md §19, §22–23):
      // the same object summary.json carries, one per wall.
      // With a [shaking] table, each wall's seismic checks beside them (run/seismic_summary:
      // the numbers a run's summary.json carries in its `seismic` object).
      const std::optional<GroundMotion> motion = ground_motion(sim->scene);
      nlohmann::json walls = nlohmann::json::array();
      for (const WallSpec& wall : sim->scene.walls) {
        const DesignChecks checks = design_checks(sim->scene, wall);
        nlohmann::json object = to_json(checks);
        if (motion && checks.computed()) {
          object[contract::summary::kSeismic] = seismic_scene(sim->scene, checks, *motion).json;
        }
        walls.push_back(std::move(object));
      }
      if (as_text) {
        for (std::size_t w = 0; w < walls.size(); ++w) {
          fmt::print("{}{}", w > 0 ? "\n" : "", checks_as_text(walls[w], w));
        }
      } else {
        fmt::print("{}\n", walls.dump(2));
      }
    } else {
      fmt::print("{}", format_resolved_scene(sim->scene.resolved, params));
    }
    // The printout whole before the line on stderr, where both go to one file.
    std::fflush(stdout);
    fmt::print(stderr, "{}: valid; {} soil and {} boundary particles\n", scene_file.string(),
               particles.soil_count(), particles.boundary_count());
    return kOk;
  } catch (const SceneError& e) {
    print_diagnostics(e);
    return kBadInput;
  }
}

int check_run(const RunOptions& options) {
  const Catalogue catalogue;
  try {
    make_simulation(load_scene(options.scene, options.overrides, catalogue.parameters()),
                    catalogue);
    return kOk;
  } catch (const SceneError& e) {
    print_diagnostics(e);
    return kBadInput;
  }
}

int run_command(const RunOptions& options) {
  return options.resume.empty() ? fresh_run(options) : resume_run(options);
}

}  // namespace sphwall
