#include "app/fos_command.hpp"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "app/run_command.hpp"
#include "config/resolved_scene.hpp"
#include "core/atomic_file.hpp"
#include "core/thread_choice.hpp"
#include "model/scene_loader.hpp"
#include "model/scene_parameters.hpp"
#include "report/fos_report.hpp"
#include "studies/fos_manifest.hpp"
#include "studies/fos_search.hpp"
#include "studies/job_lists.hpp"
#include "studies/local_runner.hpp"
#include "studies/sweep_manifest.hpp"

namespace sphwall {

namespace fs = std::filesystem;

namespace {

constexpr char kFactorKey[] = "fos.factor";

void print_diagnostics(const SceneError& e) {
  for (const auto& d : e.diagnostics()) fmt::print(stderr, "{}\n", d.format());
}

// "0.5,3.0" → {0.5, 3.0}; false (with the message) unless two increasing positive numbers.
bool parse_range(const std::string& text, FosSearchSettings& s, std::string& error) {
  std::vector<double> ends;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    if (item.empty() || *end != '\0' || !std::isfinite(v)) {
      error = fmt::format(
          "--range '{}': '{}' is not a number; write two increasing positive "
          "factors, e.g. --range 0.5,3.0",
          text, item);
      return false;
    }
    ends.push_back(v);
  }
  if (ends.size() != 2 || !(ends[0] > 0.0) || !(ends[1] > ends[0])) {
    error = fmt::format(
        "--range '{}': give two increasing positive factors F_LO,F_HI, e.g. "
        "--range 0.5,3.0",
        text);
    return false;
  }
  s.low = ends[0];
  s.high = ends[1];
  return true;
}

std::string factor_override(double factor) {
  return fmt::format("{}={:.4f}", kFactorKey, trial_factor(factor));
}

std::vector<std::string> trial_overrides(const FosOptions& o, double factor) {
  std::vector<std::string> overrides = o.overrides;
  overrides.push_back(factor_override(factor));
  return overrides;
}

// The keys of the scene's [fos] table that the scene loader requires (no default), or, when
// it requires none, every key it declares there; but fos.factor, which the search sets.
std::vector<std::string> fos_table_keys(const ParameterTable& params) {
  std::vector<std::string> required, declared;
  for (const auto& spec : params.all()) {
    if (spec.key.rfind("fos.", 0) != 0 || spec.key == kFactorKey) continue;
    declared.push_back(spec.key);
    if (!spec.default_toml) required.push_back(spec.key);
  }
  return required.empty() ? declared : required;
}

bool scene_has_fos_table(const fs::path& scene) {
  try {
    const toml::table root = toml::parse_file(scene.string());
    return root.contains("fos") && root.get("fos")->is_table();
  } catch (const toml::parse_error&) {
    return true;  // a syntax error: the loader's own message says where
  }
}

// "scene.toml:31:1", where the scene's [fos] table begins.
std::string fos_table_location(const fs::path& scene) {
  try {
    const toml::table root = toml::parse_file(scene.string());
    if (const toml::node* fos = root.get("fos")) {
      return fmt::format("{}:{}:{}", scene.string(), fos->source().begin.line,
                         fos->source().begin.column);
    }
  } catch (const toml::parse_error&) {
  }
  return scene.string() + ":1:1";
}

// The scene as `sphwall run` loads it for the trials at both ends of the range; false (the
// loader's messages printed, and without a [fos] table what to add) when it is refused.
bool check_scene(const FosOptions& o, const FosSearchSettings& s, const ParameterTable& params) {
  const bool has_table = !fs::exists(o.scene) || scene_has_fos_table(o.scene);
  if (!has_table) {
    std::string list;
    for (const auto& k : fos_table_keys(params)) list += (list.empty() ? "" : ", ") + k;
    fmt::print(stderr,
               "{}:1:1: error: the scene has no [fos] table: a strength-reduction search runs "
               "it with {} = F; add a [fos] table{}\n",
               o.scene.string(), kFactorKey,
               list.empty() ? std::string(" (this sphwall declares no [fos] keys: its `sphwall "
                                          "run` cannot run a trial)")
                            : " with the keys " + list);
  }
  for (double f : {s.low, s.high}) {
    try {
      const Scene scene = load_scene(o.scene, trial_overrides(o, f), params);
      if (has_table && scene.section("fos").points("monitor").empty()) {
        // Without a monitoring point the run is no trial (docs/method.md §24).
        fmt::print(stderr,
                   "{}: error: the [fos] table names no monitoring point, so no trial can "
                   "fail; add `monitor = [[x, y]]` under [fos] (the crest, or the soil behind "
                   "the wall's top)\n",
                   fos_table_location(o.scene));
        return false;
      }
    } catch (const SceneError& e) {
      if (!has_table) fmt::print(stderr, "the scene loader reports:\n");
      print_diagnostics(e);
      return false;
    }
  }
  return has_table;
}

// Refuses a folder that is a file or holds a run, a sweep or a study.
bool prepare_folder(const fs::path& dir) {
  std::string problem;
  if (fs::exists(dir) && !fs::is_directory(dir)) problem = "the search's output folder is a file";
  for (const char* other :
       {contract::kSummary, contract::kSweepManifest, contract::kStudyManifest}) {
    if (problem.empty() && fs::exists(dir / other)) {
      problem = fmt::format(
          "this folder holds {} of another command, not a strength-reduction "
          "search",
          other);
    }
  }
  std::error_code ec;
  if (problem.empty()) fs::create_directories(dir / contract::kFosTrialsFolder, ec);
  if (problem.empty() && ec) problem = "cannot create the search's folder: " + ec.message();
  if (problem.empty()) return true;
  fmt::print(stderr, "{}:1:1: error: {}; give another folder with -o\n", dir.string(), problem);
  return false;
}

// The same search at dx = coarser_dx into DIR/coarser/ (its own trials, fos.json and report),
// beside which the report sets this one's factor and time. False while it waits for a job list
// (--emit). Its outcome, whatever it is, does not change this search's exit code.
bool run_coarser_search(const FosOptions& o, double coarser_dx, double dx) {
  FosOptions coarse = o;
  coarse.output = o.output / contract::fos::kCoarserFolder;
  coarse.overrides.push_back(fmt::format("sph.dx={}", coarser_dx));
  coarse.coarser = 0.0;
  if (!o.quiet) {
    fmt::print("fos: the same search at dx = {:g} m ({:g} × {:g} m) in {}, for what the factor's "
               "accuracy costs\n",
               coarser_dx, o.coarser, dx, coarse.output.string());
  }
  fos_command(coarse);
  std::ifstream in(coarse.output / contract::kFosManifest);
  const auto m = nlohmann::json::parse(in, nullptr, false);
  return o.emit.empty() || m.is_discarded() ||
         m.value(contract::fos::kStatus, std::string()) != contract::fos::status::kSearching;
}

}  // namespace

int fos_report_command(const fs::path& folder) {
  try {
    fmt::print("report: {}\n", report::write_fos_report(folder).string());
    return kOk;
  } catch (const std::runtime_error& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return kBadInput;
  } catch (const nlohmann::json::exception& e) {
    fmt::print(stderr, "error: {}: malformed fos.json ({})\n",
               (folder / contract::kFosManifest).string(), e.what());
    return kBadInput;
  }
}

int fos_command(const FosOptions& o) {
  FosSearchSettings settings;
  std::string error;
  if (!parse_range(o.range, settings, error)) {
    fmt::print(stderr, "error: {}\n", error);
    return kBadInput;
  }
  if (!(o.coarser == 0.0 || o.coarser > 1.0) || !std::isfinite(o.coarser)) {
    fmt::print(stderr,
               "error: --coarser {}: give the factor by which the companion search's dx is "
               "coarser, above 1 (e.g. --coarser 2), or 0 for none\n",
               o.coarser);
    return kBadInput;
  }
  if (!(o.tolerance > 0.0) || !std::isfinite(o.tolerance)) {
    fmt::print(stderr,
               "error: --tolerance {}: give the bracket's final width as a positive "
               "factor, e.g. --tolerance 0.02\n",
               o.tolerance);
    return kBadInput;
  }
  settings.tolerance = o.tolerance;
  settings.jobs = std::max(1, o.jobs);
  const ParameterTable params = scene_parameter_table();
  if (!check_scene(o, settings, params) || !prepare_folder(o.output)) return kBadInput;

  const fs::path scene = fs::absolute(o.scene);
  std::map<double, std::string> resolved;  // F → its scene.resolved.toml
  auto resolved_text = [&](double f) -> const std::string& {
    if (!resolved.count(f)) {
      resolved[f] =
          format_resolved_scene(load_scene(scene, trial_overrides(o, f), params).resolved, params);
    }
    return resolved[f];
  };
  // On this machine, jobs × threads within its cores; a job list keeps the threads asked. A
  // round still holds `jobs` trials (the search's own step); fewer may run at once.
  const CoreShare share = share_cores(settings.jobs, o.threads, usable_cores());
  const int threads = !o.emit.empty() && o.threads > 0 ? o.threads : share.threads;
  if (o.emit.empty() && !share.note.empty()) fmt::print("fos: {}\n", share.note);

  FosRecord record{o.scene, o.overrides, settings, {}, {}};
  record.dx = load_scene(scene, trial_overrides(o, settings.low), params).dx;
  record.coarser_dx = o.coarser * record.dx;
  FosVerdicts verdicts;
  auto verdict_of = [&](double f) {
    return fos_trial_record(o.output, f, 0)[contract::fos::trial::kFailed].get<bool>();
  };
  while (true) {
    record.search = replay_fos_search(settings, verdicts);
    // Trials of this round already decided in the folder (an earlier run, a cluster's jobs).
    bool known = false;
    for (double f : record.search.pending) {
      if (fos_trial_decided(o.output, f, resolved_text(f))) {
        verdicts[f] = verdict_of(f);
        known = true;
        if (!o.quiet) fmt::print("fos: {} already decided, skipped\n", fos_trial_path(f).string());
      }
    }
    if (known) continue;
    if (record.search.status != FosStatus::Searching) break;

    std::vector<Variant> trials;
    for (double f : record.search.pending) {
      Variant v{fos_trial_path(f).string(), scene, trial_overrides(o, f), {}, false};
      v.resume = variant_resumable(o.output / v.name, resolved_text(f));
      trials.push_back(std::move(v));
    }
    std::vector<const Variant*> pending;
    for (const auto& v : trials) pending.push_back(&v);
    if (!o.emit.empty()) {
      const std::string again = "`sphwall fos` with the same scene, options and folder";
      const fs::path file =
          o.emit == "slurm"
              ? write_slurm_script(pending, o.output,
                                   o.scene.stem().string(), threads, again,
                                   "strength-reduction search")
              : write_parallel_jobs(pending, o.output, threads);
      write_text_atomically(o.output / contract::kFosManifest,
                            fos_manifest(record, o.output).dump(2) + "\n");
      fmt::print("fos: the {} trials of round {} written to {}\n", pending.size(),
                 record.search.rounds.size(), file.string());
      fmt::print("fos: once they have run, {} continues the search\n", again);
      return kOk;
    }
    if (!o.quiet) {
      fmt::print("fos: round {}: {} trial{}\n", record.search.rounds.size(), pending.size(),
                 pending.size() > 1 ? "s" : "");
    }
    run_variants_locally(pending, o.output, share.jobs, threads, o.quiet, "fos");
    for (double f : record.search.pending) {
      if (fos_trial_decided(o.output, f, resolved_text(f))) {
        verdicts[f] = verdict_of(f);
      } else {
        record.without_verdict.push_back(f);
      }
    }
    if (!record.without_verdict.empty()) {
      record.search = replay_fos_search(settings, verdicts);
      break;
    }
  }
  const bool found = record.search.status == FosStatus::Found && record.without_verdict.empty();
  write_text_atomically(o.output / contract::kFosManifest,
                        fos_manifest(record, o.output).dump(2) + "\n");
  if (found && record.coarser_dx > 0.0 &&
      !run_coarser_search(o, record.coarser_dx, record.dx)) {
    return kOk;  // its job list written: a rerun continues it
  }
  const nlohmann::json manifest = fos_manifest(record, o.output);
  write_text_atomically(o.output / contract::kFosManifest, manifest.dump(2) + "\n");
  const int reported = fos_report_command(o.output);
  const std::string conclusion = manifest[contract::fos::kConclusion].get<std::string>();
  if (found) {
    fmt::print("fos: {}\n", conclusion);
    if (manifest[contract::fos::kNonMonotonicText].is_string()) {
      fmt::print("fos: {}\n", manifest[contract::fos::kNonMonotonicText].get<std::string>());
    }
    return reported;
  }
  fmt::print(stderr, "fos: {}\n", conclusion);
  return kNumericalFailure;
}

}  // namespace sphwall
