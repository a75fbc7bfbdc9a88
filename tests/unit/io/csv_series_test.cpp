// CsvSeries. Oracle: the rows written — the file must read back as exactly the header and rows
// given (numbers compared as parsed doubles, exact because std::to_chars prints the shortest
// round-trip text), and a restart at time T must keep exactly the complete rows with time <= T.
#include "io/series/csv_series.hpp"

#include <gtest/gtest.h>

#include <charconv>
#include <fstream>
#include <sstream>

#include "core/error.hpp"
#include "temp_dir.hpp"

namespace ibdem::io {
namespace {

std::vector<std::string> lines_of(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

const std::vector<std::string> kHeader{"time", "grains", "exited", "kinetic_energy"};

TEST(CsvSeries, RowsRoundTripExactly) {
  test::TempDir dir;
  const auto p = dir / "series.csv";
  CsvSeries s(p, kHeader);
  const double e = 0.1 + 0.2;  // 0.30000000000000004: needs 17 digits
  s.append({0.05, std::int64_t{12}, std::uint64_t{3}, e});
  s.append({0.1, 13, std::size_t{4}, 1e-300});
  const auto lines = lines_of(p);  // read while the writer is open: rows are flushed
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0], "time,grains,exited,kinetic_energy");
  EXPECT_EQ(lines[1], "0.05,12,3,0.30000000000000004");
  const std::string last = lines[2].substr(lines[2].rfind(',') + 1);
  double back = 0;
  std::from_chars(last.data(), last.data() + last.size(), back);
  EXPECT_EQ(back, 1e-300);
  EXPECT_FALSE(dir.has_tmp_files());
}

TEST(CsvSeries, WrongRowLengthOrHeaderIsAnError) {
  test::TempDir dir;
  CsvSeries s(dir / "a.csv", kHeader);
  EXPECT_THROW(s.append({1.0, 2.0}), Error);
  EXPECT_THROW(CsvSeries(dir / "b.csv", {"grains", "time"}), Error);
  EXPECT_THROW(CsvSeries(dir / "c.csv", {"time", "a,b"}), Error);
}

TEST(CsvSeries, RestartDropsLaterAndIncompleteRows) {
  test::TempDir dir;
  const auto p = dir / "series.csv";
  {
    CsvSeries s(p, kHeader);
    for (int i = 1; i <= 6; ++i) s.append({0.1 * i, i, std::uint64_t{0}, 0.5 * i});
  }
  {  // a crash in the middle of a row leaves a line without its newline
    std::ofstream out(p, std::ios::app);
    out << "0.7000000000000001,7,0";
  }
  const double restart = 0.1 * 3;  // the exact time the run wrote for row 3
  CsvSeries s = CsvSeries::reopen(p, kHeader, restart);
  s.append({0.4, 99, std::uint64_t{1}, 2.0});
  const auto lines = lines_of(p);
  ASSERT_EQ(lines.size(), 5u);  // header + rows 1..3 + the new row
  EXPECT_EQ(lines[3].substr(0, lines[3].find(',')), "0.30000000000000004");
  EXPECT_EQ(lines[4], "0.4,99,1,2");
  EXPECT_FALSE(dir.has_tmp_files());
}

TEST(CsvSeries, ReopenByRowCountKeepsExactlyThoseRows) {
  test::TempDir dir;
  const auto p = dir / "exits.csv";
  std::uint64_t rows_at_checkpoint = 0;
  {
    CsvSeries s(p, kHeader);
    for (int i = 0; i < 3; ++i) s.append({1.0, i, std::uint64_t{0}, 0.0});  // equal times
    rows_at_checkpoint = s.rows();
    s.append({1.0, 3, std::uint64_t{0}, 0.0});  // after the checkpoint, same time
  }
  EXPECT_EQ(rows_at_checkpoint, 3u);
  CsvSeries s = CsvSeries::reopen_rows(p, kHeader, rows_at_checkpoint);
  EXPECT_EQ(s.rows(), 3u);
  s.append({2.0, 9, std::uint64_t{0}, 0.0});
  EXPECT_EQ(s.rows(), 4u);
  const auto lines = lines_of(p);
  ASSERT_EQ(lines.size(), 5u);
  EXPECT_EQ(lines[3], "1,2,0,0");
  EXPECT_EQ(lines[4], "2,9,0,0");
  EXPECT_THROW(CsvSeries::reopen_rows(p, kHeader, 5), Error);  // fewer rows than recorded
}

TEST(CsvSeries, ReopenChecksHeaderAndStartsMissingFile) {
  test::TempDir dir;
  const auto p = dir / "exits.csv";
  { CsvSeries s(p, kHeader); }
  EXPECT_THROW(CsvSeries::reopen(p, {"time", "other"}, 1.0), Error);
  CsvSeries fresh = CsvSeries::reopen(dir / "new.csv", kHeader, 1.0);
  EXPECT_EQ(lines_of(dir / "new.csv").size(), 1u);
}

}  // namespace
}  // namespace ibdem::io
