#include "studies/study_run_entry.hpp"

#include <algorithm>

#include "contract/run_folder.hpp"
#include "contract/study_manifest_keys.hpp"
#include "studies/study_quantities.hpp"

namespace sphwall {

nlohmann::json study_run_entry(double dx, const std::string& folder,
                               const nlohmann::json& summary_file,
                               std::vector<std::string>& quantity_order) {
  using nlohmann::json;
  const json s = summary_file.is_object() ? summary_file : json::object();
  namespace summary = contract::summary;
  namespace run_keys = contract::study::variant::run;
  namespace qoi_keys = run_keys::quantity;
  const json particles = s.value(summary::kParticles, json::object());
  json r = {{run_keys::kDx, dx},
            {run_keys::kFolder, folder},
            {summary::kStatus, s.value(summary::kStatus, "missing")},
            {summary::kHOverDx, s.value(summary::kHOverDx, 0.0)},
            {summary::kKernel, s.value(summary::kKernel, "")},
            {run_keys::kParticles, particles.value(summary::particles::kSoil, std::size_t{0})},
            {summary::kSteps, s.value(summary::kSteps, std::size_t{0})},
            {summary::kWallSeconds, s.value(summary::kWallSeconds, 0.0)},
            {summary::kLoopSeconds, s.value(summary::kLoopSeconds, 0.0)},
            {summary::kThreads, s.value(summary::kThreads, 0)},
            {summary::kParticleStepsPerSecond, s.value(summary::kParticleStepsPerSecond, 0.0)}};
  r[summary::kCfl] = s.value(summary::kCfl, 0.0);
  json qoi = json::object();
  for (const Quantity& q : study_quantities(s)) {
    if (std::find(quantity_order.begin(), quantity_order.end(), q.name) == quantity_order.end()) {
      quantity_order.push_back(q.name);
    }
    qoi[q.name] = {{qoi_keys::kValue, q.value},
                   {qoi_keys::kExact, q.exact ? json(*q.exact) : json(nullptr)}};
  }
  r[run_keys::kQuantities] = qoi;
  return r;
}

}  // namespace sphwall
