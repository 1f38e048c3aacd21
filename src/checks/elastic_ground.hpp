// The at-rest thrust on a held wall from an elastic solution of the ground as built
// (docs/method.md §22b): the scene's soil regions meshed in linear triangles
// (checks/polygon_mesh), plane strain with each region's E, ν and ρ, loaded by its weight at g
// from zero stress; held where the soil meets a boundary (no_slip: both components; free_slip:
// the normal one, by a penalty spring where the boundary is inclined) and on the
// wall's outline (rough: both components; or smooth), traction-free elsewhere. The wall's thrust
// is minus the sum of the held wall nodes' reactions (a node also on a boundary is the
// boundary's). Linear in g: computed at any g it scales with g.
#pragma once

#include <string>

#include "model/bodies/wall_spec.hpp"
#include "model/scene.hpp"

namespace sphwall {

struct ElasticWallThrust {
  bool computed = false;
  std::string why_not;          // when not computed
  double horizontal = 0.0;      // the soil's force on the wall towards its toe, N/m
  double vertical = 0.0;        // and downward, N/m
  double application_height = 0.0;  // of the horizontal part above the heel, m
  int divisions = 0;            // n of the mesh (polygon_mesh)
  int contact_passes = 0;       // solves it took (1 but for a frictional wall)
  std::size_t nodes = 0;        // of the mesh
};

// Rough: the wall holds both components of the soil on it (bonded); smooth: the normal one
// (frictionless).
// Frictional: the normal one, and the tangential one up to the wall's soil friction tan δ
// (Coulomb: where |f_t| would exceed tan δ |f_n| the soil slips along the wall and takes
// tan δ |f_n|), found by fixed-point passes over which contact points slip.
enum class WallContact { Rough, Smooth, Frictional };

// At gravity g (m/s²) with each ear of the soil's polygons divided into `divisions`.
ElasticWallThrust elastic_at_rest_thrust(const Scene& scene, const WallSpec& wall, double g,
                                         int divisions, WallContact contact = WallContact::Rough);

// The mesh's divisions for elements of about `element_size` m on the longest ear edge.
int divisions_for(const Scene& scene, double element_size);

}  // namespace sphwall
