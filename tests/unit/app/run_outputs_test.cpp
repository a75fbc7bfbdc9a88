// RunOutputs alone, on a state made by hand (no time loop): two grains at rest in the paper's
// elbow, one in the horizontal analysis region. Oracles: the series row's counts, region means
// and counters are the snapshot's (exact); one dump frame with both grains; wall_wear.csv with
// one row per wall element whose areas tile the wall, pi D L (to 1e-9 relative: the elements'
// areas are exact); exits.csv gains one row per exit; a restart at t cuts later rows.
#include "app/run_outputs.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "../io/temp_dir.hpp"
#include "core/constants.hpp"

namespace ibdem::app {
namespace {

std::vector<std::string> lines(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::vector<std::string> out;
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string c; std::getline(ss, c, ',');) out.push_back(c);
  return out;
}

TEST(RunOutputs, WritesWhatTheSnapshotHolds) {
  io::test::TempDir dir;
  io::Case c;  // the paper's elbow, DEM alone
  c.output.vtk = false;
  const geometry::PipePath pipe(c.pipe);
  dem::DemSystem dem(c.particles, c.wall, c.contact, c.dem, pipe);
  dem.add_grain({{0.05, 0.0, 0.0}, {0.01, 0.0, 0.0}, {}, 0.0, 0.0, 1});  // horizontal region
  dem.add_grain({{0.02, 0.0, 0.0}, {}, {}, 0.0, 0.0, 2});
  dem::WallWear wear(pipe);
  RunOutputs out(c, dir.path());
  std::filesystem::create_directories(dir / "dump");
  out.open(false, 0.0, 0);
  RunOutputs::Snapshot s{0.25, 250, dem, nullptr, 3, 1, nullptr, nullptr, {}, &wear};
  out.write(s);

  const auto series = lines(dir / "series.csv");
  ASSERT_EQ(series.size(), 2u);
  const auto head = cells(series[0]), row = cells(series[1]);
  auto col = [&](const std::string& name) {
    for (std::size_t k = 0; k < head.size(); ++k)
      if (head[k] == name) return row.at(k);
    ADD_FAILURE() << "no column " << name;
    return std::string();
  };
  EXPECT_EQ(col("time"), "0.25");
  EXPECT_EQ(col("grains"), "2");
  EXPECT_EQ(col("exited_outlet"), "3");
  EXPECT_EQ(col("exited_inlet"), "1");
  EXPECT_EQ(col("grains_horizontal"), "1");
  EXPECT_DOUBLE_EQ(std::stod(col("mean_speed_horizontal")), 0.01);
  EXPECT_EQ(col("pressure_drop"), "nan");  // no fluid

  const auto dump = lines(dir / "dump" / "particles.250.txt");
  ASSERT_GE(dump.size(), 9u);
  EXPECT_EQ(dump[3], "2");  // ITEM: NUMBER OF ATOMS, then the count

  const auto wear_rows = lines(dir / "wall_wear.csv");
  ASSERT_EQ(wear_rows.size(), 1 + wear.size());
  double area = 0.0;
  for (std::size_t k = 1; k < wear_rows.size(); ++k) area += std::stod(cells(wear_rows[k])[6]);
  EXPECT_NEAR(area, kPi * c.pipe.diameter * pipe.length(), 1e-9 * area);

  std::vector<dem::ExitRecord> exits(2);
  exits[0].time = 0.1;
  exits[1].time = 0.3;
  out.append_exits(exits);
  EXPECT_EQ(lines(dir / "exits.csv").size(), 3u);

  // A restart at t = 0.25 keeps the rows up to it and the one exit the checkpoint counted.
  s.time = 0.5;
  s.step = 500;
  out.write(s);
  RunOutputs again(c, dir.path());
  again.open(true, 0.25, 1);
  EXPECT_EQ(lines(dir / "series.csv").size(), 2u);
  EXPECT_EQ(lines(dir / "exits.csv").size(), 2u);
}

}  // namespace
}  // namespace ibdem::app
