// One VTU frame split into what the figure draws separately: soil (coloured by speed, with its
// velocities for the arrows), ground (every fixed boundary) and the wall.
#pragma once

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <filesystem>
#include <optional>

namespace sphwall::render {

// Point arrays of `soil`: "speed" (|v|, m/s) and "velocity" (3 components, m/s).
inline constexpr const char* kSpeedArray = "speed";
inline constexpr const char* kVelocityArray = "velocity";

struct ParticleFrame {
  vtkSmartPointer<vtkPolyData> soil;      // kind 0
  vtkSmartPointer<vtkPolyData> ground;    // kind 1, not the wall
  vtkSmartPointer<vtkPolyData> wall;      // kind 1 with the wall's body_id
  double bounds[6] = {0, 0, 0, 0, 0, 0};  // of every particle
};

// Reads `vtu` (fields velocity, kind, body_id); throws InputError when it cannot.
ParticleFrame read_particle_frame(const std::filesystem::path& vtu,
                                  std::optional<int> wall_body_id);

}  // namespace sphwall::render
