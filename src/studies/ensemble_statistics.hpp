// The spread of one quantity over the runs of an ensemble (docs/method.md §26): mean, sample
// standard deviation, extremes, the relative spread std / |mean| and the verdict, reproducible
// below contract::study::ensemble::kReproducibleSpread, else chaotic.
#pragma once

#include <cstddef>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace sphwall {

struct EnsembleStatistics {
  std::size_t count = 0;
  double mean = 0.0;
  std::optional<double> std;  // with n − 1; none below two values
  double min = 0.0;
  double max = 0.0;
  std::optional<double> relative_spread;  // std / |mean|; none without std or when mean = 0 ≠ std
  std::string verdict;                    // contract::study::ensemble::verdict::*
};

// The statistics of `values` (at least one) from `runs` completed runs (0: as many as values).
// A quantity that only some of the runs have (an onset that some seeds show and others do not)
// is chaotic whatever its spread: whether it happens at all depends on round-off.
EnsembleStatistics ensemble_statistics(const std::vector<double>& values, std::size_t runs = 0);

// As study.json's ensemble.statistics.NAME holds them (contract::study::ensemble::statistics).
nlohmann::json to_json(const EnsembleStatistics& statistics);

}  // namespace sphwall
