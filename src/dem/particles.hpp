#pragma once
// Particles: the DEM's structure-of-arrays store of spheres (one entry per grain, all arrays of
// equal length). Storage order is NOT identity: DemSystem sorts grains spatially (cell order) at
// every neighbour rebuild and compacts the arrays when grains leave. `id` is the stable identity;
// `DemSystem::layout_version()` changes whenever the order or the count changes.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/vec3.hpp"

namespace ibdem::dem {

/// How a grain moves: `free` by Newton-Euler; `fixed` never moves (v = omega = 0); `prescribed`
/// moves at the velocity and spin it was given, held constant. The forces on fixed and
/// prescribed grains are still computed (the drag on a held sphere), they just do not move them.
/// Exactly (DemSystem::step): a fixed grain's x is never changed and its v, omega are zeroed at
/// add_grain; a prescribed grain keeps the v, omega it was added with, x += dt v each step, no
/// orientation is kept. Contacts with such a grain use the same formulas as between free grains
/// (m* from both masses), as LIGGGHTS' fix freeze does. Stored as its underlying value in
/// Particles::motion (0 free, 1 fixed, 2 prescribed).
enum class Motion : std::uint8_t { free, fixed, prescribed };

struct Particles {
  // --- per-grain physical state (SI) ---
  std::vector<std::uint64_t> id;       // stable identity, unique, never reused
  std::vector<double> radius;          // m
  std::vector<double> mass;            // kg = density * 4/3 pi r^3
  std::vector<double> inv_mass;        // 1/kg
  std::vector<double> inv_inertia;     // 1/(kg m2), solid sphere I = 2/5 m r^2
  std::vector<Vec3> x;                 // centre position, m
  std::vector<Vec3> v;                 // velocity, m/s
  std::vector<Vec3> omega;             // angular velocity, rad/s
  std::vector<Vec3> force;             // total force of the last evaluation (contacts + body +
                                       // external), N; used by the next step's first half-kick
  std::vector<Vec3> torque;            // total torque of the last evaluation, N m
  std::vector<Vec3> external_force;    // set by the fluid coupling; held (never cleared) by the DEM
  std::vector<Vec3> external_torque;   // idem, N m
  std::vector<double> insertion_time;  // s
  std::vector<int> quadrant;           // inlet quadrant 0..3 (Inserter), -1 if not inserted by it
  std::vector<std::uint8_t> motion;    // Motion of the grain, as its underlying value

  // --- engine bookkeeping (needed for a bit-identical restart; do not edit) ---
  int wall_slots = 0;          // wall contacts per grain: [pipe if any] then each plane
  std::vector<Vec3> x_ref;     // position at the last neighbour build, m
  std::vector<int> wall_hint;  // nearest pipe segment of the last query (PipePath hint)
  std::vector<Vec3> wall_xi;   // tangential spring per (grain, wall slot): [i * wall_slots + k]
  // Rolling-spring torque per (grain, wall slot), same layout as wall_xi, N m (rolling model
  // epsd2 only: empty otherwise; DemSystem sizes it; push_back leaves it to DemSystem).
  std::vector<Vec3> wall_roll;

  std::size_t size() const { return id.size(); }
  bool empty() const { return id.empty(); }

  /// Append one grain (all arrays grow by one; wall springs zero).
  void push_back(std::uint64_t id_, double radius_, double mass_, double inertia, const Vec3& x_,
                 const Vec3& v_, const Vec3& omega_, double insertion_time_, int quadrant_,
                 Motion motion_ = Motion::free);
  Motion motion_of(std::size_t i) const { return static_cast<Motion>(motion[i]); }
  /// Keep the grains with keep[i] != 0, in their order (stable compaction).
  void compact(const std::vector<unsigned char>& keep);
  /// Reorder: new slot k holds old grain order[k]; `scratch` is reused storage.
  void permute(const std::vector<std::size_t>& order, Particles& scratch);
  void reserve(std::size_t n);
  void clear();
};

}  // namespace ibdem::dem
