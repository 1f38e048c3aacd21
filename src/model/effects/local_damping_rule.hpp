// Cundall's local (non-viscous) damping of a degree of freedom (docs/method.md §15a, eq. 15a.1):
//   F_d = −α |F| sign(v),
// F the unbalanced force on it, v its velocity at the middle of the step. It takes a fixed
// share α of the out-of-balance force whenever the degree of freedom moves against nothing,
// so it vanishes in equilibrium and in steady motion alike (F → 0), and the answer does not
// depend on how fast a load rose the way a viscous −ζv makes it. Applied per component.
#pragma once

#include <cmath>

namespace sphwall {

struct LocalDampingRule {
  double factor = 0.0;  // α, 0 ≤ α < 1
  double from = 0.0;    // it acts while from ≤ t < until, s
  double until = 0.0;
  // β of mass scaling (eq. 15a.4): the inertia of every damped degree of freedom is β times its
  // mass while the rule is active, never its weight; 1: none.
  double inertia = 1.0;

  bool active(double time) const { return factor > 0.0 && time >= from && time < until; }
  // β at `time`: the rule's while it is active, else 1.
  double inertia_at(double time) const { return active(time) ? inertia : 1.0; }
  // The damped value of one component f of an unbalanced force (or acceleration) on a degree
  // of freedom moving at v (eq. 15a.1).
  double damped(double f, double v) const {
    if (v == 0.0) return f;
    return f - factor * std::abs(f) * (v > 0.0 ? 1.0 : -1.0);
  }
};

}  // namespace sphwall
