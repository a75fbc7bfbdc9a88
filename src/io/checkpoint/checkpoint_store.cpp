#include "io/checkpoint/checkpoint_store.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "io/checkpoint/archive.hpp"

namespace ibdem::io {

namespace fs = std::filesystem;

CheckpointStore::CheckpointStore(fs::path out) : root_(std::move(out) / "checkpoints") {}

std::string CheckpointStore::folder_name(double time) {
  if (!std::isfinite(time) || time < 0.0)
    throw Error("checkpoint time must be finite and >= 0, got " + std::to_string(time));
  char buf[64];
  std::snprintf(buf, sizeof buf, "t%015.9f", time);
  return buf;
}

fs::path CheckpointStore::prepare(double time) const {
  const fs::path dir = root_ / folder_name(time);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw Error("cannot create " + dir.string() + ": " + ec.message());
  return dir / "state.bin";
}

void CheckpointStore::commit(const fs::path& state_file, int keep) const {
  if (!fs::is_regular_file(state_file))
    throw Error("checkpoint " + state_file.string() + " does not exist; commit it first");
  const std::string name = state_file.parent_path().filename().string();
  write_file_atomically(root_ / "latest", name + "\n");
  if (keep <= 0) return;
  // Only folders older than this one are pruned: newer ones (left by a run that was restarted
  // from an earlier checkpoint) are kept, and are overwritten when the run reaches them again.
  std::vector<fs::path> older;
  for (const fs::path& dir : list())
    if (dir.filename().string() < name) older.push_back(dir);
  const std::size_t keep_older = static_cast<std::size_t>(keep - 1);
  for (std::size_t i = 0; i + keep_older < older.size(); ++i) {
    std::error_code ec;
    fs::remove_all(older[i], ec);  // best effort: a left-over old checkpoint is harmless
  }
}

std::optional<fs::path> CheckpointStore::latest() const {
  std::ifstream in(root_ / "latest");
  if (!in) return std::nullopt;
  std::string name;
  std::getline(in, name);
  if (name.empty() || name.find('/') != std::string::npos || name == "." || name == "..")
    throw Error((root_ / "latest").string() + ": malformed (names '" + name + "')");
  const fs::path state = root_ / name / "state.bin";
  if (!fs::is_regular_file(state))
    throw Error((root_ / "latest").string() + " names " + state.string() + ", which is missing");
  return state;
}

std::vector<fs::path> CheckpointStore::list() const {
  std::vector<fs::path> dirs;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(root_, ec))
    if (e.is_directory() && fs::is_regular_file(e.path() / "state.bin")) dirs.push_back(e.path());
  std::sort(dirs.begin(), dirs.end());
  return dirs;
}

std::optional<fs::path> CheckpointStore::newest_valid() const {
  const std::vector<fs::path> all = list();
  for (auto it = all.rbegin(); it != all.rend(); ++it) {
    try {
      (void)ArchiveReader(*it / "state.bin");
      return *it / "state.bin";
    } catch (const Error&) {
      // damaged: try the next older one
    }
  }
  return std::nullopt;
}

fs::path CheckpointStore::resolve_restart(const fs::path& dir) {
  if (fs::is_regular_file(dir)) return dir;
  if (fs::is_regular_file(dir / "state.bin")) return dir / "state.bin";
  if (fs::is_regular_file(dir / "latest")) {
    CheckpointStore s(dir.parent_path());
    s.root_ = dir;
    return *s.latest();
  }
  const CheckpointStore store(dir);
  if (const auto l = store.latest()) return *l;
  // No `latest` yet (killed right after the first state.bin was renamed into place): a
  // state.bin only ever appears complete, so the newest folder holding one is safe to use.
  if (const auto all = store.list(); !all.empty()) return all.back() / "state.bin";
  throw Error(dir.string() +
              ": no checkpoint found (expected DIR/checkpoints/latest, DIR/latest or "
              "DIR/state.bin)");
}

}  // namespace ibdem::io
