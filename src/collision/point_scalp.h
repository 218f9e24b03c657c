#pragma once
// Mass point against scalp triangles, the paper's test (section 2.2,
// "Collision Detection"): a mass hits a triangle when (1) it lies on the
// triangle's plane, taken here as a shell of `thickness` behind the outward
// surface up to `tolerance` in front of it, and (2) it is inside the three
// planes through the triangle's edges with normals pointing in.
//   signed distance  s = n . p - c          (n unit outward normal)
//   hit  <=>  -thickness <= s <= tolerance  and  m_i . (p - v_i) >= 0, i = 0..2
// Touching counts as a hit; the edge test allows a few ulps of slack so
// shared edges leave no crack (triangle_planes.h). Three ways to find the triangle, same answer
// contract (the paper's binary search may miss; that is its measured error):
//   exhaustive     every triangle (the paper's baseline)
//   binary_search  the paper: regions split at their centre of gravity,
//                  only the half on the mass's side is searched
//   bvh            bounding-volume hierarchy over the triangles' shells,
//                  every overlapping branch searched (exact as exhaustive)
#include <memory>
#include <vector>

#include "geometry/tri_mesh.h"

namespace hairlod {

struct ShellParams {
  double thickness_m = 0.002;  // how far behind the surface still counts as on the plane
  double tolerance_m = 0.0;    // how far in front
  bool operator==(const ShellParams&) const = default;
};

struct PointHit {
  bool hit = false;
  int face = -1;
  Eigen::Vector3d closest = Eigen::Vector3d::Zero();  // projection onto the face's plane
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();   // the face's outward unit normal
  double depth = 0;                                   // -s: positive behind the surface
};

enum class PointScalpMethod { exhaustive, binary_search, bvh };
const char* method_name(PointScalpMethod m);

class PointScalpCollider {
 public:
  PointScalpCollider(const TriMesh& scalp, const ShellParams& shell, PointScalpMethod method, int leaf_size = 4);
  ~PointScalpCollider();
  PointScalpCollider(PointScalpCollider&&) noexcept;
  // Of the faces hit, the one whose plane is nearest.
  PointHit query(const Eigen::Vector3d& p) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hairlod
