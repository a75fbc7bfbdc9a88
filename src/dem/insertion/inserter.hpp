#pragma once
// Inserter: grains enter the pipe in an inlet slab at a steady rate Gamma (paper §3: insertion
// rate; Gamma_max is found by requesting more than the flow can carry). Deterministic schedule:
// grain k (k = 0, 1, ...) is requested at t_k = start_time + k / rate while t_k <= end_time.
// Each request tries up to `attempts` random centres, uniform in arc length s in
// [region_start + r, region_start + region_length - r] and uniform over the disk of radius
// R - r of the cross-section at s, and keeps the first that overlaps no grain (|x - x_j| >=
// r + r_j) and is inside the wall (signed distance <= -r); if none fits the request counts as
// not achieved (the region is full). The grain gets velocity `speed` (default: the app's inlet
// water velocity) along the centreline tangent at s, no spin, and its inlet quadrant.
//
// Inlet quadrants (paper Fig. 11), from PipePath::inlet_frame (t, e1, e2) with a = (x - o).e1,
// b = (x - o).e2, o the inlet centre (for the paper's elbow e2 = +z, e1 = e2 x t = +y):
//   0: b >= 0, a >= 0 (top, +e1)     1: b >= 0, a < 0 (top, -e1)
//   2: b < 0,  a < 0  (bottom, -e1)  3: b < 0,  a >= 0 (bottom, +e1)
// Random numbers: one ibdem::Rng, three draws per attempt (s, radius, angle), in request order,
// so a seed gives the same grains on every platform; the state is checkpointed (InserterState).
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/rng.hpp"
#include "dem/dem_config.hpp"
#include "dem/dem_system.hpp"
#include "geometry/pipe_path.hpp"

namespace ibdem::dem {

struct InserterState {
  std::uint64_t requested = 0;  // requests made (= index of the next request)
  std::uint64_t achieved = 0;   // grains actually inserted
  std::array<std::uint64_t, 4> rng{};
};

class Inserter {
 public:
  /// `default_speed`: used when cfg.speed is unset (the inlet water velocity), m/s.
  /// Throws InputError on an impossible configuration (rate <= 0, region too short for a grain,
  /// attempts < 1, ...). The DemSystem passed to insert_due must have a pipe.
  Inserter(const InsertionConfig& cfg, double default_speed);

  /// Make every request due at or before dem.time(); returns the grains inserted now.
  std::size_t insert_due(DemSystem& dem);

  std::uint64_t requested() const { return requested_; }
  std::uint64_t achieved() const { return achieved_; }
  /// Time of request k, s.
  double request_time(std::uint64_t k) const;
  double speed() const { return speed_; }

  InserterState state() const;
  void set_state(const InserterState& s);

  /// Inlet quadrant 0..3 of a point (numbering above).
  static int quadrant(const geometry::PipePath& pipe, const Vec3& x);

 private:
  InsertionConfig cfg_;
  double speed_ = 0.0;
  Rng rng_;
  std::uint64_t requested_ = 0, achieved_ = 0;
  std::vector<std::size_t> near_;  // scratch: grains near the slab
};

}  // namespace ibdem::dem
