#pragma once
// TwoBody: a minimal two-body DEM integrator, local to the contact verification tests. It moves
// a sphere i against a sphere j (free or fixed) or a plane wall, calling the contact kernel once
// per step, and records what the Chung & Ooi (2011) benchmarks measure.
//
// Time stepping: kick-drift-kick velocity Verlet for translation and rotation alike, as
// LIGGGHTS' fix nve/sphere (v, w half kick; x drift; forces from the half-step velocities;
// v, w half kick). Second order for the elastic force; spheres need no orientation.
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/constants.hpp"
#include "core/vec3.hpp"
#include "dem/contact/hertz_mindlin.hpp"

namespace ibdem::dem::test {

struct Body {
  double radius = 0.0;   // m
  double mass = 0.0;     // kg
  double inertia = 0.0;  // kg m2 (solid sphere: 2/5 m r^2)
  bool fixed = false;    // infinite mass and inertia, never moves
  Vec3 x, v, w;          // position, velocity, angular velocity
};

inline Body sphere(double radius, double density) {
  Body b;
  b.radius = radius;
  b.mass = density * 4.0 / 3.0 * kPi * radius * radius * radius;
  b.inertia = 0.4 * b.mass * radius * radius;
  return b;
}

/// What one impact produced, summed over the steps in contact.
struct ImpactRecord {
  double fn_max = 0.0;        // largest normal force, N
  double delta_max = 0.0;     // largest overlap, m
  double t_contact = 0.0;     // contact duration, s (overlap crossings interpolated linearly)
  Vec3 jn;                    // normal impulse on i (net, attractive tail included), N s
  double jn_repulsive = 0.0;  // impulse of the repulsive part of Fn only, N s
  double jn_abs = 0.0;        // integral of |Fn| dt (what the LIGGGHTS cap scales with), N s
  Vec3 jt;                    // tangential impulse on i, N s
  int steps = 0;              // steps in contact
  bool separated = false;     // false if max_steps ran out
};

/// Plane wall through `point` with unit normal `normal` (pointing into the free side).
struct Wall {
  Vec3 point;
  Vec3 normal{0.0, 0.0, 1.0};
};

/// Integrates i against j (sphere) or a wall until they separate after a first contact.
class TwoBody {
 public:
  TwoBody(const PairCoefficients& c, double dt) : c_(c), dt_(dt) {}

  /// Sphere i against sphere j.
  ImpactRecord collide(Body& i, Body& j, int max_steps = 1000000) {
    return run(i, &j, nullptr, max_steps);
  }
  /// Sphere i against a fixed wall.
  ImpactRecord collide(Body& i, const Wall& wall, int max_steps = 1000000) {
    return run(i, nullptr, &wall, max_steps);
  }

 private:
  struct Geometry {
    double delta = 0.0;
    Vec3 n;
  };

  Geometry geometry(const Body& i, const Body* j, const Wall* wall) const {
    Geometry g;
    if (wall) {
      g.n = wall->normal;
      g.delta = i.radius - dot(i.x - wall->point, wall->normal);
    } else {
      const Vec3 d = i.x - j->x;
      const double r = norm(d);
      g.n = d / r;
      g.delta = i.radius + j->radius - r;
    }
    return g;
  }

  static void kick(Body& b, const Vec3& f, const Vec3& t, double h) {
    if (b.fixed) return;
    b.v += (h / b.mass) * f;
    b.w += (h / b.inertia) * t;
  }

  ImpactRecord run(Body& i, Body* j, const Wall* wall, int max_steps) {
    ImpactRecord rec;
    const bool j_moves = j && !j->fixed;
    const double r_star = j ? i.radius * j->radius / (i.radius + j->radius) : i.radius;
    const double m_star = j_moves ? i.mass * j->mass / (i.mass + j->mass) : i.mass;
    Vec3 xi, f_i, t_i, t_j;
    bool touched = false;
    double delta_prev = geometry(i, j, wall).delta;
    const double h = 0.5 * dt_;
    for (int step = 0; step < max_steps; ++step) {
      kick(i, f_i, t_i, h);
      if (j_moves) kick(*j, -f_i, t_j, h);
      i.x += dt_ * i.v;
      if (j_moves) j->x += dt_ * j->v;

      const Geometry g = geometry(i, j, wall);
      f_i = t_i = t_j = Vec3{};
      if (g.delta > 0.0) {
        if (!touched) {  // entry crossing between the two steps
          touched = true;
          rec.t_contact = dt_ * g.delta / (g.delta - delta_prev);
        } else {
          rec.t_contact += dt_;
        }
        const double c_i = contact_radius(i.radius, g.delta);
        const double c_j = j ? contact_radius(j->radius, g.delta) : 0.0;
        const Vec3 v_j = j ? j->v : Vec3{};
        const Vec3 w_j = j ? j->w : Vec3{};
        const Vec3 v_rel = contact_velocity(g.n, i.v, i.w, c_i, v_j, w_j, c_j);
        const ContactForce cf = hertz_mindlin(c_, g.n, g.delta, v_rel, r_star, m_star, dt_, xi);
        f_i = cf.force;
        t_i = contact_torque(c_i, g.n, cf.ft);
        t_j = contact_torque(c_j, g.n, cf.ft);
        rec.fn_max = std::max(rec.fn_max, cf.fn);
        rec.delta_max = std::max(rec.delta_max, g.delta);
        rec.jn += (cf.fn * dt_) * g.n;
        rec.jn_repulsive += std::max(cf.fn, 0.0) * dt_;
        rec.jn_abs += std::abs(cf.fn) * dt_;
        rec.jt += dt_ * cf.ft;
        ++rec.steps;
      } else if (touched) {  // exit crossing: the last step in contact ended part-way
        rec.t_contact += dt_ * delta_prev / (delta_prev - g.delta);
        rec.separated = true;
        kick(i, f_i, t_i, h);
        return rec;
      } else {
        xi = Vec3{};
      }
      delta_prev = g.delta;
      kick(i, f_i, t_i, h);
      if (j_moves) kick(*j, -f_i, t_j, h);
    }
    return rec;
  }

  PairCoefficients c_;
  double dt_;
};

}  // namespace ibdem::dem::test
