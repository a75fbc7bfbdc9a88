#pragma once
// FluidMask: which cells and MAC faces of a Grid carry fluid, computed from a level set
// phi(x) (negative in the fluid, e.g. the pipe's signed distance), and the row lists that let
// every loop visit only cells and faces in (or next to) the fluid. For the faces next to the wall
// it stores the fractional distances theta to the wall along each axis (phi interpolated
// linearly), used by the ghost-cell (Shortley-Weller) no-slip treatment of the viscous term.
// Cut-cell form (CutCellOptions::enabled; grid/cut_cell.hpp): a cell is fluid when its fluid
// volume fraction is at least min_fraction (the small-cell rule: smaller cells are solid), a face
// is open when both its cells are fluid and its aperture is > 0; the volume fractions and the
// apertures of the open faces are kept for the embedded-boundary discretisation.
#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include "grid/cut_cell.hpp"
#include "grid/grid.hpp"

namespace ibdem::grid {

/// The wall form of a FluidMask: staircase (the default: cells by the sign of phi at the centre,
/// faces between fluid cells fully open) or cut cells.
struct CutCellOptions {
  bool enabled = false;
  /// small-cell rule: a cell whose fluid volume fraction is below this is solid
  double min_fraction = 0.01;
};

/// Level set: < 0 in the fluid, > 0 in the solid, m (a signed distance where possible).
using LevelSet = std::function<double(const Vec3&)>;

enum class CellState : std::int8_t {
  kSolid = 0,
  kFluid = 1,
  kInflowGhost = 2,   // ghost cell beyond an inflow box face
  kOutflowGhost = 3,  // ghost cell beyond an outflow box face (pressure fixed on the face)
};

enum class FaceState : std::int8_t {
  kInactive = 0,  // in the solid, on a wall, or a ghost slot: velocity 0 (or a ghost value)
  kActive = 1,    // an unknown: both cells fluid, or fluid and an outflow ghost
  kInflow = 2,    // on an inflow box face next to a fluid cell: given velocity
};

/// A run of consecutive entries along x: linear indices begin, begin+1, ..., begin+count-1.
struct RowRun {
  std::ptrdiff_t begin = 0;
  int count = 0;
  int i = 0, j = 0, k = 0;  // grid index of the first entry
};

/// An active face with at least one in-box neighbour (along some axis) in the solid.
struct WallStencil {
  std::ptrdiff_t index = 0;
  // theta[axis][side]: distance to the wall over h (1: the regular neighbour); in (1, 2] when the
  // neighbour face is closed but in the fluid and the wall lies beyond it; side 0 = -, 1 = +
  std::array<std::array<double, 2>, 3> theta{};
  // cut-cell form only: closed[axis][side] marks a wall side whose neighbour face is open (its
  // centre in the solid, so it holds a value of its own): the stencil must not read it
  std::array<std::array<bool, 2>, 3> closed{};
};

class FluidMask {
 public:
  FluidMask() = default;
  /// phi empty: every interior cell is fluid. theta_min bounds theta from below (the wall is
  /// moved to theta_min*h when it is closer; keeps the stencil bounded).
  FluidMask(const Grid& grid, const LevelSet& phi, double theta_min = 0.05,
            const CutCellOptions& cut = {});

  const Grid& grid() const { return grid_; }
  CellState cell(std::ptrdiff_t idx) const { return static_cast<CellState>(cell_[idx]); }
  FaceState face(int c, std::ptrdiff_t idx) const { return static_cast<FaceState>(face_[c][idx]); }
  const std::int8_t* cell_data() const { return cell_.data(); }
  const std::int8_t* face_data(int c) const { return face_[c].data(); }

  const std::vector<RowRun>& fluid_cells() const { return cell_runs_; }
  const std::vector<RowRun>& active_faces(int c) const { return face_runs_[c]; }
  const std::vector<std::ptrdiff_t>& inflow_faces(int c) const { return inflow_[c]; }
  const std::vector<WallStencil>& wall_faces(int c) const { return wall_[c]; }

  std::size_t fluid_cell_count() const { return n_fluid_; }
  std::size_t active_face_count(int c) const { return n_active_[c]; }
  /// Fluid cells over interior cells of the box.
  double fluid_fraction() const;

  // --- cut-cell form (empty otherwise) ---
  bool cut_cell() const { return cut_.enabled; }
  const CutCellOptions& cut_options() const { return cut_; }
  /// Fluid volume fraction of each fluid cell (0 elsewhere; ghosts: periodic images, and beyond
  /// a non-periodic box face the value of the cell inside), cut-cell form only.
  const double* volume_data() const { return volume_.data(); }
  /// Aperture of each open (active or inflow) c-face (0 elsewhere; ghosts as volume_data()).
  const double* aperture_data(int c) const { return aperture_[c].data(); }

 private:
  void cut_wall_stencils(int c, const LevelSet& phi, double theta_min,
                         const std::array<int, 3>& end);
  Grid grid_;
  std::vector<std::int8_t> cell_;
  std::array<std::vector<std::int8_t>, 3> face_;
  std::vector<RowRun> cell_runs_;
  std::array<std::vector<RowRun>, 3> face_runs_;
  std::array<std::vector<std::ptrdiff_t>, 3> inflow_;
  std::array<std::vector<WallStencil>, 3> wall_;
  CutCellOptions cut_;
  std::vector<double> volume_;
  std::array<std::vector<double>, 3> aperture_;
  std::size_t n_fluid_ = 0;
  std::array<std::size_t, 3> n_active_{0, 0, 0};
};

/// Interior slot range of component c along `axis`: [0, n] along its own axis when that axis is
/// not periodic, else [0, n-1]. Returns the one-past-the-end index.
inline int face_slot_end(const Grid& grid, int c, int axis) {
  return (axis == c && !grid.periodic(axis)) ? grid.n(axis) + 1 : grid.n(axis);
}

/// Rows of entries of `state` (laid out like the grid, over slots [0, end[a])) for which
/// `keep(state[idx])` holds.
std::vector<RowRun> make_runs(const Layout& layout, std::array<int, 3> end,
                              const std::function<bool(std::int8_t)>& keep,
                              const std::int8_t* state);

}  // namespace ibdem::grid
