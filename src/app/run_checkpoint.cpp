// The checkpoint of a run (run_checkpoint.hpp; io/checkpoint/archive.hpp for the format).
#include "app/run_checkpoint.hpp"

#include <span>

namespace ibdem::app {

namespace {

const char* const kFluidNOld[3] = {"fluid.n_old0", "fluid.n_old1", "fluid.n_old2"};

template <class F>
void for_each_particle_array(dem::Particles& p, F&& f) {
  f("p.id", p.id);
  f("p.radius", p.radius);
  f("p.mass", p.mass);
  f("p.inv_mass", p.inv_mass);
  f("p.inv_inertia", p.inv_inertia);
  f("p.x", p.x);
  f("p.v", p.v);
  f("p.omega", p.omega);
  f("p.force", p.force);
  f("p.torque", p.torque);
  f("p.external_force", p.external_force);
  f("p.external_torque", p.external_torque);
  f("p.insertion_time", p.insertion_time);
  f("p.quadrant", p.quadrant);
  f("p.motion", p.motion);  // absent from checkpoints older than dem::Motion: read as empty
  f("p.x_ref", p.x_ref);
  f("p.wall_hint", p.wall_hint);
  f("p.wall_xi", p.wall_xi);
  f("p.wall_roll", p.wall_roll);  // rolling springs (epsd2; empty otherwise): absent from older
}

}  // namespace

void write_run_state(io::ArchiveWriter& ar, const RunCounters& n, const RunParts& p) {
  dem::DemState s = p.dem.state();
  ar.write_value("sim.fluid_step", n.fluid_step);
  ar.write_value("sim.exited_outlet", n.exited_outlet);
  ar.write_value("sim.exited_inlet", n.exited_inlet);
  ar.write_value("dem.time", s.time);
  ar.write_value("dem.step_count", s.step_count);
  ar.write_value("dem.next_id", s.next_id);
  ar.write_value("dem.neighbours_valid", static_cast<std::uint8_t>(s.neighbours_valid));
  ar.write_value("dem.wall_slots", static_cast<std::int32_t>(s.particles.wall_slots));
  for_each_particle_array(s.particles, [&](const char* name, auto& v) { ar.write(name, v); });
  ar.write("dem.pairs", s.pairs);
  ar.write("dem.roll_pairs", s.roll_pairs);
  if (p.inserter) ar.write_value("insertion.state", p.inserter->state());
  if (p.wear) {
    const dem::WallWear::State w = p.wear->state();
    ar.write("wear.impact", w.impact);
    ar.write("wear.shear", w.shear);
    ar.write("wear.archard", w.archard);
    ar.write("wear.contact_time", w.contact_time);
    ar.write_value("wear.duration", w.duration);
  }
  if (p.fluid) {
    const fluid::FluidState f = p.fluid->state();
    for (int c = 0; c < 3; ++c) {
      ar.write(kFluidU[c], f.u[c]);
      ar.write(kFluidNOld[c], f.n_old[c]);
    }
    ar.write("fluid.p", f.p);
    ar.write("fluid.phi", f.phi);
    ar.write_value("fluid.time", f.time);
    ar.write_value("fluid.dt_old", f.dt_old);
    ar.write_value("fluid.steps", static_cast<std::int64_t>(f.steps));
    ar.write_value("fluid.have_old", static_cast<std::uint8_t>(f.have_old));
    ar.write_value("fluid.poisson_iterations", n.stats.poisson_iterations);
    ar.write_value("fluid.substeps", n.stats.substeps);
    ar.write_value("fluid.last_dt", n.stats.dt);
    ar.write_value("average.samples", p.averages->samples_);
    ar.write("average.velocity", p.averages->sum_velocity);
    ar.write("average.pressure", p.averages->sum_pressure);
    ar.write("average.fluid_fraction", p.averages->sum_fluid_fraction);
  }
}

// The DEM state (clock, grains, contact histories) and the insertion sequence of a checkpoint.
void read_grains(const io::ArchiveReader& ar, dem::DemSystem& dem, dem::Inserter* inserter) {
  dem::DemState s;
  s.time = ar.read_value<double>("dem.time");
  s.step_count = ar.read_value<std::uint64_t>("dem.step_count");
  s.next_id = ar.read_value<std::uint64_t>("dem.next_id");
  s.neighbours_valid = ar.read_value<std::uint8_t>("dem.neighbours_valid") != 0;
  s.particles.wall_slots = ar.read_value<std::int32_t>("dem.wall_slots");
  for_each_particle_array(s.particles, [&](const char* name, auto& v) {
    using T = typename std::decay_t<decltype(v)>::value_type;
    // An older checkpoint has no p.motion: left empty, set_state makes every grain free.
    if (std::string_view(name) == "p.motion" && !ar.has(name)) return;
    // Nor p.wall_roll (rolling springs): left empty, set_state starts them at zero.
    if (std::string_view(name) == "p.wall_roll" && !ar.has(name)) return;
    v = ar.read<T>(name);
  });
  s.pairs = ar.read<dem::PairHistory>("dem.pairs");
  if (ar.has("dem.roll_pairs")) s.roll_pairs = ar.read<dem::PairHistory>("dem.roll_pairs");
  dem.set_state(s);
  if (inserter) inserter->set_state(ar.read_value<dem::InserterState>("insertion.state"));
}

bool read_run_state(const io::ArchiveReader& ar, RunCounters& n, const RunParts& p) {
  n.fluid_step = ar.read_value<std::uint64_t>("sim.fluid_step");
  n.exited_outlet = ar.read_value<std::uint64_t>("sim.exited_outlet");
  n.exited_inlet = ar.read_value<std::uint64_t>("sim.exited_inlet");
  read_grains(ar, p.dem, p.inserter);
  bool wear_found = true;
  if (p.wear) {
    wear_found = ar.has("wear.impact");
    if (wear_found)
      p.wear->set_state({ar.read<double>("wear.impact"), ar.read<double>("wear.shear"),
                         ar.read<double>("wear.archard"), ar.read<double>("wear.contact_time"),
                         ar.read_value<double>("wear.duration")});
  }
  if (p.fluid) {
    fluid::FluidState f;
    for (int c = 0; c < 3; ++c) {
      f.u[c] = ar.read<double>(kFluidU[c]);
      f.n_old[c] = ar.read<double>(kFluidNOld[c]);
    }
    f.p = ar.read<double>("fluid.p");
    f.phi = ar.read<double>("fluid.phi");
    f.time = ar.read_value<double>("fluid.time");
    f.dt_old = ar.read_value<double>("fluid.dt_old");
    f.steps = static_cast<long>(ar.read_value<std::int64_t>("fluid.steps"));
    f.have_old = ar.read_value<std::uint8_t>("fluid.have_old") != 0;
    p.fluid->set_state(f);
    n.stats.poisson_iterations = ar.read_value<std::int64_t>("fluid.poisson_iterations");
    n.stats.substeps = ar.read_value<std::int64_t>("fluid.substeps");
    n.stats.dt = ar.read_value<double>("fluid.last_dt");
    p.averages->samples_ = ar.read_value<std::uint64_t>("average.samples");
    ar.read_into("average.velocity", std::span<Vec3>(p.averages->sum_velocity));
    ar.read_into("average.pressure", std::span<double>(p.averages->sum_pressure));
    ar.read_into("average.fluid_fraction", std::span<double>(p.averages->sum_fluid_fraction));
  }
  return wear_found;
}

}  // namespace ibdem::app
