#include "app/preflight.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>

#include "app/start_source.hpp"
#include "core/constants.hpp"
#include "core/error.hpp"
#include "fluid/pipe_grid.hpp"
#include "geometry/pipe_path.hpp"

namespace ibdem::app {
namespace {

std::string gb(double bytes) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.3g GB", bytes / 1e9);
  return buf;
}

std::string sig(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

// A number of bytes from the first line of a file ("max" or missing: none).
std::optional<double> read_bytes(const char* path) {
  std::ifstream in(path);
  std::string word;
  if (!(in >> word) || word == "max") return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(word.c_str(), &end);
  if (end == word.c_str() || !(v >= 0.0)) return std::nullopt;
  return v;
}

}  // namespace

Estimate estimate(const io::Case& c) {
  using R = EstimateRates;
  Estimate e;
  const geometry::PipePath pipe(c.pipe);
  const double h = io::cell_size(c), big_d = c.pipe.diameter, length = pipe.length();
  e.fluid_cells = kPi / 4.0 * big_d * big_d * length / (h * h * h);
  const geometry::Aabb box = pipe.bounding_box();
  const Vec3 ext = box.hi - box.lo;
  e.box_cells = std::ceil(ext.x / h) * std::ceil(ext.y / h) * std::ceil(ext.z / h);
  e.solver_entries = e.box_cells;
  if (io::solves_fluid(c)) {
    // The solver's own box (fluid/pipe_grid.hpp, padded to 16s, one ghost layer): dimensions
    // only, nothing allocated. validate() has bounded the cell count.
    const fluid::PipeGrid pg = fluid::make_pipe_grid(pipe, h);
    e.box_cells = static_cast<double>(pg.grid.layout().cell_count());
    e.solver_entries = static_cast<double>(pg.grid.layout().size);
    e.memory_fluid =
        R::bytes_per_solver_entry * e.solver_entries +
        (std::isfinite(c.output.average_start) ? R::bytes_per_averaged_cell * e.fluid_cells : 0.0);
  }
  // Grains in the pipe: Gamma times the residence time L/U, within the insertion window.
  const auto& ins = c.insertion;
  const double residence = length / c.inlet.max_velocity();
  const double window = std::max(0.0, std::min(ins.end_time, c.time.end) - ins.start_time);
  e.grains =
      c.coupling.mode == io::CouplingMode::fluid ? 0.0 : ins.rate * std::min(residence, window);
  e.memory_grains = R::bytes_per_grain * e.grains;
  e.fluid_steps = static_cast<double>(io::fluid_step_count(c));
  e.dem_steps = e.fluid_steps * c.time.dem_substeps;
  e.run_time_fluid =
      io::solves_fluid(c) ? e.fluid_cells * e.fluid_steps * R::seconds_per_cell_update : 0.0;
  e.run_time_dem = e.grains * e.dem_steps * R::seconds_per_particle_step;
  return e;
}

MemoryLimit available_memory() {
  MemoryLimit m{std::numeric_limits<double>::infinity(), "unknown (no limit read)"};
  auto take = [&](double bytes, const std::string& source) {
    if (bytes < m.bytes) m = {bytes, source};
  };
  {
    std::ifstream in("/proc/meminfo");
    std::string name;
    double kb = 0.0;
    std::string unit;
    while (in >> name >> kb >> unit)
      if (name == "MemAvailable:") take(kb * 1024.0, "MemAvailable in /proc/meminfo");
  }
  if (const auto max = read_bytes("/sys/fs/cgroup/memory.max")) {
    const double used = read_bytes("/sys/fs/cgroup/memory.current").value_or(0.0);
    take(std::max(0.0, *max - used), "the cgroup's memory.max - memory.current");
  }
  if (const char* env = std::getenv("IBDEM_MEMORY_LIMIT"); env && *env) {
    char* end = nullptr;
    const double v = std::strtod(env, &end);
    if (end == env || *end != '\0' || !(v > 0.0))
      throw InputError("IBDEM_MEMORY_LIMIT", env, "must be a number of bytes > 0");
    take(v, "IBDEM_MEMORY_LIMIT");
  }
  return m;
}

std::vector<std::string> stability_warnings(const io::Case& c) {
  std::vector<std::string> w;
  (void)c;
  return w;
}

PreflightReport preflight(const io::Case& c) {
  io::validate(c);
  PreflightReport r;
  r.estimate = estimate(c);
  r.memory = available_memory();
  const double need = r.estimate.memory_total();
  if (need > r.memory.bytes)
    throw ResourceError(
        "the run needs about " + gb(need) + " of memory (estimate: " + gb(r.estimate.memory_fluid) +
        " for the fluid on " + sig(r.estimate.box_cells) + " grid cells, " +
        gb(r.estimate.memory_grains) + " for ~" + sig(r.estimate.grains) + " grains), and " +
        gb(r.memory.bytes) + " is available (" + r.memory.source +
        "); use larger cells (grid.cells_per_diameter, grid.cell_size) or a machine with more "
        "memory");
  if (!c.initial.from.empty()) (void)resolve_start_source(c);
  r.warnings = stability_warnings(c);
  return r;
}

}  // namespace ibdem::app
