// validate: every rule a case must satisfy before a run starts (CaNS's `sanity`, STYLE.md). Each
// violation throws InputError(key, value, reason), the reason stating the rule and, where it
// helps, the number that would satisfy it.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "core/error.hpp"
#include "fluid/fluid_config.hpp"
#include "fluid/pipe_grid.hpp"
#include "geometry/pipe_path.hpp"
#include "io/config/case.hpp"
#include "io/config/toml_text.hpp"

namespace ibdem::io {
namespace {

// A key's value, exact; and a derived number, to 4 significant digits.
std::string num(double v) { return float_text(v); }
std::string sig(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

std::string vec(const Vec3& v) { return "[" + num(v.x) + ", " + num(v.y) + ", " + num(v.z) + "]"; }

bool finite(const Vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// x > 0 and finite (NaN fails every comparison, so each rule is written to fail on NaN).
void positive(const char* key, double x, const char* what = "must be finite and > 0") {
  if (!(x > 0.0 && std::isfinite(x))) throw InputError(key, num(x), what);
}

void positive_or_inf(const char* key, double x) {
  if (!(x > 0.0)) throw InputError(key, num(x), "must be > 0 (inf: never)");
}

void non_negative(const char* key, double x) {
  if (!(x >= 0.0 && std::isfinite(x))) throw InputError(key, num(x), "must be finite and >= 0");
}

void check_material(const std::string& table, const dem::Material& m, bool allow_rigid) {
  const std::string k = table + ".";
  if (allow_rigid ? !(m.youngs_modulus > 0.0)
                  : !(m.youngs_modulus > 0.0 && std::isfinite(m.youngs_modulus)))
    throw InputError(k + "youngs_modulus", num(m.youngs_modulus),
                     allow_rigid ? "must be > 0 (inf: rigid wall)" : "must be finite and > 0");
  if (!(m.poisson_ratio > -1.0 && m.poisson_ratio < 0.5))
    throw InputError(k + "poisson_ratio", num(m.poisson_ratio),
                     "must be in (-1, 0.5) for an isotropic elastic solid");
  if (!(m.restitution > 0.0 && m.restitution <= 1.0))
    throw InputError(k + "restitution", num(m.restitution),
                     "must be in (0, 1]: 0 has no finite damping (ln e), above 1 creates energy");
  if (!(m.friction >= 0.0 && std::isfinite(m.friction)))
    throw InputError(k + "friction", num(m.friction), "must be finite and >= 0");
}

// Inflow faces of a box, or the pipe's inlet: the velocity scale of the Courant rule, m/s.
double velocity_scale(const Case& c) {
  if (is_pipe(c)) return c.inlet.max_velocity();
  for (const auto& axis : c.domain.faces)
    for (grid::BoxFaceKind k : axis)
      if (k == grid::BoxFaceKind::kInflow) return c.inlet.max_velocity();
  return 0.0;
}

const char* face_key(int a, int side) {
  static const char* keys[3][2] = {{"domain.x_low", "domain.x_high"},
                                   {"domain.y_low", "domain.y_high"},
                                   {"domain.z_low", "domain.z_high"}};
  return keys[a][side];
}

// [domain] as a box: ordered finite corners, sides of whole cells, periodic faces in pairs,
// the grain smaller than every side.
void validate_box(const Case& c) {
  const auto& d = c.domain;
  if (!finite(d.lower)) throw InputError("domain.lower", vec(d.lower), "must be finite");
  if (!finite(d.upper)) throw InputError("domain.upper", vec(d.upper), "must be finite");
  const double h = cell_size(c);
  positive("grid.cells_per_diameter", c.grid.cells_per_diameter);
  if (c.grid.cell_size) positive("grid.cell_size", *c.grid.cell_size);
  for (int a = 0; a < 3; ++a) {
    const double len = d.upper[a] - d.lower[a];
    if (!(len > c.particles.diameter))
      throw InputError("domain.upper", vec(d.upper),
                       std::string("the box side along ") + "xyz"[a] + " is " + num(len) +
                           " m; it must be longer than a grain (particles.diameter = " +
                           num(c.particles.diameter) + " m)");
    const double n = len / h;
    if (!(n <= 1e6))
      throw InputError("domain.upper", vec(d.upper),
                       std::string("the box side along ") + "xyz"[a] + " holds " + sig(n) +
                           " cells of h = " + sig(h) + " m, more than 1e6");
    if (!(std::abs(n - std::round(n)) <= 1e-6 * std::max(1.0, n)))
      throw InputError("domain.upper", vec(d.upper),
                       std::string("the box side along ") + "xyz"[a] + ", " + num(len) +
                           " m, is not a whole number of cells h = " + sig(h) + " m (" + sig(n) +
                           " cells); make it " + sig(std::max(1.0, std::round(n)) * h) + " m");
    const bool p0 = d.faces[a][0] == grid::BoxFaceKind::kPeriodic;
    const bool p1 = d.faces[a][1] == grid::BoxFaceKind::kPeriodic;
    if (p0 != p1)
      throw InputError(face_key(a, p0 ? 1 : 0), grid::to_string(d.faces[a][p0 ? 1 : 0]),
                       std::string("a periodic face needs its opposite: ") +
                           face_key(a, p0 ? 0 : 1) + " is periodic");
  }
  if (d.inlet_closed || d.outlet_closed)
    throw InputError(d.inlet_closed ? "pipe.inlet_closed" : "pipe.outlet_closed", "true",
                     "closes an end of the pipe: not with domain.kind = \"box\" (use the box's "
                     "wall faces or domain.planes)");
}

// [initial] and [stop], [output] traces: values alone (where the grains lie is checked when they
// are placed, app/initial_grains.hpp, by check and run alike).
void validate_initial_and_stop(const Case& c) {
  const auto& in = c.initial;
  const bool places = !in.grains.empty() || !in.grains_file.empty() || in.lattice;
  if (places && !in.from.empty())
    throw InputError("initial.from", in.from,
                     "a run starts either from a checkpoint or from grains the case places "
                     "(initial.grains, initial.grains_file, initial.lattice), not both");
  if (places && c.coupling.mode == CouplingMode::fluid)
    throw InputError("coupling.mode", "\"fluid\"",
                     "the fluid alone has no grains: initial.grains, initial.grains_file and "
                     "initial.lattice need coupling.mode \"none\" or \"resolved\"");
  for (std::size_t i = 0; i < in.grains.size(); ++i) {
    const GrainSpec& g = in.grains[i];
    const std::string k = "initial.grains[" + std::to_string(i) + "]";
    if (!finite(g.position) || !finite(g.velocity) || !finite(g.spin))
      throw InputError(k, vec(g.position), "position, velocity and spin must be finite");
    if (!(g.diameter >= 0.0 && std::isfinite(g.diameter)))
      throw InputError(k + ".diameter", num(g.diameter),
                       "must be finite and >= 0 (0: particles.diameter)");
    if (g.motion == dem::Motion::fixed && (norm(g.velocity) > 0.0 || norm(g.spin) > 0.0))
      throw InputError(k + ".motion", "\"fixed\"",
                       "a fixed grain does not move: give no velocity or spin (or use "
                       "\"prescribed\")");
  }
  if (const auto& l = in.lattice) {
    if (!finite(l->lower) || !finite(l->upper) || !finite(l->velocity))
      throw InputError("initial.lattice", vec(l->lower), "lower, upper, velocity must be finite");
    positive("initial.lattice.spacing", l->spacing);
    double nodes = 1.0;
    for (int a = 0; a < 3; ++a) {
      if (!(l->upper[a] >= l->lower[a]))
        throw InputError("initial.lattice.upper", vec(l->upper), "must be >= lower on every axis");
      nodes *= std::floor((l->upper[a] - l->lower[a]) / l->spacing) + 1.0;
    }
    if (l->arrangement == "fcc") nodes *= 4.0;
    if (!(nodes <= 1e7))
      throw InputError("initial.lattice.spacing", num(l->spacing),
                       "the lattice would have " + sig(nodes) + " nodes, more than 1e7");
    const double d = c.particles.diameter;
    const double nearest = l->arrangement == "fcc" ? l->spacing / std::sqrt(2.0) : l->spacing;
    if (!(nearest >= d))
      throw InputError("initial.lattice.spacing", num(l->spacing),
                       "neighbouring lattice grains would overlap: their distance " + sig(nearest) +
                           " m is below particles.diameter = " + num(d) + " m");
  }
  if (!finite(c.initial.fluid_velocity))
    throw InputError("initial.fluid_velocity", vec(c.initial.fluid_velocity), "must be finite");
  if (!finite(c.fluid.body_acceleration))
    throw InputError("fluid.body_acceleration", vec(c.fluid.body_acceleration), "must be finite");
  if (!finite(c.fluid.mean_pressure_gradient))
    throw InputError("fluid.pressure_gradient", vec(c.fluid.mean_pressure_gradient),
                     "must be finite");
  for (std::size_t i = 0; i < c.domain.planes.size(); ++i) {
    const auto& p = c.domain.planes[i];
    if (!finite(p.point) || !finite(p.normal) || !(norm(p.normal) > 0.0))
      throw InputError("domain.planes[" + std::to_string(i) + "]", vec(p.normal),
                       "a plane needs a finite point and a finite, non-zero normal");
  }
  if (!(c.initial.fluid_velocity_noise >= 0.0 && c.initial.fluid_velocity_noise <= 1.0))
    throw InputError("initial.fluid_velocity_noise", num(c.initial.fluid_velocity_noise),
                     "must be in [0, 1] (a fraction of |initial.fluid_velocity|)");
  const auto& st = c.stop;
  non_negative("stop.after", st.after);
  if (!st.quantity.empty() && std::isnan(st.below) && std::isnan(st.above))
    throw InputError("stop.quantity", st.quantity, "needs stop.below or stop.above");
  if (st.quantity.empty() && !(std::isnan(st.below) && std::isnan(st.above)))
    throw InputError(std::isnan(st.below) ? "stop.above" : "stop.below",
                     num(std::isnan(st.below) ? st.above : st.below),
                     "bounds stop.quantity, which is not set");
  non_negative("stop.kinetic_energy_below", st.kinetic_energy_below);
  if (!st.steady.empty()) {
    positive("stop.steady_window", st.steady_window,
             "must be finite and > 0 with stop.steady set (the window of the test, s)");
    positive("stop.steady_tolerance", st.steady_tolerance);
  }
  if (!(c.output.trace_every >= 0.0 && std::isfinite(c.output.trace_every)))
    throw InputError("output.trace_every", num(c.output.trace_every),
                     "must be finite and >= 0 (0: every DEM step)");
  if (c.output.trace_every > 0.0) {
    const double k = c.output.trace_every / c.time.dem_step();
    if (!(std::abs(k - std::round(k)) <= 1e-9 * std::max(1.0, k) && std::round(k) >= 1.0))
      throw InputError("output.trace_every", num(c.output.trace_every),
                       "must be a whole number of DEM steps (time.fluid_step / "
                       "time.dem_substeps = " +
                           sig(c.time.dem_step()) + " s)");
  }
}

}  // namespace

std::array<int, 3> box_cells(const Case& c) {
  std::array<int, 3> n{};
  const double h = cell_size(c);
  for (int a = 0; a < 3; ++a)
    n[a] = static_cast<int>(std::lround((c.domain.upper[a] - c.domain.lower[a]) / h));
  return n;
}

void validate(const Case& c) {
  // [pipe] and [particles] sizes: the grain must fit in the pipe (or the box, [domain]).
  positive("pipe.diameter", c.pipe.diameter);
  const geometry::PipePath pipe(c.pipe);  // checks origin, direction and every path segment
  positive("particles.diameter", c.particles.diameter);
  const bool in_pipe = is_pipe(c);
  if (!in_pipe) validate_box(c);
  if (in_pipe && !(c.particles.diameter < c.pipe.diameter))
    throw InputError(
        "particles.diameter", num(c.particles.diameter),
        "a grain must be smaller than the pipe: pipe.diameter = " + num(c.pipe.diameter) +
            " m gives D/d = " + sig(c.pipe.diameter / c.particles.diameter) +
            ", which must be > 1");
  positive("particles.density", c.particles.density);
  check_material("particles", c.particles.material, false);
  check_material("wall", c.wall, true);

  // [fluid], [inlet], [coupling]
  positive("fluid.density", c.fluid.density);
  positive("fluid.viscosity", c.fluid.viscosity);
  if (c.inlet.schedule.empty()) {
    // 0: the inflow faces are still walls (e.g. a tube closed at its bottom, a box whose fluid
    // only its grains move).
    non_negative("inlet.velocity", c.inlet.velocity);
  } else {
    const auto& s = c.inlet.schedule;
    for (std::size_t i = 0; i < s.size(); ++i) {
      const std::string k = "inlet.schedule[" + std::to_string(i) + "]";
      const std::string v = std::string("[") + num(s[i].time) + ", " + num(s[i].velocity) + "]";
      if (!std::isfinite(s[i].time)) throw InputError(k, v, "the time must be finite");
      if (!(s[i].velocity >= 0.0 && std::isfinite(s[i].velocity)))
        throw InputError(k, v, "the velocity must be finite and >= 0");
      if (i > 0 && !(s[i].time > s[i - 1].time))
        throw InputError(
            k, v, "times must increase: the previous point is at t = " + num(s[i - 1].time) + " s");
    }
    if (!(c.inlet.max_velocity() > 0.0))
      throw InputError("inlet.schedule", "[...]", "the velocity must be > 0 somewhere");
  }
  if (c.coupling.mode == CouplingMode::resolved && !(cell_size(c) <= 0.5 * c.particles.diameter))
    throw InputError(c.grid.cell_size ? "grid.cell_size" : "grid.cells_per_diameter",
                     c.grid.cell_size ? num(*c.grid.cell_size) : num(c.grid.cells_per_diameter),
                     "a resolved grain needs at least 2 cells per diameter (r >= h): h = " +
                         num(cell_size(c)) + " m, d = " + num(c.particles.diameter) + " m");
  if (!(c.coupling.forcing_time >= 0.0 && c.coupling.forcing_time < 1.0))
    throw InputError("coupling.forcing_time", num(c.coupling.forcing_time),
                     "must be in [0, 1) s (0: the plain volume-fraction forcing)");
  if (!c.coupling.use_torque && c.coupling.mode != CouplingMode::resolved)
    throw InputError("coupling.use_torque", "false",
                     "only the resolved coupling hands grains a torque (coupling.mode)");
  if (!(c.fluid.cfl > 0.0 && c.fluid.cfl <= fluid::kMaxCourant))
    throw InputError("fluid.cfl", num(c.fluid.cfl),
                     "must be in (0, 0.5]: 0.5 bounds the AB2 skew-symmetric advection");
  if (!(c.fluid.diffusion_number > 0.0 && c.fluid.diffusion_number < fluid::kMaxDiffusionNumber))
    throw InputError("fluid.diffusion_number", num(c.fluid.diffusion_number),
                     "must be in (0, 1/12): AB2 diffusion is unstable at nu dt / h^2 >= 1/12");
  if (!(c.fluid.poisson_rel_tol > 0.0 && c.fluid.poisson_rel_tol < 1.0))
    throw InputError("fluid.poisson_tolerance", num(c.fluid.poisson_rel_tol),
                     "must be in (0, 1): a relative residual");
  fluid::check_config(c.fluid);  // the fluid module's own rules (cut-cell settings, ...)
  if (!(c.fluid.poisson_max_iter >= 1))
    throw InputError("fluid.poisson_max_iterations", std::to_string(c.fluid.poisson_max_iter),
                     "must be >= 1");

  // [contact], [dem]
  positive("contact.max_impact_speed", c.contact.max_impact_speed);
  if (!(c.contact.rolling_friction >= 0.0 && c.contact.rolling_friction < 1.0))
    throw InputError("contact.rolling_friction", num(c.contact.rolling_friction),
                     "must be in [0, 1): a sphere rolls above tan(theta) = mu_r");
  positive("dem.skin", c.dem.skin);
  if (!finite(c.dem.gravity)) throw InputError("dem.gravity", vec(c.dem.gravity), "must be finite");

  // [grid], [time]: the DEM step must resolve the shortest Hertz contact.
  positive("grid.cells_per_diameter", c.grid.cells_per_diameter);
  positive("time.end", c.time.end);
  positive("time.fluid_step", c.time.fluid_step);
  if (!(c.time.dem_substeps >= 1))
    throw InputError("time.dem_substeps", std::to_string(c.time.dem_substeps), "must be >= 1");
  // Whole fluid steps, counts exact in a double (case.hpp, kMaxSteps).
  const double dem_steps =
      static_cast<double>(fluid_step_count(c)) * static_cast<double>(c.time.dem_substeps);
  if (!(dem_steps <= kMaxSteps))
    throw InputError("time.dem_substeps", std::to_string(c.time.dem_substeps),
                     "the run would take " + sig(dem_steps) +
                         " DEM steps (time.end / time.fluid_step * time.dem_substeps), more than "
                         "2^53, beyond which the step counter is not exact");
  // (Not with coupling.mode = "fluid": there are no grains.)
  if (c.coupling.mode != CouplingMode::fluid) {
    const double v = c.contact.max_impact_speed;
    const double t_pp = hertz_time_grain_grain(c, v);
    const double t_pw = hertz_time_grain_wall(c, v);
    const double t_c = std::min(t_pp, t_pw);
    const double dt = c.time.dem_step();
    if (!(dt <= t_c / 5.0)) {
      const double need = std::ceil(c.time.fluid_step / (t_c / 5.0));
      throw InputError(
          "time.dem_substeps", std::to_string(c.time.dem_substeps),
          "DEM step time.fluid_step / time.dem_substeps = " + sig(dt) +
              " s is above a fifth of the Hertz contact time at contact.max_impact_speed = " +
              num(v) + " m/s (" + (t_pp <= t_pw ? "grain-grain" : "grain-wall") +
              " t_c = " + sig(t_c) + " s, limit " + sig(t_c / 5.0) + " s); use dem_substeps >= " +
              (need < 2e9 ? std::to_string(static_cast<long long>(need)) : sig(need)) +
              " or a smaller fluid_step");
    }
  }

  // [grid], [time]: the fluid grid must resolve the pipe and the fluid step must be stable.
  // D/h >= 8: below it the second-order wall treatment has fewer than four cells per radius
  // and the multigrid's coarse levels lose the pipe (docs/theory/fluid.md). The Courant number
  // uses twice the largest inlet velocity (the Poiseuille centreline peak) against the AB2
  // skew-symmetric scheme's bound 0.5; the viscous number nu dt/h^2 against AB2's 1/12.
  // With fluid.step_control = "adaptive" the Courant number is the solver's (fluid.cfl, checked
  // above), so the Courant rule on time.fluid_step applies to fixed steps only.
  if (c.grid.cell_size) positive("grid.cell_size", *c.grid.cell_size);
  {
    const double h = cell_size(c);
    const double d_over_h = c.pipe.diameter / h;
    if (in_pipe && !(d_over_h >= 8.0)) {
      if (c.grid.cell_size)
        throw InputError("grid.cell_size", num(*c.grid.cell_size),
                         "the fluid grid cannot resolve the pipe: D/h = " + sig(d_over_h) +
                             ", which must be >= 8 (h <= " + sig(c.pipe.diameter / 8.0) + " m)");
      throw InputError("grid.cells_per_diameter", num(c.grid.cells_per_diameter),
                       "the fluid grid cannot resolve the pipe: h = particles.diameter / "
                       "grid.cells_per_diameter = " +
                           sig(h) + " m gives D/h = " + sig(d_over_h) + ", which must be >= 8");
    }
    // The velocity scale: the inlet's (a box with an inflow face, or the pipe), or the initial
    // fluid velocity; a closed or periodic box without either has none to check.
    const double u_scale = std::max(velocity_scale(c), norm(c.initial.fluid_velocity));
    const double u_peak = 2.0 * u_scale;
    const double cfl = u_peak * c.time.fluid_step / h;
    if (c.fluid.step_control == fluid::StepControl::kFixed && u_peak > 0.0 &&
        !(cfl <= fluid::kMaxCourant))
      throw InputError("time.fluid_step", num(c.time.fluid_step),
                       "fluid Courant number 2 U_max dt / h = " + sig(cfl) +
                           " is above 0.5 (U_max = " + num(u_scale) + " m/s, h = " + sig(h) +
                           " m); use fluid_step <= " + sig(fluid::kMaxCourant * h / u_peak) + " s");
    const double nu = c.fluid.viscosity / c.fluid.density;
    const double visc = nu * c.time.fluid_step / (h * h);
    // (Adaptive steps keep nu dt / h^2 <= fluid.diffusion_number in each sub-step themselves.)
    if (c.fluid.step_control == fluid::StepControl::kFixed && !(visc <= fluid::kMaxDiffusionNumber))
      throw InputError(
          "time.fluid_step", num(c.time.fluid_step),
          "viscous number nu dt / h^2 = " + sig(visc) +
              " is above 1/12, the explicit (AB2) diffusion limit; use fluid_step <= " +
              sig(fluid::kMaxDiffusionNumber * h * h / nu) + " s");
  }

  // [insertion]: the slab must lie in the pipe and hold a grain.
  const auto& ins = c.insertion;
  if (!in_pipe && ins.rate != 0.0)
    throw InputError("insertion.rate", num(ins.rate),
                     "insertion fills a slab of the pipe: with domain.kind = \"box\" it must be 0 "
                     "(place grains with initial.grains, initial.grains_file or initial.lattice)");
  const double length = pipe.length();
  if (!(ins.rate >= 0.0 && std::isfinite(ins.rate)))
    throw InputError("insertion.rate", num(ins.rate), "must be finite and >= 0 grains per second");
  if (!(ins.region_start >= 0.0))
    throw InputError("insertion.region_start", num(ins.region_start),
                     "the insertion region must start inside the pipe (>= 0 m from the inlet)");
  if (!(ins.region_length >= c.particles.diameter && std::isfinite(ins.region_length)))
    throw InputError("insertion.region_length", num(ins.region_length),
                     "must be finite and >= particles.diameter = " + num(c.particles.diameter) +
                         " m to hold a grain");
  if (!(ins.region_start < length))
    throw InputError("insertion.region_start", num(ins.region_start),
                     "the insertion region starts beyond the outlet: the pipe's centreline is " +
                         sig(length) + " m long");
  if (!(ins.region_start + ins.region_length <= length))
    throw InputError("insertion.region_length", num(ins.region_length),
                     "the insertion region [" + num(ins.region_start) + ", " +
                         num(ins.region_start + ins.region_length) +
                         "] m ends outside the pipe, whose centreline is " + sig(length) +
                         " m long");
  non_negative("insertion.start_time", ins.start_time);
  if (!(ins.end_time >= ins.start_time))
    throw InputError("insertion.end_time", num(ins.end_time),
                     "must be >= insertion.start_time = " + num(ins.start_time) + " s");
  if (ins.speed) non_negative("insertion.speed", *ins.speed);
  if (!(ins.attempts >= 1))
    throw InputError("insertion.attempts", std::to_string(ins.attempts), "must be >= 1");

  // [output]
  positive("output.every", c.output.every);
  positive_or_inf("output.checkpoint_every", c.output.checkpoint_every);
  positive_or_inf("output.progress_every", c.output.progress_every);
  non_negative("output.fluid_every", c.output.fluid_every);
  (void)steps_per_interval(c, c.output.every, "output.every");
  (void)steps_per_interval(c, c.output.checkpoint_every, "output.checkpoint_every");
  (void)steps_per_interval(c, c.output.fluid_every, "output.fluid_every");
  if (!(c.output.average_start >= 0.0))
    throw InputError("output.average_start", num(c.output.average_start),
                     "must be >= 0 (inf: none)");
  validate_initial_and_stop(c);
  if (solves_fluid(c) && in_pipe) {
    // The grid's size: counts within the index arithmetic (2^48 cells: 70 PB at the solver's
    // 250 B per cell, far beyond any machine; app/preflight.cpp refuses what this one cannot
    // hold).
    {
      const double h = cell_size(c);
      const Vec3 ext = pipe.bounding_box().hi - pipe.bounding_box().lo;
      const double cells =
          (std::ceil(ext.x / h) + 16) * (std::ceil(ext.y / h) + 16) * (std::ceil(ext.z / h) + 16);
      if (!(cells <= 281474976710656.0))
        throw InputError(c.grid.cell_size ? "grid.cell_size" : "grid.cells_per_diameter",
                         c.grid.cell_size ? num(*c.grid.cell_size) : num(c.grid.cells_per_diameter),
                         "the fluid grid would hold " + sig(cells) + " cells (h = " + sig(h) +
                             " m), more than 2^48");
    }
    // The grid's rules (open ends on box faces; a whole number of cells between them).
    try {
      (void)fluid::make_pipe_grid(pipe, cell_size(c));
    } catch (const InputError& e) {
      if (e.key() != "h") throw;
      if (c.grid.cell_size) throw InputError("grid.cell_size", num(*c.grid.cell_size), e.reason());
      throw InputError("grid.cells_per_diameter", num(c.grid.cells_per_diameter), e.reason());
    }
  }

  // [analysis]: ranges ordered.
  for (const auto& [key, r] : {std::pair{"analysis.horizontal", c.analysis.horizontal},
                               std::pair{"analysis.vertical", c.analysis.vertical}}) {
    if (!(std::isfinite(r[0]) && std::isfinite(r[1]) && r[0] < r[1]))
      throw InputError(key, "[" + num(r[0]) + ", " + num(r[1]) + "]",
                       "must be a finite range [lo, hi] with lo < hi");
  }
}

}  // namespace ibdem::io
