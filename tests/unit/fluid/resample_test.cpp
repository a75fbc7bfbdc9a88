// Resampling a MAC field onto another grid (fluid/resample.hpp).
//
// Oracles: (1) trilinear interpolation reproduces a field linear in space exactly (to round-off),
// so a linear field stored on a grid of h = 1 mm and sampled at the faces of a grid of
// h = 0.4 mm with another origin must give the linear field's values there, component by
// component; a wrong staggering offset (half a cell) shows as an error of h/2 times the
// gradient. (2) On the same grid the samples are an exact copy of the stored faces.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "fluid/resample.hpp"
#include "grid/grid.hpp"

namespace {

using namespace ibdem;

double linear(int c, const Vec3& x) {
  const double a[3][4] = {{0.1, 2.0, -3.0, 5.0}, {-0.2, 1.5, 4.0, -1.0}, {0.3, -2.5, 0.5, 7.0}};
  return a[c][0] + a[c][1] * x.x + a[c][2] * x.y + a[c][3] * x.z;
}

std::vector<double> stored(const grid::Grid& g, int c) {
  const grid::Layout& L = g.layout();
  std::vector<double> u(L.size, 0.0);
  for (int k = -L.ghost; k < L.n[2] + L.ghost; ++k)
    for (int j = -L.ghost; j < L.n[1] + L.ghost; ++j)
      for (int i = -L.ghost; i < L.n[0] + L.ghost; ++i)
        u[static_cast<std::size_t>(L.index(i, j, k))] = linear(c, g.face_center(c, i, j, k));
  return u;
}

TEST(Resample, LinearFieldIsExactOnAnotherGrid) {
  const grid::Grid from({-0.01, -0.008, 0.002}, 1e-3, {20, 16, 24},
                        grid::all_faces(grid::BoxFaceKind::kWall));
  const grid::Grid to({-0.0093, -0.0061, 0.0047}, 4e-4, {30, 25, 40},
                      grid::all_faces(grid::BoxFaceKind::kWall));
  for (int c = 0; c < 3; ++c) {
    const std::vector<double> u = stored(from, c);
    double worst = 0.0;
    for (int k = 0; k < to.n(2); ++k)
      for (int j = 0; j < to.n(1); ++j)
        for (int i = 0; i < to.n(0); ++i) {
          const Vec3 x = to.face_center(c, i, j, k);
          worst =
              std::max(worst, std::abs(fluid::sample_face_component(from, c, u, x) - linear(c, x)));
        }
    EXPECT_LT(worst, 1e-12) << "component " << c;
  }
}

TEST(Resample, SameGridIsAnExactCopy) {
  const grid::Grid g({0.0123, -0.0127, 0.0}, 1e-3, {12, 10, 14},
                     grid::all_faces(grid::BoxFaceKind::kWall));
  for (int c = 0; c < 3; ++c) {
    std::vector<double> u(g.layout().size);
    for (std::size_t n = 0; n < u.size(); ++n) u[n] = std::sin(0.37 * static_cast<double>(n));
    for (int k = 0; k <= g.n(2); ++k)
      for (int j = 0; j <= g.n(1); ++j)
        for (int i = 0; i <= g.n(0); ++i)
          ASSERT_EQ(fluid::sample_face_component(g, c, u, g.face_center(c, i, j, k)),
                    u[static_cast<std::size_t>(g.layout().index(i, j, k))])
              << "component " << c << " face " << i << " " << j << " " << k;
  }
}

TEST(Resample, WrongSizeIsAnError) {
  const grid::Grid g({0, 0, 0}, 1e-3, {4, 4, 4}, grid::all_faces(grid::BoxFaceKind::kWall));
  const std::vector<double> u(7, 0.0);
  EXPECT_THROW(fluid::sample_face_component(g, 0, u, {0.001, 0.001, 0.001}), std::exception);
}

}  // namespace
