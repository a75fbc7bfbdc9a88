#pragma once
// Resampling a MAC velocity field from one grid onto another (e.g. to continue a run on a finer
// grid, app/simulation.hpp start_from). Trilinear interpolation of each component between the
// faces where it is stored: exact for a field linear in space, and on the same grid an exact copy
// (the sample points are the stored faces). It does not keep the field divergence-free on the new
// grid; the first projection of the new run does that.
#include <span>

#include "core/vec3.hpp"
#include "grid/grid.hpp"

namespace ibdem::fluid {

/// Velocity component c (m/s) at point x of the field `u` stored on `g`'s MAC faces
/// (g.layout(), ghosts included; faces outside the fluid hold 0, the no-slip value). Points
/// outside the stored box take the nearest stored faces' values (constant extrapolation).
double sample_face_component(const grid::Grid& g, int c, std::span<const double> u, const Vec3& x);

}  // namespace ibdem::fluid
