#pragma once
// VtkImageDataWriter: cell (and point) fields on a uniform grid as a VTK XML ImageData file
// (.vti, "appended raw" binary Float64), written atomically; read by ParaView and VTK 9's
// vtkXMLImageDataReader. Values are ordered with i (x) fastest, then j (y), then k (z).
#include <array>
#include <filesystem>
#include <optional>
#include <vector>

#include "io/column.hpp"

namespace ibdem::io {

/// What one .vti file holds. Spans are views: the data must outlive the write.
struct VtkImageData {
  Vec3 origin;                         ///< m: the corner of cell (0, 0, 0)
  Vec3 spacing{1.0, 1.0, 1.0};         ///< m: the cell sizes along x, y, z
  std::array<long, 3> cells{0, 0, 0};  ///< number of cells along x, y, z
  std::vector<Column> cell_data;       ///< each of n_cells() values, i fastest
  std::vector<Column> point_data;      ///< each of n_points() values (cell corners), i fastest
  std::optional<double> time;          ///< s; stored as field data "TimeValue"

  std::size_t n_cells() const {
    return static_cast<std::size_t>(cells[0]) * static_cast<std::size_t>(cells[1]) *
           static_cast<std::size_t>(cells[2]);
  }
  std::size_t n_points() const {
    return static_cast<std::size_t>(cells[0] + 1) * static_cast<std::size_t>(cells[1] + 1) *
           static_cast<std::size_t>(cells[2] + 1);
  }
};

/// Checks sizes (throws ibdem::Error naming the bad array) and writes `path`.
void write_vti(const std::filesystem::path& path, const VtkImageData& data);

/// The same, as an object for callers that keep a writer around.
class VtkImageDataWriter {
 public:
  void write(const std::filesystem::path& path, const VtkImageData& data) const {
    write_vti(path, data);
  }
};

}  // namespace ibdem::io
