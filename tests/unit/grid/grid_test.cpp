// Grid, halo and fluid mask: layout arithmetic, periodic ghost copies, cell and face states.
//
// Oracles: exact integer identities and brute force. (1) unindex(index(i,j,k)) = (i,j,k) over the
// whole padded box. (2) After fill_periodic_halo every ghost equals the interior entry at the
// index taken modulo n (brute force over all ghosts, corners included); non-periodic ghosts are
// untouched. (3) FluidMask of a straight pipe in a box with an inflow and an outflow face: a cell
// is fluid iff phi(centre) < 0 (brute force); a face is active iff both cells are fluid (or one
// is fluid and the other an outflow ghost), an inflow face iff it lies on the inflow box face
// next to a fluid cell; the run lists visit exactly the fluid cells / active faces, once each.
// (4) Wall distances theta: for an axis-aligned plane wall at a known position the linear
// interpolation of the signed distance is exact, so theta matches to 1e-12; (5) the same across
// a periodic seam (the neighbour's state is read from its periodic image).
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "grid/field.hpp"
#include "grid/fluid_mask.hpp"
#include "grid/halo.hpp"

namespace {

using namespace ibdem;
using namespace ibdem::grid;

TEST(Layout, IndexAndUnindexAreInverse) {
  const Layout L({5, 4, 3}, 2);
  std::set<std::ptrdiff_t> seen;
  for (int k = -2; k < 5; ++k)
    for (int j = -2; j < 6; ++j)
      for (int i = -2; i < 7; ++i) {
        const auto idx = L.index(i, j, k);
        const Index3 q = L.unindex(idx);
        EXPECT_EQ(q.i, i);
        EXPECT_EQ(q.j, j);
        EXPECT_EQ(q.k, k);
        seen.insert(idx);
      }
  EXPECT_EQ(seen.size(), L.size);
  EXPECT_EQ(*seen.begin(), 0);
}

TEST(Halo, PeriodicGhostsAreImagesModuloN) {
  auto faces = all_faces(BoxFaceKind::kPeriodic);
  faces[1] = {BoxFaceKind::kWall, BoxFaceKind::kWall};  // y not periodic
  const Grid g({0, 0, 0}, 1.0, {5, 4, 3}, faces);
  Field f(g.layout(), -7.0);
  auto value = [](int i, int j, int k) { return 100.0 * i + 10.0 * j + k; };
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 4; ++j)
      for (int i = 0; i < 5; ++i) f(i, j, k) = value(i, j, k);
  fill_periodic_halo(g, f);
  auto mod = [](int a, int n) { return ((a % n) + n) % n; };
  for (int k = -2; k < 5; ++k)
    for (int j = -2; j < 6; ++j)
      for (int i = -2; i < 7; ++i) {
        if (j < 0 || j >= 4) {
          EXPECT_EQ(f(i, j, k), -7.0);  // across the walls: untouched
        } else {
          EXPECT_EQ(f(i, j, k), value(mod(i, 5), j, mod(k, 3))) << i << " " << j << " " << k;
        }
      }
}

TEST(FluidMask, StatesAndRunsMatchBruteForce) {
  auto faces = all_faces(BoxFaceKind::kWall);
  faces[0] = {BoxFaceKind::kInflow, BoxFaceKind::kOutflow};
  const double h = 0.1, R = 0.43;
  const Grid g({0, -0.6, -0.6}, h, {6, 12, 12}, faces);
  const LevelSet phi = [R](const Vec3& x) { return std::hypot(x.y, x.z) - R; };
  const FluidMask m(g, phi);
  const Layout& L = g.layout();
  std::set<std::ptrdiff_t> run_cells;
  for (const RowRun& r : m.fluid_cells())
    for (int q = 0; q < r.count; ++q) EXPECT_TRUE(run_cells.insert(r.begin + q).second);
  std::size_t n_fluid = 0;
  for (int k = 0; k < 12; ++k)
    for (int j = 0; j < 12; ++j)
      for (int i = 0; i < 6; ++i) {
        const bool fluid = phi(g.cell_center(i, j, k)) < 0;
        const auto idx = L.index(i, j, k);
        EXPECT_EQ(m.cell(idx) == CellState::kFluid, fluid);
        EXPECT_EQ(run_cells.count(idx), fluid ? 1u : 0u);
        n_fluid += fluid;
      }
  EXPECT_EQ(m.fluid_cell_count(), n_fluid);
  EXPECT_GT(n_fluid, 0u);
  // x-faces: slots 0..6; slot 0 inflow where cell 0 is fluid, slot 6 active where cell 5 is fluid
  std::set<std::ptrdiff_t> run_faces;
  for (const RowRun& r : m.active_faces(0))
    for (int q = 0; q < r.count; ++q) EXPECT_TRUE(run_faces.insert(r.begin + q).second);
  for (int k = 0; k < 12; ++k)
    for (int j = 0; j < 12; ++j)
      for (int i = 0; i <= 6; ++i) {
        const auto idx = L.index(i, j, k);
        const bool lo = i > 0 && phi(g.cell_center(i - 1, j, k)) < 0;
        const bool hi = i < 6 && phi(g.cell_center(i, j, k)) < 0;
        FaceState expect = FaceState::kInactive;
        if (i == 0 && hi) expect = FaceState::kInflow;
        if (i > 0 && i < 6 && lo && hi) expect = FaceState::kActive;
        if (i == 6 && lo) expect = FaceState::kActive;
        EXPECT_EQ(m.face(0, idx), expect) << i << " " << j << " " << k;
        EXPECT_EQ(run_faces.count(idx), expect == FaceState::kActive ? 1u : 0u);
      }
  EXPECT_EQ(m.inflow_faces(0).size(), static_cast<std::size_t>(std::count_if(
                                          run_cells.begin(), run_cells.end(),
                                          [&](std::ptrdiff_t c) { return L.unindex(c).i == 0; })));
  EXPECT_TRUE(m.inflow_faces(1).empty());
}

TEST(FluidMask, WallDistanceExactForPlaneWall) {
  // Fluid below the plane z = zw: the z-faces next to it see the wall at (zw - z_f) / h.
  const double h = 0.1, zw = 0.537;
  auto faces = all_faces(BoxFaceKind::kPeriodic);
  faces[2] = {BoxFaceKind::kWall, BoxFaceKind::kWall};  // the box wall z = 0: theta = 1 there
  const Grid g({0, 0, 0}, h, {4, 4, 8}, faces);
  const FluidMask m(
      g, [zw](const Vec3& x) { return x.z - zw; }, 1e-6);
  int checked = 0;
  for (int c = 0; c < 3; ++c)
    for (const WallStencil& ws : m.wall_faces(c)) {
      const Index3 q = g.layout().unindex(ws.index);
      const Vec3 xf = g.face_center(c, q.i, q.j, q.k);
      const double zn = xf.z + h;  // the neighbour above
      if (zn - zw > 0 && xf.z < zw) {
        EXPECT_NEAR(ws.theta[2][1], (zw - xf.z) / h, 1e-12);
        ++checked;
      }
      EXPECT_EQ(ws.theta[0][0], 1.0);
      EXPECT_EQ(ws.theta[2][0], 1.0);
    }
  EXPECT_GT(checked, 0);
}

TEST(FluidMask, WallDistanceAcrossThePeriodicSeam) {
  // A slab of fluid, periodic in x (L = 1), x in (-0.03, 0.6): the wall at x = -0.03 lies across
  // the seam. The y-faces of cell i = 0 (x = 0.05) see it at theta = 0.08 / 0.1 through the
  // periodic image of cell -1 (= 9, solid).
  const Grid g({0, 0, 0}, 0.1, {10, 4, 4}, all_faces(BoxFaceKind::kPeriodic));
  auto phi = [](const Vec3& x) {
    double d = std::fmod(std::abs(x.x - 0.285), 1.0);
    d = std::min(d, 1.0 - d);
    return d - 0.315;
  };
  const FluidMask m(g, phi, 1e-6);
  int checked = 0;
  for (const WallStencil& ws : m.wall_faces(1)) {
    const Index3 q = g.layout().unindex(ws.index);
    if (q.i == 0) {
      EXPECT_NEAR(ws.theta[0][0], 0.8, 1e-12);
      EXPECT_EQ(ws.theta[0][1], 1.0);
      ++checked;
    }
    if (q.i == 5) {
      EXPECT_NEAR(ws.theta[0][1], 0.5, 1e-12);  // the wall at x = 0.6 from the face at 0.55
      ++checked;
    }
  }
  EXPECT_EQ(checked, 2 * 4 * 4);
}

}  // namespace
