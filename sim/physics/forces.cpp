#include "sim/physics/forces.h"

#include <algorithm>
#include <cmath>

namespace hairlod {
namespace {

// Hooke spring with damping along the spring between masses i and j.
void spring(const HairState& s, size_t i, size_t j, double k, double c, double rest, Forces& f) {
  const Eigen::Vector3d d = s.x[j] - s.x[i];
  const double len = d.norm();
  if (len == 0) return;
  const Eigen::Vector3d u = d / len;
  const Eigen::Vector3d fi = (k * (len - rest) + c * (s.v[j] - s.v[i]).dot(u)) * u;
  f[i] += fi;
  f[j] -= fi;
}

}  // namespace

std::pair<size_t, size_t> masses_of(const HairState& s, StrandRange r) {
  const size_t n = size_t(s.masses_per_strand);
  const size_t last = r.count < 0 ? s.x.size() : size_t(r.first + r.count) * n;
  return {size_t(r.first) * n, last};
}

void add_gravity(const HairState& s, const HairPhysics& p, Forces& f, StrandRange r) {
  const Eigen::Vector3d g(0, -s.mass_kg * p.gravity_mps2, 0);
  const auto [begin, end] = masses_of(s, r);
  for (size_t i = begin; i < end; ++i) f[i] += g;
}

void add_springs(const HairState& s, const HairPhysics& p, Forces& f) {
  const size_t n = size_t(s.masses_per_strand);
  for (size_t i = 0; i + 1 < s.x.size(); ++i)
    if ((i + 1) % n) spring(s, i, i + 1, p.stiffness_n_per_m, p.spring_damping_n_s_per_m, s.rest(i + 1), f);
}

void add_bending(const HairState& s, const HairPhysics& p, Forces& f, StrandRange r) {
  if (p.bending_n_per_m == 0) return;
  const size_t n = size_t(s.masses_per_strand);
  const auto [begin, end] = masses_of(s, r);
  for (size_t i = begin; i + 2 < end; ++i)
    if (i % n + 2 < n) spring(s, i, i + 2, p.bending_n_per_m, 0, s.rest(i + 1) + s.rest(i + 2), f);
}

void add_air_friction(const HairState& s, const HairPhysics& p, Forces& f, StrandRange r) {
  const auto [begin, end] = masses_of(s, r);
  for (size_t i = begin; i < end; ++i) f[i] -= p.air_friction_n_s_per_m * (s.v[i] - p.wind_mps);
}

void total_forces(const HairState& s, const HairPhysics& p, Forces& f) {
  f.assign(s.x.size(), Eigen::Vector3d::Zero());
  add_gravity(s, p, f);
  add_springs(s, p, f);
  add_bending(s, p, f);
  add_air_friction(s, p, f);
}

double total_energy(const HairState& s, const HairPhysics& p) {
  const size_t n = size_t(s.masses_per_strand);
  double e = 0;
  for (size_t i = 0; i < s.x.size(); ++i) {
    e += 0.5 * s.mass_kg * s.v[i].squaredNorm() + s.mass_kg * p.gravity_mps2 * s.x[i].y();
    if ((i + 1) % n && i + 1 < s.x.size()) {
      const double d = (s.x[i + 1] - s.x[i]).norm() - s.rest(i + 1);
      e += 0.5 * p.stiffness_n_per_m * d * d;
    }
    if (p.bending_n_per_m != 0 && i % n + 2 < n) {
      const double d = (s.x[i + 2] - s.x[i]).norm() - s.rest(i + 1) - s.rest(i + 2);
      e += 0.5 * p.bending_n_per_m * d * d;
    }
  }
  return e;
}

namespace {

// |x_{i+1} - x_i| / L - 1 of every segment (i + 1 not a root), in order.
template <class F>
void for_each_stretch(const HairState& s, F&& f) {
  const size_t n = size_t(s.masses_per_strand);
  for (size_t i = 0; i + 1 < s.x.size(); ++i)
    if ((i + 1) % n) f(std::abs((s.x[i + 1] - s.x[i]).norm() / s.rest(i + 1) - 1));
}

}  // namespace

double max_stretch(const HairState& s) {
  double worst = 0;
  for_each_stretch(s, [&](double e) { worst = std::max(worst, e); });
  return worst;
}

double stretch_quantile(const HairState& s, double q) {
  std::vector<double> e;
  e.reserve(s.x.size());
  for_each_stretch(s, [&](double x) { e.push_back(x); });
  if (e.empty()) return 0;
  const size_t k = std::min(e.size() - 1, size_t(std::floor(q * double(e.size() - 1))));
  std::nth_element(e.begin(), e.begin() + long(k), e.end());
  return e[k];
}

}  // namespace hairlod
