// bench_dem_bed: DEM particle-steps per second on the LIGGGHTS peer's dense bed (the peer's
// make_bed.py and in.bed, copied in numbers here): a simple-cubic lattice of NX*NY*NZ 6 mm
// grains, spacing 6.3 mm, each coordinate jittered uniformly by +-0.1 mm, z0 = d/2 + 0.15 mm,
// at rest, in a box [0, NX a] x [0, NY a] x [0, NZ a + 0.02 m] periodic in x and y with a floor
// plane z = 0 (same contact law as the grains), g' = 9.81 (1 - 1000/1140) m/s2 along -z (here:
// gravity 9.81 plus buoyancy of water), dt = 2e-5 s, skin 0.6 mm, paper material. Phase 1:
// 20,000 steps of collapse; phase 2: the dense bed timed twice over 5,000 steps.
// The jitter comes from ibdem::Rng (seed 4242), not Python's random: same lattice and jitter
// amplitude, other jitter values; `--data bed_N.data` reads the peer's LIGGGHTS data file
// instead, for exactly the same initial positions.
// Usage: bench_dem_bed NX NY [NZ=20] [--data FILE] [--settle 20000] [--steps 5000]
// Threads: OMP_NUM_THREADS. Prints one line per phase and a CSV line at the end.
#include <omp.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/rng.hpp"
#include "dem/dem_system.hpp"

using namespace ibdem;
using namespace ibdem::dem;

namespace {

constexpr double kSpacing = 0.0063, kJitter = 0.1e-3, kDiameter = 0.006;

std::vector<Vec3> lattice(int nx, int ny, int nz, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<Vec3> x;
  for (int k = 0; k < nz; ++k) {
    for (int j = 0; j < ny; ++j) {
      for (int i = 0; i < nx; ++i) {
        const double px = (i + 0.5) * kSpacing + rng.uniform(-kJitter, kJitter);
        const double py = (j + 0.5) * kSpacing + rng.uniform(-kJitter, kJitter);
        const double pz = kDiameter / 2 + 0.15e-3 + k * kSpacing + rng.uniform(-kJitter, kJitter);
        x.push_back({px, py, pz});
      }
    }
  }
  return x;
}

// Atoms section of a LIGGGHTS granular data file: id type diameter density x y z.
std::vector<Vec3> read_data(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    std::fprintf(stderr, "cannot read %s\n", path.c_str());
    std::exit(2);
  }
  std::string line;
  bool atoms = false;
  std::vector<Vec3> x;
  while (std::getline(in, line)) {
    if (line.rfind("Atoms", 0) == 0) {
      atoms = true;
      continue;
    }
    if (!atoms || line.empty()) continue;
    std::istringstream ss(line);
    long id = 0;
    int type = 0;
    double d = 0, rho = 0;
    Vec3 p;
    if (ss >> id >> type >> d >> rho >> p.x >> p.y >> p.z) x.push_back(p);
  }
  return x;
}

double g_cpu_s = 0.0;  // process CPU time of the last run() (all threads), s

// Wall-clock seconds of `steps` steps; the CPU time goes to g_cpu_s (on a shared machine the
// CPU time of a 1-thread run is the steadier figure).
double run(DemSystem& dem, int steps, double dt) {
  const std::clock_t c0 = std::clock();
  const auto t0 = std::chrono::steady_clock::now();
  for (int s = 0; s < steps; ++s) dem.step(dt);
  const auto t1 = std::chrono::steady_clock::now();
  g_cpu_s = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
  return std::chrono::duration<double>(t1 - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s NX NY [NZ=20] [--data FILE] [--settle 20000] [--steps 5000]\n",
                 argv[0]);
    return 2;
  }
  const int nx = std::atoi(argv[1]), ny = std::atoi(argv[2]);
  int nz = 20, settle = 20000, steps = 5000;
  std::string data;
  for (int a = 3; a < argc; ++a) {
    if (!std::strcmp(argv[a], "--data") && a + 1 < argc) {
      data = argv[++a];
    } else if (!std::strcmp(argv[a], "--settle") && a + 1 < argc) {
      settle = std::atoi(argv[++a]);
    } else if (!std::strcmp(argv[a], "--steps") && a + 1 < argc) {
      steps = std::atoi(argv[++a]);
    } else {
      nz = std::atoi(argv[a]);
    }
  }
  const double dt = 2e-5;
  PeriodicBox box{
      {0, 0, 0}, {nx * kSpacing, ny * kSpacing, nz * kSpacing + 0.02}, {true, true, false}};
  std::vector<geometry::Plane> floor{{{0, 0, 0}, {0, 0, 1}}};
  ParticleConfig pc;  // paper: d = 6 mm, 1140 kg/m3, E = 33 MPa, nu = 0.41, e = 0.5, mu = 0.25
  EngineConfig eng;   // skin 0.6 mm, g = 9.81 down, water buoyancy: g' = 9.81 (1 - 1000/1140)
  DemSystem dem(pc, pc.material, ContactConfig{}, eng, std::nullopt, floor, box);
  const std::vector<Vec3> x0 = data.empty() ? lattice(nx, ny, nz, 4242) : read_data(data);
  for (const Vec3& x : x0) {
    GrainInit g;
    g.x = x;
    dem.add_grain(g);
  }
  const double n = static_cast<double>(dem.size());
  const int threads = omp_get_max_threads();
  std::printf("bed %dx%dx%d: %zu grains, box %.4f x %.4f m, %d thread(s), dt %g s\n", nx, ny, nz,
              dem.size(), box.hi.x, box.hi.y, threads, dt);
  const double t_settle = run(dem, settle, dt);
  std::printf("settle %d steps: %.3f s, %.3g particle-steps/s\n", settle, t_settle,
              n * settle / t_settle);
  double rate[2];
  for (int k = 0; k < 2; ++k) {
    const std::uint64_t b0 = dem.neighbour_builds();
    const double t = run(dem, steps, dt);
    rate[k] = n * steps / t;
    const ContactCounts cc = dem.contact_counts();
    std::printf(
        "timed %d steps: %.3f s, %.3g particle-steps/s (%.1f ns each; CPU %.3f s, %.1f ns "
        "CPU each), %llu rebuilds, Z_pp %.3f, wall contacts %zu, KE %.3g J\n",
        steps, t, rate[k], 1e9 / rate[k], g_cpu_s, 1e9 * g_cpu_s / (n * steps),
        static_cast<unsigned long long>(dem.neighbour_builds() - b0), 2.0 * cc.grain_grain / n,
        cc.grain_wall, dem.kinetic_energy());
  }
  std::printf("csv,n,threads,settle_ps,bed_ps,bed_ps_repeat\ncsv,%zu,%d,%.4g,%.4g,%.4g\n",
              dem.size(), threads, n * settle / t_settle, rate[0], rate[1]);
  return 0;
}
