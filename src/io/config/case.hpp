#pragma once
// Case: one simulation case as read from a TOML case file (docs/case-file.md), every key with its
// unit and default. The module config structs are owned by their modules (dem/dem_config.hpp,
// geometry/pipe_path.hpp); the tables that have no module yet are defined here. The schema
// (case_schema.hpp) maps each key to a member; read_case fills, validate checks, to_toml writes.
#include <array>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "coupling/coupling_options.hpp"
#include "dem/dem_config.hpp"
#include "dem/particles.hpp"
#include "fluid/fluid_config.hpp"
#include "geometry/pipe_path.hpp"
#include "grid/grid.hpp"

namespace ibdem::io {

/// One point of an inlet velocity schedule: time (s), velocity (m/s).
struct SchedulePoint {
  double time = 0.0;      // s
  double velocity = 0.0;  // m/s
  friend bool operator==(const SchedulePoint&, const SchedulePoint&) = default;
};

/// [inlet]: uniform inlet velocity, constant or a piecewise-linear schedule in time.
struct InletConfig {
  double velocity = 0.06;               // m/s, used when the schedule is empty
  std::vector<SchedulePoint> schedule;  // times increasing; held constant outside its range
  /// The inflow's shape: `uniform`, or `parabolic`: the pipe's Poiseuille profile 2 (1 - r^2/R^2)
  /// at its inlet, or over a box's inflow face the product of 6 s (1 - s) across each of its
  /// wall-bounded transverse axes (s in [0, 1] across the face; plane Poiseuille between the
  /// walls, uniform along periodic axes); either with the uniform inflow's flux.
  enum class Profile { uniform, parabolic } profile = Profile::uniform;
  /// Inlet velocity at time t (m/s).
  double velocity_at(double t) const;
  /// Largest inlet velocity over the run (m/s).
  double max_velocity() const;
};

/// [coupling] mode: `none` the DEM alone in still fluid; `fluid` the single-phase fluid solver
/// alone (no grains: [insertion] is ignored); `resolved` the grains resolved on the fluid grid by
/// the immersed-boundary method, four-way coupled (coupling/resolved_coupling.hpp).
enum class CouplingMode { none, fluid, resolved };

/// [coupling]: the mode, and the coupling module's own settings (coupling/coupling_options.hpp:
/// force_model, internal_fluid, forcing_time, with their defaults), which the keys read into
/// directly; ResolvedCoupling takes the CouplingOptions part as it is.
struct CouplingConfig : coupling::CouplingOptions {
  CouplingMode mode = CouplingMode::none;
};

/// [grid]: the uniform Cartesian fluid grid.
struct GridConfig {
  double cells_per_diameter = 6.0;  // h = particles.diameter / cells_per_diameter
  std::optional<double> cell_size;  // m: h itself, overriding cells_per_diameter when set
};

/// [time]: time stepping.
struct TimeConfig {
  double end = 10.0;           // s, simulated time
  double fluid_step = 1.0e-3;  // s
  int dem_substeps = 50;       // DEM steps per fluid step
  double dem_step() const { return fluid_step / dem_substeps; }
};

/// [output]: what is written and how often.
struct OutputConfig {
  double every = 0.05;            // s of simulated time between outputs (series, VTK, dump)
  double checkpoint_every = 1.0;  // s of simulated time between checkpoints
  bool vtk = true;                // particles, contacts and fluid as VTK
  bool dump = true;               // LAMMPS-style text dump of the particles
  double progress_every = 10.0;   // s of wall-clock time between progress log lines
  double fluid_every = 0.0;       // s of simulated time between fluid VTK images (0: none)
  double average_start = std::numeric_limits<double>::infinity();  // s: start of the fluid's
                                                                   // time averages (inf: none)
  bool contacts = false;  // contacts.csv: every contact at each output (pair, overlap, forces)
  std::vector<std::uint64_t> traces;  // ids of grains traced in traces.csv
  double trace_every = 0.0;           // s between trace rows; 0: every DEM step
};

/// [analysis]: the paper's averaging regions (DESIGN §2).
struct AnalysisConfig {
  std::array<double, 2> horizontal{0.0381, 0.0635};  // x-range of the horizontal region, m
  std::array<double, 2> vertical{0.0508, 0.0762};    // z-range of the vertical region, m
};

/// [domain] kind: `pipe` the pipe of [pipe] (fluid inside it, inlet and outlet on two box
/// faces); `box` an axis-aligned box whose six faces each are a wall, periodic, an inflow or an
/// outflow (the fluid fills it; the grains see its wall faces as planes and wrap across its
/// periodic ones).
enum class DomainKind { pipe, box };

/// [domain]: where the fluid and the grains live, and the walls the grains see.
struct DomainConfig {
  DomainKind kind = DomainKind::pipe;
  Vec3 lower{0.0, 0.0, 0.0};  // box: lowest corner, m
  Vec3 upper{0.1, 0.1, 0.1};  // box: highest corner, m; each side a whole number of cells
  /// Box face kinds [axis][side]; inflow faces take the [inlet] velocity into the box.
  grid::BoxFaces faces = grid::all_faces(grid::BoxFaceKind::kWall);
  /// Pipe: the inlet / outlet disc closed for the grains (a plane at the end: grains stay in;
  /// the fluid's boundary is unchanged, so with a fluid it acts as a screen).
  bool inlet_closed = false, outlet_closed = false;
  /// Plane walls for the grains alone (the fluid does not see them), normals toward the grains.
  std::vector<geometry::Plane> planes;
};

/// One grain placed at the start (initial.grains, or a row of initial.grains_file).
struct GrainSpec {
  Vec3 position;          // m
  Vec3 velocity;          // m/s
  Vec3 spin;              // rad/s
  double diameter = 0.0;  // m; 0: particles.diameter
  dem::Motion motion = dem::Motion::free;
  friend bool operator==(const GrainSpec&, const GrainSpec&) = default;
};

/// initial.lattice: grains on the nodes of a lattice in a box, kept where they fit inside the
/// domain (clear of the pipe wall, the box's wall faces and the grain planes).
struct LatticeSpec {
  Vec3 lower, upper;     // m: the box of nodes
  double spacing = 0.0;  // m: cubic: the node spacing; fcc: the cube edge (neighbours a/sqrt 2)
  std::string arrangement = "cubic";  // "cubic" | "fcc"
  Vec3 velocity;                      // m/s, every lattice grain
  friend bool operator==(const LatticeSpec&, const LatticeSpec&) = default;
};

/// [initial]: where a fresh run starts from (not used by --restart, which continues its own run).
struct InitialConfig {
  /// An earlier run's output folder or checkpoint (its state.bin or folder), or "" for an empty
  /// pipe with the fluid at rest. The run starts at that checkpoint's time with its grains and
  /// insertion sequence, and the fluid velocity resampled onto this run's grid (app/simulation.hpp,
  /// start_from); relative paths are relative to the working directory.
  std::string from;
  /// Grains placed at t = 0, in this order (ids 0, 1, ...): listed, then from the file, then the
  /// lattice. Not with `from`.
  std::vector<GrainSpec> grains;
  /// A CSV file of grains (header row: x, y, z and optionally vx, vy, vz, wx, wy, wz, diameter,
  /// motion), relative to the case file's folder.
  std::string grains_file;
  std::optional<LatticeSpec> lattice;
  Vec3 fluid_velocity;  // m/s: the fluid's uniform velocity at t = 0 (then projected)
  /// Amplitude, as a fraction of |fluid_velocity|, of a uniform noise in [-1, 1) on the velocity
  /// components that fluid_velocity leaves zero: a fixed function of each face's position, to
  /// seed an instability (e.g. a sphere's wake above Re ~ 210) reproducibly.
  double fluid_velocity_noise = 0.0;
};

/// [stop]: conditions that end a run before time.end (checked at each output instant, from
/// `after` on; the run then writes its last outputs and checkpoint and exits 0).
struct StopConfig {
  double after = 0.0;                 // s: no stop condition is checked before this time
  double kinetic_energy_below = 0.0;  // J: stop when the grains' total kinetic energy is below
                                      // this (0: off)
  /// A series.csv or traces.csv column ("grain<ID>.<column>") whose relative range
  /// (max - min) / |mean| over the last steady_window s falls below steady_tolerance ("": off).
  std::string steady;
  double steady_window = 0.0;      // s
  double steady_tolerance = 1e-3;  // -
  /// A series.csv or grain column ("grain<ID>.<column>") whose value ends the run when it falls
  /// below `below` or rises above `above` (NaN: that bound off; "": off).
  std::string quantity;
  double below = std::numeric_limits<double>::quiet_NaN();
  double above = std::numeric_limits<double>::quiet_NaN();
};

struct Case {
  std::string title = "Elbow, DEM only: U = 0.06 m/s, Gamma = 50 /s";
  DomainConfig domain;
  geometry::PipeSpec pipe = geometry::PipeSpec::paper_elbow();
  /// [fluid]: the fluid solver's own settings (fluid/fluid_config.hpp, with their defaults);
  /// the keys set density, viscosity, step_control, cfl, poisson_rel_tol and
  /// poisson_max_iter; its dt, inlet and inlet_area come from [time], [inlet] and the grid
  /// (app::fluid_config).
  fluid::FluidConfig fluid;
  InletConfig inlet;
  CouplingConfig coupling;
  dem::ParticleConfig particles;
  dem::Material wall = dem::ParticleConfig{}.material;  // each omitted key: the particles' value
  dem::ContactConfig contact;
  dem::EngineConfig dem;  // dem.fluid_density is not a key: read_case sets it to fluid.density
  dem::InsertionConfig insertion;
  GridConfig grid;
  TimeConfig time;
  OutputConfig output;
  AnalysisConfig analysis;
  InitialConfig initial;
  StopConfig stop;
};

/// Parse a case from TOML text and apply `--set` overrides ("key=value", the value a TOML value,
/// e.g. "insertion.rate=100", "inlet.schedule=[[0,0.06],[1,0.07]]"). Throws InputError for a
/// syntax error (key "<file>", line and column in the reason), an unknown key, a wrong type, or a
/// malformed override. Does not check values: call validate().
Case read_case(std::string_view toml_text, std::span<const std::string> overrides = {});
/// read_case on the contents of a file (InputError if it cannot be read).
Case read_case_file(const std::filesystem::path& path, std::span<const std::string> overrides = {});

/// Check every value and the rules between them (positive sizes, d < D, restitution in (0, 1],
/// DEM step <= 1/5 of the Hertz contact time, insertion region inside the pipe, ...). Throws
/// InputError naming the key, the value and the rule on the first violation.
void validate(const Case& c);

/// The resolved case as TOML, every key written (defaults filled); read_case(to_toml(c)) == c.
std::string to_toml(const Case& c);

/// Schema-wise equality: every key of the two cases has the same value.
bool same_case(const Case& a, const Case& b);

/// Derived scales of a case (SI). Hertz times are for elastic impacts at normal speed v (m/s),
/// grain-grain (R* = d/4, m* = m/2) and grain-wall (R* = d/2, m* = m);
/// dem/contact/contact_times.hpp.
double grain_volume(const Case& c);
double grain_mass(const Case& c);
double hertz_time_grain_grain(const Case& c, double v);
double hertz_time_grain_wall(const Case& c, double v);
/// Rayleigh time of the grains, s.
double rayleigh_time(const Case& c);
/// Step counts. Time is counted in whole fluid steps (t = n time.fluid_step), so each instant a
/// case names (time.end, output and checkpoint intervals) must be a whole number of fluid steps,
/// and every count must stay exact in a double (2^53) so that n dt has no rounding drift and
/// no float-to-integer conversion overflows. validate() enforces these rules; the run takes its
/// counts from the same functions.
inline constexpr double kMaxSteps = 9007199254740992.0;  // 2^53
/// Fluid steps of the whole run, time.end / time.fluid_step (a validated case).
std::uint64_t fluid_step_count(const Case& c);
/// Fluid steps between two instants `interval` s apart (output.every, output.checkpoint_every,
/// output.fluid_every), or 0 for none: an infinite or zero interval, or one longer than the
/// run (then only the run's first and last instants are written). Throws InputError naming
/// `key` if the interval is not a whole number of fluid steps.
std::uint64_t steps_per_interval(const Case& c, double interval, const std::string& key);
/// The first fluid step sampled by the time averages (output.average_start), or UINT64_MAX for
/// none (inf, or a start after time.end).
std::uint64_t average_first_step(const Case& c);
/// Fluid cell size h, m: grid.cell_size if set, else particles.diameter / grid.cells_per_diameter.
double cell_size(const Case& c);
/// Whether the domain is the pipe of [pipe] (else a box, [domain]).
inline bool is_pipe(const Case& c) { return c.domain.kind == DomainKind::pipe; }
/// The box's cells per axis, round((upper - lower) / h) (a validated box case).
std::array<int, 3> box_cells(const Case& c);
/// Whether the case solves the fluid (coupling.mode "fluid" or "resolved").
inline bool solves_fluid(const Case& c) { return c.coupling.mode != CouplingMode::none; }

/// docs/case-file.md, generated from the schema: intro, a full example, one table per section.
std::string case_file_reference_markdown();

}  // namespace ibdem::io
