// ibdem: the command-line program. Each sub-command is a function of the app library;
// this file only parses the command line (stable interface: scripts depend on it).
#include <CLI/CLI.hpp>
#include <iostream>

#include "app/commands.hpp"
#include "core/error.hpp"

int main(int argc, char** argv) {
  CLI::App app{"ibdem " IBDEM_VERSION
               " - resolved CFD-DEM of grains conveyed by water through pipes with bends"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string(IBDEM_VERSION));

  ibdem::app::RunOptions run;
  auto* run_cmd = app.add_subcommand("run", "Run a case");
  run_cmd->add_option("case", run.case_path, "Case file (TOML)")
      ->required()
      ->check(CLI::ExistingFile);
  run_cmd->add_option("--out", run.out_dir, "Output folder (default: runs/<case name>)");
  run_cmd->add_option("--set", run.overrides, "Override a case key: key=value (repeatable)");
  run_cmd->add_option("--restart", run.restart_dir,
                      "Continue the run in this output folder from its last complete checkpoint");
  run_cmd->add_option("--threads", run.threads, "OpenMP threads (default: OMP_NUM_THREADS or all)");

  std::string check_case;
  std::vector<std::string> check_overrides;
  auto* check_cmd = app.add_subcommand("check", "Validate a case and print its derived numbers");
  check_cmd->add_option("case", check_case, "Case file (TOML)")
      ->required()
      ->check(CLI::ExistingFile);
  check_cmd->add_option("--set", check_overrides, "Override a case key: key=value (repeatable)");

  std::string show_case;
  std::vector<std::string> show_overrides;
  bool show_doc = false;
  auto* show_cmd =
      app.add_subcommand("show-config", "Print the resolved case (every key, defaults filled)");
  show_cmd->add_option("case", show_case, "Case file (TOML); without it, the defaults");
  show_cmd->add_option("--set", show_overrides, "Override a case key: key=value (repeatable)");
  show_cmd->add_flag("--doc", show_doc, "Print the case-file reference (docs/case-file.md)");

  CLI11_PARSE(app, argc, argv);
  try {
    if (*run_cmd) return ibdem::app::run_command(run);
    if (*check_cmd) return ibdem::app::check_file_command(check_case, check_overrides, std::cout);
    if (*show_cmd)
      return ibdem::app::show_config_command(show_case, show_overrides, show_doc, std::cout);
  } catch (const ibdem::InputError& e) {
    std::cerr << "ibdem: error in the case: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "ibdem: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
