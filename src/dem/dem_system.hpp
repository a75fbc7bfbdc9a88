#pragma once
// DemSystem: the discrete element engine — spheres (per-grain radius) under Newton–Euler,
// Hertz–Mindlin contacts with tangential history (dem/contact/hertz_mindlin.hpp, DESIGN §1),
// walls (a PipePath, planes, periodic box axes), O(N) neighbour search and removal at the pipe's
// ends. Insertion is the separate class dem/insertion/inserter.hpp.
//
// Time integration, velocity Verlet (as LIGGGHTS fix nve/sphere), one call of step(dt):
//   1. v += dt/2 F/m,  w += dt/2 T/I,  x += dt v            (F, T: forces of the previous step)
//   2. if any grain moved more than skin/2 since the last neighbour build (or the list was
//      invalidated by insertion/removal/restore): wrap periodic axes, sort grains by cell,
//      rebuild the cell lists and the half Verlet list (cutoff r_i + r_j + skin), carry the
//      tangential springs over by grain id
//   3. F = sum of contacts + (m - rho_f V) g + F_ext,  T = sum of contact torques + T_ext
//      (buoyancy -rho_f V g as in the paper, §2; F_ext/T_ext held from the fluid coupling)
//   4. v += dt/2 F/m,  w += dt/2 T/I,  t += dt
// Spheres need no orientation, so none is kept.
// Grains whose Motion (particles.hpp) is not `free` skip both kicks: a fixed grain (v = w = 0)
// stays where it is, a prescribed one drifts at its constant v (x += dt v, w held). Their forces
// (3.) are computed and stored all the same, and act on the free grains they touch.
//
// Contacts. Pair (i, j): n = (x_i - x_j)/|x_i - x_j|, overlap r_i + r_j - |x_i - x_j|,
// R* = r_i r_j/(r_i + r_j), m* = m_i m_j/(m_i + m_j), contact velocity
// v_i - v_j - (r_i w_i + r_j w_j) x n, torques -r_i n x Ft on i and -r_j n x Ft on j.
// Pipe: one contact per grain with the pipe surface, n = -(outward wall normal) at the nearest
// point, overlap r + signed_distance, R* = r, m* = m; the nearest point moves continuously
// across segment joints and the stored spring is projected onto the new tangent plane each step
// (inside the kernel), so the history survives the joint. Plane k: n = plane normal (pointing to
// the side where grains live), overlap r - (x - p).n. A spring is reset when its contact opens.
// Rolling resistance (ContactConfig::rolling_friction > 0; dem/contact/rolling_friction.hpp):
// LIGGGHTS' cdt torque (lever R* for pairs, r - overlap/2 for walls) or epsd2 spring torque
// (lever R* for pairs, r for walls; a history per pair and wall slot, carried over by id pair
// like the tangential spring, reset when the contact opens, kept in the state) on every pair and
// wall contact; off, the kernels do exactly the operations they did without it.
// Walls are queried only for grains flagged near them at the last build (distance to the wall
// below r + skin: a distance is 1-Lipschitz and no grain moves more than skin/2 between builds);
// the pipe query starts from the grain's last segment (PipePath::query(x, hint)).
//
// Performance: SoA arrays, grains re-sorted in cell order at every build (storage order changes:
// use ids), half list with the springs alongside, no heap allocation in step() once the buffers
// have grown. On a shared, loaded machine set OMP_WAIT_POLICY=passive (spinning threads that
// wait at a barrier for a descheduled one cost far more than they save).
//
// Determinism: every pair force is computed once (half list) and added to both grains; the
// grains are sorted into slabs of cells (neighbor_list.hpp) and the pair loop runs over even
// slabs, then odd slabs, in parallel, each slab serially, so no two threads touch the same grain
// and the order of every floating-point sum is fixed by the list alone. The other loops are
// `parallel for` over grains writing their own data. The result therefore does not depend on
// the thread count or schedule: same state -> bit-identical next state.
//
// Restart: state() returns plain data (DemState) holding everything the next steps depend on;
// set_state() restores it; a valid neighbour list is rebuilt from the stored build positions
// x_ref, which reproduces the list (and the summation order) exactly.
#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "core/vec3.hpp"
#include "dem/contact/hertz_mindlin.hpp"
#include "dem/dem_config.hpp"
#include "dem/particles.hpp"
#include "geometry/pipe_path.hpp"

namespace ibdem::dem {

class NeighborList;  // dem/neighbor/neighbor_list.hpp

/// Periodic axes of an axis-aligned box [lo, hi). Only the axes flagged periodic matter (a
/// non-periodic axis is unbounded unless a plane wall closes it). A periodic length must be at
/// least 3 neighbour cutoffs (2 r_max + skin).
struct PeriodicBox {
  Vec3 lo, hi;
  std::array<bool, 3> periodic{false, false, false};
};

/// What a grain is created with (DemSystem::add_grain).
struct GrainInit {
  Vec3 x, v, omega;
  double radius = 0.0;           // m; <= 0: ParticleConfig diameter / 2
  double insertion_time = 0.0;   // s (recorded; the grain exists from the call on)
  int quadrant = -1;             // inlet quadrant 0..3, -1 if none
  Motion motion = Motion::free;  // fixed: v, omega are zeroed; prescribed: v, omega held
};

/// Which end of the pipe a grain left by.
enum class PipeEnd { inlet, outlet };

/// One grain leaving the pipe (a row of exits.csv).
struct ExitRecord {
  std::uint64_t id = 0;
  double time = 0.0;  // s
  Vec3 x, v;          // m, m/s at removal
  PipeEnd end = PipeEnd::outlet;
  double insertion_time = 0.0;  // s
  int quadrant = -1;
};

enum class ContactKind { grain_grain, pipe_wall, plane_wall };

/// One active contact of the last force evaluation (force-network output).
struct ContactInfo {
  ContactKind kind = ContactKind::grain_grain;
  std::size_t i = 0;      // grain index (storage slot)
  std::size_t j = 0;      // grain_grain: other grain's index; plane_wall: plane index; pipe: 0
  Vec3 point;             // contact point, m (on i's surface along -n at distance r_i - overlap/2
                          // for pairs; the wall point for walls)
  Vec3 normal;            // unit, from j (or the wall) toward i
  Vec3 normal_force;      // on i, N (fn * normal)
  Vec3 tangential_force;  // on i, N
  double overlap = 0.0;   // m
};

struct ContactCounts {
  std::size_t grain_grain = 0;
  std::size_t grain_wall = 0;  // pipe + planes
};

/// Tangential spring of one grain pair, keyed by ids (id_a < id_b).
struct PairHistory {
  std::uint64_t id_a = 0, id_b = 0;
  Vec3 xi;  // m
};

/// Everything needed to continue a run bit-identically (plain data for the checkpoint archive).
struct DemState {
  double time = 0.0;               // s
  std::uint64_t step_count = 0;    // steps taken
  std::uint64_t next_id = 0;       // id of the next grain created
  Particles particles;             // all per-grain arrays, wall springs and x_ref included
  std::vector<PairHistory> pairs;  // non-zero pair springs
  // Non-zero rolling-spring torques of the pairs (rolling model epsd2; xi holds the torque, N m,
  // the one subtracted from id_a). Empty in checkpoints written before it existed.
  std::vector<PairHistory> roll_pairs;
  bool neighbours_valid = false;  // true: the list is rebuilt from particles.x_ref at restore
};

class DemSystem {
 public:
  /// `pipe`: the pipe wall (copied), or none. `planes`: plane walls, normals toward the grains.
  /// `box`: periodic axes, or none. Throws InputError on inconsistent settings.
  DemSystem(const ParticleConfig& particle, const Material& wall, const ContactConfig& contact,
            const EngineConfig& engine, std::optional<geometry::PipePath> pipe = std::nullopt,
            std::vector<geometry::Plane> planes = {},
            std::optional<PeriodicBox> box = std::nullopt);
  ~DemSystem();
  DemSystem(const DemSystem&) = delete;
  DemSystem& operator=(const DemSystem&) = delete;

  /// Advance by dt (s), algorithm above. No heap allocation once the buffers have grown.
  void step(double dt);

  /// Add one grain; returns its id. Its force starts as its body force (the caller places it
  /// without overlap). Invalidates the neighbour list (rebuilt at the next step, springs kept).
  /// g.motion: fixed zeroes g.v and g.omega; prescribed keeps them for good (Motion).
  std::uint64_t add_grain(const GrainInit& g);
  /// Remove grains whose centre is past the pipe's outlet plane, or before its inlet plane
  /// (left backwards); appends one record each to `out`; returns how many. No pipe: returns 0.
  std::size_t remove_exited(std::vector<ExitRecord>& out);
  /// Remove the grains with the given ids (unknown ids are ignored); returns how many.
  std::size_t remove_ids(const std::vector<std::uint64_t>& ids);

  Particles& particles() { return p_; }
  const Particles& particles() const { return p_; }
  std::size_t size() const { return p_.size(); }
  /// Changes whenever grains are added, removed or reordered (index -> id maps go stale).
  std::uint64_t layout_version() const { return layout_version_; }
  /// Storage index of a grain id, or -1 (O(N) search).
  std::ptrdiff_t index_of(std::uint64_t id) const;

  double time() const { return time_; }
  void set_time(double t) { time_ = t; }
  std::uint64_t step_count() const { return step_count_; }
  std::uint64_t neighbour_builds() const { return builds_; }
  /// Force a neighbour rebuild at the next step (springs kept).
  void invalidate_neighbours();

  /// Active contacts of the last force evaluation (empty right after construction/restore).
  void contacts(std::vector<ContactInfo>& out) const;
  /// The wall contacts alone (the tail of contacts(), same order), without walking the pairs.
  void wall_contacts(std::vector<ContactInfo>& out) const;
  std::vector<ContactInfo> contacts() const {
    std::vector<ContactInfo> c;
    contacts(c);
    return c;
  }
  ContactCounts contact_counts() const;

  double kinetic_energy() const;  // translational + rotational, J

  /// Mass of a grain of radius r from the particle density, kg.
  double mass_of(double radius) const;
  const ParticleConfig& particle_config() const { return particle_; }
  const EngineConfig& engine_config() const { return engine_; }
  const PairCoefficients& pair_coefficients() const { return pair_coef_; }
  const PairCoefficients& wall_coefficients() const { return wall_coef_; }
  const geometry::PipePath* pipe() const { return pipe_ ? &*pipe_ : nullptr; }
  const std::vector<geometry::Plane>& planes() const { return planes_; }
  const std::optional<PeriodicBox>& box() const { return box_; }

  DemState state() const;
  /// Restore a state() of a system built with the same configuration and walls. A state whose
  /// particles.motion is empty (written before the field existed) restores all grains free.
  void set_state(const DemState& s);

 private:
  void rebuild();
  template <class F>
  void for_each_touching_pair(F&& f) const;
  void build_from_reference();
  void detach_history();
  void append_wall_contacts(std::vector<ContactInfo>& out) const;
  // Force evaluation (step 3.-4.), dem_system.cpp: compute_forces() composes the kernels below.
  struct ForceArrays;  // the raw arrays and constants the kernels use, gathered once per call
  void compute_forces(double dt);
  static void pair_force(const ForceArrays& a, std::size_t i, std::uint32_t q, const Vec3& d,
                         Vec3& f, Vec3& t);
  void slab_pair_forces(const ForceArrays& a, std::size_t slab);
  void far_pair_forces(const ForceArrays& a, std::size_t n);
  void wall_forces(const ForceArrays& a, std::size_t i, Vec3& f, Vec3& t);
  void finish_grain(const ForceArrays& a, std::size_t i);
  void finish_slab(const ForceArrays& a, std::size_t slab);
  std::size_t remove_where(const std::vector<unsigned char>& remove);

  ParticleConfig particle_;
  Material wall_material_;
  ContactConfig contact_;
  EngineConfig engine_;
  std::optional<geometry::PipePath> pipe_;
  std::vector<geometry::Plane> planes_;
  std::optional<PeriodicBox> box_;
  PairCoefficients pair_coef_, wall_coef_;

  Particles p_, scratch_;
  double time_ = 0.0;
  std::uint64_t step_count_ = 0, next_id_ = 0, layout_version_ = 0, builds_ = 0;

  // Neighbour list and the per-pair data laid alongside it (see dem_system.cpp).
  std::unique_ptr<NeighborList> list_;
  bool list_valid_ = false;
  std::vector<Vec3> pair_xi_;    // tangential spring (history) of each listed pair
  bool epsd2_ = false;           // rolling model epsd2 on: the rolling springs below are kept
  std::vector<Vec3> pair_roll_;  // rolling-spring torque of each listed pair (epsd2)
  std::vector<PairHistory> pending_roll_;  // rolling springs keyed by id while the list is invalid
  struct PairRecord {
    Vec3 ft;          // tangential force on i of the last evaluation
    double fn = 0.0;  // signed normal force of the last evaluation
  };
  std::vector<PairRecord> pair_rec_;
  std::vector<unsigned char> pair_touch_;  // pair in contact at the last evaluation
  std::vector<unsigned char> near_wall_;   // per grain and wall slot: may touch before next build
  std::vector<Vec3> wall_f_, wall_ft_;     // last wall force and its tangential part per slot
  std::vector<Vec3> wall_n_;               // last wall normal per slot
  std::vector<double> wall_delta_;         // last wall overlap per slot (0: no contact)
  std::vector<PairHistory> pending_;       // springs keyed by id while the list is invalid
  // scratch reused across rebuilds and removals (no allocation in steady state)
  std::vector<std::size_t> order_;
  std::vector<std::pair<std::uint64_t, std::uint32_t>> id_index_;
  std::vector<unsigned char> keep_, remove_mask_;
};

}  // namespace ibdem::dem
