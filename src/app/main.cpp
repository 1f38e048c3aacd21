// The sphwall command: parses the command line and hands over to the commands.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <exception>
#include <string>

#include "app/fos_command.hpp"
#include "app/report_command.hpp"
#include "app/run_command.hpp"
#include "app/study_command.hpp"
#include "app/sweep_command.hpp"
#include "config/key_reference.hpp"
#include "model/catalogue.hpp"
#include "core/thread_choice.hpp"
#include "render/command/compare_command.hpp"
#include "render/command/render_command.hpp"
#include "report/figures_module.hpp"
#include "version.hpp"

namespace {

// `--threads auto|N` into `threads` (0: auto).
CLI::Option* add_threads_option(CLI::App& command, int& threads, const std::string& help) {
  const CLI::Validator auto_or_count(
      [](std::string& text) {
        return sphwall::parse_thread_request(text)
                   ? std::string()
                   : "'" + text + "' is neither auto nor a whole number from 1 to 1024";
      },
      "auto|N");
  return command
      .add_option_function<std::string>(
          "--threads",
          [&threads](const std::string& text) { threads = *sphwall::parse_thread_request(text); },
          help)
      ->check(auto_or_count);
}

// What a command that runs many runs (a sweep's variants, a search's trials) calls them.
struct BatchWords {
  const char* jobs;     // the --jobs help
  const char* run;      // "variant": OpenMP threads per <run>
  const char* emitted;  // what --emit lists: "the unfinished variants"
};

// --jobs, --threads, --emit and --quiet, as the sweep and the strength-reduction search share.
void add_batch_options(CLI::App& command, const BatchWords& words, int& jobs, int& threads,
                       std::string& emit, bool& quiet) {
  command.add_option("--jobs", jobs, words.jobs)->check(CLI::Range(1, 1024));
  add_threads_option(command, threads,
                     fmt::format("OpenMP threads per {}: auto (the cores idle at its start) or "
                                 "N (default: the cores shared out over the jobs; jobs × N "
                                 "never above the cores)",
                                 words.run));
  command
      .add_option("--emit", emit,
                  fmt::format("write a Slurm array script (slurm) or a GNU parallel job list "
                              "(parallel) of {} instead of running them",
                              words.emitted))
      ->check(CLI::IsMember({"slurm", "parallel"}));
  command.add_flag("--quiet", quiet, "no progress lines");
}

}  // namespace

int main(int argc, char** argv) {
  using namespace sphwall;
  CLI::App app{"sphwall: SPH simulation of slope soil loading a rigid retaining wall"};
  app.set_version_flag("--version", fmt::format("sphwall {} ({})", kVersion, kGitSha));
  app.require_subcommand(1);

  RunOptions run;
  auto* run_cmd = app.add_subcommand("run", "simulate a scene into an output folder");
  run_cmd->add_option("scene", run.scene,
                      "scene file (TOML); with --resume it must be the run's scene");
  run_cmd->add_option("-o,--output", run.output, "output folder");
  auto* resume = run_cmd->add_option(
      "--resume", run.resume,
      "continue the run in this output folder (default: -o) from its checkpoint.h5");
  resume->expected(0, 1);
  run_cmd->add_option("--set", run.overrides, "override a scene value: --set key=value");
  add_threads_option(*run_cmd, run.threads,
                     "OpenMP threads: auto (default: the cores idle at the start) or N");
  run_cmd->add_flag("--overwrite", run.overwrite, "replace a run already in the output folder");
  run_cmd->add_flag("--quiet", run.quiet, "no progress line");
  bool report = false;
  run_cmd->add_flag("--report", report,
                    "render the run's figures and write its report.html when it ends (as sphwall "
                    "render and sphwall report)");

  StudyOptions study;
  auto* study_cmd = app.add_subcommand(
      "study",
      "run a scene at several resolutions (error, observed order and cost of each) and/or "
      "as an ensemble of seeds (the spread of its figures)");
  study_cmd->add_option("scene", study.scene, "scene file (TOML)")->required();
  study_cmd->add_option(
      "--refine", study.refine,
      "lattice spacings dx (m), e.g. 0.05,0.025,0.0125 (this, --ensemble or both)");
  int ensemble_runs = 0;
  auto* ensemble = study_cmd->add_option(
      "--ensemble", ensemble_runs,
      "N >= 2 runs more, at the finest dx (the scene's without --refine) or --ensemble-dx, whose "
      "soil lattices differ by the seed 1..N of a perturbation: each quantity's spread");
  study_cmd->add_option("--perturbation", study.perturbation,
                        "the ensemble's lattice perturbation, relative to dx (default 1e-9)");
  double ensemble_dx = 0.0;
  auto* ensemble_dx_option = study_cmd->add_option(
      "--ensemble-dx", ensemble_dx,
      "the ensemble's lattice spacing dx (m; default: the finest of --refine, the scene's own "
      "without it), e.g. 0.1: a coarser dx costs less, but its spread can be smaller than the "
      "finest run's (docs/validation.md)");
  study_cmd->add_option("-o,--output", study.output, "study folder (default: study)");
  study_cmd->add_option("--vary", study.vary,
                        "also run the refinement with a setting changed: key=v1,v2 (h_over_dx, "
                        "cfl, kernel or any dotted key)");
  study_cmd->add_option("--set", study.overrides, "override a scene value in every run");
  study_cmd->add_option(
      "--reference-run", study.reference_runs,
      "the folder of a finished run of the scene at a dx not in --refine (e.g. one too long to "
      "repeat), counted in the refinement without running it; it counts only if its "
      "scene.resolved.toml is the study's at its dx");
  study_cmd
      ->add_option("--jobs", study.jobs,
                   "runs at a time (default 1, in this process; more: each a `sphwall run` "
                   "process, its output in DIR/logs/)")
      ->check(CLI::Range(1, 1024));
  add_threads_option(*study_cmd, study.threads,
                     "OpenMP threads of each run: auto (default: with one job the cores idle at "
                     "its start, with more the cores shared out over the jobs) or N (jobs × N "
                     "never above the cores)");
  study_cmd->add_flag("--quiet", study.quiet, "no progress lines");

  std::filesystem::path check_scene;
  std::vector<std::string> check_overrides;
  auto* keys_cmd = app.add_subcommand(
      "keys", "print the reference of every scene table and key (Markdown; docs/scene-keys.md)");
  auto* check_cmd = app.add_subcommand("check", "validate a scene and print it resolved");
  check_cmd->add_option("scene", check_scene, "scene file (TOML)")->required();
  check_cmd->add_option("--set", check_overrides, "override a scene value: --set key=value");
  bool check_limit_equilibrium = false;
  check_cmd->add_flag("--limit-equilibrium", check_limit_equilibrium,
                      "print the walls' limit-equilibrium checks, and the seismic checks of a "
                      "shaken scene, instead of the scene");
  std::string check_format = "json";
  check_cmd->add_option("--format", check_format,
                        "json (the default, for scripts) or text (tables to read), with "
                        "--limit-equilibrium")
      ->check(CLI::IsMember({"json", "text"}));

  render::RenderOptions render;
  auto* render_cmd = app.add_subcommand(
      "render", "draw frames, key frames, a movie and plots of a run's output folder");
  render_cmd->add_option("output", render.output, "the run's output folder")->required();
  render_cmd->add_option("--size", render.size, "frame size WxH in pixels (default 1600x900)");
  render_cmd->add_option("--key-frames", render.key_frames,
                         "four times (s) of the key frames, e.g. 0,0.2,0.7,0.84 (default: spread "
                         "evenly)");
  render_cmd->add_option("--movie", render.movie,
                         "webm (VP9, plays in browsers; the default) or ogv (Ogg Theora)");
  render_cmd->add_option("--field", render.field,
                         "colour the soil by speed, displacement, plastic_strain, "
                         "plastic_volumetric_strain, pressure or "
                         "stress_yy (default speed)");
  render_cmd->add_option("--arrow-scale", render.arrow_scale,
                         "arrow key: run (one for every frame, default), per-frame, or a speed "
                         "in m/s");
  render_cmd->add_option("--overlay", render.overlay,
                         "draw over the frames: none (default), limit_equilibrium, slip_surface "
                         "or all");

  std::filesystem::path report_folder;
  auto* report_cmd = app.add_subcommand(
      "report",
      "write report.html of a run, sweep, study or fos folder (rendering figures it lacks)");
  report_cmd->add_option("output", report_folder, "the run's, sweep's or search's output folder")
      ->required();

  SweepOptions sweep;
  auto* sweep_cmd = app.add_subcommand(
      "sweep", "run the variants of a sweep file, each a run folder, and write the sweep report");
  sweep_cmd->add_option("sweep", sweep.sweep_file, "sweep file (TOML)")->required();
  sweep_cmd->add_option("-o,--output", sweep.output, "sweep folder")->required();
  add_batch_options(*sweep_cmd,
                    {"variants run at a time (default 1)", "variant", "the unfinished variants"},
                    sweep.jobs, sweep.threads, sweep.emit, sweep.quiet);

  FosOptions fos;
  auto* fos_cmd = app.add_subcommand(
      "fos",
      "factor of safety by strength reduction: trials of the scene with c/F and tan φ/F, "
      "bracketing the F at which it fails");
  fos_cmd->add_option("scene", fos.scene, "scene file (TOML) with a [fos] table")->required();
  fos_cmd->add_option("-o,--output", fos.output, "search folder")->required();
  fos_cmd->add_option("--set", fos.overrides, "override a scene value in every trial");
  fos_cmd->add_option("--range", fos.range,
                      "the factors F_LO,F_HI of the first round (default "
                      "0.5,3.0)");
  fos_cmd->add_option("--tolerance", fos.tolerance,
                      "the bracket's width at which the search ends (default 0.02)");
  fos_cmd->add_option("--coarser", fos.coarser,
                      "once found, the same search at dx × K into DIR/coarser/, to show what "
                      "the factor's accuracy costs (default 2; 0: none)");
  add_batch_options(
      *fos_cmd,
      {"trials run at a time, and per round (default 1)", "trial", "the next round's trials"},
      fos.jobs, fos.threads, fos.emit, fos.quiet);

  render::CompareOptions compare;
  auto* compare_cmd =
      app.add_subcommand("compare", "compare a rendered run's key frames with baseline images");
  compare_cmd->add_option("output", compare.output, "the rendered run's output folder")->required();
  compare_cmd->add_option("baseline", compare.baseline, "folder of baseline key_*.png")->required();
  compare_cmd
      ->add_option("--threshold", compare.threshold,
                   "largest thresholded error of vtkImageDifference (default 0.05)")
      ->check(CLI::NonNegativeNumber);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kOk : kBadInput;
  }
  try {
    if (*run_cmd) {
      if (resume->count() > 0 && run.resume.empty()) run.resume = run.output;
      if (resume->count() > 0 && run.resume.empty()) {
        fmt::print(stderr, "error: --resume needs the run's folder: --resume OUT or -o OUT\n");
        return kBadInput;
      }
      if (run.resume.empty() && (run.scene.empty() || run.output.empty())) {
        fmt::print(stderr, "error: sphwall run needs SCENE.toml and -o OUT (or --resume OUT)\n");
        return kBadInput;
      }
      if (!run.resume.empty() && run.output.empty()) run.output = run.resume;
      const int code = run_command(run);
      // A run that failed numerically still has frames worth seeing up to the failure.
      if (!report || (code != kOk && code != kNumericalFailure)) return code;
      render::RenderOptions figures;
      figures.output = run.output;
      const int rendered = FiguresModule()->render(figures);
      if (rendered != kOk) return code != kOk ? code : rendered;
      const int reported = case_report_command(run.output, run.quiet);
      return code != kOk ? code : reported;
    }
    if (*keys_cmd) {
      fmt::print("{}", key_reference(Catalogue().parameters()));
      return kOk;
    }
    if (*check_cmd) {
      return check_command(check_scene, check_overrides, check_limit_equilibrium,
                           check_format == "text");
    }
    if (*study_cmd) {
      if (ensemble->count() > 0) study.ensemble = ensemble_runs;
      if (ensemble_dx_option->count() > 0) study.ensemble_dx = ensemble_dx;
      return study_command(study);
    }
    if (*render_cmd) return FiguresModule()->render(render);
    if (*compare_cmd) return FiguresModule()->compare(compare);
    if (*report_cmd) return report_command(report_folder);
    if (*sweep_cmd) return sweep_command(sweep);
    if (*fos_cmd) return fos_command(fos);
  } catch (const std::exception& e) {
    fmt::print(stderr, "internal error: {}\n", e.what());
    return kInternalError;
  }
  return kInternalError;
}
