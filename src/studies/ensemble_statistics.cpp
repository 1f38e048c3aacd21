#include "studies/ensemble_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "contract/run_folder.hpp"

namespace sphwall {

namespace keys = contract::study::ensemble;

EnsembleStatistics ensemble_statistics(const std::vector<double>& values, std::size_t runs) {
  if (values.empty()) throw std::invalid_argument("ensemble_statistics: no values");
  EnsembleStatistics s;
  s.count = values.size();
  double sum = 0.0;
  for (double v : values) sum += v;
  s.mean = sum / static_cast<double>(s.count);
  const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
  s.min = *lo;
  s.max = *hi;
  if (s.count < 2) {
    s.verdict = keys::verdict::kUndetermined;
    return s;
  }
  // Two passes: the squares of the deviations from the mean, not Σv² − n·mean², which loses
  // every digit when the spread is round-off small against the mean.
  double squares = 0.0;
  for (double v : values) squares += (v - s.mean) * (v - s.mean);
  s.std = std::sqrt(squares / static_cast<double>(s.count - 1));
  if (s.mean != 0.0) {
    s.relative_spread = *s.std / std::abs(s.mean);
  } else if (*s.std == 0.0) {
    s.relative_spread = 0.0;
  }
  const bool in_every_run = runs == 0 || s.count >= runs;
  s.verdict = in_every_run && s.relative_spread && *s.relative_spread < keys::kReproducibleSpread
                  ? keys::verdict::kReproducible
                  : keys::verdict::kChaotic;
  return s;
}

nlohmann::json to_json(const EnsembleStatistics& s) {
  namespace stats = keys::statistics;
  return {{stats::kCount, s.count},
          {stats::kMean, s.mean},
          {stats::kStd, s.std ? nlohmann::json(*s.std) : nlohmann::json(nullptr)},
          {stats::kMin, s.min},
          {stats::kMax, s.max},
          {stats::kRelativeSpread,
           s.relative_spread ? nlohmann::json(*s.relative_spread) : nlohmann::json(nullptr)},
          {stats::kVerdict, s.verdict}};
}

}  // namespace sphwall
