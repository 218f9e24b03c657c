#include "collision/rough_rectangles.h"

#include <Eigen/Eigenvalues>
#include <array>
#include <cmath>
#include <string>

#include "collision/box_tree.h"
#include "collision/triangle_planes.h"
#include "core/error.h"

namespace hairlod {
namespace {

// One rough rectangle: the plane n . x = c and the bounds of u . x and v . x,
// (n, u, v) orthonormal; its group is faces group[first, first + count).
struct Rectangle {
  Eigen::Vector3d n, u, v;
  double c = 0;
  double u_lo = 0, u_hi = 0, v_lo = 0, v_hi = 0;
  int first = 0, count = 0;
};

// The least-squares plane of a group (area-weighted normal through the area
// centroid) and the rectangle bounding its corners' projections along the
// principal axes of those projections (2x2 covariance eigenvectors).
Rectangle fit_rectangle(const TriMesh& m, const int* faces, int count) {
  Eigen::Vector3d normal_sum = Eigen::Vector3d::Zero(), moment = Eigen::Vector3d::Zero();
  double area = 0;
  for (int i = 0; i < count; ++i) {
    const auto& f = m.faces[faces[i]];
    const Eigen::Vector3d &a = m.vertices[f[0]], &b = m.vertices[f[1]], &c = m.vertices[f[2]];
    const Eigen::Vector3d twice_area_normal = (b - a).cross(c - a);
    const double w = twice_area_normal.norm();
    normal_sum += twice_area_normal;
    moment += w * (a + b + c) / 3.0;
    area += w;
  }
  Rectangle r;
  r.n = normal_sum.normalized();
  const Eigen::Vector3d centre = moment / area;
  r.c = r.n.dot(centre);
  // Any in-plane basis, then the principal axes of the corners in it.
  const Eigen::Vector3d e1 = r.n.unitOrthogonal(), e2 = r.n.cross(e1);
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (int i = 0; i < count; ++i)
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d x = m.vertices[m.faces[faces[i]][k]] - centre;
      const Eigen::Vector2d q(e1.dot(x), e2.dot(x));
      cov += q * q.transpose();
    }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
  const Eigen::Vector2d major = eig.eigenvectors().col(1);
  r.u = (major.x() * e1 + major.y() * e2).normalized();
  r.v = r.n.cross(r.u);
  r.u_lo = r.v_lo = 1e300, r.u_hi = r.v_hi = -1e300;
  for (int i = 0; i < count; ++i)
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d& x = m.vertices[m.faces[faces[i]][k]];
      r.u_lo = std::min(r.u_lo, r.u.dot(x)), r.u_hi = std::max(r.u_hi, r.u.dot(x));
      r.v_lo = std::min(r.v_lo, r.v.dot(x)), r.v_hi = std::max(r.v_hi, r.v.dot(x));
    }
  return r;
}

// The box of a rectangle's shell: its four corners moved along n.
Eigen::AlignedBox3d shell_box(const Rectangle& r, const ShellParams& shell) {
  Eigen::AlignedBox3d box;
  for (double u : {r.u_lo, r.u_hi})
    for (double v : {r.v_lo, r.v_hi}) {
      const Eigen::Vector3d corner = r.c * r.n + u * r.u + v * r.v;
      box.extend(corner - shell.thickness_m * r.n);
      box.extend(corner + shell.tolerance_m * r.n);
    }
  return box;
}

}  // namespace

struct RoughRectangleCollider::Impl {
  ShellParams shell;
  std::vector<Rectangle> rects;
  std::vector<int> group;                   // faces, each rectangle's contiguous
  std::vector<TrianglePlanes> face_planes;  // for naming the face of a hit
  std::vector<Eigen::Vector3d> centroid;
  BoxTree tree;  // over the rectangles' shells

  // The group's face whose edge planes hold p (the paper's step 2), else the
  // one with the nearest centroid: one pass over the group, only on a hit.
  int face_of(const Rectangle& r, const Eigen::Vector3d& p) const {
    int nearest = -1;
    double nearest_d2 = 1e300;
    for (int i = r.first; i < r.first + r.count; ++i) {
      const int f = group[i];
      const TrianglePlanes& t = face_planes[f];
      if (inside_edge_planes(t, p)) return f;
      const double d2 = (centroid[f] - p).squaredNorm();
      if (d2 < nearest_d2) nearest_d2 = d2, nearest = f;
    }
    return nearest;
  }
};

RoughRectangleCollider::RoughRectangleCollider(const TriMesh& scalp, const ShellParams& shell,
                                               const RoughRectangleParams& params)
    : impl_(std::make_unique<Impl>()) {
  if (params.faces_per_rectangle < 1)
    throw Error("rough rectangles: faces_per_rectangle must be >= 1, got " +
                std::to_string(params.faces_per_rectangle));
  Impl& im = *impl_;
  im.shell = shell;
  // Group the faces with the paper's centre-of-gravity splits: the leaves of
  // a face hierarchy with at most faces_per_rectangle faces each.
  std::vector<Eigen::AlignedBox3d> face_boxes;
  for (const auto& f : scalp.faces) {
    const Eigen::Vector3d &a = scalp.vertices[f[0]], &b = scalp.vertices[f[1]], &c = scalp.vertices[f[2]];
    Eigen::AlignedBox3d box(a);
    box.extend(b), box.extend(c);
    face_boxes.push_back(box);
    im.centroid.push_back((a + b + c) / 3.0);
    im.face_planes.push_back(triangle_planes(a, b, c));
  }
  const BoxTree groups = build_box_tree(face_boxes, im.centroid, params.faces_per_rectangle);
  im.group = groups.order;
  std::vector<Eigen::AlignedBox3d> rect_boxes;
  std::vector<Eigen::Vector3d> rect_centres;
  for (const BoxTree::Node& node : groups.nodes) {
    if (node.left >= 0) continue;
    Rectangle r = fit_rectangle(scalp, im.group.data() + node.first, node.count);
    r.first = node.first, r.count = node.count;
    im.rects.push_back(r);
    rect_boxes.push_back(shell_box(r, shell));
    rect_centres.push_back(rect_boxes.back().center());
  }
  im.tree = build_box_tree(rect_boxes, rect_centres, 4);
}

RoughRectangleCollider::~RoughRectangleCollider() = default;
RoughRectangleCollider::RoughRectangleCollider(RoughRectangleCollider&&) noexcept = default;

int RoughRectangleCollider::rectangles() const { return static_cast<int>(impl_->rects.size()); }

PointHit RoughRectangleCollider::query(const Eigen::Vector3d& p) const {
  const Impl& im = *impl_;
  PointHit out;
  if (im.tree.nodes.empty()) return out;
  int best = -1;
  double best_s = 0;
  std::array<int, BoxTree::kMaxDepth> stack;
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const BoxTree::Node& node = im.tree.nodes[stack[--top]];
    if (!node.box.contains(p)) continue;
    if (node.left >= 0) {
      stack[top++] = node.right, stack[top++] = node.left;
      continue;
    }
    for (int i = node.first; i < node.first + node.count; ++i) {
      const int k = im.tree.order[i];
      const Rectangle& r = im.rects[k];
      const double s = r.n.dot(p) - r.c;
      if (s < -im.shell.thickness_m || s > im.shell.tolerance_m) continue;
      const double u = r.u.dot(p), v = r.v.dot(p);
      if (u < r.u_lo || u > r.u_hi || v < r.v_lo || v > r.v_hi) continue;
      // Nearest plane wins; ties go to the lower rectangle.
      if (best >= 0 && (std::abs(s) > std::abs(best_s) || (std::abs(s) == std::abs(best_s) && k > best))) continue;
      best = k, best_s = s;
    }
  }
  if (best < 0) return out;
  const Rectangle& r = im.rects[best];
  out.hit = true;
  out.face = im.face_of(r, p);
  out.closest = p - best_s * r.n;
  out.normal = r.n;
  out.depth = -best_s;
  return out;
}

}  // namespace hairlod
