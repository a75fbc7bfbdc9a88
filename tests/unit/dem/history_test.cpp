// Tangential history across neighbour rebuilds. Oracle: the same motion computed without any
// rebuild (a skin so large that the first list serves the whole run). A pair of grains pressed
// together by external forces is sheared by a tangential force first below the Coulomb limit
// (sticking: the spring holds), then above it (sliding); a third grain is pressed onto a plane
// wall and sheared the same way. The second run forces a rebuild (and re-sort) every 7 steps.
// Springs carried over exactly give bit-identical trajectories, so the comparison is exact; a
// lost or sign-flipped spring changes the forces at the first rebuild.
#include <gtest/gtest.h>

#include <cmath>

#include "dem_test_util.hpp"

using namespace ibdem;
using namespace ibdem::dem;
using namespace ibdem::dem::test;

namespace {

constexpr double kDt = 2e-5;
constexpr double kPress = 0.001;  // N, normal load of the pair and of the wall grain

struct ShearRun {
  std::unique_ptr<DemSystem> dem;
  int stick_seen = 0, slide_seen = 0;
};

// Shear force on B (and on C) for step s: 1x mu*F, then 10x mu*F. With the grains free to
// roll, a contact point accelerates by 7/2 Ft/m, so the pair sticks while T < 7 mu F (Ft = T/7)
// and the wall grain while T < 7/2 mu F (Ft = 2T/7): the first phase sticks, the second slides.
double shear(int s, double mu) { return (s < 1500 ? 1.0 : 10.0) * mu * kPress; }

ShearRun run(double skin, int rebuild_every) {
  EngineConfig eng;
  eng.gravity = {0, 0, 0};
  eng.skin = skin;
  std::vector<geometry::Plane> planes{{{0, 0, 0}, {0, 0, 1}}};
  ShearRun out;
  out.dem = std::make_unique<DemSystem>(ParticleConfig{}, Material{}, ContactConfig{}, eng,
                                        std::nullopt, planes);
  DemSystem& dem = *out.dem;
  const double r = 0.003;
  GrainInit a, b, c;
  a.x = {0.02, 0.0, 0.05};
  b.x = {0.02 + 2 * r - 2e-6, 0.0, 0.05};
  c.x = {0.08, 0.0, r - 1e-6};
  dem.add_grain(a);
  dem.add_grain(b);
  dem.add_grain(c);
  const double mu = dem.pair_coefficients().mu;
  for (int s = 0; s < 1800; ++s) {
    Particles& p = dem.particles();
    for (std::size_t i = 0; i < p.size(); ++i) {
      const std::uint64_t id = p.id[i];
      if (id == 0) p.external_force[i] = {kPress, 0, 0};
      if (id == 1) p.external_force[i] = {-kPress, shear(s, mu), 0};
      if (id == 2) p.external_force[i] = {shear(s, mu), 0, -kPress};
    }
    if (rebuild_every > 0 && s % rebuild_every == 0) dem.invalidate_neighbours();
    dem.step(kDt);
    for (const ContactInfo& ci : dem.contacts()) {
      const double ft = norm(ci.tangential_force), fn = norm(ci.normal_force);
      if (ft > 0.05 * mu * fn && ft < 0.9 * mu * fn) ++out.stick_seen;
      if (std::abs(ft - mu * fn) < 1e-9 * fn) ++out.slide_seen;
    }
  }
  return out;
}

}  // namespace

TEST(DemHistory, SpringsSurviveForcedRebuildsBitIdentically) {
  ShearRun ref = run(0.05, 0);
  ShearRun forced = run(0.0006, 7);
  EXPECT_EQ(ref.dem->neighbour_builds(), 1u);
  EXPECT_GT(forced.dem->neighbour_builds(), 250u);
  // Both regimes were exercised, for the pair and for the wall contact.
  EXPECT_GT(ref.stick_seen, 1000);
  EXPECT_GT(ref.slide_seen, 300);
  const ContactCounts cc = forced.dem->contact_counts();
  EXPECT_EQ(cc.grain_grain, 1u);
  EXPECT_EQ(cc.grain_wall, 1u);
  expect_identical(snapshot(*ref.dem), snapshot(*forced.dem));
}

TEST(DemHistory, RemovalOfAnotherGrainKeepsSprings) {
  // Removing a grain compacts the arrays (indices shift); the springs of the others stay.
  ShearRun ref = run(0.05, 0);
  ShearRun other = run(0.0006, 0);
  expect_identical(snapshot(*ref.dem), snapshot(*other.dem));
  GrainInit extra;
  extra.x = {0.2, 0.2, 0.2};
  // Add then remove a far grain placed before the others in storage after the re-sort.
  DemSystem& d = *other.dem;
  const std::uint64_t id = d.add_grain(extra);
  d.step(kDt);
  ref.dem->step(kDt);
  EXPECT_EQ(d.remove_ids({id}), 1u);
  for (int s = 0; s < 200; ++s) {
    d.step(kDt);
    ref.dem->step(kDt);
  }
  expect_identical(snapshot(*ref.dem), snapshot(*other.dem));
}
