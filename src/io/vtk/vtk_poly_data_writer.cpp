#include "io/vtk/vtk_poly_data_writer.hpp"

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "io/vtk/vtk_xml.hpp"

namespace ibdem::io {

namespace {

void check_sizes(const std::vector<Column>& columns, std::size_t n, const char* where,
                 const std::filesystem::path& path) {
  for (const Column& c : columns)
    if (c.size() != n)
      throw Error(path.string() + ": " + where + " array '" + c.name + "' has " +
                  std::to_string(c.size()) + " values, expected " + std::to_string(n));
}

void add_time(std::string& xml, const std::optional<double>& time) {
  if (!time) return;
  xml +=
      "    <FieldData>\n      <DataArray type=\"Float64\" Name=\"TimeValue\" "
      "NumberOfTuples=\"1\" format=\"ascii\">";
  append_number(xml, *time);
  xml += "</DataArray>\n    </FieldData>\n";
}

}  // namespace

void write_vtp(const std::filesystem::path& path, const VtkPolyData& d) {
  const std::size_t n = d.points.size();
  if (d.line_points.size() % 2 != 0)
    throw Error(path.string() + ": line_points has an odd length " +
                std::to_string(d.line_points.size()));
  for (const std::int64_t i : d.line_points)
    if (i < 0 || static_cast<std::size_t>(i) >= n)
      throw Error(path.string() + ": line point index " + std::to_string(i) + " outside [0, " +
                  std::to_string(n) + ")");
  check_sizes(d.point_data, n, "point", path);
  check_sizes(d.cell_data, d.n_cells(), "cell", path);

  const std::size_t n_verts = d.vertex_cells ? n : 0;
  vtk_detail::AppendedArrays arrays;
  std::string xml;
  xml.reserve(4096);
  xml += "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"";
  xml += vtk_detail::byte_order();
  xml += "\" header_type=\"UInt64\">\n  <PolyData>\n";
  add_time(xml, d.time);
  xml += "    <Piece NumberOfPoints=\"" + std::to_string(n) + "\" NumberOfVerts=\"" +
         std::to_string(n_verts) + "\" NumberOfLines=\"" + std::to_string(d.n_lines()) +
         "\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n";
  xml += "      <PointData>\n";
  for (const Column& c : d.point_data) arrays.add(xml, "        ", c);
  xml += "      </PointData>\n      <CellData>\n";
  for (const Column& c : d.cell_data) arrays.add(xml, "        ", c);
  xml += "      </CellData>\n      <Points>\n";
  arrays.add(xml, "        ", Column("Points", d.points));
  xml += "      </Points>\n";
  if (n_verts > 0) {
    std::vector<std::int64_t> conn(n), offsets(n);
    for (std::size_t i = 0; i < n; ++i) {
      conn[i] = static_cast<std::int64_t>(i);
      offsets[i] = static_cast<std::int64_t>(i + 1);
    }
    xml += "      <Verts>\n";
    arrays.add_owned(xml, "        ", "connectivity", std::move(conn));
    arrays.add_owned(xml, "        ", "offsets", std::move(offsets));
    xml += "      </Verts>\n";
  }
  if (d.n_lines() > 0) {
    std::vector<std::int64_t> offsets(d.n_lines());
    for (std::size_t i = 0; i < offsets.size(); ++i)
      offsets[i] = static_cast<std::int64_t>(2 * i + 2);
    xml += "      <Lines>\n";
    arrays.add(xml, "        ", Column("connectivity", d.line_points));
    arrays.add_owned(xml, "        ", "offsets", std::move(offsets));
    xml += "      </Lines>\n";
  }
  xml += "    </Piece>\n  </PolyData>\n";

  AtomicFile file(path, true);
  file.stream().write(xml.data(), static_cast<std::streamsize>(xml.size()));
  arrays.write(file.stream());
  file.commit();
}

}  // namespace ibdem::io
