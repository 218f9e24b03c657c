#include "collision/swept_point_scalp.h"

#include <array>
#include <cmath>
#include <limits>

#include "collision/box_tree.h"
#include "collision/segment_triangle.h"
#include "collision/triangle_planes.h"

namespace hairlod {
namespace {

constexpr double kNone = std::numeric_limits<double>::infinity();

// Slab test (Kay and Kajiya) of p + t d, t in [0, t_max], against a box:
// the entry t, or kNone. Conservative: each computed slab parameter has a
// relative error of at most a few ulps (one subtraction, one reciprocal,
// one product, plus d = p1 - p0 itself), so entry and exit are compared
// with a relative slack of 1e-12; a box the segment touches is never
// culled, at worst a near miss is visited. d_k = 0 gives inv_k = inf and
// slab parameters of +-inf (inside or outside the slab) or NaN (exactly on
// it); NaN is ignored by the max/min below, which is the touching case.
double enter_box(const Eigen::AlignedBox3d& box, const Eigen::Vector3d& p, const Eigen::Vector3d& inv, double t_max) {
  double t0 = 0, t1 = t_max;
  for (int k = 0; k < 3; ++k) {
    double ta = (box.min()[k] - p[k]) * inv[k], tb = (box.max()[k] - p[k]) * inv[k];
    if (ta > tb) std::swap(ta, tb);
    if (t0 < ta) t0 = ta;  // a NaN ta leaves t0
    if (tb < t1) t1 = tb;  // a NaN tb leaves t1
  }
  return t0 <= t1 + 1e-12 * (std::abs(t0) + std::abs(t1)) ? t0 : kNone;
}

}  // namespace

struct SweptPointScalpCollider::Impl {
  ShellParams shell;
  std::vector<Eigen::Vector3d> a, b, c;  // corners
  std::vector<TrianglePlanes> planes;    // plane sides and the shell test, as point_scalp.cpp
  BoxTree tree;                          // over the faces' shells
};

SweptPointScalpCollider::SweptPointScalpCollider(const TriMesh& scalp, const ShellParams& shell)
    : impl_(std::make_unique<Impl>()) {
  Impl& im = *impl_;
  im.shell = shell;
  std::vector<Eigen::AlignedBox3d> boxes;
  std::vector<Eigen::Vector3d> centres;
  for (const auto& f : scalp.faces) {
    const Eigen::Vector3d &a = scalp.vertices[f[0]], &b = scalp.vertices[f[1]], &c = scalp.vertices[f[2]];
    im.a.push_back(a), im.b.push_back(b), im.c.push_back(c);
    im.planes.push_back(triangle_planes(a, b, c));
    // The box holds the triangle (for crossings) and its shell (for the test at p1).
    Eigen::AlignedBox3d box;
    for (const Eigen::Vector3d* v : {&a, &b, &c}) {
      box.extend(*v);
      box.extend(*v - shell.thickness_m * im.planes.back().n);
      box.extend(*v + shell.tolerance_m * im.planes.back().n);
    }
    boxes.push_back(box);
    centres.push_back((a + b + c) / 3.0);
  }
  im.tree = build_box_tree(boxes, centres, 4);
}

SweptPointScalpCollider::~SweptPointScalpCollider() = default;
SweptPointScalpCollider::SweptPointScalpCollider(SweptPointScalpCollider&&) noexcept = default;

// Depth-first, nearer child first, pruned by the earliest crossing so far.
// Shell hits at p1 count only when the path crosses nothing; until a crossing
// is found nothing is pruned, so every face whose shell may hold p1 is seen.
SweptHit SweptPointScalpCollider::query(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1) const {
  const Impl& im = *impl_;
  SweptHit out;
  if (im.tree.nodes.empty()) return out;
  const Eigen::Vector3d d = p1 - p0;
  const Eigen::Vector3d inv = d.cwiseInverse();
  double best_t = kNone;  // earliest crossing
  int best_face = -1;
  int shell_face = -1;  // nearest plane among the shells holding p1 (ties: lower face), as point_scalp.cpp
  double shell_s = 0;
  struct Entry {
    int node;
    double t;  // where the segment enters the node's box
  };
  std::array<Entry, BoxTree::kMaxDepth> stack;
  int top = 0;
  const double t_root = enter_box(im.tree.nodes[0].box, p0, inv, 1);
  if (t_root != kNone) stack[top++] = {0, t_root};
  while (top > 0) {
    const Entry e = stack[--top];
    if (e.t > best_t + 1e-12 * best_t) continue;  // entered after the earliest crossing (slack as enter_box)
    const BoxTree::Node& node = im.tree.nodes[e.node];
    if (node.left < 0) {
      for (int i = node.first; i < node.first + node.count; ++i) {
        const int f = im.tree.order[i];
        const double t = segment_triangle_contact(p0, p1, im.a[f], im.b[f], im.c[f], im.planes[f]);
        if (t >= 0 && (t < best_t || (t == best_t && f < best_face))) best_t = t, best_face = f;
        double s = 0;
        if (best_face < 0 && in_triangle_shell(im.planes[f], p1, im.shell, s)) {
          const bool better =
              shell_face < 0 || std::abs(s) < std::abs(shell_s) || (std::abs(s) == std::abs(shell_s) && f < shell_face);
          if (better) shell_face = f, shell_s = s;
        }
      }
      continue;
    }
    // Push the later-entered child first so the earlier one is searched first.
    const double limit = std::min(1.0, best_t);
    Entry l{node.left, enter_box(im.tree.nodes[node.left].box, p0, inv, limit)};
    Entry r{node.right, enter_box(im.tree.nodes[node.right].box, p0, inv, limit)};
    if (r.t < l.t) std::swap(l, r);
    if (r.t != kNone) stack[top++] = r;
    if (l.t != kNone) stack[top++] = l;
  }
  if (best_face >= 0) {
    out = {true, best_face, best_t, p0 + best_t * d, im.planes[best_face].n};
  } else if (shell_face >= 0) {
    out = {true, shell_face, 1.0, p1 - shell_s * im.planes[shell_face].n, im.planes[shell_face].n};
  }
  return out;
}

}  // namespace hairlod
