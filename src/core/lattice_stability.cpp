#include "core/lattice_stability.hpp"

#include <algorithm>
#include <cmath>

#include "core/types.hpp"

namespace sphwall {

namespace {

struct Matrix2 {
  double xx = 0.0, xy = 0.0, yy = 0.0;
  std::array<double, 2> eigenvalues() const {
    const double mean = 0.5 * (xx + yy);
    const double radius = std::hypot(0.5 * (xx - yy), xy);
    return {mean - radius, mean + radius};
  }
};

// eq. 2a.1 at k = (kx, ky) (in 1/m): ∇∇W = W'' n nᵀ + (W'/r)(I − n nᵀ), n = x/r.
Matrix2 lattice_sum(const Kernel& kernel, double dx, double kx, double ky) {
  const double h = kernel.smoothing_length();
  const double step = 1e-6 * h;
  const int reach = static_cast<int>(std::ceil(kernel.support_radius() / dx));
  Matrix2 m;
  for (int a = -reach; a <= reach; ++a) {
    for (int b = -reach; b <= reach; ++b) {
      if (a == 0 && b == 0) continue;
      const Vec2 x(a * dx, b * dx);
      const double r = x.norm();
      if (r >= kernel.support_radius()) continue;
      const double w1 = kernel.derivative(r);
      const double w2 = (kernel.derivative(r + step) - kernel.derivative(r - step)) / (2 * step);
      const double weight = 1.0 - std::cos(kx * x.x() + ky * x.y());
      const Vec2 n = x / r;
      const double along = w2 - w1 / r;  // H = (W'/r) I + (W'' − W'/r) n nᵀ
      m.xx += weight * (w1 / r + along * n.x() * n.x());
      m.xy += weight * along * n.x() * n.y();
      m.yy += weight * (w1 / r + along * n.y() * n.y());
    }
  }
  return m;
}

}  // namespace

LatticeModeStiffness lattice_mode_stiffness(const Kernel& kernel, double dx) {
  LatticeModeStiffness s;
  const double k = M_PI / dx;
  s.checkerboard = lattice_sum(kernel, dx, k, k).eigenvalues();
  s.rows = lattice_sum(kernel, dx, k, 0.0).eigenvalues();
  const double h = kernel.smoothing_length();
  const double scale = kernel.value(0.0) / (h * h);
  s.least_scaled = std::min(s.checkerboard[0], s.rows[0]) / scale;
  return s;
}

}  // namespace sphwall
