#pragma once
// UniformGrid: the geometry of a uniform lattice of cubic control volumes as the IB kernels see
// it (no storage, no ghosts, independent of the fluid solver's classes). Control volume (i,j,k)
// spans origin + h*[i, i+1] x h*[j, j+1] x h*[k, k+1]; its centre is origin + (i+1/2, j+1/2,
// k+1/2) h. The MAC face lattices (Harlow & Welch 1965) are the same lattice shifted by -h/2
// along the face's axis: the control volume of the low-x face of cell (i,j,k) is that cell
// shifted by -h/2 in x, and there are n[axis] + 1 faces along that axis (src/grid/grid.hpp
// stores face component c of index (i,j,k) at the cell centre minus h/2 along c: same indices).
#include <array>

#include "core/vec3.hpp"

namespace ibdem::coupling {

struct UniformGrid {
  Vec3 origin;                    // low corner of control volume (0,0,0), m
  double h = 0.0;                 // edge of a control volume, m
  std::array<int, 3> n{0, 0, 0};  // control volumes per axis

  /// Centre of control volume (i,j,k), m.
  constexpr Vec3 center(int i, int j, int k) const {
    return {origin.x + (i + 0.5) * h, origin.y + (j + 0.5) * h, origin.z + (k + 0.5) * h};
  }
  /// Whether (i,j,k) is one of the n[0] x n[1] x n[2] control volumes.
  constexpr bool contains(int i, int j, int k) const {
    return i >= 0 && j >= 0 && k >= 0 && i < n[0] && j < n[1] && k < n[2];
  }
};

/// The lattice of the control volumes of the faces normal to `axis` (0, 1, 2) of a cell
/// lattice: shifted by -h/2 along axis, with one more control volume along it.
constexpr UniformGrid face_grid(const UniformGrid& cells, int axis) {
  UniformGrid faces = cells;
  faces.origin[axis] -= 0.5 * cells.h;
  faces.n[axis] += 1;
  return faces;
}

}  // namespace ibdem::coupling
