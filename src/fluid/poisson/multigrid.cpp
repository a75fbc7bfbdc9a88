// Multigrid: levels, red-black Gauss-Seidel, transfers, V-cycle and MG-PCG (see multigrid.hpp).
#include "fluid/poisson/multigrid.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "grid/halo.hpp"

namespace ibdem::fluid {

using grid::CellState;
using grid::FaceState;
using grid::Index3;
using grid::Layout;
using grid::RowRun;

namespace {

constexpr auto kFluid = static_cast<std::int8_t>(CellState::kFluid);
constexpr auto kOutflowGhost = static_cast<std::int8_t>(CellState::kOutflowGhost);
using Segment = StencilSegment;
constexpr std::ptrdiff_t kPacked = 8;  // packed coefficients a general cell

/// Mark the ghost cells beyond inflow and outflow box faces (interior range of the other axes).
void mark_box_ghosts(const grid::Grid& g, std::vector<std::int8_t>& cell) {
  const Layout& L = g.layout();
  const int gh = L.ghost;
  for (int a = 0; a < 3; ++a)
    for (int side = 0; side < 2; ++side) {
      const auto kind = g.face(a, side);
      if (kind != grid::BoxFaceKind::kInflow && kind != grid::BoxFaceKind::kOutflow) continue;
      const auto st = static_cast<std::int8_t>(
          kind == grid::BoxFaceKind::kInflow ? CellState::kInflowGhost : CellState::kOutflowGhost);
      for (int k = -gh; k < L.n[2] + gh; ++k)
        for (int j = -gh; j < L.n[1] + gh; ++j)
          for (int i = -gh; i < L.n[0] + gh; ++i) {
            const int q[3] = {i, j, k};
            const bool beyond = side == 0 ? q[a] < 0 : q[a] >= L.n[a];
            bool inside_others = true;
            for (int b = 0; b < 3; ++b)
              if (b != a && (q[b] < 0 || q[b] >= L.n[b])) inside_others = false;
            if (beyond && inside_others) cell[L.index(i, j, k)] = st;
          }
    }
}

/// The seven-point stencil of one level in precision T, by segments (StencilSegment,
/// multigrid.hpp): a plain segment takes (A x)_c = ao (sum of the six neighbours - 6 x_c) without
/// reading any coefficient; a general one reads its cells' packed coefficients k (kPacked per cell:
/// west, east, south, north, bottom, top, diagonal, 1 / diagonal) in cell order. The plain rows
/// are branch-free, contiguous loops, and the general cells (14 % at the paper's elbow, h = 1 mm)
/// read one contiguous stream instead of eight box-sized arrays at scattered places.
template <class T>
struct Stencil {
  const Segment* seg;
  const std::int32_t* run_seg;  // segments of run r: [run_seg[r], run_seg[r + 1])
  const T* k;                   // packed coefficients
  T ao;
  std::ptrdiff_t sy, sz;
  T h2_6;  // 1 / (6 ao): the Gauss-Seidel weight of b at a plain cell (0 if not isotropic)

  T plain(const T* x, std::ptrdiff_t c) const {
    return ao * (x[c - 1] + x[c + 1] + x[c - sy] + x[c + sy] + x[c - sz] + x[c + sz] - T(6) * x[c]);
  }
  T off_diagonal(const T* x, std::ptrdiff_t c, const T* kc) const {
    return kc[0] * x[c - 1] + kc[1] * x[c + 1] + kc[2] * x[c - sy] + kc[3] * x[c + sy] +
           kc[4] * x[c - sz] + kc[5] * x[c + sz];
  }
  T general(const T* x, std::ptrdiff_t c, const T* kc) const {
    return off_diagonal(x, c, kc) - kc[6] * x[c];
  }
  /// y = A x on the cells of run r; each (A x)_c is also handed to f(c, (A x)_c).
  template <class F>
  void apply_run(std::ptrdiff_t r, const T* x, F&& f) const {
    for (std::int32_t s = run_seg[r]; s < run_seg[r + 1]; ++s) {
      const Segment g = seg[s];
      const std::ptrdiff_t e = g.begin + g.count;
      if (g.packed < 0) {
        for (std::ptrdiff_t c = g.begin; c < e; ++c) f(c, plain(x, c));
      } else {
        const T* kc = k + kPacked * static_cast<std::ptrdiff_t>(g.packed);
        for (std::ptrdiff_t c = g.begin; c < e; ++c, kc += kPacked) f(c, general(x, c, kc));
      }
    }
  }
};

// Lv is Multigrid::Level (deduced: the type is private to the class).
template <class Lv>
Stencil<double> double_stencil(const Lv& lv) {
  const Layout& L = lv.grid.layout();
  return {lv.segs.data(),
          lv.run_segs.data(),
          lv.dcoef.data(),
          lv.a_open,
          L.stride[1],
          L.stride[2],
          lv.a_open > 0 ? 1.0 / lv.a_open / 6.0 : 0.0};
}
template <class Lv>
Stencil<float> float_stencil(const Lv& lv) {
  const Layout& L = lv.grid.layout();
  return {lv.segs.data(),
          lv.run_segs.data(),
          lv.fcoef.data(),
          static_cast<float>(lv.a_open),
          L.stride[1],
          L.stride[2],
          lv.a_open > 0 ? static_cast<float>(1.0 / lv.a_open / 6.0) : 0.0f};
}

/// y = A x over the runs (x's periodic ghosts must be current).
template <class T>
void apply_runs(std::ptrdiff_t nruns, const Stencil<T>& st, const T* x, T* y) {
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t r = 0; r < nruns; ++r)
    st.apply_run(r, x, [y](std::ptrdiff_t c, T v) { y[c] = v; });
}

template <class T>
void zero_runs(const std::vector<RowRun>& runs, T* x) {
  const auto nruns = static_cast<std::ptrdiff_t>(runs.size());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t q = 0; q < nruns; ++q) {
    const RowRun run = runs[q];
    for (std::ptrdiff_t c = run.begin; c < run.begin + run.count; ++c) x[c] = T(0);
  }
}

}  // namespace

Multigrid::Multigrid(const grid::FluidMask& mask, const MultigridOptions& options)
    : options_(options) {
  build_level0(mask);
  // Coarsen the axes of smallest spacing (all of them when the grid is isotropic); stop when one
  // of those cannot be halved (odd count, or a single cell), so the levels stay near-isotropic.
  while (static_cast<int>(levels_.size()) < options_.max_levels) {
    const grid::Grid& g = levels_.back().grid;
    const Spacing& hs = spacing_.back();
    const double hmin = std::min({hs[0], hs[1], hs[2]});
    std::array<int, 3> factor{1, 1, 1};
    bool ok = true;
    for (int a = 0; a < 3; ++a) {
      if (hs[a] > 1.01 * hmin) continue;
      if (g.n(a) % 2 != 0 || g.n(a) < 2) ok = false;
      factor[a] = 2;
    }
    if (!ok || levels_.back().runs.size() < 2) break;
    Level coarse;
    build_coarse(levels_.back(), factor, coarse);
    levels_.push_back(std::move(coarse));
  }
  const Layout& L = levels_[0].grid.layout();
  cg_r_ = grid::Field(L);
  cg_z_ = grid::Field(L);
  cg_p_ = grid::Field(L);
  cg_q_ = grid::Field(L);
}

void Multigrid::build_level0(const grid::FluidMask& mask) {
  Level lv;
  lv.grid = mask.grid();
  const Layout& L = lv.grid.layout();
  const double ih2 = 1.0 / (lv.grid.h() * lv.grid.h());
  spacing_.push_back({lv.grid.h(), lv.grid.h(), lv.grid.h()});
  lv.cell.assign(mask.cell_data(), mask.cell_data() + L.size);
  for (int c = 0; c < 3; ++c) {
    lv.a[c].assign(L.size, 0.0);
    const std::int8_t* fs = mask.face_data(c);
    // cut cells: the face's aperture times 1/h^2 (the operator stays symmetric: it is the
    // cut-cell divergence of the aperture-weighted gradient)
    const double* ap = mask.cut_cell() ? mask.aperture_data(c) : nullptr;
    for (std::size_t idx = 0; idx < L.size; ++idx)
      lv.a[c][idx] = fs[idx] == static_cast<std::int8_t>(FaceState::kActive)
                         ? (ap ? ap[idx] * ih2 : ih2)
                         : 0.0;
    grid::fill_periodic_halo(lv.grid, lv.a[c].data());
  }
  finish_level(lv);
  fluid_cells_ = 0;
  for (const RowRun& r : lv.runs) fluid_cells_ += static_cast<std::size_t>(r.count);
  levels_.push_back(std::move(lv));
}

void Multigrid::build_coarse(const Level& fine, std::array<int, 3> r, Level& lv) {
  const grid::Grid& gf = fine.grid;
  lv.factor = r;
  // The Grid keeps the spacing of the finest coarsened axis; spacing_ holds all three.
  lv.grid = grid::Grid(gf.origin(), gf.h(), {gf.n(0) / r[0], gf.n(1) / r[1], gf.n(2) / r[2]},
                       gf.faces(), 1);
  Spacing hs = spacing_.back();
  for (int a = 0; a < 3; ++a) hs[a] *= r[a];
  spacing_.push_back(hs);
  const Layout& L = lv.grid.layout();
  const Layout& F = gf.layout();
  lv.cell.assign(L.size, static_cast<std::int8_t>(CellState::kSolid));
  for (int k = 0; k < L.n[2]; ++k)
    for (int j = 0; j < L.n[1]; ++j)
      for (int i = 0; i < L.n[0]; ++i) {
        bool any = false;
        for (int dk = 0; dk < r[2]; ++dk)
          for (int dj = 0; dj < r[1]; ++dj)
            for (int di = 0; di < r[0]; ++di)
              any =
                  any || fine.cell[F.index(r[0] * i + di, r[1] * j + dj, r[2] * k + dk)] == kFluid;
        if (any) lv.cell[L.index(i, j, k)] = kFluid;
      }
  mark_box_ghosts(lv.grid, lv.cell);
  grid::fill_periodic_halo(lv.grid, lv.cell.data());
  for (int c = 0; c < 3; ++c) {
    lv.a[c].assign(L.size, 0.0);
    const int b1 = (c + 1) % 3, b2 = (c + 2) % 3;
    const int e0 = grid::face_slot_end(lv.grid, c, 0), e1 = grid::face_slot_end(lv.grid, c, 1),
              e2 = grid::face_slot_end(lv.grid, c, 2);
    for (int k = 0; k < e2; ++k)
      for (int j = 0; j < e1; ++j)
        for (int i = 0; i < e0; ++i) {
          const int q[3] = {r[0] * i, r[1] * j, r[2] * k};
          double s = 0.0;
          for (int d2 = 0; d2 < r[b2]; ++d2)
            for (int d1 = 0; d1 < r[b1]; ++d1) {
              int f[3] = {q[0], q[1], q[2]};
              f[b1] += d1;
              f[b2] += d2;
              s += fine.a[c][F.index(f[0], f[1], f[2])];
            }
          // open fraction of the coarse face, times the ratio of spacings squared (the fine
          // coefficients carry 1 / h_c^2)
          lv.a[c][L.index(i, j, k)] = s / (r[b1] * r[b2] * r[c] * r[c]);
        }
    // A periodic axis of one cell couples a cell with itself: no coupling at all.
    if (lv.grid.periodic(c) && L.n[c] == 1) std::fill(lv.a[c].begin(), lv.a[c].end(), 0.0);
    grid::fill_periodic_halo(lv.grid, lv.a[c].data());
  }
  finish_level(lv);
}

void Multigrid::finish_level(Level& lv) {
  const Layout& L = lv.grid.layout();
  lv.inv_h2 = 1.0;  // the coefficients a carry 1 / h_c^2
  lv.diag.assign(L.size, 0.0);
  for (int k = 0; k < L.n[2]; ++k)
    for (int j = 0; j < L.n[1]; ++j)
      for (int i = 0; i < L.n[0]; ++i) {
        const std::ptrdiff_t idx = L.index(i, j, k);
        if (lv.cell[idx] != kFluid) continue;
        double d = 0.0;
        for (int c = 0; c < 3; ++c) {
          const std::ptrdiff_t s = L.stride[c];
          d += lv.a[c][idx] * (lv.cell[idx - s] == kOutflowGhost ? 2.0 : 1.0);
          d += lv.a[c][idx + s] * (lv.cell[idx + s] == kOutflowGhost ? 2.0 : 1.0);
          if (lv.cell[idx - s] == kOutflowGhost && lv.a[c][idx] > 0) singular_ = false;
          if (lv.cell[idx + s] == kOutflowGhost && lv.a[c][idx + s] > 0) singular_ = false;
        }
        lv.diag[idx] = d;
      }
  // Cells with no open face (isolated) take no part in the solve.
  for (std::size_t idx = 0; idx < L.size; ++idx)
    if (lv.cell[idx] == kFluid && lv.diag[idx] <= 0.0)
      lv.cell[idx] = static_cast<std::int8_t>(CellState::kSolid);
  lv.runs = grid::make_runs(
      L, L.n, [](std::int8_t s) { return s == kFluid; }, lv.cell.data());
  // Plain cells (isotropic level, all six faces fully open, no Dirichlet face) take the plain
  // seven-point stencil without reading coefficients; the others' are packed (Stencil above).
  const Spacing& hs = spacing_.back();
  lv.a_open = (hs[0] == hs[1] && hs[1] == hs[2]) ? 1.0 / (hs[0] * hs[0]) : 0.0;
  auto full = [&](double a) { return std::abs(a - lv.a_open) <= 1e-14 * lv.a_open; };
  auto plain = [&](std::ptrdiff_t idx) {
    if (lv.a_open <= 0 || !full(lv.diag[idx] / 6.0)) return false;
    for (int c = 0; c < 3; ++c) {
      const std::ptrdiff_t st = L.stride[c];
      if (!full(lv.a[c][idx]) || !full(lv.a[c][idx + st]) || lv.cell[idx - st] == kOutflowGhost ||
          lv.cell[idx + st] == kOutflowGhost)
        return false;
    }
    return true;
  };
  lv.segs.clear();
  lv.dcoef.clear();
  lv.run_segs.assign(1, 0);
  const std::ptrdiff_t sy = L.stride[1], sz = L.stride[2];
  for (const RowRun& run : lv.runs) {
    for (std::ptrdiff_t c = run.begin; c < run.begin + run.count; ++c) {
      const bool p = plain(c);
      if (lv.segs.size() == static_cast<std::size_t>(lv.run_segs.back()) ||
          (lv.segs.back().packed < 0) != p)
        lv.segs.push_back({c, 0, p ? -1 : static_cast<int>(lv.dcoef.size() / kPacked)});
      ++lv.segs.back().count;
      if (!p)
        lv.dcoef.insert(lv.dcoef.end(),
                        {lv.a[0][c], lv.a[0][c + 1], lv.a[1][c], lv.a[1][c + sy], lv.a[2][c],
                         lv.a[2][c + sz], lv.diag[c], 1.0 / lv.diag[c]});
    }
    lv.run_segs.push_back(static_cast<std::int32_t>(lv.segs.size()));
  }
  lv.fcoef.assign(lv.dcoef.begin(), lv.dcoef.end());
  lv.x.assign(L.size, 0.0f);
  lv.b.assign(L.size, 0.0f);
  lv.r.assign(L.size, 0.0f);
}

// Sums over the fluid cells are taken in fixed blocks of runs (the blocks depend on the mask
// only), each block serially, the block sums then in order: the result is the same for any
// thread count, so a run is bit-reproducible whatever OMP_NUM_THREADS is.
namespace {
constexpr std::ptrdiff_t kRunsPerBlock = 64;
}

template <class F>
double Multigrid::blocked_sum(const Level& lv, F&& row_sum) const {
  const auto nruns = static_cast<std::ptrdiff_t>(lv.runs.size());
  const std::ptrdiff_t nblocks = (nruns + kRunsPerBlock - 1) / kRunsPerBlock;
  partial_.assign(static_cast<std::size_t>(nblocks), 0.0);
  double* part = partial_.data();
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t blk = 0; blk < nblocks; ++blk) {
    double s = 0.0;
    const std::ptrdiff_t end = std::min(nruns, (blk + 1) * kRunsPerBlock);
    for (std::ptrdiff_t r = blk * kRunsPerBlock; r < end; ++r) s += row_sum(r);
    part[blk] = s;
  }
  double total = 0.0;
  for (std::ptrdiff_t blk = 0; blk < nblocks; ++blk) total += part[blk];
  return total;
}

double Multigrid::level_dot(const Level& lv, const double* a, const double* b) const {
  return blocked_sum(lv, [&](std::ptrdiff_t ri) {
    const RowRun& run = lv.runs[ri];
    double s = 0.0;
    for (int m = 0; m < run.count; ++m) s += a[run.begin + m] * b[run.begin + m];
    return s;
  });
}

void Multigrid::level_remove_mean(const Level& lv, double* x) const {
  const double s = blocked_sum(lv, [&](std::ptrdiff_t ri) {
    const RowRun& run = lv.runs[ri];
    double t = 0.0;
    for (int m = 0; m < run.count; ++m) t += x[run.begin + m];
    return t;
  });
  double n = 0.0;
  for (const RowRun& run : lv.runs) n += run.count;
  const auto nruns = static_cast<std::ptrdiff_t>(lv.runs.size());
  const double mean = n > 0 ? s / n : 0.0;
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t r = 0; r < nruns; ++r) {
    const RowRun run = lv.runs[r];
    for (int m = 0; m < run.count; ++m) x[run.begin + m] -= mean;
  }
}

void Multigrid::smooth(Level& lv, int color_first, int sweeps, bool first_half_done) {
  const Stencil<float> st = float_stencil(lv);
  const auto omega = static_cast<float>(options_.relaxation);
  const float sixth = 1.0f / 6.0f;
  float* x = lv.x.data();
  const float* b = lv.b.data();
  const std::ptrdiff_t sy = st.sy, sz = st.sz;
  const auto nruns = static_cast<std::ptrdiff_t>(lv.runs.size());
  for (int sweep = 0; sweep < sweeps; ++sweep) {
    for (int half = sweep == 0 && first_half_done ? 1 : 0; half < 2; ++half) {
      const int color = (color_first + half) & 1;
      grid::fill_periodic_halo(lv.grid, x);
#pragma omp parallel for schedule(static)
      for (std::ptrdiff_t r = 0; r < nruns; ++r) {
        const RowRun run = lv.runs[r];
        // parity of the run's first cell, then of each segment's (cells of one colour: stride 2;
        // their neighbours are all of the other colour, so the loops carry no dependence)
        const int parity = (run.i + run.j + run.k) & 1;
        for (std::int32_t s = st.run_seg[r]; s < st.run_seg[r + 1]; ++s) {
          const Segment g = st.seg[s];
          const std::ptrdiff_t start = ((parity + (g.begin - run.begin)) & 1) == color ? 0 : 1;
          const std::ptrdiff_t e = g.begin + g.count;
          if (g.packed < 0) {
            for (std::ptrdiff_t c = g.begin + start; c < e; c += 2) {
              const float gs =
                  (x[c - 1] + x[c + 1] + x[c - sy] + x[c + sy] + x[c - sz] + x[c + sz]) * sixth -
                  st.h2_6 * b[c];
              x[c] += omega * (gs - x[c]);
            }
          } else {
            const float* kc = st.k + kPacked * (g.packed + start);
            for (std::ptrdiff_t c = g.begin + start; c < e; c += 2, kc += 2 * kPacked) {
              const float gs = (st.off_diagonal(x, c, kc) - b[c]) * kc[7];
              x[c] += omega * (gs - x[c]);
            }
          }
        }
      }
    }
  }
}

void Multigrid::restrict_residual(Level& fine, Level& coarse) {
  // fine r = b - A x (fluid cells; r stays 0 elsewhere), then coarse b = the children's mean.
  const Layout& F = fine.grid.layout();
  const std::array<int, 3> f3 = coarse.factor;
  const float w = 1.0f / static_cast<float>(f3[0] * f3[1] * f3[2]);
  const Stencil<float> st = float_stencil(fine);
  grid::fill_periodic_halo(fine.grid, fine.x.data());
  const float* x = fine.x.data();
  const float* fb = fine.b.data();
  float* res = fine.r.data();
  const auto nfine = static_cast<std::ptrdiff_t>(fine.runs.size());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t q = 0; q < nfine; ++q)
    st.apply_run(q, x, [=](std::ptrdiff_t c, float ax) { res[c] = fb[c] - ax; });
  float* b = coarse.b.data();
  const auto nruns = static_cast<std::ptrdiff_t>(coarse.runs.size());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t q = 0; q < nruns; ++q) {
    const RowRun run = coarse.runs[q];
    const Index3 p{run.i, run.j, run.k};
    for (int m = 0; m < run.count; ++m) {
      float s = 0.0f;
      for (int dk = 0; dk < f3[2]; ++dk)
        for (int dj = 0; dj < f3[1]; ++dj) {
          const std::ptrdiff_t f = F.index(f3[0] * (p.i + m), f3[1] * p.j + dj, f3[2] * p.k + dk);
          s += res[f];
          if (f3[0] == 2) s += res[f + 1];
        }
      b[run.begin + m] = w * s;
    }
  }
}

void Multigrid::prolong_add(const Level& coarse, Level& fine) {
  const Layout& C = coarse.grid.layout();
  const std::array<int, 3> f3 = coarse.factor;
  const float* e = coarse.x.data();
  float* x = fine.x.data();
  const auto nruns = static_cast<std::ptrdiff_t>(fine.runs.size());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t q = 0; q < nruns; ++q) {
    const RowRun run = fine.runs[q];
    const Index3 p{run.i, run.j, run.k};
    const std::ptrdiff_t base = C.index(0, p.j / f3[1], p.k / f3[2]);
    if (f3[0] == 2)
      for (int m = 0; m < run.count; ++m) x[run.begin + m] += e[base + (p.i + m) / 2];
    else
      for (int m = 0; m < run.count; ++m) x[run.begin + m] += e[base + p.i + m];
  }
}

void Multigrid::coarse_solve(Level& lv) {
  // Jacobi-preconditioned CG to (near) machine precision, in double: the coarsest grid is tiny.
  const Layout& L = lv.grid.layout();
  const Stencil<double> st = double_stencil(lv);
  std::vector<double> x(L.size, 0.0), b(L.size, 0.0), r(L.size, 0.0), p(L.size, 0.0),
      q(L.size, 0.0), z(L.size, 0.0);
  for (const RowRun& run : lv.runs)
    for (std::ptrdiff_t c = run.begin; c < run.begin + run.count; ++c) b[c] = lv.b[c];
  if (singular_) level_remove_mean(lv, b.data());
  r = b;
  const double bnorm = std::sqrt(level_dot(lv, r.data(), r.data()));
  auto precondition = [&]() {
    for (const RowRun& run : lv.runs)
      for (std::ptrdiff_t c = run.begin; c < run.begin + run.count; ++c) z[c] = -r[c] / lv.diag[c];
  };
  precondition();
  p = z;
  double rz = level_dot(lv, r.data(), z.data());
  std::size_t n = 0;
  for (const RowRun& run : lv.runs) n += static_cast<std::size_t>(run.count);
  const int max_iter = bnorm > 0.0 ? static_cast<int>(4 * n + 50) : 0;  // b = 0: x = 0
  for (int it = 0; it < max_iter; ++it) {
    grid::fill_periodic_halo(lv.grid, p.data());
    apply_runs(static_cast<std::ptrdiff_t>(lv.runs.size()), st, p.data(), q.data());
    const double pq = level_dot(lv, p.data(), q.data());
    if (pq == 0.0) break;
    const double alpha = rz / pq;
    for (const RowRun& run : lv.runs)
      for (std::ptrdiff_t c = run.begin; c < run.begin + run.count; ++c) {
        x[c] += alpha * p[c];
        r[c] -= alpha * q[c];
      }
    if (std::sqrt(level_dot(lv, r.data(), r.data())) <= 1e-13 * bnorm) break;
    precondition();
    const double rz_new = level_dot(lv, r.data(), z.data());
    const double beta = rz_new / rz;
    rz = rz_new;
    for (const RowRun& run : lv.runs)
      for (std::ptrdiff_t c = run.begin; c < run.begin + run.count; ++c) p[c] = z[c] + beta * p[c];
  }
  if (singular_) level_remove_mean(lv, x.data());
  float* xf = lv.x.data();
  for (const RowRun& run : lv.runs)
    for (std::ptrdiff_t c = run.begin; c < run.begin + run.count; ++c)
      xf[c] = static_cast<float>(x[c]);
}

void Multigrid::cycle(int l, bool first_half_done) {
  Level& lv = levels_[l];
  if (l + 1 == levels()) {
    coarse_solve(lv);
    return;
  }
  smooth(lv, 0, options_.pre_smooth, first_half_done);
  Level& next = levels_[l + 1];
  restrict_residual(lv, next);
  zero_runs(next.runs, next.x.data());
  cycle(l + 1);
  prolong_add(next, lv);
  smooth(lv, 1, options_.post_smooth);
}

void Multigrid::cycle_on(const grid::Field& r, double scale) {
  // The V-cycle is linear: it runs on scale r (scale ~ 1 / ||r||, so that a residual that has
  // shrunk by many orders stays far inside float's range); its result x is M^-1 r times scale.
  // From x = 0 the first red half-sweep is x_red = omega (-b / diag) (its black neighbours are
  // still 0): it is done here with the copy of the right side, in the same pass.
  Level& lv = levels_[0];
  const auto nruns = static_cast<std::ptrdiff_t>(lv.runs.size());
  float* b = lv.b.data();
  float* x = lv.x.data();
  const double* rr = r.data();
  const bool fuse = options_.pre_smooth > 0 && levels() > 1;
  const Stencil<float> st = float_stencil(lv);
  const auto omega = static_cast<float>(options_.relaxation);
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t q = 0; q < nruns; ++q) {
    const RowRun run = lv.runs[q];
    const std::ptrdiff_t red = ((run.i + run.j + run.k) & 1) == 0 ? 0 : 1;
    for (std::int32_t s = st.run_seg[q]; s < st.run_seg[q + 1]; ++s) {
      const Segment g = st.seg[s];
      const float* kc = g.packed < 0 ? nullptr : st.k + kPacked * g.packed;
      for (std::ptrdiff_t c = g.begin; c < g.begin + g.count; ++c) {
        const auto bc = static_cast<float>(scale * rr[c]);
        b[c] = bc;
        // entries outside the fluid are never written: they stay 0
        const float inv_diag = kc ? kc[kPacked * (c - g.begin) + 7] : st.h2_6;
        x[c] = fuse && ((c - run.begin) & 1) == red ? omega * (0.0f - inv_diag * bc) : 0.0f;
      }
    }
  }
  cycle(0, fuse);
}

void Multigrid::vcycle(const grid::Field& r, grid::Field& e, double scale) {
  cycle_on(r, scale);
  const Level& lv = levels_[0];
  const auto nruns = static_cast<std::ptrdiff_t>(lv.runs.size());
  const double inv_scale = 1.0 / scale;
  double* ee = e.data();
  const float* x = lv.x.data();
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t q = 0; q < nruns; ++q) {
    const RowRun run = lv.runs[q];
    for (std::ptrdiff_t c = run.begin; c < run.begin + run.count; ++c) ee[c] = inv_scale * x[c];
  }
  if (singular_) remove_mean(e);
}

void Multigrid::apply(grid::Field& x, grid::Field& y) const {
  const Level& lv = levels_[0];
  grid::fill_periodic_halo(lv.grid, x.data());
  apply_runs(static_cast<std::ptrdiff_t>(lv.runs.size()), double_stencil(lv), x.data(), y.data());
}

double Multigrid::apply_dot(grid::Field& x, grid::Field& y) const {
  const Level& lv = levels_[0];
  grid::fill_periodic_halo(lv.grid, x.data());
  const Stencil<double> st = double_stencil(lv);
  const double* xx = x.data();
  double* yy = y.data();
  return blocked_sum(lv, [&](std::ptrdiff_t r) {
    double s = 0.0;
    st.apply_run(r, xx, [&](std::ptrdiff_t c, double v) {
      yy[c] = v;
      s += xx[c] * v;
    });
    return s;
  });
}

double Multigrid::norm(const grid::Field& f) const {
  return std::sqrt(level_dot(levels_[0], f.data(), f.data()));
}
double Multigrid::dot(const grid::Field& a, const grid::Field& b) const {
  return level_dot(levels_[0], a.data(), b.data());
}
void Multigrid::remove_mean(grid::Field& f) const { level_remove_mean(levels_[0], f.data()); }

namespace {
/// Zero every entry of x that is not a fluid cell of the level (ghosts included).
void zero_outside(const std::vector<std::int8_t>& cell, grid::Field& x) {
  double* d = x.data();
  const auto n = static_cast<std::ptrdiff_t>(cell.size());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < n; ++i)
    if (cell[i] != kFluid) d[i] = 0.0;
}
}  // namespace

SolveReport Multigrid::solve_pcg(const grid::Field& b_in, grid::Field& x, double rel_tol,
                                 double abs_tol, int max_iter) {
  const Level& lv = levels_[0];
  const auto nruns = static_cast<std::ptrdiff_t>(lv.runs.size());
  zero_outside(lv.cell, x);
  // b (projected onto the range when singular) is kept in cg_z_ until the first preconditioning.
  grid::Field& r = cg_r_;
  grid::Field& z = cg_z_;
  grid::Field& p = cg_p_;
  grid::Field& q = cg_q_;
  {
    const double* bb = b_in.data();
    double* zz = z.data();
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t k = 0; k < nruns; ++k) {
      const RowRun run = lv.runs[k];
      for (std::ptrdiff_t c = run.begin; c < run.begin + run.count; ++c) zz[c] = bb[c];
    }
  }
  if (singular_) remove_mean(z);
  const double bnorm = norm(z);
  apply(x, r);
  double* rr = r.data();
  {
    const double* zz = z.data();
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t k = 0; k < nruns; ++k) {
      const RowRun run = lv.runs[k];
      for (std::ptrdiff_t c = run.begin; c < run.begin + run.count; ++c) rr[c] = zz[c] - rr[c];
    }
  }
  SolveReport rep;
  const double target = std::max(rel_tol * bnorm, abs_tol);
  double rnorm = norm(r);
  auto finish = [&](int it) {
    rep.iterations = it;
    rep.relative_residual = bnorm > 0 ? rnorm / bnorm : 0.0;
    rep.converged = rnorm <= target;
    if (singular_) remove_mean(x);
    return rep;
  };
  if (rnorm <= target || bnorm == 0.0) return finish(0);
  double* pp = p.data();
  const double* zz = z.data();
  double* xx = x.data();
  const double* qq = q.data();
  const float* xf = lv.x.data();  // the V-cycle's result: z = xf / scale
  // z = M^-1 r and returns r . z. Without a singular mode z is not stored: r . z and the new
  // search direction read the V-cycle's float result directly (16 B a cell less per iteration).
  double inv_scale = 1.0;
  auto precondition = [&]() {
    const double scale = 1.0 / rnorm;
    inv_scale = rnorm;
    if (singular_) {
      vcycle(r, z, scale);
      return dot(r, z);
    }
    cycle_on(r, scale);
    return blocked_sum(lv, [&](std::ptrdiff_t ri) {
      const RowRun& run = lv.runs[ri];
      double t = 0.0;
      for (std::ptrdiff_t c = run.begin; c < run.begin + run.count; ++c)
        t += rr[c] * (inv_scale * xf[c]);
      return t;
    });
  };
  // p = z + beta p (first = true: p = z)
  auto new_direction = [&](double beta, bool first) {
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t k = 0; k < nruns; ++k) {
      const RowRun run = lv.runs[k];
      const std::ptrdiff_t e = run.begin + run.count;
      if (singular_ && first)
        for (std::ptrdiff_t c = run.begin; c < e; ++c) pp[c] = zz[c];
      else if (singular_)
        for (std::ptrdiff_t c = run.begin; c < e; ++c) pp[c] = zz[c] + beta * pp[c];
      else if (first)
        for (std::ptrdiff_t c = run.begin; c < e; ++c) pp[c] = inv_scale * xf[c];
      else
        for (std::ptrdiff_t c = run.begin; c < e; ++c) pp[c] = inv_scale * xf[c] + beta * pp[c];
    }
  };
  double rz = precondition();
  new_direction(0.0, true);
  for (int it = 1; it <= max_iter; ++it) {
    const double alpha = rz / apply_dot(p, q);  // q = A p and p.q in one pass
    // x += alpha p, r -= alpha q and ||r||^2 in one pass
    rnorm = std::sqrt(blocked_sum(lv, [&](std::ptrdiff_t ri) {
      const RowRun& run = lv.runs[ri];
      double t = 0.0;
      for (std::ptrdiff_t c = run.begin; c < run.begin + run.count; ++c) {
        xx[c] += alpha * pp[c];
        rr[c] -= alpha * qq[c];
        t += rr[c] * rr[c];
      }
      return t;
    }));
    if (rnorm <= target || it == max_iter) return finish(it);
    const double rz_new = precondition();
    const double beta = rz_new / rz;
    rz = rz_new;
    new_direction(beta, false);
  }
  return finish(max_iter);
}

SolveReport Multigrid::solve_vcycles(const grid::Field& b, grid::Field& x, double rel_tol,
                                     int max_iter) {
  const Level& lv = levels_[0];
  const auto nruns = static_cast<std::ptrdiff_t>(lv.runs.size());
  zero_outside(lv.cell, x);
  grid::Field bb(lv.grid.layout());
  {
    const double* src = b.data();
    double* dst = bb.data();
    for (std::ptrdiff_t k = 0; k < nruns; ++k) {
      const RowRun run = lv.runs[k];
      for (std::ptrdiff_t c = run.begin; c < run.begin + run.count; ++c) dst[c] = src[c];
    }
  }
  if (singular_) remove_mean(bb);
  const double bnorm = norm(bb);
  SolveReport rep;
  for (int it = 0; it <= max_iter; ++it) {
    apply(x, cg_r_);
    double* rr = cg_r_.data();
    const double* bd = bb.data();
    for (std::ptrdiff_t k = 0; k < nruns; ++k) {
      const RowRun run = lv.runs[k];
      for (std::ptrdiff_t c = run.begin; c < run.begin + run.count; ++c) rr[c] = bd[c] - rr[c];
    }
    const double rnorm = norm(cg_r_);
    rep.iterations = it;
    rep.relative_residual = bnorm > 0 ? rnorm / bnorm : 0.0;
    rep.converged = rnorm <= rel_tol * bnorm;
    if (rep.converged || it == max_iter) break;
    vcycle(cg_r_, cg_z_, rnorm > 0 ? 1.0 / rnorm : 1.0);
    double* xx = x.data();
    const double* zz = cg_z_.data();
    for (std::ptrdiff_t k = 0; k < nruns; ++k) {
      const RowRun run = lv.runs[k];
      for (std::ptrdiff_t c = run.begin; c < run.begin + run.count; ++c) xx[c] += zz[c];
    }
  }
  if (singular_) remove_mean(x);
  return rep;
}

}  // namespace ibdem::fluid
