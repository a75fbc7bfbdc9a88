#pragma once
// check_command: `ibdem check CASE` after the case is read: validate it, then print the keys that
// differ from the defaults and the derived numbers (dimensionless groups, contact times against
// the DEM step, fluid CFL and viscous number, cells, memory, grain count, run time).
#include <iosfwd>

#include "io/config/case.hpp"

namespace ibdem::app {

/// Validates (InputError propagates on the first broken rule), prints the summary, returns 0.
int check_command(const io::Case& c, std::ostream& out);

}  // namespace ibdem::app
