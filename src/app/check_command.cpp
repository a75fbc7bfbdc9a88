// check_command: validate a case and print its derived numbers (DESIGN §4, `ibdem check`).
#include "app/check_command.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ostream>
#include <string>

#include "app/preflight.hpp"
#include "app/run_domain.hpp"
#include "core/constants.hpp"
#include "fluid/pipe_grid.hpp"
#include "geometry/pipe_path.hpp"
#include "grid/fluid_mask.hpp"
#include "io/config/case_schema.hpp"

namespace ibdem::app {
namespace {

std::string g(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

void row(std::ostream& out, const std::string& name, const std::string& value,
         const std::string& note = "") {
  std::string line = "  " + name;
  if (line.size() < 48) line.resize(48, ' ');
  line += value;
  if (!note.empty()) {
    if (line.size() < 66) line.resize(66, ' ');
    line += "  " + note;
  }
  out << line << "\n";
}

std::string human_bytes(double b) {
  if (b >= 1e9) return g(b / 1e9) + " GB";
  if (b >= 1e6) return g(b / 1e6) + " MB";
  return g(b / 1e3) + " kB";
}

std::string human_seconds(double s) {
  if (!std::isfinite(s)) return "inf";
  if (s >= 86400.0) return g(s / 86400.0) + " days";
  if (s >= 3600.0) return g(s / 3600.0) + " h";
  if (s >= 60.0) return g(s / 60.0) + " min";
  return g(s) + " s";
}

std::string vec_g(const Vec3& v) { return "[" + g(v.x) + ", " + g(v.y) + ", " + g(v.z) + "]"; }

// The grid, the faces, the walls and the placed grains of a box domain, and the estimates.
void box_domain_summary(const io::Case& c, const PreflightReport& pre, std::ostream& out) {
  const RunDomain d = make_run_domain(c);
  const double h = io::cell_size(c);
  const std::array<int, 3> n = io::box_cells(c);
  out << "\nBox domain (" << (io::solves_fluid(c) ? "the fluid solved" : "the fluid not solved")
      << "):\n";
  row(out, "corners", vec_g(d.lower) + " - " + vec_g(d.upper) + " m");
  row(out, "cells of h = " + g(h) + " m",
      std::to_string(n[0]) + " x " + std::to_string(n[1]) + " x " + std::to_string(n[2]) + " = " +
          g(static_cast<double>(n[0]) * n[1] * n[2]));
  const char* names[3][2] = {{"x low", "x high"}, {"y low", "y high"}, {"z low", "z high"}};
  std::string faces;
  for (int a = 0; a < 3; ++a)
    for (int side = 0; side < 2; ++side)
      faces += std::string(faces.empty() ? "" : ", ") + names[a][side] + " " +
               grid::to_string(c.domain.faces[a][side]);
  row(out, "faces", faces);
  row(out, "plane walls for the grains", std::to_string(d.planes.size()),
      "(the box's wall faces and domain.planes)");
  row(out, "grains placed at t = 0", std::to_string(pre.initial_grains));
  const double nu = c.fluid.viscosity / c.fluid.density, dt = c.time.fluid_step;
  row(out, "viscous number nu dt / h^2", g(nu * dt / (h * h)), "(limit 1/12)");
  row(out, "DEM step", g(c.time.dem_step()) + " s",
      "(t_c grain-grain at 0.1 m/s " + g(io::hertz_time_grain_grain(c, 0.1)) + " s)");
  const Estimate& est = pre.estimate;
  row(out, "memory, total", human_bytes(est.memory_total()));
  row(out, "fluid steps, DEM steps", g(est.fluid_steps) + ", " + g(est.dem_steps));
  if (!pre.warnings.empty()) {
    out << "\nWarnings:\n";
    for (const std::string& w : pre.warnings) out << "  - " << w << "\n";
  }
}

}  // namespace

int check_command(const io::Case& c, std::ostream& out) {
  // The same checks `ibdem run` makes before it creates anything (app/preflight.hpp).
  const PreflightReport pre = preflight(c);
  const Estimate& est = pre.estimate;
  using R = EstimateRates;
  const geometry::PipePath pipe(c.pipe);

  out << "Case \"" << c.title << "\": valid.\n\n";
  out << "Keys that differ from the defaults (`ibdem show-config` prints every key):\n";
  const io::Case defaults;
  int changed = 0;
  for (const auto& e : io::case_schema()) {
    if (e.equal(c, defaults)) continue;
    std::string v = e.write(c);
    if (v.empty()) v = "(unset)";
    for (char& ch : v)
      if (ch == '\n') ch = ' ';
    out << "  " << e.key << " = " << v << "\n";
    ++changed;
  }
  if (changed == 0) out << "  (none: the paper's elbow)\n";

  const double d = c.particles.diameter, big_d = c.pipe.diameter;
  const double rho_f = c.fluid.density, mu_f = c.fluid.viscosity, nu_f = mu_f / rho_f;
  const double rho_s = c.particles.density;
  const double u = c.inlet.max_velocity();
  const double volume = io::grain_volume(c), mass = io::grain_mass(c);
  const double g_abs = norm(c.dem.gravity);
  const double s_ratio = rho_s / rho_f;
  const double re_pipe = rho_f * u * big_d / mu_f;
  const double re_p = rho_f * u * d / mu_f;
  const double dt = c.time.fluid_step, dt_dem = c.time.dem_step();
  const double h = io::cell_size(c);
  const double v_max = c.contact.max_impact_speed;
  const double tc_pp_01 = io::hertz_time_grain_grain(c, 0.1);
  const double tc_pw_01 = io::hertz_time_grain_wall(c, 0.1);
  const double tc_pp = io::hertz_time_grain_grain(c, v_max);
  const double tc_pw = io::hertz_time_grain_wall(c, v_max);
  const double t_r = io::rayleigh_time(c);

  out << "\nDimensionless groups (U = " << g(u) << " m/s, the "
      << (c.inlet.schedule.empty() ? "inlet velocity" : "largest scheduled inlet velocity")
      << "):\n";
  if (io::is_pipe(c)) row(out, "D/d", g(big_d / d));
  row(out, "density ratio S = rho_s/rho_f", g(s_ratio));
  if (io::is_pipe(c)) row(out, "pipe Re = rho_f U D / mu_f", g(re_pipe));
  row(out, "particle Re_p = rho_f U d / mu_f", g(re_p));
  row(out, "Stokes number St = S Re_p / 9", g(s_ratio * re_p / 9.0));

  out << "\nGrain:\n";
  row(out, "volume", g(volume) + " m3");
  row(out, "mass", g(mass) + " kg");
  row(out, "net weight (rho_s - rho_f) V g", g((rho_s - rho_f) * volume * g_abs) + " N",
      std::string("(") + g(100.0 * (rho_s - rho_f) / rho_s) + " % of the weight)");

  out << "\nContact times and the DEM step:\n";
  row(out, "Hertz t_c grain-grain at 0.1 m/s", g(tc_pp_01) + " s");
  row(out, "Hertz t_c grain-wall at 0.1 m/s", g(tc_pw_01) + " s");
  row(out, "Hertz t_c grain-grain at " + g(v_max) + " m/s", g(tc_pp) + " s",
      "(contact.max_impact_speed)");
  row(out, "Hertz t_c grain-wall at " + g(v_max) + " m/s", g(tc_pw) + " s");
  row(out, "Rayleigh time T_R", g(t_r) + " s");
  row(out, "DEM step dt / dem_substeps", g(dt_dem) + " s");
  const double tc_min_01 = std::min(tc_pp_01, tc_pw_01), tc_min = std::min(tc_pp, tc_pw);
  row(out, "DEM step / t_c at 0.1 m/s", g(dt_dem / tc_min_01),
      std::string("(") + g(tc_min_01 / dt_dem) + " steps per contact)");
  row(out, "DEM step / t_c at max_impact_speed", g(dt_dem / tc_min), "(limit 0.2)");
  row(out, "DEM step / T_R", g(dt_dem / t_r), "(paper §2.2 aims at < 0.1)");

  if (!io::is_pipe(c)) {
    box_domain_summary(c, pre, out);
    return 0;
  }
  out << "\nFluid grid ("
      << (c.coupling.mode == io::CouplingMode::none
              ? "coupling.mode = \"none\": not solved, estimates only"
              : "solved")
      << "):\n";
  row(out,
      c.grid.cell_size ? "cell size h = grid.cell_size" : "cell size h = d / cells_per_diameter",
      g(h) + " m", "(D/h = " + g(big_d / h) + ")");
  row(out, "CFL = U dt / h", g(u * dt / h));
  row(out, "viscous number nu dt / h^2", g(nu_f * dt / (h * h)));
  row(out, "cell Peclet U h / nu", g(u * h / nu_f));
  const geometry::Aabb box = pipe.bounding_box();
  const Vec3 ext = box.hi - box.lo;
  row(out, "bounding box lo",
      std::string("[") + g(box.lo.x) + ", " + g(box.lo.y) + ", " + g(box.lo.z) + "] m");
  row(out, "bounding box hi",
      std::string("[") + g(box.hi.x) + ", " + g(box.hi.y) + ", " + g(box.hi.z) + "] m");
  const double nx = std::ceil(ext.x / h), ny = std::ceil(ext.y / h), nz = std::ceil(ext.z / h);
  const double box_cells = nx * ny * nz;
  const double length = pipe.length();
  double fluid_cells = est.fluid_cells;
  row(out, "box cells", g(nx) + " x " + g(ny) + " x " + g(nz) + " = " + g(box_cells));
  row(out, "fluid cells (pipe volume / h^3)", g(fluid_cells),
      std::string("(") + g(100.0 * fluid_cells / box_cells) + " % of the box)");
  row(out, "centreline length", g(length) + " m");
  double solver_box_cells = box_cells;
  if (io::solves_fluid(c)) {
    // The solver's own grid and mask (fluid/pipe_grid.hpp): what `ibdem run` builds.
    const fluid::PipeGrid pg = fluid::make_pipe_grid(pipe, h);
    const grid::FluidMask mask(pg.grid, fluid::pipe_level_set(pipe));
    const auto& n = pg.grid.n();
    solver_box_cells = static_cast<double>(pg.grid.layout().cell_count());
    fluid_cells = static_cast<double>(mask.fluid_cell_count());
    const double cfl2 = 2.0 * u * dt / h;
    if (c.coupling.mode == io::CouplingMode::fluid)
      out << "\nFluid solver (coupling.mode = \"fluid\": the fluid alone, no grains"
          << (c.insertion.rate > 0.0 ? "; [insertion] ignored" : "") << "):\n";
    else
      out << "\nFluid solver (coupling.mode = \"resolved\": grains resolved on the grid, "
          << g(c.particles.diameter / h) << " cells per diameter):\n";
    row(out, "solver grid (padded to 16s)",
        std::to_string(n[0]) + " x " + std::to_string(n[1]) + " x " + std::to_string(n[2]) + " = " +
            g(solver_box_cells) + " cells");
    row(out, "fluid cells", std::to_string(mask.fluid_cell_count()),
        std::string("(") + g(100.0 * mask.fluid_fraction()) + " % of the box)");
    row(out, "D/h", g(big_d / h), "(>= 8)");
    row(out, "Courant number 2 U dt / h", g(cfl2),
        c.fluid.step_control == fluid::StepControl::kFixed
            ? "(limit 0.5; fixed step)"
            : "(adaptive: sub-steps at fluid.cfl = " + g(c.fluid.cfl) + ")");
    row(out, "viscous number nu dt / h^2", g(nu_f * dt / (h * h)), "(limit 1/12)");
    row(out, "Re = U D / nu", g(u * big_d / nu_f));
    row(out, "inlet area pi D^2 / 4", g(pg.inlet_area) + " m2");
  }

  out << "\nGrains, memory and run time (estimates, app/preflight.hpp):\n";
  row(out, "residence time L / U", g(length / u) + " s");
  row(out, "grains in the pipe ~ Gamma min(L/U, window)", g(est.grains),
      "(Gamma = " + g(c.insertion.rate) + " /s)");
  const bool fluid_solved = io::solves_fluid(c);
  row(out, "memory, fluid", fluid_solved ? human_bytes(est.memory_fluid) : "-",
      fluid_solved ? std::string("(") + g(R::bytes_per_solver_entry) +
                         " B per box cell, ghosts included; + averages)"
                   : std::string("(the fluid is not solved)"));
  row(out, "memory, grains", human_bytes(est.memory_grains),
      std::string("(") + g(R::bytes_per_grain) + " B per grain)");
  row(out, "memory, total", human_bytes(est.memory_total()));
  row(out, "memory available",
      std::isfinite(pre.memory.bytes) ? human_bytes(pre.memory.bytes) : std::string("unknown"),
      "(" + pre.memory.source + ")");
  row(out, "fluid steps, DEM steps", g(est.fluid_steps) + ", " + g(est.dem_steps));
  row(out, "run time, fluid", fluid_solved ? human_seconds(est.run_time_fluid) : "-",
      std::string("(") + g(R::seconds_per_cell_update) + " s per cell-update)");
  row(out, "run time, DEM", human_seconds(est.run_time_dem),
      std::string("(") + g(R::seconds_per_particle_step) + " s per particle-step, full pipe)");
  row(out, "run time, total", human_seconds(est.run_time_fluid + est.run_time_dem));
  if (!pre.warnings.empty()) {
    out << "\nWarnings (outside the measured stability range; docs/validation/stability.md):\n";
    for (const std::string& w : pre.warnings) out << "  - " << w << "\n";
  }
  return 0;
}

}  // namespace ibdem::app
