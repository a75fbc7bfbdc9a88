#include "app/start_source.hpp"

#include <cmath>

#include "core/error.hpp"
#include "io/checkpoint/checkpoint_store.hpp"
#include "io/column.hpp"
#include "io/config/case_schema.hpp"

namespace ibdem::app {

namespace fs = std::filesystem;

StartSource resolve_start_source(const io::Case& c) {
  const std::string key = "initial.from";
  const std::string& from = c.initial.from;
  StartSource s;
  try {
    s.state_file = io::CheckpointStore::resolve_restart(from);
    s.archive = std::make_unique<const io::ArchiveReader>(s.state_file);
  } catch (const Error& e) {
    throw InputError(key, from, std::string("no readable checkpoint there: ") + e.what());
  }
  const io::ArchiveReader& ar = *s.archive;
  s.source = io::read_case(ar.case_text());
  // What the stored state depends on must be the same: the pipe (wall slots and hints), the
  // grains' size and density (their masses and inertias are stored), the Verlet skin (the
  // stored neighbour list) and the insertion (its sequence goes on). The rest may change: how
  // the fluid is solved, and the materials, contact options and gravity (e.g. a sensitivity
  // study on a bed formed once; the contact histories are tangential displacements).
  io::Case a = s.source;
  const io::Case& b = c;
  a.title = b.title;
  a.particles.material = b.particles.material;
  a.wall = b.wall;
  a.contact = b.contact;
  a.dem.gravity = b.dem.gravity;
  a.fluid = b.fluid;
  a.inlet = b.inlet;
  a.coupling = b.coupling;
  a.grid = b.grid;
  a.time = b.time;
  a.output = b.output;
  a.analysis = b.analysis;
  a.initial = b.initial;
  a.stop = b.stop;
  for (const io::SchemaEntry& e : io::case_schema())
    if (e.write(a) != e.write(b))
      throw InputError(key, s.state_file.string(),
                       "that run's " + e.key + " is " + e.write(a) + ", this case's " + e.write(b) +
                           "; the pipe, the grains' diameter and density, dem.skin and the "
                           "insertion keys must be the same (the grid, fluid, coupling, inlet, "
                           "time, output, materials, contact options and gravity may differ)");
  s.time = ar.read_value<double>("dem.time");
  const double dt = c.time.fluid_step;
  const double n = std::round(s.time / dt);
  if (!(std::abs(n * dt - s.time) <= 1e-9 * std::max(s.time, dt)))
    throw InputError(
        key, s.state_file.string(),
        "its time, " + io::format_number(s.time) +
            " s, is not a whole number of this case's fluid steps (time.fluid_step = " +
            io::format_number(dt) + " s)");
  if (!(n < static_cast<double>(io::fluid_step_count(c))))
    throw InputError("time.end", io::format_number(c.time.end),
                     "must be later than the start taken from initial.from, t = " +
                         io::format_number(s.time) + " s");
  s.step = static_cast<std::uint64_t>(n);
  const bool inserts = c.coupling.mode != io::CouplingMode::fluid && c.insertion.rate > 0.0;
  if (inserts && !ar.has("insertion.state"))
    throw InputError(key, s.state_file.string(),
                     "that run inserted no grains, so its insertion sequence cannot go on; "
                     "set insertion.rate = 0 or start from a run with grains");
  return s;
}

}  // namespace ibdem::app
