#pragma once
// Time scales of a Hertz contact: the elastic contact duration and the Rayleigh time, used to
// check a DEM step (the case-file checker rejects dt above a fifth of hertz_contact_time).
//
//   delta_max = (15 m* v^2 / (16 E* sqrt(R*)))^(2/5)              [Johnson 1985, §11.4]
//   t_c       = 2 (delta_max / v) * int_0^1 dx / sqrt(1 - x^(5/2)) = 2.94328 delta_max / v
//             ( = 2.868 (m*^2 / (R* E*^2 v))^(1/5) )
//   T_R       = pi R sqrt(rho / G) / (0.1631 nu + 0.8766)            [Li, Xu & Thornton 2005]
// v is the normal approach speed; E*, R*, m* as in hertz_mindlin.hpp (wall: R* = R, m* = m).
#include <cmath>

#include "core/constants.hpp"

namespace ibdem::dem {

/// t_c v / delta_max = 2 int_0^1 dx / sqrt(1 - x^(5/2)) = 2 sqrt(pi) Gamma(7/5) / Gamma(9/10).
inline constexpr double kHertzTimeFactor = 2.9432752;

/// Largest overlap of an elastic Hertz impact at approach speed v (m/s), m.
inline double hertz_max_overlap(double e_star, double r_star, double m_star, double v) {
  return std::pow(15.0 * m_star * v * v / (16.0 * e_star * std::sqrt(r_star)), 0.4);
}

/// Largest force of an elastic Hertz impact at approach speed v (m/s), N.
inline double hertz_max_force(double e_star, double r_star, double m_star, double v) {
  const double d = hertz_max_overlap(e_star, r_star, m_star, v);
  return (4.0 / 3.0) * e_star * std::sqrt(r_star) * d * std::sqrt(d);
}

/// Duration of an elastic Hertz impact at approach speed v (m/s), s.
inline double hertz_contact_time(double e_star, double r_star, double m_star, double v) {
  return kHertzTimeFactor * hertz_max_overlap(e_star, r_star, m_star, v) / v;
}

/// Rayleigh time of a sphere of the given radius (m), density (kg/m3), shear modulus G (Pa)
/// and Poisson ratio, s.
inline double rayleigh_time(double radius, double density, double shear_modulus,
                            double poisson_ratio) {
  return kPi * radius * std::sqrt(density / shear_modulus) / (0.1631 * poisson_ratio + 0.8766);
}

}  // namespace ibdem::dem
