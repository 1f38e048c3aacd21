#include "model/particle_builder.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/geometry.hpp"
#include "model/bodies/wall_geometry.hpp"
#include "model/lattice_perturbation.hpp"

namespace sphwall {

namespace {

std::vector<Vec2> wall_outline(const WallSpec& w) { return initial_outline(w); }

bool too_close_to_a_surface(const Scene& scene, const Vec2& x) {
  const double gap = 0.5 * scene.dx * (1.0 - 1e-9);
  for (const auto& w : scene.walls) {
    if (nearest_edge(wall_outline(w), x).distance < gap) return true;
  }
  for (const auto& b : scene.boundaries) {
    if (distance_to_polyline(b.polyline, x) < gap) return true;
  }
  return false;
}

}  // namespace

void declare_particle_builder_parameters(std::vector<ParamSpec>& out) {
  Declarations d(out, "sph");
  d.real("position_perturbation", "-", "0.0", {0.0, 0.1, false, true},
         "each soil particle starts moved by a pseudo-random offset uniform in [-a, a] dx per "
         "coordinate (a relative to dx; 0: on the lattice, bit for bit)");
  range(d.add("perturbation_seed", ParamType::Integer, "-", "0",
              "seed of the std::mt19937_64 drawing the lattice perturbation's offsets"),
        0.0, 9007199254740992.0);  // 2^53: every seed a double holds exactly
}

ParticleSet build_particles(const Scene& scene,
                            const std::vector<std::unique_ptr<Material>>& materials,
                            Bodies& bodies) {
  std::vector<Diagnostic> errors;
  ParticleSet p;
  const double area = scene.dx * scene.dx;
  int body = 0;
  LatticePerturbation perturb(scene);  // one sequence over every region, in building order
  for (const auto& region : scene.regions) {
    const Material& m = *materials[region.material];
    std::size_t added = 0;
    for (const Vec2& x : fill_polygon(region.polygon, scene.dx)) {
      bool inside_boundary = false;
      for (const auto& b : scene.boundaries) {
        inside_boundary =
            inside_boundary || behind_surface(b.polyline, x, b.layers * scene.dx).has_value();
        if (inside_boundary) {
          errors.push_back(
              {region.where, fmt::format("region '{}' overlaps boundary '{}' at ({:g}, {:g}); keep "
                                         "soil on the left of the boundary polyline",
                                         region.name, b.name, x.x(), x.y())});
          break;
        }
      }
      if (inside_boundary) break;
      for (const auto& w : scene.walls) {
        if (point_in_polygon(wall_outline(w), x)) {
          errors.push_back(
              {region.where, fmt::format("region '{}' overlaps wall '{}' at ({:g}, {:g}); cut the "
                                         "wall's outline out of the soil polygon",
                                         region.name, w.name, x.x(), x.y())});
          inside_boundary = true;
        }
      }
      if (inside_boundary) break;
      // Keep half a spacing between soil and any solid surface, as a lattice-aligned surface
      // does by construction; closer particles would start inside the dummies' support.
      if (too_close_to_a_surface(scene, x)) continue;
      p.add_soil(perturb(x), m.density() * area, m.density(), body, region.material,
                 m.wave_speed());
      p.velocity.back() = region.velocity;
      ++added;
    }
    if (added == 0 && errors.empty()) {
      errors.push_back({region.where, fmt::format("region '{}' holds no particle at dx = {:g} m; "
                                                  "enlarge it or reduce sph.dx",
                                                  region.name, scene.dx)});
    }
    bodies.names.push_back(region.name);
    ++body;
  }
  // The dummies' own mass and density enter no sum (a dummy takes its soil partner's,
  // docs/method.md §3); they are stored and written out only. They are the first material's,
  // or, in a scene without materials (walls only), kDummyDensityWithoutSoil.
  const double boundary_density =
      materials.empty() ? kDummyDensityWithoutSoil : materials.front()->density();
  for (const auto& b : scene.boundaries) {
    for (const auto& d : fill_behind_polyline(b.polyline, scene.dx, b.layers)) {
      p.add_boundary(d.position, boundary_density * area, boundary_density, body, d.surface.normal,
                     d.surface.depth, d.surface.reflection, b.slip);
    }
    bodies.names.push_back(b.name);
    ++body;
  }
  const int layers = static_cast<int>(std::ceil(2.0 * scene.smoothing_length() / scene.dx - 1e-9));
  for (const auto& w : scene.walls) {
    const std::size_t before = p.size();
    for (const auto& d : fill_polygon_band(wall_outline(w), scene.dx, layers)) {
      p.add_boundary(d.position, boundary_density * area, boundary_density, body, d.surface.normal,
                     d.surface.depth, d.surface.reflection, SlipCondition::FreeSlip);
    }
    if (p.size() == before) {
      errors.push_back({w.where, fmt::format("wall '{}' is too thin for dx = {:g} m; refine sph.dx",
                                             w.name, scene.dx)});
    }
    bodies.names.push_back(w.name);
    bodies.wall_dummies.emplace_back(before, p.size());
    ++body;
  }
  if (!errors.empty()) throw SceneError(errors);
  p.shrink_to_fit();
  return p;
}

Box grid_box(const Scene& scene, const ParticleSet& particles) {
  Box box = scene.domain;
  for (const Vec2& x : particles.position) {
    box.min = box.min.cwiseMin(x);
    box.max = box.max.cwiseMax(x);
  }
  const Vec2 pad = Vec2::Constant(scene.dx);
  return {box.min - pad, box.max + pad};
}

}  // namespace sphwall
