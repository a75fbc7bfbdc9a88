// Stability of the resolved coupling for one free sphere (issue "Resolved coupling": spheres of
// rho_s/rho_f = 1.14, 1.0 and 0.5 settle, stay or rise without blowing up). A 6 mm sphere at
// 6 cells per diameter in a closed 16 x 16 x 40 mm box of water, released from rest.
// Oracles:
//  - direction: rho_s/rho_f = 1.14 sinks, 0.5 rises, 1.0 stays at rest to round-off (its net
//    weight (m - rho_f V) g is exactly 0 since mass and buoyancy use the one volume V, and fluid
//    at rest exerts no force: 1e-12 m/s);
//  - no blow-up: the speed stays below the Stokes-free bound of an unbounded sphere falling in
//    vacuum with its net weight, sqrt(2 |1 - rho_f/rho_s| g dz) (energy: the fluid only takes),
//    and the velocity history is smooth: an explicit coupling that is unstable at low density
//    ratios (Uhlmann 2005 below ~1.2) oscillates from step to step, which shows as second
//    differences of v comparable to its first differences; here they must stay below 1/2 of them
//    once the start-up transient (first 10 steps) is over;
//  - early acceleration: over the first steps the sphere accelerates at most at the net-weight
//    acceleration of a sphere without added mass, (rho_s - rho_f)/rho_s g, and at least at that
//    with added mass 1/2 of the displaced fluid, (rho_s - rho_f)/(rho_s + rho_f/2) g, times 0.5
//    (the drag of the first 10 ms and the box walls slow it further; the bound is loose).
// Would catch: a coupling that is unstable at low density ratios (the internal-fluid term taken
// from the rigid body rather than from the fluid, or with the wrong sign), a net weight that is not
// exactly zero at rho_s = rho_f (mass and buoyancy from different volumes), and a hydrodynamic
// force of the wrong sign or far too large (the acceleration bounds).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "coupling/dem_coupling.hpp"

using namespace ibdem;

namespace {

constexpr double kH = 1e-3, kD = 6e-3, kRhoF = 1000.0, kG = 9.81;

struct History {
  std::vector<double> z, w;  // centre height and vertical velocity after each fluid step
};

History release(double rho_s, int steps) {
  const std::array<int, 3> n{16, 16, 40};
  grid::Grid g({0.0, 0.0, 0.0}, kH, n, grid::all_faces(grid::BoxFaceKind::kWall));
  fluid::FluidConfig cfg;
  cfg.density = kRhoF;
  cfg.viscosity = 1e-3;
  cfg.dt = 1e-3;
  fluid::FluidSolver fluid(g, {}, cfg);
  coupling::ResolvedCoupling coupling(fluid);

  dem::ParticleConfig particle;
  particle.diameter = kD;
  particle.density = rho_s;
  dem::EngineConfig engine;
  engine.fluid_density = kRhoF;
  const Vec3 hi = g.upper();
  std::vector<geometry::Plane> planes{{{0, 0, 0}, {1, 0, 0}}, {{hi.x, 0, 0}, {-1, 0, 0}},
                                      {{0, 0, 0}, {0, 1, 0}}, {{0, hi.y, 0}, {0, -1, 0}},
                                      {{0, 0, 0}, {0, 0, 1}}, {{0, 0, hi.z}, {0, 0, -1}}};
  dem::DemSystem dem(particle, particle.material, {}, engine, std::nullopt, planes);
  dem.add_grain({{0.0081, 0.0079, 0.020}, {}, {}, 0.0, 0.0, -1});
  std::vector<coupling::Body> scratch;
  History h;
  for (int s = 0; s < steps; ++s) {
    coupling::advance_coupled(coupling, dem, 20, scratch);
    h.z.push_back(dem.particles().x[0].z);
    h.w.push_back(dem.particles().v[0].z);
  }
  return h;
}

void expect_stable(const History& h, double rho_s) {
  const double gp = std::abs(rho_s - kRhoF) / rho_s * kG;
  double d1 = 0.0, d2 = 0.0;
  for (std::size_t n = 0; n < h.w.size(); ++n) {
    ASSERT_TRUE(std::isfinite(h.w[n])) << n;
    const double dz = std::abs(h.z[n] - h.z[0]) + 1e-4;
    EXPECT_LT(std::abs(h.w[n]), std::sqrt(2.0 * gp * dz) + 1e-3) << "step " << n;
    if (n >= 12) {
      d1 = std::max(d1, std::abs(h.w[n] - h.w[n - 1]));
      d2 = std::max(d2, std::abs(h.w[n] - 2.0 * h.w[n - 1] + h.w[n - 2]));
    }
  }
  EXPECT_LT(d2, 0.5 * d1);
}

}  // namespace

TEST(CouplingStability, HeavySphereSinksSmoothly) {
  const double rho_s = 1140.0;
  const History h = release(rho_s, 120);
  expect_stable(h, rho_s);
  EXPECT_LT(h.w.back(), -0.01);
  EXPECT_LT(h.z.back(), h.z.front());
  const double a10 = -h.w[9] / 0.010;
  EXPECT_LT(a10, (rho_s - kRhoF) / rho_s * kG);
  EXPECT_GT(a10, 0.5 * (rho_s - kRhoF) / (rho_s + 0.5 * kRhoF) * kG);
}

TEST(CouplingStability, NeutralSphereStays) {
  const History h = release(kRhoF, 40);
  for (double w : h.w) EXPECT_LT(std::abs(w), 1e-12);
}

TEST(CouplingStability, LightSphereRisesSmoothly) {
  const double rho_s = 500.0;
  const History h = release(rho_s, 120);
  expect_stable(h, rho_s);
  EXPECT_GT(h.w.back(), 0.01);
  EXPECT_GT(h.z.back(), h.z.front());
  const double a10 = h.w[9] / 0.010;
  EXPECT_LT(a10, (kRhoF - rho_s) / rho_s * kG);
  EXPECT_GT(a10, 0.5 * (kRhoF - rho_s) / (rho_s + 0.5 * kRhoF) * kG);
}
