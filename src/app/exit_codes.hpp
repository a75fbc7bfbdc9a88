#pragma once
// The exit codes of the `ibdem` program (documented in docs/outputs.md, "Exit codes"); scripts
// and batch systems branch on them.
namespace ibdem::app {

enum ExitCode : int {
  kExitOk = 0,          // finished (run), valid (check), printed (show-config)
  kExitError = 1,       // a run failed: I/O, a numerical breakdown (not finite), a bug
  kExitInput = 2,       // the case or the command line breaks a rule; nothing was written
  kExitStopped = 3,     // stopped on request (SIGINT/SIGTERM) after writing a checkpoint
  kExitNoMemory = 4,    // not enough memory: refused by the estimate, or an allocation failed
  kExitFolderBusy = 5,  // the output folder is held by another living run
};

}  // namespace ibdem::app
