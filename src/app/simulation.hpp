#pragma once
// Simulation: the time-step driver of `ibdem run` (paper §2.1, steps i–vii, once the fluid is
// coupled). Per fluid step of dt_f:
//   1. (resolved coupling: fluid predictor, direct forcing, force and torque on each grain,
//      projection — not yet: coupling.mode = "none" runs the DEM alone under gravity and
//      buoyancy, DESIGN §1)
//   2. dem_substeps DEM steps of dt_f / dem_substeps, each: insert the grains due, advance the
//      DEM (velocity Verlet), remove the grains past the outlet or back through the inlet
//   3. every output.every: one row of series.csv, particles and contacts as VTK (+ .pvd series),
//      a LAMMPS dump frame; every output.checkpoint_every: a checkpoint
// Time is counted in whole fluid steps (t = n dt_f), so output and checkpoint instants are exact
// and a restarted run takes exactly the steps the uninterrupted run takes.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/log.hpp"
#include "dem/dem_system.hpp"
#include "dem/insertion/inserter.hpp"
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

  /// Advance to time.end (or until a stop is requested), writing outputs and checkpoints.
  /// Returns false if stopped early by request_stop().
  bool run();

  /// Ask run() to write a checkpoint and return at the end of the current fluid step
  /// (async-signal-safe: only sets a flag).
  static void request_stop();

  double time() const;
  const dem::DemSystem& dem() const { return *dem_; }

 private:
  void open_outputs(bool restarting, double restart_time);
  void write_output();
  void write_checkpoint();
  void record_exits();

  io::Case case_;
  std::string case_text_;
  std::filesystem::path out_;
  Log& log_;
  std::unique_ptr<dem::DemSystem> dem_;
  std::unique_ptr<dem::Inserter> inserter_;
  std::uint64_t fluid_step_ = 0;  // fluid steps taken: t = fluid_step_ * time.fluid_step
  std::uint64_t steps_total_ = 0, steps_per_output_ = 0, steps_per_checkpoint_ = 0;
  std::uint64_t exited_outlet_ = 0, exited_inlet_ = 0;
  std::vector<dem::ExitRecord> exits_;
  std::optional<io::CsvSeries> series_, exits_csv_;
  std::optional<io::PvdSeries> particles_pvd_, contacts_pvd_;
  std::vector<dem::ContactInfo> contacts_;  // scratch
  bool restored_ = false;
};

}  // namespace ibdem::app
