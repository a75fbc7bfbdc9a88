// bench_dem_pipe: DEM particle-steps per second for grains in a straight pipe (the wall is the
// PipePath, queried for the grains near it). A horizontal pipe of D = 25.4 mm along x, in a box
// periodic in x (the pipe's straight extensions make it infinite), filled with N paper grains on
// a lattice (9 per cross-section at 6.1 mm, 6.3 mm along the axis, +-0.1 mm jitter) that
// collapses under g' = 9.81 (1 - 1000/1140) m/s2 into a bed on the pipe bottom; dt = 2e-5 s.
// Phase 1: settle (default 20,000 steps); phase 2: timed twice (default 5,000 steps).
// Usage: bench_dem_pipe N [--settle 20000] [--steps 5000]. Threads: OMP_NUM_THREADS.
#include <omp.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <vector>

#include "core/rng.hpp"
#include "dem/dem_system.hpp"
#include "geometry/pipe_path.hpp"

using namespace ibdem;
using namespace ibdem::dem;

namespace {

double g_cpu_s = 0.0;  // process CPU time of the last run() (all threads), s

double run(DemSystem& dem, int steps, double dt) {
  const std::clock_t c0 = std::clock();
  const auto t0 = std::chrono::steady_clock::now();
  for (int s = 0; s < steps; ++s) dem.step(dt);
  g_cpu_s = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s N [--settle 20000] [--steps 5000]\n", argv[0]);
    return 2;
  }
  const int n_req = std::atoi(argv[1]);
  int settle = 20000, steps = 5000;
  for (int a = 2; a + 1 < argc; a += 2) {
    if (!std::strcmp(argv[a], "--settle")) settle = std::atoi(argv[a + 1]);
    if (!std::strcmp(argv[a], "--steps")) steps = std::atoi(argv[a + 1]);
  }
  const double dt = 2e-5, axial = 0.0063, cross = 0.0061, jitter = 0.1e-3;
  const int layers = (n_req + 8) / 9;
  const double length = layers * axial;
  geometry::PipeSpec spec;
  spec.diameter = 0.0254;
  spec.origin = {0.0, 0.0, 0.0};
  spec.direction = {1.0, 0.0, 0.0};
  spec.path = {geometry::StraightSpec{length}};
  PeriodicBox box{{0, -0.02, -0.02}, {length, 0.02, 0.02}, {true, false, false}};
  ParticleConfig pc;
  DemSystem dem(pc, pc.material, ContactConfig{}, EngineConfig{}, geometry::PipePath(spec), {},
                box);
  Rng rng(4242);
  for (int k = 0; k < layers; ++k) {
    for (int j = -1; j <= 1; ++j) {
      for (int i = -1; i <= 1; ++i) {
        if (static_cast<int>(dem.size()) >= n_req) break;
        GrainInit g;
        g.x = {(k + 0.5) * axial + rng.uniform(-jitter, jitter),
               i * cross + rng.uniform(-jitter, jitter), j * cross + rng.uniform(-jitter, jitter)};
        dem.add_grain(g);
      }
    }
  }
  const double n = static_cast<double>(dem.size());
  std::printf("pipe D = 25.4 mm, length %.3f m (periodic): %zu grains, %d thread(s)\n", length,
              dem.size(), omp_get_max_threads());
  const double t_settle = run(dem, settle, dt);
  std::printf("settle %d steps: %.3f s, %.3g particle-steps/s\n", settle, t_settle,
              n * settle / t_settle);
  for (int k = 0; k < 2; ++k) {
    const double t = run(dem, steps, dt);
    const ContactCounts cc = dem.contact_counts();
    std::printf(
        "timed %d steps: %.3f s, %.3g particle-steps/s (%.1f ns each; CPU %.1f ns each), "
        "Z_pp %.3f, wall contacts %zu, KE %.3g J\n",
        steps, t, n * steps / t, 1e9 * t / (n * steps), 1e9 * g_cpu_s / (n * steps),
        2.0 * cc.grain_grain / n, cc.grain_wall, dem.kinetic_energy());
  }
  return 0;
}
