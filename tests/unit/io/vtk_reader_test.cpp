// VTK and LAMMPS-dump files opened by real readers. Oracle: VTK 9's own vtkXMLPolyDataReader and
// vtkXMLImageDataReader (Debian python3-vtk9, driven by tests/tools/check_vtk.py) must read back
// the counts, array names and values the test wrote; the dump is parsed by the same script
// (column count per row, values). Values are compared exactly: .vtp/.vti hold raw Float64 and the
// dump holds shortest round-trip text, so any difference is a bug, not rounding. The VTK part is
// skipped (with the reason) only when /usr/bin/python3 cannot import VTK.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "core/rng.hpp"
#include "io/dump/lammps_dump_writer.hpp"
#include "io/vtk/pvd_series.hpp"
#include "io/vtk/vtk_image_data_writer.hpp"
#include "io/vtk/vtk_poly_data_writer.hpp"
#include "temp_dir.hpp"

namespace ibdem::io {
namespace {

const std::string kPython = "/usr/bin/python3";
const std::string kScript = std::string(IBDEM_SOURCE_DIR) + "/tests/tools/check_vtk.py";

bool python_has_vtk() {
  const std::string cmd =
      kPython + " -c 'import vtkmodules.vtkIOXML, vtkmodules.vtkCommonCore' >/dev/null 2>&1";
  return std::system(cmd.c_str()) == 0;
}
bool python_exists() { return std::system((kPython + " -c 0 >/dev/null 2>&1").c_str()) == 0; }

/// Run check_vtk.py with the expectations JSON; returns "" on success, else its output.
std::string run_check(const test::TempDir& dir, const std::string& expect_json,
                      const std::vector<std::filesystem::path>& files) {
  const auto expect = dir / "expect.json";
  std::ofstream(expect) << expect_json;
  std::string cmd = kPython + " " + kScript + " --expect " + expect.string();
  for (const auto& f : files) {
    cmd += ' ';
    cmd += f.string();
  }
  const auto log = dir / "check.log";
  cmd += " >" + log.string() + " 2>&1";
  const int rc = std::system(cmd.c_str());
  std::ifstream in(log);
  std::stringstream s;
  s << in.rdbuf();
  return rc == 0 ? "" : "check_vtk.py failed:\n" + s.str();
}

std::string num(double x) { return format_number(x); }
/// JSON pieces for check_vtk.py's expectations (see its header).
std::string entry(const std::filesystem::path& file, const std::string& body) {
  return "\"" + file.string() + "\": {" + body + "}";
}
std::string value(const char* where, const char* array, std::size_t index, const std::string& v) {
  return std::string(R"({"where": ")") + where + R"(", "array": ")" + array + R"(", "index": )" +
         std::to_string(index) + R"(, "value": )" + v + "}";
}
std::string values(const std::vector<std::string>& items) {
  std::string r = R"("values": [)";
  for (std::size_t i = 0; i < items.size(); ++i) r += (i ? ", " : "") + items[i];
  return r + "]";
}
std::string vec(const Vec3& v) { return "[" + num(v.x) + "," + num(v.y) + "," + num(v.z) + "]"; }

/// A small granular sample: grains with ids, types, velocities, radii; contacts between them.
struct Sample {
  explicit Sample(int n, int n_contacts) {
    Rng rng(11);
    for (int i = 0; i < n; ++i) {
      pos.push_back({rng.uniform(0, 0.1), rng.uniform(-0.0127, 0.0127), rng.uniform(0, 0.05)});
      vel.push_back({rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)});
      omega.push_back({rng.uniform(-9, 9), rng.uniform(-9, 9), rng.uniform(-9, 9)});
      radius.push_back(0.003 * (1 + 0.1 * rng.uniform()));
      id.push_back(1000 + 3 * i);
      type.push_back(1 + i % 2);
      quadrant.push_back(i % 4 - 1);
    }
    for (int c = 0; c < n_contacts; ++c) {
      const auto a = static_cast<std::int64_t>(rng.next_u64() % n);
      const auto b = (a + 1 + static_cast<std::int64_t>(rng.next_u64() % (n - 1))) % n;
      line_points.push_back(a);
      line_points.push_back(b);
      force.push_back({rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)});
      fn.push_back(norm(force.back()));
    }
  }
  std::vector<Vec3> pos, vel, omega, force;
  std::vector<double> radius, fn;
  std::vector<std::int64_t> id, type, line_points;
  std::vector<std::int32_t> quadrant;
};

TEST(VtkFiles, ReadBackByVtkReaders) {
  if (!python_has_vtk())
    GTEST_SKIP() << kPython << " cannot import vtk (install python3-vtk9 to run this test)";
  test::TempDir dir;
  const Sample s(40, 25);
  std::filesystem::create_directories(dir / "particles");

  // Grains as points with vertex cells and point arrays.
  VtkPolyData grains;
  grains.points = s.pos;
  grains.point_data = {Column("id", std::span<const std::int64_t>(s.id)),
                       Column("velocity", std::span<const Vec3>(s.vel)),
                       Column("radius", std::span<const double>(s.radius)),
                       Column("quadrant", std::span<const std::int32_t>(s.quadrant))};
  grains.time = 0.25;
  const auto grains_file = dir / "particles" / "particles.5.vtp";
  write_vtp(grains_file, grains);

  // The force network: the same points, one line per contact, cell arrays.
  VtkPolyData net;
  net.points = s.pos;
  net.vertex_cells = false;
  net.line_points = s.line_points;
  net.cell_data = {Column("normal_force", std::span<const double>(s.fn)),
                   Column("force", std::span<const Vec3>(s.force))};
  const auto net_file = dir / "contacts.vtp";
  write_vtp(net_file, net);

  // Vertex cells and lines in one file: cell arrays cover the vertices first, then the lines.
  VtkPolyData mixed = net;
  mixed.vertex_cells = true;
  std::vector<std::int64_t> kind(mixed.n_cells(), 0);
  for (std::size_t i = s.pos.size(); i < kind.size(); ++i) kind[i] = 1;
  mixed.cell_data = {Column("kind", std::span<const std::int64_t>(kind))};
  const auto mixed_file = dir / "mixed.vtp";
  write_vtp(mixed_file, mixed);

  // No grains yet (t = 0 of a run): must still be a valid file.
  VtkPolyData empty;
  empty.point_data = {Column("radius", std::span<const double>{})};
  const auto empty_file = dir / "particles" / "particles.0.vtp";
  write_vtp(empty_file, empty);

  // A 4 x 3 x 2 grid with a scalar and a vector cell field, i fastest.
  VtkImageData grid;
  grid.origin = {-0.01, -0.02, 0.5};
  grid.spacing = {0.001, 0.002, 0.004};
  grid.cells = {4, 3, 2};
  std::vector<double> p(grid.n_cells());
  std::vector<Vec3> u(grid.n_cells());
  for (std::size_t c = 0; c < p.size(); ++c) {
    p[c] = 100.0 + static_cast<double>(c);
    u[c] = {0.1 * static_cast<double>(c), -1.0, 1.0 / 3.0};
  }
  grid.cell_data = {Column("p", std::span<const double>(p)), Column("u", std::span<const Vec3>(u))};
  grid.time = 0.25;
  const auto grid_file = dir / "fluid.vti";
  write_vti(grid_file, grid);

  const auto pvd_file = dir / "particles.pvd";
  PvdSeries pvd(pvd_file);
  pvd.add(0.0, empty_file);
  pvd.add(0.25, grains_file);
  EXPECT_FALSE(dir.has_tmp_files());

  const std::size_t k = 17, c = 9, cell = 3 + 4 * (2 + 3 * 1);  // cell (3, 2, 1)
  const Vec3 centre{grid.origin.x + 3.5 * grid.spacing.x, grid.origin.y + 2.5 * grid.spacing.y,
                    grid.origin.z + 1.5 * grid.spacing.z};
  const std::string i17 = std::to_string(k), i9 = std::to_string(c), ic = std::to_string(cell);
  const std::string ends = "[" + std::to_string(s.line_points[2 * c]) + "," +
                           std::to_string(s.line_points[2 * c + 1]) + "]";
  std::string json = "{";
  json += entry(grains_file,
                R"("points": 40, "verts": 40, "lines": 0, "time": 0.25,
                   "point_arrays": {"id": 1, "velocity": 3, "radius": 1, "quadrant": 1},
                   "point_coords": [{"index": )" +
                    i17 + R"(, "value": )" + vec(s.pos[k]) + "}]," +
                    values({value("point", "velocity", k, vec(s.vel[k])),
                            value("point", "id", 39, "[" + std::to_string(s.id[39]) + "]"),
                            value("point", "radius", 0, "[" + num(s.radius[0]) + "]"),
                            value("point", "quadrant", 4, "[-1]")}));
  json += "," + entry(net_file,
                      R"("points": 40, "cells": 25, "verts": 0, "lines": 25,
                         "cell_arrays": {"normal_force": 1, "force": 3},
                         "line_ends": [{"cell": )" +
                          i9 + R"(, "value": )" + ends + "}]," +
                          values({value("cell", "force", c, vec(s.force[c])),
                                  value("cell", "normal_force", 24, "[" + num(s.fn[24]) + "]")}));
  json +=
      "," + entry(mixed_file,
                  R"("cells": 65, "verts": 40, "lines": 25,
                         "line_ends": [{"cell": 49, "value": )" +
                      ends + "}]," +
                      values({value("cell", "kind", 39, "[0]"), value("cell", "kind", 40, "[1]")}));
  json += "," + entry(empty_file, R"("points": 0, "cells": 0, "point_arrays": {"radius": 1})");
  json += "," + entry(grid_file,
                      R"("dimensions": [5, 4, 3], "cells": 24, "time": 0.25,
                         "cell_arrays": {"p": 1, "u": 3}, "origin": )" +
                          vec(grid.origin) + R"(, "spacing": )" + vec(grid.spacing) +
                          R"(, "cell_centres": [{"index": )" + ic + R"(, "value": )" + vec(centre) +
                          "}]," +
                          values({value("cell", "p", cell, "[" + num(p[cell]) + "]"),
                                  value("cell", "u", 23, vec(u[23]))}));
  json += "," + entry(pvd_file, R"("times": [0, 0.25],
                  "files": ["particles/particles.0.vtp", "particles/particles.5.vtp"])");
  json += "}";
  EXPECT_EQ(
      run_check(dir, json, {grains_file, net_file, mixed_file, empty_file, grid_file, pvd_file}),
      "");
}

TEST(VtkFiles, CheckerRejectsWrongExpectations) {
  // The checker must be able to fail: a wrong count and a wrong value are reported.
  if (!python_has_vtk())
    GTEST_SKIP() << kPython << " cannot import vtk (install python3-vtk9 to run this test)";
  test::TempDir dir;
  const Sample s(5, 2);
  VtkPolyData d;
  d.points = s.pos;
  d.point_data = {Column("radius", std::span<const double>(s.radius))};
  const auto f = dir / "a.vtp";
  write_vtp(f, d);
  EXPECT_NE(run_check(dir, "{\"" + f.string() + "\": {\"points\": 6}}", {f}), "");
  EXPECT_NE(run_check(dir,
                      "{\"" + f.string() +
                          "\": {\"values\": [{\"where\": \"point\", "
                          "\"array\": \"radius\", \"index\": 0, \"value\": [1]}]}}",
                      {f}),
            "");
  std::ofstream(dir / "bad.vtp") << "<VTKFile type=\"PolyData\"><PolyData><Piece";
  EXPECT_NE(run_check(dir, "{}", {dir / "bad.vtp"}), "");
}

TEST(VtkFiles, BadSizesAreErrors) {
  const Sample s(5, 2);
  VtkPolyData d;
  d.points = s.pos;
  d.point_data = {Column("radius", std::span<const double>(s.radius).first(4))};
  EXPECT_THROW(write_vtp("/nonexistent/never.vtp", d), Error);
  d.point_data.clear();
  const std::vector<std::int64_t> bad_line{0, 5};
  d.line_points = bad_line;
  EXPECT_THROW(write_vtp("/nonexistent/never.vtp", d), Error);
  VtkImageData g;
  g.cells = {2, 2, 2};
  const std::vector<double> seven(7);
  g.cell_data = {Column("p", std::span<const double>(seven))};
  EXPECT_THROW(write_vti("/nonexistent/never.vti", g), Error);
}

LammpsDumpFrame dump_frame(const Sample& s) {
  LammpsDumpFrame f;
  f.step = 1200;
  f.box_lo = {0, -0.0127, 0};
  f.box_hi = {0.1, 0.0127, 0.05};
  f.id = Column("id", std::span<const std::int64_t>(s.id));
  f.type = Column("type", std::span<const std::int64_t>(s.type));
  f.position = s.pos;
  f.velocity = s.vel;
  f.radius = s.radius;
  f.extra = {Column("omega", std::span<const Vec3>(s.omega)),
             Column("quadrant", std::span<const std::int32_t>(s.quadrant))};
  return f;
}

TEST(LammpsDump, ParsesWithColumnsAndValues) {
  if (!python_exists()) GTEST_SKIP() << kPython << " not found";
  test::TempDir dir;
  const Sample s(30, 0);
  const LammpsDumpFrame f = dump_frame(s);
  const auto file = lammps_dump_path(dir.path(), "particles", f.step);
  EXPECT_EQ(file.filename(), "particles.1200.txt");
  write_lammps_dump(file, f);
  EXPECT_FALSE(dir.has_tmp_files());
  const std::string json =
      "{" +
      entry(file,
            R"("timestep": 1200, "atoms": 30,
               "columns": ["id", "type", "x", "y", "z", "vx", "vy", "vz", "radius",
                           "omegax", "omegay", "omegaz", "quadrant"],
               "box": [[0, 0.1], [-0.0127, 0.0127], [0, 0.05]],
               "values": [{"row": 29, "column": "id", "value": )" +
                std::to_string(s.id[29]) + R"(}, {"row": 4, "column": "vy", "value": )" +
                num(s.vel[4].y) + R"(}, {"row": 7, "column": "omegaz", "value": )" +
                num(s.omega[7].z) + R"(}, {"row": 0, "column": "radius", "value": )" +
                num(s.radius[0]) + R"(}, {"row": 1, "column": "type", "value": 2},
                          {"row": 4, "column": "quadrant", "value": -1}])") +
      "}";
  EXPECT_EQ(run_check(dir, json, {file}), "");
}

TEST(LammpsDump, MismatchedColumnIsAnError) {
  const Sample s(6, 0);
  LammpsDumpFrame f = dump_frame(s);
  f.radius = std::span<const double>(s.radius).first(5);
  EXPECT_THROW(write_lammps_dump("/nonexistent/x.txt", f), Error);
  f = dump_frame(s);
  f.id = Column("id", std::span<const double>(s.radius));
  EXPECT_THROW(write_lammps_dump("/nonexistent/x.txt", f), Error);
}

TEST(VtkFiles, TenThousandGrainsWellUnderFiftyMilliseconds) {
  // Budget from the io brief: < 50 ms per particle output of 10,000 grains (binary VTK); the
  // best of 3 is taken so that another process on the machine does not decide the result.
  test::TempDir dir;
  const Sample s(10000, 20000);
  VtkPolyData d;
  d.points = s.pos;
  d.point_data = {Column("id", std::span<const std::int64_t>(s.id)),
                  Column("type", std::span<const std::int64_t>(s.type)),
                  Column("velocity", std::span<const Vec3>(s.vel)),
                  Column("omega", std::span<const Vec3>(s.omega)),
                  Column("radius", std::span<const double>(s.radius))};
  VtkPolyData net;
  net.points = s.pos;
  net.vertex_cells = false;
  net.line_points = s.line_points;
  net.cell_data = {Column("normal_force", std::span<const double>(s.fn)),
                   Column("force", std::span<const Vec3>(s.force))};
  const LammpsDumpFrame f = dump_frame(s);
  using clock = std::chrono::steady_clock;
  double best_vtp = 1e9, best_net = 1e9, best_dump = 1e9;
  for (int rep = 0; rep < 3; ++rep) {
    const auto t0 = clock::now();
    write_vtp(dir / "particles.vtp", d);
    const auto t1 = clock::now();
    write_vtp(dir / "contacts.vtp", net);
    const auto t2 = clock::now();
    write_lammps_dump(dir / "particles.0.txt", f);
    const auto t3 = clock::now();
    best_vtp = std::min(best_vtp, std::chrono::duration<double, std::milli>(t1 - t0).count());
    best_net = std::min(best_net, std::chrono::duration<double, std::milli>(t2 - t1).count());
    best_dump = std::min(best_dump, std::chrono::duration<double, std::milli>(t3 - t2).count());
  }
  std::cout << "10000 grains: particles.vtp " << best_vtp << " ms ("
            << std::filesystem::file_size(dir / "particles.vtp")
            << " B), 20000 contacts: " << best_net << " ms, LAMMPS dump " << best_dump << " ms ("
            << std::filesystem::file_size(dir / "particles.0.txt") << " B)\n";
#ifdef NDEBUG
  EXPECT_LT(best_vtp, 50.0);
  EXPECT_LT(best_net, 50.0);
#endif
}

}  // namespace
}  // namespace ibdem::io
