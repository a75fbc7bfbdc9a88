// The case language's run-side pieces, each alone (app/run_domain.hpp, app/initial_grains.hpp,
// app/stop_conditions.hpp, app/grain_traces.hpp) and one short run of each new kind of case.
// Oracles: exact counts of planes, periodic axes and lattice nodes (by hand for a given box);
// the reason named for a grain outside the domain or overlapping another; a CSV's values read
// back exactly; the steadiness test firing exactly when the window is full and flat; a fixed
// grain that never moves and a prescribed one at x0 + v t (to round-off) in a run of `ibdem run`'s
// Simulation; a kinetic-energy stop that ends the run early at an output instant.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "../io/temp_dir.hpp"
#include "app/grain_traces.hpp"
#include "app/initial_grains.hpp"
#include "app/run_domain.hpp"
#include "app/simulation.hpp"
#include "app/stop_conditions.hpp"
#include "core/error.hpp"
#include "core/log.hpp"
#include "io/config/case.hpp"

namespace ibdem::app {
namespace {

// A closed 30 x 20 x 20 mm box of 6 mm grains, DEM alone, no gravity.
io::Case box_case() {
  io::Case c;
  c.domain.kind = io::DomainKind::box;
  c.domain.lower = {0.0, 0.0, 0.0};
  c.domain.upper = {0.03, 0.02, 0.02};
  c.grid.cell_size = 0.002;
  c.coupling.mode = io::CouplingMode::none;
  c.insertion.rate = 0.0;
  c.dem.gravity = {0.0, 0.0, 0.0};
  c.time.end = 0.01;
  c.output.every = 0.001;
  c.output.vtk = false;
  c.output.dump = false;
  return c;
}

// A validated case's Simulation in `out`, its log kept in memory.
struct CaseRun {
  CaseRun(const io::Case& c, const std::filesystem::path& out)
      : log(terminal), sim((io::validate(c), c), out, log) {}
  std::ostringstream terminal;
  Log log;
  Simulation sim;
};

std::string expect_input_error(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError";
  return "";
}

TEST(RunDomain, BoxWallFacesArePlanesAndPeriodicAxesWrap) {
  io::Case c = box_case();
  c.domain.faces[1] = {grid::BoxFaceKind::kPeriodic, grid::BoxFaceKind::kPeriodic};
  c.domain.faces[0] = {grid::BoxFaceKind::kInflow, grid::BoxFaceKind::kOutflow};
  c.domain.planes = {{{0.0, 0.0, 0.01}, {0.0, 0.0, 2.0}}};
  io::validate(c);
  const RunDomain d = make_run_domain(c);
  EXPECT_FALSE(d.pipe);
  ASSERT_EQ(d.planes.size(), 3u);  // z low, z high, the extra plane
  EXPECT_EQ(d.planes[0].normal.z, 1.0);
  EXPECT_EQ(d.planes[1].normal.z, -1.0);
  EXPECT_EQ(d.planes[1].point.z, 0.02);
  EXPECT_EQ(d.planes[2].normal.z, 1.0);  // normalised
  ASSERT_TRUE(d.periodic);
  EXPECT_FALSE(d.periodic->periodic[0]);
  EXPECT_TRUE(d.periodic->periodic[1]);
  EXPECT_EQ(d.fluid_grid.inlet.axis, 0);
  EXPECT_EQ(d.fluid_grid.outlet.side, 1);
  EXPECT_EQ(d.fluid_grid.grid.n(0), 15);
  EXPECT_TRUE(d.holds({0.015, 0.01, 0.015}, 0.003));
  std::string why;
  EXPECT_FALSE(d.holds({0.015, 0.01, 0.012}, 0.003, &why));  // crosses the extra plane
  EXPECT_NE(why.find("plane"), std::string::npos) << why;
}

TEST(RunDomain, PipeClosedEndsArePlanesFacingIn) {
  io::Case c;
  c.domain.inlet_closed = true;
  c.domain.outlet_closed = true;
  const RunDomain d = make_run_domain(c);
  ASSERT_EQ(d.planes.size(), 2u);
  EXPECT_EQ(d.planes[0].normal.x, 1.0);            // inlet at x = 0, flow along +x
  EXPECT_NEAR(d.planes[1].normal.z, -1.0, 1e-15);  // outlet at the top of the riser
}

TEST(RunDomainValidation, BoxSidesMustBeWholeCellsAndPeriodicInPairs) {
  io::Case c = box_case();
  c.domain.upper.x = 0.031;
  EXPECT_NE(expect_input_error([&] { io::validate(c); }).find("whole number of cells"),
            std::string::npos);
  c = box_case();
  c.domain.faces[2][0] = grid::BoxFaceKind::kPeriodic;
  EXPECT_NE(expect_input_error([&] { io::validate(c); }).find("opposite"), std::string::npos);
  c = box_case();
  c.insertion.rate = 10.0;
  EXPECT_NE(expect_input_error([&] { io::validate(c); }).find("insertion"), std::string::npos);
}

TEST(InitialGrains, LatticeKeepsTheNodesThatFit) {
  io::Case c = box_case();
  // Nodes every 6.5 mm from 3 mm: x 3, 9.5, 16, 22.5 (29 + 3 is outside), y and z 3, 9.5, 16
  // (22.5 is outside the lattice's box): 4 x 3 x 3.
  c.initial.lattice =
      io::LatticeSpec{{0.003, 0.003, 0.003}, {0.03, 0.02, 0.02}, 0.0065, "cubic", {}};
  io::validate(c);
  const RunDomain d = make_run_domain(c);
  EXPECT_EQ(initial_grains(c, d).size(), 36u);
  c.initial.lattice->arrangement = "fcc";
  c.initial.lattice->spacing = 0.0090;  // neighbours 6.36 mm apart
  io::validate(c);
  const auto g = initial_grains(c, d);
  // Corners at 3, 12 (x: 3, 12, 21; y, z: 3, 12) plus face centres that fit.
  EXPECT_GT(g.size(), 12u);
  for (const auto& s : g) EXPECT_TRUE(d.holds(s.position, 0.5 * s.diameter));
}

TEST(InitialGrains, ListedGrainOutsideOrOverlappingIsRefused) {
  io::Case c = box_case();
  c.initial.grains = {{{0.001, 0.01, 0.01}, {}, {}, 0.0, dem::Motion::free}};
  const RunDomain d = make_run_domain(c);
  EXPECT_NE(expect_input_error([&] { initial_grains(c, d); }).find("initial.grains[0]"),
            std::string::npos);
  c.initial.grains = {{{0.01, 0.01, 0.01}, {}, {}, 0.0, dem::Motion::free},
                      {{0.015, 0.01, 0.01}, {}, {}, 0.0, dem::Motion::free}};
  EXPECT_NE(expect_input_error([&] { initial_grains(c, d); }).find("overlaps"), std::string::npos);
}

TEST(InitialGrains, CsvFileIsReadExactlyAndItsErrorsNameTheLine) {
  io::test::TempDir dir;
  const auto f = dir / "grains.csv";
  std::ofstream(f) << "# two grains\nx, y, z, vx, diameter, motion\n"
                      "0.01, 0.01, 0.01, 0.25, 0.004, prescribed\n"
                      "0.02,0.01,0.01,0,0,fixed\n";
  const auto g = read_grains_file(f.string());
  ASSERT_EQ(g.size(), 2u);
  EXPECT_EQ(g[0].velocity.x, 0.25);
  EXPECT_EQ(g[0].diameter, 0.004);
  EXPECT_EQ(g[0].motion, dem::Motion::prescribed);
  EXPECT_EQ(g[1].motion, dem::Motion::fixed);
  std::ofstream(f) << "x,y,z\n0.01,0.01\n";
  EXPECT_NE(expect_input_error([&] { read_grains_file(f.string()); }).find(":2"),
            std::string::npos);
  std::ofstream(f) << "x,y,q\n";
  EXPECT_NE(expect_input_error([&] { read_grains_file(f.string()); }).find("unknown column"),
            std::string::npos);
  std::ofstream(f) << "x,y,z\n0.01,abc,0.01\n";
  EXPECT_NE(expect_input_error([&] { read_grains_file(f.string()); }).find("not a finite"),
            std::string::npos);
}

TEST(StopConditions, SteadyWhenTheFullWindowIsFlat) {
  io::StopConfig s;
  s.steady = "kinetic_energy";
  s.steady_window = 0.3;
  s.steady_tolerance = 1e-3;
  StopConditions stop(s);
  io::Case c = box_case();
  const RunDomain d = make_run_domain(c);
  const auto dem = d.make_dem(c);
  const std::vector<std::string> header = {"time", "kinetic_energy"};
  auto at = [&](double t, double v) {
    const std::vector<io::CsvSeries::Value> row = {t, v};
    return stop.test(t, header, row, *dem);
  };
  EXPECT_EQ(at(0.0, 1.0), "");
  EXPECT_EQ(at(0.1, 2.0), "");
  EXPECT_EQ(at(0.2, 2.0), "");
  EXPECT_EQ(at(0.3, 2.0), "");     // window [0, 0.3] holds 1.0: not steady
  EXPECT_NE(at(0.4, 2.0005), "");  // [0.1, 0.4]: range 2.5e-4 relative, steady
  stop.set_history({});
  EXPECT_EQ(at(0.5, 2.0), "");  // after a reset the window must fill again
  EXPECT_THROW(StopConditions::check_column("nonsense", header), InputError);
  EXPECT_NO_THROW(StopConditions::check_column("grain3.fluid_fx", header));
}

TEST(StopConditions, SteadyFiresOnTheFirstFullFlatWindow) {
  io::StopConfig s;
  s.steady = "kinetic_energy";
  s.steady_window = 0.2;
  StopConditions stop(s);
  io::Case c = box_case();
  const RunDomain d = make_run_domain(c);
  const auto dem = d.make_dem(c);
  const std::vector<std::string> header = {"time", "kinetic_energy"};
  std::string why;
  double t_stop = -1.0;
  for (int k = 0; k <= 10 && why.empty(); ++k) {
    const double t = 0.1 * k;
    const std::vector<io::CsvSeries::Value> row = {t, k < 3 ? 1.0 * k : 5.0};
    why = stop.test(t, header, row, *dem);
    if (!why.empty()) t_stop = t;
  }
  EXPECT_NEAR(t_stop, 0.5, 1e-12) << why;  // 5.0 from t = 0.3: the window [0.3, 0.5]
}

// Simulation: a fixed grain, a prescribed one and a free one in a closed box, DEM alone.
TEST(CaseLanguageRun, FixedStaysPrescribedMovesAtItsVelocity) {
  io::test::TempDir dir;
  io::Case c = box_case();
  c.output.traces = {0, 1};
  c.output.trace_every = 0.0;
  c.initial.grains = {
      {{0.005, 0.01, 0.01}, {}, {}, 0.0, dem::Motion::fixed},
      {{0.015, 0.01, 0.01}, {0.1, 0.0, 0.0}, {0, 0, 5.0}, 0.0, dem::Motion::prescribed}};
  CaseRun run(c, dir.path());
  ASSERT_TRUE(run.sim.run());
  const Simulation& sim = run.sim;
  const dem::Particles& p = sim.dem().particles();
  ASSERT_EQ(p.size(), 2u);
  const std::ptrdiff_t i0 = sim.dem().index_of(0), i1 = sim.dem().index_of(1);
  EXPECT_EQ(p.x[i0].x, 0.005);
  EXPECT_EQ(p.v[i0].x, 0.0);
  EXPECT_NEAR(p.x[i1].x, 0.015 + 0.1 * 0.01, 1e-15);
  EXPECT_EQ(p.omega[i1].z, 5.0);
  // traces.csv: a row per DEM step and grain, and the first instant.
  std::ifstream in(dir / "traces.csv");
  std::string line;
  long rows = 0;
  while (std::getline(in, line)) ++rows;
  const long dem_steps = std::lround(c.time.end / c.time.dem_step());
  EXPECT_EQ(rows, 1 + 2 * (dem_steps + 1));
}

TEST(CaseLanguageRun, KineticEnergyStopEndsTheRunAtAnOutputInstant) {
  io::test::TempDir dir;
  io::Case c = box_case();
  c.time.end = 1.0;
  c.dem.gravity = {0.0, 0.0, -9.81};
  // A grain dropped 1 mm onto the floor: it bounces (e = 0.5) and comes to rest.
  c.initial.grains = {{{0.015, 0.01, 0.004}, {}, {}, 0.0, dem::Motion::free}};
  c.stop.kinetic_energy_below = 1e-12;
  c.stop.after = 0.005;
  CaseRun run(c, dir.path());
  ASSERT_TRUE(run.sim.run());
  const Simulation& sim = run.sim;
  EXPECT_LT(sim.time(), 1.0);
  EXPECT_GE(sim.time(), 0.005);
  EXPECT_NE(sim.stop_reason().find("kinetic energy"), std::string::npos);
  const double t_out = sim.time() / c.output.every;
  EXPECT_NEAR(t_out, std::round(t_out), 1e-9);
  EXPECT_LT(sim.dem().kinetic_energy(), 1e-12);
}

}  // namespace
}  // namespace ibdem::app

namespace ibdem::app {
namespace {

// A parabolic inflow on a box face: walls across y, periodic across z. Oracle: the inflow's
// flux is the uniform one's, U times the face area (to round-off: the weights are normalised to
// mean 1), and the face speeds follow 6 s (1 - s) U across y (normalised by the discrete mean),
// uniform along z.
TEST(CaseLanguageRun, ParabolicInflowOnABoxFaceKeepsTheFluxAndItsShape) {
  io::test::TempDir dir;
  io::Case c = box_case();
  c.coupling.mode = io::CouplingMode::fluid;
  c.domain.upper = {0.02, 0.01, 0.01};
  c.grid.cell_size = 0.001;
  c.domain.faces[0] = {grid::BoxFaceKind::kInflow, grid::BoxFaceKind::kOutflow};
  c.domain.faces[2] = {grid::BoxFaceKind::kPeriodic, grid::BoxFaceKind::kPeriodic};
  c.inlet.velocity = 0.01;
  c.inlet.profile = io::InletConfig::Profile::parabolic;
  c.time.end = 0.002;
  CaseRun run(c, dir.path());
  ASSERT_TRUE(run.sim.run());
  const Simulation& sim = run.sim;
  const fluid::FluidSolver& f = *sim.fluid();
  EXPECT_NEAR(f.flow_rate(0, 0), 0.01 * 0.01 * 0.01, 1e-16);
  const grid::Layout& L = f.grid().layout();
  // Across y at z = 0: the weights 6 s (1 - s) at s = (j + 1/2)/10, over their mean.
  double mean = 0.0;
  for (int j = 0; j < 10; ++j) {
    const double s = (j + 0.5) / 10.0;
    mean += 6.0 * s * (1.0 - s) / 10.0;
  }
  for (int j = 0; j < 10; ++j) {
    const double s = (j + 0.5) / 10.0;
    const double expect = 0.01 * 6.0 * s * (1.0 - s) / mean;
    EXPECT_NEAR(f.u(0)[L.index(0, j, 0)], expect, 1e-14) << j;
    EXPECT_EQ(f.u(0)[L.index(0, j, 7)], f.u(0)[L.index(0, j, 0)]) << j;  // uniform along z
  }
}

}  // namespace
}  // namespace ibdem::app
