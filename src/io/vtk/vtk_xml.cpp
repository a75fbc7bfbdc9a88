#include "io/vtk/vtk_xml.hpp"

namespace ibdem::io::vtk_detail {

std::string xml_escape(std::string_view s) {
  std::string r;
  r.reserve(s.size());
  for (const char c : s) {
    switch (c) {
      case '&':
        r += "&amp;";
        break;
      case '<':
        r += "&lt;";
        break;
      case '>':
        r += "&gt;";
        break;
      case '"':
        r += "&quot;";
        break;
      case '\'':
        r += "&apos;";
        break;
      default:
        r += c;
    }
  }
  return r;
}

void AppendedArrays::add_block(std::string& xml, std::string_view indent, std::string_view type,
                               std::string_view name, int components, const void* data,
                               std::uint64_t bytes) {
  xml += indent;
  xml += "<DataArray type=\"";
  xml += type;
  xml += "\" Name=\"";
  xml += xml_escape(name);
  xml += "\" NumberOfComponents=\"";
  xml += std::to_string(components);
  xml += "\" format=\"appended\" offset=\"";
  xml += std::to_string(offset_);
  xml += "\"/>\n";
  blocks_.push_back({data, bytes});
  offset_ += sizeof(std::uint64_t) + bytes;
}

void AppendedArrays::add(std::string& xml, std::string_view indent, const Column& column) {
  std::visit(
      [&](const auto& s) {
        using T = typename std::decay_t<decltype(s)>::value_type;  // cv removed
        const std::uint64_t bytes = s.size_bytes();
        if constexpr (std::is_same_v<T, double>) {
          add_block(xml, indent, "Float64", column.name, 1, s.data(), bytes);
        } else if constexpr (std::is_same_v<T, Vec3>) {
          add_block(xml, indent, "Float64", column.name, 3, s.data(), bytes);
        } else if constexpr (std::is_same_v<T, std::int32_t>) {
          add_block(xml, indent, "Int32", column.name, 1, s.data(), bytes);
        } else if constexpr (std::is_same_v<T, std::int64_t>) {
          add_block(xml, indent, "Int64", column.name, 1, s.data(), bytes);
        } else {
          static_assert(std::is_same_v<T, std::uint64_t>, "a Column type without a VTK type");
          add_block(xml, indent, "UInt64", column.name, 1, s.data(), bytes);
        }
      },
      column.data);
}

void AppendedArrays::add_owned(std::string& xml, std::string_view indent, std::string_view name,
                               std::vector<std::int64_t> values) {
  owned_.push_back(std::move(values));
  const auto& v = owned_.back();
  add_block(xml, indent, "Int64", name, 1, v.data(), v.size() * sizeof(std::int64_t));
}

void AppendedArrays::write(std::ostream& out) const {
  out << "  <AppendedData encoding=\"raw\">\n   _";
  for (const Block& b : blocks_) {
    out.write(reinterpret_cast<const char*>(&b.bytes), sizeof b.bytes);
    if (b.bytes > 0)
      out.write(static_cast<const char*>(b.data), static_cast<std::streamsize>(b.bytes));
  }
  out << "\n  </AppendedData>\n</VTKFile>\n";
}

}  // namespace ibdem::io::vtk_detail
