// GrainTraces (grain_traces.hpp).
#include "app/grain_traces.hpp"

#include <cmath>

namespace ibdem::app {

namespace {

const std::vector<std::string> kColumns = {
    "x",  "y",        "z",        "vx",       "vy",       "vz",       "wx",
    "wy", "wz",       "fx",       "fy",       "fz",       "tx",       "ty",
    "tz", "fluid_fx", "fluid_fy", "fluid_fz", "fluid_tx", "fluid_ty", "fluid_tz"};

std::vector<std::string> header() {
  std::vector<std::string> h = {"time", "id"};
  h.insert(h.end(), kColumns.begin(), kColumns.end());
  return h;
}

// The 21 values of kColumns for grain i.
std::array<double, 21> values(const dem::Particles& p, std::size_t i) {
  const Vec3 v[7] = {p.x[i],
                     p.v[i],
                     p.omega[i],
                     p.force[i],
                     p.torque[i],
                     p.external_force[i],
                     p.external_torque[i]};
  std::array<double, 21> out{};
  for (int k = 0; k < 7; ++k)
    for (int c = 0; c < 3; ++c) out[3 * k + c] = v[k][c];
  return out;
}

}  // namespace

GrainTraces::GrainTraces(const io::Case& c, std::filesystem::path out)
    : ids_(c.output.traces), out_(std::move(out)) {
  const double h = c.time.dem_step();
  every_ = c.output.trace_every > 0.0
               ? static_cast<std::uint64_t>(std::llround(c.output.trace_every / h))
               : 1;
  half_step_ = 0.5 * h;
}

void GrainTraces::open(bool restarting, double t) {
  if (!active()) return;
  const auto path = out_ / "traces.csv";
  // Row times come from the DEM clock, summed over sub-steps: the row at the checkpoint's
  // instant may differ from t in its last bits, so the cut keeps rows up to t + half a step.
  if (restarting)
    csv_.emplace(io::CsvSeries::reopen(path, header(), t + half_step_));
  else
    csv_.emplace(path, header());
}

void GrainTraces::sample(const dem::DemSystem& dem, bool force) {
  if (!csv_ || (!force && dem.step_count() % every_ != 0)) return;
  const dem::Particles& p = dem.particles();
  std::vector<io::CsvSeries::Value>& row = row_;
  row.resize(2 + kColumns.size());
  for (std::uint64_t id : ids_) {
    const std::ptrdiff_t i = dem.index_of(id);
    if (i < 0) continue;
    row[0] = dem.time();
    row[1] = id;
    const auto v = values(p, static_cast<std::size_t>(i));
    for (std::size_t k = 0; k < v.size(); ++k) row[2 + k] = v[k];
    csv_->append(row);
  }
}

const std::vector<std::string>& GrainTraces::columns() { return kColumns; }

std::optional<double> GrainTraces::value(const dem::DemSystem& dem, std::uint64_t id,
                                         const std::string& column) {
  const std::ptrdiff_t i = dem.index_of(id);
  if (i < 0) return std::nullopt;
  for (std::size_t k = 0; k < kColumns.size(); ++k)
    if (kColumns[k] == column) return values(dem.particles(), static_cast<std::size_t>(i))[k];
  return std::nullopt;
}

}  // namespace ibdem::app
