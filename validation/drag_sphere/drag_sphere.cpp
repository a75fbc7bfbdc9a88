// drag_sphere: drag coefficient of a fixed sphere in a uniform flow (issue "Resolved coupling",
// validation 2; the paper's §3.1.2 "Drag coefficient of a fixed sphere", Schnorr Filho et al. 2022,
// against Brown & Lawler 2003, J. Environ. Eng. 129(3), 222, eq. 19).
//
// Set-up: a box of cubic cells h = d / cpd; inflow face x = 0 (uniform speed U), outflow face
// x = L (zero-gradient velocity, fixed pressure), periodic in y and z (width W each); the sphere
// (d = 6 mm) held fixed (v = omega = 0) with its centre `up` diameters downstream of the inflow
// face and on the box axis, shifted by (offset_x, offset_y, offset_z) h from the cell vertex
// there. Re = U d / nu is set by the viscosity at fixed U, so the CFL-limited step stays the
// same; at low Re the explicit diffusion bound nu dt / h^2 <= diffusion_number limits dt.
// Start: u = U everywhere (impulsive start). Drag coefficient (paper eq. for C_d):
//   C_D = F_x / (1/2 rho U^2 pi d^2 / 4).
// Stops when C_D has settled, (max - min) / mean over the last `window` d/U below `tol` (after
// t_min), or at t_end; reports the mean of C_D over the last `avg` d/U (a steady stop: over the
// settled window, at most `avg`; otherwise the time average), its min/max/std there, the wall
// time, and the mean x velocity of the fluid inside the sphere over U (internal_u_x: 0 for a
// perfectly held body).
// Output: <out>/series.csv (t, t U/d, F, C_D every `every` steps) and <out>/summary.txt.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <string>
#include <vector>

#include "../common/key_value_args.hpp"
#include "core/error.hpp"
#include "core/rng.hpp"
#include "coupling/resolved_coupling.hpp"
#include "fluid/fluid_solver.hpp"

using namespace ibdem;

namespace {

struct Options {
  double re = 100.0;      // U d / nu
  double cpd = 6.0;       // cells per diameter d / h
  double d = 6e-3;        // sphere diameter, m
  double U = 0.1;         // inflow speed, m/s
  double rho = 1000.0;    // fluid density, kg/m3
  double width = 8.0;     // box width W / d (y and z, periodic)
  double up = 4.0;        // inflow face to sphere centre / d
  double down = 8.0;      // sphere centre to outflow face / d
  double offset_x = 0.0;  // centre shift from the cell vertex, in h
  double offset_y = 0.0;
  double offset_z = 0.0;
  std::string model = "forcing";  // forcing | paper
  double cfl = 0.5;               // Courant number (sum over components) of the adaptive step
  double diffusion = 0.08;        // nu dt / h^2 bound (AB2: < 1/12)
  double t_end = 60.0;            // d/U
  double t_min = 10.0;            // d/U, earliest steady stop (>= t_end: never)
  double window = 3.0;            // d/U, steady test window
  double tol = 1e-3;              // steady test: (max - min) / mean over the window
  double avg = 3.0;               // d/U, averaging window of the reported C_D
  double max_wall = 1e9;          // s, stop (and report) after this wall time
  double poisson_tol = 1e-8;
  // s, tau0 of the forcing (coupling/ib/direct_forcing.hpp): the product's default
  double forcing_time = coupling::CouplingOptions{}.forcing_time;
  double noise = 0.0;  // initial transverse velocity noise, fraction of U (breaks the symmetry)
  int every = 10;      // series output every n steps
  std::string out = "drag_out";
};

Options parse(int argc, char** argv) {
  Options o;
  validation::KeyValueArgs args(
      argc, argv,
      "drag_sphere [--re Re] [--cpd d/h] [--U m/s] [--d m] [--width W/d] [--up d] [--down d]\n"
      "            [--offset_x h] [--offset_y h] [--offset_z h] [--model forcing|paper]\n"
      "            [--cfl c] [--diffusion nu dt/h2] [--t_end d/U] [--t_min d/U]\n"
      "            [--window d/U] [--tol r] [--avg d/U] [--max_wall s] [--poisson_tol r]\n"
      "            [--noise fraction of U] [--forcing_time tau0_s (default 1e-3; 0: plain form)]\n"
      "            [--every n] [--out dir]\n");
  auto num = [&](const char* key, auto& v) { args.take(key, v); };
  auto text = [&](const char* key, auto& v) { args.take(key, v); };
  num("re", o.re);
  num("cpd", o.cpd);
  num("d", o.d);
  num("U", o.U);
  num("width", o.width);
  num("up", o.up);
  num("down", o.down);
  num("offset_x", o.offset_x);
  num("offset_y", o.offset_y);
  num("offset_z", o.offset_z);
  text("model", o.model);
  num("forcing_time", o.forcing_time);
  num("cfl", o.cfl);
  num("diffusion", o.diffusion);
  num("t_end", o.t_end);
  num("t_min", o.t_min);
  num("window", o.window);
  num("tol", o.tol);
  num("avg", o.avg);
  num("max_wall", o.max_wall);
  num("poisson_tol", o.poisson_tol);
  num("noise", o.noise);
  double every = o.every;
  num("every", every);
  o.every = std::max(1, static_cast<int>(every));
  text("out", o.out);
  args.finish();
  if (o.model != "forcing" && o.model != "paper")
    throw InputError("model", o.model, "must be forcing or paper");
  if (o.cpd < 2.0) throw InputError("cpd", std::to_string(o.cpd), "IB kernels need r >= h");
  if (o.re <= 0.0) throw InputError("re", std::to_string(o.re), "must be > 0");
  return o;
}

/// Cells covering `length_d` diameters at cpd cells per diameter; must be a whole number.
int cells(double length_d, double cpd, const char* key) {
  const double n = length_d * cpd;
  const int ni = static_cast<int>(std::lround(n));
  if (std::abs(n - ni) > 1e-9 || ni < 2)
    throw InputError(key, std::to_string(length_d), "times cpd must be a whole number of cells");
  return ni;
}

}  // namespace

int main(int argc, char** argv) try {
  const Options o = parse(argc, argv);
  const double h = o.d / o.cpd;
  const std::array<int, 3> n{cells(o.up + o.down, o.cpd, "up+down"), cells(o.width, o.cpd, "width"),
                             cells(o.width, o.cpd, "width")};
  grid::BoxFaces faces = grid::all_faces(grid::BoxFaceKind::kPeriodic);
  faces[0] = {grid::BoxFaceKind::kInflow, grid::BoxFaceKind::kOutflow};
  const grid::Grid g({0.0, 0.0, 0.0}, h, n, faces);

  fluid::FluidConfig cfg;
  cfg.density = o.rho;
  cfg.viscosity = o.rho * o.U * o.d / o.re;
  cfg.step_control = fluid::StepControl::kCflAdaptive;
  cfg.cfl = o.cfl;
  cfg.diffusion_number = o.diffusion;
  cfg.dt = 1.0;  // upper bound only: the CFL and diffusion limits decide
  cfg.inlet.value = o.U;
  cfg.poisson_rel_tol = o.poisson_tol;
  fluid::FluidSolver fluid(g, {}, cfg);
  // u = U, plus (noise > 0) a transverse noise of amplitude noise U that is a fixed function of
  // the face (deterministic, thread-safe), to seed the wake instability above Re ~ 210
  fluid.set_velocity([&](int c, const Vec3& x) {
    if (c == 0) return o.U;
    if (o.noise <= 0.0) return 0.0;
    const auto key = [&](int a) { return static_cast<std::uint64_t>(std::lround(2.0 * x[a] / h)); };
    Rng rng(static_cast<std::uint64_t>(c) + 3 * (key(0) + 8192 * (key(1) + 8192 * key(2))));
    return o.noise * o.U * rng.uniform(-1.0, 1.0);
  });

  coupling::CouplingOptions copt;
  copt.force_model =
      o.model == "paper" ? coupling::ForceModel::paper : coupling::ForceModel::forcing;
  copt.forcing_time = o.forcing_time;
  coupling::ResolvedCoupling coupling(fluid, copt);

  // centre: a cell vertex (up d, W/2, W/2) plus the offset
  const Vec3 centre{o.up * o.d + o.offset_x * h, 0.5 * n[1] * h + o.offset_y * h,
                    0.5 * n[2] * h + o.offset_z * h};
  std::vector<coupling::Body> bodies{{{centre, {}, {}}, 0.5 * o.d}};

  const double t_ref = o.d / o.U;
  const double f_ref = 0.5 * o.rho * o.U * o.U * std::numbers::pi * o.d * o.d / 4.0;
  const double t_end = o.t_end * t_ref;

  std::filesystem::create_directories(o.out);
  std::ofstream series(o.out + "/series.csv");
  series << "t,tU_d,Fx,Fy,Fz,CD,CL_y,CL_z,dt,poisson_iter\n";
  series.precision(10);

  std::vector<double> ts, cds, cly, clz;
  const auto start = std::chrono::steady_clock::now();
  auto wall = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  std::string stop = "t_end";
  double fractions_s = 0.0, forcing_s = 0.0, fluid_s = 0.0;
  long poisson_iters = 0;
  while (fluid.time() < t_end * (1.0 - 1e-12)) {
    const auto f = coupling.step(bodies)[0].force;
    const auto& tm = coupling.last_timings();
    fractions_s += tm.fractions;
    forcing_s += tm.forcing;
    fluid_s += tm.fluid;
    const auto& rep = fluid.last_report();
    poisson_iters += rep.poisson.iterations;
    const double t = fluid.time();
    const double cd = f.x / f_ref;
    if (!std::isfinite(cd))
      throw Error("drag_sphere: the force is not finite at t = " + std::to_string(t) +
                  " s (unstable)");
    ts.push_back(t);
    cds.push_back(cd);
    cly.push_back(f.y / f_ref);
    clz.push_back(f.z / f_ref);
    if (fluid.steps() % o.every == 0)
      series << t << ',' << t / t_ref << ',' << f.x << ',' << f.y << ',' << f.z << ',' << cd << ','
             << f.y / f_ref << ',' << f.z / f_ref << ',' << rep.dt << ',' << rep.poisson.iterations
             << '\n';
    if (fluid.steps() % 200 == 0) {
      std::printf("step %ld  t U/d %.3f  C_D %.5f  dt %.3e  MG it %d  wall %.1f s\n", fluid.steps(),
                  t / t_ref, cd, rep.dt, rep.poisson.iterations, wall());
      std::fflush(stdout);
    }
    if (o.t_min < o.t_end && t >= o.t_min * t_ref) {
      // steady test over the last window
      const double t0 = t - o.window * t_ref;
      double lo = 1e300, hi = -1e300, sum = 0.0;
      int m = 0;
      for (std::size_t k = ts.size(); k-- > 0 && ts[k] >= t0;) {
        lo = std::min(lo, cds[k]);
        hi = std::max(hi, cds[k]);
        sum += cds[k];
        ++m;
      }
      if (m > 2 && (hi - lo) < o.tol * std::abs(sum / m)) {
        stop = "steady";
        break;
      }
    }
    if (wall() > o.max_wall) {
      stop = "max_wall";
      break;
    }
  }
  const double wall_s = wall();

  // time average (step-weighted by dt) of the last `avg` d/U
  const double t_last = ts.back();
  // (a steady stop: the settled window itself, not the start-up transient)
  const double avg = stop == "steady" ? std::min(o.avg, o.window) : o.avg;
  const double t0 = t_last - avg * t_ref;
  double sw = 0.0, s1 = 0.0, s2 = 0.0, sy = 0.0, sz = 0.0, lo = 1e300, hi = -1e300;
  for (std::size_t k = 1; k < ts.size(); ++k) {
    if (ts[k] < t0) continue;
    const double w = ts[k] - ts[k - 1];
    sw += w;
    s1 += w * cds[k];
    s2 += w * cds[k] * cds[k];
    sy += w * cly[k];
    sz += w * clz[k];
    lo = std::min(lo, cds[k]);
    hi = std::max(hi, cds[k]);
  }
  const double mean = s1 / sw;
  const double stdev = std::sqrt(std::max(0.0, s2 / sw - mean * mean));

  std::ofstream sum(o.out + "/summary.txt");
  sum.precision(10);
  sum << "re " << o.re << "\ncpd " << o.cpd << "\nd " << o.d << "\nh " << h << "\nU " << o.U
      << "\nnu " << fluid.nu() << "\nwidth " << o.width << "\nup " << o.up << "\ndown " << o.down
      << "\nnx " << n[0] << "\nny " << n[1] << "\nnz " << n[2] << "\noffset_x " << o.offset_x
      << "\noffset_y " << o.offset_y << "\noffset_z " << o.offset_z << "\nmodel " << o.model
      << "\nforcing_time " << o.forcing_time << "\nnoise " << o.noise << "\ncfl " << o.cfl
      << "\ndiffusion " << o.diffusion << "\nsteps " << fluid.steps() << "\nt_U_d "
      << t_last / t_ref << "\nstop " << stop << "\navg " << avg << "\ncd_mean " << mean
      << "\ncd_min " << lo << "\ncd_max " << hi << "\ncd_std " << stdev << "\ncd_last "
      << cds.back() << "\ncl_y_mean " << sy / sw << "\ncl_z_mean " << sz / sw << "\ninternal_u_x "
      << coupling.internal_momentum(0).x / (std::numbers::pi / 6.0 * o.d * o.d * o.d * o.U)
      << "\nwall_s " << wall_s << "\nfractions_s " << fractions_s << "\nforcing_s " << forcing_s
      << "\nfluid_s " << fluid_s << "\npoisson_iter_mean "
      << static_cast<double>(poisson_iters) / static_cast<double>(fluid.steps())
      << "\nus_per_cell_step "
      << 1e6 * wall_s /
             (static_cast<double>(fluid.steps()) * static_cast<double>(g.layout().cell_count()))
      << '\n';
  std::printf(
      "Re %g cpd %g model %s: C_D %.5f (min %.5f max %.5f) over the last %g d/U, stop %s, "
      "%ld steps, t U/d %.2f, wall %.1f s\n",
      o.re, o.cpd, o.model.c_str(), mean, lo, hi, avg, stop.c_str(), fluid.steps(), t_last / t_ref,
      wall_s);
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "drag_sphere: %s\n", e.what());
  return 1;
}
