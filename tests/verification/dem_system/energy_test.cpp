// Energy conservation of the integrator and the contact law: 50 grains (radii 2.4-3.6 mm) with
// random velocities in a closed box of six plane walls, e = 1 (no damping), mu = 0 (no
// tangential force), no gravity. Oracle: the total energy E = kinetic + elastic is constant,
// with the Hertz elastic energy (8/15) E* sqrt(R*) delta^(5/2) of each contact (the integral of
// Fn = (4/3) E* sqrt(R*) delta^(3/2); Johnson, Contact Mechanics (1985), §4.2). Tolerance 1e-4
// relative over hundreds of collisions (the brief's figure): velocity Verlet is second order;
// each collision leaves an energy error O((dt/t_c)^2) that does not accumulate systematically
// (measured: 1.1e-3, 3.3e-4, 6.8e-5, 2.8e-5 at dt = 20, 10, 5, 2.5 us over 0.2 s, i.e. second
// order). dt = 4 us resolves the Hertz contact time t_c ~ 3.4e-4 s at these speeds with ~85
// steps, giving ~4e-5; a first-order integrator or an inconsistent force/torque pairing drifts
// far past 1e-4 within a few collisions.
// Would catch: an integrator below second order, an elastic force that is not the gradient of the
// Hertz energy (exponent or constant), a pair or wall force not applied equal and opposite, and any
// spurious dissipation or source of energy.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/rng.hpp"
#include "dem/dem_system.hpp"

using namespace ibdem;
using namespace ibdem::dem;

namespace {

double total_energy(const DemSystem& dem) {
  double e = dem.kinetic_energy();
  const Particles& p = dem.particles();
  for (const ContactInfo& c : dem.contacts()) {
    double r_star = p.radius[c.i];
    double e_star = dem.wall_coefficients().e_star;
    if (c.kind == ContactKind::grain_grain) {
      r_star = p.radius[c.i] * p.radius[c.j] / (p.radius[c.i] + p.radius[c.j]);
      e_star = dem.pair_coefficients().e_star;
    }
    e += 8.0 / 15.0 * e_star * std::sqrt(r_star) * std::pow(c.overlap, 2.5);
  }
  return e;
}

}  // namespace

TEST(DemEnergy, ConservedForElasticFrictionlessGrainsInABox) {
  const double len = 0.03;
  ParticleConfig pc;
  pc.material.restitution = 1.0;
  pc.material.friction = 0.0;
  Material wall = pc.material;
  EngineConfig eng;
  eng.gravity = {0, 0, 0};
  eng.fluid_density = 0.0;
  std::vector<geometry::Plane> planes{{{0, 0, 0}, {1, 0, 0}}, {{len, 0, 0}, {-1, 0, 0}},
                                      {{0, 0, 0}, {0, 1, 0}}, {{0, len, 0}, {0, -1, 0}},
                                      {{0, 0, 0}, {0, 0, 1}}, {{0, 0, len}, {0, 0, -1}}};
  DemSystem dem(pc, wall, ContactConfig{}, eng, std::nullopt, planes);
  ASSERT_EQ(dem.pair_coefficients().beta, 0.0);

  // Random non-overlapping positions.
  Rng rng(5);
  std::vector<Vec3> xs;
  std::vector<double> rs;
  while (xs.size() < 50) {
    const double r = rng.uniform(0.0024, 0.0036);
    const Vec3 x{rng.uniform(r, len - r), rng.uniform(r, len - r), rng.uniform(r, len - r)};
    bool free = true;
    for (std::size_t k = 0; k < xs.size(); ++k) free = free && norm(x - xs[k]) > r + rs[k];
    if (!free) continue;
    xs.push_back(x);
    rs.push_back(r);
    GrainInit g;
    g.x = x;
    g.radius = r;
    g.v = {rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3)};
    dem.add_grain(g);
  }
  const double dt = 4e-6;
  const double e0 = total_energy(dem);
  double max_err = 0.0;
  std::size_t contacts_seen = 0;
  for (int s = 0; s < 50000; ++s) {
    dem.step(dt);
    if (s % 25 == 0) {
      const double e = total_energy(dem);
      max_err = std::max(max_err, std::abs(e - e0) / e0);
      contacts_seen += dem.contact_counts().grain_grain;
    }
  }
  // Many collisions happened (contact samples, every 25 steps, of pairs lasting ~85 steps).
  EXPECT_GT(contacts_seen, 300u);
  EXPECT_LT(max_err, 1e-4);
}
