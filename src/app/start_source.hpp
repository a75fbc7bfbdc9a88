#pragma once
// StartSource: the checkpoint a fresh run starts from (the case key initial.from), resolved and
// checked against the case before anything is created. `ibdem check` and `ibdem run` (through
// app/preflight.hpp) and Simulation::start_from all go through resolve_start_source, so a case
// that `check` passes does not fail on initial.from once the run has begun.
#include <cstdint>
#include <filesystem>
#include <memory>

#include "io/checkpoint/archive.hpp"
#include "io/config/case.hpp"

namespace ibdem::app {

struct StartSource {
  std::filesystem::path state_file;                  // the checkpoint's state.bin
  io::Case source;                                   // the case that wrote it
  double time = 0.0;                                 // its simulated time, s
  std::uint64_t step = 0;                            // = time / c.time.fluid_step, whole
  std::unique_ptr<const io::ArchiveReader> archive;  // the checkpoint, read and checksummed
};

/// Resolve c.initial.from (an output folder, a checkpoint folder or a state.bin) to a readable
/// checkpoint and check that this case may start from it: the pipe, the grains' diameter and
/// density, dem.skin and the insertion keys equal that run's; its time is a whole number of this
/// case's fluid steps and before time.end; a case that inserts grains starts from a run that
/// did. Throws InputError (key initial.from or time.end) otherwise. c.initial.from must be set.
StartSource resolve_start_source(const io::Case& c);

}  // namespace ibdem::app
