#pragma once
// The sub-commands of the `ibdem` program, callable from tests as plain functions.
#include <iosfwd>
#include <string>
#include <vector>

namespace ibdem::app {

struct RunOptions {
  std::string case_path;
  std::string out_dir;                   // empty: runs/<case file stem>
  std::vector<std::string> overrides;    // key=value
  std::string restart_dir;               // empty: a fresh run
  int threads = 0;                       // 0: OpenMP's default
  bool overwrite = false;                // a fresh run may write into a non-empty folder
  bool restart_from_last_valid = false;  // --restart: past an unreadable latest checkpoint
  std::string command_line;              // as given, for provenance.json
};

/// `ibdem run`: returns the process exit code.
int run_command(const RunOptions& options);
/// `ibdem check`: validate and print derived numbers.
int check_file_command(const std::string& case_path, const std::vector<std::string>& overrides,
                       std::ostream& out);
/// `ibdem report RUN`: RUN/report.html (or `out`) by the Python package (python3 -m ibdem
/// report); returns its exit status (kExitError if it cannot be started).
int report_command(const std::string& run_dir, const std::string& out, bool analyze);
/// `ibdem show-config`: the resolved case as TOML, or (doc) the case-file reference.
int show_config_command(const std::string& case_path, const std::vector<std::string>& overrides,
                        bool doc, std::ostream& out);

}  // namespace ibdem::app
