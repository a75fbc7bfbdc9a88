// Projection: the discrete divergence after a step is at round-off, and the box-face
// conditions hold.
//
// Oracle: the MAC projection makes div u^{n+1} = (dt/rho) (Poisson residual) exactly, so with the
// Poisson solve converged to a relative residual 1e-13 the divergence left must be below 1e-12
// of the divergence before the projection (and below 1e-10 U/h in absolute terms). Setups: a
// random non-solenoidal field in a periodic box, and in a straight pipe (the wall masked out of
// the box) with an inflow face and an outflow face. For the pipe, mass conservation is checked
// too: the outflow flux equals the inflow flux to 1e-12 relative (sum of the divergences). A fluid
// at rest under gravity keeps the hydrostatic pressure (the incremental pressure update).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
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

// Oracle: a fluid at rest in a closed box under a uniform body force g stays at rest and its
// pressure is hydrostatic, (p(c) - p(c - e_z)) / h = rho g_z on every interior z-face: the
// hydrostatic field solves the discrete MAC system exactly, so the tolerance is the Poisson
// solver's (relative 1e-12; asserted 1e-8 of rho g). The projection is incremental,
// p^{n+1} = p^n + phi, so this must hold after every step: a pressure not updated (p stays 0)
// or updated by a wrong multiple of phi (p swings between 0 and 2 rho g z) fails at once. The
// velocity tests cannot see such an error: in a periodic box the projection removes any error
// of the predictor's pressure gradient exactly.
TEST(Projection, FluidAtRestUnderABodyForceKeepsTheHydrostaticPressure) {
  grid::Grid g({0, 0, 0}, 0.01, {6, 6, 10}, grid::all_faces(BoxFaceKind::kWall));
  fluid::FluidConfig cfg;
  cfg.density = 1000.0;
  cfg.viscosity = 1e-3;
  cfg.dt = 1e-3;
  cfg.poisson_rel_tol = 1e-12;
  cfg.body_acceleration = {0.0, 0.0, -9.81};
  fluid::FluidSolver s(g, nullptr, cfg);
  const grid::Layout& L = g.layout();
  const double rho_g = cfg.density * cfg.body_acceleration.z;
  for (int step = 1; step <= 3; ++step) {
    s.step();
    double worst = 0.0;
    for (int k = 1; k < g.n(2); ++k)
      for (int j = 0; j < g.n(1); ++j)
        for (int i = 0; i < g.n(0); ++i) {
          const double dpdz = (s.p()[L.index(i, j, k)] - s.p()[L.index(i, j, k - 1)]) / g.h();
          worst = std::max(worst, std::abs(dpdz - rho_g));
        }
    double u_max = 0.0;
    for (int c = 0; c < 3; ++c)
      for (const auto& run : s.mask().active_faces(c))
        for (int q = 0; q < run.count; ++q)
          u_max = std::max(u_max, std::abs(s.u(c)[run.begin + q]));
    std::printf("step %d: max |dp/dz - rho g| = %.3e Pa/m, max |u| = %.3e m/s\n", step, worst,
                u_max);
    EXPECT_LT(worst, 1e-8 * std::abs(rho_g)) << step;
    EXPECT_LT(u_max, 1e-10) << step;
  }
}

TEST(Projection, InletScheduleIsPiecewiseLinear) {
  fluid::InletSchedule sch;
  sch.points = {{0.0, 0.06}, {10.0, 0.16}};
  EXPECT_DOUBLE_EQ(sch.at(-1.0), 0.06);
  EXPECT_NEAR(sch.at(5.0), 0.11, 1e-15);
  EXPECT_DOUBLE_EQ(sch.at(20.0), 0.16);
}

}  // namespace
