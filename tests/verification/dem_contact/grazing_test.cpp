// DESIGN §1's grazing check and the kernel's LIGGGHTS conventions.
// Grazing: a paper grain (d = 6 mm, rho = 1140, E = 33 MPa, nu = 0.41, e = 0.5, mu = 0.25) hits a
// wall of the same material at 1 m/s, 70 deg from the normal, dt = 2e-5 s. Oracle: rigid-body
// gross sliding gives w' = 2.5 mu (1+e) v cos(70)/R = 106.9 rad/s (DESIGN's "107"). The
// LIGGGHTS cap realises a tangential impulse above mu x the normal impulse (attractive tail
// counted with |Fn|; dashpot added while |kt xi| < mu|Fn|): asserted > 1.02 mu J_n, and w' above
// the rigid-body value; measured 114.2 rad/s at dt = 2e-5 (DESIGN quotes 113, see
// docs/theory/contact.md). The strict cap never exceeds mu x the repulsive normal impulse
// (asserted to round-off over several dt and angles). Convention tests: exact kernel identities.
// Would catch: a change of the LIGGGHTS cap's conventions (|Fn| in the attractive tail, the dashpot
// added after the Coulomb test), a strict cap that lets |Ft| exceed mu Fn, and a tangential force
// or torque lever of the wrong sign or size (the spin after the impact).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "materials.hpp"
#include "two_body.hpp"

namespace ibdem::dem::test {
namespace {

constexpr double kDeg = kPi / 180.0;

ImpactRecord graze(TangentialCap cap, double theta_deg, double dt, Body& a) {
  const Material m = material(kPaperGrain, 0.5, 0.25);
  const PairCoefficients c = combine(m, m, cap);
  a = sphere(3e-3, kPaperGrain.density);
  a.x = {0.0, 0.0, a.radius};
  a.v = {std::sin(theta_deg * kDeg), 0.0, -std::cos(theta_deg * kDeg)};
  TwoBody sim(c, dt);
  const ImpactRecord rec = sim.collide(a, Wall{});
  EXPECT_TRUE(rec.separated);
  return rec;
}

TEST(HertzGrazing, LiggghtsCapExceedsCoulombImpulseStrictDoesNot) {
  const double mu = 0.25;
  const double w_rigid = 2.5 * mu * 1.5 * std::cos(70.0 * kDeg) / 3e-3;
  EXPECT_NEAR(w_rigid, 107.0, 0.5);
  Body a;
  const ImpactRecord l = graze(TangentialCap::liggghts, 70.0, 2e-5, a);
  const double w_l = a.w.y;
  const ImpactRecord s = graze(TangentialCap::strict, 70.0, 2e-5, a);
  std::printf(
      "grazing 70 deg dt=2e-5: liggghts w=%.2f Jt/(mu Jn)=%.4f; strict w=%.2f "
      "Jt/(mu Jn)=%.4f Jt/(mu Jn+)=%.4f; rigid-body %.2f\n",
      w_l, norm(l.jt) / (mu * norm(l.jn)), a.w.y, norm(s.jt) / (mu * norm(s.jn)),
      norm(s.jt) / (mu * s.jn_repulsive), w_rigid);
  EXPECT_GT(norm(l.jt), 1.02 * mu * norm(l.jn));
  EXPECT_GT(w_l, 1.02 * w_rigid);
  for (double dt : {4e-5, 2e-5, 1e-5, 2e-6}) {
    for (double theta : {45.0, 60.0, 70.0, 80.0}) {
      const ImpactRecord r = graze(TangentialCap::strict, theta, dt, a);
      EXPECT_LE(norm(r.jt), mu * r.jn_repulsive * (1.0 + 1e-12)) << dt << " " << theta;
    }
  }
}

PairCoefficients paper_pair(TangentialCap cap) {
  const Material m = material(kPaperGrain, 0.5, 0.25);
  return combine(m, m, cap);
}

TEST(HertzKernel, HistoryProjectedWithoutRescaling) {
  const PairCoefficients c = paper_pair(TangentialCap::liggghts);
  const Vec3 n{0.0, 0.0, 1.0};
  Vec3 xi{1e-7, 0.0, 1e-7};  // history left from a previous normal
  hertz_mindlin(c, n, 1e-4, Vec3{}, 1.5e-3, 6e-5, 1e-5, xi);
  EXPECT_EQ(xi.x, 1e-7);  // tangential part kept, magnitude not restored
  EXPECT_EQ(xi.z, 0.0);
}

TEST(HertzKernel, CapUsesTotalNormalForceAndAbsoluteValue) {
  const PairCoefficients c = paper_pair(TangentialCap::liggghts);
  const Vec3 n{0.0, 0.0, 1.0};
  const double dn = 1e-4, r = 1.5e-3, m = 6e-5;
  const double q = std::sqrt(r * dn), kn = 4.0 / 3.0 * c.e_star * q, kt = 8.0 * c.g_star * q;
  const double gn = -2.0 * std::sqrt(5.0 / 6.0) * c.beta * std::sqrt(2.0 * c.e_star * q * m);
  // Approaching at 0.1 m/s: Fn = kn dn + 0.1 gn. A spring between mu kn dn and mu Fn sticks.
  const double fn = kn * dn + 0.1 * gn;
  Vec3 xi{0.5 * c.mu * (kn * dn + fn) / kt, 0.0, 0.0};
  ContactForce f = hertz_mindlin(c, n, dn, {0.0, 0.0, -0.1}, r, m, 0.0, xi);
  EXPECT_NEAR(f.fn, fn, 1e-12 * fn);
  EXPECT_FALSE(f.sliding);
  // Receding fast: Fn < 0; LIGGGHTS still caps with mu|Fn| along -xi, strict gives no force.
  Vec3 xi2{1e-3, 0.0, 0.0};  // kt xi2 = 11 N, far above mu|Fn|
  f = hertz_mindlin(c, n, dn, {0.0, 0.0, 10.0}, r, m, 0.0, xi2);
  ASSERT_LT(f.fn, 0.0);
  EXPECT_TRUE(f.sliding);
  EXPECT_NEAR(f.ft.x, -c.mu * std::abs(f.fn), 1e-12 * std::abs(f.fn));
  Vec3 xi3{1e-3, 0.0, 0.0};
  f = hertz_mindlin(paper_pair(TangentialCap::strict), n, dn, {0.0, 0.0, 10.0}, r, m, 0.0, xi3);
  EXPECT_EQ(norm(f.ft), 0.0);
  EXPECT_EQ(norm(xi3), 0.0);
}

TEST(HertzKernel, DampingAddedAfterCapWhileSticking) {
  const PairCoefficients c = paper_pair(TangentialCap::liggghts);
  const Vec3 n{0.0, 0.0, 1.0};
  Vec3 xi;  // fresh contact, fast slip: spring zero, dashpot large
  const ContactForce f = hertz_mindlin(c, n, 1e-5, {1.0, 0.0, 0.0}, 1.5e-3, 6e-5, 1e-9, xi);
  EXPECT_FALSE(f.sliding);
  EXPECT_GT(norm(f.ft), c.mu * f.fn);  // LIGGGHTS: |Ft| may exceed mu Fn
  Vec3 xi2;
  const ContactForce g = hertz_mindlin(paper_pair(TangentialCap::strict), n, 1e-5, {1.0, 0.0, 0.0},
                                       1.5e-3, 6e-5, 1e-9, xi2);
  EXPECT_NEAR(norm(g.ft), c.mu * g.fn, 1e-12 * g.fn);
}

// Oracle: the law's formulas (hertz_mindlin.hpp header; LIGGGHTS normal_model_hertz.h,
// tangential_model_history.h), evaluated here from the material data, not from combine(): a
// sticking contact with a known spring and relative velocity gives Fn = kn dn - gn vn and
// Ft = -kt xi - gt vt with xi = xi_old + vt dt, and a sliding one (LIGGGHTS cap) Ft = mu |Fn|
// along -xi with the spring reset to xi = -Ft/kt. Tolerance 1e-12 relative: the same
// arithmetic in another order (round-off). Catches any constant of the law off by any amount
// (stiffness, damping, their signs, E*, G*, beta) and a spring reset with the wrong sign, which
// the impact tests (2 % bands, gross sliding independent of kt) do not.
TEST(HertzKernel, ForcesFollowTheLiggghtsFormulas) {
  const Solid& p = kPaperGrain;
  const double e = 0.5, mu = 0.25;
  const PairCoefficients c = combine(material(p, e, mu), material(p, e, mu));
  const double e_star = p.youngs_modulus / (2.0 * (1.0 - p.poisson_ratio * p.poisson_ratio));
  const double g_star =
      p.youngs_modulus / (4.0 * (2.0 - p.poisson_ratio) * (1.0 + p.poisson_ratio));
  const double beta = std::log(e) / std::sqrt(std::log(e) * std::log(e) + kPi * kPi);
  const double dn = 5e-5, r = 1.5e-3, m = 6e-5, dt = 1e-5;
  const double q = std::sqrt(r * dn), sn = 2.0 * e_star * q, st = 8.0 * g_star * q;
  const double kn = 4.0 / 3.0 * e_star * q, kt = st;
  const double gn = -2.0 * std::sqrt(5.0 / 6.0) * beta * std::sqrt(sn * m);
  const double gt = -2.0 * std::sqrt(5.0 / 6.0) * beta * std::sqrt(st * m);
  const Vec3 n{0.0, 0.0, 1.0}, v_rel{0.01, -0.02, -0.05}, vt{0.01, -0.02, 0.0};
  // Sticking: kt |xi| ~ 2e-3 N and gt |vt| ~ 6e-3 N, far below mu Fn ~ 0.09 N.
  Vec3 xi{1e-7, 2e-7, 0.0};
  const Vec3 xi_new = xi + dt * vt;
  const ContactForce f = hertz_mindlin(c, n, dn, v_rel, r, m, dt, xi);
  ASSERT_FALSE(f.sliding);
  const double fn = kn * dn - gn * v_rel.z;
  EXPECT_NEAR(f.fn, fn, 1e-12 * fn);
  const Vec3 ft = -kt * xi_new - gt * vt;
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(xi[a], xi_new[a], 1e-12 * norm(xi_new)) << a;
    EXPECT_NEAR(f.ft[a], ft[a], 1e-12 * norm(ft)) << a;
    EXPECT_NEAR(f.force[a], ft[a] + (a == 2 ? fn : 0.0), 1e-12 * fn) << a;
  }
  // Sliding: a spring of 1e-4 m (kt xi ~ 0.8 N > mu Fn) along +x, no tangential velocity.
  Vec3 xi2{1e-4, 0.0, 0.0};
  const ContactForce g = hertz_mindlin(c, n, dn, {0.0, 0.0, -0.05}, r, m, dt, xi2);
  ASSERT_TRUE(g.sliding);
  EXPECT_NEAR(g.ft.x, -mu * fn, 1e-12 * mu * fn);
  EXPECT_NEAR(xi2.x, mu * fn / kt, 1e-12 * mu * fn / kt);  // xi = -Ft/kt, along +x
}

TEST(HertzKernel, ContactPointAtRadiusMinusHalfOverlap) {
  const Vec3 n{0.0, 0.0, 1.0};
  EXPECT_EQ(contact_radius(3e-3, 1e-4), 3e-3 - 0.5e-4);
  // i above a plane (n = +z) spinning w = 2 e_y: its lowest point moves at w x (-c n) = -2 e_x.
  const Vec3 v = contact_velocity(n, {}, {0.0, 2.0, 0.0}, 1.0, {}, {}, 0.0);
  EXPECT_EQ(v.x, -2.0);
  const Vec3 t = contact_torque(
      1.0, n, {-1.0, 0.0, 0.0});  // friction against +x slip spins i towards rolling (+y)
  EXPECT_EQ(t.y, 1.0);
}

}  // namespace
}  // namespace ibdem::dem::test
