// Coupling hooks: the per-face forcing and the forcing hook enter the step where the algorithm
// says (after the predictor, before the projection).
//
// Oracle: in a periodic box at rest a uniform face forcing f is a uniform acceleration, so one
// step gives u = dt f on every face exactly as the body force g_b = f does (Euler first step;
// the uniform field is divergence-free, the projection leaves it alone): the two runs agree to
// round-off (1e-15 relative). The hook is called once per step with that step's dt and sees u*.
#include <gtest/gtest.h>

#include "fluid/fluid_solver.hpp"

namespace {

using namespace ibdem;

TEST(Hooks, FaceForcingActsLikeABodyForce) {
  const grid::Grid g({0, 0, 0}, 0.1, {8, 8, 8}, grid::all_faces(grid::BoxFaceKind::kPeriodic));
  fluid::FluidConfig cfg;
  cfg.dt = 0.01;
  fluid::FluidSolver a(g, nullptr, cfg);
  cfg.body_acceleration = {0.0, 2.0, 0.0};
  fluid::FluidSolver b(g, nullptr, cfg);
  a.face_forcing(1).fill(2.0);
  int calls = 0;
  double seen_dt = 0.0, seen_u = 0.0;
  a.set_forcing_hook([&](fluid::FluidSolver& s, double dt) {
    ++calls;
    seen_dt = dt;
    seen_u = s.u(1)(3, 3, 3);
  });
  a.step();
  b.step();
  EXPECT_EQ(calls, 1);
  EXPECT_DOUBLE_EQ(seen_dt, 0.01);
  EXPECT_EQ(seen_u, 0.0);  // u* before the face forcing: the fluid was at rest, no body force
  for (int k = 0; k < 8; ++k)
    for (int j = 0; j < 8; ++j)
      for (int i = 0; i < 8; ++i) {
        EXPECT_NEAR(a.u(1)(i, j, k), 0.02, 1e-15);
        EXPECT_NEAR(b.u(1)(i, j, k), 0.02, 1e-15);
      }
  EXPECT_EQ(a.solid_fraction().size(), g.layout().size);
}

}  // namespace
