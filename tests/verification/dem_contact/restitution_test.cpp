// Chung & Ooi (2011) test 3: damped normal impact of a sphere on a rigid plane (R = 2.5 mm,
// v = 3.9 m/s; Al oxide and cast iron), e_in = 0.2 ... 1.0 (e = 0 is excluded: ln 0).
// Oracles: without force clipping the LIGGGHTS Hertz damping returns exactly e_in at any speed;
// with `limitForce on` it returns the tabulated values 0.325 ... 0.902 (ODE integration of the
// same law, literature §5.2); the damped contact at e = 0.5 lasts 1.09 x the elastic Hertz time
// (same source, 3 digits). Tolerances: 0.01 on e (project rule, literature §5.3); 0.01 on the
// time ratio (its quoted rounding 0.005 plus the dt = t_c/50 discretisation).
// Would catch: a wrong normal damping (coefficient, sign, the beta(e) relation or the sqrt(Sn m*)
// scaling: e must come back at every speed), and a limitForce clip applied where it is off or
// missing where it is on.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "dem/contact/contact_times.hpp"
#include "materials.hpp"
#include "two_body.hpp"

namespace ibdem::dem::test {
namespace {

struct Outcome {
  double e_out;
  double t_contact;
  double t_elastic;
};

Outcome impact(const Solid& s, double e_in, bool limit_force) {
  const Material m = material(s, e_in, 0.0);
  const PairCoefficients c = combine(m, rigid(1.0, 0.0), TangentialCap::liggghts, limit_force);
  Body a = sphere(2.5e-3, s.density);
  const double v = 3.9;
  a.x = {0.0, 0.0, a.radius};
  a.v = {0.0, 0.0, -v};
  const double t_c = hertz_contact_time(c.e_star, a.radius, a.mass, v);
  TwoBody sim(c, t_c / 50.0);
  const ImpactRecord rec = sim.collide(a, Wall{});
  EXPECT_TRUE(rec.separated);
  return {a.v.z / v, rec.t_contact, t_c};
}

TEST(HertzRestitution, ChungOoiTest3ReturnsInputRestitution) {
  for (const Solid& s : {kAlOxide, kCastIron}) {
    for (int k = 2; k <= 10; ++k) {
      const double e_in = 0.1 * k;
      const Outcome o = impact(s, e_in, false);
      EXPECT_NEAR(o.e_out, e_in, 0.01) << "E = " << s.youngs_modulus << ", e_in = " << e_in;
      std::printf("C&O3 E=%.0f GPa e_in=%.1f e_out=%.4f t/t_el=%.4f\n", s.youngs_modulus * 1e-9,
                  e_in, o.e_out, o.t_contact / o.t_elastic);
    }
  }
}

TEST(HertzRestitution, LimitForceRaisesRestitutionAsTabulated) {
  // e_real of LIGGGHTS hertz with limitForce on, e_in = 0.2 ... 0.9 (literature §5.2).
  constexpr double kTable[] = {0.325, 0.397, 0.472, 0.550, 0.632, 0.718, 0.808, 0.902};
  for (const Solid& s : {kAlOxide, kCastIron}) {
    for (int k = 2; k <= 9; ++k) {
      const Outcome o = impact(s, 0.1 * k, true);
      EXPECT_NEAR(o.e_out, kTable[k - 2], 0.01) << "e_in = " << 0.1 * k;
      std::printf("C&O3 limitForce E=%.0f GPa e_in=%.1f e_out=%.4f\n", s.youngs_modulus * 1e-9,
                  0.1 * k, o.e_out);
    }
  }
}

TEST(HertzRestitution, DampedContactLastsLongerThanElastic) {
  for (const Solid& s : {kAlOxide, kCastIron}) {
    const Outcome o = impact(s, 0.5, false);
    EXPECT_NEAR(o.t_contact / o.t_elastic, 1.09, 0.01);
    EXPECT_NEAR(impact(s, 1.0, false).t_contact / o.t_elastic, 1.0, 0.01);
  }
}

}  // namespace
}  // namespace ibdem::dem::test
