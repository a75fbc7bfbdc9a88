// Cut cells: volume fractions and face apertures from a level set (see cut_cell.hpp).
#include "grid/cut_cell.hpp"

#include <algorithm>
#include <cmath>

#include "grid/halo.hpp"

namespace ibdem::grid {

double linear_fraction(double a, std::array<double, 3> g, int dims) {
  double gmax = 0.0;
  for (int d = 0; d < dims; ++d) gmax = std::max(gmax, std::abs(g[d]));
  std::array<double, 3> gp{};
  int m = 0;
  for (int d = 0; d < dims; ++d) {
    if (std::abs(g[d]) <= 1e-4 * gmax) {
      a += 0.5 * g[d];  // the mean over x_d of a nearly constant direction
      continue;
    }
    if (g[d] < 0) {  // x_d -> 1 - x_d
      a += g[d];
      g[d] = -g[d];
    }
    gp[m++] = g[d];
  }
  if (m == 0) return a < 0.0 ? 1.0 : 0.0;
  // quick exits: the whole cube on one side
  double gsum = 0.0;
  for (int d = 0; d < m; ++d) gsum += gp[d];
  if (a >= 0.0) return 0.0;
  if (a + gsum <= 0.0) return 1.0;
  double s = 0.0;
  for (int v = 0; v < (1 << m); ++v) {
    double t = -a;
    int bits = 0;
    for (int d = 0; d < m; ++d)
      if (v & (1 << d)) {
        t -= gp[d];
        ++bits;
      }
    if (t <= 0.0) continue;
    const double p = m == 1 ? t : (m == 2 ? t * t : t * t * t);
    s += (bits & 1) ? -p : p;
  }
  double denom = 1.0;
  for (int d = 0; d < m; ++d) denom *= gp[d] * (d + 1);  // m! prod g
  return std::clamp(s / denom, 0.0, 1.0);
}

double cell_fraction(const std::array<double, 8>& q) {
  bool all_neg = true, all_pos = true;
  for (double v : q) {
    all_neg = all_neg && v < 0.0;
    all_pos = all_pos && v >= 0.0;
  }
  if (all_neg) return 1.0;
  if (all_pos) return 0.0;
  // least-squares linear fit on the cube's vertices: value at the centre = mean, gradient = the
  // mean of the four edge differences along each axis
  double mean = 0.0;
  for (double v : q) mean += v;
  mean *= 0.125;
  const double gx = 0.25 * (q[1] - q[0] + q[3] - q[2] + q[5] - q[4] + q[7] - q[6]);
  const double gy = 0.25 * (q[2] - q[0] + q[3] - q[1] + q[6] - q[4] + q[7] - q[5]);
  const double gz = 0.25 * (q[4] - q[0] + q[5] - q[1] + q[6] - q[2] + q[7] - q[3]);
  return linear_fraction(mean - 0.5 * (gx + gy + gz), {gx, gy, gz}, 3);
}

double face_fraction(const std::array<double, 4>& q) {
  bool all_neg = true, all_pos = true;
  for (double v : q) {
    all_neg = all_neg && v < 0.0;
    all_pos = all_pos && v >= 0.0;
  }
  if (all_neg) return 1.0;
  if (all_pos) return 0.0;
  const double mean = 0.25 * (q[0] + q[1] + q[2] + q[3]);
  const double gu = 0.5 * (q[1] - q[0] + q[3] - q[2]);
  const double gv = 0.5 * (q[2] - q[0] + q[3] - q[1]);
  return linear_fraction(mean - 0.5 * (gu + gv), {gu, gv, 0.0}, 2);
}

CutCells compute_cut_cells(const Grid& grid, const std::function<double(const Vec3&)>& phi) {
  const Layout& L = grid.layout();
  const int nx = L.n[0] + 1, ny = L.n[1] + 1, nz = L.n[2] + 1;
  // the level set at the nodes (i, j, k) = origin + h (i, j, k), 0 <= i <= n
  std::vector<double> node(static_cast<std::size_t>(nx) * ny * nz);
  auto nid = [&](int i, int j, int k) {
    return static_cast<std::size_t>(i) +
           static_cast<std::size_t>(nx) * (j + static_cast<std::size_t>(ny) * k);
  };
  const Vec3 o = grid.origin();
  const double h = grid.h();
#pragma omp parallel for schedule(static)
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        node[nid(i, j, k)] = phi ? phi({o.x + i * h, o.y + j * h, o.z + k * h}) : -1.0;
  CutCells cc;
  cc.volume.assign(L.size, 0.0);
#pragma omp parallel for schedule(static)
  for (int k = 0; k < L.n[2]; ++k)
    for (int j = 0; j < L.n[1]; ++j)
      for (int i = 0; i < L.n[0]; ++i) {
        std::array<double, 8> q;
        for (int v = 0; v < 8; ++v) q[v] = node[nid(i + (v & 1), j + ((v >> 1) & 1), k + (v >> 2))];
        cc.volume[L.index(i, j, k)] = cell_fraction(q);
      }
  fill_periodic_halo(grid, cc.volume.data());
  for (int c = 0; c < 3; ++c) {
    cc.aperture[c].assign(L.size, 0.0);
    const int u = c == 0 ? 1 : 0, w = c == 2 ? 1 : 2;  // the face's axes, increasing
    int end[3];
    for (int a = 0; a < 3; ++a) end[a] = std::min(L.n[a] + (a == c ? 1 : 0), L.n[a] + 1);
#pragma omp parallel for schedule(static)
    for (int k = 0; k < end[2]; ++k)
      for (int j = 0; j < end[1]; ++j)
        for (int i = 0; i < end[0]; ++i) {
          if ((c != 0 && i >= L.n[0]) || (c != 1 && j >= L.n[1]) || (c != 2 && k >= L.n[2]))
            continue;
          std::array<double, 4> q;
          for (int v = 0; v < 4; ++v) {
            int p[3] = {i, j, k};
            p[u] += v & 1;
            p[w] += (v >> 1) & 1;
            q[v] = node[nid(p[0], p[1], p[2])];
          }
          cc.aperture[c][L.index(i, j, k)] = face_fraction(q);
        }
    fill_periodic_halo(grid, cc.aperture[c].data());
  }
  return cc;
}

}  // namespace ibdem::grid
