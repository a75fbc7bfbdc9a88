#pragma once
// Initial grains: the grains a case places at t = 0 ([initial]: initial.grains, then the rows of
// initial.grains_file, then the nodes of initial.lattice; docs/case-file.md), read and checked
// once, by `ibdem check`, the preflight and the run alike: each grain inside the domain clear of
// its walls, no two overlapping.
#include <string>
#include <vector>

#include "app/run_domain.hpp"
#include "dem/dem_system.hpp"
#include "io/config/case.hpp"

namespace ibdem::app {

/// A grains file's rows (CSV: a header naming x, y, z and optionally vx, vy, vz, wx, wy, wz,
/// diameter, motion; '#' lines and blank lines skipped). Throws InputError naming
/// initial.grains_file, the line and the reason (unreadable file, unknown or missing column,
/// a value that is not a number, a row of the wrong length).
std::vector<io::GrainSpec> read_grains_file(const std::string& path);

/// Every grain the case places, in order (diameter filled in: 0 -> particles.diameter). The
/// lattice keeps the nodes whose grain the domain holds (RunDomain::holds). Throws InputError
/// for a listed or file grain outside the domain, or two grains that overlap.
std::vector<io::GrainSpec> initial_grains(const io::Case& c, const RunDomain& d);

/// Add the grains to the DEM at its current time (ids in order), with their motion.
void place_grains(dem::DemSystem& dem, const std::vector<io::GrainSpec>& grains);

}  // namespace ibdem::app
