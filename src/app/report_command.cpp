#include "app/report_command.hpp"

#include <fmt/format.h>

#include <stdexcept>

#include "app/fos_command.hpp"
#include "app/run_command.hpp"
#include "app/sweep_command.hpp"
#include "contract/study_manifest_keys.hpp"
#include "render/command/render_command.hpp"
#include "report/case_report.hpp"
#include "report/figures_module.hpp"
#include "report/json_path.hpp"
#include "report/study_report.hpp"

namespace sphwall {

namespace variant_keys = contract::study::variant;
namespace run_keys = contract::study::variant::run;

namespace fs = std::filesystem;

namespace {

bool has_figures(const fs::path& run_folder) {
  return fs::exists(run_folder / contract::kFramesFolder / contract::kKeyPanel) ||
         fs::exists(run_folder / contract::kPlotsFolder);
}

}  // namespace

int case_report_command(const fs::path& run_folder, bool quiet,
                        const std::optional<report::ParentLink>& parent) {
  if (!has_figures(run_folder)) {
    render::RenderOptions figures;
    figures.output = run_folder;
    const int rendered = FiguresModule()->render(figures);
    if (rendered != kOk) return rendered;
  }
  try {
    const fs::path html = report::write_case_report(run_folder, parent);
    if (!quiet) fmt::print("report: {}\n", html.string());
    return kOk;
  } catch (const std::runtime_error& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return kBadInput;
  }
}

namespace {

// A study folder: the report of every run, each with the study's accuracy and cost and its
// ensemble's spread and a link to the study's own report, written last; the path printed is
// the finest run's of the study's own settings, then the study's.
int study_report_command(const fs::path& folder) {
  nlohmann::json study;
  try {
    study = report::read_json_file((folder / contract::kStudyManifest).string());
  } catch (const std::runtime_error& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return kBadInput;
  }
  // The link from a run's report to the study's: STUDY/report.html relative to the run.
  const std::string scene_name = fs::path(study.value("scene", std::string())).stem().string();
  const auto parent = [&](const fs::path& run_folder) {
    return report::ParentLink{
        (fs::relative(folder, run_folder) / contract::kReport).generic_string(),
        "Study: " + scene_name};
  };
  fs::path finest;
  double finest_dx = 0.0;
  for (const auto& variant : study.value(contract::study::kVariants, nlohmann::json::array())) {
    for (const auto& run : variant.value(variant_keys::kRuns, nlohmann::json::array())) {
      const fs::path run_folder = folder / run.value(run_keys::kFolder, std::string());
      if (!fs::exists(run_folder / contract::kSummary)) continue;
      const int code = case_report_command(run_folder, true, parent(run_folder));
      if (code != kOk) return code;
      // The smallest dx of the scene's own settings, whatever order --refine listed them in.
      const double dx = run.value(run_keys::kDx, 0.0);
      if (variant.value(variant_keys::kName, std::string()) == variant_keys::kBaseline &&
          (finest.empty() || dx < finest_dx)) {
        finest = run_folder;
        finest_dx = dx;
      }
    }
  }
  // The ensemble's runs (STUDY/ensemble/seed_K/); without a refinement, the first seed's is
  // the report printed.
  const auto ensemble = study.value(contract::study::kEnsemble, nlohmann::json::object());
  for (const auto& run :
       ensemble.value(contract::study::ensemble::kRuns, nlohmann::json::array())) {
    const fs::path run_folder =
        folder / run.value(contract::study::ensemble::run::kFolder, std::string());
    if (!fs::exists(run_folder / contract::kSummary)) continue;
    const int code = case_report_command(run_folder, true, parent(run_folder));
    if (code != kOk) return code;
    if (finest.empty()) finest = run_folder;
  }
  if (finest.empty()) {
    fmt::print(stderr, "error: {}: the study lists no finished run\n",
               (folder / contract::kStudyManifest).string());
    return kBadInput;
  }
  fs::path study_html;
  try {
    study_html = report::write_study_report(folder);
  } catch (const std::runtime_error& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return kBadInput;
  }
  fmt::print("report: {}\n", (finest / contract::kReport).string());
  fmt::print("study report: {}\n", study_html.string());
  return kOk;
}

}  // namespace

int report_command(const fs::path& folder) {
  if (fs::exists(folder / contract::kSweepManifest)) return sweep_report_command(folder);
  if (fs::exists(folder / contract::kStudyManifest)) return study_report_command(folder);
  if (fs::exists(folder / contract::kFosManifest)) return fos_report_command(folder);
  if (fs::exists(folder / contract::kSummary)) return case_report_command(folder);
  fmt::print(stderr,
             "error: {}: holds neither a run (summary.json), a sweep (sweep.json), a study "
             "(study.json) nor a strength-reduction search (fos.json); give the output folder of "
             "`sphwall run`, `sweep`, `study` or `fos`\n",
             folder.string());
  return kBadInput;
}

}  // namespace sphwall
