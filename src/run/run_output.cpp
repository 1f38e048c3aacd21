#include "run/run_output.hpp"

#include <fmt/format.h>

#include <sstream>

#include "contract/run_folder.hpp"
#include "model/bodies/rigid_wall.hpp"

namespace sphwall {

namespace {

TimeSeries make_series(const TimeLoop& loop) {
  namespace column = contract::column;
  std::vector<SeriesColumn> columns{{column::kTime, "s"},
                                    {column::kStep, "-"},
                                    {column::kTimeStep, "s"},
                                    {column::kGravity, "m/s^2"},
                                    {column::kKineticEnergy, "J/m"},
                                    {column::kMaxSpeed, "m/s"}};
  for (const auto& e : loop.effects()) {
    if (!e.series) continue;
    for (auto& c : e.series->series_columns()) columns.push_back(std::move(c));
  }
  return TimeSeries(std::move(columns));
}

// Every wall's polygon now, so that a frame shows the wall where it stands without its
// particles (contract::wall_outline_field).
std::vector<FieldPolygon> wall_outlines(const TimeLoop& loop) {
  std::vector<FieldPolygon> outlines;
  for (const auto& e : loop.effects()) {
    if (const auto* wall = dynamic_cast<const RigidWall*>(e.effect.get())) {
      outlines.push_back({contract::wall_outline_field(wall->index()), wall->outline()});
    }
  }
  return outlines;
}

}  // namespace

RunOutput::RunOutput(const std::filesystem::path& dir, const Scene& scene, const TimeLoop& loop)
    : dir_(dir),
      scene_(scene),
      gravity_(gravity_schedule(scene)),
      pvd_(dir / contract::kParticles),
      series_(make_series(loop)),
      next_frame_(scene.output_interval),
      next_row_(scene.series_interval),
      next_checkpoint_(scene.checkpoint_interval) {}

void RunOutput::frame(const ParticleSet& p, const TimeLoop& loop) {
  const double t = loop.time();
  health_.observe(t, min_pair_distance_over_dx(p, loop.neighbours(), scene_.dx),
                  loop.last_scan().kinetic_energy, max_displacement(p));
  if (!scene_.write_vtu) return;
  const std::string name = contract::vtu_frame(frames_++);
  write_vtu(dir_ / name, p, t, wall_outlines(loop));
  pvd_.add(t, name);
}

void RunOutput::record(const TimeLoop& loop) {
  const auto& s = loop.last_scan();
  std::vector<double> row{
      loop.time(),      static_cast<double>(loop.steps()),
      loop.last_dt(),   scene_.has_effect("gravity") ? gravity_.at(loop.time()) : 0.0,
      s.kinetic_energy, s.max_speed};
  for (const auto& e : loop.effects()) {
    if (e.series) e.series->append_series(row);
  }
  series_.append(std::move(row));
}

void RunOutput::flush_series() const {
  series_.write_csv(dir_ / contract::kSeriesCsv);
  series_.write_hdf5(dir_ / contract::kSeriesHdf5);
}

bool RunOutput::after_step(const ParticleSet& p, const TimeLoop& loop) {
  const double tiny = 1e-12 * scene_.end_time;
  const double t = loop.time();
  if (t >= next_row_ - tiny) {
    record(loop);
    next_row_ += scene_.series_interval;
  }
  bool framed = false;
  if (t >= next_frame_ - tiny || t >= scene_.end_time - tiny) {
    frame(p, loop);
    flush_series();
    next_frame_ += scene_.output_interval;
    framed = true;
  }
  if (scene_.checkpoint_interval <= 0.0) return framed;
  if (t < next_checkpoint_ - tiny) return false;
  while (next_checkpoint_ <= t + tiny) next_checkpoint_ += scene_.checkpoint_interval;
  return true;
}

void RunOutput::save_state(CheckpointData& out) const {
  out.arrays["output/schedule"] = {static_cast<double>(frames_), next_frame_, next_row_,
                                   next_checkpoint_};
  std::vector<double> times;
  std::string files;
  for (const auto& [t, f] : pvd_.frames()) {
    times.push_back(t);
    files += f + '\n';
  }
  out.arrays["output/pvd_times"] = times;
  out.texts["output/pvd_files"] = files;
  const std::size_t cols = series_.columns().size();
  std::vector<double> rows;
  rows.reserve(series_.rows() * cols);
  for (std::size_t r = 0; r < series_.rows(); ++r) {
    rows.insert(rows.end(), series_.row(r).begin(), series_.row(r).end());
  }
  out.arrays["output/series_shape"] = {static_cast<double>(series_.rows()),
                                       static_cast<double>(cols)};
  out.arrays["output/series"] = std::move(rows);
  out.arrays["output/health"] = {health_.min_pair_distance_over_dx, health_.min_pair_distance_time,
                                 health_.peak_kinetic_energy, health_.final_max_displacement};
}

void RunOutput::restore_state(const CheckpointData& in) {
  const auto& s = in.array("output/schedule", 4);
  frames_ = static_cast<std::size_t>(s[0]);
  next_frame_ = s[1];
  next_row_ = s[2];
  next_checkpoint_ = s[3];
  const auto& times = in.array("output/pvd_times");
  std::istringstream files(in.text("output/pvd_files"));
  std::string file;
  std::vector<std::pair<double, std::string>> frames;
  for (double t : times) {
    if (!std::getline(files, file)) throw CheckpointError("PVD entries are incomplete");
    frames.emplace_back(t, file);
  }
  pvd_.restore(std::move(frames));
  const auto& shape = in.array("output/series_shape", 2);
  const std::size_t cols = series_.columns().size();
  if (shape[1] != static_cast<double>(cols)) {
    throw CheckpointError(
        fmt::format("its time series has {} columns where this scene writes {}", shape[1], cols));
  }
  const std::size_t rows = static_cast<std::size_t>(shape[0]);
  const auto& values = in.array("output/series", rows * cols);
  series_.clear();
  for (std::size_t r = 0; r < rows; ++r) {
    series_.append(std::vector<double>(values.begin() + static_cast<long>(r * cols),
                                       values.begin() + static_cast<long>((r + 1) * cols)));
  }
  const auto& h = in.array("output/health", 4);
  health_.min_pair_distance_over_dx = h[0];
  health_.min_pair_distance_time = h[1];
  health_.peak_kinetic_energy = h[2];
  health_.final_max_displacement = h[3];
}

}  // namespace sphwall
