// FluidSolver: the projection time step and its diagnostics (see fluid_solver.hpp).
#include "fluid/fluid_solver.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.hpp"
#include "fluid/boundary/box_ghosts.hpp"
#include "fluid/kernels.hpp"

namespace ibdem::fluid {

using grid::FaceState;
using grid::Field;
using grid::RowRun;

double InletSchedule::at(double t) const {
  if (points.empty()) return value;
  if (t <= points.front().first) return points.front().second;
  for (std::size_t i = 1; i < points.size(); ++i)
    if (t <= points[i].first) {
      const auto& [t0, u0] = points[i - 1];
      const auto& [t1, u1] = points[i];
      return t1 > t0 ? u0 + (u1 - u0) * (t - t0) / (t1 - t0) : u1;
    }
  return points.back().second;
}

void check_config(const FluidConfig& c) {
  auto bad = [](const char* key, double v, const char* why) {
    throw InputError(std::string("fluid.") + key, std::to_string(v), why);
  };
  if (!(c.density > 0)) bad("density", c.density, "must be > 0");
  if (!(c.viscosity > 0)) bad("viscosity", c.viscosity, "must be > 0");
  if (!(c.dt > 0)) bad("dt", c.dt, "must be > 0");
  if (!(c.cfl > 0 && c.cfl <= kMaxCourant)) bad("cfl", c.cfl, "must be in (0, 0.5]");
  if (!(c.diffusion_number > 0 && c.diffusion_number < kMaxDiffusionNumber))
    bad("diffusion_number", c.diffusion_number, "must be in (0, 1/12) for AB2 diffusion");
  if (!(c.wall_theta_min > 0 && c.wall_theta_min <= 1))
    bad("wall_theta_min", c.wall_theta_min, "must be in (0, 1]");
  if (!(c.poisson_rel_tol > 0)) bad("poisson_rel_tol", c.poisson_rel_tol, "must be > 0");
  if (!(c.cut_cell_min_fraction >= 0 && c.cut_cell_min_fraction < 0.5))
    bad("cut_cell_min_fraction", c.cut_cell_min_fraction, "must be in [0, 0.5)");
  if (!(c.cut_cell_advection_floor > 0 && c.cut_cell_advection_floor <= 1))
    bad("cut_cell_advection_floor", c.cut_cell_advection_floor, "must be in (0, 1]");
}

namespace {

grid::CutCellOptions cut_options(const FluidConfig& c) {
  grid::CutCellOptions o;
  o.enabled = c.wall_form == WallForm::cut_cell;
  o.min_fraction = c.cut_cell_min_fraction;
  return o;
}

template <class F>
void for_runs(const std::vector<RowRun>& runs, F f) {
  const auto n = static_cast<std::ptrdiff_t>(runs.size());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t r = 0; r < n; ++r) {
    const RowRun run = runs[r];
    for (std::ptrdiff_t i = run.begin; i < run.begin + run.count; ++i) f(i);
  }
}
}  // namespace

FluidSolver::FluidSolver(const grid::Grid& grid, const grid::LevelSet& phi,
                         const FluidConfig& config)
    : grid_(grid),
      config_(config),
      mask_(grid, phi, config.wall_theta_min, cut_options(config)),
      ghost_lines_(ghost_lines(mask_)) {
  check_config(config_);
  mg_ = std::make_unique<Multigrid>(mask_, config_.multigrid);
  const grid::Layout& L = grid_.layout();
  for (int c = 0; c < 3; ++c) {
    u_[c] = Field(L);
    n_[c] = Field(L);
    n_old_[c] = Field(L);
    f_[c] = Field(L);
  }
  p_ = Field(L);
  phi_ = Field(L);
  rhs_ = Field(L);
  solid_fraction_ = Field(L);
  const double h = grid_.h(), ih2 = 1.0 / (h * h);
  for (int c = 0; c < 3; ++c) {
    for (const grid::WallStencil& ws : mask_.wall_faces(c)) {
      WallFace wf;
      wf.index = ws.index;
      double diag = 0.0;
      for (int a = 0; a < 3; ++a) {
        double wm, wp;
        kernels::shortley_weller(ws.theta[a][0], ws.theta[a][1], ih2, wm, wp);
        wf.dw[a] = {wm - ih2, wp - ih2};
        // cut cells: a closed side's neighbour holds a value of its own; the wall value 0 takes
        // its place (its weight drops out)
        if (ws.closed[a][0]) wf.dw[a][0] = -ih2;
        if (ws.closed[a][1]) wf.dw[a][1] = -ih2;
        diag += wm + wp;
      }
      const double cw = diag - 6.0 * ih2;
      wf.cw_implicit = std::max(cw, 0.0);
      wf.cw_explicit = std::min(cw, 0.0);
      wall_[c].push_back(wf);
    }
  }
  // A shaped inflow: the weight of each inflow face, from its centre.
  if (config_.inlet_profile) {
    for (int c = 0; c < 3; ++c)
      for (std::ptrdiff_t idx : mask_.inflow_faces(c)) {
        const grid::Index3 q = L.unindex(idx);
        inflow_shape_[c].push_back(config_.inlet_profile(grid_.face_center(c, q.i, q.j, q.k)));
      }
  }
  // The flux scale: the exact inlet area over the inflow faces' (open, weighted) area; a shaped
  // inflow without an inlet area keeps the uniform one's flux (weights of mean 1).
  {
    std::size_t n_in = 0;
    double open_area = 0.0, weighted = 0.0;  // cut cells: the inflow faces' apertures
    for (int c = 0; c < 3; ++c) {
      const auto& faces = mask_.inflow_faces(c);
      n_in += faces.size();
      for (std::size_t k = 0; k < faces.size(); ++k) {
        const double a = mask_.cut_cell() ? mask_.aperture_data(c)[faces[k]] : 1.0;
        open_area += a;
        weighted += a * (config_.inlet_profile ? inflow_shape_[c][k] : 1.0);
      }
    }
    if (config_.inlet_area > 0) {
      if (n_in > 0 && weighted > 0) inflow_scale_ = config_.inlet_area / (weighted * h * h);
    } else if (config_.inlet_profile && weighted > 0) {
      inflow_scale_ = open_area / weighted;
    }
  }
  apply_inflow(0.0);
  fill_ghosts();
}

void FluidSolver::fill_ghosts() {
  Field* u[3] = {&u_[0], &u_[1], &u_[2]};
  fill_velocity_ghosts(grid_, u, &ghost_lines_);
}

void FluidSolver::apply_inflow(double t) {
  const double speed = config_.inlet.at(t) * inflow_scale_;
  const grid::Layout& L = grid_.layout();
  for (int c = 0; c < 3; ++c) {
    const auto& faces = mask_.inflow_faces(c);
    const bool shaped = !inflow_shape_[c].empty();
    for (std::size_t k = 0; k < faces.size(); ++k) {
      // into the box: +speed on a low face, -speed on a high face
      const std::ptrdiff_t idx = faces[k];
      const grid::Index3 q = L.unindex(idx);
      const double s = shaped ? speed * inflow_shape_[c][k] : speed;
      u_[c][idx] = q[c] == 0 ? s : -s;
    }
  }
}

double FluidSolver::stable_step() const {
  if (config_.step_control == StepControl::kFixed) return config_.dt;
  double speed = 0.0;
  for (int c = 0; c < 3; ++c) {
    double m = 0.0;
    const double* q = u_[c].data();
    const auto& runs = mask_.active_faces(c);
    const auto n = static_cast<std::ptrdiff_t>(runs.size());
#pragma omp parallel for reduction(max : m) schedule(static)
    for (std::ptrdiff_t r = 0; r < n; ++r)
      for (std::ptrdiff_t i = runs[r].begin; i < runs[r].begin + runs[r].count; ++i)
        m = std::max(m, std::abs(q[i]));
    speed += m;
  }
  const double h = grid_.h();
  double dt = std::min(config_.dt, config_.diffusion_number * h * h / nu());
  if (speed > 0) dt = std::min(dt, config_.cfl * h / speed);
  return dt;
}

void FluidSolver::explicit_terms(std::array<Field, 3>& out) {
  const grid::Layout& L = grid_.layout();
  const kernels::Strides s = L.stride;
  const double h = grid_.h(), inv_2h = 0.5 / h, ih2 = 1.0 / (h * h), nu_ = nu();
  const double* u[3] = {u_[0].data(), u_[1].data(), u_[2].data()};
  for (int c = 0; c < 3; ++c) {
    double* n = out[c].data();
    const double* uc = u[c];
    // g_b: the body acceleration and a mean pressure gradient G, -G / rho (a periodic drive).
    const double g =
        config_.body_acceleration[c] - config_.mean_pressure_gradient[c] / config_.density;
    if (mask_.cut_cell()) {
      // advective fluxes through the apertures, over the fluid volume of the face's control
      // volume (the two half cells), but at least cut_cell_advection_floor h^3 (small control
      // volumes: see FluidConfig)
      const double* ap[3] = {mask_.aperture_data(0), mask_.aperture_data(1),
                             mask_.aperture_data(2)};
      const double* vol = mask_.volume_data();
      const std::ptrdiff_t sc = s[c];
      const double kf_min = config_.cut_cell_advection_floor;
      for_runs(mask_.active_faces(c), [&](std::ptrdiff_t f) {
        const double kf = std::max(0.5 * (vol[f] + vol[f - sc]), kf_min);
        n[f] = -kernels::skew_advection_cut(c, u, ap, f, s, inv_2h) / kf +
               nu_ * kernels::laplacian(uc, f, s, ih2) + g;
      });
    } else {
      for_runs(mask_.active_faces(c), [&](std::ptrdiff_t f) {
        n[f] = -kernels::skew_advection(c, u, f, s, inv_2h) +
               nu_ * kernels::laplacian(uc, f, s, ih2) + g;
      });
    }
    // Faces next to the wall: Shortley-Weller off-diagonal weights in place of 1/h^2 (the wall
    // neighbour holds 0, the extra diagonal is implicit, in the predictor).
    const auto nw = static_cast<std::ptrdiff_t>(wall_[c].size());
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t w = 0; w < nw; ++w) {
      const WallFace& wf = wall_[c][w];
      const std::ptrdiff_t f = wf.index;
      double corr = -wf.cw_explicit * uc[f];
      for (int a = 0; a < 3; ++a) corr += wf.dw[a][0] * uc[f - s[a]] + wf.dw[a][1] * uc[f + s[a]];
      n[f] += nu_ * corr;
    }
  }
}

void FluidSolver::predictor(double dt, double b1, double b0) {
  const grid::Layout& L = grid_.layout();
  const kernels::Strides s = L.stride;
  const double inv_h = 1.0 / grid_.h(), inv_rho = 1.0 / config_.density, nu_ = nu();
  const double* p = p_.data();
  for (int c = 0; c < 3; ++c) {
    double* uc = u_[c].data();
    const double* n = n_[c].data();
    const double* no = n_old_[c].data();
    for_runs(mask_.active_faces(c), [&](std::ptrdiff_t f) {
      uc[f] += dt * (b1 * n[f] + b0 * no[f] - inv_rho * kernels::face_gradient(c, p, f, s, inv_h));
    });
    const auto nw = static_cast<std::ptrdiff_t>(wall_[c].size());
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t w = 0; w < nw; ++w) {
      const WallFace& wf = wall_[c][w];
      uc[wf.index] /= 1.0 + dt * nu_ * wf.cw_implicit;
    }
  }
}

void FluidSolver::project(double dt) {
  const grid::Layout& L = grid_.layout();
  const kernels::Strides s = L.stride;
  const double inv_h = 1.0 / grid_.h(), rho = config_.density;
  const double* u[3] = {u_[0].data(), u_[1].data(), u_[2].data()};
  double* b = rhs_.data();
  if (mask_.cut_cell()) {
    const double* ap[3] = {mask_.aperture_data(0), mask_.aperture_data(1), mask_.aperture_data(2)};
    for_runs(mask_.fluid_cells(), [&](std::ptrdiff_t c) {
      b[c] = rho / dt * kernels::divergence_cut(u, ap, c, s, inv_h);
    });
  } else {
    for_runs(mask_.fluid_cells(),
             [&](std::ptrdiff_t c) { b[c] = rho / dt * kernels::divergence(u, c, s, inv_h); });
  }
  const double abs_tol = config_.poisson_abs_div > 0
                             ? rho / dt * config_.poisson_abs_div *
                                   std::sqrt(static_cast<double>(mask_.fluid_cell_count()))
                             : 0.0;
  report_.poisson =
      mg_->solve_pcg(rhs_, phi_, config_.poisson_rel_tol, abs_tol, config_.poisson_max_iter);
  fill_pressure_ghosts(grid_, phi_, &ghost_lines_);
  const double* ph = phi_.data();
  for (int c = 0; c < 3; ++c) {
    double* uc = u_[c].data();
    for_runs(mask_.active_faces(c), [&](std::ptrdiff_t f) {
      uc[f] -= dt / rho * kernels::face_gradient(c, ph, f, s, inv_h);
    });
  }
  double* p = p_.data();
  for_runs(mask_.fluid_cells(), [&](std::ptrdiff_t c) { p[c] += ph[c]; });
  fill_pressure_ghosts(grid_, p_, &ghost_lines_);
}

const StepReport& FluidSolver::step(double dt_max) {
  // 1. time step
  const double dt = std::min(stable_step(), dt_max);
  if (!(dt > 0)) throw Error("FluidSolver::step: dt must be > 0");
  double b1 = 1.0, b0 = 0.0;
  if (have_old_) {
    const double r = dt / dt_old_;
    b1 = 1.0 + 0.5 * r;
    b0 = -0.5 * r;
  }
  // 2. explicit advection + diffusion + body force at t^n
  explicit_terms(n_);
  // 3. predictor (AB2, implicit wall diagonal, old pressure gradient)
  predictor(dt, b1, b0);
  // 4. immersed-boundary hook and face forcing
  if (hook_) hook_(*this, dt);
  for (int c = 0; c < 3; ++c) {
    double* uc = u_[c].data();
    const double* fc = f_[c].data();
    for_runs(mask_.active_faces(c), [&](std::ptrdiff_t f) { uc[f] += dt * fc[f]; });
  }
  // 5. inflow at t^{n+1}; ghosts (the divergence reads the periodic images)
  apply_inflow(time_ + dt);
  fill_ghosts();
  // 6. projection and pressure update
  project(dt);
  fill_ghosts();
  std::swap(n_, n_old_);
  have_old_ = true;
  dt_old_ = dt;
  time_ += dt;
  ++steps_;
  report_.dt = dt;
  report_.max_divergence = max_divergence();
  if (!std::isfinite(report_.max_divergence) || !std::isfinite(report_.poisson.relative_residual))
    throw Error("FluidSolver: the solution is no longer finite at step " + std::to_string(steps_) +
                " (t = " + std::to_string(time_) + " s)");
  return report_;
}

FluidState FluidSolver::state() const {
  auto copy = [](const Field& f) { return std::vector<double>(f.data(), f.data() + f.size()); };
  FluidState s;
  for (int c = 0; c < 3; ++c) {
    s.u[c] = copy(u_[c]);
    s.n_old[c] = copy(n_old_[c]);
  }
  s.p = copy(p_);
  s.phi = copy(phi_);
  s.time = time_;
  s.dt_old = dt_old_;
  s.steps = steps_;
  s.have_old = have_old_;
  return s;
}

void FluidSolver::set_state(const FluidState& s) {
  auto put = [](const std::vector<double>& from, Field& to, const char* what) {
    if (from.size() != to.size())
      throw Error(std::string("FluidSolver::set_state: ") + what + " holds " +
                  std::to_string(from.size()) + " values, the grid needs " +
                  std::to_string(to.size()));
    std::copy(from.begin(), from.end(), to.data());
  };
  for (int c = 0; c < 3; ++c) {
    put(s.u[c], u_[c], "u");
    put(s.n_old[c], n_old_[c], "n_old");
  }
  put(s.p, p_, "p");
  put(s.phi, phi_, "phi");
  time_ = s.time;
  dt_old_ = s.dt_old;
  steps_ = s.steps;
  have_old_ = s.have_old;
}

void FluidSolver::set_velocity(const std::function<double(int, const Vec3&)>& value) {
  const grid::Layout& L = grid_.layout();
  for (int c = 0; c < 3; ++c) {
    u_[c].fill(0.0);
    for (const RowRun& run : mask_.active_faces(c))
      for (std::ptrdiff_t f = run.begin; f < run.begin + run.count; ++f) {
        const grid::Index3 q = L.unindex(f);
        u_[c][f] = value(c, grid_.face_center(c, q.i, q.j, q.k));
      }
  }
  apply_inflow(time_);
  fill_ghosts();
  have_old_ = false;
}

void FluidSolver::set_pressure(const std::function<double(const Vec3&)>& value) {
  const grid::Layout& L = grid_.layout();
  p_.fill(0.0);
  for (const RowRun& run : mask_.fluid_cells())
    for (std::ptrdiff_t c = run.begin; c < run.begin + run.count; ++c) {
      const grid::Index3 q = L.unindex(c);
      p_[c] = value(grid_.cell_center(q.i, q.j, q.k));
    }
  fill_pressure_ghosts(grid_, p_, &ghost_lines_);
}

double FluidSolver::max_divergence() const {
  const kernels::Strides s = grid_.layout().stride;
  const double inv_h = 1.0 / grid_.h();
  const double* u[3] = {u_[0].data(), u_[1].data(), u_[2].data()};
  double m = 0.0;
  const auto& runs = mask_.fluid_cells();
  const auto n = static_cast<std::ptrdiff_t>(runs.size());
  if (mask_.cut_cell()) {
    const double* ap[3] = {mask_.aperture_data(0), mask_.aperture_data(1), mask_.aperture_data(2)};
#pragma omp parallel for reduction(max : m) schedule(static)
    for (std::ptrdiff_t r = 0; r < n; ++r)
      for (std::ptrdiff_t c = runs[r].begin; c < runs[r].begin + runs[r].count; ++c)
        m = std::max(m, std::abs(kernels::divergence_cut(u, ap, c, s, inv_h)));
    return m;
  }
#pragma omp parallel for reduction(max : m) schedule(static)
  for (std::ptrdiff_t r = 0; r < n; ++r)
    for (std::ptrdiff_t c = runs[r].begin; c < runs[r].begin + runs[r].count; ++c)
      m = std::max(m, std::abs(kernels::divergence(u, c, s, inv_h)));
  return m;
}

double FluidSolver::kinetic_energy() const {
  double e = 0.0;
  for (int c = 0; c < 3; ++c) {
    const double* q = u_[c].data();
    const auto& runs = mask_.active_faces(c);
    const auto n = static_cast<std::ptrdiff_t>(runs.size());
#pragma omp parallel for reduction(+ : e) schedule(static)
    for (std::ptrdiff_t r = 0; r < n; ++r)
      for (std::ptrdiff_t i = runs[r].begin; i < runs[r].begin + runs[r].count; ++i)
        e += q[i] * q[i];
  }
  const double h = grid_.h();
  return 0.5 * config_.density * e * h * h * h;
}

double FluidSolver::flow_rate(int c, int slot) const {
  const grid::Layout& L = grid_.layout();
  const int a = (c + 1) % 3, b = (c + 2) % 3;
  double q = 0.0;
  for (int ib = 0; ib < L.n[b]; ++ib)
    for (int ia = 0; ia < L.n[a]; ++ia) {
      int idx3[3];
      idx3[c] = slot;
      idx3[a] = ia;
      idx3[b] = ib;
      const std::ptrdiff_t f = L.index(idx3[0], idx3[1], idx3[2]);
      if (mask_.face(c, f) != FaceState::kInactive)
        q += mask_.cut_cell() ? mask_.aperture_data(c)[f] * u_[c][f] : u_[c][f];
    }
  return q * grid_.h() * grid_.h();
}

double FluidSolver::plane_mean_pressure(int axis, int slot) const {
  const grid::Layout& L = grid_.layout();
  const int a = (axis + 1) % 3, b = (axis + 2) % 3;
  double s = 0.0;
  long n = 0;
  for (int ib = 0; ib < L.n[b]; ++ib)
    for (int ia = 0; ia < L.n[a]; ++ia) {
      int q[3];
      q[axis] = slot;
      q[a] = ia;
      q[b] = ib;
      const std::ptrdiff_t c = L.index(q[0], q[1], q[2]);
      if (mask_.cell(c) == grid::CellState::kFluid) {
        s += p_[c];
        ++n;
      }
    }
  return n > 0 ? s / static_cast<double>(n) : 0.0;
}

}  // namespace ibdem::fluid
