// A validated scene: every value checked against its declaration, defaults filled in. It holds
// what more than one component reads (the domain, the lattice, the time span, the bodies and
// materials); every other table is read by the one component that declares it, through
// section(). No field here has a default of its own: each is set from the declarations.
#pragma once

#include <toml++/toml.h>

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "config/diagnostics.hpp"
#include "config/section.hpp"
#include "core/neighbour_grid.hpp"
#include "core/types.hpp"
#include "model/bodies/wall_spec.hpp"
#include "model/materials/drucker_prager_match.hpp"
#include "model/materials/material.hpp"

namespace sphwall {

struct MaterialSpec {
  std::string name;
  std::string model;
  double density{};
  double youngs_modulus{};
  double poisson_ratio{};
  // Strength (degrees and Pa as in the scene); zero for a model without them.
  double friction_angle{};
  double cohesion{};
  double dilatancy_angle{};
  // How a Drucker–Prager cone is matched to friction_angle and cohesion (docs/method.md §8a).
  StrengthMatch strength_match{};
  // The dilatancy cut-off's void ratios (docs/method.md §8b); maximum_void_ratio 0: none.
  double initial_void_ratio{};
  double maximum_void_ratio{};
};

struct RegionSpec {
  std::string name;
  int material = -1;  // index into Scene::materials, -1 until resolved
  std::vector<Vec2> polygon;
  Vec2 velocity = Vec2::Zero();  // of its particles at t = 0, m/s (regions.NAME.velocity)
  SourceLocation where;
};

struct BoundarySpec {
  std::string name;
  std::vector<Vec2> polyline;
  int layers{};  // resolved: never 0 after loading
  SlipCondition slip = SlipCondition::NoSlip;
  SourceLocation where;
};

struct Scene {
  std::filesystem::path source;
  std::string title;
  std::string description;
  Box domain;

  double dx{};
  double h_over_dx{};
  std::string kernel;
  double verlet_skin_over_h{};  // the neighbour candidates' reach beyond 2h (sph.verlet_skin)
  double smoothing_length() const { return h_over_dx * dx; }

  double end_time{};
  double output_interval{};
  double series_interval{};
  double cfl{};
  StressIntegration stress_integration = StressIntegration::BackwardEulerReturn;  // time.stress_integration
  double checkpoint_interval{};  // 0: with every frame

  // Health-check bounds ([health]).
  double max_compression{};  // ρ ≤ (1 + this) ρ0
  double max_expansion{};    // ρ ≥ (1 − this) ρ0
  double min_dt_fraction{};
  double max_penetration_over_dx{};

  std::vector<std::string> effects;  // as listed (without "none")
  bool has_effect(const std::string& name) const;

  std::vector<MaterialSpec> materials;
  std::vector<RegionSpec> regions;
  std::vector<BoundarySpec> boundaries;
  std::vector<WallSpec> walls;

  double sliding_minimum{};
  double overturning_minimum{};

  std::string reference_source;
  double reference_displacement_mm{};  // < 0: none
  double reference_tilt_deg{};

  std::string validation_kind;
  std::string validation_region;
  bool write_vtu{};

  toml::table resolved;  // every parameter as used

  // The table at dotted `path` of the resolved scene (e.g. "gravity", "walls.retaining"), for
  // the component that declares it.
  Section section(const std::string& path) const;
};

}  // namespace sphwall
