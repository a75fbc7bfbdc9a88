#pragma once
// The checkpoint of a run: every piece of state the next steps depend on, as sections of one
// archive (io/checkpoint/archive.hpp): the time loop's counters, the DEM (clock, every per-grain
// array, the pair and wall springs, the neighbour-list reference positions), the insertion
// sequence and RNG, the fluid (velocity, pressure, AB2 history, clocks), its time averages and
// the wall-wear sums. Written and read here alone, so that a round trip can be tested without a
// time loop (tests/unit/app/run_checkpoint_test.cpp); Simulation decides when and checks that a
// restart's case may continue it.
#include <cstdint>

#include "app/fluid_fields.hpp"
#include "app/run_outputs.hpp"
#include "dem/dem_system.hpp"
#include "dem/insertion/inserter.hpp"
#include "dem/wall_wear.hpp"
#include "fluid/fluid_solver.hpp"
#include "io/checkpoint/archive.hpp"

namespace ibdem::app {

/// What the time loop counts besides the physics objects.
struct RunCounters {
  std::uint64_t fluid_step = 0;  // fluid steps taken: t = fluid_step * time.fluid_step
  std::uint64_t exited_outlet = 0, exited_inlet = 0;
  RunOutputs::FluidStepStats stats;  // the last fluid step's solver figures
};

/// The objects of a run a checkpoint holds (null: not part of this run).
struct RunParts {
  dem::DemSystem& dem;
  dem::Inserter* inserter = nullptr;
  fluid::FluidSolver* fluid = nullptr;
  FluidAverages* averages = nullptr;  // with the fluid
  dem::WallWear* wear = nullptr;
};

/// The archive sections of the fluid velocity (read by initial.from to resample it).
inline const char* const kFluidU[3] = {"fluid.u0", "fluid.u1", "fluid.u2"};

/// Write every section of the run's state into `ar` (the caller commits it).
void write_run_state(io::ArchiveWriter& ar, const RunCounters& n, const RunParts& p);
/// The DEM state and the insertion sequence (a restart, and initial.from).
void read_grains(const io::ArchiveReader& ar, dem::DemSystem& dem, dem::Inserter* inserter);
/// A restart's state: the counters, the grains, the insertion, the fluid and its averages, the
/// wall-wear sums. Returns false if the run has wall-wear sums but the archive holds none
/// (written before they existed): they then start from zero.
bool read_run_state(const io::ArchiveReader& ar, RunCounters& n, const RunParts& p);

}  // namespace ibdem::app
