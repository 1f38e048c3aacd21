#include "report/case_report.hpp"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <stdexcept>

#include "config/parameters.hpp"
#include "contract/run_folder.hpp"
#include "core/atomic_file.hpp"
#include "model/scene_parameters.hpp"
#include "render/chart/plot_catalogue.hpp"
#include "report/case_sections.hpp"
#include "report/gravity_text.hpp"
#include "report/json_path.hpp"
#include "report/limit_equilibrium_section.hpp"
#include "report/parameter_rows.hpp"
#include "report/soil_strength_text.hpp"
#include "report/stages_section.hpp"
#include "report/shaking_section.hpp"
#include "report/study_section.hpp"
#include "report/templates.hpp"
#include "report/verdict_section.hpp"

namespace sphwall::report {

namespace fs = std::filesystem;

namespace {

// The outcome sentence, and after it the study's sentence of the headline figure's two error
// bars when the run belongs to a study.
std::string with_study(const std::string& outcome, const fs::path& run_folder) {
  const std::string study = study_headline(run_folder);
  return study.empty() ? outcome : outcome + " " + study;
}

// "frames/key_panel.png", relative to the run folder.
std::string key_panel_file() {
  return (fs::path(contract::kFramesFolder) / contract::kKeyPanel).generic_string();
}

mstch::array figure_plots(const fs::path& folder) {
  mstch::array plots;
  for (const auto& spec : render::plot_catalogue()) {
    const fs::path png = fs::path(contract::kPlotsFolder) / spec.file;
    if (fs::exists(folder / png)) {
      plots.push_back(mstch::map{{"src", png.generic_string()}, {"title", spec.title}});
    }
  }
  return plots;
}

// The run's files a reviewer may want beside the report, where present.
// One sentence a Drucker–Prager material: the strength its soil has in the run (summary.json's
// soil_strengths, docs/method.md §8a).
mstch::array soil_strength_rows(const nlohmann::json& summary) {
  mstch::array rows;
  namespace summary_keys = contract::summary;
  const nlohmann::json* list = find_path(summary, summary_keys::kSoilStrengths);
  if (list == nullptr || !list->is_array()) return rows;
  namespace sk = summary_keys::design::strength;
  for (const auto& s : *list) {
    rows.push_back(mstch::map{{"material", s.value(sk::kMaterial, std::string("—"))},
                              {"sentence", soil_strength_sentence(s)}});
  }
  return rows;
}

mstch::array file_links(const fs::path& folder) {
  const std::vector<std::pair<std::string, std::string>> files{
      {contract::kSummary, "every figure of this report, machine-readable"},
      {contract::kResolvedScene, "the scene as run, defaults filled in; runs again as it is"},
      {contract::kParticles, "particle series for ParaView (File → Open), frames in vtu/"},
      {contract::kSeriesCsv, "time series, one row per output step"},
      {contract::kSeriesHdf5, "the same time series in HDF5"},
      {contract::kAnimation, "animation of the velocity field (VP9 in WebM; plays in browsers)"},
      {contract::kTheoraAnimation,
       "animation of the velocity field (Ogg Theora; VLC, mpv, Firefox)"},
      {key_panel_file(), "the four key frames as one figure"},
  };
  mstch::array links;
  for (const auto& [file, note] : files) {
    if (fs::exists(folder / file)) {
      links.push_back(mstch::map{{"href", file}, {"label", file}, {"note", note}});
    }
  }
  return links;
}

}  // namespace

fs::path write_case_report(const fs::path& run_folder, const std::optional<ParentLink>& parent) {
  const nlohmann::json summary = read_json_file((run_folder / contract::kSummary).string());
  const ParameterTable params = scene_parameter_table();
  const fs::path resolved_file = run_folder / contract::kResolvedScene;
  toml::table resolved;
  try {
    resolved = toml::parse_file(resolved_file.string());
  } catch (const toml::parse_error& e) {
    throw std::runtime_error(resolved_file.string() + ": cannot be parsed (" +
                             std::string(e.description()) + ")");
  }
  const ParameterRows parameters = parameter_rows(resolved, params);
  namespace keys = contract::summary;
  const std::string status = text_at(summary, keys::kStatus, "unknown");

  mstch::map page{
      {"title", text_at(summary, keys::kTitle, run_folder.filename().string())},
      {"description", resolved["description"].value_or(std::string())},
      {"scene", text_at(summary, keys::kScene)},
      {"status", status},
      {"status_class", std::string(status == keys::status::kCompleted ? "ok" : "failed")},
      {"verdict", verdict_section(summary, run_folder)},
      {"outcome", with_study(outcome_sentence(summary, gravity_text(resolved)), run_folder)},
      {"failure", text_at(summary, keys::kFailure)},
      {"plots", figure_plots(run_folder)},
      {"limit_equilibrium", limit_equilibrium_section(summary, run_folder)},
      {"shaking", shaking_section(summary, run_folder)},
      {"paper", paper_section(summary)},
      {"validation", validation_section(summary)},
      {"stages", stages_section(summary)},
      {"wall", wall_section(summary)},
      {"study", study_section(run_folder)},
      {"effects", effect_rows(summary)},
      {"loop_seconds", fmt::format("{:.3g}", number_at(summary, keys::kLoopSeconds).value_or(0.0))},
      {"run_stats", run_statistics(summary)},
      {"run_version", text_at(summary, keys::kVersion)},
      {"run_git_sha", text_at(summary, keys::kGitSha)},
      {"run_date", text_at(summary, keys::kDate)},
      {"kernel", text_at(summary, keys::kKernel)},
      {"changed", parameters.changed},
      {"parameters", parameters.all},
      {"changed_count", std::to_string(parameters.changed.size())},
      {"parameter_count", std::to_string(parameters.all.size())},
      {"soil_strengths", soil_strength_rows(summary)},
      {"links", file_links(run_folder)},
  };
  if (parent) page["parent_link"] = mstch::map{{"href", parent->href}, {"label", parent->label}};
  if (fs::exists(run_folder / key_panel_file())) {
    mstch::map panel{{"src", key_panel_file()}};
    // The movie in the page in place of the key panel, which is its poster until it plays (and
    // the image shown where video is not); a Theora movie (which Chromium does not play) only
    // as a link under the panel.
    if (fs::exists(run_folder / contract::kAnimation)) {
      panel["movie"] =
          mstch::map{{"src", std::string(contract::kAnimation)}, {"poster", key_panel_file()}};
    } else if (fs::exists(run_folder / contract::kTheoraAnimation)) {
      panel["theora"] = mstch::map{{"href", std::string(contract::kTheoraAnimation)}};
    }
    page["key_panel"] = panel;
  }
  // The key frames in the accumulated plastic strain: where the shear bands form.
  const std::string strain_panel =
      (fs::path(contract::kFramesFolder) / contract::field_key_panel("plastic_strain"))
          .generic_string();
  if (fs::exists(run_folder / strain_panel)) {
    page["plastic_strain_panel"] = mstch::map{{"src", strain_panel}};
  }

  return write_report_page(run_folder, "case", page);
}

}  // namespace sphwall::report
