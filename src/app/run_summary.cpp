#include "app/run_summary.hpp"

#include <ctime>

#include "validation/column_collapse.hpp"
#include "validation/geostatic_column.hpp"
#include "version.hpp"

namespace sphwall {

namespace {
std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}
}  // namespace

RunSummary::RunSummary(const Scene& scene, const ParticleSet& particles, const Bodies& bodies)
    : scene_(scene), particles_(particles) {
  json_["status"] = "completed";
  json_["version"] = kVersion;
  json_["git_sha"] = kGitSha;
  json_["date"] = utc_now();
  json_["title"] = scene.title;
  json_["scene"] = scene.source.string();
  json_["particles"] = {{"soil", particles.soil_count()},
                        {"boundary", particles.boundary_count()},
                        {"total", particles.size()}};
  json_["bodies"] = bodies.names;
  json_["dx"] = scene.dx;
  json_["smoothing_length"] = scene.smoothing_length();
  json_["kernel"] = scene.kernel;
}

void RunSummary::set_failure(const std::string& message) {
  json_["status"] = "numerical_failure";
  json_["failure"] = message;
}

void RunSummary::set_timing(const TimeLoop& loop, double loop_seconds, double wall_seconds,
                            int threads) {
  json_["steps"] = loop.steps();
  json_["simulated_time"] = loop.time();
  json_["wall_seconds"] = wall_seconds;
  json_["loop_seconds"] = loop_seconds;
  json_["threads"] = threads;
  // Throughput: soil particles × time steps ÷ wall seconds of the step loop.
  json_["particle_steps_per_second"] =
      loop_seconds > 0.0
          ? static_cast<double>(particles_.soil_count()) * static_cast<double>(loop.steps()) /
                loop_seconds
          : 0.0;
  nlohmann::json effects = nlohmann::json::array();
  double accounted = 0.0;
  for (const auto& t : loop.timers()) {
    effects.push_back({{"name", t.name}, {"reason", t.reason}, {"seconds", t.seconds},
                       {"calls", t.calls}});
    accounted += t.seconds;
  }
  json_["effects"] = effects;
  json_["timed_seconds"] = accounted;
}

void RunSummary::set_frames(std::size_t frames) { json_["frames"] = frames; }

void RunSummary::add_validation(const TimeLoop& loop, const TimeSeries& series) {
  int region = 0;
  for (std::size_t r = 0; r < scene_.regions.size(); ++r) {
    if (scene_.regions[r].name == scene_.validation_region) region = static_cast<int>(r);
  }
  if (scene_.validation_kind == "column_collapse") {
    std::size_t ke = 0;
    for (std::size_t c = 0; c < series.columns().size(); ++c) {
      if (series.columns()[c].name == "kinetic_energy") ke = c;
    }
    json_["validation"] = to_json(measure_column_collapse(scene_, particles_, region, series, ke));
    return;
  }
  if (scene_.validation_kind != "geostatic_column") return;
  // Interior: beyond the kernel support plus a particle from every side of the column.
  const double margin = loop.kernel().support_radius() + scene_.dx;
  json_["validation"] = to_json(measure_geostatic_column(scene_, particles_, region,
                                                         scene_.gravity.at(loop.time()), margin));
}

}  // namespace sphwall
