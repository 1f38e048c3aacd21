// Geometry builders: polygons filled on the dx lattice, and dummy-particle layers behind a
// boundary polyline with each dummy's distance and normal to the surface (docs/method.md §10).
#pragma once

#include <optional>
#include <vector>

#include "core/neighbour_grid.hpp"
#include "core/types.hpp"

namespace sphwall {

// Axis-aligned bounding box of a polygon's vertices.
Box polygon_bounds(const std::vector<Vec2>& polygon);

// Signed area (positive for counter-clockwise vertices).
double polygon_area(const std::vector<Vec2>& polygon);
bool point_in_polygon(const std::vector<Vec2>& polygon, const Vec2& p);

// Lattice points ((i + ½)dx, (j + ½)dx) inside the polygon.
std::vector<Vec2> fill_polygon(const std::vector<Vec2>& polygon, double dx);

// Where a point lies relative to a boundary surface polyline (soil on its left).
struct SurfaceProximity {
  double depth;  // distance to the surface
  Vec2 normal;   // unit vector from the point to its nearest surface point
  // Mirror map across the surface: I − 2nnᵀ behind a segment; behind an inner vertex the
  // composition of the two adjacent segments' mirrors (a point reflection at a right-angled
  // corner), so that corner dummies mirror the soil like their neighbours do.
  Mat2 reflection;
};

// For a point on the solid side of `polyline` and within `thickness` of it: its depth and
// normal. Points beyond the polyline's two open ends are not behind it (square-cut ends).
std::optional<SurfaceProximity> behind_surface(const std::vector<Vec2>& polyline, const Vec2& p,
                                               double thickness);

// Lattice points behind the polyline, at most layers·dx deep.
struct DummyPoint {
  Vec2 position;
  SurfaceProximity surface;
};
std::vector<DummyPoint> fill_behind_polyline(const std::vector<Vec2>& polyline, double dx,
                                             int layers);

// Nearest point of a closed polygon's boundary to p, and the outward unit normal of the edge it
// lies on (vertices counter-clockwise).
struct EdgeProximity {
  double distance;
  Vec2 nearest;
  Vec2 outward_normal;
  std::size_t edge = 0;  // the nearest edge, from vertex `edge` to the next
};
EdgeProximity nearest_edge(const std::vector<Vec2>& polygon, const Vec2& p);

// Distance from p to the nearest point of an open polyline (its segments and end points).
double distance_to_polyline(const std::vector<Vec2>& polyline, const Vec2& p);

// Lattice points inside a closed polygon within layers·dx of its boundary: the dummy band of a
// solid body whose whole outline faces soil (a wall). Reflection: mirror across the nearest edge.
std::vector<DummyPoint> fill_polygon_band(const std::vector<Vec2>& polygon, double dx, int layers);

}  // namespace sphwall
