#include "collision/swept_point_scalp.h"

#include <algorithm>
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

// Per grid entry, its face's plane and the radius of its shell's prism,
// stored in cell order so a query reads them in sequence and drops most
// faces without their corners (query() says how).
struct CellPlane {
  Eigen::Vector3d n;
  double c;
  Eigen::Vector3d centre;  // the corners' mean
  double radius;           // the farthest corner from the centre
  double corner_pad;       // 2 / sin(half the sharpest corner): how far past the radius edge slack s reaches, over s
  int face;
};

// The crossing point's own rounding (its t from sp / (sp - sq), the
// segment at least 1e-6 rad off the plane: under 1e-10 m at head scale) and
// the orientation tests' (relative 1e-16 of the triangle's size), with a
// wide margin.
constexpr double kCrossingPad_m = 1e-9;

// Whether x is farther from the foot of cp's centre on its plane than its
// corners reach, plus pad and what edge slack adds at the sharpest corner:
// then neither the shell test nor a crossing there accepts the face. The
// last term covers the subtraction's rounding.
[[gnu::always_inline]] inline bool beyond_prism(const CellPlane& cp, const Eigen::Vector3d& x, double pad, double slack) {
  const Eigen::Vector3d q = x - cp.centre;
  const double q2 = q.squaredNorm(), h = cp.n.dot(q), r = cp.radius + pad + slack * cp.corner_pad;
  return q2 - h * h > r * r + 1e-12 * q2;
}

// How far past its prism a face's tests can accept a point, with a wide
// margin: the crossing point's rounding (kCrossingPad_m) and the edge slack
// (kEdgeSlack, relative), reaching farther at a sharp corner (corner_pad).
constexpr double kListingPad_m = 1e-6;

// Whether the prism of t's shell (the triangle from the tolerance in front
// to the thickness behind: every point its shell test or a crossing can
// accept, as the pad allows) may meet `cell` grown by `pad` on every side:
// false only when an axis separates them (separating axes of two convex
// polytopes: the prism's four face normals and the box's axes crossed with
// the prism's edges; the box's own axes are the caller's box test).
bool prism_may_meet(const TrianglePlanes& t, const ShellParams& shell, const Eigen::AlignedBox3d& cell, double pad) {
  const Eigen::Vector3d centre = cell.center(), half = 0.5 * cell.sizes() + Eigen::Vector3d::Constant(pad);
  std::array<Eigen::Vector3d, 6> corners;
  for (int k = 0; k < 3; ++k)
    corners[size_t(k)] = t.v[k] + shell.tolerance_m * t.n - centre,
    corners[size_t(k) + 3] = t.v[k] - shell.thickness_m * t.n - centre;
  const auto separates = [&](const Eigen::Vector3d& u) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const Eigen::Vector3d& c : corners) lo = std::min(lo, u.dot(c)), hi = std::max(hi, u.dot(c));
    const double reach = half.dot(u.cwiseAbs());
    return lo > reach || hi < -reach;
  };
  const Eigen::Vector3d edges[4] = {t.v[1] - t.v[0], t.v[2] - t.v[1], t.v[0] - t.v[2], t.n};
  if (separates(t.n)) return false;
  for (int k = 0; k < 3; ++k)
    if (separates(t.n.cross(edges[k]))) return false;
  for (int a = 0; a < 3; ++a)
    for (const Eigen::Vector3d& e : edges)
      if (separates(Eigen::Vector3d::Unit(a).cross(e))) return false;
  return true;
}

}  // namespace

struct SweptPointScalpCollider::Impl {
  ShellParams shell;
  SweptBroadPhase broad = SweptBroadPhase::face_grid;
  std::vector<TrianglePlanes> planes;       // corners, plane sides and the shell test, as point_scalp.cpp
  std::vector<Eigen::AlignedBox3d> boxes;   // each face with its shell, a few ulps wider
  BoxTree tree;                             // over the boxes (box_tree)
  FaceGrid grid;                            // of the boxes (face_grid)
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
    // Cells of the median face's extent, and a face listed only in the
    // cells its prism may meet, not every cell of its box: on the scan's
    // 18 669-face scalp 102 460 entries of 80 bytes (5.5 a face; 131 725
    // with every cell of the box). Half that extent listed a face in 22.9
    // cells of its box (426 611 entries), and reading them missed the cache
    // more than the shorter cell lists saved: the full head's guides took
    // about 1.3 times as long; the prism test made them 0.89-0.93 times as
    // long again (results/scale/README.md).
    std::nth_element(extents.begin(), extents.begin() + extents.size() / 2, extents.end());
    std::vector<CellPlane> prisms;  // per face
    for (size_t f = 0; f < im.planes.size(); ++f) {
      const TrianglePlanes& t = im.planes[f];
      const Eigen::Vector3d centre = (t.v[0] + t.v[1] + t.v[2]) / 3.0;
      double radius = 0, sharpest = 1;  // sin of half the sharpest corner
      for (int k = 0; k < 3; ++k) {
        radius = std::max(radius, (t.v[k] - centre).norm());
        const Eigen::Vector3d a = t.v[(k + 1) % 3] - t.v[k], b = t.v[(k + 2) % 3] - t.v[k];
        const double angle = std::atan2(a.cross(b).norm(), a.dot(b));
        sharpest = std::min(sharpest, std::sin(angle / 2));
      }
      const double pad = sharpest > 1e-150 ? 2 / sharpest : std::numeric_limits<double>::infinity();
      prisms.push_back({t.n, t.c, centre, radius, pad, int(f)});
    }
    const auto meets = [&](int f, const Eigen::AlignedBox3d& cell) {
      const TrianglePlanes& t = im.planes[size_t(f)];
      const double scale = std::max({1.0, cell.min().cwiseAbs().maxCoeff(), cell.max().cwiseAbs().maxCoeff()});
      return prism_may_meet(t, shell, cell, (kListingPad_m + 1e-9 * scale) * std::max(1.0, prisms[size_t(f)].corner_pad));
    };
    im.grid = build_face_grid(im.boxes, std::max(extents[extents.size() / 2], 1e-9), meets);
    for (const int f : im.grid.faces) im.cell_planes.push_back(prisms[size_t(f)]);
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
    // Every face listed in the cells the segment's box covers, dropped
    // without its corners when neither test can accept it, on the same
    // plane sides. p1 is not in its shell when p1 is off the shell's slab
    // (in_triangle_shell's first test) or beyond its prism (beyond_prism).
    // The segment cannot cross it when both ends are strictly on one side
    // of its plane and not both on it within their edge slack
    // (segment_triangle_contact's first tests), or when the point where it
    // meets the plane is beyond the prism (not for a grazing segment).
    // A long segment (a mass's segment from its parent, when a contact is
    // checked at rest length) is taken in pieces about a cell long, each
    // piece's box its cells, as a diagonal segment's box would hold many
    // cells it never meets. The pieces' boxes cover the segment (each
    // widened by the breakpoints' rounding), so every face whose box meets
    // the segment shares a cell with one; cells the piece before covered
    // are not read again (along a straight segment, a cell two pieces back
    // is in the piece between).
    const double front = im.shell.tolerance_m + best.slack, back = -im.shell.thickness_m - best.slack;
    const double slack0 = edge_slack(p0);
    const Eigen::Vector3d d = p1 - p0;
    const double grazing2 = 1e-12 * d.squaredNorm();  // (sp - sq)^2 under this: the segment within 1e-6 rad of the plane
    const double cells_long = d.cwiseAbs().maxCoeff() * im.grid.inv_cell;  // NaN and inf: 64 pieces, none on the grid
    const int pieces = cells_long < 64 ? std::max(1, int(cells_long)) : 64;
    Eigen::Vector3i seen0(1, 1, 1), seen1(0, 0, 0);  // the piece before's cells (none)
    for (int piece = 0; piece < pieces; ++piece) {
      const Eigen::Vector3d a = piece == 0 ? p0 : Eigen::Vector3d(p0 + d * (double(piece) / pieces));
      const Eigen::Vector3d b = piece + 1 == pieces ? p1 : Eigen::Vector3d(p0 + d * (double(piece + 1) / pieces));
      const double pad = pieces > 1 ? 1e-12 * std::max({1.0, a.cwiseAbs().maxCoeff(), b.cwiseAbs().maxCoeff()}) : 0.0;
      Eigen::Vector3i c0, c1;
      if (!im.grid.cells_of(a.cwiseMin(b).array() - pad, a.cwiseMax(b).array() + pad, c0, c1)) continue;
      for (int k = c0.z(); k <= c1.z(); ++k)
        for (int j = c0.y(); j <= c1.y(); ++j)
          for (int i = c0.x(); i <= c1.x(); ++i) {
            const Eigen::Vector3i at(i, j, k);
            if ((at.array() >= seen0.array()).all() && (at.array() <= seen1.array()).all()) continue;
            const int c = im.grid.cell(i, j, k);
            if (!im.grid.any(c)) continue;
            for (int e = im.grid.first[size_t(c)]; e < im.grid.first[size_t(c) + 1]; ++e) {
              const CellPlane& cp = im.cell_planes[size_t(e)];
              const double sp = cp.n.dot(p0) - cp.c, sq = cp.n.dot(p1) - cp.c;  // plane_side's arithmetic
              const bool one_side = (sp > 0 && sq > 0) || (sp < 0 && sq < 0);
              if (!(std::abs(sp) <= slack0 && std::abs(sq) <= best.slack)) {  // not both on the plane
                if (one_side) {  // no crossing: only p1 in the shell
                  if (sq > front || sq < back || beyond_prism(cp, p1, 0, best.slack)) continue;
                } else if ((sp - sq) * (sp - sq) > grazing2) {  // a crossing, not grazing: where it meets the plane
                  if (beyond_prism(cp, p0 + (sp / (sp - sq)) * d, kCrossingPad_m, best.slack) &&
                      (sq > front || sq < back || beyond_prism(cp, p1, 0, best.slack)))
                    continue;
                }
              }
              best.offer(im.planes[size_t(cp.face)], cp.face, sp, sq);
            }
          }
      seen0 = c0, seen1 = c1;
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
