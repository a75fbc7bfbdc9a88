#pragma once
// NeighborList: linked cells + half Verlet list (Allen & Tildesley, Computer Simulation of
// Liquids, §5.3). Cells of edge >= 2 r_max + skin over the grains' bounding box (periodic axes:
// the box, split into n >= 3 equal cells); grains are sorted by cell (x fastest, then y, z) so
// that neighbours are close in memory; each pair (i, j) with |x_i - x_j + shift| <
// r_i + r_j + skin is listed once, under i < j, in a fixed order (stencil order, then cell
// order). `shift` is the periodic image offset fixed at the build (minimum image).
// The list is a pure function of the positions, radii and box: rebuilding from the same data
// gives the same list, which is what makes restarts bit-identical.
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/vec3.hpp"

namespace ibdem::dem {

struct PeriodicBox;

class NeighborList {
 public:
  /// Set up the cell grid for positions x (periodic coordinates already wrapped into the box).
  /// Throws Error if a periodic length is below 3 cutoffs.
  void setup_grid(const std::vector<Vec3>& x, const std::vector<double>& radius, double skin,
                  const PeriodicBox* box);
  /// Stable order of the grains by cell: new slot k holds old grain order[k]. Returns false when
  /// the order is the identity.
  bool sort_order(const std::vector<Vec3>& x, std::vector<std::size_t>& order);
  /// Build the half list (after the grains were reordered with sort_order, or not).
  void build(const std::vector<Vec3>& x, const std::vector<double>& radius);

  std::size_t pair_count() const { return nbr.size(); }
  std::size_t grain_count() const { return start.empty() ? 0 : start.size() - 1; }

  // CSR half list: pairs of grain i are p in [start[i], start[i+1]), partner nbr[p] > i,
  // separation x_i - x_j + shifts[shift[p]]; near pairs in [start[i], near_end[i]), far pairs
  // (partner beyond the next slab) in [near_end[i], start[i+1]).
  std::vector<std::uint32_t> start, near_end, nbr;
  // Grains of slab k: [slab_start[k], slab_start[k+1]).
  std::vector<std::uint32_t> slab_start;
  std::vector<unsigned char> slab_has_far;  // slab k holds one end of a far pair
  std::size_t slab_count() const { return slab_start.empty() ? 0 : slab_start.size() - 1; }
  bool has_far_pairs() const { return has_far_; }
  std::vector<std::uint8_t> shift;
  std::array<Vec3, 27> shifts{};  // code 13 = no shift

 private:
  int cell_of(const Vec3& x, int c[3]) const;

  double cutoff_ = 0.0, skin_ = 0.0;
  double lo_[3] = {0, 0, 0}, inv_cs_[3] = {1, 1, 1};
  int n_[3] = {1, 1, 1};
  int fast_ = 0, mid_ = 1, slow_ = 2;  // axis order of the cell numbering
  bool periodic_[3] = {false, false, false};
  std::vector<std::uint32_t> cell_start_, cell_count_;  // grains of cell c (after sorting)
  std::vector<std::uint32_t> cell_grains_;              // grain indices by cell
  std::vector<int> grain_cell_;
  std::vector<std::uint32_t> far_nbr_;
  std::vector<std::uint8_t> far_shift_;
  bool has_far_ = false;
};

}  // namespace ibdem::dem
