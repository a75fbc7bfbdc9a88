#include "app/simulation.hpp"

#include <unistd.h>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>

#include "app/initial_grains.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/rng.hpp"
#include "fluid/resample.hpp"
#include "io/checkpoint/archive.hpp"
#include "io/checkpoint/checkpoint_store.hpp"
#include "io/column.hpp"
#include "io/config/case_schema.hpp"
#include "io/dump/lammps_dump_writer.hpp"
#include "io/vtk/vtk_poly_data_writer.hpp"

namespace ibdem::app {

namespace fs = std::filesystem;

namespace {

std::atomic<bool> g_stop_requested{false};

}  // namespace

void Simulation::request_stop() { g_stop_requested.store(true); }

Simulation::Simulation(const io::Case& c, fs::path out, Log& log)
    : case_(c),
      case_text_(io::to_toml(c)),
      out_(std::move(out)),
      log_(log),
      domain_(make_run_domain(c)),
      outputs_(c, out_, domain_.lower, domain_.upper),
      traces_(c, out_),
      stop_(c.stop) {
  StopConditions::check_columns(c.stop, RunOutputs::series_header());
  // The step counts, by the rules validate() checks (io/config/case.hpp); 0: none.
  steps_total_ = io::fluid_step_count(c);
  steps_per_output_ = io::steps_per_interval(c, c.output.every, "output.every");
  steps_per_checkpoint_ =
      io::steps_per_interval(c, c.output.checkpoint_every, "output.checkpoint_every");
  dem_ = domain_.make_dem(c);
  if (io::solves_fluid(c)) {
    // The fluid over the domain ("fluid": alone, [insertion] ignored; "resolved": with the
    // grains).
    fluid_ = std::make_unique<fluid::FluidSolver>(domain_.fluid_grid.grid, domain_.level_set(),
                                                  fluid_config(c, domain_));
    averages_ = std::make_unique<FluidAverages>(*fluid_);
    steps_per_fluid_output_ = io::steps_per_interval(c, c.output.fluid_every, "output.fluid_every");
    average_first_step_ = io::average_first_step(c);
    const grid::Grid& g = domain_.fluid_grid.grid;
    log_.info("fluid grid: " + std::to_string(g.n(0)) + " x " + std::to_string(g.n(1)) + " x " +
              std::to_string(g.n(2)) + " cells of h = " + io::format_number(g.h()) + " m, " +
              std::to_string(fluid_->fluid_cells()) + " fluid cells, " +
              std::to_string(fluid_->poisson().levels()) + " multigrid levels");
    if (c.coupling.mode == io::CouplingMode::fluid && c.insertion.rate > 0.0)
      log_.info("coupling.mode = \"fluid\": no grains, [insertion] ignored");
    if (c.coupling.mode == io::CouplingMode::resolved) {
      // The coupling's own settings, as the case read them.
      const coupling::CouplingOptions& opt = c.coupling;
      coupling_ = std::make_unique<coupling::ResolvedCoupling>(*fluid_, opt);
    }
  }
  if (c.coupling.mode != io::CouplingMode::fluid && c.insertion.rate > 0.0)
    inserter_ = std::make_unique<dem::Inserter>(c.insertion, c.inlet.velocity_at(0.0));
  // The DEM phase's hooks: insert the grains due before each DEM step, remove (and record) the
  // grains that left through the outlet or back through the inlet after it.
  // With a pipe, the wall wear is summed over every DEM step first (dem/wall_wear.hpp), from
  // the contacts of the step's force evaluation, before any grain is removed.
  if (inserter_)
    dem_hooks_.before_step = [this](dem::DemSystem& d, double) { inserter_->insert_due(d); };
  if (c.coupling.mode != io::CouplingMode::fluid && dem_->pipe())
    wear_ = std::make_unique<dem::WallWear>(*dem_->pipe());
  dem_hooks_.after_step = [this](dem::DemSystem& d, double h) {
    if (wear_) wear_->accumulate(d, h);
    domain_.remove_exited(d, exits_);
    traces_.sample(d);
  };
  fs::create_directories(out_);
  fs::create_directories(out_ / "vtk");
  if (c.coupling.mode != io::CouplingMode::fluid) fs::create_directories(out_ / "dump");
}

Simulation::~Simulation() = default;

double Simulation::time() const { return fluid_step_ * case_.time.fluid_step; }

// --- checkpoint: every piece of state the next steps depend on ---------------------------------

void Simulation::write_checkpoint() {
  io::CheckpointStore store(out_);
  const fs::path file = store.prepare(time());
  {
    io::ArchiveWriter ar(file, case_text_);
    write_run_state(ar, counters(), parts());
    ar.write("stop.window", stop_.history());
    ar.commit();
  }
  store.commit(file, 3);
}

RunCounters Simulation::counters() const {
  return {fluid_step_,
          exited_outlet_,
          exited_inlet_,
          {poisson_iterations_, fluid_substeps_, fluid_dt_}};
}

RunParts Simulation::parts() {
  return {*dem_, inserter_.get(), fluid_.get(), averages_.get(), wear_.get()};
}

void Simulation::restore(const fs::path& state_file) {
  io::ArchiveReader ar(state_file);
  const io::Case stored = io::read_case(ar.case_text());
  io::Case a = stored, b = case_;
  fluid_step_ = ar.read_value<std::uint64_t>("sim.fluid_step");
  // A restart may change time.end and the title; the step control (fluid.step_control, fluid.cfl:
  // how the same equations are stepped, e.g. to continue with CFL-adaptive steps a run whose flow
  // has become faster); and the inlet schedule after the checkpoint's time (e.g. the paper's
  // mitigation run: Case II to t = 10 s, then a rising inflow): the two schedules are piecewise
  // linear, so they agree on [0, T] when they agree at 0, T and every breakpoint of either
  // inside. A restart that changes nothing continues bit-identically.
  const double t_restart = static_cast<double>(fluid_step_) * case_.time.fluid_step;
  a.time.end = b.time.end;
  a.title = b.title;  // free text
  const bool step_changed =
      a.fluid.step_control != b.fluid.step_control || a.fluid.cfl != b.fluid.cfl;
  a.fluid.step_control = b.fluid.step_control;
  a.fluid.cfl = b.fluid.cfl;
  bool inlet_changed = false;
  if (!(a.inlet.velocity == b.inlet.velocity && a.inlet.schedule == b.inlet.schedule)) {
    std::vector<double> ts{0.0, t_restart};
    for (const auto* in : {&a.inlet, &b.inlet})
      for (const io::SchedulePoint& pt : in->schedule)
        if (pt.time < t_restart) ts.push_back(pt.time);
    bool agree = true;
    for (double t : ts) agree = agree && a.inlet.velocity_at(t) == b.inlet.velocity_at(t);
    if (agree) {
      a.inlet = b.inlet;
      inlet_changed = true;
    }
  }
  if (!io::same_case(a, b))
    throw InputError(
        "--restart", state_file.string(),
        "the checkpoint was written by a different case (only time.end, the title, the "
        "step control and the inlet schedule after the checkpoint's time may change); "
        "compare " +
            (out_ / "case.toml").string() + " with the case given");
  if (step_changed)
    log_.info(
        "restart: the step control changes to " +
        std::string(b.fluid.step_control == fluid::StepControl::kFixed ? "fixed" : "adaptive") +
        " (cfl " + io::format_number(b.fluid.cfl) + ")");
  if (inlet_changed)
    log_.info("restart: the inlet schedule changes after t = " + io::format_number(t_restart) +
              " s (it agrees with the checkpoint's up to then)");
  RunCounters n;
  const bool wear_found = read_run_state(ar, n, parts());
  if (ar.has("stop.window")) stop_.set_history(ar.read<double>("stop.window"));
  fluid_step_ = n.fluid_step;
  exited_outlet_ = n.exited_outlet;
  exited_inlet_ = n.exited_inlet;
  poisson_iterations_ = n.stats.poisson_iterations;
  fluid_substeps_ = n.stats.substeps;
  fluid_dt_ = n.stats.dt;
  if (!wear_found)
    log_.warn(
        "the checkpoint holds no wall-wear sums (written before they existed): "
        "wall_wear.csv counts from t = " +
        io::format_number(t_restart) + " s");
  restored_ = true;
}

void Simulation::start_from(const StartSource& from) {
  const io::ArchiveReader& ar = *from.archive;
  const io::Case& src = from.source;
  const fs::path& state_file = from.state_file;
  const double t0 = from.time;

  // The grains and the insertion sequence, as a restart reads them. The held fluid force
  // (external_force) is the other run's; this run's first coupled step replaces it before any
  // DEM sub-step.
  read_grains(ar, *dem_, inserter_.get());

  if (fluid_) {
    fluid::FluidState f = fluid_->state();
    if (ar.has(kFluidU[0])) {
      const RunDomain d0 = make_run_domain(src);
      const fluid::PipeGrid& g0 = d0.fluid_grid;
      std::array<std::vector<double>, 3> u0;
      for (int c = 0; c < 3; ++c) u0[c] = ar.read<double>(kFluidU[c]);
      fluid_->set_velocity(
          [&](int c, const Vec3& x) { return fluid::sample_face_component(g0.grid, c, u0[c], x); });
      f = fluid_->state();
      log_.info(
          "initial.from: fluid velocity resampled from h = " + io::format_number(g0.grid.h()) +
          " m onto h = " + io::format_number(fluid_->grid().h()) + " m");
    }
    f.time = t0;  // the inlet schedule and the clocks go on from t0
    fluid_->set_state(f);
  }
  fluid_step_ = from.step;
  started_from_ = true;
  log_.info("initial.from: " + fs::absolute(state_file).string() + ", t = " +
            io::format_number(t0) + " s, " + std::to_string(dem_->particles().size()) + " grains");
}

// A fresh run at t = 0: the grains the case places and the fluid's initial velocity.
void Simulation::place_initial() {
  const std::vector<io::GrainSpec> grains = initial_grains(case_, domain_);
  place_grains(*dem_, grains);
  if (!grains.empty()) log_.info("initial grains: " + std::to_string(grains.size()) + " placed");
  // The initial velocity, and on the components it leaves zero the noise: a fixed function of
  // the face (its position in half cells seeds the generator), so every thread count and every
  // rerun start alike.
  const Vec3 u0 = case_.initial.fluid_velocity;
  const double amp = case_.initial.fluid_velocity_noise * norm(u0), h = io::cell_size(case_);
  if (fluid_ && norm(u0) > 0.0)
    fluid_->set_velocity([u0, amp, h](int c, const Vec3& x) {
      if (u0[c] != 0.0 || !(amp > 0.0)) return u0[c];
      const auto key = [&](int a) {
        return static_cast<std::uint64_t>(std::lround(2.0 * x[a] / h));
      };
      Rng rng(static_cast<std::uint64_t>(c) + 3 * (key(0) + 8192 * (key(1) + 8192 * key(2))));
      return amp * rng.uniform(-1.0, 1.0);
    });
}

// --- outputs -----------------------------------------------------------------------------------

void Simulation::record_exits() {
  outputs_.append_exits(exits_);
  for (const auto& e : exits_) {
    if (e.end == dem::PipeEnd::outlet)
      ++exited_outlet_;
    else
      ++exited_inlet_;
  }
  exits_.clear();
}

// What the outputs show now.
RunOutputs::Snapshot Simulation::snapshot() const {
  return {time(),
          fluid_step_,
          *dem_,
          inserter_.get(),
          exited_outlet_,
          exited_inlet_,
          fluid_.get(),
          fluid_ ? &domain_.fluid_grid : nullptr,
          {poisson_iterations_, fluid_substeps_, fluid_dt_},
          wear_.get()};
}

// --- the fluid ---------------------------------------------------------------------------------

void Simulation::advance_fluid() {
  // Fixed: one solver step of time.fluid_step. Adaptive: k equal sub-steps that land on the next
  // whole fluid step, k re-planned before each sub-step from the solver's own CFL and diffusion
  // bounds (FluidSolver::stable_step), so that the solver takes exactly the planned step: no
  // sliver of a step is left at the end, whose tiny dt would wreck the next step's AB2 weights
  // (b1 = 1 + r/2 with r = dt / dt_old).
  const double dt_f = case_.time.fluid_step;
  poisson_iterations_ = 0;
  fluid_substeps_ = 0;
  if (case_.fluid.step_control == fluid::StepControl::kFixed) {
    const fluid::StepReport& r = solver_step(1e300);
    poisson_iterations_ = r.poisson.iterations;
    fluid_substeps_ = 1;
    fluid_dt_ = r.dt;
    return;
  }
  const fluid::FluidSolver& f = *fluid_;
  const double target = static_cast<double>(fluid_step_ + 1) * dt_f;
  for (double left = target - f.time(); left > 1e-9 * dt_f; left = target - f.time()) {
    // Within 1e-9 of the stable step one sub-step does (the solver takes min(left, stable): a
    // sliver below 1e-9 dt_f ends the loop untaken).
    const double k = std::max(1.0, std::ceil(left / f.stable_step() - 1e-9));
    const fluid::StepReport& r = solver_step(left / k);
    fluid_dt_ = r.dt;
    poisson_iterations_ += r.poisson.iterations;
    ++fluid_substeps_;
  }
}

// One fluid solver step of at most dt_max; with the resolved coupling, the coupled step
// (coupling/dem_coupling.hpp, paper §2.1 i-vii) with insertion and removal as the hooks of its
// DEM phase.
const fluid::StepReport& Simulation::solver_step(double dt_max) {
  if (!coupling_) return fluid_->step(dt_max);
  coupling::CoupledStepTimings t;
  coupling::advance_coupled(*coupling_, *dem_, case_.time.dem_substeps, bodies_, &t, dt_max,
                            dem_hooks_);
  times_.fluid += t.coupling.fluid;
  times_.ib += t.coupling.fractions + t.coupling.forcing;
  times_.dem += t.dem;
  ++times_.steps;
  return fluid_->last_report();
}

// --- the time loop -----------------------------------------------------------------------------

bool Simulation::run() {
  const double dt_f = case_.time.fluid_step;
  if (!restored_ && !started_from_) place_initial();
  outputs_.open(restored_, time(), exited_outlet_ + exited_inlet_);
  traces_.open(restored_, time());
  if (!restored_) {
    traces_.sample(*dem_, true);
    outputs_.write(snapshot());
    if (fluid_) {
      const bool images = case_.output.fluid_every > 0.0;  // (longer than the run: first, last)
      outputs_.write_fluid(snapshot(), *averages_, images, images || fluid_step_ == steps_total_);
    }
    write_checkpoint();
  }
  Progress progress(log_, time(), case_.time.end, case_.output.progress_every, isatty(1) != 0);
  const std::uint64_t first = fluid_step_;
  // Whether this step is one of every n-th (n = 0: none).
  const auto every = [this](std::uint64_t n) { return n > 0 && fluid_step_ % n == 0; };
  while (fluid_step_ < steps_total_) {
    // 1. the fluid (coupling.mode = "fluid").
    if (fluid_) {
      advance_fluid();  // with the resolved coupling: the coupled steps and their DEM sub-steps
    } else {
      // 2. the DEM phase alone, with insertion and removal.
      coupling::dem_phase(*dem_, dt_f, case_.time.dem_substeps,
                          static_cast<double>(fluid_step_ + 1) * dt_f, dem_hooks_);
    }
    ++fluid_step_;
    if (fluid_ && fluid_step_ >= average_first_step_) averages_->accumulate(*fluid_);
    dem_->set_time(time());  // whole fluid steps: no drift between DEM and fluid clocks
    if (!exits_.empty()) record_exits();
    // 3. outputs, the stop conditions at an output instant, and checkpoints.
    bool end = fluid_step_ == steps_total_;
    if (every(steps_per_output_) || end) {
      outputs_.write(snapshot());
      stop_reason_ = stop_.test(time(), RunOutputs::series_header(), outputs_.last_row(), *dem_);
      end = end || !stop_reason_.empty();
    }
    if (fluid_ && (every(steps_per_fluid_output_) || end)) {
      const bool images = case_.output.fluid_every > 0.0;  // (longer than the run: first, last)
      outputs_.write_fluid(snapshot(), *averages_, images, images || end);
    }
    const bool stop = g_stop_requested.load();
    if (every(steps_per_checkpoint_) || end || stop) write_checkpoint();
    progress.update(time(), static_cast<long>(fluid_step_ - first));
    if (stop) {
      log_.info("stopped on request at t = " + io::format_number(time()) +
                " s; continue with --restart " + out_.string());
      return false;
    }
    if (!stop_reason_.empty()) {
      char t[32];  // n dt to 9 digits (its last bits are the rounding of the product)
      std::snprintf(t, sizeof t, "%.9g", time());
      log_.info(std::string("stop condition at t = ") + t + " s: " + stop_reason_);
      break;
    }
  }
  progress.finish(time(), static_cast<long>(fluid_step_ - first));
  if (times_.steps > 0) {
    const double k = 1e3 / static_cast<double>(times_.steps);
    char line[200];
    std::snprintf(line, sizeof line,
                  "coupled step, mean wall time over %llu steps: fluid %.2f ms, IB %.2f ms, DEM "
                  "(%d sub-steps) %.2f ms",
                  static_cast<unsigned long long>(times_.steps), times_.fluid * k, times_.ib * k,
                  case_.time.dem_substeps, times_.dem * k);
    log_.info(line);
  }
  return true;
}

}  // namespace ibdem::app
