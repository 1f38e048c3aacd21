// A piecewise-linear function of time given by its points (t_k, f_k), t increasing, held at its
// first value before t_0 and at its last past t_n: the gravity schedule's and a prescribed
// motion's.
#pragma once

#include <utility>
#include <vector>

namespace sphwall {

inline double piecewise_linear(const std::vector<std::pair<double, double>>& points, double t) {
  if (points.empty()) return 0.0;
  if (t <= points.front().first) return points.front().second;
  for (std::size_t k = 1; k < points.size(); ++k) {
    const auto& [t1, f1] = points[k];
    if (t < t1) {
      const auto& [t0, f0] = points[k - 1];
      return f0 + (f1 - f0) * (t - t0) / (t1 - t0);
    }
  }
  return points.back().second;
}

}  // namespace sphwall
