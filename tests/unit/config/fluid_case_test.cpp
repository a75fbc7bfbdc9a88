// The single-phase fluid in the case file (coupling.mode = "fluid") and `ibdem check`'s fluid
// numbers. Oracles: the rules of case_validation.cpp evaluated by hand for the paper's elbow
// (D = 25.4 mm, d = 6 mm, U = 0.06 m/s, nu = 1e-6 m2/s): grid.cell_size = 4 mm gives D/h = 6.35
// < 8; time.fluid_step = 0.02 s at h = 1 mm gives the Courant number 2 U dt / h = 2.4 > 0.5
// (fixed steps only) and a DEM step 0.02 / 50 = 4e-4 s, far above a fifth of the 4.2e-4 s Hertz
// time (DESIGN §1), which matters only when there are grains. The grid of `ibdem check` at
// h = 2.54 mm is the rule of fluid/pipe_grid.hpp worked by hand: nx = round16(ceil(0.1143 / h)
// + 1) = 48, ny = round16(ceil(0.0254 / h) + 2) = 16, nz = round16(ceil(0.1651 / h) + 1) = 80;
// its fluid-cell count is checked against the pipe's volume pi D^2 / 4 L / h^3 (L = 0.2304 m)
// within 10 %, the staircase error of cell centres at D/h = 10 (a few per cent). Texts are
// compared at the 4 significant digits the command prints.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "app/check_command.hpp"
#include "core/constants.hpp"
#include "core/error.hpp"
#include "io/config/case.hpp"

namespace ibdem::io {
namespace {

Case rc(std::vector<std::string> overrides) { return read_case("", overrides); }

void expect_error(const std::function<void()>& f, const std::string& key,
                  const std::string& reason_part) {
  try {
    f();
    ADD_FAILURE() << "no error; expected one for " << key;
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), key) << e.what();
    EXPECT_NE(e.reason().find(reason_part), std::string::npos) << e.what();
  }
}

void invalid(std::vector<std::string> o, const std::string& key, const std::string& reason) {
  const Case c = rc(std::move(o));
  expect_error([&] { validate(c); }, key, reason);
}

TEST(FluidCase, ModeFluidIsValidAndRoundTrips) {
  const Case c =
      rc({"coupling.mode=\"fluid\"", "grid.cell_size=0.00254", "fluid.step_control=\"adaptive\"",
          "fluid.cfl=0.2", "fluid.poisson_tolerance=1e-9", "fluid.poisson_max_iterations=50",
          "output.fluid_every=0.1", "output.average_start=4"});
  EXPECT_NO_THROW(validate(c));
  EXPECT_EQ(c.coupling.mode, CouplingMode::fluid);
  EXPECT_EQ(c.fluid.step_control, fluid::StepControl::kCflAdaptive);
  EXPECT_EQ(cell_size(c), 0.00254);
  EXPECT_TRUE(same_case(read_case(to_toml(c)), c));
  // Defaults: fixed step, no fluid images, no averages; h = d / cells_per_diameter.
  const Case d;
  EXPECT_EQ(d.fluid.step_control, fluid::StepControl::kFixed);
  EXPECT_EQ(d.output.fluid_every, 0.0);
  EXPECT_TRUE(std::isinf(d.output.average_start));
  EXPECT_EQ(cell_size(d), 0.006 / 6.0);
  EXPECT_TRUE(same_case(read_case(to_toml(d)), d));
}

TEST(FluidCase, ResolvedNeedsTwoCellsPerDiameterAndReadsItsForceModel) {
  invalid({"coupling.mode=\"resolved\"", "grid.cells_per_diameter=1.9"}, "grid.cells_per_diameter",
          "2 cells per diameter");
  EXPECT_NO_THROW(validate(rc({"coupling.mode=\"resolved\"", "grid.cells_per_diameter=2.5"})));
  const Case c = rc({"coupling.mode=\"resolved\"", "coupling.force_model=\"paper\"",
                     "coupling.internal_fluid=false"});
  EXPECT_EQ(c.coupling.force_model, coupling::ForceModel::paper);
  EXPECT_FALSE(c.coupling.internal_fluid);
  EXPECT_TRUE(same_case(read_case(to_toml(c)), c));
  expect_error([] { rc({"coupling.force_model=\"lagrangian\""}); }, "coupling.force_model", "");
}

TEST(FluidCase, CellSizeOverridesCellsPerDiameterInTheGridRule) {
  invalid({"grid.cell_size=0.004"}, "grid.cell_size", "D/h = 6.35");
  invalid({"grid.cell_size=-0.001"}, "grid.cell_size", "> 0");
  // cells_per_diameter = 1.8 alone fails (D/h = 7.62), the override rescues it.
  invalid({"grid.cells_per_diameter=1.8"}, "grid.cells_per_diameter", "cannot resolve");
  EXPECT_NO_THROW(validate(rc({"grid.cells_per_diameter=1.8", "grid.cell_size=0.00254"})));
}

TEST(FluidCase, SolverKeysAreChecked) {
  invalid({"fluid.cfl=0.6"}, "fluid.cfl", "(0, 0.5]");
  invalid({"fluid.cfl=0"}, "fluid.cfl", "(0, 0.5]");
  invalid({"fluid.poisson_tolerance=1"}, "fluid.poisson_tolerance", "(0, 1)");
  invalid({"fluid.poisson_max_iterations=0"}, "fluid.poisson_max_iterations", ">= 1");
  invalid({"output.fluid_every=-0.1"}, "output.fluid_every", ">= 0");
  invalid({"output.average_start=-1"}, "output.average_start", ">= 0");
  expect_error([] { (void)rc({"fluid.step_control=\"rk3\""}); }, "fluid.step_control",
               "unknown choice");
}

TEST(FluidCase, AdaptiveStepLiftsOnlyTheCourantRuleAndFluidModeTheDemRule) {
  // (output.every = 0.1: a whole number of the 0.02-s steps, as every output interval must be.)
  const std::vector<std::string> big_step = {"time.fluid_step=0.02", "coupling.mode=\"fluid\"",
                                             "output.every=0.1"};
  invalid(big_step, "time.fluid_step", "Courant number");
  auto adaptive = big_step;
  adaptive.push_back("fluid.step_control=\"adaptive\"");
  EXPECT_NO_THROW(validate(rc(adaptive)));
  // With grains (mode "none") the DEM step rule still applies.
  invalid({"time.fluid_step=0.02", "output.every=0.1", "fluid.step_control=\"adaptive\""},
          "time.dem_substeps", "Hertz contact time");
  // The viscous limit on time.fluid_step applies to fixed steps (nu dt / h^2 = 1e-3 * 1e-3 /
  // 1e-6 = 1); adaptive sub-steps keep fluid.diffusion_number themselves.
  invalid({"coupling.mode=\"fluid\"", "fluid.viscosity=1.0"}, "time.fluid_step", "viscous number");
  EXPECT_NO_THROW(validate(
      rc({"coupling.mode=\"fluid\"", "fluid.step_control=\"adaptive\"", "fluid.viscosity=1.0"})));
  invalid({"fluid.step_control=\"adaptive\"", "fluid.diffusion_number=0.1"},
          "fluid.diffusion_number", "1/12");
}

TEST(FluidCase, FluidGridNeedsOpenEndsOnBoxFaces) {
  // An inlet tangent off the axes: fine for the DEM, not for the fluid grid.
  const std::vector<std::string> oblique = {"pipe.direction=[1.0, 1.0, 0.0]"};
  EXPECT_NO_THROW(validate(rc(oblique)));
  auto fluid = oblique;
  fluid.push_back("coupling.mode=\"fluid\"");
  invalid(fluid, "pipe.path", "coordinate axes");
  // A straight pipe must be a whole number of cells long: 0.1 m is 40 cells of 2.5 mm, not of
  // 2.4 mm (41.67).
  const std::string straight = "pipe.path=[{ straight = 0.1 }]";
  EXPECT_NO_THROW(validate(rc({straight, "coupling.mode=\"fluid\"", "grid.cell_size=0.0025",
                               "insertion.region_length=0.0254"})));
  invalid({straight, "coupling.mode=\"fluid\"", "grid.cell_size=0.0024"}, "grid.cell_size",
          "whole number of cells");
}

std::string four_digits(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

TEST(FluidCase, CheckPrintsTheFluidSolversNumbers) {
  const double h = 0.00254, big_d = 0.0254;
  const Case c = rc({"coupling.mode=\"fluid\"", "grid.cell_size=0.00254"});
  std::ostringstream out;
  ASSERT_EQ(app::check_command(c, out), 0);
  const std::string s = out.str();
  EXPECT_NE(s.find("48 x 16 x 80 = 6.144e+04 cells"), std::string::npos) << s;
  EXPECT_NE(s.find("[insertion] ignored"), std::string::npos) << s;
  const double re = 0.06 * big_d / 1e-6, courant = 2.0 * 0.06 * 1e-3 / h;
  const double viscous = 1e-6 * 1e-3 / (h * h);
  for (const double v : {re, courant, viscous, big_d / h})
    EXPECT_NE(s.find(four_digits(v)), std::string::npos) << four_digits(v) << "\n" << s;
  // "fluid cells" row: the solver's count.
  const auto at = s.find("  fluid cells  ");
  ASSERT_NE(at, std::string::npos) << s;
  const double count = std::stod(s.substr(s.find_first_of("0123456789", at)));
  const double length = 0.0635 + 0.0254 * kPi / 2.0 + 0.127;
  const double volume_cells = kPi / 4.0 * big_d * big_d * length / (h * h * h);
  EXPECT_NEAR(count, volume_cells, 0.1 * volume_cells) << s;
}

}  // namespace
}  // namespace ibdem::io
