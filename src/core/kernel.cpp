#include "core/kernel.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace sphwall {

CubicSplineKernel::CubicSplineKernel(double h)
    : Kernel(h), alpha_(15.0 / (7.0 * std::numbers::pi * h * h)) {}

double CubicSplineKernel::value(double r) const {
  const double q = r / h_;
  if (q < 1.0) return alpha_ * (2.0 / 3.0 - q * q + 0.5 * q * q * q);
  if (q < 2.0) {
    const double t = 2.0 - q;
    return alpha_ * t * t * t / 6.0;
  }
  return 0.0;
}

double CubicSplineKernel::derivative(double r) const {
  const double q = r / h_;
  if (q < 1.0) return alpha_ * (-2.0 * q + 1.5 * q * q) / h_;
  if (q < 2.0) {
    const double t = 2.0 - q;
    return -alpha_ * 0.5 * t * t / h_;
  }
  return 0.0;
}

WendlandC2Kernel::WendlandC2Kernel(double h)
    : Kernel(h), alpha_(7.0 / (4.0 * std::numbers::pi * h * h)) {}

double WendlandC2Kernel::value(double r) const {
  const double q = r / h_;
  if (q >= 2.0) return 0.0;
  const double t = 1.0 - 0.5 * q;
  return alpha_ * t * t * t * t * (2.0 * q + 1.0);
}

double WendlandC2Kernel::derivative(double r) const {
  const double q = r / h_;
  if (q >= 2.0) return 0.0;
  const double t = 1.0 - 0.5 * q;
  // d/dq [(1 − q/2)⁴ (2q + 1)] = −5 q (1 − q/2)³
  return alpha_ * (-5.0 * q * t * t * t) / h_;
}

const std::vector<std::string>& kernel_names() {
  static const std::vector<std::string> names{"cubic_spline", "wendland_c2"};
  return names;
}

std::unique_ptr<Kernel> make_kernel(std::string_view name, double h) {
  if (name == "cubic_spline") return std::make_unique<CubicSplineKernel>(h);
  if (name == "wendland_c2") return std::make_unique<WendlandC2Kernel>(h);
  throw std::invalid_argument("unknown kernel '" + std::string(name) + "'");
}

}  // namespace sphwall
