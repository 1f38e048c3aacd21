// The invariants of a plane-strain stress the Drucker–Prager updates use (docs/method.md §8):
// the deviator, √J2, and the inner product whose square norm is J2.
#pragma once

#include <cmath>

#include "model/materials/material.hpp"

namespace sphwall {

// s = σ − ⅓ I1 I.
inline StressComponents deviator_of(const StressComponents& c) {
  const double mean = c.trace() / 3.0;
  return {c.xx - mean, c.yy - mean, c.xy, c.zz - mean};
}

// ⟨a, b⟩ = ½ a:b with the shear counted twice (a_xy b_xy and a_yx b_yx), so that ⟨s, s⟩ = J2.
inline double j2_inner(const StressComponents& a, const StressComponents& b) {
  return 0.5 * (a.xx * b.xx + a.yy * b.yy + 2.0 * a.xy * b.xy + a.zz * b.zz);
}

// √J2 of a deviator s.
inline double root_j2_of(const StressComponents& s) { return std::sqrt(j2_inner(s, s)); }

// (a + b)/2.
inline StressComponents average(const StressComponents& a, const StressComponents& b) {
  return {0.5 * (a.xx + b.xx), 0.5 * (a.yy + b.yy), 0.5 * (a.xy + b.xy), 0.5 * (a.zz + b.zz)};
}

}  // namespace sphwall
