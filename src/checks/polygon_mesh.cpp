#include "checks/polygon_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <utility>

#include "core/geometry.hpp"

namespace sphwall {

namespace {

double cross3(const Vec2& a, const Vec2& b, const Vec2& c) {
  return (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
}

bool inside_triangle(const Vec2& p, const Vec2& a, const Vec2& b, const Vec2& c) {
  return cross3(a, b, p) > 0.0 && cross3(b, c, p) > 0.0 && cross3(c, a, p) > 0.0;
}

}  // namespace

std::vector<std::array<Vec2, 3>> ear_clip(const std::vector<Vec2>& polygon) {
  std::vector<Vec2> p = polygon;
  if (polygon_area(p) < 0.0) std::reverse(p.begin(), p.end());
  std::vector<std::array<Vec2, 3>> out;
  while (p.size() > 3) {
    bool clipped = false;
    for (std::size_t k = 0; k < p.size() && !clipped; ++k) {
      const Vec2& a = p[(k + p.size() - 1) % p.size()];
      const Vec2& b = p[k];
      const Vec2& c = p[(k + 1) % p.size()];
      if (cross3(a, b, c) <= 0.0) continue;  // a reflex or flat corner is no ear
      bool empty = true;
      for (const Vec2& q : p) {
        if (&q != &a && &q != &b && &q != &c && inside_triangle(q, a, b, c)) empty = false;
      }
      if (!empty) continue;
      out.push_back({a, b, c});
      p.erase(p.begin() + static_cast<long>(k));
      clipped = true;
    }
    if (!clipped) throw std::invalid_argument("the polygon is not simple: no ear to clip");
  }
  if (cross3(p[0], p[1], p[2]) > 0.0) out.push_back({p[0], p[1], p[2]});
  return out;
}

TriangleMesh mesh_polygons(const std::vector<std::vector<Vec2>>& polygons, int divisions) {
  TriangleMesh mesh;
  // Nodes merged by their coordinates rounded to a billionth of the mesh's extent.
  double extent = 0.0;
  for (const auto& poly : polygons) {
    for (const Vec2& v : poly) extent = std::max(extent, v.cwiseAbs().maxCoeff());
  }
  const double quantum = 1e-9 * std::max(extent, 1.0);
  std::map<std::pair<long long, long long>, int> index;
  // A point's bucket and the eight around it, so that two roundings of one point that fall on
  // either side of a bucket's edge still meet.
  const auto node = [&](const Vec2& x) {
    const long long kx = std::llround(x.x() / quantum), ky = std::llround(x.y() / quantum);
    for (long long dx = -1; dx <= 1; ++dx) {
      for (long long dy = -1; dy <= 1; ++dy) {
        const auto it = index.find({kx + dx, ky + dy});
        if (it != index.end()) return it->second;
      }
    }
    const int id = static_cast<int>(mesh.nodes.size());
    index.emplace(std::make_pair(kx, ky), id);
    mesh.nodes.push_back(x);
    return id;
  };
  const int n = std::max(1, divisions);
  for (std::size_t poly = 0; poly < polygons.size(); ++poly) {
    for (const auto& [a, b, c] : ear_clip(polygons[poly])) {
      // P(i, j) = a + (i/n)(b − a) + (j/n)(c − a), i + j ≤ n
      const auto at = [&](int i, int j) {
        return node(a + (static_cast<double>(i) / n) * (b - a) + (static_cast<double>(j) / n) * (c - a));
      };
      for (int j = 0; j < n; ++j) {
        for (int i = 0; i + j < n; ++i) {
          mesh.triangles.push_back({at(i, j), at(i + 1, j), at(i, j + 1)});
          mesh.triangle_polygon.push_back(static_cast<int>(poly));
          if (i + j + 1 < n) {
            mesh.triangles.push_back({at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)});
            mesh.triangle_polygon.push_back(static_cast<int>(poly));
          }
        }
      }
    }
  }
  return mesh;
}

}  // namespace sphwall
