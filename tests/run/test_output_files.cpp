// The output folder contract: VTU/PVD read back with VTK's own readers, the HDF5 and CSV series,
// summary.json and scene.resolved.toml.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "config/parameters.hpp"
#include "contract/run_folder.hpp"
#include "core/time_series.hpp"
#include "model/scene_loader.hpp"
#include "model/scene_parameters.hpp"
#include "run/particle_fields.hpp"
#include "run/vtu_writer.hpp"
#include "run_command.hpp"

namespace sphwall {
namespace {

namespace keys = contract::summary;
namespace fs = std::filesystem;

ParticleSet sample_particles() {
  ParticleSet p;
  for (int i = 0; i < 5; ++i) p.add_soil({0.1 * i, 0.2}, 2.0, 2000.0 + i, 0, 0, 50.0);
  p.add_boundary({0.0, -0.05}, 2.0, 2000.0, 1, {0.0, 1.0}, 0.05, Mat2::Identity(),
                 SlipCondition::NoSlip);
  for (int i = 0; i < 5; ++i) {
    p.velocity[i] = Vec2(0.5 * i, -1.0);
    p.position[i] += Vec2(0.001 * i, -0.002);
    p.stress[i].plane << -100.0 * i, 7.0, 7.0, -300.0;
    p.stress[i].zz = -50.0;
  }
  return p;
}

TEST(VtuOutput, ReadsBackWithVtkReader) {
  const ParticleSet p = sample_particles();
  const fs::path dir = testing::scratch_dir("vtu_roundtrip");
  fs::create_directories(dir);
  write_vtu(dir / "frame.vtu", p, 0.25);

  vtkNew<vtkXMLUnstructuredGridReader> reader;
  reader->SetFileName((dir / "frame.vtu").c_str());
  reader->Update();
  vtkUnstructuredGrid* grid = reader->GetOutput();
  ASSERT_EQ(grid->GetNumberOfPoints(), static_cast<vtkIdType>(p.size()));
  EXPECT_EQ(grid->GetNumberOfCells(), static_cast<vtkIdType>(p.size()));
  for (const auto& field : particle_fields(p)) {
    vtkDataArray* a = grid->GetPointData()->GetArray(field.name.c_str());
    ASSERT_NE(a, nullptr) << field.name;
    EXPECT_EQ(a->GetNumberOfComponents(), field.components) << field.name;
    double expected[6];
    for (std::size_t i = 0; i < p.size(); ++i) {
      field.get(i, expected);
      for (int c = 0; c < field.components; ++c) {
        EXPECT_DOUBLE_EQ(a->GetComponent(static_cast<vtkIdType>(i), c), expected[c])
            << field.name << "[" << i << "][" << c << "]";
      }
    }
  }
  double x[3];
  grid->GetPoint(3, x);
  EXPECT_DOUBLE_EQ(x[0], 0.303);
  EXPECT_DOUBLE_EQ(x[1], 0.198);
  EXPECT_DOUBLE_EQ(grid->GetPointData()->GetArray("stress")->GetComponent(2, 0), -200.0);
  EXPECT_DOUBLE_EQ(grid->GetPointData()->GetArray("stress")->GetComponent(2, 2), -50.0);
  EXPECT_DOUBLE_EQ(grid->GetPointData()->GetArray("stress")->GetComponent(2, 3), 7.0);
  EXPECT_DOUBLE_EQ(grid->GetPointData()->GetArray("body_id")->GetComponent(5, 0), 1.0);
  EXPECT_DOUBLE_EQ(grid->GetFieldData()->GetArray("TimeValue")->GetComponent(0, 0), 0.25);
  // No temporary file is left beside the frame.
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 1u);
}

// A wall's outline rides along as field data, one (x, y, 0) tuple a vertex, as written.
TEST(VtuOutput, WallOutlineIsFieldData) {
  const fs::path dir = testing::scratch_dir("vtu_outline");
  fs::create_directories(dir);
  const std::vector<Vec2> square{{0.0, 0.0}, {0.4, 0.0}, {0.4, 0.3}, {0.0, 0.3}};
  write_vtu(dir / "frame.vtu", sample_particles(), 0.5, {{contract::wall_outline_field(), square}});
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  reader->SetFileName((dir / "frame.vtu").c_str());
  reader->Update();
  vtkDataArray* outline =
      reader->GetOutput()->GetFieldData()->GetArray(contract::wall_outline_field().c_str());
  ASSERT_NE(outline, nullptr);
  ASSERT_EQ(outline->GetNumberOfTuples(), 4);
  ASSERT_EQ(outline->GetNumberOfComponents(), 3);
  for (vtkIdType k = 0; k < 4; ++k) {
    EXPECT_DOUBLE_EQ(outline->GetComponent(k, 0), square[k].x());
    EXPECT_DOUBLE_EQ(outline->GetComponent(k, 1), square[k].y());
  }
}

TEST(TimeSeriesOutput, Hdf5AndCsvHoldTheRows) {
  TimeSeries s({{"t", "s"}, {"energy", "J/m"}});
  s.append({0.0, 1.5});
  s.append({0.1, 2.5});
  const fs::path dir = testing::scratch_dir("series_roundtrip");
  fs::create_directories(dir);
  s.write_csv(dir / contract::kSeriesCsv);
  s.write_hdf5(dir / contract::kSeriesHdf5);

  std::ifstream csv(dir / contract::kSeriesCsv);
  std::stringstream text;
  text << csv.rdbuf();
  EXPECT_EQ(text.str(), "t[s],energy[J/m]\n0,1.5\n0.1,2.5\n");

  const hid_t file = H5Fopen((dir / contract::kSeriesHdf5).c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  const hid_t set = H5Dopen2(file, "/series/energy", H5P_DEFAULT);
  ASSERT_GE(set, 0);
  double values[2] = {0, 0};
  ASSERT_GE(H5Dread(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values), 0);
  EXPECT_DOUBLE_EQ(values[0], 1.5);
  EXPECT_DOUBLE_EQ(values[1], 2.5);
  H5Dclose(set);
  H5Fclose(file);
}

// A real run: every file of the output contract exists, the PVD lists every VTU, and each VTU
// read back has the run's particle count.
TEST(RunOutput, FolderHoldsTheContract) {
  const auto scene = testing::source_dir() / "tests" / "scenes" / "tiny_block.toml";
  const auto out = testing::scratch_dir("run_contract");
  const auto result = testing::run_sphwall("run " + scene.string() + " -o " + out.string());
  ASSERT_EQ(result.exit_code, contract::kOk) << result.output;
  for (const char* f : {contract::kResolvedScene, contract::kSummary, contract::kParticles,
                        contract::kSeriesCsv, contract::kSeriesHdf5}) {
    EXPECT_TRUE(fs::exists(out / f)) << f;
  }
  std::ifstream in(out / contract::kSummary);
  const auto summary = nlohmann::json::parse(in);
  EXPECT_EQ(summary[keys::kStatus], keys::status::kCompleted);
  EXPECT_GT(summary[keys::kParticleStepsPerSecond].get<double>(), 0.0);
  EXPECT_GT(summary[keys::kSteps].get<int>(), 0);
  const int total = summary[keys::kParticles]["total"];
  EXPECT_EQ(summary[keys::kFrames], 3);  // t = 0, 0.005, 0.01

  std::ifstream pvd(out / contract::kParticles);
  std::stringstream xml;
  xml << pvd.rdbuf();
  int frames = 0;
  for (std::size_t at = xml.str().find("file=\""); at != std::string::npos;
       at = xml.str().find("file=\"", at + 1)) {
    const std::size_t end = xml.str().find('"', at + 6);
    const std::string file = xml.str().substr(at + 6, end - at - 6);
    vtkNew<vtkXMLUnstructuredGridReader> reader;
    reader->SetFileName((out / file).c_str());
    reader->Update();
    EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), total) << file;
    ++frames;
  }
  EXPECT_EQ(frames, 3);
  EXPECT_NE(xml.str().find("timestep=\"0.01\""), std::string::npos) << xml.str();

  // The resolved scene is itself a valid scene that resolves to the same values.
  const ParameterTable params = scene_parameter_table();
  const Scene again = load_scene(out / contract::kResolvedScene, {}, params);
  EXPECT_DOUBLE_EQ(again.dx, 0.02);
  EXPECT_DOUBLE_EQ(again.h_over_dx, 1.3);
  EXPECT_EQ(again.kernel, "cubic_spline");
}

}  // namespace
}  // namespace sphwall
