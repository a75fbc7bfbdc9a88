// The checkpoint of a run alone (no time loop): a state made by a few steps of a DEM in the
// paper's elbow with wall wear, and of a fluid in a closed box with its time averages, written
// and read back into fresh objects. Oracle: every restored array equals the written one bit for
// bit, and the restored objects then take the same next step as the originals (exact).
#include "app/run_checkpoint.hpp"

#include <gtest/gtest.h>

#include "../io/temp_dir.hpp"
#include "io/config/case.hpp"

namespace ibdem::app {
namespace {

struct Rig {
  io::Case c;
  geometry::PipePath pipe{c.pipe};
  dem::DemSystem dem{c.particles, c.wall, c.contact, c.dem, pipe};
  dem::WallWear wear{pipe};
  grid::Grid g{{0.0, 0.0, 0.0}, 1e-3, {16, 16, 16}, grid::all_faces(grid::BoxFaceKind::kWall)};
  fluid::FluidSolver fluid{g, {}, [] {
                             fluid::FluidConfig f;
                             f.body_acceleration = {0.1, 0.0, 0.0};
                             return f;
                           }()};
  FluidAverages averages{fluid};
  RunParts parts() { return {dem, nullptr, &fluid, &averages, &wear}; }
  void step() {
    const double h = 2e-5;
    dem.step(h);
    wear.accumulate(dem, h);
    fluid.step();
    averages.accumulate(fluid);
  }
};

TEST(RunCheckpoint, RoundTripRestoresEveryArrayAndTheNextStep) {
  io::test::TempDir dir;
  Rig a;
  // Two grains pressed against the wall of the horizontal leg and against each other.
  a.dem.add_grain({{0.02, 0.0, -0.0096}, {0.05, 0.0, -0.02}, {0.0, 3.0, 0.0}, 0.0, 0.0, 0});
  a.dem.add_grain({{0.0259, 0.0, -0.0096}, {}, {}, 0.0, 0.0, 1});
  for (int k = 0; k < 20; ++k) a.step();
  const RunCounters n{20, 3, 1, {7, 2, 1e-3}};
  {
    io::ArchiveWriter w(dir / "state.bin", io::to_toml(a.c));
    write_run_state(w, n, a.parts());
    w.commit();
  }
  Rig b;
  RunCounters m;
  EXPECT_TRUE(read_run_state(io::ArchiveReader(dir / "state.bin"), m, b.parts()));
  EXPECT_EQ(m.fluid_step, 20u);
  EXPECT_EQ(m.exited_outlet, 3u);
  EXPECT_EQ(m.exited_inlet, 1u);
  EXPECT_EQ(m.stats.poisson_iterations, 7);
  EXPECT_EQ(m.stats.substeps, 2);
  EXPECT_EQ(m.stats.dt, 1e-3);

  auto same = [](const Rig& x, const Rig& y) {
    const dem::Particles &p = x.dem.particles(), &q = y.dem.particles();
    ASSERT_EQ(p.size(), q.size());
    for (std::size_t i = 0; i < p.size(); ++i) {
      for (int d = 0; d < 3; ++d) {
        EXPECT_EQ(p.x[i][d], q.x[i][d]);
        EXPECT_EQ(p.v[i][d], q.v[i][d]);
        EXPECT_EQ(p.omega[i][d], q.omega[i][d]);
      }
    }
    EXPECT_EQ(x.wear.impact(), y.wear.impact());
    EXPECT_EQ(x.wear.shear(), y.wear.shear());
    EXPECT_EQ(x.wear.duration(), y.wear.duration());
    const fluid::FluidState f = x.fluid.state(), g = y.fluid.state();
    for (int c = 0; c < 3; ++c) EXPECT_EQ(f.u[c], g.u[c]);
    EXPECT_EQ(f.p, g.p);
    EXPECT_EQ(x.averages.samples(), y.averages.samples());
    EXPECT_EQ(x.averages.sum_velocity.size(), y.averages.sum_velocity.size());
  };
  same(a, b);
  EXPECT_GT(a.wear.duration(), 0.0);
  a.step();
  b.step();
  same(a, b);
}

}  // namespace
}  // namespace ibdem::app
