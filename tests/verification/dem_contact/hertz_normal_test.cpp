// Chung & Ooi (2011) tests 1 and 2: elastic normal impacts, and the contact-time helpers.
// Oracle: Hertz theory (Johnson 1985; formulas in contact_times.hpp), evaluated here from the
// material data, and the numbers quoted by Chung & Ooi 2011 (their analytic values, 4 digits).
// Tolerances: 0.1 % on the integrated F_max, delta_max, t_c against Hertz theory, with dt =
// t_c/50. Argument (independent of what the code gave): the two-body integrator is velocity
// Verlet, second order, so its error on these three is of order (dt/t_c)^2 = 4e-4; the sampled
// maximum of a half-period pulse lies within (pi dt/(2 t_c))^2/2 = 5e-4 of the true one; so 0.1 %
// bounds the discretisation (measured: at most 0.03 %, printed), while a stiffness error
// k -> (1 + e) k moves F_max by (1 + e)^(2/5) and delta_max, t_c by (1 + e)^(-2/5) (Hertz
// scaling), 0.8 % for e = 2 %: any stiffness error above 0.25 % fails. (The project's old 1 %
// let a +2 % stiffness error pass.) The quoted 4-digit numbers are compared with our analytic
// values to 0.3 % (rounding plus the paper's constants).
// Would catch: a wrong normal stiffness (the 4/3 E* sqrt(R* dn) law, E* from combine()), a
// wrong exponent of the overlap, a normal damping where e = 1 asks for none, a wrong effective
// radius or mass, and an integrator below second order. The Rayleigh time is checked against the root of the Rayleigh equation
// solved here (the 0.1631 nu + 0.8766 fit is within 0.2 % for nu = 0.2-0.41; tolerance 0.5 %),
// and against DESIGN §1's 9.9e-5 s (2 digits).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "dem/contact/contact_times.hpp"
#include "materials.hpp"
#include "two_body.hpp"

namespace ibdem::dem::test {
namespace {

struct NormalCase {
  const char* name;
  Solid solid;
  bool wall;      // sphere on a rigid plane, else two identical spheres
  double radius;  // m
  double speed;   // m/s of each sphere (the relative speed is twice this for two spheres)
  double f_max_quoted, delta_max_quoted, t_c_quoted;  // Chung & Ooi 2011
};

constexpr NormalCase kCases[] = {
    {"glass", kGlass, false, 0.010, 10.0, 10.70e3, 274.1e-6, 40.34e-6},
    {"limestone", kLimestone, false, 0.010, 10.0, 7.108e3, 368.3e-6, 54.20e-6},
    {"al_alloy", kAlAlloy, true, 0.10, 0.2, 11.47e3, 49.30e-6, 0.7255e-3},
    {"mg_alloy", kMgAlloy, true, 0.10, 0.2, 7.233e3, 52.12e-6, 0.7670e-3},
};

TEST(HertzNormal, ChungOoiTests1And2MatchHertzTheory) {
  for (const NormalCase& nc : kCases) {
    SCOPED_TRACE(nc.name);
    const Material m = material(nc.solid, 1.0, 0.0);
    const PairCoefficients c = combine(m, nc.wall ? rigid(1.0, 0.0) : m);
    Body a = sphere(nc.radius, nc.solid.density);
    Body b = a;
    const double r_star = nc.wall ? nc.radius : 0.5 * nc.radius;
    const double m_star = nc.wall ? a.mass : 0.5 * a.mass;
    const double v = nc.wall ? nc.speed : 2.0 * nc.speed;
    const double f_max = hertz_max_force(c.e_star, r_star, m_star, v);
    const double d_max = hertz_max_overlap(c.e_star, r_star, m_star, v);
    const double t_c = hertz_contact_time(c.e_star, r_star, m_star, v);
    EXPECT_NEAR(f_max / nc.f_max_quoted, 1.0, 3e-3);
    EXPECT_NEAR(d_max / nc.delta_max_quoted, 1.0, 3e-3);
    EXPECT_NEAR(t_c / nc.t_c_quoted, 1.0, 3e-3);

    TwoBody sim(c, t_c / 50.0);
    ImpactRecord rec;
    a.v = {0.0, 0.0, -nc.speed};
    if (nc.wall) {
      a.x = {0.0, 0.0, nc.radius};
      rec = sim.collide(a, Wall{});
    } else {
      a.x = {0.0, 0.0, nc.radius};
      b.x = {0.0, 0.0, -nc.radius};
      b.v = {0.0, 0.0, nc.speed};
      rec = sim.collide(a, b);
    }
    ASSERT_TRUE(rec.separated);
    std::printf("C&O1-2 %s F_max=%.5g (%.5g) N delta_max=%.5g (%.5g) m t_c=%.5g (%.5g) s\n",
                nc.name, rec.fn_max, f_max, rec.delta_max, d_max, rec.t_contact, t_c);
    EXPECT_NEAR(rec.fn_max / f_max, 1.0, 1e-3);  // 0.1 %: see the header
    EXPECT_NEAR(rec.delta_max / d_max, 1.0, 1e-3);
    EXPECT_NEAR(rec.t_contact / t_c, 1.0, 1e-3);
    // e = 1: the kinetic energy comes back (velocity Verlet, dt = t_c/50: error O(dt^2)).
    EXPECT_NEAR(a.v.z / nc.speed, 1.0, 1e-3);
  }
}

TEST(HertzNormal, ObliqueFrictionlessImpactConservesEnergy) {
  // e = 1, mu = 0: no stick, so the contact is conservative; tangential velocity unchanged.
  const Material m = material(kAlOxide, 1.0, 0.0);
  const PairCoefficients c = combine(m, rigid(1.0, 0.0));
  Body a = sphere(2.5e-3, kAlOxide.density);
  const double v = 3.9, theta = 50.0 * kPi / 180.0;
  a.x = {0.0, 0.0, a.radius};
  a.v = {v * std::sin(theta), 0.0, -v * std::cos(theta)};
  const double t_c = hertz_contact_time(c.e_star, a.radius, a.mass, v * std::cos(theta));
  TwoBody sim(c, t_c / 50.0);
  ASSERT_TRUE(sim.collide(a, Wall{}).separated);
  const double ke = 0.5 * a.mass * norm2(a.v) + 0.5 * a.inertia * norm2(a.w);
  EXPECT_NEAR(ke / (0.5 * a.mass * v * v), 1.0, 1e-3);
  EXPECT_NEAR(a.v.x, v * std::sin(theta), 1e-12);
  EXPECT_EQ(norm(a.w), 0.0);
}

/// Root xi in (0, 1) of the Rayleigh equation (2 - xi^2)^4 = 16 (1 - xi^2)(1 - k xi^2),
/// xi = c_R / c_s, k = (1 - 2 nu) / (2 (1 - nu)); bisection.
double rayleigh_speed_ratio(double nu) {
  const double k = (1.0 - 2.0 * nu) / (2.0 * (1.0 - nu));
  auto f = [k](double x) {
    const double x2 = x * x;
    return std::pow(2.0 - x2, 4) - 16.0 * (1.0 - x2) * (1.0 - k * x2);
  };
  double lo = 0.5, hi = 0.999;  // f(lo) < 0 < f(hi) for 0 <= nu <= 0.5
  for (int it = 0; it < 100; ++it) {
    const double mid = 0.5 * (lo + hi);
    (f(mid) < 0.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

TEST(ContactTimes, RayleighTimeMatchesRayleighWaveAndDesignValue) {
  const double radius = 3e-3;
  for (double nu : {0.2, 0.3, 0.41}) {
    const double g = 33e6 / (2.0 * (1.0 + nu));
    const double t_exact = kPi * radius * std::sqrt(1140.0 / g) / rayleigh_speed_ratio(nu);
    EXPECT_NEAR(rayleigh_time(radius, 1140.0, g, nu) / t_exact, 1.0, 5e-3) << nu;
  }
  const Solid& p = kPaperGrain;
  const double t_r = rayleigh_time(
      radius, p.density, p.youngs_modulus / (2.0 * (1.0 + p.poisson_ratio)), p.poisson_ratio);
  EXPECT_NEAR(t_r, 9.9e-5, 0.05e-5);  // DESIGN §1, 2 digits
}

TEST(ContactTimes, HertzContactTimeMatchesIntegrationForPaperGrains) {
  // Two of the paper's grains meeting at 0.1 m/s (DESIGN §1: about 4.2e-4 s).
  const Material m = material(kPaperGrain, 1.0, 0.25);
  const PairCoefficients c = combine(m, m);
  Body a = sphere(3e-3, kPaperGrain.density), b = a;
  const double t_c = hertz_contact_time(c.e_star, 1.5e-3, 0.5 * a.mass, 0.1);
  EXPECT_NEAR(t_c, 4.2e-4, 0.05e-4);
  a.x = {0.0, 0.0, 3e-3};
  b.x = {0.0, 0.0, -3e-3};
  a.v = {0.0, 0.0, -0.05};
  b.v = {0.0, 0.0, 0.05};
  TwoBody sim(c, t_c / 50.0);
  const ImpactRecord rec = sim.collide(a, b);
  ASSERT_TRUE(rec.separated);
  std::printf("paper grains 0.1 m/s: t_c=%.4g s (integrated %.4g)\n", t_c, rec.t_contact);
  EXPECT_NEAR(rec.t_contact / t_c, 1.0, 1e-3);  // as in Chung & Ooi 1-2 (header): dt = t_c/50
  // The case-file rule dt <= t_c/5 at the fastest impact: the paper's 2e-5 s passes at 1 m/s.
  EXPECT_LT(2e-5, hertz_contact_time(c.e_star, 1.5e-3, 0.5 * a.mass, 1.0) / 5.0);
}

}  // namespace
}  // namespace ibdem::dem::test
