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

// Free; u_x = 0; u_y = 0; u = 0; or u·n = 0 along an inclined normal n, by a penalty spring
// k_p n nᵀ (k_p = 10⁶ E: the constraint's error 10⁻⁶ of the soil's own strain).
// Contact: on a frictional wall, held along the normal by the spring and along the tangent by
// another while it sticks, or by the Coulomb force μ|f_n| once it slips.
enum class Hold { Free, X, Y, Both, Normal, Contact };
constexpr double kPenaltyOverModulus = 1e6;
constexpr int kContactPasses = 40;  // the frictional wall's stick-slip passes, at most

// One edge of a soil polygon and what holds the soil along it.
struct HeldEdge {
  Vec2 a, b;
  Hold hold = Hold::Free;
  bool wall = false;  // the wall holds it (else a boundary)
};

bool on_polyline(const std::vector<Vec2>& polyline, const Vec2& a, const Vec2& b,
                 double tolerance) {
  return distance_to_polyline(polyline, a) <= tolerance &&
         distance_to_polyline(polyline, b) <= tolerance &&
         distance_to_polyline(polyline, 0.5 * (a + b)) <= tolerance;
}

// Along an edge of direction d: both components, or for a slip the one normal to d.
Hold edge_hold(const Vec2& d, bool slip) {
  if (!slip) return Hold::Both;
  if (std::abs(d.x()) <= 1e-12 * d.norm()) return Hold::X;  // vertical: u_x = 0
  if (std::abs(d.y()) <= 1e-12 * d.norm()) return Hold::Y;  // horizontal: u_y = 0
  return Hold::Normal;
}

// Two holds of one node together.
Hold combined(Hold a, Hold b) {
  if (a == Hold::Free) return b;
  if (b == Hold::Free || (a == b && a != Hold::Normal && a != Hold::Contact)) return a;
  return Hold::Both;  // two different holds, or two normals, at a corner
}

// The soil polygons' edges that lie on a boundary or on the wall's outline, each with its hold:
// a node's hold comes from the edges it lies on, so a node at a corner of the wall where the
// soil ends is held as the soil's own edge there says.
std::vector<HeldEdge> held_edges(const Scene& scene, const std::vector<Vec2>& outline,
                                 WallContact contact, double tolerance) {
  std::vector<HeldEdge> out;
  for (const auto& r : scene.regions) {
    for (std::size_t k = 0; k < r.polygon.size(); ++k) {
      const Vec2 a = r.polygon[k], b = r.polygon[(k + 1) % r.polygon.size()];
      HeldEdge e{a, b};
      for (const auto& boundary : scene.boundaries) {
        if (!on_polyline(boundary.polyline, a, b, tolerance)) continue;
        e.hold = combined(e.hold, edge_hold(b - a, boundary.slip == SlipCondition::FreeSlip));
      }
      if (e.hold == Hold::Free && on_polyline(outline, a, b, tolerance)) {
        e.hold = contact == WallContact::Frictional
                     ? Hold::Contact
                     : edge_hold(b - a, contact == WallContact::Smooth);
        e.wall = true;
      }
      if (e.hold != Hold::Free) out.push_back(e);
    }
  }
  return out;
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
  const double wall_friction = wall.soil_friction;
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
  double extent = 0.0;
  for (const Vec2& x : mesh.nodes) extent = std::max(extent, x.cwiseAbs().maxCoeff());
  const double tolerance = 1e-7 * std::max(extent, 1.0);

  // Which components each node has held, and whether the wall holds it (and along which
  // normal: a node also on a boundary's edge, the heel's, gives the wall the part of its
  // reaction along the wall edge's normal).
  const std::size_t n = mesh.nodes.size();
  std::vector<Hold> hold(n, Hold::Free);
  std::vector<Vec2> wall_normal(n, Vec2::Zero());  // zero: not on the wall
  std::vector<bool> corner(n, false);
  std::vector<Vec2> penalty_normal(n, Vec2::Zero());
  std::vector<Vec2> outline = initial_outline(wall);
  outline.push_back(outline.front());
  const std::vector<HeldEdge> edges = held_edges(scene, outline, contact, tolerance);
  for (std::size_t k = 0; k < n; ++k) {
    bool on_boundary = false;
    for (const HeldEdge& e : edges) {
      if (distance_to_polyline({e.a, e.b}, mesh.nodes[k]) > tolerance) continue;
      hold[k] = combined(hold[k], e.hold);
      const Vec2 d = (e.b - e.a).normalized();
      const Vec2 normal(-d.y(), d.x());
      if (e.hold == Hold::Normal) penalty_normal[k] = normal;
      if (e.wall) {
        wall_normal[k] = normal;
      } else {
        on_boundary = true;
      }
    }
    corner[k] = on_boundary && !wall_normal[k].isZero();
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
  double modulus = 0.0;
  for (const auto& m : scene.materials) modulus = std::max(modulus, m.youngs_modulus);
  const double penalty = kPenaltyOverModulus * modulus;
  // A spring k_p d dᵀ on node k's two free components.
  const auto spring = [&](std::vector<Eigen::Triplet<double>>& entries, std::size_t k,
                          const Vec2& d) {
    for (int i = 0; i < 2; ++i) {
      for (int j = 0; j < 2; ++j) {
        entries.emplace_back(free_index[2 * k + i], free_index[2 * k + j], penalty * d(i) * d(j));
      }
    }
  };
  for (std::size_t k = 0; k < n; ++k) {
    if (hold[k] == Hold::Normal) spring(free_entries, k, penalty_normal[k]);
  }
  const auto displacement = [&](const Eigen::VectorXd& u, std::size_t k) {
    return Vec2(free_index[2 * k] >= 0 ? u(free_index[2 * k]) : 0.0,
                free_index[2 * k + 1] >= 0 ? u(free_index[2 * k + 1]) : 0.0);
  };

  // The frictional wall's contact points: stick (a tangential spring) or slip (the Coulomb
  // force μ|f_n| against the slip), found by fixed-point passes from all sticking.
  std::vector<std::size_t> contacts;
  for (std::size_t k = 0; k < n; ++k) {
    if (hold[k] == Hold::Contact) contacts.push_back(k);
  }
  std::vector<bool> slips(n, false);
  std::vector<double> slip_force(n, 0.0);  // the soil's tangential force on the wall, N/m
  const auto tangent = [&](std::size_t k) { return Vec2(wall_normal[k].y(), -wall_normal[k].x()); };
  Eigen::VectorXd u;
  for (int pass = 0; pass < kContactPasses; ++pass) {
    std::vector<Eigen::Triplet<double>> entries = free_entries;
    Eigen::VectorXd ff(free_count);
    for (std::size_t d = 0; d < 2 * n; ++d) {
      if (free_index[d] >= 0) ff(free_index[d]) = load(static_cast<long>(d));
    }
    for (std::size_t k : contacts) {
      spring(entries, k, wall_normal[k]);
      if (!slips[k]) {
        spring(entries, k, tangent(k));
      } else {
        const Vec2 on_soil = -slip_force[k] * tangent(k);
        ff(free_index[2 * k]) += on_soil.x();
        ff(free_index[2 * k + 1]) += on_soil.y();
      }
    }
    Eigen::SparseMatrix<double> kff(free_count, free_count);
    kff.setFromTriplets(entries.begin(), entries.end());
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(kff);
    if (solver.info() != Eigen::Success) {
      out.why_not = "the elastic ground is not held against rigid motion (no boundary under it)";
      return out;
    }
    u = solver.solve(ff);
    bool settled = true;
    for (std::size_t k : contacts) {
      const Vec2 uk = displacement(u, k);
      const double normal = std::abs(penalty * uk.dot(wall_normal[k]));
      const double shear = slips[k] ? slip_force[k] : penalty * uk.dot(tangent(k));
      const double limit = wall_friction * normal;
      if (!slips[k] && std::abs(shear) > limit) {
        slips[k] = true;
        settled = false;
      }
      if (slips[k]) {
        const double next = std::copysign(limit, shear);
        settled = settled && std::abs(next - slip_force[k]) <= 1e-6 * std::max(limit, 1.0);
        slip_force[k] = next;
      }
    }
    out.contact_passes = pass + 1;
    if (settled) break;
  }
  // Reactions r = K_hf u_f − f_h on the held components; the soil's force on the wall is −r.
  Eigen::SparseMatrix<double> khf(static_cast<long>(2 * n), free_count);
  khf.setFromTriplets(held_entries.begin(), held_entries.end());
  const Eigen::VectorXd reaction = khf * u - load;
  double moment = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    if (wall_normal[k].isZero()) continue;
    Vec2 f(held(k, 0) ? -reaction(static_cast<long>(2 * k)) : 0.0,
           held(k, 1) ? -reaction(static_cast<long>(2 * k + 1)) : 0.0);
    const Vec2 uk = displacement(u, k);
    // A spring's push on the soil is −k_p (u·d) d; the soil's on the wall its opposite.
    if (hold[k] == Hold::Normal) f = penalty * uk.dot(penalty_normal[k]) * penalty_normal[k];
    if (hold[k] == Hold::Contact) {
      f = penalty * uk.dot(wall_normal[k]) * wall_normal[k] +
          (slips[k] ? slip_force[k] : penalty * uk.dot(tangent(k))) * tangent(k);
    }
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
