// RunOutputs (run_outputs.hpp; docs/outputs.md).
#include "app/run_outputs.hpp"

#include <cmath>
#include <cstdio>

#include "core/atomic_file.hpp"
#include "io/dump/lammps_dump_writer.hpp"
#include "io/vtk/vtk_poly_data_writer.hpp"

namespace ibdem::app {

namespace fs = std::filesystem;

namespace {

// Series columns (docs/outputs.md).
const std::vector<std::string> kSeriesHeader = {"time",
                                                "grains",
                                                "requested",
                                                "inserted",
                                                "exited_outlet",
                                                "exited_inlet",
                                                "contacts_grain_grain",
                                                "contacts_grain_wall",
                                                "grains_horizontal",
                                                "mean_speed_horizontal",
                                                "grains_vertical",
                                                "mean_speed_vertical",
                                                "pressure_drop",
                                                "kinetic_energy",
                                                "fluid_kinetic_energy",
                                                "flow_rate_inlet",
                                                "flow_rate_outlet",
                                                "fluid_dt",
                                                "fluid_substeps",
                                                "poisson_iterations",
                                                "poisson_residual",
                                                "max_divergence"};
const std::vector<std::string> kExitsHeader = {
    "time", "id", "x", "y", "z", "vx", "vy", "vz", "end", "insertion_time", "quadrant"};
const std::vector<std::string> kContactsHeader = {"time", "kind", "id_i", "id_j", "overlap", "px",
                                                  "py",   "pz",   "nx",   "ny",   "nz",      "fnx",
                                                  "fny",  "fnz",  "ftx",  "fty",  "ftz"};

}  // namespace

RunOutputs::RunOutputs(const io::Case& c, fs::path out, Vec3 box_lo, Vec3 box_hi)
    : case_(c), out_(std::move(out)), box_lo_(box_lo), box_hi_(box_hi) {}

const std::vector<std::string>& RunOutputs::series_header() { return kSeriesHeader; }

void RunOutputs::open(bool restarting, double t, std::uint64_t exits_recorded) {
  if (restarting) {
    series_.emplace(io::CsvSeries::reopen(out_ / "series.csv", kSeriesHeader, t));
    // One row per exit counted in the checkpoint (exit times fall inside DEM sub-steps, so a
    // cut by time could disagree with the counters by a rounding of the clock).
    exits_csv_.emplace(
        io::CsvSeries::reopen_rows(out_ / "exits.csv", kExitsHeader, exits_recorded));
    if (case_.output.contacts)
      contacts_csv_.emplace(io::CsvSeries::reopen(out_ / "contacts.csv", kContactsHeader, t));
    if (case_.coupling.mode != io::CouplingMode::fluid) {
      particles_pvd_.emplace(io::PvdSeries::reload(out_ / "particles.pvd", t));
      contacts_pvd_.emplace(io::PvdSeries::reload(out_ / "contacts.pvd", t));
    }
    if (io::solves_fluid(case_)) {
      fluid_pvd_.emplace(io::PvdSeries::reload(out_ / "fluid.pvd", t));
      fluid_y0_pvd_.emplace(io::PvdSeries::reload(out_ / "fluid_y0.pvd", t));
    }
  } else {
    series_.emplace(out_ / "series.csv", kSeriesHeader);
    exits_csv_.emplace(out_ / "exits.csv", kExitsHeader);
    if (case_.output.contacts) contacts_csv_.emplace(out_ / "contacts.csv", kContactsHeader);
    if (case_.coupling.mode != io::CouplingMode::fluid) {
      particles_pvd_.emplace(out_ / "particles.pvd");
      contacts_pvd_.emplace(out_ / "contacts.pvd");
    }
    if (io::solves_fluid(case_)) {
      fluid_pvd_.emplace(out_ / "fluid.pvd");
      fluid_y0_pvd_.emplace(out_ / "fluid_y0.pvd");
    }
  }
}

void RunOutputs::append_exits(std::span<const dem::ExitRecord> exits) {
  for (const auto& e : exits)
    exits_csv_->append({e.time, e.id, e.x.x, e.x.y, e.x.z, e.v.x, e.v.y, e.v.z,
                        std::int64_t{e.end == dem::PipeEnd::outlet ? 1 : -1}, e.insertion_time,
                        std::int64_t{e.quadrant}});
}

void RunOutputs::write(const Snapshot& s) {
  const dem::Particles& p = s.dem.particles();
  const double t = s.time;
  const std::size_t n = p.size();

  // Analysis regions (DESIGN §2): grains whose centre lies in the x-range (horizontal) or the
  // z-range (vertical); for the paper's elbow these ranges lie wholly in one leg each.
  const auto& ar = case_.analysis;
  std::uint64_t n_h = 0, n_v = 0;
  double s_h = 0, s_v = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double speed = norm(p.v[i]);
    if (p.x[i].x >= ar.horizontal[0] && p.x[i].x <= ar.horizontal[1]) {
      ++n_h;
      s_h += speed;
    }
    if (p.x[i].z >= ar.vertical[0] && p.x[i].z <= ar.vertical[1]) {
      ++n_v;
      s_v += speed;
    }
  }
  const double nan = std::nan("");
  const auto counts = s.dem.contact_counts();
  std::uint64_t requested = s.inserter ? s.inserter->requested() : 0;
  std::uint64_t achieved = s.inserter ? s.inserter->achieved() : 0;
  // The fluid: pressure drop between the cell layers next to the inlet and the outlet planes
  // (h/2 inside them), kinetic energy, volume fluxes through the two planes (along the flow),
  // and the last step's solver figures.
  // A box without an inflow (or outflow) face has no inlet (outlet) plane: those columns NaN.
  std::vector<io::CsvSeries::Value> fluid_cols(9, nan);
  if (s.fluid) {
    const fluid::FluidSolver& f = *s.fluid;
    const grid::Grid& g = f.grid();
    const fluid::BoxSide in = s.fluid_grid->inlet, out = s.fluid_grid->outlet;
    const bool has_in = in.axis >= 0, has_out = out.axis >= 0;
    const double p_in =
        has_in ? f.plane_mean_pressure(in.axis, in.side == 0 ? 0 : g.n(in.axis) - 1) : nan;
    const double p_out =
        has_out ? f.plane_mean_pressure(out.axis, out.side == 0 ? 0 : g.n(out.axis) - 1) : nan;
    const double q_in = has_in ? f.flow_rate(in.axis, in.side == 0 ? 0 : g.n(in.axis)) : nan;
    const double q_out = has_out ? f.flow_rate(out.axis, out.side == 0 ? 0 : g.n(out.axis)) : nan;
    const fluid::StepReport& r = f.last_report();
    const bool stepped = s.stats.substeps > 0;
    fluid_cols = {p_in - p_out,
                  f.kinetic_energy(),
                  has_in && in.side == 1 ? -q_in : q_in,
                  has_out && out.side == 0 ? -q_out : q_out,
                  stepped ? s.stats.dt : nan,
                  s.stats.substeps,
                  s.stats.poisson_iterations,
                  stepped ? r.poisson.relative_residual : nan,
                  f.max_divergence()};
  }
  std::vector<io::CsvSeries::Value> row = {t,
                                           std::uint64_t{n},
                                           requested,
                                           achieved,
                                           s.exited_outlet,
                                           s.exited_inlet,
                                           std::uint64_t{counts.grain_grain},
                                           std::uint64_t{counts.grain_wall},
                                           n_h,
                                           n_h ? s_h / n_h : nan,
                                           n_v,
                                           n_v ? s_v / n_v : nan,
                                           fluid_cols[0],
                                           s.dem.kinetic_energy()};
  row.insert(row.end(), fluid_cols.begin() + 1, fluid_cols.end());
  series_->append(row);
  row_ = std::move(row);
  if (case_.coupling.mode == io::CouplingMode::fluid) return;  // no grains: no particle files
  if (s.wear) write_wall_wear(*s.wear);
  if (contacts_csv_) {
    // Every contact: kind 0 grain-grain (id_j the other grain), 1 the pipe wall (id_j -1),
    // 2 a plane wall (id_j its index in the domain's planes); forces on grain i.
    s.dem.contacts(contacts_);
    for (const auto& ci : contacts_) {
      const bool pair = ci.kind == dem::ContactKind::grain_grain;
      const std::int64_t kind = pair ? 0 : (ci.kind == dem::ContactKind::pipe_wall ? 1 : 2);
      const std::int64_t j = pair ? static_cast<std::int64_t>(p.id[ci.j])
                                  : (kind == 1 ? -1 : static_cast<std::int64_t>(ci.j));
      contacts_csv_->append({t, kind, p.id[ci.i], j, ci.overlap, ci.point.x, ci.point.y, ci.point.z,
                             ci.normal.x, ci.normal.y, ci.normal.z, ci.normal_force.x,
                             ci.normal_force.y, ci.normal_force.z, ci.tangential_force.x,
                             ci.tangential_force.y, ci.tangential_force.z});
    }
  }

  const auto step = static_cast<std::int64_t>(s.step);
  char name[64];
  std::vector<std::int64_t> quadrant(p.quadrant.begin(), p.quadrant.end());
  if (case_.output.vtk) {
    io::VtkPolyData pd;
    pd.points = p.x;
    pd.time = t;
    pd.point_data = {io::Column("id", std::span<const std::uint64_t>(p.id)),
                     io::Column("radius", std::span<const double>(p.radius)),
                     io::Column("velocity", std::span<const Vec3>(p.v)),
                     io::Column("angular_velocity", std::span<const Vec3>(p.omega)),
                     io::Column("force", std::span<const Vec3>(p.force)),
                     io::Column("insertion_time", std::span<const double>(p.insertion_time)),
                     io::Column("inlet_quadrant", std::span<const std::int64_t>(quadrant)),
                     io::Column("fluid_force", std::span<const Vec3>(p.external_force)),
                     io::Column("fluid_torque", std::span<const Vec3>(p.external_torque))};
    std::snprintf(name, sizeof name, "vtk/particles_%09lld.vtp", static_cast<long long>(step));
    io::write_vtp(out_ / name, pd);
    particles_pvd_->add(t, name);

    // Force network: one line per contact, from the grain centre to the other grain's centre
    // (or to the wall contact point), with the normal force (paper Fig. 10b).
    s.dem.contacts(contacts_);
    std::vector<Vec3> pts;
    std::vector<std::int64_t> lines, kind;
    std::vector<double> fn_mag;
    std::vector<Vec3> fn, ft;
    pts.reserve(2 * contacts_.size());
    for (const auto& ci : contacts_) {
      lines.push_back(static_cast<std::int64_t>(pts.size()));
      pts.push_back(p.x[ci.i]);
      lines.push_back(static_cast<std::int64_t>(pts.size()));
      pts.push_back(ci.kind == dem::ContactKind::grain_grain ? p.x[ci.j] : ci.point);
      kind.push_back(ci.kind == dem::ContactKind::grain_grain ? 0 : 1);
      fn_mag.push_back(dot(ci.normal_force, ci.normal));
      fn.push_back(ci.normal_force);
      ft.push_back(ci.tangential_force);
    }
    io::VtkPolyData cd;
    cd.points = pts;
    cd.vertex_cells = false;
    cd.line_points = lines;
    cd.time = t;
    cd.cell_data = {io::Column("normal_force", std::span<const double>(fn_mag)),
                    io::Column("normal_force_vector", std::span<const Vec3>(fn)),
                    io::Column("tangential_force", std::span<const Vec3>(ft)),
                    io::Column("wall", std::span<const std::int64_t>(kind))};
    std::snprintf(name, sizeof name, "vtk/contacts_%09lld.vtp", static_cast<long long>(step));
    io::write_vtp(out_ / name, cd);
    contacts_pvd_->add(t, name);
  }
  if (case_.output.dump) {
    io::LammpsDumpFrame f;
    f.step = step;
    f.box_lo = box_lo_;
    f.box_hi = box_hi_;
    std::vector<std::int64_t> ids(p.id.begin(), p.id.end());
    f.id = io::Column("id", std::span<const std::int64_t>(ids));
    f.position = p.x;
    f.velocity = p.v;
    f.radius = p.radius;
    f.extra = {io::Column("omega", std::span<const Vec3>(p.omega)),
               io::Column("f", std::span<const Vec3>(p.force)),
               io::Column("insertion_time", std::span<const double>(p.insertion_time)),
               io::Column("quadrant", std::span<const std::int64_t>(quadrant)),
               io::Column("ffluid", std::span<const Vec3>(p.external_force)),
               io::Column("tfluid", std::span<const Vec3>(p.external_torque))};
    io::write_lammps_dump(io::lammps_dump_path(out_ / "dump", "particles", step), f);
  }
}

// The wall-wear sums per wall element so far (docs/outputs.md, wall_wear.csv), whole.
void RunOutputs::write_wall_wear(const dem::WallWear& w) const {
  constexpr double deg = 180.0 / 3.14159265358979323846;
  std::string text =
      "i_s,i_theta,s0,s1,theta0_deg,theta1_deg,area,impact,shear,archard,contact_time,duration\n";
  char line[400];
  for (int i = 0; i < w.n_s(); ++i)
    for (int j = 0; j < w.n_theta(); ++j) {
      const std::size_t k = w.index(i, j);
      std::snprintf(line, sizeof line,
                    "%d,%d,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", i, j,
                    w.s_edge(i), w.s_edge(i + 1), w.theta_edge(j) * deg, w.theta_edge(j + 1) * deg,
                    w.area()[k], w.impact()[k], w.shear()[k], w.archard()[k], w.contact_time()[k],
                    w.duration());
      text += line;
    }
  write_file_atomically(out_ / "wall_wear.csv", text);
}

// The slice's plane: y = 0 through a pipe (the elbow's plane of symmetry), the mid-plane of a box.
double RunOutputs::slice_plane_y() const {
  return io::is_pipe(case_) ? 0.0 : 0.5 * (box_lo_.y + box_hi_.y);
}

void RunOutputs::write_fluid(const Snapshot& s, const FluidAverages& averages, bool images,
                             bool means) {
  if (!case_.output.vtk) return;
  const double t = s.time;
  if (images) {
    const CellFields box = cell_fields(*s.fluid);
    const auto step = static_cast<long long>(s.step);
    char name[64];
    std::snprintf(name, sizeof name, "vtk/fluid_%09lld.vti", step);
    write_cell_fields(out_ / name, box, t);
    fluid_pvd_->add(t, name);
    std::snprintf(name, sizeof name, "vtk/fluid_y0_%09lld.vti", step);
    write_cell_fields(out_ / name, slice_y(box, slice_plane_y()), t);
    fluid_y0_pvd_->add(t, name);
  }
  if (!means || averages.samples() == 0) return;
  const CellFields mean = averages.mean(*s.fluid);
  write_cell_fields(out_ / "fluid_mean.vti", mean, t, "mean_");
  write_cell_fields(out_ / "fluid_mean_y0.vti", slice_y(mean, slice_plane_y()), t, "mean_");
}

}  // namespace ibdem::app
