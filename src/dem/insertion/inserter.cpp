// Inserter: the deterministic insertion schedule and random placement (see inserter.hpp).
#include "dem/insertion/inserter.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/constants.hpp"
#include "core/error.hpp"

namespace ibdem::dem {

Inserter::Inserter(const InsertionConfig& cfg, double default_speed)
    : cfg_(cfg), speed_(cfg.speed.value_or(default_speed)), rng_(cfg.seed) {
  if (!(cfg_.rate > 0.0) || !std::isfinite(cfg_.rate)) {
    throw InputError("insertion.rate", std::to_string(cfg_.rate), "must be finite and > 0");
  }
  if (!(cfg_.region_length > 0.0)) {
    throw InputError("insertion.region_length", std::to_string(cfg_.region_length), "must be > 0");
  }
  if (cfg_.attempts < 1) {
    throw InputError("insertion.attempts", std::to_string(cfg_.attempts), "must be >= 1");
  }
  if (!(cfg_.end_time >= cfg_.start_time)) {
    throw InputError("insertion.end_time", std::to_string(cfg_.end_time),
                     "must be >= insertion.start_time");
  }
  if (!std::isfinite(speed_)) {
    throw InputError("insertion.speed", std::to_string(speed_), "must be finite");
  }
}

double Inserter::request_time(std::uint64_t k) const {
  return cfg_.start_time + static_cast<double>(k) / cfg_.rate;
}

int Inserter::quadrant(const geometry::PipePath& pipe, const Vec3& x) {
  Vec3 t, e1, e2;
  pipe.inlet_frame(t, e1, e2);
  const Vec3 rel = x - pipe.inlet().point;
  const double a = dot(rel, e1), b = dot(rel, e2);
  if (b >= 0.0) return a >= 0.0 ? 0 : 1;
  return a < 0.0 ? 2 : 3;
}

std::size_t Inserter::insert_due(DemSystem& dem) {
  const geometry::PipePath* pipe = dem.pipe();
  if (!pipe) throw Error("Inserter::insert_due: the DemSystem has no pipe");
  const double t_now = dem.time();
  const double t_next = request_time(requested_);
  if (t_next > t_now || t_next > cfg_.end_time) return 0;  // nothing due: cheap early exit
  const double r = 0.5 * dem.particle_config().diameter;
  const double s_lo = cfg_.region_start + r;
  const double s_hi = cfg_.region_start + cfg_.region_length - r;
  if (!(s_hi >= s_lo)) {
    throw InputError("insertion.region_length", std::to_string(cfg_.region_length),
                     "must be at least one particle diameter");
  }
  const double big_r = pipe->radius();
  if (!(big_r > r)) {
    throw InputError("particles.diameter", std::to_string(2.0 * r),
                     "must be smaller than the pipe diameter");
  }
  Vec3 t_in, e1_in, e2_in;
  pipe->inlet_frame(t_in, e1_in, e2_in);

  // Grains that could overlap a new one: centres inside the slab's bounding box, padded.
  const Particles& p = dem.particles();
  double r_max = r;
  for (double rj : p.radius) r_max = std::max(r_max, rj);
  Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  constexpr int kSamples = 17;
  for (int k = 0; k < kSamples; ++k) {
    const double s = s_lo + (s_hi - s_lo) * k / (kSamples - 1);
    const Vec3 c = pipe->centerline(s).point;
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], c[a]);
      hi[a] = std::max(hi[a], c[a]);
    }
  }
  const double pad = big_r + r + r_max + (s_hi - s_lo) / (kSamples - 1);
  lo -= Vec3{pad, pad, pad};
  hi += Vec3{pad, pad, pad};
  auto in_box = [&](const Vec3& x) {
    return x.x >= lo.x && x.x <= hi.x && x.y >= lo.y && x.y <= hi.y && x.z >= lo.z && x.z <= hi.z;
  };
  near_.clear();
  for (std::size_t j = 0; j < p.size(); ++j) {
    if (in_box(p.x[j])) near_.push_back(j);
  }

  std::size_t inserted = 0;
  while (true) {
    const double t_k = request_time(requested_);
    if (t_k > t_now || t_k > cfg_.end_time) break;
    ++requested_;
    for (int attempt = 0; attempt < cfg_.attempts; ++attempt) {
      const double u_s = rng_.uniform(), u_r = rng_.uniform(), u_phi = rng_.uniform();
      const double s = s_lo + (s_hi - s_lo) * u_s;
      const geometry::CenterlinePoint c = pipe->centerline(s);
      // Cross-section frame at s: the inlet's e2 made normal to the local tangent.
      Vec3 e2 = e2_in - dot(e2_in, c.tangent) * c.tangent;
      e2 = norm2(e2) > 1e-12 ? normalized(e2) : e1_in;
      const Vec3 e1 = cross(e2, c.tangent);
      const double rho = (big_r - r) * std::sqrt(u_r);
      const double phi = 2.0 * kPi * u_phi;
      const Vec3 x = c.point + (rho * std::cos(phi)) * e1 + (rho * std::sin(phi)) * e2;
      if (pipe->query(x).signed_distance > -r) continue;
      bool free = true;
      for (std::size_t j : near_) {
        const double cut = r + p.radius[j];
        if (norm2(x - p.x[j]) < cut * cut) {
          free = false;
          break;
        }
      }
      if (!free) continue;
      GrainInit g;
      g.x = x;
      g.v = speed_ * c.tangent;
      g.radius = r;
      g.insertion_time = t_now;
      g.quadrant = quadrant(*pipe, x);
      dem.add_grain(g);
      near_.push_back(dem.size() - 1);
      ++achieved_;
      ++inserted;
      break;
    }
  }
  return inserted;
}

InserterState Inserter::state() const {
  InserterState s;
  s.requested = requested_;
  s.achieved = achieved_;
  s.rng = rng_.state();
  return s;
}

void Inserter::set_state(const InserterState& s) {
  requested_ = s.requested;
  achieved_ = s.achieved;
  rng_.set_state(s.rng);
}

}  // namespace ibdem::dem
