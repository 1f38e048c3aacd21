// Progress of long work: an updating line (step, simulated time, ETA) on a terminal, plain
// periodic lines otherwise.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdio>

namespace sphwall {

class Progress {
 public:
  Progress(double end_time, std::FILE* out);
  void update(std::size_t step, double time);
  void finish(std::size_t step, double time);

 private:
  void print(std::size_t step, double time, bool final_line);
  double end_time_;
  std::FILE* out_;
  bool terminal_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_print_;
  double last_fraction_ = 0.0;
};

}  // namespace sphwall
