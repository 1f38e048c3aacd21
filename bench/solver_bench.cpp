// Solver throughput benchmark (not a test): the column collapse of Bui et al. (2008) at several
// particle counts and thread counts, each case in a child process of its own (so that its peak
// memory is its own), repeated in rounds (every case once a round) and the best repeat kept.
// Writes a self-describing JSON file and prints a markdown table.
// Throughput = soil particles × time steps ÷ wall seconds of the steps.
//
//   solver_bench [--out FILE] [--scene SCENE] [--particles 5000,20000,...] [--threads 1,2]
//                [--particle-steps N] [--repeats R] [--set key=value]...
// --set changes the scene for every case, e.g. --set sph.fused_pair_passes=false for a time per
// effect with every pair sum in a pass of its own.
#include <fmt/format.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "bench_arguments.hpp"
#include "machine_info.hpp"
#include "solver_case.hpp"

namespace {

using nlohmann::json;
using sphwall::bench::SolverCase;

struct Options {
  std::filesystem::path out = "results.json";
  std::filesystem::path scene = std::filesystem::path(SPHWALL_SOURCE_DIR) / "cases" /
                                "validation" / "column_collapse.toml";
  std::vector<std::size_t> particles{5000, 20000, 80000, 320000};
  std::vector<int> threads{1, 2};
  double particle_steps = 1e7;  // per repeat: steps = this / particles, within [20, 2000]
  int repeats = 3;
  double column_area = 0.2 * 0.1;  // m², the soil region of the column collapse
  std::vector<std::string> overrides;  // --set key=value
};

template <class T>
std::vector<T> parse_list(const std::string& text) {
  std::vector<T> values;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) values.push_back(static_cast<T>(std::stod(item)));
  return values;
}

Options parse(int argc, char** argv) {
  Options o;
  for (sphwall::bench::BenchArguments args(argc, argv); args.next();) {
    const std::string& a = args.option();
    const auto value = [&] { return args.value(); };
    if (a == "--out") o.out = value();
    else if (a == "--scene") o.scene = value();
    else if (a == "--particles") o.particles = parse_list<std::size_t>(value());
    else if (a == "--threads") o.threads = parse_list<int>(value());
    else if (a == "--particle-steps") o.particle_steps = std::stod(value());
    else if (a == "--repeats") o.repeats = std::stoi(value());
    else if (a == "--column-area") o.column_area = std::stod(value());
    else if (a == "--set") o.overrides.push_back(value());
    else throw std::invalid_argument("unknown option " + a);
  }
  return o;
}

struct ChildResult {
  json figures;
  long max_rss_kb = 0;
  double process_cpu_seconds = 0.0;
};

// Runs one case in a child process; its figures come back through a pipe, its peak resident
// memory and CPU time from wait4.
ChildResult run_in_child(const SolverCase& c) {
  int fd[2];
  if (pipe(fd) != 0) throw std::runtime_error("pipe failed");
  std::fflush(nullptr);
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    close(fd[0]);
    std::string text;
    int code = 0;
    try {
      text = sphwall::bench::run_solver_case(c).dump();
    } catch (const std::exception& e) {
      text = json{{"error", e.what()}}.dump();
      code = 1;
    }
    std::size_t written = 0;
    while (written < text.size()) {
      const ssize_t n = write(fd[1], text.data() + written, text.size() - written);
      if (n <= 0) break;
      written += static_cast<std::size_t>(n);
    }
    close(fd[1]);
    _exit(code);
  }
  close(fd[1]);
  std::string text;
  char buffer[4096];
  ssize_t n;
  while ((n = read(fd[0], buffer, sizeof buffer)) > 0) text.append(buffer, static_cast<std::size_t>(n));
  close(fd[0]);
  int status = 0;
  rusage usage{};
  wait4(pid, &status, 0, &usage);
  ChildResult r;
  r.figures = text.empty() ? json{{"error", "the case crashed"}} : json::parse(text);
  r.max_rss_kb = usage.ru_maxrss;
  r.process_cpu_seconds = static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
                          1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
  return r;
}

std::string markdown_table(const json& cases) {
  std::string t =
      "| soil particles | threads | steps | particle-steps/s (best) | CPU ns per particle-step | "
      "neighbour refresh ms | rebuild ms | solver bytes/particle | peak RSS MB |\n"
      "|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const auto& c : cases) {
    const auto& b = c["best"];
    const auto& ns = b["neighbour_search_alone"];
    t += fmt::format("| {} | {} | {} | {:.3g} M | {:.0f} | {:.2f} | {:.1f} | {:.0f} | {:.0f} |\n",
                     b["soil_particles"].get<std::size_t>(), b["threads"].get<int>(),
                     b["steps"].get<std::size_t>(),
                     b["particle_steps_per_second"].get<double>() / 1e6,
                     b["cpu_ns_per_particle_step"].get<double>(),
                     1e3 * ns["refresh_seconds"].get<double>(),
                     1e3 * ns["rebuild_seconds"].get<double>(),
                     b["solver_bytes_per_particle"].get<double>(),
                     c["peak_rss_bytes"].get<double>() / 1048576.0);
  }
  return t;
}

std::string effect_table(const json& best) {
  std::string t = fmt::format("Time per effect, {} soil particles, {} thread(s):\n\n",
                              best["soil_particles"].get<std::size_t>(),
                              best["threads"].get<int>());
  t += "| effect | ms per step | share |\n|---|---:|---:|\n";
  const double steps = best["steps"].get<double>();
  for (const auto& e : best["effects"]) {
    t += fmt::format("| {} | {:.3f} | {:.1f} % |\n", e["name"].get<std::string>(),
                     1e3 * e["seconds"].get<double>() / steps, 100.0 * e["share"].get<double>());
  }
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  try {
    o = parse(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "solver_bench: " << e.what() << "\n";
    return 2;
  }
  // The repeats run in rounds, each round every case once, so that a slow spell of the host
  // falls on every size alike rather than on one case's repeats.
  struct Record {
    SolverCase spec;
    json repeats = json::array();
    json best;
    double rss = 0.0;            // peak RSS when the steps ended (the case's own arrays)
    long process_rss_kb = 0;     // peak RSS of the whole child, the timing alone included
    std::vector<double> cpu_ns;  // per round
  };
  std::vector<Record> records;
  for (std::size_t n : o.particles) {
    const double dx = std::sqrt(o.column_area / static_cast<double>(n));
    const auto steps = static_cast<std::size_t>(
        std::clamp(o.particle_steps / static_cast<double>(n), 20.0, 2000.0));
    for (int threads : o.threads) records.push_back({{o.scene, dx, steps, threads, o.overrides}});
  }
  for (int r = 0; r < o.repeats; ++r) {
    for (Record& rec : records) {
      const ChildResult child = run_in_child(rec.spec);
      if (child.figures.contains("error")) {
        std::cerr << "solver_bench: " << child.figures["error"].get<std::string>() << "\n";
        return 1;
      }
      rec.rss = std::max(rec.rss, child.figures["peak_rss_bytes"].get<double>());
      rec.process_rss_kb = std::max(rec.process_rss_kb, child.max_rss_kb);
      const double pss = child.figures["particle_steps_per_second"];
      rec.cpu_ns.push_back(child.figures["cpu_ns_per_particle_step"]);
      rec.repeats.push_back({{"round", r + 1},
                             {"particle_steps_per_second", pss},
                             {"cpu_ns_per_particle_step", rec.cpu_ns.back()},
                             {"loop_seconds", child.figures["loop_seconds"]},
                             {"loop_cpu_seconds", child.figures["loop_cpu_seconds"]},
                             {"process_cpu_seconds", child.process_cpu_seconds}});
      if (rec.best.is_null() || pss > rec.best["particle_steps_per_second"].get<double>()) {
        rec.best = child.figures;
      }
      std::cerr << fmt::format(
          "  round {}: {} particles, {} thread(s): {:.3g} M particle-steps/s\n", r + 1,
          child.figures["soil_particles"].get<std::size_t>(), rec.spec.threads, pss / 1e6);
    }
  }
  json cases = json::array();
  for (const Record& rec : records) {
    cases.push_back(
        {{"best", rec.best},
         {"repeats", rec.repeats},
         {"peak_rss_bytes", rec.rss},
         {"process_peak_rss_bytes", 1024.0 * static_cast<double>(rec.process_rss_kb)},
         {"peak_rss_bytes_per_particle",
          rec.rss / static_cast<double>(rec.best["soil_particles"].get<std::size_t>() +
                                        rec.best["boundary_particles"].get<std::size_t>())}});
  }
  // Cost per particle-step across sizes (one thread: CPU time, insensitive to the scheduler)
  // and the memory a further particle costs (peak RSS slope between the two largest cases).
  double lo = 1e300, hi = 0.0;
  for (const auto& c : cases) {
    if (c["best"]["threads"] != o.threads.front()) continue;
    const double ns = c["best"]["cpu_ns_per_particle_step"];
    lo = std::min(lo, ns), hi = std::max(hi, ns);
  }
  // The same ratio within each round (cases run minutes apart at most): its spread says how
  // much of the ratio of the best repeats is the host's noise.
  std::vector<double> round_ratios;
  for (int r = 0; r < o.repeats; ++r) {
    double round_lo = 1e300, round_hi = 0.0;
    for (const Record& rec : records) {
      if (rec.spec.threads != o.threads.front()) continue;
      round_lo = std::min(round_lo, rec.cpu_ns[r]), round_hi = std::max(round_hi, rec.cpu_ns[r]);
    }
    round_ratios.push_back(round_hi / round_lo);
  }
  std::vector<double> sorted = round_ratios;
  std::sort(sorted.begin(), sorted.end());
  const double median_ratio =
      sorted.size() % 2 ? sorted[sorted.size() / 2]
                        : 0.5 * (sorted[sorted.size() / 2 - 1] + sorted[sorted.size() / 2]);
  json summary = {{"cpu_cost_max_over_min_across_sizes", hi / lo},
                  {"cpu_cost_ratio_per_round", round_ratios},
                  {"cpu_cost_ratio_median_of_rounds", median_ratio},
                  {"threads_of_that_ratio", o.threads.front()}};
  if (cases.size() >= 2 * o.threads.size() && o.particles.size() >= 2) {
    const auto& a = cases[cases.size() - 2 * o.threads.size()];
    const auto& b = cases[cases.size() - o.threads.size()];
    auto total = [](const json& c) {
      return static_cast<double>(c["best"]["soil_particles"].get<std::size_t>() +
                                 c["best"]["boundary_particles"].get<std::size_t>());
    };
    summary["marginal_rss_bytes_per_particle"] =
        (b["peak_rss_bytes"].get<double>() - a["peak_rss_bytes"].get<double>()) /
        (total(b) - total(a));
  }
  const json results = {{"benchmark", "sphwall solver throughput"},
                        {"definition", "particle-steps/s = soil particles x time steps / wall "
                                       "seconds of the steps (setup and first search excluded)"},
                        {"machine", sphwall::bench::machine_info()},
                        {"scene", o.scene.filename().string()},
                        {"overrides", o.overrides},
                        {"repeats", o.repeats},
                        {"particle_steps_per_repeat", o.particle_steps},
                        {"cases", cases},
                        {"summary", summary}};
  std::filesystem::create_directories(std::filesystem::absolute(o.out).parent_path());
  std::ofstream(o.out) << results.dump(2) << "\n";

  const auto& m = results["machine"];
  std::cout << fmt::format("sphwall {} ({}), {}, {} logical cores, {}, {}, {}\n\n",
                           m["sphwall_version"].get<std::string>(), m["git_sha"].get<std::string>(),
                           m["cpu"].get<std::string>(), m["logical_cores"].get<unsigned>(),
                           m["os"].get<std::string>(), m["compiler"].get<std::string>(),
                           m["date"].get<std::string>());
  std::cout << markdown_table(cases) << "\n";
  for (const auto& c : cases) {
    if (c["best"]["soil_particles"].get<std::size_t>() >= 15000) {
      std::cout << effect_table(c["best"]) << "\n";
      break;
    }
  }
  std::string per_round;
  for (double q : round_ratios)
    per_round += fmt::format("{}{:.2f}", per_round.empty() ? "" : ", ", q);
  std::cout << fmt::format(
      "CPU cost per particle-step, largest / smallest over sizes ({} "
      "thread): {:.2f} from the best repeats; within each round {} "
      "(median {:.2f})\n",
      o.threads.front(), hi / lo, per_round, median_ratio);
  if (summary.contains("marginal_rss_bytes_per_particle")) {
    std::cout << fmt::format("Peak memory a further particle costs (RSS slope): {:.0f} bytes\n",
                             summary["marginal_rss_bytes_per_particle"].get<double>());
  }
  std::cout << "results: " << o.out.string() << "\n";
  return 0;
}
