// Determinism and restart of DemSystem. Oracle: the engine's own contract (dem_system.hpp) —
// every pair force is computed once into a per-pair buffer and summed per grain in list order,
// so the same state must give bit-identical results for repeated runs, for 1 and 2 OpenMP
// threads, and for a run interrupted by state()/set_state() into a fresh system. Comparisons
// are exact (no tolerance): any difference is a broken guarantee, not round-off to accept.
// The bed is a jittered lattice collapsing under gravity onto a floor in a box periodic in x
// and y (the LIGGGHTS peer bed in small), so contacts open, close, slide and cross the
// periodic faces, and neighbour lists are rebuilt (checked) during the runs.
#include <gtest/gtest.h>
#include <omp.h>

#include "dem_test_util.hpp"

using namespace ibdem::dem;
using namespace ibdem::dem::test;

namespace {

constexpr double kDt = 2e-5;

Snapshot run_bed(int threads, int steps, std::uint64_t* builds = nullptr) {
  const int saved = omp_get_max_threads();
  omp_set_num_threads(threads);
  auto dem = lattice_bed(8, 8, 9, 7, 0.1, 0.2);  // 576 grains: parallel loops on
  for (int s = 0; s < steps; ++s) dem->step(kDt);
  omp_set_num_threads(saved);
  if (builds) *builds = dem->neighbour_builds();
  return snapshot(*dem);
}

}  // namespace

TEST(DemDeterminism, SameRunTwiceIsBitIdentical) {
  std::uint64_t builds = 0;
  const Snapshot a = run_bed(1, 250, &builds);
  const Snapshot b = run_bed(1, 250);
  EXPECT_GT(builds, 2u);  // the run does rebuild its lists
  expect_identical(a, b);
}

TEST(DemDeterminism, OneAndTwoThreadsAreBitIdentical) {
  const Snapshot a = run_bed(1, 250);
  const Snapshot b = run_bed(2, 250);
  const Snapshot c = run_bed(2, 250);
  expect_identical(b, c);
  expect_identical(a, b);
}

TEST(DemDeterminism, OneAndTwoThreadsAreBitIdenticalWithFarPairs) {
  // A long bed periodic in x only: the slow axis of the cell numbering is periodic, so the
  // pairs across x = 0 take the serial far pass and their slabs are finished after it.
  auto run = [](int threads) {
    const int saved = omp_get_max_threads();
    omp_set_num_threads(threads);
    auto dem = lattice_bed(70, 3, 3, 5, 0.1, 0.2, false);
    for (int s = 0; s < 250; ++s) dem->step(kDt);
    omp_set_num_threads(saved);
    return snapshot(*dem);
  };
  expect_identical(run(1), run(2));
}

TEST(DemRestart, StateRoundTripContinuesBitIdentically) {
  auto ref = lattice_bed(6, 6, 6, 9, 0.1, 0.05);
  for (int s = 0; s < 700; ++s) ref->step(kDt);
  const DemState mid = ref->state();
  EXPECT_FALSE(mid.pairs.empty());  // springs are carried in the state
  for (int s = 0; s < 800; ++s) ref->step(kDt);

  auto restarted = lattice_bed(6, 6, 6, 99);  // same configuration and box, other content
  restarted->set_state(mid);
  EXPECT_EQ(restarted->time(), mid.time);
  for (int s = 0; s < 800; ++s) restarted->step(kDt);
  EXPECT_EQ(restarted->step_count(), ref->step_count());
  expect_identical(snapshot(*ref), snapshot(*restarted));
}

TEST(DemRestart, StateTakenWhileListInvalidAlsoContinues) {
  // A grain added just before the state is taken leaves the list invalid (springs by id).
  auto ref = lattice_bed(5, 5, 4, 3, 0.1, 0.05);
  for (int s = 0; s < 500; ++s) ref->step(kDt);
  GrainInit g;
  g.x = {0.015, 0.015, 0.06};
  ref->add_grain(g);
  const DemState mid = ref->state();
  EXPECT_FALSE(mid.neighbours_valid);
  for (int s = 0; s < 500; ++s) ref->step(kDt);
  auto restarted = lattice_bed(5, 5, 4, 99);
  restarted->set_state(mid);
  for (int s = 0; s < 500; ++s) restarted->step(kDt);
  expect_identical(snapshot(*ref), snapshot(*restarted));
}

TEST(DemRestart, WrongWallsAreRejected) {
  auto ref = lattice_bed(2, 2, 2, 3);
  DemSystem other(ParticleConfig{}, Material{}, ContactConfig{}, EngineConfig{});
  EXPECT_THROW(other.set_state(ref->state()), ibdem::Error);
}
