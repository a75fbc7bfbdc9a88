#pragma once
// LammpsDumpWriter: one frame of grains as a LAMMPS-style text dump ("dump custom" layout:
// ITEM: TIMESTEP / NUMBER OF ATOMS / BOX BOUNDS ff ff ff / ATOMS id type x y z vx vy vz radius
// ...), one file per frame, written atomically; OVITO loads the numbered files as one trajectory.
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "io/column.hpp"

namespace ibdem::io {

/// One dump frame. Spans are views: the data must outlive the write.
struct LammpsDumpFrame {
  std::int64_t step = 0;  ///< the ITEM: TIMESTEP value (the output's step counter)
  Vec3 box_lo, box_hi;    ///< m: the box written under ITEM: BOX BOUNDS
  Column id{"id", std::span<const std::int64_t>{}};      ///< integer column
  Column type{"type", std::span<const std::int64_t>{}};  ///< integer column (empty: all 1)
  std::span<const Vec3> position;                        ///< m -> columns x y z
  std::span<const Vec3> velocity;                        ///< m/s -> columns vx vy vz
  std::span<const double> radius;                        ///< m -> column radius
  /// More columns, in order: a scalar named s -> column s; a Vec3 named v -> vx vy vz
  /// (LAMMPS/OVITO names: "f" -> fx fy fz, "omega" -> omegax omegay omegaz).
  std::vector<Column> extra;
};

/// The column names of the ITEM: ATOMS line for `frame`, in order.
std::vector<std::string> lammps_dump_columns(const LammpsDumpFrame& frame);

/// Checks sizes (throws ibdem::Error naming the bad column) and writes one frame to `path`.
void write_lammps_dump(const std::filesystem::path& path, const LammpsDumpFrame& frame);

/// `<folder>/<stem>.<step>.txt`: the per-frame file name OVITO groups with the pattern
/// `<stem>.*.txt`.
std::filesystem::path lammps_dump_path(const std::filesystem::path& folder, const std::string& stem,
                                       std::int64_t step);

/// The same, as an object for callers that keep a writer around.
class LammpsDumpWriter {
 public:
  void write(const std::filesystem::path& path, const LammpsDumpFrame& frame) const {
    write_lammps_dump(path, frame);
  }
};

}  // namespace ibdem::io
