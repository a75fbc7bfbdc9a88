// Grid and Layout: box geometry and storage strides.
#include "grid/grid.hpp"

#include "core/error.hpp"

namespace ibdem::grid {

std::string to_string(BoxFaceKind kind) {
  switch (kind) {
    case BoxFaceKind::kWall:
      return "wall";
    case BoxFaceKind::kPeriodic:
      return "periodic";
    case BoxFaceKind::kInflow:
      return "inflow";
    case BoxFaceKind::kOutflow:
      return "outflow";
  }
  return "?";
}

BoxFaces all_faces(BoxFaceKind kind) {
  BoxFaces f;
  for (auto& a : f) a = {kind, kind};
  return f;
}

Layout::Layout(std::array<int, 3> n_, int ghost_) : n(n_), ghost(ghost_) {
  stride[0] = 1;
  stride[1] = n[0] + 2 * ghost;
  stride[2] = stride[1] * (n[1] + 2 * ghost);
  size = static_cast<std::size_t>(stride[2] * (n[2] + 2 * ghost));
}

Index3 Layout::unindex(std::ptrdiff_t idx) const {
  const std::ptrdiff_t k = idx / stride[2];
  const std::ptrdiff_t r = idx - k * stride[2];
  const std::ptrdiff_t j = r / stride[1];
  const std::ptrdiff_t i = r - j * stride[1];
  return {static_cast<int>(i) - ghost, static_cast<int>(j) - ghost, static_cast<int>(k) - ghost};
}

Grid::Grid(const Vec3& origin, double h, std::array<int, 3> n, const BoxFaces& faces, int ghost)
    : origin_(origin), h_(h), layout_(n, ghost), faces_(faces) {
  if (!(h > 0.0)) throw Error("Grid: cell size h must be > 0");
  for (int a = 0; a < 3; ++a) {
    if (n[a] < 1) throw Error("Grid: every axis needs at least one cell");
    if ((faces[a][0] == BoxFaceKind::kPeriodic) != (faces[a][1] == BoxFaceKind::kPeriodic))
      throw Error("Grid: axis " + std::to_string(a) + " is periodic on one side only");
  }
  if (ghost < 1) throw Error("Grid: at least one ghost layer");
}

Grid Grid::coarsened() const {
  std::array<int, 3> nc{};
  for (int a = 0; a < 3; ++a) {
    if (n(a) % 2 != 0) throw Error("Grid::coarsened: odd cell count");
    nc[a] = n(a) / 2;
  }
  return Grid(origin_, 2.0 * h_, nc, faces_, layout_.ghost);
}

}  // namespace ibdem::grid
