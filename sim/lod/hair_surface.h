#pragma once
// A triangulated hair surface (a cluster's generalized cylinder, a strip),
// rebuilt from the moved skeletons every frame: per-vertex position, unit
// normal, texture coordinates (u across the hair, v from root 0 to tip 1),
// tangent as glTF's TANGENT (xyz the unit direction of increasing u, w = +1
// or -1 so that w (normal x tangent) points along increasing v, the hair),
// and counter-clockwise triangles seen from the outside.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <utility>
#include <vector>

namespace hairlod {

struct HairSurface {
  std::vector<Eigen::Vector3f> position, normal;
  std::vector<Eigen::Vector4f> tangent;
  std::vector<Eigen::Vector2f> uv;
  std::vector<uint32_t> triangles;  // three indices each
  size_t vertices() const { return position.size(); }
};

// Across the hair at node k of a skeleton of `masses` masses: the tangent
// (central difference), "outward" (away from `centre`, e.g. the head's,
// made perpendicular to the tangent; any perpendicular when they are
// parallel) and across = tangent x outward, all unit. Clusters place their
// copies and strips their control points in this frame.
struct NodeFrame {
  Eigen::Vector3f tangent, outward, across;
};
NodeFrame node_frame(const Eigen::Vector3f* x, int masses, int k, const Eigen::Vector3f& centre);

// The paper's cluster: three skeletons of `masses` masses each (a, b, c:
// left, right and behind around the segment's axis), corresponding nodes
// joined into a generalized cylinder. Node k's cross-section is the circle
// through a_k, b_k and c_k, sampled at `ring` points (plus a seam copy for
// the texture's wrap); a degenerate node (the three in a line) takes its
// neighbour's circle frame. Forces act on the skeletons only: this is
// geometry, not state.
HairSurface cluster_surface(const Eigen::Vector3f* a, const Eigen::Vector3f* b, const Eigen::Vector3f* c, int masses,
                            int ring = 12);

// The paper's strip: two control points per skeleton node, collinear with
// it, `width_m` apart across the hair (across = tangent x outward, outward
// from `centre`, e.g. the head's), forming a quad strip subdivided `levels`
// times by Catmull-Clark (OpenMesh) into a smooth surface. Subdivision is
// linear in the control points and its stencil depends on the connectivity
// only, so OpenMesh runs once per (masses, levels) to find it
// (make_strip_subdivision, a few ms) and every frame applies it.
struct StripSubdivision {
  int masses = 0, levels = 0;
  // Fine vertex i is the sum over k in [start[i], start[i + 1]) of weight[k] * control point control[k].
  std::vector<uint32_t> start, control;
  std::vector<float> weight;
  std::vector<std::array<uint32_t, 4>> quads;  // fine faces, counter-clockwise from outside
  std::vector<uint32_t> triangles;             // each quad as two triangles
  std::vector<Eigen::Vector2f> uv;             // per fine vertex
  // Per quad corner (4 per quad): the texture gradients from the corner's
  // two edges e1 (to the next corner), e2 (to the previous):
  // dP/du += a.x e1 + a.y e2, dP/dv += b.x e1 + b.y e2 (constant: the uv are).
  std::vector<Eigen::Vector2f> du_from_edges, dv_from_edges;
  size_t vertices() const { return uv.size(); }
};
StripSubdivision make_strip_subdivision(int masses, int levels = 2);

// x: one skeleton of sub.masses masses.
HairSurface strip_surface(const StripSubdivision& sub, const Eigen::Vector3f* x, const Eigen::Vector3f& centre,
                          float width_m);

}  // namespace hairlod
