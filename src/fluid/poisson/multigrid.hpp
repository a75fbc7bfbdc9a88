#pragma once
// Multigrid: matrix-free geometric multigrid for the pressure Poisson equation on a masked MAC
// grid, used alone (V-cycles) or as the preconditioner of conjugate gradients (MG-PCG).
//
// Operator (cell-centred, finite volume), for every fluid cell c of level l with spacing H:
//   (A x)_c = ( sum_faces a_f (x_nb - x_c) ) / H^2 ,
// a_f in [0, 1] the open fraction of face f: on the finest level 1 for an active MAC face (its
// aperture in the cut-cell wall form, FluidConfig::wall_form) and 0 for a wall or inflow face
// (homogeneous Neumann); a face to an outflow ghost keeps x_nb = -x_c
// (homogeneous Dirichlet on the box face). Coarse levels: cells merged 2x2x2 (fluid if any child
// is; only the axes of smallest spacing are halved, so a flat box semi-coarsens until isotropic),
// a_f the mean of the fine faces it covers (rediscretisation on the masked domain, as
// in e.g. Trottenberg, Oosterlee & Schueller, "Multigrid", 2001, ch. 5 and 7). Transfer: mean of
// the eight children (restriction), piecewise constant (prolongation, its adjoint up to 1/8);
// smoother: red-black Gauss-Seidel, red then black before the coarse correction and black then
// red after it, so that the V-cycle is a symmetric preconditioner; coarsest level: Jacobi-PCG.
// Precision: the V-cycle (the preconditioner) works in single precision, the CG around it, the
// operator A, the residuals and the solution in double. A preconditioner need only approximate
// A^-1; rounding it to float perturbs M^-1 by ~1e-7 relative, which changes CG's iteration count
// by nothing measurable while the true residual is still computed, and converges, in double
// (mixed-precision multigrid: Goeddeke, Strzodka & Turek, Int. J. Parallel Emergent Distrib.
// Syst. 22 (2007) 221; the same holds for the plain V-cycle iteration, an iterative refinement).
// It halves the bytes of the smoother, transfers and coarse levels, ~2/3 of a PCG iteration.
// Without any Dirichlet face the problem is singular; the right side is then projected onto the
// mean-free fields and the solution is returned with zero mean.
#include <array>
#include <cstdint>
#include <vector>

#include "grid/field.hpp"
#include "grid/fluid_mask.hpp"

namespace ibdem::fluid {

struct MultigridOptions {
  int pre_smooth = 2;   // red-black Gauss-Seidel sweeps before the coarse correction
  int post_smooth = 2;  // and after it
  // Over-relaxation factor omega of the red-black sweeps (SOR). Over-relaxed red-black smoothing
  // damps the high frequencies of the 3-D seven-point Laplacian better than omega = 1 (Yavneh,
  // SIAM J. Sci. Comput. 17 (1996) 180); on the paper's elbow at h = 1 mm 1.15 takes MG-PCG from 6
  // to 5 iterations per step at 1e-8 (bench/fluid/fluid_elbow_timing, docs/performance.md).
  double relaxation = 1.15;
  int max_levels = 12;  // cap on the number of levels (1 = smoother + coarse solver only)
};

/// A stretch of consecutive fluid cells of one row whose pressure stencil is of one kind: plain
/// seven-point (packed < 0) or general, with its coefficients packed from entry packed on.
struct StencilSegment {
  std::ptrdiff_t begin = 0;  // linear index of the first cell
  int count = 0;
  int packed = -1;  // index of the first cell in the packed coefficients; -1: plain
};

struct SolveReport {
  int iterations = 0;            // CG iterations (or V-cycles)
  double relative_residual = 0;  // ||b - A x|| / ||b|| (2-norm over fluid cells)
  bool converged = false;
};

class Multigrid {
 public:
  Multigrid(const grid::FluidMask& mask, const MultigridOptions& options = {});

  int levels() const { return static_cast<int>(levels_.size()); }
  bool singular() const { return singular_; }
  const grid::Grid& level_grid(int l) const { return levels_[l].grid; }

  /// y = A x on the finest level (x's periodic ghosts are refreshed).
  void apply(grid::Field& x, grid::Field& y) const;
  /// y = A x and returns x . y, in one pass.
  double apply_dot(grid::Field& x, grid::Field& y) const;
  /// One V-cycle for A e = r from e = 0 (the preconditioner M^-1 r), in single precision on
  /// scale * r (pass scale ~ 1 / ||r|| to keep a small residual within float's range).
  void vcycle(const grid::Field& r, grid::Field& e, double scale = 1.0);
  /// MG-preconditioned CG from the initial guess in x (warm start), until
  /// ||b - A x|| <= max(rel_tol ||b||, abs_tol) or max_iter iterations.
  SolveReport solve_pcg(const grid::Field& b, grid::Field& x, double rel_tol, double abs_tol,
                        int max_iter);
  /// Plain V-cycle iteration x <- x + M^-1 (b - A x) (for convergence-factor studies).
  SolveReport solve_vcycles(const grid::Field& b, grid::Field& x, double rel_tol, int max_iter);

  /// 2-norm over fluid cells of the finest level, and dot product.
  double norm(const grid::Field& f) const;
  double dot(const grid::Field& a, const grid::Field& b) const;
  /// Subtract the mean over fluid cells (used when the problem is singular).
  void remove_mean(grid::Field& f) const;

 private:
  struct Level {
    grid::Grid grid;
    std::vector<std::int8_t> cell;         // grid::CellState
    std::array<std::vector<double>, 3> a;  // open fraction of the low face of each cell
    std::vector<double> diag;              // sum of a (x2 toward outflow ghosts)
    std::vector<grid::RowRun> runs;        // fluid cells
    double inv_h2 = 0.0;
    double a_open = 0.0;  // coefficient of a fully open face (isotropic level)
    // The stencil by segments: the runs cut where a cell changes between plain (isotropic level,
    // all six faces fully open, no Dirichlet face: a_open and no coefficient read) and general;
    // the general cells' coefficients packed in cell order (8 a cell, in double and in float).
    std::vector<StencilSegment> segs;
    std::vector<std::int32_t> run_segs;  // segments of run r: [run_segs[r], run_segs[r + 1])
    std::vector<double> dcoef;
    std::vector<float> fcoef;
    // the V-cycle's unknown, right side and residual (single precision)
    std::vector<float> x, b, r;
    std::array<int, 3> factor{1, 1, 1};  // coarsening factor from the finer level, per axis
  };
  using Spacing = std::array<double, 3>;
  void build_level0(const grid::FluidMask& mask);
  void build_coarse(const Level& fine, std::array<int, 3> factor, Level& coarse);
  void finish_level(Level& lv);
  void smooth(Level& lv, int color_first, int sweeps, bool first_half_done = false);
  void restrict_residual(Level& fine, Level& coarse);
  void prolong_add(const Level& coarse, Level& fine);
  void coarse_solve(Level& lv);
  void cycle(int l, bool first_half_done = false);
  void cycle_on(const grid::Field& r, double scale);  // finest x = scale M^-1 r
  template <class F>
  double blocked_sum(const Level& lv, F&& row_sum) const;
  double level_dot(const Level& lv, const double* a, const double* b) const;
  void level_remove_mean(const Level& lv, double* x) const;

  MultigridOptions options_;
  std::vector<Level> levels_;
  std::vector<Spacing> spacing_;  // cell size per axis of each level
  bool singular_ = true;
  std::size_t fluid_cells_ = 0;
  grid::Field cg_r_, cg_z_, cg_p_, cg_q_;
  mutable std::vector<double> partial_;  // block sums of blocked_sum (scratch)
};

}  // namespace ibdem::fluid
