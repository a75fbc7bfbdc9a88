#pragma once
// RunDomain: where a case's fluid and grains live ([domain], docs/case-file.md), built once for
// the run, the check and the preflight alike: the pipe of [pipe] (the fluid inside it on the
// padded box of fluid/pipe_grid.hpp; the grains against the exact pipe wall, and the closed ends
// as planes), or a box of six faces (the fluid fills it; the grains see its wall faces as planes,
// wrap across its periodic axes and leave through its inflow and outflow faces). Plus the plane
// walls of domain.planes for the grains alone.
#include <array>
#include <memory>
#include <optional>
#include <vector>

#include "dem/dem_system.hpp"
#include "fluid/pipe_grid.hpp"
#include "geometry/pipe_path.hpp"
#include "grid/fluid_mask.hpp"
#include "io/config/case.hpp"

namespace ibdem::app {

struct RunDomain {
  /// The pipe (domain.kind = "pipe"), or none (a box).
  std::optional<geometry::PipePath> pipe;
  /// The fluid's grid and its open faces: the pipe's padded box (inlet, outlet and the exact
  /// inlet area), or the box itself (inlet/outlet: its first inflow / outflow face, axis -1 if
  /// it has none; inlet area 0: the inflow faces carry the velocity as given).
  fluid::PipeGrid fluid_grid;
  /// The grains' plane walls: a box's wall faces, a pipe's closed ends, then domain.planes.
  std::vector<geometry::Plane> planes;
  /// A box's periodic axes, or none.
  std::optional<dem::PeriodicBox> periodic;
  /// A box's corners (m), or the pipe's bounding box.
  Vec3 lower, upper;

  /// The fluid's level set: the pipe's signed distance, or none (the whole box is fluid).
  /// The RunDomain must outlive it.
  grid::LevelSet level_set() const;
  /// The DEM engine over this domain (walls, periodic axes) with the case's materials.
  std::unique_ptr<dem::DemSystem> make_dem(const io::Case& c) const;
  /// Whether a grain of radius r centred at x lies inside the domain, clear of every wall the
  /// grains see (touching allowed); `why` names the wall otherwise.
  bool holds(const Vec3& x, double r, std::string* why = nullptr) const;
  /// A box: remove the grains whose centre has crossed an inflow or outflow face (the DEM does
  /// not wrap them, so they are outside the box), one record each (end: outlet for an outflow
  /// face, inlet for an inflow face); returns how many. A pipe: the DEM's own removal.
  std::size_t remove_exited(dem::DemSystem& dem, std::vector<dem::ExitRecord>& out) const;

  io::DomainConfig config;  // the case's [domain]
};

/// The domain of a validated case (InputError for a pipe whose open ends the fluid grid cannot
/// place, as fluid::make_pipe_grid says).
RunDomain make_run_domain(const io::Case& c);

}  // namespace ibdem::app
