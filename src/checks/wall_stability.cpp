#include "checks/wall_stability.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "model/bodies/wall_geometry.hpp"

namespace sphwall {

WallBlock wall_block(const WallSpec& w) {
  const WallShape shape{w.height, w.base_width, w.top_width};
  const PolygonMass mass = polygon_mass(shape.polygon());
  return {.base_width = w.base_width,
          .back_angle = shape.back_angle(),
          .mass = w.density * mass.area,
          .centroid_to_toe = w.base_width - mass.centroid.x(),
          .base_friction = w.base_friction,
          .centroid_height = mass.centroid.y()};
}

WallStability wall_stability(const WallBlock& wall, const ThrustOnWall& thrust, double g) {
  return wall_stability(wall, thrust, g, 0.0, 0.0);
}

WallStability wall_stability(const WallBlock& wall, const ThrustOnWall& thrust, double g,
                             double kh, double kv) {
  constexpr double kInfinite = std::numeric_limits<double>::infinity();
  WallStability s;
  const double b = wall.base_width;
  const double eh = thrust.thrust.horizontal, ev = thrust.thrust.vertical;
  const double z = thrust.application_height;
  s.weight = wall.mass * g;
  // Eq. 28.5; without shaking the static terms alone, bit for bit.
  const double carried = kv != 0.0 ? (1.0 - kv) * s.weight : s.weight;
  const double inertia = kh != 0.0 ? kh * s.weight : 0.0;
  s.base_normal = carried + ev;
  s.base_shear = kh != 0.0 ? eh + inertia : eh;
  const double restoring =
      carried * wall.centroid_to_toe + ev * (b - z / std::tan(wall.back_angle));
  const double overturning = kh != 0.0 ? eh * z + inertia * wall.centroid_height : eh * z;
  s.overturning = overturning > 0.0 ? restoring / overturning : kInfinite;
  s.resultant_from_toe = (restoring - overturning) / s.base_normal;
  s.eccentricity = 0.5 * b - s.resultant_from_toe;
  s.sliding_resistance = wall.base_friction * s.base_normal;
  if (wall.soil_under_base) {  // eq. 22c.3
    const double compressed = std::max(0.0, b - 2.0 * std::abs(s.eccentricity));
    const double soil = s.base_normal * wall.soil_under_base->tan_friction +
                        wall.soil_under_base->cohesion * compressed;
    if (soil < s.sliding_resistance) {
      s.sliding_resistance = soil;
      s.slides_through_soil = true;
    }
  }
  s.sliding = s.base_shear > 0.0 ? s.sliding_resistance / s.base_shear : kInfinite;
  s.middle_third = std::abs(s.eccentricity) <= b / 6.0;
  const double mean = s.base_normal / b;
  if (s.middle_third) {
    s.toe_pressure = mean * (1.0 + 6.0 * s.eccentricity / b);
    s.heel_pressure = mean * (1.0 - 6.0 * s.eccentricity / b);
  } else if (s.eccentricity > 0.0) {  // the heel lifts: a triangle of width 3 x_R at the toe
    s.toe_pressure =
        s.resultant_from_toe > 0.0 ? 2.0 * s.base_normal / (3.0 * s.resultant_from_toe) : kInfinite;
    s.heel_pressure = 0.0;
  } else {  // the toe lifts
    const double from_heel = b - s.resultant_from_toe;
    s.heel_pressure = from_heel > 0.0 ? 2.0 * s.base_normal / (3.0 * from_heel) : kInfinite;
    s.toe_pressure = 0.0;
  }
  return s;
}

}  // namespace sphwall
