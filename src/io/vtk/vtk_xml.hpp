#pragma once
// VTK XML helpers shared by the .vtp and .vti writers (internal): DataArray tags in "appended raw"
// encoding and the appended binary section (each block: UInt64 byte count, then the bytes),
// following the VTK file-format reference ("VTK XML formats", kitware.com, VTK 9 file formats).
#include <bit>
#include <cstdint>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "io/column.hpp"

namespace ibdem::io::vtk_detail {

/// Escape the five XML special characters for use inside an attribute value.
std::string xml_escape(std::string_view s);

/// The byte_order attribute value for this machine.
constexpr const char* byte_order() {
  return std::endian::native == std::endian::little ? "LittleEndian" : "BigEndian";
}

/// Collects the arrays of one file: DataArray tags for the XML part, raw blocks for the
/// appended part. Arrays are referenced, not copied; `owned` keeps generated ones alive.
class AppendedArrays {
 public:
  /// Append the DataArray tag of `column` to `xml` (indented by `indent`) and remember its bytes.
  void add(std::string& xml, std::string_view indent, const Column& column);
  /// Same for a generated Int64 array (moved in and kept alive until write()).
  void add_owned(std::string& xml, std::string_view indent, std::string_view name,
                 std::vector<std::int64_t> values);
  /// Write `<AppendedData encoding="raw">_` ... `</AppendedData>` to out.
  void write(std::ostream& out) const;

 private:
  struct Block {
    const void* data;
    std::uint64_t bytes;
  };
  void add_block(std::string& xml, std::string_view indent, std::string_view type,
                 std::string_view name, int components, const void* data, std::uint64_t bytes);
  std::vector<Block> blocks_;
  std::vector<std::vector<std::int64_t>> owned_;
  std::uint64_t offset_ = 0;
};

}  // namespace ibdem::io::vtk_detail
