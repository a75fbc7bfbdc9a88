#pragma once
// Preflight: everything decided about a case before a run creates anything. `ibdem check` prints
// it and `ibdem run` calls it first, so the two never disagree (each rule is stated once: the
// case's own rules in io::validate, the machine's and the files' here):
//   1. io::validate: every key and the rules between them (io/config/case_validation.cpp);
//   2. the resources: the memory the run will need, estimated without allocating it, against
//      the memory this process may use (refused with both numbers if above);
//   3. the start state: initial.from resolved and checked (app/start_source.hpp);
//   4. the stability range: warnings where the case lies outside the range in which the fluid
//      step and the coupling were measured stable (docs/validation/stability.md), each naming
//      the option that helps.
#include <optional>
#include <string>
#include <vector>

#include "app/start_source.hpp"
#include "io/config/case.hpp"

namespace ibdem::app {

/// Sizes and costs of a case, estimated from the case alone (no grid or mask is allocated).
struct Estimate {
  double box_cells = 0.0;       // cells of the fluid grid's box (padded as the solver pads it)
  double solver_entries = 0.0;  // entries of one box-sized array, ghosts included
  double fluid_cells = 0.0;     // pipe volume / h^3
  double grains = 0.0;          // grains in the pipe ~ Gamma min(L/U, insertion window)
  double memory_fluid = 0.0;    // bytes (0 if the fluid is not solved)
  double memory_grains = 0.0;   // bytes
  double memory_total() const { return memory_fluid + memory_grains; }
  double fluid_steps = 0.0, dem_steps = 0.0;
  double run_time_fluid = 0.0, run_time_dem = 0.0;  // s on the 2-core reference machine
};

/// The bytes and seconds per unit behind Estimate (measured; docs/performance.md).
struct EstimateRates {
  static constexpr double bytes_per_solver_entry =
      250.0;  // FluidSolver as built: ~23 double
              // arrays over the whole box, ghosts included (u, N, N_old, forcing: 12; p, phi, rhs,
              // solid fraction; 4 CG vectors; multigrid x, b, r over all levels), its masks, and
              // the copy of 8 of them a checkpoint makes (peak; 233 MB measured for
              // cases/elbow_fluid.toml)
  static constexpr double bytes_per_averaged_cell = 40.0;  // time averages: u (3), p, fraction
  static constexpr double bytes_per_grain = 600.0;         // state (~20 doubles) + ~10 contact
                                                           // histories of 32 B + neighbour entries
  static constexpr double seconds_per_cell_update = 5e-7;  // one fluid step of one fluid cell,
                                                           // Poisson solve included
  static constexpr double seconds_per_particle_step = 1e-6;  // one DEM step of one grain
};

/// `placed_grains`: the grains the case places at the start (initial_grains).
Estimate estimate(const io::Case& c, double placed_grains = 0.0);

/// The memory this process may use, bytes, and where that figure comes from: the smallest of
/// MemAvailable (/proc/meminfo), the cgroup's memory.max less memory.current (a batch job's or a
/// container's limit), and IBDEM_MEMORY_LIMIT (bytes) if set; +inf if none can be read.
struct MemoryLimit {
  double bytes = 0.0;
  std::string source;
};
MemoryLimit available_memory();

struct PreflightReport {
  Estimate estimate;
  MemoryLimit memory;
  std::vector<std::string> warnings;  // outside the measured stability range, each with a remedy
  std::optional<StartSource> start;   // initial.from, read and checked: the run starts from it
  std::size_t initial_grains = 0;     // grains the case places at t = 0 (app/initial_grains.hpp)
};

/// Steps 1-4 above. Throws InputError for a rule of the case or of initial.from, ResourceError
/// (core/error.hpp) when the estimated memory exceeds the available memory.
PreflightReport preflight(const io::Case& c);

/// Step 4 alone: the warnings for a validated case.
std::vector<std::string> stability_warnings(const io::Case& c);

}  // namespace ibdem::app
