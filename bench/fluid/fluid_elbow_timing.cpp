// fluid_elbow_timing: wall time of a fixed number of whole fluid steps on the paper's elbow at
// cell size h (water, U = 0.06 m/s, dt = 1e-3 s, from rest), with the thread count OpenMP is
// given (OMP_NUM_THREADS), and an estimate of the bytes a step moves per fluid cell.
// It is the ibdem side of bench/fluid/compare_pisofoam.sh and of the size scan in
// docs/performance.md.
//
// Usage: fluid_elbow_timing [h_m=0.001] [warm=20] [steps=100] [blocks=1] [poisson_rel_tol=1e-8]
//                           [relaxation=1] (omega of the red-black smoother)
// Set-up (mask, multigrid levels) and `warm` steps are not timed; then `blocks` blocks of `steps`
// steps are timed one by one (steady clock around the step loop only). Output: a `csv,` line per
// block (header line `csv_header,`; wall and process CPU seconds), then the byte model (see
// bytes_per_cell below).
#include <omp.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <vector>

#include "elbow_case.hpp"

namespace {

using namespace ibdem;
using Clock = std::chrono::steady_clock;

/// CPU time of the process (all threads), s: unlike the wall clock, not inflated while the
/// process waits for a core on a loaded machine.
double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

/// Counts the byte model needs: fluid cells, active and wall faces, cells whose pressure stencil
/// is not the plain seven-point one, box entries, and the fluid cells of the coarse levels.
struct Counts {
  double cells = 0, faces = 0, wall_faces = 0, irregular = 0, box = 0, coarse_cells = 0;
  double lines = 0;  // 64-byte lines of one box-sized double array that fluid-cell rows touch
};

Counts count(const fluid::FluidSolver& s) {
  const grid::FluidMask& m = s.mask();
  const grid::Layout& L = s.grid().layout();
  Counts n;
  n.cells = static_cast<double>(m.fluid_cell_count());
  n.box = static_cast<double>(L.size);
  for (int c = 0; c < 3; ++c) {
    n.faces += static_cast<double>(m.active_face_count(c));
    n.wall_faces += static_cast<double>(m.wall_faces(c).size());
  }
  std::ptrdiff_t last_line = -1;
  for (const grid::RowRun& r : m.fluid_cells()) {
    const std::ptrdiff_t l0 = r.begin / 8, l1 = (r.begin + r.count - 1) / 8;
    n.lines += static_cast<double>(l1 - std::max(l0, last_line + 1) + 1);
    last_line = l1;
  }
  for (const grid::RowRun& r : m.fluid_cells())
    for (std::ptrdiff_t i = r.begin; i < r.begin + r.count; ++i) {
      bool reg = true;
      for (int c = 0; c < 3; ++c) {
        const std::ptrdiff_t st = L.stride[c];
        reg = reg && m.face(c, i) == grid::FaceState::kActive &&
              m.face(c, i + st) == grid::FaceState::kActive &&
              m.cell(i - st) != grid::CellState::kOutflowGhost &&
              m.cell(i + st) != grid::CellState::kOutflowGhost;
      }
      if (!reg) n.irregular += 1;
    }
  // Coarse level l: a cell is fluid when any of its 2^l x 2^l x 2^l finest cells is (the
  // multigrid's rule applied l times); the elbow box is a multiple of 16 cells per axis.
  const int levels = const_cast<fluid::FluidSolver&>(s).poisson().levels();
  for (int l = 1; l < levels; ++l) {
    const int b = 1 << l;
    std::vector<char> any(
        static_cast<std::size_t>((L.n[0] / b + 1) * (L.n[1] / b + 1) * (L.n[2] / b + 1)), 0);
    for (const grid::RowRun& r : m.fluid_cells())
      for (int q = 0; q < r.count; ++q) {
        const int i = (r.i + q) / b, j = r.j / b, k = r.k / b;
        any[static_cast<std::size_t>(i + (L.n[0] / b + 1) * (j + (L.n[1] / b + 1) * k))] = 1;
      }
    for (char a : any) n.coarse_cells += a;
  }
  return n;
}

/// Bytes moved per step (8-byte doubles, 1-byte flags). Rule: every array a loop touches is
/// streamed once per loop (stencil neighbours come from cache); a read costs 8 B, a read-modify-
/// write 16 B, a store to a line not read 16 B (write-allocate). Kernels from src/fluid/
/// fluid_solver.cpp and src/fluid/poisson/multigrid.cpp. Returns {fixed part, per MG-PCG
/// iteration}.
struct ByteModel {
  double explicit_terms, predictor, forcing, projection_other, pcg_setup, per_iteration,
      vcycle_fine, vcycle_coarse;
};

ByteModel bytes(const Counts& n) {
  ByteModel b{};
  const double wall_struct = 8 + 48 + 16;  // WallFace: index, 6 weights, 2 diagonals
  // N_c = -A(u) + nu L u: reads the three velocity arrays, stores N_c; wall faces re-read the
  // stencil record and update N_c.
  b.explicit_terms = n.faces * (3 * 8 + 16) + n.wall_faces * (wall_struct + 16);
  // u_c += dt (b1 N + b0 N_old - grad p): u_c RMW, N, N_old, p; wall faces: record + u_c RMW.
  b.predictor = n.faces * (16 + 8 + 8 + 8) + n.wall_faces * (wall_struct + 16);
  b.forcing = n.faces * (16 + 8);  // u_c += dt f_c
  // right side (3 velocities read, b stored), correction (u_c RMW, phi), p += phi, and the
  // divergence check after the step (3 velocities).
  b.projection_other = n.cells * (24 + 16) + n.faces * (16 + 8) + n.cells * (16 + 8) + n.cells * 24;
  // x, y (stored); a general cell also reads its 8 packed coefficients (multigrid.cpp, Stencil)
  const double stencil = 8 + 16 + 64 * n.irregular / n.cells;
  // zero_outside over the whole box (flag read, non-fluid entries stored), b -> z copy, norm,
  // r = A x, r = z - r, norm.
  b.pcg_setup = n.box * 1 + (n.box - n.cells) * 16 + n.cells * (24 + 8 + stencil + 24 + 8);
  // V-cycle on a level, in single precision (4-byte x, b, coefficients; multigrid.hpp): 4
  // red-black sweeps = 8 half passes over x (RMW), b (and the 32 B of packed coefficients of
  // a general cell: half of them are used per pass, but they share the 64-byte lines); the
  // residual (x, b read, r stored), its restriction (r read; coarse b stored, 1/8);
  // prolongation (x RMW, coarse x read). On the finest level the first half pass is fused with
  // the copy of the right side (r read, b and x stored): 7 half passes plus that pass.
  const double irr0 = n.irregular / n.cells;
  auto half_pass = [](double irr) { return 8 + 4 + 32 * irr; };
  auto transfers = [](double irr) { return (4 + 4 + 8 + 32 * irr) + 4 + 8 / 8.0 + 8 + 4 / 8.0; };
  b.vcycle_fine = n.cells * (7 * half_pass(irr0) + transfers(irr0) + (8 + 8 + 8 + 32 * irr0));
  b.vcycle_coarse = n.coarse_cells * (8 * half_pass(0.5) + transfers(0.5) + 8);  // + zeroing x
  // per iteration, in double: q = A p with p.q (stencil), x += a p, r -= a q with ||r||^2
  // (x RMW, p, r RMW, q), r.z with z = x_f / scale read from the V-cycle's float x (r, x_f),
  // p = z + beta p (x_f, p RMW).
  b.per_iteration = n.cells * (stencil + 48 + 12 + 20) + b.vcycle_fine + b.vcycle_coarse;
  return b;
}

}  // namespace

int main(int argc, char** argv) {
  const double h = argc > 1 ? std::atof(argv[1]) : 1e-3;
  const int warm = argc > 2 ? std::atoi(argv[2]) : 20;
  const int steps = argc > 3 ? std::atoi(argv[3]) : 100;
  const int blocks = argc > 4 ? std::atoi(argv[4]) : 1;
  const double tol = argc > 5 ? std::atof(argv[5]) : fluid::FluidConfig{}.poisson_rel_tol;
  const double omega = argc > 6 ? std::atof(argv[6]) : fluid::MultigridOptions{}.relaxation;
  if (!(h > 0) || warm < 0 || steps < 1 || blocks < 1 || !(tol > 0) || !(omega > 0 && omega < 2)) {
    std::fprintf(stderr,
                 "usage: fluid_elbow_timing [h_m] [warm] [steps] [blocks] [rel_tol] [omega]\n");
    return 2;
  }
  const auto t_setup = Clock::now();
  bench::ElbowCase elbow(h, 0.06, tol, omega);
  fluid::FluidSolver& s = *elbow.solver;
  const double setup_s = std::chrono::duration<double>(Clock::now() - t_setup).count();
  const int threads = omp_get_max_threads();
  std::printf(
      "fluid_elbow_timing: elbow h = %g m, U = 0.06 m/s, dt = 1e-3 s, MG-PCG relative "
      "tolerance %g, %d thread(s)\n",
      h, tol, threads);
  std::printf(
      "grid %d x %d x %d = %zu cells, %zu fluid cells (%.1f%%), %d MG levels, set-up %.2f s\n",
      elbow.nx, elbow.ny, elbow.nz, s.grid().layout().cell_count(), s.fluid_cells(),
      100.0 * s.mask().fluid_fraction(), s.poisson().levels(), setup_s);
  for (int i = 0; i < warm; ++i) s.step();
  std::printf(
      "csv_header,h_m,threads,fluid_cells,warm,steps,seconds,s_per_step,cell_updates_per_s,"
      "pcg_iters_per_step,bytes_per_cell,gb_per_s,cpu_seconds\n");
  const Counts n = count(s);
  const ByteModel bm = bytes(n);
  const double fixed =
      bm.explicit_terms + bm.predictor + bm.forcing + bm.projection_other + bm.pcg_setup;
  for (int blk = 0; blk < blocks; ++blk) {
    long iters = 0;
    const double c0 = cpu_seconds();
    const auto t0 = Clock::now();
    for (int i = 0; i < steps; ++i) iters += s.step().poisson.iterations;
    const double sec = std::chrono::duration<double>(Clock::now() - t0).count();
    const double cpu = cpu_seconds() - c0;
    const double it = static_cast<double>(iters) / steps;
    const double per_cell = (fixed + it * bm.per_iteration) / n.cells;
    std::printf("csv,%g,%d,%.0f,%d,%d,%.4f,%.5f,%.4e,%.2f,%.0f,%.2f,%.4f\n", h, threads, n.cells,
                warm + blk * steps, steps, sec, sec / steps, n.cells * steps / sec, it, per_cell,
                per_cell * n.cells * steps / sec * 1e-9, cpu);
  }
  std::printf(
      "counts: fluid cells %.0f, active faces %.0f (%.2f per cell), wall faces %.0f, irregular "
      "pressure cells %.0f (%.1f%%), box entries %.0f, coarse-level fluid cells %.0f (%.3f per "
      "fine cell)\n",
      n.cells, n.faces, n.faces / n.cells, n.wall_faces, n.irregular, 100.0 * n.irregular / n.cells,
      n.box, n.coarse_cells, n.coarse_cells / n.cells);
  // 25 box-sized double arrays are touched on the fluid rows in a step (u, N, N_old, f: 3 each;
  // p, phi, rhs; the four PCG vectors; the finest level's x, b, r, three face coefficients and
  // the diagonal); the coarse levels add about coarse/fine of that.
  std::printf(
      "footprint: %.2f MB per double array on the fluid rows (%.2f entries fetched per fluid "
      "entry; the array holds %.1f MB), about %.0f MB for the 25 arrays a step touches (+%.0f%% "
      "coarse levels)\n",
      n.lines * 64e-6, n.lines * 8 / n.cells, n.box * 8e-6, 25 * n.lines * 64e-6,
      100.0 * n.coarse_cells / n.cells);
  std::printf(
      "bytes per fluid cell: explicit %.0f, predictor %.0f, forcing %.0f, projection (rhs, "
      "correction, p, div check) %.0f, PCG set-up %.0f; per PCG iteration %.0f (V-cycle finest "
      "%.0f, coarse levels %.0f)\n",
      bm.explicit_terms / n.cells, bm.predictor / n.cells, bm.forcing / n.cells,
      bm.projection_other / n.cells, bm.pcg_setup / n.cells, bm.per_iteration / n.cells,
      bm.vcycle_fine / n.cells, bm.vcycle_coarse / n.cells);
  return 0;
}
