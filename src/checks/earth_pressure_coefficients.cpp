#include "checks/earth_pressure_coefficients.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

namespace sphwall {

namespace {
double degrees(double radians) { return radians * 180.0 / std::numbers::pi; }
}  // namespace

double rankine_ka(double friction_angle) {
  const double t = std::tan(0.25 * std::numbers::pi - 0.5 * friction_angle);
  return t * t;
}

double rankine_active_thrust(double unit_weight, double height, double friction_angle,
                             double cohesion) {
  const double ka = rankine_ka(friction_angle);
  const double crack = unit_weight > 0.0 ? 2.0 * cohesion / (unit_weight * std::sqrt(ka)) : 0.0;
  if (height <= crack) return 0.0;
  return 0.5 * unit_weight * height * height * ka - 2.0 * cohesion * height * std::sqrt(ka) +
         2.0 * cohesion * cohesion / unit_weight;
}

CoulombKa coulomb_ka(double phi, double delta, double alpha, double beta) {
  if (beta > phi) {
    return {std::nullopt,
            fmt::format("the backfill slope {:.3g}° is steeper than the friction angle {:.3g}°: "
                        "Coulomb's closed form has no solution (a cohesionless slope that steep "
                        "does not stand); only the trial wedge gives a thrust",
                        degrees(beta), degrees(phi))};
  }
  if (!(alpha - delta > 0.0) || !(alpha + beta < std::numbers::pi)) {
    return {std::nullopt,
            fmt::format("a back at {:.3g}° to the base with wall friction {:.3g}° under a "
                        "backfill at {:.3g}° is outside Coulomb's closed form",
                        degrees(alpha), degrees(delta), degrees(beta))};
  }
  const double root = std::sqrt(std::sin(phi + delta) * std::sin(phi - beta) /
                                (std::sin(alpha - delta) * std::sin(alpha + beta)));
  const double s = std::sin(alpha);
  return {std::pow(std::sin(alpha + phi), 2) /
              (s * s * std::sin(alpha - delta) * std::pow(1.0 + root, 2)),
          ""};
}

CoulombKa mononobe_okabe_kae(double phi, double delta, double alpha, double beta, double kh,
                             double kv) {
  if (!(kv < 1.0)) {
    return {std::nullopt, fmt::format("a vertical coefficient k_v = {:.3g} lifts the soil: "
                                      "no weight is left to form a wedge", kv)};
  }
  const double theta = std::atan(kh / (1.0 - kv));
  if (phi - beta - theta < 0.0) {
    return {std::nullopt,
            fmt::format("the backfill slope {:.3g}° and the seismic angle {:.3g}° exceed the "
                        "friction angle {:.3g}°: Mononobe–Okabe's form has no solution (no "
                        "wedge is held; the backfill flows)",
                        degrees(beta), degrees(theta), degrees(phi))};
  }
  if (!(alpha - delta - theta > 0.0) || !(alpha + beta < std::numbers::pi)) {
    return {std::nullopt,
            fmt::format("a back at {:.3g}° to the base with wall friction {:.3g}° under a "
                        "backfill at {:.3g}° and a seismic angle {:.3g}° is outside "
                        "Mononobe–Okabe's closed form",
                        degrees(alpha), degrees(delta), degrees(beta), degrees(theta))};
  }
  const double root = std::sqrt(std::sin(phi + delta) * std::sin(phi - beta - theta) /
                                (std::sin(alpha - delta - theta) * std::sin(alpha + beta)));
  const double s = std::sin(alpha);
  return {std::pow(std::sin(alpha + phi - theta), 2) /
              (std::cos(theta) * s * s * std::sin(alpha - delta - theta) *
               std::pow(1.0 + root, 2)),
          ""};
}

double lancellotta_kp(double friction_angle, double wall_friction_angle) {
  const double sin_phi = std::sin(friction_angle), sin_delta = std::sin(wall_friction_angle);
  const double cos_delta = std::cos(wall_friction_angle);
  const double two_theta = std::asin(sin_delta / sin_phi) + wall_friction_angle;
  return cos_delta / (1.0 - sin_phi) *
         (cos_delta + std::sqrt(sin_phi * sin_phi - sin_delta * sin_delta)) *
         std::exp(two_theta * std::tan(friction_angle));
}

}  // namespace sphwall
