#pragma once
// Column: a named, non-owning view of one per-item quantity (a std::span of double, Vec3, int32,
// int64 or uint64), so that any module can hand its data to the output writers without the writers
// knowing its types; plus the shortest round-trip number formatting every text writer shares.
#include <charconv>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <system_error>
#include <type_traits>
#include <variant>

#include "core/error.hpp"
#include "core/vec3.hpp"

namespace ibdem::io {

static_assert(sizeof(Vec3) == 3 * sizeof(double) && std::is_trivially_copyable_v<Vec3>,
              "writers copy Vec3 arrays as packed triples of doubles");

/// A named column of n values; a Vec3 column has 3 components per value.
struct Column {
  using Data =
      std::variant<std::span<const double>, std::span<const Vec3>, std::span<const std::int32_t>,
                   std::span<const std::int64_t>, std::span<const std::uint64_t>>;

  Column(std::string name_, std::span<const double> v) : name(std::move(name_)), data(v) {}
  Column(std::string name_, std::span<const Vec3> v) : name(std::move(name_)), data(v) {}
  Column(std::string name_, std::span<const std::int32_t> v) : name(std::move(name_)), data(v) {}
  Column(std::string name_, std::span<const std::int64_t> v) : name(std::move(name_)), data(v) {}
  Column(std::string name_, std::span<const std::uint64_t> v) : name(std::move(name_)), data(v) {}

  std::size_t size() const {
    return std::visit([](const auto& s) { return s.size(); }, data);
  }
  int components() const { return std::holds_alternative<std::span<const Vec3>>(data) ? 3 : 1; }
  bool is_integer() const {
    return std::holds_alternative<std::span<const std::int32_t>>(data) ||
           std::holds_alternative<std::span<const std::int64_t>>(data) ||
           std::holds_alternative<std::span<const std::uint64_t>>(data);
  }

  std::string name;
  Data data;
};

/// Append the shortest decimal text that reads back to exactly x (std::to_chars).
inline void append_number(std::string& out, double x) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  out.append(buf, r.ptr);
}
inline void append_number(std::string& out, std::int32_t x) {
  char buf[16];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  out.append(buf, r.ptr);
}
inline void append_number(std::string& out, std::int64_t x) {
  char buf[24];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  out.append(buf, r.ptr);
}
inline void append_number(std::string& out, std::uint64_t x) {
  char buf[24];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  out.append(buf, r.ptr);
}
inline std::string format_number(double x) {
  std::string s;
  append_number(s, x);
  return s;
}

/// Parse a whole string as a double (std::from_chars); throws ibdem::Error naming `what`.
inline double parse_double(std::string_view text, std::string_view what) {
  double x = 0.0;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), x);
  if (r.ec != std::errc() || r.ptr != text.data() + text.size())
    throw Error(std::string(what) + ": not a number: '" + std::string(text) + "'");
  return x;
}

}  // namespace ibdem::io
