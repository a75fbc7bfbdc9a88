#pragma once
// PvdSeries: a ParaView collection file (.pvd: time -> data file) rewritten atomically after each
// new entry, and reloadable on restart (entries later than the restart time are dropped).
#include <filesystem>
#include <string>
#include <vector>

namespace ibdem::io {

class PvdSeries {
 public:
  struct Entry {
    double time;       ///< s
    int part;          ///< block index within one time (0 unless several files per time)
    std::string file;  ///< relative to the .pvd's folder, '/'-separated
  };

  /// A new, empty series at `pvd_path` (the file is written, empty, at once).
  explicit PvdSeries(std::filesystem::path pvd_path);

  /// Reload an existing series for a restart at `restart_time`: entries with time > restart_time
  /// are dropped and the file is rewritten. A missing file gives an empty series; a file that is
  /// not a collection written by PvdSeries throws ibdem::Error.
  static PvdSeries reload(std::filesystem::path pvd_path, double restart_time);

  /// Record `file` (relative to the .pvd's folder, or absolute under it) at `time` and rewrite
  /// the .pvd atomically. An entry with the same time and part is replaced.
  void add(double time, const std::filesystem::path& file, int part = 0);

  const std::vector<Entry>& entries() const { return entries_; }
  const std::filesystem::path& path() const { return path_; }

 private:
  PvdSeries() = default;
  void rewrite() const;
  std::filesystem::path path_;
  std::vector<Entry> entries_;
};

}  // namespace ibdem::io
