// f^n with f = W(r)/W(Δd) (the artificial stress's pair factor, paper eq. 11, docs/method.md §6)
// from a table instead of std::pow per pair. f is a function of W alone; over
//   t = √(W/W(0)) ∈ [0, 1],   g(t) = f^n = A t^{2n},   A = (W(0)/W(Δd))^n,
// g is a polynomial-like power of t (no singular derivative at t = 0 up to the fourth for
// n ≥ 2), so a cubic Hermite interpolant on N equal intervals has the error bound
//   |g − ĝ| ≤ Δ⁴/384 · max|g⁗| = Δ⁴/384 · A · 2n(2n−1)(2n−2)(2n−3),   Δ = 1/N,
// and N is chosen for a bound of 1e-14 A (round-off of a pair sum of a few tens of terms; the
// evaluation's own rounding adds (2n + 4) ulp of A): N = 2,441 intervals (76 KiB) for the
// default n = 2.55. For n < 2 the fourth derivative is
// unbounded at t = 0 and the table is not used (std::pow, exact); nor when built `exact`.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

namespace sphwall {

class KernelPowerTable {
 public:
  // The bound the number of intervals is chosen for, relative to A (the largest f^n).
  static constexpr double kRelativeError = 1e-14;

  KernelPowerTable() = default;
  KernelPowerTable(double peak_value, double reference_value, double exponent, bool exact = false);

  // f^n at the kernel value w = W(r) (0 ≤ w ≤ W(0)).
  double operator()(double w) const {
    if (coefficients_.empty()) return std::pow(w * inverse_reference_, exponent_);
    const double x = std::sqrt(w * inverse_peak_) * static_cast<double>(coefficients_.size());
    const std::size_t k = std::min(static_cast<std::size_t>(x), coefficients_.size() - 1);
    const double u = x - static_cast<double>(k);
    const auto& c = coefficients_[k];
    return c[0] + u * (c[1] + u * (c[2] + u * c[3]));
  }
  // Whether it interpolates (n ≥ 2, not built `exact`) or calls std::pow (exposed for tests).
  bool tabulated() const { return !coefficients_.empty(); }
  std::size_t intervals() const { return coefficients_.size(); }
  // The table was built for these values (rebuilt when they change).
  bool built_for(double peak_value, double reference_value, double exponent,
                 bool exact = false) const {
    return peak_ == peak_value && reference_ == reference_value && exponent_ == exponent &&
           exact_ == exact;
  }

 private:
  double peak_ = 0.0, reference_ = 0.0, exponent_ = 0.0;
  bool exact_ = false;  // std::pow at every n
  double inverse_peak_ = 0.0, inverse_reference_ = 0.0;
  std::vector<std::array<double, 4>> coefficients_;  // per interval, in u ∈ [0, 1)
};

}  // namespace sphwall
