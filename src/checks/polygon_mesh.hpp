// A conforming mesh of linear triangles over simple polygons (for the elastic ground,
// checks/elastic_ground): each polygon is cut into triangles by ear clipping and every triangle
// is divided uniformly into n² similar ones (n along each edge, the same n for all, so that the
// divisions of an edge two triangles share coincide); nodes that coincide are merged, within
// and across polygons.
#pragma once

#include <array>
#include <vector>

#include "core/types.hpp"

namespace sphwall {

struct TriangleMesh {
  std::vector<Vec2> nodes;
  std::vector<std::array<int, 3>> triangles;  // counter-clockwise
  std::vector<int> triangle_polygon;          // the polygon each triangle came from
};

// The ear-clipping triangulation of a simple polygon (either orientation), counter-clockwise
// triangles of its vertices.
std::vector<std::array<Vec2, 3>> ear_clip(const std::vector<Vec2>& polygon);

// `polygons` meshed with each ear's edges divided into `divisions` (n ≥ 1).
TriangleMesh mesh_polygons(const std::vector<std::vector<Vec2>>& polygons, int divisions);

}  // namespace sphwall
