// Replays the argument vectors the command-line fuzzer found (fuzz/cli_regressions/) and its
// seeds (fuzz/cli_seeds/) through the fuzzing step itself (fuzz/command_line_harness.hpp): each
// must parse or be refused with an exit code, and its overrides be read or rejected with an
// ibdem::Error. Oracle: the harness's invariants; the sanitizers of the fuzz build catch what
// this Release replay cannot.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "../../../fuzz/command_line_harness.hpp"

namespace ibdem::app {
namespace {

TEST(CommandLineFuzzRegressions, EveryStoredInputParsesOrIsRefused) {
  int replayed = 0;
  for (const char* dir : {"/fuzz/cli_regressions", "/fuzz/cli_seeds"}) {
    for (const auto& f : std::filesystem::directory_iterator(std::string(IBDEM_SOURCE_DIR) + dir)) {
      if (f.path().filename() == "README.md") continue;
      std::ifstream in(f.path(), std::ios::binary);
      std::stringstream ss;
      ss << in.rdbuf();
      SCOPED_TRACE(f.path().string());
      fuzz::fuzz_command_line(ss.str());
      ++replayed;
    }
  }
  EXPECT_GE(replayed, 5);
}

// The grammar's refusals: each is a parse that ends the program with kExitInput, not a crash.
TEST(CommandLine, MalformedCommandLinesAreRefusedWithTheInputExitCode) {
  const std::vector<std::vector<const char*>> bad = {
      {"ibdem"},
      {"ibdem", "frobnicate"},
      {"ibdem", "run"},
      {"ibdem", "run", "/nonexistent/case.toml"},
      {"ibdem", "run", IBDEM_SOURCE_DIR "/cases/elbow_dem.toml", "--threads", "-3"},
      {"ibdem", "run", IBDEM_SOURCE_DIR "/cases/elbow_dem.toml", "--threads", "0"},
      {"ibdem", "run", IBDEM_SOURCE_DIR "/cases/elbow_dem.toml", "--threads", "two"},
      {"ibdem", "run", IBDEM_SOURCE_DIR "/cases/elbow_dem.toml", "--restart-from-last-valid"},
      {"ibdem", "run", IBDEM_SOURCE_DIR "/cases/elbow_dem.toml", "--overwrite", "--restart", "x"},
      {"ibdem", "check"},
  };
  for (const auto& argv : bad) {
    std::ostringstream out, err;
    const auto r = parse_command_line(static_cast<int>(argv.size()), argv.data(), out, err);
    ASSERT_TRUE(std::holds_alternative<int>(r)) << argv.back();
    EXPECT_EQ(std::get<int>(r), 2) << argv.back() << ": " << err.str();
  }
  std::ostringstream out, err;
  const std::vector<const char*> help = {"ibdem", "--help"};
  const auto r = parse_command_line(2, help.data(), out, err);
  ASSERT_TRUE(std::holds_alternative<int>(r));
  EXPECT_EQ(std::get<int>(r), 0);
  EXPECT_NE(out.str().find("run"), std::string::npos);
}

TEST(CommandLine, RunOptionsAreParsed) {
  const std::vector<const char*> argv = {
      "ibdem",      "run",   IBDEM_SOURCE_DIR "/cases/elbow_dem.toml",
      "--out",      "o",     "--set",
      "time.end=1", "--set", "insertion.rate=2",
      "--threads",  "3",     "--overwrite"};
  std::ostringstream out, err;
  const auto r = parse_command_line(static_cast<int>(argv.size()), argv.data(), out, err);
  ASSERT_TRUE(std::holds_alternative<Invocation>(r)) << err.str();
  const Invocation& inv = std::get<Invocation>(r);
  EXPECT_EQ(inv.command, Invocation::Command::run);
  EXPECT_EQ(inv.run.out_dir, "o");
  EXPECT_EQ(inv.run.overrides, (std::vector<std::string>{"time.end=1", "insertion.rate=2"}));
  EXPECT_EQ(inv.run.threads, 3);
  EXPECT_TRUE(inv.run.overwrite);
  EXPECT_FALSE(inv.run.restart_from_last_valid);
  EXPECT_NE(inv.run.command_line.find("--overwrite"), std::string::npos);
}

}  // namespace
}  // namespace ibdem::app
