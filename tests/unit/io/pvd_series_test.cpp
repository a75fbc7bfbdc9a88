// PvdSeries. Oracle: the entries added — the .pvd must list them in order with exact times
// (shortest round-trip text), and a reload for a restart at T must keep exactly those with
// time <= T. The file is also opened by VTK in vtk_reader_test.cpp.
#include "io/vtk/pvd_series.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "core/error.hpp"
#include "temp_dir.hpp"

namespace ibdem::io {
namespace {

TEST(PvdSeries, AddWritesEveryEntryAndReplacesSameTime) {
  test::TempDir dir;
  PvdSeries pvd(dir / "particles.pvd");
  pvd.add(0.1, "particles/particles.1.vtp");
  pvd.add(0.2, dir / "particles" / "particles.2.vtp");  // absolute: stored relative
  pvd.add(0.2, "particles/particles.2b.vtp");           // same time: replaced
  ASSERT_EQ(pvd.entries().size(), 2u);
  EXPECT_EQ(pvd.entries()[1].file, "particles/particles.2b.vtp");
  const PvdSeries back = PvdSeries::reload(dir / "particles.pvd", 1e9);
  ASSERT_EQ(back.entries().size(), 2u);
  EXPECT_EQ(back.entries()[0].time, 0.1);
  EXPECT_EQ(back.entries()[0].file, "particles/particles.1.vtp");
  EXPECT_EQ(back.entries()[1].time, 0.2);
  EXPECT_FALSE(dir.has_tmp_files());
}

TEST(PvdSeries, ReloadDropsEntriesAfterRestartTime) {
  test::TempDir dir;
  const auto p = dir / "fluid.pvd";
  {
    PvdSeries pvd(p);
    for (int i = 1; i <= 5; ++i) pvd.add(0.1 * i, "fluid/f&" + std::to_string(i) + ".vti");
  }
  PvdSeries pvd = PvdSeries::reload(p, 0.1 * 3);
  ASSERT_EQ(pvd.entries().size(), 3u);
  EXPECT_EQ(pvd.entries()[2].time, 0.1 * 3);
  EXPECT_EQ(pvd.entries()[2].file, "fluid/f&3.vti");  // escaped and unescaped
  pvd.add(0.4, "fluid/f4.vti");
  EXPECT_EQ(PvdSeries::reload(p, 1.0).entries().size(), 4u);
}

TEST(PvdSeries, ReloadOfMissingFileIsEmptyAndOfGarbageIsAnError) {
  test::TempDir dir;
  EXPECT_TRUE(PvdSeries::reload(dir / "none.pvd", 1.0).entries().empty());
  EXPECT_TRUE(std::filesystem::exists(dir / "none.pvd"));
  {
    std::ofstream out(dir / "bad.pvd");
    out << "<VTKFile type=\"Collection\"><Collection><DataSet timestep=\"x\" file=\"a\"/>";
  }
  EXPECT_THROW(PvdSeries::reload(dir / "bad.pvd", 1.0), Error);
}

}  // namespace
}  // namespace ibdem::io
