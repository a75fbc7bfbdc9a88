#pragma once
// RunFolder: an output folder claimed by one run for its whole life. The claim is an advisory
// lock (flock) on <out>/ibdem.lock, which the kernel releases when the process ends however it
// ends (exit, crash, SIGKILL), so a second `ibdem run` or `--restart` on the same folder refuses
// while the first lives and goes ahead after it. The lock file holds the owner's pid (for the
// message only; the lock, not the pid, decides).
//
// A fresh run (no --restart) takes a folder that does not exist, is empty, or (with --overwrite)
// holds anything: then its old checkpoints are removed, so that no later --restart can continue
// from a state of the run it replaced. Without --overwrite a folder holding checkpoints is
// refused with the --restart hint; a folder of a run killed before its first checkpoint (its
// provenance.json, no checkpoints) is taken afresh; any other non-empty folder is refused as not
// an ibdem run. Refusals leave the folder exactly as they found it.
#include <filesystem>

namespace ibdem::app {

class RunFolder {
 public:
  enum class Mode { fresh, overwrite, restart };
  /// Claim `dir` (created for a fresh run). Throws BusyError if another run holds it,
  /// InputError("--out" / "--restart", dir, rule) if the mode does not allow its contents.
  RunFolder(std::filesystem::path dir, Mode mode);
  ~RunFolder();  // releases the lock (the file stays: removing it could race a new claimant)
  RunFolder(const RunFolder&) = delete;
  RunFolder& operator=(const RunFolder&) = delete;

  const std::filesystem::path& path() const { return dir_; }
  /// Whether --overwrite removed an earlier run's checkpoints.
  bool removed_checkpoints() const { return removed_checkpoints_; }

  static constexpr const char* kLockName = "ibdem.lock";

 private:
  std::filesystem::path dir_;
  int fd_ = -1;
  bool removed_checkpoints_ = false;
};

}  // namespace ibdem::app
