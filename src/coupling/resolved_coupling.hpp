#pragma once
// ResolvedCoupling: one fluid step of the resolved (immersed-boundary) coupling between the fluid
// solver and a set of rigid spheres, and the hydrodynamic force and torque on each sphere
// (paper §2.1, steps ii-vi; DESIGN §3 "Resolved coupling"; docs/theory/coupling.md).
//
// Step n -> n+1 of the fluid (dt), the spheres held at their motion (x^n, v^n, omega^n):
//   1. solid fractions alpha of every MAC face control volume (and of every cell, for the void
//      fraction) each sphere covers, normalised over the fluid's active faces so that each
//      lattice sees exactly the sphere's volume (coupling/ib/solid_fraction.hpp); where spheres
//      overlap a face their fractions are clipped to a sum of 1 (ib/direct_forcing.hpp);
//   2. internal momentum before the step, I^n = sum alpha u^n h^3 (and its moment L^n);
//   3. the fluid predictor u* (FluidSolver::step), then, in its forcing hook, direct forcing on
//      every covered face towards the rigid-body velocity (Uhlmann 2005, volume-fraction form):
//        f = alpha (u_rigid - u*) / dt,   u* += dt f;
//   4. the projection (the rest of FluidSolver::step) makes the forced field divergence-free;
//   5. force and torque on each sphere:
//      force_model = forcing (default):
//        F = -rho_f sum f h^3 + rho_f (I^{n+1} - I^n) / dt                    (Uhlmann 2005,
//        T = -rho_f sum r x f h^3 + rho_f (L^{n+1} - L^n) / dt                 eq. 21-22; the
//      second term, the rate of change of the momentum of the fluid inside the sphere, taken
//      from the fluid field itself as Kempe & Froehlich 2012, J. Comput. Phys. 231, 3663, §2.4,
//      not from the rigid-body motion, which makes the scheme stable below rho_s/rho_f = 1.2);
//      force_model = paper: F = sum alpha (-grad p + mu lap u) h^3 over the covered faces, with
//      p^{n+1/2} and u^{n+1} (the paper's eq. 6 form, CFDEM's); T likewise with r x.
// The fluid carries no gravity (its pressure is the dynamic pressure): gravity and buoyancy
// (m - rho_f V) g are the DEM's (dem/dem_system.hpp).
//
// Determinism: the fractions are computed in parallel, one list per sphere; the forcing and the
// sums run serially in sphere order, so the result does not depend on the thread count.
#include <array>
#include <cstddef>
#include <span>
#include <vector>

#include "core/vec3.hpp"
#include "coupling/coupling_options.hpp"
#include "coupling/forcing_time.hpp"
#include "coupling/ib/direct_forcing.hpp"
#include "coupling/ib/solid_fraction.hpp"
#include "fluid/fluid_solver.hpp"

namespace ibdem::coupling {

/// A sphere as the coupling sees it: its rigid-body motion and radius.
struct Body {
  RigidMotion motion;
  double radius = 0.0;  // m
};

/// Time spent in one coupled fluid step, s (wall clock).
struct CouplingTimings {
  double fractions = 0.0;  // solid fractions of all spheres
  double forcing = 0.0;    // direct forcing, internal momentum and force sums
  double fluid = 0.0;      // the fluid step itself (predictor, projection)
};

class ResolvedCoupling {
 public:
  /// The coupling drives `fluid` (kept by reference; it must outlive the coupling).
  explicit ResolvedCoupling(fluid::FluidSolver& fluid, const CouplingOptions& options = {});

  /// One fluid step (at most dt_max) with the bodies held at their current motion; returns the
  /// hydrodynamic force and torque on each body, in the bodies' order. Also fills the fluid's
  /// cell solid-fraction field (clipped to 1; the coupling owns that field: nothing else may
  /// write it).
  std::span<const ForceTorque> step(std::span<const Body> bodies, double dt_max = 1e300);

  /// Hydrodynamic force and torque of the last step.
  std::span<const ForceTorque> forces() const { return forces_; }
  const CouplingTimings& last_timings() const { return timings_; }
  const CouplingOptions& options() const { return options_; }
  fluid::FluidSolver& fluid() { return fluid_; }
  const fluid::FluidSolver& fluid() const { return fluid_; }

  /// Solid volume the fluid's face lattice c sees for body b at the last step (sum alpha h^3
  /// after normalisation and clipping), m^3.
  double face_volume(std::size_t b, int c) const;
  /// Momentum of the fluid inside body b (sum alpha u h^3 over its faces) after the last step,
  /// per unit density, m^4/s.
  Vec3 internal_momentum(std::size_t b) const;

  /// The UniformGrid of the fluid's cells (IB kernels' view of the fluid grid).
  static UniformGrid lattice_of(const grid::Grid& g);

 private:
  struct BodyData {
    std::array<SolidFractionList, 3> faces;  // fractions per face lattice
    SolidFractionList cells;                 // fractions of the cells (void fraction)
    std::array<std::vector<std::ptrdiff_t>, 3> face_index;  // linear index of each face entry
  };
  void compute_fractions(std::span<const Body> bodies);
  void clip_overlaps(std::size_t n);
  void internal_sums(std::span<const Body> bodies, std::vector<Vec3>& momentum,
                     std::vector<Vec3>& moment) const;
  void apply_forcing(std::span<const Body> bodies, double dt);
  void paper_forces(std::span<const Body> bodies);
  bool wrap(int c, int& i, int& j, int& k) const;

  fluid::FluidSolver& fluid_;
  CouplingOptions options_;
  UniformGrid cells_;
  std::vector<BodyData> data_;
  std::array<grid::Field, 3> alpha_sum_;       // sum of the fractions on each face (overlaps)
  std::vector<std::ptrdiff_t> touched_cells_;  // cells of solid_fraction() written last step
  std::vector<ForceTorque> forces_;
  std::vector<Vec3> momentum_old_, moment_old_, momentum_new_, moment_new_;
  CouplingTimings timings_;
};

}  // namespace ibdem::coupling
