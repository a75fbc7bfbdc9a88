// Rolling resistance in the DEM engine (dem/contact/rolling_friction.hpp, dem_system.hpp): the
// engine's contract with the option on. Oracles, exact (bit-identical, no tolerance):
//  - 1 and 2 OpenMP threads give the same bed with cdt and with epsd2;
//  - epsd2's rolling springs (per pair and per wall slot) are carried across neighbour rebuilds
//    by id pair: a run rebuilt every 7 steps equals one that never rebuilds;
//  - a state()/set_state() round trip continues bit-identically (the springs are in the state),
//    also when the state was taken with the list invalid;
//  - a state without rolling springs (a checkpoint written before they existed) loads, the
//    springs starting at zero; a run without epsd2 drops them;
//  - mu_r = 0 with either model is the engine without the option (the pinned outputs check the
//    program; here the bed).
#include <gtest/gtest.h>
#include <omp.h>

#include "dem_test_util.hpp"

using namespace ibdem;
using namespace ibdem::dem;
using namespace ibdem::dem::test;

namespace {

constexpr double kDt = 2e-5;

ContactConfig rolling(RollingModel m, double mu_r = 0.1) {
  ContactConfig c;
  c.rolling_friction = mu_r;
  c.rolling_model = m;
  return c;
}

std::unique_ptr<DemSystem> bed(const ContactConfig& c, std::uint64_t seed = 7) {
  return lattice_bed(8, 8, 9, seed, 0.1, 0.2, true, c);  // 576 grains: parallel loops on
}

Snapshot run(const ContactConfig& c, int threads, int steps) {
  const int saved = omp_get_max_threads();
  omp_set_num_threads(threads);
  auto dem = bed(c);
  for (int s = 0; s < steps; ++s) dem->step(kDt);
  omp_set_num_threads(saved);
  return snapshot(*dem);
}

}  // namespace

TEST(DemRolling, OneAndTwoThreadsAreBitIdentical) {
  for (RollingModel m : {RollingModel::cdt, RollingModel::epsd2}) {
    expect_identical(run(rolling(m), 1, 300), run(rolling(m), 2, 300));
  }
}

TEST(DemRolling, ZeroCoefficientIsTheEngineWithoutTheOption) {
  const Snapshot plain = run(ContactConfig{}, 1, 300);
  expect_identical(plain, run(rolling(RollingModel::cdt, 0.0), 1, 300));
  expect_identical(plain, run(rolling(RollingModel::epsd2, 0.0), 1, 300));
}

TEST(DemRolling, TheOptionChangesTheBed) {
  const Snapshot plain = run(ContactConfig{}, 1, 300);
  const Snapshot cdt = run(rolling(RollingModel::cdt), 1, 300);
  const Snapshot epsd2 = run(rolling(RollingModel::epsd2), 1, 300);
  EXPECT_NE(plain.by_id.at(0), cdt.by_id.at(0));
  EXPECT_NE(plain.by_id.at(0), epsd2.by_id.at(0));
  EXPECT_NE(cdt.by_id.at(0), epsd2.by_id.at(0));
}

// As DemHistory.SpringsSurviveForcedRebuildsBitIdentically (history_test.cpp) for the rolling
// springs: a pair pressed together and a grain pressed onto the floor, each turned by an
// external torque first below the rolling limit (the spring holds), then above it (rolls);
// the reference never rebuilds its list (a huge skin), the other rebuilds every 7 steps.
TEST(DemRolling, Epsd2SpringsSurviveForcedRebuildsBitIdentically) {
  auto run = [](double skin, int rebuild_every, int* held, int* rolled) {
    EngineConfig eng;
    eng.gravity = {0, 0, 0};
    eng.skin = skin;
    const std::vector<geometry::Plane> planes{{{0, 0, 0}, {0, 0, 1}}};
    auto dem = std::make_unique<DemSystem>(ParticleConfig{}, Material{},
                                           rolling(RollingModel::epsd2), eng, std::nullopt, planes);
    const double r = 0.003, press = 0.001;
    GrainInit a, b, c;
    a.x = {0.02, 0.0, 0.05};
    b.x = {0.02 + 2 * r - 2e-6, 0.0, 0.05};
    c.x = {0.08, 0.0, r - 1e-6};
    dem->add_grain(a);
    dem->add_grain(b);
    dem->add_grain(c);
    const double limit = 0.1 * press * r;  // ~ mu_r F_n L (L = R* = r/2 for the pair, r wall)
    for (int s = 0; s < 1800; ++s) {
      const double torque = (s < 1200 ? 0.2 : 3.0) * limit;
      Particles& p = dem->particles();
      for (std::size_t i = 0; i < p.size(); ++i) {
        const std::uint64_t id = p.id[i];
        if (id == 0) p.external_force[i] = {press, 0, 0};
        if (id == 1) {
          p.external_force[i] = {-press, 0, 0};
          p.external_torque[i] = {0, 0, torque};
        }
        if (id == 2) {
          p.external_force[i] = {0, 0, -press};
          p.external_torque[i] = {0, torque, 0};
        }
      }
      if (rebuild_every > 0 && s % rebuild_every == 0) dem->invalidate_neighbours();
      dem->step(kDt);
      const std::size_t ic = static_cast<std::size_t>(dem->index_of(2));
      const double w = std::abs(dem->particles().omega[ic].y);
      if (s > 200 && s < 1200 && w < 1.0) ++*held;
      if (s > 1300 && w > 1.0) ++*rolled;
    }
    return dem;
  };
  int held0 = 0, rolled0 = 0, held1 = 0, rolled1 = 0;
  auto ref = run(0.05, 0, &held0, &rolled0);
  auto forced = run(0.0006, 7, &held1, &rolled1);
  EXPECT_EQ(ref->neighbour_builds(), 1u);
  EXPECT_GT(forced->neighbour_builds(), 250u);
  EXPECT_GT(held0, 900);    // the spring held the wall grain below the limit
  EXPECT_GT(rolled0, 400);  // and let it roll above
  expect_identical(snapshot(*ref), snapshot(*forced));
}

TEST(DemRolling, Epsd2StateRoundTripContinuesBitIdentically) {
  const ContactConfig c = rolling(RollingModel::epsd2);
  auto ref = lattice_bed(6, 6, 6, 9, 0.1, 0.05, true, c);
  for (int s = 0; s < 700; ++s) ref->step(kDt);
  const DemState mid = ref->state();
  EXPECT_FALSE(mid.roll_pairs.empty());  // the pair springs are in the state
  bool wall_spring = false;
  for (const Vec3& m : mid.particles.wall_roll) wall_spring = wall_spring || norm(m) > 0.0;
  EXPECT_TRUE(wall_spring);  // and those on the floor
  for (int s = 0; s < 800; ++s) ref->step(kDt);
  auto restarted = lattice_bed(6, 6, 6, 99, 0.0, 0.0, true, c);
  restarted->set_state(mid);
  for (int s = 0; s < 800; ++s) restarted->step(kDt);
  expect_identical(snapshot(*ref), snapshot(*restarted));
  // The springs matter: the same restart without the pair springs ends elsewhere.
  DemState lost = mid;
  lost.roll_pairs.clear();
  auto without = lattice_bed(6, 6, 6, 99, 0.0, 0.0, true, c);
  without->set_state(lost);
  for (int s = 0; s < 800; ++s) without->step(kDt);
  EXPECT_NE(snapshot(*ref).by_id, snapshot(*without).by_id);
}

TEST(DemRolling, Epsd2StateTakenWhileListInvalidAlsoContinues) {
  const ContactConfig c = rolling(RollingModel::epsd2);
  auto ref = lattice_bed(5, 5, 4, 3, 0.1, 0.05, true, c);
  for (int s = 0; s < 500; ++s) ref->step(kDt);
  GrainInit g;
  g.x = {0.015, 0.015, 0.06};
  ref->add_grain(g);
  const DemState mid = ref->state();
  EXPECT_FALSE(mid.neighbours_valid);
  EXPECT_FALSE(mid.roll_pairs.empty());
  for (int s = 0; s < 500; ++s) ref->step(kDt);
  auto restarted = lattice_bed(5, 5, 4, 99, 0.0, 0.0, true, c);
  restarted->set_state(mid);
  for (int s = 0; s < 500; ++s) restarted->step(kDt);
  expect_identical(snapshot(*ref), snapshot(*restarted));
}

TEST(DemRolling, StateWithoutRollingSpringsLoads) {
  // A state of a run without epsd2 (as an older checkpoint: no springs) into an epsd2 system,
  // and an epsd2 state into a system without it (its springs dropped).
  auto plain = lattice_bed(4, 4, 3, 3, 0.1, 0.05);
  for (int s = 0; s < 300; ++s) plain->step(kDt);
  DemState old = plain->state();
  EXPECT_TRUE(old.roll_pairs.empty());
  EXPECT_TRUE(old.particles.wall_roll.empty());
  auto with = lattice_bed(4, 4, 3, 99, 0.0, 0.0, true, rolling(RollingModel::epsd2));
  EXPECT_NO_THROW(with->set_state(old));
  for (int s = 0; s < 100; ++s) with->step(kDt);
  EXPECT_EQ(with->particles().wall_roll.size(),
            with->size() * static_cast<std::size_t>(with->particles().wall_slots));
  auto without = lattice_bed(4, 4, 3, 99);
  EXPECT_NO_THROW(without->set_state(with->state()));
  EXPECT_TRUE(without->particles().wall_roll.empty());
  for (int s = 0; s < 10; ++s) without->step(kDt);
}
