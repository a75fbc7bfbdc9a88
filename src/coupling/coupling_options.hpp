#pragma once
// CouplingOptions: the settings of the resolved coupling (resolved_coupling.hpp), owned here
// with their defaults; the case file's [coupling] keys read into them (io/config/case.hpp).
#include "coupling/forcing_time.hpp"
#include "coupling/ib/solid_fraction.hpp"

namespace ibdem::coupling {

/// How the force and torque on a sphere are evaluated (resolved_coupling.hpp, step 5).
enum class ForceModel {
  forcing,  // reaction to the direct forcing plus the internal-fluid term (default)
  paper,    // sum alpha (-grad p + mu lap u) h^3 over the covered faces (paper eq. 6, CFDEM)
};

struct CouplingOptions {
  ForceModel force_model = ForceModel::forcing;
  /// Include the rate of change of the internal fluid momentum (forcing model only). Off: the
  /// forcing reaction alone (Uhlmann's form without the rigid-body correction): for tests.
  bool internal_fluid = true;
  /// Relaxation time tau0 of the forcing on partially covered faces, s (ib/direct_forcing.hpp,
  /// forcing_weight): 0 = the volume-fraction forcing, whose effective sphere depends on dt;
  /// > 0 = the same forcing made independent of dt (equal to it at dt = tau0). The default is
  /// the product's (kDefaultForcingTime, the paper's step), so that tests, drivers and the
  /// program all run the forcing users run unless they ask for the plain form.
  double forcing_time = kDefaultForcingTime;
  /// Hand the DEM the hydrodynamic torque. Off: every sphere gets zero torque (the force is
  /// unchanged, bit for bit), as cfdemSolverIB does: ShirgaonkarIB::setForce
  /// (CFDEMcoupling-PUBLIC src/lagrangian/cfdemParticle/subModels/forceModel/ShirgaonkarIB/
  /// ShirgaonkarIB.C, read, not copied) passes the summed drag and `vector::zero` as the torque
  /// to partToArray; the issue's `useTorque` switch, where a version has it, is off unless set,
  /// and the paper's tutorials do not set it. Issue 16, switch (b1).
  bool use_torque = true;
  SolidFractionOptions fractions;
};

}  // namespace ibdem::coupling
