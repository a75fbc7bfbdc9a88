#pragma once
// VtkPolyDataWriter: points with named point arrays and optional line cells (the contact force
// network) as a VTK XML PolyData file (.vtp, "appended raw" binary: Float64 reals and vectors,
// Int32/Int64/UInt64 integers), written atomically; read by ParaView and VTK 9's
// vtkXMLPolyDataReader.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <vector>

#include "io/column.hpp"

namespace ibdem::io {

/// What one .vtp file holds. Spans are views: the data must outlive the write.
struct VtkPolyData {
  std::span<const Vec3> points;    ///< m
  std::vector<Column> point_data;  ///< each of points.size() values
  /// One VTK_VERTEX cell per point, so that ParaView's default Surface view shows the points.
  bool vertex_cells = true;
  /// Line cells: two point indices (0-based) per line, e.g. the two grains of a contact.
  std::span<const std::int64_t> line_points;
  /// Each of n_cells() values: the vertex cells first (if any), then the lines.
  std::vector<Column> cell_data;
  std::optional<double> time;  ///< s; stored as field data "TimeValue"

  std::size_t n_lines() const { return line_points.size() / 2; }
  std::size_t n_cells() const { return (vertex_cells ? points.size() : 0) + n_lines(); }
};

/// Checks sizes and indices (throws ibdem::Error naming the bad array) and writes `path`.
void write_vtp(const std::filesystem::path& path, const VtkPolyData& data);

/// The same, as an object for callers that keep a writer around.
class VtkPolyDataWriter {
 public:
  void write(const std::filesystem::path& path, const VtkPolyData& data) const {
    write_vtp(path, data);
  }
};

}  // namespace ibdem::io
