#pragma once
// Cut cells: the fluid part of each cell and of each MAC face, from a level set (negative in the
// fluid), for the embedded-boundary (cut-cell) form of the fluid solver (docs/theory/fluid.md,
// "The cut-cell wall").
//
// Per cell a volume fraction kappa in [0, 1] (fluid volume / h^3) and per MAC face an aperture
// alpha in [0, 1] (open area / h^2). Both come from the level set at the cell corners (the grid
// nodes): on each cell (face) the level set is replaced by its least-squares linear fit to the
// eight (four) corner values, and the fraction of the cube (square) where that linear function
// is negative is taken exactly (linear_fraction). For a planar wall the corner values are exactly
// linear: kappa and alpha are exact to round-off. For a curved wall the fit is second order, so the
// interface inside a cell is displaced by O(h^2): the total fluid volume and the total open face
// area converge at order 2 (tests/unit/grid/cut_cell_test.cpp). A cell (face) whose corners are
// all fluid (all solid) is exactly 1 (0).
#include <array>
#include <functional>
#include <vector>

#include "grid/grid.hpp"

namespace ibdem::grid {

/// Fraction of the unit cube [0,1]^dims where a + g . x < 0 (dims = 1, 2 or 3; g[d] for d >=
/// dims is ignored), exact: with every g_d > 0 (after the reflections x_d -> 1 - x_d) the volume
/// of the corner simplex {g . x <= -a} cut by the cube is, by inclusion-exclusion over the
/// vertices v, sum_v (-1)^|v| max(0, -a - g . v)^dims / (dims! prod g_d). Components smaller than
/// 1e-4 of the largest are taken as 0 with a moved by g_d / 2 (error O((g_d / |g|)^2), no
/// cancellation).
double linear_fraction(double a, std::array<double, 3> g, int dims);

/// Volume fraction of a cell from the level set at its eight corners, corner (di, dj, dk) at
/// index di + 2 dj + 4 dk.
double cell_fraction(const std::array<double, 8>& corner);
/// Open fraction of a face from the level set at its four corners, corner (du, dv) at du + 2 dv
/// (u, v the two axes of the face in increasing order).
double face_fraction(const std::array<double, 4>& corner);

/// The cut-cell geometry of a grid: volume[idx] per cell and aperture[c][idx] per c-face slot
/// (Layout of the grid; interior entries, periodic images filled, other ghosts 0).
struct CutCells {
  std::vector<double> volume;
  std::array<std::vector<double>, 3> aperture;
};
/// phi: level set, < 0 in the fluid (evaluated once at every grid node).
CutCells compute_cut_cells(const Grid& grid, const std::function<double(const Vec3&)>& phi);

}  // namespace ibdem::grid
