#pragma once
// A flat bounding-box hierarchy built by the paper's centre-of-gravity
// splits (section 2.2, Figure 7): a region is split along its box's longest
// axis at the mean of its items' centres. Header-only, shared by the
// rough-rectangle and swept colliders; traversal is the caller's (an explicit
// stack of kMaxDepth entries suffices, see build).
#include <Eigen/Geometry>
#include <algorithm>
#include <vector>

namespace hairlod {

struct BoxTree {
  struct Node {
    Eigen::AlignedBox3d box;    // union of its items' boxes
    int first = 0, count = 0;   // items order[first, first + count)
    int left = -1, right = -1;  // children; a leaf has left < 0
  };
  // A depth-first traversal that pushes one child per level needs at most
  // this many stack entries: splits go by count after kCentreSplitDepth
  // levels, so depth <= kCentreSplitDepth + log2(items) < kMaxDepth.
  static constexpr int kCentreSplitDepth = 24;
  static constexpr int kMaxDepth = 64;
  std::vector<Node> nodes;  // nodes[0] is the root (none for no items)
  std::vector<int> order;   // item indices, leaf ranges are contiguous
};

namespace detail {

inline int build_box_node(BoxTree& tree, const std::vector<Eigen::AlignedBox3d>& boxes,
                          const std::vector<Eigen::Vector3d>& centres, int first, int count, int leaf_size, int depth) {
  BoxTree::Node node;
  node.first = first, node.count = count;
  Eigen::Vector3d cog = Eigen::Vector3d::Zero();
  for (int i = first; i < first + count; ++i) {
    node.box.extend(boxes[tree.order[i]]);
    cog += centres[tree.order[i]];
  }
  cog /= count;
  const int index = static_cast<int>(tree.nodes.size());
  tree.nodes.push_back(node);
  if (count <= leaf_size) return index;
  int axis = 0;
  node.box.sizes().maxCoeff(&axis);
  const auto begin = tree.order.begin() + first, end = begin + count;
  int left_count =
      static_cast<int>(std::partition(begin, end, [&](int i) { return centres[i][axis] < cog[axis]; }) - begin);
  if (left_count == 0 || left_count == count || depth >= BoxTree::kCentreSplitDepth) {
    // Degenerate or deep: split at the median, which halves the count.
    left_count = count / 2;
    std::nth_element(begin, begin + left_count, end, [&](int i, int j) { return centres[i][axis] < centres[j][axis]; });
  }
  const int l = build_box_node(tree, boxes, centres, first, left_count, leaf_size, depth + 1);
  const int r = build_box_node(tree, boxes, centres, first + left_count, count - left_count, leaf_size, depth + 1);
  tree.nodes[index].left = l, tree.nodes[index].right = r;
  return index;
}

}  // namespace detail

// boxes[i], centres[i]: item i's box and centre; leaves hold <= leaf_size items.
inline BoxTree build_box_tree(const std::vector<Eigen::AlignedBox3d>& boxes,
                              const std::vector<Eigen::Vector3d>& centres, int leaf_size) {
  BoxTree tree;
  tree.order.resize(boxes.size());
  for (int i = 0; i < static_cast<int>(boxes.size()); ++i) tree.order[i] = i;
  if (!boxes.empty())
    detail::build_box_node(tree, boxes, centres, 0, static_cast<int>(boxes.size()), std::max(1, leaf_size), 0);
  return tree;
}

}  // namespace hairlod
