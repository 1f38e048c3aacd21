// A material point's stress and strain rate from their components, for the tests that drive
// one point of a material (no SPH).
#pragma once

#include <cmath>

#include "core/types.hpp"
#include "model/materials/drucker_prager.hpp"
#include "model/materials/material.hpp"

namespace sphwall::testing {

inline Stress make_stress(double xx, double yy, double zz, double xy) {
  Stress s;
  s.plane << xx, xy, xy, yy;
  s.zz = zz;
  return s;
}

inline Mat2 make_rate(double xx, double yy, double xy) {
  Mat2 r;
  r << xx, xy, xy, yy;
  return r;
}

// |f| of a Drucker–Prager stress relative to the magnitudes of the terms of f (√J2, |α_φ I1|,
// k_c): how far from the cone a returned stress lies, in units of its round-off.
inline double relative_yield(const Stress& s, const DruckerPrager& m) {
  const double f = drucker_prager_yield(s, m.alpha_phi(), m.k_c());
  const double root_j2 = f - m.alpha_phi() * s.trace() + m.k_c();
  return std::abs(f) / (m.k_c() + std::abs(m.alpha_phi() * s.trace()) + root_j2);
}

}  // namespace sphwall::testing
