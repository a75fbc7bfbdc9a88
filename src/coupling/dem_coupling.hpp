#pragma once
// The coupled time step of ibdem (paper §2.1, steps i-vii; docs/theory/coupling.md), the one
// function `ibdem run`, every validation, test and benchmark advance the grains and the fluid
// with. Per fluid step n -> n+1 of dt:
//   (i)   the grains' motion (x, v, omega)^n from the DEM, as bodies for the coupling;
//   (ii)  their solid fractions on the fluid's face lattices (ib/solid_fraction.hpp);
//   (iii) the fluid predictor u* (FluidSolver::step, AB2 + Crank-free explicit viscous term);
//   (iv)  direct forcing of u* towards the rigid-body velocity on the covered faces (Uhlmann
//         2005, J. Comput. Phys. 209, 448, volume-fraction form, with the relaxation time
//         coupling.forcing_time; ib/direct_forcing.hpp);
//   (v)   the hydrodynamic force and torque on each grain: the forcing's reaction plus the rate
//         of change of the internal fluid momentum (Uhlmann 2005 eq. 21-22; Kempe & Froehlich
//         2012, J. Comput. Phys. 231, 3663), or the paper's eq. 6 (ForceModel::paper);
//   (vi)  the projection that makes the forced field divergence-free;
//   (vii) the DEM phase: the force and torque held on the grains over `substeps` DEM steps of
//         dt/substeps (contacts, gravity, buoyancy -rho_f V g), each DEM step wrapped by the
//         hooks of DemPhaseHooks (e.g. `ibdem run` inserts grains before and removes those that
//         left the pipe after each DEM step).
// Steps ii-vi are ResolvedCoupling::step (resolved_coupling.hpp); this file holds (i), (vii)
// and the step that composes them. The DEM alone (coupling.mode = "none") runs dem_phase.
#include <functional>
#include <span>
#include <vector>

#include "coupling/resolved_coupling.hpp"
#include "dem/dem_system.hpp"

namespace ibdem::coupling {

/// The grains of `p` as bodies, in storage order (out is reused).
void bodies_from(const dem::Particles& p, std::vector<Body>& out);

/// Hold the force and torque f[i] on grain i (storage order as bodies_from): the DEM adds its
/// external force to contacts, gravity and buoyancy at every sub-step until the next call.
void hold_forces(std::span<const ForceTorque> f, dem::Particles& p);

/// What the DEM phase does around each DEM step besides the step itself (either may be empty).
struct DemPhaseHooks {
  // Each is called with the DEM and the DEM step h (s).
  std::function<void(dem::DemSystem&, double)> before_step;  // e.g. insert the grains due
  std::function<void(dem::DemSystem&, double)> after_step;   // e.g. remove the grains that left
};

/// Step (vii) alone: `substeps` DEM steps of dt / substeps, each wrapped by the hooks; then the
/// DEM clock is set to t_end (removing the round-off of the sum of the sub-steps).
void dem_phase(dem::DemSystem& dem, double dt, int substeps, double t_end,
               const DemPhaseHooks& hooks = {});

/// Time spent in one coupled step, s (wall clock).
struct CoupledStepTimings {
  CouplingTimings coupling;  // fractions, forcing, fluid
  double dem = 0.0;          // the DEM phase
};

/// One coupled step, (i)-(vii): the fluid step with the grains held at their current motion
/// (at most dt_max), the hydrodynamic forces held on the grains, then the DEM phase of
/// `substeps` DEM steps with the hooks, so that the DEM clock lands on the fluid's. The DEM
/// clock must equal the fluid's at the start. Returns the fluid step taken (s).
double advance_coupled(ResolvedCoupling& coupling, dem::DemSystem& dem, int substeps,
                       std::vector<Body>& scratch, CoupledStepTimings* timings = nullptr,
                       double dt_max = 1e300, const DemPhaseHooks& hooks = {});

}  // namespace ibdem::coupling
