// NeighborList: cell grid, spatial sort and half Verlet list (see neighbor_list.hpp).
#include "dem/neighbor/neighbor_list.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.hpp"
#include "dem/dem_system.hpp"

namespace ibdem::dem {

void NeighborList::setup_grid(const std::vector<Vec3>& x, const std::vector<double>& radius,
                              double skin, const PeriodicBox* box) {
  double r_max = 0.0;
  for (double r : radius) r_max = std::max(r_max, r);
  skin_ = skin;
  cutoff_ = 2.0 * r_max + skin;
  const std::size_t n_grains = x.size();
  for (int a = 0; a < 3; ++a) {
    periodic_[a] = box && box->periodic[a];
    if (periodic_[a]) {
      const double length = box->hi[a] - box->lo[a];
      const int n = static_cast<int>(std::floor(length / cutoff_));
      if (n < 3) {
        throw Error(
            "periodic box axis " + std::to_string(a) + ": length " + std::to_string(length) +
            " m is below 3 neighbour cutoffs (2 r_max + skin = " + std::to_string(cutoff_) + " m)");
      }
      n_[a] = n;
      lo_[a] = box->lo[a];
      inv_cs_[a] = n / length;
    } else {
      double lo = 0.0, hi = 0.0;
      if (n_grains > 0) {
        lo = hi = x[0][a];
        for (const Vec3& p : x) {
          // NaN positions are ignored here and binned into cell 0 (they fail loudly elsewhere).
          if (p[a] < lo) lo = p[a];
          if (p[a] > hi) hi = p[a];
        }
      }
      const double extent = hi - lo;
      const double n = std::floor(extent / cutoff_);
      n_[a] = n >= 1.0 ? static_cast<int>(std::min(n, 1.0e6)) : 1;
      lo_[a] = lo;
      inv_cs_[a] = n_[a] > 1 ? n_[a] / extent : 1.0 / cutoff_;
    }
  }
  // A grain far from the others (escaped) must not blow the grid up: coarsen open axes until the
  // cell count is at most ~4 per grain (the list stays exact, only the search gets longer).
  const double max_cells = std::max<double>(64.0, 4.0 * static_cast<double>(n_grains));
  while (static_cast<double>(n_[0]) * n_[1] * n_[2] > max_cells) {
    int a_big = -1;
    for (int a = 0; a < 3; ++a) {
      if (!periodic_[a] && n_[a] > 1 && (a_big < 0 || n_[a] > n_[a_big])) a_big = a;
    }
    if (a_big < 0) break;
    const double extent = n_[a_big] / inv_cs_[a_big];
    n_[a_big] = std::max(1, n_[a_big] / 2);
    inv_cs_[a_big] = n_[a_big] > 1 ? n_[a_big] / extent : 1.0 / std::max(extent, cutoff_);
  }
  // Number the cells with the axis of most cells slowest (ties: z, then y, then x), preferring
  // an open axis unless it has under half the cells of a periodic one: pairs across a periodic
  // slow axis are "far" and take a serial pass.
  int best_any = 2, best_open = -1;
  for (int a : {2, 1, 0}) {
    if (n_[a] > n_[best_any]) best_any = a;
    if (!periodic_[a] && (best_open < 0 || n_[a] > n_[best_open])) best_open = a;
  }
  slow_ = best_open >= 0 && 2 * n_[best_open] >= n_[best_any] ? best_open : best_any;
  fast_ = slow_ == 0 ? 1 : 0;
  mid_ = 3 - slow_ - fast_;
  for (int sz = -1; sz <= 1; ++sz) {
    for (int sy = -1; sy <= 1; ++sy) {
      for (int sx = -1; sx <= 1; ++sx) {
        const int code = (sz + 1) * 9 + (sy + 1) * 3 + (sx + 1);
        Vec3 s{};
        if (box) {
          s = Vec3{sx * (box->hi.x - box->lo.x), sy * (box->hi.y - box->lo.y),
                   sz * (box->hi.z - box->lo.z)};
        }
        shifts[code] = s;
      }
    }
  }
}

int NeighborList::cell_of(const Vec3& x, int c[3]) const {
  for (int a = 0; a < 3; ++a) {
    const double t = (x[a] - lo_[a]) * inv_cs_[a];
    c[a] = !(t >= 0.0) ? 0 : (t >= n_[a] ? n_[a] - 1 : static_cast<int>(t));
  }
  return (c[slow_] * n_[mid_] + c[mid_]) * n_[fast_] + c[fast_];
}

bool NeighborList::sort_order(const std::vector<Vec3>& x, std::vector<std::size_t>& order) {
  const std::size_t n = x.size();
  const std::size_t n_cells = static_cast<std::size_t>(n_[0]) * n_[1] * n_[2];
  grain_cell_.resize(n);
  cell_count_.assign(n_cells + 1, 0);
  int c[3];
  for (std::size_t i = 0; i < n; ++i) {
    grain_cell_[i] = cell_of(x[i], c);
    ++cell_count_[grain_cell_[i] + 1];
  }
  for (std::size_t k = 0; k < n_cells; ++k) cell_count_[k + 1] += cell_count_[k];
  order.resize(n);
  bool identity = true;
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t k = cell_count_[grain_cell_[i]]++;
    order[k] = i;
    identity = identity && k == i;
  }
  return !identity;
}

void NeighborList::build(const std::vector<Vec3>& x, const std::vector<double>& radius) {
  const std::size_t n = x.size();
  const std::size_t n_cells = static_cast<std::size_t>(n_[0]) * n_[1] * n_[2];
  grain_cell_.resize(n);
  cell_start_.assign(n_cells + 1, 0);
  int c[3];
  for (std::size_t i = 0; i < n; ++i) {
    grain_cell_[i] = cell_of(x[i], c);
    ++cell_start_[grain_cell_[i] + 1];
  }
  for (std::size_t k = 0; k < n_cells; ++k) cell_start_[k + 1] += cell_start_[k];
  cell_count_.assign(cell_start_.begin(), cell_start_.end() - 1);
  cell_grains_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    cell_grains_[cell_count_[grain_cell_[i]]++] = static_cast<std::uint32_t>(i);
  }

  // Slabs: grains are in cell order, so each slab is a contiguous range.
  const std::size_t cells_per_slab = static_cast<std::size_t>(n_[mid_]) * n_[fast_];
  slab_start.assign(n_[slow_] + 1, 0);
  for (int k = 0; k <= n_[slow_]; ++k) slab_start[k] = cell_start_[k * cells_per_slab];

  start.resize(n + 1);
  near_end.resize(n);
  has_far_ = false;
  slab_has_far.assign(n_[slow_], 0);
  nbr.clear();
  shift.clear();
  for (std::size_t i = 0; i < n; ++i) {
    start[i] = static_cast<std::uint32_t>(nbr.size());
    far_nbr_.clear();
    far_shift_.clear();
    const Vec3 xi = x[i];
    const double ri = radius[i] + skin_;
    cell_of(xi, c);
    const int slab_i = c[slow_];
    for (int dz = -1; dz <= 1; ++dz) {
      int cz = c[2] + dz, sz = 0;
      if (cz < 0 || cz >= n_[2]) {
        if (!periodic_[2]) continue;
        sz = cz < 0 ? 1 : -1;
        cz = cz < 0 ? n_[2] - 1 : 0;
      }
      for (int dy = -1; dy <= 1; ++dy) {
        int cy = c[1] + dy, sy = 0;
        if (cy < 0 || cy >= n_[1]) {
          if (!periodic_[1]) continue;
          sy = cy < 0 ? 1 : -1;
          cy = cy < 0 ? n_[1] - 1 : 0;
        }
        for (int dx = -1; dx <= 1; ++dx) {
          int cx = c[0] + dx, sx = 0;
          if (cx < 0 || cx >= n_[0]) {
            if (!periodic_[0]) continue;
            sx = cx < 0 ? 1 : -1;
            cx = cx < 0 ? n_[0] - 1 : 0;
          }
          const int code = (sz + 1) * 9 + (sy + 1) * 3 + (sx + 1);
          const Vec3 s = shifts[code];
          const int cj[3] = {cx, cy, cz};
          const std::size_t cell =
              (static_cast<std::size_t>(cj[slow_]) * n_[mid_] + cj[mid_]) * n_[fast_] + cj[fast_];
          const int gap = cj[slow_] - slab_i;
          for (std::uint32_t k = cell_start_[cell]; k < cell_start_[cell + 1]; ++k) {
            const std::uint32_t j = cell_grains_[k];
            if (j <= i) continue;
            const Vec3 d = xi - x[j] + s;
            const double cut = ri + radius[j];
            if (norm2(d) < cut * cut) {
              if (gap == 0 || gap == 1) {
                nbr.push_back(j);
                shift.push_back(static_cast<std::uint8_t>(code));
              } else {
                far_nbr_.push_back(j);
                far_shift_.push_back(static_cast<std::uint8_t>(code));
                slab_has_far[slab_i] = 1;
                slab_has_far[cj[slow_]] = 1;
              }
            }
          }
        }
      }
    }
    near_end[i] = static_cast<std::uint32_t>(nbr.size());
    has_far_ = has_far_ || !far_nbr_.empty();
    nbr.insert(nbr.end(), far_nbr_.begin(), far_nbr_.end());
    shift.insert(shift.end(), far_shift_.begin(), far_shift_.end());
  }
  start[n] = static_cast<std::uint32_t>(nbr.size());
}

}  // namespace ibdem::dem
