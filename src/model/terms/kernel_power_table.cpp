#include "model/terms/kernel_power_table.hpp"

#include <algorithm>

namespace sphwall {

KernelPowerTable::KernelPowerTable(double peak_value, double reference_value, double exponent,
                                   bool exact)
    : peak_(peak_value),
      reference_(reference_value),
      exponent_(exponent),
      exact_(exact),
      inverse_peak_(1.0 / peak_value),
      inverse_reference_(1.0 / reference_value) {
  if (exact || exponent < 2.0) return;
  const double p = 2.0 * exponent;  // g(t) = A t^p
  const double fourth = p * (p - 1.0) * (p - 2.0) * (p - 3.0);
  // Δ⁴/384 · fourth ≤ kRelativeError.
  const double width = std::pow(384.0 * kRelativeError / std::max(fourth, 1.0), 0.25);
  const std::size_t n = std::max<std::size_t>(64, static_cast<std::size_t>(std::ceil(1.0 / width)));
  const double a = std::pow(peak_value / reference_value, exponent);
  const double delta = 1.0 / static_cast<double>(n);
  const auto g = [&](double t) { return a * std::pow(t, p); };
  const auto slope = [&](double t) { return a * p * std::pow(t, p - 1.0) * delta; };  // dg/du
  coefficients_.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double t0 = static_cast<double>(k) * delta, t1 = static_cast<double>(k + 1) * delta;
    const double g0 = g(t0), g1 = g(t1), m0 = slope(t0), m1 = slope(t1);
    coefficients_[k] = {g0, m0, 3.0 * (g1 - g0) - 2.0 * m0 - m1, 2.0 * (g0 - g1) + m0 + m1};
  }
}

}  // namespace sphwall
