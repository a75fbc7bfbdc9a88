#pragma once
// Simulation: the time loop of `ibdem run`. Per fluid step of dt_f:
//   1. coupling.mode = "fluid": one FluidSolver step of dt_f ("fixed"), or sub-steps that land
//      on t + dt_f ("adaptive"); coupling.mode = "resolved": each of those (sub-)steps is the
//      coupled step coupling::advance_coupled (coupling/dem_coupling.hpp, paper §2.1 i-vii),
//      whose DEM phase inserts the grains due before and removes the grains that left after
//      each DEM step (its hooks); then one sample of the time averages;
//   2. coupling.mode = "none": the DEM phase alone (coupling::dem_phase, the same hooks) under
//      gravity and buoyancy (DESIGN §1);
//   3. every output.every: one row of series.csv, particles and contacts as VTK (+ .pvd series),
//      a LAMMPS dump frame; every output.fluid_every: the fluid as VTK images (whole box, plane
//      y = 0, time averages); every output.checkpoint_every: a checkpoint
// Time is counted in whole fluid steps (t = n dt_f), so output and checkpoint instants are exact
// and a restarted run takes exactly the steps the uninterrupted run takes.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/fluid_fields.hpp"
#include "app/grain_traces.hpp"
#include "app/run_checkpoint.hpp"
#include "app/run_domain.hpp"
#include "app/run_outputs.hpp"
#include "app/start_source.hpp"
#include "app/stop_conditions.hpp"
#include "core/log.hpp"
#include "coupling/dem_coupling.hpp"
#include "dem/dem_system.hpp"
#include "dem/insertion/inserter.hpp"
#include "dem/wall_wear.hpp"
#include "fluid/fluid_solver.hpp"
#include "fluid/pipe_grid.hpp"
#include "io/checkpoint/archive.hpp"
#include "io/config/case.hpp"
#include "io/series/csv_series.hpp"
#include "io/vtk/pvd_series.hpp"

namespace ibdem::app {

class Simulation {
 public:
  /// A fresh run writing into `out` (created). `c` must be validated.
  Simulation(const io::Case& c, std::filesystem::path out, Log& log);
  ~Simulation();

  /// Continue from a checkpoint (state.bin) of a run of the same case.
  void restore(const std::filesystem::path& state_file);

  /// A fresh run that starts from another run's checkpoint (the case key initial.from, resolved
  /// and checked by resolve_start_source, app/start_source.hpp): at that checkpoint's time, with
  /// its grains (positions, velocities, contact histories), the insertion sequence where it
  /// stopped, and its fluid velocity resampled onto this run's grid (fluid/resample.hpp;
  /// pressure and the explicit-term history start afresh, the first projection makes the field
  /// divergence-free). Exits are counted from this run's start.
  void start_from(const StartSource& from);

  /// Advance to time.end, or until a [stop] condition holds at an output instant (then the
  /// run ends as at time.end: last outputs and checkpoint, reason in the log), or until a stop
  /// is requested. A fresh run first places the case's initial grains and fluid velocity.
  /// Returns false if stopped early by request_stop().
  bool run();
  /// Why the run ended before time.end by a [stop] condition ("" if it did not).
  const std::string& stop_reason() const { return stop_reason_; }

  /// Ask run() to write a checkpoint and return at the end of the current fluid step
  /// (async-signal-safe: only sets a flag).
  static void request_stop();

  double time() const;
  /// Fluid steps taken since t = 0 (t = fluid_step() * time.fluid_step).
  std::uint64_t fluid_step() const { return fluid_step_; }
  const dem::DemSystem& dem() const { return *dem_; }
  /// The fluid solver (coupling.mode "fluid"), or nullptr.
  const fluid::FluidSolver* fluid() const { return fluid_.get(); }

 private:
  RunOutputs::Snapshot snapshot() const;
  void write_checkpoint();
  /// What a checkpoint stores (app/run_checkpoint.hpp).
  RunCounters counters() const;
  RunParts parts();
  void record_exits();
  void advance_fluid();
  const fluid::StepReport& solver_step(double dt_max);

  void place_initial();

  io::Case case_;
  std::string case_text_;
  std::filesystem::path out_;
  Log& log_;
  RunDomain domain_;    // the pipe or the box, the grains' walls
  RunOutputs outputs_;  // what is written (this class says when)
  GrainTraces traces_;  // traces.csv (sampled in the DEM phase)
  StopConditions stop_;
  std::string stop_reason_;
  bool started_from_ = false;  // start_from() was called
  std::unique_ptr<dem::DemSystem> dem_;
  std::unique_ptr<dem::Inserter> inserter_;
  std::uint64_t fluid_step_ = 0;  // fluid steps taken: t = fluid_step_ * time.fluid_step
  std::uint64_t steps_total_ = 0, steps_per_output_ = 0, steps_per_checkpoint_ = 0;
  std::uint64_t exited_outlet_ = 0, exited_inlet_ = 0;
  std::vector<dem::ExitRecord> exits_;
  bool restored_ = false;

  // The fluid (coupling.mode "fluid" or "resolved"), on domain_'s grid and level set.
  std::unique_ptr<fluid::FluidSolver> fluid_;
  std::unique_ptr<FluidAverages> averages_;
  std::uint64_t steps_per_fluid_output_ = 0;  // 0: no fluid images
  std::uint64_t average_first_step_ = 0;      // first fluid step sampled by the averages
  std::int64_t poisson_iterations_ = 0;       // MG-PCG iterations over the last fluid step
  std::int64_t fluid_substeps_ = 0;           // solver steps in the last fluid step
  double fluid_dt_ = 0.0;                     // the last solver step, s

  // The resolved coupling (coupling.mode = "resolved").
  std::unique_ptr<coupling::ResolvedCoupling> coupling_;
  std::vector<coupling::Body> bodies_;   // scratch
  coupling::DemPhaseHooks dem_hooks_;    // insertion and removal around each DEM step
  std::unique_ptr<dem::WallWear> wear_;  // the wall-wear sums (grains in a pipe)
  struct StepTimes {
    double fluid = 0.0, ib = 0.0, dem = 0.0;  // wall s since the last output
    std::uint64_t steps = 0;
  } times_;
};

}  // namespace ibdem::app
