#pragma once
// TempDir: a fresh, empty folder per test under the system temporary directory, removed at the end;
// has_tmp_files() finds any "*.tmp" left behind by an AtomicFile (there must be none).
#include <gtest/gtest.h>

#include <unistd.h>
#include <cstdlib>
#include <filesystem>
#include <string>

namespace ibdem::io::test {

class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ =
        std::filesystem::temp_directory_path() / ("ibdem_io_" + std::to_string(::getpid()) + "_" +
                                                  info->test_suite_name() + "_" + info->name());
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    // Kept after a failure, or always with IBDEM_KEEP_TEST_DIRS set, for inspection.
    if (!::testing::Test::HasFailure() && std::getenv("IBDEM_KEEP_TEST_DIRS") == nullptr)
      std::filesystem::remove_all(path_, ec);
  }
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

  bool has_tmp_files() const {
    for (const auto& e : std::filesystem::recursive_directory_iterator(path_))
      if (e.path().extension() == ".tmp") return true;
    return false;
  }

 private:
  std::filesystem::path path_;
};

}  // namespace ibdem::io::test
