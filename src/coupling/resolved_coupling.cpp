// ResolvedCoupling (resolved_coupling.hpp; docs/theory/coupling.md).
#include "coupling/resolved_coupling.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>

#include "core/error.hpp"
#include "fluid/kernels.hpp"

namespace ibdem::coupling {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Fractions of sphere s over the control volumes where keep(i,j,k) holds, normalised over those
// (the fluid sees the exact volume also where part of the smeared surface falls into the pipe
// wall's cells). A sphere whose raw volume in the domain falls short by more than 10% (or more
// than its kept partial cells can absorb) is leaving it through an open end or pressed into a
// wall: it is normalised over the whole lattice instead and the cells outside dropped, so the
// fluid sees the part of the sphere that is inside. Never throws for a sphere with r >= h.
template <class Keep>
void fractions_in_domain(const Sphere& s, const UniformGrid& g, SolidFractionList& out,
                         const SolidFractionOptions& options, Keep&& keep) {
  solid_fraction(s, g, out, {options.curvature_correction, false}, keep);
  if (!options.normalise) return;
  const double h3 = g.h * g.h * g.h, v = sphere_volume(s.r);
  if (out.raw_volume >= 0.9 * v) {
    double s1 = 0.0, s2 = 0.0;
    for (const CellWeight& w : out.cells) {
      s1 += w.alpha;
      s2 += w.alpha * (1.0 - w.alpha);
    }
    const double lambda = s2 > 0.0 ? (v / h3 - s1) / s2 : 0.0;
    if (std::abs(lambda) <= 1.0) {  // else: too few partial cells kept to absorb the rest
      out.lambda = lambda;
      for (CellWeight& w : out.cells) w.alpha += lambda * w.alpha * (1.0 - w.alpha);
      return;
    }
  }
  solid_fraction(s, g, out, options);
  std::erase_if(out.cells, [&](const CellWeight& w) { return !keep(w.i, w.j, w.k); });
}

}  // namespace

UniformGrid ResolvedCoupling::lattice_of(const grid::Grid& g) {
  return UniformGrid{g.origin(), g.h(), g.n()};
}

ResolvedCoupling::ResolvedCoupling(fluid::FluidSolver& fluid, const CouplingOptions& options)
    : fluid_(fluid), options_(options), cells_(lattice_of(fluid.grid())) {
  const grid::Layout& L = fluid_.grid().layout();
  for (int c = 0; c < 3; ++c) alpha_sum_[c] = grid::Field(L);
}

// Periodic axes wrap the index into the box; on other axes an index outside the slots of the
// lattice (faces: [0, n] along c, [0, n) across) is not part of the domain.
bool ResolvedCoupling::wrap(int c, int& i, int& j, int& k) const {
  const grid::Grid& g = fluid_.grid();
  int* idx[3] = {&i, &j, &k};
  for (int a = 0; a < 3; ++a) {
    int& q = *idx[a];
    if (g.periodic(a)) {
      const int n = g.n(a);
      q = ((q % n) + n) % n;
    } else {
      const int end = c < 0 ? g.n(a) : grid::face_slot_end(g, c, a);
      if (q < 0 || q >= end) return false;
    }
  }
  return true;
}

void ResolvedCoupling::compute_fractions(std::span<const Body> bodies) {
  const std::size_t n = bodies.size();
  if (data_.size() < n) data_.resize(n);
  const grid::FluidMask& mask = fluid_.mask();
  const grid::Layout& L = fluid_.grid().layout();
  const std::ptrdiff_t nb = static_cast<std::ptrdiff_t>(n);
  // An exception must not leave an OpenMP region (std::terminate): the first is kept and
  // rethrown after the loop, so that the driver can report it and keep its last checkpoint.
  std::exception_ptr error;
#pragma omp parallel for schedule(dynamic, 4)
  for (std::ptrdiff_t b = 0; b < nb; ++b) {
    try {
      const Body& body = bodies[static_cast<std::size_t>(b)];
      BodyData& d = data_[static_cast<std::size_t>(b)];
      const Sphere s{body.motion.x, body.radius};
      for (int c = 0; c < 3; ++c) {
        const UniformGrid fg = face_grid(cells_, c);
        auto keep = [&](int i, int j, int k) {
          if (!wrap(c, i, j, k)) return false;
          return mask.face(c, L.index(i, j, k)) == grid::FaceState::kActive;
        };
        fractions_in_domain(s, fg, d.faces[c], options_.fractions, keep);
        d.face_index[c].resize(d.faces[c].cells.size());
        for (std::size_t m = 0; m < d.faces[c].cells.size(); ++m) {
          CellWeight w = d.faces[c].cells[m];
          wrap(c, w.i, w.j, w.k);
          d.face_index[c][m] = L.index(w.i, w.j, w.k);
        }
      }
      fractions_in_domain(s, cells_, d.cells, options_.fractions, [&](int i, int j, int k) {
        if (!wrap(-1, i, j, k)) return false;
        return mask.cell(L.index(i, j, k)) == grid::CellState::kFluid;
      });
    } catch (...) {
#pragma omp critical(ibdem_coupling_error)
      if (!error) error = std::current_exception();
    }
  }
  if (error) std::rethrow_exception(error);
  clip_overlaps(n);

  // Cell solid fraction (void fraction output): sum over spheres, clipped to 1. Only the cells
  // written at the last step are cleared (the field is the coupling's alone).
  grid::Field& sf = fluid_.solid_fraction();
  for (std::ptrdiff_t idx : touched_cells_) sf[idx] = 0.0;
  touched_cells_.clear();
  for (std::size_t b = 0; b < n; ++b) {
    for (CellWeight w : data_[b].cells.cells) {
      wrap(-1, w.i, w.j, w.k);
      const std::ptrdiff_t idx = L.index(w.i, w.j, w.k);
      double& a = sf[idx];
      if (a == 0.0) touched_cells_.push_back(idx);
      a = std::min(1.0, a + w.alpha);
    }
  }
}

// Where spheres overlap a face (touching grains share the faces between them), the fractions
// are scaled so that they sum to at most 1 (ib/direct_forcing.hpp, clipped_fraction).
void ResolvedCoupling::clip_overlaps(std::size_t n) {
  if (n < 2) return;
  for (int c = 0; c < 3; ++c) {
    double* sum = alpha_sum_[c].data();
    bool any = false;
    for (std::size_t b = 0; b < n; ++b) {
      const auto& cells = data_[b].faces[c].cells;
      const auto& index = data_[b].face_index[c];
      for (std::size_t m = 0; m < cells.size(); ++m) {
        sum[index[m]] += cells[m].alpha;
        any = any || sum[index[m]] > 1.0;
      }
    }
    for (std::size_t b = 0; b < n; ++b) {
      auto& cells = data_[b].faces[c].cells;
      const auto& index = data_[b].face_index[c];
      for (std::size_t m = 0; m < cells.size(); ++m) {
        if (any) cells[m].alpha = clipped_fraction(cells[m].alpha, sum[index[m]]);
      }
    }
    for (std::size_t b = 0; b < n; ++b) {
      for (std::ptrdiff_t idx : data_[b].face_index[c]) sum[idx] = 0.0;
    }
  }
}

void ResolvedCoupling::internal_sums(std::span<const Body> bodies, std::vector<Vec3>& momentum,
                                     std::vector<Vec3>& moment) const {
  const double h = cells_.h, h3 = h * h * h;
  momentum.assign(bodies.size(), Vec3{});
  moment.assign(bodies.size(), Vec3{});
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    const BodyData& d = data_[b];
    Vec3 sum, rxu;
    for (int c = 0; c < 3; ++c) {
      const double* u = fluid_.u(c).data();
      const UniformGrid fg = face_grid(cells_, c);
      const auto& cells = d.faces[c].cells;
      for (std::size_t m = 0; m < cells.size(); ++m) {
        Vec3 uv;
        uv[c] = cells[m].alpha * u[d.face_index[c][m]];
        sum += uv;
        rxu += cross(fg.center(cells[m].i, cells[m].j, cells[m].k) - bodies[b].motion.x, uv);
      }
    }
    momentum[b] = sum * h3;
    moment[b] = rxu * h3;
  }
}

// Direct forcing on u* (the fluid's face velocities inside its hook), serially in body order;
// records the forcing's reaction on each body in forces_.
void ResolvedCoupling::apply_forcing(std::span<const Body> bodies, double dt) {
  const double h3 = cells_.h * cells_.h * cells_.h;
  const double rho = fluid_.config().density;
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    const BodyData& d = data_[b];
    const RigidMotion& m = bodies[b].motion;
    Vec3 sum_f, sum_rxf;
    for (int c = 0; c < 3; ++c) {
      double* u = fluid_.u(c).data();
      const UniformGrid fg = face_grid(cells_, c);
      const auto& cells = d.faces[c].cells;
      for (std::size_t m_ = 0; m_ < cells.size(); ++m_) {
        const CellWeight& w = cells[m_];
        const Vec3 xf = fg.center(w.i, w.j, w.k);
        double& uf = u[d.face_index[c][m_]];
        const double f =
            direct_forcing(w.alpha, uf, rigid_velocity(m, xf, c), dt, options_.forcing_time);
        uf += dt * f;
        Vec3 fv;
        fv[c] = f;
        sum_f += fv;
        sum_rxf += cross(xf - m.x, fv);
      }
    }
    forces_[b] = {sum_f * (-rho * h3), sum_rxf * (-rho * h3)};
  }
}

// The paper's form (its eq. 6, CFDEM): sum alpha (-grad p + mu lap u) h^3 over the covered faces,
// with the pressure p^{n+1/2} and the velocity u^{n+1} after the step. The seven-point Laplacian
// ignores the pipe wall's ghost-cell stencil (a sphere's faces are rarely next to the wall).
void ResolvedCoupling::paper_forces(std::span<const Body> bodies) {
  const grid::Grid& g = fluid_.grid();
  const double h = g.h(), h3 = h * h * h, inv_h = 1.0 / h, inv_h2 = inv_h * inv_h;
  const double mu = fluid_.config().viscosity;
  const fluid::kernels::Strides s = g.layout().stride;
  const double* p = fluid_.p().data();
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    const BodyData& d = data_[b];
    Vec3 sum, rxf;
    for (int c = 0; c < 3; ++c) {
      const double* u = fluid_.u(c).data();
      const UniformGrid fg = face_grid(cells_, c);
      const auto& cells = d.faces[c].cells;
      for (std::size_t m = 0; m < cells.size(); ++m) {
        const std::ptrdiff_t f = d.face_index[c][m];
        Vec3 fv;
        fv[c] = cells[m].alpha * (-fluid::kernels::face_gradient(c, p, f, s, inv_h) +
                                  mu * fluid::kernels::laplacian(u, f, s, inv_h2));
        sum += fv;
        rxf += cross(fg.center(cells[m].i, cells[m].j, cells[m].k) - bodies[b].motion.x, fv);
      }
    }
    forces_[b] = {sum * h3, rxf * h3};
  }
}

std::span<const ForceTorque> ResolvedCoupling::step(std::span<const Body> bodies, double dt_max) {
  const auto t0 = std::chrono::steady_clock::now();
  forces_.assign(bodies.size(), ForceTorque{});
  compute_fractions(bodies);
  timings_.fractions = seconds_since(t0);

  const auto t1 = std::chrono::steady_clock::now();
  const bool internal = options_.force_model == ForceModel::forcing && options_.internal_fluid;
  if (internal) internal_sums(bodies, momentum_old_, moment_old_);
  double forcing_time = seconds_since(t1);

  double hook_time = 0.0;
  fluid_.set_forcing_hook([&](fluid::FluidSolver&, double dt) {
    const auto th = std::chrono::steady_clock::now();
    apply_forcing(bodies, dt);
    hook_time += seconds_since(th);
  });
  const auto t2 = std::chrono::steady_clock::now();
  const double dt = fluid_.step(dt_max).dt;
  const double step_time = seconds_since(t2);
  fluid_.set_forcing_hook({});

  const auto t3 = std::chrono::steady_clock::now();
  const double rho = fluid_.config().density;
  if (options_.force_model == ForceModel::paper) {
    paper_forces(bodies);
  } else if (internal) {
    internal_sums(bodies, momentum_new_, moment_new_);
    for (std::size_t b = 0; b < bodies.size(); ++b) {
      forces_[b].force += (momentum_new_[b] - momentum_old_[b]) * (rho / dt);
      forces_[b].torque += (moment_new_[b] - moment_old_[b]) * (rho / dt);
    }
  }
  // use_torque off (CFDEM's ShirgaonkarIB without useTorque): the torque is computed as always,
  // so that the force's operations are the same, then dropped.
  if (!options_.use_torque) {
    for (ForceTorque& ft : forces_) ft.torque = Vec3{};
  }
  forcing_time += hook_time + seconds_since(t3);
  timings_.forcing = forcing_time;
  timings_.fluid = step_time - hook_time;
  return forces_;
}

double ResolvedCoupling::face_volume(std::size_t b, int c) const {
  if (b >= forces_.size()) throw Error("ResolvedCoupling::face_volume: no such body");
  double sum = 0.0;
  for (const CellWeight& w : data_[b].faces[c].cells) sum += w.alpha;
  return sum * cells_.h * cells_.h * cells_.h;
}

Vec3 ResolvedCoupling::internal_momentum(std::size_t b) const {
  if (b >= forces_.size()) throw Error("ResolvedCoupling::internal_momentum: no such body");
  const double h3 = cells_.h * cells_.h * cells_.h;
  Vec3 sum;
  for (int c = 0; c < 3; ++c) {
    const double* u = fluid_.u(c).data();
    const auto& cells = data_[b].faces[c].cells;
    for (std::size_t m = 0; m < cells.size(); ++m)
      sum[c] += cells[m].alpha * u[data_[b].face_index[c][m]];
  }
  return sum * h3;
}

}  // namespace ibdem::coupling
