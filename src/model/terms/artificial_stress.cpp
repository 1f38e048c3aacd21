#include "model/terms/artificial_stress.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "model/component.hpp"
#include "model/effects/dummy_boundary.hpp"
#include "model/effects/strength_reduction.hpp"
#include "model/terms/pair_pass.hpp"
#include "model/terms/soil_pair_passes.hpp"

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

void ArtificialStress::begin_prepare(StepContext& ctx) {
  r_.resize(ctx.particles.soil_count());
  tensile_.resize(ctx.particles.soil_count());
  const double peak = ctx.kernel.value(0.0);
  if (!power_.built_for(peak, reference_, exponent_, every_pair_)) {
    power_ = KernelPowerTable(peak, reference_, exponent_, every_pair_);
  }
}

// A skipped pair's term is m_j f^n (0 + 0)·∇W = ±0, and a + (±0) = a: the skips change no bit
// of the reference's sums (over_every_pair).
void ArtificialStress::prepare_particles(StepContext& ctx, std::size_t begin, std::size_t end) {
  const ParticleSet& p = ctx.particles;
  for (std::size_t i = begin; i < end; ++i) {
    const Mat2& sigma = p.stress[i].plane;
    const bool skip = !every_pair_ && clearly_compressive(sigma);
    r_[i] = skip ? Mat2::Zero() : artificial_stress(sigma, p.density[i]);
    tensile_[i] = every_pair_ || r_[i] != Mat2::Zero();
  }
}

void ArtificialStress::end_prepare(StepContext&) {
  any_tensile_ = std::find(tensile_.begin(), tensile_.end(), 1) != tensile_.end();
}

std::size_t ArtificialStress::tensile_count() const {
  return static_cast<std::size_t>(std::count(tensile_.begin(), tensile_.end(), 1));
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

// Fused, the term is one of the soil's forces pass (soil_pair_passes.cpp); only with the
// passes unfused is it a pass of its own.
// Its reason is artificial_stress_reason's, which adds a trial's ε to the catalogue's.
std::vector<ActiveEffect> build(const BuildContext& ctx, const std::string& /*reason*/) {
  if (fused_pair_passes(ctx.scene)) return {};
  return one_effect(std::make_unique<PairPass<ArtificialStress>>(Phase::Forces, false,
                                                                 artificial_stress_term(ctx.scene)),
                    *artificial_stress_reason(ctx.scene));
}

}  // namespace

// A strength-reduction trial asks whether the soil stands: it takes its own, smaller ε (§6).
std::optional<std::string> artificial_stress_reason(const Scene& scene) {
  std::optional<std::string> reason;
  if (scene.has_effect("artificial_stress")) {
    reason = "listed in effects";
  } else {
    reason = implied(scene);
  }
  if (reason && is_strength_reduction_trial(scene)) {
    *reason = fmt::format("{}; ε = {:g}, a strength-reduction trial's", *reason,
                          scene.section("artificial_stress").real("epsilon_in_fos_trial"));
  }
  return reason;
}

ArtificialStress artificial_stress_term(const Scene& scene) {
  const Section s = scene.section("artificial_stress");
  const auto kernel = make_kernel(scene.kernel, scene.smoothing_length());
  const bool trial = is_strength_reduction_trial(scene);
  return {s.real(trial ? "epsilon_in_fos_trial" : "epsilon"), s.real("exponent"),
          kernel->value(scene.dx)};
}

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
