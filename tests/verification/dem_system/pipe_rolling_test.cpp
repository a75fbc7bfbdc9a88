// A single grain in a straight pipe: rest, rolling and sliding (rigid-body mechanics of a
// sphere on an incline, e.g. Goldsmith, Impact (1960), or any dynamics text).
//  - At rest on the bottom of a horizontal pipe, started at the Hertz equilibrium overlap
//    (4/3) E* sqrt(r) delta^(3/2) = m g' (the kernel's law, R* = r for a wall), it stays at
//    rest for 1 s under gravity. Tolerance: the residual is round-off of the equilibrium
//    (|F| ~ 1e-16 relative), far below the 1e-9 m and 1e-7 m/s bounds, while any spurious wall
//    force of 1e-4 m g' would move the grain by ~5e-5 m in 1 s.
//  - On a pipe tilted by theta with tan(theta) < (7/2) mu the sphere rolls without slipping:
//    axial acceleration (5/7) g' sin(theta), contact-point slip ~ 0. Above that angle it slides:
//    a = g'(sin(theta) - mu cos(theta)) and w = (5/2) mu g' cos(theta) t / r.
//    g' = g (1 - rho_f/rho_s) (buoyancy). Tolerance 1% (the brief's figure): the elastic
//    tangential spring adds a micro-slip transient of a few 1e-4 s that the least-squares fit
//    over 0.2 s averages out to well below that.
// Would catch: a wrong buoyancy or gravity, a wrong pipe-wall normal or overlap (rest), a
// tangential spring that cannot hold rolling (5/7 g' sin(theta)), a Coulomb limit other than mu Fn
// while sliding, and a wrong moment of inertia or contact lever (the spin-up).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/constants.hpp"
#include "dem/dem_system.hpp"
#include "geometry/pipe_path.hpp"

using namespace ibdem;
using namespace ibdem::dem;

namespace {

constexpr double kDt = 2e-5;

geometry::PipePath tilted_pipe(double theta) {
  geometry::PipeSpec spec;
  spec.diameter = 0.0254;
  spec.direction = {std::cos(theta), 0.0, -std::sin(theta)};
  spec.path = {geometry::StraightSpec{1.0}};
  return geometry::PipePath(spec);
}

double reduced_gravity(const DemSystem& dem) {
  const EngineConfig& e = dem.engine_config();
  return norm(e.gravity) * (1.0 - e.fluid_density / dem.particle_config().density);
}

// Overlap of a grain of radius r pressed on a wall by the normal load fn (Hertz, R* = r).
double hertz_overlap(const DemSystem& dem, double r, double fn) {
  const double e_star = dem.wall_coefficients().e_star;
  return std::pow(3.0 * fn / (4.0 * e_star * std::sqrt(r)), 2.0 / 3.0);
}

struct Track {
  std::vector<double> t, v_axial, w_abs, slip;
};

// One grain at the bottom of the pipe at arc length 0.05 m, at its equilibrium overlap.
Track roll(double theta, double duration, Vec3* x0_out = nullptr, DemSystem** keep = nullptr) {
  static std::unique_ptr<DemSystem> held;
  held = std::make_unique<DemSystem>(ParticleConfig{}, Material{}, ContactConfig{}, EngineConfig{},
                                     tilted_pipe(theta));
  DemSystem& dem = *held;
  const geometry::PipePath& pipe = *dem.pipe();
  const double r = 0.5 * dem.particle_config().diameter;
  const geometry::CenterlinePoint c = pipe.centerline(0.05);
  const Vec3 down{0, 0, -1};
  const Vec3 b = normalized(down - dot(down, c.tangent) * c.tangent);  // toward the bottom
  const double fn = dem.mass_of(r) * reduced_gravity(dem) * std::cos(theta);
  const double delta = hertz_overlap(dem, r, fn);
  GrainInit g;
  g.x = c.point + (pipe.radius() - r + delta) * b;
  dem.add_grain(g);
  if (x0_out) *x0_out = g.x;
  if (keep) *keep = &dem;
  Track tr;
  const int steps = static_cast<int>(std::lround(duration / kDt));
  for (int s = 0; s < steps; ++s) {
    dem.step(kDt);
    const Particles& p = dem.particles();
    tr.t.push_back(dem.time());
    tr.v_axial.push_back(dot(p.v[0], c.tangent));
    tr.w_abs.push_back(norm(p.omega[0]));
    const Vec3 v_contact = p.v[0] + cross(p.omega[0], r * b);
    tr.slip.push_back(dot(v_contact, c.tangent));
  }
  return tr;
}

// Least-squares slope of y(t) over t >= t0.
double slope(const std::vector<double>& t, const std::vector<double>& y, double t0) {
  double n = 0, st = 0, sy = 0, stt = 0, sty = 0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    if (t[k] < t0) continue;
    n += 1;
    st += t[k];
    sy += y[k];
    stt += t[k] * t[k];
    sty += t[k] * y[k];
  }
  return (n * sty - st * sy) / (n * stt - st * st);
}

}  // namespace

TEST(DemPipe, GrainAtRestOnPipeBottomStaysAtRest) {
  Vec3 x0;
  DemSystem* dem = nullptr;
  const Track tr = roll(0.0, 1.0, &x0, &dem);
  double v_max = 0.0;
  for (double v : tr.v_axial) v_max = std::max(v_max, std::abs(v));
  const Particles& p = dem->particles();
  EXPECT_LT(norm(p.x[0] - x0), 1e-9);
  EXPECT_LT(norm(p.v[0]), 1e-7);
  EXPECT_LT(v_max, 1e-7);
  EXPECT_LT(norm(p.omega[0]), 1e-5);
  EXPECT_EQ(dem->contact_counts().grain_wall, 1u);
}

TEST(DemPipe, RollsWithoutSlipBelowFrictionAngle) {
  const double theta = 20.0 * kPi / 180.0;  // tan = 0.36 < 3.5 mu = 0.875
  DemSystem* dem = nullptr;
  const Track tr = roll(theta, 0.2, nullptr, &dem);
  const double g1 = reduced_gravity(*dem);
  ASSERT_LT(std::tan(theta), 3.5 * dem->wall_coefficients().mu);
  const double a = slope(tr.t, tr.v_axial, 0.02);
  EXPECT_NEAR(a, 5.0 / 7.0 * g1 * std::sin(theta), 0.01 * 5.0 / 7.0 * g1 * std::sin(theta));
  // Rolling without slip: the contact point does not move (micro-slip of the spring only).
  const double v_end = tr.v_axial.back();
  EXPECT_GT(v_end, 0.05);
  for (std::size_t k = tr.t.size() / 10; k < tr.t.size(); ++k) {
    ASSERT_LT(std::abs(tr.slip[k]), 1e-3 * v_end) << "t = " << tr.t[k];
  }
}

TEST(DemPipe, SlidesAboveFrictionAngle) {
  const double theta = 50.0 * kPi / 180.0;  // tan = 1.19 > 3.5 mu = 0.875
  DemSystem* dem = nullptr;
  const Track tr = roll(theta, 0.1, nullptr, &dem);
  const double g1 = reduced_gravity(*dem);
  const double mu = dem->wall_coefficients().mu;
  const double r = 0.5 * dem->particle_config().diameter;
  ASSERT_GT(std::tan(theta), 3.5 * mu);
  const double a_exact = g1 * (std::sin(theta) - mu * std::cos(theta));
  EXPECT_NEAR(slope(tr.t, tr.v_axial, 0.01), a_exact, 0.01 * a_exact);
  const double w_dot_exact = 2.5 * mu * g1 * std::cos(theta) / r;
  EXPECT_NEAR(slope(tr.t, tr.w_abs, 0.01), w_dot_exact, 0.01 * w_dot_exact);
  EXPECT_NEAR(tr.w_abs.back(), w_dot_exact * tr.t.back(), 0.01 * w_dot_exact * tr.t.back());
  // It slides: the contact point moves at a growing speed ((a - r w_dot) t).
  EXPECT_GT(tr.slip.back(), 0.5 * (a_exact - r * w_dot_exact) * tr.t.back());
}
