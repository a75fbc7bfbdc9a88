#include "io/vtk/vtk_image_data_writer.hpp"

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "io/vtk/vtk_xml.hpp"

namespace ibdem::io {

namespace {

std::string triple(const Vec3& v) {
  std::string s;
  append_number(s, v.x);
  s += ' ';
  append_number(s, v.y);
  s += ' ';
  append_number(s, v.z);
  return s;
}

}  // namespace

void write_vti(const std::filesystem::path& path, const VtkImageData& d) {
  for (int a = 0; a < 3; ++a)
    if (d.cells[a] < 1)
      throw Error(path.string() + ": image data needs at least one cell along each axis");
  for (int a = 0; a < 3; ++a)
    if (!(d.spacing[a] > 0.0)) throw Error(path.string() + ": image spacing must be positive");
  for (const Column& c : d.cell_data)
    if (c.size() != d.n_cells())
      throw Error(path.string() + ": cell array '" + c.name + "' has " + std::to_string(c.size()) +
                  " values, expected " + std::to_string(d.n_cells()));
  for (const Column& c : d.point_data)
    if (c.size() != d.n_points())
      throw Error(path.string() + ": point array '" + c.name + "' has " + std::to_string(c.size()) +
                  " values, expected " + std::to_string(d.n_points()));

  const std::string extent = "0 " + std::to_string(d.cells[0]) + " 0 " +
                             std::to_string(d.cells[1]) + " 0 " + std::to_string(d.cells[2]);
  vtk_detail::AppendedArrays arrays;
  std::string xml;
  xml += "<?xml version=\"1.0\"?>\n<VTKFile type=\"ImageData\" version=\"1.0\" byte_order=\"";
  xml += vtk_detail::byte_order();
  xml += "\" header_type=\"UInt64\">\n  <ImageData WholeExtent=\"" + extent + "\" Origin=\"" +
         triple(d.origin) + "\" Spacing=\"" + triple(d.spacing) + "\">\n";
  if (d.time) {
    xml +=
        "    <FieldData>\n      <DataArray type=\"Float64\" Name=\"TimeValue\" "
        "NumberOfTuples=\"1\" format=\"ascii\">";
    append_number(xml, *d.time);
    xml += "</DataArray>\n    </FieldData>\n";
  }
  xml += "    <Piece Extent=\"" + extent + "\">\n      <PointData>\n";
  for (const Column& c : d.point_data) arrays.add(xml, "        ", c);
  xml += "      </PointData>\n      <CellData>\n";
  for (const Column& c : d.cell_data) arrays.add(xml, "        ", c);
  xml += "      </CellData>\n    </Piece>\n  </ImageData>\n";

  AtomicFile file(path, true);
  file.stream().write(xml.data(), static_cast<std::streamsize>(xml.size()));
  arrays.write(file.stream());
  file.commit();
}

}  // namespace ibdem::io
