// Solid volume fraction of lattice cells covered by a sphere (src/coupling/ib/solid_fraction.hpp).
// Oracles:
//  - plane-cube fraction: exact geometry — an axis-aligned plane cuts the unit cube linearly
//    (alpha = s + 1/2); for any normal, a 2-D midpoint quadrature of the exact cut length along
//    x over a 400 x 400 (y, z) raster (the integrand is continuous and piecewise linear, so the
//    quadrature error is O(1/400^2) ~ 1e-5; tolerance 1e-4 also covers the eps = 0.01 widening,
//    O(eps^2));
//  - cells: the list holds exactly the cells of positive plane-cube fraction (brute force);
//  - volume: (4/3) pi r^3 exactly after normalisation (tolerance 1e-12 relative: round-off of a
//    sum of ~10^3 terms); before normalisation the leading error without the curvature shift is
//    the analytic h^2/(4 r^2) (docs/theory/ib.md: sum of a ramp of variance h^2/12 over a sphere
//    surface; checked to 15%, the higher-order and aliasing part measured at r/h = 3 is < 10%),
//    and the curvature shift must remove most of it (bound: a quarter of the leading term, the
//    measured maxima being 5-23% of it);
//  - continuity: moving a sphere by 1e-6 h changes each fraction by at most |grad alpha| 1e-6 h,
//    with |grad alpha| <= sqrt(3)/h (the largest density of a plane-cube ramp), so <= 2e-6;
//  - smoothness (C^1): on a sweep of step s, max |second difference| of a C^1 function with a
//    bounded second derivative falls 4x when s halves (2x with a kink, 1x with a jump); the
//    test asks for > 3x. Near axis-aligned normals the exact plane-cube fraction has a kink that
//    the eps = 0.01 widening rounds over 0.01 h, so the sweep steps (h/400, h/800) resolve that;
//  - centroid: the weights' centroid is the sphere centre up to lattice aliasing (< 0.03 h at
//    r/h = 1.5, < 0.01 h at 3 and 6; measured 0.023, 0.0047, 0.0017 h);
//  - moment of inertia of the weights: (2/5) V r^2 (1 + 5 h^2/(12 r^2)) to leading order (the
//    ramp of variance h^2/12 smears the volume radially; docs/theory/ib.md), checked to 15% of
//    the correction at r/h = 3 and 6.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <tuple>

#include "core/error.hpp"
#include "coupling/ib/solid_fraction.hpp"

using namespace ibdem;
using namespace ibdem::coupling;

namespace {

const UniformGrid kGrid{{-0.02, 0.01, 0.03}, 1e-3, {64, 64, 64}};

// A random centre in the cell whose low corner is 30 cells above the origin.
Vec3 random_centre(std::mt19937_64& rng, const UniformGrid& g) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  return g.origin + g.h * Vec3{30.0 + u(rng), 30.0 + u(rng), 30.0 + u(rng)};
}

// Exact cut of the unit cube [-1/2,1/2]^3 by n.u <= s, by quadrature over (y, z) of the exact
// x-length of the cut (n.x > 0 assumed).
double plane_cube_quadrature(double s, const Vec3& n) {
  const int m = 400;
  double sum = 0.0;
  for (int b = 0; b < m; ++b) {
    for (int a = 0; a < m; ++a) {
      const double y = -0.5 + (a + 0.5) / m, z = -0.5 + (b + 0.5) / m;
      const double x_max = (s - n.y * y - n.z * z) / n.x;
      sum += std::clamp(x_max + 0.5, 0.0, 1.0);
    }
  }
  return sum / (m * m);
}

}  // namespace

TEST(PlaneCubeFraction, AxisAlignedPlaneCutsLinearly) {
  for (double s = -0.45; s <= 0.45; s += 0.05) {
    EXPECT_NEAR(plane_cube_fraction(s, 1.0, 0.0, 0.0), s + 0.5, 1e-4) << s;
    EXPECT_NEAR(plane_cube_fraction(s, 0.0, -1.0, 0.0), s + 0.5, 1e-4) << s;
  }
  EXPECT_EQ(plane_cube_fraction(-0.6, 0.0, 0.0, 1.0), 0.0);
  EXPECT_EQ(plane_cube_fraction(0.6, 0.0, 0.0, 1.0), 1.0);
}

TEST(PlaneCubeFraction, MatchesQuadratureForOblique) {
  const Vec3 normals[] = {normalized(Vec3{1, 1, 1}), normalized(Vec3{1, 0.3, -0.2}),
                          normalized(Vec3{0.4, -0.9, 0.1})};
  for (const Vec3& n : normals) {
    for (double s : {-0.8, -0.6, -0.3, -0.05, 0.0, 0.2, 0.5, 0.7}) {
      EXPECT_NEAR(plane_cube_fraction(s, n.x, n.y, n.z), plane_cube_quadrature(s, n), 1e-4)
          << "n = " << n.x << " " << n.y << " " << n.z << ", s = " << s;
    }
  }
}

TEST(SolidFraction, VolumeExactAfterNormalisationAndFractionsInUnitInterval) {
  std::mt19937_64 rng(20261212);
  SolidFractionList list;
  for (double r_over_h : {1.5, 3.0, 6.0}) {
    // the oracle's own (4/3) pi r^3, not sphere_volume(), which the normalisation uses
    const double r = r_over_h * kGrid.h, v = 4.0 / 3.0 * kPi * r * r * r;
    double raw_min = 1e9, raw_max = -1e9, lambda_max = 0.0;
    for (int t = 0; t < 1000; ++t) {
      const Sphere s{random_centre(rng, kGrid), r};
      solid_fraction(s, kGrid, list);
      double sum = 0.0;
      for (const CellWeight& c : list.cells) {
        ASSERT_GT(c.alpha, 0.0);
        ASSERT_LE(c.alpha, 1.0);
        sum += c.alpha;
      }
      ASSERT_NEAR(sum * std::pow(kGrid.h, 3) / v, 1.0, 1e-12);
      raw_min = std::min(raw_min, list.raw_volume / v - 1.0);
      raw_max = std::max(raw_max, list.raw_volume / v - 1.0);
      lambda_max = std::max(lambda_max, std::abs(list.lambda));
    }
    const double leading = 1.0 / (4.0 * r_over_h * r_over_h);
    std::printf(
        "r/h = %.1f: raw volume error (curvature shift on) in [%+.3e, %+.3e], "
        "max |lambda| = %.2e, h^2/(4 r^2) = %.3e\n",
        r_over_h, raw_min, raw_max, lambda_max, leading);
    EXPECT_LT(std::max(-raw_min, raw_max), 0.25 * leading);
  }
}

// Oracle: brute force over every cell of a box around the sphere. The list must hold exactly the
// cells whose plane-cube fraction, evaluated directly (no early exits at the ramp's ends), is
// positive, each with that raw fraction (1e-14: the same formula, another order of operations;
// cells below 1e-12 are left out on both sides, where round-off decides). Catches a ramp cut
// short (cells of small fraction lost: a jump in the forcing as the sphere moves) or a wrong
// lattice offset.
TEST(SolidFraction, ListHoldsEveryCellWithAPositiveRawFraction) {
  std::mt19937_64 rng(99);
  SolidFractionList list;
  for (double r_over_h : {1.5, 3.0}) {
    for (int t = 0; t < 21; ++t) {
      Sphere s{random_centre(rng, kGrid), r_over_h * kGrid.h};
      if (t == 20) {
        // A cell on a diagonal of the sphere at the far end of the ramp, where the plane-cube
        // fraction is a few 1e-9 (t = 0.0012 in plane_cube_fraction): random centres rarely
        // put a cell there, and only there does a ramp cut short lose a cell.
        const double rr = r_over_h, dist = (rr - 1.0 / (12.0 * rr) + 0.865) * kGrid.h;
        const Vec3 cell = kGrid.origin + kGrid.h * Vec3{30.5, 30.5, 30.5};
        s.x = cell - dist / std::sqrt(3.0) * Vec3{1.0, 1.0, 1.0};
      }
      solid_fraction(s, kGrid, list, {true, false});  // raw fractions, curvature shift on
      std::map<std::tuple<int, int, int>, double> listed;
      for (const CellWeight& c : list.cells) {
        if (c.alpha > 1e-12) listed[{c.i, c.j, c.k}] = c.alpha;
      }
      const double rr = s.r / kGrid.h, r_eff = rr - 1.0 / (12.0 * rr);
      const Vec3 q = (s.x - kGrid.origin) / kGrid.h - Vec3{0.5, 0.5, 0.5};  // cell centres at ints
      std::size_t found = 0;
      const int lo[3] = {static_cast<int>(q.x - rr) - 3, static_cast<int>(q.y - rr) - 3,
                         static_cast<int>(q.z - rr) - 3};
      const int span = static_cast<int>(2.0 * rr) + 7;
      for (int k = lo[2]; k < lo[2] + span; ++k) {
        for (int j = lo[1]; j < lo[1] + span; ++j) {
          for (int i = lo[0]; i < lo[0] + span; ++i) {
            const Vec3 d{i - q.x, j - q.y, k - q.z};
            const double dist = norm(d);
            const double a =
                dist < 1e-9 ? 1.0
                            : plane_cube_fraction(r_eff - dist, d.x / dist, d.y / dist, d.z / dist);
            if (!(a > 1e-12)) continue;
            ++found;
            const auto it = listed.find({i, j, k});
            ASSERT_TRUE(it != listed.end()) << "cell " << i << " " << j << " " << k << ", alpha "
                                            << a << " missing (r/h = " << r_over_h << ")";
            EXPECT_NEAR(it->second, a, 1e-14);
          }
        }
      }
      EXPECT_EQ(found, listed.size()) << "r/h = " << r_over_h;
    }
  }
}

TEST(SolidFraction, UncorrectedVolumeErrorIsTheAnalyticLeadingTerm) {
  std::mt19937_64 rng(7);
  SolidFractionList list;
  for (double r_over_h : {3.0, 6.0}) {
    const double r = r_over_h * kGrid.h, v = sphere_volume(r);
    double mean = 0.0;
    const int trials = 50;
    for (int t = 0; t < trials; ++t) {
      solid_fraction({random_centre(rng, kGrid), r}, kGrid, list, {false, false});
      mean += (list.raw_volume / v - 1.0) / trials;
    }
    const double leading = 1.0 / (4.0 * r_over_h * r_over_h);
    std::printf("r/h = %.1f: raw volume error without curvature shift %+.3e (h^2/(4r^2) = %.3e)\n",
                r_over_h, mean, leading);
    EXPECT_NEAR(mean / leading, 1.0, 0.15);
  }
}

TEST(SolidFraction, ListAndCallbackAgree) {
  const Sphere s{kGrid.origin + kGrid.h * Vec3{20.3, 21.7, 19.9}, 3.0 * kGrid.h};
  SolidFractionList list;
  solid_fraction(s, kGrid, list);
  std::size_t n = 0;
  for_each_covered_cell(s, kGrid, [&](int i, int j, int k, double a) {
    ASSERT_LT(n, list.cells.size());
    const CellWeight& c = list.cells[n++];
    EXPECT_EQ(std::tie(c.i, c.j, c.k), std::tie(i, j, k));
    EXPECT_DOUBLE_EQ(c.alpha, a);
  });
  EXPECT_EQ(n, list.cells.size());
}

TEST(SolidFraction, TinyMoveChangesEveryFractionByTinyAmount) {
  std::mt19937_64 rng(99);
  std::normal_distribution<double> gauss;
  SolidFractionList a, b;
  double worst = 0.0;
  for (double r_over_h : {1.5, 3.0, 6.0}) {
    for (int t = 0; t < 100; ++t) {
      const Sphere s{random_centre(rng, kGrid), r_over_h * kGrid.h};
      const Vec3 dir = normalized(Vec3{gauss(rng), gauss(rng), gauss(rng)});
      Sphere moved = s;
      moved.x += 1e-6 * kGrid.h * dir;
      solid_fraction(s, kGrid, a);
      solid_fraction(moved, kGrid, b);
      std::map<std::tuple<int, int, int>, double> diff;
      for (const CellWeight& c : a.cells) diff[{c.i, c.j, c.k}] -= c.alpha;
      for (const CellWeight& c : b.cells) diff[{c.i, c.j, c.k}] += c.alpha;
      for (const auto& [key, d] : diff) worst = std::max(worst, std::abs(d));
    }
  }
  std::printf("largest change of one fraction for a move of 1e-6 h: %.3e\n", worst);
  EXPECT_LE(worst, 2e-6);
}

namespace {

// Sweeps a sphere across one cell in `steps` steps and returns the largest second difference of
// the raw volume and of every normalised fraction along the sweep.
std::pair<double, double> sweep_second_differences(double r_over_h, int steps) {
  const Vec3 start = kGrid.origin + kGrid.h * Vec3{30.1, 30.2, 30.3};
  const Vec3 step = kGrid.h * Vec3{1.0, 0.61, 0.37} / steps;
  SolidFractionList list;
  std::vector<double> raw;
  std::vector<std::map<std::tuple<int, int, int>, double>> fractions;
  for (int t = 0; t <= steps; ++t) {
    solid_fraction({start + double(t) * step, r_over_h * kGrid.h}, kGrid, list);
    raw.push_back(list.raw_volume / std::pow(kGrid.h, 3));
    auto& m = fractions.emplace_back();
    for (const CellWeight& c : list.cells) m[{c.i, c.j, c.k}] = c.alpha;
  }
  auto at = [&](int t, const std::tuple<int, int, int>& key) {
    auto it = fractions[t].find(key);
    return it == fractions[t].end() ? 0.0 : it->second;
  };
  double d2_raw = 0.0, d2_cell = 0.0;
  for (int t = 1; t < steps; ++t) {
    d2_raw = std::max(d2_raw, std::abs(raw[t + 1] - 2 * raw[t] + raw[t - 1]));
    for (const auto& [key, a] : fractions[t]) {
      d2_cell = std::max(d2_cell, std::abs(at(t + 1, key) - 2 * a + at(t - 1, key)));
    }
  }
  return {d2_raw, d2_cell};
}

}  // namespace

TEST(SolidFraction, SweepAcrossACellIsSmooth) {
  for (double r_over_h : {1.5, 3.0}) {
    const auto coarse = sweep_second_differences(r_over_h, 400);
    const auto fine = sweep_second_differences(r_over_h, 800);
    std::printf(
        "r/h = %.1f: max second difference raw volume %.3e -> %.3e, one fraction "
        "%.3e -> %.3e when the step halves\n",
        r_over_h, coarse.first, fine.first, coarse.second, fine.second);
    EXPECT_GT(coarse.first / fine.first, 3.0);
    EXPECT_GT(coarse.second / fine.second, 3.0);
  }
}

TEST(SolidFraction, CentroidAndInertiaOfTheWeights) {
  std::mt19937_64 rng(5);
  SolidFractionList list;
  for (double r_over_h : {1.5, 3.0, 6.0}) {
    const double r = r_over_h * kGrid.h, v = sphere_volume(r), h3 = std::pow(kGrid.h, 3);
    double centroid_max = 0.0, inertia_min = 1e9, inertia_max = -1e9;
    for (int t = 0; t < 100; ++t) {
      const Sphere s{random_centre(rng, kGrid), r};
      solid_fraction(s, kGrid, list);
      Vec3 first;
      double second_z = 0.0;  // sum alpha (x^2 + y^2) h^3
      for (const CellWeight& c : list.cells) {
        const Vec3 d = kGrid.center(c.i, c.j, c.k) - s.x;
        first += c.alpha * h3 * d;
        second_z += c.alpha * h3 * (d.x * d.x + d.y * d.y);
      }
      centroid_max = std::max(centroid_max, norm(first / v) / kGrid.h);
      const double rel = second_z / (0.4 * v * r * r) - 1.0;
      inertia_min = std::min(inertia_min, rel);
      inertia_max = std::max(inertia_max, rel);
    }
    const double predicted = 5.0 / (12.0 * r_over_h * r_over_h);
    std::printf(
        "r/h = %.1f: centroid error <= %.3e h; inertia / (2/5 V r^2) - 1 in [%.3e, %.3e] "
        "(predicted 5h^2/(12r^2) = %.3e)\n",
        r_over_h, centroid_max, inertia_min, inertia_max, predicted);
    EXPECT_LT(centroid_max, r_over_h < 2.0 ? 0.03 : 0.01);
    if (r_over_h > 2.0) {
      EXPECT_NEAR(inertia_min / predicted, 1.0, 0.15);
      EXPECT_NEAR(inertia_max / predicted, 1.0, 0.15);
    }
  }
}

TEST(SolidFraction, RejectsSpheresSmallerThanACell) {
  SolidFractionList list;
  EXPECT_THROW(solid_fraction({kGrid.center(10, 10, 10), 0.5 * kGrid.h}, kGrid, list), Error);
}

// Oracle: max_covered_cells bounds the list, so a list reused step after step keeps its first
// buffer (no allocation in the time loop). The cost per sphere (cell lattice + three face
// lattices, r/h = 3) is printed as a measurement, not checked.
TEST(SolidFraction, ReusedListDoesNotAllocate) {
  std::mt19937_64 rng(3);
  const double r = 3.0 * kGrid.h;
  std::array<SolidFractionList, 4> lists;
  std::array<const CellWeight*, 4> buffers{};
  const int spheres = 2000;
  double checksum = 0.0;
  const auto t0 = std::chrono::steady_clock::now();
  for (int t = 0; t < spheres; ++t) {
    const Sphere s{random_centre(rng, kGrid), r};
    for (int c = 0; c < 4; ++c) {
      solid_fraction(s, c == 3 ? kGrid : face_grid(kGrid, c), lists[c]);
      ASSERT_LE(lists[c].cells.size(), max_covered_cells(r, kGrid.h));
      if (t == 0) buffers[c] = lists[c].cells.data();
      ASSERT_EQ(lists[c].cells.data(), buffers[c]);
      checksum += lists[c].cells.front().alpha;
    }
  }
  const double ns =
      std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count();
  std::printf(
      "r/h = 3: %.0f cells per lattice, %.0f ns per sphere for 4 lattices (%.0f ns per "
      "lattice) [checksum %.3f]\n",
      double(lists[3].cells.size()), ns / spheres, ns / spheres / 4, checksum);
}
