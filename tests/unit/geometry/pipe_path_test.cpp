// PipePath: oracles are (1) closed-form geometry of straight lines and circular arcs (distances
// |x - c| - R, arc lengths R*angle, the paper elbow's coordinates from DESIGN §2 / paper §2:
// D = 0.0254, bend centre (0.0635, 0, 0.0254), bend end (0.0889, 0, 0.0254), outlet z = 0.1524),
// and (2) a brute-force nearest point found by dense sampling of centerline(s) plus golden-section
// refinement, for random points around multi-bend paths. Tolerances: 1e-12 m for closed forms
// (a few ulps of 0.1 m values after ~10 flops); 1e-10 m against the brute force (its refinement
// stops at 1e-13 m in s); continuity across joints is checked as |jump| <= 4 * step (the
// distance is 1-Lipschitz in x); the bounding box must be tight to 1e-9 m (the brief's bound);
// (3) the hinted query must equal the full query (1e-15 m: the same arithmetic on the same
// segment). The timing loop only prints ns per query; its assertion is the hinted/full equality.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/rng.hpp"
#include "geometry/pipe_path.hpp"

namespace {

using ibdem::Vec3;
using ibdem::geometry::Aabb;
using ibdem::geometry::BendSpec;
using ibdem::geometry::PipePath;
using ibdem::geometry::PipeSpec;
using ibdem::geometry::StraightSpec;

constexpr double kD = 0.0254, kR = 0.5 * kD, kPi = std::numbers::pi;
constexpr double kTight = 1e-12;

void expect_vec_near(const Vec3& a, const Vec3& b, double tol, const char* what = "") {
  EXPECT_NEAR(a.x, b.x, tol) << what;
  EXPECT_NEAR(a.y, b.y, tol) << what;
  EXPECT_NEAR(a.z, b.z, tol) << what;
}

/// Minimum of |x - centerline(s)| over s in [s_lo, s_hi], by sampling and refinement.
double brute_distance(const PipePath& p, const Vec3& x, double s_lo, double s_hi) {
  auto dist = [&](double s) { return ibdem::norm(x - p.centerline(s).point); };
  const int n = 4000;
  const double ds = (s_hi - s_lo) / n;
  double best = 1e300;
  int best_i = 0;
  for (int i = 0; i <= n; ++i) {
    const double d = dist(s_lo + i * ds);
    if (d < best) {
      best = d;
      best_i = i;
    }
  }
  double a = s_lo + (best_i - 1) * ds, b = s_lo + (best_i + 1) * ds;
  const double g = 0.6180339887498949;
  while (b - a > 1e-13) {
    const double x1 = b - g * (b - a), x2 = a + g * (b - a);
    if (dist(x1) < dist(x2)) {
      b = x2;
    } else {
      a = x1;
    }
  }
  return std::min(best, dist(0.5 * (a + b)));
}

Vec3 uniform_in(ibdem::Rng& rng, const Vec3& lo, const Vec3& hi) {
  return {lo.x + (hi.x - lo.x) * rng.uniform(), lo.y + (hi.y - lo.y) * rng.uniform(),
          lo.z + (hi.z - lo.z) * rng.uniform()};
}

PipeSpec s_bend() {  // x-straight, up toward +z, back toward +x: an offset (S) of 0.06 m in z
  PipeSpec s;
  s.diameter = kD;
  s.path = {StraightSpec{0.02}, BendSpec{90.0, 0.03, {0, 0, 1}}, BendSpec{90.0, 0.03, {1, 0, 0}},
            StraightSpec{0.02}};
  return s;
}

PipeSpec bend_3d() {  // x-straight, up toward +z, then toward +y out of the first bend plane
  PipeSpec s;
  s.diameter = kD;
  s.path = {StraightSpec{0.02}, BendSpec{90.0, 0.03, {0, 0, 1}}, BendSpec{90.0, 0.04, {0, 1, 0}},
            StraightSpec{0.03}};
  return s;
}

PipeSpec long_path() {  // seven segments in 3D, three bends, no part near another
  PipeSpec s;
  s.diameter = kD;
  s.path = {StraightSpec{0.03}, BendSpec{90.0, 0.03, {0, 0, 1}},
            StraightSpec{0.03}, BendSpec{90.0, 0.03, {0, 1, 0}},
            StraightSpec{0.03}, BendSpec{60.0, 0.04, {1, 0, 0}},
            StraightSpec{0.03}};
  return s;
}

std::string error_key(const PipeSpec& s) {
  try {
    PipePath p(s);
  } catch (const ibdem::InputError& e) {
    return e.key();
  }
  return "(no error)";
}

TEST(PipePath, PaperElbowCenterlineCoordinatesAndLength) {
  const PipePath p(PipeSpec::paper_elbow());
  ASSERT_EQ(p.segment_count(), 3);
  EXPECT_DOUBLE_EQ(p.diameter(), kD);
  const double lb = kD * kPi / 2;
  EXPECT_NEAR(p.length(), 0.0635 + lb + 0.127, kTight);
  EXPECT_NEAR(p.segments()[1].length, lb, kTight);
  expect_vec_near(p.segments()[1].center, {0.0635, 0, 0.0254}, kTight, "bend centre");
  expect_vec_near(p.centerline(0).point, {0, 0, 0}, kTight);
  expect_vec_near(p.centerline(0.0635).point, {0.0635, 0, 0}, kTight);
  expect_vec_near(p.centerline(0.0635 + lb).point, {0.0889, 0, 0.0254}, kTight);
  expect_vec_near(p.centerline(0.0635 + lb).tangent, {0, 0, 1}, kTight);
  expect_vec_near(p.centerline(p.length()).point, {0.0889, 0, 0.1524}, kTight);
  // Mid-bend: 45 degrees round the centre.
  const auto mid = p.centerline(0.0635 + lb / 2);
  const double h = kD / std::sqrt(2.0);
  expect_vec_near(mid.point, {0.0635 + h, 0, 0.0254 - h}, kTight, "mid bend");
  expect_vec_near(mid.tangent, {std::sqrt(0.5), 0, std::sqrt(0.5)}, kTight);
  EXPECT_EQ(mid.segment, 1);
  // Straight extrapolation beyond both ends.
  const auto before = p.centerline(-0.01);
  expect_vec_near(before.point, {-0.01, 0, 0}, kTight);
  EXPECT_EQ(before.segment, -1);
  const auto after = p.centerline(p.length() + 0.02);
  expect_vec_near(after.point, {0.0889, 0, 0.1724}, kTight);
  EXPECT_EQ(after.segment, 3);
  // Planes.
  expect_vec_near(p.inlet().point, {0, 0, 0}, kTight);
  expect_vec_near(p.inlet().normal, {1, 0, 0}, kTight);
  expect_vec_near(p.outlet().point, {0.0889, 0, 0.1524}, kTight);
  expect_vec_near(p.outlet().normal, {0, 0, 1}, kTight);
}

TEST(PipePath, ExactDistancesInStraights) {
  const PipePath p(PipeSpec::paper_elbow());
  // On the axis, on the wall, inside off-axis, outside, in the first (horizontal) leg.
  for (double x : {0.001, 0.03, 0.0634}) {
    EXPECT_NEAR(p.signed_distance({x, 0, 0}), -kR, kTight);
    EXPECT_NEAR(p.signed_distance({x, kR, 0}), 0.0, kTight);
    EXPECT_NEAR(p.signed_distance({x, 0, -kR}), 0.0, kTight);
    EXPECT_NEAR(p.signed_distance({x, 0.003, -0.004}), 0.005 - kR, kTight);
    EXPECT_NEAR(p.signed_distance({x, -0.02, 0}), 0.02 - kR, kTight);
  }
  const auto q = p.query({0.03, 0.003, -0.004});
  expect_vec_near(q.normal, {0, 0.6, -0.8}, kTight);
  expect_vec_near(q.wall_point, {0.03, 0.6 * kR, -0.8 * kR}, kTight);
  expect_vec_near(q.center.point, {0.03, 0, 0}, kTight);
  EXPECT_NEAR(q.center.s, 0.03, kTight);
  EXPECT_EQ(q.center.segment, 0);
  // Vertical leg.
  const double s2 = 0.0635 + kD * kPi / 2;
  const auto v = p.query({0.0889 + 0.004, 0.003, 0.1});
  EXPECT_NEAR(v.signed_distance, 0.005 - kR, kTight);
  EXPECT_NEAR(v.center.s, s2 + (0.1 - 0.0254), kTight);
  EXPECT_EQ(v.center.segment, 2);
  expect_vec_near(v.normal, {0.8, 0.6, 0}, kTight);
  // On the axis the normal is still a unit vector normal to the tangent.
  const auto a = p.query({0.03, 0, 0});
  EXPECT_NEAR(ibdem::norm(a.normal), 1.0, kTight);
  EXPECT_NEAR(ibdem::dot(a.normal, a.center.tangent), 0.0, kTight);
}

TEST(PipePath, ExactDistancesInBend) {
  const PipePath p(PipeSpec::paper_elbow());
  const Vec3 c{0.0635, 0, 0.0254};
  const double rc = 0.0254;
  for (double deg : {5.0, 30.0, 45.0, 71.0, 89.0}) {
    const double phi = deg * kPi / 180;
    const Vec3 radial{std::sin(phi), 0, -std::cos(phi)};  // outward from the bend centre
    for (double rho : {rc - 0.012, rc - 0.005, rc, rc + 0.004, rc + kR, rc + 0.02}) {
      for (double y : {0.0, 0.003, -0.009}) {
        const Vec3 x = c + rho * radial + Vec3{0, y, 0};
        const double d = std::hypot(rho - rc, y);
        const auto q = p.query(x);
        EXPECT_NEAR(q.signed_distance, d - kR, kTight) << deg << " " << rho << " " << y;
        EXPECT_NEAR(q.center.s, 0.0635 + rc * phi, 1e-11);
        EXPECT_EQ(q.center.segment, 1);
        expect_vec_near(q.center.point, c + rc * radial, kTight);
        expect_vec_near(q.center.tangent, {std::cos(phi), 0, std::sin(phi)}, kTight);
        if (d > 0) {
          expect_vec_near(q.normal, ((rho - rc) * radial + Vec3{0, y, 0}) / d, 1e-10);
          expect_vec_near(q.wall_point, c + rc * radial + kR * q.normal, kTight);
        }
      }
    }
  }
  // Near the inner side of the bend: at the bend centre every arc point is rc away, and so are
  // the ends of both straights.
  EXPECT_NEAR(p.signed_distance(c), rc - kR, kTight);
  EXPECT_NEAR(p.signed_distance(c + Vec3{0, 0.001, 0}), std::hypot(rc, 0.001) - kR, kTight);
  // Just inside the inner wall at 45 degrees.
  const Vec3 inner = c + (rc - kR + 1e-4) * Vec3{std::sqrt(0.5), 0, -std::sqrt(0.5)};
  EXPECT_NEAR(p.signed_distance(inner), -1e-4, kTight);
}

TEST(PipePath, BeyondInletAndOutletUsesExtendedTangents) {
  const PipePath p(PipeSpec::paper_elbow());
  const auto a = p.query({-0.004, 0.003, -0.004});
  EXPECT_NEAR(a.signed_distance, 0.005 - kR, kTight);
  EXPECT_NEAR(a.center.s, -0.004, kTight);
  EXPECT_EQ(a.center.segment, -1);
  const auto b = p.query({0.0889 - 0.006, 0.008, 0.1524 + 0.003});
  EXPECT_NEAR(b.signed_distance, 0.01 - kR, kTight);
  EXPECT_NEAR(b.center.s, p.length() + 0.003, kTight);
  EXPECT_EQ(b.center.segment, 3);
  // A path that starts and ends with bends: the rays continue the end tangents.
  PipeSpec s;
  s.diameter = kD;
  s.path = {BendSpec{90.0, 0.03, {0, 1, 0}}};
  const PipePath pb(s);
  const auto c = pb.query({-0.01, 0.002, 0});
  EXPECT_NEAR(c.signed_distance, 0.002 - kR, kTight);
  EXPECT_EQ(c.center.segment, -1);
  const auto d = pb.query({0.03 + 0.001, 0.03 + 0.05, 0.0});  // bend ends at (0.03, 0.03, 0)
  EXPECT_NEAR(d.signed_distance, 0.001 - kR, kTight);
  EXPECT_NEAR(d.center.s, pb.length() + 0.05, kTight);
  EXPECT_EQ(d.center.segment, 1);
}

TEST(PipePath, DistanceAndNormalContinuousAcrossJoints) {
  for (const PipeSpec& spec : {PipeSpec::paper_elbow(), s_bend(), bend_3d()}) {
    const PipePath p(spec);
    for (int j = 1; j < p.segment_count(); ++j) {
      const auto& sg = p.segments()[static_cast<std::size_t>(j)];
      const Vec3 t = sg.t0;
      const Vec3 e1 =
          ibdem::normalized(ibdem::cross(t, std::abs(t.y) < 0.9 ? Vec3{0, 1, 0} : Vec3{1, 0, 0}));
      const Vec3 e2 = ibdem::cross(t, e1);
      const double eps = 1e-7;
      for (double r : {0.0, 0.3 * kR, 0.9 * kR, 1.2 * kR}) {
        for (int k = 0; k < 8; ++k) {
          const double th = k * kPi / 4;
          const Vec3 x0 = sg.start + r * (std::cos(th) * e1 + std::sin(th) * e2);
          const auto qm = p.query(x0 - eps * t), qp = p.query(x0 + eps * t);
          EXPECT_LE(std::abs(qm.signed_distance - qp.signed_distance), 4 * eps) << j;
          EXPECT_NEAR(p.signed_distance(x0), r - kR, kTight);
          if (r > 0) {
            EXPECT_LE(ibdem::norm(qm.normal - qp.normal), 1e-5) << j << " " << r << " " << th;
          }
          // In a bend s moves by eps rc / (rc - offset) <= 2.5 eps here (rc >= 0.0254 m,
          // offset <= 1.2 R); in a straight by eps.
          EXPECT_LE(std::abs(qm.center.s - sg.s0), 3 * eps);
          EXPECT_LE(std::abs(qp.center.s - sg.s0), 3 * eps);
          EXPECT_LT(qm.center.s, qp.center.s);
        }
      }
    }
  }
}

TEST(PipePath, MultiBendEndPointsAndLengths) {
  const PipePath s(s_bend());
  EXPECT_NEAR(s.length(), 0.04 + 2 * 0.03 * kPi / 2, kTight);
  expect_vec_near(s.segments()[2].center, {0.08, 0, 0.03}, kTight);
  expect_vec_near(s.outlet().point, {0.10, 0, 0.06}, kTight);
  expect_vec_near(s.outlet().normal, {1, 0, 0}, kTight);
  const PipePath b(bend_3d());
  EXPECT_NEAR(b.length(), 0.05 + (0.03 + 0.04) * kPi / 2, kTight);
  expect_vec_near(b.segments()[2].center, {0.05, 0.04, 0.03}, kTight);
  expect_vec_near(b.segments()[2].b, {-1, 0, 0}, kTight);  // t0 x n0 = z x y
  expect_vec_near(b.outlet().point, {0.05, 0.07, 0.07}, kTight);
  expect_vec_near(b.outlet().normal, {0, 1, 0}, kTight);
  // A point in the second bend's plane (x = 0.05) at 45 degrees, 3 mm off the centreline.
  const Vec3 c{0.05, 0.04, 0.03};
  const Vec3 radial{0, -std::sqrt(0.5), std::sqrt(0.5)};
  const auto q = b.query(c + (0.04 + 0.003) * radial + Vec3{0.004, 0, 0});
  EXPECT_NEAR(q.signed_distance, 0.005 - kR, kTight);
  EXPECT_NEAR(q.center.s, 0.02 + 0.03 * kPi / 2 + 0.04 * kPi / 4, 1e-11);
}

TEST(PipePath, QueryMatchesBruteForceNearestPoint) {
  PipeSpec big;  // 270 degree bend: the angle > pi branch, and a path that comes back near itself
  big.diameter = kD;
  big.path = {StraightSpec{0.05}, BendSpec{270.0, 0.02, {0, 1, 1}}, StraightSpec{0.01}};
  ibdem::Rng rng(12345);
  for (const PipeSpec& spec : {PipeSpec::paper_elbow(), s_bend(), bend_3d(), long_path(), big}) {
    const PipePath p(spec);
    const Aabb box = p.bounding_box();
    const Vec3 pad{0.02, 0.02, 0.02};
    for (int i = 0; i < 150; ++i) {
      const Vec3 x = uniform_in(rng, box.lo - pad, box.hi + pad);
      const auto q = p.query(x);
      const double brute = brute_distance(p, x, -0.3, p.length() + 0.3);
      ASSERT_NEAR(q.signed_distance + kR, brute, 1e-10) << x.x << " " << x.y << " " << x.z;
      // The reported point is on the centreline at the reported s.
      expect_vec_near(p.centerline(q.center.s).point, q.center.point, 1e-12);
      expect_vec_near(q.wall_point, q.center.point + kR * q.normal, kTight);
    }
  }
}

TEST(PipePath, BoundingBoxOfPaperElbowIsExact) {
  const Aabb b = PipePath(PipeSpec::paper_elbow()).bounding_box();
  expect_vec_near(b.lo, {0.0, -kR, -kR}, 1e-9);
  expect_vec_near(b.hi, {0.0889 + kR, kR, 0.1524}, 1e-9);
}

TEST(PipePath, BoundingBoxContainsAndTouchesSampledWall) {
  for (const PipeSpec& spec : {s_bend(), bend_3d()}) {
    const PipePath p(spec);
    const Aabb b = p.bounding_box();
    Vec3 lo{1e9, 1e9, 1e9}, hi{-1e9, -1e9, -1e9};
    const int ns = 2000, nt = 360;
    for (int i = 0; i <= ns; ++i) {
      const auto c = p.centerline(p.length() * i / ns);
      const Vec3 e1 = ibdem::normalized(
          ibdem::cross(c.tangent, std::abs(c.tangent.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0}));
      const Vec3 e2 = ibdem::cross(c.tangent, e1);
      for (int k = 0; k < nt; ++k) {
        const double th = 2 * kPi * k / nt;
        const Vec3 w = c.point + kR * (std::cos(th) * e1 + std::sin(th) * e2);
        for (int a = 0; a < 3; ++a) {
          lo[a] = std::min(lo[a], w[a]);
          hi[a] = std::max(hi[a], w[a]);
        }
      }
    }
    for (int a = 0; a < 3; ++a) {
      EXPECT_LE(b.lo[a], lo[a] + 1e-12);
      EXPECT_GE(b.hi[a], hi[a] - 1e-12);
      // Sampling misses at most R (1 - cos(pi/360)) + (ds)^2 / (2 rc) < 1e-6 m.
      EXPECT_GE(b.lo[a], lo[a] - 1e-6);
      EXPECT_LE(b.hi[a], hi[a] + 1e-6);
    }
  }
}

TEST(PipePath, InletFrame) {
  Vec3 t, e1, e2;
  PipePath(PipeSpec::paper_elbow()).inlet_frame(t, e1, e2);
  expect_vec_near(t, {1, 0, 0}, kTight);
  expect_vec_near(e2, {0, 0, 1}, kTight);
  expect_vec_near(e1, {0, 1, 0}, kTight);
  PipeSpec v;  // vertical inlet: e2 from the first bend's `toward`
  v.direction = {0, 0, 2};
  v.path = {StraightSpec{0.05}, BendSpec{90.0, 0.03, {1, 0, 0}}};
  PipePath(v).inlet_frame(t, e1, e2);
  expect_vec_near(t, {0, 0, 1}, kTight);
  expect_vec_near(e2, {1, 0, 0}, kTight);
  expect_vec_near(e1, {0, -1, 0}, kTight);  // e2 x t = x x z
}

TEST(PipePath, InvalidSpecsNameTheKey) {
  PipeSpec s = PipeSpec::paper_elbow();
  s.diameter = 0.0;
  EXPECT_EQ(error_key(s), "pipe.diameter");
  s = PipeSpec::paper_elbow();
  s.direction = {0, 0, 0};
  EXPECT_EQ(error_key(s), "pipe.direction");
  s = PipeSpec::paper_elbow();
  s.path.clear();
  EXPECT_EQ(error_key(s), "pipe.path");
  s = PipeSpec::paper_elbow();
  std::get<StraightSpec>(s.path[2]).length = -1.0;
  EXPECT_EQ(error_key(s), "pipe.path[2].straight");
  s = PipeSpec::paper_elbow();
  std::get<BendSpec>(s.path[1]).radius = 0.5 * kD;  // must be > D/2
  EXPECT_EQ(error_key(s), "pipe.path[1].radius");
  for (double bad : {0.0, 360.0, -10.0, 400.0}) {
    s = PipeSpec::paper_elbow();
    std::get<BendSpec>(s.path[1]).angle_deg = bad;
    EXPECT_EQ(error_key(s), "pipe.path[1].bend") << bad;
  }
  s = PipeSpec::paper_elbow();
  std::get<BendSpec>(s.path[1]).toward = {-3, 0, 0};  // parallel to the tangent +x
  EXPECT_EQ(error_key(s), "pipe.path[1].toward");
  try {
    s = PipeSpec::paper_elbow();
    std::get<BendSpec>(s.path[1]).radius = 0.01;
    PipePath p(s);
    FAIL() << "no error";
  } catch (const ibdem::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("pipe.path[1].radius"), std::string::npos) << e.what();
  }
  s = PipeSpec::paper_elbow();
  std::get<BendSpec>(s.path[1]).angle_deg = 359.0;
  EXPECT_EQ(error_key(s), "(no error)");
}

TEST(PipePath, HintedQueryEqualsFullQueryOnMultiBendPaths) {
  ibdem::Rng rng(99);
  for (const PipeSpec& spec : {PipeSpec::paper_elbow(), s_bend(), bend_3d(), long_path()}) {
    const PipePath p(spec);
    const Aabb box = p.bounding_box();
    const int n = p.segment_count();
    for (int i = 0; i < 500; ++i) {
      // Alternately a point inside the pipe and a point anywhere around it.
      Vec3 x;
      if (i % 2 == 0) {
        const auto c = p.centerline(p.length() * rng.uniform(-0.05, 1.05));
        Vec3 e = uniform_in(rng, {-1, -1, -1}, {1, 1, 1});
        e = e - ibdem::dot(e, c.tangent) * c.tangent;
        x = c.point + 0.95 * kR * rng.uniform() * ibdem::normalized(e);
      } else {
        x = uniform_in(rng, box.lo - Vec3{0.01, 0.01, 0.01}, box.hi + Vec3{0.01, 0.01, 0.01});
      }
      const auto full = p.query(x);
      for (int h : {-1000000, -3, -1, 0, 1, 2, 3, 4, 5, 6, 7, n + 2, 2147483647}) {
        const auto hq = p.query(x, h);
        ASSERT_NEAR(hq.signed_distance, full.signed_distance, 1e-15) << h;
        if (i % 2 == 0) {
          ASSERT_NEAR(hq.center.s, full.center.s, 1e-15) << h;
          ASSERT_EQ(hq.center.segment, full.center.segment) << h;
        }
      }
    }
  }
}

TEST(PipePath, HintedQueryEqualsFullQueryAndTiming) {
  // Random grains inside the pipe, moving a little each "step", each carrying its hint; the
  // hinted query must return the same nearest point as the full query, also for bad hints.
  const PipePath p(PipeSpec::paper_elbow());
  ibdem::Rng rng(7);
  const int n = 20000;
  std::vector<Vec3> xs(n);
  for (auto& x : xs) {
    const auto c = p.centerline(p.length() * rng.uniform());
    Vec3 e = uniform_in(rng, {-1, -1, -1}, {1, 1, 1});
    e = e - ibdem::dot(e, c.tangent) * c.tangent;
    x = c.point + 0.9 * kR * rng.uniform() * ibdem::normalized(e);
  }
  for (int i = 0; i < 2000; ++i) {
    const Vec3 x = xs[static_cast<std::size_t>(i)];
    const auto full = p.query(x);
    for (int h = -3; h <= 5; ++h) {
      const auto hq = p.query(x, h);
      ASSERT_NEAR(hq.signed_distance, full.signed_distance, 1e-15) << h;
      ASSERT_NEAR(hq.center.s, full.center.s, 1e-15) << h;
    }
    const Vec3 out = x + 0.05 * full.normal;  // outside: falls back, still correct
    ASSERT_NEAR(p.query(out, 0).signed_distance, p.query(out).signed_distance, 1e-15);
  }
  const int reps = 5;
  double sum = 0.0;
  auto t0 = std::chrono::steady_clock::now();
  for (int r = 0; r < reps; ++r) {
    for (const Vec3& x : xs) sum += p.query(x).signed_distance;
  }
  auto t1 = std::chrono::steady_clock::now();
  std::vector<int> hint(n, 0);
  double sum_h = 0.0;
  for (int r = 0; r < reps; ++r) {
    for (int i = 0; i < n; ++i) {
      const auto q = p.query(xs[static_cast<std::size_t>(i)], hint[static_cast<std::size_t>(i)]);
      hint[static_cast<std::size_t>(i)] = q.center.segment;
      sum_h += q.signed_distance;
    }
  }
  auto t2 = std::chrono::steady_clock::now();
  EXPECT_NEAR(sum, sum_h, 1e-9);
  const double ns_full = std::chrono::duration<double, std::nano>(t1 - t0).count() / (reps * n);
  const double ns_hint = std::chrono::duration<double, std::nano>(t2 - t1).count() / (reps * n);
  std::printf("[ timing ] paper elbow query: %.1f ns full, %.1f ns hinted\n", ns_full, ns_hint);
}

}  // namespace
