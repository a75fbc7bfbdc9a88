// elbow_flow: water (no grains) through the paper's elbow (DESIGN §2) at inlet speed U, on the
// uniform MAC grid of the fluid solver; writes a time series (flow rates, plane-mean pressures,
// pressure drop, solver statistics), time-averaged axial velocity profiles in the bend plane
// y = 0, optional VTK images, and the step timing (cell-updates per second).
//
// Steps:
//   1. parse the options (--key value; unknown keys are errors) and print them;
//   2. build the pipe (PipeSpec::paper_elbow) and the grid: cubic cells h over the pipe's
//      bounding box, the inlet plane x = 0 and the outlet plane z = 0.1524 on box faces, the
//      other sides padded with solid cells to multiples of 16 cells (multigrid levels);
//   3. build the solver: inflow (uniform U, exact flux U pi D^2 / 4) at x = 0, outflow at the top;
//   4. step to t_end, recording the series every `report_every` steps and accumulating the time
//      averages from `average_from`;
//   5. write profiles.csv (and the timing) to the output folder.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "core/constants.hpp"
#include "core/error.hpp"
#include "fluid/fluid_solver.hpp"
#include "geometry/pipe_path.hpp"
#include "io/vtk/vtk_image_data_writer.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace {

using namespace ibdem;

struct Options {
  double U = 0.06;             // inlet speed, m/s
  double h = 1e-3;             // cell size, m
  double t_end = 1.0;          // s
  double dt = 1e-3;            // s (fixed; the upper bound when adaptive)
  int adaptive = 0;            // 1: CFL-adaptive step
  double cfl = 0.3;            // for adaptive
  double ramp = 0.0;           // s: inlet speed ramped linearly from 0 to U over this time
  double average_from = -1.0;  // s: start of the time averages (< 0: the last half)
  long max_steps = -1;         // stop after this many steps (< 0: no limit)
  int report_every = 50;       // steps between series rows
  double vtk_every = 0.0;      // s between VTK images (0: none)
  double tol = 1e-8;           // Poisson relative residual
  int smooth = 2;              // multigrid pre- and post-smoothing sweeps
  double omega = 1.0;          // red-black SOR factor
  std::string out = "elbow_out";
};

Options parse(int argc, char** argv) {
  Options o;
  std::map<std::string, std::string> kv;
  for (int i = 1; i < argc; ++i) {
    std::string k = argv[i];
    if (k == "--help" || k == "-h") {
      std::printf(
          "elbow_flow [--U m/s] [--h m] [--t_end s] [--dt s] [--adaptive 0|1] [--cfl c]\n"
          "           [--ramp s] [--average_from s] [--max_steps n] [--report_every n]\n"
          "           [--vtk_every s] [--tol r] [--smooth n] [--omega w] [--out dir]\n");
      std::exit(0);
    }
    if (k.rfind("--", 0) != 0 || i + 1 >= argc) throw InputError(k, "", "expected --key value");
    kv[k.substr(2)] = argv[++i];
  }
  auto num = [&](const char* key, double& v) {
    auto it = kv.find(key);
    if (it == kv.end()) return;
    v = std::stod(it->second);
    kv.erase(it);
  };
  auto integer = [&](const char* key, auto& v) {
    auto it = kv.find(key);
    if (it == kv.end()) return;
    v = static_cast<std::remove_reference_t<decltype(v)>>(std::stol(it->second));
    kv.erase(it);
  };
  num("U", o.U);
  num("h", o.h);
  num("t_end", o.t_end);
  num("dt", o.dt);
  integer("adaptive", o.adaptive);
  num("cfl", o.cfl);
  num("ramp", o.ramp);
  num("average_from", o.average_from);
  integer("max_steps", o.max_steps);
  integer("report_every", o.report_every);
  num("vtk_every", o.vtk_every);
  num("tol", o.tol);
  integer("smooth", o.smooth);
  num("omega", o.omega);
  if (auto it = kv.find("out"); it != kv.end()) {
    o.out = it->second;
    kv.erase(it);
  }
  if (!kv.empty()) throw InputError(kv.begin()->first, kv.begin()->second, "unknown option");
  if (o.average_from < 0) o.average_from = 0.5 * o.t_end;
  return o;
}

int round_up(int n, int m) { return (n + m - 1) / m * m; }

/// Slot index of the cell layer containing coordinate x along axis a.
int slot_of(const grid::Grid& g, int a, double x) {
  const int s = static_cast<int>(std::floor((x - g.origin()[a]) / g.h()));
  return std::clamp(s, 0, g.n(a) - 1);
}

/// A line of cell centres in the plane y = 0 (the cell layer nearest to it) along axis `along`,
/// at coordinate `at` of axis `across`; the velocity component `comp` averaged from its two faces.
struct Profile {
  std::string name;
  int along, across, comp;
  double at;
  std::vector<double> sum;
};

}  // namespace

int main(int argc, char** argv) try {
  // 1. options
  const Options o = parse(argc, argv);
  int threads = 1;
#ifdef _OPENMP
  threads = omp_get_max_threads();
#endif
  std::printf(
      "elbow_flow: U = %g m/s, h = %g m, t_end = %g s, dt = %g s (%s), ramp = %g s, "
      "averages from %g s, threads = %d, out = %s\n",
      o.U, o.h, o.t_end, o.dt, o.adaptive ? "CFL-adaptive" : "fixed", o.ramp, o.average_from,
      threads, o.out.c_str());

  // 2. pipe and grid
  const geometry::PipePath pipe(geometry::PipeSpec::paper_elbow());
  const geometry::Aabb box = pipe.bounding_box();
  const double h = o.h, D = pipe.diameter();
  const double x0 = pipe.inlet().point.x, ztop = pipe.outlet().point.z;
  const int nx = round_up(static_cast<int>(std::ceil((box.hi.x - x0) / h)) + 1, 16);
  const int ny = round_up(static_cast<int>(std::ceil((box.hi.y - box.lo.y) / h)) + 2, 16);
  const int nz = round_up(static_cast<int>(std::ceil((ztop - box.lo.z) / h)) + 1, 16);
  auto faces = grid::all_faces(grid::BoxFaceKind::kWall);
  faces[0][0] = grid::BoxFaceKind::kInflow;
  faces[2][1] = grid::BoxFaceKind::kOutflow;
  const grid::Grid g({x0, -0.5 * ny * h, ztop - nz * h}, h, {nx, ny, nz}, faces);

  // 3. solver
  fluid::FluidConfig cfg;  // water: rho = 1000 kg/m3, mu = 1e-3 Pa s (paper, Table 4)
  cfg.dt = o.dt;
  cfg.step_control = o.adaptive ? fluid::StepControl::kCflAdaptive : fluid::StepControl::kFixed;
  cfg.cfl = o.cfl;
  cfg.inlet.value = o.U;
  if (o.ramp > 0) cfg.inlet.points = {{0.0, 0.0}, {o.ramp, o.U}};
  cfg.inlet_area = 0.25 * kPi * D * D;
  cfg.poisson_rel_tol = o.tol;
  cfg.multigrid.pre_smooth = cfg.multigrid.post_smooth = o.smooth;
  cfg.multigrid.relaxation = o.omega;
  const auto t_build = std::chrono::steady_clock::now();
  fluid::FluidSolver s(
      g, [&pipe](const Vec3& x) { return pipe.signed_distance(x); }, cfg);
  const double build_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t_build).count();
  std::printf(
      "grid %d x %d x %d (h = %g m), fluid cells %zu (%.1f%% of the box), %d multigrid "
      "levels, set-up %.2f s\n",
      nx, ny, nz, h, s.fluid_cells(), 100.0 * s.mask().fluid_fraction(), s.poisson().levels(),
      build_s);

  std::filesystem::create_directories(o.out);
  {
    std::ofstream opt(std::filesystem::path(o.out) / "options.txt");
    opt << "U " << o.U << "\nh " << o.h << "\nt_end " << o.t_end << "\ndt " << o.dt << "\nadaptive "
        << o.adaptive << "\ncfl " << o.cfl << "\nramp " << o.ramp << "\naverage_from "
        << o.average_from << "\ntol " << o.tol << "\nsmooth " << o.smooth << "\ngrid " << nx << " "
        << ny << " " << nz << "\nfluid_cells " << s.fluid_cells() << "\n";
  }
  std::ofstream series(std::filesystem::path(o.out) / "series.csv");
  series << "t,dt,poisson_iterations,poisson_residual,max_div,Q_in,Q_out,p_inlet,p_x1.5D,"
            "p_x2.5D,p_z4D_below_outlet,p_z3D_below_outlet,p_outlet,dp_inlet_outlet,"
            "kinetic_energy\n";
  // plane slots: horizontal region x in [1.5 D, 2.5 D], vertical region 4 D .. 3 D below outlet
  const int sx1 = slot_of(g, 0, 1.5 * D), sx2 = slot_of(g, 0, 2.5 * D);
  const int sz1 = slot_of(g, 2, ztop - 4.0 * D), sz2 = slot_of(g, 2, ztop - 3.0 * D);
  std::vector<Profile> profiles;
  for (double xs : {0.5 * D, 1.5 * D, 2.5 * D})
    profiles.push_back({"ux_along_z_at_x=" + std::to_string(xs), 2, 0, 0, xs, {}});
  for (double zs : {ztop - 4.0 * D, ztop - 3.0 * D, ztop - 1.0 * D})
    profiles.push_back({"uz_along_x_at_z=" + std::to_string(zs), 0, 2, 2, zs, {}});
  for (auto& pr : profiles) pr.sum.assign(static_cast<std::size_t>(g.n(pr.along)), 0.0);
  const int jy = slot_of(g, 1, 0.0);  // the cell layer y in [0, h) (centre at y = h/2)
  long n_avg = 0;

  auto cell_velocity = [&](int comp, int i, int j, int k) {
    int q[3] = {i, j, k};
    const double a = s.u(comp)(q[0], q[1], q[2]);
    q[comp] += 1;
    return 0.5 * (a + s.u(comp)(q[0], q[1], q[2]));
  };
  auto write_vtk = [&](int index) {
    const std::size_t n = g.layout().cell_count();
    std::vector<Vec3> vel(n);
    std::vector<double> pr(n), fluid(n);
    std::size_t m = 0;
    for (int k = 0; k < nz; ++k)
      for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i, ++m) {
          vel[m] = {cell_velocity(0, i, j, k), cell_velocity(1, i, j, k),
                    cell_velocity(2, i, j, k)};
          pr[m] = s.p()(i, j, k);
          fluid[m] = s.mask().cell(g.layout().index(i, j, k)) == grid::CellState::kFluid ? 1 : 0;
        }
    io::VtkImageData img;
    img.origin = g.origin();
    img.spacing = {h, h, h};
    img.cells = {nx, ny, nz};
    img.cell_data = {io::Column("velocity", std::span<const Vec3>(vel)),
                     io::Column("pressure", std::span<const double>(pr)),
                     io::Column("fluid_fraction", std::span<const double>(fluid))};
    img.time = s.time();
    char name[64];
    std::snprintf(name, sizeof name, "fluid_%05d.vti", index);
    io::write_vti(std::filesystem::path(o.out) / name, img);
  };

  // 4. time loop
  double step_seconds = 0.0;
  long iters_total = 0, iters_first = -1, iters_max = 0;
  int vtk_index = 0;
  double next_vtk = o.vtk_every > 0 ? 0.0 : 1e300;
  while (s.time() < o.t_end - 1e-12 && (o.max_steps < 0 || s.steps() < o.max_steps)) {
    if (s.time() >= next_vtk) {
      write_vtk(vtk_index++);
      next_vtk += o.vtk_every;
    }
    const auto t0 = std::chrono::steady_clock::now();
    const fluid::StepReport rep = s.step();
    step_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    iters_total += rep.poisson.iterations;
    iters_max = std::max<long>(iters_max, rep.poisson.iterations);
    if (iters_first < 0) iters_first = rep.poisson.iterations;
    if (s.time() >= o.average_from) {
      ++n_avg;
      for (auto& pr : profiles) {
        const int sa = slot_of(g, pr.across, pr.at);
        for (int m = 0; m < g.n(pr.along); ++m) {
          int q[3];
          q[pr.along] = m;
          q[pr.across] = sa;
          q[1] = jy;
          pr.sum[static_cast<std::size_t>(m)] += cell_velocity(pr.comp, q[0], q[1], q[2]);
        }
      }
    }
    if (s.steps() % o.report_every == 0 || s.time() >= o.t_end - 1e-12) {
      const double p_in = s.plane_mean_pressure(0, 0), p_out = s.plane_mean_pressure(2, nz - 1);
      const double q_in = s.flow_rate(0, 0), q_out = s.flow_rate(2, nz);
      series << s.time() << ',' << rep.dt << ',' << rep.poisson.iterations << ','
             << rep.poisson.relative_residual << ',' << rep.max_divergence << ',' << q_in << ','
             << q_out << ',' << p_in << ',' << s.plane_mean_pressure(0, sx1) << ','
             << s.plane_mean_pressure(0, sx2) << ',' << s.plane_mean_pressure(2, sz1) << ','
             << s.plane_mean_pressure(2, sz2) << ',' << p_out << ',' << p_in - p_out << ','
             << s.kinetic_energy() << '\n';
      std::printf(
          "t = %.4f s  step %ld  dt %.2e  MG-PCG %d it (res %.1e)  div %.1e  "
          "dp = %.4f Pa  %.1f steps/s\n",
          s.time(), s.steps(), rep.dt, rep.poisson.iterations, rep.poisson.relative_residual,
          rep.max_divergence, p_in - p_out, static_cast<double>(s.steps()) / step_seconds);
      std::fflush(stdout);
    }
  }
  if (o.vtk_every > 0) write_vtk(vtk_index++);

  // 5. profiles and timing
  {
    std::ofstream pf(std::filesystem::path(o.out) / "profiles.csv");
    pf << "profile,coordinate_m,velocity_m_per_s,fluid\n";
    for (const auto& pr : profiles) {
      const int sa = slot_of(g, pr.across, pr.at);
      for (int m = 0; m < g.n(pr.along); ++m) {
        int q[3];
        q[pr.along] = m;
        q[pr.across] = sa;
        q[1] = jy;
        const bool fl =
            s.mask().cell(g.layout().index(q[0], q[1], q[2])) == grid::CellState::kFluid;
        const Vec3 c = g.cell_center(q[0], q[1], q[2]);
        pf << pr.name << ',' << c[pr.along] << ','
           << (n_avg > 0 ? pr.sum[static_cast<std::size_t>(m)] / static_cast<double>(n_avg) : 0.0)
           << ',' << (fl ? 1 : 0) << '\n';
      }
    }
  }
  const double updates = static_cast<double>(s.fluid_cells()) * static_cast<double>(s.steps());
  std::printf(
      "timing: %ld steps in %.2f s (%.2f ms/step), %.3e fluid-cell-updates/s, threads "
      "%d; MG-PCG iterations first %ld, mean %.2f, max %ld\n",
      s.steps(), step_seconds, 1e3 * step_seconds / static_cast<double>(s.steps()),
      updates / step_seconds, threads, iters_first,
      static_cast<double>(iters_total) / static_cast<double>(s.steps()), iters_max);
  std::ofstream tf(std::filesystem::path(o.out) / "timing.txt");
  tf << "steps " << s.steps() << "\nseconds " << step_seconds << "\nfluid_cells " << s.fluid_cells()
     << "\nbox_cells " << g.layout().cell_count() << "\nthreads " << threads
     << "\ncell_updates_per_s " << updates / step_seconds << "\nmg_iterations_first " << iters_first
     << "\nmg_iterations_mean " << static_cast<double>(iters_total) / static_cast<double>(s.steps())
     << "\n";
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "elbow_flow: %s\n", e.what());
  return 1;
}
