// Case reader: defaults, overrides, the [wall] fallback and the round trip through to_toml.
// Oracles: the paper's Table 4 and DESIGN §1-2 (values copied here with their source); the
// round trip is exact (shortest round-trip float text), so equality is exact, no tolerance.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "io/config/case.hpp"
#include "io/config/case_schema.hpp"

namespace ibdem::io {
namespace {

Case read(const std::string& text, std::vector<std::string> overrides = {}) {
  return read_case(text, overrides);
}

// Schnorr Filho, Lima & Franklin (2022), Table 4 ("Parameters used in the simulations"), and
// §2.2: D = 25.4 mm, dt_fluid = 1e-3 s, dt_DEM = 2e-5 s (50 substeps), 6 cells per diameter;
// DESIGN §2 for the elbow's coordinates.
TEST(CaseDefaults, EqualThePapersTable4) {
  const Case c;
  EXPECT_EQ(c.particles.diameter, 6e-3);
  EXPECT_EQ(c.particles.density, 1140.0);
  EXPECT_EQ(c.particles.material.youngs_modulus, 33e6);
  EXPECT_EQ(c.particles.material.poisson_ratio, 0.41);
  EXPECT_EQ(c.particles.material.restitution, 0.5);
  EXPECT_EQ(c.particles.material.friction, 0.25);
  EXPECT_EQ(c.fluid.density, 1000.0);
  EXPECT_EQ(c.fluid.viscosity, 1e-3);
  EXPECT_EQ(c.pipe.diameter, 0.0254);
  EXPECT_EQ(c.time.fluid_step, 1e-3);
  EXPECT_EQ(c.time.dem_substeps, 50);
  EXPECT_DOUBLE_EQ(c.time.dem_step(), 2e-5);
  EXPECT_EQ(c.grid.cells_per_diameter, 6.0);
  EXPECT_EQ(c.inlet.velocity, 0.06);
  EXPECT_EQ(c.insertion.rate, 50.0);
  // The wall is the particles' material (paper: "particles and wall").
  EXPECT_EQ(c.wall.youngs_modulus, 33e6);
  EXPECT_EQ(c.wall.poisson_ratio, 0.41);
  // DESIGN §2: 2.5 D straight, 90 degree bend of radius 1 D toward +z, 5 D straight.
  ASSERT_EQ(c.pipe.path.size(), 3u);
  EXPECT_EQ(std::get<geometry::StraightSpec>(c.pipe.path[0]).length, 0.0635);
  EXPECT_EQ(std::get<geometry::BendSpec>(c.pipe.path[1]).angle_deg, 90.0);
  EXPECT_EQ(std::get<geometry::BendSpec>(c.pipe.path[1]).radius, 0.0254);
  EXPECT_EQ(std::get<geometry::StraightSpec>(c.pipe.path[2]).length, 0.127);
  // DESIGN §2: the averaging regions.
  EXPECT_EQ(c.analysis.horizontal[0], 0.0381);
  EXPECT_EQ(c.analysis.horizontal[1], 0.0635);
  EXPECT_EQ(c.analysis.vertical[0], 0.0508);
  EXPECT_EQ(c.analysis.vertical[1], 0.0762);
  EXPECT_EQ(c.coupling.mode, CouplingMode::none);
  EXPECT_NO_THROW(validate(c));
}

TEST(CaseReader, EmptyFileGivesTheDefaults) { EXPECT_TRUE(same_case(read(""), Case{})); }

TEST(CaseReader, ReadsEveryKindOfValue) {
  const Case c = read(R"(
title = "test"
[pipe]
diameter = 0.03
origin = [1, 2, 3]
path = [ { straight = 0.1 }, { bend = 45, radius = 0.05, toward = [0, 1, 0] } ]
[inlet]
schedule = [[0.0, 0.06], [1.0, 0.08]]
[contact]
tangential_cap = "strict"
limit_force = true
[insertion]
seed = 42
speed = 0.1
)");
  EXPECT_EQ(c.title, "test");
  EXPECT_EQ(c.pipe.diameter, 0.03);
  EXPECT_EQ(c.pipe.origin, Vec3(1, 2, 3));
  ASSERT_EQ(c.pipe.path.size(), 2u);
  EXPECT_EQ(std::get<geometry::StraightSpec>(c.pipe.path[0]).length, 0.1);
  const auto& b = std::get<geometry::BendSpec>(c.pipe.path[1]);
  EXPECT_EQ(b.angle_deg, 45.0);
  EXPECT_EQ(b.radius, 0.05);
  EXPECT_EQ(b.toward, Vec3(0, 1, 0));
  ASSERT_EQ(c.inlet.schedule.size(), 2u);
  EXPECT_EQ(c.inlet.schedule[1].velocity, 0.08);
  EXPECT_DOUBLE_EQ(c.inlet.velocity_at(0.5), 0.07);  // linear between the two points
  EXPECT_EQ(c.inlet.velocity_at(5.0), 0.08);         // held after the last point
  EXPECT_EQ(c.inlet.max_velocity(), 0.08);
  EXPECT_EQ(c.contact.tangential_cap, dem::TangentialCap::strict);
  EXPECT_TRUE(c.contact.limit_force);
  EXPECT_EQ(c.insertion.seed, 42u);
  ASSERT_TRUE(c.insertion.speed.has_value());
  EXPECT_EQ(*c.insertion.speed, 0.1);
}

TEST(CaseReader, FluidDensityFeedsTheDemBuoyancy) {
  EXPECT_EQ(read("[fluid]\ndensity = 998.2\n").dem.fluid_density, 998.2);
}

TEST(CaseReader, WallTakesTheParticleValueOfEachOmittedKey) {
  const Case c = read("[particles]\nrestitution = 0.7\nfriction = 0.3\n[wall]\nfriction = 0.1\n");
  EXPECT_EQ(c.wall.restitution, 0.7);
  EXPECT_EQ(c.wall.friction, 0.1);
  EXPECT_EQ(c.wall.youngs_modulus, c.particles.material.youngs_modulus);
  EXPECT_TRUE(std::isinf(read("[wall]\nyoungs_modulus = inf\n").wall.youngs_modulus));
}

TEST(CaseOverrides, SetAnyKeyAndWinOverTheFile) {
  const Case c = read("[insertion]\nrate = 10\n[inlet]\nvelocity = 0.08\n",
                      {"insertion.rate=100", "pipe.diameter=0.03", "time.end=2",
                       "inlet.schedule=[[0,0.06],[1,0.07]]", "title=run 3",
                       " particles.friction = 0.3 ", "insertion.rate=120"});
  EXPECT_EQ(c.insertion.rate, 120.0);  // the last override wins
  EXPECT_EQ(c.pipe.diameter, 0.03);
  EXPECT_EQ(c.time.end, 2.0);
  ASSERT_EQ(c.inlet.schedule.size(), 2u);  // the schedule replaces the file's velocity
  EXPECT_EQ(c.inlet.schedule[1].velocity, 0.07);
  EXPECT_EQ(c.title, "run 3");  // bare text is taken for a string key
  EXPECT_EQ(c.particles.material.friction, 0.3);
  EXPECT_EQ(read("", {"title=\"quoted\""}).title, "quoted");
  const Case p = read("", {"pipe.path=[{ straight = 0.2 }, { bend = 30, radius = 0.05 }]"});
  ASSERT_EQ(p.pipe.path.size(), 2u);
  EXPECT_EQ(std::get<geometry::BendSpec>(p.pipe.path[1]).angle_deg, 30.0);
}

TEST(CaseReader, PathAlsoReadsAsAnArrayOfTables) {
  const Case c = read("[[pipe.path]]\nstraight = 0.2\n[[pipe.path]]\nbend = 60\nradius = 0.04\n");
  ASSERT_EQ(c.pipe.path.size(), 2u);
  EXPECT_EQ(std::get<geometry::StraightSpec>(c.pipe.path[0]).length, 0.2);
  EXPECT_EQ(std::get<geometry::BendSpec>(c.pipe.path[1]).radius, 0.04);
}

TEST(CaseRoundTrip, DefaultCaseReadsBackEqual) {
  const Case c;
  EXPECT_TRUE(same_case(read(to_toml(c)), c));
}

TEST(CaseRoundTrip, NonDefaultCaseReadsBackEqual) {
  const Case c = read(R"(
title = "quotes \" and \\ and tab\t"
[pipe]
path = [ { straight = 0.05 }, { bend = 30.000000000000004, radius = 0.04, toward = [0, -1, 0.5] },
         { straight = 0.1 } ]
[inlet]
schedule = [[0.0, 0.06], [0.1, 0.1], [2.0, 0.16]]
[wall]
youngs_modulus = inf
[insertion]
speed = 0.123456789012345678
end_time = 3.0
)");
  const std::string text = to_toml(c);
  EXPECT_TRUE(same_case(read(text), c)) << text;
}

// Every key, set to a value unlike its default, survives to_toml -> read_case: proves each schema
// entry is bound to a member, written, and read back (also for keys added later).
TEST(CaseRoundTrip, EveryKeySurvivesTheRoundTrip) {
  int exercised = 0;
  for (const auto& e : case_schema()) {
    std::string value;
    if (e.type == "float")
      value = "0.0123456789012345";
    else if (e.type == "integer")
      value = "7";
    else if (e.type == "boolean")
      value = e.write(Case{}) == "true" ? "false" : "true";
    else if (e.type == "array of 3 floats")
      value = "[0.1, -0.2, 0.3]";
    else if (e.type == "array of 2 floats")
      value = "[0.01, 0.02]";
    else if (e.type == "array of [t, u]")
      value = "[[0, 0.01], [1, 0.02]]";
    else if (e.type == "array of inline tables")
      value = "[{ straight = 0.5 }]";
    else if (e.type == "array of planes")
      value = "[{ point = [0, 0, 0.01], normal = [0, 0, 1] }]";
    else if (e.type == "array of grains")
      value = "[{ position = [0.01, 0, 0], velocity = [0, 0, -0.1], motion = \"prescribed\" }]";
    else if (e.type == "lattice table")
      value =
          "{ lower = [0, 0, 0], upper = [0.01, 0.01, 0.01], spacing = 0.007, "
          "arrangement = \"fcc\" }";
    else if (e.type == "array of integers")
      value = "[0, 3]";
    else if (e.doc.find(" | ") != std::string::npos) {
      // A choice: its last listed name, which is not the default (the first).
      const auto q1 = e.doc.rfind('"');
      const auto q0 = e.doc.rfind('"', q1 - 1);
      value = e.doc.substr(q0, q1 - q0 + 1);
    } else if (e.type == "string")
      value = "\"a \\\"title\\\"\"";
    ASSERT_FALSE(value.empty()) << e.key << ": add its type to this test";
    const std::vector<std::string> o = {e.key + "=" + value};
    const Case c = read_case("", o);
    EXPECT_FALSE(e.equal(c, Case{})) << e.key << " is not bound to a member";
    EXPECT_TRUE(same_case(read(to_toml(c)), c)) << e.key << "\n" << to_toml(c);
    ++exercised;
  }
  EXPECT_EQ(exercised, static_cast<int>(case_schema().size()));
}

TEST(CaseFile, ElbowDemCaseIsValidAndIsThePapersCaseII) {
  const Case c = read_case_file(std::string(IBDEM_SOURCE_DIR) + "/cases/elbow_dem.toml");
  EXPECT_NO_THROW(validate(c));
  EXPECT_EQ(c.coupling.mode, CouplingMode::none);
  EXPECT_EQ(c.inlet.velocity, 0.06);
  EXPECT_EQ(c.insertion.rate, 50.0);
  EXPECT_EQ(c.time.end, 10.0);
}

TEST(CaseFileDocs, CommittedReferenceIsUpToDate) {
  const std::string generated = case_file_reference_markdown();
  std::ifstream in(std::string(IBDEM_SOURCE_DIR) + "/docs/case-file.md");
  std::stringstream committed;
  committed << in.rdbuf();
  if (committed.str() != generated) {
    const std::string out = std::string(IBDEM_BINARY_DIR) + "/case-file.md";
    std::ofstream(out) << generated;
    FAIL() << "docs/case-file.md is stale: regenerate it with `ibdem show-config --doc > "
              "docs/case-file.md`, or `cp "
           << out << " docs/case-file.md` (written just now)";
  }
}

}  // namespace
}  // namespace ibdem::io
