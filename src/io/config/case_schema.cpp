// The case-file schema: one entry per key. To add a key: add a member (with its default) to the
// module's config struct and one line here; reader, writer, equality and docs follow.
#include "io/config/case_schema.hpp"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <sstream>
#include <type_traits>
#include <utility>
#include <vector>

#include "core/error.hpp"

namespace ibdem::io {

std::string float_text(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  std::string s(buf, r.ptr);
  const auto e = s.find('e');
  if (e == std::string::npos) {
    if (s.find('.') == std::string::npos) s += ".0";
    return s;
  }
  // Exponent without '+' and leading zeros: 3.3e+07 -> 3.3e7, 6e-04 -> 6e-4.
  std::string mantissa = s.substr(0, e), exponent = s.substr(e + 1);
  std::string sign;
  if (!exponent.empty() && (exponent[0] == '+' || exponent[0] == '-')) {
    if (exponent[0] == '-') sign = "-";
    exponent.erase(0, 1);
  }
  const auto nz = exponent.find_first_not_of('0');
  exponent = nz == std::string::npos ? "0" : exponent.substr(nz);
  return mantissa + "e" + sign + exponent;
}

std::string string_text(std::string_view s) {
  std::string out = "\"";
  for (const char ch : s) {
    const auto u = static_cast<unsigned char>(ch);
    switch (ch) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\b':
        out += "\\b";
        break;
      case '\t':
        out += "\\t";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\f':
        out += "\\f";
        break;
      case '\r':
        out += "\\r";
        break;
      default:
        if (u < 0x20 || u == 0x7f) {
          static const char* hex = "0123456789ABCDEF";
          out += "\\u00";
          out += hex[u >> 4];
          out += hex[u & 0xf];
        } else {
          out += ch;
        }
    }
  }
  return out + "\"";
}

namespace {

// TOML text of a node: floats in shortest round-trip form, containers inline, depth-limited.
void append_node(std::string& out, const toml::node& node, int depth) {
  if (out.size() > 100) return;
  if (const auto* f = node.as_floating_point()) {
    out += float_text(f->get());
  } else if (const auto* i = node.as_integer()) {
    out += std::to_string(i->get());
  } else if (const auto* s = node.as_string()) {
    out += string_text(s->get());
  } else if (const auto* b = node.as_boolean()) {
    out += b->get() ? "true" : "false";
  } else if (const auto* a = node.as_array()) {
    if (depth > 8) {
      out += "[...]";
      return;
    }
    out += "[";
    for (std::size_t k = 0; k < a->size() && out.size() <= 100; ++k) {
      if (k) out += ", ";
      append_node(out, *a->get(k), depth + 1);
    }
    out += "]";
  } else if (const auto* t = node.as_table()) {
    if (depth > 8) {
      out += "{...}";
      return;
    }
    out += "{ ";
    bool first = true;
    for (const auto& [k, v] : *t) {
      if (out.size() > 100) break;
      if (!first) out += ", ";
      first = false;
      out += std::string(k.str()) + " = ";
      append_node(out, v, depth + 1);
    }
    out += " }";
  } else {
    std::ostringstream os;
    node.visit([&os](const auto& v) { os << v; });
    out += os.str();
  }
}

}  // namespace

std::string node_text(const toml::node& node) {
  std::string s;
  append_node(s, node, 0);
  for (char& ch : s)
    if (ch == '\n' || ch == '\r') ch = ' ';
  if (s.size() > 80) s = s.substr(0, 77) + "...";
  return s;
}

namespace {

std::string type_of(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::table:
      return "a table";
    case toml::node_type::array:
      return "an array";
    case toml::node_type::string:
      return "a string";
    case toml::node_type::integer:
      return "an integer";
    case toml::node_type::floating_point:
      return "a float";
    case toml::node_type::boolean:
      return "a boolean";
    case toml::node_type::date:
      return "a date";
    case toml::node_type::time:
      return "a time";
    case toml::node_type::date_time:
      return "a date-time";
    default:
      return "nothing";
  }
}

[[noreturn]] void wrong_type(const std::string& key, const toml::node& n,
                             const std::string& expected) {
  throw InputError(key, node_text(n), "expected " + expected + ", got " + type_of(n));
}

double read_number(const toml::node& n, const std::string& key) {
  if (const auto* f = n.as_floating_point()) return f->get();
  if (const auto* i = n.as_integer()) return static_cast<double>(i->get());
  wrong_type(key, n, "a number");
}

template <std::size_t N>
std::array<double, N> read_numbers(const toml::node& n, const std::string& key) {
  const auto* a = n.as_array();
  if (!a) wrong_type(key, n, "an array of " + std::to_string(N) + " numbers");
  if (a->size() != N)
    throw InputError(
        key, node_text(n),
        "expected " + std::to_string(N) + " numbers, got " + std::to_string(a->size()));
  std::array<double, N> out{};
  for (std::size_t i = 0; i < N; ++i) out[i] = read_number(*a->get(i), key);
  return out;
}

bool same_double(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }

// Codec<T>: how one C++ type is read, written and compared.
template <class T>
struct Codec;

template <>
struct Codec<double> {
  static constexpr const char* type = "float";
  static double read(const toml::node& n, const std::string& key) { return read_number(n, key); }
  static std::string text(double v) { return float_text(v); }
  static bool equal(double a, double b) { return same_double(a, b); }
};

template <>
struct Codec<int> {
  static constexpr const char* type = "integer";
  static int read(const toml::node& n, const std::string& key) {
    const auto* i = n.as_integer();
    if (!i) wrong_type(key, n, "an integer");
    const std::int64_t v = i->get();
    if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max())
      throw InputError(key, node_text(n), "integer out of range");
    return static_cast<int>(v);
  }
  static std::string text(int v) { return std::to_string(v); }
  static bool equal(int a, int b) { return a == b; }
};

template <>
struct Codec<std::uint64_t> {
  static constexpr const char* type = "integer";
  static std::uint64_t read(const toml::node& n, const std::string& key) {
    const auto* i = n.as_integer();
    if (!i) wrong_type(key, n, "an integer");
    if (i->get() < 0) throw InputError(key, node_text(n), "must be >= 0");
    return static_cast<std::uint64_t>(i->get());
  }
  // TOML integers are signed 64-bit: values above INT64_MAX cannot be written back.
  static std::string text(std::uint64_t v) { return std::to_string(v); }
  static bool equal(std::uint64_t a, std::uint64_t b) { return a == b; }
};

template <>
struct Codec<bool> {
  static constexpr const char* type = "boolean";
  static bool read(const toml::node& n, const std::string& key) {
    const auto* b = n.as_boolean();
    if (!b) wrong_type(key, n, "true or false");
    return b->get();
  }
  static std::string text(bool v) { return v ? "true" : "false"; }
  static bool equal(bool a, bool b) { return a == b; }
};

template <>
struct Codec<std::string> {
  static constexpr const char* type = "string";
  static std::string read(const toml::node& n, const std::string& key) {
    const auto* s = n.as_string();
    if (!s) wrong_type(key, n, "a string");
    return s->get();
  }
  static std::string text(const std::string& v) { return string_text(v); }
  static bool equal(const std::string& a, const std::string& b) { return a == b; }
};

std::string vec_text(const double* v, std::size_t n) {
  std::string s = "[";
  for (std::size_t i = 0; i < n; ++i) s += (i ? ", " : "") + float_text(v[i]);
  return s + "]";
}

template <>
struct Codec<Vec3> {
  static constexpr const char* type = "array of 3 floats";
  static Vec3 read(const toml::node& n, const std::string& key) {
    const auto a = read_numbers<3>(n, key);
    return {a[0], a[1], a[2]};
  }
  static std::string text(const Vec3& v) {
    const double a[3] = {v.x, v.y, v.z};
    return vec_text(a, 3);
  }
  static bool equal(const Vec3& a, const Vec3& b) {
    return same_double(a.x, b.x) && same_double(a.y, b.y) && same_double(a.z, b.z);
  }
};

template <>
struct Codec<std::array<double, 2>> {
  static constexpr const char* type = "array of 2 floats";
  static std::array<double, 2> read(const toml::node& n, const std::string& key) {
    return read_numbers<2>(n, key);
  }
  static std::string text(const std::array<double, 2>& v) { return vec_text(v.data(), 2); }
  static bool equal(const std::array<double, 2>& a, const std::array<double, 2>& b) {
    return same_double(a[0], b[0]) && same_double(a[1], b[1]);
  }
};

template <>
struct Codec<std::optional<double>> {
  static constexpr const char* type = "float";
  static std::optional<double> read(const toml::node& n, const std::string& key) {
    return read_number(n, key);
  }
  static std::string text(const std::optional<double>& v) { return v ? float_text(*v) : ""; }
  static bool equal(const std::optional<double>& a, const std::optional<double>& b) {
    return a.has_value() == b.has_value() && (!a || same_double(*a, *b));
  }
};

template <>
struct Codec<std::vector<SchedulePoint>> {
  static constexpr const char* type = "array of [t, u]";
  static std::vector<SchedulePoint> read(const toml::node& n, const std::string& key) {
    const auto* a = n.as_array();
    if (!a) wrong_type(key, n, "an array of [time, velocity] pairs");
    std::vector<SchedulePoint> out;
    for (std::size_t i = 0; i < a->size(); ++i) {
      const auto p = read_numbers<2>(*a->get(i), key + "[" + std::to_string(i) + "]");
      out.push_back({p[0], p[1]});
    }
    return out;
  }
  static std::string text(const std::vector<SchedulePoint>& v) {
    if (v.empty()) return "";
    std::string s = "[";
    for (std::size_t i = 0; i < v.size(); ++i)
      s += (i ? ", [" : "[") + float_text(v[i].time) + ", " + float_text(v[i].velocity) + "]";
    return s + "]";
  }
  static bool equal(const std::vector<SchedulePoint>& a, const std::vector<SchedulePoint>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
      if (!same_double(a[i].time, b[i].time) || !same_double(a[i].velocity, b[i].velocity))
        return false;
    return true;
  }
};

// An inline table's keys: each must be one of `known` (names listed in the error).
void check_keys(const toml::table& t, const std::string& key,
                std::initializer_list<std::string_view> known) {
  for (const auto& [sub, value] : t) {
    bool ok = false;
    for (std::string_view k : known) ok = ok || sub.str() == k;
    if (ok) continue;
    std::string list;
    for (std::string_view k : known) list += (list.empty() ? "" : ", ") + std::string(k);
    throw InputError(key + "." + std::string(sub.str()), node_text(value),
                     "unknown key (known: " + list + ")");
  }
}

const toml::table& as_table(const toml::node& n, const std::string& key, const char* what) {
  const auto* t = n.as_table();
  if (!t) wrong_type(key, n, what);
  return *t;
}

Vec3 vec_or(const toml::table& t, const char* name, const std::string& key, Vec3 fallback) {
  const toml::node* n = t.get(name);
  return n ? Codec<Vec3>::read(*n, key + "." + name) : fallback;
}

template <>
struct Codec<std::vector<std::uint64_t>> {
  static constexpr const char* type = "array of integers";
  static std::vector<std::uint64_t> read(const toml::node& n, const std::string& key) {
    const auto* a = n.as_array();
    if (!a) wrong_type(key, n, "an array of grain ids");
    std::vector<std::uint64_t> out;
    for (std::size_t i = 0; i < a->size(); ++i)
      out.push_back(Codec<std::uint64_t>::read(*a->get(i), key + "[" + std::to_string(i) + "]"));
    return out;
  }
  static std::string text(const std::vector<std::uint64_t>& v) {
    std::string s = "[";
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + std::to_string(v[i]);
    return s + "]";
  }
  static bool equal(const std::vector<std::uint64_t>& a, const std::vector<std::uint64_t>& b) {
    return a == b;
  }
};

template <>
struct Codec<std::vector<geometry::Plane>> {
  static constexpr const char* type = "array of planes";
  static std::vector<geometry::Plane> read(const toml::node& n, const std::string& key) {
    const auto* a = n.as_array();
    if (!a) wrong_type(key, n, "an array of { point = [x, y, z], normal = [x, y, z] } tables");
    std::vector<geometry::Plane> out;
    for (std::size_t i = 0; i < a->size(); ++i) {
      const std::string k = key + "[" + std::to_string(i) + "]";
      const toml::table& t = as_table(*a->get(i), k, "{ point = [x, y, z], normal = [x, y, z] }");
      check_keys(t, k, {"point", "normal"});
      if (!t.contains("point") || !t.contains("normal"))
        throw InputError(k, node_text(*a->get(i)), "a plane needs a point and a normal");
      out.push_back({vec_or(t, "point", k, {}), vec_or(t, "normal", k, {})});
    }
    return out;
  }
  static std::string text(const std::vector<geometry::Plane>& v) {
    std::string s = "[";
    for (const auto& p : v)
      s += "\n  { point = " + Codec<Vec3>::text(p.point) +
           ", normal = " + Codec<Vec3>::text(p.normal) + " },";
    return s + (v.empty() ? "]" : "\n]");
  }
  static bool equal(const std::vector<geometry::Plane>& a, const std::vector<geometry::Plane>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
      if (!Codec<Vec3>::equal(a[i].point, b[i].point) ||
          !Codec<Vec3>::equal(a[i].normal, b[i].normal))
        return false;
    return true;
  }
};

constexpr std::pair<const char*, dem::Motion> kMotions[] = {
    {"free", dem::Motion::free},
    {"fixed", dem::Motion::fixed},
    {"prescribed", dem::Motion::prescribed}};

}  // namespace

dem::Motion motion_from_text(std::string_view text, const std::string& key) {
  for (const auto& [name, m] : kMotions)
    if (text == name) return m;
  throw InputError(key, std::string(text), "expected \"free\", \"fixed\" or \"prescribed\"");
}

std::string motion_text(dem::Motion m) {
  for (const auto& [name, v] : kMotions)
    if (v == m) return name;
  return "?";
}

namespace {

template <>
struct Codec<std::vector<GrainSpec>> {
  static constexpr const char* type = "array of grains";
  static std::vector<GrainSpec> read(const toml::node& n, const std::string& key) {
    const auto* a = n.as_array();
    if (!a) wrong_type(key, n, "an array of { position = [x, y, z], ... } tables");
    std::vector<GrainSpec> out;
    for (std::size_t i = 0; i < a->size(); ++i) {
      const std::string k = key + "[" + std::to_string(i) + "]";
      const toml::table& t = as_table(*a->get(i), k, "{ position = [x, y, z], ... }");
      check_keys(t, k, {"position", "velocity", "spin", "diameter", "motion"});
      if (!t.contains("position"))
        throw InputError(k + ".position", "(missing)", "a grain needs its centre, m");
      GrainSpec g;
      g.position = vec_or(t, "position", k, {});
      g.velocity = vec_or(t, "velocity", k, {});
      g.spin = vec_or(t, "spin", k, {});
      if (const toml::node* d = t.get("diameter")) g.diameter = read_number(*d, k + ".diameter");
      if (const toml::node* m = t.get("motion"))
        g.motion = motion_from_text(Codec<std::string>::read(*m, k + ".motion"), k + ".motion");
      out.push_back(g);
    }
    return out;
  }
  static std::string text(const std::vector<GrainSpec>& v) {
    std::string s = "[";
    for (const auto& g : v) {
      s += "\n  { position = " + Codec<Vec3>::text(g.position) +
           ", velocity = " + Codec<Vec3>::text(g.velocity) +
           ", spin = " + Codec<Vec3>::text(g.spin) + ", diameter = " + float_text(g.diameter) +
           ", motion = " + string_text(motion_text(g.motion)) + " },";
    }
    return s + (v.empty() ? "]" : "\n]");
  }
  static bool equal(const std::vector<GrainSpec>& a, const std::vector<GrainSpec>& b) {
    return text(a) == text(b);
  }
};

template <>
struct Codec<std::optional<LatticeSpec>> {
  static constexpr const char* type = "lattice table";
  static std::optional<LatticeSpec> read(const toml::node& n, const std::string& key) {
    const toml::table& t = as_table(
        n, key, "{ lower = [x, y, z], upper = [x, y, z], spacing = a, arrangement = ... }");
    check_keys(t, key, {"lower", "upper", "spacing", "arrangement", "velocity"});
    for (const char* need : {"lower", "upper", "spacing"})
      if (!t.contains(need))
        throw InputError(key + "." + need, "(missing)",
                         "a lattice needs lower, upper (m) and spacing (m)");
    LatticeSpec l;
    l.lower = vec_or(t, "lower", key, {});
    l.upper = vec_or(t, "upper", key, {});
    l.spacing = read_number(*t.get("spacing"), key + ".spacing");
    if (const toml::node* a = t.get("arrangement")) {
      l.arrangement = Codec<std::string>::read(*a, key + ".arrangement");
      if (l.arrangement != "cubic" && l.arrangement != "fcc")
        throw InputError(key + ".arrangement", l.arrangement, "expected \"cubic\" or \"fcc\"");
    }
    l.velocity = vec_or(t, "velocity", key, {});
    return l;
  }
  static std::string text(const std::optional<LatticeSpec>& l) {
    if (!l) return "";
    return "{ lower = " + Codec<Vec3>::text(l->lower) + ", upper = " + Codec<Vec3>::text(l->upper) +
           ", spacing = " + float_text(l->spacing) +
           ", arrangement = " + string_text(l->arrangement) +
           ", velocity = " + Codec<Vec3>::text(l->velocity) + " }";
  }
  static bool equal(const std::optional<LatticeSpec>& a, const std::optional<LatticeSpec>& b) {
    return text(a) == text(b);
  }
};

using geometry::BendSpec;
using geometry::SegmentSpec;
using geometry::StraightSpec;

template <>
struct Codec<std::vector<SegmentSpec>> {
  static constexpr const char* type = "array of inline tables";
  static std::vector<SegmentSpec> read(const toml::node& n, const std::string& key) {
    const auto* a = n.as_array();
    if (!a) wrong_type(key, n, "an array of { straight = L } or { bend = angle_deg, ... } tables");
    std::vector<SegmentSpec> out;
    for (std::size_t i = 0; i < a->size(); ++i) {
      const std::string k = key + "[" + std::to_string(i) + "]";
      const toml::node& item = *a->get(i);
      const auto* t = item.as_table();
      if (!t) wrong_type(k, item, "{ straight = L } or { bend = angle_deg, radius = R, ... }");
      const bool straight = t->contains("straight"), bend = t->contains("bend");
      if (straight == bend)
        throw InputError(k, node_text(item),
                         straight ? "a path entry is either a straight or a bend, not both"
                                  : "a path entry needs exactly one of straight = L (m) or "
                                    "bend = angle_deg (with radius = m, toward = [x, y, z])");
      for (const auto& [sub, value] : *t) {
        const std::string_view s = sub.str();
        const bool known =
            straight ? s == "straight" : (s == "bend" || s == "radius" || s == "toward");
        if (!known)
          throw InputError(k + "." + std::string(s), node_text(value),
                           straight ? "unknown key in a straight path entry (known: straight)"
                                    : "unknown key in a bend path entry (known: bend, radius, "
                                      "toward)");
      }
      if (straight) {
        out.push_back(StraightSpec{read_number(*t->get("straight"), k + ".straight")});
      } else {
        BendSpec b;
        b.angle_deg = read_number(*t->get("bend"), k + ".bend");
        if (!t->contains("radius"))
          throw InputError(k + ".radius", "(missing)",
                           "a bend needs its centreline radius of curvature, m");
        b.radius = read_number(*t->get("radius"), k + ".radius");
        if (const auto* tw = t->get("toward")) b.toward = Codec<Vec3>::read(*tw, k + ".toward");
        out.push_back(b);
      }
    }
    return out;
  }
  static std::string text(const std::vector<SegmentSpec>& v) {
    std::string s = "[";
    for (const auto& seg : v) {
      s += "\n  ";
      if (const auto* st = std::get_if<StraightSpec>(&seg)) {
        s += "{ straight = " + float_text(st->length) + " },";
      } else {
        const auto& b = std::get<BendSpec>(seg);
        s += "{ bend = " + float_text(b.angle_deg) + ", radius = " + float_text(b.radius) +
             ", toward = " + Codec<Vec3>::text(b.toward) + " },";
      }
    }
    return s + (v.empty() ? "]" : "\n]");
  }
  static bool equal(const std::vector<SegmentSpec>& a, const std::vector<SegmentSpec>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (a[i].index() != b[i].index()) return false;
      if (const auto* sa = std::get_if<StraightSpec>(&a[i])) {
        if (!same_double(sa->length, std::get<StraightSpec>(b[i]).length)) return false;
      } else {
        const auto& ba = std::get<BendSpec>(a[i]);
        const auto& bb = std::get<BendSpec>(b[i]);
        if (!same_double(ba.angle_deg, bb.angle_deg) || !same_double(ba.radius, bb.radius) ||
            !Codec<Vec3>::equal(ba.toward, bb.toward))
          return false;
      }
    }
    return true;
  }
};

// A key bound to a member through an accessor `[](auto& c) -> auto& { return c.a.b; }`, which
// serves const and non-const cases alike.
template <class Get>
SchemaEntry field(std::string key, std::string unit, std::string doc, Get get) {
  using T = std::remove_cvref_t<decltype(get(std::declval<Case&>()))>;
  SchemaEntry e;
  e.key = std::move(key);
  e.type = Codec<T>::type;
  e.unit = std::move(unit);
  e.doc = std::move(doc);
  e.read = [get, k = e.key](const toml::node& n, Case& c) { get(c) = Codec<T>::read(n, k); };
  e.write = [get](const Case& c) { return Codec<T>::text(get(c)); };
  e.equal = [get](const Case& a, const Case& b) { return Codec<T>::equal(get(a), get(b)); };
  return e;
}

// An enum key, written as one of the given names.
template <class E, class Get>
SchemaEntry choice(std::string key, std::string doc, Get get,
                   std::vector<std::pair<std::string, E>> names) {
  SchemaEntry e;
  e.key = std::move(key);
  e.type = "string";
  e.unit = "-";
  std::string list;
  for (const auto& [name, value] : names) list += (list.empty() ? "" : " | ") + string_text(name);
  e.doc = std::move(doc) + " (" + list + ")";
  e.read = [get, names, list, k = e.key](const toml::node& n, Case& c) {
    const auto* s = n.as_string();
    if (!s) wrong_type(k, n, "one of " + list);
    for (const auto& [name, value] : names)
      if (s->get() == name) {
        get(c) = value;
        return;
      }
    throw InputError(k, node_text(n), "unknown choice; expected one of " + list);
  };
  e.write = [get, names](const Case& c) {
    for (const auto& [name, value] : names)
      if (get(c) == value) return string_text(name);
    return std::string("\"?\"");
  };
  e.equal = [get](const Case& a, const Case& b) { return get(a) == get(b); };
  return e;
}

// A [wall] key: absent from the file, it takes the particles' value.
template <class Get, class GetParticle>
SchemaEntry wall_field(std::string name, std::string unit, std::string doc, Get get,
                       GetParticle from) {
  SchemaEntry e = field("wall." + name, std::move(unit), std::move(doc), get);
  e.fallback = [get, from](Case& c) { get(c) = from(c); };
  e.default_doc = "particles." + name;
  return e;
}

std::vector<SchemaEntry> build_schema() {
  using dem::TangentialCap;
  std::vector<SchemaEntry> s;
  s.push_back(field(
      "title", "-", "free text describing the case, copied into every output",
      [](auto& c) -> auto& { return c.title; }));
  // [domain]
  s.push_back(choice<DomainKind>(
      "domain.kind",
      "\"pipe\": the pipe of [pipe] (the fluid inside it, its inlet an inflow and its outlet an "
      "outflow); \"box\": the box [lower, upper] with a kind per face (the fluid fills it; the "
      "grains see its wall faces as planes, wrap across its periodic ones and leave through its "
      "inflow and outflow faces)",
      [](auto& c) -> auto& { return c.domain.kind; },
      {{"pipe", DomainKind::pipe}, {"box", DomainKind::box}}));
  s.push_back(field(
      "domain.lower", "m", "box: the lowest corner",
      [](auto& c) -> auto& { return c.domain.lower; }));
  s.push_back(field(
      "domain.upper", "m", "box: the highest corner; each side a whole number of cells h",
      [](auto& c) -> auto& { return c.domain.upper; }));
  {
    const char* axes = "xyz";
    for (int a = 0; a < 3; ++a)
      for (int side = 0; side < 2; ++side) {
        const std::string name = std::string("domain.") + axes[a] + (side == 0 ? "_low" : "_high");
        s.push_back(choice<grid::BoxFaceKind>(
            name,
            std::string("box: the face ") + axes[a] + (side == 0 ? " = lower" : " = upper") +
                ": a no-slip wall, periodic (with its opposite face), an inflow at the [inlet] "
                "velocity into the box, or an outflow (zero-gradient velocity, fixed pressure)",
            [ a, side ](auto& c) -> auto& { return c.domain.faces[a][side]; },
            {{"wall", grid::BoxFaceKind::kWall},
             {"periodic", grid::BoxFaceKind::kPeriodic},
             {"inflow", grid::BoxFaceKind::kInflow},
             {"outflow", grid::BoxFaceKind::kOutflow}}));
      }
  }
  s.push_back(field(
      "domain.planes", "m",
      "plane walls for the grains alone (the fluid does not see them): [{ point = [x, y, z], "
      "normal = [x, y, z] }, ...], each normal pointing to the side where the grains are",
      [](auto& c) -> auto& { return c.domain.planes; }));
  s.back().default_doc = "[]: none";
  // [pipe]
  s.push_back(field(
      "pipe.diameter", "m", "inner diameter D of the pipe",
      [](auto& c) -> auto& { return c.pipe.diameter; }));
  s.push_back(field(
      "pipe.origin", "m", "centre of the inlet cross-section",
      [](auto& c) -> auto& { return c.pipe.origin; }));
  s.push_back(field(
      "pipe.direction", "-", "inlet tangent (flow direction); normalised",
      [](auto& c) -> auto& { return c.pipe.direction; }));
  s.push_back(field(
      "pipe.path", "m, deg",
      "centreline from the inlet: { straight = length } or { bend = angle_deg, "
      "radius = centreline radius, toward = [x, y, z] (default [0, 0, 1]) }",
      [](auto& c) -> auto& { return c.pipe.path; }));
  s.back().default_doc =
      "the paper's elbow: 2.5 D straight, 90 deg bend of radius D toward +z, "
      "5 D straight";
  s.push_back(field(
      "pipe.inlet_closed", "-",
      "the inlet disc closed for the grains (a plane wall there; the fluid's inflow is unchanged)",
      [](auto& c) -> auto& { return c.domain.inlet_closed; }));
  s.push_back(field(
      "pipe.outlet_closed", "-",
      "the outlet disc closed for the grains (a plane wall there, a screen that lets the fluid "
      "through)",
      [](auto& c) -> auto& { return c.domain.outlet_closed; }));
  // [fluid]
  s.push_back(field(
      "fluid.density", "kg/m3", "density of the liquid; also the buoyancy density",
      [](auto& c) -> auto& { return c.fluid.density; }));
  s.push_back(field(
      "fluid.viscosity", "Pa s", "dynamic viscosity of the liquid",
      [](auto& c) -> auto& { return c.fluid.viscosity; }));
  s.push_back(choice<fluid::StepControl>(
      "fluid.step_control",
      "fluid step: \"fixed\" one step of time.fluid_step; \"adaptive\" sub-steps within it, "
      "each with Courant number sum_c max|u_c| dt / h <= fluid.cfl",
      [](auto& c) -> auto& { return c.fluid.step_control; },
      {{"fixed", fluid::StepControl::kFixed}, {"adaptive", fluid::StepControl::kCflAdaptive}}));
  s.push_back(field(
      "fluid.body_acceleration", "m/s2",
      "a volume force per unit mass on the fluid (not gravity, which the fluid does not carry: "
      "its hydrostatic part acts on the grains as buoyancy)",
      [](auto& c) -> auto& { return c.fluid.body_acceleration; }));
  s.push_back(field(
      "fluid.pressure_gradient", "Pa/m",
      "a mean pressure gradient G that drives the flow (periodic boxes): the fluid feels -G / "
      "rho, a resolved grain -G V through the forcing inside it",
      [](auto& c) -> auto& { return c.fluid.mean_pressure_gradient; }));
  s.push_back(field(
      "fluid.cfl", "-", "Courant number of the adaptive step, in (0, 0.5]",
      [](auto& c) -> auto& { return c.fluid.cfl; }));
  s.push_back(choice<fluid::WallForm>(
      "fluid.wall",
      "the pipe wall in continuity, advection and the pressure gradient: \"staircase\" closes "
      "the faces between fluid and solid cells (the viscous term sees the true wall, "
      "Shortley-Weller); \"cut_cell\" weights each face by its open fraction and each cell by "
      "its fluid fraction (docs/theory/fluid.md; under validation, issue 14)",
      [](auto& c) -> auto& { return c.fluid.wall_form; },
      {{"staircase", fluid::WallForm::staircase}, {"cut_cell", fluid::WallForm::cut_cell}}));
  s.push_back(field(
      "fluid.cut_cell_min_fraction", "-",
      "cut_cell: a cell whose fluid volume fraction is below this is solid (small cells), in "
      "[0, 0.5)",
      [](auto& c) -> auto& { return c.fluid.cut_cell_min_fraction; }));
  s.push_back(field(
      "fluid.cut_cell_advection_floor", "-",
      "cut_cell: the fluid fraction a face's advective flux sum is divided by is at least this, "
      "in (0, 1]",
      [](auto& c) -> auto& { return c.fluid.cut_cell_advection_floor; }));
  s.push_back(field(
      "fluid.diffusion_number", "-",
      "bound of the adaptive step on the viscous number nu dt / h^2, in (0, 1/12) (AB2 "
      "diffusion)",
      [](auto& c) -> auto& { return c.fluid.diffusion_number; }));
  s.push_back(field(
      "fluid.poisson_tolerance", "-",
      "pressure solve (MG-PCG) stops at this relative residual ||b - A x|| / ||b||, in (0, 1)",
      [](auto& c) -> auto& { return c.fluid.poisson_rel_tol; }));
  s.push_back(field(
      "fluid.poisson_max_iterations", "-", "MG-PCG iterations per pressure solve, at most",
      [](auto& c) -> auto& { return c.fluid.poisson_max_iter; }));
  // [inlet]
  s.push_back(field(
      "inlet.velocity", "m/s", "uniform inlet velocity U",
      [](auto& c) -> auto& { return c.inlet.velocity; }));
  {
    auto& e = s.back();
    auto w = e.write;
    e.write = [w](const Case& c) { return c.inlet.schedule.empty() ? w(c) : std::string(); };
    e.excludes = "inlet.schedule";
  }
  s.push_back(field(
      "inlet.schedule", "s, m/s",
      "[[t, U], ...]: inlet velocity piecewise linear in time, times increasing, "
      "constant outside",
      [](auto& c) -> auto& { return c.inlet.schedule; }));
  s.back().default_doc = "unset: constant velocity";
  s.back().excludes = "inlet.velocity";
  s.push_back(choice<InletConfig::Profile>(
      "inlet.profile",
      "the inflow's shape: \"uniform\", or \"parabolic\": the pipe's Poiseuille profile "
      "2 U (1 - r^2/R^2), or on a box's inflow face 6 s (1 - s) across each wall-bounded "
      "transverse axis (uniform along periodic ones); the flux is the uniform one's",
      [](auto& c) -> auto& { return c.inlet.profile; },
      {{"uniform", InletConfig::Profile::uniform},
       {"parabolic", InletConfig::Profile::parabolic}}));
  // [coupling]
  s.push_back(choice<CouplingMode>(
      "coupling.mode",
      "\"none\": DEM only, grains in still fluid (buoyancy only); \"fluid\": the fluid solver "
      "alone, no grains ([insertion] ignored); \"resolved\": grains resolved on the fluid grid "
      "by the immersed-boundary method, four-way coupled (docs/theory/coupling.md)",
      [](auto& c) -> auto& { return c.coupling.mode; },
      {{"none", CouplingMode::none},
       {"fluid", CouplingMode::fluid},
       {"resolved", CouplingMode::resolved}}));
  s.push_back(choice<coupling::ForceModel>(
      "coupling.force_model",
      "force on a grain: \"forcing\": reaction to the direct forcing plus the rate of change "
      "of the fluid momentum inside it (Uhlmann 2005, Kempe & Froehlich 2012); \"paper\": "
      "sum of alpha (-grad p + mu lap u) h^3 over the covered cells (the paper's eq. 6)",
      [](auto& c) -> auto& { return c.coupling.force_model; },
      {{"forcing", coupling::ForceModel::forcing}, {"paper", coupling::ForceModel::paper}}));
  s.push_back(field(
      "coupling.internal_fluid", "-",
      "forcing model: include the rate of change of the internal fluid momentum (off only to "
      "study its effect)",
      [](auto& c) -> auto& { return c.coupling.internal_fluid; }));
  s.push_back(field(
      "coupling.forcing_time", "s",
      "relaxation time tau0 of the direct forcing on the faces a grain's surface cuts "
      "(docs/theory/coupling.md): such a face of solid fraction alpha relaxes to the grain's "
      "velocity with the time scale tau0 (1 - alpha) / alpha, so the grain's effective size does "
      "not depend on the fluid step; the default is the paper's step, at which the plain "
      "volume-fraction forcing (0, whose effective grain grows as the step falls) was validated",
      [](auto& c) -> auto& { return c.coupling.forcing_time; }));
  s.push_back(field(
      "coupling.use_torque", "-",
      "hand the grains the hydrodynamic torque; false: zero torque, the force unchanged, as "
      "cfdemSolverIB's ShirgaonkarIB model (no torque unless useTorque is set; issue 16 b1)",
      [](auto& c) -> auto& { return c.coupling.use_torque; }));
  // [particles]
  s.push_back(field(
      "particles.diameter", "m", "grain diameter d",
      [](auto& c) -> auto& { return c.particles.diameter; }));
  s.push_back(field(
      "particles.density", "kg/m3", "grain density",
      [](auto& c) -> auto& { return c.particles.density; }));
  s.push_back(field(
      "particles.youngs_modulus", "Pa", "Young's modulus E of the grains",
      [](auto& c) -> auto& { return c.particles.material.youngs_modulus; }));
  s.push_back(field(
      "particles.poisson_ratio", "-", "Poisson ratio, in (-1, 0.5)",
      [](auto& c) -> auto& { return c.particles.material.poisson_ratio; }));
  s.push_back(field(
      "particles.restitution", "-", "coefficient of restitution e, in (0, 1]",
      [](auto& c) -> auto& { return c.particles.material.restitution; }));
  s.push_back(field(
      "particles.friction", "-", "Coulomb friction coefficient, >= 0",
      [](auto& c) -> auto& { return c.particles.material.friction; }));
  // [wall]
  s.push_back(wall_field(
      "youngs_modulus", "Pa", "Young's modulus of the wall (inf: rigid)",
      [](auto& c) -> auto& { return c.wall.youngs_modulus; },
      [](Case& c) { return c.particles.material.youngs_modulus; }));
  s.push_back(wall_field(
      "poisson_ratio", "-", "Poisson ratio of the wall",
      [](auto& c) -> auto& { return c.wall.poisson_ratio; },
      [](Case& c) { return c.particles.material.poisson_ratio; }));
  s.push_back(wall_field(
      "restitution", "-", "restitution of grain-wall impacts (the pair takes the smaller e)",
      [](auto& c) -> auto& { return c.wall.restitution; },
      [](Case& c) { return c.particles.material.restitution; }));
  s.push_back(wall_field(
      "friction", "-", "friction of the wall (the pair takes the smaller value)",
      [](auto& c) -> auto& { return c.wall.friction; },
      [](Case& c) { return c.particles.material.friction; }));
  // [contact]
  s.push_back(choice<TangentialCap>(
      "contact.tangential_cap",
      "Coulomb cap: \"liggghts\" caps the spring force (LIGGGHTS 3.8), \"strict\" the total",
      [](auto& c) -> auto& { return c.contact.tangential_cap; },
      {{"liggghts", TangentialCap::liggghts}, {"strict", TangentialCap::strict}}));
  s.push_back(field(
      "contact.limit_force", "-", "clip the normal force at zero (LIGGGHTS limitForce)",
      [](auto& c) -> auto& { return c.contact.limit_force; }));
  s.push_back(field(
      "contact.max_impact_speed", "m/s",
      "fastest impact the DEM step must resolve (step <= t_Hertz / 5 at it)",
      [](auto& c) -> auto& { return c.contact.max_impact_speed; }));
  s.push_back(field(
      "contact.rolling_friction", "-",
      "coefficient of rolling friction mu_r of every grain-grain and grain-wall contact "
      "(0: none, the paper's); a sphere on an incline rolls above tan(theta) = mu_r",
      [](auto& c) -> auto& { return c.contact.rolling_friction; }));
  s.push_back(choice<dem::RollingModel>(
      "contact.rolling_model",
      "rolling resistance model (docs/theory/dem.md): \"cdt\", LIGGGHTS' constant directional "
      "torque mu_r k_n delta_n R* against the relative spin; \"epsd2\", LIGGGHTS' elastic-plastic "
      "spring torque (stiffness k_t R*^2, capped at mu_r |F_n| R*, a history per contact)",
      [](auto& c) -> auto& { return c.contact.rolling_model; },
      {{"cdt", dem::RollingModel::cdt}, {"epsd2", dem::RollingModel::epsd2}}));
  // [dem]
  s.push_back(field(
      "dem.skin", "m", "Verlet-list skin", [](auto& c) -> auto& { return c.dem.skin; }));
  s.push_back(field(
      "dem.gravity", "m/s2", "gravitational acceleration",
      [](auto& c) -> auto& { return c.dem.gravity; }));
  // [insertion]
  s.push_back(field(
      "insertion.rate", "1/s", "grains inserted per second (Gamma)",
      [](auto& c) -> auto& { return c.insertion.rate; }));
  s.push_back(field(
      "insertion.seed", "-", "random seed of the insertion positions",
      [](auto& c) -> auto& { return c.insertion.seed; }));
  s.push_back(field(
      "insertion.region_start", "m",
      "start of the insertion slab, centreline distance from the inlet",
      [](auto& c) -> auto& { return c.insertion.region_start; }));
  s.push_back(field(
      "insertion.region_length", "m",
      "length of the insertion slab along the "
      "centreline, >= particles.diameter",
      [](auto& c) -> auto& { return c.insertion.region_length; }));
  s.push_back(field(
      "insertion.start_time", "s", "first insertion time",
      [](auto& c) -> auto& { return c.insertion.start_time; }));
  s.push_back(field(
      "insertion.end_time", "s", "insertion stops after this time (inf: never)",
      [](auto& c) -> auto& { return c.insertion.end_time; }));
  s.push_back(field(
      "insertion.speed", "m/s", "initial grain speed along the pipe axis",
      [](auto& c) -> auto& { return c.insertion.speed; }));
  s.back().default_doc = "unset: the inlet velocity";
  s.push_back(field(
      "insertion.attempts", "-", "random tries per grain before it is counted as not inserted",
      [](auto& c) -> auto& { return c.insertion.attempts; }));
  // [grid]
  s.push_back(field(
      "grid.cells_per_diameter", "-", "fluid cells per grain diameter: h = d / this",
      [](auto& c) -> auto& { return c.grid.cells_per_diameter; }));
  s.push_back(field(
      "grid.cell_size", "m", "fluid cell size h; overrides cells_per_diameter when given",
      [](auto& c) -> auto& { return c.grid.cell_size; }));
  s.back().default_doc = "unset: particles.diameter / cells_per_diameter";
  // [time]
  s.push_back(field(
      "time.end", "s", "simulated time of the run", [](auto& c) -> auto& { return c.time.end; }));
  s.push_back(field(
      "time.fluid_step", "s", "fluid time step dt",
      [](auto& c) -> auto& { return c.time.fluid_step; }));
  s.push_back(field(
      "time.dem_substeps", "-", "DEM steps per fluid step (DEM step = dt / this)",
      [](auto& c) -> auto& { return c.time.dem_substeps; }));
  // [output]
  s.push_back(field(
      "output.every", "s", "simulated time between outputs (series, VTK, dump)",
      [](auto& c) -> auto& { return c.output.every; }));
  s.push_back(field(
      "output.checkpoint_every", "s", "simulated time between checkpoints",
      [](auto& c) -> auto& { return c.output.checkpoint_every; }));
  s.push_back(field(
      "output.vtk", "-", "write particles, contacts and fluid as VTK files",
      [](auto& c) -> auto& { return c.output.vtk; }));
  s.push_back(field(
      "output.dump", "-", "write a LAMMPS-style text dump of the particles",
      [](auto& c) -> auto& { return c.output.dump; }));
  s.push_back(field(
      "output.progress_every", "s (wall)", "wall-clock time between progress lines in the log",
      [](auto& c) -> auto& { return c.output.progress_every; }));
  s.push_back(field(
      "output.fluid_every", "s",
      "simulated time between fluid VTK images (whole box and the plane y = 0); 0: none",
      [](auto& c) -> auto& { return c.output.fluid_every; }));
  s.push_back(field(
      "output.average_start", "s",
      "the fluid's time averages (fluid_mean*.vti) accumulate from this time (inf: none)",
      [](auto& c) -> auto& { return c.output.average_start; }));
  s.push_back(field(
      "output.contacts", "-",
      "contacts.csv: every contact at each output instant (grains by id, or the wall; overlap, "
      "normal and tangential force)",
      [](auto& c) -> auto& { return c.output.contacts; }));
  s.push_back(field(
      "output.traces", "-",
      "ids of grains traced in traces.csv (position, velocity, spin, force, torque and the "
      "fluid's force on each)",
      [](auto& c) -> auto& { return c.output.traces; }));
  s.back().default_doc = "[]: none";
  s.push_back(field(
      "output.trace_every", "s",
      "simulated time between rows of traces.csv, a whole number of DEM steps; 0: every DEM step",
      [](auto& c) -> auto& { return c.output.trace_every; }));
  // [analysis]
  s.push_back(field(
      "analysis.horizontal", "m",
      "[x0, x1]: x-range of the horizontal averaging region (paper: 1.5D-2.5D)",
      [](auto& c) -> auto& { return c.analysis.horizontal; }));
  s.push_back(field(
      "analysis.vertical", "m",
      "[z0, z1]: z-range of the vertical averaging region (paper: 3D-4D from the "
      "outlet)",
      [](auto& c) -> auto& { return c.analysis.vertical; }));
  // [initial]
  s.push_back(field(
      "initial.from", "-",
      "an earlier run's output folder or checkpoint (relative to the working directory): this "
      "run starts at its time with its grains (positions, velocities, contact histories) and "
      "insertion sequence, and its fluid velocity resampled onto this grid (the pressure "
      "afresh: the first row's pressure drop and grain-wall contacts read 0); the pipe, the "
      "grains' diameter and density, dem.skin and the insertion keys must equal that run's (the "
      "materials, contact options and gravity may differ); exits are counted from this start; "
      "--restart does not read it",
      [](auto& c) -> auto& { return c.initial.from; }));
  s.back().default_doc = "\"\": an empty pipe, fluid at rest, t = 0";
  s.push_back(field(
      "initial.grains", "m, m/s, rad/s",
      "grains placed at t = 0 (ids 0, 1, ... in order): [{ position = [x, y, z], velocity = "
      "[..], spin = [..], diameter = d (0: particles.diameter), motion = \"free\" | \"fixed\" | "
      "\"prescribed\" (moves at its given velocity and spin) }, ...]",
      [](auto& c) -> auto& { return c.initial.grains; }));
  s.back().default_doc = "[]: none";
  s.push_back(field(
      "initial.grains_file", "-",
      "a CSV file of grains placed at t = 0 after initial.grains, relative to the case file's "
      "folder: a header row naming x, y, z (m) and optionally vx, vy, vz (m/s), wx, wy, wz "
      "(rad/s), diameter (m), motion (free, fixed or prescribed)",
      [](auto& c) -> auto& { return c.initial.grains_file; }));
  s.back().default_doc = "\"\": none";
  s.push_back(field(
      "initial.lattice", "m",
      "grains on a lattice at t = 0, after the others: { lower = [x, y, z], upper = [x, y, z], "
      "spacing = a, arrangement = \"cubic\" | \"fcc\" (a: the cube edge), velocity = [..] }; "
      "a node is kept where its grain lies inside the domain clear of every wall",
      [](auto& c) -> auto& { return c.initial.lattice; }));
  s.back().default_doc = "unset: none";
  s.push_back(field(
      "initial.fluid_velocity", "m/s",
      "the fluid's uniform velocity at t = 0 in its cells (the first projection makes it "
      "divergence-free), e.g. an impulsive start",
      [](auto& c) -> auto& { return c.initial.fluid_velocity; }));
  s.push_back(field(
      "initial.fluid_velocity_noise", "-",
      "a uniform noise in [-1, 1) times this fraction of |initial.fluid_velocity| on the "
      "components it leaves zero, a fixed function of each face's position (reproducible), to "
      "seed an instability",
      [](auto& c) -> auto& { return c.initial.fluid_velocity_noise; }));
  // [stop]
  s.push_back(field(
      "stop.after", "s", "no stop condition is checked before this time",
      [](auto& c) -> auto& { return c.stop.after; }));
  s.push_back(field(
      "stop.kinetic_energy_below", "J",
      "stop when the grains' total kinetic energy (translation and rotation) falls below this, "
      "at an output instant (0: off)",
      [](auto& c) -> auto& { return c.stop.kinetic_energy_below; }));
  s.push_back(field(
      "stop.steady", "-",
      "stop when this column is steady: a series.csv column, or \"grain<ID>.<column>\" of "
      "traces.csv; its (max - min) / |mean| over the last stop.steady_window s of output "
      "instants below stop.steady_tolerance (\"\": off)",
      [](auto& c) -> auto& { return c.stop.steady; }));
  s.push_back(field(
      "stop.steady_window", "s", "the window of the steadiness test",
      [](auto& c) -> auto& { return c.stop.steady_window; }));
  s.push_back(field(
      "stop.steady_tolerance", "-", "the relative range that counts as steady",
      [](auto& c) -> auto& { return c.stop.steady_tolerance; }));
  s.push_back(field(
      "stop.quantity", "-",
      "stop when this column (series.csv, or \"grain<ID>.<column>\") falls below stop.below or "
      "rises above stop.above at an output instant (\"\": off)",
      [](auto& c) -> auto& { return c.stop.quantity; }));
  s.push_back(field(
      "stop.below", "(the column's)", "the lower bound of stop.quantity (nan: none)",
      [](auto& c) -> auto& { return c.stop.below; }));
  s.push_back(field(
      "stop.above", "(the column's)", "the upper bound of stop.quantity (nan: none)",
      [](auto& c) -> auto& { return c.stop.above; }));
  return s;
}

}  // namespace

std::span<const SchemaEntry> case_schema() {
  static const std::vector<SchemaEntry> schema = build_schema();
  return schema;
}

const SchemaEntry* find_schema_entry(std::string_view key) {
  for (const auto& e : case_schema())
    if (e.key == key) return &e;
  return nullptr;
}

std::span<const SchemaTable> case_tables() {
  static const std::vector<SchemaTable> tables = {
      {"", "top-level keys"},
      {"domain", "where the fluid and the grains live: the pipe of [pipe], or a box of six faces"},
      {"pipe", "the pipe: one inner diameter, a centreline of straight and bend segments"},
      {"fluid", "the carrier liquid"},
      {"inlet", "the uniform inlet velocity, constant or scheduled"},
      {"coupling", "how grains and fluid interact"},
      {"particles", "the grains: one species of spheres (Hertz-Mindlin material)"},
      {"wall", "the pipe wall's material; each key omitted takes the [particles] value"},
      {"contact", "options of the Hertz-Mindlin contact law"},
      {"dem", "DEM engine settings (the buoyancy density is fluid.density)"},
      {"insertion", "grains enter in a slab of the pipe next to the inlet at a steady rate"},
      {"grid", "the uniform Cartesian fluid grid"},
      {"time", "time stepping"},
      {"output", "what is written, and how often"},
      {"analysis", "averaging regions of the paper (DESIGN §2)"},
      {"initial",
       "what a fresh run starts from: an earlier run's checkpoint (e.g. on a finer grid), or "
       "grains placed by the case, and the fluid's initial velocity"},
      {"stop", "conditions that end a run before time.end"},
  };
  return tables;
}

}  // namespace ibdem::io
