// WallWear (dem/wall_wear.hpp): oracles are (1) exact geometry: the element areas tile the
// wall, sum = pi D L (closed form; 1e-12 relative: a sum of ~1300 products), and the theta
// convention at points whose angle is known by construction (the bottom of the paper's
// horizontal leg is theta = 0, +y is 90 deg, the top 180 deg; the riser's +x side and the bend's
// outer wall are 0); (2) hand-computed sums for single contacts (sliding: |F_t| |v_t| dt and
// |F_n| |v_t| dt; approaching: |F_n| v_a dt; exact to rounding, 1e-15 relative); (3) the
// accumulation over a real DemSystem step equals the same formulas applied to its contacts()
// (same arithmetic: exact) and is non-zero for a grain sliding on and one pressed into the wall;
// (4) the state round trip is exact and a state of another size is refused.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/error.hpp"
#include "dem/dem_system.hpp"
#include "dem/wall_wear.hpp"
#include "geometry/pipe_path.hpp"

using namespace ibdem;
using namespace ibdem::dem;

namespace {

const double D = 0.0254, R = D / 2;

geometry::PipePath elbow() { return geometry::PipePath(geometry::PipeSpec::paper_elbow()); }

TEST(WallWear, AreasTileTheWall) {
  const auto pipe = elbow();
  WallWear w(pipe);
  EXPECT_EQ(w.n_theta(), 36);
  EXPECT_EQ(w.n_s(), 10 + 6 + 20);  // 2.5 D, pi/2 D, 5 D in elements of ~D/4
  double sum = 0.0;
  for (double a : w.area()) {
    EXPECT_GT(a, 0.0);
    sum += a;
  }
  EXPECT_NEAR(sum / (std::numbers::pi * D * pipe.length()), 1.0, 1e-12);
  // the bend's outer elements (theta near 0) are larger than its inner ones (near 180 deg)
  const int i_bend = 12;
  EXPECT_GT(w.area()[w.index(i_bend, 0)], w.area()[w.index(i_bend, 18)]);
}

TEST(WallWear, ThetaConvention) {
  const auto pipe = elbow();
  WallWear w(pipe);
  EXPECT_EQ(w.element_of({0.03, 0.0, -R}), w.index(4, 0));    // bottom of the horizontal leg
  EXPECT_EQ(w.element_of({0.03, R, 1e-9}), w.index(4, 9));    // +y: 90 deg
  EXPECT_EQ(w.element_of({0.03, -1e-9, R}), w.index(4, 18));  // top: just past 180 deg
  EXPECT_EQ(w.element_of({3.5 * D + R, 0.0, 0.1}), w.index(16 + 11, 0));  // riser, +x: s - s1 = 0.0746 m
  const double c = std::cos(std::numbers::pi / 4);
  // bend outer wall at 45 degrees: centre (2.5 D, 0, D), outward along (sin, 0, -cos)
  const Vec3 outer{2.5 * D + (D + R) * c, 0.0, D - (D + R) * c};
  EXPECT_EQ(w.element_of(outer) % 36, 0u);
  const Vec3 inner{2.5 * D + (D - R) * c, 0.0, D - (D - R) * c};
  EXPECT_EQ(w.element_of(inner) % 36, 18u);
}

TEST(WallWear, SingleContactSums) {
  const auto pipe = elbow();
  WallWear w(pipe);
  const Vec3 p{0.03, 0.0, -R};
  const Vec3 n{0.0, 0.0, 1.0};  // from the wall toward the grain
  const double dt = 1e-4;
  w.add_contact(p, n, 2.0, {-0.5, 0.0, 0.0}, {0.1, 0.0, 0.0}, dt);  // sliding along +x
  const auto e = w.element_of(p);
  EXPECT_DOUBLE_EQ(w.shear()[e], 0.5 * 0.1 * dt);
  EXPECT_DOUBLE_EQ(w.archard()[e], 2.0 * 0.1 * dt);
  EXPECT_EQ(w.impact()[e], 0.0);
  w.add_contact(p, n, 2.0, {0.0, 0.0, 0.0}, {0.0, 0.0, -0.2}, dt);  // approaching the wall
  EXPECT_DOUBLE_EQ(w.impact()[e], 2.0 * 0.2 * dt);
  EXPECT_DOUBLE_EQ(w.archard()[e], 2.0 * 0.1 * dt);  // no sliding in the second
  w.add_contact(p, n, 2.0, {0.0, 0.0, 0.0}, {0.0, 0.0, 0.3}, dt);   // leaving: no impact work
  EXPECT_DOUBLE_EQ(w.impact()[e], 2.0 * 0.2 * dt);
  EXPECT_DOUBLE_EQ(w.contact_time()[e], 3 * dt);
}

TEST(WallWear, AccumulateEqualsTheContactsFormulas) {
  DemSystem dem(ParticleConfig{}, Material{}, ContactConfig{}, EngineConfig{}, elbow());
  GrainInit a;  // resting on the bottom of the horizontal leg, 0.02 mm overlap, sliding +x
  a.x = {0.02, 0.0, -(R - 0.003) - 2e-5};
  a.v = {0.05, 0.0, 0.0};
  dem.add_grain(a);
  GrainInit b;  // pressed into the +y side, moving toward it
  b.x = {0.045, R - 0.003 + 2e-5, 0.0};
  b.v = {0.0, 0.1, 0.0};
  dem.add_grain(b);
  const double dt = 1e-5;
  dem.step(dt);
  WallWear w(elbow());
  w.accumulate(dem, dt);
  WallWear ref(elbow());
  const auto& p = dem.particles();
  int wall = 0;
  for (const auto& c : dem.contacts()) {
    if (c.kind != ContactKind::pipe_wall) continue;
    ++wall;
    const Vec3 vc = p.v[c.i] + cross(p.omega[c.i], c.point - p.x[c.i]);
    ref.add_contact(c.point, c.normal, norm(c.normal_force), c.tangential_force, vc, dt);
  }
  EXPECT_EQ(wall, 2);
  double shear = 0.0, impact = 0.0;
  for (std::size_t e = 0; e < w.size(); ++e) {
    EXPECT_EQ(w.shear()[e], ref.shear()[e]);
    EXPECT_EQ(w.impact()[e], ref.impact()[e]);
    EXPECT_EQ(w.archard()[e], ref.archard()[e]);
    shear += w.shear()[e];
    impact += w.impact()[e];
  }
  EXPECT_GT(shear, 0.0);
  EXPECT_GT(impact, 0.0);
  EXPECT_DOUBLE_EQ(w.duration(), dt);
}

TEST(WallWear, StateRoundTripAndMismatch) {
  const auto pipe = elbow();
  WallWear w(pipe);
  w.add_contact({0.03, 0.0, -R}, {0, 0, 1}, 1.0, {0.1, 0, 0}, {0.2, 0, 0}, 1e-4);
  WallWear v(pipe);
  v.set_state(w.state());
  EXPECT_EQ(v.shear(), w.shear());
  EXPECT_EQ(v.duration(), w.duration());
  WallWear coarse(pipe, WallWearConfig{0.0, 12});
  EXPECT_THROW(coarse.set_state(w.state()), InputError);
}

}  // namespace
