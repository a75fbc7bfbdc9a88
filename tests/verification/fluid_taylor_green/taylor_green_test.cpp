// Taylor-Green vortex decay in a periodic box: the order of accuracy of the fluid solver.
//
// Oracle: the exact Navier-Stokes solution (Taylor & Green 1937; e.g. Kim & Moin 1985, J. Comput.
// Phys. 59, 308, sec. 4) in the plane of axes (a, b), uniform along the third axis:
//   u_a = U sin(x_a) cos(x_b) F,  u_b = -U cos(x_a) sin(x_b) F,  F = exp(-2 nu t),
// on [0, 2 pi]^3, periodic. The advection term is active (the flow is not Stokes flow).
// Checks: (1) space: the max face-velocity error at t = T on n = 16, 32, 64 cells per 2 pi, with
// dt ~ h^2 so the time error is negligible, decreases with observed order in [1.8, 2.2] (second
// order: 2; the band allows for the O(h^4) remainder at n = 16); (2) time: on n = 32, the
// self-convergence order log2(|u_dt - u_dt/2| / |u_dt/2 - u_dt/4|) (the spatial error cancels)
// is in [1.8, 2.2] (AB2 + pressure-increment projection: 2); (3) each orientation of the vortex
// plane (xy, yz, zx) is run once, so all three velocity components and strides are exercised.
// The error levels themselves are not checked against golden numbers, only the orders.
// Would catch: a loss of second order in space (a wrong stencil, a wrong stride on one axis) or in
// time (the AB2 coefficients), and an advection term of the wrong sign or form. Not the pressure
// update: in a periodic box the projection removes any error of the predictor's pressure
// gradient exactly (mutations P4, P5 of docs/dev/testing.md leave these errors unchanged to the
// last digit; Projection.FluidAtRestUnderABodyForceKeepsTheHydrostaticPressure catches them).
#include <gtest/gtest.h>

#include <cmath>

#include "core/constants.hpp"
#include "fluid/fluid_solver.hpp"

namespace {

using ibdem::Vec3;
using ibdem::fluid::FluidConfig;
using ibdem::fluid::FluidSolver;
using ibdem::grid::BoxFaceKind;
using ibdem::grid::Grid;

constexpr double kU = 1.0, kNu = 0.1, kRho = 1.0;

struct Plane {
  int a, b, c;  // vortex plane (a, b), uniform along c
};

double exact(const Plane& pl, int comp, const Vec3& x, double t) {
  const double F = std::exp(-2.0 * kNu * t);
  if (comp == pl.a) return kU * std::sin(x[pl.a]) * std::cos(x[pl.b]) * F;
  if (comp == pl.b) return -kU * std::cos(x[pl.a]) * std::sin(x[pl.b]) * F;
  return 0.0;
}

std::unique_ptr<FluidSolver> make_solver(const Plane& pl, int n, double dt) {
  std::array<int, 3> cells{};
  cells[pl.a] = n;
  cells[pl.b] = n;
  cells[pl.c] = 4;
  const double h = 2.0 * ibdem::kPi / n;
  Grid grid({0, 0, 0}, h, cells, ibdem::grid::all_faces(BoxFaceKind::kPeriodic));
  FluidConfig cfg;
  cfg.density = kRho;
  cfg.viscosity = kNu * kRho;
  cfg.dt = dt;
  cfg.poisson_rel_tol = 1e-11;
  auto s = std::make_unique<FluidSolver>(grid, nullptr, cfg);
  s->set_velocity([&](int comp, const Vec3& x) { return exact(pl, comp, x, 0.0); });
  return s;
}

/// Max over active faces of |u - exact| / (U F(t)).
double error_vs_exact(const FluidSolver& s, const Plane& pl) {
  const auto& L = s.grid().layout();
  double e = 0.0;
  for (int c = 0; c < 3; ++c)
    for (const auto& run : s.mask().active_faces(c))
      for (std::ptrdiff_t f = run.begin; f < run.begin + run.count; ++f) {
        const auto q = L.unindex(f);
        const Vec3 x = s.grid().face_center(c, q.i, q.j, q.k);
        e = std::max(e, std::abs(s.u(c)[f] - exact(pl, c, x, s.time())));
      }
  return e / (kU * std::exp(-2.0 * kNu * s.time()));
}

double max_difference(const FluidSolver& s1, const FluidSolver& s2) {
  double e = 0.0;
  for (int c = 0; c < 3; ++c)
    for (const auto& run : s1.mask().active_faces(c))
      for (std::ptrdiff_t f = run.begin; f < run.begin + run.count; ++f)
        e = std::max(e, std::abs(s1.u(c)[f] - s2.u(c)[f]));
  return e;
}

void run_to(FluidSolver& s, int steps) {
  for (int i = 0; i < steps; ++i) s.step();
}

const Plane kPlanes[3] = {{0, 1, 2}, {1, 2, 0}, {2, 0, 1}};

TEST(TaylorGreen, SecondOrderInSpace) {
  const double T = 0.4;
  for (const Plane& pl : kPlanes) {
    const int nres = 3;
    double err[3] = {0, 0, 0};
    for (int r = 0; r < nres; ++r) {
      const int n = 16 << r;
      const int steps = 10 << (2 * r);  // dt ~ h^2, CFL 0.1 at n = 16
      auto s = make_solver(pl, n, T / steps);
      run_to(*s, steps);
      err[r] = error_vs_exact(*s, pl);
    }
    const double p1 = std::log2(err[0] / err[1]);
    std::printf("TG space, plane (%d,%d): err %.3e %.3e %.3e, order %.3f", pl.a, pl.b, err[0],
                err[1], err[2], p1);
    EXPECT_GT(p1, 1.8);
    EXPECT_LT(p1, 2.2);
    if (nres == 3) {
      const double p2 = std::log2(err[1] / err[2]);
      std::printf(" %.3f", p2);
      EXPECT_GT(p2, 1.8);
      EXPECT_LT(p2, 2.2);
    }
    std::printf("\n");
  }
}

TEST(TaylorGreen, SecondOrderInTime) {
  const double T = 1.0;
  for (const Plane& pl : kPlanes) {
    std::unique_ptr<FluidSolver> s[3];
    for (int r = 0; r < 3; ++r) {
      const int steps = 8 << r;
      s[r] = make_solver(pl, 32, T / steps);
      run_to(*s[r], steps);
    }
    const double e1 = max_difference(*s[0], *s[1]), e2 = max_difference(*s[1], *s[2]);
    const double order = std::log2(e1 / e2);
    std::printf("TG time, plane (%d,%d): diff %.3e %.3e, order %.3f\n", pl.a, pl.b, e1, e2, order);
    EXPECT_GT(order, 1.8);
    EXPECT_LT(order, 2.2);
  }
}

TEST(TaylorGreen, SecondOrderInTimeWithCflAdaptiveStep) {
  // CFL-adaptive steps (variable-step AB2), the last step of each run shortened to land on T;
  // nu = 0.01 so that the CFL bound, not the diffusion bound, sets dt. Self-convergence order
  // over CFL = 0.4, 0.2, 0.1 must be in [1.8, 2.2].
  const double T = 1.0;
  const Plane pl = kPlanes[0];
  std::unique_ptr<FluidSolver> s[3];
  for (int r = 0; r < 3; ++r) {
    std::array<int, 3> cells{32, 32, 4};
    const double h = 2.0 * ibdem::kPi / 32;
    Grid grid({0, 0, 0}, h, cells, ibdem::grid::all_faces(BoxFaceKind::kPeriodic));
    FluidConfig cfg;
    cfg.density = 1.0;
    cfg.viscosity = 0.01;
    cfg.dt = 1.0;
    cfg.step_control = ibdem::fluid::StepControl::kCflAdaptive;
    cfg.cfl = 0.4 / (1 << r);
    cfg.poisson_rel_tol = 1e-11;
    s[r] = std::make_unique<FluidSolver>(grid, nullptr, cfg);
    s[r]->set_velocity([&](int comp, const Vec3& x) { return exact(pl, comp, x, 0.0); });
    while (s[r]->time() < T - 1e-12) s[r]->step(T - s[r]->time());
    EXPECT_NEAR(s[r]->time(), T, 1e-12);
  }
  const double e1 = max_difference(*s[0], *s[1]), e2 = max_difference(*s[1], *s[2]);
  const double order = std::log2(e1 / e2);
  std::printf("TG adaptive time: steps %ld %ld %ld, diff %.3e %.3e, order %.3f\n", s[0]->steps(),
              s[1]->steps(), s[2]->steps(), e1, e2, order);
  EXPECT_GT(order, 1.8);
  EXPECT_LT(order, 2.2);
}

}  // namespace
