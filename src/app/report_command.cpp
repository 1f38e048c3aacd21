#include "app/report_command.hpp"

#include <fmt/format.h>

#include <stdexcept>

#include "app/run_command.hpp"
#include "render/input_error.hpp"
#include "render/render_command.hpp"
#include "report/case_report.hpp"
#include "app/sweep_command.hpp"

namespace sphwall {

namespace fs = std::filesystem;

namespace {

bool has_figures(const fs::path& run_folder) {
  return fs::exists(run_folder / "frames" / "key_panel.png") || fs::exists(run_folder / "plots");
}

}  // namespace

int case_report_command(const fs::path& run_folder, bool quiet) {
  if (!has_figures(run_folder)) {
    render::RenderOptions figures;
    figures.output = run_folder;
    const int rendered = render::render_command(figures);
    if (rendered != kOk) return rendered;
  }
  try {
    const fs::path html = report::write_case_report(run_folder);
    if (!quiet) fmt::print("report: {}\n", html.string());
    return kOk;
  } catch (const std::runtime_error& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return kBadInput;
  }
}

int report_command(const fs::path& folder) {
  if (fs::exists(folder / "sweep.json")) return sweep_report_command(folder);
  if (fs::exists(folder / "summary.json")) return case_report_command(folder);
  fmt::print(stderr,
             "error: {}: holds neither a run (summary.json) nor a sweep (sweep.json); give the "
             "output folder of `sphwall run` or `sphwall sweep`\n",
             folder.string());
  return kBadInput;
}

}  // namespace sphwall
