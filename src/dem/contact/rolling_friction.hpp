#pragma once
// Rolling resistance (issue 16, switch c): a physical option the paper did not use (its
// LIGGGHTS input has no rolling_friction model), off by default (ContactConfig::
// rolling_friction = 0). Two of LIGGGHTS 3.8's models (Ai, Chen, Rotter & Ooi 2011, Powder
// Technol. 206, 269: models A and C).
//
// `cdt`, the constant directional torque:
//
//   M_r = mu_r |F_n,el| L  w_r / |w_r|,  then its normal (torsion) part removed,
//   i receives -M_r, j receives +M_r,
//
// with w_r = w_i - w_j (a wall: w_i), F_n,el = k_n delta_n the elastic normal force
// (k_n = 4/3 E* sqrt(R* delta_n) of the Hertz law, hertz_mindlin.hpp) and the lever L = R* for a
// grain pair, L = r_i - delta_n/2 (the contact radius) for a wall. [LIGGGHTS-PUBLIC documentation
// doc/gran_rolling_friction_cdt.html: "torque_rf = rmu*k_n*delta_n*w_r_shear/mag(w_r_shear)*(R*)",
// "w_r = w1-w2", torsionTorque off by default; src/rolling_model_cdt.h (read for the wall lever
// sidata.cri and the order "direction of w_r, then the normal part removed"; nothing copied).]
// No torque while w_r = 0 exactly. The torque does not vanish as w_r -> 0: at rest it flips
// sign every step (chatter of amplitude dt M_r / I in omega), the model's known property.
//
// `epsd2`, the elastic-plastic spring torque of Iwashita & Oda (1998), as LIGGGHTS' epsd2: a
// per-contact history M (the torque subtracted from i), each step
//
//   M += k_r dt w_r,t,   k_r = k_t L^2,   then |M| capped at mu_r |F_n| L,
//   i receives -M, j receives +M,
//
// with w_r,t = w_r - (w_r.n) n (the torsion part removed before the increment), k_t = 8 G*
// sqrt(R* delta_n) the Hertz-Mindlin tangential stiffness, F_n the total normal force (contact +
// damping, after limitForce, as the Coulomb cap uses), L = R* for a pair and L = r_i for a wall,
// no rolling dashpot, the history reset when the contact opens and not rotated with the normal.
// [LIGGGHTS-PUBLIC doc/gran_rolling_friction_epsd2.html: "k_r = k_t R*^2" (the image
// pair_gran_hooke_eqEpsd5), "the viscous damping torque M_rd is disabled"; src/
// rolling_model_epsd2.h (read for the order increment-cap-store, the wall lever and the reset;
// nothing copied). LIGGGHTS' epsd, not implemented here, has k_r = 2.25 k_n mu_r^2 R*^2 and a
// dashpot.]
//
// cdt: a sphere at rest on a plane inclined by theta (no slip, mu >= tan theta): the moment of
// gravity about the contact point, m g sin(theta) c (c = r - delta_n/2, the centre's height above
// the contact point along n), against the largest rolling torque mu_r F_n c with F_n = m g
// cos(theta): the sphere rolls iff tan(theta) > mu_r. Rolling without slip above it (contact point
// at rest, v = c w): m a = m g sin(theta) - F_t, I a / c = F_t c - mu_r c m g cos(theta), so
//   a = g (sin(theta) - mu_r cos(theta)) / (1 + I / (m c^2)),   = 5/7 g (...) for c = r;
// on a level plane a sphere rolling at v decelerates at 5/7 mu_r g
// (tests/verification/dem_rolling/). epsd2 has the lever r (not c) in its cap: rest iff
// tan(theta) <= mu_r r / c, a = g (sin(theta) - mu_r (r / c) cos(theta)) / (1 + I / (m c^2)) once
// fully mobilised, and no chatter (the spring holds a resting sphere still).
#include <cmath>

#include "core/vec3.hpp"

namespace ibdem::dem {

/// Rolling-resistance models (ContactConfig::rolling_model).
enum class RollingModel {
  cdt,    // constant directional torque (LIGGGHTS rolling_friction cdt)
  epsd2,  // elastic-plastic spring torque, k_r = k_t R*^2 (LIGGGHTS rolling_friction epsd2)
};

/// CDT rolling torque acting on body i (j receives the opposite), N m.
///  mu_r   coefficient of rolling friction
///  fn_el  elastic normal force k_n delta_n, N
///  lever  R* (pair) or r_i - delta_n/2 (wall), m
///  n      unit normal from j to i
///  w_rel  w_i - w_j, rad/s
inline Vec3 cdt_rolling_torque(double mu_r, double fn_el, double lever, const Vec3& n,
                               const Vec3& w_rel) {
  const double w = norm(w_rel);
  if (!(w > 0.0)) return Vec3{};
  Vec3 m = w_rel * (-mu_r * fn_el * lever / w);
  m -= dot(m, n) * n;
  return m;
}

/// EPSD2 rolling torque acting on body i (j receives the opposite), N m; updates the contact's
/// history m (the torque subtracted from i, N m).
///  kt     tangential stiffness 8 G* sqrt(R* delta_n), N/m
///  fn     total normal force of the step, N
///  lever  R* (pair) or r_i (wall), m
inline Vec3 epsd2_rolling_torque(double mu_r, double kt, double fn, double lever, const Vec3& n,
                                 const Vec3& w_rel, double dt, Vec3& m) {
  const Vec3 wt = w_rel - dot(w_rel, n) * n;
  m += wt * (kt * lever * lever * dt);
  const double cap = std::abs(fn) * lever * mu_r;
  const double m2 = norm2(m);
  if (m2 > cap * cap) m *= cap / std::sqrt(m2);
  return -m;
}

/// Tangential stiffness of the Hertz-Mindlin law, k_t = 8 G* sqrt(R* delta_n), N/m.
inline double hertz_tangential_stiffness(double g_star, double r_star, double delta_n) {
  return 8.0 * g_star * std::sqrt(r_star * delta_n);
}

/// Elastic normal force of the Hertz law, k_n delta_n = 4/3 E* sqrt(R* delta_n) delta_n, N.
inline double hertz_elastic_force(double e_star, double r_star, double delta_n) {
  return (4.0 / 3.0) * e_star * std::sqrt(r_star * delta_n) * delta_n;
}

}  // namespace ibdem::dem
