// The time series' column names (series.csv header, series.h5 datasets), per wall, and the
// wall's contact states as the series codes them.
//
// Header only, without dependencies: part of the output folder's contract (run_folder.hpp).
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdio>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace sphwall::contract {

// ---- Time-series columns (series.csv header, series.h5 datasets) --------------------------

namespace column {
inline constexpr char kTime[] = "t";
inline constexpr char kStep[] = "step";
inline constexpr char kTimeStep[] = "dt";
inline constexpr char kGravity[] = "gravity";
inline constexpr char kKineticEnergy[] = "kinetic_energy";
inline constexpr char kMaxSpeed[] = "max_speed";
// The [fos] trial's reduction factor F(t) and the largest distance a monitored particle has
// moved since the reduction began (0 before).
inline constexpr char kStrengthFactor[] = "strength_factor";
inline constexpr char kMonitorDisplacement[] = "monitor_displacement";
// What the fixed boundaries took from the soil and the bodies (docs/method.md §13): the force
// on them, N/m, and its impulse since the start, N·s/m (the momentum they absorbed).
inline constexpr char kBoundaryForceX[] = "boundary_fx";
inline constexpr char kBoundaryForceY[] = "boundary_fy";
inline constexpr char kBoundaryImpulseX[] = "boundary_impulse_x";
inline constexpr char kBoundaryImpulseY[] = "boundary_impulse_y";
// The ground's acceleration of a [shaking] scene (docs/method.md §28a), m/s², +x and up.
inline constexpr char kGroundAccelerationX[] = "ground_acceleration_x";
inline constexpr char kGroundAccelerationY[] = "ground_acceleration_y";
// A quasi-static stage's equilibrium measure (docs/method.md §15a, eq. 15a.2): the unbalanced-
// force ratio, mean over the soil and the walls, and its largest value over the soil.
inline constexpr char kUnbalancedForceRatio[] = "unbalanced_force_ratio";
inline constexpr char kUnbalancedForceRatioMax[] = "unbalanced_force_ratio_max";
// A stage advanced in equilibrium (eq. 15a.3): the step time its holds took so far, s.
inline constexpr char kHeldTime[] = "held_time";
}  // namespace column

// The columns of one rigid wall, in the order the wall writes them.
struct WallColumns {
  std::string dx, dy, tilt;                // displacement of the centre of mass, m; tilt, deg
  std::string vx, vy, omega;               // velocity, m/s; angular velocity, rad/s
  std::string thrust_x, thrust_y;          // the retained soil's load (not a foundation's), N/m
  std::string thrust_height;               // its point of action above the base, m
  std::string base_normal, base_friction;  // the base's forces: rigid ground and foundation, N/m
  std::string lowest_y;                    // world height of the wall polygon's lowest vertex, m
  std::string contact_state;  // which vertices touch the ground: a WallContactState code

  std::vector<std::string> in_order() const {
    return {dx,
            dy,
            tilt,
            vx,
            vy,
            omega,
            thrust_x,
            thrust_y,
            thrust_height,
            base_normal,
            base_friction,
            lowest_y,
            contact_state};
  }
};

// The columns of the scene's wall number `wall` (0: the first). The first wall's are "wall_dx",
// "wall_dy", "wall_tilt", "wall_vx", "wall_vy", "wall_omega", "thrust_x", "thrust_y",
// "thrust_height", "base_normal", "base_friction", "wall_lowest_y", "wall_contact_state"; wall
// k > 0 has every name prefixed with "wall{k+1}_" in place of "wall_" ("wall2_dx",
// "wall2_thrust_x", "wall2_lowest_y", ...), so no two walls share a column.
inline WallColumns wall_columns(std::size_t wall = 0) {
  const std::string motion = wall == 0 ? "wall_" : "wall" + std::to_string(wall + 1) + "_";
  const std::string load = wall == 0 ? "" : motion;
  return {motion + "dx",           motion + "dy",          motion + "tilt",
          motion + "vx",           motion + "vy",          motion + "omega",
          load + "thrust_x",       load + "thrust_y",      load + "thrust_height",
          load + "base_normal",    load + "base_friction", motion + "lowest_y",
          motion + "contact_state"};
}

// Which of the wall polygon's vertices touch the ground, as the wall writes it into its
// contact_state column (a number in the series). Heel and toe are the base's back and front
// corners; the front face runs from the toe to the front-top vertex, the back face from the
// heel to the back-top vertex.
enum class WallContactState : int {
  None = 0,          // no vertex touches the ground
  BaseSticking = 1,  // heel and toe touch and no contact point slides
  BaseSliding = 2,   // heel and toe touch and a contact point slides at the Coulomb limit
  HeelLifted = 3,    // only the toe side touches: the wall rocks on its toe
  ToeLifted = 4,     // only the heel side touches: the wall rocks on its heel
  LyingOnFace = 5,   // toe and front-top touch
  LyingOnBack = 6,   // heel and back-top touch
  OtherContact = 7,  // any other set of touching vertices
};
inline constexpr int kWallContactStateCount = 8;

inline constexpr std::string_view wall_contact_state_name(WallContactState state) {
  switch (state) {
    case WallContactState::None:
      return "no contact";
    case WallContactState::BaseSticking:
      return "base sticking";
    case WallContactState::BaseSliding:
      return "base sliding";
    case WallContactState::HeelLifted:
      return "heel lifted (rocking on its toe)";
    case WallContactState::ToeLifted:
      return "toe lifted (rocking on its heel)";
    case WallContactState::LyingOnFace:
      return "lying on its face";
    case WallContactState::LyingOnBack:
      return "lying on its back";
    case WallContactState::OtherContact:
      return "on another edge or corner";
  }
  return "unknown contact state";
}

// The state a series value stands for; none when the value is no code (NaN, 2.5, -1, 8).
inline std::optional<WallContactState> wall_contact_state_of(double code) {
  if (!(code >= 0.0 && code < kWallContactStateCount) || code != std::floor(code)) {
    return std::nullopt;
  }
  return static_cast<WallContactState>(static_cast<int>(code));
}

}  // namespace sphwall::contract
