#include "app/preflight.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>

#include "app/initial_grains.hpp"
#include "app/run_domain.hpp"
#include "app/run_outputs.hpp"
#include "app/start_source.hpp"
#include "app/stop_conditions.hpp"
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

Estimate estimate(const io::Case& c, double placed_grains) {
  using R = EstimateRates;
  Estimate e;
  const geometry::PipePath pipe(c.pipe);
  const double h = io::cell_size(c), big_d = c.pipe.diameter, length = pipe.length();
  e.fluid_cells = kPi / 4.0 * big_d * big_d * length / (h * h * h);
  const geometry::Aabb box = pipe.bounding_box();
  const Vec3 ext = box.hi - box.lo;
  e.box_cells = std::ceil(ext.x / h) * std::ceil(ext.y / h) * std::ceil(ext.z / h);
  e.solver_entries = e.box_cells;
  if (!io::is_pipe(c)) {
    // A box: every cell is fluid; two ghost layers on every side.
    const std::array<int, 3> n = io::box_cells(c);
    e.fluid_cells = e.box_cells = static_cast<double>(n[0]) * n[1] * n[2];
    e.solver_entries = (n[0] + 4.0) * (n[1] + 4.0) * (n[2] + 4.0);
    if (io::solves_fluid(c))
      e.memory_fluid =
          R::bytes_per_solver_entry * e.solver_entries +
          (std::isfinite(c.output.average_start) ? R::bytes_per_averaged_cell * e.fluid_cells
                                                 : 0.0);
  } else if (io::solves_fluid(c)) {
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
  // Plus the grains the case places at the start.
  const double residence = length / c.inlet.max_velocity();
  const double window = std::max(0.0, std::min(ins.end_time, c.time.end) - ins.start_time);
  e.grains = c.coupling.mode == io::CouplingMode::fluid
                 ? 0.0
                 : ins.rate * std::min(residence, window) + placed_grains;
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

namespace {

// The measured stability range (docs/validation/stability.md, validation/stability/run.sh: the
// paper's elbow, 400 fluid steps from rest). Per cell Peclet number Pe_h = U h / nu, the largest
// fixed-step Courant number C = 2 U dt / h at which the fluid stayed finite (the next value of
// the scan, 0.1 higher, blew up). The AB2 step of the central advection is weakly unstable
// without viscosity, so the stable C falls as Pe_h grows. A case between two rows takes the
// smaller of their values; below the first row, the first row's.
struct StableCourant {
  double peclet;
  double courant;
};
constexpr StableCourant kFluidStable[] = {{1e2, 0.4}, {1e3, 0.3}, {1e4, 0.3}, {1e6, 0.4}};
// The largest Pe_h at which the adaptive step (fluid.cfl = 0.3) was measured stable (all rows).
constexpr double kAdaptiveStablePeclet = 1e6;
// The lightest grains measured stable in the paper's Case II (rho_s / rho_f; 0.1 blew up within
// 16 steps, also with the internal-fluid term off and with half the fluid step): the explicit
// coupling's added-mass instability (Uhlmann 2005; Kempe & Froehlich 2012) below it.
constexpr double kLightestStableDensityRatio = 0.3;

}  // namespace

std::vector<std::string> stability_warnings(const io::Case& c) {
  std::vector<std::string> w;
  if (!io::solves_fluid(c)) return w;
  // The velocity scale: the inlet's, or in a box without an inflow face the initial fluid
  // velocity (none: a closed or periodic box driven by its grains or a body force, whose speed
  // the case does not state; no step warning then).
  double u = c.inlet.max_velocity();
  if (!io::is_pipe(c)) {
    bool inflow = false;
    for (const auto& axis : c.domain.faces)
      for (auto k : axis) inflow = inflow || k == grid::BoxFaceKind::kInflow;
    if (!inflow) u = norm(c.initial.fluid_velocity);
  }
  const double h = io::cell_size(c);
  const double nu = c.fluid.viscosity / c.fluid.density;
  const double pe = u * h / nu;
  const double courant = 2.0 * u * c.time.fluid_step / h;
  const auto& largest = kFluidStable[std::size(kFluidStable) - 1];
  if (!(u > 0.0)) {
    // no velocity scale: nothing to compare with the measured range
  } else if (c.fluid.step_control == fluid::StepControl::kFixed) {
    const StableCourant* row = nullptr;
    double limit = 0.0;
    for (std::size_t k = 0; k < std::size(kFluidStable); ++k)
      if (pe <= kFluidStable[k].peclet) {
        row = &kFluidStable[k];
        limit = k > 0 ? std::min(row->courant, kFluidStable[k - 1].courant) : row->courant;
        break;
      }
    if (!row)
      w.push_back(
          "the cell Peclet number U h / nu = " + sig(pe) +
          " is beyond the measured range of the fluid step (Pe_h <= " + sig(largest.peclet) +
          "): the central advection may blow up; use smaller cells (grid.cell_size) or "
          "fluid.step_control = \"adaptive\"");
    else if (courant > limit)
      w.push_back("the fixed fluid step's Courant number 2 U dt / h = " + sig(courant) +
                  " is above " + sig(limit) +
                  ", the largest measured stable at this cell Peclet number U h / nu = " + sig(pe) +
                  "; the fluid may blow up within a few hundred steps; use "
                  "time.fluid_step <= " +
                  sig(limit * h / (2.0 * u)) + " s or fluid.step_control = \"adaptive\"");
  } else if (pe > kAdaptiveStablePeclet) {
    w.push_back("the cell Peclet number U h / nu = " + sig(pe) +
                " is beyond the range the adaptive fluid step was measured stable in (Pe_h <= " +
                sig(kAdaptiveStablePeclet) + "); use smaller cells (grid.cell_size)");
  }
  const double ratio = c.particles.density / c.fluid.density;
  if (c.coupling.mode == io::CouplingMode::resolved && ratio < kLightestStableDensityRatio)
    w.push_back("grains of rho_s / rho_f = " + sig(ratio) + " are lighter than " +
                sig(kLightestStableDensityRatio) +
                ", the lightest measured stable with the resolved coupling (its explicit "
                "coupling is unstable for light grains: added mass, Uhlmann 2005); expect the "
                "run to blow up within a few hundred steps; neither coupling.internal_fluid = "
                "false nor a smaller time.fluid_step was measured to help");
  return w;
}

PreflightReport preflight(const io::Case& c) {
  io::validate(c);
  PreflightReport r;
  // The domain and the grains the case places (the file read, each grain inside, no overlap),
  // as the run builds them.
  const RunDomain domain = make_run_domain(c);
  r.initial_grains = initial_grains(c, domain).size();
  StopConditions::check_columns(c.stop, RunOutputs::series_header());
  r.estimate = estimate(c, static_cast<double>(r.initial_grains));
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
  if (!c.initial.from.empty()) r.start = resolve_start_source(c);
  r.warnings = stability_warnings(c);
  return r;
}

}  // namespace ibdem::app
