// Rolling resistance, LIGGGHTS' `rolling_friction cdt` and `epsd2` (dem/contact/
// rolling_friction.hpp; issue 16, switch c): one sphere on a plane wall, gravity tilted by theta
// (the plane's normal is +z, g = |g| (sin theta, 0, -cos theta); no fluid, so no buoyancy),
// friction mu = 0.25 > tan theta (no sliding). Exact answers (rolling_friction.hpp derives them):
//  - rest iff tan(theta) <= mu_r: the moment of gravity about the contact point m g sin(theta) c
//    against the largest rolling torque mu_r m g cos(theta) c (c = r - delta/2 on both sides);
//  - above it, rolling without slip: a = g (sin(theta) - mu_r cos(theta)) / (1 + I/(m c^2));
//  - on a level plane a sphere rolling at v0 decelerates at mu_r g / (1 + I/(m c^2)) (5/7 mu_r g
//    for c = r) and stops at v0 / a.
// epsd2 caps its spring at mu_r |F_n| r (lever r, not c, for a wall): the same with mu_r r / c
// in place of mu_r, once the spring is fully mobilised (rolling), and no chatter at rest.
// Tolerances: rest: see each test (cdt creeps at a speed proportional to the DEM step; epsd2
// holds the sphere still after its first ms); the rolling sphere moves > 1 mm in 0.5 s just
// above the threshold (tan theta = 1.05 x); accelerations 1e-6 relative (measured 1e-13 on the
// incline, 7e-10 on the level plane: the least-squares fit over 0.1-0.2 s of a motion that is
// exactly uniformly accelerated once the springs are loaded; the brief asked for 1%).
// Would catch: a rolling torque of the wrong size (threshold off mu_r), sign (accelerates),
// lever (R* instead of the contact radius shifts a by delta/r), a missing torque on walls, or a
// torque with a torsion part.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/constants.hpp"
#include "dem/dem_system.hpp"

using namespace ibdem;
using namespace ibdem::dem;

namespace {

constexpr double kDt = 2e-5, kG = 9.81;

struct Sphere {
  std::unique_ptr<DemSystem> dem;
  double r = 0.0, delta = 0.0, c = 0.0, m = 0.0, inertia = 0.0;
};

// A sphere resting on the plane z = 0 at its Hertz equilibrium overlap for g cos(theta).
Sphere on_plane(double theta, double mu_r, double v0 = 0.0,
                RollingModel model = RollingModel::cdt) {
  ContactConfig cc;
  cc.rolling_friction = mu_r;
  cc.rolling_model = model;
  EngineConfig ec;
  ec.fluid_density = 0.0;
  ec.gravity = {kG * std::sin(theta), 0.0, -kG * std::cos(theta)};
  const std::vector<geometry::Plane> planes{{{0.0, 0.0, 0.0}, {0.0, 0.0, 1.0}}};
  Sphere s;
  s.dem = std::make_unique<DemSystem>(ParticleConfig{}, Material{}, cc, ec, std::nullopt, planes);
  s.r = 0.5 * ParticleConfig{}.diameter;
  s.m = s.dem->mass_of(s.r);
  s.inertia = 0.4 * s.m * s.r * s.r;
  const double fn = s.m * kG * std::cos(theta);
  const double e_star = s.dem->wall_coefficients().e_star;
  s.delta = std::pow(3.0 * fn / (4.0 * e_star * std::sqrt(s.r)), 2.0 / 3.0);
  s.c = s.r - 0.5 * s.delta;
  GrainInit g;
  g.x = {0.0, 0.0, s.r - s.delta};
  g.v = {v0, 0.0, 0.0};
  g.omega = {0.0, v0 / s.c, 0.0};  // rolling: v = c w x n
  s.dem->add_grain(g);
  return s;
}

// Least-squares slope of v_x(t) over the steps in [t0, t1]; x_x at t1 in *x_end.
double acceleration(Sphere& s, double t0, double t1, double* x_end = nullptr) {
  double st = 0, sv = 0, stt = 0, stv = 0;
  int n = 0;
  const int steps = static_cast<int>(std::lround(t1 / kDt));
  for (int k = 1; k <= steps; ++k) {
    s.dem->step(kDt);
    const double t = k * kDt;
    if (t < t0) continue;
    const double v = s.dem->particles().v[0].x;
    st += t;
    sv += v;
    stt += t * t;
    stv += t * v;
    ++n;
  }
  if (x_end) *x_end = s.dem->particles().x[0].x;
  return (n * stv - st * sv) / (n * stt - st * st);
}

// Distance rolled down the incline in `duration` (and at half of it in *half).
double travel(double theta, double mu_r, double duration, RollingModel model = RollingModel::cdt,
              double dt = kDt, double* half = nullptr) {
  Sphere s = on_plane(theta, mu_r, 0.0, model);
  const int steps = static_cast<int>(std::lround(duration / dt));
  for (int k = 0; k < steps; ++k) {
    s.dem->step(dt);
    if (half && k + 1 == steps / 2) *half = s.dem->particles().x[0].x;
  }
  return s.dem->particles().x[0].x;
}

}  // namespace

// Below the threshold cdt does not hold the sphere exactly still: the torque's sign chatter
// ratchets it down the slope at a speed proportional to the DEM step (2.7e-5 m/s at 2e-5 s,
// 1.3e-5 at 1e-5 s, 5e-6 at 5e-6 s for tan = 0.5 mu_r: the explicit integration of a torque
// that does not vanish with w_r, not the model's statics). Checked: that creep is < 1e-4 m/s,
// a thousandth of the free sphere's travel, and halves (within 20%) with the step.
TEST(RollingCdt, SphereRestsBelowTheThresholdAndRollsAboveIt) {
  const double mu_r = 0.1;
  const double free = travel(std::atan(0.95 * mu_r), 0.0, 0.5);
  const double below = travel(std::atan(0.95 * mu_r), mu_r, 0.5);
  const double below_fine = travel(std::atan(0.95 * mu_r), mu_r, 0.5, RollingModel::cdt, kDt / 2);
  const double above = travel(std::atan(1.05 * mu_r), mu_r, 0.5);
  std::printf(
      "cdt travel in 0.5 s: free %.3e m, tan = 0.95 mu_r %.3e m (dt/2: %.3e m), "
      "1.05 mu_r %.3e m\n",
      free, below, below_fine, above);
  EXPECT_GT(free, 0.05);
  EXPECT_LT(std::abs(below), 5e-5);
  EXPECT_NEAR(below_fine / below, 0.5, 0.1);
  EXPECT_GT(above, 1e-3);
}

TEST(RollingCdt, RollingAccelerationAboveTheThreshold) {
  const double mu_r = 0.1, theta = std::atan(2.0 * mu_r);
  Sphere s = on_plane(theta, mu_r);
  const double a = acceleration(s, 0.05, 0.25);
  const double exact =
      kG * (std::sin(theta) - mu_r * std::cos(theta)) / (1.0 + s.inertia / (s.m * s.c * s.c));
  std::printf("a = %.6f m/s2, exact %.6f m/s2 (rel. %.2e)\n", a, exact, a / exact - 1.0);
  EXPECT_NEAR(a / exact, 1.0, 1e-6);
}

TEST(RollingCdt, FreeRollingDecelerationOnALevelPlane) {
  const double mu_r = 0.1, v0 = 0.1;
  Sphere s = on_plane(0.0, mu_r, v0);
  const double a = acceleration(s, 0.01, 0.11);
  const double exact = -mu_r * kG / (1.0 + s.inertia / (s.m * s.c * s.c));
  std::printf("deceleration %.6f m/s2, exact %.6f (5/7 mu_r g = %.6f), rel. %.2e\n", a, exact,
              -5.0 / 7.0 * mu_r * kG, a / exact - 1.0);
  EXPECT_NEAR(a / exact, 1.0, 1e-6);
  // It stops near v0/|a| = 0.14 s and stays stopped (it would roll 5 mm in 0.05 s at v0).
  for (int k = 0; k < static_cast<int>(0.1 / kDt); ++k) s.dem->step(kDt);
  const double x0 = s.dem->particles().x[0].x;
  for (int k = 0; k < static_cast<int>(0.05 / kDt); ++k) s.dem->step(kDt);
  EXPECT_LT(std::abs(s.dem->particles().x[0].x - x0), 1e-5);
}

TEST(RollingCdt, PairTorqueIsMuRTimesElasticForceTimesReducedRadiusWithoutTorsion) {
  // Two held grains pressed together along x, grain a spinning about x (torsion: the normal is
  // x) and about y (rolling): the cdt torque is -mu_r k_n dn R* w/|w| with its x part removed.
  ContactConfig cc;
  cc.rolling_friction = 0.08;
  EngineConfig ec;
  ec.gravity = {};
  DemSystem dem(ParticleConfig{}, Material{}, cc, ec);
  const double r = 0.003, delta = 1e-5;
  GrainInit a, b;
  a.x = {r - 0.5 * delta, 0.0, 0.0};
  a.radius = b.radius = r;
  a.omega = {5.0, 2.0, 0.0};  // torsion part 5 about the normal x, rolling part 2 about y
  b.x = {-(r - 0.5 * delta), 0.0, 0.0};
  a.motion = b.motion = Motion::prescribed;
  dem.add_grain(a);
  dem.add_grain(b);
  dem.step(1e-9);
  const Particles& p = dem.particles();
  const std::size_t ia = p.id[0] == 0 ? 0 : 1, ib = 1 - ia;
  // Expected: -mu_r kn dn R* w/|w|, normal part removed: only y survives.
  const double r_star = 0.5 * r;
  const double dn = 2.0 * r - norm(p.x[ia] - p.x[ib]);
  const double fn_el = hertz_elastic_force(dem.pair_coefficients().e_star, r_star, dn);
  const double wmag = std::sqrt(29.0);
  const double ty = -0.08 * fn_el * r_star * 2.0 / wmag;
  // The spin also loads the tangential spring: the rolling torque is the difference from the
  // same pair without rolling friction.
  ContactConfig c0;
  DemSystem dem0(ParticleConfig{}, Material{}, c0, ec);
  dem0.add_grain(a);
  dem0.add_grain(b);
  dem0.step(1e-9);
  const Particles& p0 = dem0.particles();
  const Vec3 da = p.torque[ia] - p0.torque[ia], db = p.torque[ib] - p0.torque[ib];
  EXPECT_NEAR(da.y, ty, 1e-12 * std::abs(ty));
  EXPECT_NEAR(da.x, 0.0, 1e-12 * std::abs(ty));
  EXPECT_NEAR(da.z, 0.0, 1e-12 * std::abs(ty));
  EXPECT_NEAR(db.y, -ty, 1e-12 * std::abs(ty));
  EXPECT_EQ(p.force[ia].x, p0.force[ia].x);  // forces untouched
}

// The rolling threshold of epsd2, tan(theta) = mu_r r / c (the wall's lever r in the cap).
double epsd2_threshold(double mu_r) {
  const Sphere s = on_plane(std::atan(mu_r), mu_r, 0.0, RollingModel::epsd2);
  return mu_r * s.r / s.c;
}

TEST(RollingEpsd2, SphereRestsBelowTheThresholdAndRollsAboveIt) {
  const double mu_r = 0.1, tc = epsd2_threshold(mu_r);
  double half = 0.0;
  const double below = travel(std::atan(0.95 * tc), mu_r, 0.5, RollingModel::epsd2, kDt, &half);
  const double above = travel(std::atan(1.05 * tc), mu_r, 0.5, RollingModel::epsd2);
  std::printf(
      "epsd2 travel: tan = 0.95 x %.6f: %.3e m at 0.25 s, %.3e m at 0.5 s; 1.05 x: "
      "%.3e m\n",
      tc, half, below, above);
  // The spring takes up the load within the first ms (the undamped start overshoots to the cap
  // and slips ~1e-6 m), then holds the sphere still: no creep at all.
  EXPECT_LT(std::abs(below), 2e-6);
  EXPECT_LT(std::abs(below - half), 1e-12);
  EXPECT_GT(above, 1e-3);
}

TEST(RollingEpsd2, RollingAccelerationAboveTheThreshold) {
  const double mu_r = 0.1, theta = std::atan(2.0 * mu_r);
  Sphere s = on_plane(theta, mu_r, 0.0, RollingModel::epsd2);
  const double a = acceleration(s, 0.05, 0.25);
  const double exact = kG * (std::sin(theta) - mu_r * (s.r / s.c) * std::cos(theta)) /
                       (1.0 + s.inertia / (s.m * s.c * s.c));
  std::printf("epsd2 a = %.6f m/s2, exact %.6f m/s2 (rel. %.2e)\n", a, exact, a / exact - 1.0);
  EXPECT_NEAR(a / exact, 1.0, 1e-6);
}

TEST(RollingEpsd2, FreeRollingDecelerationOnALevelPlane) {
  const double mu_r = 0.1, v0 = 0.1;
  Sphere s = on_plane(0.0, mu_r, v0, RollingModel::epsd2);
  const double a = acceleration(s, 0.01, 0.11);
  const double exact = -mu_r * (s.r / s.c) * kG / (1.0 + s.inertia / (s.m * s.c * s.c));
  std::printf("epsd2 deceleration %.6f m/s2, exact %.6f, rel. %.2e\n", a, exact, a / exact - 1.0);
  EXPECT_NEAR(a / exact, 1.0, 1e-6);
  for (int k = 0; k < static_cast<int>(0.1 / kDt); ++k) s.dem->step(kDt);
  const double x0 = s.dem->particles().x[0].x;
  for (int k = 0; k < static_cast<int>(0.05 / kDt); ++k) s.dem->step(kDt);
  EXPECT_LT(std::abs(s.dem->particles().x[0].x - x0), 1e-5);  // stopped: 5 mm at v0
}
