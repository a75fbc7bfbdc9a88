#pragma once
// CheckpointStore: the checkpoint folder layout of an output folder,
//   <out>/checkpoints/<time>/state.bin   one complete archive per checkpoint time
//   <out>/checkpoints/latest             text: the folder name of the newest complete one
// `latest` is written (atomically) only after state.bin has been committed, so after a crash at
// any instant, even SIGKILL, it names a complete checkpoint.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace ibdem::io {

class CheckpointStore {
 public:
  /// The store of output folder `out` (nothing is created yet).
  explicit CheckpointStore(std::filesystem::path out);

  /// The folder name for a checkpoint at `time` s: "t" + zero-padded fixed-point seconds with
  /// 9 decimals ("t00012.345000000"), so folders sort by time.
  static std::string folder_name(double time);

  /// Create <out>/checkpoints/<time>/ and return the path its state.bin must be written to.
  std::filesystem::path prepare(double time) const;

  /// Record the checkpoint whose state.bin is `state_file` (from prepare(), already committed)
  /// as the latest; then, if keep > 0, delete older checkpoint folders so that `keep` remain up
  /// to and including this one (folders newer than this one are left alone).
  void commit(const std::filesystem::path& state_file, int keep = 0) const;

  /// The state.bin named by <out>/checkpoints/latest, if any.
  std::optional<std::filesystem::path> latest() const;

  /// The complete checkpoint folders (with a state.bin), oldest first.
  std::vector<std::filesystem::path> list() const;

  /// The newest checkpoint whose state.bin reads back whole (magic, size, checksum), if any.
  std::optional<std::filesystem::path> newest_valid() const;

  /// Resolve a `--restart DIR` argument to a state.bin: DIR may be an output folder, its
  /// checkpoints/ folder, one checkpoint folder, or a state.bin itself. An output folder without
  /// `latest` falls back to its newest checkpoint folder. Throws ibdem::Error if none is found.
  static std::filesystem::path resolve_restart(const std::filesystem::path& dir);

  const std::filesystem::path& root() const { return root_; }

 private:
  std::filesystem::path root_;  // <out>/checkpoints
};

}  // namespace ibdem::io
