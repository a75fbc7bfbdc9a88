// The sub-commands behind src/app/main.cpp.
#include "app/commands.hpp"

#include <omp.h>

#include <csignal>
#include <filesystem>
#include <iostream>
#include <new>

#include "app/check_command.hpp"
#include "app/exit_codes.hpp"
#include "app/preflight.hpp"
#include "app/provenance.hpp"
#include "app/python_tools.hpp"
#include "app/run_folder.hpp"
#include "app/simulation.hpp"
#include "app/start_source.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/log.hpp"
#include "core/version.hpp"
#include "io/checkpoint/archive.hpp"
#include "io/checkpoint/checkpoint_store.hpp"
#include "io/column.hpp"
#include "io/config/case.hpp"

namespace ibdem::app {

namespace fs = std::filesystem;

namespace {

extern "C" void on_stop_signal(int) { Simulation::request_stop(); }

// The checkpoint a --restart continues from: the newest complete one, checked readable. If it is
// not (a disk error, a file damaged after it was written), the message names the newest valid
// one, and `from_last_valid` takes it.
fs::path restart_checkpoint(const RunOptions& o, const fs::path& out, Log* log) {
  std::string problem;
  try {
    const fs::path state = io::CheckpointStore::resolve_restart(o.restart_dir);
    try {
      (void)io::ArchiveReader(state);
      return state;
    } catch (const Error& e) {
      problem = e.what();
    }
  } catch (const Error& e) {
    problem = e.what();
    if (!fs::exists(io::CheckpointStore(out).root()))
      throw InputError("--restart", o.restart_dir, "no checkpoint found: " + problem);
  }
  const auto valid = io::CheckpointStore(out).newest_valid();
  if (!valid)
    throw Error("--restart " + o.restart_dir + ": the latest checkpoint is unreadable (" + problem +
                ") and no other checkpoint in " + io::CheckpointStore(out).root().string() +
                " is valid; the run must start afresh");
  if (!o.restart_from_last_valid)
    throw Error("--restart " + o.restart_dir + ": the latest checkpoint is unreadable (" + problem +
                "); the newest valid one is " + valid->string() +
                "; continue from it with --restart " + out.string() +
                " --restart-from-last-valid (the steps after it are taken again)");
  if (log)
    log->warn("the latest checkpoint is unreadable (" + problem +
              "); continuing from the "
              "newest valid one, " +
              valid->string());
  return *valid;
}

}  // namespace

int run_command(const RunOptions& o) {
  const io::Case c = io::read_case_file(o.case_path, o.overrides);
  if (o.threads > 0) omp_set_num_threads(o.threads);

  // 1. The case, the memory, the start state and the stability range: the checks of
  //    `ibdem check`, before anything is created.
  const PreflightReport pre = preflight(c);

  // 2. The output folder, locked for the life of the run.
  const bool restart = !o.restart_dir.empty();
  fs::path out;
  if (restart) {
    // --restart DIR: DIR is the output folder, its checkpoints/ folder, one checkpoint folder or
    // a state.bin; <out>/checkpoints/<time>/state.bin.
    const fs::path dir = o.restart_dir;
    if (!o.out_dir.empty())
      out = o.out_dir;
    else if (fs::is_regular_file(dir))
      out = dir.parent_path().parent_path().parent_path();
    else if (fs::is_regular_file(dir / "state.bin"))
      out = dir.parent_path().parent_path();
    else if (dir.filename() == "checkpoints" || fs::is_regular_file(dir / "latest"))
      out = dir.parent_path();
    else
      out = dir;
  } else {
    out = o.out_dir.empty() ? fs::path("runs") / fs::path(o.case_path).stem() : fs::path(o.out_dir);
  }
  const RunFolder folder(out, restart       ? RunFolder::Mode::restart
                              : o.overwrite ? RunFolder::Mode::overwrite
                                            : RunFolder::Mode::fresh);
  Log log;
  log.open((out / "log.txt").string());
  log.info(std::string("ibdem ") + version() + (restart ? " restart" : " run") + ": " +
           o.case_path + " -> " + out.string());
  log.info("title: " + c.title);
  log.info("threads: " + std::to_string(omp_get_max_threads()));
  for (const auto& s : o.overrides) log.info("override: " + s);
  if (folder.removed_checkpoints())
    log.warn("--overwrite: removed the checkpoints of the run this folder held");
  for (const auto& w : pre.warnings) log.warn(w);

  // 3. The run. A fatal error is written to log.txt too, with where the run stood.
  std::unique_ptr<Simulation> sim;
  try {
    std::optional<fs::path> state_file;
    if (restart) state_file = restart_checkpoint(o, out, &log);
    sim = std::make_unique<Simulation>(c, out, log);
    if (state_file) {
      sim->restore(*state_file);  // throws, before anything is written, for a different case
      log.info("restarted from " + state_file->string() +
               " at t = " + io::format_number(sim->time()) + " s");
    } else if (!c.initial.from.empty()) {
      sim->start_from(*pre.start);  // read once, by the preflight
    }
    const std::string case_text = io::to_toml(c);
    write_file_atomically(out / "case.toml", case_text);
    record_provenance(
        out, make_provenance(o.case_path, case_text, omp_get_max_threads(), o.command_line),
        restart, sim->time());
    // The ParaView state that opens the grains, the contacts and the y = 0 slice in one step
    // (RUN/open_in_paraview.py, python/ibdem/paraview.py); post-processing: a failure is a
    // warning, not the run's end.
    if (run_python_module({"paraview-state", out.string()}, true) != 0)
      log.warn("could not write " + (out / "open_in_paraview.py").string() +
               " (python3 -m ibdem paraview-state; the package at " + python_package_dir() + ")");
    std::signal(SIGINT, on_stop_signal);
    std::signal(SIGTERM, on_stop_signal);
    const bool finished = sim->run();
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
    log.info(finished ? "finished; outputs in " + out.string() : "stopped; checkpoint written");
    return finished ? kExitOk : kExitStopped;
  } catch (const std::exception& e) {
    std::string where;
    if (sim)
      where = "; the run had completed fluid step " + std::to_string(sim->fluid_step()) +
              ", t = " + io::format_number(sim->time()) + " s";
    std::string last = "none";
    try {
      if (const auto l = io::CheckpointStore(out).latest()) last = l->string();
    } catch (const Error&) {
      last = "unreadable";
    }
    const bool oom = dynamic_cast<const std::bad_alloc*>(&e) != nullptr;
    log.error((oom ? std::string("out of memory: an allocation failed") : std::string(e.what())) +
              where + "; the last complete checkpoint: " + last +
              (last == "none" ? "" : "; continue with --restart " + out.string()));
    throw;
  }
}

int report_command(const std::string& run_dir, const std::string& out, bool analyze) {
  std::vector<std::string> args = {"report", run_dir};
  if (!out.empty()) args.insert(args.end(), {"--out", out});
  if (analyze) args.push_back("--analyze");
  const int rc = run_python_module(args);
  if (rc == 127)
    throw Error("ibdem report: cannot start /usr/bin/python3 -m ibdem (the package at " +
                python_package_dir() + "; set IBDEM_PYTHON_PATH and IBDEM_PYTHON)");
  return rc == 0 ? kExitOk : kExitError;
}

int check_file_command(const std::string& path, const std::vector<std::string>& overrides,
                       std::ostream& out) {
  const io::Case c = io::read_case_file(path, overrides);
  return check_command(c, out);
}

int show_config_command(const std::string& path, const std::vector<std::string>& overrides,
                        bool doc, std::ostream& out) {
  if (doc) {
    out << io::case_file_reference_markdown();
    return 0;
  }
  const io::Case c =
      path.empty() ? io::read_case("", overrides) : io::read_case_file(path, overrides);
  out << io::to_toml(c);
  return 0;
}

}  // namespace ibdem::app
