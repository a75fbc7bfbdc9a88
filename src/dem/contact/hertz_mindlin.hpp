#pragma once
// HertzMindlin: the LIGGGHTS `model hertz tangential history` contact law (DESIGN §1; LIGGGHTS
// src/normal_model_hertz.h and src/tangential_model_history.h), grain-grain and grain-wall.
//
//   1/E* = (1-nu1^2)/E1 + (1-nu2^2)/E2,  1/G* = 2(2-nu1)(1+nu1)/E1 + 2(2-nu2)(1+nu2)/E2
//   beta = ln e / sqrt(ln^2 e + pi^2)  (negative)
//   Sn = 2 E* sqrt(R* dn),  St = 8 G* sqrt(R* dn)
//   kn = 4/3 E* sqrt(R* dn),  gn = -2 sqrt(5/6) beta sqrt(Sn m*)
//   kt = St,                  gt = -2 sqrt(5/6) beta sqrt(St m*)
//   Fn = kn dn - gn vn                       (vn < 0 while approaching)
//   xi += vt dt, then xi projected onto the tangent plane;  Ft = -kt xi - gt vt
//   Coulomb: LIGGGHTS tests the spring force |kt xi| against mu|Fn| (|Fn| even when Fn < 0),
//   and when sliding sets Ft = mu|Fn| along -xi, xi = -Ft/kt, without damping. The strict
//   variant tests the total |Ft| against mu max(Fn, 0) instead.
// The kernel is a pure function of its arguments plus the pair's history xi (in/out), so it is
// testable alone and runs unchanged inside any neighbour loop.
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
};

/// Combine two materials. A rigid wall is a Material with youngs_modulus = +infinity.
/// Restitution and friction of the pair: LIGGGHTS takes them per type pair; here the pair value
/// is the first material's when both agree, and the smaller one otherwise (documented choice).
inline PairCoefficients combine(const Material& a, const Material& b,
                                TangentialCap cap = TangentialCap::liggghts,
                                bool limit_force = false) {
  auto inv_e = [](const Material& m) {
    return std::isinf(m.youngs_modulus) ? 0.0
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
  return c;
}

/// Forces of one contact on body i (the body the normal points to).
struct ContactForce {
  Vec3 force;         // total force on i: fn * n + ft, N
  Vec3 ft;            // tangential part on i, N (torque on i: (-r_i n) x ft)
  double fn = 0.0;    // signed normal force, N (> 0 repulsive)
  bool sliding = false;
};

/// Evaluate one contact.
///  n       unit normal pointing from body j to body i
///  delta_n overlap (> 0), m
///  v_rel   velocity of i's contact point minus j's: v_i - v_j - (r_i w_i + r_j w_j) x n, m/s
///  r_star, m_star  effective radius and mass (wall: r_i, m_i)
///  dt      time step, s (integrates the tangential spring)
///  xi      tangential spring of this pair (history), m; updated in place
inline ContactForce hertz_mindlin(const PairCoefficients& c, const Vec3& n, double delta_n,
                                  const Vec3& v_rel, double r_star, double m_star, double dt,
                                  Vec3& xi) {
  constexpr double k56 = 1.8257418583505538;  // 2 sqrt(5/6)
  const double vn = dot(v_rel, n);
  const Vec3 vt = v_rel - vn * n;

  const double q = std::sqrt(r_star * delta_n);  // sqrt(R* dn)
  const double sqrt_mq = std::sqrt(m_star * q);   // sqrt(m* sqrt(R* dn))
  const double kn = (4.0 / 3.0) * c.e_star * q;
  const double kt = 8.0 * c.g_star * q;
  const double gn = -k56 * c.beta * std::sqrt(2.0 * c.e_star) * sqrt_mq;
  const double gt = -k56 * c.beta * std::sqrt(8.0 * c.g_star) * sqrt_mq;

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
