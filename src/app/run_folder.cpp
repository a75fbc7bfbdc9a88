#include "app/run_folder.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

#include "core/error.hpp"
#include "io/checkpoint/checkpoint_store.hpp"

namespace ibdem::app {

namespace fs = std::filesystem;

namespace {

// The entries of dir other than the lock file.
bool holds_anything_but_the_lock(const fs::path& dir) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.path().filename() != RunFolder::kLockName) return true;
  return false;
}

std::string read_pid(int fd) {
  char buf[32] = {};
  const ssize_t n = pread(fd, buf, sizeof buf - 1, 0);
  std::string s = n > 0 ? std::string(buf, static_cast<std::size_t>(n)) : std::string();
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  return s.empty() ? "unknown" : s;
}

}  // namespace

RunFolder::RunFolder(fs::path dir, Mode mode) : dir_(std::move(dir)) {
  const char* key = mode == Mode::restart ? "--restart" : "--out";
  std::error_code ec;
  const bool existed = fs::exists(dir_, ec);
  if (existed && !fs::is_directory(dir_, ec))
    throw InputError(key, dir_.string(), "is a file, not a folder");
  if (!existed) {
    if (mode == Mode::restart)
      throw InputError(key, dir_.string(), "no such folder: nothing to continue");
    fs::create_directories(dir_, ec);
    if (ec) throw Error("cannot create the output folder " + dir_.string() + ": " + ec.message());
  }
  const fs::path lock = dir_ / kLockName;
  const bool lock_existed = fs::exists(lock, ec);
  fd_ = ::open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0)
    throw Error("cannot open the lock file " + lock.string() + ": " + std::strerror(errno));
  // Undo what this constructor created, so that a refusal leaves the folder as it was.
  auto refuse = [&](auto error) {
    ::close(fd_);
    fd_ = -1;
    std::error_code ignored;
    if (!lock_existed) fs::remove(lock, ignored);
    if (!existed) fs::remove(dir_, ignored);
    throw error;
  };
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const std::string pid = read_pid(fd_);
    const int err = errno;
    ::close(fd_);
    fd_ = -1;
    if (err == EWOULDBLOCK)
      throw BusyError("the output folder " + dir_.string() +
                      " is in use by another ibdem run (pid " + pid + ", " + lock.string() +
                      "); wait for it to end, stop it (Ctrl-C or kill: it writes a checkpoint), "
                      "or choose another --out");
    throw Error("cannot lock " + lock.string() + ": " + std::strerror(err));
  }
  const io::CheckpointStore store(dir_);
  const bool has_checkpoints = fs::exists(store.root(), ec);
  if (mode == Mode::fresh && has_checkpoints)
    refuse(InputError(key, dir_.string(),
                      "this folder already holds a run (it has checkpoints); continue it with "
                      "--restart " +
                          dir_.string() +
                          ", replace it with --overwrite, or choose another --out"));
  // A run that was killed before its first checkpoint left its provenance.json and no
  // checkpoint: nothing to continue, and its files are the program's own: a fresh run replaces
  // them (what `run it again after a crash` needs).
  const bool unfinished_start = fs::exists(dir_ / "provenance.json", ec) && !has_checkpoints;
  if (mode == Mode::fresh && !unfinished_start && holds_anything_but_the_lock(dir_))
    refuse(InputError(key, dir_.string(),
                      "this folder is not empty and holds no ibdem run; choose a new or empty "
                      "folder, or give --overwrite to write into it (files of the same names are "
                      "replaced)"));
  if (mode == Mode::overwrite && has_checkpoints) {
    fs::remove_all(store.root(), ec);
    if (ec)
      refuse(Error("cannot remove the old checkpoints " + store.root().string() + ": " +
                   ec.message()));
    removed_checkpoints_ = true;
  }
  // The owner's pid, for the message a second claimant prints.
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd_, 0) == 0) (void)!::pwrite(fd_, pid.data(), pid.size(), 0);
}

RunFolder::~RunFolder() {
  if (fd_ >= 0) ::close(fd_);  // closing releases the flock
}

}  // namespace ibdem::app
