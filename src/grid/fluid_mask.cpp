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

namespace {
/// Ghost entries beyond the non-periodic box faces take the value of the last interior slot along
/// the axis (own_axis: the component of a face field, whose slots run to n along it; -1 for a
/// cell field); then the periodic images.
void extend_ghosts(const Grid& grid, double* data, int own_axis) {
  const Layout& L = grid.layout();
  const int g = L.ghost;
  for (int a = 0; a < 3; ++a) {
    if (grid.periodic(a)) continue;
    const int last = L.n[a] - 1 + (a == own_axis ? 1 : 0);
    for (int k = -g; k < L.n[2] + g; ++k)
      for (int j = -g; j < L.n[1] + g; ++j)
        for (int i = -g; i < L.n[0] + g; ++i) {
          int q[3] = {i, j, k};
          if (q[a] >= 0 && q[a] <= last) continue;
          const std::ptrdiff_t to = L.index(q[0], q[1], q[2]);
          q[a] = std::clamp(q[a], 0, last);
          data[to] = data[L.index(q[0], q[1], q[2])];
        }
  }
  fill_periodic_halo(grid, data);
}
}  // namespace

FluidMask::FluidMask(const Grid& grid, const LevelSet& phi, double theta_min,
                     const CutCellOptions& cut)
    : grid_(grid), cut_(cut) {
  const Layout& L = grid.layout();
  const int g = L.ghost;
  cell_.assign(L.size, static_cast<std::int8_t>(CellState::kSolid));
  CutCells cc;
  if (cut_.enabled) cc = compute_cut_cells(grid, phi);

    // 1. Interior cells: fluid where phi(centre) < 0 (cut cells: where the volume fraction is at
    // least min_fraction).
#pragma omp parallel for schedule(static)
  for (int k = 0; k < L.n[2]; ++k)
    for (int j = 0; j < L.n[1]; ++j)
      for (int i = 0; i < L.n[0]; ++i) {
        const std::ptrdiff_t idx = L.index(i, j, k);
        const bool fluid = cut_.enabled
                               ? cc.volume[idx] > 0.0 && cc.volume[idx] >= cut_.min_fraction
                               : !phi || phi(grid.cell_center(i, j, k)) < 0.0;
        cell_[idx] = static_cast<std::int8_t>(fluid ? CellState::kFluid : CellState::kSolid);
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
  if (cut_.enabled) {
    volume_.assign(L.size, 0.0);
    for (std::size_t idx = 0; idx < cell_.size(); ++idx)
      if (cell_[idx] == static_cast<std::int8_t>(CellState::kFluid)) volume_[idx] = cc.volume[idx];
    extend_ghosts(grid, volume_.data(), -1);
  }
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
          if (cut_.enabled && !(cc.aperture[c][idx] > 0.0)) fs = FaceState::kInactive;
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

    if (cut_.enabled) {
      aperture_[c].assign(L.size, 0.0);
      for (int k = 0; k < end[2]; ++k)
        for (int j = 0; j < end[1]; ++j)
          for (int i = 0; i < end[0]; ++i) {
            const std::ptrdiff_t idx = L.index(i, j, k);
            if (face_[c][idx] != static_cast<std::int8_t>(FaceState::kInactive))
              aperture_[c][idx] = cc.aperture[c][idx];
          }
      extend_ghosts(grid, aperture_[c].data(), c);
      cut_wall_stencils(c, phi, theta_min, end);
      continue;
    }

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

void FluidMask::cut_wall_stencils(int c, const LevelSet& phi, double theta_min,
                                  const std::array<int, 3>& end) {
  // Cut-cell form. An open face may have its centre in the solid (aperture < 1/2 for a planar
  // wall). The Shortley-Weller stencil of a face whose centre is in the fluid takes the wall
  // wherever phi changes sign between it and a neighbour (inactive, or open with its centre in
  // the solid: that neighbour is then not read, `closed`), at the linearly interpolated distance;
  // a face whose centre is in the solid takes the wall value 0 at distance h in place of every
  // neighbour that is inactive or has its centre in the solid (a bounded stand-in: its unknown
  // is the mean over an open part that lies within h of the wall).
  const Layout& L = grid_.layout();
  const auto kInactive = static_cast<std::int8_t>(FaceState::kInactive);
  const auto kActive = static_cast<std::int8_t>(FaceState::kActive);
  const double* ap = aperture_[c].data();
  wall_[c].clear();
  for (const RowRun& r : face_runs_[c]) {
    for (int m = 0; m < r.count; ++m) {
      const std::ptrdiff_t idx = r.begin + m;
      const Index3 p = L.unindex(idx);
      // neighbour slots; quick exit when every in-box neighbour is open and full
      std::array<std::array<std::ptrdiff_t, 2>, 3> nbs{};
      std::array<std::array<bool, 2>, 3> in_box{};
      bool candidate = ap[idx] < 1.0;
      for (int a = 0; a < 3; ++a)
        for (int side = 0; side < 2; ++side) {
          int q[3] = {p.i, p.j, p.k};
          q[a] += side == 0 ? -1 : 1;
          if (q[a] < 0 || q[a] >= end[a]) {
            if (!grid_.periodic(a)) continue;
            q[a] = (q[a] + end[a]) % end[a];
          }
          in_box[a][side] = true;
          nbs[a][side] = L.index(q[0], q[1], q[2]);
          if (face_[c][nbs[a][side]] == kInactive || ap[nbs[a][side]] < 1.0) candidate = true;
        }
      if (!candidate || !phi) continue;
      const double phi_f = phi(grid_.face_center(c, p.i, p.j, p.k));
      WallStencil ws;
      ws.index = idx;
      bool near_wall = false;
      for (int a = 0; a < 3; ++a) {
        for (int side = 0; side < 2; ++side) {
          ws.theta[a][side] = 1.0;
          if (!in_box[a][side]) continue;
          const std::ptrdiff_t nb = nbs[a][side];
          const std::int8_t st = face_[c][nb];
          if (st != kInactive && ap[nb] >= 1.0) continue;
          int q[3] = {p.i, p.j, p.k};  // unwrapped: phi is evaluated at the true position
          q[a] += side == 0 ? -1 : 1;
          const double phi_nb = phi(grid_.face_center(c, q[0], q[1], q[2]));
          const bool open = st == kActive;
          if (st != kInactive && !(open && phi_nb >= 0.0)) continue;  // regular (or inflow)
          near_wall = true;
          ws.closed[a][side] = open;
          double theta = 1.0;
          if (phi_f < 0.0 && phi_nb > 0.0) {
            theta = phi_f / (phi_f - phi_nb);
          } else if (phi_f < 0.0 && !open &&
                     !(a == c && !grid_.periodic(a) && (q[a] == 0 || q[a] == L.n[a]))) {
            int q2[3] = {q[0], q[1], q[2]};
            q2[a] += side == 0 ? -1 : 1;
            const double phi_2 = phi(grid_.face_center(c, q2[0], q2[1], q2[2]));
            theta = phi_2 > 0.0 ? 1.0 - phi_nb / (phi_2 - phi_nb) : 2.0;
          }
          ws.theta[a][side] = std::clamp(theta, theta_min, 2.0);
        }
      }
      if (near_wall) wall_[c].push_back(ws);
    }
  }
}

double FluidMask::fluid_fraction() const {
  return static_cast<double>(n_fluid_) / static_cast<double>(grid_.layout().cell_count());
}

}  // namespace ibdem::grid
