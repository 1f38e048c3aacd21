// The step's pipeline (time_loop.hpp: the rows refreshed and the Prepare and Rates phases run
// block by block, the stress update inside the rates pass) gives bit for bit the state of the
// phases one after the other with the stress update in a pass of its own: no stage reads what
// a later block's stages change. And the update's time is the rates pass's, under its name.
#include <gtest/gtest.h>

#include <algorithm>

#include "model/catalogue.hpp"
#include "solver/time_loop.hpp"
#include "solver/simulation.hpp"
#include "run_command.hpp"
#include "model/initial_stress.hpp"
#include "model/particle_builder.hpp"
#include "model/scene_loader.hpp"

namespace sphwall {
namespace {

// An effect as it is, but telling the solver it can do nothing out of phase order: no blocks,
// no stress update inside its pass. So the loop runs the phases one after the other.
class PhaseByPhase final : public Effect {
 public:
  explicit PhaseByPhase(std::unique_ptr<Effect> inner) : inner_(std::move(inner)) {}
  std::string_view name() const override { return inner_->name(); }
  Capabilities capabilities() const override {
    Capabilities c = inner_->capabilities();
    c.runs_in_blocks = false;
    c.runs_stress_update = false;
    c.prepares_after_stress_update = false;
    return c;
  }
  void kick(StepContext& ctx, double half_dt) override { inner_->kick(ctx, half_dt); }
  void drift(StepContext& ctx, double dt) override { inner_->drift(ctx, dt); }
  void prepare(StepContext& ctx) override { inner_->prepare(ctx); }
  void rates(StepContext& ctx) override { inner_->rates(ctx); }
  void forces(StepContext& ctx) override { inner_->forces(ctx); }

 private:
  std::unique_ptr<Effect> inner_;
};

struct Run {
  Scene scene;
  Bodies bodies;
  ParticleSet particles;
  std::unique_ptr<TimeLoop> loop;
};

Scene backfill_wall(const Catalogue& catalogue, const std::vector<std::string>& sets = {}) {
  return load_scene(testing::source_dir() / "tests" / "scenes" / "backfill_wall.toml", sets,
                    catalogue.parameters());
}

// The backfill against the wall (Drucker–Prager sand, dummy boundaries, artificial viscosity,
// gravity, the rigid wall) as `sphwall run` sets it up: pipelined.
std::unique_ptr<Simulation> pipelined() {
  const Catalogue catalogue;
  auto sim = make_simulation(backfill_wall(catalogue), catalogue);
  sim->loop->initialise();
  return sim;
}

// The same effects, each run phase by phase.
std::unique_ptr<Run> phase_by_phase() {
  const Catalogue catalogue;
  auto run = std::make_unique<Run>();
  run->scene = backfill_wall(catalogue);
  const Scene& scene = run->scene;
  auto materials = catalogue.build_materials(scene);
  run->particles = build_particles(scene, materials, run->bodies);
  apply_initial_stress(scene, run->particles);
  std::vector<ActiveEffect> effects;
  for (auto& a : catalogue.build_effects(scene, run->particles, run->bodies)) {
    ActiveEffect wrapped = activate(std::make_unique<PhaseByPhase>(std::move(a.effect)), a.reason);
    wrapped.series = a.series;
    wrapped.health = a.health;
    wrapped.state = a.state;
    effects.push_back(std::move(wrapped));
  }
  run->loop = std::make_unique<TimeLoop>(
      run->particles, std::move(materials), std::move(effects),
      make_kernel(scene.kernel, scene.smoothing_length()), grid_box(scene, run->particles),
      scene.cfl, scan_limits(scene), health_checks(scene));
  run->loop->initialise();
  return run;
}

bool has_timer(const TimeLoop& loop, const std::string& name) {
  const auto& t = loop.timers();
  return std::any_of(t.begin(), t.end(), [&](const PhaseTimer& p) { return p.name == name; });
}

TEST(TimeLoop, PipelinedStepIsBitForBitThePhaseByPhaseOne) {
  const auto inside = pipelined();  // the stress update inside the rates pass
  const auto after = phase_by_phase();
  for (int s = 0; s < 60; ++s) {
    inside->loop->step(inside->scene.end_time);
    after->loop->step(after->scene.end_time);
  }
  const ParticleSet& a = inside->particles;
  const ParticleSet& b = after->particles;
  ASSERT_EQ(a.soil_count(), b.soil_count());
  ASSERT_GT(a.soil_count(), 100u);
  std::size_t differing = 0, yielded = 0;
  for (std::size_t i = 0; i < a.soil_count(); ++i) {
    const bool same = a.position[i] == b.position[i] && a.velocity[i] == b.velocity[i] &&
                      a.density[i] == b.density[i] && a.stress[i].plane == b.stress[i].plane &&
                      a.stress[i].zz == b.stress[i].zz &&
                      a.material_state[i].plastic_strain == b.material_state[i].plastic_strain;
    differing += same ? 0 : 1;
    yielded += a.material_state[i].plastic_strain > 0.0 ? 1 : 0;
  }
  EXPECT_EQ(differing, 0u);
  EXPECT_GT(yielded, 0u);  // the plastic branch of the update was taken, too
  EXPECT_EQ(inside->loop->time(), after->loop->time());

  EXPECT_TRUE(has_timer(*inside->loop, "continuity+strain_rate+stress_update"));
  EXPECT_FALSE(has_timer(*inside->loop, "stress_update"));
  EXPECT_TRUE(has_timer(*after->loop, "continuity+strain_rate"));
  EXPECT_TRUE(has_timer(*after->loop, "stress_update"));
}

// The scene's sph.verlet_skin is the search's skin, in h (0.3 h when the scene leaves it out),
// and by the Verlet rule (core/verlet_search.hpp: rebuild once a particle may have moved s/2)
// a thinner skin rebuilds at least as often over the same steps; the lists within 2h, and so
// the answer, are the same up to the order of the sums after a rebuild's sort.
TEST(TimeLoop, TheScenesVerletSkinSetsTheSearchsReachAndHowOftenItRebuilds) {
  const Catalogue catalogue;
  auto with_skin = [&](const std::vector<std::string>& sets) {
    auto sim = make_simulation(backfill_wall(catalogue, sets), catalogue);
    sim->loop->initialise();
    for (int s = 0; s < 60; ++s) sim->loop->step(sim->scene.end_time);
    return sim;
  };
  const auto standard = with_skin({});
  const auto thin = with_skin({"sph.verlet_skin=0"});  // a rebuild at every step that moves
  const double h = standard->scene.smoothing_length();
  EXPECT_DOUBLE_EQ(standard->loop->search().skin(), kDefaultVerletSkinOverH * h);
  EXPECT_EQ(thin->loop->search().skin(), 0.0);
  EXPECT_GT(thin->loop->search().rebuilds(), standard->loop->search().rebuilds());
  // The same particle (by id: a rebuild's cell sort reorders the slots) in both runs.
  const ParticleSet& a = standard->particles;
  const ParticleSet& b = thin->particles;
  ASSERT_EQ(a.soil_count(), b.soil_count());
  const std::vector<std::size_t> slot_a = a.slots_by_id(), slot_b = b.slots_by_id();
  double largest_gap = 0.0;
  for (std::size_t id = 0; id < a.soil_count(); ++id) {
    largest_gap = std::max(largest_gap, (a.position[slot_a[id]] - b.position[slot_b[id]]).norm());
  }
  EXPECT_LT(largest_gap, 1e-9 * standard->scene.dx);
}

}  // namespace
}  // namespace sphwall
