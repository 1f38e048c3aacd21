#include "checks/bearing_resistance.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/geometry.hpp"
#include "model/soil_strength.hpp"

namespace sphwall {

BearingFactors bearing_factors(double phi) {
  const double t = std::tan(phi);
  const double n_q = std::exp(std::numbers::pi * t) *
                     std::pow(std::tan(std::numbers::pi / 4.0 + phi / 2.0), 2);
  return {n_q, (n_q - 1.0) / t, 2.0 * (n_q - 1.0) * t};
}

BearingResistance bearing_resistance(double base_width, const WallStability& wall,
                                     const FoundationSoil& soil, double g) {
  BearingResistance r;
  const double v = wall.base_normal, h = std::abs(wall.base_shear);
  r.effective_width = std::max(0.0, base_width - 2.0 * std::abs(wall.eccentricity));
  const double a = r.effective_width;  // A' per metre of the strip
  const double q = soil.density * g * soil.overburden_depth;
  const double gamma = soil.density * g;
  constexpr double kUndrainedBelow = 1e-6;  // rad: φ = 0 to round-off
  r.drained = soil.friction_angle > kUndrainedBelow;
  if (a <= 0.0 || v <= 0.0) return r;  // nothing carries it: R = 0
  if (!r.drained) {
    // eq. 22c.2; past H = A' c the base slides before it bears: i_c taken at its limit ½.
    const double c = soil.cohesion;
    r.n_c = std::numbers::pi + 2.0;
    r.n_q = 1.0;
    const double ratio = c > 0.0 ? std::min(1.0, h / (a * c)) : 1.0;
    r.i_c = 0.5 * (1.0 + std::sqrt(1.0 - ratio));
    r.i_q = 1.0;
    r.resistance = a * (r.n_c * c * r.i_c + q);
  } else {
    // eq. 22c.1
    const BearingFactors f = bearing_factors(soil.friction_angle);
    r.n_q = f.n_q, r.n_c = f.n_c, r.n_gamma = f.n_gamma;
    const double cot = 1.0 / std::tan(soil.friction_angle);
    const double base = std::max(0.0, 1.0 - h / (v + a * soil.cohesion * cot));
    r.i_q = base * base;
    r.i_gamma = base * base * base;
    r.i_c = r.i_q - (1.0 - r.i_q) / (r.n_c * std::tan(soil.friction_angle));
    r.resistance = a * (soil.cohesion * r.n_c * r.i_c + q * r.n_q * r.i_q +
                        0.5 * gamma * a * r.n_gamma * r.i_gamma);
  }
  r.factor = r.resistance / v;
  return r;
}

std::optional<FoundationSoil> foundation_under(const Scene& scene, const WallSpec& wall) {
  const double probe = 0.5 * scene.dx;
  const Vec2 under(wall.heel.x() + 0.5 * wall.base_width, wall.heel.y() - probe);
  const auto region_at = [&](const Vec2& x) -> const RegionSpec* {
    for (const RegionSpec& r : scene.regions) {
      if (point_in_polygon(r.polygon, x)) return &r;
    }
    return nullptr;
  };
  const RegionSpec* region = region_at(under);
  if (!region) return std::nullopt;
  const MaterialSpec& m = scene.materials[region->material];
  FoundationSoil soil;
  soil.material = m.name;
  const MohrCoulombStrength run = run_strength(m);
  soil.friction_angle = run.friction_angle;
  soil.cohesion = run.cohesion;
  soil.density = m.density;
  // D: the soil column above the base's level just in front of the toe, sampled at dx/2.
  const double front = wall.heel.x() + wall.base_width + probe;
  for (double y = wall.heel.y() + probe; region_at(Vec2(front, y)); y += probe) {
    soil.overburden_depth = y - wall.heel.y();
  }
  return soil;
}

}  // namespace sphwall
