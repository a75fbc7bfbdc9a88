#pragma once
// StopConditions: the [stop] rules of a case (docs/case-file.md), tested at each output instant
// from stop.after on: the grains' total kinetic energy below stop.kinetic_energy_below; a column
// steady, its (max - min) / |mean| over the output instants of the last stop.steady_window s
// below stop.steady_tolerance; a column (stop.quantity) below stop.below or above stop.above
// (each a series.csv column, or "grain<ID>.<column>" of a traced quantity,
// app/grain_traces.hpp). The window's samples are part of the checkpoint, so a
// restarted run stops where the uninterrupted one does.
#include <cstdint>
#include <deque>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "dem/dem_system.hpp"
#include "io/config/case.hpp"
#include "io/series/csv_series.hpp"

namespace ibdem::app {

class StopConditions {
 public:
  explicit StopConditions(const io::StopConfig& c);
  /// Throws InputError (naming `key`) if the column names neither a series.csv column nor a
  /// trace column of a grain ("grain<ID>.<column>").
  static void check_column(const std::string& column, std::span<const std::string> series_header,
                           const std::string& key = "stop.steady");
  /// Both columns of a case's [stop] (stop.steady, stop.quantity).
  static void check_columns(const io::StopConfig& c, std::span<const std::string> series_header) {
    check_column(c.steady, series_header, "stop.steady");
    check_column(c.quantity, series_header, "stop.quantity");
  }

  /// At an output instant t: the series row just written (with its header) and the grains.
  /// Returns why the run stops, or "" to go on.
  std::string test(double t, std::span<const std::string> header,
                   std::span<const io::CsvSeries::Value> row, const dem::DemSystem& dem);

  /// The steadiness window's samples (time, value), for checkpoints.
  std::vector<double> history() const;
  void set_history(std::span<const double> flat);

 private:
  io::StopConfig c_;
  std::deque<std::pair<double, double>> window_;
};

}  // namespace ibdem::app
