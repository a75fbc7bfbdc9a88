#pragma once
// AtomicFile: every output is written to "<name>.tmp" and renamed over "<name>" on commit(),
// so a crash (even SIGKILL) never leaves a half-written file under the final name.
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

namespace ibdem {

class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path path, bool binary = false);
  ~AtomicFile();  // an uncommitted file is removed
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ofstream& stream() { return out_; }
  /// Flush, close and rename to the final name; throws ibdem::Error on failure.
  void commit();

 private:
  std::filesystem::path path_, tmp_;
  std::ofstream out_;
  bool committed_ = false;
};

/// Write a whole file atomically.
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

}  // namespace ibdem
