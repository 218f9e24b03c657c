#pragma once
// Which side of a surface a point is on, by counting the surface's faces a
// ray crosses (parity), for the simulator's accuracy report: a mass is
// beneath the surface when the ray from it straight away from a centre
// inside the head crosses the surface an odd number of times. That works
// for a closed head, for one open at the neck (the ray leaves away from the
// centre, through the cranium or the face), and for an open patch such as
// the scalp (a mass in the skull under the scalp crosses it once on its way
// out; one beside the head below the hairline, none). Near an open border a
// ray can leave through the patch from a point that is beside it, below the
// plane of a border face but beyond its edge (under an overhang of the
// patch as seen from the centre): so an odd count is beneath unless p is
// beside the border: the surface point nearest p is on the border (an edge
// of one face, or a vertex on one) and p is within that face's longest edge
// of it. Farther in (deep in a skull under a scalp cap), the ray decides.
//
// Each crossing is decided by segment_triangle_contact, whose edge signs are
// exact negatives across a shared edge (segment_triangle.h), so a ray cannot
// slip between two faces; a ray that meets two faces within a nanometre
// (through their edge or vertex) is turned slightly and cast again.
// Faces are found by walking the cells of a uniform grid along the ray
// (Amanatides and Woo), each face tested once. Queries may run on several
// threads at once.
#include <Eigen/Geometry>
#include <vector>

#include "collision/face_grid.h"
#include "collision/triangle_planes.h"
#include "geometry/tri_mesh.h"

namespace hairlod {

class SurfaceCrossings {
 public:
  // cell_m: the grid's cell edge; 0: the mean edge length, so a cell holds
  // a few faces whatever the mesh's resolution. The answers do not depend on
  // it; the time does: three times it (as before) made the accuracy report
  // 1.25-1.5x slower on the demo's head and Table 1's scalp, and half of it
  // was slower than one on both.
  explicit SurfaceCrossings(const TriMesh& surface, double cell_m = 0);

  // The faces the segment p -> q crosses or touches, -1 when two of them
  // meet it within 1e-9 of its length (an edge or a vertex: ambiguous parity).
  int crossings(const Eigen::Vector3d& p, const Eigen::Vector3d& q) const;

  // Whether p is beneath the surface, seen from `centre` (inside the head).
  bool beneath(const Eigen::Vector3d& p, const Eigen::Vector3d& centre) const;

  // Whether the surface point nearest p is on the border, within its face's
  // longest edge of p (ties between faces: the first found).
  bool beside_border(const Eigen::Vector3d& p) const;

 private:
  std::vector<TrianglePlanes> planes_;
  FaceGrid grid_;
  std::vector<unsigned char> border_;  // per face: bit k corner k, bit kEdge + k edge k -> k + 1 on the border
  double reach_m_ = 1;  // longer than any ray inside the surface's box
  double border_edge_m_ = 0;  // the longest edge of a face with a border edge or vertex (0: closed)
};

}  // namespace hairlod
