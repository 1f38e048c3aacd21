// The run as a movie: every frame's PNG, in order, encoded as Ogg Theora (OUT/animation.ogv),
// which browsers play without plug-ins.
#pragma once

#include <cstddef>
#include <filesystem>
#include <vector>

namespace sphwall::render {

// Frames a second for `count` frames `interval` s (simulated) apart: real time when that makes
// the movie last 5 to 20 s, otherwise faster or slower to the nearest end of that range; always
// within 1 to 30 frames a second (so very short or very long runs can fall outside it).
int animation_frame_rate(std::size_t count, double interval);

// Encodes `pngs` (all of the same size) at `rate` frames a second into `ogv`, written under a
// temporary name and renamed. Throws InputError for a frame that cannot be read,
// std::runtime_error when the encoder fails.
void write_animation(const std::vector<std::filesystem::path>& pngs, int rate,
                     const std::filesystem::path& ogv);

}  // namespace sphwall::render
