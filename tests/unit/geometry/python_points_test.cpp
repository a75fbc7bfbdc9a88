// The Python pipe (python/ibdem/pipe.py, used by every analysis) against the C++ PipePath on
// shared points. Oracle: python/ibdem/tests/data/pipe_points.csv, the Python answers
// (PipeGeometry.query: arc length of the nearest point of the extended centreline, signed wall
// distance, segment index; PipeGeometry.inside) for 300 points around each of three pipes,
// written by python/ibdem/tests/pipe_cases.py, whose PIPES are the specs below, by name; the
// Python test test_pipe.py checks that the file is what the Python code computes now, so a
// change of either side fails one of the two tests. Tolerances: 1e-12 m in s and distance (both
// evaluate the same closed forms in doubles, in a different order: a few ulps of 0.1 m values);
// the segment index is compared away from the joints (|s - joint| > 1e-9 m), where the two
// sides may pick either segment of equal distance; inside = signed distance < 0, not before the
// inlet plane when the nearest point is on the first segment (or the ray before it) and not past
// the outlet plane when it is on the last (a path that turns by more than 180 degrees crosses
// its own end planes elsewhere), compared away from the wall and the planes (1e-12 m).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "geometry/pipe_path.hpp"

namespace {

using ibdem::Vec3;
using ibdem::geometry::BendSpec;
using ibdem::geometry::PipePath;
using ibdem::geometry::PipeSpec;
using ibdem::geometry::StraightSpec;

std::map<std::string, PipeSpec> shared_pipes() {
  std::map<std::string, PipeSpec> m;
  m["elbow"] = PipeSpec::paper_elbow();
  PipeSpec s;
  s.diameter = 0.02;
  s.origin = {0.01, -0.02, 0.03};
  s.direction = {1.0, 1.0, 0.0};
  s.path = {StraightSpec{0.05}, BendSpec{60.0, 0.04, Vec3{0.0, 0.0, 1.0}},
            BendSpec{120.0, 0.03, Vec3{0.0, 1.0, -1.0}}, StraightSpec{0.02}};
  m["s_bend"] = s;
  PipeSpec b;
  b.diameter = 0.01;
  b.origin = {0.0, 0.0, 0.0};
  b.direction = {0.0, 0.0, 1.0};
  b.path = {BendSpec{45.0, 0.02, Vec3{1.0, 0.0, 0.0}}, BendSpec{200.0, 0.025, Vec3{0.0, 1.0, 0.0}}};
  m["bends_only"] = b;
  return m;
}

struct Row {
  std::string pipe;
  Vec3 x;
  double s = 0.0, sd = 0.0;
  int segment = 0, inside = 0;
};

std::vector<Row> read_rows(const std::string& path) {
  std::ifstream in(path);
  std::vector<Row> rows;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string f[8];
    for (auto& v : f) std::getline(ss, v, ',');
    Row r;
    r.pipe = f[0];
    r.x = {std::stod(f[1]), std::stod(f[2]), std::stod(f[3])};
    r.s = std::stod(f[4]);
    r.sd = std::stod(f[5]);
    r.segment = std::stoi(f[6]);
    r.inside = std::stoi(f[7]);
    rows.push_back(r);
  }
  return rows;
}

TEST(PythonPipe, SharedPointsAgreeWithPipePath) {
  const auto rows = read_rows(std::string(IBDEM_SOURCE_DIR) + "/python/ibdem/tests/data/pipe_points.csv");
  ASSERT_EQ(rows.size(), 900u);
  const auto specs = shared_pipes();
  std::map<std::string, PipePath> paths;
  for (const auto& [name, spec] : specs) paths.emplace(name, PipePath(spec));
  int compared_segments = 0, compared_inside = 0;
  for (const Row& r : rows) {
    ASSERT_TRUE(paths.count(r.pipe)) << r.pipe;
    const PipePath& p = paths.at(r.pipe);
    const auto q = p.query(r.x);
    EXPECT_NEAR(q.center.s, r.s, 1e-12) << r.pipe << " at " << r.x.x << "," << r.x.y << "," << r.x.z;
    EXPECT_NEAR(q.signed_distance, r.sd, 1e-12) << r.pipe;
    bool near_joint = std::abs(q.center.s) < 1e-9 || std::abs(q.center.s - p.length()) < 1e-9;
    for (const auto& sg : p.segments()) {
      near_joint = near_joint || std::abs(q.center.s - sg.s0) < 1e-9 ||
                   std::abs(q.center.s - sg.s0 - sg.length) < 1e-9;
    }
    if (!near_joint) {
      EXPECT_EQ(q.center.segment, r.segment) << r.pipe << " s = " << q.center.s;
      ++compared_segments;
    }
    const auto in = p.inlet(), out = p.outlet();
    const double a = dot(r.x - in.point, in.normal), b = dot(r.x - out.point, out.normal);
    if (std::abs(q.signed_distance) > 1e-12 && std::abs(a) > 1e-12 && std::abs(b) > 1e-12) {
      const int n = p.segment_count();
      const int k = std::clamp(q.center.segment, 0, n - 1);
      const int inside =
          q.signed_distance < 0.0 && !(k == 0 && a < 0.0) && !(k == n - 1 && b > 0.0) ? 1 : 0;
      EXPECT_EQ(inside, r.inside) << r.pipe << " at " << r.x.x << "," << r.x.y << "," << r.x.z;
      ++compared_inside;
    }
  }
  EXPECT_GT(compared_segments, 850);
  EXPECT_GT(compared_inside, 850);
}

}  // namespace
