#pragma once
// HertzMindlin: the LIGGGHTS 3.8 `model hertz tangential history` contact law (DESIGN §1),
// grain-grain and grain-wall, as a pure kernel; docs/theory/contact.md has the derivation.
//
//   1/E* = (1-nu1^2)/E1 + (1-nu2^2)/E2,  1/G* = 2(2-nu1)(1+nu1)/E1 + 2(2-nu2)(1+nu2)/E2
//   beta = ln e / sqrt(ln^2 e + pi^2)  (negative)
//   Sn = 2 E* sqrt(R* dn),  St = 8 G* sqrt(R* dn)
//   kn = 4/3 E* sqrt(R* dn),  gn = -2 sqrt(5/6) beta sqrt(Sn m*)
//   kt = St,                  gt = -2 sqrt(5/6) beta sqrt(St m*)
//   Fn = kn dn - gn vn                       (vn < 0 while approaching)
//   xi += vt dt, then xi projected onto the tangent plane;  Ft = -kt xi - gt vt
// [LIGGGHTS-PUBLIC src/normal_model_hertz.h, src/tangential_model_history.h,
//  src/surface_model_default.h, src/global_properties.cpp; facts checked against that source,
//  nothing copied]. The choices, each as LIGGGHTS makes them:
//  - Signs: n points from j to i; v_rel = (velocity of i's contact point) - (j's), so vn < 0
//    while approaching and Fn's damping part -gn vn > 0 then. Forces returned act on i; j gets
//    the opposite force (surface_model_default.h: vr = v_i - v_j, en = (x_i - x_j)/r).
//  - Contact point: at the contact radius r - dn/2 from each centre, for the rotational part of
//    v_rel and for the torque lever (surface_model_default.h: cri = radi - 0.5 deltan, also
//    for walls). contact_radius(), contact_velocity() and contact_torque() below do this.
//  - Order per step: xi += vt dt (vt includes the rotation), then xi -= (xi.n) n: the history is
//    projected onto the current tangent plane WITHOUT restoring its magnitude; then the cap.
//  - kt multiplies the total xi with the current overlap (not an incremental Mindlin law).
//  - Fn used by the cap is the total normal force, contact + damping, after the optional
//    `limitForce` clip (LIGGGHTS sets sidata.Fn = Fn_contact + Fn_damping, clipped if asked).
//  - Coulomb (TangentialCap::liggghts): the spring force alone, kt|xi|, is tested against
//    mu|Fn| (|Fn| even while Fn < 0 in the attractive tail); if it exceeds, Ft = mu|Fn| along
//    -xi and xi = -Ft/kt, with no damping term; otherwise Ft = -kt xi - gt vt (the damping is
//    added after the test, so |Ft| may exceed mu|Fn| while sticking).
//  - TangentialCap::strict (ours): the total Ft = -kt xi - gt vt is tested against
//    mu max(Fn, 0) and scaled back onto that circle, xi = -Ft/kt; so |Ft| <= mu max(Fn, 0) always.
// The kernel is a pure function of its arguments plus the pair's history xi (in/out), so it is
// testable alone and runs unchanged inside any neighbour loop. xi must be reset to zero when the
// pair separates (LIGGGHTS surfacesClose).
#include <algorithm>
#include <cmath>

#include "core/constants.hpp"
#include "core/vec3.hpp"

namespace ibdem::dem {

/// How the Coulomb limit is applied to the tangential force (DESIGN §1).
enum class TangentialCap {
  liggghts,  // spring force alone against mu|Fn|, damping added after (LIGGGHTS 3.8)
  strict,    // total tangential force (spring + damping) against mu max(Fn, 0)
};

/// Bulk properties of one material.
struct Material {
  double youngs_modulus = 33e6;  // Pa
  double poisson_ratio = 0.41;   // -
  double restitution = 0.5;      // -, in (0, 1]
  double friction = 0.25;        // Coulomb coefficient, -
};

/// Pair constants, combined once per pair of materials (LIGGGHTS global_properties.cpp).
struct PairCoefficients {
  double e_star = 0.0;  // effective Young's modulus E*, Pa
  double g_star = 0.0;  // effective shear modulus G*, Pa
  double beta = 0.0;    // damping ratio from restitution, negative (0 for e = 1)
  double mu = 0.0;      // friction coefficient of the pair
  TangentialCap cap = TangentialCap::liggghts;
  bool limit_force = false;  // clip Fn at zero (LIGGGHTS `limitForce on`)
  // Derived by combine() so the kernel takes no square root of constants per contact:
  // gn = damp_n sqrt(m* sqrt(R* dn)), gt = damp_t sqrt(m* sqrt(R* dn)).
  double damp_n = 0.0;  // -2 sqrt(5/6) beta sqrt(2 E*)
  double damp_t = 0.0;  // -2 sqrt(5/6) beta sqrt(8 G*)
};

/// Combine two materials. A rigid wall is a Material with youngs_modulus = +infinity.
/// Restitution and friction of the pair: LIGGGHTS takes them per type pair; here the pair value
/// is the first material's when both agree, and the smaller one otherwise (documented choice).
inline PairCoefficients combine(const Material& a, const Material& b,
                                TangentialCap cap = TangentialCap::liggghts,
                                bool limit_force = false) {
  auto inv_e = [](const Material& m) {
    return std::isinf(m.youngs_modulus)
               ? 0.0
               : (1.0 - m.poisson_ratio * m.poisson_ratio) / m.youngs_modulus;
  };
  auto inv_g = [](const Material& m) {
    return std::isinf(m.youngs_modulus)
               ? 0.0
               : 2.0 * (2.0 - m.poisson_ratio) * (1.0 + m.poisson_ratio) / m.youngs_modulus;
  };
  PairCoefficients c;
  c.e_star = 1.0 / (inv_e(a) + inv_e(b));
  c.g_star = 1.0 / (inv_g(a) + inv_g(b));
  const double e = std::min(a.restitution, b.restitution);
  const double ln_e = std::log(e);
  c.beta = ln_e / std::sqrt(ln_e * ln_e + kPi * kPi);
  c.mu = std::min(a.friction, b.friction);
  c.cap = cap;
  c.limit_force = limit_force;
  constexpr double k56 = 1.8257418583505538;  // 2 sqrt(5/6)
  c.damp_n = -k56 * c.beta * std::sqrt(2.0 * c.e_star);
  c.damp_t = -k56 * c.beta * std::sqrt(8.0 * c.g_star);
  return c;
}

/// Forces of one contact on body i (the body the normal points to).
struct ContactForce {
  Vec3 force;       // total force on i: fn * n + ft, N
  Vec3 ft;          // tangential part on i, N (torque: contact_torque(contact_radius, n, ft))
  double fn = 0.0;  // signed normal force, N (> 0 repulsive)
  bool sliding = false;
};

/// Distance from a sphere's centre to the contact point, m: radius - delta_n / 2, the lever
/// LIGGGHTS uses both in the rotational relative velocity and in the torque (walls included).
constexpr double contact_radius(double radius, double delta_n) { return radius - 0.5 * delta_n; }

/// Velocity of i's contact point minus j's, m/s: v_i - v_j - (c_i w_i + c_j w_j) x n, with
/// c = contact_radius(r, delta_n). A wall: v_j its velocity at the contact, w_j = 0.
constexpr Vec3 contact_velocity(const Vec3& n, const Vec3& v_i, const Vec3& w_i, double c_i,
                                const Vec3& v_j, const Vec3& w_j, double c_j) {
  return v_i - v_j - cross(c_i * w_i + c_j * w_j, n);
}

/// Torque of the tangential force ft (acting on i) about a centre at lever c from the contact
/// point: (-c n) x ft, N m. The same formula with c_j gives j's torque (j receives -ft at +c_j n).
constexpr Vec3 contact_torque(double c, const Vec3& n, const Vec3& ft) { return cross(-c * n, ft); }

/// Evaluate one contact.
///  n       unit normal pointing from body j to body i
///  delta_n overlap (> 0), m
///  v_rel   velocity of i's contact point minus j's (contact_velocity()), m/s
///  r_star, m_star  effective radius and mass (wall: r_i, m_i)
///  dt      time step, s (integrates the tangential spring)
///  xi      tangential spring of this pair (history), m; updated in place
inline ContactForce hertz_mindlin(const PairCoefficients& c, const Vec3& n, double delta_n,
                                  const Vec3& v_rel, double r_star, double m_star, double dt,
                                  Vec3& xi) {
  const double vn = dot(v_rel, n);
  const Vec3 vt = v_rel - vn * n;

  const double q = std::sqrt(r_star * delta_n);  // sqrt(R* dn)
  const double sqrt_mq = std::sqrt(m_star * q);  // sqrt(m* sqrt(R* dn))
  const double kn = (4.0 / 3.0) * c.e_star * q;
  const double kt = 8.0 * c.g_star * q;
  const double gn = c.damp_n * sqrt_mq;
  const double gt = c.damp_t * sqrt_mq;

  ContactForce out;
  double fn = kn * delta_n - gn * vn;
  if (c.limit_force && fn < 0.0) fn = 0.0;
  out.fn = fn;

  // Tangential spring: integrate the slip, keep it in the tangent plane.
  xi += vt * dt;
  xi -= dot(xi, n) * n;

  const Vec3 f_spring = -kt * xi;
  const Vec3 f_damp = -gt * vt;
  Vec3 ft;
  if (c.cap == TangentialCap::liggghts) {
    const double f_max = c.mu * std::abs(fn);
    const double s2 = norm2(f_spring);
    if (s2 > f_max * f_max) {
      ft = f_spring * (f_max / std::sqrt(s2));
      xi = ft * (-1.0 / kt);
      out.sliding = true;
    } else {
      ft = f_spring + f_damp;
    }
  } else {
    const double f_max = c.mu * std::max(fn, 0.0);
    const Vec3 total = f_spring + f_damp;
    const double t2 = norm2(total);
    if (t2 > f_max * f_max) {
      ft = t2 > 0.0 ? total * (f_max / std::sqrt(t2)) : Vec3{};
      xi = ft * (-1.0 / kt);
      out.sliding = true;
    } else {
      ft = total;
    }
  }
  out.ft = ft;
  out.force = fn * n + ft;
  return out;
}

}  // namespace ibdem::dem
