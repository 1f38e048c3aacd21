#include "checks/elastic_ground.hpp"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <cmath>
#include <vector>

#include "checks/polygon_mesh.hpp"
#include "core/geometry.hpp"

namespace sphwall {

namespace {

enum class Hold { Free, X, Y, Both };

// How a polyline holds a node on it: both components, or for a slip the one normal to an
// axis-aligned segment (both on any other).
Hold polyline_hold(const std::vector<Vec2>& polyline, bool slip, const Vec2& x, double tolerance) {
  if (distance_to_polyline(polyline, x) > tolerance) return Hold::Free;
  if (!slip) return Hold::Both;
  for (std::size_t s = 0; s + 1 < polyline.size(); ++s) {
    const std::vector<Vec2> segment = {polyline[s], polyline[s + 1]};
    if (distance_to_polyline(segment, x) > tolerance) continue;
    const Vec2 d = segment[1] - segment[0];
    if (std::abs(d.x()) <= 1e-12 * d.norm()) return Hold::X;  // vertical: u_x = 0
    if (std::abs(d.y()) <= 1e-12 * d.norm()) return Hold::Y;  // horizontal: u_y = 0
  }
  return Hold::Both;
}

// The unit normal of the wall outline's segment through x that the soil can touch: not one
// that lies on a boundary (the base, on the ground).
Vec2 face_normal(const std::vector<Vec2>& polyline, const std::vector<BoundarySpec>& boundaries,
                 const Vec2& x, double tolerance) {
  for (std::size_t s = 0; s + 1 < polyline.size(); ++s) {
    const std::vector<Vec2> segment = {polyline[s], polyline[s + 1]};
    if (distance_to_polyline(segment, x) > tolerance) continue;
    const Vec2 middle = 0.5 * (segment[0] + segment[1]);
    bool on_a_boundary = false;
    for (const auto& b : boundaries) {
      on_a_boundary = on_a_boundary || distance_to_polyline(b.polyline, middle) <= tolerance;
    }
    if (on_a_boundary) continue;
    const Vec2 d = (segment[1] - segment[0]).normalized();
    return Vec2(-d.y(), d.x());
  }
  return Vec2::Zero();
}

// Two holds of one node together.
Hold combined(Hold a, Hold b) {
  if (a == Hold::Free) return b;
  if (b == Hold::Free || a == b) return a;
  return Hold::Both;
}

}  // namespace

int divisions_for(const Scene& scene, double element_size) {
  double longest = 0.0;
  for (const auto& r : scene.regions) {
    for (const auto& [a, b, c] : ear_clip(r.polygon)) {
      longest = std::max({longest, (b - a).norm(), (c - b).norm(), (a - c).norm()});
    }
  }
  return std::max(1, static_cast<int>(std::ceil(longest / element_size)));
}

ElasticWallThrust elastic_at_rest_thrust(const Scene& scene, const WallSpec& wall, double g,
                                         int divisions, WallContact contact) {
  ElasticWallThrust out;
  out.divisions = divisions;
  std::vector<std::vector<Vec2>> polygons;
  for (const auto& r : scene.regions) polygons.push_back(r.polygon);
  if (polygons.empty()) {
    out.why_not = "the scene has no soil region";
    return out;
  }
  const TriangleMesh mesh = mesh_polygons(polygons, divisions);
  out.nodes = mesh.nodes.size();
  out.triangles = mesh.triangles.size();
  double extent = 0.0;
  for (const Vec2& x : mesh.nodes) extent = std::max(extent, x.cwiseAbs().maxCoeff());
  const double tolerance = 1e-7 * std::max(extent, 1.0);

  // Which components each node has held, and whether the wall holds it.
  const std::size_t n = mesh.nodes.size();
  std::vector<Hold> hold(n, Hold::Free);
  std::vector<Vec2> wall_normal(n, Vec2::Zero());  // zero: not on the wall
  std::vector<bool> corner(n, false);
  std::vector<Vec2> outline = initial_outline(wall);
  outline.push_back(outline.front());
  for (std::size_t k = 0; k < n; ++k) {
    const Vec2& x = mesh.nodes[k];
    for (const auto& b : scene.boundaries) {
      hold[k] = combined(hold[k], polyline_hold(b.polyline, b.slip == SlipCondition::FreeSlip, x,
                                                tolerance));
    }
    const Hold by_wall = polyline_hold(outline, contact == WallContact::Smooth, x, tolerance);
    if (by_wall == Hold::Free) continue;
    wall_normal[k] = face_normal(outline, scene.boundaries, x, tolerance);
    // A node also on a boundary (the heel's) is held as both hold it, and the wall takes the
    // part of its reaction along the wall face's normal.
    corner[k] = hold[k] != Hold::Free;
    hold[k] = combined(hold[k], by_wall);
  }
  const auto held = [&](std::size_t node, int component) {
    const Hold h = hold[node];
    return h == Hold::Both || (component == 0 && h == Hold::X) || (component == 1 && h == Hold::Y);
  };
  std::vector<int> free_index(2 * n, -1);
  int free_count = 0;
  for (std::size_t k = 0; k < n; ++k) {
    for (int c = 0; c < 2; ++c) {
      if (!held(k, c)) free_index[2 * k + c] = free_count++;
    }
  }

  // Plane-strain linear triangles: K_e = A Bᵀ D B, the weight ρ g A shared equally.
  std::vector<Eigen::Triplet<double>> free_entries, held_entries;  // K_ff; K_hf for reactions
  Eigen::VectorXd load = Eigen::VectorXd::Zero(static_cast<long>(2 * n));
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    const MaterialSpec& m =
        scene.materials[static_cast<std::size_t>(scene.regions[mesh.triangle_polygon[t]].material)];
    const Vec2 &a = mesh.nodes[tri[0]], &b = mesh.nodes[tri[1]], &c = mesh.nodes[tri[2]];
    const double area = 0.5 * ((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
    if (!(area > 0.0)) continue;
    const double by[3] = {b.y() - c.y(), c.y() - a.y(), a.y() - b.y()};
    const double cx[3] = {c.x() - b.x(), a.x() - c.x(), b.x() - a.x()};
    Eigen::Matrix<double, 3, 6> B = Eigen::Matrix<double, 3, 6>::Zero();
    for (int i = 0; i < 3; ++i) {
      B(0, 2 * i) = by[i];
      B(1, 2 * i + 1) = cx[i];
      B(2, 2 * i) = cx[i];
      B(2, 2 * i + 1) = by[i];
    }
    B /= 2.0 * area;
    const double E = m.youngs_modulus, nu = m.poisson_ratio;
    Eigen::Matrix3d D;
    D << 1.0 - nu, nu, 0.0, nu, 1.0 - nu, 0.0, 0.0, 0.0, 0.5 - nu;
    D *= E / ((1.0 + nu) * (1.0 - 2.0 * nu));
    const Eigen::Matrix<double, 6, 6> ke = area * B.transpose() * D * B;
    for (int i = 0; i < 3; ++i) load(2 * tri[i] + 1) -= m.density * g * area / 3.0;
    for (int i = 0; i < 6; ++i) {
      const int gi = 2 * tri[i / 2] + i % 2;
      for (int j = 0; j < 6; ++j) {
        const int gj = 2 * tri[j / 2] + j % 2;
        if (free_index[gj] < 0) continue;
        if (free_index[gi] >= 0) {
          free_entries.emplace_back(free_index[gi], free_index[gj], ke(i, j));
        } else {
          held_entries.emplace_back(gi, free_index[gj], ke(i, j));
        }
      }
    }
  }
  Eigen::SparseMatrix<double> kff(free_count, free_count);
  kff.setFromTriplets(free_entries.begin(), free_entries.end());
  Eigen::VectorXd ff(free_count);
  for (std::size_t d = 0; d < 2 * n; ++d) {
    if (free_index[d] >= 0) ff(free_index[d]) = load(static_cast<long>(d));
  }
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(kff);
  if (solver.info() != Eigen::Success) {
    out.why_not = "the elastic ground is not held against rigid motion (no boundary under it)";
    return out;
  }
  const Eigen::VectorXd u = solver.solve(ff);
  // Reactions r = K_hf u_f − f_h on the held components; the soil's force on the wall is −r.
  Eigen::SparseMatrix<double> khf(static_cast<long>(2 * n), free_count);
  khf.setFromTriplets(held_entries.begin(), held_entries.end());
  const Eigen::VectorXd reaction = khf * u - load;
  double moment = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    if (wall_normal[k].isZero()) continue;
    Vec2 f(held(k, 0) ? -reaction(static_cast<long>(2 * k)) : 0.0,
           held(k, 1) ? -reaction(static_cast<long>(2 * k + 1)) : 0.0);
    if (corner[k]) f = f.dot(wall_normal[k]) * wall_normal[k];
    out.horizontal += f.x();
    out.vertical -= f.y();
    moment += f.x() * (mesh.nodes[k].y() - wall.heel.y());
  }
  out.application_height = out.horizontal != 0.0 ? moment / out.horizontal : 0.0;
  out.computed = true;
  return out;
}

}  // namespace sphwall
