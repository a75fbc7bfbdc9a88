// What clipping a cell's total solid fraction to 1 does to each sphere's volume, for grains in
// contact and for a grain touching a wall (docs/theory/ib.md, "Overlaps and walls").
// Oracles:
//  - two spheres overlapping by delta: the exact volume shared is the lens
//    pi (4r + l)(2r - l)^2 / 12 (l = 2r - delta, the centre distance); the smeared weights
//    lose a different amount to the clip, which is measured and printed, and must stay below the
//    DESIGN §6 budget: a 1% error in net weight at rho_s/rho_f = 1.14 is a 0.14% volume error;
//  - a sphere touching a plane wall: the weight its normalised fractions put in cells whose
//    centres lie in the wall (lost if those cells are taken as solid) is measured and printed;
//    with the mask overload of solid_fraction the kept cells carry the exact volume (1e-12).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <tuple>

#include "coupling/ib/direct_forcing.hpp"
#include "coupling/ib/solid_fraction.hpp"

using namespace ibdem;
using namespace ibdem::coupling;

namespace {

const UniformGrid kGrid{{0.0, 0.0, 0.0}, 1e-3, {40, 40, 40}};
constexpr double kR = 3e-3;
constexpr double kVolumeBudget = 0.01 * (1.14 - 1.0) / 1.14;  // 1% of net weight

// Volume each of two spheres keeps after clipping the summed fractions at 1, relative to V.
std::pair<double, double> clipped_volumes(const Sphere& a, const Sphere& b) {
  SolidFractionList la, lb;
  solid_fraction(a, kGrid, la);
  solid_fraction(b, kGrid, lb);
  std::map<std::tuple<int, int, int>, double> total;
  for (const CellWeight& c : la.cells) total[{c.i, c.j, c.k}] += c.alpha;
  for (const CellWeight& c : lb.cells) total[{c.i, c.j, c.k}] += c.alpha;
  double va = 0.0, vb = 0.0;
  for (const CellWeight& c : la.cells) va += clipped_fraction(c.alpha, total[{c.i, c.j, c.k}]);
  for (const CellWeight& c : lb.cells) vb += clipped_fraction(c.alpha, total[{c.i, c.j, c.k}]);
  const double h3 = std::pow(kGrid.h, 3), v = sphere_volume(kR);
  return {va * h3 / v, vb * h3 / v};
}

}  // namespace

TEST(Overlap, ClippingCostsGrainsInContactLittleVolume) {
  const Vec3 c0 = kGrid.origin + kGrid.h * Vec3{20.13, 20.31, 19.77};
  const Vec3 axis = normalized(Vec3{1.0, 0.4, -0.3});
  for (double delta_over_d : {0.0, 0.01, 0.05}) {
    const double delta = delta_over_d * 2.0 * kR, l = 2.0 * kR - delta;
    const auto [va, vb] = clipped_volumes({c0, kR}, {c0 + l * axis, kR});
    const double half_lens = kPi * (4.0 * kR + l) * std::pow(2.0 * kR - l, 2) / 24.0;
    std::printf("delta = %.2f d: volume lost per sphere %.3e, %.3e V (exact half lens %.3e V)\n",
                delta_over_d, 1.0 - va, 1.0 - vb, half_lens / sphere_volume(kR));
    if (delta_over_d <= 0.01) {
      EXPECT_LT(1.0 - va, kVolumeBudget);
      EXPECT_LT(1.0 - vb, kVolumeBudget);
    }
    EXPECT_GE(1.0 - va, -1e-12);  // clipping never adds volume
  }
}

TEST(Overlap, WallCellsTakeAFractionOfATouchingSphere) {
  // Walls at several offsets from the lattice planes; a cell is in the wall when its centre is.
  double worst = 0.0;
  for (double offset : {0.0, 0.25, 0.45, 0.5, 0.55, 0.75, 0.95}) {
    const double z_wall = (10.0 + offset) * kGrid.h;
    const Sphere s{{20.37 * kGrid.h, 19.81 * kGrid.h, z_wall + kR}, kR};
    auto fluid = [&](int i, int j, int k) { return kGrid.center(i, j, k).z >= z_wall; };
    SolidFractionList list;
    solid_fraction(s, kGrid, list);
    double in_wall = 0.0;
    for (const CellWeight& c : list.cells) {
      if (!fluid(c.i, c.j, c.k)) in_wall += c.alpha;
    }
    in_wall *= std::pow(kGrid.h, 3) / sphere_volume(kR);
    worst = std::max(worst, in_wall);
    std::printf(
        "sphere touching a wall %.2f h above a lattice plane: %.3e of its weight in wall "
        "cells\n",
        offset, in_wall);
    solid_fraction(s, kGrid, list, {}, fluid);
    double kept = 0.0;
    for (const CellWeight& c : list.cells) {
      ASSERT_TRUE(fluid(c.i, c.j, c.k));
      ASSERT_LE(c.alpha, 1.0);
      kept += c.alpha;
    }
    EXPECT_NEAR(kept * std::pow(kGrid.h, 3) / sphere_volume(kR), 1.0, 1e-12);
  }
  EXPECT_GT(worst, 0.0);  // the smeared surface reaches into the wall: hence the mask
}
