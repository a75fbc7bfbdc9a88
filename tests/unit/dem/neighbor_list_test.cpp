// NeighborList and DemSystem pair search: oracle = brute force over all pairs (minimum image on
// periodic axes) on random dense packings (volume fraction ~0.6, overlaps allowed since only the
// distances matter), with per-grain radii. The comparison is exact (the same set of pairs): a
// list is either complete and free of duplicates or it is wrong, so there is no tolerance.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>
#include <vector>

#include "core/error.hpp"
#include "core/rng.hpp"
#include "dem/dem_system.hpp"
#include "dem/neighbor/neighbor_list.hpp"

using ibdem::Rng;
using ibdem::Vec3;
using namespace ibdem::dem;

namespace {

struct Packing {
  std::vector<Vec3> x;
  std::vector<double> r;
};

// n grains with radii in [r_lo, r_hi], uniform in [0, L)^3.
Packing random_packing(int n, double len, double r_lo, double r_hi, std::uint64_t seed) {
  Rng rng(seed);
  Packing p;
  for (int i = 0; i < n; ++i) {
    p.x.push_back({rng.uniform(0, len), rng.uniform(0, len), rng.uniform(0, len)});
    p.r.push_back(rng.uniform(r_lo, r_hi));
  }
  return p;
}

double min_image(double d, double len, bool periodic) {
  if (!periodic) return d;
  return d - len * std::round(d / len);
}

using PairSet = std::set<std::pair<std::size_t, std::size_t>>;

PairSet brute_force(const Packing& p, double skin, double len, const std::array<bool, 3>& per) {
  PairSet s;
  for (std::size_t i = 0; i < p.x.size(); ++i) {
    for (std::size_t j = i + 1; j < p.x.size(); ++j) {
      const Vec3 d{min_image(p.x[i].x - p.x[j].x, len, per[0]),
                   min_image(p.x[i].y - p.x[j].y, len, per[1]),
                   min_image(p.x[i].z - p.x[j].z, len, per[2])};
      const double cut = p.r[i] + p.r[j] + skin;
      if (norm2(d) < cut * cut) s.insert({i, j});
    }
  }
  return s;
}

void check_list(const std::array<bool, 3>& per, std::uint64_t seed) {
  const double len = 0.05, r_lo = 0.002, r_hi = 0.004, skin = 0.0006;
  // volume fraction ~0.6 with the mean sphere volume
  const double v_mean = 4.0 / 3.0 * 3.14159 * 0.003 * 0.003 * 0.003 * 1.15;
  const int n = static_cast<int>(0.6 * len * len * len / v_mean);
  Packing pk = random_packing(n, len, r_lo, r_hi, seed);
  PeriodicBox box{{0, 0, 0}, {len, len, len}, per};

  NeighborList nl;
  nl.setup_grid(pk.x, pk.r, skin, &box);
  std::vector<std::size_t> order;
  nl.sort_order(pk.x, order);
  Packing sorted;
  for (std::size_t k : order) {
    sorted.x.push_back(pk.x[k]);
    sorted.r.push_back(pk.r[k]);
  }
  // Sorting is a permutation.
  std::vector<std::size_t> o2 = order;
  std::sort(o2.begin(), o2.end());
  for (std::size_t k = 0; k < o2.size(); ++k) ASSERT_EQ(o2[k], k);
  // Sorting sorted data is the identity (what a restart relies on).
  std::vector<std::size_t> order2;
  nl.setup_grid(sorted.x, sorted.r, skin, &box);
  EXPECT_FALSE(nl.sort_order(sorted.x, order2));
  nl.build(sorted.x, sorted.r);

  PairSet listed;
  for (std::size_t i = 0; i < sorted.x.size(); ++i) {
    for (std::uint32_t p = nl.start[i]; p < nl.start[i + 1]; ++p) {
      const std::size_t j = nl.nbr[p];
      ASSERT_GT(j, i);
      // The stored image shift reproduces the minimum-image separation.
      const Vec3 d = sorted.x[i] - sorted.x[j] + nl.shifts[nl.shift[p]];
      for (int a = 0; a < 3; ++a) {
        ASSERT_LE(std::abs(d[a]), 0.5 * len + 1e-12);
      }
      EXPECT_TRUE(listed.insert({i, j}).second) << "duplicate pair " << i << " " << j;
    }
  }
  const PairSet expect = brute_force(sorted, skin, len, per);
  EXPECT_EQ(listed.size(), expect.size());
  EXPECT_TRUE(listed == expect);

  // Slabs: contiguous, covering all grains; a near pair's partner is in the same or the next
  // slab (what the race-free force loop relies on), far pairs only across a periodic axis.
  ASSERT_GE(nl.slab_count(), 3u);
  ASSERT_EQ(nl.slab_start.front(), 0u);
  ASSERT_EQ(nl.slab_start.back(), sorted.x.size());
  std::vector<std::size_t> slab_of(sorted.x.size());
  for (std::size_t k = 0; k < nl.slab_count(); ++k) {
    ASSERT_LE(nl.slab_start[k], nl.slab_start[k + 1]);
    for (std::size_t i = nl.slab_start[k]; i < nl.slab_start[k + 1]; ++i) slab_of[i] = k;
  }
  std::size_t far = 0;
  for (std::size_t i = 0; i < sorted.x.size(); ++i) {
    for (std::uint32_t p = nl.start[i]; p < nl.start[i + 1]; ++p) {
      const std::size_t gap = slab_of[nl.nbr[p]] - slab_of[i];
      if (p < nl.near_end[i]) {
        ASSERT_LE(gap, 1u);
      } else {
        ASSERT_GT(gap, 1u);
        ++far;
      }
    }
  }
  EXPECT_EQ(far > 0, nl.has_far_pairs());
  if (!per[0] && !per[1] && !per[2]) {
    EXPECT_EQ(far, 0u);
  }
}

}  // namespace

TEST(NeighborList, MatchesBruteForceOpen) { check_list({false, false, false}, 11); }
TEST(NeighborList, MatchesBruteForcePeriodicXY) { check_list({true, true, false}, 12); }
TEST(NeighborList, MatchesBruteForcePeriodicXYZ) { check_list({true, true, true}, 13); }

TEST(NeighborList, PeriodicBoxBelowThreeCutoffsIsRejected) {
  NeighborList nl;
  std::vector<Vec3> x{{0.001, 0.001, 0.001}};
  std::vector<double> r{0.003};
  PeriodicBox box{{0, 0, 0}, {0.015, 0.015, 0.015}, {true, false, false}};
  EXPECT_THROW(nl.setup_grid(x, r, 0.0006, &box), ibdem::Error);
}

// Through the engine: after a step (sort, wrap, list), the reported contacts are exactly the
// overlapping pairs of a brute-force search on the engine's own positions.
TEST(DemSystem, ContactsMatchBruteForceOverlapsPeriodic) {
  const double len = 0.04;
  Packing pk = random_packing(300, len, 0.002, 0.0035, 21);
  PeriodicBox box{{0, 0, 0}, {len, len, len}, {true, true, false}};
  EngineConfig eng;
  eng.gravity = {0, 0, 0};
  DemSystem dem(ParticleConfig{}, Material{}, ContactConfig{}, eng, std::nullopt, {}, box);
  for (std::size_t i = 0; i < pk.x.size(); ++i) {
    GrainInit g;
    // Some grains start outside the box to exercise the wrap.
    g.x = pk.x[i] + Vec3{i % 3 == 0 ? len : 0.0, i % 5 == 0 ? -len : 0.0, 0.0};
    g.radius = pk.r[i];
    dem.add_grain(g);
  }
  dem.step(1e-9);
  const Particles& p = dem.particles();
  Packing now{p.x, p.radius};
  for (const Vec3& x : p.x) {
    EXPECT_GE(x.x, 0.0);
    EXPECT_LT(x.x, len);
    EXPECT_GE(x.y, 0.0);
    EXPECT_LT(x.y, len);
  }
  PairSet expect = brute_force(now, 0.0, len, box.periodic);
  PairSet got;
  for (const ContactInfo& c : dem.contacts()) {
    ASSERT_EQ(c.kind, ContactKind::grain_grain);
    got.insert({std::min(c.i, c.j), std::max(c.i, c.j)});
  }
  EXPECT_FALSE(expect.empty());
  EXPECT_TRUE(got == expect);
  EXPECT_EQ(dem.contact_counts().grain_grain, expect.size());
}

// A box periodic in x, long in x, open in y and z: the slow axis of the cell numbering is the
// periodic one, so pairs across x = 0 are "far" pairs (serial pass). Same brute-force oracle.
TEST(DemSystem, ContactsMatchBruteForceWithFarPairs) {
  const double len = 0.12;
  Rng rng(31);
  PeriodicBox box{{0, 0, 0}, {len, 0.02, 0.02}, {true, false, false}};
  EngineConfig eng;
  eng.gravity = {0, 0, 0};
  DemSystem dem(ParticleConfig{}, Material{}, ContactConfig{}, eng, std::nullopt, {}, box);
  Packing pk;
  for (int i = 0; i < 400; ++i) {
    GrainInit g;
    g.x = {rng.uniform(0, len), rng.uniform(0, 0.02), rng.uniform(0, 0.02)};
    g.radius = rng.uniform(0.0025, 0.0035);
    dem.add_grain(g);
  }
  dem.step(1e-9);
  const Particles& p = dem.particles();
  Packing now{p.x, p.radius};
  PairSet expect = brute_force(now, 0.0, len, box.periodic);
  std::size_t across = 0;
  for (const auto& [i, j] : expect) across += std::abs(now.x[i].x - now.x[j].x) > 0.5 * len;
  PairSet got;
  for (const ContactInfo& c : dem.contacts()) {
    got.insert({std::min(c.i, c.j), std::max(c.i, c.j)});
  }
  EXPECT_GT(across, 0u);
  EXPECT_TRUE(got == expect);
}

// Pair forces are equal and opposite, so in a box periodic on all axes (no walls, no gravity)
// the total momentum is conserved to round-off, whatever path (near or far pairs, fused or
// separate finishing of slabs) each pair takes; a grain kicked twice or never breaks it at once.
TEST(DemSystem, MomentumConservedInFullyPeriodicBox) {
  const double len = 0.04;
  Packing pk = random_packing(250, len, 0.0025, 0.0035, 41);
  PeriodicBox box{{0, 0, 0}, {len, len, len}, {true, true, true}};
  EngineConfig eng;
  eng.gravity = {0, 0, 0};
  DemSystem dem(ParticleConfig{}, Material{}, ContactConfig{}, eng, std::nullopt, {}, box);
  Rng rng(42);
  for (std::size_t i = 0; i < pk.x.size(); ++i) {
    GrainInit g;
    g.x = pk.x[i];
    g.radius = pk.r[i];
    g.v = {rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2)};
    dem.add_grain(g);
  }
  auto momentum = [&] {
    Vec3 m{};
    double scale = 0.0;
    const Particles& p = dem.particles();
    for (std::size_t i = 0; i < p.size(); ++i) {
      m += p.mass[i] * p.v[i];
      scale += p.mass[i] * norm(p.v[i]);
    }
    return std::pair<Vec3, double>{m, scale};
  };
  const auto [m0, s0] = momentum();
  for (int s = 0; s < 300; ++s) dem.step(2e-6);  // overlapping start: strong contacts
  const auto [m1, s1] = momentum();
  EXPECT_GT(s1, 0.1 * s0);  // things moved
  EXPECT_LT(norm(m1 - m0), 1e-12 * s0);
}
