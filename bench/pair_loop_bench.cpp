// The pair loops against the machine (a benchmark, not a test): the time a pair of each pair
// pass of a scene (the rates pass: continuity and strain rate; the forces pass: stress
// divergence, viscosity, artificial stress), beside two bounds measured on the same rows:
// - in cache: the same pass, its code unchanged, with every partner moved into a set of 32
//   particles (j → j mod 32, dummies likewise), so that the partners' fields are in the
//   first-level cache: what the pass's arithmetic and instruction issue cost, memory aside;
// - streamed: the rows and the partner fields a forces pass reads (x, v, σ/ρ², m, ρ, c), summed
//   with one addition each, no other arithmetic: what bringing them into the core costs.
// A pass near its streamed time is bound by its loads, near its in-cache time by its
// arithmetic. Cycles are the time-stamp counter's: the nominal clock where the counter is
// constant (constant_tsc), which is not the clock a busy or boosted core runs at.
//
//   pair_loop_bench [--scene SCENE] [--dx DX] [--threads N] [--passes N] [--out FILE]
//                   [--set key=value]...
// Defaults: the default paper case (cases/paper/ramp_3g.toml) at dx 0.05 m, 1 thread, 40 timed
// passes (the best and the median kept). Prints a markdown table; --out writes the JSON too.
#include <fmt/format.h>
#include <omp.h>
#include <x86intrin.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bench_arguments.hpp"
#include "core/parallel.hpp"
#include "machine_info.hpp"
#include "model/catalogue.hpp"
#include "model/scene_loader.hpp"
#include "solver/simulation.hpp"

namespace {

using nlohmann::json;
using namespace sphwall;

struct Options {
  std::filesystem::path scene =
      std::filesystem::path(SPHWALL_SOURCE_DIR) / "cases" / "paper" / "ramp_3g.toml";
  double dx = 0.05;
  int threads = 1;
  int passes = 40;
  std::filesystem::path out;
  std::vector<std::string> overrides;
};

Options parse(int argc, char** argv) {
  Options o;
  for (bench::BenchArguments args(argc, argv); args.next();) {
    const std::string& a = args.option();
    const auto value = [&] { return args.value(); };
    if (a == "--scene") o.scene = value();
    else if (a == "--dx") o.dx = std::stod(value());
    else if (a == "--threads") o.threads = std::stoi(value());
    else if (a == "--passes") o.passes = std::stoi(value());
    else if (a == "--out") o.out = value();
    else if (a == "--set") o.overrides.push_back(value());
    else throw std::invalid_argument("unknown option " + a);
  }
  if (o.passes < 3) throw std::invalid_argument("--passes needs 3 or more");
  return o;
}

// The best and the median of `passes` timed calls of `f`, after two untimed ones: nanoseconds
// and time-stamp counter cycles.
struct Timing {
  double best_ns = 0.0, median_ns = 0.0, best_cycles = 0.0, median_cycles = 0.0;
};
template <class F>
Timing time_calls(int passes, F&& f) {
  f();
  f();
  std::vector<double> ns, cycles;
  for (int k = 0; k < passes; ++k) {
    const auto start = std::chrono::steady_clock::now();
    const unsigned long long tsc = __rdtsc();
    f();
    cycles.push_back(static_cast<double>(__rdtsc() - tsc));
    ns.push_back(std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - start)
                     .count());
  }
  auto best_and_median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return std::pair{v.front(), v[v.size() / 2]};
  };
  const auto [best_ns, median_ns] = best_and_median(ns);
  const auto [best_cycles, median_cycles] = best_and_median(cycles);
  return {best_ns, median_ns, best_cycles, median_cycles};
}

// The rows with every partner moved into the first 32 soil particles (inner) or the first 32
// dummies (boundary): the same entries, gradients and kernel values, partners in cache.
NeighbourLists partners_in_cache(NeighbourLists rows, std::size_t soil) {
  for (NeighbourEntry& e : rows.inner.entries_) e.j = e.j % 32;
  for (NeighbourEntry& e : rows.boundary.entries_) {
    e.j = static_cast<int>(soil + (static_cast<std::size_t>(e.j) - soil) % 32);
  }
  return rows;
}

// Streams the rows and the fields a forces pass reads of each partner, one addition a field.
double stream_rows(const ParticleSet& p, const NeighbourLists& rows, const std::vector<Mat2>& s,
                   std::vector<double>& row_sums) {
  for_each_block(p.soil_count(), 64, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) {
      if (i + NeighbourRows::kPrefetchAhead < p.soil_count())
        rows.inner.prefetch_row(i + NeighbourRows::kPrefetchAhead);
      double sum = 0.0;
      for (const auto& e : rows.inner.row(i)) {
        const auto j = static_cast<std::size_t>(e.j);
        sum += static_cast<double>(e.grad_factor) + p.position[j].x() + p.position[j].y() +
               p.velocity[j].x() + p.velocity[j].y() + s[j](0, 0) + s[j](0, 1) + s[j](1, 1) +
               p.mass[j] + p.density[j] + p.sound_speed[j];
      }
      for (const auto& e : rows.boundary.row(i)) {
        const auto j = static_cast<std::size_t>(e.j);
        sum += static_cast<double>(e.grad_factor) + p.position[j].x() + p.position[j].y();
      }
      row_sums[i] = sum;
    }
  });
  double total = 0.0;
  for (double v : row_sums) total += v;
  return total;
}

json timing_json(const Timing& t, double pairs) {
  return {{"best_ns", t.best_ns},
          {"median_ns", t.median_ns},
          {"best_ns_per_pair", t.best_ns / pairs},
          {"best_cycles_per_pair", t.best_cycles / pairs},
          {"median_cycles_per_pair", t.median_cycles / pairs}};
}

}  // namespace

int main(int argc, char** argv) try {
  const Options o = parse(argc, argv);
  const Catalogue catalogue;
  std::vector<std::string> overrides = o.overrides;
  overrides.push_back(fmt::format("sph.dx={:.17g}", o.dx));
  overrides.push_back("output.vtu=false");
  const auto sim = make_simulation(load_scene(o.scene, overrides, catalogue.parameters()),
                                   catalogue);
  omp_set_num_threads(o.threads);
  TimeLoop& loop = *sim->loop;
  loop.initialise();
  ParticleSet& p = sim->particles;

  // A step's context of the pair passes, on copies of the rows (the loop's own stay as built).
  const NeighbourLists real_rows = loop.neighbours();
  const NeighbourLists cached_rows = partners_in_cache(real_rows, p.soil_count());
  std::vector<Vec2> dummy_velocity(real_rows.boundary.total(), Vec2::Zero());
  std::vector<Vec2> dummy_acceleration(real_rows.boundary.total(), Vec2::Zero());
  std::vector<Vec2> predicted(p.velocity.begin(), p.velocity.begin() + p.soil_count());
  std::vector<Vec2> dummy_predicted(real_rows.boundary.total(), Vec2::Zero());
  auto context = [&](const NeighbourLists& rows) {
    StepContext ctx{p, rows, loop.kernel(), dummy_velocity, dummy_acceleration,
                    loop.time(), loop.next_dt()};
    ctx.stable_dt = loop.next_dt();
    ctx.predicted_velocity = &predicted;
    ctx.boundary_pair_predicted_velocity = &dummy_predicted;
    return ctx;
  };

  const double pairs = static_cast<double>(real_rows.inner.size_used() +
                                           real_rows.boundary.size_used());
  json passes = json::array();
  for (ActiveEffect& active : loop.effects()) {
    Effect& effect = *active.effect;
    const std::string name(effect.name());
    const bool rates = name.rfind("continuity", 0) == 0;
    const bool forces = name.rfind("stress_divergence", 0) == 0;
    if (!rates && !forces) continue;
    auto run = [&](const NeighbourLists& rows) {
      StepContext ctx = context(rows);
      return [&effect, ctx, rates]() mutable {
        if (rates) effect.rates(ctx);
        else effect.forces(ctx);
      };
    };
    const Timing real = time_calls(o.passes, run(real_rows));
    const Timing cached = time_calls(o.passes, run(cached_rows));
    passes.push_back({{"pass", name},
                      {"real", timing_json(real, pairs)},
                      {"partners_in_cache", timing_json(cached, pairs)}});
  }
  std::vector<Mat2> s(p.soil_count());
  for (std::size_t i = 0; i < p.soil_count(); ++i) {
    s[i] = p.stress[i].plane / (p.density[i] * p.density[i]);
  }
  std::vector<double> row_sums(p.soil_count());
  double checksum = 0.0;
  const Timing streamed =
      time_calls(o.passes, [&] { checksum += stream_rows(p, real_rows, s, row_sums); });

  json out = {{"machine", sphwall::bench::machine_info()},
              {"scene", o.scene.filename().string()},
              {"dx", o.dx},
              {"threads", o.threads},
              {"soil_particles", p.soil_count()},
              {"pairs", pairs},
              {"pairs_per_soil_particle", pairs / static_cast<double>(p.soil_count())},
              {"passes", passes},
              {"streamed", timing_json(streamed, pairs)},
              {"checksum", checksum}};
  if (!o.out.empty()) std::ofstream(o.out) << out.dump(2) << "\n";

  fmt::print("{} at dx {} m: {} soil particles, {:.1f} pairs each (inner and dummy), {} "
             "thread(s); cycles of the time-stamp counter a pair, best of {} (median)\n\n",
             o.scene.filename().string(), o.dx, p.soil_count(),
             pairs / static_cast<double>(p.soil_count()), o.threads, o.passes);
  fmt::print("| pass | ns a pair | cycles a pair | partners in cache | streamed | real / in cache "
             "| real / streamed |\n|---|---:|---:|---:|---:|---:|---:|\n");
  const json& st = out["streamed"];
  for (const json& pass : passes) {
    const json& r = pass["real"];
    const json& c = pass["partners_in_cache"];
    fmt::print("| {} | {:.2f} | {:.1f} ({:.1f}) | {:.1f} ({:.1f}) | {:.1f} ({:.1f}) | {:.2f} | "
               "{:.2f} |\n",
               pass["pass"].get<std::string>(), r["best_ns_per_pair"].get<double>(),
               r["best_cycles_per_pair"].get<double>(), r["median_cycles_per_pair"].get<double>(),
               c["best_cycles_per_pair"].get<double>(), c["median_cycles_per_pair"].get<double>(),
               st["best_cycles_per_pair"].get<double>(), st["median_cycles_per_pair"].get<double>(),
               r["best_cycles_per_pair"].get<double>() / c["best_cycles_per_pair"].get<double>(),
               r["best_cycles_per_pair"].get<double>() /
                   st["best_cycles_per_pair"].get<double>());
  }
  return 0;
} catch (const std::exception& e) {
  std::cerr << "pair_loop_bench: " << e.what() << "\n";
  return 2;
}
