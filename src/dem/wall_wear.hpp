#pragma once
// WallWear: per wall element, sums over the DEM steps of the work the grains do on the pipe wall
// (docs/engineering.md, "Wall-wear map"): the in-run counterpart of python/ibdem/wear.py, which
// can only sample the contact frames (impacts between frames are missed there; here every DEM
// step counts).
//
// Elements: the (s, theta) surface of the pipe wall, each segment cut into
// max(1, round(length / element_length)) elements along the centreline (element_length default
// D/4) times n_theta around (default 36). theta is measured in the section frame of
// src/analysis/pipe_sections.hpp and python/ibdem/pipe.py: from e_bend = t x b / |t x b| (b the
// first bend's plane normal t0 x n0, else +y: toward the bend's outer wall; -z in the paper's
// horizontal leg) toward e_across = t x e_bend. Areas: R dtheta ds on a straight segment,
// R ds [dtheta + (R / Rc)(sin theta1 - sin theta0)] on a bend (they tile the wall exactly).
//
// Per pipe-wall contact (DemSystem::contacts, kind pipe_wall) held over a step dt: with n the
// unit normal from the wall toward the grain, v_c = v + omega x (wall point - x) the velocity
// of the grain's material at the contact, v_a = max(-v_c.n, 0) its approach speed and
// v_t = v_c - (v_c.n) n its sliding velocity:
//   impact  += |F_n| v_a dt   (J; EDEM's cumulative normal energy)
//   shear   += |F_t| |v_t| dt (J; friction work, EDEM's cumulative tangential energy)
//   archard += |F_n| |v_t| dt (N m; Archard's load x sliding distance: worn volume = k/H x it)
//   contact_time += dt        (s; its mean contact count = contact_time / duration)
// in the element holding the wall point. Plain data, deterministic (contacts in list order).
#include <cstddef>
#include <vector>

#include "core/vec3.hpp"
#include "dem/dem_system.hpp"
#include "geometry/pipe_path.hpp"

namespace ibdem::dem {

struct WallWearConfig {
  double element_length = 0.0;  // m along the centreline; <= 0: D/4
  int n_theta = 36;             // elements around the wall
};

class WallWear {
 public:
  /// The pipe is copied.
  explicit WallWear(const geometry::PipePath& pipe, const WallWearConfig& cfg = {});

  /// Add the pipe-wall contacts of the last force evaluation of `dem`, each held over dt (s).
  /// Call after every DemSystem::step(dt). No heap allocation once its buffer has grown.
  void accumulate(const DemSystem& dem, double dt);
  /// One contact: wall point, unit normal from the wall toward the grain, |F_n|, the
  /// tangential force on the grain, the velocity of the grain's material at the contact point.
  void add_contact(const Vec3& wall_point, const Vec3& normal, double fn, const Vec3& ft,
                   const Vec3& v_contact, double dt);

  int n_s() const { return static_cast<int>(s_edges_.size()) - 1; }
  int n_theta() const { return n_theta_; }
  std::size_t size() const { return area_.size(); }
  /// Flat index of element (i along s, j around): i * n_theta + j.
  std::size_t index(int i, int j) const {
    return static_cast<std::size_t>(i) * static_cast<std::size_t>(n_theta_) + static_cast<std::size_t>(j);
  }
  double s_edge(int i) const { return s_edges_[static_cast<std::size_t>(i)]; }  // m, i in [0, n_s]
  double theta_edge(int j) const;                                           // rad, j in [0, n_theta]
  /// The element holding a wall point (its nearest centreline point, clamped to the pipe).
  std::size_t element_of(const Vec3& wall_point) const;
  /// theta (rad, [0, 2 pi)) of a point about the centreline point c with tangent t.
  double theta_of(const Vec3& x, const Vec3& c, const Vec3& t) const;

  const std::vector<double>& area() const { return area_; }                  // m2
  const std::vector<double>& impact() const { return impact_; }              // J
  const std::vector<double>& shear() const { return shear_; }                // J
  const std::vector<double>& archard() const { return archard_; }            // N m
  const std::vector<double>& contact_time() const { return contact_time_; }  // s
  double duration() const { return duration_; }                               // s, sum of dt

  /// Everything a checkpoint must store to continue the sums exactly.
  struct State {
    std::vector<double> impact, shear, archard, contact_time;
    double duration = 0.0;
  };
  State state() const { return {impact_, shear_, archard_, contact_time_, duration_}; }
  /// Restore a state() of an accumulator of the same pipe and config (InputError otherwise).
  void set_state(const State& s);

 private:
  geometry::PipePath pipe_;  // a copy (small: the segments)
  int n_theta_ = 36;
  Vec3 bend_normal_{0.0, 1.0, 0.0};
  std::vector<double> s_edges_;
  std::vector<double> area_, impact_, shear_, archard_, contact_time_;
  double duration_ = 0.0;
  std::vector<ContactInfo> buffer_;
};

}  // namespace ibdem::dem
