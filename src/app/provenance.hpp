#pragma once
// Provenance: what a run folder's numbers depend on beyond the case, written to
// <out>/provenance.json when the run starts: the code (ibdem::version(), git describe of the
// tree the binary was built from), the case (SHA-256 of the case file as given and of the
// resolved case.toml, overrides applied), the machine (CPU model, cores), the thread and rank
// counts, the UTC date and the command line. Each --restart appends the same record, with the
// time it continues from, to the file's "restarts" list (docs/outputs.md).
#include <filesystem>
#include <string>

namespace ibdem::app {

struct Provenance {
  std::string version;
  std::string case_file;         // the path given on the command line
  std::string case_file_sha256;  // of its bytes
  std::string case_sha256;       // of the resolved case (case.toml)
  std::string cpu;               // /proc/cpuinfo's model name
  int cores = 0;                 // logical cores of the machine
  int threads = 0;               // OpenMP threads of the run
  int ranks = 1;                 // MPI ranks (1: no MPI)
  std::string date_utc;          // ISO 8601, seconds
  std::string command;           // the command line as given
};

/// This process's record for a run of `case_file` whose resolved case is `case_text`.
Provenance make_provenance(const std::string& case_file, const std::string& case_text, int threads,
                           const std::string& command);

/// Write (fresh run) or extend (restart from `restart_time` s) <out>/provenance.json, atomically.
void record_provenance(const std::filesystem::path& out, const Provenance& p, bool restart,
                       double restart_time);

/// The CPU's model name ("unknown" if it cannot be read).
std::string cpu_model();

}  // namespace ibdem::app
