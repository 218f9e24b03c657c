#pragma once
// Stage 4: hair roots at the centres of gravity of scalp triangles (the
// paper), each triangle recursively subdivided to reach the density asked,
// a root at the centre of gravity of every leaf triangle.
//   centroid (1-to-3): children (a,b,g), (b,c,g), (c,a,g), g the centroid;
//                      never splits the parent's edges, so slivers and clumps grow with depth.
//   midpoint (1-to-4): the four triangles of the edge midpoints; shapes keep.
// Levels per triangle: each triangle starts at the deepest level whose root
// count k^l stays within its share A_f * density; then the triangles with the
// largest leaf area go one level deeper until the total reaches the request.
// uniform_level instead subdivides every triangle to that one level (the
// paper's way; the count is F * k^level).
#include <optional>
#include <vector>

#include "geometry/tri_mesh.h"

namespace hairlod {

enum class Subdivision { centroid, midpoint };
const char* subdivision_name(Subdivision s);

struct RootParams {
  Subdivision scheme = Subdivision::midpoint;
  double density_per_cm2 = 150;            // human scalps: 150-300 hairs/cm2
  std::optional<long long> count;          // overrides density
  std::optional<int> uniform_level;        // overrides both
  std::optional<double> omit_below_y_m;    // the paper's trick: no roots on triangles whose centroid is lower
  long long max_roots = 10'000'000;
};

struct RootSet {
  std::vector<Eigen::Vector3d> position;     // on the scalp
  std::vector<Eigen::Vector3d> normal;       // unit, interpolated vertex normals
  std::vector<Eigen::Vector3d> tangent;      // unit, in the tangent plane, down and back the head
                                             // (the frame's third axis is normal x tangent)
  std::vector<int> face;                     // scalp face
  std::vector<Eigen::Vector3d> barycentric;  // in that face
  std::vector<int> level;                    // subdivision depth
  double area_m2 = 0;                        // area of the triangles that carry roots
  size_t size() const { return position.size(); }
};

RootSet place_roots(const TriMesh& scalp, const RootParams& params);

}  // namespace hairlod
