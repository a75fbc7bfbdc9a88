// bench_dem_elbow: DEM particle-steps per second for grains settled in the paper's elbow (the
// lattice the paper finds there): N grains inserted at rest by the Inserter in the inlet slab at
// Gamma = 500 /s, with gravity tilted by 45 degrees toward +x, g = 9.81 (1, 0, -1)/sqrt 2 m/s2
// (plus the buoyancy of water), so that the elbow is the lowest point and the grains roll into it
// and pile up there; after 2 s of settling, timed over 2 x `steps` steps; dt = 2e-5 s.
// This is the small-N regime of the coupled runs (a few hundred grains), where per-step
// overheads, not the contact kernel, dominate.
// Usage: bench_dem_elbow [N=300] [--steps 20000]. Threads: OMP_NUM_THREADS.
#include <omp.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "dem/dem_system.hpp"
#include "dem/insertion/inserter.hpp"
#include "geometry/pipe_path.hpp"

using namespace ibdem;
using namespace ibdem::dem;

int main(int argc, char** argv) {
  int n_req = argc > 1 ? std::atoi(argv[1]) : 300;
  int steps = 20000;
  for (int a = 2; a + 1 < argc; a += 2)
    if (!std::strcmp(argv[a], "--steps")) steps = std::atoi(argv[a + 1]);
  const double dt = 2e-5;
  ParticleConfig pc;
  EngineConfig ec;
  ec.gravity = Vec3{1.0, 0.0, -1.0} * (9.81 / std::sqrt(2.0));
  DemSystem dem(pc, pc.material, ContactConfig{}, ec,
                geometry::PipePath(geometry::PipeSpec::paper_elbow()));
  InsertionConfig ic;
  ic.rate = 500.0;
  ic.speed = 0.0;
  Inserter ins(ic, 0.06);
  // Insert until N grains are in (or 10 s), then 2 s of settling with no insertion.
  int k = 0;
  while (dem.size() < static_cast<std::size_t>(n_req) && k < 500000) {
    ins.insert_due(dem);
    dem.step(dt);
    std::vector<ExitRecord> exits;
    dem.remove_exited(exits);
    ++k;
  }
  for (int s = 0; s < 100000; ++s) dem.step(dt);
  const double n = static_cast<double>(dem.size());
  std::printf("elbow: %zu grains settled (requested %llu, inserted %llu), %d thread(s)\n",
              dem.size(), static_cast<unsigned long long>(ins.requested()),
              static_cast<unsigned long long>(ins.achieved()), omp_get_max_threads());
  for (int r = 0; r < 2; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    for (int s = 0; s < steps; ++s) dem.step(dt);
    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const ContactCounts cc = dem.contact_counts();
    std::printf(
        "timed %d steps: %.3f s, %.3g particle-steps/s (%.1f ns each, %.2f us per step), "
        "contacts %zu grain-grain, %zu grain-wall, KE %.3g J\n",
        steps, t, n * steps / t, 1e9 * t / (n * steps), 1e6 * t / steps, cc.grain_grain,
        cc.grain_wall, dem.kinetic_energy());
  }
  return 0;
}
