#pragma once
// Helpers shared by the DEM unit tests: a small lattice bed and bit-exact state comparison.
#include <gtest/gtest.h>

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "core/error.hpp"
#include "core/rng.hpp"
#include "dem/dem_system.hpp"

namespace ibdem::dem::test {

/// nx*ny*nz jittered simple-cubic lattice of the default 6 mm grains (spacing 6.3 mm, jitter
/// +-0.1 mm, as the LIGGGHTS peer bed), periodic in x and y, floor z = 0, with per-grain radii
/// varied by +-`radius_spread` (fraction) and random initial velocities of up to `speed`.
/// periodic_y = false: periodic in x only (for long beds, whose cell numbering then has the
/// periodic axis slowest and "far" pairs across x = 0). `contact`: the contact options.
inline std::unique_ptr<DemSystem> lattice_bed(int nx, int ny, int nz, std::uint64_t seed,
                                              double radius_spread = 0.0, double speed = 0.0,
                                              bool periodic_y = true,
                                              const ContactConfig& contact = {}) {
  const double a = 0.0063, jit = 0.1e-3;
  PeriodicBox box{{0, 0, 0}, {nx * a, ny * a, nz * a + 0.02}, {true, periodic_y, false}};
  std::vector<geometry::Plane> planes{{{0, 0, 0}, {0, 0, 1}}};
  auto dem = std::make_unique<DemSystem>(ParticleConfig{}, Material{}, contact, EngineConfig{},
                                         std::nullopt, planes, box);
  Rng rng(seed);
  for (int k = 0; k < nz; ++k) {
    for (int j = 0; j < ny; ++j) {
      for (int i = 0; i < nx; ++i) {
        GrainInit g;
        g.x = {(i + 0.5) * a + rng.uniform(-jit, jit), (j + 0.5) * a + rng.uniform(-jit, jit),
               0.003 + 0.15e-3 + k * a + rng.uniform(-jit, jit)};
        g.radius = 0.003 * (1.0 + radius_spread * rng.uniform(-1.0, 1.0));
        g.v = {speed * rng.uniform(-1, 1), speed * rng.uniform(-1, 1), speed * rng.uniform(-1, 1)};
        dem->add_grain(g);
      }
    }
  }
  return dem;
}

/// Per-id snapshot of the dynamic state, for bit-exact comparisons across reorderings.
struct Snapshot {
  std::map<std::uint64_t, std::vector<double>> by_id;
};

inline Snapshot snapshot(const DemSystem& dem) {
  Snapshot s;
  const Particles& p = dem.particles();
  for (std::size_t i = 0; i < p.size(); ++i) {
    auto& v = s.by_id[p.id[i]];
    for (const Vec3* q : {&p.x[i], &p.v[i], &p.omega[i], &p.force[i], &p.torque[i]}) {
      v.push_back(q->x);
      v.push_back(q->y);
      v.push_back(q->z);
    }
  }
  return s;
}

/// Bit-exact equality (EXPECT_EQ on doubles); reports the first mismatch only.
inline void expect_identical(const Snapshot& a, const Snapshot& b) {
  ASSERT_EQ(a.by_id.size(), b.by_id.size());
  for (const auto& [id, va] : a.by_id) {
    auto it = b.by_id.find(id);
    ASSERT_NE(it, b.by_id.end()) << "id " << id;
    const auto& vb = it->second;
    for (std::size_t k = 0; k < va.size(); ++k) {
      if (va[k] != vb[k]) {
        ADD_FAILURE() << "id " << id << " component " << k << ": " << va[k] << " vs " << vb[k];
        return;
      }
    }
  }
}

}  // namespace ibdem::dem::test
