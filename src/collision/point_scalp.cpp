#include "collision/point_scalp.h"

#include "collision/triangle_planes.h"

#include <algorithm>
#include <numeric>

namespace hairlod {
namespace {

struct Node {
  Eigen::AlignedBox3d box;  // of the triangles' shells
  int first = 0, count = 0;  // leaf: faces order[first, first + count)
  int left = -1, right = -1;
  int axis = 0;
  double split = 0;          // centre of gravity along `axis` (binary search)
};

}  // namespace

const char* method_name(PointScalpMethod m) {
  switch (m) {
    case PointScalpMethod::exhaustive: return "paper_exhaustive";
    case PointScalpMethod::binary_search: return "paper_binary_search";
    case PointScalpMethod::bvh: return "bvh";
  }
  return "?";
}

struct PointScalpCollider::Impl {
  ShellParams shell;
  PointScalpMethod method;
  std::vector<TrianglePlanes> tri;
  std::vector<Eigen::Vector3d> centroid;
  std::vector<int> order;
  std::vector<Node> nodes;
  int leaf_size = 4;

  // Step (1) and (2) on face f; updates the best hit (nearest plane).
  void test(int f, const Eigen::Vector3d& p, PointHit& best) const {
    double s = 0;
    if (!in_triangle_shell(tri[f], p, shell, s)) return;
    // Nearest plane wins; ties go to the lower face index, so every search order agrees.
    if (best.hit && (std::abs(s) > std::abs(best.depth) || (std::abs(s) == std::abs(best.depth) && f > best.face)))
      return;
    best = {true, f, p - s * tri[f].n, tri[f].n, -s};
  }

  int build(int first, int count, const TriMesh& m) {
    Node node;
    for (int i = first; i < first + count; ++i) {
      const auto& f = m.faces[order[i]];
      for (int k = 0; k < 3; ++k) {
        const Eigen::Vector3d& v = m.vertices[f[k]];
        node.box.extend(v);
        node.box.extend(v - shell.thickness_m * tri[order[i]].n);
        node.box.extend(v + shell.tolerance_m * tri[order[i]].n);
      }
    }
    // Grown by far more than the edge-plane slack (triangle_planes.h), so
    // the BVH never culls a point the exhaustive test would accept.
    const double grow = 1e-12 * std::max({1.0, node.box.min().cwiseAbs().maxCoeff(), node.box.max().cwiseAbs().maxCoeff()});
    node.box.min().array() -= grow;
    node.box.max().array() += grow;
    const int index = static_cast<int>(nodes.size());
    nodes.push_back(node);
    if (count <= leaf_size) {
      nodes[index].first = first, nodes[index].count = count;
      return index;
    }
    // Split at the centre of gravity of the region's centroids, along its longest axis.
    Eigen::Vector3d cog = Eigen::Vector3d::Zero();
    for (int i = first; i < first + count; ++i) cog += centroid[order[i]];
    cog /= count;
    int axis = 0;
    node.box.sizes().maxCoeff(&axis);
    auto mid = std::partition(order.begin() + first, order.begin() + first + count,
                              [&](int f) { return centroid[f][axis] < cog[axis]; });
    int left_count = static_cast<int>(mid - (order.begin() + first));
    if (left_count == 0 || left_count == count) left_count = count / 2;  // all on one side: split by count
    const int l = build(first, left_count, m);
    const int r = build(first + left_count, count - left_count, m);
    nodes[index].left = l, nodes[index].right = r, nodes[index].axis = axis, nodes[index].split = cog[axis];
    return index;
  }

  void search_bvh(int n, const Eigen::Vector3d& p, PointHit& best) const {
    const Node& node = nodes[n];
    if (!node.box.contains(p)) return;
    if (node.left < 0) {
      for (int i = node.first; i < node.first + node.count; ++i) test(order[i], p, best);
      return;
    }
    search_bvh(node.left, p, best);
    search_bvh(node.right, p, best);
  }

  // The paper's binary search: one branch per level, by the side of the centre of gravity.
  void search_binary(const Eigen::Vector3d& p, PointHit& best) const {
    int n = 0;
    while (nodes[n].left >= 0) n = p[nodes[n].axis] < nodes[n].split ? nodes[n].left : nodes[n].right;
    for (int i = nodes[n].first; i < nodes[n].first + nodes[n].count; ++i) test(order[i], p, best);
  }
};

PointScalpCollider::PointScalpCollider(const TriMesh& scalp, const ShellParams& shell, PointScalpMethod method,
                                       int leaf_size)
    : impl_(std::make_unique<Impl>()) {
  Impl& im = *impl_;
  im.shell = shell;
  im.method = method;
  im.leaf_size = std::max(1, leaf_size);
  for (const auto& f : scalp.faces) {
    im.tri.push_back(triangle_planes(scalp.vertices[f[0]], scalp.vertices[f[1]], scalp.vertices[f[2]]));
    im.centroid.push_back((scalp.vertices[f[0]] + scalp.vertices[f[1]] + scalp.vertices[f[2]]) / 3.0);
  }
  im.order.resize(scalp.faces.size());
  std::iota(im.order.begin(), im.order.end(), 0);
  if (method != PointScalpMethod::exhaustive && !scalp.faces.empty())
    im.build(0, static_cast<int>(scalp.faces.size()), scalp);
}

PointScalpCollider::~PointScalpCollider() = default;
PointScalpCollider::PointScalpCollider(PointScalpCollider&&) noexcept = default;

PointHit PointScalpCollider::query(const Eigen::Vector3d& p) const {
  PointHit best;
  const Impl& im = *impl_;
  switch (im.method) {
    case PointScalpMethod::exhaustive:
      for (int f = 0; f < static_cast<int>(im.tri.size()); ++f) im.test(f, p, best);
      break;
    case PointScalpMethod::bvh:
      if (!im.nodes.empty()) im.search_bvh(0, p, best);
      break;
    case PointScalpMethod::binary_search:
      if (!im.nodes.empty()) im.search_binary(p, best);
      break;
  }
  return best;
}

}  // namespace hairlod
