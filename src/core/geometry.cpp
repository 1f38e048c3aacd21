#include "core/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sphwall {

Box polygon_bounds(const std::vector<Vec2>& polygon) {
  Box b{polygon.front(), polygon.front()};
  for (const Vec2& v : polygon) b.min = b.min.cwiseMin(v), b.max = b.max.cwiseMax(v);
  return b;
}

double polygon_area(const std::vector<Vec2>& poly) {
  double a = 0.0;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vec2& p = poly[i];
    const Vec2& q = poly[(i + 1) % poly.size()];
    a += p.x() * q.y() - q.x() * p.y();
  }
  return 0.5 * a;
}

bool point_in_polygon(const std::vector<Vec2>& poly, const Vec2& p) {
  bool inside = false;  // even-odd rule
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Vec2& a = poly[i];
    const Vec2& b = poly[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) &&
        p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x()) {
      inside = !inside;
    }
  }
  return inside;
}

namespace {

struct LatticeRange {
  long i0, i1, j0, j1;
};

LatticeRange lattice_range(const std::vector<Vec2>& pts, double dx, double margin) {
  double x0 = std::numeric_limits<double>::max(), y0 = x0, x1 = -x0, y1 = -x0;
  for (const auto& p : pts) {
    x0 = std::min(x0, p.x()), x1 = std::max(x1, p.x());
    y0 = std::min(y0, p.y()), y1 = std::max(y1, p.y());
  }
  return {static_cast<long>(std::floor((x0 - margin) / dx)) - 1,
          static_cast<long>(std::ceil((x1 + margin) / dx)) + 1,
          static_cast<long>(std::floor((y0 - margin) / dx)) - 1,
          static_cast<long>(std::ceil((y1 + margin) / dx)) + 1};
}

Vec2 lattice_point(long i, long j, double dx) { return {(i + 0.5) * dx, (j + 0.5) * dx}; }

Vec2 left_normal(const Vec2& a, const Vec2& b) {
  const Vec2 d = (b - a).normalized();
  return {-d.y(), d.x()};
}

Mat2 mirror(const Vec2& n) { return Mat2::Identity() - 2.0 * n * n.transpose(); }

}  // namespace

std::vector<Vec2> fill_polygon(const std::vector<Vec2>& polygon, double dx) {
  std::vector<Vec2> out;
  const auto r = lattice_range(polygon, dx, 0.0);
  for (long j = r.j0; j <= r.j1; ++j) {
    for (long i = r.i0; i <= r.i1; ++i) {
      const Vec2 p = lattice_point(i, j, dx);
      if (point_in_polygon(polygon, p)) out.push_back(p);
    }
  }
  return out;
}

std::optional<SurfaceProximity> behind_surface(const std::vector<Vec2>& line, const Vec2& p,
                                               double thickness) {
  const std::size_t segments = line.size() - 1;
  double best = std::numeric_limits<double>::max();
  std::size_t best_seg = 0;
  double best_t = 0.0;
  for (std::size_t k = 0; k < segments; ++k) {
    const Vec2 d = line[k + 1] - line[k];
    const double t = std::clamp((p - line[k]).dot(d) / d.squaredNorm(), 0.0, 1.0);
    const double dist = (p - (line[k] + t * d)).norm();
    if (dist < best - 1e-12) best = dist, best_seg = k, best_t = t;
  }
  if (best > thickness || best < 1e-12) return std::nullopt;
  const Vec2 a = line[best_seg];
  const Vec2 b = line[best_seg + 1];
  const Vec2 nearest = a + best_t * (b - a);
  double side;
  Mat2 reflection = mirror(left_normal(a, b));
  if (best_t > 0.0 && best_t < 1.0) {
    side = (p - nearest).dot(left_normal(a, b));
  } else {
    // At a vertex: an open end cuts the layer square; an inner vertex uses the pseudo-normal.
    const std::size_t v = best_t == 0.0 ? best_seg : best_seg + 1;
    if (v == 0 || v == line.size() - 1) return std::nullopt;
    const Vec2 pseudo = left_normal(line[v - 1], line[v]) + left_normal(line[v], line[v + 1]);
    side = (p - line[v]).dot(pseudo);
    reflection =
        mirror(left_normal(line[v - 1], line[v])) * mirror(left_normal(line[v], line[v + 1]));
  }
  if (side >= 0.0) return std::nullopt;  // on the soil side
  return SurfaceProximity{best, (nearest - p) / best, reflection};
}

std::vector<DummyPoint> fill_behind_polyline(const std::vector<Vec2>& line, double dx, int layers) {
  const double thickness = layers * dx;
  std::vector<DummyPoint> out;
  const auto r = lattice_range(line, dx, thickness);
  for (long j = r.j0; j <= r.j1; ++j) {
    for (long i = r.i0; i <= r.i1; ++i) {
      const Vec2 p = lattice_point(i, j, dx);
      if (auto s = behind_surface(line, p, thickness)) out.push_back({p, *s});
    }
  }
  return out;
}

EdgeProximity nearest_edge(const std::vector<Vec2>& poly, const Vec2& p) {
  EdgeProximity best{std::numeric_limits<double>::max(), Vec2::Zero(), Vec2::Zero(), 0};
  for (std::size_t k = 0; k < poly.size(); ++k) {
    const Vec2& a = poly[k];
    const Vec2& b = poly[(k + 1) % poly.size()];
    const Vec2 d = b - a;
    const double t = std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
    const Vec2 q = a + t * d;
    const double dist = (p - q).norm();
    if (dist < best.distance) best = {dist, q, -left_normal(a, b), k};
  }
  return best;
}

std::vector<DummyPoint> fill_polygon_band(const std::vector<Vec2>& polygon, double dx, int layers) {
  std::vector<DummyPoint> out;
  for (const Vec2& p : fill_polygon(polygon, dx)) {
    const EdgeProximity e = nearest_edge(polygon, p);
    if (e.distance > layers * dx || e.distance < 1e-12) continue;
    out.push_back({p, {e.distance, (e.nearest - p) / e.distance, mirror(e.outward_normal)}});
  }
  return out;
}

double distance_to_polyline(const std::vector<Vec2>& polyline, const Vec2& p) {
  double nearest = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k + 1 < polyline.size(); ++k) {
    const Vec2 a = polyline[k], d = polyline[k + 1] - a;
    const double t =
        d.squaredNorm() > 0.0 ? std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
    nearest = std::min(nearest, (p - (a + t * d)).norm());
  }
  return nearest;
}

}  // namespace sphwall
