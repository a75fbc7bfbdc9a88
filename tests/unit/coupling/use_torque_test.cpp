// CouplingOptions::use_torque (coupling_options.hpp; issue 16, switch b1): cfdemSolverIB's
// ShirgaonkarIB hands the DEM no hydrodynamic torque. Oracles, each exact:
//  - a sphere spinning in place (prescribed omega, v = 0) in water at rest feels a torque
//    against its spin with the switch on (nonzero, opposite to omega);
//  - with the switch off the torque is exactly zero at every step, and the force and the fluid
//    are bit-identical to the run with the switch on (the torque is dropped, nothing else);
//  - through the coupled step (advance_coupled), the DEM's external torque is zero off.
#include <gtest/gtest.h>

#include <vector>

#include "coupling/dem_coupling.hpp"
#include "coupling/resolved_coupling.hpp"

using namespace ibdem;
using namespace ibdem::coupling;

namespace {

constexpr double kH = 1e-3, kR = 3e-3, kDt = 1e-3;

fluid::FluidConfig water() {
  fluid::FluidConfig cfg;
  cfg.density = 1000.0;
  cfg.viscosity = 1e-3;
  cfg.dt = kDt;
  cfg.poisson_rel_tol = 1e-12;
  return cfg;
}

grid::Grid box() {
  return grid::Grid({0.0, 0.0, 0.0}, kH, {16, 16, 16}, grid::all_faces(grid::BoxFaceKind::kWall));
}

struct SpinRun {
  std::vector<ForceTorque> f;  // per step
  std::vector<double> u;       // the fluid's x velocity after the last step
};

SpinRun spin(bool use_torque, int steps) {
  fluid::FluidSolver fluid(box(), {}, water());
  CouplingOptions opt;
  opt.use_torque = use_torque;
  ResolvedCoupling coupling(fluid, opt);
  const Vec3 omega{3.0, -2.0, 10.0};  // rad/s
  const std::vector<Body> bodies{{{{0.0081, 0.0077, 0.0083}, {}, omega}, kR}};
  SpinRun r;
  for (int n = 0; n < steps; ++n) r.f.push_back(coupling.step(bodies)[0]);
  const grid::Field& u = fluid.u(0);
  r.u.assign(u.data(), u.data() + u.size());
  return r;
}

}  // namespace

TEST(UseTorque, SpinningSphereFeelsATorqueWithTheSwitchOn) {
  const SpinRun on = spin(true, 4);
  const Vec3 omega{3.0, -2.0, 10.0};
  for (const ForceTorque& f : on.f) {
    EXPECT_GT(norm(f.torque), 1e-9);     // ~ 8 pi mu r^3 omega = 7e-9 N m at steady state
    EXPECT_LT(dot(f.torque, omega), 0);  // against the spin
  }
}

TEST(UseTorque, OffHandsZeroTorqueAndTheSameForceBitForBit) {
  const SpinRun on = spin(true, 4), off = spin(false, 4);
  ASSERT_EQ(on.f.size(), off.f.size());
  for (std::size_t n = 0; n < on.f.size(); ++n) {
    EXPECT_EQ(off.f[n].torque.x, 0.0);
    EXPECT_EQ(off.f[n].torque.y, 0.0);
    EXPECT_EQ(off.f[n].torque.z, 0.0);
    EXPECT_EQ(off.f[n].force.x, on.f[n].force.x);
    EXPECT_EQ(off.f[n].force.y, on.f[n].force.y);
    EXPECT_EQ(off.f[n].force.z, on.f[n].force.z);
  }
  EXPECT_EQ(on.u, off.u);  // the fluid is the same: only the torque handed over changes
}

TEST(UseTorque, CoupledStepGivesTheDemZeroExternalTorqueWhenOff) {
  for (const bool use : {true, false}) {
    fluid::FluidSolver fluid(box(), {}, water());
    CouplingOptions opt;
    opt.use_torque = use;
    ResolvedCoupling coupling(fluid, opt);
    dem::ParticleConfig pc;
    dem::EngineConfig ec;
    ec.gravity = {};
    dem::DemSystem d(pc, dem::Material{}, dem::ContactConfig{}, ec);
    dem::GrainInit g;
    g.x = {0.0081, 0.0077, 0.0083};
    g.omega = {0.0, 0.0, 10.0};
    g.radius = kR;
    g.motion = dem::Motion::prescribed;
    d.add_grain(g);
    std::vector<Body> scratch;
    advance_coupled(coupling, d, 2, scratch);
    const Vec3 t = d.particles().external_torque[0];
    if (use) {
      EXPECT_LT(t.z, -1e-9);
    } else {
      EXPECT_EQ(t.x, 0.0);
      EXPECT_EQ(t.y, 0.0);
      EXPECT_EQ(t.z, 0.0);
    }
  }
}
