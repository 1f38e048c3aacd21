// The soil–wall contact (src/model/bodies/wall_soil_interaction.*, docs/method.md §13) on
// tests/scenes/wall_contact.toml as make_simulation builds it: unstressed soil against the
// battered back face of a held wall, no gravity, no viscosity, so that the only forces between
// soil and wall are the penalty and the friction. One soil particle is placed at a distance d
// from the face; the wall's Forces phase is then run with a chosen Δt on the simulation's
// neighbour rows. References: the penalty and Coulomb formulas of §13 and Newton's third law.
#include <gtest/gtest.h>

#include <cmath>

#include "model/bodies/rigid_wall.hpp"
#include "model/catalogue.hpp"
#include "model/scene_loader.hpp"
#include "run_command.hpp"
#include "solver/simulation.hpp"

namespace sphwall {
namespace {

const std::filesystem::path kScene =
    testing::source_dir() / "tests" / "scenes" / "wall_contact.toml";
constexpr double kDx = 0.05;
constexpr double kD0 = 0.25 * kDx;  // walls.w.contact_distance_over_dx, its default
constexpr double kDt = 1e-3;
// The back face of the scene's wall, from the heel (0.5, 0) to the back top (0.65, 0.5), and
// its unit normal into the soil.
const Vec2 kHeel(0.5, 0.0), kBackTop(0.65, 0.5);
const Vec2 kNormal = Vec2(-(kBackTop - kHeel).y(), (kBackTop - kHeel).x()).normalized();
const Vec2 kTangent = (kBackTop - kHeel).normalized();  // up the face
const Vec2 kFoot = kHeel + 0.5 * (kBackTop - kHeel);    // mid-face

struct Contact {
  std::unique_ptr<Simulation> sim;
  RigidWall* wall = nullptr;
  std::size_t i = 0;  // the placed particle
  Vec2 at;            // where it was placed

  const ParticleSet& p() const { return sim->particles; }
  // The wall's Forces phase alone, from zero accelerations, with time step Δt (a step cut
  // short, to land on an output time, is `dt` below the stable step kDt it was taken from).
  void forces(double dt = kDt, const Vec2& other_acceleration = Vec2::Zero()) {
    ParticleSet& particles = sim->particles;
    std::vector<Vec2> pair_velocity(sim->loop->neighbours().boundary.total(), Vec2::Zero());
    // No pair term has run: the dummies gave the soil nothing, only the contact acts.
    std::vector<Vec2> pair_acceleration(pair_velocity.size(), Vec2::Zero());
    StepContext ctx{particles,         sim->loop->neighbours(), sim->loop->kernel(), pair_velocity,
                    pair_acceleration, sim->loop->time(),       dt};
    ctx.stable_dt = kDt;
    for (auto& e : sim->loop->effects()) {
      if (e.effect->capabilities().uses(Phase::Prepare)) e.effect->prepare(ctx);
    }
    for (std::size_t k = 0; k < particles.soil_count(); ++k) particles.acceleration[k].setZero();
    particles.acceleration[i] = other_acceleration;  // what the other effects put on it
    wall->forces(ctx);
  }
};

// The soil particle nearest to foot + d n moved there, with velocity v.
Contact place(double d, const Vec2& v, const std::vector<std::string>& sets = {}) {
  const Catalogue catalogue;
  Contact c;
  c.sim = make_simulation(load_scene(kScene, sets, catalogue.parameters()), catalogue);
  ParticleSet& p = c.sim->particles;
  c.at = kFoot + d * kNormal;
  std::size_t nearest = 0;
  for (std::size_t k = 0; k < p.soil_count(); ++k) {
    if ((p.position[k] - c.at).norm() < (p.position[nearest] - c.at).norm()) nearest = k;
  }
  EXPECT_LT((p.position[nearest] - c.at).norm(), 1.5 * kDx);  // one next to the face
  p.position[nearest] = c.at;
  p.velocity[nearest] = v;
  c.sim->loop->initialise();  // the neighbour rows (it may reorder the soil)
  for (std::size_t k = 0; k < p.soil_count(); ++k) {
    if (p.position[k] == c.at) c.i = k;
  }
  EXPECT_EQ(p.position[c.i], c.at);
  for (auto& e : c.sim->loop->effects()) {
    if (auto* w = dynamic_cast<RigidWall*>(e.effect.get())) c.wall = w;
  }
  EXPECT_NE(c.wall, nullptr);
  return c;
}

// The penalty of §13: a particle at d_p < d0 from the face is pushed out along the face's
// normal by f_n = 2 m (d0 − d_p)/Δt², and the wall takes −f_n at the foot of the particle on
// the face: the forces on soil and wall sum to zero, and so do their moments about the wall's
// centre of mass. The other particles, all at least dx/2 from the face, feel nothing, and
// neither does a particle placed beyond d0.
// On a step cut short to land on an output time (Δt = kDt/1000 here), the push is the stable
// step's, 2 m (d0 − d)/kDt² (docs/method.md §12): the short step's own 1/Δt², a million times
// larger, drove the next full step's first half kick and flung a particle out of a wall case.
TEST(WallSoilInteraction, AShortStepBeforeAnOutputTimePushesWithTheStableStep) {
  const double d = 0.1 * kDx;
  Contact c = place(d, Vec2::Zero());
  c.forces(1e-3 * kDt);
  const Vec2 expected = 2.0 * (kD0 - d) / (kDt * kDt) * kNormal;
  EXPECT_LT((c.p().acceleration[c.i] - expected).norm(), 1e-9 * expected.norm());
}

TEST(WallSoilInteraction, PenaltyPushesOutAndTheWallTakesTheOppositeForce) {
  const double d = 0.1 * kDx;
  Contact c = place(d, Vec2::Zero());
  c.forces();
  const double m = c.p().mass[c.i];
  const Vec2 expected = 2.0 * (kD0 - d) / (kDt * kDt) * kNormal;
  EXPECT_LT((c.p().acceleration[c.i] - expected).norm(), 1e-9 * expected.norm());
  for (std::size_t k = 0; k < c.p().soil_count(); ++k) {
    if (k != c.i) {
      EXPECT_EQ(c.p().acceleration[k], Vec2::Zero()) << k;
    }
  }
  const WallSnapshot s = c.wall->snapshot();
  EXPECT_LT((m * c.p().acceleration[c.i] + s.thrust).norm(), 1e-12 * m * expected.norm());
  const RigidBody& body = c.wall->body();
  EXPECT_EQ(body.force, s.thrust);  // no weight, no base contact: the soil's load only
  const Vec2 foot = c.at - d * kNormal;
  EXPECT_NEAR(body.torque, cross(foot - body.position, s.thrust), 1e-9 * m * expected.norm());
  EXPECT_NEAR(s.thrust_height, foot.y() - kHeel.y(), 1e-12);

  Contact beyond = place(1.1 * kD0, Vec2::Zero());
  beyond.forces();
  EXPECT_EQ(beyond.p().acceleration[beyond.i], Vec2::Zero());
  EXPECT_EQ(beyond.wall->snapshot().thrust, Vec2::Zero());
}

// Coulomb friction of §13 with tan δ = 0.5, for a particle sliding along the face (and moving
// towards it, which friction must ignore): it opposes the sliding, is never more than tan δ times
// the normal load N (here the penalty alone, the soil being unstressed), and never more than
// stops the relative sliding within the step, m |v_t| / Δt. Sliding slowly (|v_t| Δt < tan δ N
// Δt²/m) the second bound holds, fast the first; a smooth wall (tan δ = 0) takes no shear.
// Newton's third law for the whole contact: the soil's and the wall's forces sum to zero.
TEST(WallSoilInteraction, FrictionIsCoulombAndNeverReversesTheSliding) {
  const double d = 0.1 * kDx;
  const double approach = -0.2;  // m/s along the normal
  for (const double slide : {-1.0, -20.0}) {  // m/s along the face: slow, fast
    for (const double tan_delta : {0.5, 0.0}) {
      Contact c = place(d, slide * kTangent + approach * kNormal,
                        {"walls.w.soil_friction=" + std::to_string(tan_delta)});
      c.forces();
      const double m = c.p().mass[c.i];
      const Vec2 f = m * c.p().acceleration[c.i];
      const double normal_load = 2.0 * m * (kD0 - d) / (kDt * kDt);
      EXPECT_NEAR(f.dot(kNormal), normal_load, 1e-9 * normal_load);
      const double shear = f.dot(kTangent);
      const double expected =
          -std::copysign(std::min(tan_delta * normal_load, m * std::abs(slide) / kDt), slide);
      EXPECT_NEAR(shear, expected, 1e-9 * normal_load) << slide << " " << tan_delta;
      EXPECT_LE(std::abs(shear), tan_delta * normal_load * (1.0 + 1e-12));
      EXPECT_LE(std::abs(shear) * kDt / m, std::abs(slide) * (1.0 + 1e-12));  // not reversed
      EXPECT_LT((f + c.wall->snapshot().thrust).norm(), 1e-12 * normal_load);
    }
  }
}

// Stick of §13: a particle at rest on the face, pressed onto it (the penalty's normal load N),
// that the other forces push along the face with a_t. Coulomb's law for a block on a surface:
// it sticks while the shear that holds it, m |a_t|, is at most tan δ N, and then the contact
// cancels a_t exactly (it stays at rest: no creep along the wall); pushed harder, it slides,
// and the contact takes tan δ N against a_t. The rule before step 19, which stopped only the
// velocity (m |v_t| / Δt), gave no shear at all here, and the particle crept at |a_t| Δt a step.
TEST(WallSoilInteraction, FrictionHoldsAParticlePushedAlongTheWallAtRest) {
  const double d = 0.1 * kDx, tan_delta = 0.5;
  for (const double push_over_strength : {0.4, 2.5}) {  // sticks, slides
    Contact c = place(d, Vec2::Zero(), {"walls.w.soil_friction=" + std::to_string(tan_delta)});
    const double m = c.p().mass[c.i];
    const double normal_load = 2.0 * m * (kD0 - d) / (kDt * kDt);
    const double push = push_over_strength * tan_delta * normal_load / m;  // |a_t|, m/s²
    c.forces(kDt, push * kTangent);
    const Vec2 a = c.p().acceleration[c.i];
    EXPECT_NEAR(m * (a - push * kTangent).dot(kNormal), normal_load, 1e-9 * normal_load);
    const double shear = m * (a.dot(kTangent) - push);  // the contact's part along the face
    const double expected = -std::min(m * push, tan_delta * normal_load);
    EXPECT_NEAR(shear, expected, 1e-9 * normal_load) << push_over_strength;
    if (push_over_strength < 1.0) {
      EXPECT_NEAR(a.dot(kTangent), 0.0, 1e-9 * push);  // held: no creep
    }
    EXPECT_LT((m * (a - push * kTangent) + c.wall->snapshot().thrust).norm(), 1e-9 * normal_load);
  }
}

// Adhesion of §13 (c_w = 2 kPa, smooth: tan δ = 0): a pressing particle sliding along the face
// takes at most c_w dx of shear, the interface's strength over its share of the back, and never
// more than stops its sliding within the step; the wall takes the opposite force.
TEST(WallSoilInteraction, AdhesionCapsTheShearAtCwDx) {
  const double d = 0.1 * kDx, cw = 2e3;
  for (const double slide : {-1e-3, -20.0}) {  // m/s: slow (stopped), fast (capped)
    Contact c = place(d, slide * kTangent, {"walls.w.soil_adhesion=" + std::to_string(cw)});
    c.forces();
    const double m = c.p().mass[c.i];
    const Vec2 f = m * c.p().acceleration[c.i];
    const double expected = -std::copysign(std::min(cw * kDx, m * std::abs(slide) / kDt), slide);
    EXPECT_NEAR(f.dot(kTangent), expected, 1e-9 * cw * kDx) << slide;
    EXPECT_LT((f + c.wall->snapshot().thrust).norm(), 1e-9 * f.norm());
  }
  // Beyond d0, with no pair force (no normal load): no adhesion pulls it back, the interface
  // takes no tension.
  Contact away = place(1.1 * kD0, -20.0 * kTangent,
                       {"walls.w.soil_adhesion=" + std::to_string(cw)});
  away.forces();
  const double m = away.p().mass[away.i];
  EXPECT_NEAR((m * away.p().acceleration[away.i]).dot(kTangent), 0.0, 1e-9 * cw * kDx);
}

// The signed penalty of §13: the distance to the face is negative inside the wall, so a particle
// pushed through the face is pushed back out, the harder the deeper (f = 2 m (d0 − d)/Δt²,
// growing as d falls). With d0 = 0.5 dx, particles at +0.25 dx, 0 and −0.25 dx (inside) are
// all within reach: each push points along the face's outward normal, and each is larger than
// the one before by 2 m (0.25 dx)/Δt².
TEST(WallSoilInteraction, SignedPenaltyPushesOutHarderTheDeeper) {
  const std::vector<std::string> reach = {"walls.w.contact_distance_over_dx=0.5"};
  double previous = 0.0;
  for (const double d : {0.25 * kDx, 0.0, -0.25 * kDx}) {
    Contact c = place(d, Vec2::Zero(), reach);
    c.forces();
    const double m = c.p().mass[c.i];
    const Vec2 f = m * c.p().acceleration[c.i];
    EXPECT_GT(f.dot(kNormal), 0.0) << d;  // outward
    EXPECT_LT((f - f.dot(kNormal) * kNormal).norm(), 1e-9 * f.norm()) << d;  // along n
    const double expected = 2.0 * m * (0.5 * kDx - d) / (kDt * kDt);
    EXPECT_NEAR(f.dot(kNormal), expected, 1e-9 * expected) << d;
    EXPECT_GT(f.dot(kNormal), previous) << d;  // grows as it goes deeper
    previous = f.dot(kNormal);
  }
  // The law alone: zero at and beyond d0, along the normal given.
  EXPECT_EQ(penalty_force(1.0, 0.5, Vec2(0.0, 1.0), 0.5, 1e-3), Vec2::Zero());
  EXPECT_GT(penalty_force(1.0, -0.5, Vec2(0.0, 1.0), 0.5, 1e-3).y(),
            penalty_force(1.0, 0.0, Vec2(0.0, 1.0), 0.5, 1e-3).y());
}

}  // namespace
}  // namespace sphwall
