// Particles: append, compact and permute the per-grain arrays together.
#include "dem/particles.hpp"

namespace ibdem::dem {

namespace {

// Apply f(vector) to every per-grain array of a and the matching one of b.
template <class F>
void for_each_array(Particles& a, Particles& b, F&& f) {
  f(a.id, b.id);
  f(a.radius, b.radius);
  f(a.mass, b.mass);
  f(a.inv_mass, b.inv_mass);
  f(a.inv_inertia, b.inv_inertia);
  f(a.x, b.x);
  f(a.v, b.v);
  f(a.omega, b.omega);
  f(a.force, b.force);
  f(a.torque, b.torque);
  f(a.external_force, b.external_force);
  f(a.external_torque, b.external_torque);
  f(a.insertion_time, b.insertion_time);
  f(a.quadrant, b.quadrant);
  f(a.motion, b.motion);
  f(a.x_ref, b.x_ref);
  f(a.wall_hint, b.wall_hint);
}

}  // namespace

void Particles::push_back(std::uint64_t id_, double radius_, double mass_, double inertia,
                          const Vec3& x_, const Vec3& v_, const Vec3& omega_,
                          double insertion_time_, int quadrant_, Motion motion_) {
  id.push_back(id_);
  radius.push_back(radius_);
  mass.push_back(mass_);
  inv_mass.push_back(1.0 / mass_);
  inv_inertia.push_back(1.0 / inertia);
  x.push_back(x_);
  v.push_back(v_);
  omega.push_back(omega_);
  force.push_back(Vec3{});
  torque.push_back(Vec3{});
  external_force.push_back(Vec3{});
  external_torque.push_back(Vec3{});
  insertion_time.push_back(insertion_time_);
  quadrant.push_back(quadrant_);
  motion.push_back(static_cast<std::uint8_t>(motion_));
  x_ref.push_back(x_);
  wall_hint.push_back(0);
  for (int k = 0; k < wall_slots; ++k) wall_xi.push_back(Vec3{});
}

void Particles::compact(const std::vector<unsigned char>& keep) {
  const std::size_t n = size();
  const auto ws = static_cast<std::size_t>(wall_slots);
  std::size_t m = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!keep[i]) continue;
    if (m != i) {
      Particles& self = *this;
      for_each_array(self, self, [&](auto& arr, auto&) { arr[m] = arr[i]; });
      for (std::size_t k = 0; k < ws; ++k) wall_xi[m * ws + k] = wall_xi[i * ws + k];
      if (!wall_roll.empty()) {
        for (std::size_t k = 0; k < ws; ++k) wall_roll[m * ws + k] = wall_roll[i * ws + k];
      }
    }
    ++m;
  }
  for_each_array(*this, *this, [&](auto& arr, auto&) { arr.resize(m); });
  wall_xi.resize(m * ws);
  if (!wall_roll.empty()) wall_roll.resize(m * ws);
}

void Particles::permute(const std::vector<std::size_t>& order, Particles& scratch) {
  const std::size_t n = size();
  const auto ws = static_cast<std::size_t>(wall_slots);
  for_each_array(*this, scratch, [&](auto& arr, auto& tmp) {
    tmp.resize(n);
    for (std::size_t k = 0; k < n; ++k) tmp[k] = arr[order[k]];
    arr.swap(tmp);
  });
  scratch.wall_xi.resize(n * ws);
  for (std::size_t k = 0; k < n; ++k) {
    for (std::size_t w = 0; w < ws; ++w) scratch.wall_xi[k * ws + w] = wall_xi[order[k] * ws + w];
  }
  wall_xi.swap(scratch.wall_xi);
  if (!wall_roll.empty()) {
    scratch.wall_roll.resize(n * ws);
    for (std::size_t k = 0; k < n; ++k) {
      for (std::size_t w = 0; w < ws; ++w)
        scratch.wall_roll[k * ws + w] = wall_roll[order[k] * ws + w];
    }
    wall_roll.swap(scratch.wall_roll);
  }
}

void Particles::reserve(std::size_t n) {
  for_each_array(*this, *this, [&](auto& arr, auto&) { arr.reserve(n); });
  wall_xi.reserve(n * static_cast<std::size_t>(wall_slots));
}

void Particles::clear() {
  for_each_array(*this, *this, [&](auto& arr, auto&) { arr.clear(); });
  wall_xi.clear();
  wall_roll.clear();
}

}  // namespace ibdem::dem
