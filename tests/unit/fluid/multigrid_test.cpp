// Multigrid pressure solver: convergence factor, resolution independence, correctness.
//
// Oracles: (1) the V-cycle convergence factor rho = (r_10 / r_3)^(1/7) on a random right side
// (periodic 32^3, and a straight pipe masked out of a box with an outflow face): for red-black
// Gauss-Seidel (2,2) on the 3-D Poisson equation local Fourier analysis gives two-grid factors
// near 0.1 (Trottenberg, Oosterlee & Schueller 2001, sec. 4.6); we accept rho < 0.2 periodic and
// < 0.35 masked (the masked coarse operators are only approximations of the fine one near the
// wall). A wrong coarse-operator scale or transfer gives rho > 0.5, so the bounds can fail.
// (2) MG-PCG iterations to a relative residual 1e-8 on the pipe at D/h = 12, 24, 48 differ by at
// most 2 (h-independence; a single-level or broken hierarchy grows ~2x per refinement).
// (3) For b = A x_e with a random x_e, MG-PCG returns x_e to 1e-7 relative (residual 1e-10 times
// the condition number ~ (D/h)^2 / 10 bounds the error).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "fluid/poisson/multigrid.hpp"

namespace {

using namespace ibdem;
using grid::BoxFaceKind;

/// A box of n x n cells across (and `length_cells` along x) around a pipe of unit diameter
/// with D/h = diameter_cells, centred in the box.
grid::Grid pipe_grid(double diameter_cells, int n, int length_cells, grid::BoxFaces faces) {
  const double h = 1.0 / diameter_cells;
  return grid::Grid({0.0, -0.5 * n * h, -0.5 * n * h}, h, {length_cells, n, n}, faces);
}
grid::LevelSet pipe_phi(double R) {
  return [R](const Vec3& x) { return std::sqrt(x.y * x.y + x.z * x.z) - R; };
}
grid::BoxFaces pipe_faces() {
  auto f = grid::all_faces(BoxFaceKind::kWall);
  f[0] = {BoxFaceKind::kWall, BoxFaceKind::kOutflow};
  return f;
}

void random_fill(const grid::FluidMask& m, grid::Field& f, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(-1, 1);
  for (const auto& run : m.fluid_cells())
    for (auto c = run.begin; c < run.begin + run.count; ++c) f[c] = U(rng);
}

double vcycle_factor(const grid::FluidMask& m) {
  fluid::Multigrid mg(m);
  grid::Field b(m.grid().layout()), x(m.grid().layout());
  random_fill(m, b, 11);
  double r3 = 0, r10 = 0;
  for (int it = 1; it <= 10; ++it) {
    const auto rep = mg.solve_vcycles(b, x, 1e-300, 1);
    if (it == 3) r3 = rep.relative_residual;
    if (it == 10) r10 = rep.relative_residual;
  }
  return std::pow(r10 / r3, 1.0 / 7.0);
}

TEST(Multigrid, VcycleConvergenceFactorPeriodic) {
  grid::Grid g({0, 0, 0}, 1.0 / 32, {32, 32, 32}, grid::all_faces(BoxFaceKind::kPeriodic));
  grid::FluidMask m(g, nullptr);
  const double rho = vcycle_factor(m);
  std::printf("V-cycle factor, periodic 32^3: %.3f\n", rho);
  EXPECT_LT(rho, 0.2);
}

TEST(Multigrid, VcycleConvergenceFactorPipe) {
  grid::FluidMask m(pipe_grid(30, 32, 32, pipe_faces()), pipe_phi(0.5));
  const double rho = vcycle_factor(m);
  std::printf("V-cycle factor, pipe D/h = 30: %.3f\n", rho);
  EXPECT_LT(rho, 0.35);
}

TEST(Multigrid, PcgIterationsIndependentOfResolution) {
  int iters[3];
  for (int r = 0; r < 3; ++r) {
    const int n = 16 << r;
    grid::FluidMask m(pipe_grid(0.75 * n, n, n, pipe_faces()), pipe_phi(0.5));
    fluid::Multigrid mg(m);
    grid::Field b(m.grid().layout()), x(m.grid().layout());
    random_fill(m, b, 5);
    const auto rep = mg.solve_pcg(b, x, 1e-8, 0.0, 100);
    EXPECT_TRUE(rep.converged);
    iters[r] = rep.iterations;
    std::printf("MG-PCG pipe D/h = %.0f: %d levels, %d iterations, residual %.2e\n", 0.75 * n,
                mg.levels(), rep.iterations, rep.relative_residual);
  }
  EXPECT_LE(std::abs(iters[2] - iters[0]), 2);
  EXPECT_LE(std::abs(iters[2] - iters[1]), 2);
}

TEST(Multigrid, PcgRecoversManufacturedSolution) {
  grid::FluidMask m(pipe_grid(12, 16, 24, pipe_faces()), pipe_phi(0.5));
  fluid::Multigrid mg(m);
  const auto& L = m.grid().layout();
  grid::Field xe(L), b(L), x(L);
  random_fill(m, xe, 9);
  mg.apply(xe, b);
  const auto rep = mg.solve_pcg(b, x, 1e-10, 0.0, 100);
  EXPECT_TRUE(rep.converged);
  double err = 0, mag = 0;
  for (const auto& run : m.fluid_cells())
    for (auto c = run.begin; c < run.begin + run.count; ++c) {
      err = std::max(err, std::abs(x[c] - xe[c]));
      mag = std::max(mag, std::abs(xe[c]));
    }
  EXPECT_LT(err, 1e-7 * mag);
}

}  // namespace
