#include "dem/wall_wear.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "core/error.hpp"

namespace ibdem::dem {

WallWear::WallWear(const geometry::PipePath& pipe, const WallWearConfig& cfg) : pipe_(pipe) {
  if (cfg.n_theta < 1) {
    throw InputError("wall_wear.n_theta", std::to_string(cfg.n_theta), "must be >= 1");
  }
  n_theta_ = cfg.n_theta;
  const double ds = cfg.element_length > 0.0 ? cfg.element_length : pipe.diameter() / 4.0;
  const double r = pipe.radius();
  bool have_bend = false;
  std::vector<double> rc;  // per element: bend radius, 0 for straight
  for (const auto& sg : pipe.segments()) {
    if (sg.is_bend && !have_bend) {
      bend_normal_ = sg.b;
      have_bend = true;
    }
    const int n = std::max(1, static_cast<int>(std::lround(sg.length / ds)));
    for (int k = 0; k < n; ++k) {
      s_edges_.push_back(sg.s0 + k * sg.length / n);
      rc.push_back(sg.is_bend ? sg.radius : 0.0);
    }
  }
  s_edges_.push_back(pipe.length());
  const int ns = n_s();
  area_.assign(static_cast<std::size_t>(ns) * static_cast<std::size_t>(n_theta_), 0.0);
  for (int i = 0; i < ns; ++i) {
    const double len =
        s_edges_[static_cast<std::size_t>(i) + 1] - s_edges_[static_cast<std::size_t>(i)];
    for (int j = 0; j < n_theta_; ++j) {
      const double t0 = theta_edge(j), t1 = theta_edge(j + 1);
      double a = r * len * (t1 - t0);
      if (rc[static_cast<std::size_t>(i)] > 0.0) {
        a = r * len *
            ((t1 - t0) + r / rc[static_cast<std::size_t>(i)] * (std::sin(t1) - std::sin(t0)));
      }
      area_[index(i, j)] = a;
    }
  }
  impact_.assign(area_.size(), 0.0);
  shear_.assign(area_.size(), 0.0);
  archard_.assign(area_.size(), 0.0);
  contact_time_.assign(area_.size(), 0.0);
}

double WallWear::theta_edge(int j) const {
  return 2.0 * std::numbers::pi * static_cast<double>(j) / static_cast<double>(n_theta_);
}

double WallWear::theta_of(const Vec3& x, const Vec3& c, const Vec3& t) const {
  Vec3 eb = cross(t, bend_normal_);
  if (norm(eb) < 1e-9) eb = cross(t, Vec3{0.0, 1.0, 0.0});
  eb = normalized(eb);
  const Vec3 ea = cross(t, eb);
  const Vec3 rel = x - c;
  double th = std::atan2(dot(rel, ea), dot(rel, eb));
  if (th < 0.0) th += 2.0 * std::numbers::pi;
  return th;
}

std::size_t WallWear::element_of(const Vec3& wall_point) const {
  const auto q = pipe_.query(wall_point);
  const double s = std::clamp(q.center.s, 0.0, pipe_.length());
  const auto cp = pipe_.centerline(s);
  const auto it = std::upper_bound(s_edges_.begin(), s_edges_.end(), s);
  const int i = std::clamp(static_cast<int>(it - s_edges_.begin()) - 1, 0, n_s() - 1);
  const double th = theta_of(wall_point, cp.point, cp.tangent);
  const int j =
      std::clamp(static_cast<int>(th / (2.0 * std::numbers::pi) * n_theta_), 0, n_theta_ - 1);
  return index(i, j);
}

void WallWear::add_contact(const Vec3& wall_point, const Vec3& normal, double fn, const Vec3& ft,
                           const Vec3& v_contact, double dt) {
  const std::size_t e = element_of(wall_point);
  const double vn = dot(v_contact, normal);
  const double approach = std::max(-vn, 0.0);
  const double vt = norm(v_contact - vn * normal);
  const double afn = std::abs(fn);
  impact_[e] += afn * approach * dt;
  shear_[e] += norm(ft) * vt * dt;
  archard_[e] += afn * vt * dt;
  contact_time_[e] += dt;
}

void WallWear::accumulate(const DemSystem& dem, double dt) {
  dem.wall_contacts(buffer_);  // every DEM step: the pairs are not walked
  const Particles& p = dem.particles();
  for (const ContactInfo& c : buffer_) {
    if (c.kind != ContactKind::pipe_wall) continue;
    const Vec3 arm = c.point - p.x[c.i];
    const Vec3 vc = p.v[c.i] + cross(p.omega[c.i], arm);
    add_contact(c.point, c.normal, norm(c.normal_force), c.tangential_force, vc, dt);
  }
  duration_ += dt;
}

void WallWear::set_state(const State& s) {
  const std::size_t n = area_.size();
  if (s.impact.size() != n || s.shear.size() != n || s.archard.size() != n ||
      s.contact_time.size() != n) {
    throw InputError("wall_wear", std::to_string(s.impact.size()) + " elements",
                     "the checkpoint's wall-wear map does not match this pipe's " +
                         std::to_string(n) + " elements");
  }
  impact_ = s.impact;
  shear_ = s.shear;
  archard_ = s.archard;
  contact_time_ = s.contact_time;
  duration_ = s.duration;
}

}  // namespace ibdem::dem
