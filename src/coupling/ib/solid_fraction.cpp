// Solid fraction lists and their normalisation (solid_fraction.hpp; docs/theory/ib.md).
#include "coupling/ib/solid_fraction.hpp"

#include <cmath>
#include <string>

#include "core/error.hpp"

namespace ibdem::coupling {

double normalisation_lambda(double target, double sum_alpha, double sum_alpha_1m_alpha) {
  const double lambda = sum_alpha_1m_alpha > 0.0 ? (target - sum_alpha) / sum_alpha_1m_alpha : 0.0;
  if (!(std::abs(lambda) <= 1.0)) {
    throw Error("solid fraction: the raw fractions miss the sphere volume by " +
                std::to_string(target - sum_alpha) +
                " cells, more than the partial cells can absorb (lambda = " +
                std::to_string(lambda) + "); is r >= h?");
  }
  return lambda;
}

void check_sphere(const Sphere& s, const UniformGrid& g) {
  if (!(s.r >= g.h)) {
    throw Error("solid fraction: sphere radius " + std::to_string(s.r) +
                " m is below the cell size " + std::to_string(g.h) + " m");
  }
}

void solid_fraction(const Sphere& s, const UniformGrid& g, SolidFractionList& out,
                    const SolidFractionOptions& options) {
  solid_fraction(s, g, out, options, [](int, int, int) { return true; });
}

}  // namespace ibdem::coupling
