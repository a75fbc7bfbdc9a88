#include "io/vtk/pvd_series.hpp"

#include <algorithm>
#include <fstream>
#include <optional>
#include <sstream>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "io/column.hpp"
#include "io/vtk/vtk_xml.hpp"

namespace ibdem::io {

namespace {

std::string xml_unescape(std::string_view s) {
  std::string r;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] != '&') {
      r += s[i];
      continue;
    }
    static constexpr std::pair<std::string_view, char> codes[] = {
        {"&amp;", '&'}, {"&lt;", '<'}, {"&gt;", '>'}, {"&quot;", '"'}, {"&apos;", '\''}};
    bool found = false;
    for (const auto& [code, c] : codes)
      if (s.substr(i, code.size()) == code) {
        r += c;
        i += code.size() - 1;
        found = true;
        break;
      }
    if (!found) r += '&';
  }
  return r;
}

/// The value of attribute `name` inside one element's text, if present and well formed.
std::optional<std::string> find_attribute(std::string_view element, std::string_view name) {
  std::size_t pos = 0;
  while ((pos = element.find(name, pos)) != std::string_view::npos) {
    const bool starts = pos > 0 && (element[pos - 1] == ' ' || element[pos - 1] == '\t' ||
                                    element[pos - 1] == '\n' || element[pos - 1] == '\r');
    std::size_t q = pos + name.size();
    while (q < element.size() && element[q] == ' ') ++q;
    if (starts && q < element.size() && element[q] == '=') {
      ++q;
      while (q < element.size() && element[q] == ' ') ++q;
      if (q >= element.size() || (element[q] != '"' && element[q] != '\'')) break;
      const char quote = element[q];
      const std::size_t end = element.find(quote, q + 1);
      if (end == std::string_view::npos) break;
      return xml_unescape(element.substr(q + 1, end - q - 1));
    }
    pos += name.size();
  }
  return std::nullopt;
}

std::string attribute(std::string_view element, std::string_view name,
                      const std::filesystem::path& path) {
  auto v = find_attribute(element, name);
  if (!v)
    throw Error(path.string() + ": DataSet element without a valid '" + std::string(name) +
                "' attribute: " + std::string(element));
  return *v;
}

}  // namespace

PvdSeries::PvdSeries(std::filesystem::path pvd_path) : path_(std::move(pvd_path)) { rewrite(); }

PvdSeries PvdSeries::reload(std::filesystem::path pvd_path, double restart_time) {
  PvdSeries s;
  s.path_ = std::move(pvd_path);
  std::ifstream in(s.path_, std::ios::binary);
  if (in) {
    std::stringstream buf;
    buf << in.rdbuf();
    const std::string text = buf.str();
    if (text.find("type=\"Collection\"") == std::string::npos ||
        text.find("</VTKFile>") == std::string::npos)
      throw Error(s.path_.string() + ": not a complete VTK Collection (.pvd) file");
    std::size_t pos = 0;
    while ((pos = text.find("<DataSet", pos)) != std::string::npos) {
      const std::size_t end = text.find('>', pos);
      if (end == std::string::npos) throw Error(s.path_.string() + ": unterminated DataSet");
      const std::string_view element(text.data() + pos, end - pos);
      const double t = parse_double(attribute(element, "timestep", s.path_), s.path_.string());
      const std::string part = find_attribute(element, "part").value_or("0");
      Entry e{t, static_cast<int>(parse_double(part, s.path_.string())),
              attribute(element, "file", s.path_)};
      if (e.time <= restart_time) s.entries_.push_back(std::move(e));
      pos = end;
    }
  }
  s.rewrite();
  return s;
}

void PvdSeries::add(double time, const std::filesystem::path& file, int part) {
  std::filesystem::path rel = file;
  if (file.is_absolute()) rel = file.lexically_relative(path_.parent_path());
  Entry e{time, part, rel.generic_string()};
  const auto same = std::find_if(entries_.begin(), entries_.end(),
                                 [&](const Entry& x) { return x.time == time && x.part == part; });
  if (same != entries_.end())
    *same = std::move(e);
  else
    entries_.push_back(std::move(e));
  rewrite();
}

void PvdSeries::rewrite() const {
  std::string xml =
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"";
  xml += vtk_detail::byte_order();
  xml += "\">\n  <Collection>\n";
  for (const Entry& e : entries_) {
    xml += "    <DataSet timestep=\"";
    append_number(xml, e.time);
    xml += "\" group=\"\" part=\"" + std::to_string(e.part) + "\" file=\"" +
           vtk_detail::xml_escape(e.file) + "\"/>\n";
  }
  xml += "  </Collection>\n</VTKFile>\n";
  write_file_atomically(path_, xml);
}

}  // namespace ibdem::io
