#pragma once
// Solid volume fraction of the control volumes of a uniform lattice covered by a sphere, as pure
// kernels (DESIGN §3 "Resolved coupling", §6 "Net weight is fragile"; docs/theory/ib.md).
//
// Raw fraction of the cube of edge h centred at c, for a sphere (x_p, r): the sphere's surface is
// replaced by its tangent plane at the point nearest to c (normal n = (c - x_p)/|c - x_p|) moved
// inwards by the mean gap between sphere and plane over the cube, h^2/(12 r), and the cube volume
// below that plane is taken exactly:
//   s     = (r - |c - x_p| - h^2/(12 r)) / h          signed distance, inside > 0, units of h
//   alpha = P(n0 U0 + n1 U1 + n2 U2 <= s),   U_i uniform on [-1/2, 1/2]
//         = sum_{e in {0,1}^3} (-1)^|e| (t - e.w)_+^3 / (6 w0 w1 w2),   t = s + (w0+w1+w2)/2,
// the exact plane-cube volume (the CDF of a sum of three uniform variables; inclusion-exclusion
// over the corners of the box [0,w0]x[0,w1]x[0,w2]), with w_i = sqrt(n_i^2 + eps^2), eps = 0.01,
// so that no width vanishes: alpha is then a C^1 function of the sphere's centre and radius.
// Normalised fraction: alpha' = alpha + lambda alpha (1 - alpha), one lambda per sphere and
// lattice chosen so that sum alpha' h^3 = (4/3) pi r^3 exactly. The map is monotone and fixes 0
// and 1 for |lambda| <= 1, so alpha' stays in [0, 1], full cells stay full, empty cells empty,
// and alpha' is as smooth in the sphere's position as alpha (lambda is a ratio of two smooth
// sums whose denominator never vanishes).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "core/constants.hpp"
#include "core/vec3.hpp"
#include "coupling/ib/uniform_grid.hpp"

namespace ibdem::coupling {

struct Sphere {
  Vec3 x;          // centre, m
  double r = 0.0;  // radius, m
};

/// The one volume of a sphere that enters its mass, its buoyancy and its forcing (DESIGN §6).
constexpr double sphere_volume(double r) { return 4.0 / 3.0 * kPi * r * r * r; }

/// One control volume covered by a sphere: its lattice index and solid fraction in (0, 1].
struct CellWeight {
  int i = 0, j = 0, k = 0;
  double alpha = 0.0;
};

/// The control volumes one sphere covers on one lattice; reused from step to step (the first
/// call reserves max_covered_cells, so no later call allocates).
struct SolidFractionList {
  std::vector<CellWeight> cells;  // every cell with alpha > 0, k slowest, i fastest
  double raw_volume = 0.0;        // sum of the raw alpha h^3 (kept cells) before normalisation, m^3
  double lambda = 0.0;            // normalisation parameter (0 when not normalised)
};

struct SolidFractionOptions {
  bool curvature_correction = true;  // shift the tangent plane inwards by h^2/(12 r)
  bool normalise = true;             // make sum alpha h^3 equal the sphere's exact volume
};

/// Volume fraction, in [0, 1], of the unit cube centred at the origin on the side n.u <= s of a
/// plane with unit normal n at signed distance s (units of the cube edge); the normal's
/// components enter as sqrt(n_i^2 + eps^2) (see above). Exact for a plane where the cut stays eps
/// away from the cube's edges, within O(eps) elsewhere.
inline double plane_cube_fraction(double s, double n0, double n1, double n2) {
  constexpr double kEps2 = 1e-4;
  const double w0 = std::sqrt(n0 * n0 + kEps2), w1 = std::sqrt(n1 * n1 + kEps2),
               w2 = std::sqrt(n2 * n2 + kEps2);
  const double wsum = w0 + w1 + w2;
  double t = s + 0.5 * wsum;
  if (t <= 0.0) return 0.0;
  if (t >= wsum) return 1.0;
  // The distribution is symmetric: evaluate the lower half only (smaller terms, less
  // cancellation); t - wsum < 0 there, so the corner e = (1,1,1) never contributes.
  const bool upper = t > 0.5 * wsum;
  if (upper) t = wsum - t;
  auto cube = [](double x) {  // (x)_+^3 without a branch (the signs are unpredictable)
    x = std::max(x, 0.0);
    return x * x * x;
  };
  const double acc = cube(t) - cube(t - w0) - cube(t - w1) - cube(t - w2) + cube(t - w0 - w1) +
                     cube(t - w0 - w2) + cube(t - w1 - w2);
  const double v = acc / (6.0 * w0 * w1 * w2);
  return upper ? 1.0 - v : v;
}

/// Largest half-width of the plane-cube ramp, units of h: 0.5 sum_i sqrt(n_i^2 + eps^2).
inline constexpr double kRampHalfWidth = 0.5 * (1.7320508075688772 + 3.0 * 0.01);

/// Calls f(i, j, k, alpha) for every cell of the unbounded lattice with raw fraction alpha > 0
/// (indices may fall outside [0, n)); k slowest, i fastest. Requires r >= h.
template <class F>
void for_each_raw_fraction(const Sphere& s, const UniformGrid& g, bool curvature_correction,
                           F&& f) {
  const double inv_h = 1.0 / g.h;
  const double rr = s.r * inv_h;                                        // radius, units of h
  const double shift = curvature_correction ? 1.0 / (12.0 * rr) : 0.0;  // h^2/(12 r), units of h
  const double r_eff = rr - shift;
  const double rho_out = r_eff + kRampHalfWidth;  // beyond: alpha = 0
  const double rho_in = r_eff - kRampHalfWidth;   // within: alpha = 1
  const double rho_out2 = rho_out * rho_out, rho_in2 = rho_in > 0.0 ? rho_in * rho_in : -1.0;
  // Centre in lattice units, so that cell (i,j,k) has its centre at (i, j, k).
  const double qx = (s.x.x - g.origin.x) * inv_h - 0.5, qy = (s.x.y - g.origin.y) * inv_h - 0.5,
               qz = (s.x.z - g.origin.z) * inv_h - 0.5;
  const int k0 = static_cast<int>(std::ceil(qz - rho_out)),
            k1 = static_cast<int>(std::floor(qz + rho_out));
  for (int k = k0; k <= k1; ++k) {
    const double dz = k - qz;
    const double rem_k = rho_out2 - dz * dz;
    if (rem_k <= 0.0) continue;
    const double half_k = std::sqrt(rem_k);
    const int j0 = static_cast<int>(std::ceil(qy - half_k)),
              j1 = static_cast<int>(std::floor(qy + half_k));
    for (int j = j0; j <= j1; ++j) {
      const double dy = j - qy;
      const double rem = rem_k - dy * dy;
      if (rem <= 0.0) continue;
      const double half = std::sqrt(rem);
      const double d2_yz = dy * dy + dz * dz;
      const int i0 = static_cast<int>(std::ceil(qx - half)),
                i1 = static_cast<int>(std::floor(qx + half));
      for (int i = i0; i <= i1; ++i) {
        const double dx = i - qx;
        const double d2 = dx * dx + d2_yz;
        if (d2 <= rho_in2) {
          f(i, j, k, 1.0);
          continue;
        }
        if (d2 >= rho_out2) continue;
        const double dist = std::sqrt(d2);  // > rho_in >= 0.something for r >= h
        const double inv_d = 1.0 / dist;
        const double alpha = plane_cube_fraction(r_eff - dist, dx * inv_d, dy * inv_d, dz * inv_d);
        if (alpha > 0.0) f(i, j, k, alpha);
      }
    }
  }
}

/// Raw fraction of the cube of edge h centred at c covered by the sphere (no normalisation).
inline double raw_cell_fraction(const Vec3& c, double h, const Sphere& s,
                                bool curvature_correction = true) {
  const Vec3 d = (c - s.x) / h;
  const double rr = s.r / h;
  const double r_eff = rr - (curvature_correction ? 1.0 / (12.0 * rr) : 0.0);
  const double dist = norm(d);
  if (dist <= r_eff - kRampHalfWidth) return 1.0;
  if (dist >= r_eff + kRampHalfWidth) return 0.0;
  return plane_cube_fraction(r_eff - dist, d.x / dist, d.y / dist, d.z / dist);
}

/// An upper bound on the cells a sphere of radius r covers on a lattice of edge h: the lattice
/// points within r_eff + kRampHalfWidth of a point lie in a ball of radius larger by sqrt(3)/2.
inline std::size_t max_covered_cells(double r, double h) {
  const double rho = r / h + kRampHalfWidth + 0.8660254037844386 + 1e-9;
  return static_cast<std::size_t>(std::ceil(4.0 / 3.0 * kPi * rho * rho * rho));
}

/// Throws ibdem::Error unless r >= h (the tangent-plane model needs the cell centres of the
/// partial cells away from the sphere's centre).
void check_sphere(const Sphere& s, const UniformGrid& g);

/// Normalisation parameter lambda from the sums S1 = sum alpha and S2 = sum alpha (1 - alpha)
/// and the target sum V/h^3; throws ibdem::Error if |lambda| > 1 (fractions would leave [0,1]).
double normalisation_lambda(double target, double sum_alpha, double sum_alpha_1m_alpha);

/// The normalised (or, with options, raw) fractions of the cells the sphere covers, written
/// into out (cleared first; no allocation once out.cells has the capacity). Requires r >= h.
void solid_fraction(const Sphere& s, const UniformGrid& g, SolidFractionList& out,
                    const SolidFractionOptions& options = {});

/// As above, over the cells for which keep(i, j, k) is true only: the normalisation then makes
/// the volume of the kept cells exact (cells in a wall, or out of the domain, get none of the
/// sphere's volume). keep must not depend on the sphere's position (a fixed mask), so that the
/// fractions stay continuous in it.
template <class Keep>
void solid_fraction(const Sphere& s, const UniformGrid& g, SolidFractionList& out,
                    const SolidFractionOptions& options, Keep&& keep) {
  check_sphere(s, g);
  out.cells.reserve(max_covered_cells(s.r, g.h));
  out.cells.clear();
  double s1 = 0.0, s2 = 0.0;
  for_each_raw_fraction(s, g, options.curvature_correction, [&](int i, int j, int k, double a) {
    if (!keep(i, j, k)) return;
    out.cells.push_back({i, j, k, a});
    s1 += a;
    s2 += a * (1.0 - a);
  });
  const double h3 = g.h * g.h * g.h;
  out.raw_volume = s1 * h3;
  out.lambda = options.normalise ? normalisation_lambda(sphere_volume(s.r) / h3, s1, s2) : 0.0;
  if (out.lambda != 0.0) {
    for (CellWeight& c : out.cells) c.alpha += out.lambda * c.alpha * (1.0 - c.alpha);
  }
}

/// Calls f(i, j, k, alpha) with the normalised fraction of every cell the sphere covers, without
/// storage (two walks over the cells: one for the sums, one for the calls). Indices may fall
/// outside [0, n): periodic wrapping or skipping is the caller's (g.contains tells).
template <class F>
void for_each_covered_cell(const Sphere& s, const UniformGrid& g, F&& f,
                           const SolidFractionOptions& options = {}) {
  check_sphere(s, g);
  double s1 = 0.0, s2 = 0.0;
  for_each_raw_fraction(s, g, options.curvature_correction, [&](int, int, int, double a) {
    s1 += a;
    s2 += a * (1.0 - a);
  });
  const double lambda = options.normalise
                            ? normalisation_lambda(sphere_volume(s.r) / (g.h * g.h * g.h), s1, s2)
                            : 0.0;
  for_each_raw_fraction(s, g, options.curvature_correction, [&](int i, int j, int k, double a) {
    f(i, j, k, a + lambda * a * (1.0 - a));
  });
}

}  // namespace ibdem::coupling
