// The stability of a square particle lattice under a uniform compressive stress in the modes the
// SPH gradient does not see (docs/method.md §2a). In the momentum equation with σ uniform, a
// perturbation δ_i = δ e^{ik·x_i} of the positions gives
//   δa = (2 m / ρ²) σ · M(k) δ,   M(k) = Σ_j (1 − cos k·x_j) ∇∇W(x_j)          (eq. 2a.1)
// (the Hessian of the kernel summed over the lattice). For k = (π, π)/dx and (π, 0)/dx every
// sin k·x_j vanishes, so the strain rate, and with it the elastic restoring force, is zero
// there: only M holds the lattice. Under a pressure p (σ = −p I) the mode is stable when M's
// eigenvalues are positive, ω² = 2 m p λ(M) / ρ² (eq. 2a.2), and grows as e^{√(−ω²) t} when
// one is negative: the lattice pairs (Swegle et al. 1995 for tension; Dehnen & Aly 2012 for
// compression, who show the Wendland kernels stable where the B-splines are not).
#pragma once

#include <array>

#include "core/kernel.hpp"

namespace sphwall {

struct LatticeModeStiffness {
  // The eigenvalues of M (eq. 2a.1) at k = (π, π)/dx (the checkerboard: by symmetry both equal)
  // and at k = (π, 0)/dx (rows: along and across), in 1/m⁴.
  std::array<double, 2> checkerboard{};
  std::array<double, 2> rows{};
  // The least of the four over W(0)/h², dimensionless, so that it compares across kernels.
  double least_scaled = 0.0;
  bool stable_under_compression() const { return least_scaled > 0.0; }
};

// M (eq. 2a.1) of a square lattice of spacing dx for `kernel`, from its dW/dr (the second
// derivative by a central difference of it, relative step 1e-6 of h).
LatticeModeStiffness lattice_mode_stiffness(const Kernel& kernel, double dx);

}  // namespace sphwall
