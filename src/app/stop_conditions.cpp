// StopConditions (stop_conditions.hpp).
#include "app/stop_conditions.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>

#include "app/grain_traces.hpp"
#include "core/error.hpp"
#include "io/config/toml_text.hpp"

namespace ibdem::app {

namespace {

// "grain<ID>.<column>" -> (id, column); false if not of that form.
bool parse_grain_column(const std::string& s, std::uint64_t& id, std::string& column) {
  if (s.rfind("grain", 0) != 0) return false;
  const auto dot = s.find('.');
  if (dot == std::string::npos || dot == 5) return false;
  const char* b = s.data() + 5;
  const char* e = s.data() + dot;
  const auto r = std::from_chars(b, e, id);
  if (r.ec != std::errc() || r.ptr != e) return false;
  column = s.substr(dot + 1);
  return true;
}

double as_double(const io::CsvSeries::Value& v) {
  return std::visit([](auto x) { return static_cast<double>(x); }, v);
}

// A series column of the row, or a grain column now; NaN if absent.
double column_value(const std::string& name, std::span<const std::string> header,
                    std::span<const io::CsvSeries::Value> row, const dem::DemSystem& dem) {
  const auto it = std::find(header.begin(), header.end(), name);
  if (it != header.end()) return as_double(row[static_cast<std::size_t>(it - header.begin())]);
  std::uint64_t id = 0;
  std::string col;
  if (parse_grain_column(name, id, col))
    if (const auto x = GrainTraces::value(dem, id, col)) return *x;
  return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

StopConditions::StopConditions(const io::StopConfig& c) : c_(c) {}

void StopConditions::check_column(const std::string& column,
                                  std::span<const std::string> series_header,
                                  const std::string& key) {
  if (column.empty()) return;
  if (std::find(series_header.begin(), series_header.end(), column) != series_header.end()) return;
  std::uint64_t id = 0;
  std::string col;
  if (parse_grain_column(column, id, col)) {
    const auto& known = GrainTraces::columns();
    if (std::find(known.begin(), known.end(), col) != known.end()) return;
  }
  std::string list;
  for (const auto& h : series_header) list += (list.empty() ? "" : ", ") + h;
  throw InputError(key, column,
                   "names no series.csv column (" + list +
                       ") and no grain column \"grain<ID>.<x|y|z|vx|...|fluid_fx|...>\"");
}

std::string StopConditions::test(double t, std::span<const std::string> header,
                                 std::span<const io::CsvSeries::Value> row,
                                 const dem::DemSystem& dem) {
  // The window is filled from stop.after on, so that it holds only what the test may see.
  if (!(t >= c_.after)) return "";
  if (c_.kinetic_energy_below > 0.0) {
    const double ke = dem.kinetic_energy();
    if (ke < c_.kinetic_energy_below)
      return "the grains' kinetic energy, " + io::float_text(ke) + " J, is below " +
             io::float_text(c_.kinetic_energy_below) + " J (stop.kinetic_energy_below)";
  }
  if (!c_.quantity.empty()) {
    const double q = column_value(c_.quantity, header, row, dem);
    if (q < c_.below)
      return c_.quantity + " = " + io::float_text(q) + " is below " + io::float_text(c_.below) +
             " (stop.below)";
    if (q > c_.above)
      return c_.quantity + " = " + io::float_text(q) + " is above " + io::float_text(c_.above) +
             " (stop.above)";
  }
  if (c_.steady.empty()) return "";
  const double v = column_value(c_.steady, header, row, dem);
  if (!std::isfinite(v)) {  // absent or not a number: the window starts afresh
    window_.clear();
    return "";
  }
  window_.emplace_back(t, v);
  const double eps = 1e-9 * std::max(c_.steady_window, 1e-30);
  while (window_.size() > 1 && window_[1].first <= t - c_.steady_window + eps) window_.pop_front();
  if (!(window_.front().first <= t - c_.steady_window + eps)) return "";  // not a full window
  double lo = window_.front().second, hi = lo, sum = 0.0;
  for (const auto& [ti, vi] : window_) {
    lo = std::min(lo, vi);
    hi = std::max(hi, vi);
    sum += vi;
  }
  const double mean = sum / static_cast<double>(window_.size());
  const double range = (hi - lo) / std::abs(mean);
  if (range < c_.steady_tolerance)
    return c_.steady + " is steady: (max - min) / |mean| = " + io::float_text(range) +
           " over the last " + io::float_text(c_.steady_window) + " s (mean " +
           io::float_text(mean) + "), below " + io::float_text(c_.steady_tolerance);
  return "";
}

std::vector<double> StopConditions::history() const {
  std::vector<double> flat;
  for (const auto& [t, v] : window_) {
    flat.push_back(t);
    flat.push_back(v);
  }
  return flat;
}

void StopConditions::set_history(std::span<const double> flat) {
  window_.clear();
  for (std::size_t k = 0; k + 1 < flat.size(); k += 2) window_.emplace_back(flat[k], flat[k + 1]);
}

}  // namespace ibdem::app
