// What FFmpeg's own tools (Debian's `ffmpeg` package: ffprobe, ffmpeg) read in a movie the
// renderer wrote: container, codec, size, frame count and rate, and a frame decoded back to
// PNG. An independent reader: these tools share no code path with the encoder's settings.
#pragma once

#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

namespace sphwall::testing {

struct MovieFacts {
  std::string container;  // ffprobe's format_name, "matroska,webm" for WebM
  std::string codec;      // "vp9"
  std::string pixel_format;
  int width = 0;
  int height = 0;
  int frames = 0;          // counted by decoding every frame
  std::string frame_rate;  // avg_frame_rate, from the frame duration the file states: "12/1"
  double duration = 0.0;   // s
};

inline std::string command_output(const std::string& command) {
  std::string out;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return out;
  char buffer[4096];
  while (std::fgets(buffer, sizeof buffer, pipe)) out += buffer;
  pclose(pipe);
  return out;
}

inline bool have_program(const std::string& name) {
  return std::system(("command -v " + name + " >/dev/null 2>&1").c_str()) == 0;
}

// nullopt when ffprobe cannot read `movie`.
inline std::optional<MovieFacts> probe_movie(const std::filesystem::path& movie) {
  const std::string json = command_output(
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "format=format_name,duration:stream=codec_name,pix_fmt,width,height,avg_frame_rate,"
      "nb_read_frames -of json '" +
      movie.string() + "' 2>/dev/null");
  const auto parsed = nlohmann::json::parse(json, nullptr, false);
  if (parsed.is_discarded() || !parsed.contains("streams") || parsed["streams"].empty()) {
    return std::nullopt;
  }
  const auto& stream = parsed["streams"][0];
  MovieFacts facts;
  facts.container = parsed["format"].value("format_name", "");
  facts.duration = std::stod(parsed["format"].value("duration", "0"));
  facts.codec = stream.value("codec_name", "");
  facts.pixel_format = stream.value("pix_fmt", "");
  facts.width = stream.value("width", 0);
  facts.height = stream.value("height", 0);
  facts.frames = std::stoi(stream.value("nb_read_frames", "0"));
  facts.frame_rate = stream.value("avg_frame_rate", "");
  return facts;
}

// Decodes the first frame of `movie` into `png` with ffmpeg; false when it cannot.
inline bool decode_first_frame(const std::filesystem::path& movie,
                               const std::filesystem::path& png) {
  const std::string command = "ffmpeg -v error -y -i '" + movie.string() + "' -frames:v 1 '" +
                              png.string() + "' >/dev/null 2>&1";
  return std::system(command.c_str()) == 0 && std::filesystem::exists(png);
}

}  // namespace sphwall::testing
