#pragma once
// RunOutputs: the files a run writes as it goes (docs/outputs.md), from a snapshot of the run's
// state: series.csv (one row per output), exits.csv (one row per grain that left), the particle
// and contact VTK series and the LAMMPS dump (per output), the fluid's VTK images and time
// averages, wall_wear.csv. It holds the open series and nothing of the physics, so that each
// output can be tested on a state made by hand (tests/unit/app/run_outputs_test.cpp). The time
// loop (app/simulation.hpp) says when; this says what.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <vector>

#include "app/fluid_fields.hpp"
#include "dem/dem_system.hpp"
#include "dem/insertion/inserter.hpp"
#include "dem/wall_wear.hpp"
#include "fluid/fluid_solver.hpp"
#include "fluid/pipe_grid.hpp"
#include "io/config/case.hpp"
#include "io/series/csv_series.hpp"
#include "io/vtk/pvd_series.hpp"

namespace ibdem::app {

class RunOutputs {
 public:
  /// The fluid solver's figures of the last fluid step (series.csv's last four columns).
  struct FluidStepStats {
    std::int64_t poisson_iterations = 0;  // MG-PCG iterations over the step
    std::int64_t substeps = 0;            // solver steps in it (0: none taken yet)
    double dt = 0.0;                      // the last solver step, s
  };
  /// What one output shows: the run at time `time`, after `step` fluid steps.
  struct Snapshot {
    double time = 0.0;
    std::uint64_t step = 0;
    const dem::DemSystem& dem;
    const dem::Inserter* inserter = nullptr;  // null: no insertion
    std::uint64_t exited_outlet = 0, exited_inlet = 0;
    const fluid::FluidSolver* fluid = nullptr;  // null: the fluid is not solved
    const fluid::PipeGrid* fluid_grid = nullptr;
    FluidStepStats stats;
    const dem::WallWear* wear = nullptr;  // null: no wall-wear sums
  };

  /// The outputs of case `c` in folder `out` (nothing is opened yet); `box`: the domain's
  /// bounding box (the dump's box bounds).
  RunOutputs(const io::Case& c, std::filesystem::path out, Vec3 box_lo = {}, Vec3 box_hi = {});

  /// Open the series: afresh, or (restarting at time t) cut back to t, exits.csv to the
  /// `exits_recorded` rows the checkpoint counted (exit times fall inside DEM sub-steps, so a
  /// cut by time could disagree with the counters by a rounding of the clock).
  void open(bool restarting, double t, std::uint64_t exits_recorded);
  /// One exits.csv row per grain that left.
  void append_exits(std::span<const dem::ExitRecord> exits);
  /// The output instant: a series.csv row; with grains, the particle and contact VTK frames,
  /// the dump frame and wall_wear.csv.
  void write(const Snapshot& s);
  /// The fluid: its VTK images (whole box and y = 0 plane) if `images`, the time averages if
  /// `means` (and any sample was taken).
  void write_fluid(const Snapshot& s, const FluidAverages& averages, bool images, bool means);
  /// wall_wear.csv, whole.
  void write_wall_wear(const dem::WallWear& wear) const;
  /// series.csv's columns, and the row the last write() appended.
  static const std::vector<std::string>& series_header();
  const std::vector<io::CsvSeries::Value>& last_row() const { return row_; }

 private:
  const io::Case& case_;
  std::filesystem::path out_;
  Vec3 box_lo_, box_hi_;
  std::optional<io::CsvSeries> series_, exits_csv_, contacts_csv_;
  std::vector<io::CsvSeries::Value> row_;
  std::optional<io::PvdSeries> particles_pvd_, contacts_pvd_, fluid_pvd_, fluid_y0_pvd_;
  std::vector<dem::ContactInfo> contacts_;  // scratch
  double slice_plane_y() const;
};

}  // namespace ibdem::app
