// DemSystem: velocity Verlet, neighbour rebuilds with history transfer, contact forces, walls,
// removal and state access (algorithm in dem_system.hpp).
#include "dem/dem_system.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "core/constants.hpp"
#include "core/error.hpp"
#include "dem/neighbor/neighbor_list.hpp"

namespace ibdem::dem {

namespace {

// Below this many grains a loop runs on one thread: the fork/join costs more than the work
// (results do not depend on the thread count either way).
constexpr std::size_t kParallelMin = 512;

bool nonzero(const Vec3& a) { return a.x != 0.0 || a.y != 0.0 || a.z != 0.0; }

}  // namespace

DemSystem::DemSystem(const ParticleConfig& particle, const Material& wall,
                     const ContactConfig& contact, const EngineConfig& engine,
                     std::optional<geometry::PipePath> pipe, std::vector<geometry::Plane> planes,
                     std::optional<PeriodicBox> box)
    : particle_(particle),
      wall_material_(wall),
      contact_(contact),
      engine_(engine),
      pipe_(std::move(pipe)),
      planes_(std::move(planes)),
      box_(box),
      list_(std::make_unique<NeighborList>()) {
  if (!(particle_.diameter > 0.0)) {
    throw InputError("particles.diameter", std::to_string(particle_.diameter), "must be > 0");
  }
  if (!(particle_.density > 0.0)) {
    throw InputError("particles.density", std::to_string(particle_.density), "must be > 0");
  }
  if (!(engine_.skin > 0.0)) {
    throw InputError("dem.skin", std::to_string(engine_.skin), "must be > 0");
  }
  if (!(engine_.fluid_density >= 0.0)) {
    throw InputError("dem.fluid_density", std::to_string(engine_.fluid_density), "must be >= 0");
  }
  for (const Material* m : {&particle_.material, &wall_material_}) {
    if (!(m->restitution > 0.0 && m->restitution <= 1.0)) {
      throw InputError("restitution", std::to_string(m->restitution), "must be in (0, 1]");
    }
    if (!(m->friction >= 0.0)) {
      throw InputError("friction", std::to_string(m->friction), "must be >= 0");
    }
  }
  if (!(contact_.rolling_friction >= 0.0 && std::isfinite(contact_.rolling_friction))) {
    throw InputError("contact.rolling_friction", std::to_string(contact_.rolling_friction),
                     "must be finite and >= 0");
  }
  for (auto& pl : planes_) {
    const double len = norm(pl.normal);
    if (!(len > 0.0)) throw InputError("plane.normal", "0", "must be non-zero");
    pl.normal /= len;
  }
  if (box_) {
    for (int a = 0; a < 3; ++a) {
      if (box_->periodic[a] && !(box_->hi[a] > box_->lo[a])) {
        throw InputError("box", "axis " + std::to_string(a), "periodic axis needs hi > lo");
      }
    }
  }
  pair_coef_ = combine(particle_.material, particle_.material, contact_.tangential_cap,
                       contact_.limit_force);
  wall_coef_ =
      combine(particle_.material, wall_material_, contact_.tangential_cap, contact_.limit_force);
  p_.wall_slots = (pipe_ ? 1 : 0) + static_cast<int>(planes_.size());
  scratch_.wall_slots = p_.wall_slots;
  epsd2_ = contact_.rolling_friction > 0.0 && contact_.rolling_model == RollingModel::epsd2;
}

DemSystem::~DemSystem() = default;

double DemSystem::mass_of(double radius) const {
  return particle_.density * (4.0 / 3.0) * kPi * radius * radius * radius;
}

std::uint64_t DemSystem::add_grain(const GrainInit& g) {
  detach_history();
  const double r = g.radius > 0.0 ? g.radius : 0.5 * particle_.diameter;
  const double m = mass_of(r);
  const std::uint64_t id = next_id_++;
  const bool fixed = g.motion == Motion::fixed;
  p_.push_back(id, r, m, 0.4 * m * r * r, g.x, fixed ? Vec3{} : g.v, fixed ? Vec3{} : g.omega,
               g.insertion_time, g.quadrant, g.motion);
  if (epsd2_) p_.wall_roll.resize(p_.size() * static_cast<std::size_t>(p_.wall_slots));
  // Body force (gravity and buoyancy), so that the first half-kick is right (no contacts: the
  // caller places grains without overlap).
  const double volume = (4.0 / 3.0) * kPi * r * r * r;
  p_.force.back() = (m - engine_.fluid_density * volume) * engine_.gravity;
  ++layout_version_;
  return id;
}

std::ptrdiff_t DemSystem::index_of(std::uint64_t id) const {
  for (std::size_t i = 0; i < p_.size(); ++i) {
    if (p_.id[i] == id) return static_cast<std::ptrdiff_t>(i);
  }
  return -1;
}

void DemSystem::invalidate_neighbours() { detach_history(); }

// Move the pair springs from the list into pending_ (keyed by ids) and mark the list invalid.
void DemSystem::detach_history() {
  if (!list_valid_) return;
  pending_.clear();
  const NeighborList& nl = *list_;
  const std::size_t n = nl.grain_count();
  for (std::size_t i = 0; i < n; ++i) {
    for (std::uint32_t p = nl.start[i]; p < nl.start[i + 1]; ++p) {
      if (!nonzero(pair_xi_[p])) continue;
      const std::uint64_t a = p_.id[i], b = p_.id[nl.nbr[p]];
      // The spring is i's displacement relative to j; swapping the roles flips its sign.
      if (a < b) {
        pending_.push_back({a, b, pair_xi_[p]});
      } else {
        pending_.push_back({b, a, -pair_xi_[p]});
      }
    }
  }
  if (epsd2_) {  // the rolling springs likewise (the torque flips sign with the roles)
    pending_roll_.clear();
    for (std::size_t i = 0; i < n; ++i) {
      for (std::uint32_t p = nl.start[i]; p < nl.start[i + 1]; ++p) {
        if (!nonzero(pair_roll_[p])) continue;
        const std::uint64_t a = p_.id[i], b = p_.id[nl.nbr[p]];
        pending_roll_.push_back(a < b ? PairHistory{a, b, pair_roll_[p]}
                                      : PairHistory{b, a, -pair_roll_[p]});
      }
    }
  }
  list_valid_ = false;
}

void DemSystem::rebuild() {
  detach_history();
  const std::size_t n = p_.size();
  // Wrap periodic coordinates into [lo, hi).
  if (box_) {
    for (int a = 0; a < 3; ++a) {
      if (!box_->periodic[a]) continue;
      const double lo = box_->lo[a], len = box_->hi[a] - box_->lo[a];
      for (std::size_t i = 0; i < n; ++i) {
        double& c = p_.x[i][a];
        if (c < lo || c >= lo + len) {
          c -= len * std::floor((c - lo) / len);
          if (c >= lo + len) c -= len;  // rounding
          if (c < lo) c = lo;
        }
      }
    }
  }
  p_.x_ref = p_.x;
  build_from_reference();
}

// Sort, build the list and the near-wall flags from p_.x_ref, and attach pending_ springs.
void DemSystem::build_from_reference() {
  NeighborList& nl = *list_;
  const PeriodicBox* box = box_ ? &*box_ : nullptr;
  nl.setup_grid(p_.x_ref, p_.radius, engine_.skin, box);
  if (nl.sort_order(p_.x_ref, order_)) {
    p_.permute(order_, scratch_);
    ++layout_version_;
  }
  nl.build(p_.x_ref, p_.radius);
  ++builds_;

  const std::size_t n = p_.size();
  const std::size_t n_pairs = nl.pair_count();
  pair_xi_.assign(n_pairs, Vec3{});
  pair_rec_.assign(n_pairs, PairRecord{});
  pair_touch_.assign(n_pairs, 0);

  // Attach the springs by id: sorted (id, index) table, binary search.
  id_index_.resize(n);
  for (std::size_t i = 0; i < n; ++i) id_index_[i] = {p_.id[i], static_cast<std::uint32_t>(i)};
  std::sort(id_index_.begin(), id_index_.end());
  auto find = [&](std::uint64_t id) -> std::ptrdiff_t {
    auto it = std::lower_bound(id_index_.begin(), id_index_.end(),
                               std::pair<std::uint64_t, std::uint32_t>{id, 0});
    if (it == id_index_.end() || it->first != id) return -1;
    return it->second;
  };
  auto attach = [&](const std::vector<PairHistory>& pending, std::vector<Vec3>& into) {
    for (const PairHistory& h : pending) {
      const std::ptrdiff_t ia = find(h.id_a), ib = find(h.id_b);
      if (ia < 0 || ib < 0) continue;
      const auto i = static_cast<std::uint32_t>(std::min(ia, ib));
      const auto j = static_cast<std::uint32_t>(std::max(ia, ib));
      const Vec3 xi = ia < ib ? h.xi : -h.xi;
      for (std::uint32_t p = nl.start[i]; p < nl.start[i + 1]; ++p) {
        if (nl.nbr[p] == j) {
          into[p] = xi;
          pair_touch_[p] = 1;  // so that the spring is reset if the contact has opened
          break;
        }
      }
    }
  };
  attach(pending_, pair_xi_);
  pending_.clear();
  if (epsd2_) {
    pair_roll_.assign(n_pairs, Vec3{});
    attach(pending_roll_, pair_roll_);
  }
  pending_roll_.clear();

  // Grains that may touch a wall before the next build: the distance to a wall is 1-Lipschitz
  // in x and no grain moves more than skin/2 between builds; skin is the margin used.
  const auto ws = static_cast<std::size_t>(p_.wall_slots);
  near_wall_.assign(n * ws, 0);
  wall_f_.assign(n * ws, Vec3{});
  wall_ft_.assign(n * ws, Vec3{});
  wall_n_.assign(n * ws, Vec3{});
  wall_delta_.assign(n * ws, 0.0);
  const double margin = engine_.skin;
#pragma omp parallel for schedule(static) if (n >= kParallelMin)
  for (std::size_t i = 0; i < n; ++i) {
    std::size_t k = 0;
    const Vec3 x = p_.x_ref[i];
    const double r = p_.radius[i];
    if (pipe_) {
      const geometry::WallQuery q = pipe_->query(x, p_.wall_hint[i]);
      p_.wall_hint[i] = q.center.segment;
      near_wall_[i * ws + k] = q.signed_distance + r + margin > 0.0;
      ++k;
    }
    for (const geometry::Plane& pl : planes_) {
      near_wall_[i * ws + k] = r + margin - dot(x - pl.point, pl.normal) > 0.0;
      ++k;
    }
    for (std::size_t s = 0; s < ws; ++s) {
      if (!near_wall_[i * ws + s]) p_.wall_xi[i * ws + s] = Vec3{};
      if (epsd2_ && !near_wall_[i * ws + s]) p_.wall_roll[i * ws + s] = Vec3{};
    }
  }
  list_valid_ = true;
}

void DemSystem::step(double dt) {
  const std::size_t n = p_.size();
  const double half = 0.5 * dt;
  const double limit2 = 0.25 * engine_.skin * engine_.skin;
  double max_d2 = 0.0;
  Particles& p = p_;
  // 1. first half-kick and drift
#pragma omp parallel for schedule(static) reduction(max : max_d2) if (n >= kParallelMin)
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint8_t motion = p.motion[i];
    if (motion == static_cast<std::uint8_t>(Motion::free)) {
      p.v[i] += (half * p.inv_mass[i]) * p.force[i];
      p.omega[i] += (half * p.inv_inertia[i]) * p.torque[i];
    }
    if (motion != static_cast<std::uint8_t>(Motion::fixed)) p.x[i] += dt * p.v[i];
    p.force[i] = Vec3{};  // accumulated afresh by compute_forces
    p.torque[i] = Vec3{};
    const double d2 = norm2(p.x[i] - p.x_ref[i]);
    // NaN compares false: a NaN position forces a rebuild (and is caught there).
    max_d2 = std::max(max_d2, d2 == d2 ? d2 : 2.0 * limit2 + 1.0);
  }
  // 2. neighbour list
  if (!list_valid_ || max_d2 > limit2) rebuild();
  // 3.-4. forces and second half-kick
  compute_forces(dt);
  time_ += dt;
  ++step_count_;
}

// The raw arrays and constants the force kernels read and write, gathered once per evaluation
// (the kernels copy it into locals, so the pointers stay in registers).
struct DemSystem::ForceArrays {
  // neighbour list (neighbor_list.hpp)
  const std::uint32_t* start;
  const std::uint32_t* near_end;
  const std::uint32_t* nbr;
  const std::uint8_t* code;
  const Vec3* shifts;
  const std::uint32_t* slab;
  const unsigned char* slab_far;
  // per listed pair
  Vec3* pxi;
  Vec3* proll;  // rolling springs (epsd2), else nullptr
  PairRecord* rec;
  unsigned char* touch;
  // per grain
  Vec3* force;
  Vec3* torque;
  const Vec3* x;
  Vec3* v;
  Vec3* w;
  const double* rad;
  const double* mass;
  const double* inv_m;
  const double* inv_i;
  const Vec3* ext_f;
  const Vec3* ext_t;
  const std::uint8_t* motion;
  const unsigned char* near;  // per grain and wall slot (near_wall_)
  std::size_t ws;             // wall slots per grain
  PairCoefficients pc;        // grain-grain coefficients
  double rmu;                 // rolling friction coefficient (0: off; rolling_friction.hpp)
  double dt, half, rho_f;
  Vec3 g;
};

// Pair kernel: one listed pair q of grain i (Hertz-Mindlin with tangential history, dem_system.hpp
// "Contacts"): force and torque on i added to (f, t), the reaction scattered into grain j, the
// pair's record kept; a pair whose contact opened has its spring reset.
// d: the separation x[i] - x[j] + shifts[code[q]], computed by the caller.
__attribute__((always_inline)) inline void DemSystem::pair_force(const ForceArrays& a,
                                                                 std::size_t i, std::uint32_t q,
                                                                 const Vec3& d, Vec3& f, Vec3& t) {
  const std::uint32_t j = a.nbr[q];
  const double ri = a.rad[i], rj = a.rad[j];
  const double cut = ri + rj;
  const double d2 = norm2(d);
  if (d2 >= cut * cut) {
    if (a.touch[q]) {  // the contact opened: reset its spring
      a.touch[q] = 0;
      a.pxi[q] = Vec3{};
      a.rec[q] = PairRecord{};
      if (a.proll) a.proll[q] = Vec3{};
    }
    return;
  }
  a.touch[q] = 1;
  const double dist = std::sqrt(d2);
  const Vec3 nrm = d * (1.0 / dist);
  const double delta = cut - dist;
  // Contact point at r - delta/2 from each centre, as LIGGGHTS (surface_model_default.h):
  // it enters the rotational slip velocity and the torque arms (dem/contact/hertz_mindlin.hpp).
  const double ci = contact_radius(ri, delta), cj = contact_radius(rj, delta);
  const Vec3 vrel = a.v[i] - a.v[j] - cross(ci * a.w[i] + cj * a.w[j], nrm);
  const double mi = a.mass[i], mj = a.mass[j];
  // R* = ri rj/(ri + rj), m* = mi mj/(mi + mj) from one reciprocal
  const double m_sum = mi + mj;
  const double inv = 1.0 / (cut * m_sum);
  const double r_star = ri * rj * m_sum * inv;
  const double m_star = mi * mj * cut * inv;
  const ContactForce cf = hertz_mindlin(a.pc, nrm, delta, vrel, r_star, m_star, a.dt, a.pxi[q]);
  const Vec3 c = cross(nrm, cf.ft);
  a.rec[q] = PairRecord{cf.ft, cf.fn};
  f += cf.force;
  t -= ci * c;
  a.force[j] -= cf.force;
  a.torque[j] -= cj * c;
  if (a.rmu > 0.0) {  // rolling resistance, lever R*; off: the operations above alone
    const Vec3 wr = a.w[i] - a.w[j];
    const Vec3 mr =
        a.proll
            ? epsd2_rolling_torque(a.rmu, hertz_tangential_stiffness(a.pc.g_star, r_star, delta),
                                   cf.fn, r_star, nrm, wr, a.dt, a.proll[q])
            : cdt_rolling_torque(a.rmu, hertz_elastic_force(a.pc.e_star, r_star, delta), r_star,
                                 nrm, wr);
    t += mr;
    a.torque[j] -= mr;
  }
}

// Pair forces of slab k (the near pairs of its grains, half list, list order) added to both
// grains of each pair. Most listed pairs do not touch: a branch-free first pass keeps the pairs
// that touch or must have their spring reset (the others are no-ops of pair_force()), so the
// contact test mispredicts no branch; pair_force() then runs on those alone, in list order.
void DemSystem::slab_pair_forces(const ForceArrays& arrays, std::size_t k) {
  const ForceArrays a = arrays;
  constexpr std::uint32_t kBatch = 64;
  std::uint32_t hit[kBatch];
  Vec3 hit_d[kBatch];
  for (std::size_t i = a.slab[k]; i < a.slab[k + 1]; ++i) {
    Vec3 f = a.force[i], t = a.torque[i];
    const Vec3 xi = a.x[i];
    const double ri = a.rad[i];
    for (std::uint32_t q0 = a.start[i]; q0 < a.near_end[i]; q0 += kBatch) {
      const std::uint32_t q1 = std::min(a.near_end[i], q0 + kBatch);
      std::uint32_t n_hit = 0;
      for (std::uint32_t q = q0; q < q1; ++q) {
        const std::uint32_t j = a.nbr[q];
        const Vec3 d = xi - a.x[j] + a.shifts[a.code[q]];
        const double cut = ri + a.rad[j];
        hit[n_hit] = q;
        hit_d[n_hit] = d;
        n_hit += static_cast<std::uint32_t>((norm2(d) < cut * cut) | (a.touch[q] != 0));
      }
      for (std::uint32_t h = 0; h < n_hit; ++h) pair_force(a, i, hit[h], hit_d[h], f, t);
    }
    a.force[i] = f;
    a.torque[i] = t;
  }
}

// Far pairs (across a periodic slow axis: [near_end[i], start[i+1])), serially in list order.
void DemSystem::far_pair_forces(const ForceArrays& arrays, std::size_t n) {
  const ForceArrays a = arrays;
  for (std::size_t i = 0; i < n; ++i) {
    if (a.near_end[i] == a.start[i + 1]) continue;
    Vec3 f = a.force[i], t = a.torque[i];
    for (std::uint32_t q = a.near_end[i]; q < a.start[i + 1]; ++q) {
      pair_force(a, i, q, a.x[i] - a.x[a.nbr[q]] + a.shifts[a.code[q]], f, t);
    }
    a.force[i] = f;
    a.torque[i] = t;
  }
}

// Wall kernel: the wall contacts of grain i (pipe: n = -outward normal at the nearest point,
// overlap r + signed distance; plane: n = its normal, overlap r - (x - p).n; R* = r, m* = m),
// added to (f, t) in slot order, each slot's spring, force, normal and overlap kept. Out of
// line: only the few grains flagged near a wall need it and the common path stays short.
__attribute__((noinline)) void DemSystem::wall_forces(const ForceArrays& a, std::size_t i, Vec3& f,
                                                      Vec3& t) {
  Particles& p = p_;
  const std::size_t ws = a.ws;
  const double dt = a.dt;
  const PairCoefficients& wc = wall_coef_;
  const double ri = a.rad[i];
  const Vec3 xi = a.x[i], vi = a.v[i], wi = a.w[i];
  const double mi = a.mass[i];
  const double rmu = a.rmu;
  // One wall contact: n from the wall to the grain, overlap delta, slot s.
  auto wall_contact = [&](std::size_t s, const Vec3& nrm, double delta) {
    const std::size_t slot = i * ws + s;
    if (delta <= 0.0) {
      if (wall_delta_[slot] != 0.0 || nonzero(p.wall_xi[slot]) ||
          (epsd2_ && nonzero(p.wall_roll[slot]))) {
        p.wall_xi[slot] = Vec3{};
        if (epsd2_) p.wall_roll[slot] = Vec3{};
        wall_f_[slot] = Vec3{};
        wall_ft_[slot] = Vec3{};
        wall_delta_[slot] = 0.0;
      }
      return;
    }
    const double ci = contact_radius(ri, delta);  // LIGGGHTS: r - delta/2, walls too
    const Vec3 vrel = vi - cross(ci * wi, nrm);
    const ContactForce cf = hertz_mindlin(wc, nrm, delta, vrel, ri, mi, dt, p.wall_xi[slot]);
    f += cf.force;
    t -= ci * cross(nrm, cf.ft);
    if (rmu > 0.0) {  // rolling resistance; LIGGGHTS' wall levers: cdt r - delta/2, epsd2 r
      t += epsd2_ ? epsd2_rolling_torque(rmu, hertz_tangential_stiffness(wc.g_star, ri, delta),
                                         cf.fn, ri, nrm, wi, dt, p.wall_roll[slot])
                  : cdt_rolling_torque(rmu, hertz_elastic_force(wc.e_star, ri, delta), ci, nrm, wi);
    }
    wall_f_[slot] = cf.force;
    wall_ft_[slot] = cf.ft;
    wall_n_[slot] = nrm;
    wall_delta_[slot] = delta;
  };
  std::size_t s = 0;
  if (pipe_) {
    if (a.near[i * ws]) {
      const geometry::WallQuery wq = pipe_->query(xi, p.wall_hint[i]);
      p.wall_hint[i] = wq.center.segment;
      wall_contact(0, -wq.normal, ri + wq.signed_distance);
    }
    s = 1;
  }
  const std::size_t n_planes = planes_.size();
  for (std::size_t k = 0; k < n_planes; ++k, ++s) {
    if (!a.near[i * ws + s]) continue;
    const geometry::Plane& pl = planes_[k];
    wall_contact(s, pl.normal, ri - dot(xi - pl.point, pl.normal));
  }
}

// Completion of grain i once its pair forces are summed: wall contacts (if flagged near a wall),
// body force (m - rho_f V) g, external force and torque (fluid coupling); the totals stored in
// force/torque, then the second half-kick v += dt/2 F/m, w += dt/2 T/I (free grains only).
__attribute__((always_inline)) inline void DemSystem::finish_grain(const ForceArrays& a,
                                                                   std::size_t i) {
  Vec3 f = a.force[i], t = a.torque[i];
  const double ri = a.rad[i];
  const std::size_t ws = a.ws;
  bool any_wall = false;
  for (std::size_t s = 0; s < ws; ++s) any_wall = any_wall || a.near[i * ws + s];
  if (any_wall) wall_forces(a, i, f, t);
  const double volume = (4.0 / 3.0) * kPi * ri * ri * ri;
  f += (a.mass[i] - a.rho_f * volume) * a.g;
  f += a.ext_f[i];
  t += a.ext_t[i];
  a.force[i] = f;
  a.torque[i] = t;
  if (a.motion[i] == static_cast<std::uint8_t>(Motion::free)) {  // fixed, prescribed: held
    a.v[i] += (a.half * a.inv_m[i]) * f;
    a.w[i] += (a.half * a.inv_i[i]) * t;
  }
}

// finish_grain() for every grain of slab k, in order.
void DemSystem::finish_slab(const ForceArrays& arrays, std::size_t k) {
  const ForceArrays a = arrays;
  for (std::size_t i = a.slab[k]; i < a.slab[k + 1]; ++i) finish_grain(a, i);
}

// Steps 3.-4. of step(): slab_pair_forces() over the slabs, far_pair_forces(), and
// finish_slab() on each slab as soon as its pair sums are complete.
void DemSystem::compute_forces(double dt) {
  const NeighborList& nl = *list_;
  Particles& p = p_;
  const std::size_t n = p.size();
  const ForceArrays a{nl.start.data(),
                      nl.near_end.data(),
                      nl.nbr.data(),
                      nl.shift.data(),
                      nl.shifts.data(),
                      nl.slab_start.data(),
                      nl.slab_has_far.data(),
                      pair_xi_.data(),
                      epsd2_ ? pair_roll_.data() : nullptr,
                      pair_rec_.data(),
                      pair_touch_.data(),
                      p.force.data(),
                      p.torque.data(),
                      p.x.data(),
                      p.v.data(),
                      p.omega.data(),
                      p.radius.data(),
                      p.mass.data(),
                      p.inv_mass.data(),
                      p.inv_inertia.data(),
                      p.external_force.data(),
                      p.external_torque.data(),
                      p.motion.data(),
                      near_wall_.data(),
                      static_cast<std::size_t>(p.wall_slots),
                      pair_coef_,
                      contact_.rolling_friction,
                      dt,
                      0.5 * dt,
                      engine_.fluid_density,
                      engine_.gravity};

  // Pair forces by slabs (neighbor_list.hpp): even slabs, then odd slabs, each slab serially
  // (force/torque were zeroed by the drift loop of step()). The order of every sum is fixed by
  // the list alone, whatever the number of threads. Slab k receives pair forces from slabs k - 1
  // and k only, so once odd slab k is done, slabs k and k + 1 are complete and are finished in
  // the same task (slab 0 by task 0), except the slabs holding far pairs (across a periodic slow
  // axis), finished after the serial far pass.
  const std::size_t n_slabs = nl.slab_count();
  const std::size_t n_even = (n_slabs + 1) / 2, n_odd = n_slabs / 2;
  // Runs of consecutive slabs per task: two threads on neighbouring thin slabs would share cache
  // lines of the force arrays on every write (false sharing), so tasks are ~1/4 of a thread's
  // share (schedule and thread count do not change the results).
  const int chunk = static_cast<int>(
      std::max<std::size_t>(1, n_even / (4 * static_cast<std::size_t>(omp_get_max_threads()))));
  auto finish_near = [&](std::size_t k) {
    if (!a.slab_far[k]) finish_slab(a, k);
  };
  // Task m of the odd pass: odd slab 2m - 1, then the slabs it completes.
  auto odd_task = [&](std::size_t m) __attribute__((always_inline)) {
    if (m > 0) slab_pair_forces(a, 2 * m - 1);
    if (m == 0) {
      if (n_slabs > 0) finish_near(0);
    } else {
      finish_near(2 * m - 1);
      if (2 * m < n_slabs) finish_near(2 * m);
    }
  };
  if (n < kParallelMin || omp_get_max_threads() == 1) {
    // One thread: the same operations as the two passes below in a wavefront order, even slab
    // 2m then odd task m, so that a few slabs stay in cache instead of streaming all grains twice.
    // Slab 2m's pairs touch slabs 2m and 2m + 1 only, which no odd task < m + 1 touches, and odd
    // task m needs even slabs <= 2m only: every grain sees its sums in the same order as in the
    // two passes, so the results are bit-identical to the parallel path.
    for (std::size_t m = 0; m <= n_odd; ++m) {
      if (m < n_even) slab_pair_forces(a, 2 * m);
      odd_task(m);
    }
  } else {
#pragma omp parallel for schedule(dynamic, chunk)
    for (std::size_t m = 0; m < n_even; ++m) slab_pair_forces(a, 2 * m);
#pragma omp parallel for schedule(dynamic, chunk)
    for (std::size_t m = 0; m <= n_odd; ++m) odd_task(m);
  }
  if (nl.has_far_pairs()) {
    // Far pairs (across a periodic slow axis), serially in list order, then the slabs they touch.
    far_pair_forces(a, n);
    for (std::size_t k = 0; k < n_slabs; ++k) {
      if (a.slab_far[k]) finish_slab(a, k);
    }
  }
}

std::size_t DemSystem::remove_where(const std::vector<unsigned char>& remove) {
  std::size_t count = 0;
  for (unsigned char r : remove) count += r ? 1 : 0;
  if (count == 0) return 0;
  detach_history();
  keep_.resize(remove.size());
  for (std::size_t i = 0; i < remove.size(); ++i) keep_[i] = remove[i] ? 0 : 1;
  p_.compact(keep_);
  ++layout_version_;
  return count;
}

std::size_t DemSystem::remove_exited(std::vector<ExitRecord>& out) {
  if (!pipe_) return 0;
  const geometry::Plane in = pipe_->inlet(), outp = pipe_->outlet();
  const std::size_t n = p_.size();
  remove_mask_.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 x = p_.x[i];
    const bool past_outlet = dot(x - outp.point, outp.normal) > 0.0;
    const bool before_inlet = dot(x - in.point, in.normal) < 0.0;
    if (!past_outlet && !before_inlet) continue;
    remove_mask_[i] = 1;
    ExitRecord r;
    r.id = p_.id[i];
    r.time = time_;
    r.x = x;
    r.v = p_.v[i];
    r.end = past_outlet ? PipeEnd::outlet : PipeEnd::inlet;
    r.insertion_time = p_.insertion_time[i];
    r.quadrant = p_.quadrant[i];
    out.push_back(r);
  }
  return remove_where(remove_mask_);
}

std::size_t DemSystem::remove_ids(const std::vector<std::uint64_t>& ids) {
  std::vector<std::uint64_t> sorted(ids);
  std::sort(sorted.begin(), sorted.end());
  const std::size_t n = p_.size();
  remove_mask_.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    remove_mask_[i] = std::binary_search(sorted.begin(), sorted.end(), p_.id[i]) ? 1 : 0;
  }
  return remove_where(remove_mask_);
}

// Every listed pair whose spheres overlap now: f(i, j, q, separation d, r_i + r_j, |d|^2).
template <class F>
void DemSystem::for_each_touching_pair(F&& f) const {
  if (!list_valid_) return;
  const NeighborList& nl = *list_;
  for (std::size_t i = 0; i < nl.grain_count(); ++i) {
    for (std::uint32_t q = nl.start[i]; q < nl.start[i + 1]; ++q) {
      const std::uint32_t j = nl.nbr[q];
      const Vec3 d = p_.x[i] - p_.x[j] + nl.shifts[nl.shift[q]];
      const double cut = p_.radius[i] + p_.radius[j];
      const double d2 = norm2(d);
      if (d2 < cut * cut) f(i, j, q, d, cut, d2);
    }
  }
}

void DemSystem::contacts(std::vector<ContactInfo>& out) const {
  out.clear();
  const Particles& p = p_;
  for_each_touching_pair(
      [&](std::size_t i, std::uint32_t j, std::uint32_t q, const Vec3& d, double cut, double d2) {
        const double dist = std::sqrt(d2);
        ContactInfo c;
        c.kind = ContactKind::grain_grain;
        c.i = i;
        c.j = j;
        c.normal = d * (1.0 / dist);
        c.overlap = cut - dist;
        c.point = p.x[i] - (p.radius[i] - 0.5 * c.overlap) * c.normal;
        c.tangential_force = pair_rec_[q].ft;
        c.normal_force = pair_rec_[q].fn * c.normal;
        out.push_back(c);
      });
  append_wall_contacts(out);
}

void DemSystem::wall_contacts(std::vector<ContactInfo>& out) const {
  out.clear();
  append_wall_contacts(out);
}

void DemSystem::append_wall_contacts(std::vector<ContactInfo>& out) const {
  const Particles& p = p_;
  const auto ws = static_cast<std::size_t>(p.wall_slots);
  for (std::size_t i = 0; i < wall_delta_.size() / std::max<std::size_t>(ws, 1); ++i) {
    for (std::size_t s = 0; s < ws; ++s) {
      const std::size_t slot = i * ws + s;
      if (!(wall_delta_[slot] > 0.0)) continue;
      ContactInfo c;
      const bool is_pipe = pipe_ && s == 0;
      c.kind = is_pipe ? ContactKind::pipe_wall : ContactKind::plane_wall;
      c.i = i;
      c.j = is_pipe ? 0 : s - (pipe_ ? 1 : 0);
      c.normal = wall_n_[slot];
      c.overlap = wall_delta_[slot];
      c.point = p.x[i] - (p.radius[i] - c.overlap) * c.normal;
      c.tangential_force = wall_ft_[slot];
      c.normal_force = wall_f_[slot] - wall_ft_[slot];
      out.push_back(c);
    }
  }
}

ContactCounts DemSystem::contact_counts() const {
  ContactCounts cc;
  for_each_touching_pair([&](std::size_t, std::uint32_t, std::uint32_t, const Vec3&, double,
                             double) { ++cc.grain_grain; });
  for (double dl : wall_delta_) cc.grain_wall += dl > 0.0 ? 1 : 0;
  return cc;
}

double DemSystem::kinetic_energy() const {
  double e = 0.0;
  for (std::size_t i = 0; i < p_.size(); ++i) {
    e += 0.5 * p_.mass[i] * norm2(p_.v[i]) + 0.5 * norm2(p_.omega[i]) / p_.inv_inertia[i];
  }
  return e;
}

DemState DemSystem::state() const {
  DemState s;
  s.time = time_;
  s.step_count = step_count_;
  s.next_id = next_id_;
  s.particles = p_;
  s.neighbours_valid = list_valid_;
  if (list_valid_) {
    const NeighborList& nl = *list_;
    for (std::size_t i = 0; i < nl.grain_count(); ++i) {
      for (std::uint32_t q = nl.start[i]; q < nl.start[i + 1]; ++q) {
        if (!nonzero(pair_xi_[q])) continue;
        const std::uint64_t a = p_.id[i], b = p_.id[nl.nbr[q]];
        s.pairs.push_back(a < b ? PairHistory{a, b, pair_xi_[q]} : PairHistory{b, a, -pair_xi_[q]});
      }
    }
  } else {
    s.pairs = pending_;
  }
  if (epsd2_ && list_valid_) {
    const NeighborList& nl = *list_;
    for (std::size_t i = 0; i < nl.grain_count(); ++i) {
      for (std::uint32_t q = nl.start[i]; q < nl.start[i + 1]; ++q) {
        if (!nonzero(pair_roll_[q])) continue;
        const std::uint64_t a = p_.id[i], b = p_.id[nl.nbr[q]];
        s.roll_pairs.push_back(a < b ? PairHistory{a, b, pair_roll_[q]}
                                     : PairHistory{b, a, -pair_roll_[q]});
      }
    }
  } else if (epsd2_) {
    s.roll_pairs = pending_roll_;
  }
  return s;
}

void DemSystem::set_state(const DemState& s) {
  if (s.particles.wall_slots != p_.wall_slots) {
    throw Error("DemSystem::set_state: the state has " + std::to_string(s.particles.wall_slots) +
                " wall slots per grain, this system " + std::to_string(p_.wall_slots) +
                " (different walls)");
  }
  const std::size_t n = s.particles.size();
  if (!s.particles.motion.empty() && s.particles.motion.size() != n) {
    throw Error("DemSystem::set_state: " + std::to_string(s.particles.motion.size()) +
                " motion entries for " + std::to_string(n) + " grains");
  }
  for (std::uint8_t m : s.particles.motion) {
    if (m > static_cast<std::uint8_t>(Motion::prescribed)) {
      throw Error("DemSystem::set_state: unknown grain motion " + std::to_string(m));
    }
  }
  time_ = s.time;
  step_count_ = s.step_count;
  next_id_ = s.next_id;
  p_ = s.particles;
  // A state written before Particles::motion existed: every grain free.
  if (p_.motion.empty()) p_.motion.assign(n, static_cast<std::uint8_t>(Motion::free));
  pending_ = s.pairs;
  // Rolling springs (epsd2): a state without them (an older checkpoint, or a run without
  // epsd2) starts them at zero; a run without epsd2 drops them.
  const std::size_t n_slots = n * static_cast<std::size_t>(p_.wall_slots);
  if (epsd2_) {
    if (p_.wall_roll.empty()) p_.wall_roll.assign(n_slots, Vec3{});
    if (p_.wall_roll.size() != n_slots) {
      throw Error("DemSystem::set_state: " + std::to_string(p_.wall_roll.size()) +
                  " wall rolling springs for " + std::to_string(n_slots) + " wall slots");
    }
    pending_roll_ = s.roll_pairs;
  } else {
    p_.wall_roll.clear();
    pending_roll_.clear();
  }
  list_valid_ = false;
  ++layout_version_;
  wall_f_.assign(p_.size() * static_cast<std::size_t>(p_.wall_slots), Vec3{});
  wall_ft_ = wall_f_;
  wall_n_ = wall_f_;
  wall_delta_.assign(wall_f_.size(), 0.0);
  if (s.neighbours_valid) build_from_reference();
}

}  // namespace ibdem::dem
