// The table of f^n (src/model/terms/kernel_power_table.*) against std::pow: within its stated
// bound 1e-14 · (W(0)/W(Δd))^n (the Hermite error bound Δ⁴/384 · max|g⁗| it sizes N from) plus
// the rounding of its evaluation ((2n + 4) ulp of that), at 200,001 kernel values of the cubic
// spline from r = 0 to the edge of its support; std::pow itself for n < 2.
#include <gtest/gtest.h>

#include <cmath>

#include "core/kernel.hpp"
#include "model/terms/kernel_power_table.hpp"

namespace sphwall {
namespace {

constexpr double kH = 0.325, kDx = 0.25;  // the default paper case: h = 1.3 dx

double largest_error(double exponent, const KernelPowerTable& table) {
  const auto kernel = make_kernel("cubic_spline", kH);
  const double peak = kernel->value(0.0), reference = kernel->value(kDx);
  const double largest = std::pow(peak / reference, exponent);
  double worst = 0.0;
  constexpr int kSamples = 200000;
  for (int s = 0; s <= kSamples; ++s) {
    const double w = kernel->value(2.0 * kH * s / kSamples);
    const double exact = std::pow(w / reference, exponent);
    worst = std::max(worst, std::abs(table(w) - exact) / largest);
  }
  return worst;
}

TEST(KernelPowerTable, WithinItsBoundOfStdPow) {
  const auto kernel = make_kernel("cubic_spline", kH);
  const double peak = kernel->value(0.0), reference = kernel->value(kDx);
  for (const double n : {2.0, 2.55, 3.0, 4.0, 7.3, 10.0}) {
    const KernelPowerTable table(peak, reference, n);
    ASSERT_TRUE(table.tabulated()) << n;
    const double error = largest_error(n, table);
    // The bound, plus the rounding of √ (a relative ulp in t is 2n in t^{2n}) and of Horner's
    // sum (about 4 ulp of A).
    EXPECT_LT(error, KernelPowerTable::kRelativeError + (2.0 * n + 4.0) * 2.2e-16) << "n = " << n;
    // Not exact either: the comparison can fail (with N = 64 intervals the error is 1e-6).
    EXPECT_GT(error, 0.0) << n;
  }
  // The default exponent's table: N from the bound, 2,441 intervals (76 KiB).
  EXPECT_EQ(KernelPowerTable(peak, reference, 2.55).intervals(), 2441u);
}

TEST(KernelPowerTable, StdPowBelowTwo) {
  const auto kernel = make_kernel("cubic_spline", kH);
  const double peak = kernel->value(0.0), reference = kernel->value(kDx);
  const KernelPowerTable table(peak, reference, 1.5);
  EXPECT_FALSE(table.tabulated());
  for (int s = 0; s <= 1000; ++s) {
    const double w = kernel->value(2.0 * kH * s / 1000);
    EXPECT_EQ(table(w), std::pow(w * (1.0 / reference), 1.5)) << w;
  }
}

}  // namespace
}  // namespace sphwall
