// Cut cells (grid/cut_cell.hpp): volume fractions and face apertures from a level set, and the
// FluidMask of the cut-cell form.
//
// Oracles. (1) linear_fraction against hand values (a slab, the corner triangle 1/8, the corner
// simplex 1/48) and the identity F(a, g) + F(-a, -g) = 1. (2) A plane at an oblique angle: every
// face aperture against the exact area, integrated in closed form (the open length along one
// axis is a clamp of a linear function of the other, integrated exactly), every cell volume
// against the same closed form in two axes and composite Simpson in the third (1e-7), and the
// discrete divergence theorem of each cut cell: the wall's area vector, sum_d (alpha_lo - alpha_hi)
// e_d h^2, is parallel to the plane's normal with the length of the cut (the plane is exact, so
// both hold to round-off). (3) A cylinder oblique to nothing (axis along x, off-centre): the total
// fluid volume, the open area of a cross-section and the wetted area sum over cells of
// |sum_d (alpha_lo - alpha_hi) e_d| h^2 converge to pi R^2 L, pi R^2, 2 pi R L at observed order
// >= 1.8 over h = R/6 .. R/48. (4) The cut-cell FluidMask: fluid cells are those with a volume
// fraction >= min_fraction, open faces have both cells fluid and aperture > 0, and the apertures
// it keeps are those of compute_cut_cells.
// Would catch: a wrong reflection or inclusion-exclusion sign, corner values read in the wrong
// order, apertures of the wrong faces, and a first-order (e.g. centre-sampled) geometry.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/constants.hpp"
#include "grid/cut_cell.hpp"
#include "grid/fluid_mask.hpp"

namespace {

using namespace ibdem;
using namespace ibdem::grid;

TEST(CutCell, LinearFractionHandValues) {
  EXPECT_NEAR(linear_fraction(-0.3, {1.0, 0.0, 0.0}, 1), 0.3, 1e-15);
  EXPECT_NEAR(linear_fraction(0.3, {1.0, 0.0, 0.0}, 1), 0.0, 1e-15);  // 0.3 + x < 0: never
  EXPECT_NEAR(linear_fraction(0.3, {-1.0, 0.0, 0.0}, 1), 0.7, 1e-15);
  EXPECT_NEAR(linear_fraction(-0.5, {1.0, 1.0, 0.0}, 2), 0.125, 1e-15);
  EXPECT_NEAR(linear_fraction(-0.5, {1.0, 1.0, 1.0}, 3), 1.0 / 48.0, 1e-15);
  EXPECT_NEAR(linear_fraction(-1.5, {1.0, 1.0, 1.0}, 3), 0.5, 1e-15);
  EXPECT_NEAR(linear_fraction(-0.5, {1.0, 0.0, 0.0}, 3), 0.5, 1e-15);  // degenerate axes
  EXPECT_EQ(linear_fraction(-1.0, {0.0, 0.0, 0.0}, 3), 1.0);
  for (double a : {-1.3, -0.6, -0.1, 0.2})
    for (const std::array<double, 3>& g :
         {std::array<double, 3>{0.3, -0.7, 1.1}, std::array<double, 3>{1e-7, 0.5, -0.2},
          std::array<double, 3>{-0.9, -0.4, 0.8}}) {
      const std::array<double, 3> mg{-g[0], -g[1], -g[2]};
      EXPECT_NEAR(linear_fraction(a, g, 3) + linear_fraction(-a, mg, 3), 1.0, 1e-12);
      EXPECT_NEAR(linear_fraction(a, g, 2) + linear_fraction(-a, mg, 2), 1.0, 1e-12);
    }
}

// Integral over [0,1] of clamp(s0 + b t, 0, 1) dt, exact.
double clamp_integral(double s0, double b) {
  auto G = [](double s) { return s <= 0 ? 0.0 : (s <= 1 ? 0.5 * s * s : s - 0.5); };
  if (std::abs(b) < 1e-14) return std::clamp(s0, 0.0, 1.0);
  return (G(s0 + b) - G(s0)) / b;
}

TEST(CutCell, ObliquePlaneGivesExactAperturesAndVolumes) {
  // phi = n . (x - p): fluid below the plane; n with all three components non-zero
  const Vec3 n = normalized(Vec3{0.31, -0.58, 0.75});
  const Vec3 p{0.41, 0.23, 0.37};
  const double h = 0.125;
  const Grid grid({0.0, 0.0, 0.0}, h, {8, 8, 8}, all_faces(BoxFaceKind::kWall));
  auto phi = [&](const Vec3& x) { return dot(n, x - p); };
  const CutCells cc = compute_cut_cells(grid, phi);
  const Layout& L = grid.layout();
  int cut_cells = 0, cut_faces = 0;
  for (int c = 0; c < 3; ++c) {
    const int u = c == 0 ? 1 : 0, w = c == 2 ? 1 : 2;
    for (int k = 0; k < 8 + (c == 2); ++k)
      for (int j = 0; j < 8 + (c == 1); ++j)
        for (int i = 0; i < 8 + (c == 0); ++i) {
          // face in local coordinates (s, t) in [0,1]^2 along axes u, w: phi = f0 + n_u h s +
          // n_w h t; open length along t at s: clamp((-f0 - n_u h s) / (n_w h), 0, 1)
          Vec3 x0 = grid.face_center(c, i, j, k);
          x0[u] -= 0.5 * h;
          x0[w] -= 0.5 * h;
          const double f0 = phi(x0), gu = n[u] * h, gw = n[w] * h;
          // open(s) = clamp(-(f0 + gu s)/gw, 0, 1) for gw > 0 (gw < 0: 1 - the same); integrate
          // along s exactly: open(s) = clamp(s0 + b s)
          double exact;
          if (gw > 0)
            exact = clamp_integral(-f0 / gw, -gu / gw);
          else
            exact = 1.0 - clamp_integral(-f0 / gw, -gu / gw);
          const double a = cc.aperture[c][L.index(i, j, k)];
          EXPECT_NEAR(a, exact, 1e-12) << c << " " << i << " " << j << " " << k;
          if (a > 0 && a < 1) ++cut_faces;
        }
  }
  for (int k = 0; k < 8; ++k)
    for (int j = 0; j < 8; ++j)
      for (int i = 0; i < 8; ++i) {
        const std::ptrdiff_t idx = L.index(i, j, k);
        const double v = cc.volume[idx];
        // volume: Simpson over x of the exact area fraction in (y, z)
        const Vec3 x0 = grid.cell_center(i, j, k) - Vec3{0.5 * h, 0.5 * h, 0.5 * h};
        const int m = 4000;
        double sum = 0.0;
        for (int q = 0; q <= m; ++q) {
          const double s = static_cast<double>(q) / m;
          const double f0 = phi(x0) + n.x * h * s, gy = n.y * h, gz = n.z * h;
          const double area = gz > 0 ? clamp_integral(-f0 / gz, -gy / gz)
                                     : 1.0 - clamp_integral(-f0 / gz, -gy / gz);
          sum += area * (q == 0 || q == m ? 1.0 : (q % 2 ? 4.0 : 2.0));
        }
        EXPECT_NEAR(v, sum / (3.0 * m), 1e-7) << i << " " << j << " " << k;
        if (v > 0 && v < 1) {
          ++cut_cells;
          // discrete divergence theorem: (alpha_lo - alpha_hi) parallel to n, length = cut area
          Vec3 b{};
          for (int c = 0; c < 3; ++c)
            b[c] = cc.aperture[c][idx] - cc.aperture[c][idx + L.stride[c]];
          const double len = norm(b);
          EXPECT_NEAR(dot(b, n), len, 1e-12);
        }
      }
  EXPECT_GT(cut_cells, 50);
  EXPECT_GT(cut_faces, 100);
}

struct Sums {
  double volume, section, wetted;
};
Sums cylinder_sums(double R, double h) {
  const Vec3 c0{0.0, 0.0123, -0.0071};
  const int n = 2 * static_cast<int>(std::ceil((R + 0.02) / h)) + 4;
  const double lo = -0.5 * n * h;
  const Grid grid({0.0, lo, lo}, h, {2, n, n}, all_faces(BoxFaceKind::kWall));
  auto phi = [&](const Vec3& x) { return std::hypot(x.y - c0.y, x.z - c0.z) - R; };
  const CutCells cc = compute_cut_cells(grid, phi);
  const Layout& L = grid.layout();
  Sums s{0, 0, 0};
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j) {
      s.section += cc.aperture[0][L.index(1, j, k)] * h * h;
      for (int i = 0; i < 2; ++i) {
        const std::ptrdiff_t idx = L.index(i, j, k);
        s.volume += cc.volume[idx] * h * h * h;
        Vec3 b{};
        for (int c = 0; c < 3; ++c) b[c] = cc.aperture[c][idx] - cc.aperture[c][idx + L.stride[c]];
        s.wetted += norm(b) * h * h;
      }
    }
  return s;
}

TEST(CutCell, CylinderVolumeAndWettedAreaConvergeAtSecondOrder) {
  const double R = 0.0127;
  std::vector<double> hs, ev, es, ew;
  for (double r : {6.0, 12.0, 24.0, 48.0}) {
    const double h = R / r;
    const Sums s = cylinder_sums(R, h);
    const double L = 2 * h;
    hs.push_back(h);
    ev.push_back(std::abs(s.volume / (kPi * R * R * L) - 1.0));
    es.push_back(std::abs(s.section / (kPi * R * R) - 1.0));
    ew.push_back(std::abs(s.wetted / (2.0 * kPi * R * L) - 1.0));
    std::printf("R/h = %4.0f: volume %.3e  section %.3e  wetted %.3e\n", r, ev.back(), es.back(),
                ew.back());
  }
  // observed order over the whole range (one fit: the single steps oscillate with the alignment)
  auto order = [&](const std::vector<double>& e) {
    return std::log(e.front() / e.back()) / std::log(hs.front() / hs.back());
  };
  std::printf("orders: volume %.2f  section %.2f  wetted %.2f\n", order(ev), order(es), order(ew));
  EXPECT_GE(order(ev), 1.8);
  EXPECT_GE(order(es), 1.8);
  EXPECT_GE(order(ew), 1.8);
  EXPECT_LT(ev.back(), 1e-3);
}

TEST(CutCell, FluidMaskKeepsTheFractionsAndTheSmallCellRule) {
  const Vec3 n = normalized(Vec3{0.2, 0.9, -0.4});
  const double h = 0.1;
  const Grid grid({0.0, 0.0, 0.0}, h, {8, 8, 8}, all_faces(BoxFaceKind::kWall));
  auto phi = [&](const Vec3& x) { return dot(n, x - Vec3{0.4, 0.43, 0.4}); };
  CutCellOptions opt;
  opt.enabled = true;
  opt.min_fraction = 0.2;
  const FluidMask mask(grid, phi, 0.05, opt);
  const CutCells cc = compute_cut_cells(grid, phi);
  const Layout& L = grid.layout();
  ASSERT_TRUE(mask.cut_cell());
  int small = 0;
  for (int k = 0; k < 8; ++k)
    for (int j = 0; j < 8; ++j)
      for (int i = 0; i < 8; ++i) {
        const std::ptrdiff_t idx = L.index(i, j, k);
        const double v = cc.volume[idx];
        const bool fluid = v >= 0.2;
        if (v > 0 && v < 0.2) ++small;
        EXPECT_EQ(mask.cell(idx) == CellState::kFluid, fluid);
        EXPECT_EQ(mask.volume_data()[idx], fluid ? v : 0.0);
      }
  EXPECT_GT(small, 0);
  for (int c = 0; c < 3; ++c)
    for (int k = 0; k < 8 + (c == 2); ++k)
      for (int j = 0; j < 8 + (c == 1); ++j)
        for (int i = 0; i < 8 + (c == 0); ++i) {
          const std::ptrdiff_t idx = L.index(i, j, k);
          const bool in = (c == 0 ? i > 0 && i < 8 : (c == 1 ? j > 0 && j < 8 : k > 0 && k < 8));
          const bool open = in && mask.cell(idx) == CellState::kFluid &&
                            mask.cell(idx - L.stride[c]) == CellState::kFluid &&
                            cc.aperture[c][idx] > 0;
          EXPECT_EQ(mask.face(c, idx) == FaceState::kActive, open);
          EXPECT_EQ(mask.aperture_data(c)[idx], open ? cc.aperture[c][idx] : 0.0);
        }
}

}  // namespace
