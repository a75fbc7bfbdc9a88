#pragma once
// fuzz_command_line: one fuzzing step of the command line and its --set overrides, shared by the
// libFuzzer target (command_line_fuzz.cpp) and the regression test that replays what it found
// (tests/unit/app/command_line_fuzz_test.cpp). The input is the argument vector, one argument
// per line (argv[0] = "ibdem" is supplied). It is parsed by the program's own grammar
// (app/command_line.hpp); a parsed run/check/show-config then reads the built-in case (the
// defaults with coupling.mode = "none") with the parsed --set overrides, and goes through
// preflight and `ibdem check`'s report, exactly as the program would, but runs nothing.
// Any outcome but a parse, an ibdem::Error (or toml::parse_error) or a ResourceError is a bug:
// another exception, a crash, a sanitizer report.
#include <toml++/toml.h>

#include <sstream>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "app/check_command.hpp"
#include "app/command_line.hpp"
#include "app/preflight.hpp"
#include "core/error.hpp"
#include "io/config/case.hpp"

namespace ibdem::fuzz {

inline void fuzz_command_line(std::string_view text) {
  std::vector<std::string> args{"ibdem"};
  for (std::size_t pos = 0; pos < text.size() && args.size() < 64;) {
    auto end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    args.emplace_back(text.substr(pos, end - pos));
    pos = end + 1;
  }
  std::vector<const char*> argv;
  for (const auto& a : args) argv.push_back(a.c_str());
  std::ostringstream out, err;
  const auto parsed = app::parse_command_line(static_cast<int>(argv.size()), argv.data(), out, err);
  if (std::holds_alternative<int>(parsed)) return;
  const app::Invocation& inv = std::get<app::Invocation>(parsed);
  const std::vector<std::string>& overrides =
      inv.command == app::Invocation::Command::run ? inv.run.overrides : inv.overrides;
  try {
    const io::Case c = io::read_case("[coupling]\nmode = \"none\"\n", overrides);
    const app::PreflightReport pre = app::preflight(c);
    // `ibdem check`'s report builds the fluid mask: only for grids of modest size, so that a
    // run of the fuzzer stays fast.
    if (pre.estimate.box_cells < 2e5) {
      std::ostringstream sink;
      app::check_command(c, sink);
    }
  } catch (const ibdem::Error&) {
  } catch (const toml::parse_error&) {
  }
}

}  // namespace ibdem::fuzz
