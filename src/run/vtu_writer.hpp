// VTK XML unstructured grid (binary, zlib-compressed) of all particles as vertex cells, and
// the ParaView collection (.pvd) that lists the frames with their times.
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "core/particles.hpp"

namespace sphwall {

// A polygon written as field data of a frame: its name and its vertices (m), e.g. a wall's
// outline at the frame's time (contract::wall_outline_field).
struct FieldPolygon {
  std::string name;
  std::vector<Vec2> vertices;
};

void write_vtu(const std::filesystem::path& path, const ParticleSet& particles, double time,
               const std::vector<FieldPolygon>& polygons = {});

class PvdCollection {
 public:
  explicit PvdCollection(std::filesystem::path path) : path_(std::move(path)) {}
  // Adds a frame (file relative to the .pvd's folder) and rewrites the collection.
  void add(double time, const std::string& relative_file);
  const std::vector<std::pair<double, std::string>>& frames() const { return frames_; }
  // The entries of a collection already written (restart); the file is rewritten at the next add.
  void restore(std::vector<std::pair<double, std::string>> frames) { frames_ = std::move(frames); }

 private:
  std::filesystem::path path_;
  std::vector<std::pair<double, std::string>> frames_;
};

}  // namespace sphwall
