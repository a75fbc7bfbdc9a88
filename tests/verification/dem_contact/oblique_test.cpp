// Chung & Ooi (2011) tests 4-8: oblique and spinning impacts in the gross-sliding regime.
// Oracle: rigid-body impulse theory for a solid sphere sliding throughout the contact
// (Chung & Ooi 2011 §3; Thornton et al. 2011): J_t = mu J_n, J_n = m*(1+e) v_n, so the centroid
// tangential velocity changes by mu(1+e) v_n, R w by 2.5 mu(1+e) v_n and the contact-point slip
// by 3.5 mu(1+e) v_n (for a sphere on a plane). Tolerance: 2 % (project rule, literature §5.3;
// Kratos accepts 2-3 % on these curves). Only angles/spins well inside gross sliding are used,
// where the relations hold independent of the tangential compliance. Law: LIGGGHTS cap.
// Tests 6-8 use e = 0.5. There the LIGGGHTS cap gives MORE tangential impulse than mu J_n: it
// counts the attractive tail with |Fn|, and while |kt xi| < mu|Fn| it adds the dashpot -gt vt on
// top, which at these slips (1-4 m/s) exceeds mu Fn early in the contact. Measured: +10..17 %
// on the spin change (printed). So the sliding relations are checked on the strict cap with
// limitForce on (then J_t = mu J_n exactly in gross sliding), with the realised normal
// restitution e' (C&O define e as the ratio of normal velocities; e' = 0.55 at e_in = 0.5), and
// the LIGGGHTS excess is asserted (J_t > 1.05 mu J_n) so that a change of law shows up.
// Sign convention: a sphere moving along +x above a plane z = 0 rolls with w_y = +v_x/R; the
// friction spins it towards rolling, so w_y' > 0 here where Chung & Ooi plot w' < 0.
// Would catch: a Coulomb limit other than mu Fn (J_t = mu J_n in gross sliding, 2 %), a wrong
// torque lever or moment of inertia (the spin change 2.5 mu (1 + e) v_n), a tangential force of the
// wrong sign, and a change of the LIGGGHTS cap's excess impulse.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "dem/contact/contact_times.hpp"
#include "materials.hpp"
#include "two_body.hpp"

namespace ibdem::dem::test {
namespace {

constexpr double kDeg = kPi / 180.0;

/// Sphere i on a rigid plane z = 0 with velocity (v_t, 0, -v_n) and spin w_y; dt = t_c/100.
ImpactRecord on_plane(const Solid& s, double radius, double e, double mu, double v_t, double v_n,
                      double w_y, Body& a, TangentialCap cap = TangentialCap::liggghts,
                      bool limit_force = false) {
  const Material m = material(s, e, mu);
  const PairCoefficients c = combine(m, rigid(1.0, 1e9), cap, limit_force);
  a = sphere(radius, s.density);
  a.x = {0.0, 0.0, radius};
  a.v = {v_t, 0.0, -v_n};
  a.w = {0.0, w_y, 0.0};
  TwoBody sim(c, hertz_contact_time(c.e_star, radius, a.mass, v_n) / 100.0);
  const ImpactRecord rec = sim.collide(a, Wall{});
  EXPECT_TRUE(rec.separated);
  return rec;
}

TEST(HertzOblique, ChungOoiTest4SlidingRegime) {
  const double v = 3.9, mu = 0.092, e = 0.98, radius = 2.5e-3;
  for (const Solid& s : {kAlOxide, kAlAlloy}) {
    for (double theta_deg : {40.0, 50.0, 60.0, 70.0, 80.0}) {
      const double th = theta_deg * kDeg;
      Body a;
      on_plane(s, radius, e, mu, v * std::sin(th), v * std::cos(th), 0.0, a);
      const double e_t = a.v.x / (v * std::sin(th));
      const double e_t_theory = 1.0 - mu * (1.0 + e) / std::tan(th);
      const double w_theory = 2.5 * mu * (1.0 + e) * v * std::cos(th) / radius;
      std::printf("C&O4 E=%.0f GPa theta=%2.0f e_t=%.4f (%.4f) w=%.2f (%.2f)\n",
                  s.youngs_modulus * 1e-9, theta_deg, e_t, e_t_theory, a.w.y, w_theory);
      EXPECT_NEAR(e_t / e_t_theory, 1.0, 0.02) << theta_deg;
      EXPECT_NEAR(a.w.y / w_theory, 1.0, 0.02) << theta_deg;
    }
  }
}

TEST(HertzOblique, ChungOoiTest5SlidingRegime) {
  const double v_n = 5.0, mu = 0.3, e = 1.0, radius = 10e-6;
  for (const Solid& s : {kSteel, kPolyethylene}) {
    for (double psi : {10.0, 15.0, 20.0}) {  // psi = v_t / (mu v_n); gross sliding for psi > 7
      const double v_t = psi * mu * v_n;
      Body a;
      on_plane(s, radius, e, mu, v_t, v_n, 0.0, a);
      const double v_s = a.v.x - radius * a.w.y;  // contact-point slip after impact
      const double v_s_theory = v_t - 3.5 * mu * (1.0 + e) * v_n;
      const double omega = radius * a.w.y / (mu * v_n);  // Chung & Ooi: -5 in their signs
      std::printf("C&O5 E=%.0f GPa psi=%.0f v_s'=%.4f (%.4f) Rw'/(mu vn)=%.4f\n",
                  s.youngs_modulus * 1e-9, psi, v_s, v_s_theory, omega);
      EXPECT_NEAR(v_s / v_s_theory, 1.0, 0.02) << psi;
      EXPECT_NEAR(omega / 5.0, 1.0, 0.02) << psi;
    }
  }
}

TEST(HertzOblique, ChungOoiTest6SpinOnlySlidingRegime) {
  const double v_n = 0.2, mu = 0.4, e = 0.5, radius = 0.1;
  for (const Solid& s : {kAlAlloy, kNylon}) {
    for (double chi : {0.1, 0.3, 0.5}) {  // chi = 3.5 mu (1+e) V_n / V_s < 1: gross sliding
      const double v_s0 = 3.5 * mu * (1.0 + e) * v_n / chi;  // initial slip -R w_y
      Body a;
      on_plane(s, radius, e, mu, 0.0, v_n, -v_s0 / radius, a, TangentialCap::strict, true);
      const double beta = -(a.v.x - radius * a.w.y) / v_s0;
      const double chi_real = chi * (1.0 + a.v.z / v_n) / (1.0 + e);
      std::printf("C&O6 E=%.1f GPa chi=%.1f e'=%.4f beta=%.4f (%.4f)\n", s.youngs_modulus * 1e-9,
                  chi, a.v.z / v_n, beta, chi_real - 1.0);
      EXPECT_NEAR(beta / (chi_real - 1.0), 1.0, 0.02) << chi;
    }
  }
}

TEST(HertzOblique, ChungOoiTest7TwoSpinningSpheres) {
  // Spheres on the x axis meeting at +-0.2 m/s with spins w e_z for both: the contact points
  // then slip by 2 R w along y (sliding throughout for w > 4.2 rad/s).
  const double v = 0.2, mu = 0.4, e = 0.5, radius = 0.1;
  for (bool limit_force : {true, false}) {
    for (const Solid& s : {kAlAlloy, kCopper}) {
      for (double w : {10.0, 20.0}) {
        const Material m = material(s, e, mu);
        const TangentialCap cap = limit_force ? TangentialCap::strict : TangentialCap::liggghts;
        const PairCoefficients c = combine(m, m, cap, limit_force);
        Body a = sphere(radius, s.density), b = a;
        a.x = {-radius, 0.0, 0.0};
        b.x = {radius, 0.0, 0.0};
        a.v = {v, 0.0, 0.0};
        b.v = {-v, 0.0, 0.0};
        a.w = b.w = {0.0, 0.0, w};
        TwoBody sim(c, hertz_contact_time(c.e_star, 0.5 * radius, 0.5 * a.mass, 2 * v) / 100.0);
        const ImpactRecord rec = sim.collide(a, b);
        ASSERT_TRUE(rec.separated);
        const double e_real = (b.v.x - a.v.x) / (2.0 * v);
        const double dw = 2.5 * mu * (1.0 + e_real) * v / radius;
        const double dv = mu * (1.0 + e_real) * v;
        std::printf(
            "C&O7 %s E=%.0f GPa w=%.0f e'=%.4f dw=%.4f (%.4f; rigid-body e=0.5: "
            "%.4f) dv_t=%.4f (%.4f)\n",
            limit_force ? "strict+limitForce" : "liggghts default", s.youngs_modulus * 1e-9, w,
            e_real, w - a.w.z, dw, 2.5 * mu * (1.0 + e) * v / radius, std::abs(a.v.y), dv);
        EXPECT_NEAR(a.v.y, -b.v.y, 1e-12);  // momentum conserved
        if (limit_force) {
          EXPECT_NEAR((w - a.w.z) / dw, 1.0, 0.01);
          EXPECT_NEAR((w - b.w.z) / dw, 1.0, 0.01);
          EXPECT_NEAR(std::abs(a.v.y) / dv, 1.0, 0.01);
        } else {
          EXPECT_GT(norm(rec.jt), 1.05 * mu * norm(rec.jn));
        }
      }
    }
  }
}

TEST(HertzOblique, ChungOoiTest8SphereOnDifferentSphere) {
  // Sphere (R 0.1, Al alloy, v_n 0.2, spin only) onto a larger nylon sphere (R 0.2).
  // Fixed target: same chi as test 6. Free target: chi generalises to
  // mu(1+e) V_n m* (1/m* + R_i^2/I_i + R_j^2/I_j) / V_s (rigid-body impulses, both spheres spin).
  const double v_n = 0.2, mu = 0.4, e = 0.5;
  for (bool fixed : {true, false}) {
    for (double chi : {0.1, 0.3, 0.5}) {
      const Material mi = material(kAlAlloy, e, mu), mj = material(kNylon, e, mu);
      const PairCoefficients c = combine(mi, mj, TangentialCap::strict, true);
      Body a = sphere(0.1, kAlAlloy.density), b = sphere(0.2, kNylon.density);
      b.fixed = fixed;
      const double m_star = fixed ? a.mass : a.mass * b.mass / (a.mass + b.mass);
      const double compliance =
          1.0 / m_star + 0.1 * 0.1 / a.inertia + (fixed ? 0.0 : 0.2 * 0.2 / b.inertia);
      const double v_s0 = mu * (1.0 + e) * v_n * m_star * compliance / chi;
      a.x = {0.0, 0.0, 0.1};
      b.x = {0.0, 0.0, -0.2};
      a.v = {0.0, 0.0, -v_n};
      a.w = {0.0, -v_s0 / 0.1, 0.0};  // contact-point slip +v_s0 along x
      const double r_star = 0.1 * 0.2 / 0.3;
      TwoBody sim(c, hertz_contact_time(c.e_star, r_star, m_star, v_n) / 100.0);
      ASSERT_TRUE(sim.collide(a, b).separated);
      const double slip = (a.v.x - b.v.x) - (0.1 * a.w.y + 0.2 * b.w.y);
      const double beta = -slip / v_s0;
      const double e_real = (a.v.z - b.v.z) / v_n;
      const double chi_real = chi * (1.0 + e_real) / (1.0 + e);
      std::printf("C&O8 %s chi=%.1f e'=%.4f beta=%.4f (%.4f)\n", fixed ? "fixed" : "free ", chi,
                  e_real, beta, chi_real - 1.0);
      EXPECT_NEAR(beta / (chi_real - 1.0), 1.0, 0.02) << chi << (fixed ? " fixed" : " free");
    }
  }
}

}  // namespace
}  // namespace ibdem::dem::test
