// The sub-commands behind src/app/main.cpp.
#include "app/commands.hpp"

#include <omp.h>

#include <csignal>
#include <filesystem>
#include <iostream>

#include "app/check_command.hpp"
#include "app/simulation.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/log.hpp"
#include "io/checkpoint/checkpoint_store.hpp"
#include "io/column.hpp"
#include "io/config/case.hpp"

namespace ibdem::app {

namespace fs = std::filesystem;

namespace {

extern "C" void on_stop_signal(int) { Simulation::request_stop(); }

io::Case load_case(const std::string& path, const std::vector<std::string>& overrides) {
  io::Case c = io::read_case_file(path, overrides);
  io::validate(c);
  return c;
}

}  // namespace

int run_command(const RunOptions& o) {
  const io::Case c = load_case(o.case_path, o.overrides);
  if (o.threads > 0) omp_set_num_threads(o.threads);

  fs::path out;
  std::optional<fs::path> state_file;
  if (!o.restart_dir.empty()) {
    state_file = io::CheckpointStore::resolve_restart(o.restart_dir);
    // <out>/checkpoints/<time>/state.bin
    out = o.out_dir.empty() ? state_file->parent_path().parent_path().parent_path()
                            : fs::path(o.out_dir);
  } else {
    out = o.out_dir.empty() ? fs::path("runs") / fs::path(o.case_path).stem() : fs::path(o.out_dir);
    if (io::CheckpointStore(out).latest())
      throw InputError("--out", out.string(),
                       "this folder already holds a run (it has checkpoints); continue it with "
                       "--restart " +
                           out.string() + " or choose another --out");
  }
  fs::create_directories(out);

  Log log;
  log.open((out / "log.txt").string());
  log.info(std::string("ibdem ") + IBDEM_VERSION + (state_file ? " restart" : " run") + ": " +
           o.case_path + " -> " + out.string());
  log.info("title: " + c.title);
  log.info("threads: " + std::to_string(omp_get_max_threads()));
  for (const auto& s : o.overrides) log.info("override: " + s);
  Simulation sim(c, out, log);
  if (state_file) {
    sim.restore(*state_file);  // throws, before anything is written, for a different case
    log.info("restarted from " + state_file->string() + " at t = " + io::format_number(sim.time()) +
             " s");
  } else if (!c.initial.from.empty()) {
    sim.start_from(c.initial.from);  // throws, before anything is written, for a mismatch
  }
  write_file_atomically(out / "case.toml", io::to_toml(c));
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
  const bool finished = sim.run();
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  log.info(finished ? "finished; outputs in " + out.string() : "stopped; checkpoint written");
  return finished ? 0 : 3;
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
