#pragma once
// Grid: a uniform Cartesian box of cubic cells of edge h with ghost layers, and the kind of each
// of its six faces (periodic, wall, inflow, outflow). Cell (i,j,k) spans
// origin + h*[i, i+1] x h*[j, j+1] x h*[k, k+1], for 0 <= i < n[0] (ghosts: -g <= i < n[0] + g).
// MAC staggering (Harlow & Welch 1965): the face velocity component c stored at index (i,j,k)
// sits on the low-c face of cell (i,j,k), i.e. at the cell centre minus h/2 along axis c.
#include <array>
#include <cstddef>
#include <string>

#include "core/vec3.hpp"

namespace ibdem::grid {

/// What lies beyond one face of the box.
enum class BoxFaceKind {
  kWall,      // no-slip, impermeable wall on the box face
  kPeriodic,  // the opposite face (both faces of the axis must be periodic)
  kInflow,    // given velocity on the box face (the fluid solver supplies its value)
  kOutflow,   // open boundary: zero-gradient velocity, fixed pressure on the box face
};
std::string to_string(BoxFaceKind kind);

/// Kinds of the six box faces, indexed [axis][side], side 0 = low, 1 = high.
using BoxFaces = std::array<std::array<BoxFaceKind, 2>, 3>;

/// All six faces of one kind.
BoxFaces all_faces(BoxFaceKind kind);

struct Index3 {
  int i = 0, j = 0, k = 0;
  constexpr int operator[](int a) const { return a == 0 ? i : (a == 1 ? j : k); }
};

/// Storage layout of a field on the box (cells plus ghost layers), x fastest.
struct Layout {
  std::array<int, 3> n{0, 0, 0};  // interior cells per axis
  int ghost = 2;                  // ghost layers on every side
  std::array<std::ptrdiff_t, 3> stride{1, 0, 0};
  std::size_t size = 0;  // total entries, ghosts included

  Layout() = default;
  Layout(std::array<int, 3> n_, int ghost_);
  /// Linear index of (i,j,k), ghosts allowed (-ghost <= i < n + ghost).
  std::ptrdiff_t index(int i, int j, int k) const {
    return (i + ghost) + stride[1] * (j + ghost) + stride[2] * (k + ghost);
  }
  /// Inverse of index().
  Index3 unindex(std::ptrdiff_t idx) const;
  std::size_t cell_count() const {
    return static_cast<std::size_t>(n[0]) * static_cast<std::size_t>(n[1]) *
           static_cast<std::size_t>(n[2]);
  }
};

class Grid {
 public:
  Grid() = default;
  /// origin: low corner (m); h: cell edge (m); n: cells per axis; faces: box-face kinds.
  Grid(const Vec3& origin, double h, std::array<int, 3> n, const BoxFaces& faces, int ghost = 2);

  const Vec3& origin() const { return origin_; }
  double h() const { return h_; }
  const std::array<int, 3>& n() const { return layout_.n; }
  int n(int axis) const { return layout_.n[axis]; }
  const Layout& layout() const { return layout_; }
  const BoxFaces& faces() const { return faces_; }
  BoxFaceKind face(int axis, int side) const { return faces_[axis][side]; }
  bool periodic(int axis) const { return faces_[axis][0] == BoxFaceKind::kPeriodic; }

  /// Centre of cell (i,j,k), m.
  Vec3 cell_center(int i, int j, int k) const {
    return {origin_.x + (i + 0.5) * h_, origin_.y + (j + 0.5) * h_, origin_.z + (k + 0.5) * h_};
  }
  /// Centre of the low-`axis` face of cell (i,j,k), where component `axis` is stored, m.
  Vec3 face_center(int axis, int i, int j, int k) const {
    Vec3 x = cell_center(i, j, k);
    x[axis] -= 0.5 * h_;
    return x;
  }
  /// High corner of the box, m.
  Vec3 upper() const {
    return {origin_.x + n(0) * h_, origin_.y + n(1) * h_, origin_.z + n(2) * h_};
  }
  /// The grid coarsened by 2 in every axis (n must be even), same origin and faces.
  Grid coarsened() const;

 private:
  Vec3 origin_;
  double h_ = 0.0;
  Layout layout_;
  BoxFaces faces_ = all_faces(BoxFaceKind::kWall);
};

}  // namespace ibdem::grid
