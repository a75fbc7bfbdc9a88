// Grains with prescribed motion (dem::Motion, particles.hpp): fixed grains never move, prescribed
// ones drift at the velocity they were given, and both still have their forces computed and
// stored. Oracles: the semantics of dem_system.hpp taken literally — a fixed grain's x, v, omega
// keep their bits; a prescribed grain's x is x0 + N dt v to round-off and its v, omega keep their
// bits; the stored force on a fixed grain touched by one free grain (no gravity) is exactly minus
// the free one's (the pair force is added to one and subtracted from the other), and equals the
// reaction of the contact reported by contacts(); momentum is not conserved (the fixed grain
// absorbs it). The motion flag follows its grain through sorting, compaction, state()/set_state()
// and a checkpoint; a checkpoint written before the flag existed restores every grain free.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <map>

#include "../io/temp_dir.hpp"
#include "app/run_checkpoint.hpp"
#include "dem_test_util.hpp"

using namespace ibdem;
using namespace ibdem::dem;
using namespace ibdem::dem::test;

namespace {

constexpr double kDt = 1e-6;

// Two or more grains, no gravity, no walls, no box.
std::unique_ptr<DemSystem> empty_space() {
  EngineConfig ec;
  ec.gravity = Vec3{};
  return std::make_unique<DemSystem>(ParticleConfig{}, Material{}, ContactConfig{}, ec);
}

GrainInit grain(const Vec3& x, const Vec3& v, Motion m, const Vec3& omega = {}) {
  GrainInit g;
  g.x = x;
  g.v = v;
  g.omega = omega;
  g.motion = m;
  return g;
}

void expect_bits(const Vec3& a, const Vec3& b) {
  for (int d = 0; d < 3; ++d) EXPECT_EQ(a[d], b[d]) << "component " << d;
}

}  // namespace

TEST(DemMotion, AddGrainStoresTheMotionAndZeroesAFixedGrainsVelocity) {
  auto dem = empty_space();
  dem->add_grain(grain({0, 0, 0}, {1, 2, 3}, Motion::fixed, {4, 5, 6}));
  dem->add_grain(grain({0.1, 0, 0}, {1, 2, 3}, Motion::prescribed, {4, 5, 6}));
  dem->add_grain(grain({0.2, 0, 0}, {1, 2, 3}, Motion::free, {4, 5, 6}));
  dem->add_grain({{0.3, 0, 0}, {}, {}, 0.0, 0.0, -1});  // positional init: free by default
  const Particles& p = dem->particles();
  ASSERT_EQ(p.motion.size(), 4u);
  EXPECT_EQ(p.motion_of(0), Motion::fixed);
  EXPECT_EQ(p.motion_of(1), Motion::prescribed);
  EXPECT_EQ(p.motion_of(2), Motion::free);
  EXPECT_EQ(p.motion_of(3), Motion::free);
  expect_bits(p.v[0], Vec3{});
  expect_bits(p.omega[0], Vec3{});
  expect_bits(p.v[1], Vec3{1, 2, 3});
  expect_bits(p.omega[1], Vec3{4, 5, 6});
}

TEST(DemMotion, FixedGrainStaysPutAndTheFreeOneRebounds) {
  auto dem = empty_space();
  const double d = ParticleConfig{}.diameter;
  const Vec3 x_fixed{0.01, -0.02, 0.03};
  const double speed = 0.5;
  dem->add_grain(grain(x_fixed, {}, Motion::fixed));
  dem->add_grain(grain(x_fixed + Vec3{d + 1e-4, 1e-4, 0}, {-speed, 0, 0}, Motion::free));
  const double m = dem->mass_of(0.5 * d);
  const double p0 = -m * speed;  // momentum along x of the pair before the impact
  bool touched = false;
  std::size_t checked = 0;
  for (int s = 0; s < 4000; ++s) {
    dem->step(kDt);
    const Particles& p = dem->particles();
    const std::size_t f = p.motion_of(0) == Motion::fixed ? 0 : 1, g = 1 - f;
    ASSERT_EQ(p.motion_of(f), Motion::fixed);
    expect_bits(p.x[f], x_fixed);
    expect_bits(p.v[f], Vec3{});
    expect_bits(p.omega[f], Vec3{});
    const std::vector<ContactInfo> c = dem->contacts();
    if (c.empty()) continue;
    touched = true;
    ASSERT_EQ(c.size(), 1u);
    // The fixed grain's stored force is exactly minus the free one's (no gravity, no walls)...
    expect_bits(p.force[f], -p.force[g]);
    expect_bits(p.torque[f], p.torque[g]);  // equal radii: equal levers, same sign
    // ...and the reaction of the reported contact force on i.
    const Vec3 fi = c[0].normal_force + c[0].tangential_force;
    const Vec3 on_fixed = c[0].i == f ? fi : -fi;
    EXPECT_GT(norm(p.force[f]), 0.0);
    EXPECT_LT(norm(p.force[f] - on_fixed), 1e-12 * norm(on_fixed));
    ++checked;
  }
  EXPECT_TRUE(touched);
  EXPECT_GT(checked, 10u);
  EXPECT_TRUE(dem->contacts().empty());  // the contact is over
  const Particles& p = dem->particles();
  const std::size_t g = p.motion_of(0) == Motion::free ? 0 : 1;
  EXPECT_GT(p.v[g].x, 0.1 * speed);  // rebounds (e = 0.5 in the paper's material)
  EXPECT_LT(p.v[g].x, speed);
  // Momentum is not conserved: the fixed grain took it.
  EXPECT_GT(m * p.v[g].x - p0, 0.5 * m * speed);
}

TEST(DemMotion, PrescribedGrainMovesAtItsVelocityAndPushesAFreeGrain) {
  auto dem = empty_space();
  const double d = ParticleConfig{}.diameter;
  const Vec3 x0{0.001, 0.002, -0.003}, v{0.3, 0.0, 0.0}, w{0.0, 0.0, 7.0};
  dem->add_grain(grain(x0, v, Motion::prescribed, w));
  dem->add_grain(grain(x0 + Vec3{d + 2e-4, 5e-4, 0}, {}, Motion::free));
  const int n_steps = 5000;
  double max_force = 0.0;
  for (int s = 1; s <= n_steps; ++s) {
    dem->step(kDt);
    const Particles& p = dem->particles();
    const std::size_t k = p.motion_of(0) == Motion::prescribed ? 0 : 1;
    expect_bits(p.v[k], v);
    expect_bits(p.omega[k], w);
    const Vec3 expect = x0 + (s * kDt) * v;
    EXPECT_LT(norm(p.x[k] - expect), 4.0 * s * 1e-16 * norm(x0 + Vec3{1e-3, 1e-3, 1e-3}))
        << "step " << s;
    max_force = std::max(max_force, norm(p.force[k]));
  }
  EXPECT_GT(max_force, 0.0);  // it was pushed back, and did not yield
  const Particles& p = dem->particles();
  const std::size_t k = p.motion_of(0) == Motion::prescribed ? 0 : 1, j = 1 - k;
  EXPECT_GT(p.v[j].x, 0.0);  // the free grain was pushed along +x
  EXPECT_GT(p.x[j].x, x0.x + d + 2e-4);
  EXPECT_NE(p.omega[j].z, 0.0);  // and set spinning by the prescribed spin (friction)
}

TEST(DemMotion, MixedBedIsBitIdenticalOnOneAndTwoThreads) {
  // Every fifth grain of a 576-grain bed (parallel loops on) fixed, every seventh prescribed.
  auto run = [](int threads) {
    const int saved = omp_get_max_threads();
    omp_set_num_threads(threads);
    auto dem = lattice_bed(8, 8, 9, 7, 0.1, 0.2);
    Particles& p = dem->particles();
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p.id[i] % 5 == 0) {
        p.motion[i] = static_cast<std::uint8_t>(Motion::fixed);
        p.v[i] = p.omega[i] = Vec3{};
      } else if (p.id[i] % 7 == 0) {
        p.motion[i] = static_cast<std::uint8_t>(Motion::prescribed);
      }
    }
    for (int s = 0; s < 250; ++s) dem->step(2e-5);
    omp_set_num_threads(saved);
    return snapshot(*dem);
  };
  expect_identical(run(1), run(2));
}

TEST(DemMotion, MotionFollowsItsGrainThroughSortingRemovalAndState) {
  auto dem = lattice_bed(6, 6, 5, 21, 0.1, 0.2);
  // Extra grains above the bed with each motion in turn, ids 180.. (expected motion by id).
  std::map<std::uint64_t, Motion> expect;
  for (std::uint64_t id = 0; id < dem->size(); ++id) expect[id] = Motion::free;
  const Motion kinds[3] = {Motion::fixed, Motion::prescribed, Motion::free};
  for (int k = 0; k < 9; ++k) {
    const Motion m = kinds[k % 3];
    const Vec3 x{0.005 + 0.0068 * (k % 5), k < 5 ? 0.01 : 0.025, 0.04};
    expect[dem->add_grain(grain(x, {0.0, 0.05, -0.01}, m))] = m;
  }
  auto check = [&](const DemSystem& s) {
    const Particles& p = s.particles();
    ASSERT_EQ(p.motion.size(), p.size());
    ASSERT_EQ(p.size(), expect.size());
    for (std::size_t i = 0; i < p.size(); ++i) EXPECT_EQ(p.motion_of(i), expect.at(p.id[i]));
  };
  const std::uint64_t v0 = dem->layout_version();
  for (int s = 0; s < 400; ++s) dem->step(2e-5);
  EXPECT_GT(dem->neighbour_builds(), 1u);
  EXPECT_NE(dem->layout_version(), v0);
  check(*dem);
  // Storage order was changed by the sort (else this test checks less than it says).
  bool permuted = false;
  for (std::size_t i = 0; i < dem->size(); ++i) permuted = permuted || dem->particles().id[i] != i;
  EXPECT_TRUE(permuted);

  // Remove some grains, among them a fixed and a prescribed one, and rebuild.
  const std::uint64_t n_bed = 180;
  const std::vector<std::uint64_t> gone{2, 50, n_bed + 0, n_bed + 4, 101};
  EXPECT_EQ(dem->remove_ids(gone), gone.size());
  for (std::uint64_t id : gone) expect.erase(id);
  check(*dem);
  for (int s = 0; s < 200; ++s) dem->step(2e-5);
  check(*dem);

  // state() / set_state() into a fresh system, then the same next steps.
  const DemState mid = dem->state();
  ASSERT_EQ(mid.particles.motion.size(), mid.particles.size());
  auto other = lattice_bed(6, 6, 5, 99);
  other->set_state(mid);
  check(*other);
  for (int s = 0; s < 300; ++s) {
    dem->step(2e-5);
    other->step(2e-5);
  }
  check(*other);
  expect_identical(snapshot(*dem), snapshot(*other));
}

TEST(DemMotion, StateWithoutMotionRestoresAllFreeAndBadMotionIsRejected) {
  auto dem = lattice_bed(4, 4, 3, 5, 0.1, 0.1);
  dem->add_grain(grain({0.01, 0.01, 0.05}, {}, Motion::fixed));
  for (int s = 0; s < 50; ++s) dem->step(2e-5);
  DemState s = dem->state();
  s.particles.motion.clear();  // as a state written before the field existed
  auto other = lattice_bed(4, 4, 3, 6);
  other->set_state(s);
  const Particles& p = other->particles();
  ASSERT_EQ(p.motion.size(), p.size());
  for (std::size_t i = 0; i < p.size(); ++i) EXPECT_EQ(p.motion_of(i), Motion::free);

  DemState bad = dem->state();
  bad.particles.motion[0] = 7;
  EXPECT_THROW(other->set_state(bad), Error);
  bad.particles.motion.pop_back();
  EXPECT_THROW(other->set_state(bad), Error);
}

namespace {

// The DEM sections of a checkpoint as written before Particles::motion existed.
void write_legacy_grains(io::ArchiveWriter& ar, const DemState& s) {
  const Particles& p = s.particles;
  ar.write_value("dem.time", s.time);
  ar.write_value("dem.step_count", s.step_count);
  ar.write_value("dem.next_id", s.next_id);
  ar.write_value("dem.neighbours_valid", static_cast<std::uint8_t>(s.neighbours_valid));
  ar.write_value("dem.wall_slots", static_cast<std::int32_t>(p.wall_slots));
  ar.write("p.id", p.id);
  ar.write("p.radius", p.radius);
  ar.write("p.mass", p.mass);
  ar.write("p.inv_mass", p.inv_mass);
  ar.write("p.inv_inertia", p.inv_inertia);
  ar.write("p.x", p.x);
  ar.write("p.v", p.v);
  ar.write("p.omega", p.omega);
  ar.write("p.force", p.force);
  ar.write("p.torque", p.torque);
  ar.write("p.external_force", p.external_force);
  ar.write("p.external_torque", p.external_torque);
  ar.write("p.insertion_time", p.insertion_time);
  ar.write("p.quadrant", p.quadrant);
  ar.write("p.x_ref", p.x_ref);
  ar.write("p.wall_hint", p.wall_hint);
  ar.write("p.wall_xi", p.wall_xi);
  ar.write("dem.pairs", s.pairs);
}

}  // namespace

TEST(DemMotion, CheckpointKeepsTheMotionAndAnOlderOneLoadsAllFree) {
  io::test::TempDir dir;
  auto dem = lattice_bed(4, 4, 3, 8, 0.1, 0.1);
  const std::uint64_t fixed_id = dem->add_grain(grain({0.01, 0.01, 0.05}, {}, Motion::fixed));
  const std::uint64_t moving_id =
      dem->add_grain(grain({0.015, 0.01, 0.06}, {0, 0, 0.1}, Motion::prescribed));
  for (int s = 0; s < 50; ++s) dem->step(2e-5);
  {
    io::ArchiveWriter w(dir / "new.bin", "");
    write_run_state(w, app::RunCounters{}, app::RunParts{*dem});
    w.commit();
  }
  {
    io::ArchiveWriter w(dir / "old.bin", "");
    write_legacy_grains(w, dem->state());
    w.commit();
  }
  auto b = lattice_bed(4, 4, 3, 9);
  app::read_grains(io::ArchiveReader(dir / "new.bin"), *b, nullptr);
  const Particles& p = b->particles();
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Motion m = p.id[i] == fixed_id    ? Motion::fixed
                     : p.id[i] == moving_id ? Motion::prescribed
                                            : Motion::free;
    EXPECT_EQ(p.motion_of(i), m);
  }
  for (int s = 0; s < 50; ++s) {
    dem->step(2e-5);
    b->step(2e-5);
  }
  expect_identical(snapshot(*dem), snapshot(*b));

  auto c = lattice_bed(4, 4, 3, 9);
  const io::ArchiveReader old(dir / "old.bin");
  ASSERT_FALSE(old.has("p.motion"));
  app::read_grains(old, *c, nullptr);
  const Particles& q = c->particles();
  ASSERT_EQ(q.motion.size(), q.size());
  for (std::size_t i = 0; i < q.size(); ++i) EXPECT_EQ(q.motion_of(i), Motion::free);
}
