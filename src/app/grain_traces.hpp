#pragma once
// GrainTraces: traces.csv, the state of chosen grains (output.traces, by id) every
// output.trace_every s of simulated time or every DEM step (0), sampled in the DEM phase after
// each DEM step (the hook of coupling::dem_phase), so an impact of a few microseconds is
// resolved step by step (as LIGGGHTS' per-step dumps of the same impact). Rows: time, id,
// position, velocity, spin, total force and torque of the step's evaluation, and the fluid's part
// of them (held from the coupled step). A traced grain not present (not yet placed or removed)
// has no row.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <vector>

#include "dem/dem_system.hpp"
#include "io/config/case.hpp"
#include "io/series/csv_series.hpp"

namespace ibdem::app {

class GrainTraces {
 public:
  /// The traces of case `c` into folder `out` (nothing opened; none when output.traces is empty).
  GrainTraces(const io::Case& c, std::filesystem::path out);
  bool active() const { return !ids_.empty(); }
  /// Open afresh, or (restarting at time t) keep the rows up to t.
  void open(bool restarting, double t);
  /// After a DEM step: a row per traced grain when the DEM's step count is a multiple of the
  /// trace interval (and always when `force` is set: the run's first instant).
  void sample(const dem::DemSystem& dem, bool force = false);

  /// The value of a trace column ("x", "vx", "fluid_fx", ...) of the grain with id `id` now, or
  /// nullopt if the grain is absent or the column unknown.
  /// The per-grain columns of traces.csv (after time and id): x, y, z, vx, ..., fluid_tz.
  static const std::vector<std::string>& columns();
  static std::optional<double> value(const dem::DemSystem& dem, std::uint64_t id,
                                     const std::string& column);

 private:
  std::vector<std::uint64_t> ids_;
  std::uint64_t every_ = 1;  // DEM steps between rows
  double half_step_ = 0.0;   // s: half a DEM step, the tolerance of the restart cut
  std::filesystem::path out_;
  std::optional<io::CsvSeries> csv_;
  std::vector<io::CsvSeries::Value> row_;  // scratch: one row, reused every sample
};

}  // namespace ibdem::app
