// Projection: the discrete divergence after a step is at round-off, and the box-face
// conditions hold.
//
// Oracle: the MAC projection makes div u^{n+1} = (dt/rho) (Poisson residual) exactly, so with the
// Poisson solve converged to a relative residual 1e-13 the divergence left must be below 1e-12
// of the divergence before the projection (and below 1e-10 U/h in absolute terms). Setups: a
// random non-solenoidal field in a periodic box, and in a straight pipe (the wall masked out of
// the box) with an inflow face and an outflow face. For the pipe, mass conservation is checked
// too: the outflow flux equals the inflow flux to 1e-12 relative (sum of the divergences).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "fluid/fluid_solver.hpp"

namespace {

using namespace ibdem;
using grid::BoxFaceKind;

double divergence_before(const fluid::FluidSolver& s) { return s.max_divergence(); }

TEST(Projection, PeriodicRandomFieldBecomesDivergenceFree) {
  grid::Grid g({0, 0, 0}, 0.1, {16, 16, 16}, grid::all_faces(BoxFaceKind::kPeriodic));
  fluid::FluidConfig cfg;
  cfg.viscosity = 1e-3;
  cfg.dt = 1e-3;
  cfg.poisson_rel_tol = 1e-13;
  fluid::FluidSolver s(g, nullptr, cfg);
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> U(-1, 1);
  s.set_velocity([&](int, const Vec3&) { return U(rng); });
  const double before = divergence_before(s);
  const auto& rep = s.step();
  std::printf("periodic: max div before %.3e after %.3e (%d iterations)\n", before,
              rep.max_divergence, rep.poisson.iterations);
  EXPECT_GT(before, 1.0);
  EXPECT_LT(rep.max_divergence, 1e-12 * before);
  EXPECT_LT(rep.max_divergence, 1e-10 * 1.0 / g.h());
}

TEST(Projection, PipeWithInflowAndOutflowBecomesDivergenceFree) {
  const double D = 0.02, h = D / 12;
  auto faces = grid::all_faces(BoxFaceKind::kWall);
  faces[0] = {BoxFaceKind::kInflow, BoxFaceKind::kOutflow};
  grid::Grid g({0, -8 * h, -8 * h}, h, {24, 16, 16}, faces);
  fluid::FluidConfig cfg;
  cfg.dt = 1e-3;
  cfg.inlet.value = 0.1;
  cfg.poisson_rel_tol = 1e-13;
  fluid::FluidSolver s(
      g, [&](const Vec3& x) { return std::hypot(x.y, x.z) - 0.5 * D; }, cfg);
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> U(-0.1, 0.1);
  s.set_velocity([&](int, const Vec3&) { return U(rng); });
  const double before = divergence_before(s);
  const auto& rep = s.step();
  const double q_in = s.flow_rate(0, 0), q_out = s.flow_rate(0, g.n(0));
  std::printf("pipe: max div before %.3e after %.3e (%d iterations); Q in %.6e out %.6e\n", before,
              rep.max_divergence, rep.poisson.iterations, q_in, q_out);
  EXPECT_GT(before, 1.0);
  EXPECT_LT(rep.max_divergence, 1e-12 * before);
  EXPECT_GT(q_in, 0.0);
  EXPECT_NEAR(q_out, q_in, 1e-12 * q_in + 1e-10 * g.h() * g.h() * g.h() * before);
}

TEST(Projection, InletScheduleIsPiecewiseLinear) {
  fluid::InletSchedule sch;
  sch.points = {{0.0, 0.06}, {10.0, 0.16}};
  EXPECT_DOUBLE_EQ(sch.at(-1.0), 0.06);
  EXPECT_NEAR(sch.at(5.0), 0.11, 1e-15);
  EXPECT_DOUBLE_EQ(sch.at(20.0), 0.16);
}

}  // namespace
