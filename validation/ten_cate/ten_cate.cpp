// ten_cate: one sphere settling in a closed box of silicone oil, cases E1-E4 of ten Cate et al.
// (2002), Phys. Fluids 14, 4012 (doi:10.1063/1.1512918), as in the paper's validation
// (Schnorr Filho et al. 2022, §3.1, Tables 1-2): a 15 mm nylon sphere (rho_s = 1120 kg/m3)
// released from rest with a 120 mm gap to the floor of a 100 x 100 x 160 mm box of walls,
// resolved by the direct-forcing immersed boundary (coupling/resolved_coupling.hpp) on a uniform
// MAC grid of h = d / N, the sphere moved by the DEM (six plane walls, gravity and buoyancy).
// Writes series.csv (t, z, h/d, v_z, hydrodynamic force and torque, Poisson iterations, ...),
// summary.txt (u_max, times to h/d = 1 and 0.5, steps, cells, wall times) and options.txt.
//
// Steps:
//   1. parse the options (--key value; unknown keys are errors) and print them;
//   2. the grid: cubic cells h = d / N; each box side is rounded to a whole number of cells
//      (n = round(L / h); for N = 3, 4.5, 6, 12 the box is exactly whole: 20 x 20 x 32 ... 80 x
//      80 x 128 cells) and the change of the box, if any, is printed and written to options.txt;
//   3. the fluid (rho_f, mu_f of the case; no gravity: the pressure is the dynamic pressure) and
//      the DEM (gravity and buoyancy (m - rho_f V) g; six planes on the box faces), the sphere at
//      the centre of the box cross-section, its bottom 120 mm above the floor, at rest;
//   4. a fixed step dt = min(dt_max, cfl h / u_inf, diffusion_number h^2 / nu) unless --dt is
//      given (u_inf of the case bounds the settling speed; AB2 diffusion needs nu dt/h^2 < 1/12);
//      DEM sub-steps of at most dem_dt (the paper's 1e-5 s);
//   5. advance_coupled until the gap h falls below stop_gap d or t reaches t_end, one series row
//      per step.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "../common/key_value_args.hpp"
#include "core/constants.hpp"
#include "core/error.hpp"
#include "coupling/dem_coupling.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace {

using namespace ibdem;

/// One experiment of ten Cate et al. (2002), their Table 1 (= the paper's Table 1): fluid
/// density and viscosity, terminal velocity u_inf; the experiment's end (last digitised point
/// of the gap, validation/ten_cate/data/ten_cate_2002.json) sets the default end time.
struct CaseSpec {
  const char* name;
  double rho_f;      // kg/m3
  double mu_f;       // Pa s
  double u_inf;      // m/s
  double t_exp_end;  // s
};

constexpr CaseSpec kCases[] = {
    {"E1", 970.0, 0.373, 0.038, 4.0553},
    {"E2", 965.0, 0.212, 0.060, 2.5193},
    {"E3", 962.0, 0.113, 0.091, 1.6377},
    {"E4", 960.0, 0.058, 0.128, 1.2050},
};

// Set-up of ten Cate et al. (2002), §II (as literature.md §1 gives it).
constexpr double kD = 0.015;       // sphere diameter, m
constexpr double kRhoS = 1120.0;   // sphere density, kg/m3
constexpr double kBoxX = 0.100;    // m
constexpr double kBoxY = 0.100;    // m
constexpr double kBoxZ = 0.160;    // m (gravity along z)
constexpr double kGap0 = 0.120;    // initial gap sphere bottom -> floor, m
constexpr double kGravity = 9.81;  // m/s2

struct Options {
  std::string case_name = "E4";
  double cells_per_diameter = 6.0;
  double dt = 0.0;                 // s; 0: automatic (step 4 of the header)
  double dt_max = 1e-3;            // s, cap of the automatic step
  double cfl = 0.2;                // Courant number on u_inf for the automatic step
  double diffusion_number = 0.06;  // nu dt / h^2 for the automatic step (< 1/12)
  double dem_dt = 1e-5;            // s, largest DEM sub-step (paper §3.1)
  double t_end = -1.0;             // s; < 0: 1.5 x the experiment's end
  double stop_gap = 0.1;           // stop when the gap falls below this many diameters
  long max_steps = -1;             // < 0: no limit
  double tol = 1e-8;               // Poisson relative residual
  std::string force_model = "forcing";
  // s, tau0 of the forcing (coupling/ib/direct_forcing.hpp): the product's default
  double forcing_time = coupling::CouplingOptions{}.forcing_time;
  int print_every = 200;  // steps between console lines
  std::string out = "ten_cate_out";
};

Options parse(int argc, char** argv) {
  Options o;
  validation::KeyValueArgs args(
      argc, argv,
      "ten_cate [--case E1|E2|E3|E4] [--cells_per_diameter N] [--out dir]\n"
      "         [--dt s (0: auto)] [--dt_max s] [--cfl c] [--diffusion_number r]\n"
      "         [--dem_dt s] [--t_end s] [--stop_gap gap/d] [--max_steps n] [--tol r]\n"
      "         [--force_model forcing|paper] [--print_every n]\n"
      "         [--forcing_time tau0_s (default 1e-3; 0: plain form)]\n");
  auto integer = [&](const char* key, auto& v) { args.take(key, v); };
  auto num = [&](const char* key, auto& v) { args.take(key, v); };
  auto text = [&](const char* key, auto& v) { args.take(key, v); };
  text("case", o.case_name);
  num("cells_per_diameter", o.cells_per_diameter);
  num("dt", o.dt);
  num("dt_max", o.dt_max);
  num("cfl", o.cfl);
  num("diffusion_number", o.diffusion_number);
  num("dem_dt", o.dem_dt);
  num("t_end", o.t_end);
  num("stop_gap", o.stop_gap);
  integer("max_steps", o.max_steps);
  num("tol", o.tol);
  text("force_model", o.force_model);
  num("forcing_time", o.forcing_time);
  integer("print_every", o.print_every);
  text("out", o.out);
  args.finish();
  if (!(o.cells_per_diameter >= 2.0))
    throw InputError("cells_per_diameter", std::to_string(o.cells_per_diameter),
                     "must be >= 2 (the IB kernels need r >= h)");
  if (o.force_model != "forcing" && o.force_model != "paper")
    throw InputError("force_model", o.force_model, "must be forcing or paper");
  if (!(o.dem_dt > 0.0)) throw InputError("dem_dt", std::to_string(o.dem_dt), "must be > 0");
  if (o.print_every < 1) o.print_every = 1;
  return o;
}

const CaseSpec& find_case(const std::string& name) {
  for (const CaseSpec& c : kCases)
    if (name == c.name) return c;
  throw InputError("case", name, "must be E1, E2, E3 or E4");
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) try {
  const auto t_start = std::chrono::steady_clock::now();
  // 1. options
  const Options o = parse(argc, argv);
  const CaseSpec& cs = find_case(o.case_name);
  int threads = 1;
#ifdef _OPENMP
  threads = omp_get_max_threads();
#endif

  // 2. grid: h = d / N, each side a whole number of cells
  const double h = kD / o.cells_per_diameter;
  const std::array<double, 3> box{kBoxX, kBoxY, kBoxZ};
  std::array<int, 3> n{};
  std::array<double, 3> len{};
  for (int a = 0; a < 3; ++a) {
    n[a] = std::max(1, static_cast<int>(std::lround(box[a] / h)));
    len[a] = n[a] * h;
  }
  const double area_nominal = kBoxX * kBoxY, area = len[0] * len[1];
  // blockage: sphere cross-section over the box cross-section
  const double blockage_nominal = kPi * kD * kD / 4.0 / area_nominal;
  const double blockage = kPi * kD * kD / 4.0 / area;
  const grid::Grid g({0.0, 0.0, 0.0}, h, n, grid::all_faces(grid::BoxFaceKind::kWall));

  // 3. fluid and DEM
  const double nu = cs.mu_f / cs.rho_f;
  double dt = o.dt;
  if (!(dt > 0.0)) dt = std::min({o.dt_max, o.cfl * h / cs.u_inf, o.diffusion_number * h * h / nu});
  if (nu * dt / (h * h) >= 1.0 / 12.0)
    throw InputError("dt", std::to_string(dt),
                     "nu dt / h^2 = " + std::to_string(nu * dt / (h * h)) +
                         " >= 1/12: the AB2 diffusion is unstable");
  const int substeps = std::max(1, static_cast<int>(std::ceil(dt / o.dem_dt - 1e-9)));
  const double t_end = o.t_end > 0.0 ? o.t_end : 1.5 * cs.t_exp_end;

  fluid::FluidConfig cfg;
  cfg.density = cs.rho_f;
  cfg.viscosity = cs.mu_f;
  cfg.dt = dt;
  cfg.step_control = fluid::StepControl::kFixed;
  cfg.poisson_rel_tol = o.tol;
  fluid::FluidSolver fluid(g, {}, cfg);
  coupling::CouplingOptions copt;
  copt.force_model =
      o.force_model == "paper" ? coupling::ForceModel::paper : coupling::ForceModel::forcing;
  copt.forcing_time = o.forcing_time;
  coupling::ResolvedCoupling coupling(fluid, copt);

  dem::ParticleConfig particle;
  particle.diameter = kD;
  particle.density = kRhoS;
  dem::EngineConfig engine;
  engine.fluid_density = cs.rho_f;
  engine.gravity = {0.0, 0.0, -kGravity};
  engine.skin = 0.1 * kD;
  const Vec3 hi = g.upper();
  std::vector<geometry::Plane> planes{{{0, 0, 0}, {1, 0, 0}}, {{hi.x, 0, 0}, {-1, 0, 0}},
                                      {{0, 0, 0}, {0, 1, 0}}, {{0, hi.y, 0}, {0, -1, 0}},
                                      {{0, 0, 0}, {0, 0, 1}}, {{0, 0, hi.z}, {0, 0, -1}}};
  dem::DemSystem dem(particle, particle.material, {}, engine, std::nullopt, planes);
  const Vec3 x0{0.5 * len[0], 0.5 * len[1], kGap0 + 0.5 * kD};
  dem.add_grain({x0, {}, {}, 0.0, 0.0, -1});

  const double mass = dem.mass_of(0.5 * kD);
  const double volume = kPi * kD * kD * kD / 6.0;
  const double net_weight = (mass - cs.rho_f * volume) * kGravity;

  std::printf(
      "ten_cate %s: N = %g cells/d, h = %.6g m, grid %d x %d x %d = %ld cells, box %.4g x %.4g x "
      "%.4g mm (nominal 100 x 100 x 160), blockage %.5f (nominal %.5f)\n"
      "  rho_f = %g, mu_f = %g, nu = %.4g, dt = %.4g s (CFL on u_inf %.3f, nu dt/h^2 %.4f), "
      "%d DEM sub-steps, t_end = %g s, stop at gap < %g d, force model %s, tol %g, threads %d\n",
      cs.name, o.cells_per_diameter, h, n[0], n[1], n[2], static_cast<long>(n[0]) * n[1] * n[2],
      1e3 * len[0], 1e3 * len[1], 1e3 * len[2], blockage, blockage_nominal, cs.rho_f, cs.mu_f, nu,
      dt, cs.u_inf * dt / h, nu * dt / (h * h), substeps, t_end, o.stop_gap, o.force_model.c_str(),
      o.tol, threads);
  std::fflush(stdout);

  const std::filesystem::path out(o.out);
  std::filesystem::create_directories(out);
  {
    std::ofstream opt(out / "options.txt");
    opt << "case " << cs.name << "\ncells_per_diameter " << o.cells_per_diameter << "\nh " << h
        << "\ngrid " << n[0] << ' ' << n[1] << ' ' << n[2] << "\ncells "
        << static_cast<long>(n[0]) * n[1] * n[2] << "\nbox_m " << len[0] << ' ' << len[1] << ' '
        << len[2] << "\nblockage " << blockage << "\nblockage_nominal " << blockage_nominal
        << "\nrho_f " << cs.rho_f << "\nmu_f " << cs.mu_f << "\nrho_s " << kRhoS << "\nd " << kD
        << "\nu_inf " << cs.u_inf << "\ndt " << dt << "\ncfl_u_inf " << cs.u_inf * dt / h
        << "\ndiffusion_number " << nu * dt / (h * h) << "\ndem_substeps " << substeps << "\nt_end "
        << t_end << "\nstop_gap " << o.stop_gap << "\nforce_model " << o.force_model
        << "\nforcing_time " << o.forcing_time << "\ntol " << o.tol << "\nthreads " << threads
        << "\n";
  }
  std::ofstream series(out / "series.csv");
  series.precision(9);
  series << "t,z,h_over_d,v_z,x,y,F_x,F_y,F_z,T_x,T_y,T_z,F_z_over_net_weight,"
            "poisson_iterations,poisson_residual,max_div\n";
  auto write_row = [&](const coupling::ForceTorque& f, int iters, double res, double div) {
    const dem::Particles& p = dem.particles();
    const double z = p.x[0].z;
    series << dem.time() << ',' << z << ',' << (z - 0.5 * kD) / kD << ',' << p.v[0].z << ','
           << p.x[0].x << ',' << p.x[0].y << ',' << f.force.x << ',' << f.force.y << ','
           << f.force.z << ',' << f.torque.x << ',' << f.torque.y << ',' << f.torque.z << ','
           << f.force.z / net_weight << ',' << iters << ',' << res << ',' << div << '\n';
  };
  write_row(coupling::ForceTorque{}, 0, 0.0, 0.0);

  // 5. time loop
  std::vector<coupling::Body> scratch;
  coupling::CoupledStepTimings tm;
  double t_fractions = 0, t_forcing = 0, t_fluid = 0, t_dem = 0;
  long iters_total = 0;
  int iters_max = 0;
  double u_max = 0.0, t_u_max = 0.0, t_gap1 = -1.0, t_gap05 = -1.0;
  std::string stop_reason = "t_end";
  const auto t_loop = std::chrono::steady_clock::now();
  while (true) {
    if (dem.time() >= t_end - 1e-12) break;
    if (o.max_steps >= 0 && fluid.steps() >= o.max_steps) {
      stop_reason = "max_steps";
      break;
    }
    coupling::advance_coupled(coupling, dem, substeps, scratch, &tm);
    t_fractions += tm.coupling.fractions;
    t_forcing += tm.coupling.forcing;
    t_fluid += tm.coupling.fluid;
    t_dem += tm.dem;
    const fluid::StepReport& rep = fluid.last_report();
    iters_total += rep.poisson.iterations;
    iters_max = std::max(iters_max, rep.poisson.iterations);
    write_row(coupling.forces()[0], rep.poisson.iterations, rep.poisson.relative_residual,
              rep.max_divergence);
    const dem::Particles& p = dem.particles();
    const double gap = (p.x[0].z - 0.5 * kD) / kD;
    if (!std::isfinite(p.x[0].z) || !std::isfinite(p.v[0].z))
      throw Error("the sphere's state is not finite at t = " + std::to_string(dem.time()));
    if (-p.v[0].z > u_max) {
      u_max = -p.v[0].z;
      t_u_max = dem.time();
    }
    if (t_gap1 < 0 && gap <= 1.0) t_gap1 = dem.time();
    if (t_gap05 < 0 && gap <= 0.5) t_gap05 = dem.time();
    if (fluid.steps() % o.print_every == 0) {
      const double el = seconds_since(t_loop);
      std::printf(
          "t = %.4f s  step %ld  z = %.5f m  h/d = %.3f  v_z = %.5f m/s  F_z/W' = %.4f  MG-PCG %d "
          "it  %.2f steps/s\n",
          dem.time(), fluid.steps(), p.x[0].z, gap, p.v[0].z,
          coupling.forces()[0].force.z / net_weight, rep.poisson.iterations,
          static_cast<double>(fluid.steps()) / el);
      std::fflush(stdout);
    }
    if (gap < o.stop_gap) {
      stop_reason = "gap";
      break;
    }
  }
  const double loop_s = seconds_since(t_loop);
  const double total_s = seconds_since(t_start);
  const long steps = fluid.steps();
  series.close();

  char date[64];
  const std::time_t now = std::time(nullptr);
  std::strftime(date, sizeof date, "%Y-%m-%d %H:%M:%S UTC", std::gmtime(&now));
  std::ofstream sum(out / "summary.txt");
  sum.precision(9);
  sum << "case " << cs.name << "\ncells_per_diameter " << o.cells_per_diameter << "\ncells "
      << static_cast<long>(n[0]) * n[1] * n[2] << "\ndt " << dt << "\nsteps " << steps
      << "\nt_final " << dem.time() << "\nstop_reason " << stop_reason << "\nh_over_d_final "
      << (dem.particles().x[0].z - 0.5 * kD) / kD << "\nu_max " << u_max << "\nt_u_max " << t_u_max
      << "\nt_gap_1d " << t_gap1 << "\nt_gap_0p5d " << t_gap05 << "\nu_inf " << cs.u_inf
      << "\npoisson_iterations_mean "
      << (steps > 0 ? static_cast<double>(iters_total) / steps : 0.0) << "\npoisson_iterations_max "
      << iters_max << "\nwall_s_total " << total_s << "\nwall_s_loop " << loop_s
      << "\nwall_s_fractions " << t_fractions << "\nwall_s_forcing " << t_forcing
      << "\nwall_s_fluid " << t_fluid << "\nwall_s_dem " << t_dem << "\ncell_updates_per_s "
      << (loop_s > 0 ? static_cast<double>(n[0]) * n[1] * n[2] * steps / loop_s : 0.0)
      << "\nthreads " << threads << "\ndate " << date << "\n";
  std::printf(
      "done (%s): t = %.4f s, %ld steps, u_max = %.5f m/s at t = %.3f s (u_max/u_inf = %.4f), "
      "t(h/d=1) = %.3f s, wall %.1f s (fluid %.1f, fractions %.1f, forcing %.1f, DEM %.1f)\n",
      stop_reason.c_str(), dem.time(), steps, u_max, t_u_max, u_max / cs.u_inf, t_gap1, total_s,
      t_fluid, t_fractions, t_forcing, t_dem);
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "ten_cate: %s\n", e.what());
  return 1;
}
