#include "io/dump/lammps_dump_writer.hpp"

#include "core/atomic_file.hpp"
#include "core/error.hpp"

namespace ibdem::io {

namespace {

void append_value(std::string& out, const Column& c, std::size_t i) {
  std::visit(
      [&](const auto& s) {
        using T = std::remove_const_t<typename std::decay_t<decltype(s)>::value_type>;
        if constexpr (std::is_same_v<T, Vec3>) {
          append_number(out, s[i].x);
          out += ' ';
          append_number(out, s[i].y);
          out += ' ';
          append_number(out, s[i].z);
        } else {
          append_number(out, s[i]);
        }
      },
      c.data);
}

}  // namespace

std::vector<std::string> lammps_dump_columns(const LammpsDumpFrame& f) {
  std::vector<std::string> names{"id", "type", "x", "y", "z", "vx", "vy", "vz", "radius"};
  for (const Column& c : f.extra) {
    if (c.components() == 3) {
      names.push_back(c.name + "x");
      names.push_back(c.name + "y");
      names.push_back(c.name + "z");
    } else {
      names.push_back(c.name);
    }
  }
  return names;
}

void write_lammps_dump(const std::filesystem::path& path, const LammpsDumpFrame& f) {
  const std::size_t n = f.position.size();
  const auto check = [&](std::size_t size, const std::string& name) {
    if (size != n)
      throw Error(path.string() + ": dump column '" + name + "' has " + std::to_string(size) +
                  " values, expected " + std::to_string(n));
  };
  if (!f.id.is_integer() || !f.type.is_integer())
    throw Error(path.string() + ": dump columns id and type must be integers");
  check(f.id.size(), "id");
  if (f.type.size() != 0) check(f.type.size(), "type");
  check(f.velocity.size(), "velocity");
  check(f.radius.size(), "radius");
  for (const Column& c : f.extra) check(c.size(), c.name);

  std::string out;
  out.reserve(256 + n * (40 + 24 * (7 + 3 * f.extra.size())));
  out += "ITEM: TIMESTEP\n";
  append_number(out, f.step);
  out += "\nITEM: NUMBER OF ATOMS\n";
  append_number(out, static_cast<std::uint64_t>(n));
  out += "\nITEM: BOX BOUNDS ff ff ff\n";
  for (int a = 0; a < 3; ++a) {
    append_number(out, f.box_lo[a]);
    out += ' ';
    append_number(out, f.box_hi[a]);
    out += '\n';
  }
  out += "ITEM: ATOMS";
  for (const std::string& name : lammps_dump_columns(f)) {
    out += ' ';
    out += name;
  }
  out += '\n';
  for (std::size_t i = 0; i < n; ++i) {
    append_value(out, f.id, i);
    out += ' ';
    if (f.type.size() == 0)
      out += '1';
    else
      append_value(out, f.type, i);
    for (const Vec3& v : {f.position[i], f.velocity[i]})
      for (int a = 0; a < 3; ++a) {
        out += ' ';
        append_number(out, v[a]);
      }
    out += ' ';
    append_number(out, f.radius[i]);
    for (const Column& c : f.extra) {
      out += ' ';
      append_value(out, c, i);
    }
    out += '\n';
  }
  write_file_atomically(path, out);
}

std::filesystem::path lammps_dump_path(const std::filesystem::path& folder, const std::string& stem,
                                       std::int64_t step) {
  return folder / (stem + "." + std::to_string(step) + ".txt");
}

}  // namespace ibdem::io
