#include "render/animation.hpp"

#include <vtkNew.h>
#include <vtkOggTheoraWriter.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "render/partial_file.hpp"
#include "render/png_file.hpp"

namespace sphwall::render {

namespace {
constexpr double kShortest = 5.0;  // s of movie
constexpr double kLongest = 20.0;
constexpr int kSlowestRate = 1;  // frames a second
constexpr int kFastestRate = 30;
}  // namespace

int animation_frame_rate(std::size_t count, double interval) {
  if (count < 2 || !(interval > 0.0)) return kSlowestRate;
  const double frames = static_cast<double>(count);
  const double real_time = frames * interval;  // s, each frame shown for one interval
  const double length = std::clamp(real_time, kShortest, kLongest);
  const auto rate = static_cast<int>(std::lround(frames / length));
  return std::clamp(rate, kSlowestRate, kFastestRate);
}

void write_animation(const std::vector<std::filesystem::path>& pngs, int rate,
                     const std::filesystem::path& ogv) {
  if (pngs.empty()) return;
  PartialFile partial(ogv);
  vtkNew<vtkOggTheoraWriter> writer;
  writer->SetFileName(partial.path().c_str());
  writer->SetRate(rate);
  writer->SetQuality(2);    // the best: sharp particle edges and text
  writer->SubsamplingOn();  // 4:2:0 chroma, the most widely decoded Theora format
  bool started = false;
  for (const auto& png : pngs) {
    writer->SetInputData(as_rgb(read_png(png)));
    if (!started) {
      writer->Start();  // takes the frame size from the first input
      started = true;
    }
    writer->Write();
    if (writer->GetError() != 0) break;
  }
  writer->End();
  if (writer->GetError() != 0) {
    throw std::runtime_error("cannot encode " + ogv.string() + ": " +
                             vtkGenericMovieWriter::GetStringFromErrorCode(writer->GetError()));
  }
  partial.commit();
}

}  // namespace sphwall::render
