#pragma once
// The `ibdem` command line: its grammar (parse_command_line) and the program around it
// (run_program: dispatch, and each error mapped to its exit code, app/exit_codes.hpp). main.cpp
// only calls run_program; the fuzzer (fuzz/) drives parse_command_line with arbitrary argument
// vectors.
#include <iosfwd>
#include <string>
#include <variant>
#include <vector>

#include "app/commands.hpp"

namespace ibdem::app {

struct Invocation {
  enum class Command { run, check, show_config, report };
  Command command = Command::check;
  RunOptions run;         // Command::run
  std::string case_path;  // check, show_config ("" for show-config: the defaults); report: RUN
  std::vector<std::string> overrides;  // check, show_config
  bool doc = false;                    // show-config --doc
  std::string report_out;              // report --out ("": RUN/report.html)
  bool analyze = false;                // report --analyze
};

/// Parse argv (argv[0] is the program). Returns the invocation, or the exit code when parsing
/// ends the program: --help and --version print on `out` and give 0; a malformed command line
/// prints CLI11's message on `err` and gives kExitInput.
std::variant<Invocation, int> parse_command_line(int argc, const char* const* argv,
                                                 std::ostream& out, std::ostream& err);

/// The whole program: parse, run the sub-command, and turn every escaping exception into one
/// line on stderr and its exit code.
int run_program(int argc, const char* const* argv);

}  // namespace ibdem::app
