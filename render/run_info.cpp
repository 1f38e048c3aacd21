#include "render/run_info.hpp"

#include <fstream>
#include <nlohmann/json.hpp>

namespace sphwall::render {

RunInfo read_run_info(const std::filesystem::path& summary_json) {
  RunInfo info;
  std::ifstream in(summary_json);
  if (!in) return info;
  const auto summary = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (!summary.is_object()) return info;

  if (summary.contains("dx") && summary["dx"].is_number()) {
    info.dx = summary["dx"].get<double>();
  }
  if (const auto c = summary.find("paper_comparison"); c != summary.end() && c->is_object()) {
    if (c->contains("paper_displacement_mm") && (*c)["paper_displacement_mm"].is_number()) {
      info.paper_displacement_mm = (*c)["paper_displacement_mm"].get<double>();
    }
    if (c->contains("paper_tilt_deg") && (*c)["paper_tilt_deg"].is_number()) {
      info.paper_tilt_deg = (*c)["paper_tilt_deg"].get<double>();
    }
  }
  const auto wall = summary.find("wall");
  const auto bodies = summary.find("bodies");
  if (wall == summary.end() || !wall->is_object() || !wall->contains("name") ||
      bodies == summary.end() || !bodies->is_array()) {
    return info;
  }
  const auto& wall_name = (*wall)["name"];
  // The last match: body names are unique, and a wall is added after regions and boundaries.
  for (std::size_t id = 0; id < bodies->size(); ++id) {
    if ((*bodies)[id] == wall_name) info.wall_body_id = static_cast<int>(id);
  }
  return info;
}

}  // namespace sphwall::render
