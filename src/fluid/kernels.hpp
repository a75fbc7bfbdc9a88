#pragma once
// Pure per-face and per-cell kernels of the MAC discretisation (no state, no allocation): each
// takes raw field pointers, a linear index and the strides. The classes that own the fields
// (FluidSolver) loop over the run lists and call these.
#include <array>
#include <cstddef>

namespace ibdem::fluid::kernels {

using Strides = std::array<std::ptrdiff_t, 3>;

/// Skew-symmetric advection (u . grad) u_c at the c-face `f`, second order:
///   A_c(f) = sum_d [ V_d(f+1/2 e_d) u_c(f+e_d) - V_d(f-1/2 e_d) u_c(f-e_d) ] / (2h),
/// V_d the mean of the two d-velocities on the edge (d != c) or of the two c-velocities at the
/// cell centre (d = c) between f and its neighbour. This is (div(u u_c) + u.grad u_c)/2 of
/// Morinishi et al. (1998, J. Comput. Phys. 143, 90), eq. for "Skew.": the operator is
/// skew-symmetric whatever the divergence, so it conserves kinetic energy exactly in space.
inline double skew_advection(int c, const double* const u[3], std::ptrdiff_t f, const Strides& s,
                             double inv_2h) {
  const double* uc = u[c];
  double a = 0.0;
  for (int d = 0; d < 3; ++d) {
    const std::ptrdiff_t sd = s[d];
    double vp, vm;
    if (d == c) {
      vp = 0.5 * (uc[f] + uc[f + sd]);
      vm = 0.5 * (uc[f - sd] + uc[f]);
    } else {
      const double* ud = u[d];
      const std::ptrdiff_t sc = s[c];
      vp = 0.5 * (ud[f + sd] + ud[f + sd - sc]);
      vm = 0.5 * (ud[f] + ud[f - sc]);
    }
    a += vp * uc[f + sd] - vm * uc[f - sd];
  }
  return a * inv_2h;
}

/// Cut-cell form of skew_advection: the transport velocities V_d are the mean volume fluxes per
/// unit face area, V_d = the mean of alpha_d u_d over the two d-faces (d != c) or of alpha_c u_c
/// over the two c-faces (d = c), alpha the apertures (ap[d]); u holds each face's mean velocity
/// over its open part. The result is the sum of the fluxes over the face's control volume (two
/// half cells) divided by h^3; the caller divides by the control volume's fluid fraction. With
/// alpha = 1 it is skew_advection. The transport field is discretely divergence-free wherever the
/// cells are (sum over a control volume of its fluxes = the mean of its two cells' divergences),
/// and the operator stays skew-symmetric: kinetic energy weighted by the control volumes is
/// conserved (Droege & Verstappen, J. Comput. Phys. 207 (2005) 168, for the staggered cut cell).
inline double skew_advection_cut(int c, const double* const u[3], const double* const ap[3],
                                 std::ptrdiff_t f, const Strides& s, double inv_2h) {
  const double* uc = u[c];
  const double* ac = ap[c];
  double a = 0.0;
  for (int d = 0; d < 3; ++d) {
    const std::ptrdiff_t sd = s[d];
    double vp, vm;
    if (d == c) {
      vp = 0.5 * (ac[f] * uc[f] + ac[f + sd] * uc[f + sd]);
      vm = 0.5 * (ac[f - sd] * uc[f - sd] + ac[f] * uc[f]);
    } else {
      const double* ud = u[d];
      const double* ad = ap[d];
      const std::ptrdiff_t sc = s[c];
      vp = 0.5 * (ad[f + sd] * ud[f + sd] + ad[f + sd - sc] * ud[f + sd - sc]);
      vm = 0.5 * (ad[f] * ud[f] + ad[f - sc] * ud[f - sc]);
    }
    a += vp * uc[f + sd] - vm * uc[f - sd];
  }
  return a * inv_2h;
}

/// Seven-point Laplacian of a face (or cell) field: sum_d (q(f+e_d) - 2 q(f) + q(f-e_d)) / h^2.
inline double laplacian(const double* q, std::ptrdiff_t f, const Strides& s, double inv_h2) {
  return (q[f + s[0]] + q[f - s[0]] + q[f + s[1]] + q[f - s[1]] + q[f + s[2]] + q[f - s[2]] -
          6.0 * q[f]) *
         inv_h2;
}

/// MAC divergence of cell `c`: sum_d (u_d(c + e_d) - u_d(c)) / h.
inline double divergence(const double* const u[3], std::ptrdiff_t c, const Strides& s,
                         double inv_h) {
  return (u[0][c + s[0]] - u[0][c] + u[1][c + s[1]] - u[1][c] + u[2][c + s[2]] - u[2][c]) * inv_h;
}

/// Cut-cell divergence of cell `c`: the net volume flux out of it over h^3,
/// sum_d (alpha_d u_d(c + e_d) - alpha_d u_d(c)) / h (alpha the apertures; the wall carries no
/// flux). It is kappa times the mean divergence over the cell's fluid part (kappa its volume
/// fraction); the projection sets it to 0, i.e. the discrete continuity of the cut cell.
inline double divergence_cut(const double* const u[3], const double* const ap[3], std::ptrdiff_t c,
                             const Strides& s, double inv_h) {
  return (ap[0][c + s[0]] * u[0][c + s[0]] - ap[0][c] * u[0][c] + ap[1][c + s[1]] * u[1][c + s[1]] -
          ap[1][c] * u[1][c] + ap[2][c + s[2]] * u[2][c + s[2]] - ap[2][c] * u[2][c]) *
         inv_h;
}

/// Gradient of a cell field on the c-face `f` (between cells f - e_c and f).
inline double face_gradient(int c, const double* q, std::ptrdiff_t f, const Strides& s,
                            double inv_h) {
  return (q[f] - q[f - s[c]]) * inv_h;
}

/// Shortley-Weller weights for the no-slip wall on one axis (Shortley & Weller 1938; Gibou et al.
/// 2002, J. Comput. Phys. 176, 205): with the neighbours (or the wall, value 0) at theta_m h and
/// theta_p h, d2q/dx2 ~ w_m q_m + w_p q_p - (w_m + w_p) q, w_side = 2 / (theta_side (theta_m +
/// theta_p) h^2). Returns w_m and w_p; the diagonal is 2 / (theta_m theta_p h^2).
inline void shortley_weller(double theta_m, double theta_p, double inv_h2, double& w_m,
                            double& w_p) {
  const double s = 2.0 * inv_h2 / (theta_m + theta_p);
  w_m = s / theta_m;
  w_p = s / theta_p;
}

}  // namespace ibdem::fluid::kernels
