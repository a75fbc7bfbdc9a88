#pragma once
// Configuration of the DEM engine: the [particles], [wall], [contact], [dem] and [insertion]
// tables of a case file (docs/case-file.md). Plain data with the paper's values as defaults
// (Table 4); io/config fills and validates them, the DEM only reads them.
#include <cstdint>
#include <limits>
#include <optional>

#include "core/vec3.hpp"
#include "dem/contact/hertz_mindlin.hpp"
#include "dem/contact/rolling_friction.hpp"

namespace ibdem::dem {

/// [particles]: one species of spheres.
struct ParticleConfig {
  double diameter = 0.006;  // m
  double density = 1140.0;  // kg/m3
  Material material{};      // E = 33 MPa, nu = 0.41, e = 0.5, mu = 0.25
};

/// [contact]: options of the Hertz-Mindlin law (DESIGN §1).
struct ContactConfig {
  TangentialCap tangential_cap = TangentialCap::liggghts;
  bool limit_force = false;       // clip Fn >= 0 (LIGGGHTS limitForce)
  double max_impact_speed = 1.0;  // m/s: the fastest impact the DEM step must resolve (check)
  /// Rolling resistance (dem/contact/rolling_friction.hpp), grain-grain and grain-wall (pipe and
  /// planes): coefficient mu_r (0 = off, the paper's and the default) and the model.
  double rolling_friction = 0.0;
  RollingModel rolling_model = RollingModel::cdt;
};

/// [dem]: engine settings.
struct EngineConfig {
  double skin = 0.0006;           // Verlet skin, m (LIGGGHTS peer: 0.6 mm = d/10)
  Vec3 gravity{0.0, 0.0, -9.81};  // m/s2
  double fluid_density = 1000.0;  // kg/m3, for the buoyancy -rho_f V g on each grain
};

/// [insertion]: grains enter in a slab of the pipe next to the inlet at a steady rate.
struct InsertionConfig {
  double rate = 50.0;                                         // grains per second (Gamma)
  std::uint64_t seed = 1;                                     // random seed
  double region_start = 0.0;                                  // m of centreline from the inlet
  double region_length = 0.0254;                              // m of centreline
  double start_time = 0.0;                                    // s
  double end_time = std::numeric_limits<double>::infinity();  // s
  std::optional<double> speed;  // m/s along the axis; unset: the inlet water velocity
  int attempts = 200;           // random tries per grain before it is counted as not inserted
};

}  // namespace ibdem::dem
