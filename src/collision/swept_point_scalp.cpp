#include "collision/swept_point_scalp.h"

#include <array>
#include <cmath>
#include <limits>

#include "collision/box_tree.h"
#include "collision/face_grid.h"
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
  SweptBroadPhase broad = SweptBroadPhase::face_grid;
  std::vector<TrianglePlanes> planes;       // corners, plane sides and the shell test, as point_scalp.cpp
  std::vector<Eigen::AlignedBox3d> boxes;   // each face with its shell, a few ulps wider
  BoxTree tree;                             // over the boxes (box_tree)
  FaceGrid grid;                            // of the boxes (face_grid)
  // Per grid entry, its face's plane, stored in cell order so a query reads
  // it in sequence and drops most faces on their plane sides alone.
  struct CellPlane {
    Eigen::Vector3d n;
    double c;
    int face;
  };
  std::vector<CellPlane> cell_planes;  // parallel to grid.faces
};

SweptPointScalpCollider::SweptPointScalpCollider(const TriMesh& scalp, const ShellParams& shell, SweptBroadPhase broad)
    : impl_(std::make_unique<Impl>()) {
  Impl& im = *impl_;
  im.shell = shell, im.broad = broad;
  std::vector<Eigen::Vector3d> centres;
  std::vector<double> extents;
  for (const auto& f : scalp.faces) {
    const Eigen::Vector3d &a = scalp.vertices[f[0]], &b = scalp.vertices[f[1]], &c = scalp.vertices[f[2]];
    im.planes.push_back(triangle_planes(a, b, c));
    // The box holds the triangle (for crossings) and its shell (for the test
    // at p1), widened by a few ulps of its coordinates so that nothing the
    // rounded tests accept lies outside it.
    Eigen::AlignedBox3d box;
    for (const Eigen::Vector3d* v : {&a, &b, &c}) {
      box.extend(*v);
      box.extend(*v - shell.thickness_m * im.planes.back().n);
      box.extend(*v + shell.tolerance_m * im.planes.back().n);
    }
    const double ulps = 1e-12 * std::max(1.0, std::max(box.min().cwiseAbs().maxCoeff(), box.max().cwiseAbs().maxCoeff()));
    box.min().array() -= ulps, box.max().array() += ulps;
    im.boxes.push_back(box);
    centres.push_back((a + b + c) / 3.0);
    extents.push_back(box.sizes().maxCoeff());
  }
  if (broad == SweptBroadPhase::box_tree) {
    im.tree = build_box_tree(im.boxes, centres, 4);
  } else if (!extents.empty()) {
    // Cells of half the median face's extent: a face spans a few cells and a
    // cell holds a few faces.
    std::nth_element(extents.begin(), extents.begin() + extents.size() / 2, extents.end());
    im.grid = build_face_grid(im.boxes, std::max(0.5 * extents[extents.size() / 2], 1e-9));
    for (const int f : im.grid.faces) im.cell_planes.push_back({im.planes[size_t(f)].n, im.planes[size_t(f)].c, f});
  }
}

SweptPointScalpCollider::~SweptPointScalpCollider() = default;
SweptPointScalpCollider::SweptPointScalpCollider(SweptPointScalpCollider&&) noexcept = default;

namespace {

// The best answer so far over the faces offered: the earliest crossing (ties:
// the lower face), else the shell holding p1 with the nearest plane (ties:
// the lower face). Offering a face twice changes nothing.
struct Best {
  Eigen::Vector3d p0, p1;
  double slack;  // edge_slack(p1)
  const ShellParams& shell;
  double t = kNone;
  int face = -1;
  int shell_face = -1;
  double shell_s = 0;

  Best(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const ShellParams& sh)
      : p0(a), p1(b), slack(edge_slack(b)), shell(sh) {}

  void offer(const TrianglePlanes& pl, int f) { offer(pl, f, plane_side(pl, p0), plane_side(pl, p1)); }
  // sp, sq: plane_side of p0 and p1 (the same arithmetic, computed by the caller).
  void offer(const TrianglePlanes& pl, int f, double sp, double sq) {
    const double c = segment_triangle_contact(p0, p1, pl, sp, sq);
    if (c >= 0 && (c < t || (c == t && f < face))) t = c, face = f;
    if (face < 0 && in_triangle_shell(pl, p1, sq, slack, shell)) {
      const bool better =
          shell_face < 0 || std::abs(sq) < std::abs(shell_s) || (std::abs(sq) == std::abs(shell_s) && f < shell_face);
      if (better) shell_face = f, shell_s = sq;
    }
  }
};

// Depth-first, nearer child first, pruned by the earliest crossing so far.
// Shell hits at p1 count only when the path crosses nothing; until a crossing
// is found nothing is pruned, so every face whose shell may hold p1 is seen.
void tree_search(const BoxTree& tree, const std::vector<TrianglePlanes>& planes, Best& best) {
  if (tree.nodes.empty()) return;
  const Eigen::Vector3d &p0 = best.p0, inv = (best.p1 - best.p0).cwiseInverse();
  struct Entry {
    int node;
    double t;  // where the segment enters the node's box
  };
  std::array<Entry, BoxTree::kMaxDepth> stack;
  int top = 0;
  const double t_root = enter_box(tree.nodes[0].box, p0, inv, 1);
  if (t_root != kNone) stack[top++] = {0, t_root};
  while (top > 0) {
    const Entry e = stack[--top];
    if (e.t > best.t + 1e-12 * best.t) continue;  // entered after the earliest crossing (slack as enter_box)
    const BoxTree::Node& node = tree.nodes[size_t(e.node)];
    if (node.left < 0) {
      for (int i = node.first; i < node.first + node.count; ++i) {
        const int f = tree.order[size_t(i)];
        best.offer(planes[size_t(f)], f);
      }
      continue;
    }
    // Push the later-entered child first so the earlier one is searched first.
    const double limit = std::min(1.0, best.t);
    Entry l{node.left, enter_box(tree.nodes[size_t(node.left)].box, p0, inv, limit)};
    Entry r{node.right, enter_box(tree.nodes[size_t(node.right)].box, p0, inv, limit)};
    if (r.t < l.t) std::swap(l, r);
    if (r.t != kNone) stack[top++] = r;
    if (l.t != kNone) stack[top++] = l;
  }
}

}  // namespace

SweptHit SweptPointScalpCollider::query(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1) const {
  const Impl& im = *impl_;
  Best best(p0, p1, im.shell);
  if (im.broad == SweptBroadPhase::box_tree) {
    tree_search(im.tree, im.planes, best);
  } else {
    // Every face listed in the cells the segment's box covers. A face with
    // both ends in front of its plane and p1 beyond the shell's front side
    // can neither be crossed nor hold p1 in its shell (in_triangle_shell's
    // first test, on the same plane sides): dropped without its corners.
    const Eigen::Vector3d lo = p0.cwiseMin(p1), hi = p0.cwiseMax(p1);
    const double front = im.shell.tolerance_m + best.slack;
    Eigen::Vector3i c0, c1;
    if (im.grid.cells_of(lo, hi, c0, c1))
      for (int k = c0.z(); k <= c1.z(); ++k)
        for (int j = c0.y(); j <= c1.y(); ++j)
          for (int i = c0.x(); i <= c1.x(); ++i) {
            const int c = im.grid.cell(i, j, k);
            for (int e = im.grid.first[size_t(c)]; e < im.grid.first[size_t(c) + 1]; ++e) {
              const Impl::CellPlane& cp = im.cell_planes[size_t(e)];
              const double sp = cp.n.dot(p0) - cp.c, sq = cp.n.dot(p1) - cp.c;  // plane_side's arithmetic
              if (sp > 0 && sq > front) continue;
              best.offer(im.planes[size_t(cp.face)], cp.face, sp, sq);
            }
          }
  }
  SweptHit out;
  if (best.face >= 0) {
    const Eigen::Vector3d n = im.planes[size_t(best.face)].n;
    out = {true, best.face, best.t, p0 + best.t * (p1 - p0), n};
  } else if (best.shell_face >= 0) {
    const Eigen::Vector3d n = im.planes[size_t(best.shell_face)].n;
    out = {true, best.shell_face, 1.0, p1 - best.shell_s * n, n};
  }
  return out;
}

}  // namespace hairlod
