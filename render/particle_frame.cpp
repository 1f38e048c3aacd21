#include "render/particle_frame.hpp"

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <cmath>
#include <string>

#include "render/input_error.hpp"

namespace sphwall::render {

namespace {

// Points with one vertex cell each, so that a mapper draws them.
class PointCloudBuilder {
 public:
  explicit PointCloudBuilder(bool with_velocity) {
    if (with_velocity) {
      speed_ = vtkSmartPointer<vtkDoubleArray>::New();
      speed_->SetName(kSpeedArray);
      velocity_ = vtkSmartPointer<vtkDoubleArray>::New();
      velocity_->SetName(kVelocityArray);
      velocity_->SetNumberOfComponents(3);
    }
  }
  void add(const double position[3], const double velocity[3]) {
    const vtkIdType id = points_->InsertNextPoint(position);
    vertices_->InsertNextCell(1, &id);
    if (speed_) {
      speed_->InsertNextValue(std::hypot(velocity[0], velocity[1], velocity[2]));
      velocity_->InsertNextTuple(velocity);
    }
  }
  vtkSmartPointer<vtkPolyData> build() {
    auto cloud = vtkSmartPointer<vtkPolyData>::New();
    cloud->SetPoints(points_);
    cloud->SetVerts(vertices_);
    if (speed_) {
      cloud->GetPointData()->AddArray(velocity_);
      cloud->GetPointData()->SetScalars(speed_);
    }
    return cloud;
  }

 private:
  vtkNew<vtkPoints> points_;
  vtkNew<vtkCellArray> vertices_;
  vtkSmartPointer<vtkDoubleArray> speed_;
  vtkSmartPointer<vtkDoubleArray> velocity_;
};

vtkDataArray* required_array(vtkUnstructuredGrid* grid, const char* name,
                             const std::filesystem::path& vtu) {
  vtkDataArray* array = grid->GetPointData()->GetArray(name);
  if (!array) throw InputError(vtu.string() + " has no point field '" + name + "'");
  return array;
}

}  // namespace

ParticleFrame read_particle_frame(const std::filesystem::path& vtu,
                                  std::optional<int> wall_body_id) {
  if (!std::filesystem::is_regular_file(vtu)) {
    throw InputError(vtu.string() + " not found (listed in particles.pvd)");
  }
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  reader->SetFileName(vtu.c_str());
  reader->Update();
  vtkUnstructuredGrid* grid = reader->GetOutput();
  if (!grid || grid->GetNumberOfPoints() == 0) {
    throw InputError(vtu.string() + " holds no particles or cannot be read");
  }
  vtkDataArray* velocity = required_array(grid, "velocity", vtu);
  vtkDataArray* kind = required_array(grid, "kind", vtu);
  vtkDataArray* body_id = required_array(grid, "body_id", vtu);

  PointCloudBuilder soil(true), ground(false), wall(false);
  double position[3], v[3];
  for (vtkIdType i = 0; i < grid->GetNumberOfPoints(); ++i) {
    grid->GetPoint(i, position);
    velocity->GetTuple(i, v);
    const bool is_soil = kind->GetTuple1(i) == 0.0;
    const bool is_wall =
        !is_soil && wall_body_id && static_cast<int>(body_id->GetTuple1(i)) == *wall_body_id;
    (is_soil ? soil : is_wall ? wall : ground).add(position, v);
  }
  ParticleFrame frame{soil.build(), ground.build(), wall.build()};
  grid->GetBounds(frame.bounds);
  return frame;
}

}  // namespace sphwall::render
