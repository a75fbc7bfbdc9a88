// Wall contact history across a joint of the pipe (straight -> bend of the paper's elbow,
// DESIGN §2). A grain pressed onto the side wall (y < 0) by an external force rolls along +x
// under a driving force below the rolling-without-slip limit, so its contact sticks with a
// loaded tangential spring (Ft = 2/7 of the drive, rigid-body rolling). It crosses the joint at
// x = 0.0635, where the nearest centreline point passes from segment 0 to segment 1. Oracle:
// the tangential force is continuous — no step changes it by more than 1% — and stays at the
// rolling value 2/7 F_drive within 5% on both sides. A spring lost or reset at the joint drops
// Ft to ~0 for tens of steps (the spring reloads over a fraction of its ~1e-3 s period), which
// breaks both bounds; the smooth change of the wall normal (< 0.2 degree per 0.1 mm here) moves
// Ft by far less than 1% per step.
// Would catch: a wall spring that is lost, reset or wrongly rotated where the nearest wall segment
// changes (straight to bend), and a wall tangential force off the rolling value 2/7 F_drive.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "dem/dem_system.hpp"
#include "geometry/pipe_path.hpp"

using namespace ibdem;
using namespace ibdem::dem;

TEST(DemPipe, WallSpringContinuousAcrossStraightToBendJoint) {
  EngineConfig eng;
  eng.gravity = {0, 0, 0};
  DemSystem dem(ParticleConfig{}, Material{}, ContactConfig{}, eng,
                geometry::PipePath(geometry::PipeSpec::paper_elbow()));
  const geometry::PipePath& pipe = *dem.pipe();
  const double r = 0.5 * dem.particle_config().diameter;
  const double m = dem.mass_of(r);
  const double mu = dem.wall_coefficients().mu;
  const double press = 10.0 * m;          // N, toward the side wall
  const double drive = 1.0 * mu * press;  // N along +x: rolls (limit 7/2 mu press)
  const double delta =
      std::pow(3.0 * press / (4.0 * dem.wall_coefficients().e_star * std::sqrt(r)), 2.0 / 3.0);
  const double joint = pipe.segments()[1].s0;  // 0.0635
  const double v0 = 0.2;
  GrainInit g;
  g.x = {joint - 0.004, -(pipe.radius() - r + delta), 0.0};
  g.v = {v0, 0, 0};
  g.omega = {0, 0, -v0 / r};  // rolling on the wall at y = -R: contact point at rest
  dem.add_grain(g);
  dem.particles().external_force[0] = {drive, -press, 0.0};

  std::vector<double> ft, x;
  std::vector<int> seg;
  while (dem.particles().x[0].x < joint + 0.004 && dem.time() < 0.1) {
    dem.step(2e-5);
    const std::vector<ContactInfo> cs = dem.contacts();
    ASSERT_EQ(cs.size(), 1u) << "lost the wall at x = " << dem.particles().x[0].x;
    ASSERT_EQ(cs[0].kind, ContactKind::pipe_wall);
    ft.push_back(norm(cs[0].tangential_force));
    x.push_back(dem.particles().x[0].x);
    seg.push_back(dem.particles().wall_hint[0]);
  }
  ASSERT_GT(x.back(), joint + 0.0035);
  EXPECT_EQ(seg.front(), 0);
  EXPECT_EQ(seg.back(), 1);
  const double ft_roll = 2.0 / 7.0 * drive;
  std::size_t checked = 0, crossed = 0;
  for (std::size_t k = 1; k < ft.size(); ++k) {
    if (x[k] < joint - 0.002) continue;  // initial spring-loading transient
    ++checked;
    crossed += seg[k] != seg[k - 1];
    EXPECT_LT(std::abs(ft[k] - ft[k - 1]), 0.01 * ft_roll) << "x = " << x[k];
    EXPECT_NEAR(ft[k], ft_roll, 0.05 * ft_roll) << "x = " << x[k];
  }
  EXPECT_GT(checked, 100u);
  EXPECT_EQ(crossed, 1u);
}
