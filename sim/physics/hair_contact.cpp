#include "sim/physics/hair_contact.h"

#include <algorithm>
#include <cmath>

#include "core/parallel_for.h"

namespace hairlod {
namespace {

// Once per collided mass, however many pairs it is in (applied per pair, a
// mass in k pairs got the factor to the power k, its sign flipping with k
// when repulsion dominates).
void paper_response(HairState& s, const HairPhysics& p, const std::vector<ClosePair>& pairs, double dt) {
  const double c = paper_response_coefficient(p);
  thread_local std::vector<int> collided;
  collided.clear();
  for (const ClosePair& pr : pairs) collided.push_back(pr.i), collided.push_back(pr.j);
  std::sort(collided.begin(), collided.end());
  collided.erase(std::unique(collided.begin(), collided.end()), collided.end());
  for (const int i : collided)
    if (!s.is_root(size_t(i))) s.v[size_t(i)] *= c * dt / s.mass_kg;  // zeroed, then the force for one step
}

// The unit tangent of mass i's strand (from the mass before it to the one
// after, at a root or a tip from the mass itself).
Eigen::Vector3d strand_tangent(const HairState& s, size_t i) {
  const size_t n = size_t(s.masses_per_strand), base = i / n * n;
  const Eigen::Vector3d t = s.x[i + 1 < base + n ? i + 1 : i] - s.x[i > base ? i - 1 : i];
  const double len = t.norm();
  return len > 0 ? Eigen::Vector3d(t / len) : Eigen::Vector3d::Zero();
}

// d less its part along unit tangents a and b (the plane they span, or the
// line when they are within a milliradian of parallel): the part of a
// pair's join across both strands.
Eigen::Vector3d across_strands(const Eigen::Vector3d& d, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  Eigen::Vector3d out = d - d.dot(a) * a;
  const Eigen::Vector3d e = b - b.dot(a) * a;
  if (e.squaredNorm() > 1e-6) out -= out.dot(e) / e.squaredNorm() * e;
  return out;
}

}  // namespace

PairParting pair_parting(const Eigen::Vector3d& d, double len, double target, PushAlong along,
                         const Eigen::Vector3d& ti, const Eigen::Vector3d& tj) {
  // Two masses at one point part along X (any fixed way: they must part).
  PairParting out{len > 0 ? Eigen::Vector3d(d / len) : Eigen::Vector3d::UnitX(), target - len};
  if (along == PushAlong::across_strands && len > 0) {
    // The offset along the strands kept, the part across them lengthened
    // until the join is at the target (target > len > the offset's length).
    const Eigen::Vector3d side = across_strands(d, ti, tj);
    const double p = side.norm();
    if (p > 1e-3 * len) out = {side / p, std::sqrt(target * target - (len * len - p * p)) - p};
  }
  return out;
}

void push_apart(HairState& s, const std::vector<ClosePair>& pairs, double tolerance_m, const StepInputs& in,
                bool velocities, std::vector<int>* moved_out, double push_to_m, PushAlong along) {
  const double target = std::max(push_to_m, tolerance_m);
  // Each moved mass's position before the pushes, kept for the scalp test.
  thread_local std::vector<Eigen::Vector3d> before;
  thread_local std::vector<int> moved;
  thread_local std::vector<char> is_moved;
  moved.clear();
  is_moved.assign(s.x.size(), 0);
  before.resize(s.x.size());
  for (const ClosePair& pr : pairs) {
    const size_t i = size_t(pr.i), j = size_t(pr.j);
    const Eigen::Vector3d d = s.x[j] - s.x[i];
    const double len = d.norm();
    const double wi = s.is_root(i) ? 0 : 1, wj = s.is_root(j) ? 0 : 1;
    // A contact only pushes: a pair an earlier push has already moved apart is left as it is.
    if (len >= tolerance_m || wi + wj == 0) continue;
    for (const size_t k : {i, j})
      if (!s.is_root(k) && !is_moved[k]) is_moved[k] = 1, before[k] = s.x[k], moved.push_back(int(k));
    Eigen::Vector3d ti = Eigen::Vector3d::Zero(), tj = ti;
    if (along == PushAlong::across_strands) ti = strand_tangent(s, i), tj = strand_tangent(s, j);
    const PairParting part = pair_parting(d, len, target, along, ti, tj);
    const Eigen::Vector3d& u = part.u;
    const double push = part.by / (wi + wj);
    s.x[i] -= wi * push * u;
    s.x[j] += wj * push * u;
    if (!velocities) continue;
    const double closing = (s.v[j] - s.v[i]).dot(u);
    if (closing < 0) {
      s.v[i] += wi / (wi + wj) * closing * u;
      s.v[j] -= wj / (wi + wj) * closing * u;
    }
  }
  if (moved_out) *moved_out = moved;
  if (!in.scalp) return;
  // A mass pushed through the scalp goes back out: its whole move, from
  // where it was to where the pushes left it, is tested (one query per mass).
  const ScalpContact::StepPoses poses(in.pose0, in.pose0);
  const int count = int(moved.size());
  const int* const ids = moved.data();  // thread_local: the workers must not name them
  const Eigen::Vector3d* const from = before.data();
  parallel_ranges(in.threads, count, 32, [&](int first, int last) {
    for (int m = first; m < last; ++m) {
      const size_t k = size_t(ids[m]);
      // Put back out, the move is tested again: out of one face's plane can be into another part of
      // the head (a crease, an ear); then the mass is not pushed at all (where it was is outside).
      Eigen::Vector3d surface, normal;
      if (push_out_of_scalp(*in.scalp, poses, *in.physics, from[k], s.x[k], nullptr) &&
          in.scalp->reached(poses, from[k], s.x[k], surface, normal))
        s.x[k] = from[k];
    }
  });
}

std::vector<ClosePair> find_close_pairs(HairState& s, BroadPhase method, double tolerance_m, int threads) {
  // The broad phase reads the positions in place: lent to its struct and back.
  StrandSet set;
  set.masses_per_strand = s.masses_per_strand;
  set.positions.swap(s.x);
  std::vector<ClosePair> pairs;
  try {
    pairs = close_pairs(set, tolerance_m, method, nullptr, threads);
  } catch (...) {
    s.x.swap(set.positions);
    throw;
  }
  s.x.swap(set.positions);
  return pairs;
}

int resolve_hair_contacts(HairState& s, const StepInputs& in, BroadPhase method, double tolerance_m,
                          std::vector<ClosePair>* found) {
  std::vector<ClosePair> local;
  std::vector<ClosePair>& pairs = found ? *found : local;
  pairs = find_close_pairs(s, method, tolerance_m, in.threads);
  if (in.response == ContactResponse::paper) paper_response(s, *in.physics, pairs, in.dt);
  else push_apart(s, pairs, tolerance_m, in, true);
  return int(pairs.size());
}

}  // namespace hairlod
