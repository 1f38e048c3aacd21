#include "model/effects/artificial_stress.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/parallel.hpp"
#include "model/component.hpp"
#include "model/effects/dummy_boundary.hpp"
#include "model/effects/strength_reduction.hpp"

namespace sphwall {

Mat2 ArtificialStress::artificial_stress(const Mat2& s, double density) const {
  // Principal axes: tan 2θ = 2σxy / (σxx − σyy).
  const double theta = 0.5 * std::atan2(2.0 * s(0, 1), s(0, 0) - s(1, 1));
  const double c = std::cos(theta), sn = std::sin(theta);
  const double c2 = c * c, s2 = sn * sn, cs = c * sn;
  const double p1 = c2 * s(0, 0) + 2.0 * cs * s(0, 1) + s2 * s(1, 1);
  const double p2 = s2 * s(0, 0) - 2.0 * cs * s(0, 1) + c2 * s(1, 1);
  const double scale = -epsilon_ / (density * density);
  const double r1 = p1 > 0.0 ? scale * p1 : 0.0;
  const double r2 = p2 > 0.0 ? scale * p2 : 0.0;
  Mat2 r;
  r(0, 0) = r1 * c2 + r2 * s2;
  r(1, 1) = r1 * s2 + r2 * c2;
  r(0, 1) = r(1, 0) = (r1 - r2) * cs;
  return r;
}

namespace {

// Whether both principal stresses are below zero by more than the rounding of the principal
// frame (a few ulp of |σ|): the largest is σ_mean + √(((σxx − σyy)/2)² + σxy²) (Mohr's circle).
bool clearly_compressive(const Mat2& s) {
  constexpr double kMargin = 1e-9;  // relative; the frame's rounding is ~1e-15 of |σ|
  const double mean = 0.5 * (s(0, 0) + s(1, 1));
  const double half_difference = 0.5 * (s(0, 0) - s(1, 1));
  const double radius = std::sqrt(half_difference * half_difference + s(0, 1) * s(0, 1));
  return mean + radius < -kMargin * (std::abs(mean) + radius);
}

}  // namespace

bool ArtificialStress::prepare(const ParticleSet& p) {
  r_.resize(p.soil_count());
  tensile_.resize(p.soil_count());
  for_each_particle(p.soil_count(), [&](std::size_t i) {
    const Mat2& sigma = p.stress[i].plane;
    r_[i] = clearly_compressive(sigma) ? Mat2::Zero() : artificial_stress(sigma, p.density[i]);
    tensile_[i] = r_[i] != Mat2::Zero();
  });
  return std::find(tensile_.begin(), tensile_.end(), 1) != tensile_.end();
}

std::size_t ArtificialStress::tensile_count() const {
  return static_cast<std::size_t>(std::count(tensile_.begin(), tensile_.end(), 1));
}

// A skipped pair's term is m_j f^n (0 + 0)·∇W = ±0, and a + (±0) = a: the skips change no bit
// of the sums of forces_over_every_pair(); the table changes f^n by under 1e-14 of its largest.
void ArtificialStress::forces(StepContext& ctx) {
  ParticleSet& p = ctx.particles;
  if (!prepare(p)) return;
  const double peak = ctx.kernel.value(0.0);
  if (!power_.built_for(peak, reference_, exponent_)) {
    power_ = KernelPowerTable(peak, reference_, exponent_);
  }
  const std::size_t first_dummy = p.soil_count();
  for_each_particle(p.soil_count(), [&](std::size_t i) {
    const bool tensile_i = tensile_[i] != 0;
    Vec2 a = Vec2::Zero();
    const auto& inner = ctx.neighbours.inner;
    std::size_t k = inner.begin_index(i);
    for (const auto& e : inner.row(i)) {
      const std::size_t entry = k++;
      if (!tensile_i && tensile_[e.j] == 0) continue;
      const double f = power_(inner.value(entry));
      a += p.mass[e.j] * f * ((r_[i] + r_[e.j]) * e.grad(p.position[i] - p.position[e.j]));
    }
    // A dummy's R is that of its soil particle reflected (dummy_stress): zero with R_i.
    if (tensile_i) {
      const auto& boundary = ctx.neighbours.boundary;
      k = boundary.begin_index(i);
      for (const auto& e : boundary.row(i)) {
        const std::size_t b = static_cast<std::size_t>(e.j) - first_dummy;
        const Mat2 rb = dummy_stress(r_[i], p.boundary_reflection[b], p.boundary_slip[b]);
        const double f = power_(boundary.value(k));
        const Vec2 share = p.mass[i] * f * ((r_[i] + rb) * e.grad(p.position[i] - p.position[e.j]));
        a += share;
        // The dummy's owner takes it back (StepContext::boundary_pair_acceleration).
        ctx.boundary_pair_acceleration[k++] += share;
      }
    }
    p.acceleration[i] += a;
  });
}

void ArtificialStress::forces_over_every_pair(StepContext& ctx) {
  ParticleSet& p = ctx.particles;
  r_.resize(p.soil_count());
  for_each_particle(p.soil_count(), [&](std::size_t i) {
    r_[i] = artificial_stress(p.stress[i].plane, p.density[i]);
  });
  const std::size_t first_dummy = p.soil_count();
  for_each_particle(p.soil_count(), [&](std::size_t i) {
    Vec2 a = Vec2::Zero();
    const auto& inner = ctx.neighbours.inner;
    std::size_t k = inner.begin_index(i);
    for (const auto& e : inner.row(i)) {
      const double f = std::pow(inner.value(k++) * inverse_reference_, exponent_);
      a += p.mass[e.j] * f * ((r_[i] + r_[e.j]) * e.grad(p.position[i] - p.position[e.j]));
    }
    const auto& boundary = ctx.neighbours.boundary;
    k = boundary.begin_index(i);
    for (const auto& e : boundary.row(i)) {
      const std::size_t b = static_cast<std::size_t>(e.j) - first_dummy;
      const Mat2 rb = dummy_stress(r_[i], p.boundary_reflection[b], p.boundary_slip[b]);
      const double f = std::pow(boundary.value(k) * inverse_reference_, exponent_);
      const Vec2 share = p.mass[i] * f * ((r_[i] + rb) * e.grad(p.position[i] - p.position[e.j]));
      a += share;
      ctx.boundary_pair_acceleration[k++] += share;
    }
    p.acceleration[i] += a;
  });
}

namespace {

void declare(Declarations& d) {
  d.real("epsilon", "-", "0.5", {0.0, 2.0},
         "ε of the Gray–Monaghan–Swift artificial stress R = −ε σ'/ρ² (tensile σ')");
  d.real("epsilon_in_fos_trial", "-", "0.2", {0.0, 2.0},
         "ε in a strength-reduction trial ([fos] with a monitor), where ε = 0.5 biases the "
         "equilibrium tested (docs/method.md §6)");
  d.flag("implied_by_cohesion", true,
         "add the artificial stress when a material has cohesion (false: only if listed)");
  d.real("exponent", "-", "2.55", {1.0, 10.0},
         "n in f_ij = (W(r_ij)/W(dx))^n of the artificial stress");
}

// Cohesion lets the soil carry tension, which needs the artificial stress.
std::optional<std::string> implied(const Scene& scene) {
  bool cohesive = false;
  for (const auto& m : scene.materials) cohesive = cohesive || m.cohesion > 0.0;
  if (!cohesive || !scene.section("artificial_stress").boolean("implied_by_cohesion")) {
    return std::nullopt;
  }
  return "implied by cohesion > 0";
}

// A strength-reduction trial asks whether the soil stands: it takes its own, smaller ε (§6).
std::vector<ActiveEffect> build(const BuildContext& ctx, const std::string& reason) {
  const Scene& scene = ctx.scene;
  const Section s = scene.section("artificial_stress");
  const auto kernel = make_kernel(scene.kernel, scene.smoothing_length());
  const bool trial = is_strength_reduction_trial(scene);
  const double epsilon = s.real(trial ? "epsilon_in_fos_trial" : "epsilon");
  return one_effect(
      std::make_unique<ArtificialStress>(epsilon, s.real("exponent"), kernel->value(scene.dx)),
      trial ? fmt::format("{}; ε = {:g}, a strength-reduction trial's", reason, epsilon) : reason);
}

}  // namespace

EffectComponent artificial_stress_component() {
  return {.name = "artificial_stress",
          .meaning =
              "Gray–Monaghan–Swift artificial stress against tensile instability (paper "
              "eqs. 10–16, docs/method.md §6); implied by a cohesive material",
          .placement = Placement::Bodies,
          .table = "artificial_stress",
          .declare = declare,
          .implied = implied,
          .build = build};
}

}  // namespace sphwall
