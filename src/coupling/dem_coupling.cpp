// The DEM side of the resolved coupling (dem_coupling.hpp).
#include "coupling/dem_coupling.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

#include "core/error.hpp"

namespace ibdem::coupling {

void bodies_from(const dem::Particles& p, std::vector<Body>& out) {
  out.resize(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) out[i] = {{p.x[i], p.v[i], p.omega[i]}, p.radius[i]};
}

void hold_forces(std::span<const ForceTorque> f, dem::Particles& p) {
  if (f.size() != p.size()) throw Error("hold_forces: one force per grain is needed");
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.external_force[i] = f[i].force;
    p.external_torque[i] = f[i].torque;
  }
}

void dem_phase(dem::DemSystem& dem, double dt, int substeps, double t_end,
               const DemPhaseHooks& hooks) {
  if (substeps < 1) throw Error("dem_phase: substeps must be >= 1");
  const double h = dt / substeps;
  for (int s = 0; s < substeps; ++s) {
    if (hooks.before_step) hooks.before_step(dem, h);
    dem.step(h);
    if (hooks.after_step) hooks.after_step(dem, h);
  }
  dem.set_time(t_end);
}

double advance_coupled(ResolvedCoupling& coupling, dem::DemSystem& dem, int substeps,
                       std::vector<Body>& scratch, CoupledStepTimings* timings, double dt_max,
                       const DemPhaseHooks& hooks) {
  if (substeps < 1) throw Error("advance_coupled: substeps must be >= 1");
  // (i) the grains as bodies; (ii)-(vi) the coupled fluid step and the force on each grain.
  bodies_from(dem.particles(), scratch);
  const std::span<const ForceTorque> f = coupling.step(scratch, dt_max);
  hold_forces(f, dem.particles());
  const double dt = coupling.fluid().last_report().dt;
  const double t_end = coupling.fluid().time();
  if (std::abs(dem.time() - (t_end - dt)) > 1e-9 * std::max(1.0, t_end))
    throw Error("advance_coupled: the DEM clock (" + std::to_string(dem.time()) +
                " s) is not the fluid's (" + std::to_string(t_end - dt) + " s)");
  // (vii) the DEM phase with the force held.
  const auto t0 = std::chrono::steady_clock::now();
  dem_phase(dem, dt, substeps, t_end, hooks);
  if (timings) {
    timings->coupling = coupling.last_timings();
    timings->dem = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  return dt;
}

}  // namespace ibdem::coupling
