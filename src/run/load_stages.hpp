// The run's load stages and the damping of each (summary.json "stages", docs/method.md §15a–b):
// a quasi-static stage is cut at the gravity schedule's points inside it, and each piece's
// end carries its equilibrium measure (the kinetic energy and the unbalanced-force ratio
// against its target); the shaking is a dynamic stage with the material damping it runs with.
#pragma once

#include <nlohmann/json.hpp>

#include "core/time_series.hpp"
#include "model/scene.hpp"
#include "solver/time_loop.hpp"

namespace sphwall {

nlohmann::json load_stages(const Scene& scene, const TimeLoop& loop, const TimeSeries& series);

}  // namespace sphwall
