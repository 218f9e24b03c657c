#include "collision/swept_point_scalp.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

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

// The cell entries again as float32, four a block in lanes (128 bytes
// against 320 for their CellPlanes), coordinates taken from the grid's
// origin: a query reads these first and drops, four at a time, the faces
// the exact tests would drop anyway; only the rest are read in double.
// Padding lanes past a cell's last entry are zeros, masked by the caller.
struct alignas(16) FloatBlock {
  float nx[4], ny[4], nz[4], c[4];  // the plane: n and c - n . origin
  float cx[4], cy[4], cz[4];        // the prism's centre - origin
  float reach[4];                   // radius + corner_pad * the grid's largest edge slack, rounded up
};

// The float filter's margin, relative to the coordinates' scale S (the
// grid's extent or the query's, from the origin): a plane side's float
// error is under 20 float ulps of S (three rounded coordinates and
// products, two sums, c's rounding), about 1.2e-6 S; the prism's
// in-plane distance's under 7 ulps of S plus 14 ulps of q . q. 1e-5 is
// eight times the larger, and 1.5 um on a 15 cm head, far inside the
// shell's millimetres: it drops almost everything the exact test does.
constexpr double kFloatMargin = 1e-5;

// A query as the float filter takes it, from the grid's origin.
struct FloatQuery {
  float p0[3], p1[3], d[3];  // d = p1 - p0
  float e;                   // the plane sides' error bound (the margin of S, plus the edge slacks)
  float front, back;         // the shell's slab, widened by e
  float delta;               // the in-plane distance's error bound
  float length;              // |d|, rounded up
  float clear;               // |sp - sq| above this: the segment crosses the plane clearly (not grazing, not on it)
  float at_delta, at_spread; // where it meets the plane is within at_delta + at_spread / |sp - sq| of the float point
};

// The lanes of a block that the exact tests may accept, as bits 0-3; a lane
// is dropped only where the double path would drop it, by margins that
// cover the float's rounding: both ends on one side of the plane with p1
// off the shell's slab or beyond the prism; a clear crossing beyond the
// prism with p1 so too; or the whole segment (within |d| of p1) beyond the
// prism. Where the crossing is clear (|sp - sq| > 4 e), t = sp / (sp - sq)
// is off by at most 3 e / |sp - sq| plus a few float ulps, and the point by
// that times |d|; at_spread takes twice that.
#if defined(__SSE2__)
[[gnu::always_inline]] inline int lanes_kept(const FloatBlock& b, const FloatQuery& q) {
  const __m128 nx = _mm_load_ps(b.nx), ny = _mm_load_ps(b.ny), nz = _mm_load_ps(b.nz);
  const __m128 cx = _mm_load_ps(b.cx), cy = _mm_load_ps(b.cy), cz = _mm_load_ps(b.cz), reach = _mm_load_ps(b.reach);
  const auto dot = [&](__m128 x, __m128 y, __m128 z) {
    return _mm_add_ps(_mm_add_ps(_mm_mul_ps(nx, x), _mm_mul_ps(ny, y)), _mm_mul_ps(nz, z));
  };
  const auto set = [](float x) { return _mm_set1_ps(x); };
  const __m128 c = _mm_load_ps(b.c);
  const __m128 sp = _mm_sub_ps(dot(set(q.p0[0]), set(q.p0[1]), set(q.p0[2])), c);
  const __m128 sq = _mm_sub_ps(dot(set(q.p1[0]), set(q.p1[1]), set(q.p1[2])), c);
  const __m128 e = set(q.e), me = set(-q.e);
  const __m128 one_side = _mm_or_ps(_mm_and_ps(_mm_cmpgt_ps(sp, e), _mm_cmpgt_ps(sq, e)),
                                    _mm_and_ps(_mm_cmplt_ps(sp, me), _mm_cmplt_ps(sq, me)));
  const __m128 off_slab = _mm_or_ps(_mm_cmpgt_ps(sq, set(q.front)), _mm_cmplt_ps(sq, set(q.back)));
  const __m128 grow = set(float(1 + kFloatMargin)), margin = set(float(kFloatMargin));
  // Whether x - centre = (qx, qy, qz) is beyond reach + r in the plane.
  const auto beyond = [&](__m128 qx, __m128 qy, __m128 qz, __m128 r) {
    const __m128 q2 = _mm_add_ps(_mm_add_ps(_mm_mul_ps(qx, qx), _mm_mul_ps(qy, qy)), _mm_mul_ps(qz, qz));
    const __m128 h = dot(qx, qy, qz), rr = _mm_add_ps(reach, r);
    return _mm_cmpgt_ps(_mm_sub_ps(q2, _mm_mul_ps(h, h)), _mm_add_ps(_mm_mul_ps(_mm_mul_ps(rr, rr), grow), _mm_mul_ps(margin, q2)));
  };
  const __m128 ax = _mm_sub_ps(set(q.p1[0]), cx), ay = _mm_sub_ps(set(q.p1[1]), cy), az = _mm_sub_ps(set(q.p1[2]), cz);
  const __m128 p1_out = _mm_or_ps(off_slab, beyond(ax, ay, az, set(q.delta)));
  const __m128 all_out = beyond(ax, ay, az, set(q.delta + q.length));
  const __m128 gap = _mm_sub_ps(sp, sq), abs_gap = _mm_andnot_ps(set(-0.0f), gap);
  const __m128 clear = _mm_cmpgt_ps(abs_gap, set(q.clear));
  const __m128 t = _mm_div_ps(sp, gap);  // inf or NaN where gap is 0: not clear, masked
  const __m128 bx = _mm_sub_ps(_mm_add_ps(set(q.p0[0]), _mm_mul_ps(t, set(q.d[0]))), cx),
               by = _mm_sub_ps(_mm_add_ps(set(q.p0[1]), _mm_mul_ps(t, set(q.d[1]))), cy),
               bz = _mm_sub_ps(_mm_add_ps(set(q.p0[2]), _mm_mul_ps(t, set(q.d[2]))), cz);
  const __m128 at_out = _mm_and_ps(clear, beyond(bx, by, bz, _mm_add_ps(set(q.at_delta), _mm_div_ps(set(q.at_spread), abs_gap))));
  const __m128 drop = _mm_or_ps(all_out, _mm_and_ps(p1_out, _mm_or_ps(one_side, at_out)));
  return ~_mm_movemask_ps(drop) & 15;  // a NaN compares false: kept
}
#else
inline int lanes_kept(const FloatBlock& b, const FloatQuery& q) {
  const float grow = float(1 + kFloatMargin), margin = float(kFloatMargin);
  int kept = 0;
  for (int l = 0; l < 4; ++l) {
    const auto dot = [&](float x, float y, float z) { return b.nx[l] * x + b.ny[l] * y + b.nz[l] * z; };
    const auto beyond = [&](float qx, float qy, float qz, float r) {
      const float q2 = qx * qx + qy * qy + qz * qz, h = dot(qx, qy, qz), rr = b.reach[l] + r;
      return q2 - h * h > rr * rr * grow + margin * q2;
    };
    const float sp = dot(q.p0[0], q.p0[1], q.p0[2]) - b.c[l], sq = dot(q.p1[0], q.p1[1], q.p1[2]) - b.c[l];
    const bool one_side = (sp > q.e && sq > q.e) || (sp < -q.e && sq < -q.e);
    const float ax = q.p1[0] - b.cx[l], ay = q.p1[1] - b.cy[l], az = q.p1[2] - b.cz[l];
    const bool p1_out = sq > q.front || sq < q.back || beyond(ax, ay, az, q.delta);
    const bool all_out = beyond(ax, ay, az, q.delta + q.length);
    const float gap = sp - sq, t = sp / gap;
    const bool at_out = std::abs(gap) > q.clear &&
                        beyond(q.p0[0] + t * q.d[0] - b.cx[l], q.p0[1] + t * q.d[1] - b.cy[l],
                               q.p0[2] + t * q.d[2] - b.cz[l], q.at_delta + q.at_spread / std::abs(gap));
    if (!(all_out || (p1_out && (one_side || at_out)))) kept |= 1 << l;
  }
  return kept;
}
#endif

// x as a float no smaller (up) or no larger (down).
float float_up(double x) {
  const float f = float(x);
  return double(f) >= x ? f : std::nextafter(f, std::numeric_limits<float>::infinity());
}
float float_down(double x) { return -float_up(-x); }

}  // namespace

struct SweptPointScalpCollider::Impl {
  ShellParams shell;
  SweptBroadPhase broad = SweptBroadPhase::face_grid;
  std::vector<TrianglePlanes> planes;       // corners, plane sides and the shell test, as point_scalp.cpp
  std::vector<Eigen::AlignedBox3d> boxes;   // each face with its shell, a few ulps wider
  BoxTree tree;                             // over the boxes (box_tree)
  FaceGrid grid;                            // of the boxes (face_grid)
  std::vector<CellPlane> cell_planes;  // parallel to grid.faces
  std::vector<FloatBlock> blocks;      // cell c's entries, four a block: blocks[block_first[c], block_first[c + 1])
  std::vector<int> block_first;
  double float_scale = 0;  // the grid's extent: the largest coordinate of the blocks, from the origin
  double float_slack = 0;  // the edge slack of p1 their reach allows for (p1 farther out: no filter)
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
    // The float blocks, coordinates from the grid's origin (so within the
    // grid's extent, float_scale, whatever the head's placement).
    const Eigen::Vector3d o = im.grid.origin;
    Eigen::AlignedBox3d all;
    for (const auto& b : im.boxes) all.extend(b);
    im.float_scale = std::max((all.min() - o).cwiseAbs().maxCoeff(), (all.max() - o).cwiseAbs().maxCoeff());
    im.float_slack = 2 * edge_slack(all.max().cwiseAbs().cwiseMax(all.min().cwiseAbs()));
    const int cells = im.grid.dims.prod();
    im.block_first.assign(size_t(cells) + 1, 0);
    for (int c = 0; c < cells; ++c) {
      const int first = im.grid.first[size_t(c)], last = im.grid.first[size_t(c) + 1];
      im.block_first[size_t(c) + 1] = im.block_first[size_t(c)] + (last - first + 3) / 4;
      for (int e = first; e < last; e += 4) {
        FloatBlock b{};
        for (int l = 0; l < 4 && e + l < last; ++l) {
          const CellPlane& cp = im.cell_planes[size_t(e + l)];
          const Eigen::Vector3d centre = cp.centre - o;
          b.nx[l] = float(cp.n.x()), b.ny[l] = float(cp.n.y()), b.nz[l] = float(cp.n.z());
          b.c[l] = float(cp.c - cp.n.dot(o));
          b.cx[l] = float(centre.x()), b.cy[l] = float(centre.y()), b.cz[l] = float(centre.z());
          b.reach[l] = float_up(cp.radius + im.float_slack * cp.corner_pad);
        }
        im.blocks.push_back(b);
      }
    }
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
    // Each cell's entries are first tested four at a time in float
    // (lanes_kept), which drops, with margin, a subset of what these tests
    // drop; the rest are tested here in double.
    const double front = im.shell.tolerance_m + best.slack, back = -im.shell.thickness_m - best.slack;
    const double slack0 = edge_slack(p0);
    const Eigen::Vector3d d = p1 - p0;
    const double grazing2 = 1e-12 * d.squaredNorm();  // (sp - sq)^2 under this: the segment within 1e-6 rad of the plane
    const auto exact = [&](int e) {
      const CellPlane& cp = im.cell_planes[size_t(e)];
      const double sp = cp.n.dot(p0) - cp.c, sq = cp.n.dot(p1) - cp.c;  // plane_side's arithmetic
      const bool one_side = (sp > 0 && sq > 0) || (sp < 0 && sq < 0);
      if (!(std::abs(sp) <= slack0 && std::abs(sq) <= best.slack)) {  // not both on the plane
        if (one_side) {  // no crossing: only p1 in the shell
          if (sq > front || sq < back || beyond_prism(cp, p1, 0, best.slack)) return;
        } else if ((sp - sq) * (sp - sq) > grazing2) {  // a crossing, not grazing: where it meets the plane
          if (beyond_prism(cp, p0 + (sp / (sp - sq)) * d, kCrossingPad_m, best.slack) &&
              (sq > front || sq < back || beyond_prism(cp, p1, 0, best.slack)))
            return;
        }
      }
      best.offer(im.planes[size_t(cp.face)], cp.face, sp, sq);
    };
    // The float filter's query, made at the first listed cell; none when
    // p1's edge slack is beyond what the blocks' reach allows for.
    FloatQuery fq;
    int filter = best.slack <= im.float_slack ? 0 : -1;  // 0: not made yet, 1: made, -1: off
    const auto make_filter = [&] {
      const Eigen::Vector3d a = p0 - im.grid.origin, b = p1 - im.grid.origin;
      const double scale = std::max({im.float_scale, a.cwiseAbs().maxCoeff(), b.cwiseAbs().maxCoeff()});
      const double e = kFloatMargin * scale + slack0 + best.slack;
      for (int k = 0; k < 3; ++k) fq.p0[k] = float(a[k]), fq.p1[k] = float(b[k]);
      const double length = d.norm() * (1 + 1e-15), delta = kFloatMargin * scale;
      for (int k = 0; k < 3; ++k) fq.d[k] = float(d[k]);
      fq.e = float_up(e), fq.front = float_up(front + e), fq.back = float_down(back - e);
      fq.delta = float_up(delta), fq.length = float_up(length);
      // Clear: over 4 e, and (sp - sq)^2 over grazing2 in double too.
      fq.clear = float_up(4 * e + 2e-6 * length);
      // The float point's own rounding (t's and t d's: under 8 float ulps
      // of |d|, taken as 16) and the double path's crossing pad.
      fq.at_delta = float_up(delta + 1e-6 * length + kCrossingPad_m), fq.at_spread = float_up(6 * e * length);
      filter = 1;
    };
    // A long segment (a mass's segment from its parent, when a contact is
    // checked at rest length) is taken in pieces about a cell long, each
    // piece's box its cells, as a diagonal segment's box would hold many
    // cells it never meets. The pieces' boxes cover the segment (each
    // widened by the breakpoints' rounding), so every face whose box meets
    // the segment shares a cell with one; cells the piece before covered
    // are not read again (along a straight segment, a cell two pieces back
    // is in the piece between).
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
            const int first = im.grid.first[size_t(c)], last = im.grid.first[size_t(c) + 1];
            if (filter < 0) {
              for (int e = first; e < last; ++e) exact(e);
              continue;
            }
            if (filter == 0) make_filter();
            for (int bl = im.block_first[size_t(c)], e = first; e < last; ++bl, e += 4) {
              int kept = lanes_kept(im.blocks[size_t(bl)], fq) & ((1 << std::min(4, last - e)) - 1);
              for (; kept != 0; kept &= kept - 1) exact(e + __builtin_ctz(unsigned(kept)));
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
