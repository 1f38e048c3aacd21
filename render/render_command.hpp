// `sphwall render OUT`: figures of a finished (or interrupted) run, drawn from its output
// folder alone: OUT/frames/frame_NNNNNN.png for every frame of OUT/particles.pvd and the
// time-series plots of OUT/series.csv in OUT/plots/. Needs no display.
#pragma once

#include <filesystem>
#include <string>

namespace sphwall::render {

struct RenderOptions {
  std::filesystem::path output;   // the run's output folder
  std::string size = "1600x900";  // of the frames, "WxH" in pixels
};

// Exit code as the other commands: 0 done, 2 bad input (no such run folder, unreadable files,
// a malformed size). Other failures throw.
int render_command(const RenderOptions& options);

}  // namespace sphwall::render
