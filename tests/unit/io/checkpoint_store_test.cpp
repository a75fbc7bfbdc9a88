// CheckpointStore. Oracle: the layout contract in io/checkpoint/checkpoint_store.hpp — `latest`
// names the last committed checkpoint; a checkpoint written but never committed (the run killed
// between state.bin and `latest`) is not chosen; --restart accepts each documented form.
#include "io/checkpoint/checkpoint_store.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "io/checkpoint/archive.hpp"
#include "temp_dir.hpp"

namespace ibdem::io {
namespace {

std::filesystem::path write_checkpoint(const CheckpointStore& store, double t) {
  const auto file = store.prepare(t);
  ArchiveWriter w(file, "case");
  w.write_value("time", t);
  w.commit();
  return file;
}

TEST(CheckpointStore, LatestNamesTheLastCommittedOne) {
  test::TempDir dir;
  const CheckpointStore store(dir.path());
  EXPECT_FALSE(store.latest().has_value());
  EXPECT_THROW(CheckpointStore::resolve_restart(dir.path()), Error);

  store.commit(write_checkpoint(store, 0.5));
  const auto second = write_checkpoint(store, 1.0);
  store.commit(second);
  write_checkpoint(store, 1.5);  // killed before commit(): `latest` still names 1.0
  ASSERT_TRUE(store.latest().has_value());
  EXPECT_EQ(*store.latest(), second);
  EXPECT_EQ(ArchiveReader(*store.latest()).read_value<double>("time"), 1.0);

  EXPECT_EQ(CheckpointStore::resolve_restart(dir.path()), second);
  EXPECT_EQ(CheckpointStore::resolve_restart(dir / "checkpoints"), second);
  EXPECT_EQ(CheckpointStore::resolve_restart(second.parent_path()), second);
  EXPECT_EQ(CheckpointStore::resolve_restart(second), second);
  EXPECT_FALSE(dir.has_tmp_files());
}

TEST(CheckpointStore, FolderNamesSortByTimeAndKeepPrunes) {
  EXPECT_EQ(CheckpointStore::folder_name(12.345), "t00012.345000000");
  EXPECT_LT(CheckpointStore::folder_name(9.5), CheckpointStore::folder_name(10.0));
  EXPECT_THROW(CheckpointStore::folder_name(-1.0), Error);
  test::TempDir dir;
  const CheckpointStore store(dir.path());
  for (int i = 1; i <= 4; ++i) store.commit(write_checkpoint(store, 0.25 * i), 2);
  const auto kept = store.list();
  ASSERT_EQ(kept.size(), 2u);
  EXPECT_EQ(kept[0].filename(), CheckpointStore::folder_name(0.75));
  EXPECT_EQ(kept[1].filename(), CheckpointStore::folder_name(1.0));
  // Restarted from 0.75 and checkpointing at 0.8: 1.0 (newer) stays, 0.75 and 0.8 remain.
  store.commit(write_checkpoint(store, 0.8), 2);
  const auto after = store.list();
  ASSERT_EQ(after.size(), 3u);
  EXPECT_EQ(after[0].filename(), CheckpointStore::folder_name(0.75));
  EXPECT_EQ(after[1].filename(), CheckpointStore::folder_name(0.8));
  EXPECT_EQ(after[2].filename(), CheckpointStore::folder_name(1.0));
  EXPECT_EQ(store.latest()->parent_path().filename(), CheckpointStore::folder_name(0.8));
}

TEST(CheckpointStore, RestartWithoutLatestUsesNewestCompleteFolder) {
  test::TempDir dir;
  const CheckpointStore store(dir.path());
  write_checkpoint(store, 0.5);
  const auto newest = write_checkpoint(store, 1.0);  // killed before the first commit()
  std::filesystem::create_directories(dir / "checkpoints" / CheckpointStore::folder_name(2.0));
  EXPECT_FALSE(store.latest().has_value());
  EXPECT_EQ(CheckpointStore::resolve_restart(dir.path()), newest);  // the empty 2.0 folder: no
}

TEST(CheckpointStore, LatestNamingAMissingFolderIsAnError) {
  test::TempDir dir;
  const CheckpointStore store(dir.path());
  const auto file = write_checkpoint(store, 2.0);
  store.commit(file);
  std::filesystem::remove_all(file.parent_path());
  EXPECT_THROW(store.latest(), Error);
}

}  // namespace
}  // namespace ibdem::io
