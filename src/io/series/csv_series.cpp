#include "io/series/csv_series.hpp"

#include <sstream>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "io/column.hpp"

namespace ibdem::io {

namespace {

std::string header_line(const std::vector<std::string>& header, const std::filesystem::path& p) {
  if (header.empty() || header.front() != "time")
    throw Error(p.string() + ": the first CSV column must be 'time'");
  std::string line;
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (header[i].empty() || header[i].find_first_of(",\"\r\n") != std::string::npos)
      throw Error(p.string() + ": bad CSV column name '" + header[i] + "'");
    if (i > 0) line += ',';
    line += header[i];
  }
  return line + '\n';
}

}  // namespace

CsvSeries::CsvSeries(std::filesystem::path path, std::vector<std::string> header, int)
    : path_(std::move(path)), header_(std::move(header)) {}

CsvSeries::CsvSeries(std::filesystem::path path, std::vector<std::string> header)
    : CsvSeries(std::move(path), std::move(header), 0) {
  write_file_atomically(path_, header_line(header_, path_));
  open_for_append();
}

template <class Keep>
void CsvSeries::truncate(Keep keep) {
  const std::string head = header_line(header_, path_);
  std::ifstream in(path_, std::ios::binary);
  std::string kept = head;
  rows_ = 0;
  if (in) {
    std::stringstream buf;
    buf << in.rdbuf();
    const std::string text = buf.str();
    if (text.compare(0, head.size(), head) != 0)
      throw Error(path_.string() + ": existing CSV header differs from the expected '" +
                  head.substr(0, head.size() - 1) + "'");
    std::size_t pos = head.size();
    while (pos < text.size()) {
      const std::size_t end = text.find('\n', pos);
      if (end == std::string::npos) break;  // a row cut short by a crash
      const std::string_view row(text.data() + pos, end - pos);
      std::size_t fields = 1;
      for (const char c : row) fields += c == ',';
      if (fields == header_.size()) {
        const double t = parse_double(row.substr(0, row.find(',')), path_.string());
        if (!keep(t, rows_)) break;
        kept.append(row);
        kept += '\n';
        ++rows_;
      }
      pos = end + 1;
    }
  }
  write_file_atomically(path_, kept);
}

CsvSeries CsvSeries::reopen(std::filesystem::path path, std::vector<std::string> header,
                            double restart_time) {
  CsvSeries s(std::move(path), std::move(header), 0);
  s.truncate([&](double t, std::uint64_t) { return t <= restart_time; });
  s.open_for_append();
  return s;
}

CsvSeries CsvSeries::reopen_rows(std::filesystem::path path, std::vector<std::string> header,
                                 std::uint64_t rows) {
  CsvSeries s(std::move(path), std::move(header), 0);
  s.truncate([&](double, std::uint64_t index) { return index < rows; });
  if (s.rows_ != rows)
    throw Error(s.path_.string() + ": holds " + std::to_string(s.rows_) +
                " complete rows, the checkpoint expects " + std::to_string(rows));
  s.open_for_append();
  return s;
}

void CsvSeries::open_for_append() {
  out_.open(path_, std::ios::out | std::ios::app | std::ios::binary);
  if (!out_) throw Error("cannot open " + path_.string() + " for appending");
}

void CsvSeries::append(std::span<const Value> row) {
  if (row.size() != header_.size())
    throw Error(path_.string() + ": CSV row has " + std::to_string(row.size()) +
                " values, expected " + std::to_string(header_.size()));
  std::string line;
  for (std::size_t i = 0; i < row.size(); ++i) {
    if (i > 0) line += ',';
    std::visit([&](auto v) { append_number(line, v); }, row[i]);
  }
  line += '\n';
  out_.write(line.data(), static_cast<std::streamsize>(line.size()));
  out_.flush();
  if (!out_) throw Error("write failed: " + path_.string());
  ++rows_;
}

}  // namespace ibdem::io
