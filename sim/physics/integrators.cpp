#include "sim/physics/integrators.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdio>

#include "core/error.h"
#include "core/parallel_for.h"
#include "sim/physics/forces.h"

namespace hairlod {
namespace {

using Vec3 = Eigen::Vector3d;

// Strand k's root at pose1; its velocity is its motion over the step.
void pin_root(HairState& s, const StepInputs& in, size_t k) {
  const size_t i = k * size_t(s.masses_per_strand);
  const Vec3 x1 = in.pose1 * s.root_head[k];
  s.v[i] = (x1 - s.x[i]) / in.dt;
  s.x[i] = x1;
}
void pin_roots(HairState& s, const StepInputs& in) {
  for (size_t k = 0; k < s.root_head.size(); ++k) pin_root(s, in, k);
}

// The paper's scalp response (velocity zeroed, its forces added to f), for
// every integrator, before it moves the masses.
bool paper_contact_applies(const StepInputs& in) { return in.scalp && in.response == ContactResponse::paper; }
int paper_contact(HairState& s, const StepInputs& in, std::vector<Vec3>& f) {
  if (!paper_contact_applies(in)) return 0;
  return paper_scalp_response(s, *in.physics, *in.scalp, in.pose0, f);
}

// The projection response, after the masses moved from x_prev.
int respond(HairState& s, const StepInputs& in, const std::vector<Vec3>& x_prev) {
  if (!in.scalp || in.response != ContactResponse::projection) return 0;
  return project_out_of_scalp(s, x_prev, *in.physics, *in.scalp, in.pose0, in.pose1);
}

StepStats paper_step(HairState& s, const StepInputs& in, StepScratch& w) {
  StepStats st;
  const HairPhysics& p = *in.physics;
  total_forces(s, p, w.f);
  st.scalp_contacts = paper_contact(s, in, w.f);
  w.x_prev = s.x;
  for (size_t i = 0; i < s.x.size(); ++i) {
    if (s.is_root(i)) continue;
    s.v[i] += w.f[i] / s.mass_kg * in.dt;
    s.x[i] += s.v[i] * in.dt;
  }
  pin_roots(s, in);
  st.scalp_contacts += respond(s, in, w.x_prev);
  return st;
}

StepStats verlet_step(HairState& s, const StepInputs& in, StepScratch& w) {
  StepStats st;
  const HairPhysics& p = *in.physics;
  total_forces(s, p, w.f);
  st.scalp_contacts = paper_contact(s, in, w.f);
  w.x_prev = s.x;
  w.a_prev.resize(s.x.size());
  for (size_t i = 0; i < s.x.size(); ++i) {
    w.a_prev[i] = w.f[i] / s.mass_kg;
    if (!s.is_root(i)) s.x[i] += s.v[i] * in.dt + 0.5 * in.dt * in.dt * w.a_prev[i];
  }
  pin_roots(s, in);
  // The new acceleration with the velocity predicted to the end of the step.
  std::vector<Vec3>& v_now = w.v_now;
  v_now = s.v;
  for (size_t i = 0; i < s.x.size(); ++i)
    if (!s.is_root(i)) s.v[i] = v_now[i] + in.dt * w.a_prev[i];
  total_forces(s, p, w.f);
  for (size_t i = 0; i < s.x.size(); ++i)
    if (!s.is_root(i)) s.v[i] = v_now[i] + 0.5 * in.dt * (w.a_prev[i] + w.f[i] / s.mass_kg);
  st.scalp_contacts += respond(s, in, w.x_prev);
  return st;
}

// Spring Jacobian block for segment d with rest length L: df_i/dx_j.
Eigen::Matrix3d spring_block(const Vec3& d, double k, double rest) {
  const double len = d.norm();
  const Vec3 u = d / len;
  const Eigen::Matrix3d uu = u * u.transpose();
  // Transverse term only when stretched (otherwise indefinite: Choi and Ko).
  const double transverse = len > rest ? k * (1 - rest / len) : 0.0;
  return k * uu + transverse * (Eigen::Matrix3d::Identity() - uu);
}

// A spring between masses i and j (strand-local indices, 0 the root, which is
// not a dof): A += dt^2 K + dt c uu on its four blocks, b += dt^2 K (v_i - v_j)
// on mass j's rows and the opposite on mass i's.
void add_spring_to_system(const HairState& s, size_t base, int i, int j, double k, double c, double rest, double dt,
                          BlockBand& A, Eigen::VectorXd& b) {
  const Vec3 d = s.x[base + size_t(j)] - s.x[base + size_t(i)];
  if (d.norm() == 0) return;
  const Eigen::Matrix3d K = spring_block(d, k, rest);
  const Vec3 u = d.normalized();
  const Eigen::Matrix3d J = dt * dt * K + dt * c * u * u.transpose();
  const Vec3 kv = K * (s.v[base + size_t(j)] - s.v[base + size_t(i)]);
  b.segment<3>(3 * (j - 1)) -= dt * dt * kv;
  A.add(j - 1, j - 1, J);
  if (i == 0) return;
  b.segment<3>(3 * (i - 1)) += dt * dt * kv;
  A.add(i - 1, i - 1, J);
  A.add(j - 1, i - 1, -J);
}

StepStats implicit_euler_step(HairState& s, const StepInputs& in, StepScratch& w) {
  StepStats st;
  const HairPhysics& p = *in.physics;
  const int n = s.masses_per_strand, dofs = 3 * (n - 1);
  const double dt = in.dt;
  w.x_prev = s.x;
  // Forces at the start of the step; the roots' motion enters through the
  // dt^2 K v term with their new velocities (pinning first counted it twice).
  total_forces(s, p, w.f);
  st.scalp_contacts = paper_contact(s, in, w.f);
  pin_roots(s, in);
  BlockBand& A = w.band;
  Eigen::VectorXd& b = w.rhs;
  b.resize(dofs);
  for (int strand = 0; strand < s.strands(); ++strand) {
    const size_t base = size_t(strand) * n;
    A.reset(n - 1);
    const Eigen::Matrix3d diagonal = (s.mass_kg + dt * p.air_friction_n_s_per_m) * Eigen::Matrix3d::Identity();
    for (int m = 1; m < n; ++m) {
      b.segment<3>(3 * (m - 1)) = dt * w.f[base + m];  // air friction's -c v is in f, its -c dv on the diagonal
      A.add(m - 1, m - 1, diagonal);
    }
    for (int m = 1; m < n; ++m)
      add_spring_to_system(s, base, m - 1, m, p.stiffness_n_per_m, p.spring_damping_n_s_per_m, s.rest(base + m), dt, A, b);
    if (p.bending_n_per_m != 0)
      for (int m = 2; m < n; ++m)
        add_spring_to_system(s, base, m - 2, m, p.bending_n_per_m, 0, s.rest(base + m - 1) + s.rest(base + m), dt, A, b);
    if (!A.solve(b)) throw Error("implicit Euler: the step's matrix is not positive definite");
    for (int m = 1; m < n; ++m) {
      s.v[base + m] += b.segment<3>(3 * (m - 1));
      s.x[base + m] += dt * s.v[base + m];
    }
  }
  st.scalp_contacts += respond(s, in, w.x_prev);
  return st;
}

// External forces of the position-based integrators: gravity, air and
// bending (the springs are their constraints), on the strands of r; f is
// sized by the caller.
void external_forces(const HairState& s, const HairPhysics& p, std::vector<Vec3>& f, StrandRange r) {
  const auto [begin, end] = masses_of(s, r);
  std::fill(f.begin() + std::ptrdiff_t(begin), f.begin() + std::ptrdiff_t(end), Vec3::Zero());
  add_gravity(s, p, f, r);
  add_air_friction(s, p, f, r);
  add_bending(s, p, f, r);
}
void external_forces(const HairState& s, const HairPhysics& p, std::vector<Vec3>& f) {
  f.resize(s.x.size());
  external_forces(s, p, f, {});
}

StepStats xpbd_step(HairState& s, const StepInputs& in, StepScratch& w) {
  StepStats st;
  const HairPhysics& p = *in.physics;
  const double dt = in.dt, inv_m = 1 / s.mass_kg, alpha = 1 / (p.stiffness_n_per_m * dt * dt);
  external_forces(s, p, w.f);
  st.scalp_contacts = paper_contact(s, in, w.f);
  w.x_prev = s.x;
  for (size_t i = 0; i < s.x.size(); ++i)
    if (!s.is_root(i)) s.v[i] += dt * inv_m * w.f[i], s.x[i] += dt * s.v[i];
  pin_roots(s, in);
  // Gauss-Seidel sweeps from the root, lambda accumulated per constraint
  // within the step (XPBD: dlambda = (-C - alpha lambda) / (w_i + w_j + alpha)).
  const size_t n = size_t(s.masses_per_strand);
  w.lambda.assign(s.x.size(), 0.0);
  for (int sweep = 0; sweep < in.xpbd_iterations; ++sweep)
  for (size_t i = 0; i + 1 < s.x.size(); ++i) {
    if ((i + 1) % n == 0) continue;
    const Vec3 d = s.x[i + 1] - s.x[i];
    const double len = d.norm();
    if (len == 0) continue;
    const double wi = s.is_root(i) ? 0 : inv_m;
    const double dlambda = (-(len - s.rest(i + 1)) - alpha * w.lambda[i]) / (wi + inv_m + alpha);
    w.lambda[i] += dlambda;
    const Vec3 corr = dlambda * d / len;  // gradient of C = |x_j - x_i| - L is -u for i, +u for j
    s.x[i] -= wi * corr;
    s.x[i + 1] += inv_m * corr;
  }
  for (size_t i = 0; i < s.x.size(); ++i)
    if (!s.is_root(i)) s.v[i] = (s.x[i] - w.x_prev[i]) / dt;
  st.scalp_contacts += respond(s, in, w.x_prev);
  return st;
}

// Follow-the-leader on the strands strand[0 .. count): pin the roots,
// predict, then from the roots place each mass at rest length from its
// parent, with scalp contact inside the sweep; velocities last. Reads and
// writes only these strands' masses, so blocks can run in parallel. The
// strands of a block advance in lockstep, mass index by mass index: each
// strand's sweep is one chain of dependent square roots and divisions, and
// interleaving independent chains lets them overlap. Returns the scalp
// contacts.
int ftl_strands(HairState& s, const StepInputs& in, StepScratch& w, const int* strand, int count,
                const ScalpContact::StepPoses& poses, const ScalpContact::StepPoses& end_poses) {
  const HairPhysics& p = *in.physics;
  const double dt = in.dt;
  const size_t n = size_t(s.masses_per_strand);
  std::vector<Vec3>& predicted = w.predicted;
  // The forces here, on the thread that uses them (unless the paper's
  // contact response, a pass over every mass, has already added to them).
  if (!paper_contact_applies(in))
    for (int j = 0; j < count; ++j) external_forces(s, p, w.f, {strand[j], 1});
  for (int j = 0; j < count; ++j) {
    const int k = strand[j];
    const size_t base = size_t(k) * n;
    for (size_t i = base; i < base + n; ++i) w.x_prev[i] = s.x[i];
    for (size_t i = base + 1; i < base + n; ++i) predicted[i] = s.x[i] + dt * s.v[i] + dt * dt / s.mass_kg * w.f[i];
    pin_root(s, in, size_t(k));
    predicted[base] = s.x[base];
  }
  const auto restore = [&](size_t i) {  // at rest length from the parent, towards the prediction
    const Vec3 d = predicted[i] - s.x[i - 1];
    const double len = d.norm();
    return len > 0 ? Vec3(s.x[i - 1] + s.rest(i) * d / len) : Vec3(s.x[i - 1] + s.rest(i) * Vec3(0, -1, 0));
  };
  const bool collide = in.scalp && in.response == ContactResponse::projection;
  // The shape force and its damping, by backward Euler on the mass itself beside its placed parent.
  const bool shaped = !s.shape_head.empty() && p.shape_stiffness_n_per_m > 0;
  const double a = p.shape_stiffness_n_per_m * dt * dt / s.mass_kg;
  const double b = 2 * p.shape_damping_ratio * std::sqrt(p.shape_stiffness_n_per_m * s.mass_kg) * dt / s.mass_kg;
  const Eigen::Matrix3d world_from_head = in.pose1.linear();
  int contacts = 0;
  for (size_t m = 1; m < n; ++m)
    for (int j = 0; j < count; ++j) {
      const size_t i = size_t(strand[j]) * n + m;
      if (shaped)
        predicted[i] = (predicted[i] + a * (s.x[i - 1] + world_from_head * s.shape_head[i]) +
                        b * (w.x_prev[i] + s.x[i - 1] - w.x_prev[i - 1])) / (1 + a + b);
      s.x[i] = restore(i);
      // A mass whose whole move, from where it was to where the length puts
      // it, meets no scalp stays outside (its move is one query). Otherwise
      // contact inside the sweep: the prediction goes back to where that
      // move met the scalp and the length is restored towards it, so the
      // chain stays at rest length; then, as the length constraint can swing
      // the mass through the surface, the segment from its parent is checked
      // too (at the end pose) and the mass turned about its parent onto the
      // contact plane (keep_lengths) or moved out along the normal by its depth.
      Vec3 surface, normal;
      if (collide) w.contact_normal[i].setZero();
      if (!collide || !in.scalp->reached(poses, w.x_prev[i], s.x[i], surface, normal)) continue;
      ++contacts;
      w.contact_normal[i] = normal;
      put_outside(surface, normal, predicted[i]);
      s.x[i] = restore(i);
      if (in.keep_lengths) keep_mass_outside(*in.scalp, end_poses, s, i);
      else push_out_of_scalp(*in.scalp, end_poses, p, s.x[i - 1], s.x[i], nullptr, true);
    }
  // v_i = (x_i - x_prev_i) / dt - damping * d_{i+1} / dt, d = the child's correction.
  for (int j = 0; j < count; ++j)
    for (size_t i = size_t(strand[j]) * n + 1, last = size_t(strand[j] + 1) * n; i < last; ++i) {
      Vec3 v = (s.x[i] - w.x_prev[i]) / dt;
      if (i + 1 < last) v -= in.ftl_damping * (s.x[i + 1] - predicted[i + 1]) / dt;
      s.v[i] = v;
    }
  return contacts;
}

StepStats ftl_step(HairState& s, const StepInputs& in, StepScratch& w) {
  StepStats st;
  w.f.resize(s.x.size());
  if (paper_contact_applies(in)) {  // else each block computes its own forces
    external_forces(s, *in.physics, w.f);
    st.scalp_contacts = paper_contact(s, in, w.f);
  }
  w.x_prev.resize(s.x.size());
  w.predicted.resize(s.x.size());
  w.contact_normal.resize(s.x.size(), Vec3::Zero());
  const ScalpContact::StepPoses poses(in.pose0, in.pose1), end_poses(in.pose1, in.pose1);
  constexpr int kBlock = 4;  // strands in lockstep
  const int strands = s.strands(), blocks = (strands + kBlock - 1) / kBlock;
  if (w.strand_order.size() != size_t(strands)) w.strand_order = strands_by_root(s);
  std::atomic<int> contacts{0};
  parallel_ranges(in.threads, blocks, 1, [&](int first, int last) {
    int c = 0;
    for (int b = first; b < last; ++b)
      c += ftl_strands(s, in, w, w.strand_order.data() + b * kBlock, std::min(kBlock, strands - b * kBlock), poses,
                       end_poses);
    contacts += c;
  });
  st.scalp_contacts += contacts;
  return st;
}

}  // namespace

std::vector<int> strands_by_root(const HairState& s) {
  Eigen::AlignedBox3d box;
  for (const auto& r : s.root_head) box.extend(r);
  const Vec3 scale = 1023.0 * box.sizes().cwiseMax(1e-12).cwiseInverse();
  const auto spread = [](uint64_t v) {  // 10 bits to every third of 30
    v &= 0x3ff;
    v = (v | (v << 16)) & 0x30000ff;
    v = (v | (v << 8)) & 0x300f00f;
    v = (v | (v << 4)) & 0x30c30c3;
    return (v | (v << 2)) & 0x9249249;
  };
  std::vector<std::pair<uint64_t, int>> keyed(s.root_head.size());
  for (size_t k = 0; k < keyed.size(); ++k) {
    const Vec3 q = (s.root_head[k] - box.min()).cwiseProduct(scale);
    keyed[k] = {spread(uint64_t(q.x())) | spread(uint64_t(q.y())) << 1 | spread(uint64_t(q.z())) << 2, int(k)};
  }
  std::sort(keyed.begin(), keyed.end());
  std::vector<int> order(keyed.size());
  for (size_t k = 0; k < keyed.size(); ++k) order[k] = keyed[k].second;
  return order;
}

double explicit_spring_stiffness(const HairPhysics& p) { return p.stiffness_n_per_m + 4 * p.bending_n_per_m; }

double explicit_spring_limit_s(const HairPhysics& p, double mass_kg) {
  return std::sqrt(mass_kg / explicit_spring_stiffness(p));
}

int explicit_spring_substeps(const HairPhysics& p, double mass_kg, double frame_s) {
  return int(std::ceil(frame_s / (0.8 * explicit_spring_limit_s(p, mass_kg))));
}

const char* integrator_name(Integrator i) {
  switch (i) {
    case Integrator::paper: return "paper";
    case Integrator::verlet: return "verlet";
    case Integrator::implicit_euler: return "implicit_euler";
    case Integrator::xpbd: return "xpbd";
    case Integrator::ftl: return "ftl";
  }
  return "?";
}

StepStats step(Integrator method, HairState& s, const StepInputs& in, StepScratch& scratch) {
  if (!s.shape_head.empty() && method != Integrator::ftl)
    throw Error(std::string("a styled or groomed hair's shape is held by the ftl integrator only, not ") +
                integrator_name(method) + ": set \"integrator\": \"ftl\"");
  if (method == Integrator::ftl && in.physics->bending_n_per_m > ftl_bending_limit_n_per_m(s.mass_kg, in.dt)) {
    const double k = in.physics->bending_n_per_m, m = s.mass_kg, most_dt = std::sqrt(kFtlBendingLimit * m / k);
    char text[600];
    std::snprintf(text, sizeof text,
                  "hair.bending_n_per_m %.3g N/m is taken explicitly by the ftl integrator, and at a step of %.3g s "
                  "it kinks the hair into tangles (k_b dt^2 / m = %.2f, above %.2f; m = %.3g kg a mass): use a step "
                  "of at most %.3g s (time.substeps up by %.3gx) or a bending of at most %.3g N/m",
                  k, in.dt, k * in.dt * in.dt / m, kFtlBendingLimit, m, most_dt, in.dt / most_dt,
                  ftl_bending_limit_n_per_m(m, in.dt));
    throw Error(text);
  }
  switch (method) {
    case Integrator::paper: return paper_step(s, in, scratch);
    case Integrator::verlet: return verlet_step(s, in, scratch);
    case Integrator::implicit_euler: return implicit_euler_step(s, in, scratch);
    case Integrator::xpbd: return xpbd_step(s, in, scratch);
    case Integrator::ftl: return ftl_step(s, in, scratch);
  }
  return {};
}

}  // namespace hairlod
