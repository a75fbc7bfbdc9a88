// Poiseuille flow in a straight circular pipe: accuracy of the no-slip wall treatment.
//
// Oracle: the exact steady solution for a body force g along the axis (Hagen-Poiseuille; e.g.
// White, Viscous Fluid Flow, 3rd ed., eq. 3-34): u(r) = g (R^2 - r^2) / (4 nu), centreline
// speed U_c = g R^2 / (4 nu), flow rate Q = pi g R^4 / (8 nu). The pipe (R = 12.7 mm, the
// paper's D = 25.4 mm) is masked out of a box periodic along its axis; the solver is run from
// rest to t = 2 R^2 / nu, when the slowest transient mode (decay rate 5.78 nu / R^2) is down
// to 1e-5 of U_c. The discrete Q is the sum of u h^2 over the open faces of a cross-section.
// Requirement (DESIGN §3): |Q_h / Q - 1| and |U_c,h / U_c - 1| below 1% at D/h = 25.4 (a
// staircase wall gives errors of order h / R, several percent there, and fails). The order is
// printed; the suite runs D/h = 12.7 and 25.4; IBDEM_FULL=1 adds 50.8 (the table in
// docs/theory/fluid.md). A second case puts the pipe along the diagonal of the box (the wall
// oblique to the grid, as in the elbow's bend) and requires the same 1% already at D/h = 12.7
// (a staircase wall gives 12% there). The cut-cell wall form (FluidConfig::wall_form = cut_cell)
// must meet the same 1% in both cases (Poiseuille.CutCellFormWithinOnePercent; Q is then the sum
// of alpha u h^2, or of kappa_f u h^3 over the box, with the apertures alpha and control-volume
// fractions kappa_f of grid/cut_cell.hpp).
// Would catch: a staircase (first-order) or mis-weighted (Shortley-Weller) no-slip wall, a wrong
// viscous term or body force (Q and U_c to 1 %), and wrong face masks for a pipe oblique to the
// grid.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "core/constants.hpp"
#include "fluid/fluid_solver.hpp"

namespace {

using namespace ibdem;
using grid::BoxFaceKind;

struct Result {
  double d_over_h, q_err, uc_err;
  long steps;
  double linf = 0, l2 = 0, q_quad = 0;  // face-velocity errors / U_c; quadrature error of Q
};

Result run_pipe(double d_over_h, bool staircase = false,
                fluid::WallForm form = fluid::WallForm::staircase) {
  const double D = 0.0254, R = 0.5 * D, h = D / d_over_h;
  const double nu = 1.0e-6, Uc = 0.01, g = 4.0 * nu * Uc / (R * R);
  // cross-section: the axis on a face centre (cell-centre y, z) at index m
  const int m = static_cast<int>(std::ceil(R / h)) + 1;
  int n = 2 * m + 2;
  n = (n + 7) / 8 * 8;
  const double lo = -(m + 0.5) * h;
  auto faces = grid::all_faces(BoxFaceKind::kWall);
  faces[0] = {BoxFaceKind::kPeriodic, BoxFaceKind::kPeriodic};
  grid::Grid grid({0.0, lo, lo}, h, {4, n, n}, faces);
  fluid::FluidConfig cfg;
  cfg.density = 1000.0;
  cfg.viscosity = nu * cfg.density;
  cfg.body_acceleration = {g, 0.0, 0.0};
  cfg.dt = 0.06 * h * h / nu;
  if (staircase) cfg.wall_theta_min = 1.0;  // wall moved onto the nearest solid face
  cfg.wall_form = form;
  cfg.poisson_abs_div = 1e-9 * Uc / h;  // the flow is divergence-free up to round-off
  fluid::FluidSolver s(
      grid, [R](const Vec3& x) { return std::hypot(x.y, x.z) - R; }, cfg);
  const long steps = static_cast<long>(std::ceil(2.0 * R * R / nu / cfg.dt));
  for (long i = 0; i < steps; ++i) s.step();
  const double q_exact = kPi * g * R * R * R * R / (8.0 * nu);
  const double q = s.flow_rate(0, 1);
  const double uc = s.u(0)(1, m, m);
  Result res{d_over_h, q / q_exact - 1.0, uc / Uc - 1.0, steps};
  // pointwise errors over the open faces of one section, and the error of the face-sum
  // quadrature itself (the exact profile summed the same way)
  double e2 = 0, qq = 0;
  long nf = 0;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j) {
      const auto f = grid.layout().index(1, j, k);
      if (s.mask().face(0, f) != grid::FaceState::kActive) continue;
      const Vec3 x = grid.face_center(0, 1, j, k);
      const double ue = g * (R * R - x.y * x.y - x.z * x.z) / (4.0 * nu);
      const double ap = s.mask().cut_cell() ? s.mask().aperture_data(0)[f] : 1.0;
      qq += ue * ap * h * h;
      if (ap < 1.0) continue;  // cut faces hold the mean over their open part
      const double e = std::abs(s.u(0)[f] - ue) / Uc;
      res.linf = std::max(res.linf, e);
      e2 += e * e;
      ++nf;
    }
  res.l2 = std::sqrt(e2 / static_cast<double>(nf));
  res.q_quad = qq / q_exact - 1.0;
  return res;
}

TEST(Poiseuille, FlowRateAndCentrelineWithinOnePercentAtPaperResolution) {
  const bool full = std::getenv("IBDEM_FULL") != nullptr;
  std::vector<Result> res;
  for (double dh : {12.7, 25.4, 50.8}) {
    if (dh > 30 && !full) break;
    res.push_back(run_pipe(dh));
  }
  std::printf(
      "| D/h | steps | Q error | U_c error | max error | rms error | order Q | order U_c | "
      "order max | order rms | Q quadrature error |\n");
  for (std::size_t i = 0; i < res.size(); ++i) {
    const Result& r = res[i];
    std::printf("| %.1f | %ld | %+.3e | %+.3e | %.3e | %.3e |", r.d_over_h, r.steps, r.q_err,
                r.uc_err, r.linf, r.l2);
    if (i > 0) {
      const Result& o = res[i - 1];
      std::printf(" %.2f | %.2f | %.2f | %.2f |", std::log2(std::abs(o.q_err / r.q_err)),
                  std::log2(std::abs(o.uc_err / r.uc_err)), std::log2(o.linf / r.linf),
                  std::log2(o.l2 / r.l2));
    } else {
      std::printf(" | | | |");
    }
    std::printf(" %+.3e |\n", r.q_quad);
  }
  ASSERT_GE(res.size(), 2u);
  EXPECT_LT(std::abs(res[1].q_err), 0.01);
  EXPECT_LT(std::abs(res[1].uc_err), 0.01);
  // a second-order method within 1% at D/h = 25.4 is within 4% at 12.7 (also catches NaN)
  EXPECT_LT(std::abs(res[0].q_err), 0.04);
  EXPECT_LT(std::abs(res[0].uc_err), 0.04);
}

/// The same flow in a pipe along the diagonal (1, 1, 0) of a box periodic in x and y (so the wall
/// cuts the faces of both components at every angle and faces between fluid and solid cells are
/// closed, as in the elbow's bend). U_c = 1 mm/s keeps the advective CFL below 0.3 at the
/// diffusive step (the discrete u.grad u is not zero here); Q is the volume integral of u.a over
/// the box, divided by the pipe length in it (L sqrt 2).
Result run_oblique_pipe(double d_over_h, fluid::WallForm form = fluid::WallForm::staircase) {
  const double D = 0.0254, R = 0.5 * D, h = D / d_over_h;
  const double nu = 1.0e-6, Uc = 0.001, g = 4.0 * nu * Uc / (R * R);
  int N = static_cast<int>(std::ceil(2.2 * D / h));  // images of the pipe 1.1 D + apart
  N = (N + 7) / 8 * 8;
  const int m = static_cast<int>(std::ceil(R / h)) + 1;
  const int nz = (2 * m + 2 + 7) / 8 * 8;
  const double L = N * h;
  auto faces = grid::all_faces(BoxFaceKind::kWall);
  faces[0] = {BoxFaceKind::kPeriodic, BoxFaceKind::kPeriodic};
  faces[1] = faces[0];
  grid::Grid grid({0.0, 0.0, -(m + 0.5) * h}, h, {N, N, nz}, faces);
  const Vec3 p{(N / 2) * h, (N / 2 + 0.5) * h, 0.0};  // the axis passes through u-face centres
  const Vec3 a = normalized(Vec3{1.0, 1.0, 0.0});
  auto phi = [&](const Vec3& x) {
    double best = 1e300;
    for (int k = -3; k <= 3; ++k) {
      const Vec3 d = x - (p + Vec3{k * L, 0.0, 0.0});
      best = std::min(best, norm(d - dot(d, a) * a));
    }
    return best - R;
  };
  fluid::FluidConfig cfg;
  cfg.density = 1000.0;
  cfg.viscosity = nu * cfg.density;
  cfg.body_acceleration = g * a;
  cfg.dt = 0.06 * h * h / nu;
  cfg.step_control = fluid::StepControl::kCflAdaptive;
  cfg.cfl = 0.3;
  cfg.diffusion_number = 0.06;
  cfg.wall_form = form;
  fluid::FluidSolver s(grid, phi, cfg);
  const double T = 2.0 * R * R / nu;
  long steps = 0;
  for (; s.time() < T - 1e-9; ++steps) s.step(T - s.time());
  double sum = 0.0;
  for (int c = 0; c < 2; ++c) {
    const double* ap = s.mask().cut_cell() ? s.mask().aperture_data(c) : nullptr;
    const double* vol = s.mask().cut_cell() ? s.mask().volume_data() : nullptr;
    const auto sc = grid.layout().stride[c];
    for (const auto& run : s.mask().active_faces(c))
      for (auto f = run.begin; f < run.begin + run.count; ++f)
        // cut cells: u times the fluid volume of the face's control volume (the two half cells)
        sum += ap ? 0.5 * (vol[f] + vol[f - sc]) * s.u(c)[f] : s.u(c)[f];
  }
  const double q = sum * h * h * h / (2.0 * L);  // sum (u_x + u_y) h^3 = sqrt2 Q L sqrt2
  const double q_exact = kPi * g * R * R * R * R / (8.0 * nu);
  const double uc = s.u(0)(N / 2, N / 2, m) * std::sqrt(2.0);
  return {d_over_h, q / q_exact - 1.0, uc / Uc - 1.0, steps};
}

TEST(Poiseuille, ObliquePipeWithinOnePercentAtCoarseResolution) {
  const bool full = std::getenv("IBDEM_FULL") != nullptr;
  for (double dh : {12.7, 25.4}) {
    if (dh > 20 && !full) break;
    const Result r = run_oblique_pipe(dh);
    std::printf("oblique pipe D/h = %.1f: %ld steps, Q error %+.3e, U_c error %+.3e\n", dh, r.steps,
                r.q_err, r.uc_err);
    EXPECT_LT(std::abs(r.q_err), 0.01);
    EXPECT_LT(std::abs(r.uc_err), 0.01);
  }
}

// The cut-cell wall form (FluidConfig::wall_form): the same two requirements (continuity and the
// pressure now see the true wall; the viscous term is the same Shortley-Weller stencil).
TEST(Poiseuille, CutCellFormWithinOnePercent) {
  const Result r = run_pipe(25.4, false, fluid::WallForm::cut_cell);
  std::printf("cut cells, D/h = 25.4: Q error %+.3e, U_c error %+.3e, max error %.3e, rms %.3e\n",
              r.q_err, r.uc_err, r.linf, r.l2);
  EXPECT_LT(std::abs(r.q_err), 0.01);
  EXPECT_LT(std::abs(r.uc_err), 0.01);
  const Result o = run_oblique_pipe(12.7, fluid::WallForm::cut_cell);
  std::printf("cut cells, oblique pipe D/h = 12.7: %ld steps, Q error %+.3e, U_c error %+.3e\n",
              o.steps, o.q_err, o.uc_err);
  EXPECT_LT(std::abs(o.q_err), 0.01);
  EXPECT_LT(std::abs(o.uc_err), 0.01);
}

TEST(Poiseuille, StaircaseWallFailsTheOnePercentBound) {
  // The same run with the wall put on the faces of the solid cells (theta = 1): the test above
  // would fail with this treatment, so it discriminates.
  const Result r = run_pipe(25.4, true);
  std::printf("staircase D/h = 25.4: Q error %+.3e, U_c error %+.3e, max error %.3e\n", r.q_err,
              r.uc_err, r.linf);
  EXPECT_GT(std::abs(r.q_err), 0.01);
}

}  // namespace
