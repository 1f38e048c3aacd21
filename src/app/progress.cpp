#include "app/progress.hpp"

#include <fmt/format.h>
#include <unistd.h>

namespace sphwall {

namespace {
std::string clock_text(double seconds) {
  const auto s = static_cast<long>(seconds + 0.5);
  return fmt::format("{:02}:{:02}:{:02}", s / 3600, (s / 60) % 60, s % 60);
}
}  // namespace

Progress::Progress(double end_time, std::FILE* out)
    : end_time_(end_time),
      out_(out),
      terminal_(::isatty(::fileno(out)) != 0),
      start_(std::chrono::steady_clock::now()),
      last_print_(start_) {}

void Progress::update(std::size_t step, double time) {
  const auto now = std::chrono::steady_clock::now();
  const double since = std::chrono::duration<double>(now - last_print_).count();
  const double fraction = time / end_time_;
  const bool due = terminal_ ? since >= 0.5 : (fraction - last_fraction_ >= 0.1 || since >= 30.0);
  if (!due) return;
  last_print_ = now;
  last_fraction_ = fraction;
  print(step, time, false);
}

void Progress::finish(std::size_t step, double time) { print(step, time, true); }

void Progress::print(std::size_t step, double time, bool final_line) {
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double fraction = std::min(1.0, time / end_time_);
  const double eta = fraction > 0.0 ? elapsed * (1.0 - fraction) / fraction : 0.0;
  const std::string line =
      fmt::format("step {:>8}  t = {:.4f} / {:.4f} s  {:5.1f}%  elapsed {}  ETA {}", step, time,
                  end_time_, 100.0 * fraction, clock_text(elapsed), clock_text(eta));
  if (terminal_) {
    fmt::print(out_, "\r{}{}", line, final_line ? "\n" : "");
  } else {
    fmt::print(out_, "{}\n", line);
  }
  std::fflush(out_);
}

}  // namespace sphwall
