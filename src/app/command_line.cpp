#include "app/command_line.hpp"

#include <CLI/CLI.hpp>
#include <iostream>
#include <new>

#include "app/exit_codes.hpp"
#include "core/error.hpp"
#include "core/version.hpp"

namespace ibdem::app {

std::variant<Invocation, int> parse_command_line(int argc, const char* const* argv,
                                                 std::ostream& out, std::ostream& err) {
  CLI::App app{std::string("ibdem ") + version() +
               " - resolved CFD-DEM of grains conveyed by water through pipes with bends"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string(version()));

  Invocation inv;
  RunOptions& run = inv.run;
  auto* run_cmd = app.add_subcommand("run", "Run a case");
  run_cmd->add_option("case", run.case_path, "Case file (TOML)")
      ->required()
      ->check(CLI::ExistingFile);
  run_cmd->add_option("--out", run.out_dir, "Output folder (default: runs/<case name>)");
  run_cmd->add_option("--set", run.overrides, "Override a case key: key=value (repeatable)");
  auto* restart = run_cmd->add_option(
      "--restart", run.restart_dir,
      "Continue the run in this output folder from its last complete checkpoint");
  run_cmd
      ->add_flag("--restart-from-last-valid", run.restart_from_last_valid,
                 "With --restart: if the latest checkpoint is unreadable, continue from the "
                 "newest valid one")
      ->needs(restart);
  run_cmd
      ->add_flag("--overwrite", run.overwrite,
                 "Write a fresh run into a non-empty folder (its old checkpoints are removed)")
      ->excludes(restart);
  run_cmd->add_option("--threads", run.threads, "OpenMP threads (default: OMP_NUM_THREADS or all)")
      ->check(CLI::Range(1, 4096));

  auto* check_cmd = app.add_subcommand("check", "Validate a case and print its derived numbers");
  check_cmd->add_option("case", inv.case_path, "Case file (TOML)")
      ->required()
      ->check(CLI::ExistingFile);
  check_cmd->add_option("--set", inv.overrides, "Override a case key: key=value (repeatable)");

  auto* show_cmd =
      app.add_subcommand("show-config", "Print the resolved case (every key, defaults filled)");
  show_cmd->add_option("case", inv.case_path, "Case file (TOML); without it, the defaults");
  show_cmd->add_option("--set", inv.overrides, "Override a case key: key=value (repeatable)");
  show_cmd->add_flag("--doc", inv.doc, "Print the case-file reference (docs/case-file.md)");

  auto* report_cmd = app.add_subcommand(
      "report", "Write RUN/report.html: the case, headline numbers, figures, a 3-D view");
  report_cmd->add_option("run", inv.case_path, "Output folder of a run")
      ->required()
      ->check(CLI::ExistingDirectory);
  report_cmd->add_option("--out", inv.report_out, "The page (default: RUN/report.html)");
  report_cmd->add_flag("--analyze", inv.analyze, "Run the analyses first if they are missing");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e, out, err);
    return code == 0 ? kExitOk : kExitInput;
  }
  if (*run_cmd) {
    inv.command = Invocation::Command::run;
    for (int i = 0; i < argc; ++i) run.command_line += (i ? " " : "") + std::string(argv[i]);
  } else if (*check_cmd) {
    inv.command = Invocation::Command::check;
  } else if (*report_cmd) {
    inv.command = Invocation::Command::report;
  } else {
    inv.command = Invocation::Command::show_config;
  }
  return inv;
}

int run_program(int argc, const char* const* argv) {
  try {
    auto parsed = parse_command_line(argc, argv, std::cout, std::cerr);
    if (const int* code = std::get_if<int>(&parsed)) return *code;
    const Invocation& inv = std::get<Invocation>(parsed);
    switch (inv.command) {
      case Invocation::Command::run:
        return run_command(inv.run);
      case Invocation::Command::check:
        return check_file_command(inv.case_path, inv.overrides, std::cout);
      case Invocation::Command::show_config:
        return show_config_command(inv.case_path, inv.overrides, inv.doc, std::cout);
      case Invocation::Command::report:
        return report_command(inv.case_path, inv.report_out, inv.analyze);
    }
  } catch (const InputError& e) {
    std::cerr << "ibdem: error in the case: " << e.what() << "\n";
    return kExitInput;
  } catch (const ResourceError& e) {
    std::cerr << "ibdem: not enough memory: " << e.what() << "\n";
    return kExitNoMemory;
  } catch (const BusyError& e) {
    std::cerr << "ibdem: " << e.what() << "\n";
    return kExitFolderBusy;
  } catch (const std::bad_alloc&) {
    std::cerr << "ibdem: out of memory: an allocation failed (the run needs more memory than "
                 "this machine or job allows; `ibdem check` prints the estimate)\n";
    return kExitNoMemory;
  } catch (const std::exception& e) {
    std::cerr << "ibdem: error: " << e.what() << "\n";
    return kExitError;
  }
  return kExitOk;
}

}  // namespace ibdem::app
