#pragma once
// Render strands interpolated from simulated guides (beyond the paper: a
// full head of 100k+ strands drawn from a few thousand skeletons). Each
// render strand is tied once to its three nearest guide roots with inverse
// distance weights (summing to 1); every frame its point k is its own root,
// carried by the head, plus the weighted guides' shapes:
//   x_r[k] = pose * root_r + sum_i w_i (g_i[k'] - g_i[0]),
//   k' = k (n_g - 1) / (n_r - 1) (linear between guide masses),
// so a render strand on a guide's root is that guide. Guides are the
// HairState's skeletons (n_g masses each, the first pinned to the head);
// render strands have n_r points (fewer is cheaper to draw).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <vector>

namespace hairlod {

struct GuideTies {
  int guide_masses = 0, render_points = 0;
  std::vector<Eigen::Vector3f> root;         // per render strand, head frame
  std::vector<std::array<int, 3>> guide;     // its three guides
  std::vector<std::array<float, 3>> weight;  // their weights, summing to 1
  size_t strands() const { return root.size(); }
};

// The render strands' roots: the first `count` of a seeded shuffle of
// `roots` (all of them when as many are asked), head frame, as floats.
std::vector<Eigen::Vector3f> seeded_render_roots(const std::vector<Eigen::Vector3d>& roots, int count, uint64_t seed);

// guide_roots and render_roots in the head frame. Nearest guides by a
// uniform grid; with fewer than three guides the nearest repeat.
GuideTies tie_to_guides(const std::vector<Eigen::Vector3f>& guide_roots, int guide_masses,
                        const std::vector<Eigen::Vector3f>& render_roots, int render_points);

// guides: every guide mass in the world frame, guide after guide; pose: head
// -> world. Writes render_points points per render strand, strand after
// strand. Strands are split over `threads`.
void interpolate_strands(const GuideTies& ties, const std::vector<Eigen::Vector3f>& guides,
                         const Eigen::Isometry3f& pose, std::vector<Eigen::Vector3f>& out, int threads = 1);

// The same strands straight into a GL LINES vertex buffer, laid out as
// write_strand_lines (hair_geometry.h) lays out interpolate_strands' points
// (the same floats): per point its POSITION, then its NORMAL (the strand's
// tangent), 6 floats, strand after strand. `vertices` holds strands() x
// render_points x 6 floats: a persistently mapped buffer, or one of two;
// nothing is allocated. Indices: strand_line_indices, made once.
void interpolate_strand_lines(const GuideTies& ties, const std::vector<Eigen::Vector3f>& guides,
                              const Eigen::Isometry3f& pose, float* vertices, int threads = 1);

}  // namespace hairlod
