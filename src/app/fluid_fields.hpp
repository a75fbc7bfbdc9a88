#pragma once
// Fluid fields for output (docs/outputs.md): the solver's state as cell-centred arrays over the
// whole box — velocity (each MAC component averaged from the cell's two faces), pressure, fluid
// fraction (1 - solid fraction in fluid cells, 0 in the pipe wall's solid cells) — the plane
// y = y0 interpolated from the two cell layers either side of it, their time averages, and the
// .vti files that hold them.
#include <array>
#include <cstdint>
#include <filesystem>
#include <vector>

#include "app/run_domain.hpp"
#include "core/vec3.hpp"
#include "fluid/fluid_solver.hpp"
#include "io/config/case.hpp"

namespace ibdem::app {

/// The fluid solver's set-up for a case: [fluid], [inlet], [time] keys, and from the domain the
/// pipe's inlet area and the inflow's shape (inlet.profile).
fluid::FluidConfig fluid_config(const io::Case& c, const RunDomain& d);

/// Cell-centred fields on an image of cells (i fastest, then j, then k).
struct CellFields {
  Vec3 origin;                         // m: the corner of cell (0, 0, 0)
  double h = 0.0;                      // m
  std::array<long, 3> cells{0, 0, 0};  // cells along x, y, z
  std::vector<Vec3> velocity;          // m/s
  std::vector<double> pressure;        // Pa
  std::vector<double> fluid_fraction;  // -
};

/// The whole box at the solver's current state.
CellFields cell_fields(const fluid::FluidSolver& s);

/// The plane y = y0 as a one-cell-thick image whose cell centres lie on the plane (origin.y =
/// y0 - h/2): each value linear in y between the two cell layers whose centres bracket y0
/// (clamped to the first or last layer when y0 lies outside the centres).
CellFields slice_y(const CellFields& box, double y0);

/// Write `f` as VTK image data with arrays prefix + "velocity", "pressure", "fluid_fraction".
void write_cell_fields(const std::filesystem::path& path, const CellFields& f, double time,
                       const std::string& prefix = "");

/// Time averages of the cell-centred fields over the fluid cells: one sample per call of
/// accumulate() (once per time.fluid_step), stored compactly (fluid cells only, in the order
/// of the mask's row runs).
class FluidAverages {
 public:
  explicit FluidAverages(const fluid::FluidSolver& s);
  void accumulate(const fluid::FluidSolver& s);
  std::uint64_t samples() const { return samples_; }
  /// The means over the whole box (0 outside the fluid cells).
  CellFields mean(const fluid::FluidSolver& s) const;

  // Sums and the sample count, for checkpoints.
  std::vector<Vec3> sum_velocity;
  std::vector<double> sum_pressure, sum_fluid_fraction;
  std::uint64_t samples_ = 0;

 private:
  std::vector<std::size_t> offset_;  // compact index of the first cell of each fluid run
};

}  // namespace ibdem::app
