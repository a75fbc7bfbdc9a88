// Stokes flow through a simple cubic array of fixed spheres (one sphere in a periodic box of edge
// L, driven by a uniform body force), against the exact drag of Zick & Homsy (1982, J. Fluid
// Mech. 115, 13, Table 2): F = 6 pi mu a K U, with F = rho g_b L^3 the force on each sphere
// (momentum balance of the periodic cell: it equals the driving force on the whole cell) and U the
// mean velocity over the cell (superficial). K = 2.008 at solid fraction c = 0.027; the Hasimoto /
// Sangani & Acrivos (1982) series gives 2.0077 there, which is how the superficial definition of
// U is confirmed.
// Coupling: the product's (CouplingOptions{}: forcing model, internal-fluid term, relaxation time
// tau0 = 1 ms). In steady flow the relaxation form leaves a slip tau0 R (1 - alpha)/alpha on a
// cut face (ib/direct_forcing.hpp), R the push of the fluid's other terms; in Stokes flow
// R ~ nu du/h^2, so the slip is set by the slip number tau0 nu / h^2, held here at 0.06 at every n
// (the fluid's viscosity scales with h^2): the discrete steady problem then depends on n only
// through a/h. 0.06 is the product's slip level: in the elbow R is advective, slip ~ tau0 U/h =
// 0.06 at U = 0.06 m/s, h = 1 mm; ten Cate E1 at 6 cells/d has tau0 nu/h^2 = 0.06. (Water at
// rest-like Stokes flow on a 1 mm grid, tau0 nu/h^2 = 1e-3, forces every face the sphere touches
// to the rigid velocity: K is then 15-27 % HIGH at n = 10-20; docs/dev/testing.md.) The steady
// state does not depend on dt (the test's dt = 0.07 h^2/nu is for speed).
// Oracle and tolerance, from a convergence study (IBDEM_STOKES_STUDY="10 12 14 16 20", 2026-12-20,
// docs/dev/testing.md "Convergence studies behind test tolerances"):
//   n (cells per L)    10       12       14       16       20
//   a/h               1.861    2.233    2.605    2.978    3.722
//   K/K_exact - 1    -10.55 %  -8.78 %  -4.58 %  -5.85 %  -2.97 %
// Least squares: err = -0.327 (h/a)^1.78, largest residual 25 % of the fit (the lattice pattern
// of the sphere's surface changes with a/h, so single grids scatter about the power law). The
// volume-fraction forcing lets the fluid slip through the rim: the sphere is hydrodynamically
// smaller and K comes out below the exact value (the sign is asserted through the band). The
// test runs n = 12 and 16 and asserts
//  - each error within kMargin = 35 % of the fit (the study's largest residual, 25 %, with room
//    for compiler and platform round-off of a converged-to-2e-6 steady state);
//  - the observed order between n = 12 and 16, ln(err12/err16)/ln(16/12), at least 0.5, half
//    the first order that a one-cell-wide interface guarantees (the study: 1.41 for this pair;
//    neighbouring pairs scatter, e.g. 14 -> 16 gives -1.8, so only this pair is asserted);
//  - the IB force balances the driving force to 1e-4 at steady state (momentum balance of the
//    periodic cell; the force sum and the internal-fluid term).
// Would catch: a wrong effective size of the sphere that moves K by more than ~3 % (solid
// fractions, normalisation), a forcing that does not hold the rigid velocity on the cut faces
// (weight, sign, relaxation time), a force sum that differs from what the fluid receives by more
// than 1e-4 (forcing reaction; the internal-fluid term vanishes in steady flow and is not
// tested here), and a coupling whose error no longer falls with h. Takes 25-35 s in Release on
// one core (33 s in the full suite with ctest -j2 on 2026-12-20).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <utility>
#include <vector>

#include "core/constants.hpp"
#include "coupling/resolved_coupling.hpp"

using namespace ibdem;

namespace {

constexpr double kC = 0.027;      // solid fraction of the array
constexpr double kExact = 2.008;  // Zick & Homsy (1982), Table 2, at c = 0.027
constexpr double kSlip = 0.06;    // tau0 nu / h^2 (file header)
// Fit err = kStudyC (h/a)^kStudyP of the convergence study (file header), and the band.
constexpr double kStudyC = -0.327;
constexpr double kStudyP = 1.78;
constexpr double kMargin = 0.35;

struct Result {
  double K = 0.0, force_balance = 0.0, h_over_a = 0.0;
  double err() const { return K / kExact - 1.0; }
};

// One sphere of solid fraction c in a periodic cube of n cells; run to steady Stokes flow.
Result stokes_array(int n, double slip = kSlip) {
  const double L = 0.016, h = L / n, a = std::cbrt(3.0 * kC / (4.0 * kPi)) * L;
  // The forcing's slip number tau0 nu / h^2 held at `slip` at every n (file header): the
  // discrete steady problem then depends on n only through a/h.
  const double rho = 1000.0, nu = slip * h * h / coupling::kDefaultForcingTime, mu = rho * nu;
  const double g = 1e-4 * nu;  // body acceleration, m/s2: U ~ 4e-9 m/s, Re ~ 1e-5
  grid::Grid grid({0, 0, 0}, h, {n, n, n}, grid::all_faces(grid::BoxFaceKind::kPeriodic));
  fluid::FluidConfig cfg;
  cfg.density = rho;
  cfg.viscosity = mu;
  cfg.body_acceleration = {g, 0, 0};
  cfg.dt = 0.07 * h * h / nu;  // below the AB2 diffusion limit 1/12
  cfg.poisson_rel_tol = 1e-10;
  fluid::FluidSolver fluid(grid, {}, cfg);
  coupling::ResolvedCoupling coupling(fluid);  // the product's options
  // Centre off the lattice by a fixed fraction of h, the same in cells at every n.
  const std::vector<coupling::Body> body{
      {{{0.5 * L + 0.13 * h, 0.5 * L - 0.21 * h, 0.5 * L}, {}, {}}, a}};
  auto mean_u = [&] {
    double s = 0.0;
    for (const auto& run : fluid.mask().active_faces(0))
      for (int q = 0; q < run.count; ++q) s += fluid.u(0)[run.begin + q];
    return s / (static_cast<double>(n) * n * n);
  };
  double u_old = 0.0, u = 0.0, fx = 0.0;
  const int check = 50;
  for (int step = 1; step <= 40000; ++step) {
    fx = coupling.step(body)[0].force.x;
    if (step % check == 0) {
      u = mean_u();
      if (std::abs(u - u_old) < 2e-6 * std::abs(u)) break;
      u_old = u;
    }
  }
  const double F = rho * g * L * L * L;
  return {F / (6.0 * kPi * mu * a * u), fx / F, h / a};
}

void print(int n, const Result& r) {
  std::printf(
      "c = %.3f, n = %d (a/h = %.3f): K = %.5f (exact %.3f, error %+.3f%%), "
      "F/F_drive = %.6f\n",
      kC, n, 1.0 / r.h_over_a, r.K, kExact, 100 * r.err(), r.force_balance);
}

}  // namespace

TEST(StokesArray, DragConvergesToZickHomsyAtTheStudiedRate) {
  const Result r12 = stokes_array(12), r16 = stokes_array(16);
  for (const auto& [n, r] : {std::pair{12, r12}, std::pair{16, r16}}) {
    print(n, r);
    EXPECT_NEAR(r.force_balance, 1.0, 1e-4) << n;
    const double predicted = kStudyC * std::pow(r.h_over_a, kStudyP);
    EXPECT_NEAR(r.err(), predicted, kMargin * std::abs(predicted)) << n;
  }
  const double order = std::log(r12.err() / r16.err()) / std::log(16.0 / 12.0);
  std::printf("observed order between n = 12 and 16: %.3f\n", order);
  EXPECT_GE(order, 0.5);
}

// The convergence study behind kStudyC and kStudyP: IBDEM_STOKES_STUDY="10 12 14 16 20" prints
// the error at each n and the least-squares fit of ln|err| against ln(h/a); IBDEM_STOKES_SLIP sets
// another slip number (1e-3: water-like Stokes flow on a millimetre grid).
TEST(StokesArray, ConvergenceStudy) {
  const char* env = std::getenv("IBDEM_STOKES_STUDY");
  if (!env) GTEST_SKIP() << "set IBDEM_STOKES_STUDY=\"10 12 14 16 20\" to run the study";
  const char* slip_env = std::getenv("IBDEM_STOKES_SLIP");  // another slip number
  const double slip = slip_env ? std::atof(slip_env) : kSlip;
  std::printf("slip number tau0 nu / h^2 = %g\n", slip);
  std::istringstream in(env);
  std::vector<double> x, y;
  for (int n; in >> n;) {
    const Result r = stokes_array(n, slip);
    print(n, r);
    x.push_back(std::log(r.h_over_a));
    y.push_back(std::log(std::abs(r.err())));
  }
  ASSERT_GE(x.size(), 2u);
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < x.size(); ++i) mx += x[i] / x.size(), my += y[i] / x.size();
  double sxy = 0, sxx = 0;
  for (std::size_t i = 0; i < x.size(); ++i)
    sxy += (x[i] - mx) * (y[i] - my), sxx += (x[i] - mx) * (x[i] - mx);
  const double p = sxy / sxx, lnc = my - p * mx;
  std::printf("fit |err| = %.5f (h/a)^%.4f\n", std::exp(lnc), p);
  for (std::size_t i = 0; i < x.size(); ++i)
    std::printf("  h/a = %.4f: |err| %.5f, fit %.5f, residual %+.2f%% of the fit\n", std::exp(x[i]),
                std::exp(y[i]), std::exp(lnc + p * x[i]),
                100 * (std::exp(y[i] - lnc - p * x[i]) - 1));
}
