#include "core/kernel.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace sphwall {

namespace {

// The kernels as W and dW/dr together, without branches that depend on the pair (neighbour
// rows mix q < 1 and q ≥ 1 at random): every piece is computed and the right one selected.
struct ValueAndDerivative {
  double w;
  double dwdr;
};

// Cubic spline, paper eq. 4: W = α (2/3 − q² + q³/2) for q < 1, α (2 − q)³/6 for 1 ≤ q < 2.
inline ValueAndDerivative cubic_spline(double r, double inverse_h, double alpha) {
  const double q = r * inverse_h;
  const double t = 2.0 - q;
  const double w_inner = alpha * (2.0 / 3.0 - q * q + 0.5 * q * q * q);
  const double d_inner = alpha * (-2.0 * q + 1.5 * q * q) * inverse_h;
  const double w_outer = alpha * t * t * t / 6.0;
  const double d_outer = -alpha * 0.5 * t * t * inverse_h;
  const bool inner = q < 1.0;
  const bool inside = q < 2.0;
  return {inside ? (inner ? w_inner : w_outer) : 0.0, inside ? (inner ? d_inner : d_outer) : 0.0};
}

// Wendland C2: W = α (1 − q/2)⁴ (2q + 1); d/dq [(1 − q/2)⁴ (2q + 1)] = −5 q (1 − q/2)³.
inline ValueAndDerivative wendland_c2(double r, double inverse_h, double alpha) {
  const double q = r * inverse_h;
  const double t = 1.0 - 0.5 * q;
  const bool inside = q < 2.0;
  return {inside ? alpha * t * t * t * t * (2.0 * q + 1.0) : 0.0,
          inside ? alpha * (-5.0 * q * t * t * t) * inverse_h : 0.0};
}

// W and dW/dr of a batch of distances through one kernel shape (inlined into the loop).
template <class Shape>
void evaluate_batch(Shape shape, const double* r, std::size_t n, double inverse_h, double alpha,
                    double* w, double* dwdr) {
  for (std::size_t k = 0; k < n; ++k) {
    const ValueAndDerivative v = shape(r[k], inverse_h, alpha);
    w[k] = v.w;
    dwdr[k] = v.dwdr;
  }
}

}  // namespace

CubicSplineKernel::CubicSplineKernel(double h)
    : Kernel(h), alpha_(15.0 / (7.0 * std::numbers::pi * h * h)), inverse_h_(1.0 / h) {}

double CubicSplineKernel::value(double r) const { return cubic_spline(r, inverse_h_, alpha_).w; }

double CubicSplineKernel::derivative(double r) const {
  return cubic_spline(r, inverse_h_, alpha_).dwdr;
}

void CubicSplineKernel::evaluate(const double* r, std::size_t n, double* w, double* dwdr) const {
  evaluate_batch(cubic_spline, r, n, inverse_h_, alpha_, w, dwdr);
}

WendlandC2Kernel::WendlandC2Kernel(double h)
    : Kernel(h), alpha_(7.0 / (4.0 * std::numbers::pi * h * h)), inverse_h_(1.0 / h) {}

double WendlandC2Kernel::value(double r) const { return wendland_c2(r, inverse_h_, alpha_).w; }

double WendlandC2Kernel::derivative(double r) const {
  return wendland_c2(r, inverse_h_, alpha_).dwdr;
}

void WendlandC2Kernel::evaluate(const double* r, std::size_t n, double* w, double* dwdr) const {
  evaluate_batch(wendland_c2, r, n, inverse_h_, alpha_, w, dwdr);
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
