// Cell-centred fluid fields, the y = y0 slice and the time averages (see fluid_fields.hpp).
#include "app/fluid_fields.hpp"

#include <algorithm>
#include <cmath>

#include "io/vtk/vtk_image_data_writer.hpp"

namespace ibdem::app {

fluid::FluidConfig fluid_config(const io::Case& c, const RunDomain& d) {
  // The fluid's own settings as the case read them, and what other tables set.
  fluid::FluidConfig f = c.fluid;
  f.dt = c.time.fluid_step;
  f.inlet = {};
  f.inlet.value = c.inlet.velocity;
  for (const auto& p : c.inlet.schedule) f.inlet.points.emplace_back(p.time, p.velocity);
  f.inlet_area = d.fluid_grid.inlet_area;
  if (c.inlet.profile == io::InletConfig::Profile::parabolic) {
    if (d.pipe) {
      // Poiseuille at the inlet: r from the inlet's axis (the solver samples face centres on
      // the inlet plane).
      const geometry::Plane in = d.pipe->inlet();
      const double r2 = 0.25 * c.pipe.diameter * c.pipe.diameter;
      f.inlet_profile = [in, r2](const Vec3& x) {
        const Vec3 q = x - in.point;
        const Vec3 radial = q - dot(q, in.normal) * in.normal;
        return std::max(0.0, 2.0 * (1.0 - norm2(radial) / r2));
      };
    } else {
      // A box: plane Poiseuille across each transverse axis bounded by walls.
      std::array<bool, 3> walled{};
      for (int a = 0; a < 3; ++a)
        walled[a] = c.domain.faces[a][0] == grid::BoxFaceKind::kWall &&
                    c.domain.faces[a][1] == grid::BoxFaceKind::kWall;
      const Vec3 lo = d.lower, hi = d.upper;
      f.inlet_profile = [walled, lo, hi](const Vec3& x) {
        double w = 1.0;
        for (int a = 0; a < 3; ++a) {
          if (!walled[a]) continue;
          const double s = (x[a] - lo[a]) / (hi[a] - lo[a]);
          w *= std::max(0.0, 6.0 * s * (1.0 - s));
        }
        return w;
      };
    }
  }
  return f;  // no body force: the fluid carries no gravity (DESIGN §1)
}

namespace {

// Velocity at the centre of the cell with linear index idx: each component the mean of the
// cell's low and high faces.
Vec3 centre_velocity(const fluid::FluidSolver& s, std::ptrdiff_t idx) {
  const auto& st = s.grid().layout().stride;
  Vec3 v;
  for (int c = 0; c < 3; ++c) v[c] = 0.5 * (s.u(c)[idx] + s.u(c)[idx + st[c]]);
  return v;
}

double fluid_fraction(const fluid::FluidSolver& s, std::ptrdiff_t idx) {
  return s.mask().cell(idx) == grid::CellState::kFluid ? 1.0 - s.solid_fraction()[idx] : 0.0;
}

CellFields empty_box(const grid::Grid& g) {
  CellFields f;
  f.origin = g.origin();
  f.h = g.h();
  f.cells = {g.n(0), g.n(1), g.n(2)};
  const std::size_t n = g.layout().cell_count();
  f.velocity.assign(n, Vec3{});
  f.pressure.assign(n, 0.0);
  f.fluid_fraction.assign(n, 0.0);
  return f;
}

}  // namespace

CellFields cell_fields(const fluid::FluidSolver& s) {
  const grid::Grid& g = s.grid();
  CellFields f = empty_box(g);
  const int nx = g.n(0), ny = g.n(1), nz = g.n(2);
#pragma omp parallel for schedule(static)
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const std::size_t m = static_cast<std::size_t>(i) +
                              static_cast<std::size_t>(nx) * (j + std::size_t{1} * ny * k);
        const std::ptrdiff_t idx = g.layout().index(i, j, k);
        f.velocity[m] = centre_velocity(s, idx);
        f.pressure[m] = s.mask().cell(idx) == grid::CellState::kFluid ? s.p()[idx] : 0.0;
        f.fluid_fraction[m] = fluid_fraction(s, idx);
      }
  return f;
}

CellFields slice_y(const CellFields& box, double y0) {
  CellFields f;
  f.h = box.h;
  f.origin = box.origin;
  f.origin.y = y0 - 0.5 * box.h;
  const long nx = box.cells[0], ny = box.cells[1], nz = box.cells[2];
  f.cells = {nx, 1, nz};
  // Cell centres y_j = origin.y + (j + 1/2) h: y0 = y_j0 + w h.
  const double t = (y0 - box.origin.y) / box.h - 0.5;
  long j0 = static_cast<long>(std::floor(t));
  double w = t - static_cast<double>(j0);
  if (j0 < 0) {
    j0 = 0;
    w = 0.0;
  }
  if (j0 >= ny - 1) {
    j0 = std::max(0L, ny - 2);
    w = ny > 1 ? 1.0 : 0.0;
  }
  const long j1 = std::min(j0 + 1, ny - 1);
  const std::size_t n = static_cast<std::size_t>(nx * nz);
  f.velocity.resize(n);
  f.pressure.resize(n);
  f.fluid_fraction.resize(n);
  for (long k = 0; k < nz; ++k)
    for (long i = 0; i < nx; ++i) {
      const auto a = static_cast<std::size_t>(i + nx * (j0 + ny * k));
      const auto b = static_cast<std::size_t>(i + nx * (j1 + ny * k));
      const auto m = static_cast<std::size_t>(i + nx * k);
      f.velocity[m] = (1.0 - w) * box.velocity[a] + w * box.velocity[b];
      f.pressure[m] = (1.0 - w) * box.pressure[a] + w * box.pressure[b];
      f.fluid_fraction[m] = (1.0 - w) * box.fluid_fraction[a] + w * box.fluid_fraction[b];
    }
  return f;
}

void write_cell_fields(const std::filesystem::path& path, const CellFields& f, double time,
                       const std::string& prefix) {
  io::VtkImageData img;
  img.origin = f.origin;
  img.spacing = {f.h, f.h, f.h};
  img.cells = f.cells;
  img.time = time;
  img.cell_data = {
      io::Column(prefix + "velocity", std::span<const Vec3>(f.velocity)),
      io::Column(prefix + "pressure", std::span<const double>(f.pressure)),
      io::Column(prefix + "fluid_fraction", std::span<const double>(f.fluid_fraction))};
  io::write_vti(path, img);
}

FluidAverages::FluidAverages(const fluid::FluidSolver& s) {
  std::size_t n = 0;
  for (const auto& run : s.mask().fluid_cells()) {
    offset_.push_back(n);
    n += static_cast<std::size_t>(run.count);
  }
  sum_velocity.assign(n, Vec3{});
  sum_pressure.assign(n, 0.0);
  sum_fluid_fraction.assign(n, 0.0);
}

void FluidAverages::accumulate(const fluid::FluidSolver& s) {
  const auto& runs = s.mask().fluid_cells();
  const double* p = s.p().data();
  const auto nr = static_cast<std::ptrdiff_t>(runs.size());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t r = 0; r < nr; ++r) {
    std::size_t m = offset_[static_cast<std::size_t>(r)];
    const auto& run = runs[static_cast<std::size_t>(r)];
    for (std::ptrdiff_t idx = run.begin; idx < run.begin + run.count; ++idx, ++m) {
      sum_velocity[m] += centre_velocity(s, idx);
      sum_pressure[m] += p[idx];
      sum_fluid_fraction[m] += 1.0 - s.solid_fraction()[idx];
    }
  }
  ++samples_;
}

CellFields FluidAverages::mean(const fluid::FluidSolver& s) const {
  const grid::Grid& g = s.grid();
  CellFields f = empty_box(g);
  if (samples_ == 0) return f;
  const double inv = 1.0 / static_cast<double>(samples_);
  const long nx = g.n(0), ny = g.n(1);
  std::size_t m = 0;
  for (const auto& run : s.mask().fluid_cells())
    for (int q = 0; q < run.count; ++q, ++m) {
      const auto out = static_cast<std::size_t>((run.i + q) + nx * (run.j + ny * run.k));
      f.velocity[out] = inv * sum_velocity[m];
      f.pressure[out] = inv * sum_pressure[m];
      f.fluid_fraction[out] = inv * sum_fluid_fraction[m];
    }
  return f;
}

}  // namespace ibdem::app
