// FluidMask: cell and face states from a level set; run lists; wall distances.
#include "grid/fluid_mask.hpp"

#include <algorithm>
#include <cmath>

#include "grid/halo.hpp"

namespace ibdem::grid {

std::vector<RowRun> make_runs(const Layout& L, std::array<int, 3> end,
                              const std::function<bool(std::int8_t)>& keep,
                              const std::int8_t* state) {
  std::vector<RowRun> runs;
  for (int k = 0; k < end[2]; ++k) {
    for (int j = 0; j < end[1]; ++j) {
      int i = 0;
      while (i < end[0]) {
        while (i < end[0] && !keep(state[L.index(i, j, k)])) ++i;
        const int start = i;
        while (i < end[0] && keep(state[L.index(i, j, k)])) ++i;
        if (i > start) runs.push_back({L.index(start, j, k), i - start, start, j, k});
      }
    }
  }
  return runs;
}

FluidMask::FluidMask(const Grid& grid, const LevelSet& phi, double theta_min) : grid_(grid) {
  const Layout& L = grid.layout();
  const int g = L.ghost;
  cell_.assign(L.size, static_cast<std::int8_t>(CellState::kSolid));

  // 1. Interior cells: fluid where phi(centre) < 0.
#pragma omp parallel for schedule(static)
  for (int k = 0; k < L.n[2]; ++k)
    for (int j = 0; j < L.n[1]; ++j)
      for (int i = 0; i < L.n[0]; ++i) {
        const bool fluid = !phi || phi(grid.cell_center(i, j, k)) < 0.0;
        cell_[L.index(i, j, k)] =
            static_cast<std::int8_t>(fluid ? CellState::kFluid : CellState::kSolid);
      }
  // 2. Ghost cells beyond inflow/outflow faces; periodic copies; walls stay solid.
  for (int a = 0; a < 3; ++a) {
    for (int side = 0; side < 2; ++side) {
      const BoxFaceKind kind = grid.face(a, side);
      if (kind != BoxFaceKind::kInflow && kind != BoxFaceKind::kOutflow) continue;
      const auto st = static_cast<std::int8_t>(
          kind == BoxFaceKind::kInflow ? CellState::kInflowGhost : CellState::kOutflowGhost);
      for (int k = -g; k < L.n[2] + g; ++k)
        for (int j = -g; j < L.n[1] + g; ++j)
          for (int i = -g; i < L.n[0] + g; ++i) {
            const int q[3] = {i, j, k};
            const bool beyond = side == 0 ? q[a] < 0 : q[a] >= L.n[a];
            bool inside_others = true;
            for (int b = 0; b < 3; ++b)
              if (b != a && (q[b] < 0 || q[b] >= L.n[b])) inside_others = false;
            if (beyond && inside_others) cell_[L.index(i, j, k)] = st;
          }
    }
  }
  fill_periodic_halo(grid, cell_.data());
  n_fluid_ = 0;
  for (std::size_t idx = 0; idx < cell_.size(); ++idx) {
    const Index3 p = L.unindex(static_cast<std::ptrdiff_t>(idx));
    if (p.i >= 0 && p.j >= 0 && p.k >= 0 && p.i < L.n[0] && p.j < L.n[1] && p.k < L.n[2] &&
        cell_[idx] == static_cast<std::int8_t>(CellState::kFluid))
      ++n_fluid_;
  }
  cell_runs_ = make_runs(
      L, L.n, [](std::int8_t s) { return s == static_cast<std::int8_t>(CellState::kFluid); },
      cell_.data());

  // 3. Face states over the interior slots of each component.
  for (int c = 0; c < 3; ++c) {
    face_[c].assign(L.size, static_cast<std::int8_t>(FaceState::kInactive));
    const std::array<int, 3> end{face_slot_end(grid, c, 0), face_slot_end(grid, c, 1),
                                 face_slot_end(grid, c, 2)};
    const std::ptrdiff_t sc = L.stride[c];
    for (int k = 0; k < end[2]; ++k)
      for (int j = 0; j < end[1]; ++j)
        for (int i = 0; i < end[0]; ++i) {
          const std::ptrdiff_t idx = L.index(i, j, k);
          const auto lo = static_cast<CellState>(cell_[idx - sc]);
          const auto hi = static_cast<CellState>(cell_[idx]);
          FaceState fs = FaceState::kInactive;
          const bool flo = lo == CellState::kFluid, fhi = hi == CellState::kFluid;
          if (flo && fhi)
            fs = FaceState::kActive;
          else if ((flo && hi == CellState::kOutflowGhost) ||
                   (fhi && lo == CellState::kOutflowGhost))
            fs = FaceState::kActive;
          else if ((flo && hi == CellState::kInflowGhost) || (fhi && lo == CellState::kInflowGhost))
            fs = FaceState::kInflow;
          face_[c][idx] = static_cast<std::int8_t>(fs);
        }
    face_runs_[c] = make_runs(
        L, end, [](std::int8_t s) { return s == static_cast<std::int8_t>(FaceState::kActive); },
        face_[c].data());
    n_active_[c] = 0;
    for (const RowRun& r : face_runs_[c]) n_active_[c] += static_cast<std::size_t>(r.count);
    inflow_[c].clear();
    for (int k = 0; k < end[2]; ++k)
      for (int j = 0; j < end[1]; ++j)
        for (int i = 0; i < end[0]; ++i)
          if (face_[c][L.index(i, j, k)] == static_cast<std::int8_t>(FaceState::kInflow))
            inflow_[c].push_back(L.index(i, j, k));

    // 4. Wall stencils: active faces whose neighbour along some axis is an inactive in-box slot.
    wall_[c].clear();
    for (const RowRun& r : face_runs_[c]) {
      for (int m = 0; m < r.count; ++m) {
        const std::ptrdiff_t idx = r.begin + m;
        const Index3 p = L.unindex(idx);
        WallStencil ws;
        ws.index = idx;
        bool near_wall = false;
        double phi_f = 0.0;
        bool have_phi_f = false;
        for (int a = 0; a < 3; ++a) {
          for (int side = 0; side < 2; ++side) {
            ws.theta[a][side] = 1.0;
            int q[3] = {p.i, p.j, p.k};
            q[a] += side == 0 ? -1 : 1;
            int w[3] = {q[0], q[1], q[2]};  // the slot holding the neighbour's state
            if (q[a] < 0 || q[a] >= end[a]) {
              if (!grid.periodic(a)) continue;  // a ghost slot: the box BC fills it
              w[a] = (q[a] + end[a]) % end[a];  // periodic image (phi must be periodic too)
            }
            const std::ptrdiff_t nb = L.index(w[0], w[1], w[2]);
            if (face_[c][nb] != static_cast<std::int8_t>(FaceState::kInactive)) continue;
            near_wall = true;
            double theta = 1.0;
            if (phi) {
              if (!have_phi_f) {
                phi_f = phi(grid.face_center(c, p.i, p.j, p.k));
                have_phi_f = true;
              }
              const double phi_nb = phi(grid.face_center(c, q[0], q[1], q[2]));
              if (phi_f < 0.0 && phi_nb > 0.0) {
                theta = phi_f / (phi_f - phi_nb);
              } else if (phi_f < 0.0 &&
                         !(a == c && !grid.periodic(a) && (q[a] == 0 || q[a] == L.n[a]))) {
                // The neighbour is closed (next to a solid cell) but still in the fluid: the wall
                // lies beyond it; locate it on the next face along the line (at most 2h away).
                // (A closed neighbour on a box face is the box wall itself: theta = 1.)
                int q2[3] = {q[0], q[1], q[2]};
                q2[a] += side == 0 ? -1 : 1;
                const double phi_2 = phi(grid.face_center(c, q2[0], q2[1], q2[2]));
                theta = phi_2 > 0.0 ? 1.0 - phi_nb / (phi_2 - phi_nb) : 2.0;
              }
            }
            ws.theta[a][side] = std::clamp(theta, theta_min, 2.0);
          }
        }
        if (near_wall) wall_[c].push_back(ws);
      }
    }
  }
}

double FluidMask::fluid_fraction() const {
  return static_cast<double>(n_fluid_) / static_cast<double>(grid_.layout().cell_count());
}

}  // namespace ibdem::grid
