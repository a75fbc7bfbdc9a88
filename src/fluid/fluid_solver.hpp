#pragma once
// FluidSolver: incompressible Navier-Stokes on a masked MAC grid by a second-order projection
// method. The main public header of ibdem::fluid (docs/theory/fluid.md gives the long form).
//
// Equations (DESIGN §3; the paper's fluid, Schnorr Filho et al. 2022, eqs. 1-2, without the IB
// term, which enters through the forcing hook):
//   du/dt + (u . grad) u = -grad p / rho + nu lap u + g_b + f_IB ,   div u = 0 ,
// nu = mu / rho, g_b a body acceleration, f_IB the immersed-boundary forcing (per face).
//
// Space: staggered MAC grid of cubic cells h (Harlow & Welch 1965); second-order central
// differences; advection in skew-symmetric form (Morinishi et al. 1998), so the discrete
// advection conserves kinetic energy; no-slip on the curved pipe wall by the ghost-cell
// (Shortley-Weller) viscous stencil on the MAC faces next to it (Gibou et al. 2002), the wall
// located by linear interpolation of the level set; impermeability by closing the faces between
// fluid and solid cells (flux 0). Box faces: see fluid/boundary/box_ghosts.hpp.
// Wall form cut_cell (FluidConfig::wall_form, default staircase): volume fractions kappa and face
// apertures alpha from the level set (grid/cut_cell.hpp); the face unknown is the mean velocity
// over the face's open part; divergence sum_d (alpha u)^+ - (alpha u)^- over h, Poisson
// coefficients alpha / h^2 (symmetric), gradient update on every open face, advective fluxes
// through the apertures over the control volume's fluid fraction; cells with kappa below
// cut_cell_min_fraction are solid (docs/theory/fluid.md, "The cut-cell wall").
//
// Time (pressure-increment projection, van Kan 1986; Brown, Cortez & Minion 2001), step n -> n+1:
//   1. dt: fixed, or CFL-adaptive;
//   2. N^n = -A(u^n) + nu L_e(u^n) + g_b  (explicit advection + diffusion);
//   3. predictor, Adams-Bashforth 2 (variable-step weights b1 = 1 + r/2, b0 = -r/2, r = dt/dt_old):
//        (1 + dt nu c_w) u* = u^n + dt (b1 N^n + b0 N^{n-1} - grad p^{n-1/2} / rho),
//      c_w >= 0 the extra wall diagonal of the Shortley-Weller stencil, taken implicitly;
//   4. forcing hook (IB): may change u*; then u* += dt f (face forcing field);
//   5. inflow faces get U(t^{n+1});
//   6. projection: L phi = rho/dt div u*  (MG-PCG, warm start);
//        u^{n+1} = u* - dt/rho grad phi ,  p^{n+1/2} = p^{n-1/2} + phi .
// Explicit diffusion needs nu dt / h^2 < 1/12 (AB2); at the paper's h = 1 mm, dt = 1e-3 s,
// nu = 1e-6 m2/s it is 1e-3.
#include <array>
#include <functional>
#include <memory>
#include <vector>

#include "fluid/boundary/box_ghosts.hpp"
#include "fluid/fluid_config.hpp"
#include "fluid/poisson/multigrid.hpp"
#include "grid/field.hpp"
#include "grid/fluid_mask.hpp"

namespace ibdem::fluid {

/// The solver's evolving state as plain data, for checkpoints: after set_state(state()) a solver
/// built on the same grid, level set and config takes bit-identical steps. Fields are whole
/// layouts (ghosts included, x fastest), so nothing has to be rebuilt. Not included: the face
/// forcing and the solid fraction (inputs the coupling sets before each step) and the last
/// StepReport.
struct FluidState {
  std::array<std::vector<double>, 3> u;      // face velocities u^n, m/s
  std::array<std::vector<double>, 3> n_old;  // AB2 history N^{n-1} (explicit terms), m/s2
  std::vector<double> p;                     // pressure p^{n-1/2}, Pa
  std::vector<double> phi;                   // last pressure increment (Poisson warm start), Pa
  double time = 0.0;                         // s
  double dt_old = 0.0;                       // the last step, s
  long steps = 0;
  bool have_old = false;  // n_old holds a history (false: the next step is Euler)
};

/// What one step did (for logs and tests).
struct StepReport {
  double dt = 0.0;              // s
  SolveReport poisson;          // pressure solve of the step
  double max_divergence = 0.0;  // max |div u^{n+1}| over fluid cells, 1/s
};

class FluidSolver {
 public:
  /// grid: the box; phi: fluid level set (empty: the whole box is fluid).
  FluidSolver(const grid::Grid& grid, const grid::LevelSet& phi, const FluidConfig& config);

  /// Advance one step (see the algorithm above); the step is at most dt_max (e.g. to land on an
  /// output time), which the variable-step AB2 weights accommodate.
  const StepReport& step(double dt_max = 1e300);

  /// The step the next step() takes without dt_max: the fixed step config().dt, or with
  /// kCflAdaptive min(dt, cfl h / sum_c max |u_c|, diffusion_number h^2 / nu) over the active
  /// faces (step 1 of the algorithm). The one definition of the fluid's step limits: drivers
  /// that plan sub-steps ask it.
  double stable_step() const;

  // --- state ---
  double time() const { return time_; }
  long steps() const { return steps_; }
  const grid::Grid& grid() const { return grid_; }
  const grid::FluidMask& mask() const { return mask_; }
  const FluidConfig& config() const { return config_; }
  double nu() const { return config_.viscosity / config_.density; }
  /// Face velocity component c (m/s) at the low-c face of each cell; inactive faces hold 0.
  grid::Field& u(int c) { return u_[c]; }
  const grid::Field& u(int c) const { return u_[c]; }
  /// Pressure at t^{n-1/2} after step n (cell centres), Pa.
  grid::Field& p() { return p_; }
  const grid::Field& p() const { return p_; }
  const StepReport& last_report() const { return report_; }
  Multigrid& poisson() { return *mg_; }

  // --- hooks for the immersed-boundary coupling ---
  /// Forcing per unit mass on each face, added to u* (times dt) before the projection, m/s2.
  grid::Field& face_forcing(int c) { return f_[c]; }
  /// Solid volume fraction of each cell (0 = fluid), owned here, filled by the coupling.
  grid::Field& solid_fraction() { return solid_fraction_; }
  const grid::Field& solid_fraction() const { return solid_fraction_; }
  /// Called after the predictor (u holds u*) and before the face forcing and the projection.
  void set_forcing_hook(std::function<void(FluidSolver&, double dt)> hook) {
    hook_ = std::move(hook);
  }

  // --- checkpoints ---
  /// A copy of the evolving state (see FluidState).
  FluidState state() const;
  /// Restore a state from state() of a solver on the same grid; throws Error on a size mismatch.
  void set_state(const FluidState& s);

  // --- set-up and diagnostics ---
  /// Set every active face to value(c, face centre) and every other face to 0 (inflow faces
  /// get the inlet value at the current time); resets the AB2 history.
  void set_velocity(const std::function<double(int c, const Vec3& x)>& value);
  /// Set the pressure at cell centres (fluid cells; 0 elsewhere).
  void set_pressure(const std::function<double(const Vec3& x)>& value);
  /// Discrete divergence of the current face velocities, max |.| over fluid cells, 1/s.
  double max_divergence() const;
  /// Kinetic energy 0.5 rho sum u_c^2 h^3 over active faces, J.
  double kinetic_energy() const;
  /// Volume flux through the plane of c-faces with slot index `slot` along c, m3/s.
  double flow_rate(int c, int slot) const;
  /// Mean pressure of the fluid cells with index `slot` along `axis`, Pa.
  double plane_mean_pressure(int axis, int slot) const;
  /// Number of fluid cells times steps: one "cell update" per fluid cell per step.
  std::size_t fluid_cells() const { return mask_.fluid_cell_count(); }

 private:
  struct WallFace {
    std::ptrdiff_t index = 0;
    std::array<std::array<double, 2>, 3> dw{};  // Shortley-Weller weight minus 1/h^2
    // extra diagonal sum_d 2/(th_m th_p h^2) - 6/h^2, split: its positive part is implicit, a
    // negative part (theta > 1) explicit
    double cw_implicit = 0.0, cw_explicit = 0.0;
  };
  void explicit_terms(std::array<grid::Field, 3>& n_out);
  void predictor(double dt, double b1, double b0);
  void apply_inflow(double t);
  void project(double dt);
  void fill_ghosts();

  grid::Grid grid_;
  FluidConfig config_;
  grid::FluidMask mask_;
  GhostLines ghost_lines_;  // the box-face lines whose ghosts a fluid stencil reads
  std::unique_ptr<Multigrid> mg_;
  std::array<grid::Field, 3> u_, n_, n_old_, f_;
  grid::Field p_, phi_, rhs_, solid_fraction_;
  std::array<std::vector<WallFace>, 3> wall_;
  std::function<void(FluidSolver&, double)> hook_;
  double inflow_scale_ = 1.0;
  std::array<std::vector<double>, 3> inflow_shape_;  // per inflow face (config.inlet_profile)
  double time_ = 0.0, dt_old_ = 0.0;
  long steps_ = 0;
  bool have_old_ = false;
  StepReport report_;
};

}  // namespace ibdem::fluid
