#pragma once
// Halo: the one routine that fills ghost layers from the interior of neighbouring boxes. On a
// single box the only neighbour is the box itself across periodic axes; an MPI decomposition
// replaces the copies by messages without touching the kernels.
#include <cstdint>
#include <vector>

#include "grid/field.hpp"

namespace ibdem::grid {

/// Fill the ghost layers of `data` (laid out by `grid.layout()`) across every periodic axis.
/// Axes are filled in order x, y, z over the full extent of the other axes, so edge and corner
/// ghosts come out right. Ghosts across non-periodic faces are left untouched.
template <class T>
void fill_periodic_halo(const Grid& grid, T* data);

inline void fill_periodic_halo(const Grid& grid, Field& f) { fill_periodic_halo(grid, f.data()); }

}  // namespace ibdem::grid
