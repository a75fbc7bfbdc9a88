// RunDomain (run_domain.hpp).
#include "app/run_domain.hpp"

#include <cmath>
#include <string>

#include "core/error.hpp"
#include "io/config/toml_text.hpp"

namespace ibdem::app {

namespace {

using grid::BoxFaceKind;

const char* kAxis = "xyz";

}  // namespace

RunDomain make_run_domain(const io::Case& c) {
  RunDomain d;
  d.config = c.domain;
  const double h = io::cell_size(c);
  if (io::is_pipe(c)) {
    d.pipe.emplace(c.pipe);
    const geometry::Aabb box = d.pipe->bounding_box();
    d.lower = box.lo;
    d.upper = box.hi;
    if (io::solves_fluid(c)) d.fluid_grid = fluid::make_pipe_grid(*d.pipe, h);
    // Closed ends: the end discs as planes facing into the pipe (the inlet plane's normal
    // points along the flow, the outlet's out of the pipe).
    if (c.domain.inlet_closed) d.planes.push_back(d.pipe->inlet());
    if (c.domain.outlet_closed) {
      geometry::Plane out = d.pipe->outlet();
      out.normal = -1.0 * out.normal;
      d.planes.push_back(out);
    }
  } else {
    const std::array<int, 3> n = io::box_cells(c);
    d.lower = c.domain.lower;
    d.upper = c.domain.lower;
    for (int a = 0; a < 3; ++a) d.upper[a] += n[a] * h;  // whole cells (validate: within 1e-6)
    d.fluid_grid.grid = grid::Grid(d.lower, h, n, c.domain.faces);
    d.fluid_grid.inlet = {-1, 0};
    d.fluid_grid.outlet = {-1, 0};
    dem::PeriodicBox pb{d.lower, d.upper, {false, false, false}};
    for (int a = 0; a < 3; ++a)
      for (int side = 0; side < 2; ++side) {
        const BoxFaceKind k = c.domain.faces[a][side];
        if (k == BoxFaceKind::kInflow && d.fluid_grid.inlet.axis < 0)
          d.fluid_grid.inlet = {a, side};
        if (k == BoxFaceKind::kOutflow && d.fluid_grid.outlet.axis < 0)
          d.fluid_grid.outlet = {a, side};
        if (k == BoxFaceKind::kPeriodic) pb.periodic[a] = true;
        if (k != BoxFaceKind::kWall) continue;
        geometry::Plane p;
        p.point = side == 0 ? d.lower : d.upper;
        p.normal[a] = side == 0 ? 1.0 : -1.0;
        d.planes.push_back(p);
      }
    if (pb.periodic[0] || pb.periodic[1] || pb.periodic[2]) d.periodic = pb;
  }
  for (geometry::Plane p : c.domain.planes) {
    p.normal = normalized(p.normal);
    d.planes.push_back(p);
  }
  return d;
}

grid::LevelSet RunDomain::level_set() const {
  if (!pipe) return {};
  return fluid::pipe_level_set(*pipe);
}

std::unique_ptr<dem::DemSystem> RunDomain::make_dem(const io::Case& c) const {
  return std::make_unique<dem::DemSystem>(c.particles, c.wall, c.contact, c.dem, pipe, planes,
                                          periodic);
}

bool RunDomain::holds(const Vec3& x, double r, std::string* why) const {
  auto fail = [&](const std::string& reason) {
    if (why) *why = reason;
    return false;
  };
  if (pipe) {
    const double sd = pipe->signed_distance(x);
    if (!(sd + r <= 0.0))
      return fail("it is not inside the pipe clear of its wall (distance to the wall " +
                  io::float_text(-sd) + " m, radius " + io::float_text(r) + " m)");
    const geometry::Plane in = pipe->inlet(), out = pipe->outlet();
    if (!(dot(x - in.point, in.normal) >= 0.0 && dot(x - out.point, out.normal) <= 0.0))
      return fail("its centre lies outside the pipe's ends");
  } else {
    for (int a = 0; a < 3; ++a) {
      const double lo = lower[a], hi = upper[a];
      if (!(x[a] >= lo && x[a] < hi))
        return fail(std::string("its centre lies outside the box along ") + kAxis[a]);
    }
  }
  for (const geometry::Plane& p : planes)
    if (!(dot(x - p.point, p.normal) >= r))
      return fail("it crosses the plane wall through " + io::float_text(p.point.x) + ", " +
                  io::float_text(p.point.y) + ", " + io::float_text(p.point.z) + " (normal " +
                  io::float_text(p.normal.x) + ", " + io::float_text(p.normal.y) + ", " +
                  io::float_text(p.normal.z) + ")");
  return true;
}

std::size_t RunDomain::remove_exited(dem::DemSystem& dem, std::vector<dem::ExitRecord>& out) const {
  if (pipe) return dem.remove_exited(out);
  const dem::Particles& p = dem.particles();
  std::vector<std::uint64_t> ids;
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (int a = 0; a < 3; ++a) {
      const bool below = p.x[i][a]<lower[a], above = p.x[i][a]> upper[a];
      if (!below && !above) continue;
      const BoxFaceKind k = config.faces[a][above ? 1 : 0];
      if (k != BoxFaceKind::kInflow && k != BoxFaceKind::kOutflow) continue;
      dem::ExitRecord r;
      r.id = p.id[i];
      r.time = dem.time();
      r.x = p.x[i];
      r.v = p.v[i];
      r.end = k == BoxFaceKind::kOutflow ? dem::PipeEnd::outlet : dem::PipeEnd::inlet;
      r.insertion_time = p.insertion_time[i];
      r.quadrant = p.quadrant[i];
      out.push_back(r);
      ids.push_back(r.id);
      break;
    }
  }
  if (ids.empty()) return 0;
  return dem.remove_ids(ids);
}

}  // namespace ibdem::app
