// Case helpers: the inlet schedule and schema-wise equality.
#include "io/config/case.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/constants.hpp"
#include "core/error.hpp"
#include "dem/contact/contact_times.hpp"
#include "dem/contact/hertz_mindlin.hpp"
#include "io/config/case_schema.hpp"
#include "io/config/toml_text.hpp"

namespace ibdem::io {

double InletConfig::velocity_at(double t) const {
  if (schedule.empty()) return velocity;
  if (t <= schedule.front().time) return schedule.front().velocity;
  for (std::size_t i = 1; i < schedule.size(); ++i) {
    const auto& a = schedule[i - 1];
    const auto& b = schedule[i];
    if (t <= b.time)
      return a.velocity + (b.velocity - a.velocity) * (t - a.time) / (b.time - a.time);
  }
  return schedule.back().velocity;
}

double InletConfig::max_velocity() const {
  if (schedule.empty()) return velocity;
  double u = schedule.front().velocity;
  for (const auto& p : schedule) u = std::max(u, p.velocity);
  return u;  // piecewise linear: the maximum is at a node
}

bool same_case(const Case& a, const Case& b) {
  for (const auto& e : case_schema())
    if (!e.equal(a, b)) return false;
  return a.dem.fluid_density == b.dem.fluid_density;
}

double grain_volume(const Case& c) {
  const double d = c.particles.diameter;
  return kPi / 6.0 * d * d * d;
}

double grain_mass(const Case& c) { return c.particles.density * grain_volume(c); }

double hertz_time_grain_grain(const Case& c, double v) {
  const auto& m = c.particles.material;
  const double e_star = dem::combine(m, m).e_star;
  return dem::hertz_contact_time(e_star, 0.25 * c.particles.diameter, 0.5 * grain_mass(c), v);
}

double hertz_time_grain_wall(const Case& c, double v) {
  const double e_star = dem::combine(c.particles.material, c.wall).e_star;
  return dem::hertz_contact_time(e_star, 0.5 * c.particles.diameter, grain_mass(c), v);
}

double rayleigh_time(const Case& c) {
  const auto& m = c.particles.material;
  const double g = m.youngs_modulus / (2.0 * (1.0 + m.poisson_ratio));
  return dem::rayleigh_time(0.5 * c.particles.diameter, c.particles.density, g, m.poisson_ratio);
}

std::uint64_t fluid_step_count(const Case& c) {
  const double n = std::round(c.time.end / c.time.fluid_step);
  if (!(n >= 1.0 && n <= kMaxSteps))
    throw InputError("time.end", float_text(c.time.end),
                     "time.end / time.fluid_step = " + float_text(c.time.end / c.time.fluid_step) +
                         " fluid steps, which must be in [1, 2^53] (time.fluid_step = " +
                         float_text(c.time.fluid_step) + " s)");
  if (std::abs(n * c.time.fluid_step - c.time.end) > 1e-9 * c.time.end)
    throw InputError("time.end", float_text(c.time.end),
                     "must be a whole number of fluid steps (time.fluid_step = " +
                         float_text(c.time.fluid_step) + " s): the nearest are " +
                         float_text(std::max(1.0, std::floor(c.time.end / c.time.fluid_step)) *
                                    c.time.fluid_step) +
                         " and " +
                         float_text(std::ceil(c.time.end / c.time.fluid_step) * c.time.fluid_step) +
                         " s");
  return static_cast<std::uint64_t>(n);
}

std::uint64_t steps_per_interval(const Case& c, double interval, const std::string& key) {
  const double dt = c.time.fluid_step;
  if (interval == 0.0 || std::isinf(interval)) return 0;
  if (!(interval > 0.0)) throw InputError(key, float_text(interval), "must be > 0");
  const double total = static_cast<double>(fluid_step_count(c));
  const double n = std::round(interval / dt);
  if (n > total) return 0;  // longer than the run: only its first and last instants
  if (n < 1.0 || std::abs(n * dt - interval) > 1e-9 * std::max(interval, dt))
    throw InputError(key, float_text(interval),
                     "must be a whole number of fluid steps (time.fluid_step = " + float_text(dt) +
                         " s): the nearest are " +
                         float_text(std::max(1.0, std::floor(interval / dt)) * dt) + " and " +
                         float_text(std::max(1.0, std::ceil(interval / dt)) * dt) + " s");
  return static_cast<std::uint64_t>(n);
}

std::uint64_t average_first_step(const Case& c) {
  const double dt = c.time.fluid_step;
  const double first = std::max(1.0, std::ceil(c.output.average_start / dt - 1e-9));
  if (!(first <= static_cast<double>(fluid_step_count(c))))
    return std::numeric_limits<std::uint64_t>::max();  // inf, or after the end: no averages
  return static_cast<std::uint64_t>(first);
}

double cell_size(const Case& c) {
  return c.grid.cell_size ? *c.grid.cell_size : c.particles.diameter / c.grid.cells_per_diameter;
}

}  // namespace ibdem::io
