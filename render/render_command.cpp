#include "render/render_command.hpp"

#include <fmt/format.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <vector>

#include "contract/run_folder.hpp"
#include "render/animation.hpp"
#include "render/critical_surfaces.hpp"
#include "render/factor_plot.hpp"
#include "render/frame_progress.hpp"
#include "render/frame_renderer.hpp"
#include "render/input_error.hpp"
#include "render/key_frame_output.hpp"
#include "render/key_frames.hpp"
#include "render/limit_equilibrium_info.hpp"
#include "render/particle_frame.hpp"
#include "render/pvd_collection.hpp"
#include "render/run_info.hpp"
#include "render/scene_framing.hpp"
#include "render/series_plots.hpp"
#include "render/series_table.hpp"
#include "render/speed_scale.hpp"
#include "render/webm_writer.hpp"

namespace sphwall::render {

namespace {

// Without summary.json's dx: the spacing of soil particles filling their bounding box.
double estimate_spacing(const ParticleFrame& frame) {
  double b[6];
  frame.soil->GetBounds(b);
  const auto n = static_cast<double>(std::max<vtkIdType>(1, frame.soil->GetNumberOfPoints()));
  const double area = (b[1] - b[0]) * (b[3] - b[2]);
  return area > 0.0 ? std::sqrt(area / n) : 0.0;
}

// Everything fixed over the frames: read once from the whole run before any frame is drawn.
FrameStyle plan_frames(const std::vector<FrameEntry>& frames, const RunInfo& info, ImageSize size) {
  std::vector<double> peaks;
  FrameStyle style;
  style.size = size;
  style.time_decimals = time_label_decimals(frames);
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const ParticleFrame frame = read_particle_frame(frames[k].file, info.wall_body_id);
    peaks.push_back(robust_peak_speed(frame.soil));
    if (k == 0) {
      style.framing = frame_scene(frame.bounds, size, ImageMargins{});
      style.dx = info.dx.value_or(estimate_spacing(frame));
    }
  }
  style.speed = speed_scale(peaks);
  return style;
}

// Returns the figures written, one per frame.
std::vector<std::filesystem::path> render_frames(const std::vector<FrameEntry>& frames,
                                                 const RunInfo& info, const FrameStyle& style,
                                                 const std::filesystem::path& folder) {
  std::filesystem::create_directories(folder);
  FrameRenderer renderer(style);
  FrameProgress progress(frames.size(), stderr);
  std::vector<std::filesystem::path> pngs;
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const ParticleFrame frame = read_particle_frame(frames[k].file, info.wall_body_id);
    pngs.push_back(folder / contract::frame_image(k));
    renderer.render(frame, frames[k].time, pngs.back());
    progress.frame_done(k + 1);
  }
  const double seconds = progress.elapsed_seconds();
  fmt::print(stderr, "{} frame{} ({}x{}) in {:.1f} s, {:.2f} s a frame: {}\n", frames.size(),
             frames.size() == 1 ? "" : "s", style.size.width, style.size.height, seconds,
             seconds / static_cast<double>(frames.size()), folder.string());
  return pngs;
}

// Every frame at a rate from the frames' mean interval (animation.hpp).
void write_run_animation(const std::vector<FrameEntry>& frames,
                         const std::vector<std::filesystem::path>& pngs, ImageSize size,
                         MovieFormat format, const std::filesystem::path& movie) {
  const double span = frames.back().time - frames.front().time;
  const double interval = frames.size() > 1 ? span / static_cast<double>(frames.size() - 1) : 0.0;
  const int rate = animation_frame_rate(frames.size(), interval);
  const auto start = std::chrono::steady_clock::now();
  write_animation(pngs, rate, movie, format, stderr);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  fmt::print(stderr,
             "animation, {} frame{} at {} a second ({:.1f} s) encoded in {:.1f} s, "
             "{:.3f} s a frame: {}\n",
             pngs.size(), pngs.size() == 1 ? "" : "s", rate,
             static_cast<double>(pngs.size()) / rate, seconds,
             seconds / static_cast<double>(pngs.size()), movie.string());
  const ImageSize even = even_movie_size(size);
  if (format == MovieFormat::webm && (even.width != size.width || even.height != size.height)) {
    fmt::print(stderr, "  frames of {}x{} padded to {}x{} (VP9's 4:2:0 needs even sizes)\n",
               size.width, size.height, even.width, even.height);
  }
}
}  // namespace

int render_command(const RenderOptions& options) {
  const auto size = parse_image_size(options.size);
  if (!size) {
    fmt::print(stderr, "error: --size '{}': give width x height in pixels, e.g. 1600x900\n",
               options.size);
    return contract::kBadInput;
  }
  const auto movie = parse_movie_format(options.movie);
  if (!movie) {
    fmt::print(stderr, "error: --movie '{}': give webm (VP9, plays in browsers) or ogv (Theora)\n",
               options.movie);
    return contract::kBadInput;
  }
  std::optional<std::array<double, kKeyFrameCount>> key_times;
  if (!options.key_frames.empty()) {
    key_times = parse_key_frame_times(options.key_frames);
    if (!key_times) {
      fmt::print(stderr,
                 "error: --key-frames '{}': give four times in seconds, e.g. 0,0.2,0.7,0.84\n",
                 options.key_frames);
      return contract::kBadInput;
    }
  }
  try {
    const std::filesystem::path& out = options.output;
    if (!std::filesystem::is_directory(out)) {
      throw InputError(out.string() + " is not a folder");
    }
    const std::vector<FrameEntry> frames = read_pvd(out / contract::kParticles);
    const RunInfo info = read_run_info(out / contract::kSummary);
    const LimitEquilibriumInfo limit_equilibrium = read_limit_equilibrium(out / contract::kSummary);
    if (frames.empty()) {
      fmt::print(stderr, "{}: no frames listed\n", (out / contract::kParticles).string());
    } else {
      const FrameStyle style = plan_frames(frames, info, *size);
      const auto pngs = render_frames(frames, info, style, out / contract::kFramesFolder);
      write_key_frames(choose_key_frames(frames, key_times), pngs, style.time_decimals,
                       out / contract::kFramesFolder);
      write_run_animation(frames, pngs, style.size, *movie, out / movie_file(*movie));
      const ParticleFrame first = read_particle_frame(frames.front().file, info.wall_body_id);
      if (write_critical_surfaces(limit_equilibrium, first, frames.front().time, style,
                                  out / contract::kFramesFolder)) {
        fmt::print(stderr, "critical wedge and slip surfaces over the first frame: {}\n",
                   (out / contract::kFramesFolder / contract::kCriticalSurfacesImage).string());
      }
    }
    if (const auto plot = write_factor_plot(limit_equilibrium, out / contract::kPlotsFolder)) {
      fmt::print(stderr, "factors of safety against g: {}\n", plot->string());
    }

    const auto csv = out / contract::kSeriesCsv;
    if (!std::filesystem::is_regular_file(csv)) {
      fmt::print(stderr, "{}: not found, no plots\n", csv.string());
      return contract::kOk;
    }
    const auto plots =
        write_series_plots(SeriesTable::read_csv(csv), info, out / contract::kPlotsFolder);
    fmt::print(stderr, "{} plot{}: {}\n", plots.size(), plots.size() == 1 ? "" : "s",
               (out / contract::kPlotsFolder).string());
  } catch (const InputError& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return contract::kBadInput;
  }
  return contract::kOk;
}

}  // namespace sphwall::render
