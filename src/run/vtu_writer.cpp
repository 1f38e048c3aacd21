#include "run/vtu_writer.hpp"

#include <fmt/format.h>
#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridWriter.h>
#include <vtkZLibDataCompressor.h>

#include <stdexcept>

#include "core/atomic_file.hpp"
#include "run/particle_fields.hpp"

namespace sphwall {

void write_vtu(const std::filesystem::path& path, const ParticleSet& p, double time,
               const std::vector<FieldPolygon>& polygons) {
  const auto n = static_cast<vtkIdType>(p.size());
  // Point k is particle id k, wherever the solver stores it now.
  const std::vector<std::size_t> slot = p.slots_by_id();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  for (vtkIdType k = 0; k < n; ++k) {
    const Vec2& x = p.position[slot[k]];
    points->SetPoint(k, x.x(), x.y(), 0.0);
  }

  vtkNew<vtkUnstructuredGrid> grid;
  grid->SetPoints(points);
  vtkNew<vtkCellArray> cells;
  for (vtkIdType i = 0; i < n; ++i) cells->InsertNextCell(1, &i);
  grid->SetCells(VTK_VERTEX, cells);

  double value[6];
  for (const auto& field : particle_fields(p)) {
    vtkSmartPointer<vtkDataArray> array;
    if (field.integer) {
      array = vtkSmartPointer<vtkIntArray>::New();
    } else {
      array = vtkSmartPointer<vtkDoubleArray>::New();
    }
    array->SetName(field.name.c_str());
    array->SetNumberOfComponents(field.components);
    array->SetNumberOfTuples(n);
    for (vtkIdType k = 0; k < n; ++k) {
      field.get(slot[k], value);
      array->SetTuple(k, value);
    }
    grid->GetPointData()->AddArray(array);
  }
  vtkNew<vtkDoubleArray> time_array;
  time_array->SetName("TimeValue");
  time_array->InsertNextValue(time);
  grid->GetFieldData()->AddArray(time_array);
  for (const auto& polygon : polygons) {
    vtkNew<vtkDoubleArray> vertices;
    vertices->SetName(polygon.name.c_str());
    vertices->SetNumberOfComponents(3);
    for (const Vec2& v : polygon.vertices) vertices->InsertNextTuple3(v.x(), v.y(), 0.0);
    grid->GetFieldData()->AddArray(vertices);
  }

  write_atomically(path, [&](const std::filesystem::path& tmp) {
    vtkNew<vtkXMLUnstructuredGridWriter> writer;
    writer->SetFileName(tmp.c_str());
    writer->SetInputData(grid);
    writer->SetDataModeToAppended();
    writer->EncodeAppendedDataOff();
    vtkNew<vtkZLibDataCompressor> compressor;
    compressor->SetCompressionLevel(1);
    writer->SetCompressor(compressor);
    if (writer->Write() != 1) throw std::runtime_error("VTK could not write " + tmp.string());
  });
}

void PvdCollection::add(double time, const std::string& relative_file) {
  frames_.emplace_back(time, relative_file);
  std::string xml =
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      "  <Collection>\n";
  for (const auto& [t, file] : frames_) {
    xml += fmt::format("    <DataSet timestep=\"{:.9g}\" group=\"\" part=\"0\" file=\"{}\"/>\n", t,
                       file);
  }
  xml += "  </Collection>\n</VTKFile>\n";
  write_text_atomically(path_, xml);
}

}  // namespace sphwall
