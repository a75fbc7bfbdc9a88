// Inserter and removal at the pipe's ends. Oracles: the insertion contract (inserter.hpp) —
// grains never overlap each other or the wall and lie in the slab (exact geometric checks, no
// tolerance beyond round-off 1e-12 m); the schedule t_k = start + k/rate gives exactly
// floor((t - start) rate) + 1 requests by time t; the same seed gives bit-identical grains and
// an Rng state restored mid-way continues identically; a region filled beyond random-sequential
// packing (~38% of its volume, far below the 64% of random close packing that bounds any
// placement) refuses requests (achieved < requested); the quadrant of each grain follows the
// documented numbering from the inlet frame. Removal: grains past the outlet plane or before the
// inlet plane leave with one record each; the others keep their ids and state.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/constants.hpp"
#include "core/error.hpp"
#include "dem/dem_system.hpp"
#include "dem/insertion/inserter.hpp"
#include "geometry/pipe_path.hpp"

using namespace ibdem;
using namespace ibdem::dem;

namespace {

std::unique_ptr<DemSystem> elbow_system() {
  return std::make_unique<DemSystem>(ParticleConfig{}, Material{}, ContactConfig{}, EngineConfig{},
                                     geometry::PipePath(geometry::PipeSpec::paper_elbow()));
}

InsertionConfig config(double rate, std::uint64_t seed) {
  InsertionConfig c;
  c.rate = rate;
  c.seed = seed;
  c.region_start = 0.0;
  c.region_length = 0.0254;
  return c;
}

}  // namespace

TEST(Inserter, GrainsDoNotOverlapAndLieInTheSlab) {
  auto dem = elbow_system();
  Inserter ins(config(400.0, 3), 0.08);
  for (int k = 0; k <= 100; ++k) {
    dem->set_time(k * 1e-3);
    ins.insert_due(*dem);
  }
  const Particles& p = dem->particles();
  ASSERT_GT(p.size(), 20u);
  const geometry::PipePath& pipe = *dem->pipe();
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double r = p.radius[i];
    EXPECT_LE(pipe.query(p.x[i]).signed_distance, -r + 1e-12);
    EXPECT_GE(p.x[i].x, r - 1e-12);
    EXPECT_LE(p.x[i].x, 0.0254 - r + 1e-12);
    EXPECT_EQ(p.v[i], (Vec3{0.08, 0.0, 0.0}));  // inlet speed along the axis
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      EXPECT_GE(norm(p.x[i] - p.x[j]), r + p.radius[j] - 1e-12);
    }
  }
}

TEST(Inserter, ScheduleRequestsGrainKAtStartPlusKOverRate) {
  auto dem = elbow_system();
  InsertionConfig c = config(50.0, 1);
  c.start_time = 0.1;
  c.speed = 0.05;
  Inserter ins(c, 0.08);
  EXPECT_DOUBLE_EQ(ins.speed(), 0.05);
  dem->set_time(0.0999);
  EXPECT_EQ(ins.insert_due(*dem), 0u);
  EXPECT_EQ(ins.requested(), 0u);
  dem->set_time(0.1);
  ins.insert_due(*dem);
  EXPECT_EQ(ins.requested(), 1u);
  dem->set_time(0.1 + 0.1001);  // requests k = 1..5 become due
  ins.insert_due(*dem);
  EXPECT_EQ(ins.requested(), 6u);
  EXPECT_EQ(ins.achieved(), 6u);  // an empty region takes them all
  EXPECT_EQ(dem->size(), 6u);
  EXPECT_DOUBLE_EQ(ins.request_time(5), 0.2);
}

TEST(Inserter, SameSeedSameGrainsAndStateRoundTrip) {
  auto a = elbow_system(), b = elbow_system(), c = elbow_system(), d = elbow_system();
  Inserter ia(config(200.0, 42), 0.08), ib(config(200.0, 42), 0.08), ic(config(200.0, 43), 0.08);
  Inserter id_(config(200.0, 7), 0.08);
  for (int k = 0; k <= 50; ++k) {
    for (DemSystem* s : {a.get(), b.get(), c.get(), d.get()}) s->set_time(k * 1e-3);
    ia.insert_due(*a);
    ib.insert_due(*b);
    ic.insert_due(*c);
    if (k == 25) {
      // d continues from a's state half-way, with a's grains so far.
      d->set_state(a->state());
      id_.set_state(ia.state());
    }
    if (k > 25) id_.insert_due(*d);
  }
  ASSERT_EQ(a->size(), b->size());
  ASSERT_EQ(a->size(), d->size());
  bool differs = a->size() != c->size();
  for (std::size_t i = 0; i < a->size(); ++i) {
    EXPECT_EQ(a->particles().x[i], b->particles().x[i]);
    EXPECT_EQ(a->particles().x[i], d->particles().x[i]);
    EXPECT_EQ(a->particles().id[i], d->particles().id[i]);
    if (i < c->size()) differs = differs || !(a->particles().x[i] == c->particles().x[i]);
  }
  EXPECT_TRUE(differs);
  EXPECT_EQ(ia.achieved(), id_.achieved());
  EXPECT_EQ(ia.state().rng, id_.state().rng);
}

TEST(Inserter, FullRegionRefusesRequests) {
  auto dem = elbow_system();
  Inserter ins(config(1.0e5, 9), 0.08);
  dem->set_time(0.01);  // 1001 requests at once into a slab holding a few dozen grains
  const std::size_t n = ins.insert_due(*dem);
  EXPECT_EQ(ins.requested(), 1001u);
  EXPECT_EQ(ins.achieved(), n);
  EXPECT_LT(ins.achieved(), ins.requested());
  const double r = 0.003, big_r = 0.0127;
  const double slab = kPi * big_r * big_r * 0.0254;
  const double fraction = n * (4.0 / 3.0 * kPi * r * r * r) / slab;
  EXPECT_GT(fraction, 0.15);  // it did fill up
  EXPECT_LT(fraction, 0.64);
  // A later request into the full slab mostly fails too.
  dem->set_time(0.0101);
  const std::uint64_t before = ins.achieved();
  ins.insert_due(*dem);
  EXPECT_EQ(ins.requested(), 1011u);
  EXPECT_LT(ins.achieved() - before, 10u);
}

TEST(Inserter, QuadrantsFollowTheInletFrame) {
  auto dem = elbow_system();
  Inserter ins(config(2000.0, 5), 0.08);
  dem->set_time(0.05);
  ins.insert_due(*dem);
  const Particles& p = dem->particles();
  int count[4] = {0, 0, 0, 0};
  for (std::size_t i = 0; i < p.size(); ++i) {
    // Paper elbow: t = +x, e2 = +z (top), e1 = e2 x t = +y.
    const double y = p.x[i].y, z = p.x[i].z;
    const int expect = z >= 0 ? (y >= 0 ? 0 : 1) : (y < 0 ? 2 : 3);
    EXPECT_EQ(p.quadrant[i], expect);
    EXPECT_EQ(Inserter::quadrant(*dem->pipe(), p.x[i]), expect);
    ++count[expect];
  }
  for (int q = 0; q < 4; ++q) EXPECT_GT(count[q], 3) << "quadrant " << q;
}

TEST(Inserter, RejectsImpossibleConfigurations) {
  EXPECT_THROW(Inserter(config(0.0, 1), 0.08), InputError);
  InsertionConfig c = config(10.0, 1);
  c.region_length = 0.004;  // shorter than a grain
  Inserter ins(c, 0.08);
  auto dem = elbow_system();
  EXPECT_THROW(ins.insert_due(*dem), InputError);
}

TEST(DemRemoval, ExitsAtBothEndsAreRecorded) {
  auto dem = elbow_system();
  GrainInit stay, out, back;
  stay.x = {0.03, 0.0, 0.0};
  out.x = {0.0889, 0.0, 0.1530};  // past the outlet plane z = 0.1524
  out.v = {0.0, 0.0, 0.1};
  out.insertion_time = 0.5;
  out.quadrant = 2;
  back.x = {-0.0005, 0.001, 0.0};  // before the inlet plane x = 0
  const std::uint64_t id_stay = dem->add_grain(stay);
  const std::uint64_t id_out = dem->add_grain(out);
  const std::uint64_t id_back = dem->add_grain(back);
  dem->set_time(1.25);
  std::vector<ExitRecord> rec;
  EXPECT_EQ(dem->remove_exited(rec), 2u);
  ASSERT_EQ(rec.size(), 2u);
  EXPECT_EQ(dem->size(), 1u);
  EXPECT_EQ(dem->particles().id[0], id_stay);
  EXPECT_EQ(dem->particles().x[0], stay.x);
  for (const ExitRecord& e : rec) {
    EXPECT_EQ(e.time, 1.25);
    if (e.id == id_out) {
      EXPECT_EQ(e.end, PipeEnd::outlet);
      EXPECT_EQ(e.x, out.x);
      EXPECT_EQ(e.v, out.v);
      EXPECT_EQ(e.insertion_time, 0.5);
      EXPECT_EQ(e.quadrant, 2);
    } else {
      EXPECT_EQ(e.id, id_back);
      EXPECT_EQ(e.end, PipeEnd::inlet);
    }
  }
  // Nothing left to remove; the engine keeps stepping.
  EXPECT_EQ(dem->remove_exited(rec), 0u);
  dem->step(2e-5);
  EXPECT_EQ(dem->size(), 1u);
}

TEST(DemSystem, EmptySystemSteps) {
  auto dem = elbow_system();
  for (int s = 0; s < 10; ++s) dem->step(2e-5);
  EXPECT_EQ(dem->size(), 0u);
  EXPECT_EQ(dem->contact_counts().grain_grain, 0u);
  EXPECT_TRUE(dem->contacts().empty());
  EXPECT_NEAR(dem->time(), 10 * 2e-5, 1e-15);
}

// The app's loop in small: insert, step, remove. Grains shot in at 0.8 m/s reach the bend and
// hit its walls; they stay inside the wall (a centre beyond R - r + a small overlap would mean a
// lost or wrong wall contact), ids stay unique, every grain is either in the pipe or recorded.
TEST(DemSystem, InsertedGrainsStayInsideTheElbow) {
  auto dem = elbow_system();
  Inserter ins(config(500.0, 11), 0.8);
  std::vector<ExitRecord> exits;
  double worst = -1.0, x_max = 0.0;
  for (int s = 0; s < 8000; ++s) {
    ins.insert_due(*dem);
    dem->step(2e-5);
    dem->remove_exited(exits);
    if (s % 100 == 0) {
      const Particles& p = dem->particles();
      for (std::size_t i = 0; i < p.size(); ++i) {
        worst = std::max(worst, dem->pipe()->query(p.x[i]).signed_distance);
        x_max = std::max(x_max, p.x[i].x);
      }
    }
  }
  EXPECT_GT(ins.achieved(), 20u);
  EXPECT_GT(x_max, 0.07);  // into the bend
  EXPECT_EQ(dem->size() + exits.size(), ins.achieved());
  // Centres stay inside by at least r minus a small overlap (r = 3 mm).
  EXPECT_LT(worst, -0.0029);
  std::vector<std::uint64_t> ids = dem->particles().id;
  std::sort(ids.begin(), ids.end());
  EXPECT_TRUE(std::adjacent_find(ids.begin(), ids.end()) == ids.end());
}
