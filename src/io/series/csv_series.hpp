#pragma once
// CsvSeries: a CSV table with a fixed header whose first column is the time (s); rows are appended
// and flushed one at a time (series.csv, exits.csv). On restart, rows later than the restart time
// (and a last row cut short by a crash) are dropped by an atomic rewrite. Numbers are printed as
// the shortest text that reads back to the same double (std::to_chars).
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <span>
#include <string>
#include <variant>
#include <vector>

namespace ibdem::io {

class CsvSeries {
 public:
  /// One cell: a real, a signed or an unsigned count.
  using Value = std::variant<double, std::int64_t, std::uint64_t>;

  /// Start a new table at `path` (an existing file is replaced) with these column names; the
  /// first must be "time". Names must not contain ',', '"' or a newline.
  CsvSeries(std::filesystem::path path, std::vector<std::string> header);

  /// Reopen the table of a run restarted at `restart_time`: keeps the rows with
  /// time <= restart_time (up to the first later one) and drops the rest and any incomplete
  /// row, by an atomic rewrite; then appends.
  /// A missing file starts a new table; a different header throws ibdem::Error.
  static CsvSeries reopen(std::filesystem::path path, std::vector<std::string> header,
                          double restart_time);

  /// The same, keeping the first `rows` complete rows (the count rows() gave when the
  /// checkpoint was written): exact even where row times are not (event tables such as
  /// exits.csv, whose times come from sub-steps). Throws if the file holds fewer rows.
  static CsvSeries reopen_rows(std::filesystem::path path, std::vector<std::string> header,
                               std::uint64_t rows);

  /// Number of data rows in the file (kept on reopen plus appended since).
  std::uint64_t rows() const { return rows_; }

  /// Append one row (as many values as header columns) and flush it to the file.
  void append(std::span<const Value> row);
  void append(std::initializer_list<Value> row) { append(std::span(row.begin(), row.size())); }

  const std::vector<std::string>& header() const { return header_; }
  const std::filesystem::path& path() const { return path_; }

 private:
  CsvSeries(std::filesystem::path path, std::vector<std::string> header, int);
  /// Rewrite the file keeping rows while keep(time, index) holds; sets rows_.
  template <class Keep>
  void truncate(Keep keep);
  void open_for_append();
  std::filesystem::path path_;
  std::vector<std::string> header_;
  std::ofstream out_;
  std::uint64_t rows_ = 0;
};

}  // namespace ibdem::io
