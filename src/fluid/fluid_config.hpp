#pragma once
// FluidConfig: parameters of the single-phase fluid solver (one struct per case-file section,
// SI units, defaults from the paper where it gives them: water, fixed step 1e-3 s).
#include <functional>
#include <utility>
#include <vector>

#include "core/vec3.hpp"
#include "fluid/poisson/multigrid.hpp"

namespace ibdem::fluid {

/// Piecewise-linear schedule of the inlet speed: (time s, speed m/s) pairs in increasing time;
/// constant before the first and after the last point. Empty: the constant `value`.
struct InletSchedule {
  double value = 0.0;                             // m/s, used when `points` is empty
  std::vector<std::pair<double, double>> points;  // (t s, U m/s)
  double at(double t) const;
};

/// The stability limits of the explicit step, one definition each (the case rules of
/// io::validate and the solver's own checks use them):
/// the Courant number sum_c |u_c| dt / h of the AB2 step of the skew-symmetric advection (the
/// case rule applies it to 2 U_max dt / h, the Poiseuille peak; docs/validation/stability.md
/// measures how much of it is stable), and the viscous number nu dt / h^2 of AB2 diffusion.
inline constexpr double kMaxCourant = 0.5;
inline constexpr double kMaxDiffusionNumber = 1.0 / 12.0;

/// How the step dt is chosen.
enum class StepControl {
  kFixed,        // dt = FluidConfig::dt every step (the paper's choice)
  kCflAdaptive,  // dt = min(dt, cfl h / sum_c max|u_c|, diffusion_number h^2 / nu)
};

/// How the pipe wall enters the discretisation (docs/theory/fluid.md, "The cut-cell wall").
enum class WallForm {
  /// cells fluid by the sign of the level set at their centre, faces between fluid and solid
  /// cells closed: continuity, advection and the pressure gradient see a staircase wall (only the
  /// viscous term sees the true wall, by the Shortley-Weller stencil). The default.
  staircase,
  /// embedded boundary: cell volume fractions and face apertures from the level set (second
  /// order); continuity, the pressure Poisson operator and the advective fluxes weighted by the
  /// apertures; viscous term Shortley-Weller; cells below cut_cell_min_fraction are solid.
  cut_cell,
};

struct FluidConfig {
  double density = 1000.0;        // rho, kg/m3
  double viscosity = 1.0e-3;      // dynamic viscosity mu, Pa s
  Vec3 body_acceleration{};       // volume force per unit mass, m/s2
  Vec3 mean_pressure_gradient{};  // G, Pa/m: a mean pressure gradient that drives the flow
                                  // (periodic boxes); it enters as the body acceleration -G/rho
  double dt = 1.0e-3;             // time step (fixed), or its upper bound (adaptive), s
  StepControl step_control = StepControl::kFixed;
  double cfl = 0.3;                // Courant number target for kCflAdaptive
  double diffusion_number = 0.08;  // nu dt / h^2 bound for kCflAdaptive (AB2 diffusion: < 1/12)

  InletSchedule inlet;  // speed normal to every inflow box face, into the box, m/s
  /// The inflow's shape over the inflow faces, a dimensionless weight of the speed at a face
  /// centre (e.g. 2 (1 - r^2/R^2) for a pipe's Poiseuille profile); empty: uniform. A shaped
  /// inflow is normalised so that its flux is the uniform one's (inlet_area, or the faces' area).
  std::function<double(const Vec3&)> inlet_profile;
  /// > 0: the inflow face speed is scaled so that the volume flux equals speed * inlet_area
  /// (e.g. pi D^2 / 4 for a pipe: the staircase of inlet faces then carries the exact flux), m2.
  double inlet_area = 0.0;

  double wall_theta_min = 0.05;  // smallest wall distance / h in the ghost-cell stencil
  WallForm wall_form = WallForm::staircase;
  /// cut_cell only, the small-cell rule: a cell whose fluid volume fraction is below this is
  /// solid (its faces closed), in [0, 0.5)
  double cut_cell_min_fraction = 0.01;
  /// cut_cell only: the advective term of a face is its control volume's flux sum over
  /// max(kappa_f, this) h^3 (kappa_f the control volume's fluid fraction), in (0, 1]. Below it the
  /// update is not conservative, but the slivers along the wall (kappa_f ~ 0.01) no longer get
  /// spurious speeds (0.43 m/s at U = 0.1 m/s in the elbow at h = 2 mm with 0.01; docs).
  double cut_cell_advection_floor = 0.5;

  double poisson_rel_tol = 1e-8;  // ||b - A phi|| / ||b||
  double poisson_abs_div = 0.0;   // also stop when the rms divergence left is below this, 1/s
  int poisson_max_iter = 200;
  MultigridOptions multigrid;
};

/// The rules of a FluidConfig on its own values (InputError naming "fluid.<member>"): the one
/// definition, applied by the solver's constructor and by io::validate for a case.
void check_config(const FluidConfig& c);

}  // namespace ibdem::fluid
