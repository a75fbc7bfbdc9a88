// Initial grains (initial_grains.hpp).
#include "app/initial_grains.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <unordered_map>

#include "core/error.hpp"
#include "io/config/case_schema.hpp"
#include "io/config/toml_text.hpp"

namespace ibdem::app {

namespace {

const std::string kFileKey = "initial.grains_file";

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) out.push_back(trim(cell));
  if (!line.empty() && line.back() == ',') out.push_back("");
  return out;
}

std::string vec_text(const Vec3& v) {
  return "[" + io::float_text(v.x) + ", " + io::float_text(v.y) + ", " + io::float_text(v.z) + "]";
}

// Lattice nodes in [lower, upper]: cubic, or fcc (four nodes per cube of edge a).
std::vector<Vec3> lattice_nodes(const io::LatticeSpec& l) {
  std::vector<Vec3> basis{{0, 0, 0}};
  if (l.arrangement == "fcc") basis = {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
  const double a = l.spacing;
  std::array<long, 3> n{};
  for (int k = 0; k < 3; ++k)
    n[k] = static_cast<long>(std::floor((l.upper[k] - l.lower[k]) / a + 1e-9)) + 1;
  std::vector<Vec3> out;
  for (long k = 0; k < n[2]; ++k)
    for (long j = 0; j < n[1]; ++j)
      for (long i = 0; i < n[0]; ++i)
        for (const Vec3& b : basis) {
          const Vec3 x{l.lower.x + (i + b.x) * a, l.lower.y + (j + b.y) * a,
                       l.lower.z + (k + b.z) * a};
          bool inside = true;
          for (int c = 0; c < 3; ++c) inside = inside && x[c] <= l.upper[c] + 1e-9 * a;
          if (inside) out.push_back(x);
        }
  return out;
}

// No two grains overlap (cells of the largest diameter: each grain is tested against the
// grains of its own and the 26 neighbouring cells).
void check_overlaps(const std::vector<io::GrainSpec>& g) {
  if (g.size() < 2) return;
  double dmax = 0.0;
  for (const auto& s : g) dmax = std::max(dmax, s.diameter);
  std::unordered_map<std::uint64_t, std::vector<std::size_t>> cells;
  auto key = [](long i, long j, long k) {
    return (static_cast<std::uint64_t>(i & 0x1fffff) << 42) |
           (static_cast<std::uint64_t>(j & 0x1fffff) << 21) |
           static_cast<std::uint64_t>(k & 0x1fffff);
  };
  auto cell_of = [dmax](const Vec3& x) {
    return std::array<long, 3>{static_cast<long>(std::floor(x.x / dmax)),
                               static_cast<long>(std::floor(x.y / dmax)),
                               static_cast<long>(std::floor(x.z / dmax))};
  };
  for (std::size_t i = 0; i < g.size(); ++i) {
    const auto c = cell_of(g[i].position);
    for (long dk = -1; dk <= 1; ++dk)
      for (long dj = -1; dj <= 1; ++dj)
        for (long di = -1; di <= 1; ++di) {
          const auto it = cells.find(key(c[0] + di, c[1] + dj, c[2] + dk));
          if (it == cells.end()) continue;
          for (std::size_t j : it->second) {
            const double gap =
                norm(g[i].position - g[j].position) - 0.5 * (g[i].diameter + g[j].diameter);
            if (gap < -1e-12 * dmax)
              throw InputError("initial.grains", vec_text(g[i].position),
                               "grain " + std::to_string(i) + " at " + vec_text(g[i].position) +
                                   " overlaps grain " + std::to_string(j) + " at " +
                                   vec_text(g[j].position) + " by " + io::float_text(-gap) +
                                   " m (grains are numbered in placement order: listed, file, "
                                   "lattice)");
          }
        }
    cells[key(c[0], c[1], c[2])].push_back(i);
  }
}

}  // namespace

std::vector<io::GrainSpec> read_grains_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(kFileKey, path, "cannot open the grains file");
  std::string line;
  long line_no = 0;
  std::vector<std::string> header;
  // Column index of each known name, -1 when absent.
  const std::vector<std::string> known = {"x",  "y",  "z",  "vx",       "vy",    "vz",
                                          "wx", "wy", "wz", "diameter", "motion"};
  std::map<std::string, int> col;
  std::vector<io::GrainSpec> out;
  while (std::getline(in, line)) {
    ++line_no;
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    const std::vector<std::string> cells = split(t);
    const std::string where = path + ":" + std::to_string(line_no);
    if (header.empty()) {
      header = cells;
      for (std::size_t k = 0; k < header.size(); ++k) {
        bool ok = false;
        for (const auto& name : known) ok = ok || header[k] == name;
        if (!ok)
          throw InputError(kFileKey, where,
                           "unknown column \"" + header[k] +
                               "\" (known: x, y, z, vx, vy, vz, wx, wy, wz, diameter, motion)");
        if (col.count(header[k]))
          throw InputError(kFileKey, where, "column \"" + header[k] + "\" given twice");
        col[header[k]] = static_cast<int>(k);
      }
      for (const char* need : {"x", "y", "z"})
        if (!col.count(need))
          throw InputError(kFileKey, where,
                           std::string("the header must name the columns x, y and z (m); ") + need +
                               " is missing");
      continue;
    }
    if (cells.size() != header.size())
      throw InputError(kFileKey, where,
                       "the row has " + std::to_string(cells.size()) + " values, the header " +
                           std::to_string(header.size()));
    auto number = [&](const char* name, double fallback) {
      const auto it = col.find(name);
      if (it == col.end()) return fallback;
      const std::string& s = cells[static_cast<std::size_t>(it->second)];
      double v = 0.0;
      const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
      if (r.ec != std::errc() || r.ptr != s.data() + s.size() || !std::isfinite(v))
        throw InputError(kFileKey, where,
                         std::string("column ") + name + ": \"" + s + "\" is not a finite number");
      return v;
    };
    io::GrainSpec g;
    g.position = {number("x", 0), number("y", 0), number("z", 0)};
    g.velocity = {number("vx", 0), number("vy", 0), number("vz", 0)};
    g.spin = {number("wx", 0), number("wy", 0), number("wz", 0)};
    g.diameter = number("diameter", 0.0);
    if (!(g.diameter >= 0.0))
      throw InputError(kFileKey, where, "diameter must be >= 0 (0: particles.diameter)");
    if (const auto it = col.find("motion"); it != col.end())
      g.motion = io::motion_from_text(cells[static_cast<std::size_t>(it->second)],
                                      kFileKey + " (" + where + ")");
    out.push_back(g);
  }
  if (header.empty()) throw InputError(kFileKey, path, "the grains file has no header row");
  return out;
}

std::vector<io::GrainSpec> initial_grains(const io::Case& c, const RunDomain& d) {
  std::vector<io::GrainSpec> g = c.initial.grains;
  const std::size_t listed = g.size();
  if (!c.initial.grains_file.empty()) {
    const auto rows = read_grains_file(c.initial.grains_file);
    g.insert(g.end(), rows.begin(), rows.end());
  }
  const std::size_t placed = g.size();
  for (std::size_t i = 0; i < placed; ++i) {
    if (g[i].diameter == 0.0) g[i].diameter = c.particles.diameter;
    std::string why;
    if (!d.holds(g[i].position, 0.5 * g[i].diameter, &why)) {
      const std::string key =
          i < listed ? "initial.grains[" + std::to_string(i) + "]" : std::string(kFileKey);
      throw InputError(key, vec_text(g[i].position),
                       (i < listed ? "the grain "
                                   : "grain " + std::to_string(i - listed) + " of the file (row " +
                                         std::to_string(i - listed + 1) + ") ") +
                           std::string("lies outside the domain: ") + why);
    }
  }
  if (const auto& l = c.initial.lattice) {
    for (const Vec3& x : lattice_nodes(*l)) {
      io::GrainSpec s;
      s.position = x;
      s.velocity = l->velocity;
      s.diameter = c.particles.diameter;
      if (d.holds(x, 0.5 * s.diameter)) g.push_back(s);
    }
  }
  check_overlaps(g);
  return g;
}

void place_grains(dem::DemSystem& dem, const std::vector<io::GrainSpec>& grains) {
  for (const io::GrainSpec& s : grains) {
    dem::GrainInit g;
    g.x = s.position;
    g.v = s.velocity;
    g.omega = s.spin;
    g.radius = 0.5 * s.diameter;
    g.insertion_time = dem.time();
    g.motion = s.motion;
    dem.add_grain(g);
  }
}

}  // namespace ibdem::app
