// PipePath: construction and validation from a PipeSpec, centreline evaluation, nearest-point
// wall queries and the bounding box of a chain of straight and circular bend segments (DESIGN §2).
#include "geometry/pipe_path.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <string>

#include "core/error.hpp"

namespace ibdem::geometry {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string fmt_double(double v) {
  std::ostringstream os;
  os.precision(17);
  os << v;
  return os.str();
}

std::string fmt_vec(const Vec3& v) {
  return "[" + fmt_double(v.x) + ", " + fmt_double(v.y) + ", " + fmt_double(v.z) + "]";
}

bool finite(const Vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

/// A unit vector normal to the unit vector t (any one; deterministic).
Vec3 any_normal(const Vec3& t) {
  const Vec3 a = std::abs(t.x) < 0.9 ? Vec3{1.0, 0.0, 0.0} : Vec3{0.0, 1.0, 0.0};
  return normalized(a - dot(a, t) * t);
}

/// Extent along unit axis e of a disk of radius r normal to the unit vector t: r |e x t|.
double disk_extent(const Vec3& t, int k, double r) {
  const double tk = t[k];
  return r * std::sqrt(std::max(0.0, 1.0 - tk * tk));
}

}  // namespace

// One candidate nearest point on one piece.
struct PipePath::Candidate {
  double d2 = kInf;  // |x - c|^2
  Vec3 c, t;         // nearest point and unit tangent there
  Vec3 perp;         // a unit normal to t (used when x lies on the centreline)
  double s = 0.0;    // arc length (bends: filled by finish() from cos/sin of the angle)
  double cos_phi = 1.0, sin_phi = 0.0;
  const Piece* piece = nullptr;
  bool at_lo = false, at_hi = false;  // clamped at the piece's start / end
};

PipeSpec PipeSpec::paper_elbow() {
  // DESIGN §2: D = 25.4 mm; 2.5 D straight along +x from the origin, a 90 degree bend of
  // centreline radius 1 D up toward +z (centre (0.0635, 0, 0.0254)), 5 D straight along +z.
  PipeSpec spec;
  spec.diameter = 0.0254;
  spec.origin = {0.0, 0.0, 0.0};
  spec.direction = {1.0, 0.0, 0.0};
  spec.path = {StraightSpec{0.0635}, BendSpec{90.0, 0.0254, Vec3{0.0, 0.0, 1.0}},
               StraightSpec{0.127}};
  return spec;
}

PipePath::PipePath(const PipeSpec& spec) {
  if (!(spec.diameter > 0.0) || !std::isfinite(spec.diameter)) {
    throw InputError("pipe.diameter", fmt_double(spec.diameter), "must be finite and > 0");
  }
  if (!finite(spec.origin)) {
    throw InputError("pipe.origin", fmt_vec(spec.origin), "must be finite");
  }
  if (!finite(spec.direction) || !(norm(spec.direction) > 0.0)) {
    throw InputError("pipe.direction", fmt_vec(spec.direction), "must be a finite non-zero vector");
  }
  if (spec.path.empty()) {
    throw InputError("pipe.path", "[]", "must hold at least one segment");
  }
  diameter_ = spec.diameter;
  const double r_pipe = 0.5 * diameter_;

  Vec3 p = spec.origin;
  Vec3 t = normalized(spec.direction);
  double s = 0.0;
  for (std::size_t i = 0; i < spec.path.size(); ++i) {
    const std::string key = "pipe.path[" + std::to_string(i) + "]";
    Segment seg;
    seg.s0 = s;
    seg.start = p;
    seg.t0 = t;
    if (const auto* st = std::get_if<StraightSpec>(&spec.path[i])) {
      if (!(st->length > 0.0) || !std::isfinite(st->length)) {
        throw InputError(key + ".straight", fmt_double(st->length),
                         "length must be finite and > 0");
      }
      seg.is_bend = false;
      seg.length = st->length;
      seg.end = p + st->length * t;
      seg.t1 = t;
    } else {
      const auto& bd = std::get<BendSpec>(spec.path[i]);
      if (!(bd.angle_deg > 0.0 && bd.angle_deg < 360.0)) {
        throw InputError(key + ".bend", fmt_double(bd.angle_deg),
                         "angle must be in (0, 360) degrees");
      }
      if (!(bd.radius > r_pipe) || !std::isfinite(bd.radius)) {
        throw InputError(key + ".radius", fmt_double(bd.radius),
                         "bend radius must be finite and > D/2 = " + fmt_double(r_pipe));
      }
      if (!finite(bd.toward)) {
        throw InputError(key + ".toward", fmt_vec(bd.toward), "must be finite");
      }
      const Vec3 toward_n = bd.toward - dot(bd.toward, t) * t;
      if (!(norm(toward_n) > 1e-9 * norm(bd.toward))) {
        throw InputError(key + ".toward", fmt_vec(bd.toward),
                         "must not be zero or parallel to the incoming tangent " + fmt_vec(t));
      }
      seg.is_bend = true;
      seg.radius = bd.radius;
      seg.angle = bd.angle_deg * std::numbers::pi / 180.0;
      seg.length = seg.radius * seg.angle;
      seg.n0 = normalized(toward_n);
      seg.b = cross(t, seg.n0);
      seg.center = p + seg.radius * seg.n0;
      // c(phi) = centre - R n0 cos(phi) + R t0 sin(phi); t(phi) = t0 cos(phi) + n0 sin(phi).
      const double ca = std::cos(seg.angle), sa = std::sin(seg.angle);
      seg.end = seg.center - seg.radius * ca * seg.n0 + seg.radius * sa * t;
      seg.t1 = normalized(ca * t + sa * seg.n0);
    }
    segments_.push_back(seg);
    p = seg.end;
    t = seg.t1;
    s += seg.length;
  }
  length_ = s;

  // Pieces for query(): the segments, a straight end segment extended to infinity, and a ray
  // beyond an end that is a bend.
  const int n = segment_count();
  auto straight_piece = [](int segment, double s0, const Vec3& start, const Vec3& dir, double tmin,
                           double tmax) {
    Piece pc;
    pc.is_bend = false;
    pc.segment = segment;
    pc.s0 = s0;
    pc.start = start;
    pc.t = dir;
    pc.perp = any_normal(dir);
    pc.tmin = tmin;
    pc.tmax = tmax;
    return pc;
  };
  if (segments_.front().is_bend) {
    pieces_.push_back(
        straight_piece(-1, 0.0, segments_.front().start, segments_.front().t0, -kInf, 0.0));
    piece_offset_ = 1;
  }
  for (int i = 0; i < n; ++i) {
    const Segment& sg = segments_[static_cast<std::size_t>(i)];
    if (!sg.is_bend) {
      pieces_.push_back(straight_piece(i, sg.s0, sg.start, sg.t0, i == 0 ? -kInf : 0.0,
                                       i == n - 1 ? kInf : sg.length));
    } else {
      Piece pc;
      pc.is_bend = true;
      pc.segment = i;
      pc.s0 = sg.s0;
      pc.center = sg.center;
      pc.ea = -sg.n0;
      pc.eb = sg.t0;
      pc.radius = sg.radius;
      pc.angle = sg.angle;
      pc.cos_angle = std::cos(sg.angle);
      pc.sin_angle = std::sin(sg.angle);
      pieces_.push_back(pc);
    }
  }
  if (segments_.back().is_bend) {
    pieces_.push_back(
        straight_piece(n, length_, segments_.back().end, segments_.back().t1, 0.0, kInf));
  }
  box_ = compute_bounding_box();
}

CenterlinePoint PipePath::centerline(double s) const {
  const int n = segment_count();
  CenterlinePoint cp;
  cp.s = s;
  if (s < 0.0) {
    const Segment& sg = segments_.front();
    cp.point = sg.start + s * sg.t0;
    cp.tangent = sg.t0;
    cp.segment = -1;
    return cp;
  }
  if (s > length_) {
    const Segment& sg = segments_.back();
    cp.point = sg.end + (s - length_) * sg.t1;
    cp.tangent = sg.t1;
    cp.segment = n;
    return cp;
  }
  int i = 0;
  while (i < n - 1 && s > segments_[static_cast<std::size_t>(i)].s0 +
                              segments_[static_cast<std::size_t>(i)].length) {
    ++i;
  }
  const Segment& sg = segments_[static_cast<std::size_t>(i)];
  const double u = std::clamp(s - sg.s0, 0.0, sg.length);
  cp.segment = i;
  if (!sg.is_bend) {
    cp.point = sg.start + u * sg.t0;
    cp.tangent = sg.t0;
  } else {
    const double phi = u / sg.radius;
    const double c = std::cos(phi), sn = std::sin(phi);
    cp.point = sg.center - sg.radius * c * sg.n0 + sg.radius * sn * sg.t0;
    cp.tangent = normalized(c * sg.t0 + sn * sg.n0);
  }
  return cp;
}

void PipePath::eval_piece(const Piece& p, const Vec3& x, Candidate& c) const {
  c.piece = &p;
  if (!p.is_bend) {
    // Clamped projection onto the line start + tau t, tau in [tmin, tmax].
    const double tau_raw = dot(x - p.start, p.t);
    const double tau = std::clamp(tau_raw, p.tmin, p.tmax);
    c.at_lo = tau_raw <= p.tmin;
    c.at_hi = tau_raw >= p.tmax;
    c.c = p.start + tau * p.t;
    c.t = p.t;
    c.perp = p.perp;
    c.s = p.s0 + tau;
    c.d2 = norm2(x - c.c);
    return;
  }
  // Bend: project into the bend plane; the nearest point of the full circle is along the
  // in-plane direction (cos phi, sin phi) in the axes (ea, eb). Without atan2: phi lies in
  // [0, angle] iff sin(phi) >= 0 and sin(angle - phi) >= 0 (angle <= pi), or iff not both < 0
  // (angle > pi).
  const Vec3 v = x - p.center;
  const double a = dot(v, p.ea), b = dot(v, p.eb);
  const double rho = std::sqrt(a * a + b * b);
  double cphi = 1.0, sphi = 0.0;
  if (rho > 0.0) {
    cphi = a / rho;
    sphi = b / rho;
  }
  const double s_rel = p.sin_angle * cphi - p.cos_angle * sphi;  // sin(angle - phi)
  const bool in_arc =
      p.angle <= std::numbers::pi ? (sphi >= 0.0 && s_rel >= 0.0) : !(sphi < 0.0 && s_rel < 0.0);
  c.at_lo = c.at_hi = false;
  if (!in_arc) {
    // Nearest of the two end points.
    const Vec3 p0 = p.center + p.radius * p.ea;
    const Vec3 p1 = p.center + p.radius * (p.cos_angle * p.ea + p.sin_angle * p.eb);
    if (norm2(x - p0) <= norm2(x - p1)) {
      cphi = 1.0;
      sphi = 0.0;
      c.at_lo = true;
    } else {
      cphi = p.cos_angle;
      sphi = p.sin_angle;
      c.at_hi = true;
    }
  }
  const Vec3 radial = cphi * p.ea + sphi * p.eb;  // outward, in the bend plane
  c.c = p.center + p.radius * radial;
  c.t = -sphi * p.ea + cphi * p.eb;
  c.perp = radial;
  c.cos_phi = cphi;
  c.sin_phi = sphi;
  c.d2 = norm2(x - c.c);
}

WallQuery PipePath::finish(const Vec3& x, const Candidate& c) const {
  const Piece& p = *c.piece;
  WallQuery q;
  q.center.point = c.c;
  q.center.tangent = c.t;
  if (p.is_bend) {
    double phi = c.at_lo ? 0.0 : (c.at_hi ? p.angle : std::atan2(c.sin_phi, c.cos_phi));
    if (phi < 0.0) phi += 2.0 * std::numbers::pi;  // only for angle > pi
    q.center.s = p.s0 + p.radius * std::min(phi, p.angle);
  } else {
    q.center.s = c.s;
  }
  const int n = segment_count();
  q.center.segment = q.center.s < 0.0 ? -1 : (q.center.s > length_ ? n : p.segment);
  const double d = std::sqrt(c.d2);
  q.normal = d > 0.0 ? (x - c.c) / d : c.perp;
  q.signed_distance = d - radius();
  q.wall_point = c.c + radius() * q.normal;
  return q;
}

WallQuery PipePath::query(const Vec3& x) const {
  // Two candidate slots, swapped instead of copied: allocation- and copy-free.
  Candidate slot[2];
  int best = 0;
  for (const Piece& p : pieces_) {
    Candidate& cand = slot[1 - best];
    eval_piece(p, x, cand);
    if (cand.d2 < slot[best].d2) best = 1 - best;
  }
  return finish(x, slot[best]);
}

WallQuery PipePath::query(const Vec3& x, int hint_segment) const {
  const int np = static_cast<int>(pieces_.size());
  const int hp =
      std::clamp(std::clamp(hint_segment, -1, segment_count()) + piece_offset_, 0, np - 1);
  const double r2 = radius() * radius();
  Candidate slot[2];
  int best = 0;
  // 1. The hint piece alone: an unclamped nearest point with |x - c| < R is a critical point of
  // the distance to the whole centreline, hence the global nearest point (a pipe that does not
  // come within D of itself has reach >= R).
  eval_piece(pieces_[static_cast<std::size_t>(hp)], x, slot[0]);
  if (!slot[0].at_lo && !slot[0].at_hi && slot[0].d2 < r2) return finish(x, slot[0]);
  // 2. The window hint - 1 .. hint + 1: accepted when its nearest point is not clamped at the
  // window's outer ends and x is inside the pipe (same argument).
  const int lo = std::max(hp - 1, 0), hi = std::min(hp + 1, np - 1);
  int best_i = hp;
  auto consider = [&](int i) {
    Candidate& cand = slot[1 - best];
    eval_piece(pieces_[static_cast<std::size_t>(i)], x, cand);
    if (cand.d2 < slot[best].d2) {
      best = 1 - best;
      best_i = i;
    }
  };
  if (lo < hp) consider(lo);
  if (hi > hp) consider(hi);
  const Candidate& w = slot[best];
  const bool at_window_end = (best_i == lo && w.at_lo) || (best_i == hi && w.at_hi);
  if (!at_window_end && w.d2 < r2) return finish(x, w);
  // 3. Every other piece (each piece is evaluated at most once).
  for (int i = 0; i < lo; ++i) consider(i);
  for (int i = hi + 1; i < np; ++i) consider(i);
  return finish(x, slot[best]);
}

Plane PipePath::inlet() const { return {segments_.front().start, segments_.front().t0}; }

Plane PipePath::outlet() const { return {segments_.back().end, segments_.back().t1}; }

Aabb PipePath::compute_bounding_box() const {
  const double r = radius();
  Aabb box{{kInf, kInf, kInf}, {-kInf, -kInf, -kInf}};
  auto grow = [&box](int k, double lo, double hi) {
    box.lo[k] = std::min(box.lo[k], lo);
    box.hi[k] = std::max(box.hi[k], hi);
  };
  for (const Segment& sg : segments_) {
    // The tube is the union of the cross-section disks along the segment; per axis its extent is
    // the extreme over the arc of c_k +- r |e_k x t|. Straights: the two end disks (exact).
    for (int k = 0; k < 3; ++k) {
      const double e0 = disk_extent(sg.t0, k, r), e1 = disk_extent(sg.t1, k, r);
      grow(k, std::min(sg.start[k] - e0, sg.end[k] - e1),
           std::max(sg.start[k] + e0, sg.end[k] + e1));
    }
    if (!sg.is_bend) continue;
    // Bends: sample the angle, then golden-section refine every sampled local extreme (the
    // functions are smooth where they can be extreme), so the box is exact to ~1e-15 m.
    for (int k = 0; k < 3; ++k) {
      for (int sign = -1; sign <= 1; sign += 2) {
        auto f = [&](double phi) {  // sign * (c_k + sign r |e_k x t|): maximise
          const double cph = std::cos(phi), sph = std::sin(phi);
          const Vec3 c = sg.center - sg.radius * cph * sg.n0 + sg.radius * sph * sg.t0;
          const Vec3 t = cph * sg.t0 + sph * sg.n0;
          return sign * c[k] + disk_extent(t, k, r);
        };
        constexpr int kSamples = 256;
        const double dphi = sg.angle / kSamples;
        double prev = f(0.0), cur = f(dphi);
        for (int i = 1; i < kSamples; ++i) {
          const double next = f((i + 1) * dphi);
          if (cur >= prev && cur >= next) {
            double a = (i - 1) * dphi, b = (i + 1) * dphi;
            constexpr double g = 0.6180339887498949;  // (sqrt(5) - 1) / 2
            double x1 = b - g * (b - a), x2 = a + g * (b - a);
            double f1 = f(x1), f2 = f(x2);
            for (int it = 0; it < 80 && b - a > 1e-14; ++it) {
              if (f1 < f2) {
                a = x1;
                x1 = x2;
                f1 = f2;
                x2 = a + g * (b - a);
                f2 = f(x2);
              } else {
                b = x2;
                x2 = x1;
                f2 = f1;
                x1 = b - g * (b - a);
                f1 = f(x1);
              }
            }
            const double fm = std::max({f1, f2, cur});
            if (sign > 0) {
              box.hi[k] = std::max(box.hi[k], fm);
            } else {
              box.lo[k] = std::min(box.lo[k], -fm);
            }
          }
          prev = cur;
          cur = next;
        }
      }
    }
  }
  return box;
}

void PipePath::inlet_frame(Vec3& t, Vec3& e1, Vec3& e2) const {
  t = segments_.front().t0;
  const Vec3 z{0.0, 0.0, 1.0};
  Vec3 up = z - dot(z, t) * t;
  if (norm(up) < 1e-9) {
    // Vertical inlet: the first bend's `toward` (stored as n0, already normal to its tangent,
    // which for a bend directly after vertical straights is t), else any normal.
    up = any_normal(t);
    for (const Segment& sg : segments_) {
      if (sg.is_bend) {
        const Vec3 w = sg.n0 - dot(sg.n0, t) * t;
        if (norm(w) > 1e-9) up = w;
        break;
      }
    }
  }
  e2 = normalized(up);
  e1 = cross(e2, t);
}

}  // namespace ibdem::geometry
