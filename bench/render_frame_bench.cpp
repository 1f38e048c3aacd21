// How long the renderer takes for one frame of a run of 40,000 particles at the default
// 1600×900 with velocity arrows: a synthetic VTU frame (a soil block of 37,500 particles
// sliding towards a wall, ground, back boundary and wall, with the wall's outline as the run
// writes it) written once to a temporary folder, then
// - BM_ReadAndRenderFrame: read the VTU, draw it, write the PNG: what `sphwall render` does for
//   each frame;
// - BM_RenderFrame: draw and write an already read frame.
// Times are wall-clock (llvmpipe draws on threads of its own); s_per_frame is the figure.
#include <benchmark/benchmark.h>
#include <unistd.h>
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

#include <cmath>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "contract/run_folder.hpp"
#include "render/frame_plan.hpp"
#include "render/frame_renderer.hpp"
#include "render/particle_frame.hpp"
#include "render/scene_framing.hpp"
#include "render/speed_scale.hpp"

namespace {

namespace fs = std::filesystem;
using namespace sphwall::render;

constexpr double kDx = 0.05;  // m
constexpr int kWallBodyId = 3;
constexpr ImageSize kImage{1600, 900};

// Appends a rectangle of `columns` × `rows` particles from (x0, y0), kind and body as given.
struct FrameBuilder {
  vtkNew<vtkPoints> points;
  vtkNew<vtkDoubleArray> velocity;
  vtkNew<vtkIntArray> kind;
  vtkNew<vtkIntArray> body_id;
  std::vector<std::pair<double, double>> outline;  // the wall's polygon (m)

  FrameBuilder() {
    points->SetDataTypeToDouble();
    velocity->SetName("velocity");
    velocity->SetNumberOfComponents(3);
    kind->SetName("kind");
    body_id->SetName("body_id");
  }

  void add_block(double x0, double y0, int columns, int rows, int particle_kind, int body) {
    for (int j = 0; j < rows; ++j) {
      for (int i = 0; i < columns; ++i) {
        const double x = x0 + (i + 0.5) * kDx, y = y0 + (j + 0.5) * kDx;
        points->InsertNextPoint(x, y, 0.0);
        double v[3] = {0.0, 0.0, 0.0};
        if (particle_kind == 0) {
          // A slip towards the wall: fastest at the top of the block near its front.
          const double s = (i + 0.5) / columns, h = (j + 0.5) / rows;
          v[0] = 0.3 * s * h;
          v[1] = -0.15 * s * s;
        }
        velocity->InsertNextTuple(v);
        kind->InsertNextValue(particle_kind);
        body_id->InsertNextValue(body);
      }
    }
  }

  void write(const fs::path& vtu) {
    vtkNew<vtkUnstructuredGrid> grid;
    grid->SetPoints(points);
    vtkNew<vtkCellArray> cells;
    for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i) cells->InsertNextCell(1, &i);
    grid->SetCells(VTK_VERTEX, cells);
    grid->GetPointData()->AddArray(velocity);
    grid->GetPointData()->AddArray(kind);
    grid->GetPointData()->AddArray(body_id);
    vtkNew<vtkDoubleArray> wall;
    wall->SetName(sphwall::contract::wall_outline_field().c_str());
    wall->SetNumberOfComponents(3);
    for (const auto& [x, y] : outline) wall->InsertNextTuple3(x, y, 0.0);
    grid->GetFieldData()->AddArray(wall);
    vtkNew<vtkXMLUnstructuredGridWriter> writer;
    writer->SetFileName(vtu.c_str());
    writer->SetInputData(grid);
    writer->SetDataModeToAppended();
    vtkNew<vtkZLibDataCompressor> compressor;
    writer->SetCompressor(compressor);
    writer->Write();
  }
};

// 37,500 soil, 1,460 ground, 640 back boundary and 400 wall particles: 40,000.
fs::path write_synthetic_frame(const fs::path& folder) {
  FrameBuilder b;
  b.add_block(0.0, 0.0, 250, 150, 0, 0);           // soil, 12.5 m × 7.5 m
  b.add_block(-0.2, 0.0, 4, 160, 1, 1);            // back boundary
  b.add_block(-0.2, -0.2, 365, 4, 1, 2);           // ground
  b.add_block(12.5, 0.0, 20, 20, 1, kWallBodyId);  // wall, 1 m × 1 m
  b.outline = {{12.5, 0.0}, {13.5, 0.0}, {13.5, 1.0}, {12.5, 1.0}};
  const fs::path vtu = folder / "particles_000000.vtu";
  b.write(vtu);
  return vtu;
}

// A temporary folder for the frame and the PNGs, removed afterwards.
struct ScratchFolder {
  fs::path path =
      fs::temp_directory_path() / ("sphwall_render_bench_" + std::to_string(::getpid()));
  ScratchFolder() { fs::create_directories(path); }
  ~ScratchFolder() {
    std::error_code ignored;
    fs::remove_all(path, ignored);
  }
};

FrameStyle style_for(const ParticleFrame& frame) {
  FramePlan plan;
  plan.size = kImage;
  plan.framing = frame_scene(frame.bounds, kImage, ImageMargins{});
  plan.dx = kDx;
  plan.run_peak_speed = robust_peak_speed(frame.soil);
  plan.field_peak[0] = plan.run_peak_speed;
  return frame_style(plan, kFields[0], ArrowScale{});
}

void report_seconds_per_frame(benchmark::State& state) {
  state.counters["s_per_frame"] =
      benchmark::Counter(static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_ReadAndRenderFrame(benchmark::State& state) {
  const ScratchFolder scratch;
  const fs::path vtu = write_synthetic_frame(scratch.path);
  FrameRenderer renderer(style_for(read_particle_frame(vtu, kWallBodyId)));
  const fs::path png = scratch.path / "frame.png";
  for (auto _ : state) {
    const ParticleFrame frame = read_particle_frame(vtu, kWallBodyId);
    renderer.render(frame, 1.0, png);
  }
  report_seconds_per_frame(state);
}

void BM_RenderFrame(benchmark::State& state) {
  const ScratchFolder scratch;
  const ParticleFrame frame = read_particle_frame(write_synthetic_frame(scratch.path), kWallBodyId);
  FrameRenderer renderer(style_for(frame));
  const fs::path png = scratch.path / "frame.png";
  for (auto _ : state) {
    // As if new: the mappers upload the particles again, as they do for every frame of a run.
    frame.soil->Modified();
    frame.ground->Modified();
    frame.wall->Modified();  // (drawn as its outline)
    renderer.render(frame, 1.0, png);
  }
  report_seconds_per_frame(state);
}

}  // namespace

BENCHMARK(BM_ReadAndRenderFrame)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);
BENCHMARK(BM_RenderFrame)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);

BENCHMARK_MAIN();
