// The run's horizontal thrust on a wall beside the trial wedge's active thrust at the same g
// (docs/method.md §19, §22): at each g of the design checks' curve, from the first time g(t)
// reaches it after the wall's gauge zero, the series' thrust averaged over a short window. The
// checks assume the active state; a run that starts from the soil at rest (§9) loads its wall
// harder until the soil behind it has yielded, and this list shows by how much.
#pragma once

#include <cstddef>
#include <nlohmann/json.hpp>
#include <vector>

#include "checks/design_checks.hpp"
#include "core/time_series.hpp"

namespace sphwall {

// The first row at or after `from` whose g has reached `level` (to round-off); size() if none.
std::size_t first_row_reaching(const std::vector<double>& time, const std::vector<double>& gravity,
                               double level, double from);

// Entries of contract::summary::design::thrust_along_run, for wall `wall_index`, from
// `zero_time`; g values the run never reached are left out.
nlohmann::json thrust_along_run(const DesignChecks& checks, const TimeSeries& series,
                                int wall_index, double zero_time, double window = 0.1);

}  // namespace sphwall
