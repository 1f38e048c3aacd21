#include "app/study_reference_runs.hpp"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "app/run_command.hpp"
#include "config/diagnostics.hpp"
#include "config/resolved_scene.hpp"
#include "contract/run_folder.hpp"
#include "contract/study_manifest_keys.hpp"
#include "model/catalogue.hpp"
#include "model/scene_loader.hpp"
#include "studies/study_run_entry.hpp"

namespace sphwall {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
namespace summary = contract::summary;
namespace run_keys = contract::study::variant::run;
namespace reference = run_keys::reference;

std::string read_text(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::stringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::string shortened(const std::string& line) {
  return line.size() <= 100 ? line : line.substr(0, 97) + "...";
}

// "" when the texts are equal, else where they first differ: "line N: `ours` here, `theirs` in
// the reference run" (a line missing on one side shown as "(none)").
std::string first_difference(const std::string& study_scene, const std::string& reference_scene) {
  const auto a = lines_of(study_scene), b = lines_of(reference_scene);
  for (std::size_t k = 0; k < std::max(a.size(), b.size()); ++k) {
    const std::string x = k < a.size() ? a[k] : "(none)", y = k < b.size() ? b[k] : "(none)";
    if (x != y) {
      return fmt::format("line {}: `{}` in the study's scene, `{}` in the reference run's",
                         k + 1, shortened(x), shortened(y));
    }
  }
  return "";
}

int refuse(const fs::path& folder, const std::string& why) {
  fmt::print(stderr,
             "error: --reference-run {}: {}; give the folder of a completed `sphwall run` of the "
             "study's scene (it holds summary.json and scene.resolved.toml)\n",
             folder.string(), why);
  return kBadInput;
}

bool same_spacing(double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(a, b); }

}  // namespace

int read_reference_runs(const StudyOptions& o, const std::vector<double>& spacings,
                        std::vector<ReferenceRun>& runs) {
  if (!o.reference_runs.empty() && spacings.empty()) {
    fmt::print(stderr,
               "error: --reference-run adds a run to the refinement: give --refine dx1,dx2 with "
               "it\n");
    return kBadInput;
  }
  const Catalogue catalogue;
  const ParameterTable params = catalogue.parameters();
  for (const fs::path& folder : o.reference_runs) {
    std::error_code ec;
    const fs::path summary_file = folder / contract::kSummary;
    const fs::path scene_file = folder / contract::kResolvedScene;
    if (!fs::is_regular_file(summary_file, ec)) return refuse(folder, "it has no summary.json");
    if (!fs::is_regular_file(scene_file, ec)) {
      return refuse(folder, "it has no scene.resolved.toml");
    }
    std::ifstream in(summary_file);
    ReferenceRun r{.source = folder, .summary = json::parse(in, nullptr, false), .dx = 0.0,
                   .first_difference = ""};
    if (!r.summary.is_object()) return refuse(folder, "its summary.json is not JSON");
    if (r.summary.value(summary::kStatus, std::string()) != summary::status::kCompleted) {
      return refuse(folder, fmt::format("its run did not complete (status \"{}\")",
                                        r.summary.value(summary::kStatus, std::string())));
    }
    if (!r.summary.contains(summary::kDx) || !r.summary[summary::kDx].is_number() ||
        !(r.summary[summary::kDx].get<double>() > 0.0)) {
      return refuse(folder, "its summary.json has no positive dx");
    }
    r.dx = r.summary[summary::kDx].get<double>();
    for (double dx : spacings) {
      if (same_spacing(dx, r.dx)) {
        return refuse(folder, fmt::format("its dx {:g} m is one of --refine's, which the study "
                                          "runs itself; drop it from --refine or drop this run",
                                          r.dx));
      }
    }
    for (const ReferenceRun& other : runs) {
      if (same_spacing(other.dx, r.dx)) {
        return refuse(folder, fmt::format("its dx {:g} m is that of --reference-run {} too",
                                          r.dx, other.source.string()));
      }
    }
    std::vector<std::string> overrides = o.overrides;
    overrides.push_back(fmt::format("sph.dx={:.17g}", r.dx));
    try {
      const std::string ours =
          format_resolved_scene(load_scene(o.scene, overrides, params).resolved, params);
      r.first_difference = first_difference(ours, read_text(scene_file));
    } catch (const SceneError& e) {
      for (const Diagnostic& d : e.diagnostics()) fmt::print(stderr, "{}\n", d.format());
      return refuse(folder, fmt::format("the study's scene cannot be built at its dx {:g} m "
                                        "(above)",
                                        r.dx));
    }
    runs.push_back(std::move(r));
  }
  return kOk;
}

json reference_run_entry(const ReferenceRun& r, std::vector<std::string>& quantity_order) {
  json entry = study_run_entry(r.dx, "", r.summary, quantity_order);
  entry[summary::kWallSeconds] = nullptr;  // not the study's, nor on its machine
  const bool matches = r.first_difference.empty();
  if (!matches) entry[summary::kStatus] = reference::kSceneDiffers;
  entry[run_keys::kReference] = {
      {reference::kSource, r.source.generic_string()},
      {reference::kBuild, r.summary.value(summary::kGitSha, std::string())},
      {reference::kDate, r.summary.value(summary::kDate, std::string())},
      {reference::kSceneMatches, matches},
      {reference::kFirstDifference, r.first_difference}};
  return entry;
}

}  // namespace sphwall
